"""How the path of a vehicle inside a junction meets the ego's path there.

Footprint overlap with the band the ego sweeps cannot tell a car stuck across the ego's path
from a turning car that waits, at its own waiting position beside the ego's path, for the ego
to pass: on real maps the second stands a few tenths of a metre from the ego's side, and an
ego that waits for it waits for ever (it waits for the ego). A vehicle inside a junction is
matched to the junction connection it is on (its front bumper on the connection's internal
lanes, heading along them; SUMO drives the front bumper on the lane), and that connection is
judged against the ego's at the same junction from the network's right-of-way table (the
junction's `<request>` foes and response):

- SAME_PATH: the ego's own connection, or one into the same lane (merging): a leader;
- EGO_FIRST: it crosses the ego's connection and must give way to it;
- APART: it does not conflict with the ego's connection;
- OTHER_FIRST: it crosses and the ego gives way to it.

Everything comes from the map and the perceived pose; nothing from SUMO's vehicle state.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import numpy as np

from cosim.world.geometry import project_to_polyline
from cosim.world.roadmap import Link, RoadMap
from cosim.world.route import EgoRoute

MATCH_LATERAL_M = 1.0  # the front bumper this close to an internal lane's centre is on it
MATCH_HEADING_RAD = 0.6  # ... and heading along it within this


class Relation(Enum):
    SAME_PATH = "same_path"
    EGO_FIRST = "ego_first"
    APART = "apart"
    OTHER_FIRST = "other_first"


@dataclass(frozen=True)
class _Candidate:
    relation: Relation
    lanes: tuple[tuple[np.ndarray, np.ndarray], ...]  # (centerline (P, 2), s (P,)) per via lane


@dataclass(frozen=True)
class RouteJunction:
    """One junction the route passes: from the ego's stop line (s) to where it leaves it."""

    s_line_m: float
    s_exit_m: float
    candidates: tuple[_Candidate, ...]

    def relations(self, front_xy_m: np.ndarray, heading_rad: float) -> set[Relation]:
        """Relations of every connection whose internal lanes the front bumper is on."""
        found = set()
        for cand in self.candidates:
            for pts, s in cand.lanes:
                _, lat, seg = project_to_polyline(pts, s, front_xy_m)
                d = pts[seg + 1] - pts[seg]
                dh = np.remainder(heading_rad - np.arctan2(d[1], d[0]) + np.pi, 2 * np.pi) - np.pi
                if abs(lat) <= MATCH_LATERAL_M and abs(dh) <= MATCH_HEADING_RAD:
                    found.add(cand.relation)
                    break
        return found


def _connection(rm: RoadMap, link: Link):
    for conn in rm.net.getLane(link.from_lane).getOutgoing():
        if conn.getToLane().getID() == link.to_lane:
            return conn
    return None


def relation(rm: RoadMap, ego: Link, other: Link) -> Relation:
    """How other meets ego at their junction, from the network's right-of-way table."""
    if other is ego or other.to_lane == ego.to_lane:
        return Relation.SAME_PATH
    node = rm.net.getNode(ego.junction_id)
    conn_ego, conn_other = _connection(rm, ego), _connection(rm, other)
    if node is None or conn_ego is None or conn_other is None:
        return Relation.OTHER_FIRST  # unknown: the cautious answer
    i_ego, i_other = node.getLinkIndex(conn_ego), node.getLinkIndex(conn_other)
    if i_ego < 0 or i_other < 0 or i_ego not in node._foes or i_other not in node._foes:
        return Relation.OTHER_FIRST
    if not node.areFoes(i_ego, i_other):
        return Relation.APART
    if node.forbids(conn_ego, conn_other):
        return Relation.EGO_FIRST
    return Relation.OTHER_FIRST


def route_junctions(rm: RoadMap, route: EgoRoute) -> list[RouteJunction]:
    """Every junction passage of the route with the vehicle connections of that junction."""
    out = []
    for (s_line, link), (_, s_exit) in zip(route.links, route.junction_spans_m(), strict=True):
        candidates = []
        for other in rm.links:
            if other.junction_id != link.junction_id or not other.allows_vehicles:
                continue
            lanes = tuple(
                (rm.lanes[v].centerline_m, rm.lanes[v].s_m)
                for v in other.via_lane_ids
                if v in rm.lanes and len(rm.lanes[v].centerline_m) >= 2
            )
            if lanes:
                candidates.append(_Candidate(relation(rm, link, other), lanes))
        out.append(RouteJunction(s_line, s_exit, tuple(candidates)))
    return out
