"""Per-tick arrays of an episode, computed once and shared by every metric.

Ego arrays are (T,) or (T, 2) over ticks. Actors of all ticks are flattened into (M,) arrays
with `actor_tick` (M,) naming the tick of each row, so whole episodes vectorize in numpy.
Route positions (s) are arc lengths along the ego route's centreline in metres.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from cosim.metrics.paths import corner_vertices, project_windowed
from cosim.world.episode import EpisodeLog
from cosim.world.geometry import box_corners, project_to_polyline, wrap_angle
from cosim.world.levels import HEADING_MATCH_RAD, apart_from_lanes
from cosim.world.route import EgoRoute

# Actors farther than this from the ego centre are never "in its path" for leader/TTC purposes.
PATH_RADIUS_M = 60.0
# The ego's route position is searched within this of its previous tick's (m).
EGO_WINDOW_M = 30.0
# An actor is in the ego's path when its box reaches within this of the ego's side (m).
PATH_MARGIN_M = 0.5


@dataclass(frozen=True, eq=False)
class ActorsInPath:
    """Actor rows (indices into the flat actor arrays) that sit in the ego's corridor ahead.

    gap_m: free distance from the ego front to the actor's rear along the route (>= 0 clipped);
    along_speed_mps: the actor's velocity component along the route at its position.
    """

    rows: np.ndarray  # (K,) int
    tick: np.ndarray  # (K,) int
    gap_m: np.ndarray  # (K,)
    along_speed_mps: np.ndarray  # (K,)
    # free space across the route between the actor's box and the ego's own width at its
    # offset (m): <= 0 where the box overlaps the strip the ego sweeps, > 0 inside the margin
    clearance_m: np.ndarray  # (K,)


def route_vertices(route: EgoRoute) -> tuple[np.ndarray, np.ndarray]:
    """The route centreline reduced to its vertices: points (Q, 2), route s (Q,)."""
    keep = corner_vertices(route.centerline_m)
    return route.centerline_m[keep], route.s_m[keep]


class RouteTrack:
    """The ego's route positions tick by tick: box centre s, lateral offset, front s.

    Each tick is searched near the previous one only, so a tick's position depends on the ticks
    before it and on nothing after: a track kept while an episode grows (the Gymnasium env
    judges the episode so far every step) projects only the new ticks and gives the arrays a
    fresh view of the whole log would."""

    def __init__(self, route: EgoRoute) -> None:
        self.points_m, self.route_s_m = route_vertices(route)
        self.s_m, self.lateral_m, self.front_s_m = np.zeros(0), np.zeros(0), np.zeros(0)
        self._window: tuple[int, int | None] = (0, None)

    def extend(self, ego_xy_m: np.ndarray, front_xy_m: np.ndarray) -> None:
        """Project the ticks of ego_xy_m (T, 2) past those already tracked (its first ticks
        must be the ones tracked before)."""
        done, n = len(self.s_m), len(ego_xy_m)
        if n <= done:
            return
        pts, s_m = self.points_m, self.route_s_m
        s, lat, front = np.zeros(n - done), np.zeros(n - done), np.zeros(n - done)
        lo, hi = self._window
        for k, i in enumerate(range(done, n)):
            s[k], lat[k], _ = project_to_polyline(pts, s_m, ego_xy_m[i], lo, hi)
            # Search the next tick near this one only: a route that passes close to itself
            # must not make the ego jump to the other pass.
            lo = int(np.searchsorted(s_m, s[k] - EGO_WINDOW_M, side="right")) - 1
            hi = int(np.searchsorted(s_m, s[k] + EGO_WINDOW_M, side="left")) + 1
            front[k] = project_to_polyline(pts, s_m, front_xy_m[i], lo, hi)[0]
        self._window = (lo, hi)
        self.s_m = np.concatenate([self.s_m, s])
        self.lateral_m = np.concatenate([self.lateral_m, lat])
        self.front_s_m = np.concatenate([self.front_s_m, front])


@dataclass(frozen=True, eq=False)
class EpisodeView:
    """route_track: the ego's route positions of an earlier view of the same, growing log,
    extended by this one (None: projected afresh)."""

    log: EpisodeLog
    route_track: RouteTrack | None = None

    # ---------------------------------------------------------------- ego

    @property
    def n_ticks(self) -> int:
        return len(self.log.ticks)

    @property
    def tick_s(self) -> float:
        return float(self.log.tick_s)

    @cached_property
    def time_s(self) -> np.ndarray:
        return np.array([r.time_s for r in self.log.ticks], dtype=float)

    @cached_property
    def ego_xy_m(self) -> np.ndarray:
        return np.array([r.ego.xy_m for r in self.log.ticks], dtype=float).reshape(-1, 2)

    @cached_property
    def ego_heading_rad(self) -> np.ndarray:
        return np.array([r.ego.heading_rad for r in self.log.ticks], dtype=float)

    @cached_property
    def ego_speed_mps(self) -> np.ndarray:
        return np.array([r.ego.speed_mps for r in self.log.ticks], dtype=float)

    @cached_property
    def ego_velocity_mps(self) -> np.ndarray:
        h = self.ego_heading_rad
        return self.ego_speed_mps[:, None] * np.stack([np.cos(h), np.sin(h)], axis=1)

    @cached_property
    def ego_corners_m(self) -> np.ndarray:
        """(T, 4, 2) ego footprint corners."""
        n = self.n_ticks
        d = self.log.ego_dims
        return box_corners(
            self.ego_xy_m, self.ego_heading_rad, np.full(n, d.length_m), np.full(n, d.width_m)
        )

    @cached_property
    def ego_front_xy_m(self) -> np.ndarray:
        h = self.ego_heading_rad
        half = 0.5 * self.log.ego_dims.length_m
        return self.ego_xy_m + half * np.stack([np.cos(h), np.sin(h)], axis=1)

    @cached_property
    def route_path(self) -> tuple[np.ndarray, np.ndarray]:
        """The route centreline reduced to its vertices: points (Q, 2), route s (Q,)."""
        if self.route_track is not None:
            return self.route_track.points_m, self.route_track.route_s_m
        return route_vertices(self.log.route)

    @cached_property
    def _ego_route(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        track = self.route_track or RouteTrack(self.log.route)
        track.extend(self.ego_xy_m, self.ego_front_xy_m)
        n = self.n_ticks
        return track.s_m[:n], track.lateral_m[:n], track.front_s_m[:n]

    @property
    def ego_s_m(self) -> np.ndarray:
        """(T,) route s of the ego box centre."""
        return self._ego_route[0]

    @property
    def ego_lateral_m(self) -> np.ndarray:
        return self._ego_route[1]

    @property
    def ego_front_s_m(self) -> np.ndarray:
        """(T,) route s of the ego's front bumper centre."""
        return self._ego_route[2]

    # ---------------------------------------------------------------- actors (flattened)

    @cached_property
    def _actors(self) -> dict[str, np.ndarray]:
        ticks = self.log.ticks
        counts = np.array([len(r.actors) for r in ticks], dtype=int)
        if counts.sum() == 0:
            return {
                "tick": np.zeros(0, dtype=int),
                "ids": np.zeros(0, dtype=object),
                "kind": np.zeros(0, dtype=int),
                "xy": np.zeros((0, 2)),
                "heading": np.zeros(0),
                "speed": np.zeros(0),
                "length": np.zeros(0),
                "width": np.zeros(0),
                "parked": np.zeros(0, dtype=bool),
            }
        cat = np.concatenate
        return {
            "tick": np.repeat(np.arange(len(ticks)), counts),
            "ids": cat([np.asarray(r.actors.ids, dtype=object) for r in ticks]),
            "kind": cat([np.asarray(r.actors.kind, dtype=int) for r in ticks]),
            "xy": cat([np.asarray(r.actors.xy_m, dtype=float).reshape(-1, 2) for r in ticks]),
            "heading": cat([np.asarray(r.actors.heading_rad, dtype=float) for r in ticks]),
            "speed": cat([np.asarray(r.actors.speed_mps, dtype=float) for r in ticks]),
            "length": cat([np.asarray(r.actors.length_m, dtype=float) for r in ticks]),
            "width": cat([np.asarray(r.actors.width_m, dtype=float) for r in ticks]),
            "parked": cat([np.asarray(r.actors.parked, dtype=bool) for r in ticks]),
        }

    def actor(self, name: str) -> np.ndarray:
        """Flat (M,) actor column: tick, ids, kind, xy, heading, speed, length, width, parked."""
        return self._actors[name]

    def _crossing_on_other_level(
        self, rows: np.ndarray, s: np.ndarray, dh: np.ndarray
    ) -> np.ndarray:
        """(K,) bool: the row is a car crossing the route over or under it (a bridge, a tunnel:
        cosim.world.levels), not in its way. Only cars across the route are asked (few)."""
        out = np.zeros(len(rows), dtype=bool)
        across = np.abs(np.abs(dh) - 0.5 * np.pi) < 0.5 * np.pi - HEADING_MATCH_RAD
        xy, heading = self.actor("xy"), self.actor("heading")
        for k in np.nonzero(across)[0]:
            r = int(rows[k])
            lane = self.log.route.lane_at(float(s[k]))
            out[k] = apart_from_lanes(self.log.roadmap, [lane], xy[r], float(heading[r]), xy[r])
        return out

    @cached_property
    def actor_velocity_mps(self) -> np.ndarray:
        h = self.actor("heading")
        return self.actor("speed")[:, None] * np.stack([np.cos(h), np.sin(h)], axis=1)

    # ---------------------------------------------------------------- actors on the route

    @cached_property
    def actors_in_path(self) -> ActorsInPath:
        """Actors whose box overlaps the ego's corridor (ego width + PATH_MARGIN_M each side, along
        the route at the ego's lateral offset) and reaches ahead of the ego's centre."""
        tick = self.actor("tick")
        xy = self.actor("xy")
        near = np.linalg.norm(xy - self.ego_xy_m[tick], axis=1) <= PATH_RADIUS_M
        rows = np.nonzero(near)[0]
        t = tick[rows]
        pts, s_m = self.route_path
        s_ego = self.ego_s_m[t]
        s, lat, seg = project_windowed(
            pts, s_m, xy[rows], s_ego - 10.0, s_ego + PATH_RADIUS_M + 10.0
        )
        d = np.diff(pts, axis=0)[seg]
        route_heading = np.arctan2(d[:, 1], d[:, 0])
        dh = wrap_angle(self.actor("heading")[rows] - route_heading)
        half_l, half_w = 0.5 * self.actor("length")[rows], 0.5 * self.actor("width")[rows]
        along_ext = np.abs(half_l * np.cos(dh)) + np.abs(half_w * np.sin(dh))
        across_ext = np.abs(half_l * np.sin(dh)) + np.abs(half_w * np.cos(dh))
        half_width = 0.5 * self.log.ego_dims.width_m
        rear_s = s - along_ext
        # The corridor follows the ego's own offset from the route (nudges, lane changes).
        offset = np.abs(lat - self.ego_lateral_m[t])
        clearance = offset - across_ext - half_width
        in_path = (clearance <= PATH_MARGIN_M) & (s + along_ext > s_ego)
        # Off the ends of the route the projection is clamped: nothing there is "in the path".
        in_path &= (s > s_m[0] + 1e-6) & (s < s_m[-1] - 1e-6)
        keep = np.nonzero(in_path)[0]
        keep = keep[~self._crossing_on_other_level(rows[keep], s[keep], dh[keep])]
        return ActorsInPath(
            rows=rows[keep],
            tick=t[keep],
            gap_m=np.maximum(rear_s[keep] - self.ego_front_s_m[t[keep]], 0.0),
            along_speed_mps=(self.actor("speed")[rows] * np.cos(dh))[keep],
            clearance_m=clearance[keep],
        )
