"""What training draws: for each kind of tick of agent.emphasis (and passes of 0.9 m), its
count and share of the usable ticks of a datagen folder and its share of the draws under given
emphasis factors (docs/training.md, section 2). Every factor reweighs ticks within an episode,
so raising one lowers the others' shares; this shows by how much.

    .venv/bin/python benchmarks/draw_shares.py DATA [--every 8] [--change 3 --junction 3
        --start 20 --interaction 2 --fast 4 --passing 6 --nudging 6]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from agent.checkpoint import load_model
from agent.dataset import EpisodeStore
from agent.emphasis import KINDS, DrawEmphasis, future_off_centre_m, tick_kinds, tick_weights
from agent.policy import DEFAULT_WEIGHTS

WIDE_PASS_M = 0.9  # what a car parked 1.2 m right of the lane centre asks for


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("data", type=Path)
    parser.add_argument("--every", type=int, default=8, help="every n-th train episode")
    for name in KINDS:
        parser.add_argument(f"--{name}", type=float, default=1.0)
    args = parser.parse_args()
    emphasis = DrawEmphasis(**{name: getattr(args, name) for name in KINDS})
    _, raster, _ = load_model(DEFAULT_WEIGHTS)
    store = EpisodeStore(args.data, "train", raster)
    n = raster.n_waypoints
    ticks_total, episodes = 0, 0
    tick_count: dict[str, float] = {}
    draw_share: dict[str, float] = {}
    for e in range(0, len(store), args.every):
        log, _, ticks = store.episode(e)
        if not len(ticks):
            continue
        weights = tick_weights(log, ticks, n, emphasis)
        probs = weights / weights.sum()  # episodes are drawn uniformly, ticks by weight
        off_centre_m = future_off_centre_m(log, ticks, n)
        masks = tick_kinds(log, ticks, n, off_centre_m=off_centre_m)
        masks[f"passing_{WIDE_PASS_M}_m"] = off_centre_m > WIDE_PASS_M
        for kind, mask in masks.items():
            tick_count[kind] = tick_count.get(kind, 0.0) + float(mask.sum())
            draw_share[kind] = draw_share.get(kind, 0.0) + float(probs[mask].sum())
        ticks_total += len(ticks)
        episodes += 1
    report = {"episodes": episodes, "usable_ticks": ticks_total}
    report["tick_count"] = {k: int(v) for k, v in tick_count.items()}
    report["tick_share"] = {k: round(v / ticks_total, 4) for k, v in tick_count.items()}
    report["draw_share"] = {k: round(v / episodes, 4) for k, v in draw_share.items()}
    print(json.dumps(report))


if __name__ == "__main__":
    main()
