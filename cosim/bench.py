"""`cosim bench loop|raster|model`: medians and spread of per-tick stage times.

Benchmarks, not tests: they print figures; with --json stdout is one JSON document and nothing
else (it pipes into jq).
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

from cosim.agents import AgentSpec, make_policy
from cosim.metrics import evaluate
from cosim.paths import BENCHMARKS_DIR
from cosim.runner import ClosedLoop, Episode
from cosim.scenario import load_scenarios
from cosim.world import EgoState, Snapshot

DENSE_SCENE = BENCHMARKS_DIR / "dense_grid.toml"  # bench loop: 150+ vehicles on a grid
# bench raster: 100+ actors inside the ego's 80 m x 80 m view at a signalized junction
CROWDED_VIEW_SCENE = BENCHMARKS_DIR / "dense_junction.toml"


def _stats_ms(samples_s: list[float]) -> dict[str, float]:
    ms = np.asarray(samples_s) * 1e3
    if len(ms) == 0:
        return {"median": 0.0, "p10": 0.0, "p90": 0.0}
    return {
        "median": round(float(np.median(ms)), 4),
        "p10": round(float(np.percentile(ms, 10)), 4),
        "p90": round(float(np.percentile(ms, 90)), 4),
    }


def record_scene(
    scene_toml: Path = DENSE_SCENE, duration_s: float | None = None
) -> tuple[Episode, list[tuple[Snapshot, EgoState]]]:
    """Drive a benchmark scene with idm; its episode and every tick's (true snapshot, ego)."""
    variation = load_scenarios(scene_toml)[0]
    if duration_s is not None:
        variation = replace(variation, scenario=replace(variation.scenario, duration_s=duration_s))
    frames: list[tuple[Snapshot, EgoState]] = []
    with tempfile.TemporaryDirectory() as tmp:
        episode = ClosedLoop(
            variation,
            make_policy(AgentSpec("idm")),
            Path(tmp),
            on_tick=lambda _t, snap, ego: frames.append((snap, ego)),
        ).run()
    return episode, frames


def bench_loop(ticks: int = 300) -> dict:
    """Closed loop on the dense grid with the idm agent: time per tick of each stage."""
    episode, frames = record_scene(DENSE_SCENE, duration_s=ticks * 0.2)
    actor_counts = [len(snap.actors) for snap, _ in frames]
    t0 = time.perf_counter()
    evaluate(episode.log)
    metrics_s = (time.perf_counter() - t0) / max(len(episode.log.ticks), 1)
    st = episode.stage_times
    stages = {
        "sumo_step": _stats_ms(st.sumo_step),
        "snapshot": _stats_ms(st.snapshot),
        "agent": _stats_ms(st.agent),
        "controller": _stats_ms(st.controller),
        "metrics": {"median": round(metrics_s * 1e3, 4)},
    }
    harness = sum(stages[k]["median"] for k in ("sumo_step", "snapshot", "controller", "metrics"))
    return {
        "bench": "loop",
        "ticks": len(episode.log.ticks),
        "actors_median": int(statistics.median(actor_counts)) if actor_counts else 0,
        "actors_max": max(actor_counts, default=0),
        "stages_ms": stages,
        "median_ms": {k: v["median"] for k, v in stages.items()},
        "harness_ms_excluding_agent": round(harness, 4),
        "realtime_factor_excluding_agent": round(200.0 / harness, 1) if harness else None,
    }


def _print_human(result: dict) -> None:
    for key, value in result.items():
        if isinstance(value, dict):
            print(f"{key}:")
            for k, v in value.items():
                print(f"  {k}: {v}")
        else:
            print(f"{key}: {value}")


def bench_command(args: argparse.Namespace) -> int:
    if args.what == "loop":
        result = bench_loop(args.ticks)
    elif args.what == "raster":
        from cosim.raster.bench import bench_raster

        result = bench_raster(CROWDED_VIEW_SCENE)
    else:
        from agent.bench import bench_model_command

        result = bench_model_command()
    if args.json:
        print(json.dumps(result, sort_keys=True))
    else:
        _print_human(result)
    return 0
