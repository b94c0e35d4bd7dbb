"""The Gymnasium environment: Gymnasium's own checker, seeded resets, and rewards and
terminations that are the harness's own judgement (real libsumo runs)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import net

gymnasium = pytest.importorskip("gymnasium")  # the optional `gym` extra

from gymnasium.utils.env_checker import check_env  # noqa: E402

from cosim.gym import EGO_FIELDS, ENV_ID, CosimEnv, trajectory_in_world  # noqa: E402
from cosim.metrics import evaluate  # noqa: E402
from cosim.raster.config import RasterConfig  # noqa: E402
from cosim.world.state import EgoState  # noqa: E402

# A small frame keeps the tests quick; the default is the model's 400 x 400.
SMALL = RasterConfig(width_px=96, height_px=96, m_per_px=0.5, ego_px=(48.0, 77.0))

SLOW_CAR = f"""
[[scenario]]
name = "slow_car"
net = "{net("straight_road")}"
duration_s = 12.0
ego = {{ edges = ["road"], depart_pos_m = 10.0, depart_speed_mps = 10.0 }}
perception = {{ position_noise_m = 0.8 }}
[[scenario.actor]]
kind = "slow_vehicle"
id = "slow"
edge = "road"
pos_m = 50.0
speed_mps = 3.0
"""

ROAD_END = f"""
[[scenario]]
name = "road_end"
net = "{net("straight_road")}"
duration_s = 10.0
ego = {{ edges = ["road"], depart_pos_m = 960.0, depart_speed_mps = 10.0 }}
"""

RED = f"""
[[scenario]]
name = "red"
net = "{net("signalized_intersection")}"
duration_s = 10.0
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_pos_m = 150, depart_speed_mps = 10 }}
lights = {{ mode = "all_red" }}
"""


def ahead(speed_mps: float, n: int = 10) -> np.ndarray:
    """The action 'straight on at this speed': waypoints every 0.2 s in the ego frame."""
    return np.stack([speed_mps * 0.2 * np.arange(1, n + 1), np.zeros(n)], axis=1).astype(np.float32)


def drive(env: CosimEnv, action: np.ndarray, max_steps: int = 200) -> list[tuple]:
    steps = []
    for _ in range(max_steps):
        step = env.step(action)
        steps.append(step)
        if step[2] or step[3]:
            break
    return steps


@pytest.fixture
def env_for(write_toml):
    made: list[CosimEnv] = []

    def make(text: str, **kwargs) -> CosimEnv:
        env = CosimEnv(write_toml(text), 0, raster=SMALL, **kwargs)
        made.append(env)
        return env

    yield make
    for env in made:
        env.close()


@pytest.mark.slow
def test_gymnasiums_checker_passes(write_toml) -> None:
    env = gymnasium.make(ENV_ID, scenario_file=str(write_toml(SLOW_CAR)), raster=SMALL)
    try:
        check_env(env.unwrapped)  # spaces, seeded resets, step determinism, render, close
    finally:
        env.close()


def test_two_resets_with_one_seed_give_identical_observations(env_for) -> None:
    env = env_for(SLOW_CAR)

    def episode(seed: int) -> list[dict]:
        obs, _ = env.reset(seed=seed)
        return [obs] + [step[0] for step in drive(env, ahead(8.0), max_steps=8)]

    first, again, other = episode(5), episode(5), episode(6)
    for a, b in zip(first, again, strict=True):
        assert np.array_equal(a["raster"], b["raster"]) and np.array_equal(a["ego"], b["ego"])
    # the seed is the perception's too: another seed sees the noisy slow car elsewhere
    differs = [
        not np.array_equal(a["raster"], c["raster"]) for a, c in zip(first, other, strict=True)
    ]
    assert any(differs)
    assert first[0]["raster"].shape == (SMALL.n_channels, 96, 96)
    assert first[0]["ego"][EGO_FIELDS.index("speed_mps")] == 10.0


def test_running_into_the_slow_car_terminates_with_the_collision(env_for) -> None:
    env = env_for(SLOW_CAR)
    env.reset(seed=1)
    steps = drive(env, ahead(12.0))
    _, reward, terminated, truncated, info = steps[-1]
    assert terminated and not truncated
    assert [e["kind"] for e in info["events"]] == ["collision"]
    assert info["events"][0]["details"]["other_id"] == "slow"
    assert info["outcome"] == "collides" and reward < -5.0
    # before it, the reward was the progress along the route (0.1 per metre, 12 m/s)
    assert all(0.0 < s[1] < 0.3 and not s[4]["events"] for s in steps[:-1])


def test_the_judgement_each_step_equals_a_fresh_evaluation_of_the_log(env_for) -> None:
    # The env projects each tick onto the route once and keeps it; the metrics, events and
    # outcome it reports at every step must be those of the whole log judged afresh.
    env = env_for(SLOW_CAR)
    env.reset(seed=2)
    steps = drive(env, ahead(12.0))
    assert steps[-1][2]  # the episode ran into the slow car: every metric had work to do
    fresh = evaluate(env.sim.log)
    assert steps[-1][4]["metrics"] == fresh.metrics and steps[-1][4]["outcome"] == fresh.outcome
    env.reset(seed=2)
    for _ in range(25):
        _, _, terminated, _, info = env.step(ahead(6.0))
        fresh = evaluate(env.sim.log)
        assert info["metrics"] == fresh.metrics and info["outcome"] == fresh.outcome
        if terminated:
            break


def test_completing_the_route_terminates_with_its_bonus(env_for) -> None:
    env = env_for(ROAD_END)
    env.reset()
    steps = drive(env, ahead(10.0))
    _, reward, terminated, _, info = steps[-1]
    assert terminated and info["metrics"]["route_complete"] == 1.0
    assert "route_complete" in [e["kind"] for e in info["events"]]
    assert reward > 10.0
    assert 15 <= len(steps) <= 18  # its front at the end (996-999 m) after 33-36 m at 10 m/s


def test_running_a_red_light_terminates(env_for) -> None:
    env = env_for(RED)
    env.reset()
    steps = drive(env, ahead(10.0))
    _, reward, terminated, _, info = steps[-1]
    assert terminated and info["outcome"] == "ran_red_light"
    assert "red_light" in [e["kind"] for e in info["events"]] and reward < 0.0


def test_the_controls_action_accelerates_and_steers_the_bicycle_model(env_for) -> None:
    env = env_for(SLOW_CAR.replace("pos_m = 50.0", "pos_m = 400.0"), action="controls")
    obs, _ = env.reset()
    speed, heading = EGO_FIELDS.index("speed_mps"), EGO_FIELDS.index("heading_rad")
    start = obs["ego"].copy()
    for _ in range(5):
        obs, *_ = env.step(np.array([2.0, 0.0], np.float32))
    assert obs["ego"][speed] == pytest.approx(start[speed] + 5 * 0.2 * 2.0, abs=1e-6)
    assert obs["ego"][heading] == pytest.approx(start[heading], abs=1e-9)
    for _ in range(5):
        obs, *_ = env.step(np.array([0.0, 0.2], np.float32))
    assert obs["ego"][heading] > start[heading] + 0.05  # a left steer turns it left


def test_the_waypoints_are_driven_with_the_lateral_law_asked_for(env_for) -> None:
    env = env_for(SLOW_CAR, lateral_law="reactive")
    env.reset()
    assert env.sim.tracker.lateral_law == "reactive"
    default = env_for(SLOW_CAR)
    default.reset()  # ends the other's simulation: libsumo runs one per process
    assert default.sim.tracker.lateral_law == "preview"
    with pytest.raises(ValueError, match="unknown lateral law 'pid'"):
        env_for(SLOW_CAR, lateral_law="pid")


def test_ego_frame_waypoints_become_the_world_trajectory_the_tracker_drives() -> None:
    ego = EgoState(np.array([10.0, 5.0]), np.pi / 2, 4.0)
    t = trajectory_in_world(np.array([[1.0, 0.0], [2.0, 0.0], [2.0, 0.0], [2.0, -1.0]]), ego, 0.2)
    assert np.allclose(t.xy_m, [[10, 6], [10, 7], [10, 7], [11, 7]])
    assert np.allclose(t.heading_rad, [np.pi / 2, np.pi / 2, np.pi / 2, 0.0])  # a rest keeps it
    assert np.allclose(t.speed_mps, [5.0, 5.0, 0.0, 5.0]) and t.dt_s == 0.2


@pytest.mark.slow
def test_the_readme_example_runs(monkeypatch) -> None:
    import re

    from cosim.paths import REPO_ROOT

    readme = (REPO_ROOT / "README.md").read_text()
    code = re.search(r"<!-- gym example -->\n```python\n(.*?)```", readme, re.S).group(1)
    monkeypatch.chdir(REPO_ROOT)  # it names scenarios.toml as a user in the checkout would
    scope: dict = {}
    exec(compile(code, "README.md", "exec"), scope)
    assert scope["obs"]["raster"].shape == (17, 400, 400) and scope["info"]["tick"] == 20
    assert scope["env"].unwrapped.sim is None  # closed: SUMO is gone
