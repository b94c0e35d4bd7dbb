"""Cost per tick of log-replayed traffic against SUMO's reactive traffic, side by side.

    .venv/bin/python benchmarks/replay_cost.py [--ticks 300] [--repeats 3] [--json]

The scene is `cosim bench loop`'s (benchmarks/dense_grid.toml: a 4x4 signalized grid, 150 s of
warm-up, 140+ vehicles), driven by the idm agent. Per repeat, three runs: reactive (SUMO's
drivers, as `cosim bench loop`), reactive while recording (`--record-traffic`: SUMO also writes
the FCD log), and the replay of that recording (`traffic = { replay = ... }`). Each gives the
median per tick of each loop stage and of their sum; the log's one-off read is timed apart.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from cosim.loop.closed_loop import ClosedLoop
from cosim.loop.simulation import Episode
from cosim.paths import DENSE_GRID_SCENE
from cosim.policy.agents import AgentSpec, make_policy
from cosim.scenario.config import TrafficConfig
from cosim.scenario.variations import Variation, load_scenarios
from cosim.sumo.replay import load_replay
from cosim.world.state import TICK_S

STAGES = ("sumo_step", "snapshot", "agent", "controller")


def _drive(variation: Variation, out: Path, record: Path | None = None) -> Episode:
    return ClosedLoop(
        variation, make_policy(AgentSpec("idm")), out, record_traffic_path=record
    ).run()


def _per_tick_ms(episode: Episode) -> dict[str, float]:
    st = episode.stage_times
    n = min(len(getattr(st, s)) for s in STAGES)
    per_stage = {s: np.asarray(getattr(st, s)[:n]) * 1e3 for s in STAGES}
    total = sum(per_stage.values())
    out = {s: round(float(np.median(v)), 4) for s, v in per_stage.items()}
    out["loop_total"] = round(float(np.median(total)), 4)
    out["actors_median"] = int(statistics.median(len(t.actors) for t in episode.log.ticks))
    return out


def bench_replay(ticks: int, repeats: int) -> dict:
    base = load_scenarios(DENSE_GRID_SCENE)[0]
    base = replace(base, scenario=replace(base.scenario, duration_s=ticks * TICK_S))
    runs: dict[str, list[dict[str, float]]] = {"reactive": [], "recording": [], "replay": []}
    load_s, log_mb = [], 0.0
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(repeats):
            root = Path(tmp) / str(r)
            runs["reactive"].append(_per_tick_ms(_drive(base, root / "reactive")))
            log = root / "recording" / "traffic.fcd.xml"
            runs["recording"].append(_per_tick_ms(_drive(base, log.parent, record=log)))
            t0 = time.perf_counter()
            load_replay(log)
            load_s.append(time.perf_counter() - t0)
            log_mb = log.stat().st_size / 1e6
            replayed = replace(
                base,
                scenario=replace(base.scenario, traffic=TrafficConfig(replay=str(log))),
            )
            runs["replay"].append(_per_tick_ms(_drive(replayed, root / "replay")))
    summary = {
        kind: {k: round(statistics.median(m[k] for m in ms), 4) for k in ms[0]}
        for kind, ms in runs.items()
    }
    return {
        "bench": "replay_cost",
        "ticks": ticks,
        "repeats": repeats,
        "median_ms_per_tick": summary,
        "replay_over_reactive": round(
            summary["replay"]["loop_total"] / summary["reactive"]["loop_total"], 3
        ),
        "log_read_s": round(statistics.median(load_s), 3),
        "log_mb": round(log_mb, 1),
        "runs": runs,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ticks", type=int, default=300)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", action="store_true", help="end with one JSON line")
    args = parser.parse_args()
    result = bench_replay(args.ticks, args.repeats)
    for kind, stages in result["median_ms_per_tick"].items():
        print(f"{kind:>10}: " + ", ".join(f"{k} {v}" for k, v in stages.items()))
    print(f"replay / reactive loop time per tick: {result['replay_over_reactive']}")
    print(f"log: {result['log_mb']} MB, read once in {result['log_read_s']} s")
    if args.json:
        print(json.dumps(result, sort_keys=True))


if __name__ == "__main__":
    main()
