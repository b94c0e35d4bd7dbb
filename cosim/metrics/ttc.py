"""Time to collision with actors ahead in the ego's path (EpisodeView.actors_in_path).

Constant velocities, one dimension along the route: gap / (ego speed - actor's speed along the
route), finite only while closing; capped at TTC_CAP_S (also the value when nothing closes).
Only actors whose box overlaps the strip the ego's own width sweeps count: one within the
path's margin beside it is passed, not run into (a parked car passed at 0.3 m read 0 s).
"""

from __future__ import annotations

from cosim.metrics.names import TTC_CAP_S
from cosim.metrics.registry import MetricOutput, register
from cosim.metrics.view import EpisodeView


@register("ttc")
def ttc(view: EpisodeView) -> MetricOutput:
    p = view.actors_in_path
    closing = view.ego_speed_mps[p.tick] - p.along_speed_mps
    ok = (closing > 1e-6) & (p.clearance_m <= 0.0)
    t = p.gap_m[ok] / closing[ok]
    return MetricOutput({"min_ttc_s": float(min(t.min(), TTC_CAP_S)) if len(t) else TTC_CAP_S})
