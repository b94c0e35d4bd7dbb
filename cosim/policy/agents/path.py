"""Trajectories along the route centreline, shared by the rule-based agents."""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np

from cosim.policy.api import Trajectory
from cosim.world.route import EgoRoute
from cosim.world.state import TICK_S

N_WAYPOINTS = 10
LATERAL_RECOVERY_S = 1.5  # time constant with which waypoints return to the lane centre


class OffsetPlan(Protocol):
    """The ego's planned offset from the route's path (m, left-positive) along s: a nudge
    (cosim.policy.agents.nudge) or a held lane change (cosim.policy.agents.gap_acceptance)."""

    def offset_at(self, s_m: np.ndarray | float) -> np.ndarray: ...

    def slope_at(self, s_m: np.ndarray | float) -> np.ndarray: ...


def offset_slope(
    offset_at: Callable[[np.ndarray], np.ndarray], s_m: np.ndarray | float
) -> np.ndarray:
    """d offset / d s of an offset plan (for the waypoints' headings), by central differences."""
    s = np.asarray(s_m, dtype=float)
    return (offset_at(s + 0.25) - offset_at(s - 0.25)) / 0.5


def trajectory_along_route(
    route: EgoRoute,
    s_now_m: float,
    lateral_now_m: float,
    speeds_mps: np.ndarray,
    dt_s: float = TICK_S,
    lateral_plan: OffsetPlan | None = None,
) -> Trajectory:
    """Waypoints at the given future speeds (K,), along the route, converging to its centre
    (or to the plan's offset from it, headings following the plan's slope)."""
    k = np.arange(1, len(speeds_mps) + 1)
    # Trapezoidal distance between waypoints from the speed profile.
    v = np.concatenate([[speeds_mps[0]], speeds_mps])
    s = s_now_m + np.cumsum(0.5 * (v[:-1] + v[1:]) * dt_s)
    s = np.minimum(s, route.length_m)
    target, slope = np.zeros(len(s)), np.zeros(len(s))
    error_now = lateral_now_m
    if lateral_plan is not None:
        target, slope = lateral_plan.offset_at(s), lateral_plan.slope_at(s)
        error_now -= float(lateral_plan.offset_at(s_now_m))
    lateral = target + error_now * np.exp(-k * dt_s / LATERAL_RECOVERY_S)
    xy = np.array([route.point_at(si) for si in s])
    heading = np.array([route.heading_at(si) for si in s])
    left = np.stack([-np.sin(heading), np.cos(heading)], axis=1)
    return Trajectory(
        xy_m=xy + lateral[:, None] * left,
        heading_rad=heading + np.arctan(slope),
        speed_mps=np.asarray(speeds_mps, dtype=float),
        dt_s=dt_s,
    )
