"""Lateral planning of the reference driver: moving over to pass a standing obstacle.

An obstacle is a perceived vehicle on the route ahead that stands (below STANDING_MPS) and
reaches into the band the ego sweeps along the route centre. The planner moves the ego over
just far enough to pass it with a clearance, on a raised-cosine offset profile whose peak
lateral acceleration at the current speed stays comfortable, holds the offset until the ego's
rear is past, and returns. It does so only when the whole manoeuvre fits:

- the ego's footprint at the offset stays on the drivable area (own lane, an adjacent lane or
  the oncoming lane, whatever the network has there);
- no other actor is predicted (at constant velocity) in the corridor while the ego uses it;
- there is room to return in front of the obstacle (a standing car with another right ahead of
  it is a queue, not an obstacle), and the manoeuvre ends before the next stop line (nobody
  overtakes a queue at a junction).

Otherwise there is no plan and the speed planner stops behind the obstacle. Everything comes
from the observation and the map; nothing from a scenario's list of scripted actors.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from cosim.policy.agents.path import offset_slope
from cosim.world.geometry import box_corners
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute
from cosim.world.state import ActorKind, Actors

STANDING_MPS = 0.3
DRIVABLE_TOLERANCE_M = 0.05  # corners this close to the drivable area count as on it
CHECK_STEP_M = 2.0  # spacing of the footprints checked against the drivable area


@dataclass(frozen=True)
class NudgeParams:
    clearance_m: float = 0.5  # lateral gap kept to an obstacle's side
    max_offset_m: float = 2.0  # never further than this from the route centre
    lateral_accel_mps2: float = 1.0  # peak of the offset profile at the current speed
    min_ramp_m: float = 8.0
    return_room_m: float = 8.0  # free lane needed in front of the obstacle to return into
    stop_line_keep_out_m: float = 10.0  # the manoeuvre ends this far before a stop line
    look_ahead_m: float = 70.0
    merge_gap_m: float = 12.0  # obstacles closer than this along the route are passed as one
    corridor_margin_m: float = 0.3  # extra width of the corridor checked for other actors
    corridor_range_m: float = 160.0  # actors this near are checked against the corridor


@dataclass(frozen=True)
class Footprint:
    """An actor's box on the route: arc length and lateral (left-positive) extents."""

    s_min_m: float
    s_max_m: float
    lat_min_m: float
    lat_max_m: float


@dataclass(frozen=True)
class LateralPlan:
    """Offset of the ego's centre from the route centre as a function of arc length s:
    0 before s0, a raised cosine up to offset_m at s1, held to s2, back to 0 at s3."""

    offset_m: float
    s0_m: float
    s1_m: float
    s2_m: float
    s3_m: float
    obstacle_ids: frozenset[str]

    def offset_at(self, s_m: np.ndarray | float) -> np.ndarray:
        s = np.asarray(s_m, dtype=float)
        rise = _raised_cosine((s - self.s0_m) / max(self.s1_m - self.s0_m, 1e-6))
        fall = _raised_cosine((self.s3_m - s) / max(self.s3_m - self.s2_m, 1e-6))
        return self.offset_m * np.minimum(rise, fall)

    def slope_at(self, s_m: np.ndarray | float) -> np.ndarray:
        return offset_slope(self.offset_at, s_m)


def _raised_cosine(u: np.ndarray) -> np.ndarray:
    u = np.clip(u, 0.0, 1.0)
    return 0.5 - 0.5 * np.cos(np.pi * u)


def ramp_length_m(offset_m: float, speed_mps: float, params: NudgeParams) -> float:
    """Length over which a raised cosine of amplitude |offset_m| peaks at the comfortable
    lateral acceleration: a_max = |d| / 2 * (pi v / L)^2."""
    v = max(speed_mps, 0.0)
    length = math.pi * v * math.sqrt(abs(offset_m) / (2.0 * params.lateral_accel_mps2))
    return max(length, params.min_ramp_m)


def footprints(actors: Actors, route: EgoRoute, s_hint_m: float) -> list[Footprint]:
    """Each actor's box corners projected on the route, searched near s_hint_m (as far along
    the route as the farthest actor is from the route there)."""
    if len(actors) == 0:
        return []
    corners = box_corners(actors.xy_m, actors.heading_rad, actors.length_m, actors.width_m)
    reach = np.linalg.norm(actors.xy_m - route.point_at(s_hint_m), axis=1).max()
    window_m = float(reach) + 10.0
    out = []
    for box in corners:
        proj = [_project_extended(route, c, s_hint_m, window_m) for c in box]
        s = [p[0] for p in proj]
        lat = [p[1] for p in proj]
        out.append(Footprint(min(s), max(s), min(lat), max(lat)))
    return out


