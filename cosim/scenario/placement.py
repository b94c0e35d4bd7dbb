"""Where a scenario puts the ego and its scripted actors, as pure functions of the scenario and
the map: the ego's route, its start pose and the actors' ids in SUMO. Validation reads them
without starting SUMO; the session places them (cosim.loop.ego_start, cosim.sumo.actors).
"""

from __future__ import annotations

import math

import numpy as np

from cosim.scenario.config import ActorConfig
from cosim.scenario.variations import Variation
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute, resolve_route
from cosim.world.state import EgoState


def route_for(variation: Variation, roadmap: RoadMap) -> EgoRoute:
    ego = variation.scenario.ego
    if ego.edges is not None:
        return resolve_route(roadmap, edges=list(ego.edges))
    return resolve_route(roadmap, from_edge=ego.from_edge, to_edge=ego.to_edge)


def initial_ego(route: EgoRoute, variation: Variation) -> EgoState:
    """Box centre at depart_pos_m along the route, shifted and turned by the scenario's offsets."""
    ego = variation.scenario.ego
    s = min(ego.depart_pos_m, route.length_m - 1.0)
    heading = route.heading_at(s)
    left = np.array([-math.sin(heading), math.cos(heading)])
    xy = route.point_at(s) + ego.lateral_offset_m * left
    return EgoState(
        xy_m=xy, heading_rad=heading + ego.heading_offset_rad, speed_mps=ego.depart_speed_mps
    )


def actor_id_of(actor: ActorConfig, index: int) -> str:
    """A scripted actor's id in SUMO: its own, or its kind and place in the scenario."""
    return actor.id or f"{actor.kind}_{index}"
