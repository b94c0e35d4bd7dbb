"""When a stop at a stop line counts as made: one rule for the judge and for the bridge.

The signals metric (cosim.metrics.signals) calls a stop-sign crossing legal when the ego came
to a full stop (speed < FULL_STOP_MPS) with its front within [line - STOP_WINDOW_BEFORE_M,
line + STOP_WINDOW_AFTER_M]. The rasterizer draws a stop sign as to be served until that stop
is made and as served after it (cosim.raster.stop_signs), so the policy sees the state the
judge applies.
"""

from __future__ import annotations

import numpy as np

FULL_STOP_MPS = 0.1
STOP_WINDOW_BEFORE_M = 6.0
STOP_WINDOW_AFTER_M = 1.0


def in_stop_window(front_s_m: np.ndarray | float, line_s_m: float) -> np.ndarray:
    """Whether a front-bumper route position lies in the window around the line at line_s_m."""
    front = np.asarray(front_s_m, dtype=float)
    return (front >= line_s_m - STOP_WINDOW_BEFORE_M) & (front <= line_s_m + STOP_WINDOW_AFTER_M)
