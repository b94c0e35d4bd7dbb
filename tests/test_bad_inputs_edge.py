"""Edge cases of bad input: each refused before anything runs (exit 2, one message naming the
file, the line or key and what is expected, no traceback, nothing written), or, where it can
only show at run time, ending its own run as an `error` record while the other runs go on.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import net
from test_bad_inputs import cli, refused

ROAD = f"""
[[scenario]]
name = "road"
net = "{net("straight_road")}"
ego = {{ edges = ["road"], depart_pos_m = 10.0, depart_speed_mps = 8.0 }}
duration_s = 1.0
"""

# A user's policies that leave by the way a script leaves: sys.exit() in their own code.
EXITING_POLICIES = """
import sys

from cosim.policy.agents.idm import IdmAgent


class ExitsInAct(IdmAgent):
    name = "exits-in-act"

    def act(self, obs):
        sys.exit(3)


class ExitsInReset(IdmAgent):
    name = "exits-in-reset"

    def reset(self, context):
        raise SystemExit("no licence")


class ExitsReadingItsLaw(IdmAgent):
    name = "exits-reading-its-law"

    @property
    def lateral_law(self):
        sys.exit(4)
"""


def _records(out: Path) -> dict[str, dict]:
    return {r["agent"]: r for r in json.loads((out / "results.json").read_text())["results"]}


@pytest.mark.parametrize(
    ("attr", "reason"),
    [
        ("ExitsInAct", "raised in act: SystemExit: 3"),
        ("ExitsInReset", "raised in reset: SystemExit: no licence"),
        ("ExitsReadingItsLaw", "raised reading lateral_law: SystemExit: 4"),
    ],
)
def test_a_policy_that_exits_at_run_time_ends_only_its_own_run(tmp_path, capsys, attr, reason):
    """In this process (--workers 0) a policy's sys.exit() would end the whole suite with
    nothing written: it is the policy's error, and the next agent's run is kept."""
    policies = tmp_path / "exiting.py"
    policies.write_text(EXITING_POLICIES)
    scenario = tmp_path / "s.toml"
    scenario.write_text(ROAD)
    out = tmp_path / "out"
    agent = f"{policies}:{attr}"
    argv = ["run", str(scenario), "--out", str(out), "--no-report", "--workers", "0"]
    code, err = cli([*argv, "--agent", f"{agent},idm"], capsys)
    assert code == 1, err  # the suite ran to its end
    records = _records(out)
    assert records[agent]["outcome"] == "error"
    assert f"agent '{agent}' {reason}" in records[agent]["error"], records[agent]["error"]
    assert records["idm"]["outcome"] != "error"


@pytest.mark.parametrize(
    ("junit", "expected"),
    [
        ("out", "names a folder the run makes"),
        ("out/runs", "names a folder the run makes"),
        ("out/records/idm", "names a folder the run makes"),
        ("out/results.json/junit.xml", "results.json is a file the run writes, not a folder"),
        ("out/runs/idm/road/junit.xml", "inside the run folder "),
    ],
)
def test_a_junit_file_in_the_place_of_the_runs_own_tree(tmp_path, capsys, junit, expected):
    """The JUnit file is written after every run: where the run has made a folder in its place
    (or a file where its folder goes) it failed with a traceback, the runs done."""
    scenario = tmp_path / "s.toml"
    scenario.write_text(ROAD)
    out = tmp_path / "out"
    argv = ["run", str(scenario), "--out", str(out), "--workers", "0", "--agent", "idm"]
    refused([*argv, "--junit", str(tmp_path / junit)], capsys, expected, out)
