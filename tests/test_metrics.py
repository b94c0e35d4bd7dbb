"""Golden episode logs on real SUMO networks, hand-built tick by tick, with the expected numbers.

Ego poses lie on the route centreline at chosen route positions; actors and light strings are
placed by hand. Route s is the arc length along the route; the ego front is 2.25 m ahead of its
centre (4.5 m box).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import sumo
from conftest import build_bridge_net, crossing_of

from cosim.metrics import check_expectations, evaluate, outcome_of, registered
from cosim.metrics.signals import COMFORT_DECEL_MPS2
from cosim.sumo.netbuild import build_net
from cosim.world.episode import EgoDimensions, EpisodeLog, SumoHealth, TickRecord
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute, resolve_route
from cosim.world.state import ActorKind, Actors, EgoState, LightStates, SumoEgoView

DT = 0.2
HALF_L = 2.25
CROSS_NET = Path(sumo.SUMO_HOME) / "tools" / "game" / "cross" / "cross.net.xml"
TLS, LINK = "0", 7  # the cross net's signal for 1si_1 -> 2o_0 (straight on, eastbound)


@pytest.fixture(scope="module")
def cross() -> tuple[RoadMap, EgoRoute]:
    rm = RoadMap.load(CROSS_NET)
    return rm, resolve_route(rm, edges=["1si", "2o"])


@pytest.fixture(scope="module")
def stop_net(tmp_path_factory: pytest.TempPathFactory) -> tuple[RoadMap, EgoRoute]:
    """A priority_stop crossroads: the minor road S->N has a stop sign at the junction."""
    src = tmp_path_factory.mktemp("nets") / "stopx"
    src.mkdir()
    (src / "stopx.nod.xml").write_text(
        '<nodes><node id="W" x="0" y="100"/><node id="J" x="100" y="100" type="priority_stop"/>'
        '<node id="E" x="200" y="100"/><node id="S" x="100" y="0"/>'
        '<node id="N" x="100" y="200"/></nodes>'
    )
    (src / "stopx.edg.xml").write_text(
        '<edges><edge id="WJ" from="W" to="J" priority="2"/><edge id="JE" from="J" to="E" '
        'priority="2"/><edge id="SJ" from="S" to="J" priority="1"/>'
        '<edge id="JN" from="J" to="N" priority="1"/></edges>'
    )
    rm = RoadMap.load(build_net(src, src / "stopx.net.xml"))
    return rm, resolve_route(rm, edges=["SJ", "JN"])


@pytest.fixture(scope="module")
def bridge_net(tmp_path_factory: pytest.TempPathFactory) -> tuple[RoadMap, EgoRoute]:
    rm = RoadMap.load(build_bridge_net(tmp_path_factory.mktemp("nets")))
    return rm, resolve_route(rm, edges=["WX", "XE"])


# ------------------------------------------------------------------ log building


def actors(*rows: dict) -> Actors:
    """Actors from dicts with id, xy, heading, speed and optional kind/length/width/parked."""
    if not rows:
        return Actors.empty()
    return Actors(
        ids=np.array([r["id"] for r in rows], dtype=object),
        kind=np.array([r.get("kind", ActorKind.VEHICLE) for r in rows], dtype=np.int8),
        xy_m=np.array([r["xy"] for r in rows], dtype=float),
        heading_rad=np.array([r["heading"] for r in rows], dtype=float),
        speed_mps=np.array([r.get("speed", 0.0) for r in rows], dtype=float),
        length_m=np.array([r.get("length", 4.5) for r in rows], dtype=float),
        width_m=np.array([r.get("width", 1.8) for r in rows], dtype=float),
        parked=np.array([r.get("parked", False) for r in rows], dtype=bool),
    )


def car_on_route(route: EgoRoute, aid: str, s: float, speed: float = 0.0, **kw) -> dict:
    return {
        "id": aid,
        "xy": route.point_at(s),
        "heading": route.heading_at(s),
        "speed": speed,
        **kw,
    }


def make_log(
    roadmap: RoadMap,
    route: EgoRoute,
    s_m: list[float] | np.ndarray,
    speed_mps: list[float] | np.ndarray | float,
    *,
    lateral_m: list[float] | np.ndarray | float = 0.0,
    actors_at=None,
    light_at=None,
    health_at=None,
    stuck_after_s: float = 10.0,
) -> EpisodeLog:
    """Ego centre at route s_m[i] (+ lateral_m to its left) at tick i; callbacks give the rest."""
    n = len(s_m)
    speeds = np.broadcast_to(np.asarray(speed_mps, dtype=float), (n,))
    lats = np.broadcast_to(np.asarray(lateral_m, dtype=float), (n,))
    ticks = []
    for i in range(n):
        h = route.heading_at(float(s_m[i]))
        xy = route.point_at(float(s_m[i])) + lats[i] * np.array([-np.sin(h), np.cos(h)])
        ego = EgoState(xy_m=xy, heading_rad=h, speed_mps=float(speeds[i]))
        ticks.append(
            TickRecord(
                tick=i,
                time_s=i * DT,
                ego=ego,
                actors=actors_at(i) if actors_at else Actors.empty(),
                lights=LightStates({TLS: light_at(i)}) if light_at else LightStates({}),
                sumo_ego=SumoEgoView(True, xy.copy(), "", float(speeds[i])),
                health=health_at(i) if health_at else SumoHealth(),
            )
        )
    return EpisodeLog("golden", roadmap, route, EgoDimensions(), DT, ticks, stuck_after_s)


def light(letter: str) -> str:
    """The cross net's 12-link state with the ego's link showing `letter`."""
    return "r" * LINK + letter + "r" * (11 - LINK)


def drive(s0: float, v: float, n: int) -> np.ndarray:
    """n ticks at constant speed v from s0."""
    return s0 + v * DT * np.arange(n)


def events(result, kind: str) -> list:
    return [e for e in result.events if e.kind == kind]


# ------------------------------------------------------------------ baseline


def test_clean_drive_through_green_passes(cross):
    rm, route = cross
    s = drive(10.0, 10.0, 30)
    s = np.append(s, np.arange(s[-1] + 2.0, route.length_m - 1.0, 2.0))  # to the route's end
    res = evaluate(make_log(rm, route, s, 10.0, light_at=lambda i: light("G")))
    assert res.outcome == "passes"
    assert res.metrics["off_road_s"] == 0.0  # the junction interior is drivable
    assert res.metrics["collisions"] == 0.0
    assert res.metrics["red_light_violations"] == 0.0
    assert res.metrics["route_complete"] == 1.0
    assert res.metrics["route_completion"] == 1.0
    assert res.metrics["max_speed_excess_mps"] == 0.0
    assert [e.kind for e in res.events] == ["route_complete"]


def test_every_metric_defined_and_result_is_json_stable(cross):
    rm, route = cross
    log = make_log(rm, route, drive(20.0, 8.0, 40), 8.0, light_at=lambda i: light("G"))
    a, b = evaluate(log), evaluate(log)
    text = json.dumps(a.to_dict(), sort_keys=True, allow_nan=False)
    assert text == json.dumps(b.to_dict(), sort_keys=True, allow_nan=False)
    assert set(registered()) >= {"collisions", "off_road", "signals", "progress", "stuck"}
    for name in ("min_ttc_s", "max_abs_jerk_mps3", "sumo_teleports", "stuck_s", "speeding_s"):
        assert name in a.metrics


# ------------------------------------------------------------------ collisions


def test_rear_end_is_one_collision_with_ego_fault(cross):
    rm, route = cross
    lead = 50.0 + 2.0 * DT * np.arange(40)  # a lead car at 2 m/s
    ego = np.minimum(20.0 + 10.0 * DT * np.arange(40), lead - 4.3)  # 10 m/s, then stuck on it
    speed = np.where(np.diff(ego, prepend=ego[0] - 2.0) > 0.5, 10.0, 2.0)
    log = make_log(
        rm, route, ego, speed, actors_at=lambda i: actors(car_on_route(route, "lead", lead[i], 2.0))
    )
    res = evaluate(log)
    hits = events(res, "collision")
    assert len(hits) == 1
    first = int(np.argmax(lead - ego <= 4.5))
    assert hits[0].time_s == pytest.approx(first * DT)
    d = hits[0].details
    assert (d["fault"], d["other_id"], d["other_kind"]) == ("ego", "lead", "vehicle")
    assert d["relative_speed_mps"] == pytest.approx(10.0 - 2.0, abs=1e-3)
    assert res.metrics["collisions_ego_fault"] == 1.0
    assert res.outcome == "collides"


def test_being_rear_ended_while_stopped_is_other_fault(cross):
    rm, route = cross
    behind = 20.0 + 8.0 * DT * np.arange(20)
    stopped_at = 40.0

    def at(i):
        return actors(car_on_route(route, "tailgater", min(behind[i], stopped_at - 4.3), 8.0))

    res = evaluate(make_log(rm, route, np.full(20, stopped_at), 0.0, actors_at=at))
    hits = events(res, "collision")
    assert len(hits) == 1 and hits[0].details["fault"] == "other"


def test_long_contact_is_one_event_and_retouching_is_two(cross):
    rm, route = cross
    # A parked car beside-ahead of a standing ego: apart, 10 ticks touching, apart, touching.
    touching = [False] * 5 + [True] * 10 + [False] * 5 + [True] * 3
    ego_s = 60.0

    def at(i):
        s = ego_s + (4.4 if touching[i] else 6.0)
        return actors(car_on_route(route, "parked", s, 0.0, parked=True))

    res = evaluate(make_log(rm, route, np.full(len(touching), ego_s), 0.0, actors_at=at))
    hits = events(res, "collision")
    assert [e.time_s for e in hits] == [pytest.approx(5 * DT), pytest.approx(20 * DT)]
    assert hits[0].details["duration_s"] == pytest.approx(10 * DT)
    assert hits[0].details["other_parked"] is True
    assert res.metrics["collisions"] == 2.0

    # The first contact alone (episode cut before the second) is exactly one event.
    res10 = evaluate(make_log(rm, route, np.full(18, ego_s), 0.0, actors_at=at))
    assert res10.metrics["collisions"] == 1.0


def test_pedestrian_contact_is_a_collision(cross):
    rm, route = cross
    ego = drive(80.0, 5.0, 20)  # drives through the pedestrian: one contact, one event
    h = route.heading_at(92.0)
    left = np.array([-np.sin(h), np.cos(h)])
    ped_xy = route.point_at(92.0) + 0.5 * left  # standing in the lane, ahead of the ego
    ped = {
        "id": "p0",
        "xy": ped_xy,
        "heading": h + np.pi / 2,
        "speed": 1.2,
        "kind": ActorKind.PEDESTRIAN,
        "length": 0.22,
        "width": 0.48,
    }
    res = evaluate(make_log(rm, route, ego, 5.0, actors_at=lambda i: actors(ped)))
    hits = events(res, "collision")
    assert len(hits) == 1
    assert hits[0].details["other_kind"] == "pedestrian"
    assert hits[0].details["fault"] == "ego"
    assert res.outcome == "collides"


def test_adjacent_lane_car_is_no_collision(cross):
    rm, route = cross
    ego = drive(20.0, 10.0, 20)
    h = route.heading_at(60.0)

    def at(i):
        s = float(ego[i])
        xy = route.point_at(s) + 3.2 * np.array([-np.sin(h), np.cos(h)])  # next lane, alongside
        return actors({"id": "side", "xy": xy, "heading": route.heading_at(s), "speed": 10.0})

    res = evaluate(make_log(rm, route, ego, 10.0, actors_at=at))
    assert res.metrics["collisions"] == 0.0
    assert res.metrics["min_ttc_s"] == 10.0  # not in the ego's path


@pytest.mark.parametrize(
    ("crossing_lane", "hits"),
    [
        ("SN_0", 0),  # over the bridge: another level, no contact
        (":X_1_0", 1),  # straight through the crossroads X, at grade: a collision
    ],
)
def test_car_crossing_on_a_bridge_is_no_collision(bridge_net, crossing_lane, hits):
    rm, route = bridge_net
    at = crossing_of(rm, crossing_lane, "WX_0" if crossing_lane == "SN_0" else ":X_2_0")
    s_at, _, _ = route.project(at)
    ego = drive(s_at - 40.0, 10.0, 41)  # passes the crossing point at tick 20

    def at_tick(i):  # a crossing car northbound at 10 m/s, at the crossing point at tick 20
        xy = at + np.array([0.0, 10.0 * DT * (i - 20)])
        return actors({"id": "crossing", "xy": xy, "heading": np.pi / 2, "speed": 10.0})

    res = evaluate(make_log(rm, route, ego, 10.0, actors_at=at_tick))
    assert res.metrics["collisions"] == float(hits)
    # Nor is the car on the bridge in the ego's way (time to collision, a leader).
    assert (res.metrics["min_ttc_s"] == 10.0) == (hits == 0)


def test_rear_end_under_a_bridge_is_a_collision(bridge_net):
    rm, route = bridge_net
    s_at, _, _ = route.project(crossing_of(rm, "SN_0", "WX_0"))
    ego = np.minimum(s_at - 30.0 + 10.0 * DT * np.arange(30), s_at - 4.3)
    lead = car_on_route(route, "lead", s_at, 0.0)  # stopped right under the bridge
    res = evaluate(make_log(rm, route, ego, 10.0, actors_at=lambda i: actors(lead)))
    assert res.metrics["collisions"] == 1.0


# ------------------------------------------------------------------ off road


def test_ego_five_metres_beside_the_road_is_off_road(cross):
    rm, route = cross
    lane_half = 0.5 * rm.lanes["2o_0"].width_m  # 2o has one lane and nothing on its right
    beside = -(lane_half + 5.0)  # ego centre 5 m beyond the right road edge
    lat = [0.0] * 5 + [beside] * 5
    res = evaluate(make_log(rm, route, np.full(10, 240.0), 0.0, lateral_m=lat))
    # The far side of the ego box is 5 m + half its width beyond the edge.
    assert res.metrics["off_road_max_m"] == pytest.approx(5.0 + 0.9, abs=0.1)
    assert res.metrics["off_road_s"] == pytest.approx(5 * DT)
    (ev,) = events(res, "off_road")
    assert ev.time_s == pytest.approx(5 * DT)
    assert res.outcome == "off_road"


@pytest.mark.parametrize(("over_m", "off_s"), [(0.05, 0.0), (0.3, 5 * DT)])
def test_off_road_tolerance(cross, over_m, off_s):
    rm, route = cross
    lane_half = 0.5 * rm.lanes["2o_0"].width_m
    lat = -(lane_half - 0.9 + over_m)  # the box's right side over_m beyond the road edge
    res = evaluate(make_log(rm, route, np.full(5, 240.0), 0.0, lateral_m=lat))
    assert res.metrics["off_road_s"] == pytest.approx(off_s)


# ------------------------------------------------------------------ traffic lights


def _cross_line(route: EgoRoute, v: float = 10.0) -> np.ndarray:
    line_s = route.links[0][0]
    return drive(line_s - 60.0, v, 40)  # the front crosses the line at tick ~29


@pytest.mark.parametrize(("letter", "violations"), [("r", 1), ("u", 1), ("G", 0), ("g", 0)])
def test_red_light_judged_on_own_link(cross, letter, violations):
    rm, route = cross
    res = evaluate(make_log(rm, route, _cross_line(route), 10.0, light_at=lambda i: light(letter)))
    assert res.metrics["red_light_violations"] == float(violations)
    if violations:
        (ev,) = events(res, "red_light")
        assert (ev.details["tls_id"], ev.details["link_index"]) == (TLS, LINK)
        assert res.outcome == "ran_red_light"


def test_other_links_red_does_not_count(cross):
    rm, route = cross
    state = "r" * LINK + "G" + "r" * (11 - LINK)  # every link red except ours
    res = evaluate(make_log(rm, route, _cross_line(route), 10.0, light_at=lambda i: state))
    assert res.metrics["red_light_violations"] == 0.0


@pytest.mark.parametrize(("dist_m", "feasible"), [(10.0, False), (40.0, True)])
def test_amber_entry_stop_feasible(cross, dist_m, feasible):
    rm, route = cross
    line_s = route.links[0][0]
    v = 10.0
    s = drive(line_s - HALF_L - 60.0, v, 50)
    onset = int(round((60.0 - dist_m) / (v * DT)))  # the front is dist_m before the line here
    res = evaluate(make_log(rm, route, s, v, light_at=lambda i: light("y" if i >= onset else "G")))
    (ev,) = events(res, "amber_entry")
    assert ev.details["stop_feasible"] is feasible
    assert ev.details["distance_at_onset_m"] == pytest.approx(dist_m, abs=0.05)
    assert ev.details["stopping_distance_m"] == pytest.approx(
        v * v / (2 * COMFORT_DECEL_MPS2), abs=1e-3
    )
    assert res.metrics["red_light_violations"] == 0.0
    assert res.metrics["amber_entries"] == 1.0
    assert res.metrics["amber_entries_stop_feasible"] == float(feasible)


def test_stopped_at_red_then_go_on_green(cross):
    rm, route = cross
    line_s = route.links[0][0]
    wait = line_s - HALF_L - 1.0
    s = np.concatenate([np.full(80, wait), wait + 1.0 * DT * np.arange(1, 40)])
    v = np.concatenate([np.zeros(80), np.full(39, 1.0)])
    res = evaluate(make_log(rm, route, s, v, light_at=lambda i: light("r" if i < 80 else "G")))
    assert res.metrics["red_light_violations"] == 0.0
    assert res.metrics["stuck_s"] == 0.0  # 16 s stopped, explained by the red light


def test_light_changing_during_the_crossing_tick_is_not_held_against_the_ego(cross):
    rm, route = cross
    s = _cross_line(route)
    k = int(np.argmax(s + HALF_L >= route.links[0][0]))  # first tick with the front past the line
    late = evaluate(make_log(rm, route, s, 10.0, light_at=lambda i: light("y" if i < k else "r")))
    assert late.metrics["red_light_violations"] == 0.0 and late.metrics["amber_entries"] == 1.0
    early = evaluate(
        make_log(rm, route, s, 10.0, light_at=lambda i: light("y" if i < k - 1 else "r"))
    )
    assert early.metrics["red_light_violations"] == 1.0


@pytest.mark.parametrize(("stops", "violations"), [(True, 0), (False, 1)])
def test_right_on_red_letter_s_needs_a_full_stop(cross, stops, violations):
    rm, route = cross
    wait_front = route.links[0][0] - 0.5
    front = np.concatenate(
        [np.linspace(wait_front - 20.0, wait_front, 11), wait_front + np.arange(1, 20)]
    )
    v = np.concatenate([np.linspace(5.0, 0.0 if stops else 5.0, 11), np.full(19, 5.0)])
    res = evaluate(make_log(rm, route, front - HALF_L, v, light_at=lambda i: light("s")))
    assert res.metrics["red_light_violations"] == float(violations)
    assert [e.details["letter"] for e in events(res, "red_light")] == ["s"] * violations


# ------------------------------------------------------------------ stop signs


def test_full_stop_at_stop_sign_is_compliant(stop_net):
    rm, route = stop_net
    line_s = route.links[0][0]
    assert route.links[0][1].is_stop_sign
    stop_front = line_s - 1.0
    approach = np.linspace(stop_front - 30.0, stop_front, 20)
    s = np.concatenate([approach, np.full(5, stop_front), stop_front + 0.6 * np.arange(1, 30)])
    v = np.concatenate([np.linspace(6.0, 0.0, 20), np.zeros(5), np.full(29, 3.0)])
    res = evaluate(make_log(rm, route, s - HALF_L, v))
    assert res.metrics["stop_sign_violations"] == 0.0
    assert res.outcome == "timeout"


def test_rolling_stop_at_3_mps_is_a_violation(stop_net):
    rm, route = stop_net
    line_s = route.links[0][0]
    s = drive(line_s - HALF_L - 20.0, 3.0, 60)
    res = evaluate(make_log(rm, route, s, 3.0))
    (ev,) = events(res, "stop_sign")
    assert ev.details["min_speed_mps"] == pytest.approx(3.0)
    crossing = int(np.argmax(s + HALF_L >= line_s))
    assert ev.time_s == pytest.approx(crossing * DT)
    assert res.outcome == "ran_stop_sign"


# ------------------------------------------------------------------ stuck, progress, ttc


def test_stuck_without_leader(cross):
    rm, route = cross
    s = np.concatenate([drive(20.0, 5.0, 10), np.full(75, 30.0)])  # then 15 s still
    v = np.concatenate([np.full(10, 5.0), np.zeros(75)])
    res = evaluate(make_log(rm, route, s, v))
    assert res.metrics["stuck_s"] == pytest.approx(75 * DT)
    (ev,) = events(res, "stuck")
    assert ev.details["stopped_since_s"] == pytest.approx(10 * DT)
    assert res.outcome == "stuck"


def test_waiting_behind_a_leader_is_not_stuck(cross):
    rm, route = cross
    s = np.full(75, 30.0)
    leader = car_on_route(route, "queue", 30.0 + 4.5 + 5.0)  # bumper to bumper gap 5 m
    res = evaluate(make_log(rm, route, s, 0.0, actors_at=lambda i: actors(leader)))
    assert res.metrics["stuck_s"] == 0.0
    assert res.metrics["collisions"] == 0.0
    assert res.outcome == "timeout"


def test_waiting_before_a_junction_a_standing_car_blocks_is_not_stuck(cross):
    # The ego stands 1 m before the line at a green, 15 s, while a car stands inside the
    # junction in its path, 23 m ahead: beyond the leader range, but a driver does not enter
    # a junction it cannot clear. Without that car the same stand is stuck.
    rm, route = cross
    (line_s, _), *_ = route.junction_spans_m()
    s = np.full(75, line_s - 1.0 - HALF_L)
    blocker = car_on_route(route, "blocker", line_s + 24.0)
    green = {"light_at": lambda i: light("G")}
    res = evaluate(make_log(rm, route, s, 0.0, actors_at=lambda i: actors(blocker), **green))
    assert res.metrics["stuck_s"] == 0.0
    assert res.outcome == "timeout"
    alone = evaluate(make_log(rm, route, s, 0.0, **green))
    assert alone.outcome == "stuck"


def test_progress_and_completion(cross):
    rm, route = cross
    s = drive(20.0, 10.0, 51)  # 100 m in 10 s
    res = evaluate(make_log(rm, route, s, 10.0, light_at=lambda i: light("G")))
    assert res.metrics["progress_m"] == pytest.approx(100.0, abs=1e-3)
    assert res.metrics["route_completion"] == pytest.approx(
        100.0 / (route.length_m - 20.0), abs=1e-4
    )
    assert res.metrics["route_complete"] == 0.0
    assert res.metrics["completion_time_s"] is None
    assert res.outcome == "timeout"


def test_min_ttc_closing_on_slower_lead(cross):
    rm, route = cross
    ego = drive(20.0, 10.0, 10)
    lead = drive(60.0, 5.0, 10)
    log = make_log(
        rm, route, ego, 10.0, actors_at=lambda i: actors(car_on_route(route, "lead", lead[i], 5.0))
    )
    gap_last = (lead[-1] - HALF_L) - (ego[-1] + HALF_L)
    assert evaluate(log).metrics["min_ttc_s"] == pytest.approx(gap_last / 5.0, abs=1e-3)


@pytest.mark.parametrize(("lateral_m", "ttc_capped"), [(2.1, True), (1.5, False)])
def test_min_ttc_counts_a_parked_car_passed_beside_only_if_the_ego_would_hit_it(
    cross, lateral_m, ttc_capped
):
    """A car 2.1 m beside the ego's line leaves 0.3 m between the boxes: inside the path's
    0.5 m margin (a leader for the stuck rule), passed at 10 m/s, not run into; it read
    0 s. At 1.5 m the boxes overlap across the route and the ego closes on it."""
    rm, route = cross
    ego = drive(20.0, 10.0, 10)
    h = route.heading_at(50.0)
    beside = route.point_at(50.0) + lateral_m * np.array([-np.sin(h), np.cos(h)])
    parked = {"id": "parked", "xy": beside, "heading": h, "speed": 0.0}
    log = make_log(rm, route, ego, 10.0, actors_at=lambda i: actors(parked))
    res = evaluate(log)
    assert res.metrics["collisions"] == 0.0
    if ttc_capped:
        assert res.metrics["min_ttc_s"] == 10.0
    else:
        gap_last = (50.0 - HALF_L) - (ego[-1] + HALF_L)
        assert res.metrics["min_ttc_s"] == pytest.approx(gap_last / 10.0, abs=1e-3)


# ------------------------------------------------------------------ speeding and comfort


def test_speeding_and_comfort(cross):
    rm, route = cross
    limit = route.speed_limit_at(30.0)
    v = np.array([10.0] * 5 + [16.0] * 10 + [16.0 - 0.6 * k for k in range(1, 6)])
    s = 20.0 + np.concatenate([[0.0], np.cumsum(v[1:] * DT)])
    res = evaluate(make_log(rm, route, s, v))
    assert res.metrics["max_speed_excess_mps"] == pytest.approx(16.0 - limit)
    assert res.metrics["speeding_s"] == pytest.approx(12 * DT)  # ten at 16.0, then 15.4, 14.8
    assert res.metrics["max_abs_accel_mps2"] == pytest.approx(6.0 / DT)
    assert res.metrics["max_abs_jerk_mps3"] == pytest.approx(6.0 / DT / DT)


# ------------------------------------------------------------------ health


def test_sumo_health_counts_new_pairs_and_pose_mismatch(cross):
    rm, route = cross

    def health(i):
        pairs = (("ego", "car1"),) if 3 <= i < 8 else ()
        return SumoHealth(teleported_ids=("x",) if i == 2 else (), sumo_collisions=pairs)

    log = make_log(rm, route, drive(20.0, 5.0, 10), 5.0, health_at=health)
    shifted = log.ticks[4].sumo_ego
    log.ticks[4] = TickRecord(
        **{
            **log.ticks[4].__dict__,
            "sumo_ego": SumoEgoView(True, shifted.xy_m + np.array([0.3, 0.4]), "", 5.0),
        }
    )
    log.ticks[6] = TickRecord(
        **{**log.ticks[6].__dict__, "sumo_ego": SumoEgoView(False, np.zeros(2), "", 0.0)}
    )
    res = evaluate(log)
    assert res.metrics["sumo_ego_collisions"] == 1.0
    assert res.metrics["sumo_teleports"] == 1.0
    assert res.metrics["sumo_ego_pose_mismatch_max_m"] == pytest.approx(0.5)
    assert res.metrics["sumo_ego_lost_ticks"] == 1.0
    assert res.metrics["collisions"] == 0.0  # SUMO's report is health, not a collision


# ------------------------------------------------------------------ outcome and expectations


def test_outcome_priority():
    base = {
        "collisions": 0.0,
        "off_road_s": 0.0,
        "red_light_violations": 0.0,
        "stop_sign_violations": 0.0,
        "stuck_s": 0.0,
        "route_complete": 1.0,
    }
    order = [
        ("collisions", 1.0, "collides"),
        ("off_road_s", 0.4, "off_road"),
        ("red_light_violations", 1.0, "ran_red_light"),
        ("stop_sign_violations", 1.0, "ran_stop_sign"),
        ("stuck_s", 12.0, "stuck"),
        ("route_complete", 0.0, "timeout"),
    ]
    assert outcome_of(base, 10.0) == "passes"
    for k in range(len(order)):
        m = dict(base)
        for name, value, _ in order[k:]:
            m[name] = value
        assert outcome_of(m, 10.0) == order[k][2]
    assert outcome_of({**base, "stuck_s": 9.0}, 10.0) == "passes"


def test_collision_outranks_red_light_in_one_episode(cross):
    rm, route = cross
    s = _cross_line(route)
    crash_s = route.links[0][0] + 10.0
    res = evaluate(
        make_log(
            rm,
            route,
            s,
            10.0,
            light_at=lambda i: light("r"),
            actors_at=lambda i: actors(car_on_route(route, "stalled", crash_s)),
        )
    )
    assert res.metrics["red_light_violations"] == 1.0 and res.metrics["collisions"] == 1.0
    assert res.outcome == "collides"


def test_check_expectations(cross):
    rm, route = cross
    res = evaluate(make_log(rm, route, drive(20.0, 10.0, 51), 10.0))
    assert (
        check_expectations(
            res,
            {
                "outcome": ["timeout", "passes"],
                "metrics": {"progress_m": {"min": 90.0, "max": 110.0}},
            },
        )
        == []
    )
    fails = check_expectations(
        res,
        {
            "outcome": "passes",
            "metrics": {
                "progress_m": {"min": 150.0},
                "nope": {"max": 1.0},
                "completion_time_s": {"max": 5.0},
            },
        },
    )
    assert len(fails) == 4
    assert "outcome is 'timeout'" in fails[0]
    assert any("below min 150.0" in f for f in fails)
    with pytest.raises(ValueError):
        check_expectations(res, {"metrics": {"progress_m": {"minimum": 1}}})
    # A family outcome (cosim.scenario.families) is met only by that outcome, never by a harness
    # one.
    assert check_expectations(res, {"outcome": "slows_down"}) == [
        "outcome is 'timeout', expected 'slows_down'"
    ]
    assert check_expectations(res, {"outcome": "collides"}) == [
        "outcome is 'timeout', expected 'collides'"
    ]
