"""How a driver ran the red lights it ran: every `red_light` event in the records of `cosim run`
folders, read against the run's trace and put in one of three kinds:

- "stand": the car stood (under 0.05 m/s) during the red it crossed on, or stood at the line
  when the light left green, and then moved over the line at red (a creep or a move-off);
- "amber": the light turned amber within 60 m of the line while the car drove towards it, and
  the car did not stand (with or without room to stop at 2 m/s^2, both reported);
- "far": the red (or its amber) began more than 60 m before the line, and the car drove
  through it without a stand: a light not heeded at all.

    .venv/bin/python benchmarks/red_runs.py OUT [OUT ...]   # OUT/records/*/*.json and traces

docs/training_stages.md ("SUMO's expert mixed in, and amber onsets") gives the figures.
"""

from __future__ import annotations

import json
import sys
from collections import Counter
from pathlib import Path

import numpy as np

from cosim.results.trace import TRACE_FILE, load_trace
from cosim.world.state import TICK_S

STANDING_MPS = 0.05
AMBER_NEAR_M = 60.0
ROOM_DECEL_MPS2 = 2.0
RED, AMBER = "rR", "yY"


def room_to_stop(speed_mps: float, distance_m: float) -> bool:
    """Whether a car at this speed can stop within this distance at ROOM_DECEL_MPS2."""
    return speed_mps**2 / (2 * ROOM_DECEL_MPS2) <= distance_m


def classify(
    time_s: np.ndarray,
    letters: np.ndarray,
    distance_m: np.ndarray,
    speed_mps: np.ndarray,
    crossed_at_s: float,
) -> tuple[str, str]:
    """(kind, details) of the red run whose front crossed the line at crossed_at_s, from a
    trace's per-tick time, next signal's letter, distance to its line and speed."""
    crossing = int(np.searchsorted(time_s, crossed_at_s - 1e-6))
    red_from = crossing
    while red_from > 0 and letters[red_from - 1] in RED:
        red_from -= 1
    amber_from = red_from
    while amber_from > 0 and letters[amber_from - 1] in AMBER:
        amber_from -= 1
    standing = speed_mps[amber_from : crossing + 1] < STANDING_MPS
    onset = amber_from  # where the light left green: the amber's first tick, or the red's
    d_m, v_mps = float(distance_m[onset]), float(speed_mps[onset])
    at = f"{letters[onset]} from {d_m:.0f} m ahead at {v_mps:.1f} m/s"
    if standing.any():
        return "stand", f"{at}; stood {standing.sum() * TICK_S:.1f} s"
    if amber_from < red_from and d_m <= AMBER_NEAR_M:
        return "amber", f"{at}; {'room' if room_to_stop(v_mps, d_m) else 'no room'} to stop"
    return "far", at


def main() -> None:
    kinds: Counter[str] = Counter()
    routes: set[str] = set()
    for folder in map(Path, sys.argv[1:]):
        for path in sorted(folder.glob("records/*/*.json")):
            record = json.loads(path.read_text())["record"]
            events = [e for e in record.get("events", []) if e["kind"] == "red_light"]
            if not events:
                continue
            routes.add(path.stem)
            trace = load_trace(folder / "runs" / path.parent.name / path.stem / TRACE_FILE)
            for event in events:
                kind, details = classify(
                    trace.time_s,
                    trace.light_letter,
                    trace.light_distance_m,
                    trace.ego_speed_mps,
                    event["time_s"],
                )
                kinds[kind] += 1
                speed = event["details"]["ego_speed_mps"]
                print(f"{path.stem}: {kind} (across at {speed:.1f} m/s; {details})")
    counts = ", ".join(f"{k} {kinds[k]}" for k in ("stand", "amber", "far"))
    print(f"{sum(kinds.values())} red lights run on {len(routes)} routes: {counts}")


if __name__ == "__main__":
    main()
