"""Episode result: every registered metric, their events, and the outcome derived from them.

Outcome, first match wins: error (set by the runner, never here) > collides (collisions > 0) >
off_road (off_road_s > 0) > ran_red_light (red_light_violations > 0) > ran_stop_sign
(stop_sign_violations > 0) > stuck (stuck_s > log.stuck_after_s) > timeout (route_complete == 0)
> passes. Amber entries and SUMO health never decide an outcome. The paper's family outcomes
("recovers", "slows_down") are set by cosim.scenario.families on top of this one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from cosim.metrics.registry import Event, clean, registered
from cosim.metrics.view import EpisodeView, RouteTrack
from cosim.scenario.outcomes import HARNESS_OUTCOMES
from cosim.world.episode import EpisodeLog

OUTCOMES = HARNESS_OUTCOMES


@dataclass(frozen=True)
class EpisodeResult:
    """metrics: name -> value (rounded float, or None when undefined); events by time."""

    metrics: dict[str, float | None]
    events: list[Event] = field(default_factory=list)
    outcome: str = "passes"

    def to_dict(self) -> dict[str, Any]:
        return {
            "outcome": self.outcome,
            "metrics": dict(self.metrics),
            "events": [e.to_dict() for e in self.events],
        }


def outcome_of(metrics: dict[str, float | None], stuck_after_s: float) -> str:
    def positive(name: str) -> bool:
        return (metrics.get(name) or 0.0) > 0.0

    if positive("collisions"):
        return "collides"
    if positive("off_road_s"):
        return "off_road"
    if positive("red_light_violations"):
        return "ran_red_light"
    if positive("stop_sign_violations"):
        return "ran_stop_sign"
    if (metrics.get("stuck_s") or 0.0) > stuck_after_s:
        return "stuck"
    if not positive("route_complete"):
        return "timeout"
    return "passes"


def evaluate(log: EpisodeLog, route_track: RouteTrack | None = None) -> EpisodeResult:
    """Run every registered metric on the log and derive the outcome. A caller that judges a
    growing log again and again passes one RouteTrack for it (cosim.metrics.view)."""
    view = EpisodeView(log, route_track)
    metrics: dict[str, float | None] = {}
    events: list[Event] = []
    for name, fn in registered().items():
        out = fn(view)
        for key, value in out.values.items():
            if key in metrics:
                raise ValueError(f"metric {name!r} redefines value {key!r}")
            metrics[key] = clean(value)
        events.extend(out.events)
    events.sort(key=lambda e: (e.time_s, e.kind))
    return EpisodeResult(metrics, events, outcome_of(metrics, float(log.stuck_after_s)))


def check_expectations(result: EpisodeResult, expect: dict[str, Any]) -> list[str]:
    """Human-readable failures of result against {"outcome": str | [str], "metrics":
    {name: {"min": x, "max": y}}}; [] when all hold. Malformed expectations raise ValueError."""
    unknown = set(expect) - {"outcome", "metrics"}
    if unknown:
        raise ValueError(f"unknown expectation keys: {sorted(unknown)}")
    failures: list[str] = []
    if "outcome" in expect:
        want = expect["outcome"]
        allowed = [want] if isinstance(want, str) else list(want)
        if result.outcome not in allowed:
            wanted = " or ".join(repr(a) for a in allowed)
            failures.append(f"outcome is {result.outcome!r}, expected {wanted}")
    for name, bounds in (expect.get("metrics") or {}).items():
        extra = set(bounds) - {"min", "max"}
        if extra:
            raise ValueError(f"metric {name!r}: unknown bound keys {sorted(extra)}")
        if name not in result.metrics:
            failures.append(
                f"metric {name!r} was not computed (known: {', '.join(sorted(result.metrics))})"
            )
            continue
        value = result.metrics[name]
        if value is None:
            failures.append(
                f"metric {name!r} is undefined in this episode, expected bounds {bounds}"
            )
            continue
        if "min" in bounds and value < bounds["min"]:
            failures.append(f"metric {name!r} = {value} is below min {bounds['min']}")
        if "max" in bounds and value > bounds["max"]:
            failures.append(f"metric {name!r} = {value} is above max {bounds['max']}")
    return failures
