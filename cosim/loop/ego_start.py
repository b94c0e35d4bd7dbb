"""How the ego enters SUMO: `EgoStart` puts it into a running session on a free start.

Its route and start pose are pure functions of the scenario and the map
(cosim.scenario.placement, which validation reads without starting SUMO).
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from controllers.vehicle import VehicleParams
from cosim.loop.start_zone import StartZone, start_zone
from cosim.scenario.placement import initial_ego
from cosim.scenario.variations import Variation
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute
from cosim.world.state import TICK_S, EgoState

if TYPE_CHECKING:  # the session imports libsumo; validation must not
    from cosim.sumo.session import Session

EXPERT_INSERT_WAIT_S = 20.0
START_AHEAD_M = 3.0  # free road ahead of the ego's start pose before it is inserted ...
START_BEHIND_M = 25.0  # ... and behind it


class EgoStart:
    """Inserts the ego: placed by the harness (a policy drives) or by SUMO (the expert)."""

    def __init__(
        self,
        session: Session,
        variation: Variation,
        roadmap: RoadMap,
        route: EgoRoute,
        vehicle: VehicleParams,
        sumo_drives: bool,
        speed_factor: float,
    ) -> None:
        self.session = session
        self.variation = variation
        self.roadmap = roadmap
        self.route = route
        self.vehicle = vehicle
        self.sumo_drives = sumo_drives
        self.speed_factor = speed_factor

    def insert(self) -> EgoState:
        """Put the ego in after a free start; returns its initial state."""
        zone = self._start_zone()
        if self.sumo_drives:  # SUMO's own insertion keeps its gaps
            self._await_free_start(zone)
        else:
            self._settle_start(zone)
        return self._insert_ego()

    def _insert_ego(self, behind_m: float = 0.0) -> EgoState:
        """Insert (or, when SUMO holds it already, place) the ego at its start, or `behind_m`
        behind it along its heading."""
        v = self.variation
        ego = initial_ego(self.route, v)
        pose = ego
        if behind_m > 0.0:
            back = behind_m * np.array([math.cos(ego.heading_rad), math.sin(ego.heading_rad)])
            pose = dataclasses.replace(ego, xy_m=ego.xy_m - back)
        first_lane = self.roadmap.lanes[self.route.lane_ids[0]]
        front_m = v.scenario.ego.depart_pos_m + self.vehicle.length_m / 2
        self.session.insert_ego(
            self.route.edges,
            depart_pos_m=min(max(front_m - behind_m, 0.0), first_lane.length_m - 0.1),
            depart_lane=first_lane.index,
            # SUMO refuses a departure above the lane's limit x speed factor.
            depart_speed_mps=min(ego.speed_mps, first_lane.speed_limit_mps * self.speed_factor),
            pose=None if self.sumo_drives else pose,
            sumo_drives=self.sumo_drives,
            lateral_m=v.scenario.ego.lateral_offset_m,  # initial_ego's offset from the route
        )
        return ego

    def _start_zone(self) -> StartZone:
        ego = self.variation.scenario.ego
        s = min(ego.depart_pos_m, self.route.length_m - 1.0)
        half = 0.5 * self.vehicle.length_m
        lane = self.route.lane_at(s)
        return start_zone(self.roadmap, lane, s, START_BEHIND_M + half, START_AHEAD_M + half)

    def _zone_taken(self, zone: StartZone) -> bool:
        actors = self.session.snapshot(0).actors
        return zone.taken(
            self.roadmap, actors.xy_m, actors.heading_rad, actors.length_m, actors.width_m
        )

    def _await_free_start(self, zone: StartZone) -> None:
        """Like SUMO's own insertion, wait (bounded) until the start is free: no car on the
        ego's spot, nor on the START_BEHIND_M of lanes behind it (through the junction behind,
        cosim.loop.start_zone) from where one could run into it at once; a car on a bridge over
        them does not count."""
        for _ in range(int(EXPERT_INSERT_WAIT_S / TICK_S)):
            if not self._zone_taken(zone):
                return
            self.session.step()

    def _settle_start(self, zone: StartZone) -> None:
        """Put the ego into SUMO one step ahead and keep it only if the start is still free
        after that step. SUMO inserts its own cars without seeing an ego added in the same
        step (one may appear on top of it at its edge's start); once the ego is there, SUMO's
        insertion keeps its gaps to it. Bounded like _await_free_start.

        The ego is put in one tick's travel behind its start, so that SUMO, which reckons a
        moved car's speed from how far it moved in a step, sees it arrive at its start at its
        departure speed: put in at the start itself it stood still for SUMO in the first tick
        (an emergency stop from that speed, which cars behind it braked for)."""
        deadline = int(EXPERT_INSERT_WAIT_S / TICK_S)
        behind_m = self.variation.scenario.ego.depart_speed_mps * TICK_S
        steps = 0
        while steps < deadline:
            self._await_free_start(zone)
            self._insert_ego(behind_m)
            self.session.step()
            steps += 1
            if not self._zone_taken(zone):
                return
            self.session.remove_ego()
            self.session.step()
            steps += 1

    def await_expert(self, ego: EgoState) -> EgoState:
        """SUMO delays inserting its own ego while the spot is taken: wait a little for it."""
        for _ in range(int(EXPERT_INSERT_WAIT_S / TICK_S)):
            if self.session.ego_present():
                return self.session.read_ego_from_sumo()
            self.session.step()
        raise RuntimeError(
            f"SUMO did not insert the ego within {EXPERT_INSERT_WAIT_S:.0f} s "
            "(its start position stayed occupied)"
        )
