"""JUnit XML, the HTML report and the driving score, on a real run and on hand-built records."""

from __future__ import annotations

import base64
import io
import re
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import matplotlib.image
import numpy as np
import pytest

from cosim.cli import main
from cosim.policy.agents import AgentSpec
from cosim.results.finish import finish_run
from cosim.results.junit import write_junit
from cosim.results.report import driving_score, summarize, write_report
from cosim.results.report.charts import OUTCOME_COLOURS
from cosim.results.results_file import load_results
from cosim.scenario.outcomes import ALL_OUTCOMES as OUTCOMES
from cosim.scenario.variations import load_scenarios
from cosim.suite.execute import Job, error_record


@pytest.fixture
def real(real_suite: Path) -> Path:
    return real_suite


def _crashed(real: Path) -> dict[str, Any]:
    """An error record as execute.py makes one for a run that raised."""
    variation = load_scenarios(real.parent / "suite.toml")[1]
    job = Job(variation, AgentSpec("idm"), real.parent)
    return error_record(job, "RuntimeError: SUMO went away", 0.5)


def test_junit_parses_with_counts_matching_the_records(real: Path, tmp_path: Path) -> None:
    records = [*load_results(real)["results"], _crashed(real)]
    root = ET.parse(write_junit(records, tmp_path / "junit.xml")).getroot()
    suite = root.find("testsuite")
    cases = suite.findall("testcase")
    assert len(cases) == 5
    assert {(c.get("classname"), c.get("name")) for c in cases} == {
        ("parked_car", "parked@idm"),
        ("parked_car", "parked@constant-velocity"),
        ("stop_sign", "stop@idm"),
        ("stop_sign", "stop@constant-velocity"),
    }
    failed = [c for c in cases if c.find("failure") is not None]
    errored = [c for c in cases if c.find("error") is not None]
    for el in (root, suite):
        assert (el.get("tests"), el.get("failures"), el.get("errors")) == ("5", "1", "1")
    assert [c.get("name") for c in failed] == ["parked@constant-velocity"]
    assert "outcome is 'collides'" in failed[0].find("failure").get("message")
    assert "SUMO went away" in errored[0].find("error").get("message")
    out = {c.get("name"): c.find("system-out").text for c in cases if c.find("error") is None}
    assert "outcome: ran_stop_sign" in out["stop@constant-velocity"]
    assert re.search(r"progress_m: \d", out["parked@idm"])


def _report(real: Path) -> str:
    return write_report(real.parent).read_text()


