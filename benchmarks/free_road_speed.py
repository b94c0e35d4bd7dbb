"""How close to the limit the expert drives on free road, per data folder and network: its
speed over the lane's limit at every tick with no signal's or stop sign's line near on its
route and no vehicle close ahead in its path (agent.emphasis' junction and interaction kinds),
on lanes whose limit is 50 km/h, over every third `train` episode (docs/training.md,
`data/expert_v10`).

    .venv/bin/python benchmarks/free_road_speed.py DATA [DATA ...]
"""

from __future__ import annotations

import json
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

from agent.emphasis import approaching_stop_line, future_off_centre_m, interacting
from cosim.world.episode import EpisodeLog
from cosim.world.episode_io import load_episode

LIMIT_MPS = 13.89  # 50 km/h
NEAR_LIMIT = 0.9
HORIZON_TICKS = 10
EVERY_NTH_EPISODE = 3


def free_road_ratios(log: EpisodeLog, limit_mps: float) -> list[float]:
    """Speed over limit at the free-road ticks of the log that are on a lane of that limit."""
    ticks = np.arange(max(len(log.ticks) - HORIZON_TICKS, 0))
    if not len(ticks):
        return []
    off_centre_m = future_off_centre_m(log, ticks, HORIZON_TICKS)
    free = ~approaching_stop_line(log, ticks) & ~interacting(log, ticks, off_centre_m)
    out = []
    s_hint = None
    for tick in ticks[free]:
        ego = log.ticks[tick].ego
        s_m, _, _ = log.route.project(np.asarray(ego.xy_m), s_hint=s_hint)
        s_hint = s_m
        if abs(log.route.speed_limit_at(s_m) - limit_mps) < 0.05:
            out.append(ego.speed_mps / limit_mps)
    return out


def main() -> None:
    for folder in map(Path, sys.argv[1:]):
        lines = (folder / "index.jsonl").read_text().splitlines()
        rows = [json.loads(line) for line in lines if line.strip()]
        ratios: dict[str, list[float]] = defaultdict(list)
        for row in [r for r in rows if r["split"] == "train"][::EVERY_NTH_EPISODE]:
            log = load_episode(folder / row["file"])
            ratios[row["net"]] += free_road_ratios(log, LIMIT_MPS)
        for net, values in sorted(ratios.items()):
            if not values:
                continue
            r = np.array(values)
            print(
                f"{folder} {net}: {len(r)} free-road ticks at 50 km/h; speed / limit median "
                f"{np.median(r):.2f}, share at {NEAR_LIMIT} or more {np.mean(r >= NEAR_LIMIT):.2f}"
            )


if __name__ == "__main__":
    main()
