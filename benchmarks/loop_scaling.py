"""Harness cost against traffic: `cosim bench loop --actors N` for several N, one process each.

    .venv/bin/python benchmarks/loop_scaling.py [--actors 50,100,200,400,800] [--ticks 300]
        [--repeats 3] [--plot docs/harness_vs_traffic.png] [--json]

Each N runs in a fresh process, so that its peak memory (ru_maxrss) is its own. Per N: the cars
SUMO really had (median over the ticks), the share standing, the median wall time per tick of
each stage, this thread's CPU time per tick (the whole harness but the agent; robust to a busy
machine, unlike wall time), SUMO stepping the same traffic alone (no ego, no loop: SUMO's own
cost), and the growth of each against the smallest N at or above 100 ("x100"): linear growth
from 100 to 800 cars is 8x.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path
from typing import Any

STAGES = ("sumo_step", "snapshot", "agent", "controller", "metrics")


def run_one(actors: int, ticks: int) -> dict[str, Any]:
    cmd = [sys.executable, "-m", "cosim.cli", "bench", "loop", "--actors", str(actors)]
    cmd += ["--ticks", str(ticks), "--json"]
    proc = subprocess.run(cmd, capture_output=True, text=True, env=os.environ.copy(), check=False)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed: {proc.stderr.strip()[-2000:]}")
    return json.loads(proc.stdout)


def rows_of(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One flat row per N: counts, wall medians per stage, CPU figures, memory."""
    rows = []
    for r in results:
        row = {
            "actors": r["actors_requested"],
            "actors_seen": r["actors_median"],
            "halting": r["halting_fraction_median"],
            **{f"{k}_ms": r["median_ms"][k] for k in STAGES},
            "harness_ms": r["harness_ms_excluding_agent"],
            "harness_cpu_ms": r["cpu_ms"]["harness_excluding_agent"],
            "sumo_alone_cpu_ms": r["cpu_ms"]["sumo_alone_step"],
            "agent_cpu_ms": r["cpu_ms"]["agent"],
            "metrics_cpu_ms": r["cpu_ms"]["metrics"],
            "peak_memory_mb": r["peak_memory_mb"],
        }
        rows.append(row)
    return rows


def median_rows(repeats: list[list[dict[str, Any]]]) -> list[dict[str, Any]]:
    """Per N, the median of each figure over the repeats."""
    out = []
    for same_n in zip(*repeats, strict=True):
        out.append({k: round(statistics.median(r[k] for r in same_n), 4) for k in same_n[0]})
    return out


def growth(rows: list[dict[str, Any]], key: str) -> dict[int, float]:
    """key at each N over key at the reference N (the smallest N >= 100)."""
    ref = next((r for r in rows if r["actors"] >= 100), rows[0])
    base = ref[key] or float("nan")
    return {r["actors"]: round(r[key] / base, 2) for r in rows}


def markdown(rows: list[dict[str, Any]]) -> str:
    cols = [
        ("actors", "cars asked"),
        ("actors_seen", "cars in SUMO"),
        ("halting", "standing"),
        ("sumo_step_ms", "SUMO step"),
        ("snapshot_ms", "snapshot"),
        ("controller_ms", "controller"),
        ("metrics_ms", "metrics"),
        ("harness_ms", "harness (wall)"),
        ("harness_cpu_ms", "harness (CPU)"),
        ("sumo_alone_cpu_ms", "SUMO alone (CPU)"),
        ("agent_ms", "idm agent"),
        ("peak_memory_mb", "peak MB"),
    ]
    lines = ["| " + " | ".join(c for _, c in cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        lines.append("| " + " | ".join(f"{r[k]:g}" for k, _ in cols) + " |")
    return "\n".join(lines)


def plot(rows: list[dict[str, Any]], path: Path) -> None:
    import matplotlib
    import matplotlib.ticker

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = [r["actors"] for r in rows]
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    series = [
        ("harness_cpu_ms", "harness per tick, CPU (all but the agent)", "k", "-"),
        ("sumo_alone_cpu_ms", "SUMO alone per step, CPU", "tab:red", "-"),
        ("sumo_step_ms", "SUMO step (wall median)", "tab:red", ":"),
        ("snapshot_ms", "snapshot (wall median)", "tab:blue", ":"),
        ("controller_ms", "controller (wall median)", "tab:green", ":"),
        ("metrics_cpu_ms", "metrics per tick, CPU", "tab:purple", "-"),
        ("agent_cpu_ms", "idm agent, CPU (not harness)", "tab:gray", "--"),
    ]
    for key, label, color, style in series:
        ax.plot(n, [r[key] for r in rows], style, marker="o", color=color, label=label)
    ref = next((r for r in rows if r["actors"] >= 100), rows[0])
    ax.plot(n, [ref["harness_cpu_ms"] * k / ref["actors"] for k in n], color="0.7", lw=4,
            alpha=0.4, label="linear from the harness at 100")  # fmt: skip
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xticks(n, [str(k) for k in n])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("background cars on the 4x4 signalized grid")
    ax.set_ylabel("ms per 0.2 s tick")
    ax.set_title("cosim bench loop --actors N (shared 2-core machine)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7.5)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--actors", default="50,100,200,400,800", help="comma-separated N")
    parser.add_argument("--ticks", type=int, default=300)
    parser.add_argument("--repeats", type=int, default=1, help="runs per N (medians are shown)")
    parser.add_argument("--plot", type=Path, default=None, help="write the curve as a PNG here")
    parser.add_argument("--json", action="store_true", help="print one JSON document only")
    args = parser.parse_args()
    try:
        counts = sorted({int(x) for x in args.actors.split(",") if x.strip()})
    except ValueError:
        parser.error(f"--actors: expected comma-separated integers, got {args.actors!r}")
    if not counts or args.ticks < 1 or args.repeats < 1:
        parser.error("--actors needs at least one N, --ticks and --repeats at least 1")
    # Repeats go round all N in turn, so that a drift of the machine's speed hits every N.
    repeats = [rows_of([run_one(n, args.ticks) for n in counts]) for _ in range(args.repeats)]
    rows = median_rows(repeats)
    summary = {
        "ticks": args.ticks,
        "repeats": args.repeats,
        "rows": rows,
        "harness_cpu_growth_each_repeat": [growth(r, "harness_cpu_ms") for r in repeats],
        "growth": {
            key: growth(rows, key)
            for key in ("harness_cpu_ms", "sumo_alone_cpu_ms", "harness_ms", "peak_memory_mb")
            + tuple(f"{k}_ms" for k in STAGES)
        },
    }
    if args.plot is not None:
        plot(rows, args.plot)
    if args.json:
        print(json.dumps(summary, sort_keys=True))
        return 0
    print(markdown(rows))
    for key, ratios in summary["growth"].items():
        print(f"{key:18s} x100: " + ", ".join(f"{n}: {v:g}" for n, v in ratios.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
