"""Planar geometry: oriented boxes, angles, rigid transforms and polylines.

Conventions: metres, radians, math heading (0 = +x, counter-clockwise). SUMO's compass angles
(0 = north, clockwise degrees) are converted only through the two helpers below.
Transforms are 3x3 homogeneous matrices named target_from_source; chains read right to left.
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import LineString, Polygon
from shapely.geometry.base import BaseGeometry

# ---------------------------------------------------------------- angles


def wrap_angle(rad: float | np.ndarray) -> float | np.ndarray:
    """Wrap to [-pi, pi)."""
    out = (np.asarray(rad, dtype=float) + np.pi) % (2.0 * np.pi) - np.pi
    return float(out) if out.ndim == 0 else out


def compass_deg_from_heading_rad(heading_rad: float | np.ndarray) -> float | np.ndarray:
    """Math heading (0 = east, CCW) -> SUMO angle (0 = north, clockwise degrees in [0, 360))."""
    return (90.0 - np.degrees(heading_rad)) % 360.0


def heading_rad_from_compass_deg(compass_deg: float | np.ndarray) -> float | np.ndarray:
    """SUMO angle (0 = north, clockwise degrees) -> math heading in [-pi, pi)."""
    return wrap_angle(np.radians(90.0 - np.asarray(compass_deg, dtype=float)))


# ---------------------------------------------------------------- oriented boxes


def box_corners(
    xy_m: np.ndarray, heading_rad: np.ndarray, length_m: np.ndarray, width_m: np.ndarray
) -> np.ndarray:
    """Corners (N, 4, 2) of boxes centred at xy_m (N, 2): front-left, rear-left, rear-right,
    front-right (counter-clockwise)."""
    xy = np.asarray(xy_m, dtype=float).reshape(-1, 2)
    h = np.asarray(heading_rad, dtype=float).reshape(-1)
    half_l = 0.5 * np.asarray(length_m, dtype=float).reshape(-1)
    half_w = 0.5 * np.asarray(width_m, dtype=float).reshape(-1)
    fwd = np.stack([np.cos(h), np.sin(h)], axis=-1)  # (N, 2)
    left = np.stack([-np.sin(h), np.cos(h)], axis=-1)  # (N, 2)
    signs = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])  # (4, 2) (long, lat)
    return (
        xy[:, None, :]
        + signs[None, :, 0:1] * (half_l[:, None, None] * fwd[:, None, :])
        + signs[None, :, 1:2] * (half_w[:, None, None] * left[:, None, :])
    )


def _box_axes(corners: np.ndarray) -> np.ndarray:
    """Unit edge directions (..., 2, 2) of boxes (..., 4, 2): a rectangle's two normals."""
    c = corners
    e = np.stack([c[..., 1, :] - c[..., 0, :], c[..., 2, :] - c[..., 1, :]], axis=-2)
    n = np.linalg.norm(e, axis=-1, keepdims=True)
    return e / np.where(n > 0.0, n, 1.0)


def boxes_overlap(corners_a: np.ndarray, corners_b: np.ndarray) -> np.ndarray:
    """Separating-axis test of box A (4, 2) against boxes B (N, 4, 2) -> (N,) bool.

    Closed sets: boxes that only touch count as overlapping.
    """
    a = np.asarray(corners_a, dtype=float)
    b = np.asarray(corners_b, dtype=float).reshape(-1, 4, 2)
    n = b.shape[0]
    if n == 0:
        return np.zeros(0, dtype=bool)
    axes = np.concatenate([np.broadcast_to(_box_axes(a), (n, 2, 2)), _box_axes(b)], axis=1)
    proj_a = axes @ a.T  # (N, 4 axes, 4 corners)
    proj_b = axes @ b.transpose(0, 2, 1)
    eps = 1e-9  # absorbs rounding for exactly touching boxes
    separated = (proj_a.max(-1) < proj_b.min(-1) - eps) | (proj_b.max(-1) < proj_a.min(-1) - eps)
    return ~separated.any(axis=1)


def bounding_radius_m(length_m: np.ndarray, width_m: np.ndarray) -> np.ndarray:
    """Radius of the circle through a box's corners."""
    return 0.5 * np.hypot(length_m, width_m)


def circles_may_overlap(
    xy_a_m: np.ndarray, radius_a_m: float, xy_b_m: np.ndarray, radius_b_m: np.ndarray
) -> np.ndarray:
    """Cheap pre-filter (N,) bool: False guarantees two boxes cannot overlap."""
    d = np.linalg.norm(np.asarray(xy_b_m, dtype=float).reshape(-1, 2) - np.asarray(xy_a_m), axis=1)
    return d <= radius_a_m + np.asarray(radius_b_m)


# ---------------------------------------------------------------- rigid transforms


def world_from_local(xy_m: np.ndarray, heading_rad: float) -> np.ndarray:
    """(3, 3) mapping a frame at pose (xy_m, heading_rad) into the world."""
    c, s = np.cos(heading_rad), np.sin(heading_rad)
    return np.array([[c, -s, xy_m[0]], [s, c, xy_m[1]], [0.0, 0.0, 1.0]])


