"""Collisions: the ego's oriented box against every actor box, every tick.

One event per new contact: a pair that stays in contact is one event; a pair that separates and
touches again is a second one. Fault, from the first tick of contact, in the ego frame:
- 'ego': the contact point lies in the ego's front half, the other's centre is ahead of the
  ego's centre, and the ego is moving (>= 0.1 m/s) and closing on it (ego speed minus the other's
  velocity along the ego heading > 0.1 m/s), e.g. the ego rear-ends a slower actor ahead;
- 'other': the contact point lies in the ego's rear half, the other's centre is behind the ego's
  centre, and the other closes on the ego from behind by > 0.1 m/s (the ego is slower or stopped);
- 'unknown' otherwise (side swipes, crossing traffic, a stopped ego hit in front, ...).

Boxes that overlap where the ego's road and the other's cross on two levels (a bridge or a
tunnel: lanes that cross with no junction between them, cosim.world.levels) are no contact.
"""

from __future__ import annotations

import numpy as np
import shapely

from cosim.metrics.registry import Event, MetricOutput, register
from cosim.metrics.view import EpisodeView
from cosim.world.geometry import bounding_radius_m, box_corners
from cosim.world.levels import on_other_levels
from cosim.world.state import ActorKind

MOVING_MPS = 0.1  # below this the ego counts as stopped for fault
CLOSING_MPS = 0.1  # along-heading closing speed that makes a contact a rear-end


def contacts(view: EpisodeView) -> np.ndarray:
    """Flat actor rows (K,) whose box overlaps the ego box at their tick, in row order."""
    tick = view.actor("tick")
    if len(tick) == 0:
        return np.zeros(0, dtype=int)
    d = view.log.ego_dims
    ego_r = float(bounding_radius_m(d.length_m, d.width_m))
    radius = bounding_radius_m(view.actor("length"), view.actor("width"))
    near = np.nonzero(
        np.linalg.norm(view.actor("xy") - view.ego_xy_m[tick], axis=1) <= ego_r + radius
    )[0]
    if len(near) == 0:
        return near
    corners = box_corners(
        view.actor("xy")[near],
        view.actor("heading")[near],
        view.actor("length")[near],
        view.actor("width")[near],
    )
    hits = np.nonzero(pairs_overlap(view.ego_corners_m[tick[near]], corners))[0]
    kept = [i for i in hits if not _levels_apart(view, int(near[i]), corners[i])]
    return near[np.array(kept, dtype=int)]


def _levels_apart(view: EpisodeView, row: int, other: np.ndarray) -> bool:
    """The actor row, its box corners `other` (4, 2), overlaps the ego box on a road above or
    below the ego's."""
    t = int(view.actor("tick")[row])
    return on_other_levels(
        view.log.roadmap,
        view.ego_xy_m[t],
        float(view.ego_heading_rad[t]),
        view.actor("xy")[row],
        float(view.actor("heading")[row]),
        _contact_point(view.ego_corners_m[t], other),
    )


def pairs_overlap(corners_a: np.ndarray, corners_b: np.ndarray) -> np.ndarray:
    """Separating-axis test of box pairs: A[i] (K, 4, 2) against B[i] (K, 4, 2) -> (K,) bool.

    Boxes that only touch count as overlapping (as cosim.world.geometry.boxes_overlap).
    """

    def axes(c: np.ndarray) -> np.ndarray:  # (K, 2, 2) unit edge directions of each box
        e = np.stack([c[:, 1] - c[:, 0], c[:, 2] - c[:, 1]], axis=1)
        n = np.linalg.norm(e, axis=-1, keepdims=True)
        return e / np.where(n > 0.0, n, 1.0)

    ax = np.concatenate([axes(corners_a), axes(corners_b)], axis=1)  # (K, 4, 2)
    pa = np.einsum("kad,kcd->kac", ax, corners_a)  # (K, 4 axes, 4 corners)
    pb = np.einsum("kad,kcd->kac", ax, corners_b)
    eps = 1e-9
    separated = (pa.max(-1) < pb.min(-1) - eps) | (pb.max(-1) < pa.min(-1) - eps)
    return ~separated.any(axis=1)


def _contact_point(ego_corners: np.ndarray, other_corners: np.ndarray) -> np.ndarray:
    inter = shapely.Polygon(ego_corners).intersection(shapely.Polygon(other_corners))
    if inter.is_empty:  # touching within rounding: the middle of the two nearest corners
        return 0.5 * (ego_corners.mean(axis=0) + other_corners.mean(axis=0))
    c = inter.centroid if inter.area > 0.0 else inter.representative_point()
    return np.array([c.x, c.y])


def fault_of(
    ego_xy: np.ndarray,
    ego_heading: float,
    ego_speed: float,
    other_xy: np.ndarray,
    other_velocity: np.ndarray,
    contact_xy: np.ndarray,
) -> str:
    """The fault rule of the module docstring."""
    fwd = np.array([np.cos(ego_heading), np.sin(ego_heading)])
    contact_x = float((contact_xy - ego_xy) @ fwd)
    other_x = float((other_xy - ego_xy) @ fwd)
    other_along = float(other_velocity @ fwd)
    if (
        contact_x > 0.0
        and other_x > 0.0
        and ego_speed >= MOVING_MPS
        and ego_speed - other_along > CLOSING_MPS
    ):
        return "ego"
    if contact_x < 0.0 and other_x < 0.0 and other_along - ego_speed > CLOSING_MPS:
        return "other"
    return "unknown"


@register("collisions")
def collisions(view: EpisodeView) -> MetricOutput:
    rows = contacts(view)
    ids = view.actor("ids")
    tick = view.actor("tick")
    in_contact: dict[str, set[int]] = {}
    for r in rows:
        in_contact.setdefault(str(ids[r]), set()).add(int(tick[r]))
    first_row = {(str(ids[r]), int(tick[r])): int(r) for r in rows}
    events: list[Event] = []
    for other_id, ticks in in_contact.items():
        for t in sorted(ticks):
            if t - 1 in ticks:
                continue  # the same contact goes on
            n = 1
            while t + n in ticks:
                n += 1
            events.append(_event(view, first_row[(other_id, t)], t, n))
    events.sort(key=lambda e: (e.time_s, e.details["other_id"]))
    n_ego = sum(e.details["fault"] == "ego" for e in events)
    return MetricOutput(
        {"collisions": float(len(events)), "collisions_ego_fault": float(n_ego)}, events
    )


def _event(view: EpisodeView, row: int, t: int, n_ticks: int) -> Event:
    other_corners = box_corners(
        view.actor("xy")[row],
        view.actor("heading")[row],
        view.actor("length")[row],
        view.actor("width")[row],
    )[0]
    contact_xy = _contact_point(view.ego_corners_m[t], other_corners)
    v_other = view.actor_velocity_mps[row]
    ego_speed = float(view.ego_speed_mps[t])
    kind = int(view.actor("kind")[row])
    return Event.make(
        "collision",
        view.time_s[t],
        contact_xy,
        other_id=str(view.actor("ids")[row]),
        other_kind=ActorKind(kind).name.lower()
        if kind in ActorKind._value2member_map_
        else "unknown",
        other_parked=bool(view.actor("parked")[row]),
        ego_speed_mps=ego_speed,
        relative_speed_mps=float(np.linalg.norm(view.ego_velocity_mps[t] - v_other)),
        fault=fault_of(
            view.ego_xy_m[t],
            float(view.ego_heading_rad[t]),
            ego_speed,
            view.actor("xy")[row],
            v_other,
            contact_xy,
        ),
        duration_s=n_ticks * view.tick_s,
    )
