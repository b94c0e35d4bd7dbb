"""Training targets from a logged episode, in the same view (transform, rotation) as the inputs.

Waypoints are the ego's logged future box centres every dt_s for N steps, in raster pixels with
their fractional parts (the paper's sub-pixel offset target). Headings are relative to the
view's up axis. Past the end of the log the last pose repeats and `valid` is False.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from cosim.raster.actor_boxes import draw_actors
from cosim.raster.dynamic_layers import draw_boxes
from cosim.raster.rasterizer import Rasterizer
from cosim.raster.transform import SHIFT_BITS, apply, heading_in_view, to_fixed
from cosim.world.episode import EpisodeLog
from cosim.world.state import EgoState


@dataclass(frozen=True)
class Targets:
    """Targets at one tick. N = config.n_waypoints; H, W the raster size.

    waypoints_px: (N, 2) float (u, v); heading_rad: (N,) relative to the view's up axis;
    speed_mps: (N,); ego_box_future: (N, H, W) uint8 0/1; objects_future: (N, H, W) 0/1;
    objects_now: (H, W) 0/1; road_mask: (H, W) 0/1 drivable area; geom_mask: (H, W) 0/1 a
    smooth curve through the current pose and the waypoints, as thick as the ego is wide;
    valid: the log reaches all N future steps.
    """

    waypoints_px: np.ndarray
    heading_rad: np.ndarray
    speed_mps: np.ndarray
    ego_box_future: np.ndarray
    objects_future: np.ndarray
    objects_now: np.ndarray
    road_mask: np.ndarray
    geom_mask: np.ndarray
    valid: bool


def smooth_curve(points: np.ndarray, samples_per_segment: int = 8) -> np.ndarray:
    """A centripetal Catmull-Rom curve through points (K, 2) -> (M, 2); passes every point."""
    p = np.asarray(points, dtype=float)
    keep = np.concatenate([[True], np.linalg.norm(np.diff(p, axis=0), axis=1) > 1e-6])
    p = p[keep]
    if len(p) < 3:
        return p
    ext = np.concatenate([2 * p[:1] - p[1:2], p, 2 * p[-1:] - p[-2:-1]])
    out = [p[:1]]
    t = np.linspace(0.0, 1.0, samples_per_segment + 1)[1:, None]
    for i in range(1, len(ext) - 2):
        p0, p1, p2, p3 = ext[i - 1], ext[i], ext[i + 1], ext[i + 2]
        d01 = max(np.linalg.norm(p1 - p0) ** 0.5, 1e-6)
        d12 = max(np.linalg.norm(p2 - p1) ** 0.5, 1e-6)
        d23 = max(np.linalg.norm(p3 - p2) ** 0.5, 1e-6)
        m1 = (p2 - p1) + d12 * ((p1 - p0) / d01 - (p2 - p0) / (d01 + d12))
        m2 = (p2 - p1) + d12 * ((p3 - p2) / d23 - (p3 - p1) / (d12 + d23))
        h00, h10 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t
        h01, h11 = -2 * t**3 + 3 * t**2, t**3 - t**2
        out.append(h00 * p1 + h10 * m1 + h01 * p2 + h11 * m2)
    return np.concatenate(out)


def targets_from_log(
    rasterizer: Rasterizer, log: EpisodeLog, tick: int, rotation_rad: float = 0.0
) -> Targets:
    """Targets at `tick`, aligned with rasterizer.render_from_log(log, tick, rotation_rad)."""
    c = rasterizer.config
    n = c.n_waypoints
    step = max(1, int(round(c.dt_s / log.tick_s)))
    last = len(log.ticks) - 1
    future = [tick + step * (k + 1) for k in range(n)]
    valid = future[-1] <= last
    recs = [log.ticks[min(f, last)] for f in future]
    now: EgoState = log.ticks[tick].ego
    m = rasterizer.raster_from_world(now, rotation_rad)

    xy = np.array([r.ego.xy_m for r in recs], dtype=float)  # (N, 2)
    heading = np.array([r.ego.heading_rad for r in recs])
    waypoints = apply(m, xy)
    hw = (c.height_px, c.width_px)
    ego_future = np.zeros((n, *hw), dtype=np.uint8)
    objects_future = np.zeros((n, *hw), dtype=np.uint8)
    for k, rec in enumerate(recs):
        draw_boxes(
            ego_future[k],
            m,
            xy[k : k + 1],
            heading[k : k + 1],
            np.array([rasterizer.ego_length_m]),
            np.array([rasterizer.ego_width_m]),
            1,
        )
        draw_actors(objects_future[k], m, rec.actors, c, now.xy_m, binary=True)
    objects_now = np.zeros(hw, dtype=np.uint8)
    draw_actors(objects_now, m, log.ticks[tick].actors, c, now.xy_m, binary=True)

    geom = np.zeros(hw, dtype=np.uint8)
    curve = smooth_curve(np.concatenate([apply(m, np.asarray(now.xy_m)[None, :]), waypoints]))
    width_px = max(1, int(round(rasterizer.ego_width_m / c.m_per_px)))
    if len(curve) >= 2:
        cv2.polylines(geom, [to_fixed(curve)], False, 1, width_px, cv2.LINE_8, SHIFT_BITS)
    else:
        cv2.circle(
            geom,
            tuple(int(x) for x in to_fixed(curve[0])),
            (width_px << SHIFT_BITS) // 2,
            1,
            -1,
            cv2.LINE_8,
            SHIFT_BITS,
        )
    return Targets(
        waypoints_px=waypoints,
        heading_rad=heading_in_view(heading, now.heading_rad, rotation_rad),
        speed_mps=np.array([r.ego.speed_mps for r in recs]),
        ego_box_future=ego_future,
        objects_future=objects_future,
        objects_now=objects_now,
        road_mask=rasterizer.road_mask(m),
        geom_mask=geom,
        valid=bool(valid),
    )