def local_from_world(xy_m: np.ndarray, heading_rad: float) -> np.ndarray:
    """(3, 3) mapping world points into the frame at pose (xy_m, heading_rad)."""
    return invert_rigid(world_from_local(xy_m, heading_rad))


# Named for the most common frame: the ego's (x forward, y left, origin at the box centre).
world_from_ego = world_from_local
ego_from_world = local_from_world


def invert_rigid(t: np.ndarray) -> np.ndarray:
    """Inverse of a 2D rigid transform (3, 3) without a general matrix inverse."""
    r = t[:2, :2]
    out = np.eye(3)
    out[:2, :2] = r.T
    out[:2, 2] = -r.T @ t[:2, 2]
    return out


def transform_points(t: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Apply (3, 3) to points (..., 2) -> (..., 2)."""
    p = np.asarray(pts, dtype=float)
    return p @ t[:2, :2].T + t[:2, 2]


def transform_headings(t: np.ndarray, heading_rad: np.ndarray | float) -> np.ndarray | float:
    """Headings expressed in the target frame of t."""
    return wrap_angle(np.asarray(heading_rad) + np.arctan2(t[1, 0], t[0, 0]))


# ---------------------------------------------------------------- polylines


def dedupe_polyline(pts: np.ndarray, tol_m: float = 1e-6) -> np.ndarray:
    """Drop consecutive points closer than tol_m (P, 2) -> (Q, 2)."""
    p = np.asarray(pts, dtype=float).reshape(-1, 2)
    if len(p) < 2:
        return p.copy()
    keep = np.concatenate([[True], np.linalg.norm(np.diff(p, axis=0), axis=1) > tol_m])
    return p[keep]


def smoothstep(u: np.ndarray) -> np.ndarray:
    """3u^2 - 2u^3 of u clipped to [0, 1]: from 0 to 1 with zero slope at both ends (a lane
    change's lateral profile, no kink where it begins or ends)."""
    u = np.clip(u, 0.0, 1.0)
    return 3.0 * u**2 - 2.0 * u**3


def arc_length_m(pts: np.ndarray) -> np.ndarray:
    """Cumulative arc length (P,) starting at 0."""
    p = np.asarray(pts, dtype=float)
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))])


def _segment_at(s_m: np.ndarray, s: np.ndarray) -> np.ndarray:
    return np.clip(np.searchsorted(s_m, s, side="right") - 1, 0, len(s_m) - 2)


def point_at_s(pts: np.ndarray, s_m: np.ndarray, s: float | np.ndarray) -> np.ndarray:
    """Point(s) at arc length s, clamped to the ends: (2,) or (K, 2)."""
    sq = np.clip(np.asarray(s, dtype=float), s_m[0], s_m[-1])
    x = np.interp(sq, s_m, pts[:, 0])
    y = np.interp(sq, s_m, pts[:, 1])
    return np.stack([x, y], axis=-1)


