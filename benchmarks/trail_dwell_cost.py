"""The past-poses trail drawn plainly (every dot at 255) and with dwell (`RasterConfig.
trail_dwell_step`: a stand's dots dim tick by tick), side by side in one run, on trails of the
default model's 41 poses: a moving ego, one that stood half the time, one that stood throughout.
With --data, also how far a logged expert moves in the ticks it is below 0.1 m/s (how many of
those steps `STAND_STEP_M` takes as standing), over the first --episodes of its index.

    .venv/bin/python benchmarks/trail_dwell_cost.py [--repeats 2000] [--json]
        [--data data/expert_v3 --episodes 40]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from agent.checkpoint import raster_config_for
from agent.config import ModelConfig
from agent.datagen import read_index
from cosim.raster import config as cfg
from cosim.raster.dynamic_layers import draw_dwell_points, draw_points
from cosim.raster.transform import raster_from_world
from cosim.world.episode_io import load_episode

DWELL_STEP = 4


def _trails(n_poses: int) -> dict[str, np.ndarray]:
    moving = np.c_[np.linspace(0.0, -20.0, n_poses), np.zeros(n_poses)]
    half = moving.copy()
    half[n_poses // 2 :] = half[n_poses // 2]  # drove, then stood
    standing = np.zeros((n_poses, 2))
    return {"moving": moving, "stood half": half, "standing": standing}


def _slow_steps_m(data: Path, episodes: int) -> np.ndarray:
    """The distance moved in every tick that ends below 0.1 m/s, over the first episodes."""
    steps = []
    for entry in read_index(data)[:episodes]:
        ticks = load_episode(data / entry["file"]).ticks
        xy = np.array([t.ego.xy_m for t in ticks])
        slow = np.array([t.ego.speed_mps for t in ticks[1:]]) < 0.1
        steps.append(np.hypot(*np.diff(xy, axis=0).T)[slow])
    return np.concatenate(steps)


def _median_us(draw, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        draw()
        times.append(time.perf_counter() - start)
    return float(np.median(times) * 1e6)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=2000)
    parser.add_argument("--json", action="store_true", help="print one JSON document only")
    parser.add_argument("--data", type=Path, default=None, help="a `cosim datagen` folder")
    parser.add_argument("--episodes", type=int, default=40)
    args = parser.parse_args()
    raster = raster_config_for(ModelConfig.default())
    m = raster_from_world(np.zeros(2), 0.0, raster)
    plane = np.zeros((raster.height_px, raster.width_px), np.uint8)
    radius_px = raster.pose_radius_m / raster.m_per_px
    rows = []
    for name, xy in _trails(raster.n_pose_points).items():
        plain = _median_us(
            lambda xy=xy: draw_points(plane, m, xy, radius_px, cfg.POSE_LEVEL), args.repeats
        )
        dwell = _median_us(
            lambda xy=xy: draw_dwell_points(plane, m, xy, radius_px, cfg.POSE_LEVEL, DWELL_STEP),
            args.repeats,
        )
        rows.append({"trail": name, "plain_us": round(plain, 1), "dwell_us": round(dwell, 1)})
    result = {"poses": raster.n_pose_points, "dwell_step": DWELL_STEP, "rows": rows}
    if args.data is not None:
        steps = _slow_steps_m(args.data, args.episodes)
        result["slow_ticks"] = len(steps)
        result["slow_steps_exactly_0"] = round(float(np.mean(steps == 0)), 4)
        result["slow_steps_within_stand_step"] = round(float(np.mean(steps <= cfg.STAND_STEP_M)), 4)
    if args.json:
        print(json.dumps(result))
        return
    print(f"{raster.n_pose_points} poses, dwell step {DWELL_STEP}; median per draw")
    for row in rows:
        print(
            f"  {row['trail']:<11} plain {row['plain_us']:7.1f} us"
            f"   dwell {row['dwell_us']:7.1f} us"
        )
    if args.data is not None:
        print(
            f"{args.data}, first {args.episodes} episodes: {result['slow_ticks']} ticks below "
            f"0.1 m/s, their steps exactly 0: {result['slow_steps_exactly_0']:.1%}, within "
            f"{cfg.STAND_STEP_M} m: {result['slow_steps_within_stand_step']:.1%}"
        )


if __name__ == "__main__":
    main()
