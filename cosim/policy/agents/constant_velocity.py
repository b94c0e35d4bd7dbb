"""The negative control: keeps its initial speed along its lane and ignores everything."""

from __future__ import annotations

import numpy as np

from cosim.policy.agents.path import N_WAYPOINTS, trajectory_along_route
from cosim.policy.api import Observation, ScenarioContext, Trajectory


class ConstantVelocityAgent:
    name = "constant-velocity"
    drives_itself = False

    def __init__(self) -> None:
        self._speed_mps: float | None = None
        self._context: ScenarioContext | None = None
        self._s_hint: float | None = None

    def reset(self, context: ScenarioContext) -> None:
        self._context = context
        self._speed_mps = None
        self._s_hint = None

    def act(self, observation: Observation) -> Trajectory:
        assert self._context is not None, "reset() first"
        ego = observation.ego
        if self._speed_mps is None:
            self._speed_mps = float(ego.speed_mps)
        s, lateral, _ = self._context.route.project(ego.xy_m, s_hint=self._s_hint)
        self._s_hint = s
        speeds = np.full(N_WAYPOINTS, self._speed_mps)
        return trajectory_along_route(self._context.route, s, lateral, speeds)
