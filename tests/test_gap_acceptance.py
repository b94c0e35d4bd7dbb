"""idm's route lane changes wait for a gap (cosim.policy.agents.gap_acceptance), on real
networks that ship with SUMO: the held offset, the gap test, and closed loop in SUMO."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.metrics.outcome import evaluate
from cosim.metrics.stuck import lane_change_wait_ticks
from cosim.metrics.view import EpisodeView
from cosim.policy.agents.gap_acceptance import HeldChange, gap_accepted
from cosim.policy.agents.idm import IdmAgent
from cosim.policy.agents.lane_change import MIN_CHANGE_M, change_length_m, lane_changes
from cosim.sumo.home import sumo_home
from cosim.world.geometry import project_to_polyline
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route
from cosim.world.state import ActorKind
from tests.conftest import idm_passes_without_collision, vehicles_on_lanes

EGO_L, EGO_W = 4.5, 1.8
# Braunschweig: the route arrives in the right lane of edge 166445407 (78 m) and leaves it
# from the left one, so its path blends over that edge.
BS3D = "tools/game/bs3d/bs.net.xml"
EDGES = ["38167738#8", "61734682#2", "61734682#3", "166445407", "29136063#0"]
ARRIVAL, TARGET, APPROACH = "166445407_0", "166445407_1", "61734682#3_1"


@pytest.fixture(scope="module")
def bs3d():
    rm = RoadMap.load(sumo_home() / BS3D)
    route = resolve_route(rm, edges=EDGES)
    change = next(c for c in lane_changes(route, rm) if c.target_lane == TARGET)
    return rm, route, HeldChange.of(rm, route, change)


def _ego_point(route, held: HeldChange, s: float) -> np.ndarray:
    heading = route.heading_at(s)
    left = np.array([-math.sin(heading), math.cos(heading)])
    return route.point_at(s) + float(held.offset_at(s)) * left


def _off_lane_m(rm: RoadMap, lane_id: str, xy: np.ndarray) -> float:
    lane = rm.lanes[lane_id]
    return abs(project_to_polyline(lane.centerline_m, lane.s_m, xy)[1])


def test_a_held_change_keeps_the_ego_on_its_lane_then_moves_it_over(bs3d):
    rm, route, held = bs3d
    change = held.change
    # Held: on the arrival lane over the whole edge, while the route's path crosses over.
    for s in np.linspace(change.start_s_m, change.end_s_m - 1.0, 30):
        assert _off_lane_m(rm, ARRIVAL, _ego_point(route, held, s)) < 0.25
    assert _off_lane_m(rm, ARRIVAL, route.point_at(change.end_s_m - 20.0)) > 2.5
    # Released 20 m into the edge at 10 m/s: over the span its speed allows, then on the target.
    s_r = change.start_s_m + 20.0
    moving = held.release_at(s_r, 10.0)
    assert moving is not None and moving.span_m == pytest.approx(change_length_m(3.3, 10.0), 0.02)
    assert float(moving.offset_at(s_r)) == pytest.approx(float(held.offset_at(s_r)), abs=1e-9)
    assert _off_lane_m(rm, ARRIVAL, _ego_point(route, moving, s_r + 1.0)) < 0.25
    for s in np.linspace(s_r + moving.span_m, change.end_s_m - 0.5, 10):
        assert _off_lane_m(rm, TARGET, _ego_point(route, moving, s)) < 0.25
    # Half way through its span it is half way over.
    half = _ego_point(route, moving, s_r + 0.5 * moving.span_m)
    assert _off_lane_m(rm, ARRIVAL, half) == pytest.approx(1.65, abs=0.3)
    # From a standstill at the waiting point the change still fits the edge; later it does not.
    assert held.release_at(held.wait_s_m, 0.0).span_m == pytest.approx(MIN_CHANGE_M)
    assert held.release_at(held.wait_s_m + 2.0, 0.0) is None


def test_the_clearance_to_a_car_in_the_target_lane_closes_as_the_ego_moves_over(bs3d):
    # What decides whether a change under way may still stop for a closed gap: the side
    # clearance between the ego on its plan and a car centred in the target lane, the lanes'
    # 3.3 m apart less one car width on the arrival lane, -1 width once over.
    rm, route, held = bs3d
    s_r = held.change.start_s_m + 20.0
    moving = held.release_at(s_r, 5.0)
    assert moving is not None
    apart_m = 3.3 - EGO_W
    assert moving.clearance_to_target_m(s_r, EGO_W) == pytest.approx(apart_m, abs=0.15)
    assert moving.clearance_to_target_m(s_r + moving.span_m, EGO_W) == pytest.approx(
        -EGO_W, abs=0.15
    )
    half = moving.clearance_to_target_m(s_r + 0.5 * moving.span_m, EGO_W)
    assert half == pytest.approx(0.5 * (apart_m - EGO_W), abs=0.2)
    along = np.linspace(s_r, s_r + moving.span_m, 20)
    clear = [moving.clearance_to_target_m(float(x), EGO_W) for x in along]
    assert np.all(np.diff(clear) <= 1e-9)  # it only closes


def test_the_gap_is_judged_by_the_braking_it_asks_for(bs3d):
    rm, _, held = bs3d
    agent = IdmAgent()
    p = agent.params
    lane = rm.lanes[ARRIVAL]
    at = 20.0  # the ego 20 m into the edge, on its arrival lane, at 10 m/s
    ego_xy = np.array([np.interp(at, lane.s_m, lane.centerline_m[:, k]) for k in (0, 1)])

    def accepted(cars, kind=ActorKind.VEHICLE) -> bool:
        actors = vehicles_on_lanes(rm, cars, kind)
        return gap_accepted(
            rm,
            list(held.frames),
            actors,
            np.arange(len(actors)),
            ego_xy,
            10.0,
            13.9,
            EGO_L,
            lambda v, v0, gap, v_lead: agent._idm_accel(v, v0, gap, v_lead, p.min_gap_m),
        )

    assert accepted([])
    assert not accepted([(TARGET, at, 10.0)])  # beside it
    assert not accepted([(TARGET, at + 3.0, 10.0)])  # overlapping, a little ahead
    assert not accepted([(TARGET, at + 8.0, 10.0)])  # 3.5 m ahead at its speed: too close
    assert accepted([(TARGET, at + 30.0, 10.0)])  # room to follow it
    assert not accepted([(TARGET, at + 25.0, 0.0)])  # standing there: a hard stop
    assert accepted([(TARGET, at - 40.0, 10.0)])  # far behind at its speed
    assert not accepted([(TARGET, at - 12.0, 14.0)])  # close behind and faster: it would brake
    # The lane the target lane continues from counts too: a car there coming up fast.
    assert not accepted([(APPROACH, rm.lanes[APPROACH].s_m[-1] - 2.0, 15.0)])
    assert accepted([(APPROACH, rm.lanes[APPROACH].s_m[-1] - 60.0, 10.0)])
    # A car in the ego's own lane is the band's business, and a pedestrian is none of this.
    assert accepted([(ARRIVAL, at + 3.0, 10.0)])
    assert accepted([(TARGET, at, 1.0)], kind=ActorKind.PEDESTRIAN)


A10KW_ROUTE = """
[[scenario]]
name = "a10kw_signals_53_002"
net = "sumo://tools/game/A10KW/osm.net.xml"
warmup_s = 30
seed = 53
duration_s = 270
ego = { edges = ["256366925", "240042192#0", "151495015", "253109038", "253109040", "4935289", "253109041", "253109045", "253109042", "253109039", "253109043"], depart_pos_m = 40, depart_speed_mps = 5 }
traffic = { random = { period_s = 3, seed = 53002, end_s = 360 } }
"""  # noqa: E501


def test_idm_changes_lanes_behind_the_platoon_beside_it(tmp_path):
    """Generated route a10kw_signals_53_002: the route changes lanes along the 69 m edge
    253109038 while a platoon at 12 m/s drives beside the ego in the target lane. idm moved
    over as the path was drawn, braked at 7.9 m/s^2 for the car ahead, and the one behind hit
    it. Now it keeps its lane, slows, and moves over behind the platoon."""
    log = idm_passes_without_collision(A10KW_ROUTE, tmp_path)
    assert evaluate(log).metrics["max_abs_accel_mps2"] < 4.0
    # It was on edge 253109038 beside a car in the target lane, in its own lane.
    rm = log.roadmap
    beside = 0
    for tick in log.ticks:
        ego_lane = rm.nearest_vehicle_lane(tick.ego.xy_m, tick.ego.heading_rad)[0]
        if ego_lane != "253109038_0":
            continue
        actors = tick.actors
        for i in range(len(actors)):
            lane_i = rm.nearest_vehicle_lane(actors.xy_m[i], actors.heading_rad[i])[0]
            if lane_i == "253109038_1" and np.linalg.norm(actors.xy_m[i] - tick.ego.xy_m) < 5.0:
                beside += 1
    assert beside > 0


WAIT_ROUTE = """
[[scenario]]
name = "ingolstadt_signals_103_005"
net = "sumo://tools/game/fkk_in/ingolstadt.net.xml.gz"
warmup_s = 30
seed = 103
duration_s = 170
ego = { edges = ["737320747#4", "737320747#4.146", "28639688#1", "28639688#2", "28639688#3", "24890429#2", "32253508"], depart_pos_m = 40, depart_speed_mps = 5 }
traffic = { random = { period_s = 3, seed = 103005, end_s = 260 } }
"""  # noqa: E501


def test_a_wait_for_a_gap_beside_moving_traffic_is_no_stuck(tmp_path):
    """Generated route ingolstadt_signals_103_005: on 28639688#2 the route moves one lane
    over, where cars pass at 11-15 m/s; idm waits at its waiting point for 10 s, then moves
    over and completes the route. The judge once called the wait `stuck`. Since a standing
    ego lets SUMO's cars go (Session.move_ego), a car crawling behind the ego in the target
    lane drives on just after the change is released, and one at 11 m/s follows it: idm once
    went on moving over behind the first and was hit by the second. A change under way now
    stops for a gap that closes while the ego can still stand short of the target lane."""
    log = idm_passes_without_collision(WAIT_ROUTE, tmp_path)
    speeds = np.array([t.ego.speed_mps for t in log.ticks])
    standing = np.flatnonzero(speeds < 0.5)
    waits = lane_change_wait_ticks(EpisodeView(log))[standing]
    assert waits.sum() * log.tick_s > 8.0  # it stood beside moving traffic that long
