"""Closed-loop runs with real libsumo on small scenarios whose answer is known."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from conftest import net, run_one

from cosim.metrics import evaluate
from cosim.policy.agents.path import trajectory_along_route
from cosim.policy.api import Observation, ScenarioContext, Trajectory

RED_LIGHT = f"""
[[scenario]]
name = "red"
net = "{net("signalized_intersection")}"
duration_s = 20
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_pos_m = 120, depart_speed_mps = 8 }}
lights = {{ mode = "all_red" }}
"""

STOPPED_CAR = f"""
[[scenario]]
name = "stopped_car"
net = "{net("two_way_stop_straight")}"
duration_s = 15
ego = {{ edges = ["main0", "main1"], depart_pos_m = 20, depart_speed_mps = 10 }}
[[scenario.actor]]
kind = "parked"
id = "obstacle"
edge = "main0"
pos_m = 120
"""

STOP_SIGN = f"""
[[scenario]]
name = "stop_sign"
net = "{net("two_way_stop_straight")}"
duration_s = 30
ego = {{ edges = ["main0", "main1"], depart_pos_m = 120, depart_speed_mps = 8 }}
"""

PEDESTRIAN = f"""
[[scenario]]
name = "pedestrian"
net = "{net("two_way_stop_straight")}"
duration_s = 12
ego = {{ edges = ["main0", "main1"], depart_pos_m = 60, depart_speed_mps = 8 }}
[[scenario.actor]]
kind = "crossing_pedestrian"
id = "walker"
edge = "main0"
pos_m = 120
lateral_m = -3.0
to_lateral_m = 6.0
depart_s = 5.0
speed_mps = 1.4
"""


def test_constant_velocity_runs_the_red_light_and_idm_stops(tmp_path):
    cv = evaluate(run_one(RED_LIGHT, "constant-velocity", tmp_path).log)
    assert cv.outcome == "ran_red_light"
    assert [e.kind for e in cv.events].count("red_light") == 1

    episode = run_one(RED_LIGHT, "idm", tmp_path)
    idm = evaluate(episode.log)
    assert idm.metrics["red_light_violations"] == 0
    assert idm.outcome == "timeout"  # it waits at the red line until the end
    last = episode.log.ticks[-1].ego
    assert last.speed_mps < 0.1
    s_line = episode.log.route.links[0][0]
    s, _, _ = episode.log.route.project(last.xy_m)
    front_gap_m = s_line - (s + 4.5 / 2)
    assert 0.0 < front_gap_m < 3.0  # stopped just before its own stop line


def test_constant_velocity_hits_a_stopped_car_and_idm_stops_behind_it(tmp_path):
    cv = evaluate(run_one(STOPPED_CAR, "constant-velocity", tmp_path).log)
    assert cv.outcome == "collides"
    hits = [e for e in cv.events if e.kind == "collision"]
    assert len(hits) == 1  # one event per contact, however long it lasts
    assert hits[0].details["other_id"] == "obstacle"
    assert hits[0].details["fault"] == "ego"

    episode = run_one(STOPPED_CAR, "idm", tmp_path)
    idm = evaluate(episode.log)
    assert idm.metrics["collisions"] == 0
    assert idm.outcome != "stuck"  # the stopped car explains the stop
    ego_x = episode.log.ticks[-1].ego.xy_m[0]
    assert 120 - 4.5 - 6 < ego_x < 120 - 4.5  # behind the obstacle's rear, a small gap


def test_stop_sign_compliance_and_violation(tmp_path):
    idm = evaluate(run_one(STOP_SIGN, "idm", tmp_path).log)
    assert idm.metrics["stop_sign_violations"] == 0
    assert idm.metrics["progress_m"] > 100  # stopped, then went on through the junction
    cv = evaluate(run_one(STOP_SIGN, "constant-velocity", tmp_path).log)
    assert cv.outcome == "ran_stop_sign"
    assert cv.metrics["stop_sign_violations"] >= 1


def test_a_pedestrian_contact_is_a_collision(tmp_path):
    cv = evaluate(run_one(PEDESTRIAN, "constant-velocity", tmp_path).log)
    assert cv.outcome == "collides"
    hit = next(e for e in cv.events if e.kind == "collision")
    assert hit.details["other_id"] == "walker"
    assert hit.details["other_kind"] == "pedestrian"
    idm = evaluate(run_one(PEDESTRIAN, "idm", tmp_path).log)
    assert idm.metrics["collisions"] == 0


class VeerRight:
    """A policy that drives at 8 m/s while turning 0.15 rad/s to the right: leaves the road."""

    name = "veer-right"
    drives_itself = False

    def reset(self, context: ScenarioContext) -> None:
        self.context = context

    def act(self, observation: Observation) -> Trajectory:
        ego = observation.ego
        k = np.arange(1, 11)
        heading = ego.heading_rad - 0.15 * 0.2 * k
        step = 8.0 * 0.2
        xy = ego.xy_m + np.cumsum(step * np.stack([np.cos(heading), np.sin(heading)], 1), 0)
        return Trajectory(xy, heading, np.full(10, 8.0))


def test_an_ego_steered_off_the_road_is_off_road(tmp_path):
    text = STOP_SIGN.replace("duration_s = 30", "duration_s = 8")
    episode = run_one(text, VeerRight(), tmp_path)
    result = evaluate(episode.log)
    assert result.outcome == "off_road"
    assert result.metrics["off_road_max_m"] > 2.0
    # SUMO never "corrects" the harness's pose, even off the road (keepRoute=2 beyond 4 m).
    assert result.metrics["sumo_ego_pose_mismatch_max_m"] < 0.01


def test_the_sumo_pose_matches_the_harness_exactly_on_the_road(tmp_path):
    episode = run_one(STOP_SIGN, "idm", tmp_path)
    result = evaluate(episode.log)
    assert result.metrics["sumo_ego_pose_mismatch_max_m"] < 0.01
    assert result.metrics["sumo_ego_lost_ticks"] == 0


def test_the_expert_lets_sumo_drive_the_ego(tmp_path):
    episode = run_one(STOP_SIGN, "expert", tmp_path)
    result = evaluate(episode.log)
    assert result.metrics["collisions"] == 0
    assert result.metrics["progress_m"] > 50
    assert result.metrics["stop_sign_violations"] == 0  # SUMO's driver stops at the sign


def test_route_following_helper_converges_to_the_lane_centre(tmp_path):
    episode = run_one(STOP_SIGN.replace("duration_s = 30", "duration_s = 1"), "idm", tmp_path)
    route = episode.log.route
    traj = trajectory_along_route(route, 130.0, 1.0, np.full(10, 8.0))
    _, lateral_first, _ = route.project(traj.xy_m[0])
    _, lateral_last, _ = route.project(traj.xy_m[-1])
    assert 0 < lateral_last < lateral_first < 1.0
    assert math.isclose(float(np.linalg.norm(traj.xy_m[1] - traj.xy_m[0])), 1.6, rel_tol=0.05)


@pytest.mark.parametrize("agent", ["idm", "constant-velocity"])
def test_episodes_are_deterministic(tmp_path, agent):
    text = f"""
