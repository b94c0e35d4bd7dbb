"""Trajectory perturbation ("Synthesizing Perturbations"): shift the current pose, re-fit the rest.

A logged ego pose sequence (past ... current ... future, one pose per dt_s) keeps its first and
last pose; the current pose (the midpoint of the span by default) is jittered by an offset in
world x and y and a heading change, and each half is replaced by a cubic Hermite curve whose end
tangents follow the knot headings. The new curve is sampled at the original timing: each sample
keeps its fraction of the half's logged arc length, so the speed profile is preserved up to the
change in path length. Curves with a maximum curvature above the threshold (default 0.2 1/m, a
5 m radius, about a passenger car's tightest turn) are marked rejected; collisions and off-road
excursions are kept on purpose (the environment losses learn from them). numpy only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cosim.world.state import TICK_S

DEFAULT_MAX_OFFSET_M = 0.5
DEFAULT_MAX_DHEADING_RAD = math.pi / 3
DEFAULT_MAX_CURVATURE_1PM = 0.2
_DENSE = 256  # samples per half for arc length and curvature


@dataclass(frozen=True)
class Perturbation:
    """A perturbed pose sequence, same length and timing as the logged one.

    xy_m: (T, 2); heading_rad: (T,) along the new curve; speed_mps: (T,) from the new arc-length
    spacing; max_curvature_1pm: over the whole fitted curve; accepted: curvature under threshold;
    offset_m: (2,) and dheading_rad: the jitter applied to the current pose.
    """

    xy_m: np.ndarray
    heading_rad: np.ndarray
    speed_mps: np.ndarray
    max_curvature_1pm: float
    accepted: bool
    offset_m: np.ndarray
    dheading_rad: float
    current_index: int


def _hermite(p0: np.ndarray, m0: np.ndarray, p1: np.ndarray, m1: np.ndarray, t: np.ndarray):
    """Cubic Hermite position, first and second derivative at t (K,) -> three (K, 2) arrays."""
    t = t[:, None]
    t2, t3 = t * t, t * t * t
    pos = (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1
    pos = pos + (t3 - t2) * m1
    d1 = (6 * t2 - 6 * t) * p0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * p1
    d1 = d1 + (3 * t2 - 2 * t) * m1
    d2 = (12 * t - 6) * p0 + (6 * t - 4) * m0 + (-12 * t + 6) * p1 + (6 * t - 2) * m1
    return pos, d1, d2


def _unit(heading_rad: float) -> np.ndarray:
    return np.array([math.cos(heading_rad), math.sin(heading_rad)])


def _fit_half(
    p0: np.ndarray, h0: float, p1: np.ndarray, h1: float, logged_xy_m: np.ndarray
) -> tuple[np.ndarray, np.ndarray, float, float]:
    """Hermite curve from (p0, h0) to (p1, h1) sampled like logged_xy_m (K, 2).

    Returns xy (K, 2), heading (K,), curve length, max curvature.
    """
    scale = max(float(np.linalg.norm(p1 - p0)), 1e-6)  # tangent length = chord: no loops
    m0, m1 = scale * _unit(h0), scale * _unit(h1)
    t_dense = np.linspace(0.0, 1.0, _DENSE)
    pos, d1, d2 = _hermite(p0, m0, p1, m1, t_dense)
    s_dense = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pos, axis=0), axis=1))])
    speed = np.linalg.norm(d1, axis=1)
    cross = np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])
    curvature = cross / np.maximum(speed, 1e-9) ** 3
    logged_s = np.concatenate(
        [[0.0], np.cumsum(np.linalg.norm(np.diff(logged_xy_m, axis=0), axis=1))]
    )
    # Standing still in the log: spread the samples evenly.
    still = logged_s[-1] <= 1e-6
    fraction = np.linspace(0.0, 1.0, len(logged_xy_m)) if still else logged_s / logged_s[-1]
    t = np.interp(fraction * s_dense[-1], s_dense, t_dense)
    xy, d1_k, _ = _hermite(p0, m0, p1, m1, t)
    heading = np.arctan2(d1_k[:, 1], d1_k[:, 0])
    xy[0], xy[-1] = p0, p1  # knots exactly, whatever the rounding
    heading[0], heading[-1] = h0, h1
    return xy, heading, float(s_dense[-1]), float(curvature.max())


def perturb_trajectory(
    xy_m: np.ndarray,
    heading_rad: np.ndarray,
    offset_m: np.ndarray,
    dheading_rad: float,
    *,
    current_index: int | None = None,
    dt_s: float = TICK_S,
    max_curvature_1pm: float = DEFAULT_MAX_CURVATURE_1PM,
) -> Perturbation:
    """Move pose current_index (default T // 2) by offset_m (2,) world metres and dheading_rad;
    keep poses 0 and T - 1; re-fit both halves. xy_m (T, 2), heading_rad (T,) at dt_s spacing."""
    xy_m = np.asarray(xy_m, dtype=float)
    heading_rad = np.asarray(heading_rad, dtype=float)
    n = len(xy_m)
    c = n // 2 if current_index is None else current_index
    if xy_m.shape != (n, 2) or heading_rad.shape != (n,):
        raise ValueError("xy_m must be (T, 2) and heading_rad (T,)")
    if not 0 < c < n - 1:
        raise ValueError(f"current_index {c} must lie strictly inside the span of {n} poses")
    offset_m = np.asarray(offset_m, dtype=float)
    pc = xy_m[c] + offset_m
    hc = float(heading_rad[c]) + dheading_rad
    xy_a, head_a, len_a, kappa_a = _fit_half(xy_m[0], float(heading_rad[0]), pc, hc, xy_m[: c + 1])
    xy_b, head_b, len_b, kappa_b = _fit_half(pc, hc, xy_m[-1], float(heading_rad[-1]), xy_m[c:])
    xy = np.concatenate([xy_a, xy_b[1:]])
    heading = np.concatenate([head_a, head_b[1:]])
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])
    max_kappa = max(kappa_a, kappa_b)
    return Perturbation(
        xy_m=xy,
        heading_rad=heading,
        speed_mps=np.gradient(s, dt_s),
        max_curvature_1pm=max_kappa,
        accepted=bool(max_kappa <= max_curvature_1pm),
        offset_m=offset_m,
        dheading_rad=float(dheading_rad),
        current_index=c,
    )


def perturb(
    xy_m: np.ndarray,
    heading_rad: np.ndarray,
    rng: np.random.Generator,
    *,
    current_index: int | None = None,
    max_offset_m: float = DEFAULT_MAX_OFFSET_M,
    max_dheading_rad: float = DEFAULT_MAX_DHEADING_RAD,
    dt_s: float = TICK_S,
    max_curvature_1pm: float = DEFAULT_MAX_CURVATURE_1PM,
) -> Perturbation:
    """Draw the paper's jitter (uniform +-0.5 m in x and y, +-pi/3 heading) and apply it."""
    offset = rng.uniform(-max_offset_m, max_offset_m, size=2)
    dheading = float(rng.uniform(-max_dheading_rad, max_dheading_rad))
    return perturb_trajectory(
        xy_m,
        heading_rad,
        offset,
        dheading,
        current_index=current_index,
        dt_s=dt_s,
        max_curvature_1pm=max_curvature_1pm,
    )
