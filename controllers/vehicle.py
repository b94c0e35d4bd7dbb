"""Vehicle parameters, state and command types shared by the motion model and the tracker.

Conventions: the pose is the centre of the vehicle's bounding box (the harness's actor pose),
headings are radians in the math convention (0 = +x, counter-clockwise positive).
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class VehicleParams:
    """Geometry and actuator limits of a passenger car.

    rear_axle_to_center_m is the distance from the rear axle to the box centre, the point the
    kinematic bicycle model is referenced at. max_brake_mps2 is a positive magnitude.
    """

    length_m: float = 4.5
    width_m: float = 1.8
    wheelbase_m: float = 2.7
    rear_axle_to_center_m: float = 1.35
    max_steer_rad: float = 0.6
    max_steer_rate_radps: float = 0.8
    max_accel_mps2: float = 3.0
    max_brake_mps2: float = 8.0
    max_speed_mps: float = 30.0

    def validate(self) -> None:
        for name, value in self.__dict__.items():
            if not math.isfinite(value) or value <= 0.0:
                raise ValueError(f"VehicleParams.{name} must be finite and > 0, got {value}")
        if self.wheelbase_m >= self.length_m:
            raise ValueError("VehicleParams.wheelbase_m must be shorter than length_m")
        if self.rear_axle_to_center_m >= self.wheelbase_m:
            raise ValueError("VehicleParams.rear_axle_to_center_m must lie within the wheelbase")
        if self.max_steer_rad >= math.pi / 2:
            raise ValueError("VehicleParams.max_steer_rad must be below pi/2")

    @property
    def max_curvature_1pm(self) -> float:
        """Largest path curvature of the box centre, reached at full steer."""
        beta = math.atan(
            self.rear_axle_to_center_m / self.wheelbase_m * math.tan(self.max_steer_rad)
        )
        return math.sin(beta) / self.rear_axle_to_center_m


@dataclass(frozen=True)
class VehicleState:
    """Ego state: box-centre pose, speed along the heading, front-wheel steer, last acceleration.

    accel_mps2 is the acceleration realised over the last step (after limits and the stop at 0).
    """

    x_m: float
    y_m: float
    heading_rad: float
    speed_mps: float
    steer_rad: float = 0.0
    accel_mps2: float = 0.0

    def validate(self) -> None:
        for name, value in self.__dict__.items():
            if not math.isfinite(value):
                raise ValueError(f"VehicleState.{name} is not finite: {value}")
        if self.speed_mps < 0.0:
            raise ValueError("VehicleState.speed_mps must be >= 0 (no reversing)")


@dataclass(frozen=True)
class Command:
    """Targets for one control period: longitudinal acceleration and front-wheel steer angle."""

    accel_mps2: float
    steer_rad: float

    def validate(self) -> None:
        if not (math.isfinite(self.accel_mps2) and math.isfinite(self.steer_rad)):
            raise ValueError(f"Command holds non-finite values: {self}")
