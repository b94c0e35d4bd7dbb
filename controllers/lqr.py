"""Lateral LQR gains for the path-error dynamics of the kinematic bicycle, scheduled on speed.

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

import contextlib
import functools
import hashlib
import json
import os
from bisect import bisect_right
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from controllers.vehicle import VehicleParams

SCHEDULE_VERSION = 1  # bump when the design changes: old cached gain tables are then ignored


@dataclass(frozen=True)
class LateralWeights:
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


@dataclass(frozen=True)
class GainSchedule:
    """State-feedback gains K (S, 2) at speeds (S,), u = -K(v) @ [e_y, e_psi]."""

    speeds_mps: np.ndarray
    gains: np.ndarray

    def __post_init__(self) -> None:
        # Plain-float copies: the look-up runs every tick and numpy scalars are slow there.
        object.__setattr__(self, "_speeds", tuple(float(v) for v in self.speeds_mps))
        object.__setattr__(self, "_gains", tuple(tuple(map(float, k)) for k in self.gains))

    def gain_at(self, speed_mps: float) -> tuple[float, float]:
        """Gains linearly interpolated at speed_mps, clamped to the table's range."""
        speeds = self._speeds
        v = min(max(speed_mps, speeds[0]), speeds[-1])
        i = min(bisect_right(speeds, v) - 1, len(speeds) - 2)
        w = (v - speeds[i]) / (speeds[i + 1] - speeds[i])
        k0, k1 = self._gains[i], self._gains[i + 1]
        return k0[0] + w * (k1[0] - k0[0]), k0[1] + w * (k1[1] - k0[1])


def design_schedule(
    params: VehicleParams,
    period_s: float,
    weights: LateralWeights | None = None,
    speeds_mps: np.ndarray | None = None,
) -> GainSchedule:
    """Solve the discrete LQR at each scheduled speed (0.5..30 m/s by default)."""
    import control  # python-control pulls in scipy: import it only when gains are designed

    w = weights or LateralWeights()
    if speeds_mps is None:
        speeds_mps = np.linspace(0.5, max(30.0, params.max_speed_mps), 40)
    q = np.diag([w.q_ey, w.q_epsi])
    gains = np.empty((len(speeds_mps), 2))
    for i, v in enumerate(speeds_mps):
        ad, bd = discrete_error_model(float(v), params, period_s)
        r = np.array([[w.r_at(float(v), params.wheelbase_m)]])
        k, _, _ = control.dlqr(ad, bd, q, r)
        gains[i] = np.asarray(k).ravel()
    return GainSchedule(np.asarray(speeds_mps, dtype=float), gains)


def _cache_file(params: VehicleParams, period_s: float, weights: LateralWeights) -> Path:
    key = hashlib.sha256(repr((params, period_s, weights, SCHEDULE_VERSION)).encode()).hexdigest()
    root = Path(os.environ.get("COSIM_CACHE_DIR", Path.home() / ".cache" / "cosim"))
    return root / "lqr" / f"{key[:24]}.json"


@functools.lru_cache(maxsize=32)
def cached_schedule(
    params: VehicleParams, period_s: float, weights: LateralWeights
) -> GainSchedule:
    """design_schedule with the default speeds, solved once per machine for each design.

    The gains are kept in a small JSON file (COSIM_CACHE_DIR, default ~/.cache/cosim) so that
    worker processes skip importing python-control (seconds) and the 40 Riccati solves.
    """
    path = _cache_file(params, period_s, weights)
    try:
        data = json.loads(path.read_text())
        schedule = GainSchedule(np.array(data["speeds_mps"]), np.array(data["gains"]))
    except (OSError, ValueError, KeyError):
        schedule = design_schedule(params, period_s, weights)
        with contextlib.suppress(OSError):  # a read-only home only costs the design again
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
            tmp.write_text(
                json.dumps(
                    {"speeds_mps": schedule.speeds_mps.tolist(), "gains": schedule.gains.tolist()}
                )
            )
            tmp.replace(path)
    schedule.speeds_mps.setflags(write=False)
    schedule.gains.setflags(write=False)
    return schedule
