"""How often a data folder shows the expert meeting an amber: over every STEP-th episode of a
`cosim datagen` folder, the ticks with the route's next signal amber while the ego drives
(over 2 m/s) within 40 m of its line, the amber onsets among them (the tick before showed
another letter), and, of the onsets with room to stop at 2 m/s^2, how many the expert stopped
for before the line (docs/training.md, "Amber onsets").

    .venv/bin/python benchmarks/amber_onsets.py DATA [STEP]
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from cosim.metrics.view import EpisodeView
from cosim.results.trace import signal_ahead
from cosim.world.episode_io import load_episode

NEAR_M = 40.0
MOVING_MPS = 2.0
STOPPED_MPS = 0.1
ROOM_DECEL_MPS2 = 2.0  # as benchmarks/red_runs.py: an onset it could stop for at this rate
AMBER = "yY"


def stopped_before_line(speed_mps: np.ndarray, distance_m: np.ndarray, onset: int) -> bool:
    """Whether the ego stands before it has passed the line it was nearing at the onset (the
    distance to the next signal jumps up, or is undefined, once it has)."""
    for i in range(onset, len(speed_mps)):
        if speed_mps[i] < STOPPED_MPS:
            return True
        if np.isnan(distance_m[i]) or distance_m[i] > distance_m[onset] + 1.0:
            return False
    return False


def main() -> None:
    folder = Path(sys.argv[1])
    step = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    rows = [json.loads(line) for line in (folder / "index.jsonl").read_text().splitlines()]
    rows = rows[::step]
    amber_ticks = onsets = stopped = went = no_room = 0
    for row in rows:
        view = EpisodeView(load_episode(folder / row["file"]))
        letters, distance_m = signal_ahead(view)
        speed_mps = view.ego_speed_mps
        for i in range(1, len(letters)):
            if letters[i] not in AMBER or not distance_m[i] < NEAR_M:
                continue
            if speed_mps[i] <= MOVING_MPS:
                continue
            amber_ticks += 1
            if letters[i - 1] in AMBER:
                continue
            onsets += 1
            if speed_mps[i] ** 2 / (2 * ROOM_DECEL_MPS2) > distance_m[i]:
                no_room += 1
            elif stopped_before_line(speed_mps, distance_m, i):
                stopped += 1
            else:
                went += 1
    print(
        f"{folder}: {len(rows)} episodes; {amber_ticks} ticks driving at an amber within "
        f"{NEAR_M:.0f} m; {onsets} onsets: {no_room} without room to stop, "
        f"{stopped} with room stopped for, {went} with room driven through"
    )


if __name__ == "__main__":
    main()
