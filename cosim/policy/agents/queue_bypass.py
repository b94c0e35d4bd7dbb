"""Leaving a lane that stands still (idm).

The route keeps to the lanes its connections chain through (cosim.world.route), so on an edge
of several lanes it can lead into a queue that the other lanes drive past: cars waiting for a
turn the route does not take, or held by a blocked junction. When the ego closes on a standing
car in its lane that it cannot pass within the lane (the nudge planner has no plan), another
lane of the same edge carries the route on (it connects to the route's next edge, or the route
ends on this edge), that lane and any between are free from behind the ego to past the
standing car (along the lanes and those that lead into them), and there is room to move over
before reaching it, the route moves into that lane (cosim.world.route.route_via_lane), as a
driver changes lanes to pass a queue.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.policy.agents.gap_acceptance import LaneFrame
from cosim.policy.agents.lane_change import LaneChange, change_length_m
from cosim.policy.agents.nudge import STANDING_MPS
from cosim.world.geometry import project_to_polyline
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute, RouteError, lanes_onward, route_via_lane
from cosim.world.state import ActorKind, Actors

# Share of the change's span after which the ego's box is clear of a car in the lane it leaves
# (the smoothstep's offset there is 0.65 of the lanes' spacing).
CLEAR_OF_LANE_AT = 0.6
REAR_MIN_M = 8.0  # a car in the target lane this close behind the ego blocks the change
REAR_GAP_S = 3.0  # ... and one that closes this gap within this time
FREE_PAST_M = 15.0  # the target lane is free this far past the standing car


@dataclass(frozen=True)
class Bypass:
    route: EgoRoute  # the route moved into the other lane
    change: LaneChange  # where its path moves over
    left_lane: str  # the lane it leaves


def queue_bypass(
    roadmap: RoadMap,
    route: EgoRoute,
    actors: Actors,
    near: np.ndarray,
    leader: int,
    s_m: float,
    speed_mps: float,
    ego_length_m: float,
    gap_m: float,
    left_lanes: set[str],
) -> Bypass | None:
    """A route into another lane that passes the standing leader (the actor index leader,
    gap_m ahead of the ego's front), or None. near: indices of the actors close enough to
    matter; left_lanes: lanes left this way before, never taken again."""
    if leader < 0 or actors.kind[leader] != ActorKind.VEHICLE:
        return None
    if actors.speed_mps[leader] >= STANDING_MPS:
        return None
    edge = route.edge_at(s_m)
    lane = route.lane_at(s_m)
    if edge.startswith(":"):
        return None
    if s_m + 0.5 * ego_length_m + gap_m > route.lane_end_at(s_m):
        return None  # the queue stands beyond this edge: another lane here may not pass it
    onward = route.remaining_edges(edge)
    here = roadmap.lanes[lane].index
    candidates = [
        ln
        for ln in lanes_onward(roadmap, edge, onward[1] if len(onward) > 1 else None)
        if ln != lane and ln not in left_lanes
    ]
    candidates.sort(key=lambda ln: (abs(roadmap.lanes[ln].index - here), roadmap.lanes[ln].index))
    s_past = s_m + 0.5 * ego_length_m + gap_m + float(actors.length_m[leader]) + FREE_PAST_M
    at = route.point_at(s_m)
    for target in candidates:
        t_lane = roadmap.lanes[target]
        _, lateral, _ = project_to_polyline(t_lane.centerline_m, t_lane.s_m, at)
        change_m = change_length_m(abs(lateral), speed_mps)
        if gap_m < CLEAR_OF_LANE_AT * change_m:
            continue
        lo, hi = sorted((here, t_lane.index))
        between = {ln for ln in roadmap.edge_lanes[edge] if lo <= roadmap.lanes[ln].index <= hi}
        crossed = between - {lane}
        # The lanes crossed on the way need to be free only until the ego is over them.
        s_over = s_m + change_m + 0.5 * ego_length_m
        horizons = {ln: (s_past if ln == target else s_over) for ln in crossed}
        if not _free(roadmap, actors, near, horizons, at, s_m, ego_length_m):
            continue
        try:
            moved = route_via_lane(roadmap, route, s_m, target, change_m)
        except RouteError:
            continue
        change = LaneChange(s_m, s_m + change_m, target, abs(lateral))
        return Bypass(moved, change, lane)
    return None


def _free(
    roadmap: RoadMap,
    actors: Actors,
    near: np.ndarray,
    horizons_m: dict[str, float],
    ego_xy_m: np.ndarray,
    s_m: float,
    ego_length_m: float,
) -> bool:
    """No vehicle reaches into these lanes, or into the lanes that lead into them
    (gap_acceptance.LaneFrame), from close behind the ego (or coming up fast) to the lane's
    horizon (route s)."""
    for lane_id, horizon_m in horizons_m.items():
        lane = roadmap.lanes[lane_id]
        frame = LaneFrame.of(roadmap, lane_id)
        x_ego, _, _ = project_to_polyline(lane.centerline_m, lane.s_m, ego_xy_m)
        for i, x in frame.vehicles(roadmap, actors, near):
            behind_m = x_ego - x - 0.5 * (ego_length_m + actors.length_m[i])
            if behind_m > max(REAR_MIN_M, actors.speed_mps[i] * REAR_GAP_S):
                continue
            if x - 0.5 * actors.length_m[i] > x_ego + (horizon_m - s_m):
                continue
            return False
    return True
