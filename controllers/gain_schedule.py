"""Speed-scheduled LQR gains: the table, its design over speeds, and its on-disk cache.

A lateral design (controllers.preview_lqr, controllers.reactive_lqr) says how big its state is
and how to solve the discrete LQR at one speed; this module solves it over the speed range,
interpolates the gains per tick, and keeps each solved table in a small JSON file.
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
from typing import Protocol

import numpy as np

from controllers.vehicle import VehicleParams

SCHEDULE_VERSION = 2  # bump when a design changes: old cached gain tables are then ignored


class LateralDesign(Protocol):
    """The weights of one lateral law; frozen and hashable (they key the cache)."""

    @property
    def state_size(self) -> int: ...

    def gains_at(self, speed_mps: float, params: VehicleParams, period_s: float) -> np.ndarray:
        """K (state_size,) of the discrete LQR at one speed: u = -K @ x."""
        ...


@dataclass(frozen=True)
class GainSchedule:
    """State-feedback gains K (S, n) at speeds (S,): u = -K(v) @ x."""

    speeds_mps: np.ndarray
    gains: np.ndarray

    def __post_init__(self) -> None:
        # Plain-float copies: the look-up runs every tick and numpy scalars are slow there.
        object.__setattr__(self, "_speeds", tuple(float(v) for v in self.speeds_mps))
        object.__setattr__(self, "_gains", tuple(tuple(map(float, k)) for k in self.gains))

    def gain_at(self, speed_mps: float) -> tuple[float, ...]:
        """Gains linearly interpolated at speed_mps, clamped to the table's range."""
        speeds = self._speeds
        v = min(max(speed_mps, speeds[0]), speeds[-1])
        i = min(bisect_right(speeds, v) - 1, len(speeds) - 2)
        w = (v - speeds[i]) / (speeds[i + 1] - speeds[i])
        return tuple(
            a + w * (b - a) for a, b in zip(self._gains[i], self._gains[i + 1], strict=True)
        )


def design_schedule(
    params: VehicleParams,
    period_s: float,
    design: LateralDesign,
    speeds_mps: np.ndarray | None = None,
) -> GainSchedule:
    """Solve the design's LQR at each scheduled speed (0.5..30 m/s by default)."""
    if speeds_mps is None:
        speeds_mps = np.linspace(0.5, max(30.0, params.max_speed_mps), 40)
    gains = np.array([design.gains_at(float(v), params, period_s) for v in speeds_mps])
    return GainSchedule(np.asarray(speeds_mps, dtype=float), gains)


def _cache_file(params: VehicleParams, period_s: float, design: LateralDesign) -> Path:
    # repr names the design's class, so two laws with equal numbers never share a file.
    key = hashlib.sha256(repr((params, period_s, design, SCHEDULE_VERSION)).encode()).hexdigest()
    root = Path(os.environ.get("COSIM_CACHE_DIR", Path.home() / ".cache" / "cosim"))
    return root / "lqr" / f"{key[:24]}.json"


@functools.lru_cache(maxsize=32)
def cached_schedule(params: VehicleParams, period_s: float, design: LateralDesign) -> GainSchedule:
    """design_schedule with the default speeds, solved once per machine for each design.

    The gains are kept in a small JSON file (COSIM_CACHE_DIR, default ~/.cache/cosim) so that
    worker processes skip importing python-control (seconds) and the 40 Riccati solves.
    """
    path = _cache_file(params, period_s, design)
    try:
        data = json.loads(path.read_text())
        schedule = GainSchedule(np.array(data["speeds_mps"]), np.array(data["gains"]))
        if schedule.gains.shape != (len(schedule.speeds_mps), design.state_size):
            raise ValueError("gain table of another state size")
    except (OSError, ValueError, KeyError):
        schedule = design_schedule(params, period_s, design)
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
