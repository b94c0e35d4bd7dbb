"""Scripted actors of a session: parked cars, constant-speed leads, pedestrians."""

from __future__ import annotations

import math
from dataclasses import dataclass

import libsumo
import numpy as np

from cosim.sumo.session.errors import SessionError
from cosim.world.geometry import compass_deg_from_heading_rad
from cosim.world.state import actor_route_id, actor_type_id


@dataclass(frozen=True)
class _Walker:
    """A scripted pedestrian crossing in a straight line, moved by the session every step."""

    person_id: str
    edge: str
    start_xy_m: np.ndarray
    end_xy_m: np.ndarray
    depart_s: float
    speed_mps: float


def _add_vehicle(
    actor_id: str, edges: list[str], lane_index: int, front_pos_m: float, speed_mps: float
) -> str:
    """Add a vehicle with a vType of its own (returned, to be tuned) on its own route.

    departPos is SUMO's front bumper position along the first edge.
    """
    type_id = actor_type_id(actor_id)
    libsumo.vehicletype.copy("DEFAULT_VEHTYPE", type_id)
    route_id = actor_route_id(actor_id)
    libsumo.route.add(route_id, edges)
    libsumo.vehicle.add(
        actor_id, route_id, typeID=type_id, depart="now", departLane=str(lane_index),
        departPos=f"{front_pos_m}", departSpeed=f"{speed_mps}",
    )  # fmt: skip
    return type_id


class ScriptedActors:
    """Adds scripted actors to the running simulation and moves the walkers every step."""

    def __init__(self) -> None:
        self.parked: set[str] = set()
        self._walkers: list[_Walker] = []

    def add_parked_vehicle(
        self,
        actor_id: str,
        edge: str,
        lane_index: int,
        pos_m: float,
        centre_xy_m: np.ndarray,
        heading_rad: float,
        length_m: float = 4.5,
        width_m: float = 1.8,
    ) -> None:
        """A stationary car at an exact pose (e.g. on the shoulder), kept ON its lane.

        (A `parking` stop would take it off the lane and followers would drive through it.)
        """
        type_id = _add_vehicle(actor_id, [edge], lane_index, pos_m + length_m / 2, 0.0)
        libsumo.vehicletype.setLength(type_id, length_m)
        libsumo.vehicletype.setWidth(type_id, width_m)
        libsumo.vehicle.setSpeedMode(actor_id, 0)
        libsumo.vehicle.setLaneChangeMode(actor_id, 0)
        libsumo.vehicle.setSpeed(actor_id, 0.0)
        front = np.asarray(centre_xy_m) + 0.5 * length_m * np.array(
            [math.cos(heading_rad), math.sin(heading_rad)]
        )
        libsumo.vehicle.moveToXY(
            actor_id,
            edge,
            lane_index,
            float(front[0]),
            float(front[1]),
            compass_deg_from_heading_rad(heading_rad),
            3,
        )
        self.parked.add(actor_id)

    def add_constant_speed_vehicle(
        self,
        actor_id: str,
        edges: tuple[str, ...],
        lane_index: int,
        pos_m: float,
        speed_mps: float,
    ) -> None:
        """A lead car that holds one speed: no speed deviation, no driver imperfection."""
        type_id = _add_vehicle(actor_id, list(edges), lane_index, pos_m + 2.5, speed_mps)
        libsumo.vehicletype.setSpeedDeviation(type_id, 0.0)
        libsumo.vehicletype.setImperfection(type_id, 0.0)
        libsumo.vehicle.setLaneChangeMode(actor_id, 0)
        libsumo.vehicle.setMaxSpeed(actor_id, max(speed_mps, 0.01))
        libsumo.vehicle.setSpeed(actor_id, speed_mps)

    def add_stop(
        self, actor_id: str, edge: str, lane_index: int, pos_m: float, duration_s: float
    ) -> None:
        """The vehicle brakes (at its vType's decel) to a stop on its lane at pos_m of edge,
        stands for duration_s, then goes on."""
        libsumo.vehicle.setStop(
            actor_id, edge, pos=pos_m, laneIndex=lane_index, duration=duration_s
        )

    def add_pedestrian(
        self,
        actor_id: str,
        from_edge: str,
        to_edge: str,
        pos_m: float,
        depart_s: float,
        speed_mps: float = 1.2,
    ) -> None:
        """A person who walks from one edge to another, routed by SUMO over crossings."""
        # depart_s counts from now (the ego's insertion), not from the start of SUMO's clock.
        libsumo.person.add(
            actor_id, from_edge, pos_m, depart=libsumo.simulation.getTime() + depart_s
        )
        stages = libsumo.simulation.findIntermodalRoute(from_edge, to_edge, modes="")
        if not stages:
            raise SessionError(f"pedestrian {actor_id}: no walking route {from_edge} -> {to_edge}")
        for stage in stages:
            libsumo.person.appendStage(actor_id, stage)
        libsumo.person.setSpeed(actor_id, speed_mps)

    def add_crossing_pedestrian(
        self,
        actor_id: str,
        edge: str,
        start_xy_m: np.ndarray,
        end_xy_m: np.ndarray,
        depart_s: float,
        speed_mps: float,
    ) -> None:
        """A person who waits at start_xy_m, then walks straight to end_xy_m from depart_s on.

        Scripted (moved every step), so the crossing happens exactly when and where the
        scenario says, whatever SUMO's pedestrian model would decide.
        """
        libsumo.person.add(actor_id, edge, 0.0, depart=libsumo.simulation.getTime())
        libsumo.person.appendWaitingStage(actor_id, 1e6)
        heading = math.atan2(*(np.subtract(end_xy_m, start_xy_m)[::-1]))
        libsumo.person.moveToXY(
            actor_id,
            edge,
            float(start_xy_m[0]),
            float(start_xy_m[1]),
            compass_deg_from_heading_rad(heading),
            2,
        )
        self._walkers.append(
            _Walker(
                actor_id,
                edge,
                np.asarray(start_xy_m, float),
                np.asarray(end_xy_m, float),
                libsumo.simulation.getTime() + depart_s,  # from now, as for every actor
                speed_mps,
            )
        )

    def move_walkers(self) -> None:
        """Put every scripted walker where its script says, before each step."""
        t = libsumo.simulation.getTime()
        for w in self._walkers:
            delta = w.end_xy_m - w.start_xy_m
            length = float(np.hypot(*delta))
            walked = min(max(t - w.depart_s, 0.0) * w.speed_mps, length)
            xy = w.start_xy_m + delta * (walked / length if length > 0 else 0.0)
            heading = math.atan2(delta[1], delta[0])
            libsumo.person.moveToXY(
                w.person_id,
                w.edge,
                float(xy[0]),
                float(xy[1]),
                compass_deg_from_heading_rad(heading),
                2,
            )
