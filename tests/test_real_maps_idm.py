"""The reference driver on real networks that ship inside eclipse-sumo: vehicles standing inside
a junction judged by their own connection (RiLSA1), tight junction turns (A10KW), and routes no
car can drive left out of generated suites."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.loop.closed_loop import ClosedLoop
from cosim.metrics.outcome import evaluate
from cosim.policy.agents.idm import IdmAgent, IdmParams, speed_profile
from cosim.policy.agents.junction_paths import Relation, relation
from cosim.policy.agents.nudge import Footprint, footprints
from cosim.policy.api import Observation, ScenarioContext
from cosim.scenario.variations import load_scenarios
from cosim.sumo.home import sumo_home
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route
from cosim.world.state import ActorKind, Actors, EgoState, LightStates, Snapshot, SumoEgoView
from tests.conftest import idm_passes_without_collision

RILSA1 = "tools/sumolib/scenario/scenarios/RiLSA1/rilsa1.net.xml"
A10KW = "tools/game/A10KW/osm.net.xml"
EGO_L, EGO_W = 4.5, 1.8


@pytest.fixture(scope="module")
def rilsa() -> RoadMap:
    return RoadMap.load(sumo_home() / RILSA1)


def test_right_of_way_between_connections_comes_from_the_network(rilsa):
    # RiLSA1's four-arm signalised junction "0"; the ego goes straight on from west to east.
    ego = rilsa.link_between("wm_1", "me_1")
    assert relation(rilsa, ego, ego) is Relation.SAME_PATH
    assert relation(rilsa, ego, rilsa.link_between("sm_1", "me_1")) is Relation.SAME_PATH
    # The oncoming left turn crosses the ego's path and gives way to it.
    assert relation(rilsa, ego, rilsa.link_between("em_2", "ms_1")) is Relation.EGO_FIRST
    # Oncoming straight on and the ego's own right turn's neighbour do not meet it.
    assert relation(rilsa, ego, rilsa.link_between("em_1", "mw_1")) is Relation.APART
    # ... and the ego's left turn gives way to the oncoming straight on.
    left = rilsa.link_between("wm_2", "mn_1")
    assert relation(rilsa, left, rilsa.link_between("em_1", "mw_1")) is Relation.OTHER_FIRST


def _car_at_lane_end(
    rm: RoadMap, lane_id: str, speed_mps: float, shift_to_ego_path_m: float = 0.0
) -> Actors:
    """A car whose front bumper is at the end of a lane (SUMO's waiting position on an
    internal lane), heading along its last segment; moved towards the ego's path (the car
    stands on the left of the ego's route wm -> me, whose heading is east: towards -y)."""
    pts = rm.lanes[lane_id].centerline_m
    d = pts[-1] - pts[-2]
    heading = math.atan2(d[1], d[0])
    along = np.array([math.cos(heading), math.sin(heading)])
    centre = pts[-1] - 0.5 * EGO_L * along - np.array([0.0, shift_to_ego_path_m])
    return Actors(
        ids=np.array(["turner"], dtype=object),
        kind=np.array([int(ActorKind.VEHICLE)], dtype=np.int8),
        xy_m=centre[None],
        heading_rad=np.array([heading]),
        speed_mps=np.array([speed_mps]),
        length_m=np.array([EGO_L]),
        width_m=np.array([EGO_W]),
        parked=np.zeros(1, dtype=bool),
    )


def _leader_gap(rm: RoadMap, actors: Actors) -> tuple[tuple[float, float], Footprint]:
    """The gap idm keeps to the nearest actor, the ego 10 m before the stop line at 6 m/s."""
    route = resolve_route(rm, edges=["wm", "me"])
    agent = IdmAgent()
    agent.reset(ScenarioContext("rilsa", rm, route, 0))
    s_line = route.links[0][0]
    s = s_line - 10.0 - EGO_L / 2
    ego = EgoState(route.point_at(s), route.heading_at(s), 6.0)
    snap = Snapshot(
        0.0, 0, actors, LightStates({"0": "G" * 20}), SumoEgoView(True, ego.xy_m, "", 6)
    )
    prints = footprints(actors, route, s)
    assert prints[0].s_min_m > s_line  # inside the junction
    leader = agent._leader_gap(
        Observation(snap, ego), np.arange(len(actors)), prints, s + 2.25, None
    )
    return (leader.gap_m, leader.speed_mps), prints[0]


