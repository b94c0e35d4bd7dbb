"""The reference planner (idm): analytic checks of its speed and lateral planning without
SUMO, then closed-loop runs in SUMO of the situations it must handle."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import build_bridge_net, crossing_of, net, run_one

from cosim.metrics import evaluate
from cosim.policy.agents.idm import IdmAgent, IdmParams
from cosim.policy.agents.nudge import (
    LateralPlan,
    NudgeParams,
    NudgePlanner,
    footprints,
    ramp_length_m,
)
from cosim.policy.api import Observation, ScenarioContext
from cosim.scenario.families import family_outcome
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route
from cosim.world.state import ActorKind, Actors, EgoState, LightStates, Snapshot, SumoEgoView

EGO_L, EGO_W = 4.5, 1.8


def test_free_road_acceleration_is_the_maximum_and_vanishes_at_the_desired_speed() -> None:
    agent, p = IdmAgent(), IdmParams()
    assert agent._idm_accel(0.0, 10.0, np.inf, 0.0, p.min_gap_m) == pytest.approx(p.max_accel_mps2)
    assert agent._idm_accel(10.0, 10.0, np.inf, 0.0, p.min_gap_m) == pytest.approx(0.0)
    # Half the desired speed: a (1 - (1/2)^4).
    half = agent._idm_accel(5.0, 10.0, np.inf, 0.0, p.min_gap_m)
    assert half == pytest.approx(p.max_accel_mps2 * (1 - 0.5**4))


def test_following_a_leader_at_its_speed_holds_the_equilibrium_gap() -> None:
    """Same speed as the leader: a = 0 at s_e = (s0 + v T) / sqrt(1 - (v / v0)^4)."""
    agent, p = IdmAgent(), IdmParams()
    v, v0 = 8.0, 12.0
    s_e = (p.min_gap_m + v * p.headway_s) / math.sqrt(1 - (v / v0) ** p.exponent)
    assert agent._idm_accel(v, v0, s_e, v, p.min_gap_m) == pytest.approx(0.0, abs=1e-9)
    assert agent._idm_accel(v, v0, 0.8 * s_e, v, p.min_gap_m) < 0  # closer: falls back
    assert agent._idm_accel(v, v0, 1.25 * s_e, v, p.min_gap_m) > 0  # farther: closes up


@pytest.mark.parametrize("v_start", [6.0, 10.0, 13.9])
def test_stops_before_a_line_without_overshoot(v_start: float) -> None:
    """Integrated at the tick, the IDM against a standing constraint 60 m ahead comes to rest
    before it, within a metre of its standstill gap, and never brakes beyond 8 m/s^2."""
    agent, p = IdmAgent(), IdmParams()
    s, v, line_m, dt = 0.0, v_start, 60.0, 0.2
    decels = []
    for _ in range(400):
        a = float(np.clip(agent._idm_accel(v, 13.9, line_m - s, 0.0, p.line_min_gap_m), -8, 2))
        decels.append(-a)
        v_next = max(v + a * dt, 0.0)
        s += 0.5 * (v + v_next) * dt
        v = v_next
    assert v < 0.05
    assert line_m - 1.0 - p.line_min_gap_m < s < line_m
    assert max(decels) <= 8.0


@pytest.fixture(scope="module")
def straight():
    """The 1 km two-way street (the oncoming lane is drivable) and the route along it."""
    roadmap = RoadMap.load(net("straight_road"))
    return roadmap, resolve_route(roadmap, edges=["road"])


def _cars(route, specs: list[tuple[str, float, float, float, float]]) -> Actors:
    """Vehicles from (id, s, lateral, heading relative to the route, speed)."""
    xy, heading = [], []
    for _, s, lat, rel, _ in specs:
        h = route.heading_at(s)
        xy.append(route.point_at(s) + lat * np.array([-math.sin(h), math.cos(h)]))
        heading.append(h + rel)
    n = len(specs)
    return Actors(
        ids=np.array([sp[0] for sp in specs], dtype=object),
        kind=np.full(n, int(ActorKind.VEHICLE), dtype=np.int8),
        xy_m=np.array(xy).reshape(n, 2),
        heading_rad=np.array(heading),
        speed_mps=np.array([sp[4] for sp in specs], dtype=float),
        length_m=np.full(n, 4.5),
        width_m=np.full(n, 1.8),
        parked=np.zeros(n, dtype=bool),  # never read: the planner decides from what it sees
    )


def _plan(straight, specs, s_ego=100.0, v=10.0) -> LateralPlan | None:
    roadmap, route = straight
    actors = _cars(route, specs)
    planner = NudgePlanner(roadmap, route, EGO_L, EGO_W)
    prints = footprints(actors, route, s_ego)
    return planner.update(actors, s_ego, v, prints, lambda: (actors, prints))


@pytest.mark.parametrize("lateral_m", [-0.6, -1.2, -1.8])
def test_offset_just_clears_a_parked_car_by_the_clearance(straight, lateral_m: float) -> None:
    plan = _plan(straight, [("p", 160.0, lateral_m, 0.0, 0.0)])
    clearance = NudgeParams().clearance_m
    # The car's left side is at lateral + 0.9; the ego's right side passes clearance beyond.
    assert plan is not None
    assert plan.offset_m == pytest.approx(lateral_m + 0.9 + EGO_W / 2 + clearance, abs=0.02)
    # Full offset while the ego is beside the car (centre s within the car +- half the ego).
    beside = np.linspace(160.0 - 2.25 - 2.25, 160.0 + 2.25 + 2.25, 9)
    assert np.allclose(plan.offset_at(beside), plan.offset_m)
    assert plan.offset_at(plan.s0_m - 1.0) == 0.0 and plan.offset_at(plan.s3_m + 1.0) == 0.0


def test_ramp_keeps_the_lateral_acceleration_comfortable(straight) -> None:
    v = 12.0
    plan = _plan(straight, [("p", 200.0, -1.2, 0.0, 0.0)], s_ego=140.0, v=v)
    s = np.linspace(plan.s0_m, plan.s3_m, 2000)
    curvature = np.gradient(np.gradient(plan.offset_at(s), s), s)
    assert np.max(np.abs(curvature)) * v * v <= NudgeParams().lateral_accel_mps2 * 1.02
    assert plan.s1_m - plan.s0_m == pytest.approx(ramp_length_m(plan.offset_m, v, NudgeParams()))


def test_no_plan_for_a_car_clear_of_the_lane_or_one_that_blocks_it_whole(straight) -> None:
    assert _plan(straight, [("p", 160.0, -3.2, 0.0, 0.0)]) is None  # beside the lane: no need
    assert _plan(straight, [("p", 160.0, 0.0, 0.0, 0.0)]) is None  # centred: stop behind
    assert _plan(straight, [("p", 160.0, -1.2, 0.0, 6.0)]) is None  # moving: a leader


def test_waits_for_oncoming_traffic_and_queues(straight) -> None:
    parked = ("p", 160.0, -1.2, 0.0, 0.0)
    # Oncoming at 12 m/s in the other lane, 60 m beyond the car: it would meet the ego there.
    assert _plan(straight, [parked, ("o", 220.0, 3.2, math.pi, 12.0)]) is None
    # The same car 600 m away is no concern.
    assert _plan(straight, [parked, ("o", 760.0, 3.2, math.pi, 12.0)]) is not None
    # A second standing car right in front of the first, in the lane: a queue, no room to return.
    assert _plan(straight, [parked, ("q", 166.0, 0.0, 0.0, 0.0)]) is None


def test_a_pass_is_dropped_until_committed_and_kept_after(straight) -> None:
    roadmap, route = straight
    planner = NudgePlanner(roadmap, route, EGO_L, EGO_W)
    parked = _cars(route, [("p", 160.0, -1.2, 0.0, 0.0)])
    with_oncoming = _cars(route, [("p", 160.0, -1.2, 0.0, 0.0), ("o", 215.0, 3.2, math.pi, 12.0)])

    def step(actors, s):
        prints = footprints(actors, route, s)
        return planner.update(actors, s, 10.0, prints, lambda: (actors, prints))

    first = step(parked, 100.0)
    assert first is not None
    assert step(with_oncoming, first.s0_m + 1.0) is None  # ramping in, not yet beside: drop it
    again = step(parked, first.s0_m + 2.0)
    assert again is not None
    assert step(with_oncoming, again.s1_m - 1.0) is again  # beside the car: go on


NUDGE = """
[[scenario]]
name = "nudge"
net = "{net}"
ego = {{ edges = ["main0", "main1"], depart_pos_m = 20.0, depart_speed_mps = {v} }}
duration_s = 30.0
actor = [{{ kind = "parked", id = "parked_car", edge = "main0", pos_m = 120.0, lateral_m = {lat} }}]
"""


@pytest.fixture(scope="module")
def bridge(tmp_path_factory: pytest.TempPathFactory):
    roadmap = RoadMap.load(build_bridge_net(tmp_path_factory.mktemp("nets")))
    return roadmap, resolve_route(roadmap, edges=["WX", "XE"])


@pytest.mark.parametrize(
    ("crossing_lane", "ego_lane", "brakes"),
    [("SN_0", "WX_0", False), (":X_1_0", ":X_2_0", True)],  # a bridge; a crossroads at grade
)
def test_a_car_crossing_on_a_bridge_is_no_leader(bridge, crossing_lane, ego_lane, brakes) -> None:
    """A car crossing 12 m ahead over a bridge is no reason to brake; at a crossroads it is."""
    roadmap, route = bridge
    at = crossing_of(roadmap, crossing_lane, ego_lane)
    s_ego = route.project(at)[0] - 12.0
    ego = EgoState(route.point_at(s_ego), route.heading_at(s_ego), 10.0)
    car = Actors(
        ids=np.array(["crossing"], dtype=object),
        kind=np.array([int(ActorKind.VEHICLE)], dtype=np.int8),
        xy_m=at.reshape(1, 2),
        heading_rad=np.array([math.pi / 2]),  # northbound, across the ego's road
        speed_mps=np.array([10.0]),
        length_m=np.array([4.5]),
        width_m=np.array([1.8]),
        parked=np.zeros(1, dtype=bool),
    )
    agent = IdmAgent()
    agent.reset(ScenarioContext("bridge", roadmap, route, seed=1))
    seen = SumoEgoView(True, ego.xy_m.copy(), ego_lane, 10.0)
    plan = agent.act(Observation(Snapshot(0.0, 0, car, LightStates({}), seen), ego))
    assert (plan.speed_mps[0] < 9.0) == brakes


@pytest.mark.parametrize(("v", "lat"), [(11.0, -1.2), (4.0, -0.6)])
def test_idm_passes_a_parked_car_in_sumo(tmp_path, v: float, lat: float) -> None:
    text = NUDGE.format(net=net("two_way_stop_straight"), v=v, lat=lat)
    episode = run_one(text, "idm", tmp_path)
    result = evaluate(episode.log)
    assert result.metrics["collisions"] == 0 and result.metrics["off_road_s"] == 0
    assert family_outcome("nudge_parked_car", episode.log, result) == "passes"
    lateral = [episode.log.route.project(t.ego.xy_m)[1] for t in episode.log.ticks]
    assert 0.5 < max(lateral) < 2.0  # it moved over, and no further than needed


def test_idm_stops_behind_a_car_that_blocks_its_lane_in_sumo(tmp_path) -> None:
    text = NUDGE.format(net=net("two_way_stop_straight"), v=8.0, lat=0.0)
    episode = run_one(text, "idm", tmp_path)
    result = evaluate(episode.log)
    assert result.metrics["collisions"] == 0
    assert family_outcome("nudge_parked_car", episode.log, result) == "stuck"
    assert episode.log.ticks[-1].ego.speed_mps < 0.1


def test_idm_follows_a_leader_that_brakes_to_a_stop_and_goes_on(tmp_path) -> None:
    text = f"""
