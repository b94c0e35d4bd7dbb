"""The closed-loop ChauffeurNet policy: weights loading, decoding to the world, hard limits."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import torch
from conftest import net, run_one

from agent import policy as policy_mod
from agent.checkpoint import raster_config_for, save_checkpoint
from agent.config import LossConfig, ModelConfig
from agent.model import ChauffeurNet
from agent.policy import (
    ChauffeurNetPolicy,
    clamp_to_corridor,
    infer_sampled,
    limit_speed,
    world_from_prediction,
)
from cosim.metrics import evaluate
from cosim.observe.history import History
from cosim.policy.api import Observation, ScenarioContext
from cosim.raster.transform import apply, raster_from_world
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route
from cosim.world.state import TICK_S, Actors, EgoState, LightStates

STRAIGHT = f"""
[[scenario]]
name = "straight"
net = "{net("straight_road")}"
duration_s = 3
ego = {{ edges = ["road"], depart_pos_m = 20, depart_speed_mps = 8 }}
"""


@pytest.fixture(scope="module")
def weights(tmp_path_factory) -> str:
    torch.manual_seed(0)
    cfg = ModelConfig.default()
    path = tmp_path_factory.mktemp("weights") / "random.pt"
    save_checkpoint(path, ChauffeurNet(cfg), raster_config_for(cfg), LossConfig(), {"test": 1})
    return str(path)


@pytest.fixture(scope="module")
def road():
    roadmap = RoadMap.load(net("straight_road"))
    return roadmap, resolve_route(roadmap, edges=["road"])


def _context(road, seed: int = 0, **agent_options) -> ScenarioContext:
    roadmap, route = road
    return ScenarioContext("t", roadmap, route, seed, agent_options=agent_options)


def _observations(road, n: int = 4) -> list[Observation]:
    """A few ticks of an ego driving the route at 8 m/s on an empty road."""
    _, route = road
    cfg = raster_config_for(ModelConfig.default())
    history, out = History(cfg), []
    for k in range(n):
        s = 20.0 + 1.6 * k
        ego = EgoState(route.point_at(s), route.heading_at(s), 8.0)
        history.push_parts(0.2 * k, Actors.empty(), LightStates(), ego)
        out.append(Observation(None, ego, history.copy()))
    return out


@pytest.mark.slow
def test_drives_a_short_closed_loop_scenario(weights, tmp_path):
    # the scenario's agent_options reach the policy (one thread: the machine may be shared)
    text = STRAIGHT + "agent_options = { threads = 1, limit_speed = true }\n"
    policy = ChauffeurNetPolicy.from_weights(weights)
    episode = run_one(text, policy, tmp_path)
    assert episode.ended_by in ("duration", "route_complete", "ego_lost")
    assert len(episode.log.ticks) >= 2
    assert evaluate(episode.log).outcome != "error"
    assert policy.options.limit_speed and torch.get_num_threads() == 1
    limit = episode.log.route.speed_limit_at(0.0)
    assert max(t.ego.speed_mps for t in episode.log.ticks) <= max(8.0, limit + 0.5) + 0.5


@pytest.mark.parametrize("heading_rad", [0.0, 0.7, math.pi / 2, -2.5, math.pi])
def test_waypoint_25_px_above_the_ego_is_10_m_ahead(heading_rad):
    cfg = raster_config_for(ModelConfig.default())
    assert cfg.m_per_px == 0.4
    u0, v0 = cfg.ego_px
    ego_xy = np.array([312.5, -41.0])
    px = np.array([[u0, v0 - 25.0], [u0 + 5.0, v0]])  # ahead; 2 m to the right
    xy, hd = world_from_prediction(px, np.array([0.0, 0.3]), ego_xy, heading_rad, cfg)
    forward = np.array([math.cos(heading_rad), math.sin(heading_rad)])
    right = np.array([math.sin(heading_rad), -math.cos(heading_rad)])
    np.testing.assert_allclose(xy[0], ego_xy + 10.0 * forward, atol=1e-9)
    np.testing.assert_allclose(xy[1], ego_xy + 2.0 * right, atol=1e-9)
    assert math.isclose(math.remainder(hd[0] - heading_rad, 2 * math.pi), 0.0, abs_tol=1e-12)
    assert math.isclose(math.remainder(hd[1] - heading_rad - 0.3, 2 * math.pi), 0, abs_tol=1e-12)
    # and it inverts the transform the frame was drawn with
    back = apply(raster_from_world(ego_xy, heading_rad, cfg), xy)
    np.testing.assert_allclose(back, px, atol=1e-9)


def test_limit_speed_clips_an_over_fast_trajectory_along_its_path(road):
    _, route = road
    limit = route.speed_limit_at(30.0)
    ego = EgoState(route.point_at(20.0), route.heading_at(20.0), 8.0)
    heading = route.heading_at(20.0)
    forward = np.array([math.cos(heading), math.sin(heading)])
    fast = ego.xy_m + np.outer(6.0 * np.arange(1, 11), forward)  # 30 m/s
    xy, speed = limit_speed(fast, np.full(10, 30.0), ego.xy_m, route, 0.2)
    steps = np.linalg.norm(np.diff(np.vstack([ego.xy_m, xy]), axis=0), axis=1)
    np.testing.assert_allclose(steps, (limit + 0.5) * 0.2, rtol=1e-9)
    lateral = np.abs((xy - ego.xy_m) @ np.array([-forward[1], forward[0]]))
    assert lateral.max() < 1e-9  # still on the original path
    assert speed.max() == pytest.approx(limit + 0.5)

    slow = ego.xy_m + np.outer(1.0 * np.arange(1, 11), forward)  # 5 m/s: untouched
    xy_slow, speed_slow = limit_speed(slow, np.full(10, 5.0), ego.xy_m, route, 0.2)
    np.testing.assert_allclose(xy_slow, slow, atol=1e-9)
    np.testing.assert_allclose(speed_slow, 5.0)


def test_corridor_pulls_an_off_corridor_waypoint_back(road):
    _, route = road
    heading = route.heading_at(50.0)
    left = np.array([-math.sin(heading), math.cos(heading)])
    centre = np.array([route.point_at(s) for s in (40.0, 45.0, 50.0)])
    xy = centre + np.outer([0.5, 4.0, -7.0], left)
    out = clamp_to_corridor(xy, route, corridor_m=2.0)
    np.testing.assert_allclose(out[0], xy[0])  # inside: unchanged
    np.testing.assert_allclose(out[1], centre[1] + 2.0 * left, atol=1e-9)
    np.testing.assert_allclose(out[2], centre[2] - 2.0 * left, atol=1e-9)


def test_hard_limits_hold_on_the_model_output(weights, road):
    _, route = road
    policy = ChauffeurNetPolicy.from_weights(weights)
    policy.reset(_context(road, limit_speed=True, corridor_m=1.5, threads=1))
    for obs in _observations(road):
        traj = policy.act(obs)
        traj.validate()
        steps = np.linalg.norm(np.diff(np.vstack([obs.ego.xy_m, traj.xy_m]), axis=0), axis=1)
        limits = np.array([route.speed_limit_at(route.project(p)[0]) for p in traj.xy_m])
        assert np.all(steps <= (limits + 0.5) * 0.2 + 1e-9)
        lateral = np.array([route.project(p)[1] for p in traj.xy_m])
        # speed clipping slides along segments between corridor points: still inside
        assert np.all(np.abs(lateral) <= 1.5 + 1e-6)


def test_sampled_unroll_matches_infer_with_the_arg_max(weights, one_thread):
    policy = ChauffeurNetPolicy.from_weights(weights)
    frame = torch.randint(0, 256, (1, 17, 200, 200), dtype=torch.uint8)
    out = policy.model.infer(frame)
    wp, heading, speed = infer_sampled(policy.model, frame, None)
    torch.testing.assert_close(wp, out.waypoints_px)
    torch.testing.assert_close(heading, out.heading)
    torch.testing.assert_close(speed, out.speed)


def test_sample_speed_is_deterministic_for_a_seed(weights, road):
    def run(seed: int, sample: bool) -> np.ndarray:
        policy = ChauffeurNetPolicy.from_weights(weights)
        policy.reset(_context(road, seed=seed, sample_speed=sample, threads=1))
        return np.stack([policy.act(obs).xy_m for obs in _observations(road)])

    a, b = run(3, True), run(3, True)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, run(4, True))
    assert not np.array_equal(a, run(3, False))  # the draw is not the arg-max
    assert torch.get_num_threads() == 1


def test_threads_follow_omp_num_threads_and_unknown_keys_are_rejected(weights, road, monkeypatch):
    policy = ChauffeurNetPolicy.from_weights(weights)
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    policy.reset(_context(road))
    assert torch.get_num_threads() == 2
    monkeypatch.setenv("OMP_NUM_THREADS", "1")  # what a cosim run worker of two sets
    policy.reset(_context(road))
    assert torch.get_num_threads() == 1
    assert not (policy.options.sample_speed or policy.options.limit_speed)
    with pytest.raises(ValueError, match="limit_sped"):
        policy.reset(_context(road, limit_sped=True))


def test_missing_shipped_weights_name_the_path_and_the_command(tmp_path, monkeypatch):
    missing = tmp_path / "weights" / "default.pt"
    monkeypatch.setattr(policy_mod, "DEFAULT_WEIGHTS", missing)
    with pytest.raises(FileNotFoundError) as err:
        ChauffeurNetPolicy.from_weights(None)
    assert str(missing) in str(err.value)
    assert "cosim train" in str(err.value)
    with pytest.raises(FileNotFoundError, match="nowhere.pt"):
        ChauffeurNetPolicy.from_weights(str(tmp_path / "nowhere.pt"))


def test_speeds_follow_the_waypoint_spacing_by_default():
    from agent.policy import PolicyOptions, waypoint_speeds

    xy = np.array([[1.0 * k, 0.0] for k in range(1, 11)])  # 1 m apart: 5 m/s at 0.2 s
    assert np.allclose(waypoint_speeds(np.zeros(2), xy, 0.2), 5.0)
    t = 0.2 * np.arange(1, 11)  # braking from 10 m/s at 2 m/s^2: s = 10 t - t^2
    braking = np.stack([10 * t - t * t, np.zeros(10)], axis=1)
    assert np.allclose(waypoint_speeds(np.zeros(2), braking, 0.2), 10 - 2 * t)
    jittered = braking.copy()
    jittered[0, 0] += 1.0  # a first waypoint 1 m too far: one noisy point barely moves the fit
    assert np.max(np.abs(waypoint_speeds(np.zeros(2), jittered, 0.2) - (10 - 2 * t))) < 1.0
    assert PolicyOptions().speed_from == "waypoints"
    with pytest.raises(ValueError, match="speed_from"):
        PolicyOptions(speed_from="guess")


def test_waypoints_that_come_to_rest_brake_to_stop_where_they_stop():
    from agent.policy import waypoint_speeds

    # From 10 m/s, stopping 5 m ahead after 1 s and standing there (a red light ahead).
    t = 0.2 * np.arange(1, 11)
    s = np.where(t < 1.0, 10 * t - 5.0 * t * t, 5.0)
    xy = np.stack([s, np.zeros(10)], axis=1)
    speeds = waypoint_speeds(np.zeros(2), xy, 0.2, ego_speed_mps=10.0)
    profile = np.concatenate([[10.0], speeds])
    travelled = np.sum(0.5 * (profile[1:] + profile[:-1]) * 0.2)
    assert abs(travelled - 5.0) < 0.1 and speeds[-1] == 0.0
    fit = np.concatenate([[10.0], waypoint_speeds(np.zeros(2), xy, 0.2)])  # no ego speed
    assert np.sum(0.5 * (fit[1:] + fit[:-1]) * 0.2) > travelled + 0.5  # the fit overshoots


def test_waypoints_that_creep_up_to_a_stop_move_a_standing_ego_there():
    from agent.policy import waypoint_speeds

    # Standing 1 m short of a stop line: the waypoints move up to it within 1.2 s and rest.
    t = 0.2 * np.arange(1, 11)
    u = np.minimum(t / 1.2, 1.0)
    s = u * u * (3.0 - 2.0 * u)  # smooth start and stop, 1 m
    xy = np.stack([s, np.zeros(10)], axis=1)
    for v in (0.0, 0.2):
        speeds = waypoint_speeds(np.zeros(2), xy, 0.2, ego_speed_mps=v, creep=True)
        profile = np.concatenate([[0.0], speeds])
        travelled = np.sum(0.5 * (profile[1:] + profile[:-1]) * 0.2)
        assert abs(travelled - 1.0) < 0.05 and speeds.max() > 0.3  # above the tracker's stop
        assert np.all(speeds[t >= 1.2] == 0.0)
        # Without the creep aid (the default) the waypoints' own spacing gives the speeds:
        # they move the ego the 1 m the model drew, on the model's timing.
        plain = waypoint_speeds(np.zeros(2), xy, 0.2, ego_speed_mps=v)
        assert np.allclose(plain, np.diff(np.concatenate([[0.0], s])) / 0.2)
    # A moving ego is braking, never creeping: from 10 m/s for a stop 12.5 m ahead (the model
    # brakes harder than the uniform 4 m/s^2 that reaches it), speeds only fall.
    fast = np.stack([12.5 * s, np.zeros(10)], axis=1)
    speeds = waypoint_speeds(np.zeros(2), fast, 0.2, ego_speed_mps=10.0)
    assert speeds[0] < 10.0 and np.all(np.diff(speeds) <= 0.0)


def test_smoothed_waypoints_keep_forward_offsets_and_exact_cubics():
    from agent.policy import smooth_lateral

    t = 0.2 * np.arange(1, 11)
    heading = 0.6
    c, s = math.cos(heading), math.sin(heading)
    ego = np.array([10.0, -4.0])
    forward, left = 12.0 * t, 0.8 * t * t - 0.3 * t**3  # leaves the ego along its heading
    xy = ego + np.stack([forward * c - left * s, forward * s + left * c], axis=1)
    assert np.allclose(smooth_lateral(xy, ego, heading), xy)
    rng = np.random.default_rng(0)
    noisy = xy + rng.uniform(-0.2, 0.2, (10, 1)) * np.array([[-s, c]])  # sideways noise only
    smoothed = smooth_lateral(noisy, ego, heading)
    d = smoothed - ego
    assert np.allclose(d @ np.array([c, s]), forward)  # forward offsets untouched

    def rms(e: np.ndarray) -> float:
        return float(np.sqrt(np.mean(np.sum(e * e, axis=1))))

    assert rms(smoothed - xy) < 0.6 * rms(noisy - xy)  # 2 parameters fitted to 10 points


def test_the_tracker_steers_back_towards_waypoints_that_lead_back_raw_or_smoothed():
    # Logged from a closed-loop run: the ego 0.39 m left of the lane centre, the arg-max
    # waypoints leading back to it with a kink at the start. Through the circle extrapolation
    # of the path's start, the raw kink once steered the tracker away from the centre (it read
    # the curvature under the car only); with the curvature previewed along the path, the raw
    # and the smoothed waypoints both steer it back.
    from agent.policy import smooth_lateral
    from controllers.tracker import TrajectoryTracker
    from controllers.vehicle import VehicleState

    lateral = np.array([0.26, 0.106, 0.07, 0.05, 0.039, 0.03, 0.02, 0.01, 0.0, 0.0])
    xy = np.stack([2.78 * np.arange(1, 11), lateral], axis=1)
    ego = VehicleState(0.0, 0.39, 0.0, 13.9)
    speeds, headings = np.full(10, 13.9), np.zeros(10)
    raw = TrajectoryTracker(None, TICK_S).command(ego, xy, headings, speeds, TICK_S)
    smooth_xy = smooth_lateral(xy, np.array([0.0, 0.39]), 0.0)
    smooth = TrajectoryTracker(None, TICK_S).command(ego, smooth_xy, headings, speeds, TICK_S)
    assert raw.steer_rad < -0.005  # right, towards them
    assert smooth.steer_rad < -0.005


def test_waypoints_bunched_at_a_stop_give_a_straight_path_not_a_sideways_one():
    # The model brakes for a red: its cells bunch within 1.4 m ahead with a few centimetres of
    # sideways jitter about the lane. Waypoints at the same forward offset must coincide (a car
    # does not slide sideways on the spot), every offset stay within what full steer reaches,
    # and the tracker must not read the jitter as a turn.
    from agent.policy import MAX_CURVATURE_1PM, smooth_lateral
    from controllers.tracker import TrajectoryTracker
    from controllers.vehicle import VehicleState

    forward = np.array([0.7, 1.0, 1.2, 1.3, 1.38, 1.4, 1.4, 1.4, 1.4, 1.4])
    jitter = np.array([0.05, -0.04, 0.06, -0.08, 0.07, -0.09, 0.08, -0.10, 0.09, -0.07])
    xy = np.stack([forward, jitter], axis=1)
    smoothed = smooth_lateral(xy, np.zeros(2), 0.0)
    assert np.allclose(smoothed[:, 0], forward)
    assert np.ptp(smoothed[5:], axis=0).max() < 1e-9  # the stop is one point
    assert (np.abs(smoothed[:, 1]) <= 0.5 * MAX_CURVATURE_1PM * forward**2 + 1e-12).all()
    headings, speeds = np.zeros(10), np.linspace(3.0, 0.0, 10)
    for speed_mps in (3.8, 2.0, 1.0):
        tracker = TrajectoryTracker(None, TICK_S)
        command = tracker.command(
            VehicleState(0.0, 0.0, 0.0, speed_mps), smoothed, headings, speeds, TICK_S
        )
        assert abs(tracker.last_debug.heading_error_rad) < 0.05  # was 0.27 rad from 0.1 m chords
        assert abs(command.steer_rad) < 0.1


def test_past_motion_draws_the_trail_only_when_asked(weights, road):
    def trail_pixels(**options) -> int:
        policy = ChauffeurNetPolicy.from_weights(weights)
        policy.reset(_context(road, threads=1, **options))
        frames = []
        render = policy._rasterizer.render
        policy._rasterizer.render = lambda *a, **k: frames.append(render(*a, **k)) or frames[-1]
        for obs in _observations(road):
            policy.act(obs)
        return int(np.count_nonzero(frames[-1][-1]))  # the past-poses channel

    with_past, without = trail_pixels(past_motion=True), trail_pixels(past_motion=False)
    assert 0 < without < with_past  # four poses 1.6 m apart against the current one
    assert trail_pixels() == with_past  # the default: the paper's input, the past drawn


def test_weights_sidecar_sets_the_options_they_are_driven_with(weights, road, tmp_path):
    """The sidecar's `policy` table is the policy's default; agent_options still override it."""
    import json
    import shutil

    copy = tmp_path / "w.pt"
    shutil.copy(weights, copy)
    meta = json.loads(Path(weights).with_suffix(".json").read_text())
    meta["policy"] = {"past_motion": False, "creep": True, "lateral_law": "reactive"}
    copy.with_suffix(".json").write_text(json.dumps(meta))
    policy = ChauffeurNetPolicy.from_weights(copy)
    policy.reset(_context(road, threads=1))
    assert not policy.options.past_motion and policy.options.creep
    assert not policy.options.stop_sign_state
    assert policy.lateral_law == "reactive"  # what the harness's tracker is asked for
    policy.reset(_context(road, threads=1, past_motion=True, lateral_law="preview"))
    assert policy.options.past_motion and policy.options.creep
    assert policy.lateral_law == "preview"
    meta["policy"] = {"no_such_option": 1}
    copy.with_suffix(".json").write_text(json.dumps(meta))
    with pytest.raises(ValueError, match="no_such_option"):
        ChauffeurNetPolicy.from_weights(copy)
