"""Outcomes of the paper's scenario families, as in its ablation pie charts.

nudge_parked_car: passes | collides | stuck. recover_perturbation: recovers | stuck (off_road
and collides kept when they happen). slow_car: slows_down (ends within 0.5 m/s of the slow
car's speed) | collides | stuck (neither slowed down nor collided). Other families keep the
harness outcome. Derived from the episode log and the metrics, never inside the loop.
"""

from __future__ import annotations

import numpy as np

from cosim.metrics import EpisodeResult
from cosim.world.episode import EpisodeLog

RECOVERED_LATERAL_M = 0.3  # back within this of the lane centre ...
RECOVERED_FOR_S = 2.0  # ... for this long
SLOWED_MARGIN_MPS = 0.5  # matched the slow car's speed within this
PASSED_MARGIN_M = 1.0


def _ego_s_and_lateral(log: EpisodeLog) -> tuple[np.ndarray, np.ndarray]:
    s_hint = None
    s_all, lat_all = [], []
    for t in log.ticks:
        s, lat, _ = log.route.project(t.ego.xy_m, s_hint=s_hint)
        s_hint = s
        s_all.append(s)
        lat_all.append(lat)
    return np.array(s_all), np.array(lat_all)


def _nudge(log: EpisodeLog, result: EpisodeResult) -> str:
    if result.outcome == "collides":
        return "collides"
    s, _ = _ego_s_and_lateral(log)
    parked = log.ticks[0].actors.parked if log.ticks else np.zeros(0, bool)
    if not np.any(parked):
        return result.outcome
    first = log.ticks[0].actors
    s_parked = [
        log.route.project(xy)[0] + length / 2
        for xy, length in zip(first.xy_m[parked], first.length_m[parked], strict=True)
    ]
    ego_rear = s - log.ego_dims.length_m / 2
    passed = float(np.max(ego_rear)) > max(s_parked) + PASSED_MARGIN_M
    return "passes" if passed else "stuck"


def _recover(log: EpisodeLog, result: EpisodeResult) -> str:
    if result.outcome in ("collides", "off_road"):
        return result.outcome
    _, lateral = _ego_s_and_lateral(log)
    need = int(round(RECOVERED_FOR_S / log.tick_s))
    inside = np.abs(lateral) < RECOVERED_LATERAL_M
    run = 0
    for ok in inside:
        run = run + 1 if ok else 0
        if run >= need:
            return "recovers"
    return "stuck"


def _slow_car(log: EpisodeLog, result: EpisodeResult) -> str:
    if result.outcome == "collides":
        return "collides"
    if result.outcome == "stuck" or (result.metrics.get("progress_m") or 0.0) < 10.0:
        return "stuck"
    last = log.ticks[-1]
    others = last.actors
    moving = others.speed_mps > 0.5
    if not np.any(moving):
        return result.outcome
    lead_speed = float(np.min(others.speed_mps[moving]))
    return "slows_down" if last.ego.speed_mps <= lead_speed + SLOWED_MARGIN_MPS else "stuck"


KNOWN_FAMILIES = (
    "stop_sign",
    "red_light",
    "lane_follow_straight",
    "lane_follow_curved",
    "nudge_parked_car",
    "recover_perturbation",
    "slow_car",
    "ablation_stop_sign",
    "ablation_vehicles",
    "lights_stress",
)


def family_of(scenario_name: str, explicit: str | None = None) -> str:
    """The explicit `family`, else the longest known family the name starts with, else the name."""
    if explicit:
        return explicit
    base = scenario_name.split("__")[0]
    matches = [f for f in KNOWN_FAMILIES if base == f or base.startswith(f + "_")]
    return max(matches, key=len) if matches else base


FAMILY_RULES = {
    "nudge_parked_car": _nudge,
    "recover_perturbation": _recover,
    "slow_car": _slow_car,
}


def family_outcome(family: str, log: EpisodeLog, result: EpisodeResult) -> str:
    """The family's own outcome; the harness outcome for families without a rule."""
    rule = FAMILY_RULES.get(family)
    if rule is None or result.outcome == "error":
        return result.outcome
    return rule(log, result)
