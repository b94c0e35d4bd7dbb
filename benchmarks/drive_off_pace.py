"""How fast the expert drives off from a stand, per data folder: its speed 2 s after each
drive-off that follows at least 1 s of standing, over every third `train` episode
(docs/training.md, `data/expert_v8`).

    .venv/bin/python benchmarks/drive_off_pace.py DATA [DATA ...]
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from cosim.world.episode_io import load_episode
from cosim.world.state import TICK_S

STANDING_MPS = 0.05
STOOD_TICKS = round(1.0 / TICK_S)
AFTER_TICKS = round(2.0 / TICK_S)
EVERY_NTH_EPISODE = 3


def speeds_after_drive_offs(speed_mps: np.ndarray) -> list[float]:
    out = []
    i = STOOD_TICKS
    while i < len(speed_mps) - AFTER_TICKS:
        stood = (speed_mps[i - STOOD_TICKS : i] < STANDING_MPS).all()
        if speed_mps[i] >= STANDING_MPS and stood:
            out.append(float(speed_mps[i + AFTER_TICKS]))
            i += AFTER_TICKS  # one count per drive-off
        i += 1
    return out


def main() -> None:
    for folder in map(Path, sys.argv[1:]):
        lines = (folder / "index.jsonl").read_text().splitlines()
        rows = [json.loads(line) for line in lines if line.strip()]
        speeds: list[float] = []
        for row in [r for r in rows if r["split"] == "train"][::EVERY_NTH_EPISODE]:
            log = load_episode(folder / row["file"])
            speeds += speeds_after_drive_offs(np.array([t.ego.speed_mps for t in log.ticks]))
        p10, p25, p50, p75, p90 = np.percentile(speeds, [10, 25, 50, 75, 90])
        print(
            f"{folder}: {len(speeds)} drive-offs; speed 2 s after: median {p50:.2f} m/s "
            f"(10th {p10:.2f}, 25th {p25:.2f}, 75th {p75:.2f}, 90th {p90:.2f})"
        )


if __name__ == "__main__":
    main()