def test_a_left_turner_waiting_for_the_ego_beside_its_path_is_no_leader(rilsa):
    # The deadlock of a generated RiLSA1 route: the oncoming left turner stands at its waiting
    # point with its box 0.3 m from the ego's side (inside the band's margin); it waits for the
    # ego, and an ego that waited for it waited for ever.
    (gap, _), fp = _leader_gap(rilsa, _car_at_lane_end(rilsa, ":0_5_0", 0.0))
    assert EGO_W / 2 < fp.lat_min_m < EGO_W / 2 + IdmParams().band_margin_m
    assert gap == np.inf
    # The same car moving crosses the ego's path: it is followed (here, stopped for).
    (gap, _), _ = _leader_gap(rilsa, _car_at_lane_end(rilsa, ":0_5_0", 3.0))
    assert np.isfinite(gap)
    # Standing half a metre further over, its box is in the ego's way: a leader again.
    (gap, _), fp = _leader_gap(rilsa, _car_at_lane_end(rilsa, ":0_5_0", 0.0, 0.5))
    assert fp.lat_min_m < EGO_W / 2 + IdmParams().waiting_clearance_m
    assert np.isfinite(gap)


def test_a_car_standing_on_the_egos_own_connection_is_a_leader(rilsa):
    (gap, _), _ = _leader_gap(rilsa, _car_at_lane_end(rilsa, ":0_10_0", 0.0))
    assert np.isfinite(gap)


def test_a_car_beyond_the_route_end_is_judged_on_the_road_straight_on(rilsa):
    # Past its end the route goes straight on: a car 20 m beyond it and 8 m to the side is
    # 8 m to the side (the end point itself once gave it a footprint from -20 to +20 m, and
    # the ego stopped short of its route's end for a car on another road).
    route = resolve_route(rilsa, edges=["wm", "me"])
    heading = route.heading_at(route.length_m)
    along = np.array([math.cos(heading), math.sin(heading)])
    left = np.array([-along[1], along[0]])
    centre = route.point_at(route.length_m) + 20.0 * along + 8.0 * left
    car = Actors(
        ids=np.array(["beyond"], dtype=object),
        kind=np.array([int(ActorKind.VEHICLE)], dtype=np.int8),
        xy_m=centre[None],
        heading_rad=np.array([heading + 0.5 * math.pi]),
        speed_mps=np.zeros(1),
        length_m=np.array([EGO_L]),
        width_m=np.array([EGO_W]),
        parked=np.zeros(1, dtype=bool),
    )
    (fp,) = footprints(car, route, route.length_m - 30.0)
    assert route.length_m + 17.0 < fp.s_min_m < fp.s_max_m < route.length_m + 23.0
    assert 5.5 < fp.lat_min_m < fp.lat_max_m < 10.5


def _rilsa_route(name: str, edges: list[str], seed: int, traffic_seed: int) -> str:
    """A generated RiLSA1 route as `cosim generate` writes it."""
    return f"""
[[scenario]]
name = "{name}"
net = "sumo://{RILSA1}"
warmup_s = 30
seed = {seed}
duration_s = 230
ego = {{ edges = {edges!r}, depart_pos_m = 40, depart_speed_mps = 5 }}
traffic = {{ random = {{ period_s = 3, seed = {traffic_seed}, end_s = 320 }} }}
""".replace("'", '"')


RILSA_ROUTE = _rilsa_route("rilsa1_left_turner", ["wm", "me"], 11, 11001)


def test_idm_passes_a_turning_car_that_waits_for_it_in_sumo(tmp_path):
    """Generated route rilsa1_signals_11_001: the ego once waited at the line for ever."""
    log = idm_passes_without_collision(RILSA_ROUTE, tmp_path)
    # The situation happened: while the ego drove through the junction, a vehicle stood
    # beside its path, inside the band's margin.
    half_band = EGO_W / 2 + IdmParams().band_margin_m
    s_line = log.route.links[0][0]
    beside = 0
    for tick in log.ticks:
        s, _, _ = log.route.project(tick.ego.xy_m)
        standing = tick.actors.select(tick.actors.speed_mps < 0.3)
        if tick.ego.speed_mps < 1.0 or not len(standing) or not s_line < s < s_line + 25:
            continue
        for fp in footprints(standing, log.route, s):
            near_s = fp.s_min_m - 3.0 < s < fp.s_max_m + 3.0
            beside += near_s and EGO_W / 2 < min(abs(fp.lat_min_m), abs(fp.lat_max_m)) < half_band
    assert beside > 0


