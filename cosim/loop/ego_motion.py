"""The harness's ego motion over one tick: the tracker turns a trajectory into a command and the
kinematic bicycle model applies it. The one place the two are chained: the Simulation moves the
ego with it, the video's controller preview rolls it out on a copy of the tracker.
"""

from __future__ import annotations

import copy
import math

import numpy as np

from controllers import bicycle
from controllers.tracker import TrajectoryTracker
from controllers.vehicle import Command, VehicleParams, VehicleState
from cosim.policy.api import Trajectory
from cosim.world.state import EgoState


def vehicle_state(ego: EgoState) -> VehicleState:
    return VehicleState(
        float(ego.xy_m[0]),
        float(ego.xy_m[1]),
        float(ego.heading_rad),
        float(ego.speed_mps),
        float(ego.steer_rad),
        float(ego.accel_mps2),
    )


def ego_state(state: VehicleState, previous: EgoState, dt_s: float) -> EgoState:
    """The harness's ego after a step of dt_s from `previous` (its yaw rate over the step)."""
    yaw_rate = math.remainder(state.heading_rad - previous.heading_rad, 2 * math.pi) / dt_s
    return EgoState(
        np.array([state.x_m, state.y_m]),
        state.heading_rad,
        state.speed_mps,
        state.accel_mps2,
        state.steer_rad,
        yaw_rate,
    )


def _tracked_step(
    tracker: TrajectoryTracker,
    vehicle: VehicleParams,
    state: VehicleState,
    trajectory: Trajectory,
    dt_s: float,
) -> VehicleState:
    command = tracker.command(
        state, trajectory.xy_m, trajectory.heading_rad, trajectory.speed_mps, trajectory.dt_s
    )
    return bicycle.step(state, command, vehicle, dt_s)


def follow(
    tracker: TrajectoryTracker,
    vehicle: VehicleParams,
    ego: EgoState,
    trajectory: Trajectory,
    dt_s: float,
) -> EgoState:
    """The ego after one tick of tracking the trajectory."""
    return ego_state(
        _tracked_step(tracker, vehicle, vehicle_state(ego), trajectory, dt_s), ego, dt_s
    )


def actuate(vehicle: VehicleParams, ego: EgoState, command: Command, dt_s: float) -> EgoState:
    """The ego after one tick of a direct acceleration and steering command (no tracker)."""
    return ego_state(bicycle.step(vehicle_state(ego), command, vehicle, dt_s), ego, dt_s)


def controller_path(
    tracker: TrajectoryTracker, vehicle: VehicleParams, ego: EgoState, trajectory: Trajectory
) -> np.ndarray:
    """Where tracker and bicycle model would take the ego over the trajectory's horizon (K, 2).

    A copy of the tracker is rolled out, so the real one keeps its integrator state.
    """
    probe = copy.deepcopy(tracker)
    state = vehicle_state(ego)
    path = []
    for _ in range(len(trajectory)):
        state = _tracked_step(probe, vehicle, state, trajectory, trajectory.dt_s)
        path.append((state.x_m, state.y_m))
    return np.array(path)
