"""Open-loop speed of learned drivers against the expert's, by the expert's speed now: the mean
2 s move (the length of the predicted path) on held-out ticks, docs/training_stages.md
("Faster driving and empty junctions").

    .venv/bin/python benchmarks/speed_bias.py DATA WEIGHTS [WEIGHTS ...]

Six ticks of every second `val` episode of DATA (drawn with seed 0), each drawn as the ego
bridge draws it for training (no rotation, past poses kept).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from agent.checkpoint import load_model
from agent.dataset import EpisodeStore

EDGES_MPS = (0.0, 0.1, 3.0, 6.0, 8.0, 10.0, 12.0, 15.0)
BANDS_MPS = tuple(zip(EDGES_MPS[:-1], EDGES_MPS[1:], strict=True))
TICKS_PER_EPISODE = 6


def _path_m(xy_m: np.ndarray) -> float:
    return float(np.sum(np.linalg.norm(np.diff(xy_m, axis=0), axis=1)))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data", type=Path)
    parser.add_argument("weights", type=Path, nargs="+")
    args = parser.parse_args()
    torch.set_num_threads(2)
    models = [load_model(w) for w in args.weights]
    raster = models[0][1]
    store = EpisodeStore(args.data, "val", raster)
    n = raster.n_waypoints
    rng = np.random.default_rng(0)
    rows: list[list[float]] = []  # speed now, expert's move, each model's move
    for e in range(0, len(store), 2):
        log, rasterizer, ticks = store.episode(e)
        speed = np.array([t.ego.speed_mps for t in log.ticks])
        for t in rng.choice(ticks, size=min(TICKS_PER_EPISODE, len(ticks)), replace=False):
            expert = _path_m(np.array([log.ticks[k].ego.xy_m for k in range(t, t + n + 1)]))
            frame = torch.from_numpy(rasterizer.render_from_log(log, int(t), 0.0, False)[None])
            moves = []
            for model, r, _ in models:
                wp = model.infer(frame).waypoints_px[0].numpy()
                moves.append(_path_m(np.vstack([np.array(r.ego_px)[None], wp])) * r.m_per_px)
            rows.append([speed[t], expert, *moves])
    table = np.array(rows)
    print(
        f"{len(table)} ticks of {args.data} (val); mean 2 s move in m: expert, then "
        + ", ".join(str(w) for w in args.weights)
    )
    for lo, hi in BANDS_MPS:
        band = (table[:, 0] >= lo) & (table[:, 0] < hi)
        if band.any():
            cells = " ".join(f"{v:6.2f}" for v in table[band, 1:].mean(axis=0))
            print(f"  {lo:4.1f}-{hi:<4.1f} m/s (n={int(band.sum()):3d}): {cells}")


if __name__ == "__main__":
    main()
