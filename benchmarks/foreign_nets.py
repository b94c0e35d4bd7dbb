"""Closed-loop runs on real city extracts that ship with SUMO (networks this project did not write).

Picks, per network, routes that pass at least one traffic-light link, writes a scenario file for
them under OUT and runs `cosim run` on it with the given agents:

    python benchmarks/foreign_nets.py --out out/foreign --agents idm,constant-velocity
"""

from __future__ import annotations

import argparse
import random
import subprocess
import sys
from pathlib import Path

from cosim.roadmap import RoadMap
from cosim.route import RouteError, resolve_route
from cosim.sumo_home import sumo_home

NETS = ("tools/game/fkk_in/ingolstadt.net.xml.gz", "tools/game/cross/cross.net.xml",
        "tools/game/grid6/grid6.net.xml", "tools/game/A10KW/osm.net.xml")  # fmt: skip


def signal_routes(roadmap: RoadMap, n: int, rng: random.Random) -> list[list[str]]:
    edges = sorted(e for e, lanes in roadmap.edge_lanes.items()
                   if any(roadmap.lanes[lane].allows_vehicles for lane in lanes))  # fmt: skip
    routes: list[list[str]] = []
    for _ in range(3000):
        if len(routes) == n:
            break
        path = roadmap.shortest_edge_path(rng.choice(edges), rng.choice(edges))
        if len(path) < 3 or path in routes:
            continue
        try:
            route = resolve_route(roadmap, edges=path)
        except RouteError:
            continue
        # SUMO's turnarounds are tighter than a car can turn: no route uses one.
        if any(link.direction == "t" for _, link in route.links):
            continue
        if route.length_m > 150 and any(link.tls_id for _, link in route.links):
            routes.append(path)
    return routes


def write_suite(out: Path, per_net: int, seed: int) -> Path:
    rng = random.Random(seed)
    lines = ["[defaults]", "duration_s = 60.0", f"seed = {seed}", "warmup_s = 30.0", ""]
    for rel in NETS:
        net = sumo_home() / rel
        if not net.is_file():
            continue
        roadmap = RoadMap.load(net)
        name = net.name.split(".")[0]
        for i, path in enumerate(signal_routes(roadmap, per_net, rng)):
            edges = ", ".join(f'"{e}"' for e in path)
            # Start well into the first edge: SUMO inserts its own traffic at edge starts.
            first = roadmap.lanes[roadmap.edge_lanes[path[0]][-1]].length_m
            depart = round(min(40.0, 0.5 * first), 1)
            lines += ["[[scenario]]", f'name = "{name}_{i:02d}"', f'net = "{net}"',
                      f"ego = {{ edges = [{edges}], depart_pos_m = {depart},"
                      " depart_speed_mps = 5.0 }",
                      "traffic = { random = { period_s = 3.0, seed = 1, end_s = 400.0 } }",
                      ""]  # fmt: skip
    out.mkdir(parents=True, exist_ok=True)
    path = out / "foreign_nets.toml"
    path.write_text("\n".join(lines))
    return path


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=Path("out/foreign"))
    parser.add_argument("--agents", default="idm,constant-velocity")
    parser.add_argument("--per-net", type=int, default=5)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    suite = write_suite(args.out, args.per_net, args.seed)
    cmd = [sys.executable, "-m", "cosim.cli", "run", str(suite), "--agent", args.agents,
           "--out", str(args.out / "run"), "--workers", str(args.workers)]  # fmt: skip
    return subprocess.run(cmd, check=False).returncode


if __name__ == "__main__":
    sys.exit(main())
