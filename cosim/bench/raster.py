"""`cosim bench raster`: time full input frames on the dense scene, on one core.

The scene runs once in closed loop with the idm agent (SUMO fills the junction first); every
tick's history is kept as the policy met it (cosim.bench.scene_record), the static tiles are
drawn in an untimed first pass, then each frame is timed (wall clock and this thread's CPU time,
which excludes waiting for a busy machine's cores) four ways, one after the other per tick so
that a drift of the machine's speed hits all alike:

- `render(history)`, a new array as callers get it (`median_ms`): planes that equal the
  previous frame's are kept (cosim.raster.frame_planes);
- `render(history, reuse_buffer=True)` (`buffer_median_ms`): the same into the rasterizer's own
  buffer, no copy;
- a full redraw (`redraw_median_ms`): every plane drawn anew, as before planes were kept;
- the memory floor (`floor_median_ms`): zeroing a frame-sized buffer and writing the frame's
  bytes into it, the least any frame costs.

The three frames are checked byte for byte against each other (`identical_frames`).
`moving_*` are medians over the frames where the ego moved since the frame before: a moving
ego's view changes, so everything is drawn then.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import cv2
import numpy as np

from cosim.bench.scene_record import record_scene
from cosim.observe.history import History
from cosim.raster.config import RasterConfig
from cosim.raster.rasterizer import Rasterizer

T = TypeVar("T")


def _ms(samples_s: list[float], q: float) -> float:
    return round(float(np.percentile(np.asarray(samples_s) * 1e3, q)), 4) if samples_s else 0.0


class _Timer:
    """Wall and thread-CPU samples of one way of drawing."""

    def __init__(self) -> None:
        self.wall: list[float] = []
        self.cpu: list[float] = []

    def __call__(self, fn: Callable[..., T], *args: Any, **kwargs: Any) -> T:
        c0, w0 = time.thread_time(), time.perf_counter()
        out = fn(*args, **kwargs)
        self.wall.append(time.perf_counter() - w0)
        self.cpu.append(time.thread_time() - c0)
        return out

    def moving(self, moved: list[bool]) -> list[float]:
        return [w for w, m in zip(self.wall, moved, strict=True) if m]


def _write_floor(buffer: np.ndarray, frame: np.ndarray) -> None:
    buffer.fill(0)
    np.copyto(buffer, frame)


def _redraw(rasterizer: Rasterizer, history: History) -> np.ndarray:
    rasterizer.forget_frame()
    return rasterizer.render(history)


def bench_raster(scene_toml: Path, config: RasterConfig | None = None, repeats: int = 2) -> dict:
    cv2.setNumThreads(1)
    config = config or RasterConfig()
    episode, ticks = record_scene(scene_toml, history_config=config)
    log = episode.log

    def rasterizer() -> Rasterizer:
        dims = log.ego_dims
        return Rasterizer(log.roadmap, log.route, config, dims.length_m, dims.width_m)

    kept, buffered, redrawn = rasterizer(), rasterizer(), rasterizer()
    histories: list[History] = [tick.observation.history for tick in ticks]
    t0 = time.perf_counter()
    for h in histories:
        kept.render(h)
    first_pass_s = time.perf_counter() - t0

    frame_t, buffer_t, redraw_t, floor_t = _Timer(), _Timer(), _Timer(), _Timer()
    visible: list[int] = []
    moved: list[bool] = []  # the ego moved since the frame before (its view is drawn anew)
    identical = True
    floor_buffer = np.empty((config.n_channels, config.height_px, config.width_px), np.uint8)
    frame = floor_buffer
    for _ in range(repeats):
        last_xy = None
        for h in histories:
            xy = np.asarray(h.ego.xy_m, dtype=float)
            moved.append(last_xy is None or not np.array_equal(xy, last_xy))
            last_xy = xy
            # The three ways take turns at going first (the first one meets colder caches).
            out: dict[str, np.ndarray] = {}
            ways = [
                ("kept", lambda h=h: frame_t(kept.render, h)),
                ("buffer", lambda h=h: buffer_t(buffered.render, h, reuse_buffer=True)),
                ("redraw", lambda h=h: redraw_t(_redraw, redrawn, h)),
            ]
            turn = len(moved) % len(ways)
            for name, way in ways[turn:] + ways[:turn]:
                out[name] = way()
            frame = out["kept"]
            floor_t(_write_floor, floor_buffer, frame)
            identical &= np.array_equal(frame, out["redraw"])
            identical &= np.array_equal(out["buffer"], out["redraw"])
            visible.append(kept.last_visible_actors)
    floor_ms = _ms(floor_t.wall, 50)
    median_ms, buffer_ms = _ms(frame_t.wall, 50), _ms(buffer_t.wall, 50)
    return {
        "bench": "raster",
        "frames": len(frame_t.wall),
        "median_ms": median_ms,
        "p10_ms": _ms(frame_t.wall, 10),
        "p90_ms": _ms(frame_t.wall, 90),
        "cpu_median_ms": _ms(frame_t.cpu, 50),
        "moving_median_ms": _ms(frame_t.moving(moved), 50),
        "moving_frames": int(sum(moved)),
        "buffer_median_ms": buffer_ms,
        "buffer_moving_median_ms": _ms(buffer_t.moving(moved), 50),
        "redraw_median_ms": _ms(redraw_t.wall, 50),
        "redraw_moving_median_ms": _ms(redraw_t.moving(moved), 50),
        "floor_median_ms": floor_ms,
        "median_over_floor": round(median_ms / floor_ms, 2) if floor_ms else None,
        "buffer_over_floor": round(buffer_ms / floor_ms, 2) if floor_ms else None,
        "identical_frames": bool(identical),
        "channels": config.n_channels,
        "size_px": [config.width_px, config.height_px],
        "m_per_px": config.m_per_px,
        "actors_median": int(np.median([len(tick.snapshot.actors) for tick in ticks])),
        "visible_actors_median": int(np.median(visible)),
        "visible_actors_p10": int(np.percentile(visible, 10)),
        "scene": scene_toml.name,
        "static_cache_mb": round(kept.static.cache_bytes / 2**20, 1),
        "static_first_pass_s": round(first_pass_s, 3),
        "frame_bytes": int(frame.nbytes),
    }
