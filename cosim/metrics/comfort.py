"""Comfort, from the ego's realised motion (its logged speeds and headings, not the commands).

accel = speed first difference / tick; jerk = speed second difference / tick^2;
lateral accel = mean speed of the interval x heading change / tick (v x yaw rate).
"""

from __future__ import annotations

import numpy as np

from cosim.metrics.registry import MetricOutput, register
from cosim.metrics.view import EpisodeView
from cosim.world.geometry import wrap_angle


def _max_abs(x: np.ndarray) -> float:
    return float(np.abs(x).max()) if len(x) else 0.0


@register("comfort")
def comfort(view: EpisodeView) -> MetricOutput:
    dt = view.tick_s
    v = view.ego_speed_mps
    accel = np.diff(v) / dt
    jerk = np.diff(accel) / dt
    yaw_rate = wrap_angle(np.diff(view.ego_heading_rad)) / dt if len(v) > 1 else np.zeros(0)
    lat = 0.5 * (v[1:] + v[:-1]) * yaw_rate
    return MetricOutput(
        {
            "max_abs_accel_mps2": _max_abs(accel),
            "max_abs_jerk_mps3": _max_abs(jerk),
            "max_abs_lateral_accel_mps2": _max_abs(lat),
        }
    )
