"""SUMO health: SUMO's own reports, kept apart from the harness's judgement (never an outcome)."""

from __future__ import annotations

import numpy as np

from cosim.metrics.registry import MetricOutput, register
from cosim.metrics.view import EpisodeView
from cosim.world.state import EGO_ID


@register("health")
def health(view: EpisodeView) -> MetricOutput:
    ticks = view.log.ticks
    teleports = sum(len(r.health.teleported_ids) for r in ticks)
    braking = sum(len(r.health.emergency_braking_ids) for r in ticks)
    new_pairs = 0
    new_ego_pairs = 0
    before: set[tuple[str, str]] = set()
    for r in ticks:  # SUMO repeats a pair every step while it overlaps: count new pairs only
        now = {tuple(p) for p in r.health.sumo_collisions}
        fresh = now - before
        new_pairs += len(fresh)
        new_ego_pairs += sum(EGO_ID in p for p in fresh)
        before = now
    seen = [r for r in ticks if r.sumo_ego.exists]
    mismatch = [float(np.linalg.norm(np.asarray(r.sumo_ego.xy_m) - r.ego.xy_m)) for r in seen]
    return MetricOutput(
        {
            "sumo_teleports": float(teleports),
            "sumo_emergency_braking": float(braking),
            "sumo_collisions": float(new_pairs),
            "sumo_ego_collisions": float(new_ego_pairs),
            "sumo_ego_pose_mismatch_max_m": max(mismatch) if mismatch else None,
            "sumo_ego_lost_ticks": float(len(ticks) - len(seen)),
        }
    )
