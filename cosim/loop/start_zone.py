"""The road the ego's start must be free on: its spot, the lane behind it and every lane that
feeds into that one, back to a set distance.

SUMO inserts its own cars only where the gap ahead and behind is safe; the harness places the
ego itself, so it waits until this zone holds no other vehicle. On real networks the first
edge is often short and the cars that could run into the ego come through the junction behind
it, round a corner: a straight box behind the ego misses them, the lanes do not. A car on a
bridge over the zone, or in a tunnel under it, is on another level and does not take it
(cosim.world.levels).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry
from shapely.ops import substring

from cosim.world.geometry import box_corners, buffer_polyline
from cosim.world.levels import apart_from_lanes
from cosim.world.roadmap import RoadMap

_ZONE_PAD_M = 0.5  # each side of the lane: a car straddling its lane's edge still counts


def _piece(roadmap: RoadMap, lane_id: str, from_s: float, to_s: float) -> BaseGeometry | None:
    lane = roadmap.lanes[lane_id]
    line = shapely.LineString(lane.centerline_m)
    lo, hi = max(from_s, 0.0), min(to_s, float(lane.s_m[-1]))
    if hi - lo < 0.05:
        return None
    part = substring(line, lo, hi)
    if part.is_empty or part.length < 0.05:
        return None
    return buffer_polyline(shapely.get_coordinates(part), 0.5 * lane.width_m + _ZONE_PAD_M)


@dataclass(frozen=True)
class StartZone:
    """The zone's area and, lane by lane, the pieces it is made of."""

    area: BaseGeometry
    pieces: tuple[tuple[str, BaseGeometry], ...]

    def taken(
        self,
        roadmap: RoadMap,
        xy_m: np.ndarray,
        heading_rad: np.ndarray,
        length_m: np.ndarray,
        width_m: np.ndarray,
    ) -> bool:
        """Whether any of these cars (arrays of one row each) has its box in the zone, on the
        zone's level: a car whose lanes cross the zone's lanes it touches on another level
        (a bridge over it) leaves it free."""
        if len(xy_m) == 0:
            return False
        boxes = shapely.polygons(box_corners(xy_m, heading_rad, length_m, width_m))
        for row in np.flatnonzero(shapely.intersects(self.area, boxes)):
            box = boxes[row]
            touched = [lane for lane, piece in self.pieces if piece.intersects(box)]
            xy, heading = xy_m[row], float(heading_rad[row])
            if not apart_from_lanes(roadmap, touched, xy, heading, xy):
                return True
        return False


def start_zone(
    roadmap: RoadMap, lane_id: str, s_m: float, behind_m: float, ahead_m: float
) -> StartZone:
    """Area of lane_id from s_m - behind_m to s_m + ahead_m, plus the lanes (and junction
    passages) leading into it up to behind_m back in all."""
    feeders: dict[str, list[tuple[str, tuple[str, ...]]]] = {}
    for link in roadmap.links:
        feeders.setdefault(link.to_lane, []).append((link.from_lane, link.via_lane_ids))
    pieces = [(lane_id, _piece(roadmap, lane_id, s_m - behind_m, s_m + ahead_m))]
    frontier = [(lane_id, behind_m - s_m)]  # (lane, distance still to cover before its start)
    seen = {lane_id}
    while frontier:
        lane, left_m = frontier.pop()
        if left_m <= 0.0:
            continue
        for from_lane, vias in feeders.get(lane, ()):
            if not roadmap.lanes[from_lane].allows_vehicles or from_lane in seen:
                continue
            seen.add(from_lane)
            remaining = left_m
            for via in reversed(vias):
                length = float(roadmap.lanes[via].s_m[-1])
                pieces.append((via, _piece(roadmap, via, length - remaining, length)))
                remaining -= length
            if remaining > 0.0:
                length = float(roadmap.lanes[from_lane].s_m[-1])
                pieces.append((from_lane, _piece(roadmap, from_lane, length - remaining, length)))
                frontier.append((from_lane, remaining - length))
    kept = tuple((lane, piece) for lane, piece in pieces if piece is not None)
    area = shapely.union_all([piece for _, piece in kept])
    shapely.prepare(area)
    return StartZone(area, kept)
