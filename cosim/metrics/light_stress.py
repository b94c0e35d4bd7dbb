"""Traffic-light handling beyond violations: where the ego stops, how soon it goes on green,
and whether it stops when it need not.

- stop_line_overshoot_m: the largest distance the ego's front stood past a stop line while
  stopped (speed < FULL_STOP_MPS, 0.1 m/s) at a red or amber letter of that link (0 when it
  stopped before).
- startup_delay_s: the longest time from a light turning green (G/g) while the ego waited
  within WAIT_RANGE_M before that line, to the ego moving off (speed > 0.5 m/s).
- needless_stops_at_green: stops (speed falling below 0.1 m/s) within WAIT_RANGE_M before a
  line showing G/g, with no actor in the ego's path within LEADER_RANGE_M to explain them.
"""

from __future__ import annotations

import numpy as np

from cosim.metrics.registry import Event, MetricOutput, register
from cosim.metrics.signals import letters, route_links
from cosim.metrics.view import EpisodeView
from cosim.world.stop_rule import FULL_STOP_MPS

MOVING_MPS = 0.5
WAIT_RANGE_M = 30.0
LEADER_RANGE_M = 20.0


def _leader_ticks(view: EpisodeView) -> np.ndarray:
    near = np.zeros(view.n_ticks, dtype=bool)
    path = view.actors_in_path
    near[path.tick[path.gap_m <= LEADER_RANGE_M]] = True
    return near


@register("light_stress")
def light_stress(view: EpisodeView) -> MetricOutput:
    front = view.ego_front_s_m
    speed = view.ego_speed_mps
    stopped = speed < FULL_STOP_MPS
    leader = _leader_ticks(view)
    overshoot, delay, needless = 0.0, 0.0, 0
    events: list[Event] = []
    for line_s, link in route_links(view):
        if not link.tls_id:
            continue
        lt = np.array(letters(view, link))
        ahead = (front <= line_s + 3.0) & (front >= line_s - WAIT_RANGE_M)
        red = np.isin(lt, ["r", "u", "y"])
        green = np.isin(lt, ["G", "g"])
        past = front - line_s
        held = stopped & red & ahead
        if np.any(held):
            overshoot = max(overshoot, float(np.max(np.clip(past[held], 0.0, None))))
        waiting = stopped & ahead & (front <= line_s)
        for k in np.nonzero(green[1:] & ~green[:-1])[0] + 1:
            if not waiting[k - 1]:
                continue
            moved = np.nonzero(speed[k:] > MOVING_MPS)[0]
            d = (moved[0] if len(moved) else view.n_ticks - k) * view.tick_s
            delay = max(delay, float(d))
        starts = np.nonzero(stopped[1:] & ~stopped[:-1])[0] + 1
        for k in starts:
            if green[k] and ahead[k] and past[k] < 0 and not leader[k]:
                needless += 1
                events.append(
                    Event.make(
                        "needless_stop_at_green",
                        view.time_s[k],
                        view.ego_front_xy_m[k],
                        tls_id=link.tls_id,
                        distance_to_line_m=float(-past[k]),
                    )
                )
    return MetricOutput(
        {
            "stop_line_overshoot_m": overshoot,
            "startup_delay_s": delay,
            "needless_stops_at_green": float(needless),
        },
        events,
    )
