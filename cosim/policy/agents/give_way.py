"""Giving way to traffic with priority at a junction (idm).

A route link that must give way, a minor green `g` at a signal (a left turn across oncoming
traffic) or an unsignalized minor link `m`, crosses connections of the same junction that have
priority over it (the network's right-of-way table, cosim.policy.agents.junction_paths). The
ego goes only when no vehicle on such a connection, or on its way to one, would reach the
junction before the ego has cleared it. It waits where SUMO's own drivers wait: at the
connection's internal waiting point, where the connection has one (the end of its first
internal lane: a left turn waits inside the junction, out of the way of those behind it), else
at the stop line. Everything comes from the map and the perceived actors.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cosim.policy.agents.junction_paths import Relation, relation
from cosim.world.geometry import project_to_polyline
from cosim.world.levels import lanes_under
from cosim.world.roadmap import Link, RoadMap
from cosim.world.route import EgoRoute
from cosim.world.state import ActorKind, Actors

GIVE_WAY_LETTERS = frozenset("g")  # a signal's minor green
UNSIGNALIZED_MINOR_STATES = frozenset("m")  # a priority junction's minor link
MOVING_MPS = 0.5  # slower, a vehicle before its line waits there (for its own signal or a gap)
MARGIN_S = 1.5  # the ego clears a foe's path this much before the foe comes


@dataclass(frozen=True)
class GiveWay:
    """A route link that gives way: where the ego waits (route s of its front) and where it
    has cleared the junction, and the lanes traffic with priority comes on."""

    link_index: int  # into route.links
    wait_s_m: float
    exit_s_m: float
    approach_lanes: frozenset[str]  # the priority connections' incoming lanes
    junction_lanes: frozenset[str]  # ... and their internal lanes


def give_ways(rm: RoadMap, route: EgoRoute) -> list[GiveWay]:
    """Every route link that may have to give way (by its letter at the time), in order."""
    out = []
    spans = route.junction_spans_m()
    for k, ((s_line, link), (_, s_exit)) in enumerate(zip(route.links, spans, strict=True)):
        if not link.tls_id and link.state not in UNSIGNALIZED_MINOR_STATES:
            continue
        foes = [
            other
            for other in rm.links
            if other.junction_id == link.junction_id
            and other.allows_vehicles
            and other.from_lane != link.from_lane
            and relation(rm, link, other) is Relation.OTHER_FIRST
        ]
        if not foes:
            continue
        out.append(
            GiveWay(
                k,
                _waiting_point_s(route, link, s_line),
                s_exit,
                frozenset(f.from_lane for f in foes),
                frozenset(v for f in foes for v in f.via_lane_ids),
            )
        )
    return out


def _waiting_point_s(route: EgoRoute, link: Link, s_line_m: float) -> float:
    """The start (route s) of the connection's second internal lane, its internal waiting
    point, or the stop line where it has a single one."""
    if len(link.via_lane_ids) < 2:
        return s_line_m
    second = link.via_lane_ids[1]
    for lane_id, start in zip(route.lane_ids, route.lane_start_s_m, strict=True):
        if lane_id == second and start >= s_line_m - 1e-6:
            return float(start)
    return s_line_m


def gives_way_now(link: Link, letter: str) -> bool:
    """Whether the link must give way with its signal showing this letter."""
    if link.tls_id:
        return letter in GIVE_WAY_LETTERS
    return link.state in UNSIGNALIZED_MINOR_STATES


def clear_time_s(distance_m: float, speed_mps: float, accel_mps2: float) -> float:
    """Time to cover distance_m from speed_mps at a constant acceleration."""
    v = max(speed_mps, 0.0)
    return (-v + math.sqrt(v * v + 2.0 * accel_mps2 * max(distance_m, 0.0))) / accel_mps2


def priority_traffic_comes(
    rm: RoadMap,
    give_way: GiveWay,
    actors: Actors,
    near: np.ndarray,
    within_s: float,
) -> bool:
    """Whether a vehicle with priority crosses the junction now (moving on one of the
    priority connections) or reaches it within within_s (moving on one of their incoming
    lanes: its distance to the lane's end over its speed)."""
    for i in near:
        if actors.kind[i] == ActorKind.PEDESTRIAN or actors.speed_mps[i] < MOVING_MPS:
            continue
        under = set(lanes_under(rm, actors.xy_m[i], float(actors.heading_rad[i])))
        if under & give_way.junction_lanes:
            return True
        for lane_id in under & give_way.approach_lanes:
            lane = rm.lanes[lane_id]
            s, _, _ = project_to_polyline(lane.centerline_m, lane.s_m, actors.xy_m[i])
            front_to_end_m = float(lane.s_m[-1]) - s - 0.5 * float(actors.length_m[i])
            if front_to_end_m / float(actors.speed_mps[i]) < within_s:
                return True
    return False
