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

import numpy as np
import shapely
from shapely.geometry import LineString, Point

from cosim.world.geometry import project_to_polyline, wrap_angle
from cosim.world.roadmap import RoadMap

# Junctions joined by an edge shorter than this are one place (the drivable area smooths
# passages over lanes this short too: cosim.world.roadmap._passage_chains).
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


def lanes_under(roadmap: RoadMap, xy_m: np.ndarray, heading_rad: float) -> list[str]:
    """Vehicle lanes a car at xy_m heading heading_rad may be driving on."""
    out = []
    for lane_id in roadmap.lanes_near(xy_m, LANE_REACH_M):
        lane = roadmap.lanes[lane_id]
        if len(lane.centerline_m) < 2:
            continue
        _, _, seg = project_to_polyline(lane.centerline_m, lane.s_m, xy_m)
        d = lane.centerline_m[seg + 1] - lane.centerline_m[seg]
        if abs(wrap_angle(float(np.arctan2(d[1], d[0])) - heading_rad)) < HEADING_MATCH_RAD:
            out.append(lane_id)
    return out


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


def lanes_apart(roadmap: RoadMap, a: str, b: str, near_xy_m: np.ndarray) -> bool:
    """True when lanes a and b cross near near_xy_m on two levels (the module docstring)."""
    la, lb = roadmap.lanes[a], roadmap.lanes[b]
    if la.edge_id == lb.edge_id:
        return False
    crossing = shapely.get_parts(
        LineString(la.centerline_m).intersection(LineString(lb.centerline_m))
    )
    points = [p for p in crossing if isinstance(p, Point)]
    if len(points) != len(crossing) or not points:  # no crossing, or lanes drawn on each other
        return False
    near = Point(near_xy_m)
    here = min(points, key=near.distance)
    if here.distance(near) > CROSSING_REACH_M:
        return False
    shared = _junctions_of(roadmap, a) & _junctions_of(roadmap, b)
    return all(
        roadmap.junction_polygons[j].distance(here) > NEAR_JUNCTION_M
        for j in shared
        if j in roadmap.junction_polygons
    )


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
    under_b = lanes_under(roadmap, xy_b_m, heading_b_rad)
    if not under_a or not under_b:
        return False
    return all(lanes_apart(roadmap, a, b, contact_xy_m) for a in under_a for b in under_b)
