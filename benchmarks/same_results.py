"""Are two `cosim run` outputs the same apart from timing? Exit 0 if so, 1 with the differences.

    python benchmarks/same_results.py A B

Compares A/results.json with B/results.json with every timing field (`wall_time_s`) dropped,
byte for byte as JSON, and every run's trace (runs/AGENT/NAME/trace.npz) array by array. Used
to show that a change of the harness's code leaves its results unchanged, e.g. before and after:
    cosim run scenarios.toml --agent idm --workers 1 --out A
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from cosim.results.results_file import RESULTS_FILE, strip_timing


def _canonical_results(out: Path) -> str:
    doc = json.loads((out / RESULTS_FILE).read_text())
    return json.dumps(strip_timing(doc), indent=1, sort_keys=True)


def _traces(out: Path) -> dict[str, Path]:
    return {str(p.relative_to(out)): p for p in sorted((out / "runs").glob("*/*/trace.npz"))}


def _same_trace(a: Path, b: Path) -> bool:
    with np.load(a, allow_pickle=False) as x, np.load(b, allow_pickle=False) as y:
        if sorted(x.files) != sorted(y.files):
            return False
        return all(_same_array(x[k], y[k]) for k in x.files)


def _same_array(a: np.ndarray, b: np.ndarray) -> bool:
    if a.dtype != b.dtype or a.shape != b.shape:
        return False
    if np.issubdtype(a.dtype, np.floating):  # NaN marks "none" (no leader, no light)
        return np.array_equal(a, b, equal_nan=True)
    return np.array_equal(a, b)


def differences(a: Path, b: Path) -> list[str]:
    found = []
    left, right = _canonical_results(a), _canonical_results(b)
    if left != right:
        lines = zip(left.splitlines(), right.splitlines(), strict=False)
        first = next((i for i, (p, q) in enumerate(lines) if p != q), None)
        found.append(f"{RESULTS_FILE} differs (first at canonical line {first})")
    ta, tb = _traces(a), _traces(b)
    if set(ta) != set(tb):
        found.append(f"trace files differ: {sorted(set(ta) ^ set(tb))[:5]}")
    found += [
        f"{name} differs"
        for name in sorted(set(ta) & set(tb))
        if not _same_trace(ta[name], tb[name])
    ]
    return found


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a", type=Path)
    parser.add_argument("b", type=Path)
    args = parser.parse_args()
    found = differences(args.a, args.b)
    n_runs = len(json.loads((args.a / RESULTS_FILE).read_text())["results"])
    if found:
        print("\n".join(found[:20]))
        return 1
    print(f"same: {n_runs} records (timing dropped) and {len(_traces(args.a))} traces")
    return 0


if __name__ == "__main__":
    sys.exit(main())
