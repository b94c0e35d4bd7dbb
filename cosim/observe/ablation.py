"""Input ablation: remove a causal factor from what the policy sees (never from the world).

"vehicles": other vehicles and cyclists vanish from the policy's observation (pedestrians stay),
tick by tick (`ablate_snapshot`);
"stop_signs": stop signs vanish from the road map and route the policy is told about
(`ablate_map`): their links say `is_stop_sign` False and the map lists no stop-sign junction, so
a policy drawing or obeying the map's stop signs meets none, with no code of its own for it.
The harness applies both once, for every policy; SUMO, the metrics and the recorded log keep
everything (they read the real map and route).
"""

from __future__ import annotations

import dataclasses
import weakref

import numpy as np

from cosim.world.roadmap import Link, RoadMap
from cosim.world.route import EgoRoute
from cosim.world.state import ActorKind, Snapshot

ABLATIONS = ("stop_signs", "vehicles")

# One map without stop signs per real map and process: every episode on it shares its raster
# tiles and lookups. Value: (that map, real link's id -> its link there).
_WITHOUT_STOP_SIGNS: weakref.WeakKeyDictionary[RoadMap, tuple[RoadMap, dict[int, Link]]] = (
    weakref.WeakKeyDictionary()
)


def ablate_snapshot(snapshot: Snapshot, ablation: tuple[str, ...]) -> Snapshot:
    if "vehicles" not in ablation or len(snapshot.actors) == 0:
        return snapshot
    keep = snapshot.actors.kind == ActorKind.PEDESTRIAN
    if np.all(keep):
        return snapshot
    return dataclasses.replace(snapshot, actors=snapshot.actors.select(keep))


def _map_without_stop_signs(roadmap: RoadMap) -> tuple[RoadMap, dict[int, Link]]:
    cached = _WITHOUT_STOP_SIGNS.get(roadmap)
    if cached is not None:
        return cached
    # Links compare by identity: the route's links must be the ablated map's own objects.
    same = {
        id(lk): dataclasses.replace(lk, is_stop_sign=False) if lk.is_stop_sign else lk
        for lk in roadmap.links
    }
    ablated = roadmap.with_links([same[id(lk)] for lk in roadmap.links])
    _WITHOUT_STOP_SIGNS[roadmap] = (ablated, same)
    return ablated, same


def ablate_map(
    roadmap: RoadMap, route: EgoRoute, ablation: tuple[str, ...]
) -> tuple[RoadMap, EgoRoute]:
    """The road map and route a policy is told about: the real ones, or with "stop_signs" both
    without stop signs (the links' other fields, SUMO's state letter included, unchanged)."""
    if "stop_signs" not in ablation or not roadmap.stop_sign_junctions:
        return roadmap, route
    ablated, same = _map_without_stop_signs(roadmap)
    links = tuple(
        (s, same[id(lk)] if id(lk) in same else dataclasses.replace(lk, is_stop_sign=False))
        for s, lk in route.links
    )
    return ablated, dataclasses.replace(route, links=links)
