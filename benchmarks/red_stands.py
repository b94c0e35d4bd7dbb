"""How long a driver stands at a red light, and how each stand ends: from the run traces of
`cosim run` folders, or from the `train` episodes of a `cosim datagen` folder (the expert).

A stand is a run of ticks at under 0.05 m/s with the next signal of the route red and its stop
line less than 20 m ahead. It ends when the car moves or the light changes. A stand that ends
with the light still red is a move-off at red: up a queue, or, where the car's front then
comes within 1 m of the line before the light changes, up to the line and on. For a stand the
light ended, the time from the change to the first tick over 0.5 m/s is its drive-off delay,
and the fastest the car goes in the 10 s from the change its drive-off pace.

    .venv/bin/python benchmarks/red_stands.py OUT [OUT ...]   # OUT/runs/*/*/trace.npz
    .venv/bin/python benchmarks/red_stands.py --data DATA     # an expert data folder

docs/training_stages.md ("How long the shipped driver stands at a red") gives the figures.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from cosim.metrics.view import EpisodeView
from cosim.results.trace import TRACE_FILE, signal_ahead
from cosim.world.episode_io import load_episode
from cosim.world.state import TICK_S

STANDING_MPS = 0.05
LINE_AHEAD_M = 20.0
LINE_REACHED_M = 1.0
DRIVE_OFF_MPS = 0.5
BINS_S = [0, 5, 10, 15, 20, 30, 45, 60, 1e9]
PACE_S = 10.0  # the drive-off pace is the top speed within this long of the light's change
# (duration s, ending, drive-off delay s or None, drive-off pace m/s or None)
Stand = tuple[float, str, float | None, float | None]


def stands(speed_mps: np.ndarray, letter: np.ndarray, distance_m: np.ndarray) -> Iterator[Stand]:
    """(duration s, how it ended: "light" (the light changed), "queue" (a move-off at red
    that stays short of the line), "line" (one that reaches it) or "end" (the run ended),
    drive-off delay s after a change of the light (None: none, or no drive-off in the run),
    drive-off pace: the top speed in PACE_S from that change (None where no light ended it))
    of every stand at a red."""
    at_red = (speed_mps < STANDING_MPS) & (letter == "r") & (distance_m < LINE_AHEAD_M)
    n = 0
    for k, standing in enumerate(at_red):
        if standing:
            n += 1
            continue
        if n:
            ending = _ending(letter, distance_m, k)
            moving = np.flatnonzero(speed_mps[k:] > DRIVE_OFF_MPS)
            delay = float(moving[0]) * TICK_S if ending == "light" and len(moving) else None
            pace = None
            if ending == "light":
                pace = float(speed_mps[k : k + int(round(PACE_S / TICK_S))].max())
            yield n * TICK_S, ending, delay, pace
        n = 0
    if n:
        yield n * TICK_S, "end", None, None


def _ending(letter: np.ndarray, distance_m: np.ndarray, k: int) -> str:
    if letter[k] != "r":
        return "light"
    j = k
    while j < len(letter) and letter[j] == "r" and distance_m[j] <= distance_m[k] + 1e-6:
        if distance_m[j] < LINE_REACHED_M:
            return "line"
        j += 1
    return "queue"


def from_runs(folders: list[Path]) -> Iterator[Stand]:
    for folder in folders:
        for trace in sorted(folder.glob(f"runs/*/*/{TRACE_FILE}")):
            z = np.load(trace)
            yield from stands(z["ego_speed_mps"], z["light_letter"], z["light_distance_m"])


def from_data(folder: Path) -> Iterator[Stand]:
    """The stands of the expert's `train` episodes, with the signal ahead as a run's trace
    has it (cosim.results.trace.signal_ahead: the ego's front to the next signal's line)."""
    for line in (folder / "index.jsonl").read_text().splitlines():
        row = json.loads(line) if line.strip() else None
        if row is None or row["split"] != "train":
            continue
        view = EpisodeView(load_episode(folder / row["file"]))
        letter, distance = signal_ahead(view)
        yield from stands(view.ego_speed_mps, letter, distance)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="*", type=Path, help="`cosim run --out` folders")
    parser.add_argument("--data", type=Path, help="a `cosim datagen` folder instead")
    args = parser.parse_args()
    found = list(from_data(args.data) if args.data else from_runs(args.folders))
    if not found:
        raise SystemExit("no stand at a red light found")
    durations = np.array([stand[0] for stand in found])
    print(f"stands at a red: {len(found)}")
    print(
        f"  duration s: median {np.median(durations):.1f}, p90 "
        f"{np.percentile(durations, 90):.1f}, max {durations.max():.1f}"
    )
    counts = np.histogram(durations, bins=BINS_S)[0]
    edges = zip(BINS_S[:-1], BINS_S[1:], strict=True)
    bins = [f"{lo:g}-{hi:g}" if hi < 1e9 else f">={lo:g}" for lo, hi in edges]
    print("  per bin (s): " + ", ".join(f"{b}: {n}" for b, n in zip(bins, counts, strict=True)))
    for ending in ("light", "queue", "line", "end"):
        ended = sorted(round(d, 1) for d, e, _, _ in found if e == ending)
        shown = f", after {ended} s" if ending in ("queue", "line") and ended else ""
        print(f"  ended by {ending}: {len(ended)}{shown}")
    delays = np.array([g for _, e, g, _ in found if e == "light" and g is not None])
    if len(delays):
        print(
            f"  drive-off after the light changed, s: median {np.median(delays):.1f}, "
            f"min {delays.min():.1f}, max {delays.max():.1f} ({len(delays)} stands)"
        )
    paces = np.array([v for _, e, _, v in found if e == "light" and v is not None])
    if len(paces):
        print(
            f"  fastest in the {PACE_S:g} s after the light changed, m/s: median "
            f"{np.median(paces):.1f}, min {paces.min():.1f}, max {paces.max():.1f} "
            f"({len(paces)} stands)"
        )


if __name__ == "__main__":
    main()
