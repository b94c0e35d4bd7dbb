"""Driving score, CARLA-leaderboard style: route completion x product of infraction penalties.

    score = completion * prod(coefficient_i ** count_i)
    completion = route_completion * (1 - off_road_s / duration_s)

Coefficients (CARLA leaderboard): collision with a pedestrian 0.50, with a vehicle or cyclist
0.60, with a parked vehicle or static object 0.65; red light 0.70; stop sign 0.80. Driving
off-road costs the fraction of the episode spent off-road (a time fraction: results hold no
off-road distance). Stuck and timeout carry no penalty of their own: the score is the completion
reached. An error run scores 0. See docs/report.md.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from cosim.results.record import RunRecord

PENALTIES: dict[str, float] = {
    "collision_pedestrian": 0.50,
    "collision_vehicle": 0.60,
    "collision_static": 0.65,
    "red_light": 0.70,
    "stop_sign": 0.80,
}


@dataclass(frozen=True)
class DrivingScore:
    """route_completion and off_road_fraction in [0, 1]; infractions: name -> count."""

    route_completion: float
    off_road_fraction: float
    infractions: dict[str, int]
    score: float

    @property
    def completion(self) -> float:
        return self.route_completion * (1.0 - self.off_road_fraction)

    @property
    def penalty(self) -> float:
        p = 1.0
        for name, n in self.infractions.items():
            p *= PENALTIES[name] ** n
        return p


def _collision_class(details: dict[str, Any]) -> str:
    kind = str(details.get("other_kind", "vehicle")).lower()
    if kind == "pedestrian":
        return "collision_pedestrian"
    if details.get("other_parked") or kind in ("static", "unknown"):
        return "collision_static"
    return "collision_vehicle"


def _count(metrics: dict[str, Any], name: str) -> int:
    value = metrics.get(name)
    return int(round(value)) if isinstance(value, (int, float)) and value > 0 else 0


def infractions_of(record: RunRecord) -> dict[str, int]:
    """Counts per PENALTIES entry: collisions classed by their events, violations by metric."""
    metrics = record.get("metrics") or {}
    counts = dict.fromkeys(PENALTIES, 0)
    collision_events = [e for e in record.get("events", []) if e.get("kind") == "collision"]
    for e in collision_events:
        counts[_collision_class(e.get("details") or {})] += 1
    # collisions counted by the metric but without an event (never expected): as vehicles
    counts["collision_vehicle"] += max(_count(metrics, "collisions") - len(collision_events), 0)
    counts["red_light"] = _count(metrics, "red_light_violations")
    counts["stop_sign"] = _count(metrics, "stop_sign_violations")
    return {k: v for k, v in counts.items() if v}


def driving_score(record: RunRecord) -> DrivingScore:
    if record.get("outcome") == "error":
        return DrivingScore(0.0, 0.0, {}, 0.0)
    metrics = record.get("metrics") or {}
    rc = min(max(float(metrics.get("route_completion") or 0.0), 0.0), 1.0)
    duration_s = float(record.get("duration_s") or 0.0)
    off_s = float(metrics.get("off_road_s") or 0.0)
    off = min(off_s / duration_s, 1.0) if duration_s > 0 else (1.0 if off_s > 0 else 0.0)
    partial = DrivingScore(rc, off, infractions_of(record), 0.0)
    return DrivingScore(rc, off, partial.infractions, partial.completion * partial.penalty)


@dataclass(frozen=True)
class ScoreSummary:
    """Means over a group of runs."""

    runs: int
    score: float
    completion: float
    penalty: float


def summarize(records: Iterable[RunRecord]) -> ScoreSummary:
    scores = [driving_score(r) for r in records]
    if not scores:
        return ScoreSummary(0, 0.0, 0.0, 0.0)
    n = len(scores)
    return ScoreSummary(
        n,
        sum(s.score for s in scores) / n,
        sum(s.completion for s in scores) / n,
        sum(s.penalty for s in scores) / n,
    )
