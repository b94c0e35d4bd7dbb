"""Input ablation: remove a causal factor from what the policy sees (never from the world).

"vehicles": other vehicles and cyclists vanish from the policy's observation (pedestrians stay),
tick by tick (`ablate_snapshot`);
"stop_signs": stop signs vanish from the road map and route the policy is told about
(`ablate_map`): their links say `is_stop_sign` False, and carry the state letter of the same
junction without signs (SUMO's "s" of a two-way stop becomes "m", yield to the main road; the
"w" of an all-way stop "=", right before left), their junctions have that type ("priority",
"right_before_left"), and the map lists no stop-sign junction. So a policy drawing or obeying
the map's stop signs, or reading SUMO's letters, meets none, with no code of its own for it.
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

# A stop sign's SUMO link letter and junction type -> those of the junction without the sign.
UNSIGNED_STATE = {"s": "m", "w": "="}
UNSIGNED_JUNCTION_TYPE = {"priority_stop": "priority", "allway_stop": "right_before_left"}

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


def _unsigned(link: Link) -> Link:
    state = UNSIGNED_STATE.get(link.state, link.state)
    return dataclasses.replace(link, is_stop_sign=False, state=state)


def _map_without_stop_signs(roadmap: RoadMap) -> tuple[RoadMap, dict[int, Link]]:
    cached = _WITHOUT_STOP_SIGNS.get(roadmap)
    if cached is not None:
        return cached
    # Links compare by identity: the route's links must be the ablated map's own objects.
    same = {id(lk): _unsigned(lk) if lk.is_stop_sign else lk for lk in roadmap.links}
    junction_type = {
        j: UNSIGNED_JUNCTION_TYPE.get(kind, kind) if j in roadmap.stop_sign_junctions else kind
        for j, kind in roadmap.junction_type.items()
    }
    ablated = roadmap.with_links([same[id(lk)] for lk in roadmap.links], junction_type)
    _WITHOUT_STOP_SIGNS[roadmap] = (ablated, same)
    return ablated, same


def ablate_map(
    roadmap: RoadMap, route: EgoRoute, ablation: tuple[str, ...]
) -> tuple[RoadMap, EgoRoute]:
    """The road map and route a policy is told about: the real ones, or with "stop_signs" both
    without stop signs (module docstring; the links' geometry and other fields unchanged)."""
    if "stop_signs" not in ablation or not roadmap.stop_sign_junctions:
        return roadmap, route
    ablated, same = _map_without_stop_signs(roadmap)
    links = tuple((s, same[id(lk)] if id(lk) in same else _unsigned(lk)) for s, lk in route.links)
    return ablated, dataclasses.replace(route, links=links)
