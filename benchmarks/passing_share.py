"""How rare passing is in a datagen folder: the share of usable ticks whose 2 s future leaves
the route centre by more than 0.3 / 0.6 / 0.9 m, and their share of the draws under given
emphasis factors (docs/training.md, section 2).

    .venv/bin/python benchmarks/passing_share.py DATA [--every 8] [--change 3 --junction 3
        --start 20 --interaction 2 --fast 4 --passing 1]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from agent.checkpoint import load_model
from agent.dataset import EpisodeStore
from agent.emphasis import DrawEmphasis, route_lateral_m, tick_weights
from agent.policy import DEFAULT_WEIGHTS

THRESHOLDS_M = (0.3, 0.6, 0.9)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("data", type=Path)
    parser.add_argument("--every", type=int, default=8, help="every n-th train episode")
    for name in ("change", "junction", "start", "interaction", "fast", "passing"):
        parser.add_argument(f"--{name}", type=float, default=1.0)
    args = parser.parse_args()
    emphasis = DrawEmphasis(
        args.change, args.junction, args.start, args.interaction, args.fast, args.passing
    )
    _, raster, _ = load_model(DEFAULT_WEIGHTS)
    store = EpisodeStore(args.data, "train", raster)
    n = raster.n_waypoints
    ticks_total, episodes = 0, 0
    tick_share = dict.fromkeys(THRESHOLDS_M, 0.0)
    draw_share = dict.fromkeys(THRESHOLDS_M, 0.0)
    for e in range(0, len(store), args.every):
        log, _, ticks = store.episode(e)
        if not len(ticks):
            continue
        lateral = np.abs(route_lateral_m(log))
        future_off = np.array([lateral[t : t + n + 1].max() for t in ticks])
        weights = tick_weights(log, ticks, n, emphasis)
        probs = weights / weights.sum()  # episodes are drawn uniformly, ticks by weight
        for x in THRESHOLDS_M:
            tick_share[x] += float((future_off > x).sum())
            draw_share[x] += float(probs[future_off > x].sum())
        ticks_total += len(ticks)
        episodes += 1
    ticks_off = {x: round(v / ticks_total, 4) for x, v in tick_share.items()}
    draws_off = {x: round(v / episodes, 4) for x, v in draw_share.items()}
    report = {"episodes": episodes, "usable_ticks": ticks_total}
    report |= {"ticks_off_centre_share": ticks_off, "draws_off_centre_share": draws_off}
    print(json.dumps(report))


if __name__ == "__main__":
    main()
