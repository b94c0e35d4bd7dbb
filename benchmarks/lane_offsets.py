"""Where a run's ego drove across its route: the signed offset of the ego's centre from the
route's centre line (left positive), with time and speed, read from the runs' `trace.npz`
files (`cosim run` writes one per variation under OUT/runs/AGENT/NAME/). For a driver that
moves over where nothing is in its lane, or stays over after a pass:

    python benchmarks/lane_offsets.py OUT/runs/*/lane_follow_straight__*/trace.npz --every 2
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from cosim.results.trace import load_trace
from cosim.world.geometry import project_to_polyline


def lane_offsets_m(route_xy_m: np.ndarray, ego_xy_m: np.ndarray) -> np.ndarray:
    """Signed lateral offset (m, left positive) of each ego position from the route line."""
    s_m = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(route_xy_m, axis=0), axis=1))])
    return np.array([project_to_polyline(route_xy_m, s_m, xy)[1] for xy in ego_xy_m])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("traces", nargs="+", type=Path, help="trace.npz files of `cosim run`")
    parser.add_argument("--every", type=float, default=2.0, help="seconds between rows")
    args = parser.parse_args()
    for path in args.traces:
        trace = load_trace(path)
        offsets = lane_offsets_m(trace.route_xy_m, trace.ego_xy_m)
        step = max(1, int(round(args.every / float(np.median(np.diff(trace.time_s))))))
        print(f"{path.parent.name}: largest |offset| {np.abs(offsets).max():.2f} m")
        for i in range(0, len(offsets), step):
            print(
                f"  {trace.time_s[i]:6.1f} s  {trace.ego_speed_mps[i]:5.2f} m/s  "
                f"{offsets[i]:+.2f} m"
            )


if __name__ == "__main__":
    main()
