"""Randomized situations for expert episodes: what the paper's scenario families test, and more.

Each episode gets, each with its own chance: parked cars beside the ego's lane (lateral -0.6 to
-1.8 m, away from junctions), a slow leader (2-8 m/s) ahead on the route, one that brakes to a
stop and goes on again, and a pedestrian crossing the route. Placements are drawn along the
route's own edges (passenger lanes only) from the episode's seeded generator, so any network
works and no episode reproduces a variation of a scenario file. No torch here.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from cosim.scenario.config import ActorConfig
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute

PARKED_LATERAL_M = (-1.8, -0.6)
SLOW_LEADER_MPS = (2.0, 8.0)
JUNCTION_KEEP_OUT_M = 50.0  # parked cars stand this far from an edge's end (room to return)
EDGE_START_KEEP_OUT_M = 15.0
MIN_SPACING_M = 25.0  # between two placed actors along the route


@dataclass(frozen=True)
class SituationOdds:
    parked_cars: float = 0.6  # chance of parked cars (1 or 2)
    slow_leader: float = 0.35
    stopping_leader: float = 0.25
    crossing_pedestrian: float = 0.2


# SUMO's own driver keeps to its lane: before a parked car it can only stand behind it, which
# teaches standing where the paper's driver nudges, so its episodes get no parked cars.
SUMO_EXPERT_ODDS = SituationOdds(parked_cars=0.0)


def _rightmost_vehicle_lane(roadmap: RoadMap, edge: str) -> int | None:
    lanes = [roadmap.lanes[lane] for lane in roadmap.edge_lanes[edge]]
    indices = [lane.index for lane in lanes if lane.allows_vehicles]
    return min(indices) if indices else None


def _route_edge_spans(roadmap: RoadMap, route: EgoRoute) -> list[tuple[str, float, float]]:
    """(edge, s where it starts on the route, its length) for the route's normal edges."""
    spans = []
    for lane_id, s0 in zip(route.lane_ids, route.lane_start_s_m, strict=True):
        lane = roadmap.lanes[lane_id]
        if not lane.is_internal:
            spans.append((lane.edge_id, float(s0), lane.length_m))
    return spans


def draw_situations(
    roadmap: RoadMap,
    route: EgoRoute,
    ego_start_s_m: float,
    rng: random.Random,
    odds: SituationOdds | None = None,
) -> tuple[ActorConfig, ...]:
    """Scripted actors for one episode, ahead of the ego's start on its route."""
    odds = odds or SituationOdds()
    spans = _route_edge_spans(roadmap, route)
    taken: list[float] = [ego_start_s_m]
    actors: list[ActorConfig] = []

    def free(s: float) -> bool:
        return all(abs(s - t) >= MIN_SPACING_M for t in taken)

    def spot(min_ahead_m: float, keep_out_end_m: float) -> tuple[str, float, int] | None:
        """(edge, position on it, lane index) ahead of the ego, or None."""
        for _ in range(20):
            edge, s0, length = rng.choice(spans)
            lo, hi = EDGE_START_KEEP_OUT_M, length - keep_out_end_m
            lane = _rightmost_vehicle_lane(roadmap, edge)
            if hi <= lo or lane is None:
                continue
            pos = rng.uniform(lo, hi)
            if s0 + pos > ego_start_s_m + min_ahead_m and free(s0 + pos):
                taken.append(s0 + pos)
                return edge, pos, lane
        return None

    if rng.random() < odds.parked_cars:
        for _ in range(rng.choice([1, 1, 2])):
            place = spot(40.0, JUNCTION_KEEP_OUT_M)
            if place:
                edge, pos, lane = place
                lateral = rng.uniform(*PARKED_LATERAL_M)
                actors.append(
                    ActorConfig("parked", edge=edge, lane=lane, pos_m=pos, lateral_m=lateral)
                )
    for kind_odds, stops in ((odds.slow_leader, False), (odds.stopping_leader, True)):
        if rng.random() >= kind_odds:
            continue
        place = spot(15.0, 5.0)
        if place is None:
            continue
        edge, pos, lane = place
        # below the lane's limit, with room for SUMO's per-car speed factor (SUMO refuses
        # to insert a car faster than limit x factor); one draw either way, as before
        limit = roadmap.lanes[roadmap.edge_lanes[edge][lane]].speed_limit_mps
        speed = rng.uniform(SLOW_LEADER_MPS[0], min(SLOW_LEADER_MPS[1], 0.8 * limit))
        actors.append(
            ActorConfig(
                "slow_vehicle",
                edge=edge,
                lane=lane,
                pos_m=pos,
                speed_mps=speed,
                stop_after_m=rng.uniform(20.0, 80.0) if stops else None,
                stop_s=rng.uniform(3.0, 15.0) if stops else 1e5,
            )
        )
    if rng.random() < odds.crossing_pedestrian:
        place = spot(30.0, 10.0)
        if place:
            edge, pos, lane = place
            side = rng.choice([-1.0, 1.0])
            actors.append(
                ActorConfig(
                    "crossing_pedestrian",
                    edge=edge,
                    lane=lane,
                    pos_m=pos,
                    lateral_m=5.0 * side,
                    to_lateral_m=-5.0 * side,
                    depart_s=rng.uniform(0.0, 15.0),
                    speed_mps=rng.uniform(1.0, 1.6),
                )
            )
    return tuple(actors)
