"""Cars that cross the ego's path inside a junction once past their own waiting point (idm).

The right-of-way table (cosim.policy.agents.junction_paths) says who goes first where two
connections of a junction cross, and idm gives way where it must (cosim.policy.agents.give_way).
It does not say what a car does that is already inside the junction, past the point where its
connection waits: such a car is committed, and on real maps SUMO's cars drive on from there
while the ego, moved onto the lanes by pose, is crossing their path (a left turner that moves
off from its internal waiting point as the ego leaves its own). So idm yields to the car, not
to the table: where a car moving on the committed part of a crossing connection reaches the
conflict zone before the ego has cleared it, the ego stops before the zone while it still can.

The conflict zone is where two boxes on the two paths would come within CONFLICT_MARGIN_M of
each other: the stretch of each path closer to the other path than the two half widths and
the margin. Everything comes from the map and the perceived actors.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import LineString

from cosim.policy.agents.give_way import MOVING_MPS, clear_time_s
from cosim.policy.agents.junction_paths import (
    MATCH_HEADING_RAD,
    MATCH_LATERAL_M,
    Relation,
    relation,
)
from cosim.world.geometry import project_to_polyline, wrap_angle
from cosim.world.roadmap import Link, RoadMap
from cosim.world.route import EgoRoute
from cosim.world.state import ActorKind, Actors

OTHER_WIDTH_M = 2.0  # the width a crossing car's path is reserved for (a wide car)
CONFLICT_MARGIN_M = 0.3  # boxes closer than this, side to side, conflict
SAMPLE_STEP_M = 0.25  # path sampling for the zones
ZONE_REACH_M = 10.0  # the route's path this far before the stop line and after the exit
CROSS_MARGIN_S = 1.0  # the ego clears a zone this long before a crossing car reaches it
YIELD_MARGIN_M = 0.3  # the ego's front stands this far before the zone (which has its margin)
# A crossing car is taken to speed up at SUMO's default car acceleration: one that moves
# off from its waiting point reaches the zone in a second or two, not at its speed of now.
OTHER_ACCEL_MPS2 = 2.6


@dataclass(frozen=True)
class CrossingPath:
    """The committed part of a connection that crosses the ego's at a junction of its route:
    its internal lanes after the connection's waiting point, chained (centerline, s and each
    lane's start along the chain), and the conflict zone on both paths."""

    lane_ids: tuple[str, ...]
    lanes: tuple[tuple[np.ndarray, np.ndarray, float], ...]  # (centerline (P, 2), s (P,), start)
    ego_in_s_m: float  # route s where the ego's box enters the zone (its front)
    ego_out_s_m: float  # ... where the zone ends (the ego has cleared it once its rear is past)
    other_in_m: float  # along the chain: where the other car's front enters the zone
    other_out_m: float  # ... and where it ends
    bounds_m: tuple[float, float, float, float]  # x, y min and max of where a front can match

    def front_along_m(self, front_xy_m: np.ndarray, heading_rad: float) -> float | None:
        """Where a front bumper is along the chain, or None where it is on none of its lanes
        (within MATCH_LATERAL_M of a lane's centre, heading along it within MATCH_HEADING_RAD)."""
        for pts, s, start in self.lanes:
            along, lat, seg = project_to_polyline(pts, s, front_xy_m)
            d = pts[seg + 1] - pts[seg]
            off_heading = wrap_angle(heading_rad - float(np.arctan2(d[1], d[0])))
            if abs(lat) <= MATCH_LATERAL_M and abs(off_heading) <= MATCH_HEADING_RAD:
                return start + float(along)
        return None


def conflict_span_m(
    path_m: np.ndarray, path_s_m: np.ndarray, other_m: np.ndarray, within_m: float
) -> tuple[float, float] | None:
    """(first, last) s along path (polyline (P, 2) with its s (P,)) that lies within within_m
    of the other polyline, sampled every SAMPLE_STEP_M; None where none does."""
    s = np.arange(float(path_s_m[0]), float(path_s_m[-1]) + 1e-9, SAMPLE_STEP_M)
    x = np.interp(s, path_s_m, path_m[:, 0])
    y = np.interp(s, path_s_m, path_m[:, 1])
    near = shapely.distance(shapely.points(x, y), LineString(other_m)) <= within_m
    if not near.any():
        return None
    return float(s[near][0]), float(s[near][-1])


def _committed_lanes(rm: RoadMap, link: Link) -> list[str]:
    """The connection's internal lanes a car is committed on: after its internal waiting
    point where it has one (the first of several internal lanes ends there), else all."""
    lanes = [v for v in link.via_lane_ids if v in rm.lanes and len(rm.lanes[v].centerline_m) >= 2]
    return lanes[1:] if len(link.via_lane_ids) >= 2 else lanes


