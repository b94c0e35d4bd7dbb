"""Scripted actors of a scenario, placed into the session before the first step."""

from __future__ import annotations

import numpy as np

from cosim.scenario.placement import actor_id_of, lane_pose
from cosim.scenario.variations import Variation
from cosim.sumo.session import Session
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute


class ActorError(ValueError):
    pass


def _lane(roadmap: RoadMap, edge: str, lane_index: int, actor: str):
    lanes = roadmap.edge_lanes.get(edge)
    if lanes is None:
        raise ActorError(f"actor {actor}: unknown edge {edge!r}")
    if not 0 <= lane_index < len(lanes):
        raise ActorError(f"actor {actor}: edge {edge!r} has lanes 0..{len(lanes) - 1}")
    return roadmap.lanes[lanes[lane_index]]


def _lane_pose(
    roadmap: RoadMap, edge: str, lane_index: int, pos_m: float, actor: str
) -> tuple[float, np.ndarray, float, np.ndarray]:
    """(s clipped to the lane, centre point, heading, unit vector to the left) at pos_m."""
    return lane_pose(_lane(roadmap, edge, lane_index, actor), pos_m)


def _along_edges(roadmap: RoadMap, edges: tuple[str, ...], pos_m: float) -> tuple[str, float]:
    """(edge, position on it) pos_m along the chain of edges (the last edge's end at most)."""
    for edge in edges:
        length = roadmap.lanes[roadmap.edge_lanes[edge][0]].length_m
        if pos_m <= length - 1.0:
            return edge, max(pos_m, 1.0)
        pos_m -= length
    return edges[-1], roadmap.lanes[roadmap.edge_lanes[edges[-1]][0]].length_m - 1.0


def place_actors(session: Session, variation: Variation, roadmap: RoadMap, route: EgoRoute) -> None:
    for i, actor in enumerate(variation.scenario.actor):
        actor_id = actor_id_of(actor, i)
        if actor.kind == "parked":
            edge = actor.edge or actor.edges[0]
            s, centre, heading, left = _lane_pose(roadmap, edge, actor.lane, actor.pos_m, actor_id)
            centre = centre + actor.lateral_m * left
            session.actors.add_parked_vehicle(
                actor_id, edge, actor.lane, s, centre, heading, actor.length_m, actor.width_m
            )
        elif actor.kind == "slow_vehicle":
            edges = actor.edges or route.remaining_edges(actor.edge) or (actor.edge,)
            _lane(roadmap, edges[0], actor.lane, actor_id)
            session.actors.add_constant_speed_vehicle(
                actor_id, tuple(edges), actor.lane, actor.pos_m, actor.speed_mps
            )
            if actor.stop_after_m is not None:
                edge, pos_m = _along_edges(roadmap, edges, actor.pos_m + actor.stop_after_m)
                session.actors.add_stop(actor_id, edge, actor.lane, pos_m, actor.stop_s)
        elif actor.kind == "crossing_pedestrian":
            edge = actor.edge or actor.edges[0]
            _, centre, _, left = _lane_pose(roadmap, edge, actor.lane, actor.pos_m, actor_id)
            session.actors.add_crossing_pedestrian(
                actor_id,
                edge,
                centre + actor.lateral_m * left,
                centre + actor.to_lateral_m * left,
                actor.depart_s,
                actor.speed_mps or 1.2,
            )
        elif actor.kind == "pedestrian":
            session.actors.add_pedestrian(
                actor_id,
                actor.from_edge,
                actor.to_edge,
                actor.pos_m,
                actor.depart_s,
                actor.speed_mps or 1.2,
            )
