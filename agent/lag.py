"""Lagged examples: the ego placed where the expert was a moment earlier (or later) on its own
path, with a future that rejoins the logged one later on. numpy only.

Why: the paper's perturbations move the ego sideways and teach it to come back to the path;
nothing teaches it to make up lost time. A plan a little shorter than the expert's at a
drive-off gives a slower car, whose trail may then ask for a shorter plan again (open loop,
the stages that stand at the green plan a third short of the expert at the switch and a fifth
3 s after it: benchmarks/drive_off_open_loop.py). An example whose ego lags the expert by up to a
second, world unchanged, with a future that catches up with the logged pose and speed later
on, shows what being behind asks for; one that leads, what being ahead asks for (easing off,
towards the same stop). Measured: one stage with `cosim train --lag-perturbation 0.5` stood at
the green as its control did (docs/training_stages.md, "Lagged examples").

The shift is in time along the logged path: the current and past poses are those of L ticks
before (L > 0, behind) or after (L < 0, ahead). From there the ego replays the log on a clock
that runs faster (behind) or slower (ahead) and meets the log's own clock REJOIN_HORIZONS
horizons later: clock(tau) = current - L + tau + L * smoothstep(tau / rejoin). Since the clock
never runs backwards (|L| / rejoin < 2 / 3), the ego stands where the expert stood, stops where
it stopped and drives the expert's path; only the timing is synthesized.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

MAX_LAG_TICKS = 5  # +-1 s at 0.2 s ticks
MIN_SHIFT_M = 0.3  # a smaller shift is no lag the raster shows (under a pixel of 0.4 m)
MAX_SHIFT_M = 2.0  # a larger one could place the ego into the car behind or ahead
MAX_ACCEL_MPS2 = 4.0  # a catch-up asking more than this is no driving worth imitating
REJOIN_HORIZONS = 2  # the future rejoins the log this many horizons after the current tick


@dataclass(frozen=True)
class Lag:
    """Ego poses of ticks 0 .. current + REJOIN_HORIZONS * horizon of a lagged example (the
    later ticks stay as logged); lag_ticks > 0: the ego is behind the logged pose."""

    xy_m: np.ndarray  # (current + REJOIN_HORIZONS * horizon + 1, 2)
    heading_rad: np.ndarray  # (same,)
    speed_mps: np.ndarray  # (same,)
    lag_ticks: int
    shift_m: float  # logged arc length at current minus the lagged one (> 0: behind)


def arc_length_m(xy_m: np.ndarray) -> np.ndarray:
    steps = np.linalg.norm(np.diff(xy_m, axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(steps)])


def catch_up_clock(lag_ticks: int, rejoin_ticks: int) -> tuple[np.ndarray, np.ndarray]:
    """The log's clock the lagged ego replays at tau = 1 .. rejoin_ticks ticks from now, in
    ticks from now, and its rate (log ticks per tick): -lag at tau = 0, tau at the rejoin."""
    u = np.arange(1, rejoin_ticks + 1) / rejoin_ticks
    clock = -lag_ticks + u * rejoin_ticks + lag_ticks * (3 * u**2 - 2 * u**3)
    rate = 1.0 + lag_ticks * (6 * u - 6 * u**2) / rejoin_ticks
    return clock, rate


def lag_poses(
    xy_m: np.ndarray,
    heading_rad: np.ndarray,
    speed_mps: np.ndarray,
    current: int,
    lag_ticks: int,
    horizon: int,
    dt_s: float,
) -> Lag | None:
    """The lagged poses of ticks 0 .. current + REJOIN_HORIZONS * horizon, or None where the
    shift is under MIN_SHIFT_M or over MAX_SHIFT_M, the rejoin lies past the log, or the
    catch-up would ask more than MAX_ACCEL_MPS2."""
    n = len(xy_m)
    rejoin = REJOIN_HORIZONS * horizon
    end = current + rejoin
    if lag_ticks == 0 or 3 * abs(lag_ticks) >= 2 * rejoin or end >= n or current - lag_ticks < 0:
        return None
    s = arc_length_m(xy_m)
    shift = float(s[current] - s[current - lag_ticks])
    if not MIN_SHIFT_M <= abs(shift) <= MAX_SHIFT_M:
        return None
    past = np.clip(np.arange(current + 1) - lag_ticks, 0, n - 1)
    clock, rate = catch_up_clock(lag_ticks, rejoin)
    ticks = np.arange(n)
    at = current + clock
    xy_future = np.stack([np.interp(at, ticks, xy_m[:, 0]), np.interp(at, ticks, xy_m[:, 1])], 1)
    heading_future = np.interp(at, ticks, np.unwrap(heading_rad))
    heading_future = (heading_future + np.pi) % (2 * np.pi) - np.pi  # as logged: in [-pi, pi)
    speed_future = np.interp(at, ticks, speed_mps) * rate
    speed = np.concatenate([speed_mps[past], speed_future])
    if np.abs(np.diff(speed[current:])).max() / dt_s > MAX_ACCEL_MPS2:
        return None
    return Lag(
        xy_m=np.concatenate([xy_m[past], xy_future]),
        heading_rad=np.concatenate([heading_rad[past], heading_future]),
        speed_mps=speed,
        lag_ticks=lag_ticks,
        shift_m=shift,
    )


def draw_lag_ticks(rng: np.random.Generator) -> int:
    """A lag of 1 .. MAX_LAG_TICKS ticks, behind or ahead alike."""
    magnitude = int(rng.integers(1, MAX_LAG_TICKS + 1))
    return magnitude if rng.random() < 0.5 else -magnitude