[[scenario]]
name = "grid"
net = "{net("grid_signalized")}"
duration_s = 15
seed = 5
ego = {{ from_edge = "W1_J01", to_edge = "J31_E1", depart_pos_m = 20, depart_speed_mps = 8 }}
traffic = {{ random = {{ period_s = 1.0, seed = 3, end_s = 100 }} }}
"""
    a = run_one(text, agent, tmp_path / "a")
    b = run_one(text, agent, tmp_path / "b")
    assert len(a.log.ticks) == len(b.log.ticks)
    for ta, tb in zip(a.log.ticks, b.log.ticks, strict=True):
        assert np.array_equal(ta.ego.xy_m, tb.ego.xy_m)
        assert list(ta.actors.ids) == list(tb.actors.ids)
        assert np.array_equal(ta.actors.xy_m, tb.actors.xy_m)
    assert evaluate(a.log).to_dict() == evaluate(b.log).to_dict()


def test_an_episode_survives_a_round_trip_to_disk(tmp_path):
    from cosim.world.episode_io import load_episode, save_episode

    episode = run_one(PEDESTRIAN, "idm", tmp_path)
    save_episode(episode.log, tmp_path / "ep.npz", {"seed": 1})
    back = load_episode(tmp_path / "ep.npz")
    assert len(back.ticks) == len(episode.log.ticks)
    for a, b in zip(episode.log.ticks, back.ticks, strict=True):
        assert np.allclose(a.ego.xy_m, b.ego.xy_m) and a.ego.speed_mps == b.ego.speed_mps
        assert list(a.actors.ids) == list(b.actors.ids)
        assert np.allclose(a.actors.xy_m, b.actors.xy_m, atol=1e-4)
        assert a.lights.states == b.lights.states
    assert evaluate(back).outcome == evaluate(episode.log).outcome


def test_an_episode_made_in_another_checkout_reads_its_net_from_this_ones(tmp_path):
    import json

    from cosim.paths import NETS_DIR
    from cosim.world.episode_io import episode_file_problem, load_episode, save_episode

    episode = run_one(PEDESTRIAN, "idm", tmp_path)
    save_episode(episode.log, tmp_path / "ep.npz", {"seed": 1})
    net = Path(json.loads(str(np.load(tmp_path / "ep.npz")["meta"]))["net"])
    assert net.is_relative_to(NETS_DIR)

    def with_net(name: str, stored: str) -> Path:
        with np.load(tmp_path / "ep.npz", allow_pickle=False) as z:
            arrays = {k: z[k] for k in z.files}
        meta = json.loads(str(arrays["meta"]))
        arrays["meta"] = np.array(json.dumps({**meta, "net": stored}))
        np.savez_compressed(tmp_path / name, **arrays)
        return tmp_path / name

    elsewhere = "/gone/checkout/sumo_nets/" + net.relative_to(NETS_DIR).as_posix()
    moved = with_net("moved.npz", elsewhere)
    assert episode_file_problem(moved) is None
    assert len(load_episode(moved).ticks) == len(episode.log.ticks)
    # a net outside any sumo_nets/, or one this checkout lacks, is still reported as missing
    for stored in ("/gone/elsewhere/x.net.xml", "/gone/checkout/sumo_nets/none.net.xml"):
        problem = episode_file_problem(with_net("lost.npz", stored))
        assert problem is not None and "is not a file here" in problem and stored in problem


def crosswalk_scenario(walker_depart_s: float) -> str:
    """The west-east green of signalized_intersection, a walker at the kerb of the crosswalk
    just past the ego's stop line (whose own signal is red then) who starts to cross at
    walker_depart_s."""
    return f"""
