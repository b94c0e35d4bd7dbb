"""Yielding to a car in the lane the route changes into (idm).

Where no chain of lanes reaches the next turn, the route's path blends from one lane of an edge
to its neighbour (cosim.world.route, a smoothstep over the edge). The path is fixed geometry:
a planner that watches only the band ahead of it meets a car in the target lane when the path
is already half in that lane, beside the car, too late to fall in behind it. So each lane
change ahead is checked against the vehicles on its target lane, the ego and each of them
moving on at their speeds: one the ego would overlap while it is over the lane line becomes a
leader, and the ego lets it pass.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cosim.world.geometry import smoothstep
from cosim.world.levels import lanes_under
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute
from cosim.world.state import ActorKind, Actors

HORIZON_S = 4.0  # how far ahead in time the ego and the cars beside it are moved on
STEP_S = 0.2
SIDE_MARGIN_M = 0.3  # boxes this close side by side count as touching
END_MARGIN_M = 1.0  # ... and this close nose to tail
LATERAL_ACCEL_MPS2 = 1.5  # peak of a change's smoothstep at the ego's speed
MIN_CHANGE_M = 15.0  # the span of a change from a standstill


def change_length_m(lanes_apart_m: float, speed_mps: float) -> float:
    """Span of a smoothstep of amplitude lanes_apart_m whose peak lateral acceleration at
    speed_mps is LATERAL_ACCEL_MPS2: a = v^2 * 6 d / L^2."""
    return max(MIN_CHANGE_M, speed_mps * math.sqrt(6.0 * lanes_apart_m / LATERAL_ACCEL_MPS2))


@dataclass(frozen=True)
class LaneChange:
    """The route's path moves from one lane of an edge to the next over [start_s_m, end_s_m]."""

    start_s_m: float
    end_s_m: float
    target_lane: str
    lanes_apart_m: float  # between the two lanes' centres, where the change begins

    def progress_at(self, s_m: np.ndarray) -> np.ndarray:
        """How far over (0: on the arrival lane, 1: on the target lane): the path's smoothstep."""
        return smoothstep((s_m - self.start_s_m) / (self.end_s_m - self.start_s_m))


def lane_changes(route: EgoRoute, roadmap: RoadMap) -> list[LaneChange]:
    """The route's lane changes, in driving order."""
    out = []
    ends = [*route.lane_start_s_m[1:], route.length_m]
    for k in range(len(route.lane_ids) - 1):
        arrival, target = route.lane_ids[k], route.lane_ids[k + 1]
        if arrival == target or route.lane_edge_ids[k] != route.lane_edge_ids[k + 1]:
            continue
        a, b = roadmap.lanes[arrival].centerline_m, roadmap.lanes[target].centerline_m
        apart = float(np.linalg.norm(a[0] - b[0]))
        out.append(LaneChange(float(route.lane_start_s_m[k]), float(ends[k + 1]), target, apart))
    return out


def merge_leader(
    changes: list[LaneChange],
    route: EgoRoute,
    roadmap: RoadMap,
    actors: Actors,
    near: np.ndarray,
    s_m: float,
    speed_mps: float,
    ego_length_m: float,
    ego_width_m: float,
) -> tuple[float, float]:
    """(gap from the ego's front to the rear of the car to let pass, its speed along the route),
    or (inf, 0) when no car on the target lane of a coming lane change is in the way.
    near: indices of the actors close enough to matter."""
    t = np.arange(0.0, HORIZON_S + 1e-9, STEP_S)
    s_ego = s_m + speed_mps * t
    coming = [c for c in changes if c.end_s_m > s_m and c.start_s_m < s_ego[-1]]
    best = (np.inf, 0.0)
    if not coming:
        return best
    for i in near:
        if actors.kind[i] == ActorKind.PEDESTRIAN:
            continue
        # lanes_under matches the car's heading to the lane's: a car on the target lane
        # drives the route's way there.
        under = lanes_under(roadmap, actors.xy_m[i], float(actors.heading_rad[i]))
        meets = [c for c in coming if c.target_lane in under]
        if not meets:
            continue
        s_car, _, _ = route.project(actors.xy_m[i], s_hint=s_m)
        along = max(float(actors.speed_mps[i]), 0.0)
        reach_m = 0.5 * (ego_length_m + actors.length_m[i]) + END_MARGIN_M
        level = np.abs(s_ego - (s_car + along * t)) < reach_m
        for change in meets:
            over = (1.0 - change.progress_at(s_ego)) * change.lanes_apart_m
            side_by_side = over < 0.5 * (ego_width_m + actors.width_m[i]) + SIDE_MARGIN_M
            if np.any(side_by_side & level):
                gap = s_car - 0.5 * actors.length_m[i] - (s_m + 0.5 * ego_length_m)
                if gap < best[0]:
                    best = (max(gap, 0.0), along)
    return best
