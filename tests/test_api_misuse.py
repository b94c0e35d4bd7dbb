"""Misuse of the Gymnasium env and the results commands on unusual results: each is refused
with an error naming what is expected, or handled, never a wrong episode or a broken file
(real libsumo runs)."""

from __future__ import annotations

import copy
import pickle
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from conftest import net

gymnasium = pytest.importorskip("gymnasium")  # the optional `gym` extra

from cosim.cli import main  # noqa: E402
from cosim.gym import CosimEnv  # noqa: E402
from cosim.loop.simulation import Simulation  # noqa: E402
from cosim.policy.api import Trajectory  # noqa: E402
from cosim.raster.config import RasterConfig  # noqa: E402
from cosim.results.report.pictures import picture_path  # noqa: E402
from cosim.results.results_file import load_results  # noqa: E402
from cosim.scenario.tomlschema import ConfigError  # noqa: E402
from cosim.scenario.variations import load_scenarios  # noqa: E402
from cosim.suite.execute import run_folder  # noqa: E402

SMALL = RasterConfig(width_px=96, height_px=96, m_per_px=0.5, ego_px=(48.0, 77.0))

ROAD = f"""
[[scenario]]
name = "road"
net = "{net("straight_road")}"
duration_s = 2.0
ego = {{ edges = ["road"], depart_pos_m = 10.0, depart_speed_mps = 10.0 }}
"""

# A policy that drives as idm, or raises (with a message of control characters and a lone
# surrogate, as one about an undecodable file name has) when COSIM_TEST_BOOM is set.
FLIP = """
import os

from cosim.policy.agents.idm import IdmAgent


class Flip(IdmAgent):
    name = "flip"

    def reset(self, context):
        if os.environ.get("COSIM_TEST_BOOM_AT_RESET"):
            raise RuntimeError("no reset today")
        return super().reset(context)

    def act(self, obs):
        if os.environ.get("COSIM_TEST_BOOM"):
            raise RuntimeError("\\x1b[31mred\\x1b[0m \\udcff name")
        return super().act(obs)
"""


def ahead(n: int = 10) -> np.ndarray:
    return np.stack([2.0 * np.arange(1, n + 1), np.zeros(n)], axis=1).astype(np.float32)


@pytest.fixture
def env_for(write_toml):
    made: list[CosimEnv] = []

    def make(text: str = ROAD, **kwargs) -> CosimEnv:
        env = CosimEnv(write_toml(text, f"s{len(made)}.toml"), 0, raster=SMALL, **kwargs)
        made.append(env)
        return env

    yield make
    for env in made:
        env.close()


# ------------------------------------------------------------------ the Gymnasium env
def test_actions_of_another_shape_type_or_not_finite_are_refused(env_for) -> None:
    env = env_for()
    env.reset(seed=1)
    bad = ahead()
    bad[3, 0] = np.nan
    refused = {
        r"expected shape \(10, 2\)": [ahead(5), ahead().reshape(-1)],  # not reshaped into others
        "expected numbers": ["ahead", None],
        r"action\[3, 0\] is nan": [bad],
    }
    for message, actions in refused.items():
        for action in actions:
            with pytest.raises(ValueError, match=message):
                env.step(action)
    assert env.sim.tick == 0  # nothing was driven
    assert env.step(ahead().astype(int).tolist())[4]["tick"] == 1  # integers in a list: fine


def test_an_action_outside_the_space_is_refused_not_driven(env_for) -> None:
    env = env_for(action="controls")
    env.reset()
    with pytest.raises(ValueError, match=r"action\[0\] = 100 is outside .*ClipAction"):
        env.step(np.array([100.0, 0.0]))
    far = ahead()
    far[9, 0] = 500.0
    trajectory = env_for()
    trajectory.reset()
    with pytest.raises(ValueError, match=r"action\[9, 0\] = 500 is outside the action space"):
        trajectory.step(far)
    # the limits themselves, in float64, are inside the space (its bounds are float32)
    env.reset()
    limit = env.vehicle.max_steer_rad
    assert env.step(np.array([env.vehicle.max_accel_mps2, limit]))[4]["tick"] == 1


def test_reset_refuses_options_and_seeds_sumo_cannot_take_changing_nothing(env_for) -> None:
    env = env_for()
    env.reset(seed=3)
    state = env.np_random.bit_generator.state
    for seed in (-1, 2**40):
        with pytest.raises(ValueError, match=r"SUMO takes seeds 0\.\.2147483647"):
            env.reset(seed=seed)
    assert env.np_random.bit_generator.state == state  # the refused seed seeded nothing
    with pytest.raises(ValueError, match="options {'foo': 1}: CosimEnv.reset takes none"):
        env.reset(options={"foo": 1})
    assert env.step(ahead())[4]["tick"] == 1  # the episode before goes on
    assert env.reset(options={})[1]["tick"] == 0


def test_each_way_of_having_no_episode_is_named(env_for) -> None:
    a, b = env_for(), env_for()
    with pytest.raises(RuntimeError, match="no episode has started: reset"):
        a.step(ahead())
    a.reset()
    b.reset()
    with pytest.raises(RuntimeError, match="another CosimEnv's reset ended this env's episode"):
        a.step(ahead())
    a.close()
    a.close()
    with pytest.raises(RuntimeError, match="the env was closed: reset"):
        a.step(ahead())
    assert b.step(ahead())[4]["tick"] == 1  # closing the other left this one running