def _project_extended(
    route: EgoRoute, xy_m: np.ndarray, s_hint_m: float, window_m: float
) -> tuple[float, float]:
    """(s, lateral) of a point on the route, continued straight past its ends: a point beyond
    the end projects onto the end itself, and its distance from there is no lateral offset
    (a car 25 m past the end would span the band from -25 to +25 m)."""
    s, lat, _ = route.project(xy_m, s_hint=s_hint_m, window_m=window_m)
    for end_s in (0.0, route.length_m):
        if abs(s - end_s) < 1e-6:
            heading = route.heading_at(end_s)
            d = np.asarray(xy_m, dtype=float) - route.point_at(end_s)
            along = d[0] * math.cos(heading) + d[1] * math.sin(heading)
            if (along > 0.0) == (end_s > 0.0):
                return end_s + along, -d[0] * math.sin(heading) + d[1] * math.cos(heading)
    return s, lat


class NudgePlanner:
    """Keeps the lateral plan of one episode (a plan, once started, is kept until it ends)."""

    def __init__(
        self,
        roadmap: RoadMap,
        route: EgoRoute,
        ego_length_m: float,
        ego_width_m: float,
        params: NudgeParams | None = None,
    ) -> None:
        self.roadmap = roadmap
        self.route = route
        self.ego_length_m = ego_length_m
        self.ego_width_m = ego_width_m
        self.params = params or NudgeParams()
        self.plan: LateralPlan | None = None
        self._stop_lines_s = np.array([s for s, _ in route.links], dtype=float)

    def update(
        self,
        actors: Actors,
        s_m: float,
        speed_mps: float,
        prints: list[Footprint],
        corridor_actors: Callable[[], tuple[Actors, list[Footprint]]],
    ) -> LateralPlan | None:
        """The plan for this tick. s_m is the ego centre's arc length; actors and prints
        (their footprints, same order) are those near enough to lead or block; corridor_actors
        gives those within params.corridor_range_m, asked for only when a pass is considered
        (oncoming traffic must be seen from farther away than a leader)."""
        plan = self.plan
        if plan is not None and s_m >= plan.s3_m:
            plan = self.plan = None
        if plan is not None and s_m >= plan.s1_m - self.ego_length_m:
            return plan  # committed: beside the obstacle, aborting is worse than going on
        obstacle = self._blocking_obstacle(actors, s_m, prints)
        if obstacle is None:
            self.plan = None
            return None
        ids, box = obstacle
        if plan is None or plan.obstacle_ids != ids:
            plan = self._plan_around(box, ids, s_m, speed_mps)
        if plan is not None:
            wide, wide_prints = corridor_actors()
            if not self._fits(plan, wide, wide_prints, ids, s_m, speed_mps):
                plan = None
        self.plan = plan  # until committed, checked again every tick (and dropped if blocked)
        return plan

    # ------------------------------------------------------------ obstacles

    def _half_band_m(self) -> float:
        return 0.5 * self.ego_width_m + 0.5 * self.params.clearance_m

    def _blocking_obstacle(
        self, actors: Actors, s_m: float, prints: list[Footprint]
    ) -> tuple[frozenset[str], Footprint] | None:
        """The first standing vehicle (merged with its close neighbours) that reaches into
        the ego's band along the route centre ahead, or None."""
        p = self.params
        half = self._half_band_m()
        front = s_m + 0.5 * self.ego_length_m
        candidates = [
            i
            for i, fp in enumerate(prints)
            if actors.kind[i] != ActorKind.PEDESTRIAN
            and actors.speed_mps[i] < STANDING_MPS
            and front < fp.s_min_m < front + p.look_ahead_m
            and fp.lat_max_m > -half
            and fp.lat_min_m < half
        ]
        if not candidates:
            return None
        candidates.sort(key=lambda i: prints[i].s_min_m)
        group = [candidates[0]]
        for i in candidates[1:]:
            if prints[i].s_min_m - max(prints[j].s_max_m for j in group) < p.merge_gap_m:
                group.append(i)
        box = Footprint(
            min(prints[i].s_min_m for i in group),
            max(prints[i].s_max_m for i in group),
            min(prints[i].lat_min_m for i in group),
            max(prints[i].lat_max_m for i in group),
        )
        return frozenset(str(actors.ids[i]) for i in group), box

    # ------------------------------------------------------------ the manoeuvre

    def _plan_around(
        self, box: Footprint, ids: frozenset[str], s_m: float, speed_mps: float
    ) -> LateralPlan | None:
        p = self.params
        half_ego = 0.5 * self.ego_width_m
        left = box.lat_max_m + half_ego + p.clearance_m
        right = box.lat_min_m - half_ego - p.clearance_m
        options = sorted((d for d in (left, right) if abs(d) <= p.max_offset_m), key=abs)
        for offset in options:
            ramp = ramp_length_m(offset, speed_mps, p)
            s1 = box.s_min_m - 0.5 * self.ego_length_m - 1.0
            s2 = box.s_max_m + 0.5 * self.ego_length_m + 1.0
            s0 = s1 - ramp
            if s0 < s_m:  # seen late: a shorter ramp is fine only while it stays comfortable
                s0 = s_m
                if s1 - s0 < ramp_length_m(offset, speed_mps, p) * 0.7:
                    continue
            plan = LateralPlan(offset, s0, s1, s2, s2 + ramp, ids)
            if self._on_drivable_area(plan):
                return plan
        return None

    def _on_drivable_area(self, plan: LateralPlan) -> bool:
        s = np.arange(plan.s0_m, plan.s3_m + CHECK_STEP_M, CHECK_STEP_M)
        s = s[s <= self.route.length_m]
        if not len(s):
            return False
        offsets = plan.offset_at(s)
        heading = np.array([self.route.heading_at(float(x)) for x in s])
        heading = heading + np.arctan(plan.slope_at(s))
        centre = np.array([self.route.point_at(float(x)) for x in s])
        normal = np.stack([-np.sin(heading), np.cos(heading)], axis=1)
        corners = box_corners(
            centre + offsets[:, None] * normal,
            heading,
            np.full(len(s), self.ego_length_m),
            np.full(len(s), self.ego_width_m),
        )
        return self.roadmap.distance_outside_drivable_m(corners.reshape(-1, 2)) <= (
            DRIVABLE_TOLERANCE_M
        )

    def _fits(
        self,
        plan: LateralPlan,
        actors: Actors,
        prints: list[Footprint],
        ids: frozenset[str],
        s_m: float,
        speed_mps: float,
    ) -> bool:
        """Room to return in front, before the next stop line, and a free corridor."""
        p = self.params
        ahead = self._stop_lines_s[self._stop_lines_s > plan.s1_m]
        if len(ahead) and plan.s3_m + 0.5 * self.ego_length_m > ahead[0] - p.stop_line_keep_out_m:
            return False
        if plan.s3_m > self.route.length_m:
            return False
        half = self._half_band_m()
        lo = min(0.0, plan.offset_m) - half - p.corridor_margin_m
        hi = max(0.0, plan.offset_m) + half + p.corridor_margin_m
        duration_s = (plan.s3_m - s_m) / max(speed_mps, 2.0)
        times = np.linspace(0.0, duration_s, 8)
        for i, fp in enumerate(prints):
            if str(actors.ids[i]) in ids:
                continue
            standing = actors.speed_mps[i] < STANDING_MPS
            in_lane = fp.lat_max_m > -half and fp.lat_min_m < half
            if standing and in_lane and actors.kind[i] != ActorKind.PEDESTRIAN:
                # A car standing right in front of the obstacle: a queue, no room to return.
                if plan.s2_m - p.return_room_m < fp.s_min_m < plan.s3_m + p.return_room_m:
                    return False
                continue
            if self._enters_corridor(actors, i, fp, times, plan, lo, hi):
                return False
        return True

    def _enters_corridor(
        self,
        actors: Actors,
        i: int,
        fp: Footprint,
        times: np.ndarray,
        plan: LateralPlan,
        lat_lo_m: float,
        lat_hi_m: float,
    ) -> bool:
        """Whether actor i, moving at constant velocity, is in the manoeuvre's corridor
        (s from s0 to s3, the band between the centre and the offset) during it. Vehicles
        going the ego's way are leaders or followers, left to the speed planner."""
        speed = float(actors.speed_mps[i])
        s_mid = 0.5 * (fp.s_min_m + fp.s_max_m)
        path_heading = self.route.heading_at(float(np.clip(s_mid, 0.0, self.route.length_m)))
        rel = float(actors.heading_rad[i]) - path_heading
        same_way = math.cos(rel) > 0.7 and actors.kind[i] != ActorKind.PEDESTRIAN
        if same_way and speed >= STANDING_MPS:
            return False
        ds = speed * math.cos(rel) * times
        dl = speed * math.sin(rel) * times
        s_lo, s_hi = fp.s_min_m + ds, fp.s_max_m + ds
        l_lo, l_hi = fp.lat_min_m + dl, fp.lat_max_m + dl
        inside = (s_hi > plan.s0_m) & (s_lo < plan.s3_m) & (l_hi > lat_lo_m) & (l_lo < lat_hi_m)
        return bool(np.any(inside))
