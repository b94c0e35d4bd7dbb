"""idm: passing at a crawl a car that stands waiting for the ego close beside its path.

A car standing inside a junction on a connection that gives way to the ego's (or does not meet
it; `cosim.policy.agents.junction_paths`) stays where it is while the ego passes. Where its box
is within idm's waiting clearance of the ego's box, stopping for it holds both for ever: SUMO's
car waits while the ego is on a foe lane of the junction, and the ego waits for the car (found
on DRT, seed 139, route 007: idm stood 119 s, 0.04 m inside the clearance, until SUMO took the
car away, twice). A driver there edges past. So where the boxes the ego sweeps along its path
(the plan's offsets included) keep SQUEEZE_CLEARANCE_M from the car's box, the car is no
leader, and the ego passes it at SQUEEZE_SPEED_MPS at most; closer than that, it is a leader.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from cosim.policy.agents.nudge import Footprint
from cosim.policy.agents.path import OffsetPlan
from cosim.world.geometry import box_corners
from cosim.world.route import EgoRoute

SQUEEZE_CLEARANCE_M = 0.1  # the least room between the boxes: a crawl's tracking error
SQUEEZE_SPEED_MPS = 1.5  # the ego's speed while its box is beside the car's
SWEEP_STEP_M = 0.25  # the ego's boxes along its path, this far apart


@dataclass(frozen=True)
class SqueezeZone:
    """Where the ego's centre passes a car at a crawl: arc lengths on the route."""

    s_start_m: float
    s_end_m: float

    def speed_cap_mps(self, s_m: float, decel_mps2: float) -> float:
        """The most the ego may drive at centre arc length s_m: the crawl inside the zone,
        what still brakes to it at decel_mps2 before, no cap after."""
        if s_m > self.s_end_m:
            return np.inf
        to_go = max(self.s_start_m - s_m, 0.0)
        return float(np.sqrt(SQUEEZE_SPEED_MPS**2 + 2.0 * decel_mps2 * to_go))


def squeeze_zone(
    route: EgoRoute,
    plan: OffsetPlan | None,
    fp: Footprint,
    car_corners: np.ndarray,
    ego_length_m: float,
    ego_width_m: float,
) -> SqueezeZone | None:
    """The zone where the ego passes the car (footprint fp, corners (4, 2)) with its swept
    boxes at least SQUEEZE_CLEARANCE_M from the car's box, or None where they come closer."""
    s = np.arange(fp.s_min_m - ego_length_m, fp.s_max_m + ego_length_m, SWEEP_STEP_M)
    s = np.clip(s, 0.0, route.length_m)
    heading = np.array([route.heading_at(float(x)) for x in s])
    offset = plan.offset_at(s) if plan is not None else np.zeros(len(s))
    left = np.stack([-np.sin(heading), np.cos(heading)], axis=1)
    centres = np.array([route.point_at(float(x)) for x in s]) + offset[:, None] * left
    boxes = box_corners(centres, heading, ego_length_m, ego_width_m)
    car = shapely.Polygon(car_corners)
    clearance = shapely.distance(shapely.polygons(boxes), car)
    if float(np.min(clearance)) < SQUEEZE_CLEARANCE_M:
        return None
    return SqueezeZone(fp.s_min_m - 0.5 * ego_length_m - 1.0, fp.s_max_m + 0.5 * ego_length_m)