def test_a_simulation_started_beside_the_env_is_neither_driven_nor_closed_by_it(
    env_for, tmp_path: Path
) -> None:
    env = env_for()
    env.reset()
    scenarios = tmp_path / "other.toml"
    scenarios.write_text(ROAD)
    other = Simulation(load_scenarios(scenarios)[0], tmp_path / "other")
    other.start()
    other.observe()
    try:
        with pytest.raises(RuntimeError, match="another SUMO simulation started in this process"):
            env.step(ahead() * 3)
        assert np.allclose(other.session.read_ego_from_sumo().xy_m, [10.0, 48.4])  # not moved
        env.close()  # it must not close the other's simulation
        other.propagate(_straight(other))
        other.observe()
        assert other.tick == 1
    finally:
        other.close()


def _straight(sim: Simulation) -> Trajectory:
    xy = np.asarray(sim.ego.xy_m) + np.stack([2.0 * np.arange(1, 11), np.zeros(10)], axis=1)
    return Trajectory(xy, np.zeros(10), np.full(10, 10.0), 0.2)


def test_a_bad_scenario_is_a_config_error_naming_the_file(write_toml) -> None:
    beyond = write_toml(ROAD.replace("depart_pos_m = 10.0", "depart_pos_m = 5000.0"), "far.toml")
    with pytest.raises(ConfigError, match=rf"{beyond}: scenario 'road': ego.depart_pos_m"):
        CosimEnv(beyond)  # it ran an episode that began past the route's end
    unknown = write_toml(ROAD.replace('["road"]', '["nosuch"]'), "edge.toml")
    with pytest.raises(ConfigError, match=rf"{unknown}: scenario 'road': ego: unknown edge"):
        gymnasium.make("cosim/ClosedLoop-v0", scenario_file=str(unknown))
    fine = write_toml(ROAD, "fine.toml")
    for which in (1.0, True):  # not cut to an index
        with pytest.raises(TypeError, match=f"variation {which}: expected an index"):
            CosimEnv(fine, which)
    CosimEnv(fine, np.int64(0)).close()


def test_pickling_or_copying_the_env_is_refused_clearly(env_for) -> None:
    env = env_for()
    env.reset()
    for copy_of in (pickle.dumps, copy.deepcopy, copy.copy):
        with pytest.raises(TypeError, match="a CosimEnv cannot be pickled or copied"):
            copy_of(env)
    assert env.step(ahead())[4]["tick"] == 1


# ------------------------------------------------------------------ the results commands
def _run(tmp_path: Path, *extra: str) -> int:
    scenarios, policy = tmp_path / "one.toml", tmp_path / "flip.py"
    scenarios.write_text(ROAD)
    policy.write_text(FLIP)
    agent = f"{policy}:Flip"
    return main(["run", str(scenarios), "--agent", agent, "--workers", "0", *extra])


def test_a_failed_run_shows_no_picture_of_an_earlier_run(tmp_path: Path, monkeypatch) -> None:
    out = tmp_path / "out"
    assert _run(tmp_path, "--out", str(out)) == 0
    agent = f"{tmp_path / 'flip.py'}:Flip"
    assert picture_path(out, agent, "road").is_file()
    monkeypatch.setenv("COSIM_TEST_BOOM", "1")
    assert _run(tmp_path, "--out", str(out)) == 1  # the same run, failing now
    assert load_results(out / "results.json")["results"][0]["outcome"] == "error"
    # the first run's trace went when the run began (cosim.suite.execute), and the page, which
    # would show a trace left there, shows none
    assert not (run_folder(out, agent, "road") / "trace.npz").exists()
    assert 'img class="run"' not in (out / "report.html").read_text()  # the run's own page
    assert main(["report", str(out)]) == 0
    assert 'img class="run"' not in (out / "report.html").read_text()


def test_a_run_failing_before_sumo_starts_shows_no_sumo_log_of_an_earlier_run(
    tmp_path: Path, monkeypatch
) -> None:
    out = tmp_path / "out"
    assert _run(tmp_path, "--out", str(out), "--no-report") == 0
    log = run_folder(out, f"{tmp_path / 'flip.py'}:Flip", "road") / "sumo.log"
    assert log.read_text().strip()  # the first run's SUMO messages
    monkeypatch.setenv("COSIM_TEST_BOOM_AT_RESET", "1")
    assert _run(tmp_path, "--out", str(out), "--no-report") == 1  # fails before SUMO starts
    record = load_results(out / "results.json")["results"][0]
    assert record["outcome"] == "error" and "no reset today" in record["error"]
    assert record["sumo_log_tail"] == [] and not log.exists()


def test_a_run_without_its_trace_says_so_on_the_page(tmp_path: Path) -> None:
    out = tmp_path / "out"
    assert _run(tmp_path, "--out", str(out), "--no-report") == 0
    trace = run_folder(out, f"{tmp_path / 'flip.py'}:Flip", "road") / "trace.npz"
    trace.unlink()
    assert main(["report", str(out)]) == 0
    assert f"no picture: no trace at {trace}" in (out / "report.html").read_text()


def test_control_characters_and_surrogates_in_an_error_keep_junit_and_report_whole(
    tmp_path: Path, monkeypatch
) -> None:
    monkeypatch.setenv("COSIM_TEST_BOOM", "1")
    out, junit = tmp_path / "out", tmp_path / "junit.xml"
    assert _run(tmp_path, "--out", str(out), "--junit", str(junit)) == 1
    error = ET.parse(junit).getroot().find(".//error")  # well-formed XML
    assert error is not None and "\\x1b[31mred\\x1b[0m \\udcff name" in error.get("message", "")
    assert "\\udcff name" in (out / "report.html").read_text(encoding="utf-8")
