"""World <-> raster transforms and fixed-point conversion for sub-pixel cv2 drawing.

The view frame has the ego box centre at (u0, v0) and the view heading (ego heading plus the
view rotation) pointing up (-v); u grows to the ego's right. Pixel centres are integers.
"""

from __future__ import annotations

import numpy as np

from cosim.raster.config import RasterConfig

SHIFT_BITS = 4  # cv2 drawing shift: coordinates carry 1/16 px
_SCALE = float(1 << SHIFT_BITS)


def raster_from_world(
    ego_xy_m: np.ndarray, ego_heading_rad: float, config: RasterConfig, rotation_rad: float = 0.0
) -> np.ndarray:
    """(3, 3) mapping world metres to raster pixels (u, v) for an ego at this pose.

    u = u0 - left / phi, v = v0 - forward / phi, with (forward, left) the point in the frame of
    the view heading ego_heading_rad + rotation_rad.
    """
    phi = ego_heading_rad + rotation_rad
    c, s = np.cos(phi), np.sin(phi)
    r = 1.0 / config.m_per_px
    u0, v0 = config.ego_px
    # forward = c dx + s dy; left = -s dx + c dy
    a = np.array([[s * r, -c * r], [-c * r, -s * r]])  # (u, v) from (dx, dy)
    ex, ey = float(ego_xy_m[0]), float(ego_xy_m[1])
    out = np.eye(3)
    out[:2, :2] = a
    out[:2, 2] = np.array([u0, v0]) - a @ np.array([ex, ey])
    return out


def world_from_raster(
    ego_xy_m: np.ndarray, ego_heading_rad: float, config: RasterConfig, rotation_rad: float = 0.0
) -> np.ndarray:
    """Inverse of raster_from_world."""
    return np.linalg.inv(raster_from_world(ego_xy_m, ego_heading_rad, config, rotation_rad))


def apply(t: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """(3, 3) applied to points (..., 2) -> (..., 2) float."""
    p = np.asarray(pts, dtype=float)
    # As 2-D: numpy's matmul of a stack (N, K, 2) by (2, 2) takes a slow per-row path.
    flat = p.reshape(-1, 2) @ t[:2, :2].T + t[:2, 2]
    return flat.reshape(p.shape)


def heading_in_view(
    heading_rad: np.ndarray | float, ego_heading_rad: float, rotation_rad: float = 0.0
) -> np.ndarray:
    """World headings relative to the view's up axis (0 = up, counter-clockwise positive)."""
    d = np.asarray(heading_rad, dtype=float) - (ego_heading_rad + rotation_rad)
    return (d + np.pi) % (2.0 * np.pi) - np.pi


def to_fixed(px: np.ndarray) -> np.ndarray:
    """Float pixel coordinates (..., 2) -> int32 fixed point for cv2 with shift=SHIFT_BITS."""
    return np.round(np.asarray(px) * _SCALE).astype(np.int32)
