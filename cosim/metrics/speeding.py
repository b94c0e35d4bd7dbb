"""Speeding against the speed limit of the route's lane at the ego centre's route position."""

from __future__ import annotations

import numpy as np

from cosim.metrics.registry import MetricOutput, register
from cosim.metrics.view import EpisodeView

SPEEDING_TOLERANCE_MPS = 0.5  # speeding_s counts ticks above limit + this


@register("speeding")
def speeding(view: EpisodeView) -> MetricOutput:
    route = view.log.route
    limit = np.array([route.speed_limit_at(float(s)) for s in view.ego_s_m])
    excess = view.ego_speed_mps - limit
    return MetricOutput(
        {
            "max_speed_excess_mps": max(float(excess.max()), 0.0) if len(excess) else 0.0,
            "speeding_s": float((excess > SPEEDING_TOLERANCE_MPS).sum()) * view.tick_s,
            "max_speed_mps": float(view.ego_speed_mps.max()) if len(excess) else 0.0,
        }
    )
