"""What a `cosim datagen --learner` folder holds: per split, the episodes, those the expert
took over early (`--intervene-m`), when the handovers came, the faulty episodes (skipped in
training) by fault, and the ticks from the handover on in the episodes kept
(docs/training.md, section 1, "The learner's own states"). With `--early`, also where each
early handover came: the ego's speed then (standing, slow, at speed), the signal ahead within
40 m, and whether the expert drove faster or slower 2 s on.

    .venv/bin/python benchmarks/handovers.py DATA [DATA ...] [--early]
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

import numpy as np

from agent.datagen import EXPERT_FAULTS
from agent.dataset import expert_faulted
from cosim.metrics.view import EpisodeView
from cosim.results.trace import signal_ahead
from cosim.world.episode_io import load_episode
from cosim.world.state import TICK_S

SIGNAL_NEAR_M = 40.0
LATER_TICKS = round(2.0 / TICK_S)
PACE_CHANGE_MPS = 0.5


def early_handover_kind(data: Path, row: dict) -> str:
    """'speed / signal letter or - / what the expert did with the speed in the next 2 s'."""
    log = load_episode(data / row["file"])
    letters, distance_m = signal_ahead(EpisodeView(log))
    tick = row["handover_tick"]
    speed_mps = log.ticks[tick].ego.speed_mps
    later_mps = log.ticks[min(tick + LATER_TICKS, len(log.ticks) - 1)].ego.speed_mps
    pace = "standing" if speed_mps < 0.3 else "slow" if speed_mps < 4.0 else "at speed"
    signal = letters[tick] if distance_m[tick] < SIGNAL_NEAR_M else "-"
    change = later_mps - speed_mps
    then = (
        "faster" if change > PACE_CHANGE_MPS else "slower" if change < -PACE_CHANGE_MPS else "same"
    )
    return f"{pace} / {signal} / {then}"


def summary(rows: list[dict]) -> dict:
    handover_s = np.array([(r["handover_tick"] or 0) * TICK_S for r in rows])
    faulty = [r for r in rows if expert_faulted(r)]  # the episodes training skips
    kept = [r for r in rows if not expert_faulted(r)]
    return {
        "episodes": len(rows),
        "intervened": sum(1 for r in rows if r.get("intervened")),
        "handover_s_quartiles": [
            round(float(q), 1) for q in np.percentile(handover_s, [25, 50, 75])
        ]
        if len(rows)
        else None,
        "faulty": len(faulty),
        "faults": dict(Counter(k for r in faulty for k in EXPERT_FAULTS if r["faults"].get(k))),
        "ticks_from_handover_kept": sum(r["ticks"] - (r["handover_tick"] or 0) for r in kept),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data", type=Path, nargs="+")
    parser.add_argument("--early", action="store_true", help="where the early handovers came")
    args = parser.parse_args()
    for data in args.data:
        rows = [json.loads(line) for line in (data / "index.jsonl").read_text().splitlines()]
        for split in ("train", "val"):
            chosen = [r for r in rows if r["split"] == split]
            line = {"data": str(data), "split": split, **summary(chosen)}
            if args.early:
                kinds = Counter(early_handover_kind(data, r) for r in chosen if r.get("intervened"))
                line["early_handovers"] = dict(kinds.most_common())
            print(json.dumps(line))


if __name__ == "__main__":
    main()
