"""Kinematic bicycle model referenced at the box centre, with actuator limits.

With wheelbase L, rear axle to centre lr and front steer delta, the centre's velocity makes the
slip angle beta = atan(lr / L * tan(delta)) with the body axis, and

    x'   = v cos(psi + beta)
    y'   = v sin(psi + beta)
    psi' = v / lr * sin(beta)          (= v cos(beta) tan(delta) / L, the same quantity)

so the centre's path has curvature kappa = sin(beta) / lr, independent of speed. For constant
steer the centre runs on a circle of radius 1 / kappa = sqrt(lr^2 + (L / tan(delta))^2), the
rear axle on L / tan(delta). Each sub-step holds the steer at its midpoint value and integrates
the arc exactly, so a constant command is integrated without error for any sub-step size.
"""

from __future__ import annotations

import math

from controllers.vehicle import Command, VehicleParams, VehicleState


def slip_angle_rad(steer_rad: float, params: VehicleParams) -> float:
    """Angle between the centre's velocity and the body axis for a front steer angle."""
    return math.atan(params.rear_axle_to_center_m / params.wheelbase_m * math.tan(steer_rad))


def curvature_1pm(steer_rad: float, params: VehicleParams) -> float:
    """Curvature of the box centre's path for a front steer angle (signed, 1/m)."""
    return math.sin(slip_angle_rad(steer_rad, params)) / params.rear_axle_to_center_m


def steer_for_curvature_rad(curvature_1pm_: float, params: VehicleParams) -> float:
    """Inverse of curvature_1pm: the steer whose centre path has the given curvature.

    Curvatures beyond what sin(beta) can reach are clipped to the largest reachable one.
    """
    s = max(-1.0, min(1.0, params.rear_axle_to_center_m * curvature_1pm_))
    beta = math.asin(s)
    return math.atan(params.wheelbase_m / params.rear_axle_to_center_m * math.tan(beta))


def yaw_rate_radps(state: VehicleState, params: VehicleParams) -> float:
    """Yaw rate of the body for the state's speed and steer."""
    return state.speed_mps * curvature_1pm(state.steer_rad, params)


def _advance_speed(v0: float, a: float, h: float, v_max: float) -> tuple[float, float]:
    """Speed after h seconds of constant accel a, stopping at 0 and capping at v_max.

    Returns (v1, distance travelled).
    """
    v1 = v0 + a * h
    if v1 < 0.0:  # stops inside the sub-step and stays stopped: no reversing
        return 0.0, v0 * v0 / (-2.0 * a)
    if v1 > v_max:  # reaches the cap inside the sub-step, then cruises
        t_cap = (v_max - v0) / a
        return v_max, v0 * t_cap + 0.5 * a * t_cap * t_cap + v_max * (h - t_cap)
    return v1, 0.5 * (v0 + v1) * h


def _sinc(x: float) -> float:
    return 1.0 - x * x / 6.0 if abs(x) < 1e-4 else math.sin(x) / x


def step(
    state: VehicleState,
    command: Command,
    params: VehicleParams,
    dt_s: float,
    max_substep_s: float = 0.05,
) -> VehicleState:
    """Advance the state by dt_s under the command, in sub-steps of at most max_substep_s.

    Limits: the steer target is clipped to +-max_steer and approached at most at
    max_steer_rate; acceleration is clipped to [-max_brake, max_accel]; speed stays in
    [0, max_speed] (a braking car stops and stays stopped).
    """
    command.validate()
    if not (math.isfinite(dt_s) and dt_s > 0.0 and max_substep_s > 0.0):
        raise ValueError(f"dt_s and max_substep_s must be > 0, got {dt_s}, {max_substep_s}")
    n = max(1, math.ceil(dt_s / max_substep_s - 1e-9))
    h = dt_s / n
    lr, wheelbase = params.rear_axle_to_center_m, params.wheelbase_m
    steer_target = max(-params.max_steer_rad, min(params.max_steer_rad, command.steer_rad))
    accel = max(-params.max_brake_mps2, min(params.max_accel_mps2, command.accel_mps2))
    max_dsteer = params.max_steer_rate_radps * h

    x, y, psi = state.x_m, state.y_m, state.heading_rad
    v = max(0.0, min(params.max_speed_mps, state.speed_mps))
    steer = max(-params.max_steer_rad, min(params.max_steer_rad, state.steer_rad))
    for _ in range(n):
        steer_next = steer + max(-max_dsteer, min(max_dsteer, steer_target - steer))
        beta = math.atan(lr / wheelbase * math.tan(0.5 * (steer + steer_next)))
        kappa = math.sin(beta) / lr
        v, ds = _advance_speed(v, accel, h, params.max_speed_mps)
        dpsi = kappa * ds
        # Exact arc: the chord has length ds * sinc(dpsi / 2) along the mid-arc course.
        chord = ds * _sinc(0.5 * dpsi)
        course = psi + beta + 0.5 * dpsi
        x += chord * math.cos(course)
        y += chord * math.sin(course)
        psi += dpsi
        steer = steer_next
    psi = math.remainder(psi, 2.0 * math.pi)
    realised_accel = (v - max(0.0, min(params.max_speed_mps, state.speed_mps))) / dt_s
    return VehicleState(x, y, psi, v, steer, realised_accel)


def command_for(
    state: VehicleState, next_state: VehicleState, params: VehicleParams, dt_s: float
) -> Command:
    """The command that takes state to next_state in dt_s, recovered from the kinematics.

    Exact for steps whose steer was constant (no rate limiting) and whose speed did not hit 0
    or the cap: accel from the speed change, steer from the yaw change per distance travelled.
    When the car did not move, the steer cannot be observed and next_state's steer is returned.
    """
    accel = (next_state.speed_mps - state.speed_mps) / dt_s
    distance_m = 0.5 * (state.speed_mps + next_state.speed_mps) * dt_s
    if distance_m < 1e-9:
        return Command(accel, next_state.steer_rad)
    dpsi = math.remainder(next_state.heading_rad - state.heading_rad, 2.0 * math.pi)
    return Command(accel, steer_for_curvature_rad(dpsi / distance_m, params))
