"""Background demand: route files from the scenario, and seeded random trips."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from cosim.scenario.config import RandomTrafficConfig
from cosim.sumo.home import sumo_home, sumo_tool


class DemandError(RuntimeError):
    pass


def random_trips(
    net_path: Path, config: RandomTrafficConfig, out_dir: Path, validate: bool = True
) -> Path:
    """Write seeded random trips (validated: only connected ones) and return the file.
    `validate` False skips SUMO's routing of each trip (a quick check that trips can be drawn
    on the net at all)."""
    # randomTrips runs in out_dir, so every path it is given must be absolute.
    out_dir = out_dir.resolve()
    out_dir.mkdir(parents=True, exist_ok=True)
    trips = out_dir / "random.trips.xml"
    cmd = [
        sys.executable,
        str(sumo_tool("randomTrips.py")),
        "--net-file",
        str(net_path.resolve()),
        "--output-trip-file",
        str(trips),
        "--seed",
        str(config.seed),
        "--begin",
        f"{config.begin_s}",
        "--end",
        f"{config.end_s}",
        "--period",
        f"{config.period_s}",
        "--fringe-factor",
        f"{config.fringe_factor}",
        "--min-distance",
        f"{config.min_distance_m}",
        "--prefix",
        "bg",
        *(["--validate"] if validate else []),
    ]
    env = {"SUMO_HOME": str(sumo_home()), "PATH": "/usr/bin:/bin"}
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=out_dir, check=False)
    if proc.returncode != 0 or not trips.is_file():
        tail = (proc.stderr or proc.stdout).strip().splitlines()[-5:]
        raise DemandError(f"randomTrips.py failed on {net_path}: {' | '.join(tail)}")
    return trips
