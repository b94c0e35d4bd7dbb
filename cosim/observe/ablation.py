"""Input ablation: remove a causal factor from what the policy sees (never from the world).

"vehicles": other vehicles and cyclists vanish from the policy's observation (pedestrians stay);
"stop_signs": stop-sign lines vanish from the road map the policy is told about.
SUMO, the metrics and the recorded log keep everything.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from cosim.world.state import ActorKind, Snapshot

ABLATIONS = ("stop_signs", "vehicles")


def ablate_snapshot(snapshot: Snapshot, ablation: tuple[str, ...]) -> Snapshot:
    if "vehicles" not in ablation or len(snapshot.actors) == 0:
        return snapshot
    keep = snapshot.actors.kind == ActorKind.PEDESTRIAN
    if np.all(keep):
        return snapshot
    return dataclasses.replace(snapshot, actors=snapshot.actors.select(keep))
