"""A third held-out round, on users' policies: what a policy hands back or does mid-run ends
only its own run, as an `error` record naming the agent and what it did wrong, while the other
agent's run is kept (exit 1); what can be seen of a policy before the run (its drives_itself)
and a command line asking for what it cannot give are refused first (exit 2, one message
naming the option or the agent and what is expected, nothing written).

The classes: plans whose arrays are lists or generators (they were "without waypoints"), of
ndarray subclasses whose own code raises (the record named no agent), of 10^5 waypoints or more
(10^7 stalled a 5-tick run for a minute); a policy writing into its observation (it moved the
harness's own ego: `off_road`); a drives_itself that is not a bool (the string "no" made SUMO
drive) or whose property raises; --variation-timeout with --workers 0 (silently ignored: a
policy sleeping 60 s ran 60 s).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from test_bad_inputs import cli, refused
from test_bad_inputs_edge import ROAD

POLICIES = """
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


class Lists(Good):
    def act(self, obs):
        return Trajectory(ahead(obs).tolist(), np.zeros(10), np.full(10, 5.0))


class Generator(Good):
    def act(self, obs):
        return Trajectory((p for p in ahead(obs)), np.zeros(10), np.full(10, 5.0))


class Unsized(np.ndarray):
    def __len__(self):
        raise ValueError("no length today")


class UnsizedArray(Good):
    def act(self, obs):
        return Trajectory(ahead(obs).view(Unsized), np.zeros(10), np.full(10, 5.0))


class TooMany(Good):
    def act(self, obs):
        k = 100_000
        return Trajectory(ahead(obs, k), np.zeros(k), np.full(k, 5.0))


class TinySteps(Good):
    def act(self, obs):
        return Trajectory(ahead(obs), np.zeros(10), np.full(10, 5.0), dt_s=1e-300)


class Warp(Good):
    def act(self, obs):
        return Trajectory(ahead(obs), np.zeros(10), np.full(10, 1e200))


class WritesItsObservation(Good):
    def act(self, obs):
        obs.ego.xy_m[:] = 0.0  # the harness's own ego, were it not read-only
        return super().act(obs)


class WritesTheActors(Good):
    def act(self, obs):
        obs.snapshot.actors.speed_mps[:] = 0.0  # what the judge computes collisions on
        return super().act(obs)


class WritesTheBoxes(Good):
    def act(self, obs):
        obs.snapshot.actors.boxes_table[:] = 0.0  # the table the raster draws from
        return super().act(obs)


class WritesTheLights(Good):
    def act(self, obs):
        obs.snapshot.lights.states["any"] = "G"  # the letters the red-light rule reads
        return super().act(obs)


class WritesItsHistory(Good):
    def act(self, obs):
        obs.history.ego.xy_m[0] = 0.0  # the pose the next frame's trail is drawn from
        return super().act(obs)


class DrivesNo(Good):
    drives_itself = "no"


class DrivesRaises(Good):
    @property
    def drives_itself(self):
        raise RuntimeError("not decided")


class Sleeps(Good):
    def act(self, obs):
        import time

        time.sleep(60)