def test_report_is_one_self_contained_page(real: Path) -> None:
    html = _report(real)
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", html)
    assert "<script" not in html and "<link" not in html
    for src in re.findall(r'src="([^"]+)"', html):
        if src.startswith("pictures/"):  # the run pictures: files beside the page
            assert (real.parent / src).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
            continue
        assert src.startswith("data:image/png;base64,")
        assert base64.b64decode(src.split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n"


def test_report_has_one_pie_per_family_and_agent_and_every_variation(real: Path) -> None:
    html = _report(real)
    pies = re.findall(r'<img class="pie" alt="([^"]+)"', html)
    assert sorted(p.split(":")[0] for p in pies) == [
        "parked_car / constant-velocity",
        "parked_car / idm",
        "stop_sign / constant-velocity",
        "stop_sign / idm",
    ]
    for r in load_results(real)["results"]:
        assert f'<span class="name">{r["name"]}</span> @ {r["agent"]}' in html
    assert html.count("<details>") == 4
    assert "route_completion &times; (1 &minus; off_road_s / duration_s)" in html


def _dominant_outcome(png_b64: str) -> str:
    rgb = matplotlib.image.imread(io.BytesIO(base64.b64decode(png_b64)), format="png")[..., :3]
    counts = {}
    for outcome, hex_colour in OUTCOME_COLOURS.items():
        want = np.array([int(hex_colour[i : i + 2], 16) / 255 for i in (1, 3, 5)])
        counts[outcome] = int((np.abs(rgb - want).max(axis=-1) < 0.02).sum())
    return max(counts, key=counts.get)


def test_pie_colours_are_the_outcome_colours(real: Path) -> None:
    assert set(OUTCOME_COLOURS) == set(OUTCOMES)
    assert len(set(OUTCOME_COLOURS.values())) == len(OUTCOMES)
    pies = dict(
        re.findall(r'alt="([^:"]+):[^"]*" src="data:image/png;base64,([^"]+)"', _report(real))
    )
    assert _dominant_outcome(pies["parked_car / constant-velocity"]) == "collides"
    assert _dominant_outcome(pies["stop_sign / constant-velocity"]) == "ran_stop_sign"
    assert _dominant_outcome(pies["stop_sign / idm"]) == "timeout"


def test_recorded_videos_are_linked_relative(real: Path) -> None:
    video = real.parent / "videos" / "idm" / "stop.mp4"
    video.parent.mkdir(parents=True, exist_ok=True)
    video.write_bytes(b"")
    try:
        html = _report(real)
    finally:
        video.unlink()
    videos = [h for h in re.findall(r'href="([^"]+)"', html) if not h.startswith("pictures/")]
    assert videos == ["videos/idm/stop.mp4"]


def test_cli_report_and_finish_run(real: Path, tmp_path: Path, capsys) -> None:
    (real.parent / "report.html").unlink(missing_ok=True)
    assert main(["report", str(real.parent)]) == 0
    assert (real.parent / "report.html").is_file()
    assert main(["report", str(tmp_path / "nowhere")]) == 2
    assert "nowhere" in capsys.readouterr().err
    out_dir = tmp_path / "run"
    records = load_results(real)["results"]
    assert finish_run(out_dir, records, None, tmp_path / "j.xml", report=True) == 0
    assert ET.parse(tmp_path / "j.xml").getroot().get("tests") == "4"
    html = (out_dir / "report.html").read_text()
    assert '<span class="name">parked</span> @ constant-velocity' in html


def _rec(rc: float, outcome: str = "passes", duration_s: float = 10.0, **metrics: float) -> dict:
    return {
        "name": "v",
        "agent": "a",
        "outcome": outcome,
        "duration_s": duration_s,
        "metrics": {"route_completion": rc, **metrics},
        "events": [],
    }


def _hit(record: dict, kind: str, parked: bool = False) -> dict:
    details = {"other_kind": kind, "other_parked": parked}
    record["events"].append(
        {"kind": "collision", "time_s": 1.0, "xy_m": [0, 0], "details": details}
    )
    record["metrics"]["collisions"] = float(len(record["events"]))
    return record


@pytest.mark.parametrize(
    ("record", "score"),
    [
        (_rec(1.0), 1.0),
        (_hit(_rec(0.5, "collides"), "pedestrian"), 0.25),
        (_hit(_rec(1.0, "collides"), "vehicle"), 0.6),
        (_hit(_rec(1.0, "collides"), "cyclist"), 0.6),
        (_hit(_rec(1.0, "collides"), "vehicle", parked=True), 0.65),
        (_hit(_hit(_rec(1.0, "collides"), "vehicle"), "pedestrian"), 0.3),
        (_rec(1.0, "ran_red_light", red_light_violations=2.0), 0.49),
        (_rec(1.0, "ran_red_light", red_light_violations=1.0, stop_sign_violations=1.0), 0.56),
        (_rec(0.8, "off_road", off_road_s=2.0), 0.64),
        (_rec(0.3, "stuck", stuck_s=12.0), 0.3),
        (_rec(0.3, "timeout"), 0.3),
        (_rec(1.0, "error"), 0.0),
        (_rec(1.0, "collides", collisions=1.0), 0.6),  # no event: counted as a vehicle
    ],
)
def test_driving_score_on_hand_built_records(record: dict, score: float) -> None:
    assert driving_score(record).score == pytest.approx(score)


def test_driving_score_of_the_real_parked_car_collision(real: Path) -> None:
    doc = load_results(real)
    hit = next(r for r in doc["results"] if r["outcome"] == "collides")
    ds = driving_score(hit)
    assert ds.infractions == {"collision_static": 1}
    assert ds.score == pytest.approx(hit["metrics"]["route_completion"] * 0.65)
    s = summarize([_rec(1.0), _rec(0.5, "timeout")])
    assert (s.runs, s.score, s.completion, s.penalty) == (2, 0.75, 0.75, 1.0)
