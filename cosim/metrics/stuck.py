"""Stuck: the ego stands still with nothing to explain it.

A tick is an unexplained stop when the ego's speed is below STUCK_BELOW_MPS and none of these holds:
a red / amber / stop-then-go light on its route within LIGHT_RANGE_M ahead of its front, a
stop-sign line within SIGN_RANGE_M ahead, a leader (an actor box in its corridor, see
EpisodeView.actors_in_path) within LEADER_RANGE_M of its front, a junction ahead it cannot clear
(it waits before the line while an actor in its path stands inside the junction or just past
it), traffic moving beside it in the lane its route changes into (it waits for a gap), or a
completed route.
stuck_s is the longest run of unexplained-stop ticks; a run longer than log.stuck_after_s is a
'stuck' event (at the tick the run passes that threshold).
"""

from __future__ import annotations

import numpy as np

from cosim.metrics.progress import completion_tick
from cosim.metrics.registry import Event, MetricOutput, register
from cosim.metrics.signals import must_stop_ahead
from cosim.metrics.view import EpisodeView
from cosim.world.geometry import project_to_polyline
from cosim.world.levels import along_lane
from cosim.world.state import ActorKind

# Slower than this counts as standing for `stuck` (a crawl makes no progress either): looser
# than a full stop (cosim.world.stop_rule.FULL_STOP_MPS, 0.1 m/s).
STUCK_BELOW_MPS = 0.5
LIGHT_RANGE_M = 30.0
SIGN_RANGE_M = 6.0
LEADER_RANGE_M = 15.0
BEFORE_LINE_M = 6.0  # the ego waits this close before a junction it cannot clear ...
CLEAR_PAST_M = 2.0  # ... while an actor stands in its path before this far past the junction
CHANGE_BEHIND_M = 60.0  # traffic from this far behind the ego ...
CHANGE_AHEAD_M = 20.0  # ... to this far ahead, in the lane its route moves into, explains a wait


def leader_ticks(view: EpisodeView, range_m: float = LEADER_RANGE_M) -> np.ndarray:
    """(T,) True where an actor in the ego's path is within range_m of its front."""
    p = view.actors_in_path
    out = np.zeros(view.n_ticks, dtype=bool)
    out[p.tick[p.gap_m <= range_m]] = True
    return out


def blocked_junction_ticks(view: EpisodeView) -> np.ndarray:
    """(T,) True where the ego stands at most BEFORE_LINE_M before a junction of its route
    (or up to 1 m past its line) while an actor in its path stands inside it or within
    CLEAR_PAST_M of its far side: a driver does not enter a junction it cannot clear."""
    out = np.zeros(view.n_ticks, dtype=bool)
    p = view.actors_in_path
    if len(p.tick) == 0:
        return out
    front = view.ego_front_s_m
    ego_length_m = float(view.log.ego_dims.length_m)
    standing = p.along_speed_mps < STUCK_BELOW_MPS
    for line_s, exit_s in view.log.route.junction_spans_m():
        ahead = line_s - front
        at_line = (ahead >= -1.0) & (ahead <= BEFORE_LINE_M)
        reach = exit_s - front[p.tick] + ego_length_m + CLEAR_PAST_M
        blocking = at_line[p.tick] & standing & (p.gap_m <= reach)
        out[p.tick[blocking]] = True
    return out


def lane_change_wait_ticks(view: EpisodeView) -> np.ndarray:
    """(T,) True where the ego stands on an edge that its route leaves from another lane than
    the one the ego stands in, while a vehicle moves on that lane beside it (from
    CHANGE_BEHIND_M behind the ego to CHANGE_AHEAD_M ahead): a driver waits for a gap."""
    out = np.zeros(view.n_ticks, dtype=bool)
    route, roadmap = view.log.route, view.log.roadmap
    leave_lane = {
        edge: lane
        for lane, edge in zip(route.lane_ids, route.lane_edge_ids, strict=True)
        if not edge.startswith(":")
    }  # the last lane of each edge wins: the one the route leaves it from
    tick, kind = view.actor("tick"), view.actor("kind")
    xy, heading, speed = view.actor("xy"), view.actor("heading"), view.actor("speed")
    moving = (kind != ActorKind.PEDESTRIAN) & (speed >= STUCK_BELOW_MPS)
    for k in np.flatnonzero(view.ego_speed_mps < STUCK_BELOW_MPS):
        ego_lane, _, _ = roadmap.nearest_vehicle_lane(view.ego_xy_m[k], view.ego_heading_rad[k])
        target = leave_lane.get(roadmap.lanes[ego_lane].edge_id, ego_lane)
        if target == ego_lane:
            continue
        lane = roadmap.lanes[target]
        x_ego, _, _ = project_to_polyline(lane.centerline_m, lane.s_m, view.ego_xy_m[k])
        for j in np.flatnonzero(moving & (tick == k)):
            on = along_lane(lane, xy[j], float(heading[j]))
            if (
                on is not None
                and abs(on[1]) < 0.5 * lane.width_m
                and -CHANGE_BEHIND_M <= on[0] - x_ego <= CHANGE_AHEAD_M
            ):
                out[k] = True
                break
    return out


def unexplained_stop(view: EpisodeView) -> np.ndarray:
    stopped = view.ego_speed_mps < STUCK_BELOW_MPS
    explained = (
        must_stop_ahead(view, LIGHT_RANGE_M, SIGN_RANGE_M)
        | leader_ticks(view)
        | blocked_junction_ticks(view)
        | lane_change_wait_ticks(view)
    )
    k = completion_tick(view)
    if k is not None:
        explained[k:] = True
    return stopped & ~explained


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(start, length) of each run of True."""
    m = np.concatenate([[False], mask, [False]]).astype(np.int8)
    d = np.diff(m)
    starts, ends = np.nonzero(d == 1)[0], np.nonzero(d == -1)[0]
    return [(int(a), int(b - a)) for a, b in zip(starts, ends, strict=True)]


@register("stuck")
def stuck(view: EpisodeView) -> MetricOutput:
    limit_s = float(view.log.stuck_after_s)
    longest = 0.0
    events: list[Event] = []
    for start, n in runs(unexplained_stop(view)):
        dur = n * view.tick_s
        longest = max(longest, dur)
        if dur > limit_s:
            t = min(start + int(np.floor(limit_s / view.tick_s + 1e-9)), start + n - 1)
            events.append(
                Event.make(
                    "stuck",
                    view.time_s[t],
                    view.ego_xy_m[t],
                    stopped_since_s=float(view.time_s[start]),
                    duration_s=dur,
                )
            )
    return MetricOutput({"stuck_s": longest}, events)
