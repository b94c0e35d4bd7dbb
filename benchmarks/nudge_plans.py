"""What a learned driver plans around a parked car: closed loop on one `scenarios.toml`
variation with a parked actor, per tick the parked car's distance ahead, the ego's offset from
the route centre, the planned offsets at 1 s and 2 s (the model's arg-max waypoints as decoded,
and as sent after the lateral smoothing), the planned 2 s travel, and the offsets the ego
really had 1 s and 2 s later. At the end: how often the raw 2 s offset jumps by a cell or more
from one tick to the next while the parked car is still far (docs/training_stages.md).

    .venv/bin/python benchmarks/nudge_plans.py VARIATION WEIGHTS [--every N]
    e.g. nudge_parked_car_straight__pos_m-100.0__depart_speed_mps-8.0 agent/weights/default.pt
"""

from __future__ import annotations

import argparse

import numpy as np

from agent.input_probes import drive_keeping_plans
from cosim.world.state import TICK_S

FAR_AHEAD_M = 40.0  # a parked car farther ahead than this should not move the plan yet


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("variation")
    parser.add_argument("weights")
    parser.add_argument("--every", type=int, default=2, help="print every N-th tick")
    args = parser.parse_args()
    log, sent, raw = drive_keeping_plans(args.variation, args.weights)
    route = log.route
    offset = len(log.ticks) - len(sent)  # the first tick is SUMO's insertion, no plan

    def s_lat(xy: np.ndarray) -> tuple[float, float]:
        s, lat, _ = route.project(np.asarray(xy, dtype=float))
        return s, lat

    one_s, two_s = round(1.0 / TICK_S) - 1, round(2.0 / TICK_S) - 1
    print(
        "   s_m  v_mps  car_ahead_m  ego_lat  raw@1s raw@2s  sent@1s sent@2s  2s_travel"
        "  real@1s real@2s"
    )
    jumps, far_ticks, last_far = 0, 0, None
    for i in range(len(sent)):
        tick = log.ticks[i + offset]
        s, lat = s_lat(tick.ego.xy_m)
        parked = tick.actors.xy_m[tick.actors.parked]
        ahead = [s_lat(p)[0] - s for p in parked]
        ahead_m = min((a for a in ahead if a > -5.0), default=float("inf"))
        raw_1, raw_2 = s_lat(raw[i][one_s])[1], s_lat(raw[i][two_s])[1]
        if ahead_m > FAR_AHEAD_M:
            far_ticks += 1
            if last_far is not None and abs(raw_2 - last_far) >= 0.3:
                jumps += 1
            last_far = raw_2
        else:
            last_far = None
        if i % args.every or i + offset + two_s + 1 >= len(log.ticks):
            continue
        real_1 = s_lat(log.ticks[i + offset + one_s + 1].ego.xy_m)[1]
        real_2 = s_lat(log.ticks[i + offset + two_s + 1].ego.xy_m)[1]
        travel = s_lat(sent[i][two_s])[0] - s
        print(
            f"{s:6.1f} {tick.ego.speed_mps:6.1f} {ahead_m:12.1f} {lat:+8.2f} "
            f"{raw_1:+7.2f} {raw_2:+6.2f} {s_lat(sent[i][one_s])[1]:+8.2f} "
            f"{s_lat(sent[i][two_s])[1]:+7.2f} {travel:10.1f} {real_1:+8.2f} {real_2:+7.2f}"
        )
    print(
        f"raw 2 s offset jumping by 0.3 m or more between consecutive ticks with the car more "
        f"than {FAR_AHEAD_M:.0f} m ahead: {jumps} of {max(far_ticks - 1, 0)}"
    )


if __name__ == "__main__":
    main()
