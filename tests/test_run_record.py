"""The declared shape of a run record (cosim.results.record.RunRecord) against the records a
real suite writes, so the declaration the report, JUnit and regression are typed with cannot
drift from what jobs return."""

from __future__ import annotations

import json
import typing
from pathlib import Path

import pytest
from conftest import net, variations_from

from cosim.policy.agents import AgentSpec
from cosim.results.record import RunRecord, SumoRecord
from cosim.suite.execute import Job, error_record

ORIGIN = {dict: dict, list: list, str: str, bool: bool, int: int, float: (int, float)}


def _check(record: dict, declared: type) -> None:
    hints = typing.get_type_hints(declared)
    assert set(record) <= set(hints), f"undeclared keys: {sorted(set(record) - set(hints))}"
    missing = declared.__required_keys__ - set(record)
    assert not missing, f"required keys missing: {sorted(missing)}"
    for key, value in record.items():
        hint = hints[key]
        if typing.get_origin(hint) is typing.NotRequired:
            (hint,) = typing.get_args(hint)
        if hint is SumoRecord:
            _check(value, SumoRecord)
            continue
        kind = typing.get_origin(hint) or hint
        assert isinstance(value, ORIGIN[kind]), f"{key}: {value!r} is not {hint}"


def test_a_real_suites_records_have_the_declared_shape(real_suite: Path) -> None:
    records = json.loads(real_suite.read_text())["results"]
    assert len(records) >= 4
    for record in records:
        _check(record, RunRecord)
    # a finished run carries every part of a run
    assert {"sumo", "traffic", "ended_by", "harness_outcome", "lateral_law"} <= set(records[0])


def test_an_error_record_has_the_declared_shape(tmp_path: Path) -> None:
    scenario = f"""
[[scenario]]
name = "any"
net = "{net("straight_road")}"
ego = {{ edges = ["road"] }}
"""
    (variation,) = variations_from(scenario, tmp_path)
    record = error_record(Job(variation, AgentSpec("idm"), tmp_path), "ValueError: x", 0.5)
    _check(record, RunRecord)
    assert record["outcome"] == "error" and record["error"] == "ValueError: x"
    with pytest.raises(AssertionError, match="undeclared"):
        _check({**record, "surprise": 1}, RunRecord)