TURN_ROUTE = f"""
[[scenario]]
name = "a10kw_tight_turn"
net = "sumo://{A10KW}"
warmup_s = 0
duration_s = 90
ego = {{ edges = ["151495016#0", "308396219", "256366921#0", "38234312", "225981818#1"], depart_pos_m = 37.3, depart_speed_mps = 5 }}
"""  # noqa: E501


def test_idm_holds_its_path_and_curve_speed_in_a_5_m_radius_turn(tmp_path):
    """A10KW, the right turn of a generated route (radius 5.6 m at its tightest): idm once
    entered it 1 m/s above its own curve speed and ran 0.76 m inside the path, its wheel off
    the road. Each plan started from where the ego was, so the tracker's small errors added
    up; now the plan goes on from where the last one put the ego."""
    path = tmp_path / "s.toml"
    path.write_text(TURN_ROUTE)
    log = ClosedLoop(load_scenarios(path)[0], IdmAgent(), tmp_path / "run").run().log
    result = evaluate(log)
    assert result.outcome == "passes" and result.metrics["off_road_s"] == 0.0
    route = log.route
    profile_s, profile_mps = speed_profile(route, IdmParams())
    s_turn = 729.5  # the tightest point of the turn
    lateral, over = [], []
    for tick in log.ticks:
        s, lat, _ = route.project(tick.ego.xy_m)
        if abs(s - s_turn) < 15.0:
            lateral.append(abs(lat))
            over.append(tick.ego.speed_mps - np.interp(s, profile_s, profile_mps))
    assert len(lateral) > 10
    assert max(lateral) < 0.6
    assert max(over) < 0.3


def test_generate_leaves_out_a_turnaround_that_sumo_calls_a_left_turn():
    from cosim.scenario.generate import _acceptable

    rm = RoadMap.load(sumo_home() / A10KW)
    # Junction 59909485: 225981818#3 back onto the other carriageway, 180 degrees between
    # lanes 5 m apart (tighter than a car turns); SUMO names the connection 'l'.
    turnaround = resolve_route(rm, edges=["225981818#3", "-256366931#3"])
    assert [lk.direction for _, lk in turnaround.links] == ["l"]
    assert not _acceptable(turnaround)
    right_turn = resolve_route(rm, edges=["38234312", "225981818#1"])
    assert _acceptable(right_turn)


BS3D = "tools/game/bs3d/bs.net.xml"
# Braunschweig's 3D-game network: the route arrives in the right lane of edge 166445407 and
# leaves it from the left one for its left turn, so its path changes lanes along that edge.
MERGE_EDGES = ["38167738#8", "61734682#2", "61734682#3", "166445407", "29136063#0"]
MERGE_ROUTE = f"""
[[scenario]]
name = "bs3d_lane_change"
net = "sumo://{BS3D}"
duration_s = 60.0
ego = {{ edges = {MERGE_EDGES}, depart_pos_m = 20.0, depart_speed_mps = 11.0 }}
[[scenario.actor]]
kind = "slow_vehicle"
edges = ["61734682#2", "61734682#3", "166445407", "29136063#0"]
lane = 1
pos_m = 6.0
speed_mps = 8.0
""".replace("'", '"')


def _car_on_lane(
    rm: RoadMap, lane_id: str, pos_m: float, speed_mps: float, turned_rad: float = 0.0
) -> Actors:
    lane = rm.lanes[lane_id]
    xy = (
        np.interp(pos_m, lane.s_m, lane.centerline_m[:, 0]),
        np.interp(pos_m, lane.s_m, lane.centerline_m[:, 1]),
    )
    d = lane.centerline_m[1] - lane.centerline_m[0]
    return Actors(
        ids=np.array(["other"], dtype=object),
        kind=np.array([ActorKind.VEHICLE], dtype=np.int8),
        xy_m=np.array([xy]),
        heading_rad=np.array([math.atan2(d[1], d[0]) + turned_rad]),
        speed_mps=np.array([speed_mps]),
        length_m=np.array([EGO_L]),
        width_m=np.array([EGO_W]),
        parked=np.zeros(1, dtype=bool),
    )