[[scenario]]
name = "crosswalk"
net = "{net("signalized_intersection")}"
warmup_s = 44.0   # the west-east green starts at 44 s of the program
duration_s = 40
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_pos_m = 100, depart_speed_mps = 8 }}
[[scenario.actor]]
kind = "crossing_pedestrian"
id = "walker"
edge = "w_in"
lane = 1
pos_m = 186.3       # on the crosswalk just past the stop line
lateral_m = -3.0   # on the kerb, at the crosswalk
to_lateral_m = 14.0
depart_s = {walker_depart_s}
speed_mps = 1.2
"""


# The walker is in the ego's lane as a car keeping 8 m/s arrives.
CROSSWALK = crosswalk_scenario(walker_depart_s=7.5)


def test_constant_velocity_hits_the_walker_who_crosses_before_it(tmp_path):
    cv = evaluate(run_one(CROSSWALK, "constant-velocity", tmp_path).log)
    assert cv.outcome == "collides"
    assert next(e for e in cv.events if e.kind == "collision").details["other_id"] == "walker"


def test_idm_yields_to_a_pedestrian_on_the_crosswalk(tmp_path):
    # The walker sets off while the ego is still some 55 m away.
    episode = run_one(crosswalk_scenario(walker_depart_s=3.0), "idm", tmp_path)
    idm = evaluate(episode.log)
    assert idm.metrics["collisions"] == 0
    assert idm.metrics["red_light_violations"] == 0
    speeds = [t.ego.speed_mps for t in episode.log.ticks]
    assert min(speeds) < 0.1  # it waited for the walker ...
    assert idm.metrics["progress_m"] > 80  # ... and went on once the crosswalk was clear


def test_idm_does_not_wait_for_a_walker_held_by_their_own_red(tmp_path):
    # Standing at the kerb of a crossing whose signal is red, the walker waits for that
    # signal, not for the ego: idm drives on (it used to stand up to KERB_WAIT_S for them).
    episode = run_one(CROSSWALK, "idm", tmp_path)
    idm = evaluate(episode.log)
    assert idm.metrics["collisions"] == 0
    assert min(t.ego.speed_mps for t in episode.log.ticks) > 5.0
    crosswalk_x_m = 236.3
    passing = next(t for t in episode.log.ticks if t.ego.xy_m[0] > crosswalk_x_m)
    walker = list(passing.actors.ids).index("walker")
    assert passing.actors.speed_mps[walker] < 0.1  # still standing as the ego went by
