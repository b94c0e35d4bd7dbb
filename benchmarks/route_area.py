"""Whether the drivable area holds a car on each route's path, and beside it: per route of
some scenario files, the largest distance off the area of the ego's box placed on the route
path every 0.5 m, and moved 0.3 m to either side (a tracker's error). Needs no SUMO run.

    python benchmarks/route_area.py FILE.toml [FILE.toml ...] [--json]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from controllers.vehicle import VehicleParams
from cosim.metrics.offroad import route_box_outside_m
from cosim.scenario.variations import load_scenarios
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route

SHIFTS_M = (0.0, -0.3, 0.3)
TOLERANCE_M = 0.1  # the off-road judge's


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenarios", type=Path, nargs="+")
    parser.add_argument("--json", action="store_true", help="one JSON document on stdout")
    args = parser.parse_args()
    vehicle = VehicleParams()
    rows: dict[str, list[float]] = {}
    for path in args.scenarios:
        for v in load_scenarios(path):
            roadmap = RoadMap.load(v.net_path)
            route = resolve_route(roadmap, edges=list(v.scenario.ego.edges))
            size = (vehicle.length_m, vehicle.width_m)
            rows[v.name] = [
                round(route_box_outside_m(roadmap, route, *size, d), 3) for d in SHIFTS_M
            ]
    doc = {
        "routes": len(rows),
        "shifts_m": list(SHIFTS_M),
        "over_tolerance": [sum(r[k] > TOLERANCE_M for r in rows.values()) for k in range(3)],
        "max_m": [max((r[k] for r in rows.values()), default=0.0) for k in range(3)],
        "worst": dict(sorted(rows.items(), key=lambda kv: -max(kv[1]))[:5]),
    }
    if args.json:
        print(json.dumps(doc))
        return
    print(f"{doc['routes']} routes; box off the area by more than {TOLERANCE_M} m:")
    for shift, over, worst in zip(SHIFTS_M, doc["over_tolerance"], doc["max_m"], strict=True):
        print(f"  {shift:+.1f} m from the path: {over} routes (largest {worst:.3f} m)")
    print("worst:", doc["worst"])


if __name__ == "__main__":
    main()
