"""What a `cosim datagen --learner` folder holds: per split, the episodes, those the expert
took over early (`--intervene-m`), when the handovers came, the faulty episodes (skipped in
training) by fault, and the ticks from the handover on in the episodes kept
(docs/training.md, section 1, "The learner's own states").

    .venv/bin/python benchmarks/handovers.py DATA [DATA ...]
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

import numpy as np

from agent.datagen import EXPERT_FAULTS
from cosim.world.state import TICK_S


def summary(rows: list[dict]) -> dict:
    handover_s = np.array([(r["handover_tick"] or 0) * TICK_S for r in rows])
    faulty = [r for r in rows if any(r["faults"].get(k) for k in EXPERT_FAULTS)]
    kept = [r for r in rows if r not in faulty]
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
    args = parser.parse_args()
    for data in args.data:
        rows = [json.loads(line) for line in (data / "index.jsonl").read_text().splitlines()]
        for split in ("train", "val"):
            chosen = [r for r in rows if r["split"] == split]
            print(json.dumps({"data": str(data), "split": split, **summary(chosen)}))


if __name__ == "__main__":
    main()