"""


def _setup(tmp_path: Path) -> tuple[Path, Path]:
    scenario = tmp_path / "s.toml"
    scenario.write_text(ROAD)
    policies = tmp_path / "pol.py"
    policies.write_text(POLICIES)
    return scenario, policies


def _argv(scenario: Path, tmp_path: Path, agents: str, *extra: str) -> list[str]:
    out = str(tmp_path / "out")
    return ["run", str(scenario), "--out", out, "--no-report", "--agent", agents, *extra]


@pytest.mark.parametrize(
    ("attr", "reason"),
    [
        ("Lists", "returned a bad trajectory: xy_m is a list, expected a numpy array of shape"),
        (
            "Generator",
            "returned a bad trajectory: xy_m is a generator, expected a numpy array",
        ),
        ("UnsizedArray", "returned a trajectory that cannot be read: ValueError: no length today"),
        ("TooMany", "returned a trajectory of 100000 waypoints, expected at most 10000"),
        ("WritesItsObservation", "raised in act: ValueError: assignment destination is read-only"),
        ("WritesTheActors", "raised in act: ValueError: assignment destination is read-only"),
        ("WritesTheBoxes", "raised in act: ValueError: assignment destination is read-only"),
        (
            "WritesTheLights",
            "raised in act: TypeError: 'mappingproxy' object does not support item assignment",
        ),
        ("WritesItsHistory", "raised in act: ValueError: assignment destination is read-only"),
        ("TinySteps", "returned a bad trajectory: dt_s is 1e-300 s, expected 0.01 to 10 s"),
        ("Warp", "returned a bad trajectory: a speed of 1e+200 m/s, expected at most 100 m/s"),
    ],
)
def test_a_plan_the_harness_cannot_drive_ends_only_its_run(tmp_path, capsys, attr, reason):
    scenario, policies = _setup(tmp_path)
    agent, good = f"{policies}:{attr}", f"{policies}:Good"
    code, err = cli(_argv(scenario, tmp_path, f"{agent},{good}", "--workers", "0"), capsys)
    assert code == 1, err
    assert "Traceback" not in err
    results = json.loads((tmp_path / "out" / "results.json").read_text())["results"]
    records = {r["agent"]: r for r in results}
    assert records[agent]["outcome"] == "error"
    assert f"agent '{agent}' {reason}" in records[agent]["error"], records[agent]["error"]
    assert records[good]["outcome"] != "error"


@pytest.mark.parametrize(
    ("attr", "expected"),
    [
        ("DrivesNo", "DrivesNo: its drives_itself is 'no', expected True or False"),
        (
            "DrivesRaises",
            "DrivesRaises: reading its drives_itself raised RuntimeError: not decided",
        ),
    ],
)
def test_a_drives_itself_that_is_no_bool_is_refused_first(tmp_path, capsys, attr, expected):
    scenario, policies = _setup(tmp_path)
    argv = _argv(scenario, tmp_path, f"{policies}:{attr}", "--workers", "0")
    refused(argv, capsys, expected, out=tmp_path / "out")


def test_a_variation_timeout_in_this_process_is_refused(tmp_path, capsys):
    """With --workers 0 a hanging policy cannot be stopped: the limit was silently ignored."""
    scenario, policies = _setup(tmp_path)
    argv = _argv(scenario, tmp_path, f"{policies}:Sleeps", "--workers", "0")
    err = refused([*argv, "--variation-timeout", "3"], capsys, "--variation-timeout 3: needs ")
    assert "worker processes (--workers 1 or more)" in err
    assert not (tmp_path / "out").exists()


def test_the_world_state_is_read_only_from_construction_and_still_pickles():
    """The policy is shown the harness's own objects (no per-tick copies): their arrays and
    the light letters cannot be written, while a snapshot still crosses to a worker process."""
    import copy
    import pickle

    import numpy as np

    from cosim.world.state import Actors, EgoState, LightStates

    xy = np.array([[1.0, 2.0]])
    actors = Actors(
        np.array(["a"], dtype=object), np.array([1], np.int8), xy, np.zeros(1), np.ones(1),
        np.full(1, 4.5), np.full(1, 1.8), np.zeros(1, bool),
    )  # fmt: skip
    assert not xy.flags.writeable and not actors.boxes_table.flags.writeable
    assert not EgoState(np.zeros(2), 0.0, 1.0).xy_m.flags.writeable
    given = {"j": "Gr"}
    lights = LightStates(given)
    given["j"] = "rr"  # the caller's dict is not the snapshot's
    assert lights.letter("j", 0) == "G"
    for clone in (pickle.loads(pickle.dumps(lights)), copy.deepcopy(lights)):
        assert clone == lights and clone.letter("j", 1) == "r"
    with pytest.raises(TypeError):
        lights.states["j"] = "GG"  # type: ignore[index]
