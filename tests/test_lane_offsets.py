"""benchmarks/lane_offsets.py: the ego's signed offset from its route's centre line."""

from __future__ import annotations

import numpy as np

from benchmarks.lane_offsets import lane_offsets_m


def test_offsets_are_left_positive_along_a_route_that_turns():
    # East 20 m, then north 20 m: left of the first leg is +y, left of the second is -x.
    route = np.array([[0.0, 0.0], [20.0, 0.0], [20.0, 20.0]])
    ego = np.array([[5.0, 1.0], [10.0, -0.5], [19.0, 10.0], [21.5, 15.0]])
    assert np.allclose(lane_offsets_m(route, ego), [1.0, -0.5, 1.0, -1.5])
