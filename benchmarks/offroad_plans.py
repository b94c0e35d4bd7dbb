"""Whose is an off-road tick, the plan's or the tracker's? Closed loop on one variation of a
scenario file with a learned driver; for every tick on which the ego box leaves the drivable
area by more than the judge's tolerance, and the ticks around it: the ego's offset from the
route centre and its distance outside, and where the plans sent 0.4 s and 1 s before put the
ego for that tick (their offset as sent, the distance outside of the ego box placed there, and
the model's own offset before the smoothing). A plan inside the area that the car leaves is
the tracker's fault; a plan outside it is the model's (docs/real_maps.md).

    .venv/bin/python benchmarks/offroad_plans.py VARIATION WEIGHTS [--scenarios FILE]
    e.g. a10kw_signals_1_003 agent/weights/default.pt --scenarios scenarios_real.toml
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from agent.input_probes import drive_keeping_plans
from cosim.metrics.offroad import OFF_ROAD_TOLERANCE_M, distance_outside_m
from cosim.metrics.view import EpisodeView
from cosim.world.geometry import box_corners
from cosim.world.state import TICK_S

AROUND_TICKS = 5  # ticks printed before and after each off-road stretch


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("variation")
    parser.add_argument("weights")
    parser.add_argument("--scenarios", type=Path, default=Path("scenarios.toml"))
    args = parser.parse_args()
    log, sent, raw = drive_keeping_plans(args.variation, args.weights, args.scenarios)
    view = EpisodeView(log)
    outside = distance_outside_m(view)
    offset = len(log.ticks) - len(sent)  # the first tick is SUMO's insertion, no plan
    dims, roadmap, route = log.ego_dims, log.roadmap, log.route

    def lateral(xy: np.ndarray) -> float:
        return float(route.project(np.asarray(xy, dtype=float))[1])

    def plan_outside_m(plan: np.ndarray, start_xy: np.ndarray, k: int) -> float:
        """Distance outside of the ego box on waypoint k, heading along the plan there."""
        before = plan[k - 1] if k else start_xy
        dx, dy = plan[k] - before
        heading = np.arctan2(dy, dx)
        corners = box_corners(
            plan[k : k + 1],
            np.array([heading]),
            np.array([dims.length_m]),
            np.array([dims.width_m]),
        )[0]
        return float(roadmap.distance_outside_drivable_m(corners))

    def planned_for(t: int, lag: int) -> tuple[float, float, float] | None:
        """The plan made lag ticks before tick t, at its waypoint for t: (lateral offset as
        sent, distance outside of the box there, the model's own lateral offset before the
        smoothing), None before the first plan."""
        i = t - lag - offset
        if i < 0 or i >= len(sent):
            return None
        plan, start_xy = sent[i], np.asarray(log.ticks[t - lag].ego.xy_m)
        return (
            lateral(plan[lag - 1]),
            plan_outside_m(plan, start_xy, lag - 1),
            lateral(raw[i][lag - 1]),
        )

    off = np.flatnonzero(outside > OFF_ROAD_TOLERANCE_M)
    shown = sorted({t for o in off for t in range(o - AROUND_TICKS, o + AROUND_TICKS + 1)})
    lags = (round(0.4 / TICK_S), round(1.0 / TICK_S))
    print(
        "  time_s  v_mps  ego_lat outside_m | planned for now 0.4 s / 1 s before: sent lat,"
        " box out, model's lat"
    )
    plan_faults = tracker_faults = 0
    last = None
    for t in (t for t in shown if 0 <= t < len(log.ticks)):
        plans = [planned_for(t, lag) for lag in lags]
        if any(p is None for p in plans):
            continue
        if last is not None and t != last + 1:
            print("  ...")
        last = t
        tick = log.ticks[t]
        if outside[t] > OFF_ROAD_TOLERANCE_M:
            planned_off = any(p[1] > OFF_ROAD_TOLERANCE_M for p in plans if p is not None)
            plan_faults += planned_off
            tracker_faults += not planned_off
        columns = "  ".join(
            f"{p[0]:+6.2f} {p[1]:5.2f} {p[2]:+6.2f}" for p in plans if p is not None
        )
        print(
            f"{tick.time_s:8.1f} {tick.ego.speed_mps:6.2f} {lateral(tick.ego.xy_m):+8.2f} "
            f"{outside[t]:9.2f} | {columns}"
        )
    print(
        f"off-road ticks: {len(off)}; planned off the area as well (by a plan 0.4 s or 1 s "
        f"before): {plan_faults}; planned on the area: {tracker_faults}"
    )


if __name__ == "__main__":
    main()
