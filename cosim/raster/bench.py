"""`cosim bench raster`: time full input frames on the dense scene, on one core.

The scene runs once in closed loop with the idm agent (SUMO fills the grid first); every tick's
history is kept, the static tiles are drawn in an untimed first pass, then each frame is timed
(wall clock and this thread's CPU time, which excludes waiting for a busy machine's cores).
`moving_median_ms` is the median over the frames where the ego moved since the frame before: a
waiting ego's map cut-out is reused, so those frames are cheaper.
"""

from __future__ import annotations

import time
from pathlib import Path

import cv2
import numpy as np

from cosim.history import History
from cosim.raster.config import RasterConfig
from cosim.raster.rasterizer import Rasterizer


def _ms(samples_s: list[float], q: float) -> float:
    return round(float(np.percentile(np.asarray(samples_s) * 1e3, q)), 4)


def bench_raster(scene_toml: Path, config: RasterConfig | None = None, repeats: int = 2) -> dict:
    cv2.setNumThreads(1)
    config = config or RasterConfig()
    from cosim.bench import record_scene  # cosim.bench imports this module lazily

    episode, snapshots = record_scene(scene_toml)
    log = episode.log
    rasterizer = Rasterizer(
        log.roadmap, log.route, config, log.ego_dims.length_m, log.ego_dims.width_m
    )
    history = History(config)
    histories: list[History] = []
    for snap, ego in snapshots:
        history.push(snap, ego)
        histories.append(history.copy())
    t0 = time.perf_counter()
    for h in histories:
        rasterizer.render(h)
    first_pass_s = time.perf_counter() - t0

    wall: list[float] = []
    cpu: list[float] = []
    visible: list[int] = []
    moved: list[bool] = []  # the ego moved since the frame before (its static view is cut anew)
    frame = None
    for _ in range(repeats):
        last_xy = None
        for h in histories:
            xy = np.asarray(h.ego.xy_m, dtype=float)
            moved.append(last_xy is None or not np.array_equal(xy, last_xy))
            last_xy = xy
            c0, w0 = time.thread_time(), time.perf_counter()
            frame = rasterizer.render(h)
            wall.append(time.perf_counter() - w0)
            cpu.append(time.thread_time() - c0)
            visible.append(rasterizer.last_visible_actors)
    return {
        "bench": "raster",
        "frames": len(wall),
        "median_ms": _ms(wall, 50),
        "p10_ms": _ms(wall, 10),
        "p90_ms": _ms(wall, 90),
        "cpu_median_ms": _ms(cpu, 50),
        "moving_median_ms": _ms([w for w, m in zip(wall, moved, strict=True) if m] or [0.0], 50),
        "moving_frames": int(sum(moved)),
        "channels": config.n_channels,
        "size_px": [config.width_px, config.height_px],
        "m_per_px": config.m_per_px,
        "actors_median": int(np.median([len(s.actors) for s, _ in snapshots])),
        "visible_actors_median": int(np.median(visible)),
        "visible_actors_p10": int(np.percentile(visible, 10)),
        "scene": scene_toml.name,
        "static_cache_mb": round(rasterizer.static.cache_bytes / 2**20, 1),
        "static_first_pass_s": round(first_pass_s, 3),
        "frame_bytes": int(frame.nbytes) if frame is not None else 0,
    }
