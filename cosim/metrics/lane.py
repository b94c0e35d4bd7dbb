"""Lane keeping: how far the ego centre strays from its route's lane centreline."""

from __future__ import annotations

import numpy as np

from cosim.metrics.registry import MetricOutput, register
from cosim.metrics.view import EpisodeView

SETTLE_S = 3.0  # a perturbed start is given this long before deviation counts


@register("lane")
def lane(view: EpisodeView) -> MetricOutput:
    lateral = np.abs(view.ego_lateral_m)
    settled = lateral[int(round(SETTLE_S / view.tick_s)) :]
    return MetricOutput(
        {
            "lane_deviation_max_m": float(settled.max()) if len(settled) else 0.0,
            "lane_deviation_rms_m": float(np.sqrt(np.mean(settled**2))) if len(settled) else 0.0,
        }
    )
