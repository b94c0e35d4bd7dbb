"""Metric registry: named pure functions from an episode view to numbers and events."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cosim.metrics.view import EpisodeView

ROUND_DIGITS = 4  # results are rounded so that their JSON is byte-stable run to run


def clean(value: Any) -> Any:
    """JSON-friendly copy: numpy scalars to Python, floats rounded, NaN/inf to None."""
    if isinstance(value, dict):
        return {str(k): clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [clean(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        f = float(value)
        return round(f, ROUND_DIGITS) + 0.0 if np.isfinite(f) else None  # + 0.0 drops -0.0
    if isinstance(value, np.ndarray):
        return clean(value.tolist())
    return value


@dataclass(frozen=True)
class Event:
    """Something that happened at one tick: kind (e.g. 'collision'), time, where, details."""

    kind: str
    time_s: float
    xy_m: tuple[float, float]
    details: dict[str, Any] = field(default_factory=dict)

    @staticmethod
    def make(kind: str, time_s: float, xy_m: Any, **details: Any) -> Event:
        x, y = (float(v) for v in np.asarray(xy_m, dtype=float).reshape(2))
        return Event(kind, clean(float(time_s)), (clean(x), clean(y)), clean(details))

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "time_s": self.time_s,
            "xy_m": list(self.xy_m),
            "details": self.details,
        }


@dataclass(frozen=True)
class MetricOutput:
    """What one metric contributes: named values (float or None) and events."""

    values: dict[str, float | None]
    events: list[Event] = field(default_factory=list)


MetricFn = Callable[[EpisodeView], MetricOutput]
_REGISTRY: dict[str, MetricFn] = {}


def register(name: str) -> Callable[[MetricFn], MetricFn]:
    """Decorator: add a metric under a unique name (evaluated in registration order)."""

    def deco(fn: MetricFn) -> MetricFn:
        if name in _REGISTRY:
            raise ValueError(f"metric {name!r} registered twice")
        _REGISTRY[name] = fn
        return fn

    return deco


def registered() -> dict[str, MetricFn]:
    """Name -> metric function, in evaluation order."""
    return dict(_REGISTRY)
