"""Where a scenario puts the ego and its scripted actors, as pure functions of the scenario and
the map: the ego's route, its start pose and the actors' ids in SUMO. Validation reads them
without starting SUMO; the session places them (cosim.loop.ego_start, cosim.sumo.actors).
"""

from __future__ import annotations

import math

import numpy as np

from controllers.vehicle import VehicleParams
from cosim.scenario.config import ActorConfig
from cosim.scenario.variations import Variation
from cosim.world.geometry import box_corners, boxes_overlap, heading_at_s, point_at_s
from cosim.world.roadmap import Lane, RoadMap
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


def lane_pose(lane: Lane, pos_m: float) -> tuple[float, np.ndarray, float, np.ndarray]:
    """(s clipped to the lane, centre point, heading, unit vector to the left) at pos_m."""
    s = min(max(pos_m, 0.0), float(lane.s_m[-1]))
    heading = float(heading_at_s(lane.centerline_m, lane.s_m, s))
    left = np.array([-math.sin(heading), math.cos(heading)])
    return s, point_at_s(lane.centerline_m, lane.s_m, s), heading, left


def parked_on_ego_start(
    variation: Variation, roadmap: RoadMap, route: EgoRoute, vehicle: VehicleParams
) -> int | None:
    """Index of the first parked actor whose box overlaps the ego's box at its start (the run
    would open with a collision nobody drove into), or None."""
    start = initial_ego(route, variation)
    ego_box = box_corners(start.xy_m, start.heading_rad, vehicle.length_m, vehicle.width_m)[0]
    for i, actor in enumerate(variation.scenario.actor):
        if actor.kind != "parked":
            continue
        edge = actor.edge or actor.edges[0]
        if edge not in route.edges:  # elsewhere: never at the start, maybe on another level
            continue
        lane = roadmap.lanes[roadmap.edge_lanes[edge][actor.lane]]
        _, centre, heading, left = lane_pose(lane, actor.pos_m)
        box = box_corners(centre + actor.lateral_m * left, heading, actor.length_m, actor.width_m)
        if boxes_overlap(ego_box, box)[0]:
            return i
    return None


def ego_start_off_road_m(
    variation: Variation, roadmap: RoadMap, route: EgoRoute, vehicle: VehicleParams
) -> float:
    """How far the ego's box at its start reaches outside the drivable area (0 when it is on
    it), as the off-road metric measures a tick."""
    start = initial_ego(route, variation)
    corners = box_corners(start.xy_m, start.heading_rad, vehicle.length_m, vehicle.width_m)[0]
    return roadmap.distance_outside_drivable_m(corners)