def blend_lanes(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """A path that starts on polyline a and ends on polyline b (one edge, parallel lanes): the
    route's change of lane on an edge it arrives on in one lane and leaves from another."""
    la, lb = arc_length_m(a), arc_length_m(b)
    n = max(len(a), len(b), int(np.ceil(max(la[-1], lb[-1]) / 1.0)) + 1)
    u = np.linspace(0.0, 1.0, n)
    pa, pb = point_at_s(a, la, u * la[-1]), point_at_s(b, lb, u * lb[-1])
    w = smoothstep(u)[:, None]
    return (1.0 - w) * pa + w * pb


def heading_at_s(pts: np.ndarray, s_m: np.ndarray, s: float | np.ndarray) -> float | np.ndarray:
    """Heading of the segment containing s (piecewise constant)."""
    i = _segment_at(s_m, np.asarray(s, dtype=float))
    d = pts[i + 1] - pts[i]
    h = np.arctan2(d[..., 1], d[..., 0])
    return float(h) if np.ndim(h) == 0 else h


def project_to_polyline(
    pts: np.ndarray, s_m: np.ndarray, xy_m: np.ndarray, seg_lo: int = 0, seg_hi: int | None = None
) -> tuple[float, float, int]:
    """Closest point of segments [seg_lo, seg_hi) to xy_m -> (s, lateral left-positive, segment).

    Beyond the ends s is clamped, and lateral is the signed distance to the end point.
    """
    hi = len(pts) - 1 if seg_hi is None else min(seg_hi, len(pts) - 1)
    lo = max(0, min(seg_lo, hi - 1))
    ax, ay = pts[lo:hi, 0], pts[lo:hi, 1]
    dx, dy = pts[lo + 1 : hi + 1, 0] - ax, pts[lo + 1 : hi + 1, 1] - ay
    qx, qy = float(xy_m[0]) - ax, float(xy_m[1]) - ay
    seg_len2 = dx * dx + dy * dy
    t = np.clip((qx * dx + qy * dy) / np.where(seg_len2 > 0.0, seg_len2, 1.0), 0.0, 1.0)
    ox, oy = qx - t * dx, qy - t * dy
    k = int(np.argmin(ox * ox + oy * oy))
    cross = dx[k] * qy[k] - dy[k] * qx[k]
    lateral = float(np.hypot(ox[k], oy[k])) * (1.0 if cross >= 0.0 else -1.0)
    seg = lo + k
    return float(s_m[seg] + t[k] * np.sqrt(seg_len2[k])), lateral, seg


# ---------------------------------------------------------------- shapes


def buffer_polyline(pts: np.ndarray, half_width_m: float) -> Polygon:
    """A lane-like band: the polyline widened by half_width_m each side, flat at both ends."""
    if len(pts) < 2:
        return Polygon()
    return LineString(pts).buffer(half_width_m, cap_style="flat")


def fill_small_holes(geom: BaseGeometry, max_hole_m2: float) -> BaseGeometry:
    """The polygonal part of geom with holes under max_hole_m2 filled."""
    polys = [g for g in getattr(geom, "geoms", [geom]) if isinstance(g, Polygon)]
    filled = [
        Polygon(g.exterior, [r for r in g.interiors if Polygon(r).area >= max_hole_m2])
        for g in polys
    ]
    return shapely.union_all(filled)


def _smooth_on_grid(
    pts: np.ndarray, s: np.ndarray, grid: np.ndarray, sigma_m: float, step_m: float
) -> np.ndarray:
    """The polyline sampled on the uniform arc-length grid, Gaussian-smoothed with sigma_m; the
    ends are extended straight along their end segments first, so they stay in place."""
    fine = point_at_s(pts, s, grid)
    k_pad = int(np.ceil(3.0 * sigma_m / step_m))
    u = (np.arange(1, k_pad + 1) * step_m)[:, None]
    head = pts[0] - u[::-1] * _unit(pts[1] - pts[0])
    tail = pts[-1] + u * _unit(pts[-1] - pts[-2])
    padded = np.concatenate([head, fine, tail])
    x = np.arange(-k_pad, k_pad + 1) * step_m
    kernel = np.exp(-0.5 * (x / sigma_m) ** 2)
    kernel /= kernel.sum()
    smooth = [np.convolve(padded[:, i], kernel, mode="same") for i in range(2)]
    return np.stack(smooth, axis=1)[k_pad : k_pad + len(grid)]


def polyline_curvature_1pm(pts: np.ndarray) -> np.ndarray:
    """(P,) unsigned curvature (1/m) at each point of a polyline, from the heading change
    between its neighbours over their distance (0 at the ends)."""
    pts = np.asarray(pts, dtype=float)
    if len(pts) < 3:
        return np.zeros(len(pts))
    d = np.diff(pts, axis=0)
    heading = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
    seg = np.linalg.norm(d, axis=1)
    turn = np.abs(np.diff(heading)) / np.maximum(0.5 * (seg[:-1] + seg[1:]), 1e-6)
    return np.concatenate([[0.0], turn, [0.0]])


def drivable_path(
    pts: np.ndarray,
    sigmas_m: tuple[float, ...],
    min_radius_m: float,
    step_m: float = 0.25,
) -> np.ndarray:
    """A path a car can follow along a lane chain (P, 2), at the arc lengths of its points:
    smoothed with sigmas_m[0], then, where the path still turns tighter than min_radius_m (the
    sharp corners of real lane shapes), with each next sigma in turn, blended over a few metres
    so the path has no kink of its own. Computed on a uniform grid: the result does not depend
    on how the input's vertices are spaced.

    Why: lane shapes of real networks have corners no car can turn (OpenStreetMap ways bend by
    90 degrees within a metre); smooth curves move inward by only about sigma^2 / (2 R).
    """
    pts = np.asarray(pts, dtype=float)
    s = arc_length_m(pts)
    if len(pts) < 3 or s[-1] <= 0.0 or sigmas_m[0] <= 0.0:
        return pts.copy()
    grid = np.linspace(0.0, s[-1], int(np.ceil(s[-1] / step_m)) + 1)
    out = _smooth_on_grid(pts, s, grid, sigmas_m[0], step_m)
    k = max(1, int(round(1.0 / step_m)))  # curvature over 1 m chords (grid steps are noisy)
    for sigma in sigmas_m[1:]:
        if min_radius_m <= 0.0 or len(grid) <= 2 * k:
            break
        tight = np.zeros(len(grid), dtype=bool)
        tight[::k] = polyline_curvature_1pm(out[::k]) * min_radius_m > 1.0
        if not tight.any():
            break
        at = grid[tight]
        i = np.searchsorted(at, grid)
        near = np.minimum(
            np.abs(grid - at[np.maximum(i - 1, 0)]), np.abs(grid - at[np.minimum(i, len(at) - 1)])
        )
        # Full weight within +-sigma of a tight point, fading out over another sigma.
        w = np.clip(2.0 - near / sigma, 0.0, 1.0)[:, None]
        out = (1.0 - w) * out + w * _smooth_on_grid(pts, s, grid, sigma, step_m)
    return np.stack([np.interp(s, grid, out[:, i]) for i in range(2)], axis=1)


def _unit(v: np.ndarray) -> np.ndarray:
    n = float(np.linalg.norm(v))
    return v / n if n > 0 else np.array([1.0, 0.0])
