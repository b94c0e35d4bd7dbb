"""How a training run's closed-loop behaviour moves from checkpoint to checkpoint: every weights
file `cosim train --keep-checkpoints` kept (and the run's model.pt) drives the same variations
of a scenario file, one `cosim run` each into OUT/<weights name>; then, per weights, the
outcomes of each family and the expectations met (docs/training_stages.md, "One recipe, one
data folder, two runs"). A weights file whose OUT folder already holds results.json is not run
again, and one killed part-way resumes its `cosim run` (`--resume`), so a killed sweep
continues where it stopped. `--ema` drives the moving averages a run with `--ema-decay` kept
(RUN/checkpoints/ema/) instead, into OUT/ema/<weights name>.

    .venv/bin/python benchmarks/checkpoint_sweep.py RUN SCENARIOS --out OUT \
        [--only PATTERN ...] [--every K] [--workers N] [--ema]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from collections import Counter
from pathlib import Path

from agent.train import CHECKPOINTS_DIR
from agent.weight_ema import EMA_DIR
from cosim.cli.arg_types import MAX_WORKERS, int_in
from cosim.results.results_file import RESULTS_FILE, load_results


def weights_of(run: Path, every: int, ema: bool = False) -> list[Path]:
    """The run's kept checkpoints (their moving averages with `ema`) whose step is a multiple
    of `every`, by step, then model.pt."""
    folder = run / CHECKPOINTS_DIR / EMA_DIR if ema else run / CHECKPOINTS_DIR
    kept = sorted(folder.glob("step_*.pt"))
    chosen = [w for w in kept if int(w.stem.removeprefix("step_")) % every == 0]
    final = run / "model.pt"
    return [*chosen, final] if final.is_file() else chosen


def tally(results_file: Path) -> tuple[int, int, dict[str, Counter]]:
    """(expectations met, variations, family -> outcome counts) of one `cosim run`."""
    results = load_results(results_file)["results"]
    families: dict[str, Counter] = {}
    for r in results:
        families.setdefault(r["family"], Counter())[r["outcome"]] += 1
    met = sum(bool(r["expectations_met"]) for r in results)
    return met, len(results), families


def drive(weights: Path, scenarios: Path, out: Path, only: list[str], workers: int) -> None:
    command = [sys.executable, "-m", "cosim.cli", "run", str(scenarios)]
    command += [arg for pattern in only for arg in ("--only", pattern)]
    command += ["--agent", f"chauffeurnet:{weights}", "--workers", str(workers)]
    command += ["--out", str(out), "--no-report", "--resume"]  # a killed run's records stay
    # `cosim run` exits 1 where expectations fail: that is a figure here, not an error.
    done = subprocess.run(command, capture_output=True, text=True)
    if not (out / RESULTS_FILE).is_file():
        sys.exit(f"{weights}: `cosim run` wrote no results (exit {done.returncode}):\n"
                 f"{done.stderr[-2000:]}")  # fmt: skip


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run", type=Path, help="a `cosim train --keep-checkpoints` folder")
    p.add_argument("scenarios", type=Path, help="a scenario file")
    p.add_argument("--out", type=Path, required=True, help="one `cosim run` folder per weights")
    p.add_argument("--only", action="append", default=[], help="as `cosim run --only`")
    p.add_argument(
        "--every", type=int_in(1, 10**9), default=1, help="only checkpoints at multiples of K steps"
    )
    p.add_argument("--workers", type=int_in(1, MAX_WORKERS), default=2)
    p.add_argument(
        "--ema", action="store_true", help=f"the moving averages in {CHECKPOINTS_DIR}/{EMA_DIR}/"
    )
    args = p.parse_args()
    weights = weights_of(args.run, args.every, args.ema)
    kept = f"{CHECKPOINTS_DIR}/{EMA_DIR}" if args.ema else CHECKPOINTS_DIR
    if not weights:
        sys.exit(f"{args.run}: no {kept}/step_*.pt and no model.pt")
    for w in weights:
        out = args.out / EMA_DIR / w.stem if args.ema else args.out / w.stem
        if not (out / RESULTS_FILE).is_file():
            drive(w, args.scenarios, out, args.only, args.workers)
        met, total, families = tally(out / RESULTS_FILE)
        outcomes = "; ".join(
            f"{family} " + ", ".join(f"{n} {o}" for o, n in sorted(counts.items()))
            for family, counts in sorted(families.items())
        )
        print(f"{w.name}: {met} of {total} met; {outcomes}", flush=True)


if __name__ == "__main__":
    main()
