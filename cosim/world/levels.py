"""Roads on different levels: lanes that cross in the plan with no junction between them.

SUMO networks carry no heights as a rule (OpenStreetMap imports, plain XML); a bridge or a
tunnel is two lanes whose shapes cross away from any junction they share. SUMO's vehicles meet
only on one lane or inside one junction, so its traffic drives over and under such a crossing
through anything there, and two cars that overlap in the plan view at one are on two levels,
not in contact (`cosim.metrics.collisions`).

A car is taken to be on the lanes whose area reaches its centre and that point its way; two
lanes are at one level where they cross within NEAR_JUNCTION_M of a junction both belong to
(junctions joined by an edge shorter than JOIN_EDGE_M counting as one: OSM splits a junction
into several a few metres apart), on two levels where they cross anywhere else. A car whose
lanes cannot be told (off every lane, crossing at a shallow angle, a pedestrian) is on the
ego's level.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import shapely
from shapely.geometry import LineString, Point

from cosim.world.geometry import project_to_polyline, wrap_angle
from cosim.world.roadmap import Lane, RoadMap

# Junctions joined by an edge shorter than this are one place (the drivable area smooths
# passages over lanes this short too: cosim.world.roadmap._passage_paths).
JOIN_EDGE_M = 32.0
# Two lanes of one junction that cross within this of its outline cross at grade.
NEAR_JUNCTION_M = 10.0
# A car is on a lane whose area lies within this of its centre ...
LANE_REACH_M = 1.0
# ... and whose direction there is within this of its heading (a car crossing a lane at a
# shallower angle cannot be told from one on it, and stays on the ego's level).
HEADING_MATCH_RAD = np.pi / 4
# The two lanes' crossing must lie this close to where the boxes touch.
CROSSING_REACH_M = 15.0


def along_lane(lane: Lane, xy_m: np.ndarray, heading_rad: float) -> tuple[float, float] | None:
    """(s, lateral) of xy_m on the lane where a car there heading heading_rad drives along it
    (the lane's direction there within HEADING_MATCH_RAD), else None."""
    if len(lane.centerline_m) < 2:
        return None
    s, lateral, seg = project_to_polyline(lane.centerline_m, lane.s_m, xy_m)
    d = lane.centerline_m[seg + 1] - lane.centerline_m[seg]
    if abs(wrap_angle(float(np.arctan2(d[1], d[0])) - heading_rad)) >= HEADING_MATCH_RAD:
        return None
    return s, lateral


def lanes_under(roadmap: RoadMap, xy_m: np.ndarray, heading_rad: float) -> list[str]:
    """Vehicle lanes a car at xy_m heading heading_rad may be driving on."""
    return [
        lane_id
        for lane_id in roadmap.lanes_near(xy_m, LANE_REACH_M)
        if along_lane(roadmap.lanes[lane_id], xy_m, heading_rad) is not None
    ]


def _junctions_of(roadmap: RoadMap, lane_id: str) -> set[str]:
    """The junctions at the lane's ends (its own, for a junction-internal lane) and those
    joined to them by a short edge."""
    edge = roadmap.net.getLane(lane_id).getEdge()
    nodes = {n for n in (edge.getFromNode(), edge.getToNode()) if n is not None}
    out = {n.getID() for n in nodes}
    for node in nodes:
        for e in (*node.getIncoming(), *node.getOutgoing()):
            if e.getFunction() == "" and e.getLength() < JOIN_EDGE_M:
                out |= {e.getFromNode().getID(), e.getToNode().getID()}
    return out


@lru_cache(maxsize=65536)
def _crossings(roadmap: RoadMap, a: str, b: str) -> tuple[tuple[Point, bool], ...]:
    """Where lanes a and b cross, each point with whether it is at grade: by a junction both
    belong to. () where they do not cross, or are drawn on each other (no point to tell)."""
    la, lb = roadmap.lanes[a], roadmap.lanes[b]
    if la.edge_id == lb.edge_id:
        return ()
    parts = shapely.get_parts(LineString(la.centerline_m).intersection(LineString(lb.centerline_m)))
    if not all(isinstance(p, Point) for p in parts):
        return ()
    shared = [
        roadmap.junction_polygons[j]
        for j in _junctions_of(roadmap, a) & _junctions_of(roadmap, b)
        if j in roadmap.junction_polygons
    ]
    return tuple((p, any(j.distance(p) <= NEAR_JUNCTION_M for j in shared)) for p in parts)


def lanes_apart(roadmap: RoadMap, a: str, b: str, near_xy_m: np.ndarray) -> bool:
    """True when lanes a and b cross near near_xy_m on two levels (the module docstring)."""
    if a == b:
        return False
    points = _crossings(roadmap, *sorted((a, b)))
    if not points:
        return False
    near = Point(near_xy_m)
    here, at_grade = min(points, key=lambda pg: near.distance(pg[0]))
    return here.distance(near) <= CROSSING_REACH_M and not at_grade


def apart_from_lanes(
    roadmap: RoadMap,
    lanes: list[str],
    xy_m: np.ndarray,
    heading_rad: float,
    near_xy_m: np.ndarray,
) -> bool:
    """True when a car at xy_m heading heading_rad is on lanes (lanes_under) that all cross
    every one of `lanes` near near_xy_m on another level."""
    under = lanes_under(roadmap, xy_m, heading_rad)
    if not lanes or not under:
        return False
    return all(lanes_apart(roadmap, a, b, near_xy_m) for a in lanes for b in under)


def on_other_levels(
    roadmap: RoadMap,
    xy_a_m: np.ndarray,
    heading_a_rad: float,
    xy_b_m: np.ndarray,
    heading_b_rad: float,
    contact_xy_m: np.ndarray,
) -> bool:
    """True when two cars whose boxes touch at contact_xy_m are on roads of two levels: each
    is on lanes (lanes_under) and every lane of one crosses every lane of the other there
    apart (lanes_apart)."""
    under_a = lanes_under(roadmap, xy_a_m, heading_a_rad)
    return apart_from_lanes(roadmap, under_a, xy_b_m, heading_b_rad, contact_xy_m)