def test_a_car_in_the_lane_the_route_changes_into_is_a_leader_when_they_would_meet():
    from cosim.policy.agents.lane_change import lane_changes, merge_leader

    rm = RoadMap.load(sumo_home() / BS3D)
    route = resolve_route(rm, edges=MERGE_EDGES)
    change = next(c for c in lane_changes(route, rm) if c.target_lane == "166445407_1")
    assert change.lanes_apart_m == pytest.approx(3.3, abs=0.1)
    s_ego = change.start_s_m + 5.0  # just into the change, at 10 m/s

    def gap(lane_id: str, pos_m: float, speed_mps: float, turned_rad: float = 0.0) -> float:
        car = _car_on_lane(rm, lane_id, pos_m, speed_mps, turned_rad)
        found, _ = merge_leader([change], route, rm, car, np.array([0]), s_ego, 10.0, EGO_L, EGO_W)
        return found

    # Level with the ego in the target lane at its speed: they would meet over the line.
    assert gap("166445407_1", 5.0, 10.0) == 0.0
    # Ahead and slower: met over the line too, a leader at its distance.
    assert 10.0 < gap("166445407_1", 20.0, 6.0) < 16.0
    # Far ahead and as fast, or far behind and slower: never beside it while it moves over.
    assert gap("166445407_1", 60.0, 10.0) == np.inf
    assert gap("61734682#3_1", 40.0, 2.0) == np.inf
    # In the lane the ego drives in (the band's business), or heading the other way.
    assert gap("166445407_0", 20.0, 10.0) == np.inf
    assert gap("166445407_1", 5.0, 10.0, turned_rad=math.pi) == np.inf


def test_idm_lets_a_car_in_the_lane_it_changes_into_go_first(tmp_path):
    """The car drives a little ahead in the left lane, slower, and turns left too: idm once
    moved over into it (a collision at 18 s); now it falls in behind it and follows."""
    idm_passes_without_collision(MERGE_ROUTE, tmp_path)


QUEUE_ROUTE = f"""
[[scenario]]
name = "a10kw_signals_41_003"
net = "sumo://{A10KW}"
warmup_s = 30
seed = 41
duration_s = 250
ego = {{ edges = ["240042192#0", "151495015", "253109038", "253109040", "4935289", "253109041", "253109045", "253109042", "253109039", "253109043", "4935288", "240042194#0"], depart_pos_m = 40, depart_speed_mps = 5 }}
traffic = {{ random = {{ period_s = 3, seed = 41003, end_s = 340 }} }}
"""  # noqa: E501


def test_idm_leaves_the_left_turn_queue_its_route_ends_in(tmp_path):
    """Generated route a10kw_signals_41_003: the route's last edge carries it in the left-turn
    lane, where SUMO's cars stand for the whole run; idm stood behind them until the time ran
    out. Now it moves two lanes over on the way up and completes the route."""
    log = idm_passes_without_collision(QUEUE_ROUTE, tmp_path)
    rm = RoadMap.load(sumo_home() / A10KW)
    last = rm.lanes["240042194#0_0"]
    s_end, _, _ = log.route.project(last.centerline_m[-1])
    lanes_at_end = {
        rm.nearest_vehicle_lane(t.ego.xy_m, t.ego.heading_rad)[0]
        for t in log.ticks
        if s_end - 20.0 < log.route.project(t.ego.xy_m)[0] < s_end - 5.0
    }
    assert lanes_at_end and "240042194#0_2" not in lanes_at_end


INGOLSTADT = "tools/game/fkk_in/ingolstadt.net.xml.gz"
BLOCKED_ROUTE = f"""
[[scenario]]
name = "ingolstadt_signals_53_001"
net = "sumo://{INGOLSTADT}"
warmup_s = 30
seed = 53
duration_s = 190
ego = {{ edges = ["29119850", "29119850.76", "gneE12", "54169280#0", "54169280#1", "54169280#2"], depart_pos_m = 11.6, depart_speed_mps = 5 }}
traffic = {{ random = {{ period_s = 3, seed = 53001, end_s = 280 }} }}
"""  # noqa: E501


