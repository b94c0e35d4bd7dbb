"""The report's picture of each run: the trace a real run saves, what the picture draws of it,
and the page linking the pictures."""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib.image
import numpy as np
import pytest
from conftest import net, run_one

from cosim.cli import main
from cosim.results.report.pictures import (
    event_marks,
    key_tick,
    picture_path,
    speed_range_mps,
    write_pictures,
)
from cosim.results.results_file import load_results
from cosim.results.trace import NO_LIGHT, TRACE_FILE, build_trace, load_trace
from cosim.suite.execute import run_folder
from cosim.world.roadmap import RoadMap

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture
def real(real_suite: Path) -> Path:
    """parked and stop, each by idm and constant-velocity (the latter hits the parked car)."""
    return real_suite


def _record(real: Path, name: str, agent: str) -> dict:
    return next(
        r for r in load_results(real)["results"] if r["name"] == name and r["agent"] == agent
    )


def test_report_draws_a_picture_per_run_and_links_it(real: Path) -> None:
    out = real.parent
    assert main(["report", str(out)]) == 0
    html = (out / "report.html").read_text()
    for r in load_results(real)["results"]:
        path = picture_path(out, r["agent"], r["name"])
        data = path.read_bytes()
        assert data[:8] == PNG_MAGIC and len(data) > 20_000
        height, width = matplotlib.image.imread(path).shape[:2]
        assert (width, height) == (1500, 540)
        rel = path.relative_to(out).as_posix()
        assert f'<img class="run" loading="lazy" src="{rel}"' in html
    # drawn once: a second report keeps the pictures whose trace did not change
    before = {p: p.stat().st_mtime_ns for p in (out / "pictures").rglob("*.png")}
    assert write_pictures(out, load_results(real)["results"]) == {}
    assert {p: p.stat().st_mtime_ns for p in before} == before


def test_trace_and_marks_of_the_parked_car_collision(real: Path) -> None:
    record = _record(real, "parked", "constant-velocity")
    trace = load_trace(run_folder(real.parent, "constant-velocity", "parked") / TRACE_FILE)
    hit = next(e for e in record["events"] if e["kind"] == "collision")
    marks = event_marks(record)
    assert [(m.kind, m.xy_m) for m in marks] == [
        (e["kind"], tuple(e["xy_m"])) for e in record["events"]
    ]
    assert next(m for m in marks if m.kind == "collision").major
    # the boxes are drawn at the collision: the first tick at or after it
    k = key_tick(trace, marks)
    assert trace.time_s[k] >= hit["time_s"] - 1e-6 and trace.time_s[k - 1] < hit["time_s"]
    assert np.linalg.norm(trace.ego_xy_m[k] - hit["xy_m"]) < 0.5 * trace.ego_length_m + 0.5
    assert trace.gap_m[k] == pytest.approx(0.0, abs=0.3)  # nose on the parked car's rear
    assert trace.leader_speed_mps[k] == pytest.approx(0.0)
    assert np.all(np.diff(trace.gap_m[: k + 1][np.isfinite(trace.gap_m[: k + 1])]) < 0.0)
    parked = np.unique(trace.actor_names[trace.actor_id[trace.actor_parked]])
    assert len(parked) == 1
    # the speed colours span 0 to the fastest of the ego (8 m/s held) and the road's limit
    limit_mps = RoadMap.load(net("two_way_stop_straight")).lanes["main0_0"].speed_limit_mps
    assert trace.ego_speed_mps.max() == pytest.approx(8.0, abs=0.05) and limit_mps > 8.0
    assert speed_range_mps(trace) == (0.0, pytest.approx(limit_mps))
    assert np.all(trace.light_letter == NO_LIGHT)  # a stop sign, no signal on the route
    assert "stop_sign" in trace.stop_line_kind
    assert len(trace.road_polygons()) > 0 and len(trace.route_xy_m) >= 2


def test_unreadable_trace_is_named_on_the_page(real: Path, tmp_path: Path) -> None:
    import shutil

    out = tmp_path / "copy"
    shutil.copytree(real.parent, out)
    broken = run_folder(out, "idm", "stop") / TRACE_FILE
    broken.write_bytes(b"not a trace")
    picture_path(out, "idm", "stop").unlink(missing_ok=True)
    os.utime(broken)
    assert main(["report", str(out)]) == 0
    html = (out / "report.html").read_text()
    assert f"no picture: {broken}: not a readable cosim trace" in html
    assert not picture_path(out, "idm", "stop").exists()


def test_the_signal_ahead_turns_red_before_a_red_light_run(tmp_path: Path) -> None:
    text = f"""
[[scenario]]
name = "red"
net = "{net("signalized_intersection")}"
duration_s = 14.0
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_pos_m = 60.0, depart_speed_mps = 10.0 }}
"""
    trace = build_trace(run_one(text, "constant-velocity", tmp_path).log)
    ahead = trace.light_letter != NO_LIGHT
    assert ahead[0] and not ahead[-1]  # the signal is passed within the run
    crossed = int(np.argmin(ahead))  # first tick with no signal left ahead
    assert trace.light_letter[crossed - 1] in ("r", "u")  # red when the ego crossed
    distance = trace.light_distance_m[:crossed]
    assert np.all(np.diff(distance) < 0.0) and distance[-1] < 10.0 * 0.2 + 1e-6
    assert "tls" in trace.stop_line_kind
