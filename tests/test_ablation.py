"""`cosim ablation DIR` on a hand-written results folder with known outcome counts."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import pytest

from cosim.cli import main
from cosim.results.report.model_ablation import PAPER_PERCENT, build_table, column_labels
from cosim.results.results_file import write_results


def _weights(folder: Path, stem: str, preset: str) -> str:
    """A weights path with its sidecar naming the preset (the .pt itself is never read)."""
    (folder / f"{stem}.pt").write_bytes(b"")
    (folder / f"{stem}.json").write_text(json.dumps({"loss": {"name": preset}}))
    return f"chauffeurnet:{folder / f'{stem}.pt'}"


def _records(agent: str, scenario: str, outcomes: dict[str, int]) -> list[dict[str, Any]]:
    family = scenario.removesuffix("_present").removesuffix("_removed")
    out = []
    for outcome, n in outcomes.items():
        for _ in range(n):
            i = len(out)
            out.append(
                {
                    "name": f"{scenario}__{outcome}_{i}",
                    "scenario": scenario,
                    "family": family,
                    "agent": agent,
                    "outcome": outcome,
                    "expectations_met": True,
                    "metrics": {},
                    "events": [],
                }
            )
    return out


@pytest.fixture
def folder(tmp_path: Path) -> tuple[Path, str, str]:
    m0 = _weights(tmp_path, "first", "M0")
    m4 = _weights(tmp_path, "final", "M4")
    records = [
        *_records(m0, "nudge_parked_car", {"passes": 1, "collides": 2, "stuck": 1}),
        *_records(m4, "nudge_parked_car", {"passes": 4, "off_road": 1}),
        *_records("idm", "nudge_parked_car", {"passes": 2}),
        *_records(m0, "recover_perturbation", {"stuck": 2}),
        *_records(m4, "recover_perturbation", {"recovers": 2}),
        *_records(m4, "slow_car", {"slows_down": 3, "collides": 1}),
        *_records(m4, "ablation_stop_sign_present", {"passes": 2}),
        *_records(m4, "ablation_stop_sign_removed", {"ran_stop_sign": 1, "passes": 1}),
        *_records("idm", "stop_sign", {"passes": 1}),  # no ablation family: left out
    ]
    out = tmp_path / "run"
    write_results(out, records, {"scenario_file": "s.toml"})
    return out, m0, m4


def test_table_holds_the_exact_percentages_and_the_paper_numbers(folder) -> None:
    out, m0, m4 = folder
    records = json.loads((out / "results.json").read_text())["results"]
    table = build_table(records)
    assert table.columns == ("M0", "M4", "idm")
    assert table.families == ("nudge_parked_car", "recover_perturbation", "slow_car")
    nudge_m0 = table.cells[("nudge_parked_car", "M0")]
    assert nudge_m0.percent == {"passes": 25.0, "collides": 50.0, "stuck": 25.0, "other": 0.0}
    assert nudge_m0.paper == {"passes": 20, "collides": 50, "stuck": 30}
    assert nudge_m0.diff_points() == {"passes": 5.0, "collides": 0.0, "stuck": -5.0, "other": 0.0}
    nudge_m4 = table.cells[("nudge_parked_car", "M4")]
    assert nudge_m4.counts == {"passes": 4, "collides": 0, "stuck": 0, "other": 1}
    assert nudge_m4.percent["passes"] == 80.0 and nudge_m4.percent["other"] == 20.0
    assert nudge_m4.diff_points()["passes"] == -10.0
    assert nudge_m4.other == {"off_road": 1} and nudge_m0.other == {}
    assert table.cells[("nudge_parked_car", "idm")].paper is None  # no paper column for idm
    assert table.cells[("recover_perturbation", "M0")].percent["stuck"] == 100.0
    assert table.cells[("recover_perturbation", "M4")].percent["recovers"] == 100.0
    slow = table.cells[("slow_car", "M4")]
    assert (slow.percent["slows_down"], slow.percent["collides"]) == (75.0, 25.0)
    assert slow.diff_points()["slows_down"] == 75.0 - 85.0
    assert ("slow_car", "M0") not in table.cells
    assert table.input_ablation == {
        ("ablation_stop_sign", "present", "M4"): {"passes": 2},
        ("ablation_stop_sign", "removed", "M4"): {"passes": 1, "ran_stop_sign": 1},
    }


def test_command_writes_the_figure_and_a_page_with_ours_beside_the_paper(folder, capsys) -> None:
    out, _, _ = folder
    assert main(["ablation", str(out)]) == 0
    png = (out / "ablation.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    html = (out / "ablation.html").read_text()
    assert "ablation.html" in capsys.readouterr().out
    # every column by its preset, never by weights path
    assert re.search(r"<th>M0</th><th>M4</th><th>idm</th>", html)
    assert "first.pt" not in html and "final.pt" not in html
    # our share, the paper's and the points between, for M4 nudging (80 % against 90 %)
    assert "80% (4/5)<br><small>paper 90%, -10 pts</small>" in html
    assert "25% (1/4)<br><small>paper 20%, +5 pts</small>" in html  # M0 passes
    assert "paper 100%" in html  # M4 recovers
    # 20 points or more off the paper's is flagged (M4 collides with the slow car: 25 % vs 5 %)
    assert '<td class="num differs">25% (1/4)<br><small>paper 5%, +20 pts</small>' in html
    assert '<td class="num">80% (4/5)' in html  # -10 points: not flagged
    assert "20% (1/5)<br><small>off_road 1</small>" in html  # M4's off-road run, as 'Other'
    assert "<td>ablation_stop_sign</td><td>removed</td><td>passes 1, ran_stop_sign 1</td>" in html
    for model, numbers in PAPER_PERCENT["nudge_parked_car"].items():
        if model in ("M0", "M4"):
            assert f"paper {numbers[0]:.0f}%" in html


def test_shared_presets_are_told_apart_by_file(tmp_path: Path) -> None:
    a, b = _weights(tmp_path, "a", "M4"), _weights(tmp_path, "b", "M4")
    missing = f"chauffeurnet:{tmp_path / 'gone.pt'}"
    labels = column_labels([a, b, missing, "idm"])
    assert labels == {a: "M4 (a.pt)", b: "M4 (b.pt)", missing: "chauffeurnet:gone.pt", "idm": "idm"}


def test_bad_folders_are_refused_with_exit_2_naming_the_file(tmp_path: Path, capsys) -> None:
    assert main(["ablation", str(tmp_path / "nowhere")]) == 2
    assert "no such run folder" in capsys.readouterr().err
    empty = tmp_path / "empty"
    empty.mkdir()
    assert main(["ablation", str(empty)]) == 2
    assert f"{empty / 'results.json'}: cannot read results file" in capsys.readouterr().err
    (empty / "results.json").write_text('{"schema": "other"}')
    assert main(["ablation", str(empty)]) == 2
    assert "not a cosim results file" in capsys.readouterr().err
    write_results(empty, _records("idm", "stop_sign", {"passes": 1}), {})
    assert main(["ablation", str(empty)]) == 2
    err = capsys.readouterr().err
    assert f"{empty / 'results.json'}: no records of the ablation families" in err
    assert "found stop_sign" in err
    assert not (empty / "ablation.html").exists() and not (empty / "ablation.png").exists()


def test_input_ablation_alone_makes_a_page(tmp_path: Path) -> None:
    records = [
        *_records("idm", "ablation_vehicles_present", {"passes": 2}),
        *_records("idm", "ablation_vehicles_removed", {"collides": 2}),
    ]
    write_results(tmp_path, records, {})
    assert main(["ablation", str(tmp_path)]) == 0
    html = (tmp_path / "ablation.html").read_text()
    assert "<td>ablation_vehicles</td><td>present</td><td>passes 2</td>" in html
    assert "<td>ablation_vehicles</td><td>removed</td><td>collides 2</td>" in html
    assert (tmp_path / "ablation.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