def test_idm_waits_before_a_junction_a_standing_car_blocks(tmp_path):
    """Generated route ingolstadt_signals_53_001: at the green, a car of SUMO's stands in the
    ego's path inside junction gneJ21, 29 m ahead, and idm waits before the line (it does not
    enter a junction it cannot clear), then completes the route. The wait was 23 s while
    SUMO's car waited for the standing ego too; since a standing ego asks SUMO for no passage
    (Session.move_ego) it is a few seconds. The judge explains the wait, however long
    (tests/test_metrics.py has one of 15 s)."""
    from cosim.metrics.stuck import blocked_junction_ticks
    from cosim.metrics.view import EpisodeView

    log = idm_passes_without_collision(BLOCKED_ROUTE, tmp_path)
    view = EpisodeView(log)
    waited = blocked_junction_ticks(view) & (view.ego_speed_mps < 0.5)
    assert waited.sum() * log.tick_s >= 1.0


STANDING_ROUTE = _rilsa_route("rilsa1_signals_103_003", ["sm", "mn"], 103, 103003)


def test_a_car_that_waits_for_the_standing_ego_inside_the_junction_goes_on(tmp_path):
    """Generated route rilsa1_signals_103_003: a left turner of SUMO's (em -> ms) stops at its
    waiting point inside junction 0 with its box across the ego's path, as the ego stops at
    the red. At the green it waited for the ego, which stood for it, until the run's end. A
    standing ego asks SUMO for no passage now, so the car turns and the ego follows."""
    log = idm_passes_without_collision(STANDING_ROUTE, tmp_path)
    # The situation happened: the ego stopped before the line while a standing car's box lay
    # across its path inside the junction.
    s_line = log.route.links[0][0]
    blocked = 0
    for tick in log.ticks:
        s, _, _ = log.route.project(tick.ego.xy_m)
        standing = tick.actors.select(tick.actors.speed_mps < 0.1)
        if tick.ego.speed_mps > 1.0 or not len(standing) or not s_line - 6.0 < s < s_line:
            continue
        for fp in footprints(standing, log.route, s):
            in_junction = s_line < fp.s_min_m < s_line + 20.0
            blocked += in_junction and fp.lat_min_m < EGO_W / 2 and fp.lat_max_m > -EGO_W / 2
    assert blocked > 0


DRT = "tools/game/DRT/osm.net.xml"
DRT_EDGES = ["142575693#1", "142575693#2", "142575693#3", "142575693#4", "142575693#5",
             "143308546#13", "143308546#14", "143308546#15", "670062902#2", "670062902#3",
             "143308587#0", "24214694#3", "24214694#4", "24214694#5", "190083618#0",
             "326994261#0"]  # fmt: skip
SQUEEZE_ROUTE = f"""
[[scenario]]
name = "drt_signals_139_007"
net = "sumo://{DRT}"
warmup_s = 30
seed = 139
duration_s = 160
ego = {{ edges = {DRT_EDGES!r}, depart_pos_m = 30.8, depart_speed_mps = 5 }}
traffic = {{ random = {{ period_s = 3, seed = 139007, end_s = 540 }} }}
""".replace("'", '"')


def test_idm_edges_past_a_car_that_waits_for_it_close_beside_its_path(tmp_path):
    """Generated route drt_signals_139_007: inside a junction a car of SUMO's stands at its
    waiting point for the ego (the table gives the ego the right of way), its box 1.06 m from
    the path's centre, 0.04 m inside idm's waiting clearance. idm stood for it and it for idm,
    119 s, until SUMO took the car away, twice: the route took 353 s. idm now edges past
    where the boxes it sweeps keep 0.1 m clear (agents.squeeze), well within 160 s."""
    from cosim.policy.agents.squeeze import SQUEEZE_SPEED_MPS

    log = idm_passes_without_collision(SQUEEZE_ROUTE, tmp_path)
    # The situation happened: the ego passed at a crawl a standing car whose box lay inside
    # the waiting clearance beside its path.
    near = EGO_W / 2 + IdmParams().waiting_clearance_m
    passed = 0
    for tick in log.ticks:
        s, _, _ = log.route.project(tick.ego.xy_m)
        standing = tick.actors.select(tick.actors.speed_mps < 0.1)
        if not 0.1 < tick.ego.speed_mps <= SQUEEZE_SPEED_MPS + 0.2 or not len(standing):
            continue
        for fp in footprints(standing, log.route, s):
            beside = fp.s_min_m - EGO_L < s < fp.s_max_m + EGO_L
            close = EGO_W / 2 < min(abs(fp.lat_min_m), abs(fp.lat_max_m)) < near
            passed += beside and close and fp.lat_min_m * fp.lat_max_m > 0
    assert passed > 0
