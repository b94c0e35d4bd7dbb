"""An eighth held-out round, on users' policy plugins and the commands that read results: a
reference that names no policy is refused before anything runs (exit 2, one message naming
the file, its line where its code raised, and what is expected, nothing written); what a
policy does to the harness's process while it runs there ends at most its own run; a
results file without records is refused where it would be compared or reported.

The classes: a policy file that is a folder ("file not found"), a FILE.py reference whose
ATTR is missing or no Python name ("unknown agent 'pols.py'"), an import or constructor that
raises (the message named no line); a policy's os.chdir() (with --workers 0 results.json was
written into the policy's folder, and `cosim render` failed on its frames), its os.environ
changes (seen by the next run in the process), its os._exit() (the whole command ended with
status 0 and no record), a thread of its own left running (the finished command never
ended); plans in another frame or unit (the ego's frame, centimetres: driven off the road as
if meant), plans of transposed arrays ("expected (2, 2)"); `cosim report`, `cosim diff` and
`--baseline` on a results file without records (an empty page; "no regression", exit 0).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from test_bad_inputs import cli, refused
from test_bad_inputs_edge import ROAD

from cosim.paths import REPO_ROOT
from cosim.results.results_file import write_results

POLICIES = """
import os
import threading
import time

import numpy as np

from cosim import TICK_S, Trajectory


def ahead(obs, k=10):
    return obs.ego.xy_m + np.stack([np.arange(1.0, k + 1), np.zeros(k)], axis=1)


class Good:
    name = "good"

    def reset(self, context):
        pass

    def act(self, obs):
        return Trajectory(ahead(obs), np.zeros(10), np.full(10, 5.0), dt_s=TICK_S)


class FrontAndStray(Good):
    def act(self, obs):  # the car's front, 2.5 m ahead of its box centre, and one stray cell
        xy = ahead(obs) + [2.5, 0.0]
        xy[0] += [60.0, 0.0]  # as a learned model's arg-max may put one
        return Trajectory(xy, np.zeros(10), np.full(10, 5.0))


class EgoFrame(Good):
    def act(self, obs):
        return Trajectory(ahead(obs) - obs.ego.xy_m, np.zeros(10), np.full(10, 5.0))


class Centimetres(Good):
    def act(self, obs):
        return Trajectory(ahead(obs) * 100.0, np.zeros(10), np.full(10, 5.0))


class Transposed(Good):
    def act(self, obs):
        return Trajectory(ahead(obs).T.copy(), np.zeros(10), np.full(10, 5.0))


class Raises(Good):
    def __init__(self):
        raise RuntimeError("no licence")


class Moves(Good):
    def reset(self, context):
        os.chdir(os.environ["ELSEWHERE"])


class SetsEnv(Good):
    def reset(self, context):
        os.environ["COSIM_HELDOUT8"] = "set by a policy"


class SeesEnv(Good):
    def reset(self, context):
        if "COSIM_HELDOUT8" in os.environ:
            raise RuntimeError("sees the last run's environment")


class ExitsHard(Good):
    def act(self, obs):
        os._exit(0)


class ExitsHardMaking(Good):
    def __init__(self):
        os._exit(0)


class Lingers(Good):
    def reset(self, context):
        threading.Thread(target=time.sleep, args=(600,), name="lingering").start()
