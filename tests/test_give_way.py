"""idm gives way to traffic with priority where its link must (cosim.policy.agents.give_way),
on Ingolstadt's network that ships with SUMO: the links, the traffic test, and closed loop."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.policy.agents.give_way import clear_time_s, give_ways, priority_traffic_comes
from cosim.sumo.home import sumo_home
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route
from tests.conftest import idm_passes_without_collision, vehicles_on_lanes

INGOLSTADT = "tools/game/fkk_in/ingolstadt.net.xml.gz"
# Generated route ingolstadt_signals_97_002: a left turn at signal gneJ21, across the two
# lanes of oncoming 737320747#4.146, whose straight-on connections have priority at its `g`.
EDGES = ["29119849#1", "29119850", "29119850.76", "gneE12", "-148050455#1"]
ONCOMING = "737320747#4.146_2"


@pytest.fixture(scope="module")
def left_turn():
    rm = RoadMap.load(sumo_home() / INGOLSTADT)
    route = resolve_route(rm, edges=EDGES)
    at = [route.links[g.link_index][1].junction_id for g in give_ways(rm, route)]
    found = [g for g, j in zip(give_ways(rm, route), at, strict=True) if j == "gneJ21"]
    assert len(found) == 1
    return rm, route, found[0]


def test_a_left_turn_waits_at_its_internal_waiting_point(left_turn):
    _, route, gw = left_turn
    s_line, link = route.links[gw.link_index]
    # Its only give-way link: the unsignalized major links of the route give way to no one.
    assert [route.links[g.link_index][1].junction_id for g in give_ways(left_turn[0], route)] == [
        "gneJ21"
    ]
    assert link.direction == "l" and len(link.via_lane_ids) == 2
    # The waiting point is where its second internal lane begins, inside the junction.
    assert s_line < gw.wait_s_m < gw.exit_s_m
    assert route.lane_at(gw.wait_s_m + 0.1) == link.via_lane_ids[1]
    assert {ONCOMING, "737320747#4.146_3"} <= gw.approach_lanes


def test_priority_traffic_is_judged_by_when_it_reaches_the_junction(left_turn):
    rm, _, gw = left_turn

    def comes(lane_id: str, from_end_m: float, speed_mps: float, within_s: float = 5.0) -> bool:
        car = vehicles_on_lanes(rm, [(lane_id, rm.lanes[lane_id].s_m[-1] - from_end_m, speed_mps)])
        return priority_traffic_comes(rm, gw, car, np.array([0]), within_s)

    assert comes(ONCOMING, 15.0, 10.0)  # its front 12.75 m out at 10 m/s: 1.3 s
    assert not comes(ONCOMING, 15.0, 10.0, within_s=1.0)
    assert not comes(ONCOMING, 15.0, 0.0)  # waiting at its line
    assert not comes("29119850_3", 15.0, 10.0)  # behind the ego, on the ego's own approach
    # Crossing the junction on a connection with priority, at any distance from its end.
    inside = next(v for v in gw.junction_lanes if rm.lanes[v].s_m[-1] > 10.0)
    assert comes(inside, rm.lanes[inside].s_m[-1] - 1.0, 8.0, within_s=0.1)
    # From rest, 20 m at 1.5 m/s^2 take sqrt(2 * 20 / 1.5) s.
    assert clear_time_s(20.0, 0.0, 1.5) == pytest.approx(math.sqrt(40.0 / 1.5))
    assert clear_time_s(20.0, 10.0, 1.5) < 2.0


ROUTE = f"""
[[scenario]]
name = "ingolstadt_signals_97_002"
net = "sumo://{INGOLSTADT}"
warmup_s = 30
seed = 97
duration_s = 250
ego = {{ edges = {EDGES}, depart_pos_m = 28.3, depart_speed_mps = 5 }}
traffic = {{ random = {{ period_s = 3, seed = 97002, end_s = 340 }} }}
""".replace("'", '"')


def test_idm_turns_left_behind_the_oncoming_traffic(tmp_path):
    """idm turned left at the green into oncoming cars at 10-11 m/s (a collision of the ego's
    fault, 12.9 m/s relative); now it waits inside the junction and turns behind them."""
    idm_passes_without_collision(ROUTE, tmp_path)
