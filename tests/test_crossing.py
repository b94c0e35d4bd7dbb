"""idm and cars that cross its path inside a junction once past their own waiting point
(cosim.policy.agents.crossing): the conflict zone's geometry, the yield decision, and the
Kuehne route where SUMO's opposite left turner moved off into the ego's turn."""

from __future__ import annotations

import numpy as np
import pytest

from cosim.metrics.outcome import evaluate
from cosim.policy.agents.crossing import (
    YIELD_MARGIN_M,
    conflict_span_m,
    crossing_paths,
    crossing_yield_gap_m,
)
from cosim.policy.agents.idm import IdmAgent
from cosim.sumo.home import sumo_home
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route
from tests.conftest import idm_passes_without_collision, run_one, vehicles_on_lanes

KUEHNE = "tools/game/kuehne/kuehne.net.xml"
EGO_L, EGO_W = 4.5, 1.8


def test_the_conflict_zone_of_two_paths_at_right_angles_is_twice_the_reach():
    path = np.array([[0.0, 0.0], [20.0, 0.0]])
    s = np.array([0.0, 20.0])
    across = np.array([[10.0, -10.0], [10.0, 10.0]])
    first, last = conflict_span_m(path, s, across, 2.2)
    assert first == pytest.approx(7.8, abs=0.25) and last == pytest.approx(12.2, abs=0.25)
    # A path that never comes within the reach has no zone.
    beside = np.array([[0.0, 3.0], [20.0, 3.0]])
    assert conflict_span_m(path, s, beside, 2.2) is None


@pytest.fixture(scope="module")
def kuehne() -> RoadMap:
    return RoadMap.load(sumo_home() / KUEHNE)


def _left_turn(rm: RoadMap):
    """The ego's left turn at B1 (right1B1 -> B1B0, waiting inside the junction on :B1_6_0)
    and the committed part of the opposite left turn (A1B1 -> B1top1, on :B1_22_0)."""
    route = resolve_route(rm, edges=["right1B1", "B1B0"])
    paths = crossing_paths(rm, route, EGO_W)[0]
    opposite = [p for p in paths if p.lane_ids == (":B1_22_0",)]
    assert len(opposite) == 1
    return route, opposite[0]


def test_a_committed_left_turner_that_moves_off_stops_the_ego_before_the_zone(kuehne):
    route, opposite = _left_turn(kuehne)
    # The two turns pass each other 1.7 m apart, centre to centre, inside the junction.
    assert route.links[0][0] < opposite.ego_in_s_m < opposite.ego_out_s_m
    s_front = opposite.ego_in_s_m - 1.4  # the ego 1.4 m before the zone at 2.4 m/s

    def gap(speed_mps: float, ego_speed_mps: float = 2.4) -> float:
        # A car of SUMO's moving off from its waiting point: its front at the end of the
        # connection's first internal lane, where the committed part begins.
        pos_m = float(kuehne.lanes[":B1_14_0"].s_m[-1]) - 0.5 * EGO_L
        car = vehicles_on_lanes(kuehne, [(":B1_14_0", pos_m, speed_mps)], length_m=EGO_L)
        return crossing_yield_gap_m(
            [opposite], car, np.array([0]), s_front, ego_speed_mps, EGO_L, 1.5, 3.0
        )

    # Moving off at 0.5 m/s, it reaches the zone at 2.6 m/s^2 in about a second, before the
    # ego has cleared it: the ego stands at the zone's edge.
    assert gap(0.5) == pytest.approx(1.4 - YIELD_MARGIN_M, abs=1e-6)
    # Standing, it waits for the ego (the table's order): no stop.
    assert gap(0.0) == np.inf
    # An ego that can no longer stop before the zone at the comfortable deceleration goes on.
    assert gap(0.5, ego_speed_mps=4.0) == np.inf


KUEHNE_ROUTE = f"""
[[scenario]]
name = "kuehne_left_turns"
net = "sumo://{KUEHNE}"
warmup_s = 30
seed = 113
duration_s = 250
ego = {{ edges = ["right1B1", "B1B0", "B0A0"], depart_pos_m = 40, depart_speed_mps = 5 }}
traffic = {{ random = {{ period_s = 3, seed = 113007, end_s = 340 }} }}
"""


def test_idm_lets_a_left_turner_that_moves_off_into_its_turn_go_first(tmp_path, monkeypatch):
    """Generated route kuehne_signals_113_007: both left turns at B1 wait inside the junction,
    the ego first by the table. SUMO's car moved off 1.4 s after the ego and they met."""
    idm_passes_without_collision(KUEHNE_ROUTE, tmp_path / "with")
    # Without the rule the same run collides.
    monkeypatch.setattr(IdmAgent, "_crossing_gap", lambda *_: np.inf)
    result = evaluate(run_one(KUEHNE_ROUTE, IdmAgent(), tmp_path / "without").log)
    assert result.metrics["collisions"] >= 1
