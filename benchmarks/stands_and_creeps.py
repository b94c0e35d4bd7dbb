"""Where the expert stands at a red, and what it does when it creeps off a stand under a green:
over the `train` episodes of a data folder (one network with `--net`), the distance from the
ego's front to the line at the first tick of each stand at a red, and the ticks where it rolls
at 0.3-1.0 m/s at most 1.5 m from where it stood for 5 of the last 8 s, its signal green for
the last 1.2 s and the line under 20 m ahead, with the share of those it stops again within 2 s
(docs/training_stages.md, "Lagged examples").

    .venv/bin/python benchmarks/stands_and_creeps.py DATA [--net NAME]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from cosim.metrics.view import EpisodeView
from cosim.results.trace import signal_ahead
from cosim.world.episode_io import load_episode
from cosim.world.state import TICK_S

STANDING_MPS = 0.05
LINE_AHEAD_M = 20.0
CREEP_MPS = (0.3, 1.0)
TRAIL_TICKS = round(8.0 / TICK_S)  # the past-poses trail's span
STOOD_TICKS = round(5.0 / TICK_S)
GREEN_TICKS = round(1.2 / TICK_S)
FROM_STAND_M = 1.5
NEXT_TICKS = round(2.0 / TICK_S)
STOPS_MOVE_M = 0.5  # a 2 s move shorter than this is a stop again


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data", type=Path)
    parser.add_argument("--net", help="only the episodes of this network")
    args = parser.parse_args()
    lines = (args.data / "index.jsonl").read_text().splitlines()
    rows = [json.loads(line) for line in lines if line.strip()]
    stand_line_m: list[float] = []
    next_moves_m: list[float] = []
    for row in rows:
        if row["split"] != "train" or (args.net and row["net"] != args.net):
            continue
        view = EpisodeView(load_episode(args.data / row["file"]))
        letter, distance_m = signal_ahead(view)
        v = view.ego_speed_mps
        s = np.concatenate([[0.0], np.cumsum(v[:-1] * TICK_S)])
        for k in range(1, len(v)):
            at_red = letter[k] == "r" and distance_m[k] < LINE_AHEAD_M
            if at_red and v[k] < STANDING_MPS <= v[k - 1]:
                stand_line_m.append(float(distance_m[k]))
        for k in range(TRAIL_TICKS, len(v) - NEXT_TICKS):
            creeping = CREEP_MPS[0] <= v[k] <= CREEP_MPS[1] and distance_m[k] < LINE_AHEAD_M
            if not creeping or not np.all(letter[k - GREEN_TICKS + 1 : k + 1] == "G"):
                continue
            still = np.flatnonzero(v[k - TRAIL_TICKS : k] < STANDING_MPS)
            if len(still) < STOOD_TICKS or s[k] - s[k - TRAIL_TICKS + still[-1]] > FROM_STAND_M:
                continue
            next_moves_m.append(float(s[k + NEXT_TICKS] - s[k]))
    if stand_line_m:
        d = np.array(stand_line_m)
        print(
            f"stands at a red: {len(d)}; front to the line median {np.median(d):.2f} m, "
            f"{int((d < 4.0).sum())} under 4 m"
        )
    moves = np.array(next_moves_m)
    stops = int((moves < STOPS_MOVE_M).sum())
    print(f"creeps off a stand under a green: {len(moves)}; stopped again within 2 s: {stops}")


if __name__ == "__main__":
    main()
