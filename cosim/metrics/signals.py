"""Traffic lights and stop signs, judged on the ego's own links (the route's, in order).

A link is crossed at the first tick k whose front-bumper route position is at or past the
link's stop line while tick k-1's was before it. Where the ego came to that junction in
another lane of the edge than the route's (a lane change of its own), the link judged is that
lane's to the same next edge (link_taken): its light is the one that held the ego. The
crossing instant lies between ticks k-1 and k, so the signal at the crossing is the more
permissive of the two letters (G g o O > y > s > r u): a light that changes in the same 0.2 s
as the crossing is not held against the ego.
- 'r' / 'u': red-light violation.
- 'y': amber entry (not a violation). stop_feasible: at the first tick of that amber, the ego
  could have stopped before the line at COMFORT_DECEL_MPS2: v^2 / (2 a) <= distance to the line.
- 's' (stop, then go: right on red) and stop-sign links: the ego must have come to a full stop
  (speed < FULL_STOP_MPS) while its front was within [line - STOP_WINDOW_BEFORE_M,
  line + STOP_WINDOW_AFTER_M]; otherwise a violation (red_light for 's', stop_sign otherwise).
  The rule lives in cosim.world.stop_rule: the rasterizer draws a stop-sign line only until it
  holds.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from cosim.metrics.registry import Event, MetricOutput, register
from cosim.metrics.view import EpisodeView
from cosim.world.roadmap import Link
from cosim.world.stop_rule import FULL_STOP_MPS, STOP_WINDOW_AFTER_M, in_stop_window

COMFORT_DECEL_MPS2 = 3.0
_RANK = {"G": 3, "g": 3, "o": 3, "O": 3, "y": 2, "s": 1, "r": 0, "u": 0}


def route_links(view: EpisodeView) -> list[tuple[float, Link]]:
    """(stop line s, Link) of the route's links, in driving order."""
    return [(float(s), link) for s, link in view.log.route.links]


def link_taken(view: EpisodeView, link: Link, k: int) -> Link:
    """The link the ego drove through where the route takes `link`, crossing its line at tick
    k: the route's own, unless the ego came from another lane of the same edge (a lane change
    of its own, or its policy's) whose stop line lies closer, and that lane connects to the
    same next edge. That lane's light is the one that held the ego."""
    roadmap = view.log.roadmap
    at = 0.5 * (view.ego_front_xy_m[k - 1] + view.ego_front_xy_m[k])
    from_edge = roadmap.lanes[link.from_lane].edge_id
    to_edge = roadmap.lanes[link.to_lane].edge_id
    candidates = [
        other
        for lane in roadmap.edge_lanes[from_edge]
        for other in roadmap.links_from_lane(lane)
        if roadmap.lanes[other.to_lane].edge_id == to_edge
    ]
    nearest = min(candidates, key=lambda c: _distance_to_line_m(at, c.stop_line_m), default=link)
    if nearest.from_lane == link.from_lane:
        return link
    same_lane = [c for c in candidates if c.from_lane == nearest.from_lane]
    return next((c for c in same_lane if c.to_lane == link.to_lane), nearest)


def _distance_to_line_m(xy_m: np.ndarray, line_m: np.ndarray) -> float:
    """Distance from a point to the segment line_m (2, 2)."""
    a, b = line_m
    ab = b - a
    u = float(np.clip(np.dot(xy_m - a, ab) / max(float(np.dot(ab, ab)), 1e-12), 0.0, 1.0))
    return float(np.linalg.norm(xy_m - (a + u * ab)))


def letters(view: EpisodeView, link: Link) -> list[str]:
    """The link's signal letter at every tick ('O' when it has no light)."""
    if not link.tls_id:
        return ["O"] * view.n_ticks
    return [r.lights.letter(link.tls_id, int(link.link_index)) for r in view.log.ticks]


def crossing_tick(front_s_m: np.ndarray, line_s_m: float) -> int | None:
    """First tick k >= 1 with front_s[k-1] < line <= front_s[k], or None."""
    hit = np.nonzero((front_s_m[:-1] < line_s_m) & (front_s_m[1:] >= line_s_m))[0]
    return int(hit[0]) + 1 if len(hit) else None


