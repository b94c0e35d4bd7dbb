"""The reactive lateral law: LQR on the path errors, curvature feed-forward where the car is.

The tracker's law before the preview (controllers.preview_lqr), kept because a learned driver
is judged with the controls its training data were driven with: the shipped ChauffeurNet
weights' sidecar names it (`policy.tracker`, docs/controllers.md). It reacts to a curvature step
once the car is on it, so it cuts into a junction's arc and runs wide after it.

Error state x = [e_y, e_psi]: e_y is the centre's signed lateral offset from the path (left
positive), e_psi the body heading minus the reference body heading (path tangent minus the
steady-state slip angle). Input u = steer minus the curvature feed-forward steer. Linearised
about the reference (small angles, d beta / d delta = lr / L):

    e_y'   = v e_psi + v lr / L u
    e_psi' = v / L u

A is nilpotent, so the zero-order-hold discretisation at period T is exact in closed form:
Ad = [[1, v T], [0, 1]], Bd = [[v lr T / L + v^2 T^2 / (2 L)], [v T / L]].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from controllers.vehicle import VehicleParams


@dataclass(frozen=True)
class ReactiveWeights:
    """LQR weights per tick: Q = diag(q_ey, q_epsi) on [m, rad]; R on the steer offset [rad].

    R(v) = r_steer + r_lat_accel * (v^2 / L)^2 also prices the lateral acceleration a steer
    offset produces (v^2 / L per rad), so the loop stays gentle, and within the steer-rate
    limit, at speed.
    """

    q_ey: float = 1.0
    q_epsi: float = 4.0
    r_steer: float = 5.0
    r_lat_accel: float = 1.0

    def r_at(self, speed_mps: float, wheelbase_m: float) -> float:
        lat_accel_per_rad = speed_mps * speed_mps / wheelbase_m
        return self.r_steer + self.r_lat_accel * lat_accel_per_rad * lat_accel_per_rad

    @property
    def state_size(self) -> int:
        return 2

    def gains_at(self, speed_mps: float, params: VehicleParams, period_s: float) -> np.ndarray:
        import control  # python-control pulls in scipy: import it only when gains are designed

        ad, bd = discrete_error_model(speed_mps, params, period_s)
        q = np.diag([self.q_ey, self.q_epsi])
        r = np.array([[self.r_at(speed_mps, params.wheelbase_m)]])
        k, _, _ = control.dlqr(ad, bd, q, r)
        return np.asarray(k).ravel()


def discrete_error_model(
    speed_mps: float, params: VehicleParams, period_s: float
) -> tuple[np.ndarray, np.ndarray]:
    """(Ad (2, 2), Bd (2, 1)) of the path-error dynamics at one speed, ZOH at period_s."""
    v, t, wheelbase = speed_mps, period_s, params.wheelbase_m
    lr = params.rear_axle_to_center_m
    ad = np.array([[1.0, v * t], [0.0, 1.0]])
    bd = np.array(
        [[v * lr * t / wheelbase + v * v * t * t / (2.0 * wheelbase)], [v * t / wheelbase]]
    )
    return ad, bd
