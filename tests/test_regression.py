"""Baseline comparison on a real results.json (real libsumo runs) and doctored copies of it."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import pytest

from cosim.cli import main
from cosim.results.finish import check_baseline, finish_run
from cosim.results.regression import compare_records, load_checked
from cosim.results.results_file import load_results
from cosim.scenario.tomlschema import ConfigError


@pytest.fixture
def real(real_suite: Path) -> Path:
    return real_suite


def _record(doc: dict[str, Any], name: str, agent: str) -> dict[str, Any]:
    return next(r for r in doc["results"] if r["name"] == name and r["agent"] == agent)


def _write(doc: dict[str, Any], path: Path) -> Path:
    path.write_text(json.dumps(doc))
    return path


def test_real_run_has_the_outcomes_the_doctoring_relies_on(real: Path) -> None:
    doc = load_results(real)
    assert _record(doc, "parked", "constant-velocity")["outcome"] == "collides"
    assert _record(doc, "stop", "constant-velocity")["outcome"] == "ran_stop_sign"
    assert _record(doc, "parked", "idm")["outcome"] == "timeout"
    assert _record(doc, "parked", "idm")["metrics"]["progress_m"] > 10.0


def test_identical_runs_compare_clean_and_exit_0(real: Path, capsys) -> None:
    doc = load_results(real)
    cmp = compare_records(doc["results"], doc["results"])
    assert (cmp.changes, cmp.new, cmp.missing, cmp.matched) == ((), (), (), 4)
    assert main(["diff", str(real), str(real)]) == 0
    assert "no regression" in capsys.readouterr().out


def _outcome_was_passes(doc: dict[str, Any]) -> None:
    r = _record(doc, "parked", "idm")
    r["outcome"] = "passes"


def _progress_was_higher(doc: dict[str, Any]) -> None:
    r = _record(doc, "parked", "idm")
    r["metrics"]["progress_m"] += 20.0  # far beyond the 2 m / 5 % tolerance


def _variation_went_missing(doc: dict[str, Any]) -> None:
    doc["results"].append(dict(_record(doc, "stop", "idm"), name="stop_curved"))


@pytest.mark.parametrize(
    ("doctor", "what"),
    [
        (_outcome_was_passes, "outcome"),
        (_progress_was_higher, "progress_m"),
        (_variation_went_missing, None),
    ],
)
def test_each_worsening_is_a_regression_and_exits_1(
    real: Path, tmp_path: Path, capsys, doctor, what: str | None
) -> None:
    baseline = load_results(real)
    doctor(baseline)
    cmp = compare_records(baseline["results"], load_results(real)["results"])
    assert cmp.regressed
    if what is None:
        assert cmp.missing == (("stop_curved", "idm"),)
        assert not cmp.regressions
    else:
        assert [(c.key, c.what) for c in cmp.regressions] == [(("parked", "idm"), what)]
    assert main(["diff", str(_write(baseline, tmp_path / "old.json")), str(real)]) == 1
    out = capsys.readouterr().out
    assert "REGRESSED" in out
    assert ("stop_curved" if what is None else what) in out


def test_all_worsenings_together_via_finish_run(real: Path, tmp_path: Path, capsys) -> None:
    baseline = load_results(real)
    for doctor in (_outcome_was_passes, _progress_was_higher, _variation_went_missing):
        doctor(baseline)
    old = _write(baseline, tmp_path / "old.json")
    records = load_results(real)["results"]
    out_dir = tmp_path / "run"
    assert finish_run(out_dir, records, old, None, report=False) == 1
    assert finish_run(out_dir, records, real, None, report=False) == 0
    text = capsys.readouterr().out
    assert "got worse" in text and "missing from this run" in text


def test_improvements_are_reported_as_better_and_exit_0(real: Path, tmp_path: Path, capsys) -> None:
    baseline = load_results(real)
    _record(baseline, "parked", "constant-velocity")["metrics"]["collisions"] = 3.0
    _record(baseline, "stop", "idm")["expectations_met"] = False
    cmp = compare_records(baseline["results"], load_results(real)["results"])
    assert not cmp.regressed
    got_better = {(c.key, c.what) for c in cmp.improvements}
    assert got_better == {
        (("parked", "constant-velocity"), "collisions"),
        (("stop", "idm"), "expectations"),
    }
    assert main(["diff", str(_write(baseline, tmp_path / "old.json")), str(real)]) == 0
    assert "got better" in capsys.readouterr().out


def test_outcome_worsening_from_expected_to_unexpected(real: Path) -> None:
    """The baseline's parked@constant-velocity met its expectations with 'timeout'; now it
    collides: expectations and outcome are both worse, and so is the collision count."""
    baseline = load_results(real)
    r = _record(baseline, "parked", "constant-velocity")
    r.update(outcome="timeout", expectations_met=True, expectation_failures=[])
    r["metrics"]["collisions"] = 0.0
    cmp = compare_records(baseline["results"], load_results(real)["results"])
    assert {c.what for c in cmp.regressions} == {"expectations", "outcome", "collisions"}


def test_changes_within_tolerance_and_new_variations_do_not_regress(real: Path) -> None:
    current = load_results(real)
    baseline = copy.deepcopy(current)
    _record(baseline, "parked", "idm")["metrics"]["progress_m"] -= 0.5
    baseline["results"] = [r for r in baseline["results"] if r["name"] != "stop"]
    cmp = compare_records(baseline["results"], current["results"])
    assert cmp.changes == ()
    assert cmp.new == (("stop", "constant-velocity"), ("stop", "idm"))
    assert not cmp.regressed


@pytest.mark.parametrize(
    ("text", "complaint"),
    [
        ("{not json", "not valid JSON"),
        ('{"schema": "something/else", "results": []}', "not a cosim results file"),
        ('{"schema": "cosim.results/1", "results": {}}', "must be a list"),
        ('{"schema": "cosim.results/1", "results": [{"name": "x"}]}', "lacks agent, outcome"),
    ],
)
def test_bad_files_are_one_error_naming_the_file_exit_2(
    real: Path, tmp_path: Path, capsys, text: str, complaint: str
) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text(text)
    with pytest.raises(ConfigError, match=complaint):
        load_checked(bad)
    with pytest.raises(ConfigError, match="bad.json"):
        check_baseline(bad)
    assert main(["diff", str(real), str(bad)]) == 2
    err = capsys.readouterr().err
    assert str(bad) in err and complaint in err
    assert err.count("\n") == 1


def test_results_text_reads_back_as_the_document() -> None:
    import json

    from cosim.results.results_file import document_text, results_document

    records = [
        {"name": "b", "agent": "idm", "outcome": "stuck", "expectations_met": False, "m": [1.5]},
        {"name": "a", "agent": "cv", "outcome": "passes", "expectations_met": True, "m": {}},
    ]
    for recs in (records, []):
        doc = results_document(recs, {"scenario_file": "s.toml", "seed_override": None})
        text = document_text(doc)
        assert json.loads(text) == doc and text.endswith("}\n")
    assert text.count("\n") > 5  # the header stays readable, indented
