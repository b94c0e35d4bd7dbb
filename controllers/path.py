"""Reference path from trajectory waypoints: polyline, projection, tangent and curvature.

The waypoints start one period ahead of the ego, so the polyline is extended backwards (and
forwards past the last point) along an arc with the curvature of its end points: the ego then
projects onto a continuation of the path rather than onto a chord cut across a bend, and
waypoints behind the ego or a single waypoint still give a usable line.

Plain-float code on purpose: with ~10 waypoints, per-call numpy overhead would dominate.
"""

from __future__ import annotations

import math
from bisect import bisect_right
from dataclasses import dataclass

_DUPLICATE_M = 1e-3  # consecutive waypoints closer than this are one point
# Vertices are kept at least this far apart: a learned planner's centimetre jitter on
# waypoints 0.1 m apart (a car braking to a stop or starting off) would otherwise read as a
# full-lock turn, and a car's path has no detail below a metre that matters for steering.
_MIN_SPACING_M = 1.0
_EXTENSION_FRACTIONS = (1.0, 0.5)  # arc samples, far to near, as fractions of the extension


@dataclass(frozen=True)
class PathPoint:
    """The ego's projection onto the path and the path's geometry there."""

    s_m: float  # arc length of the projection from the path's start
    lateral_m: float  # signed offset of the query point, left of the path positive
    tangent_rad: float  # path direction at the projection


@dataclass(frozen=True)
class RefPath:
    """Polyline vertices (M,) x and y, arc lengths (M,) and unwrapped vertex tangents (M,)."""

    x_m: tuple[float, ...]
    y_m: tuple[float, ...]
    s_m: tuple[float, ...]
    tangent_rad: tuple[float, ...]

    def tangent_at(self, s_m: float) -> float:
        s, th = self.s_m, self.tangent_rad
        if s_m <= s[0]:
            return th[0]
        if s_m >= s[-1]:
            return th[-1]
        i = bisect_right(s, s_m) - 1
        w = (s_m - s[i]) / (s[i + 1] - s[i])
        return th[i] + w * (th[i + 1] - th[i])

    def curvature_at(self, s_m: float, half_window_m: float) -> float:
        """Mean curvature over [s - w, s + w]: the tangent's change per metre."""
        lo = max(self.s_m[0], s_m - half_window_m)
        hi = min(self.s_m[-1], s_m + half_window_m)
        if hi - lo < 1e-6:
            return 0.0
        return (self.tangent_at(hi) - self.tangent_at(lo)) / (hi - lo)

    def project(self, x_m: float, y_m: float) -> PathPoint:
        """Closest point on the polyline (earliest segment on ties)."""
        xs, ys = self.x_m, self.y_m
        best = (math.inf, 0, 0.0, 0.0, 0.0)
        for i in range(len(xs) - 1):
            dx, dy = xs[i + 1] - xs[i], ys[i + 1] - ys[i]
            rx, ry = x_m - xs[i], y_m - ys[i]
            t = min(1.0, max(0.0, (rx * dx + ry * dy) / (dx * dx + dy * dy)))
            ox, oy = rx - t * dx, ry - t * dy
            d2 = ox * ox + oy * oy
            if d2 < best[0]:
                best = (d2, i, t, ox, oy)
        _, i, t, ox, oy = best
        s = self.s_m[i] + t * (self.s_m[i + 1] - self.s_m[i])
        tangent = self.tangent_at(s)
        # Lateral part only: at a clipped end the offset also has an along-path part.
        lateral = math.cos(tangent) * oy - math.sin(tangent) * ox
        # Measure from the arc through the segment's end tangents, not from its chord: the arc
        # lies kappa l^2 t (1 - t) / 2 to the right of the chord (kappa > 0 turning left).
        chord2 = (xs[i + 1] - xs[i]) ** 2 + (ys[i + 1] - ys[i]) ** 2
        kappa = (self.tangent_rad[i + 1] - self.tangent_rad[i]) / (self.s_m[i + 1] - self.s_m[i])
        lateral += 0.5 * kappa * chord2 * t * (1.0 - t)
        return PathPoint(s, lateral, tangent)


def _arc_point(
    x0: float, y0: float, tangent_rad: float, curvature_1pm: float, arc_m: float
) -> tuple[float, float]:
    """The point arc_m along the arc leaving (x0, y0) with the given tangent and curvature."""
    half = 0.5 * curvature_1pm * arc_m
    sinc = 1.0 - half * half / 6.0 if abs(half) < 1e-4 else math.sin(half) / half
    chord = arc_m * sinc
    return x0 + chord * math.cos(tangent_rad + half), y0 + chord * math.sin(tangent_rad + half)


