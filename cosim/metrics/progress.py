"""Progress along the route and route completion.

progress_m: how far the ego centre got along the route beyond where it started
(max over ticks of its route s, minus its s at tick 0). route_completion: progress_m over the
route length left at tick 0, in [0, 1]. The route is complete once the ego front comes within
COMPLETION_MARGIN_M of the route's end, or would within the next tick at its current speed
(SUMO removes an expert-driven ego as soon as it reaches the end, so the last logged tick of a
finished route can be up to one tick's travel short of it).
"""

from __future__ import annotations

import numpy as np

from cosim.metrics.registry import Event, MetricOutput, register
from cosim.metrics.view import EpisodeView

# Wider than the loop's END_EPISODE_MARGIN_M (cosim.loop.simulation): every episode the loop ends
# at the route's end is judged complete, and so is an expert ego SUMO removed a little early.
COMPLETION_MARGIN_M = 2.0


def completion_tick(view: EpisodeView) -> int | None:
    """First tick at which the route counts as complete, or None."""
    reach = view.ego_front_s_m + view.ego_speed_mps * view.tick_s
    done = reach >= view.log.route.length_m - COMPLETION_MARGIN_M
    return int(np.argmax(done)) if done.any() else None


@register("progress")
def progress(view: EpisodeView) -> MetricOutput:
    if view.n_ticks == 0:
        return MetricOutput(
            {
                "progress_m": 0.0,
                "route_completion": 0.0,
                "route_complete": 0.0,
                "completion_time_s": None,
            }
        )
    s = view.ego_s_m
    start = float(s[0])
    made = max(float(s.max()) - start, 0.0)
    left = view.log.route.length_m - start
    k = completion_tick(view)
    if k is not None:
        completion = 1.0
    else:
        completion = float(np.clip(made / left, 0.0, 1.0)) if left > 0.0 else 0.0
    events = []
    if k is not None:
        events.append(Event.make("route_complete", view.time_s[k], view.ego_xy_m[k]))
    return MetricOutput(
        {
            "progress_m": made,
            "route_completion": completion,
            "route_complete": 1.0 if k is not None else 0.0,
            "completion_time_s": float(view.time_s[k]) if k is not None else None,
        },
        events,
    )
