"""A driver's reaction time, for the expert's data: before driving off from a stand, wait.

The `idm` planner drives off the very tick its reason to stand is gone (a green, a leader that
moved, a stop sign served), so its episodes never show a car that still stands under a green
whose history frames are all green already, nor one rolling slowly away from it. A learned
driver that starts a little late is then in a state no example showed, and it stops again
(measured in closed loop: it moved 0.07 m after a green and stood for the rest of the run).
People react after 0-1 s; drawn per drive-off, that puts those states into the data with the
right answer, drive off now. The longest delay is a little over the raster's light history
(T_scene, 1 s): a stand under an all-green history is always followed by a start within one
tick, so the examples do not teach waiting without a reason.
"""

from __future__ import annotations

import random

import numpy as np

from cosim.policy.api import Observation, Policy, ScenarioContext, Trajectory

STANDING_MPS = 0.05
# A plan that ends faster than this drives off; a creep up to the line ends standing.
DRIVE_OFF_MPS = 1.0
MAX_REACTION_S = 1.2


class ReactionDelay:
    """Wraps a planner: when the ego stands and the planner's trajectory drives off, the ego
    keeps standing for a delay drawn uniformly in [0, max_reaction_s] (seeded by the
    scenario's seed), then follows the planner again."""

    def __init__(self, planner: Policy, max_reaction_s: float = MAX_REACTION_S) -> None:
        self.planner = planner
        self.name = planner.name
        self.drives_itself = planner.drives_itself
        self.max_reaction_s = max_reaction_s
        self._rng = random.Random(0)
        self._go_at_s: float | None = None
        self.delays_s: dict[float, float] = {}  # the delays drawn in this episode, by time

    def reset(self, context: ScenarioContext) -> None:
        self.planner.reset(context)
        self._rng = random.Random(f"reaction-{context.seed}")
        self._go_at_s = None
        self.delays_s = {}

    def act(self, observation: Observation) -> Trajectory:
        trajectory = self.planner.act(observation)
        ego = observation.ego
        drives_off = float(trajectory.speed_mps[-1]) > DRIVE_OFF_MPS
        if ego.speed_mps >= STANDING_MPS or not drives_off:
            self._go_at_s = None  # rolling, or standing with reason: no drive-off pending
            return trajectory
        now_s = observation.snapshot.time_s
        if self._go_at_s is None:
            self.delays_s[now_s] = self._rng.uniform(0.0, self.max_reaction_s)
            self._go_at_s = now_s + self.delays_s[now_s]
        if now_s >= self._go_at_s - 1e-9:
            return trajectory
        n = len(trajectory)
        return Trajectory(
            np.repeat(np.asarray(ego.xy_m, dtype=float)[None, :], n, axis=0),
            np.full(n, ego.heading_rad),
            np.zeros(n),
            trajectory.dt_s,
        )