def _extension(
    p0: tuple[float, float],
    p1: tuple[float, float],
    p2: tuple[float, float] | None,
    length_m: float,
    max_curvature_1pm: float,
) -> list[tuple[float, float]]:
    """Arc samples (far to near) continuing the path beyond p0, away from p1 (and p2)."""
    d01x, d01y = p1[0] - p0[0], p1[1] - p0[1]
    chord_heading = math.atan2(d01y, d01x)
    tangent, kappa = chord_heading, 0.0
    if p2 is not None:  # circle through p0, p1, p2; tangent at p0 pointing towards p1
        turn = math.remainder(math.atan2(p2[1] - p1[1], p2[0] - p1[0]) - chord_heading, math.tau)
        l01, l12 = math.hypot(d01x, d01y), math.hypot(p2[0] - p1[0], p2[1] - p1[1])
        kappa = turn / (0.5 * (l01 + l12))
        kappa = max(-max_curvature_1pm, min(max_curvature_1pm, kappa))
        tangent = chord_heading - 0.5 * kappa * l01
    length_m = min(length_m, 0.5 * math.pi / max(abs(kappa), 1e-9))  # at most a quarter turn
    # Leaving p0 away from p1: reversed tangent, reversed turning sense.
    return [
        _arc_point(p0[0], p0[1], tangent + math.pi, -kappa, f * length_m)
        for f in _EXTENSION_FRACTIONS
    ]


def build_path(
    xy_m: list[list[float]],
    fallback_heading_rad: float,
    extension_m: float,
    max_curvature_1pm: float,
) -> RefPath:
    """Path through the waypoints (K rows of [x, y]), extended by extension_m at both ends.

    Waypoints nearer than _MIN_SPACING_M to the last kept one are dropped (but for the last
    when nothing else is kept); fallback_heading_rad orients the path when the waypoints
    collapse to a single point.
    End arcs use the curvature of the three end points, clipped to max_curvature_1pm.
    """
    pts = [(xy_m[0][0], xy_m[0][1])]
    for x, y in xy_m[1:]:
        px, py = pts[-1]
        if (x - px) ** 2 + (y - py) ** 2 >= _MIN_SPACING_M * _MIN_SPACING_M:
            pts.append((x, y))
    if len(pts) == 1:  # all within a spacing of the first: its direction is first -> last
        x, y = xy_m[-1]
        if (x - pts[0][0]) ** 2 + (y - pts[0][1]) ** 2 > _DUPLICATE_M * _DUPLICATE_M:
            pts.append((x, y))
    if len(pts) == 1:
        step = 10 * _DUPLICATE_M
        h = fallback_heading_rad
        pts.append((pts[0][0] + step * math.cos(h), pts[0][1] + step * math.sin(h)))
    third_first = pts[2] if len(pts) > 2 else None
    third_last = pts[-3] if len(pts) > 2 else None
    back = _extension(pts[0], pts[1], third_first, extension_m, max_curvature_1pm)
    ahead = _extension(pts[-1], pts[-2], third_last, extension_m, max_curvature_1pm)[::-1]
    xs, ys = zip(*(back + pts + ahead), strict=True)

    seg_len, seg_heading = [], []
    prev = math.atan2(ys[1] - ys[0], xs[1] - xs[0])
    for i in range(len(xs) - 1):
        dx, dy = xs[i + 1] - xs[i], ys[i + 1] - ys[i]
        seg_len.append(math.sqrt(dx * dx + dy * dy))
        prev += math.remainder(math.atan2(dy, dx) - prev, math.tau)  # unwrapped
        seg_heading.append(prev)
    # Vertex tangent: chord headings weighted so that it is exact on any sampled arc.
    tangent = [seg_heading[0]]
    for i in range(1, len(xs) - 1):
        l0, h0 = seg_len[i - 1], seg_heading[i - 1]
        tangent.append(h0 + l0 / (l0 + seg_len[i]) * (seg_heading[i] - h0))
    tangent.append(seg_heading[-1])
    # Arc length, not chord length, between vertices: chord / sinc(turn / 2) ~ chord (1 + t^2/6).
    s = [0.0]
    total = 0.0
    for i, chord in enumerate(seg_len):
        half_turn = 0.5 * (tangent[i + 1] - tangent[i])
        total += chord * (1.0 + half_turn * half_turn / 6.0)
        s.append(total)
    return RefPath(xs, ys, tuple(s), tuple(tangent))
