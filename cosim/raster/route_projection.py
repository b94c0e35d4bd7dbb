"""The ego's arc length on its route and the route point there, for the route channel:
EgoRoute.project's and EgoRoute.point_at's answers, bit for bit, from compiled calls.

EgoRoute.project (cosim.world.geometry.project_to_polyline) costs some thirty numpy calls on a
window of the route; a moving ego's frame asks for it once. This does the same arithmetic in
the same order per segment (each product and sum rounded on its own, the first closest segment
winning; np.interp's formula for the point), so the answers equal the numpy ones exactly
(tests/test_raster_reuse.py checks them on a real route).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from cosim.world.route import EgoRoute

WINDOW_M = 30.0  # EgoRoute.project's default window around the hint


def _project(
    pts: np.ndarray, s_m: np.ndarray, x: float, y: float, s_hint: float, use_hint: bool
) -> tuple[float, float]:
    """(s, lateral) of the closest point of the route to (x, y), as EgoRoute.project."""
    n = pts.shape[0]
    lo, hi = 0, n - 1
    if use_hint:
        lo = int(np.searchsorted(s_m, s_hint - WINDOW_M, side="right")) - 1
        hi = min(int(np.searchsorted(s_m, s_hint + WINDOW_M, side="left")) + 1, n - 1)
    lo = max(0, min(lo, hi - 1))
    best = np.inf
    k_t = k_len2 = k_ox = k_oy = k_cross = 0.0
    k = lo
    for i in range(lo, hi):
        ax, ay = pts[i, 0], pts[i, 1]
        dx, dy = pts[i + 1, 0] - ax, pts[i + 1, 1] - ay
        qx, qy = x - ax, y - ay
        len2 = dx * dx + dy * dy
        t = (qx * dx + qy * dy) / (len2 if len2 > 0.0 else 1.0)
        t = min(max(t, 0.0), 1.0)
        ox, oy = qx - t * dx, qy - t * dy
        d2 = ox * ox + oy * oy
        if d2 < best:
            best, k = d2, i
            k_t, k_len2, k_ox, k_oy = t, len2, ox, oy
            k_cross = dx * qy - dy * qx
    lateral = math.hypot(k_ox, k_oy) * (1.0 if k_cross >= 0.0 else -1.0)
    return s_m[k] + k_t * math.sqrt(k_len2), lateral


def _point_at(pts: np.ndarray, s_m: np.ndarray, s: float) -> tuple[float, float]:
    """The route point at arc length s, clamped to the ends: np.interp's arithmetic, per
    coordinate (EgoRoute.point_at)."""
    n = s_m.shape[0]
    s = min(max(s, s_m[0]), s_m[n - 1])
    if s == s_m[n - 1]:
        return pts[n - 1, 0], pts[n - 1, 1]
    j = int(np.searchsorted(s_m, s, side="right")) - 1
    if s_m[j] == s:
        return pts[j, 0], pts[j, 1]
    out = np.empty(2)
    for c in range(2):
        slope = (pts[j + 1, c] - pts[j, c]) / (s_m[j + 1] - s_m[j])
        out[c] = slope * (s - s_m[j]) + pts[j, c]
    return out[0], out[1]


@functools.cache
def _compiled():
    import numba

    jit = numba.njit(cache=True, nogil=True)
    return jit(_project), jit(_point_at)


def project_s(route: EgoRoute, xy_m: np.ndarray, s_hint: float | None) -> tuple[float, float]:
    """(s_m, lateral_m) as route.project(xy_m, s_hint=s_hint)[:2]."""
    return _compiled()[0](
        route.centerline_m,
        route.s_m,
        float(xy_m[0]),
        float(xy_m[1]),
        0.0 if s_hint is None else float(s_hint),
        s_hint is not None,
    )


def point_at(route: EgoRoute, s: float) -> np.ndarray:
    """(2,) as route.point_at(s)."""
    return np.array(_compiled()[1](route.centerline_m, route.s_m, float(s)))
