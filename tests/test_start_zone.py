"""The start zone the ego waits on before it is inserted: which cars take it."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import build_bridge_net, crossing_of

from cosim.loop.start_zone import start_zone
from cosim.world.roadmap import RoadMap

CAR_LENGTH_M, CAR_WIDTH_M = 4.5, 1.8


@pytest.fixture(scope="module")
def bridge(tmp_path_factory: pytest.TempPathFactory) -> RoadMap:
    return RoadMap.load(build_bridge_net(tmp_path_factory.mktemp("nets")))


def _taken(roadmap: RoadMap, zone, xy: np.ndarray, heading_rad: float) -> bool:
    return zone.taken(
        roadmap,
        xy[None, :],
        np.array([heading_rad]),
        np.array([CAR_LENGTH_M]),
        np.array([CAR_WIDTH_M]),
    )


def test_a_car_on_the_bridge_over_the_start_leaves_it_free(bridge):
    # The ego starts on WX right under the bridge of SN (x = -100 m).
    under = crossing_of(bridge, "WX_0", "SN_0")
    lane = bridge.lanes["WX_0"]
    s_m = float(np.hypot(*(under - lane.centerline_m[0])))
    zone = start_zone(bridge, "WX_0", s_m, 27.0, 5.0)
    assert _taken(bridge, zone, under, 0.0)  # a car on the ego's road, on its spot
    assert not _taken(bridge, zone, under, math.pi / 2)  # the same spot, on the bridge
    assert _taken(bridge, zone, under - np.array([15.0, 0.0]), 0.0)  # behind it, on its road
    assert not _taken(bridge, zone, under + np.array([0.0, 30.0]), math.pi / 2)  # beyond


def test_a_car_crossing_the_start_lane_at_a_junction_takes_it(bridge):
    # The ego starts on XE just past the crossroads X: the zone reaches back through X, where
    # the cars of S2X and XN2 cross at grade.
    zone = start_zone(bridge, "XE_0", 5.0, 27.0, 5.0)
    at_x = crossing_of(bridge, ":X_1_0", ":X_2_0")
    assert _taken(bridge, zone, at_x, math.pi / 2)  # crossing northwards through X
    assert _taken(bridge, zone, at_x, 0.0)
