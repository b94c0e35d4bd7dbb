"""Episode metrics judged by the harness's own geometry, and the outcome derived from them.

Each metric is a pure function of an EpisodeView (arrays of an EpisodeLog), registered by name;
`evaluate(log)` runs them all. See docs/metrics.md for every definition and threshold.
"""

# Import order is evaluation order.
from cosim.metrics import (  # noqa: F401
    collisions,
    comfort,
    health,
    lane,
    light_stress,
    offroad,
    progress,
    signals,
    speeding,
    stuck,
    ttc,
)
from cosim.metrics.outcome import OUTCOMES, EpisodeResult, check_expectations, evaluate, outcome_of
from cosim.metrics.registry import Event, MetricOutput, register, registered
from cosim.metrics.view import EpisodeView

__all__ = [
    "OUTCOMES",
    "EpisodeResult",
    "EpisodeView",
    "Event",
    "MetricOutput",
    "check_expectations",
    "evaluate",
    "outcome_of",
    "register",
    "registered",
]
