"""The preview lateral law (the default): LQR on the bicycle's path errors and the road ahead.

State x = [e_y, e_h, delta, kappa_0 .. kappa_P]:
- e_y: the box centre's signed offset from the path (left positive);
- e_h: body heading minus the path tangent;
- delta: the front steer the car has now;
- kappa_j: the path's curvature over tick j ahead (a preview of the road, known in advance).

Input u: the steer change over the coming tick (the command is delta + u). Linearised about the
path (small angles, slip angle beta = lr / L delta), with the steer held over the tick:

    e_y'   = v (e_h + lr / L delta)          (the centre's course is the body heading + beta)
    e_h'   = v / L delta - v kappa_0

The exact zero-order-hold step over period T is

    e_y  += v T e_h + (v lr T / L + v^2 T^2 / (2 L)) delta_next - v^2 T^2 / 2 kappa_0
    e_h  += v T / L delta_next - v T kappa_0,        delta_next = delta + u

and the preview shifts by one tick (kappa_P, the path's end, is held: it continues as an arc).

Why a preview: a curvature step (a junction's arc after a straight) cannot be followed by a
steer that reacts to it, because the wheel turns at a limited rate and the box centre's course
jumps with the slip angle when it does. Reacting to the curvature where the car is, the
previous design cut into every arc and ran wide after it: 0.41 m off a 12 m arc at 6 m/s with a
perfect plan. The preview turns the wheel ahead of the arc, as a driver does.

Costs per tick: q_ey e_y^2 + q_course (e_h + lr / L delta)^2 on the course error, and
R(v) u^2 with R(v) = r_steer_change + r_lat_jerk (v^2 / L)^2: the second term prices the change
of lateral acceleration a steer change makes (v^2 / L per rad), which keeps the loop gentle at
speed. There is no cost on the steer itself, so a bend costs nothing once followed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from controllers.vehicle import VehicleParams

# The last previewed curvature is held for ever in the model; the factor keeps that mode
# strictly stable, which the Riccati solver needs (it is not controllable).
_HELD_END_DECAY = 0.999


@dataclass(frozen=True)
class PreviewWeights:
    """Preview LQR weights per tick (see the module docstring)."""

    q_ey: float = 1.0  # per m^2 of lateral offset
    q_course: float = 10.0  # per rad^2 of course error
    r_steer_change: float = 1.0  # per rad^2 of steer change
    r_lat_jerk: float = 0.3  # per (m/s^2)^2 of lateral acceleration change
    preview_ticks: int = 10  # P: the curvature over ticks 0 .. P ahead (2 s at 0.2 s)

    def r_at(self, speed_mps: float, wheelbase_m: float) -> float:
        lat_accel_per_rad = speed_mps * speed_mps / wheelbase_m
        return self.r_steer_change + self.r_lat_jerk * lat_accel_per_rad * lat_accel_per_rad

    @property
    def state_size(self) -> int:
        return 3 + self.preview_ticks + 1

    def gains_at(self, speed_mps: float, params: VehicleParams, period_s: float) -> np.ndarray:
        import control  # python-control pulls in scipy: import it only when gains are designed

        ad, bd = discrete_error_model(speed_mps, params, period_s, self.preview_ticks)
        r = np.array([[self.r_at(speed_mps, params.wheelbase_m)]])
        k, _, _ = control.dlqr(ad, bd, state_cost(params, self), r)
        return np.asarray(k).ravel()


def discrete_error_model(
    speed_mps: float, params: VehicleParams, period_s: float, preview_ticks: int
) -> tuple[np.ndarray, np.ndarray]:
    """(Ad (n, n), Bd (n, 1)) of the preview error model at one speed, n = 4 + preview_ticks."""
    v, t, wheelbase = speed_mps, period_s, params.wheelbase_m
    lr = params.rear_axle_to_center_m
    n = 3 + preview_ticks + 1
    ad, bd = np.zeros((n, n)), np.zeros((n, 1))
    steer_to_ey = v * lr * t / wheelbase + v * v * t * t / (2.0 * wheelbase)
    steer_to_eh = v * t / wheelbase
    ad[0, 0], ad[0, 1], ad[0, 2], ad[0, 3] = 1.0, v * t, steer_to_ey, -0.5 * v * v * t * t
    ad[1, 1], ad[1, 2], ad[1, 3] = 1.0, steer_to_eh, -v * t
    ad[2, 2] = 1.0
    bd[0, 0], bd[1, 0], bd[2, 0] = steer_to_ey, steer_to_eh, 1.0
    for j in range(preview_ticks):  # the preview shifts one tick nearer
        ad[3 + j, 4 + j] = 1.0
    ad[n - 1, n - 1] = _HELD_END_DECAY
    return ad, bd


def state_cost(params: VehicleParams, weights: PreviewWeights) -> np.ndarray:
    """Q (n, n): q_ey on e_y and q_course on the course error e_h + lr / L delta."""
    n = weights.state_size
    c = np.zeros((2, n))
    c[0, 0] = 1.0
    c[1, 1], c[1, 2] = 1.0, params.rear_axle_to_center_m / params.wheelbase_m
    return c.T @ np.diag([weights.q_ey, weights.q_course]) @ c
