"""Drive-offs at a driver's own pace, for the expert's data: each start from a stand
accelerates at a rate drawn per start, so slow rolls away from a line that go on are examples.

The `idm` planner always drives off at its full 1.5 m/s^2. A learned driver that starts more
gently (measured in closed loop: 1.5 m/s 2 s after a green) is soon rolling at a walking
pace under a light history that is all green, a state no example showed: the only cars that
slow there in the data are those in a queue or at a yield, and it stops again. Drawn per start,
a gentler pace puts those states into the data with the right answer, keep going. The path is
the planner's; only its timing is slowed, so the car is never ahead of where the planner would
be, and the planner's braking always wins.
"""

from __future__ import annotations

import random

import numpy as np

from agent.reaction import DRIVE_OFF_MPS, STANDING_MPS
from cosim.policy.api import Observation, Policy, ScenarioContext, Trajectory

START_ACCEL_RANGE_MPS2 = (0.3, 1.5)
# The pace holds until the car is this fast: past a walking pace the history shows it moving.
RAMP_END_MPS = 4.0


def retimed(
    trajectory: Trajectory, from_xy_m: np.ndarray, speed_now_mps: float, accel_mps2: float
) -> Trajectory:
    """The trajectory's own path, driven no faster than speed_now + accel * t (and never
    faster than the trajectory itself at any waypoint)."""
    dt_s = trajectory.dt_s
    n = len(trajectory)
    times_s = dt_s * np.arange(1, n + 1)
    speeds = np.minimum(trajectory.speed_mps, speed_now_mps + accel_mps2 * times_s)
    speeds = np.maximum(speeds, 0.0)
    travelled = np.cumsum(dt_s * 0.5 * (np.concatenate(([speed_now_mps], speeds[:-1])) + speeds))
    points = np.vstack([np.asarray(from_xy_m, dtype=float)[None, :], trajectory.xy_m])
    path_s = np.concatenate(([0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))))
    travelled = np.minimum(travelled, path_s[1:])  # behind the planner's own waypoints
    xy = np.column_stack([np.interp(travelled, path_s, points[:, i]) for i in (0, 1)])
    # the heading of the planner's waypoint at or just beyond each new position
    index = np.clip(np.searchsorted(path_s[1:], travelled - 1e-9), 0, n - 1)
    return Trajectory(xy, np.asarray(trajectory.heading_rad)[index].copy(), speeds, dt_s)


class GentleStart:
    """Wraps a planner: when the ego stands and the planner drives off, the start's
    acceleration is drawn uniformly in accel_range_mps2 (seeded by the scenario's seed) and
    holds until the ego reaches RAMP_END_MPS or the planner wants to go slower."""

    def __init__(
        self, planner: Policy, accel_range_mps2: tuple[float, float] = START_ACCEL_RANGE_MPS2
    ) -> None:
        low, high = accel_range_mps2
        if not 0.0 < low <= high:
            raise ValueError(f"start acceleration range must be 0 < low <= high, got {low}, {high}")
        self.planner = planner
        self.name = planner.name
        self.drives_itself = planner.drives_itself
        self.accel_range_mps2 = (float(low), float(high))
        self._rng = random.Random(0)
        self._accel_mps2: float | None = None
        self.accels_mps2: dict[float, float] = {}  # the paces drawn in this episode, by time

    def reset(self, context: ScenarioContext) -> None:
        self.planner.reset(context)
        self._rng = random.Random(f"gentle-start-{context.seed}")
        self._accel_mps2 = None
        self.accels_mps2 = {}

    def act(self, observation: Observation) -> Trajectory:
        trajectory = self.planner.act(observation)
        ego = observation.ego
        drives_off = float(trajectory.speed_mps[-1]) > DRIVE_OFF_MPS
        if ego.speed_mps < STANDING_MPS and drives_off and self._accel_mps2 is None:
            self._accel_mps2 = self._rng.uniform(*self.accel_range_mps2)
            self.accels_mps2[observation.snapshot.time_s] = self._accel_mps2
        if self._accel_mps2 is None:
            return trajectory
        if ego.speed_mps >= RAMP_END_MPS or not drives_off:
            self._accel_mps2 = None  # up to pace, or the planner stops again: its plan wins
            return trajectory
        return retimed(trajectory, np.asarray(ego.xy_m), ego.speed_mps, self._accel_mps2)