[[scenario]]
name = "stopping_leader"
net = "{net("straight_road")}"
ego = {{ edges = ["road"], depart_pos_m = 10.0, depart_speed_mps = 10.0 }}
duration_s = 40.0
[[scenario.actor]]
kind = "slow_vehicle"
id = "lead"
edge = "road"
pos_m = 50.0
speed_mps = 6.0
stop_after_m = 80.0
stop_s = 6.0
"""
    episode = run_one(text, "idm", tmp_path)
    result = evaluate(episode.log)
    assert result.metrics["collisions"] == 0
    lead = [t.actors.speed_mps[list(t.actors.ids).index("lead")] for t in episode.log.ticks]
    ego = np.array([t.ego.speed_mps for t in episode.log.ticks])
    assert min(lead) < 0.1 and lead[-1] > 5.0  # the leader stopped and went on
    assert ego.min() < 0.1 and ego[-1] > 4.0  # so did the ego, behind it


def test_idm_waits_before_a_junction_whose_far_side_is_blocked(tmp_path) -> None:
    """A car stands just past the junction on the ego's exit lane, green for the ego: it
    stops before the stop line instead of inside the junction, across crossing traffic."""
    text = f"""
[[scenario]]
name = "blocked_exit"
net = "{net("signalized_intersection")}"
warmup_s = 44.0
duration_s = 25.0
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_pos_m = 100, depart_speed_mps = 8 }}
actor = [{{ kind = "parked", id = "blocker", edge = "e_out", lane = 1, pos_m = 3.0 }}]
"""
    episode = run_one(text, "idm", tmp_path)
    log = episode.log
    s_line = next(s for s, link in log.route.links if link.tls_id)
    front = [log.route.project(t.ego.xy_m)[0] + 2.25 for t in log.ticks]
    assert evaluate(log).metrics["collisions"] == 0
    assert log.ticks[-1].ego.speed_mps < 0.1
    assert s_line - 3.0 < front[-1] <= s_line  # waiting at the line, not in the junction