"""


def _setup(tmp_path: Path) -> tuple[Path, Path]:
    scenario = tmp_path / "s.toml"
    scenario.write_text(ROAD)
    policies = tmp_path / "pols.py"
    policies.write_text(POLICIES)
    return scenario, policies


def _records(out: Path) -> dict[str, dict]:
    return {r["agent"]: r for r in json.loads((out / "results.json").read_text())["results"]}


# ---- references that name no policy ----------------------------------------------------------


@pytest.mark.parametrize(
    ("agent", "expected"),
    [
        ("folder.py:Good", "folder.py is a folder, expected a Python file (FILE.py:ATTR)"),
        ("pols.py", "pols.py': a policy file is named FILE.py:ATTR, ATTR the name of a class"),
        ("pols.py:1x", "pols.py': a policy file is named FILE.py:ATTR, ATTR the name of a class"),
        ("broken.py:Good", "No module named 'no_such_module_here' (at broken.py:4)"),
        ("pols.py:Raises", "pols.py:Raises failed: RuntimeError: no licence (at pols.py:49)"),
    ],
)
def test_a_reference_that_names_no_policy_says_why_and_where(tmp_path, capsys, agent, expected):
    scenario, _ = _setup(tmp_path)
    (tmp_path / "folder.py").mkdir()
    (tmp_path / "broken.py").write_text("import os\n\nX = 1\nimport no_such_module_here\n")
    out = tmp_path / "out"
    argv = ["run", str(scenario), "--out", str(out), "--workers", "0", "--check"]
    refused([*argv, "--agent", str(tmp_path / agent)], capsys, expected, out)


# ---- what a policy does to the harness's process --------------------------------------------


@pytest.mark.parametrize("command", ["run", "render"])
def test_a_policy_that_changes_the_working_folder_moves_no_output(
    tmp_path, capsys, monkeypatch, command
):
    """With --workers 0 a policy's os.chdir() sent results.json to the policy's folder (the
    run's own folder held no record) and `cosim render` failed writing its frames."""
    scenario, policies = _setup(tmp_path)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.setenv("ELSEWHERE", str(elsewhere))
    monkeypatch.chdir(tmp_path)
    agents = f"{policies}:Moves,{policies}:Good"
    if command == "run":
        argv = ["run", "s.toml", "--out", "out", "--no-report", "--workers", "0", "--agent", agents]
    else:
        argv = ["render", "s.toml", "--only", "road", "--every", "1", "--out", "out"]
        argv += ["--agent", f"{policies}:Moves"]
    code, err = cli(argv, capsys)
    assert code == 0, err
    assert Path.cwd() == tmp_path and not list(elsewhere.iterdir())
    if command == "run":
        assert {r["outcome"] for r in _records(tmp_path / "out").values()} == {"timeout"}
    else:
        assert len(list((tmp_path / "out").glob("road_tick*.png"))) == 6


def test_a_policys_environment_ends_with_its_run(tmp_path, capsys, monkeypatch):
    monkeypatch.delenv("COSIM_HELDOUT8", raising=False)
    scenario, policies = _setup(tmp_path)
    out = tmp_path / "out"
    argv = ["run", str(scenario), "--out", str(out), "--no-report", "--workers", "0"]
    code, err = cli([*argv, "--agent", f"{policies}:SetsEnv,{policies}:SeesEnv"], capsys)
    assert code == 0, err
    assert _records(out)[f"{policies}:SeesEnv"]["outcome"] == "timeout"
    assert "COSIM_HELDOUT8" not in os.environ


def _cosim(tmp_path: Path, *argv: str) -> subprocess.CompletedProcess:
    """`cosim ARGV` as its own process (what it does at its exit is under test), in tmp_path."""
    env = {**os.environ, "PYTHONPATH": str(REPO_ROOT)}
    command = [sys.executable, "-m", "cosim.cli", *argv]
    kept = {"capture_output": True, "text": True, "timeout": 90}
    return subprocess.run(command, cwd=tmp_path, env=env, **kept)


def test_a_policy_that_calls_os_exit_ends_only_its_run(tmp_path):
    """In this process os._exit(0) ended `cosim run --workers 0` with status 0 and no record."""
    scenario, policies = _setup(tmp_path)
    agents = f"{policies}:ExitsHard,{policies}:Good"
    done = _cosim(tmp_path, "run", str(scenario), "--out", "out", "--no-report", "--workers", "0",
                  "--agent", agents)  # fmt: skip
    assert done.returncode == 1, done.stderr
    records = _records(tmp_path / "out")
    error = records[f"{policies}:ExitsHard"]["error"]
    assert "raised in act: SystemExit: os._exit(0) (at pols.py:" in error, error
    assert records[f"{policies}:Good"]["outcome"] == "timeout"
    # made at validation: refused before anything runs
    done = _cosim(tmp_path, "run", str(scenario), "--out", "o2", "--workers", "0",
                  "--agent", f"{policies}:ExitsHardMaking")  # fmt: skip
    assert done.returncode == 2, done.stderr
    assert "ExitsHardMaking failed: SystemExit: os._exit(0) (at pols.py:" in done.stderr
    assert not (tmp_path / "o2").exists()


def test_a_thread_a_policy_left_running_does_not_hold_the_command(tmp_path):
    """The finished `cosim run --workers 0` waited for the policy's thread (10 minutes)."""
    scenario, policies = _setup(tmp_path)
    agents = f"{policies}:Lingers,{policies}:Good"
    done = _cosim(tmp_path, "run", str(scenario), "--out", "out", "--no-report", "--workers", "0",
                  "--agent", agents)  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "1 thread(s) started by the policy still running (lingering)" in done.stderr
    assert len(_records(tmp_path / "out")) == 2


# ---- plans the harness cannot mean --------------------------------------------------------


@pytest.mark.parametrize(
    ("attr", "reason"),
    [
        ("EgoFrame", "waypoint 0 (0.2 s ahead) lies 501.3 m from the ego at (500.0, 48.4)"),
        ("Centimetres", "waypoint 0 (0.2 s ahead) lies 4.983e+04 m from the ego at (500.0, 48.4)"),
        ("Transposed", "xy_m has shape (2, 10), expected (K, 2)"),
    ],
)
def test_a_plan_in_another_frame_or_layout_ends_only_its_run(tmp_path, capsys, attr, reason):
    """Ego-frame or centimetre waypoints were driven (off the road) as if the policy meant them."""
    scenario, policies = _setup(tmp_path)
    scenario.write_text(ROAD.replace("depart_pos_m = 10.0", "depart_pos_m = 500.0"))
    agent, front = f"{policies}:{attr}", f"{policies}:FrontAndStray"
    out = tmp_path / "out"
    argv = ["run", str(scenario), "--out", str(out), "--no-report", "--workers", "0"]
    code, err = cli([*argv, "--agent", f"{agent},{front}"], capsys)
    assert code == 1, err
    records = _records(out)
    error = records[agent]["error"]
    assert records[agent]["outcome"] == "error"
    assert f"agent '{agent}' returned a bad trajectory: {reason}" in error, error
    assert "guard.py" not in error  # the harness's line that found it says nothing of the policy
    assert records[front]["outcome"] != "error"  # a plan of another point, one stray: driven


# ---- results files without records ---------------------------------------------------------


@pytest.mark.parametrize("command", ["report", "diff", "run --baseline"])
def test_a_results_file_without_records_is_refused(tmp_path, capsys, command):
    empty = tmp_path / "empty"
    write_results(empty, [], {"scenario_file": "s.toml"})
    scenario, _ = _setup(tmp_path)
    if command == "report":
        argv, expected = ["report", str(empty)], "nothing to report"
    elif command == "diff":
        other = tmp_path / "other.json"
        other.write_text((empty / "results.json").read_text())
        argv, expected = ["diff", str(empty / "results.json"), str(other)], "nothing to compare"
    else:
        argv = ["run", str(scenario), "--out", str(tmp_path / "out"), "--check"]
        argv, expected = [*argv, "--baseline", str(empty / "results.json")], "nothing to compare"
    err = refused(argv, capsys, "results.json: holds no records (a run stopped before its first")
    assert expected in err
    assert not (empty / "report.html").exists() and not (tmp_path / "out").exists()
