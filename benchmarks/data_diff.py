"""How far two `cosim datagen` folders made with the same command differ: over the episodes both
hold, those where the ego's logged speed differs by more than 0.05 m/s at some tick (or whose
lengths differ), and how many ticks do (docs/training_stages.md, "The crossing rule in the
data").

    .venv/bin/python benchmarks/data_diff.py DATA_A DATA_B
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from cosim.metrics.view import EpisodeView
from cosim.world.episode_io import load_episode

SPEED_APART_MPS = 0.05


def index(folder: Path) -> dict[str, str]:
    """Episode name -> its file, from the folder's index."""
    lines = (folder / "index.jsonl").read_text().splitlines()
    return {row["episode"]: row["file"] for row in map(json.loads, filter(str.strip, lines))}


def main() -> None:
    a_dir, b_dir = Path(sys.argv[1]), Path(sys.argv[2])
    a, b = index(a_dir), index(b_dir)
    both = sorted(a.keys() & b.keys())
    episodes = ticks = apart = 0
    for name in both:
        va = EpisodeView(load_episode(a_dir / a[name])).ego_speed_mps
        vb = EpisodeView(load_episode(b_dir / b[name])).ego_speed_mps
        n = min(len(va), len(vb))
        differing = int((np.abs(va[:n] - vb[:n]) > SPEED_APART_MPS).sum()) + abs(len(va) - len(vb))
        episodes += differing > 0
        apart += differing
        ticks += len(va)
    print(
        f"{len(both)} episodes in both; {episodes} differ, {apart} of {ticks} ticks "
        f"(the ego's speed more than {SPEED_APART_MPS} m/s apart)"
    )


if __name__ == "__main__":
    main()