def crossing_paths(rm: RoadMap, route: EgoRoute, ego_width_m: float) -> list[list[CrossingPath]]:
    """For each junction link of the route (route.links order), the committed parts of the
    vehicle connections of that junction that cross its own and meet the route's path."""
    within_m = 0.5 * ego_width_m + 0.5 * OTHER_WIDTH_M + CONFLICT_MARGIN_M
    out = []
    for (s_line, link), (_, s_exit) in zip(route.links, route.junction_spans_m(), strict=True):
        s_lo = max(s_line - ZONE_REACH_M, 0.0)
        s_hi = min(s_exit + ZONE_REACH_M, route.length_m)
        s_route = np.arange(s_lo, s_hi + 1e-9, SAMPLE_STEP_M)
        route_m = np.array([route.point_at(float(x)) for x in s_route])
        found = []
        for other in rm.links:
            if other.junction_id != link.junction_id or not other.allows_vehicles:
                continue
            if relation(rm, link, other) not in (Relation.EGO_FIRST, Relation.OTHER_FIRST):
                continue
            lanes, start = [], 0.0
            lane_ids = tuple(_committed_lanes(rm, other))
            for lane_id in lane_ids:
                lane = rm.lanes[lane_id]
                lanes.append((lane.centerline_m, lane.s_m, start))
                start += float(lane.s_m[-1])
            if not lanes:
                continue
            chain_m = np.concatenate([pts for pts, _, _ in lanes])
            chain_s = np.concatenate([s + s0 for _, s, s0 in lanes])
            keep = np.concatenate([[True], np.diff(chain_s) > 1e-9])  # joints appear twice
            chain_m, chain_s = chain_m[keep], chain_s[keep]
            on_route = conflict_span_m(route_m, s_route, chain_m, within_m)
            on_other = conflict_span_m(chain_m, chain_s, route_m, within_m)
            if on_route is None or on_other is None:
                continue
            lo, hi = chain_m.min(axis=0) - MATCH_LATERAL_M, chain_m.max(axis=0) + MATCH_LATERAL_M
            bounds = (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))
            found.append(CrossingPath(lane_ids, tuple(lanes), *on_route, *on_other, bounds))
        out.append(found)
    return out


def crossing_yield_gap_m(
    paths: list[CrossingPath],
    actors: Actors,
    near: np.ndarray,
    s_front_m: float,
    ego_speed_mps: float,
    ego_length_m: float,
    max_accel_mps2: float,
    comfort_decel_mps2: float,
) -> float:
    """Gap from the ego's front to where it stands for a car on one of paths that reaches
    the conflict zone (speeding up at OTHER_ACCEL_MPS2) within CROSS_MARGIN_S of the ego
    clearing it (at max_accel_mps2), or is in it; inf where no car does, or the ego can no
    longer stop before the zone at comfort_decel_mps2 (it has to go on)."""
    near = np.asarray(near, dtype=int)
    movers = near[
        (actors.kind[near] != ActorKind.PEDESTRIAN) & (actors.speed_mps[near] >= MOVING_MPS)
    ]
    if len(movers) == 0:
        return np.inf
    heading = actors.heading_rad[movers]
    fronts = actors.xy_m[movers] + 0.5 * actors.length_m[movers, None] * np.stack(
        [np.cos(heading), np.sin(heading)], axis=1
    )
    v = max(float(ego_speed_mps), 0.0)
    best = np.inf
    for path in paths:
        gap_m = path.ego_in_s_m - YIELD_MARGIN_M - s_front_m
        if gap_m < 0.0 or v * v / (2.0 * comfort_decel_mps2) > gap_m or gap_m >= best:
            continue
        to_clear_m = path.ego_out_s_m + ego_length_m - s_front_m
        ego_clear_s = clear_time_s(to_clear_m, v, max_accel_mps2) + CROSS_MARGIN_S
        x0, y0, x1, y1 = path.bounds_m  # a front outside cannot be on the path's lanes
        inside = (
            (fronts[:, 0] >= x0)
            & (fronts[:, 0] <= x1)
            & (fronts[:, 1] >= y0)
            & (fronts[:, 1] <= y1)
        )
        for k in np.flatnonzero(inside):
            i = int(movers[k])
            along = path.front_along_m(fronts[k], float(heading[k]))
            if along is None or along > path.other_out_m + float(actors.length_m[i]):
                continue  # not on it, or past the zone
            speed = float(actors.speed_mps[i])
            arrives_s = clear_time_s(path.other_in_m - along, speed, OTHER_ACCEL_MPS2)
            if arrives_s < ego_clear_s:
                best = gap_m
                break
    return best
