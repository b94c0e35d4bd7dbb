"""How closely `idm` keeps to its route path, and whether it stays on the road, on every route
of some scenario files, driven alone (no traffic; every signal green): the harness's own
tracker and bicycle model at the closed-loop tick, without SUMO. Per route: the largest
lateral deviation from the route path, the largest distance of the car's box outside the
drivable area, the time to the route's end, and how far a car placed on the route path is
off the road (the drivable area's own share). Routes from `cosim generate` on real nets:

    cosim generate sumo://tools/game/DRT/osm.net.xml --count 25 --seed 5 --through any \\
        --no-expert-check --prefix drt --out tracking/drt.toml    (and so on per net)
    python benchmarks/route_tracking.py tracking/*.toml
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from controllers import bicycle
from controllers.tracker import TrajectoryTracker
from controllers.vehicle import VehicleParams, VehicleState
from cosim.metrics.offroad import route_box_outside_m
from cosim.policy.agents.idm import IdmAgent
from cosim.policy.api import Observation, ScenarioContext
from cosim.scenario.variations import load_scenarios
from cosim.world.geometry import box_corners
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route
from cosim.world.state import TICK_S, Actors, EgoState, LightStates, Snapshot, SumoEgoView

MAX_TICKS = 3000
END_MARGIN_M = 3.0


def drive(roadmap: RoadMap, edges: list[str], depart_pos_m: float, depart_speed_mps: float):
    """(largest |lateral| m, largest distance off the road m, time to the end s, largest
    distance off the road of a car on the path m) of one route."""
    route = resolve_route(roadmap, edges=edges)
    agent = IdmAgent()
    agent.reset(ScenarioContext("tracking", roadmap, route, 0))
    lights = LightStates({lk.tls_id: "G" * 512 for _, lk in route.links if lk.tls_id})
    vehicle = VehicleParams()
    tracker = TrajectoryTracker(vehicle, TICK_S)
    xy = route.point_at(depart_pos_m)
    state = VehicleState(float(xy[0]), float(xy[1]), route.heading_at(depart_pos_m),
                         depart_speed_mps, 0.0, 0.0)  # fmt: skip
    worst_lat_m = worst_out_m = 0.0
    s_hint = depart_pos_m
    for tick in range(MAX_TICKS):
        ego = EgoState(np.array([state.x_m, state.y_m]), state.heading_rad, state.speed_mps,
                       state.accel_mps2, state.steer_rad)  # fmt: skip
        s, lateral, _ = route.project(ego.xy_m, s_hint=s_hint)
        s_hint = s
        if s + 0.5 * vehicle.length_m >= route.length_m - END_MARGIN_M:
            break
        size = (np.array([vehicle.length_m]), np.array([vehicle.width_m]))
        corners = box_corners(ego.xy_m[None], np.array([state.heading_rad]), *size)[0]
        if not roadmap.is_drivable_xy(corners).all():
            worst_out_m = max(worst_out_m, roadmap.distance_outside_drivable_m(corners))
        worst_lat_m = max(worst_lat_m, abs(lateral))
        snap = Snapshot(tick * TICK_S, tick, Actors.empty(), lights,
                        SumoEgoView(True, ego.xy_m, "", state.speed_mps))  # fmt: skip
        traj = agent.act(Observation(snap, ego, None))
        command = tracker.command(state, traj.xy_m, traj.heading_rad, traj.speed_mps, traj.dt_s)
        state = bicycle.step(state, command, vehicle, TICK_S)
    return (
        worst_lat_m,
        worst_out_m,
        tick * TICK_S,
        route_box_outside_m(roadmap, route, vehicle.length_m, vehicle.width_m),
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("scenarios", type=Path, nargs="+")
    args = parser.parse_args()
    rows = {}
    for path in args.scenarios:
        for v in load_scenarios(path):
            ego = v.scenario.ego
            rows[v.name] = drive(RoadMap.load(v.net_path), list(ego.edges), ego.depart_pos_m,
                                 ego.depart_speed_mps)  # fmt: skip
    lat = np.array([r[0] for r in rows.values()])
    out = np.array([r[1] for r in rows.values()])
    worst = sorted(rows.items(), key=lambda kv: -kv[1][1])[:5]
    print(json.dumps({
        "routes": len(rows),
        "lateral_max_m": {"p50": round(float(np.median(lat)), 3),
                          "p90": round(float(np.percentile(lat, 90)), 3),
                          "max": round(float(lat.max()), 3)},
        "off_road_over_0.1_m": int((out > 0.1).sum()),
        "drive_time_s": round(float(sum(r[2] for r in rows.values())), 1),
        "path_off_road_max_m": round(max(r[3] for r in rows.values()), 3),
        "most_off_road": {k: [round(x, 3) for x in r] for k, r in worst if r[1] > 0.0},
    }, indent=1))  # fmt: skip


if __name__ == "__main__":
    main()
