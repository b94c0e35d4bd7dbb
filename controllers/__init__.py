"""Vehicle motion: kinematic bicycle model and trajectory tracker (knows nothing of SUMO)."""

from controllers.bicycle import command_for, step, yaw_rate_radps
from controllers.tracker import TrajectoryTracker
from controllers.vehicle import Command, VehicleParams, VehicleState

__all__ = [
    "Command",
    "TrajectoryTracker",
    "VehicleParams",
    "VehicleState",
    "command_for",
    "step",
    "yaw_rate_radps",
]
