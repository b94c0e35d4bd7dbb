"""Why the expert stands under a green: over the `train` episodes of one network in a data
folder, the ticks where it stands with a signal of its route green, and the share of them with
a pedestrian or a vehicle just ahead, and of those with a pedestrian, the share where every
pedestrian there stands (waiting at the kerb, not walking); of the rest, the share where the ego
stands past its next signal's stop line, inside the junction (a turn yielding to oncoming
traffic), and where it is past every junction of its route (docs/training_stages.md, "what holds the
drivers at the green").

    .venv/bin/python benchmarks/waits_at_green.py DATA NET
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from cosim.policy.agents.idm import WALKING_MPS  # slower, the expert takes a person as standing
from cosim.world.episode_io import load_episode
from cosim.world.state import ActorKind

STANDING_MPS = 0.05
AHEAD_M = 14.0  # the stop line, the crosswalk beyond it and its kerbs
PEDESTRIAN_SIDE_M = 8.0  # a crosswalk's width either side of the ego's axis
VEHICLE_SIDE_M = 2.0  # a car in the ego's lane
LINE_PASSED_M = 3.0  # a stop line passed by less than this is still the ego's next (its junction)


def main() -> None:
    folder, net = Path(sys.argv[1]), sys.argv[2]
    lines = (folder / "index.jsonl").read_text().splitlines()
    rows = [json.loads(line) for line in lines if line.strip()]
    standing = with_pedestrian = with_vehicle = only_standing_pedestrians = 0
    inside_junction = past_route_junctions = 0
    for row in rows:
        if row["split"] != "train" or row["net"] != net:
            continue
        log = load_episode(folder / row["file"])
        signals = [link for _, link in log.route.links if link.tls_id]
        s_hint = None
        for tick in log.ticks:
            green = any(tick.lights.letter(s.tls_id, s.link_index) in "gG" for s in signals)
            if tick.ego.speed_mps >= STANDING_MPS or not green:
                continue
            standing += 1
            s_m, _, _ = log.route.project(np.asarray(tick.ego.xy_m), s_hint)
            s_hint = s_m
            pedestrian_near = vehicle_near = False
            if len(tick.actors):
                rel = np.asarray(tick.actors.xy_m) - np.asarray(tick.ego.xy_m)
                c, s = np.cos(tick.ego.heading_rad), np.sin(tick.ego.heading_rad)
                ahead, side = rel @ np.array([c, s]), np.abs(rel @ np.array([-s, c]))
                kind = np.asarray(tick.actors.kind)
                near = (ahead > 0) & (ahead < AHEAD_M)
                pedestrian = near & (side < PEDESTRIAN_SIDE_M)
                pedestrian &= kind == int(ActorKind.PEDESTRIAN)
                pedestrian_near = bool(pedestrian.any())
                speeds = np.asarray(tick.actors.speed_mps)[pedestrian]
                only_standing_pedestrians += pedestrian_near and bool((speeds < WALKING_MPS).all())
                vehicle_near = bool(
                    (near & (side < VEHICLE_SIDE_M) & (kind == int(ActorKind.VEHICLE))).any()
                )
            with_pedestrian += pedestrian_near
            with_vehicle += vehicle_near
            if pedestrian_near or vehicle_near:
                continue
            lines = [line_s for line_s, _ in log.route.links if line_s > s_m - LINE_PASSED_M]
            past_route_junctions += not lines
            inside_junction += bool(lines) and lines[0] < s_m  # its centre past the line
    share = max(standing, 1)
    print(
        f"{net} in {folder}: {standing} ticks standing under a green; a pedestrian within "
        f"{AHEAD_M:g} m ahead in {with_pedestrian} ({with_pedestrian / share:.0%}), a vehicle "
        f"ahead in the lane in {with_vehicle} ({with_vehicle / share:.0%}); of the ticks with a "
        f"pedestrian, every one of them standing in {only_standing_pedestrians} "
        f"({only_standing_pedestrians / max(with_pedestrian, 1):.0%}); with neither, past the "
        f"next stop line (inside the junction) in {inside_junction} "
        f"({inside_junction / share:.0%}), past every junction of the route in "
        f"{past_route_junctions} ({past_route_junctions / share:.0%})"
    )


if __name__ == "__main__":
    main()
