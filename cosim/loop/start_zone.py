"""The road the ego's start must be free on: its spot, the lane behind it and every lane that
feeds into that one, back to a set distance.

SUMO inserts its own cars only where the gap ahead and behind is safe; the harness places the
ego itself, so it waits until this zone holds no other vehicle. On real networks the first
edge is often short and the cars that could run into the ego come through the junction behind
it, round a corner: a straight box behind the ego misses them, the lanes do not.
"""

from __future__ import annotations

import shapely
from shapely.geometry.base import BaseGeometry
from shapely.ops import substring

from cosim.world.geometry import buffer_polyline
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


def start_zone(
    roadmap: RoadMap, lane_id: str, s_m: float, behind_m: float, ahead_m: float
) -> BaseGeometry:
    """Area of lane_id from s_m - behind_m to s_m + ahead_m, plus the lanes (and junction
    passages) leading into it up to behind_m back in all."""
    feeders: dict[str, list[tuple[str, tuple[str, ...]]]] = {}
    for link in roadmap.links:
        feeders.setdefault(link.to_lane, []).append((link.from_lane, link.via_lane_ids))
    pieces = [_piece(roadmap, lane_id, s_m - behind_m, s_m + ahead_m)]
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
                pieces.append(_piece(roadmap, via, length - remaining, length))
                remaining -= length
            if remaining > 0.0:
                length = float(roadmap.lanes[from_lane].s_m[-1])
                pieces.append(_piece(roadmap, from_lane, length - remaining, length))
                frontier.append((from_lane, remaining - length))
    return shapely.union_all([p for p in pieces if p is not None])
