"""What training draws: for each kind of tick of agent.emphasis (and passes of 0.9 m), its share
of the usable ticks of a datagen folder and its share of the draws under given emphasis
factors (docs/training.md, section 2). Every factor reweighs ticks within an episode, so
raising one lowers the others' shares; this shows by how much.

    .venv/bin/python benchmarks/draw_shares.py DATA [--every 8] [--change 3 --junction 3
        --start 20 --interaction 2 --fast 4 --passing 6]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from agent.checkpoint import load_model
from agent.dataset import EpisodeStore
from agent.emphasis import (
    EMPHASIS_DHEADING_RAD,
    EMPHASIS_DV_MPS,
    FAST_MPS,
    DrawEmphasis,
    approaching_stop_line,
    interacting,
    passing,
    route_lateral_m,
    starting_on_go,
    tick_weights,
)
from agent.policy import DEFAULT_WEIGHTS
from cosim.world.episode import EpisodeLog

FACTORS = ("change", "junction", "start", "interaction", "fast", "passing")
WIDE_PASS_M = 0.9  # what a car parked 1.2 m right of the lane centre asks for


def kinds(log: EpisodeLog, ticks: np.ndarray, n: int) -> dict[str, np.ndarray]:
    """Each kind's (len(ticks),) bool mask, as tick_weights tells them apart."""
    speed = np.array([t.ego.speed_mps for t in log.ticks])
    heading = np.unwrap(np.array([t.ego.heading_rad for t in log.ticks]))
    end = np.minimum(ticks + n, len(speed) - 1)
    dv = np.array([np.ptp(speed[a : b + 1]) for a, b in zip(ticks, end, strict=True)])
    future_mps = np.array([speed[a + 1 : b + 1].mean() for a, b in zip(ticks, end, strict=True)])
    lateral = np.abs(route_lateral_m(log))
    off_m = np.array([lateral[a : b + 1].max() for a, b in zip(ticks, end, strict=True)])
    return {
        "change": (dv > EMPHASIS_DV_MPS)
        | (np.abs(heading[end] - heading[ticks]) > EMPHASIS_DHEADING_RAD),
        "junction": approaching_stop_line(log, ticks),
        "start": starting_on_go(log, ticks, n),
        "interaction": interacting(log, ticks, n),
        "fast": future_mps >= FAST_MPS,
        "passing": passing(log, ticks, n),
        f"passing_{WIDE_PASS_M}_m": off_m > WIDE_PASS_M,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("data", type=Path)
    parser.add_argument("--every", type=int, default=8, help="every n-th train episode")
    for name in FACTORS:
        parser.add_argument(f"--{name}", type=float, default=1.0)
    args = parser.parse_args()
    emphasis = DrawEmphasis(**{name: getattr(args, name) for name in FACTORS})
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
        for kind, mask in kinds(log, ticks, n).items():
            tick_count[kind] = tick_count.get(kind, 0.0) + float(mask.sum())
            draw_share[kind] = draw_share.get(kind, 0.0) + float(probs[mask].sum())
        ticks_total += len(ticks)
        episodes += 1
    report = {"episodes": episodes, "usable_ticks": ticks_total}
    report["tick_share"] = {k: round(v / ticks_total, 4) for k, v in tick_count.items()}
    report["draw_share"] = {k: round(v / episodes, 4) for k, v in draw_share.items()}
    print(json.dumps(report))


if __name__ == "__main__":
    main()