def came_to_full_stop(view: EpisodeView, line_s_m: float, k: int) -> tuple[bool, float]:
    """Whether the ego stopped in the window around the line before leaving it; min speed."""
    front = view.ego_front_s_m
    in_window = in_stop_window(front, line_s_m)
    in_window[k - 1 : k + 1] = True  # a fast ego may skip the whole window between two ticks
    past = np.nonzero(front > line_s_m + STOP_WINDOW_AFTER_M)[0]
    end = int(past[past >= k][0]) if np.any(past >= k) else view.n_ticks
    in_window[end:] = False  # stops after leaving the window do not count
    v_min = float(view.ego_speed_mps[in_window].min())
    return v_min < FULL_STOP_MPS, v_min


@register("signals")
def signals(view: EpisodeView) -> MetricOutput:
    front = view.ego_front_s_m
    events: list[Event] = []
    if view.n_ticks < 2:
        return MetricOutput(_counts(events), events)
    for line_s, route_link in route_links(view):
        k = crossing_tick(front, line_s)
        if k is None:
            continue
        link = link_taken(view, route_link, k)
        info = {
            "tls_id": link.tls_id,
            "link_index": int(link.link_index),
            "junction_id": link.junction_id,
            "ego_speed_mps": float(view.ego_speed_mps[k]),
        }
        xy = view.ego_front_xy_m[k]
        if link.tls_id:
            lt = letters(view, link)
            letter = max(lt[k - 1], lt[k], key=lambda c: _RANK.get(c, 3))
            if letter in "ru":
                events.append(Event.make("red_light", view.time_s[k], xy, letter=letter, **info))
            elif letter == "y":
                events.append(_amber(view, lt, line_s, k, xy, info))
            elif letter == "s":
                stopped, v_min = came_to_full_stop(view, line_s, k)
                if not stopped:
                    events.append(
                        Event.make(
                            "red_light", view.time_s[k], xy, letter="s", min_speed_mps=v_min, **info
                        )
                    )
        elif link.is_stop_sign:
            stopped, v_min = came_to_full_stop(view, line_s, k)
            if not stopped:
                events.append(
                    Event.make("stop_sign", view.time_s[k], xy, min_speed_mps=v_min, **info)
                )
    return MetricOutput(_counts(events), events)


def _amber(
    view: EpisodeView, lt: list[str], line_s: float, k: int, xy: np.ndarray, info: dict[str, Any]
) -> Event:
    j = k if lt[k] == "y" else k - 1
    while j > 0 and lt[j - 1] == "y":
        j -= 1  # back to the tick the amber first showed
    dist = float(line_s - view.ego_front_s_m[j])
    v = float(view.ego_speed_mps[j])
    needed = v * v / (2.0 * COMFORT_DECEL_MPS2)
    return Event.make(
        "amber_entry",
        view.time_s[k],
        xy,
        letter="y",
        stop_feasible=bool(dist > 0 and needed <= dist),
        amber_onset_s=float(view.time_s[j]),
        distance_at_onset_m=dist,
        speed_at_onset_mps=v,
        stopping_distance_m=needed,
        **info,
    )


def _counts(events: list[Event]) -> dict[str, float | None]:
    amber = [e for e in events if e.kind == "amber_entry"]
    return {
        "red_light_violations": float(sum(e.kind == "red_light" for e in events)),
        "stop_sign_violations": float(sum(e.kind == "stop_sign" for e in events)),
        "amber_entries": float(len(amber)),
        "amber_entries_stop_feasible": float(sum(e.details["stop_feasible"] for e in amber)),
    }


def must_stop_ahead(view: EpisodeView, light_range_m: float, sign_range_m: float) -> np.ndarray:
    """(T,) True where a red/amber/stop-then-go light on the route lies within light_range_m
    ahead of the ego front, or a stop-sign line within sign_range_m (1 m past the line counts)."""
    front = view.ego_front_s_m
    out = np.zeros(view.n_ticks, dtype=bool)
    for line_s, link in route_links(view):
        ahead = line_s - front
        if link.tls_id:
            stop = np.array([c in "ryus" for c in letters(view, link)], dtype=bool)
            out |= stop & (ahead >= -STOP_WINDOW_AFTER_M) & (ahead <= light_range_m)
        elif link.is_stop_sign:
            out |= (ahead >= -STOP_WINDOW_AFTER_M) & (ahead <= sign_range_m)
    return out
