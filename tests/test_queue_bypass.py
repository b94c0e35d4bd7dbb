"""idm leaves a lane that stands for another lane of its edge that carries the route on
(cosim.policy.agents.queue_bypass, cosim.world.route.route_via_lane)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import cosim.policy.agents.idm as idm_module
from cosim.loop.closed_loop import ClosedLoop
from cosim.metrics.outcome import evaluate
from cosim.metrics.signals import crossing_tick, link_taken
from cosim.metrics.view import EpisodeView
from cosim.policy.agents.idm import IdmAgent
from cosim.policy.agents.lane_change import change_length_m
from cosim.policy.agents.queue_bypass import queue_bypass
from cosim.scenario.variations import load_scenarios
from cosim.world.geometry import project_to_polyline
from cosim.world.roadmap import RoadMap
from cosim.world.route import MAX_SPACING_M, RouteError, resolve_route, route_via_lane
from tests.conftest import vehicles_on_lanes

NET = str(Path(__file__).resolve().parents[1] / "sumo_nets" / "grid_signalized.net.xml")
# E0_J30 (170 m, two lanes) both of whose lanes go straight on into J30_J20.
EDGES = ["E0_J30", "J30_J20"]
EGO_L, EGO_W = 4.5, 1.8


@pytest.fixture(scope="module")
def roadmap() -> RoadMap:
    return RoadMap.load(NET)


@pytest.fixture(scope="module")
def route(roadmap):
    r = resolve_route(roadmap, edges=EDGES)
    assert r.lane_at(50.0) == "E0_J30_0"
    return r


def _distance_to_lane(roadmap: RoadMap, lane_id: str, xy: np.ndarray) -> float:
    lane = roadmap.lanes[lane_id]
    return abs(project_to_polyline(lane.centerline_m, lane.s_m, xy)[1])


def test_route_via_lane_moves_the_path_over_and_keeps_what_lies_behind(roadmap, route):
    moved = route_via_lane(roadmap, route, 60.0, "E0_J30_1", 20.0)
    # Behind the change the path is the old one, s for s.
    behind = route.s_m < 60.0
    assert np.allclose(moved.centerline_m[: behind.sum()], route.centerline_m[behind])
    assert np.allclose(moved.s_m[: behind.sum()], route.s_m[behind])
    # Past it the path runs on the other lane's centre, and the route goes on from there.
    assert _distance_to_lane(roadmap, "E0_J30_1", moved.point_at(85.0)) < 0.05
    assert _distance_to_lane(roadmap, "E0_J30_1", moved.point_at(150.0)) < 0.05
    assert moved.lane_at(85.0) == "E0_J30_1" and moved.lane_at(55.0) == "E0_J30_0"
    assert [lk.from_lane for _, lk in moved.links] == ["E0_J30_1"]
    assert moved.edges == route.edges and moved.edge_at(moved.length_m - 1.0) == "J30_J20"
    # The stop line sits where the new lane ends.
    s_line, link = moved.links[0]
    assert np.linalg.norm(moved.point_at(s_line) - link.stop_xy_m) < 0.5
    # A path a car can follow: no jump, and the change no sharper than a smoothstep's.
    assert np.linalg.norm(np.diff(moved.centerline_m, axis=0), axis=1).max() <= MAX_SPACING_M
    heading = np.unwrap([moved.heading_at(float(s)) for s in np.arange(40.0, 100.0, 0.5)])
    assert np.abs(np.diff(heading)).max() < 0.05


def test_route_via_lane_refuses_a_change_the_edge_has_no_room_for(roadmap, route):
    with pytest.raises(RouteError, match="no room"):
        route_via_lane(roadmap, route, 160.0, "E0_J30_1", 20.0)
    with pytest.raises(RouteError, match="not on edge"):
        route_via_lane(roadmap, route, 60.0, "J30_J20_1", 20.0)


def _bypass(roadmap, route, placed, s_m=60.0, speed_mps=5.0, left=frozenset()):
    cars = vehicles_on_lanes(roadmap, placed)
    s_lead, _, _ = route.project(cars.xy_m[0])
    gap_m = s_lead - 0.5 * EGO_L - (s_m + 0.5 * EGO_L)
    return queue_bypass(
        roadmap,
        route,
        cars,
        np.arange(len(cars)),
        0,
        s_m,
        speed_mps,
        EGO_L,
        gap_m,
        set(left),
    )


def test_a_standing_queue_with_the_other_lane_free_is_left(roadmap, route):
    queue = [("E0_J30_0", 110.0, 0.0), ("E0_J30_0", 117.0, 0.0)]
    found = _bypass(roadmap, route, queue)
    assert found is not None
    assert found.left_lane == "E0_J30_0" and found.change.target_lane == "E0_J30_1"
    assert found.change.start_s_m == 60.0
    assert found.change.end_s_m == pytest.approx(60.0 + change_length_m(3.2, 5.0), abs=0.5)
    # The lateral acceleration of the change at the ego's speed: a = v^2 * 6 d / L^2.
    span = found.change.end_s_m - found.change.start_s_m
    assert 25.0 * 6.0 * found.change.lanes_apart_m / span**2 <= 1.5 + 1e-6


def test_no_lane_change_where_it_would_not_help_or_is_not_safe(roadmap, route):
    queue = [("E0_J30_0", 110.0, 0.0)]
    # The leader drives: it is followed, not left.
    assert _bypass(roadmap, route, [("E0_J30_0", 110.0, 4.0)]) is None
    # A car in the other lane beside the ego, or beside the queue, or coming up fast behind.
    assert _bypass(roadmap, route, [*queue, ("E0_J30_1", 62.0, 5.0)]) is None
    assert _bypass(roadmap, route, [*queue, ("E0_J30_1", 112.0, 0.0)]) is None
    assert _bypass(roadmap, route, [*queue, ("E0_J30_1", 35.0, 14.0)]) is None
    # ... but one far behind and slow, or far past the queue, leaves it free.
    assert _bypass(roadmap, route, [*queue, ("E0_J30_1", 20.0, 3.0)]) is not None
    assert _bypass(roadmap, route, [*queue, ("E0_J30_1", 160.0, 0.0)]) is not None
    # Too close behind the queue to move over before reaching it.
    assert _bypass(roadmap, route, queue, s_m=100.0) is None
    # A lane left once for a queue is never taken again.
    assert _bypass(roadmap, route, queue, left={"E0_J30_1"}) is None


def test_a_car_coming_up_on_the_lane_before_the_target_lane_blocks_the_change(roadmap):
    """The ego just past junction J30 on J30_J20: a car fast on the approach to the target
    lane (E0_J30_1, behind the junction) would meet it there, though not yet on that lane."""
    route = resolve_route(roadmap, edges=["E0_J30", "J30_J20", "J20_J10"])
    start = roadmap.lanes["J30_J20_0"]
    s_m, _, _ = route.project(start.centerline_m[0] + 10.0 * _unit(start.centerline_m))
    queue = [("J30_J20_0", 60.0, 0.0)]
    approach = roadmap.lanes["E0_J30_1"].s_m[-1] - 5.0
    assert _bypass(roadmap, route, queue, s_m=s_m) is not None
    assert _bypass(roadmap, route, [*queue, ("E0_J30_1", approach, 14.0)], s_m=s_m) is None
    assert _bypass(roadmap, route, [*queue, ("E0_J30_1", approach - 80.0, 5.0)], s_m=s_m)


def _unit(polyline: np.ndarray) -> np.ndarray:
    d = polyline[-1] - polyline[0]
    return d / np.linalg.norm(d)


QUEUE_SCENARIO = f"""
[[scenario]]
name = "queue_in_the_right_lane"
net = "{NET}"
duration_s = 60.0
ego = {{ edges = ["E0_J30", "J30_J20"], depart_pos_m = 20.0, depart_speed_mps = 8.0 }}
[[scenario.actor]]
kind = "parked"
edge = "E0_J30"
lane = 0
pos_m = 110.0
[[scenario.actor]]
kind = "parked"
edge = "E0_J30"
lane = 0
pos_m = 117.0
"""


def _drive(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text(QUEUE_SCENARIO)
    return ClosedLoop(load_scenarios(path)[0], IdmAgent(), tmp_path / "run").run().log


def test_idm_moves_into_the_free_lane_past_cars_standing_in_its_own(tmp_path, roadmap):
    log = _drive(tmp_path)
    result = evaluate(log)
    assert result.outcome == "passes", (result.outcome, result.events[:3])
    assert result.metrics["collisions"] == 0 and result.metrics["off_road_s"] == 0.0
    beside = [
        _distance_to_lane(roadmap, "E0_J30_1", t.ego.xy_m)
        for t in log.ticks
        if 105.0 < log.route.project(t.ego.xy_m)[0] < 120.0
    ]
    assert beside and max(beside) < 0.3  # in the other lane's centre beside the queue
    # The signal judged at J30 is that of the lane the ego came from, not the route's.
    view = EpisodeView(log)
    (line_s, route_link), *_ = log.route.links
    k = crossing_tick(view.ego_front_s_m, line_s)
    assert k is not None and route_link.from_lane == "E0_J30_0"
    taken = link_taken(view, route_link, k)
    assert taken.from_lane == "E0_J30_1"
    assert roadmap.lanes[taken.to_lane].edge_id == "J30_J20"


def test_the_route_link_is_judged_where_the_ego_keeps_its_lane(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text(QUEUE_SCENARIO.split("[[scenario.actor]]")[0])
    log = ClosedLoop(load_scenarios(path)[0], IdmAgent(), tmp_path / "run").run().log
    view = EpisodeView(log)
    (line_s, route_link), *_ = log.route.links
    k = crossing_tick(view.ego_front_s_m, line_s)
    assert k is not None and link_taken(view, route_link, k) is route_link


def test_without_the_lane_change_idm_stands_behind_the_queue(tmp_path, monkeypatch):
    """The control: the same run with the bypass switched off ends behind the parked cars."""
    monkeypatch.setattr(idm_module, "queue_bypass", lambda *args, **kwargs: None)
    result = evaluate(_drive(tmp_path))
    assert result.outcome != "passes"
    assert result.metrics["route_completion"] < 0.35
