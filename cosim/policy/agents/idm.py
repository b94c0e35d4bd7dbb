"""The rule-based reference driver.

Follows the route's lane centreline, moving over to pass a standing obstacle where the space
beside it is free (cosim.policy.agents.nudge), and into another lane of the edge that carries
the route on when its own stands in a queue (cosim.policy.agents.queue_bypass). Where the
route changes lanes it keeps its lane until the target lane has a gap
(cosim.policy.agents.gap_acceptance). The Intelligent Driver Model sets its speed against the
nearest constraint ahead: a leader in the band it sweeps (a slow or stopping car, an obstacle
it cannot pass), a car in the lane its route changes into that it would meet over the lane
line (cosim.policy.agents.lane_change), the point where it waits for such a gap, the point
where it waits for traffic with priority (cosim.policy.agents.give_way), the edge of a
junction's conflict zone with a car that crosses its path there and would reach it first
(cosim.policy.agents.crossing), a pedestrian on its path, a red light (or an amber it can
stop for comfortably), or a stop sign it has not yet served (full stop, then go when the
junction is clear). It decides from the perceived actors and the map only.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon

from cosim.policy.agents.crossing import crossing_paths, crossing_yield_gap_m
from cosim.policy.agents.gap_acceptance import MIN_CHANGE_M, WAIT_MARGIN_M, HeldChange, gap_accepted
from cosim.policy.agents.give_way import (
    MARGIN_S,
    clear_time_s,
    give_ways,
    gives_way_now,
    priority_traffic_comes,
)
from cosim.policy.agents.junction_paths import Relation, route_junctions
from cosim.policy.agents.lane_change import SIDE_MARGIN_M, LaneChange, lane_changes, merge_leader
from cosim.policy.agents.nudge import STANDING_MPS, Footprint, NudgePlanner, footprints
from cosim.policy.agents.path import (
    LATERAL_RECOVERY_S,
    N_WAYPOINTS,
    OffsetPlan,
    trajectory_along_route,
)
from cosim.policy.agents.queue_bypass import queue_bypass
from cosim.policy.agents.squeeze import SqueezeZone, squeeze_zone
from cosim.policy.api import Observation, ScenarioContext, Trajectory
from cosim.world.geometry import box_corners, project_to_polyline, wrap_angle
from cosim.world.levels import HEADING_MATCH_RAD, apart_from_lanes
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute
from cosim.world.state import TICK_S, ActorKind, Actors

PROFILE_STEP_M = 1.0
CURVATURE_WINDOW_M = 4.0
CROSSWALK_MARGIN_M = 2.0  # a walking pedestrian this close to a crosswalk is about to use it
WALKING_MPS = 0.3  # slower, a pedestrian beside a crosswalk is standing there
QUEUE_MPS = 2.0  # a leader slower than this beyond a junction may not leave room to clear it
KERB_WAIT_S = 4.0  # a pedestrian who stands at the kerb this long is waiting, not crossing
STOP_LETTERS = frozenset("ru")  # red, red+amber
PAUSE_DECEL_MPS2 = 3.0  # a lane change under way stops for a closed gap at most this hard
YIELD_STOP_LETTERS = frozenset(
    "sO"
)  # right-on-red "stop then go", signal off: treat as a stop sign


@dataclass(frozen=True)
class IdmParams:
    max_accel_mps2: float = 1.5
    comfort_decel_mps2: float = 3.0
    min_gap_m: float = 2.0
    headway_s: float = 1.2
    exponent: float = 4.0
    max_lateral_accel_mps2: float = 2.0
    curve_decel_mps2: float = 1.5  # how gently it slows into a curve
    look_ahead_m: float = 70.0
    path_half_width_m: float = 1.6  # a pedestrian whose centre is this close to the path blocks it
    band_margin_m: float = 0.4  # a vehicle this close to the band the ego sweeps blocks it
    # ... but one standing inside a junction on a connection that gives way to the ego's (or
    # does not meet it) blocks only where its box is this close to the ego's own box.
    waiting_clearance_m: float = 0.2
    stop_line_margin_m: float = 0.5  # stop with the front bumper this far before the line
    line_min_gap_m: float = 0.3  # IDM standstill gap to a stop line (min_gap_m is for cars)
    stop_sign_wait_s: float = 1.0
    junction_clear_radius_m: float = 12.0
    junction_gap_s: float = 4.0  # a car that reaches the junction sooner is waited for
    # The ego this close to where its last plan put it goes on with that plan (the tracker
    # corrects the difference); farther, the plan starts again from where the ego is.
    stitch_tolerance_m: float = 0.5


def speed_profile(route: EgoRoute, params: IdmParams) -> tuple[np.ndarray, np.ndarray]:
    """(s (M,), desired speed (M,)) every PROFILE_STEP_M: the speed limit, at most
    sqrt(a_lat / curvature) in curves, and reachable from behind at the comfortable decel."""
    s = np.arange(0.0, route.length_m + PROFILE_STEP_M, PROFILE_STEP_M)
    s[-1] = min(s[-1], route.length_m)
    heading = np.unwrap([route.heading_at(float(x)) for x in s])
    window = max(1, int(round(CURVATURE_WINDOW_M / PROFILE_STEP_M)))
    kappa = np.abs(np.gradient(heading, s)) if len(s) > 1 else np.zeros(1)
    kappa = np.convolve(kappa, np.ones(window) / window, mode="same")  # smooth over a car length
    limit = np.array([route.speed_limit_at(float(x)) for x in s])
    v = np.minimum(limit, np.sqrt(params.max_lateral_accel_mps2 / np.maximum(kappa, 1e-6)))
    for i in range(len(s) - 2, -1, -1):  # brake into curves in time
        v[i] = min(v[i], np.sqrt(v[i + 1] ** 2 + 2 * params.curve_decel_mps2 * (s[i + 1] - s[i])))
    return s, np.maximum(v, 1.0)


class RouteCrosswalk(NamedTuple):
    """A crosswalk the route crosses: where it enters and leaves it (s), the area, the area
    grown by CROSSWALK_MARGIN_M, and the crossing's own signal ('' / -1 if unsignalled)."""

    s_enter_m: float
    s_leave_m: float
    area: Polygon
    near_area: Polygon
    tls_id: str
    link_index: int


def crosswalks_on_route(roadmap: RoadMap, route: EgoRoute) -> list[RouteCrosswalk]:
    """The crosswalks the route crosses, in route order."""
    path = LineString(route.centerline_m)
    out = []
    for crosswalk in roadmap.crosswalks:
        crossing = path.intersection(crosswalk.polygon)
        if crossing.is_empty:
            continue
        s = [path.project(Point(c)) for c in _coords(crossing)]
        out.append(
            RouteCrosswalk(
                min(s),
                max(s),
                crosswalk.polygon,
                crosswalk.polygon.buffer(CROSSWALK_MARGIN_M),
                crosswalk.tls_id,
                crosswalk.link_index,
            )
        )
    return sorted(out, key=lambda c: c.s_enter_m)


def _coords(geometry) -> list[tuple[float, float]]:
    parts = getattr(geometry, "geoms", [geometry])
    return [c for part in parts for c in part.coords]


class Leader(NamedTuple):
    """The nearest actor in the ego's way: gap from the ego's front, speed along the path,
    its index among the observed actors (-1: none)."""

    gap_m: float
    speed_mps: float
    index: int


class IdmAgent:
    name = "idm"
    drives_itself = False

    def __init__(self, params: IdmParams | None = None) -> None:
        self.params = params or IdmParams()
        self._context: ScenarioContext | None = None
        self._crosswalks: list[RouteCrosswalk] = []
        self._kerb_waited: set[int] = set()
        self._s_hint: float | None = None
        self._stop_served: set[int] = set()  # indices into route.links already stopped for
        self._stopped_since_s: float | None = None
        self._time_s = 0.0
        self._nudge: NudgePlanner | None = None

    def reset(self, context: ScenarioContext) -> None:
        self._context = context
        self._ego_length_m = float(context.ego_dims.length_m)
        self._ego_width_m = float(context.ego_dims.width_m)
        self._follow_route(context.route)
        self._kerb_waited: set[int] = set()  # crosswalks where standing pedestrians were waited for
        self._squeeze_zones: list[SqueezeZone] = []  # where the ego crawls past a waiting car
        self._left_lanes: set[str] = set()  # lanes left for a queue (agents.queue_bypass)
        self._s_hint = None
        self._lateral_anchor: tuple[float, float] | None = None  # (time, planned offset error)
        self._stop_served = set()
        self._stopped_since_s = None
        self._time_s = 0.0

    def _follow_route(self, route: EgoRoute, bypass: LaneChange | None = None) -> None:
        """Plan along this route from now on: the context's, or one moved into another lane
        (its path up to the ego is the old one's, so every s behind the ego, the served stop
        lines and crosswalks among them, keeps its place)."""
        roadmap = self._context.roadmap
        self._route = route
        self._nudge = NudgePlanner(roadmap, route, self._ego_length_m, self._ego_width_m)
        self._crosswalks = crosswalks_on_route(roadmap, route)
        self._profile_s_m, self._profile_mps = speed_profile(route, self.params)
        self._route_junctions = route_junctions(roadmap, route)
        changes = lane_changes(route, roadmap)
        if bypass is not None:  # its own span, not the edge-long blend lane_changes assumes
            changes = [c for c in changes if c.target_lane != bypass.target_lane] + [bypass]
        self._lane_changes = sorted(changes, key=lambda c: c.start_s_m)
        # The route's own lane changes wait for a gap (agents.gap_acceptance); a bypass
        # checked its lanes itself.
        self._changes_to_hold = [c for c in self._lane_changes if c is not bypass]
        self._held: HeldChange | None = None
        self._change_paused = False  # the held change, under way, waits for its gap again
        self._junctions = [(j.s_line_m, j.s_exit_m) for j in self._route_junctions]
        self._give_ways = give_ways(roadmap, route)
        self._crossing_paths = crossing_paths(roadmap, route, self._ego_width_m)

    # ---- constraints ahead ----------------------------------------------------------
    def _desired_speed(self, s_m: float) -> float:
        """The route's speed profile: limits lowered for curvature, braking into curves, and
        the crawl past a car that waits for the ego close beside the path (agents.squeeze)."""
        limit = float(np.interp(s_m, self._profile_s_m, self._profile_mps))
        for zone in self._squeeze_zones:
            limit = min(limit, zone.speed_cap_mps(s_m, self.params.comfort_decel_mps2))
        return limit

    def _leader_gap(
        self,
        obs: Observation,
        near: np.ndarray,
        prints: list[Footprint],
        s_front_m: float,
        plan: OffsetPlan | None,
    ) -> Leader:
        """The nearest actor in the band the ego sweeps ahead. near (M,) indexes the actors
        whose footprints prints holds."""
        route = self._route
        actors = obs.snapshot.actors
        best = Leader(np.inf, 0.0, -1)
        half_band = 0.5 * self._ego_width_m + self.params.band_margin_m
        for i, fp in zip(near, prints, strict=True):
            if actors.kind[i] == ActorKind.PEDESTRIAN:
                _, lat_a, _ = route.project(actors.xy_m[i], s_hint=s_front_m)
                if abs(lat_a) > self.params.path_half_width_m + 0.5:
                    continue
            else:
                offsets = plan.offset_at([fp.s_min_m, fp.s_max_m]) if plan else np.zeros(2)
                half = half_band
                waits = self._waits_beside_path(actors, i, fp)
                if waits:
                    half = 0.5 * self._ego_width_m + self.params.waiting_clearance_m
                if fp.lat_max_m < offsets.min() - half or fp.lat_min_m > offsets.max() + half:
                    continue
                if self._over_or_under(actors, i, fp):
                    continue
                if waits:  # it waits for the ego: edge past it where the boxes keep clear
                    corners = box_corners(
                        actors.xy_m[i], actors.heading_rad[i], actors.length_m[i], actors.width_m[i]
                    )[0]
                    zone = squeeze_zone(
                        route, plan, fp, corners, self._ego_length_m, self._ego_width_m
                    )
                    if zone is not None:
                        self._squeeze_zones.append(zone)
                        continue
            gap = fp.s_min_m - s_front_m
            if -actors.length_m[i] < gap < best.gap_m:
                path_heading = route.heading_at(float(np.clip(fp.s_min_m, 0.0, route.length_m)))
                along = actors.speed_mps[i] * np.cos(actors.heading_rad[i] - path_heading)
                best = Leader(max(gap, 0.0), max(along, 0.0), int(i))
        return best

    def _over_or_under(self, actors: Actors, i: int, fp: Footprint) -> bool:
        """Whether vehicle i crosses the route on a bridge above it or in a tunnel below
        (cosim.world.levels): in the band seen from above, in no one's way."""
        route = self._route
        s_m = float(np.clip(0.5 * (fp.s_min_m + fp.s_max_m), 0.0, route.length_m))
        heading = float(actors.heading_rad[i])
        across = abs(abs(wrap_angle(heading - route.heading_at(s_m))) - 0.5 * np.pi)
        if across >= 0.5 * np.pi - HEADING_MATCH_RAD:  # along the route: never on a bridge
            return False
        xy = actors.xy_m[i]
        return apart_from_lanes(self._context.roadmap, [route.lane_at(s_m)], xy, heading, xy)

    def _waits_beside_path(self, actors: Actors, i: int, fp: Footprint) -> bool:
        """Whether vehicle i stands inside a junction of the route on a connection that gives
        way to the ego's there, or does not meet it (cosim.policy.agents.junction_paths): it stays
        where it is while the ego passes, so only its box counts, not the band's margin."""
        if actors.speed_mps[i] >= STANDING_MPS:
            return False
        heading = float(actors.heading_rad[i])
        front = actors.xy_m[i] + 0.5 * actors.length_m[i] * np.array(
            [np.cos(heading), np.sin(heading)]
        )
        for junction in self._route_junctions:
            if fp.s_max_m < junction.s_line_m or fp.s_min_m > junction.s_exit_m:
                continue
            found = junction.relations(front, heading)
            if found:
                return found <= {Relation.EGO_FIRST, Relation.APART}
        return False

    def _junction_clear(self, obs: Observation, junction_xy_m: np.ndarray) -> bool:
        """No one moving in the junction, and no one who would reach it within
        junction_gap_s (heading for it): the gap a car standing at a stop sign accepts."""
        actors = obs.snapshot.actors
        if len(actors) == 0:
            return True
        p = self.params
        to_junction = junction_xy_m - actors.xy_m  # (N, 2)
        d = np.linalg.norm(to_junction, axis=1)
        moving = actors.speed_mps > 0.3
        if np.any((d < p.junction_clear_radius_m) & moving):
            return False
        heading = np.stack([np.cos(actors.heading_rad), np.sin(actors.heading_rad)], axis=1)
        closing_mps = actors.speed_mps * np.sum(heading * to_junction, axis=1) / np.maximum(d, 1e-6)
        arrives_s = (d - p.junction_clear_radius_m) / np.maximum(closing_mps, 1e-6)
        coming = moving & (closing_mps > 1.0) & (arrives_s < p.junction_gap_s)
        return not bool(np.any(coming & (actors.kind != ActorKind.PEDESTRIAN)))

    def _stop_line_gap(self, obs: Observation, s_front_m: float) -> float:
        """Gap to the first stop line the ego must stop at (inf if none)."""
        p = self.params
        route = self._route
        v = obs.ego.speed_mps
        for idx, (s_line, link) in enumerate(route.links):
            dist = s_line - s_front_m
            if dist < -0.5 or dist > p.look_ahead_m:
                continue
            letter = obs.snapshot.lights.letter(link.tls_id, link.link_index) if link.tls_id else ""
            gap = max(dist - p.stop_line_margin_m, 0.0)
            if letter in STOP_LETTERS:
                return gap
            # Amber, or a signal it cannot read ("?"): stop if that is comfortable.
            if letter in ("y", "?") and v * v / (2 * p.comfort_decel_mps2) <= dist:
                return gap
            if (link.is_stop_sign or letter in YIELD_STOP_LETTERS) and idx not in self._stop_served:
                if dist < p.stop_line_margin_m + 2.0 and v < 0.1:
                    since = (
                        self._stopped_since_s if self._stopped_since_s is not None else self._time_s
                    )
                    if self._time_s - since >= p.stop_sign_wait_s and self._junction_clear(
                        obs, link.stop_xy_m
                    ):
                        self._stop_served.add(idx)
                        continue
                return gap
        return np.inf

    def _crosswalk_gap(self, obs: Observation, s_front_m: float) -> float:
        """Gap to the first crosswalk ahead with a pedestrian on it, or beside it (inf if
        none). Pedestrians who stand beside a crossing whose own signal is red wait for that
        signal, not for the ego: it yields only to those on it or walking. At a crossing
        without a signal, those who stand beside it while the ego stood KERB_WAIT_S for them
        wait for something else: from then on, at that crosswalk, the ego yields only to
        those on it or walking."""
        actors = obs.snapshot.actors
        is_walker = actors.kind == ActorKind.PEDESTRIAN if len(actors) else np.zeros(0, bool)
        walkers = actors.xy_m[is_walker] if len(actors) else np.zeros((0, 2))
        if len(walkers) == 0:
            return np.inf
        walking = actors.speed_mps[is_walker] >= WALKING_MPS
        waited = self._stopped_since_s is not None and (
            self._time_s - self._stopped_since_s >= KERB_WAIT_S
        )
        lights = obs.snapshot.lights
        for idx, cw in enumerate(self._crosswalks):
            if cw.s_leave_m < s_front_m or cw.s_enter_m - s_front_m > self.params.look_ahead_m:
                continue
            on = shapely.contains_xy(cw.area, walkers[:, 0], walkers[:, 1])
            near = shapely.contains_xy(cw.near_area, walkers[:, 0], walkers[:, 1])
            if not np.any(on | near):
                continue
            crossing = bool(np.any(on | (near & walking)))
            held_by_their_signal = (
                bool(cw.tls_id) and lights.letter(cw.tls_id, cw.link_index) in STOP_LETTERS
            )
            if not crossing and held_by_their_signal:
                continue
            if waited and not crossing:
                self._kerb_waited.add(idx)
            if crossing or idx not in self._kerb_waited:
                stop_at = cw.s_enter_m - CROSSWALK_MARGIN_M - self.params.stop_line_margin_m
                return max(stop_at - s_front_m, 0.0)
        return np.inf

    def _blocked_junction_gap(
        self, s_front_m: float, v_mps: float, lead_gap_m: float, lead_v_mps: float
    ) -> float:
        """Gap to the stop line of a junction ahead whose far side a slow leader blocks
        (inf if none): the ego waits before the line rather than stopping inside the
        junction, across the paths of crossing traffic. Only while it can still stop there
        comfortably; a car already too close drives on behind its leader."""
        p = self.params
        if not np.isfinite(lead_gap_m) or lead_v_mps >= QUEUE_MPS:
            return np.inf
        lead_rear_s = s_front_m + lead_gap_m
        for s_line, s_exit in self._junctions:
            dist = s_line - s_front_m
            if dist < 0.0 or dist > p.look_ahead_m:
                continue
            blocked = s_line < lead_rear_s < s_exit + self._ego_length_m + p.min_gap_m
            can_stop = v_mps * v_mps / (2 * p.comfort_decel_mps2) <= dist
            if blocked and can_stop:
                return max(dist - p.stop_line_margin_m, 0.0)
            break  # only the next junction matters
        return np.inf

    def _give_way_gap(self, obs: Observation, near: np.ndarray, s_front_m: float) -> float:
        """Gap to where the ego waits for traffic with priority at the next junction whose
        link gives way (agents.give_way); inf if none comes before the ego has cleared the
        junction, or the ego is past its waiting point or can no longer stop there."""
        p = self.params
        # Past a waiting point the ego is committed: only the next one ahead matters.
        gw = next(
            (g for g in self._give_ways if s_front_m <= g.wait_s_m + p.stop_line_margin_m), None
        )
        if gw is None:
            return np.inf
        s_line, link = self._route.links[gw.link_index]
        letter = obs.snapshot.lights.letter(link.tls_id, link.link_index) if link.tls_id else ""
        if s_line - s_front_m > p.look_ahead_m or not gives_way_now(link, letter):
            return np.inf
        v = float(obs.ego.speed_mps)
        dist = gw.wait_s_m - s_front_m
        if v * v / (2 * p.comfort_decel_mps2) > dist:
            return np.inf  # too late to stop there: go on
        to_clear_m = gw.exit_s_m - s_front_m + self._ego_length_m
        within_s = clear_time_s(to_clear_m, v, p.max_accel_mps2) + MARGIN_S
        actors = obs.snapshot.actors
        if priority_traffic_comes(self._context.roadmap, gw, actors, near, within_s):
            return max(dist - p.stop_line_margin_m, 0.0)
        return np.inf

    def _crossing_gap(self, obs: Observation, near: np.ndarray, s_front_m: float) -> float:
        """Gap to where the ego stands for a car crossing its path inside a junction ahead
        (or the one it is in), once that car is past its own waiting point
        (agents.crossing); inf if none."""
        p = self.params
        paths = []
        for (s_line, _), (_, s_exit), junction_paths in zip(
            self._route.links, self._junctions, self._crossing_paths, strict=True
        ):
            if s_line - s_front_m > p.look_ahead_m:
                break
            if s_exit + self._ego_length_m >= s_front_m:  # not cleared yet
                paths.extend(junction_paths)
        if not paths:
            return np.inf
        return crossing_yield_gap_m(
            paths,
            obs.snapshot.actors,
            near,
            s_front_m,
            float(obs.ego.speed_mps),
            self._ego_length_m,
            p.max_accel_mps2,
            p.comfort_decel_mps2,
        )

    # ---- lane changes into a gap ----------------------------------------------------
    def _hold_lane_change(
        self, obs: Observation, near: np.ndarray, s_m: float
    ) -> HeldChange | None:
        """The route lane change held back or being made now (agents.gap_acceptance), if
        any: it is released where the target lane has a gap, and paused (the ego stands)
        while under way wherever that gap has closed and the ego can still stop short."""
        held = self._held
        self._change_paused = False
        if held is not None and s_m > held.change.end_s_m:
            self._held = held = None
        if held is None:
            held = self._next_change_to_hold(s_m, float(obs.ego.speed_mps))
        if held is None or s_m < held.change.start_s_m - 1.0:
            return held
        ego = obs.ego
        if held.released:
            # SUMO's cars make no room for a change they do not see (the ego is in their
            # lane for them only once its centre is): while the ego can still stop short of
            # the target lane, it waits where it is whenever the gap closes.
            can_pause = self._can_pause(held, s_m, ego.xy_m, float(ego.speed_mps))
            self._change_paused = can_pause and not self._gap_now(obs, near, held, s_m)
            return held
        if self._gap_now(obs, near, held, s_m):
            released = held.release_at(max(s_m, held.change.start_s_m), float(ego.speed_mps))
            if released is not None:
                self._held = held = released
        return held

    def _gap_now(self, obs: Observation, near: np.ndarray, held: HeldChange, s_m: float) -> bool:
        ego = obs.ego
        return gap_accepted(
            self._context.roadmap,
            list(held.frames),
            obs.snapshot.actors,
            near,
            ego.xy_m,
            float(ego.speed_mps),
            self._desired_speed(s_m),
            self._ego_length_m,
            lambda v, v0, gap, v_lead: self._idm_accel(v, v0, gap, v_lead, self.params.min_gap_m),
        )

    def _can_pause(self, held: HeldChange, s_m: float, xy_m: np.ndarray, v_mps: float) -> bool:
        """Whether the ego, braking now at PAUSE_DECEL_MPS2, stands before its box comes
        within SIDE_MARGIN_M of a car centred in the target lane (on its plan, and where it
        is: the tracker may run ahead of the plan)."""
        target = self._context.roadmap.lanes[held.change.target_lane]
        _, lateral_m, _ = project_to_polyline(target.centerline_m, target.s_m, xy_m)
        s_stop = s_m + v_mps * v_mps / (2.0 * PAUSE_DECEL_MPS2)
        planned_m = held.clearance_to_target_m(s_stop, self._ego_width_m)
        return min(planned_m, abs(lateral_m) - self._ego_width_m) > SIDE_MARGIN_M

    def _next_change_to_hold(self, s_m: float, v_mps: float) -> HeldChange | None:
        """Begin to hold the next route lane change within reach, where its edge has room
        to wait and then move over; others keep the route's own path."""
        while self._changes_to_hold and self._changes_to_hold[0].end_s_m <= s_m:
            self._changes_to_hold.pop(0)
        if not self._changes_to_hold:
            return None
        change = self._changes_to_hold[0]
        if change.start_s_m - s_m > max(10.0, 2.0 * v_mps):
            return None
        self._changes_to_hold.pop(0)
        room_m = change.end_s_m - max(s_m, change.start_s_m)
        if float(change.progress_at(s_m)) > 0.02 or room_m < 2 * MIN_CHANGE_M + WAIT_MARGIN_M:
            return None
        self._held = HeldChange.of(self._context.roadmap, self._route, change)
        return self._held

    def _changes_now(self) -> list[LaneChange]:
        """The lane changes the ego may meet a car over: a held change where it is made."""
        held = self._held
        if held is None:
            return self._lane_changes
        others = [c for c in self._lane_changes if c is not held.change]
        return [*others, held.as_lane_change()] if held.released else others

    def _lane_change_wait_gap(self, s_m: float) -> float:
        """Gap from the ego's front to where it waits for a gap in the target lane (inf
        unless a change is held)."""
        held = self._held
        if held is not None and self._change_paused:
            return 0.0
        if held is None or held.released:
            return np.inf
        return max(held.wait_s_m - s_m, 0.0)

    # ---- the model ------------------------------------------------------------------
    def _idm_accel(self, v: float, v0: float, gap: float, v_lead: float, min_gap: float) -> float:
        p = self.params
        s_star = min_gap + max(
            0.0,
            v * p.headway_s
            + v * (v - v_lead) / (2 * np.sqrt(p.max_accel_mps2 * p.comfort_decel_mps2)),
        )
        free = 1.0 - (v / v0) ** p.exponent
        interaction = (s_star / max(gap, 0.1)) ** 2 if np.isfinite(gap) else 0.0
        return p.max_accel_mps2 * (free - interaction)

    def act(self, observation: Observation) -> Trajectory:
        assert self._context is not None, "reset() first"
        self._time_s = observation.snapshot.time_s
        self._squeeze_zones = []  # found again each tick by _leader_gap
        ego = observation.ego
        route = self._route
        s, lateral, _ = route.project(ego.xy_m, s_hint=self._s_hint)
        self._s_hint = s
        s_front = s + self._ego_length_m / 2
        if ego.speed_mps < 0.1:
            if self._stopped_since_s is None:
                self._stopped_since_s = self._time_s
        else:
            self._stopped_since_s = None

        actors = observation.snapshot.actors
        distance = np.linalg.norm(actors.xy_m - ego.xy_m, axis=1) if len(actors) else np.zeros(0)
        near = np.flatnonzero(distance < self.params.look_ahead_m + 10.0)
        near_actors = actors.select(np.isin(np.arange(len(actors)), near))
        prints = footprints(near_actors, route, s)

        def corridor_actors() -> tuple[Actors, list[Footprint]]:
            wide = actors.select(distance < self._nudge.params.corridor_range_m)
            return wide, footprints(wide, route, s)

        plan: OffsetPlan | None = self._nudge.update(
            near_actors, s, float(ego.speed_mps), prints, corridor_actors
        )
        held = self._hold_lane_change(observation, near, s)
        if plan is None:
            plan = held
        leader = self._leader_gap(observation, near, prints, s_front, plan)
        if plan is None and np.isfinite(leader.gap_m):
            bypass = queue_bypass(
                self._context.roadmap,
                route,
                actors,
                near,
                leader.index,
                s,
                float(ego.speed_mps),
                self._ego_length_m,
                leader.gap_m,
                self._left_lanes,
            )
            if bypass is not None:  # a lane that stands: move into one that drives on
                self._left_lanes.add(bypass.left_lane)
                self._follow_route(bypass.route, bypass.change)
                self._lateral_anchor = None
                return self.act(observation)
        lead_gap, lead_v = leader.gap_m, leader.speed_mps
        merge_gap, merge_v = merge_leader(
            self._changes_now(),
            route,
            self._context.roadmap,
            actors,
            near,
            s,
            float(ego.speed_mps),
            self._ego_length_m,
            self._ego_width_m,
        )
        if merge_gap < lead_gap:  # a car in the lane the route moves into: let it pass
            lead_gap, lead_v = merge_gap, merge_v
        line_gap = min(
            self._stop_line_gap(observation, s_front),
            self._crosswalk_gap(observation, s_front),
            self._blocked_junction_gap(s_front, float(ego.speed_mps), lead_gap, lead_v),
            self._lane_change_wait_gap(s),
            self._give_way_gap(observation, near, s_front),
            self._crossing_gap(observation, near, s_front),
        )
        if lead_gap <= line_gap:
            gap, v_lead, min_gap = lead_gap, lead_v, self.params.min_gap_m
        else:
            gap, v_lead, min_gap = line_gap, 0.0, self.params.line_min_gap_m
        # Integrate the IDM forward over the horizon, the constraint moving at its own speed.
        speeds = np.empty(N_WAYPOINTS)
        v = float(ego.speed_mps)
        s_k = s
        for k in range(N_WAYPOINTS):
            a = self._idm_accel(v, self._desired_speed(s_k), gap, v_lead, min_gap)
            # The curve speeds are a limit, not only a wish: the IDM's free term alone runs
            # ~20 % over a profile that falls at the curve deceleration.
            v_profile = self._desired_speed(s_k + v * TICK_S)
            a = min(a, max((v_profile - v) / TICK_S, -self.params.comfort_decel_mps2))
            a = float(np.clip(a, -8.0, self.params.max_accel_mps2))
            v_next = max(v + a * TICK_S, 0.0)
            gap += (v_lead - 0.5 * (v + v_next)) * TICK_S
            s_k += 0.5 * (v + v_next) * TICK_S
            v = v_next
            speeds[k] = v
        if np.isfinite(line_gap) and line_gap <= 0.3 and lead_gap > line_gap:
            speeds[:] = 0.0  # hold at the line
        lateral = self._stitched_lateral(s, lateral, plan)
        return trajectory_along_route(route, s, lateral, speeds, lateral_plan=plan)

    def _stitched_lateral(self, s_m: float, lateral_m: float, plan: OffsetPlan | None) -> float:
        """The lateral offset the new plan starts from: where the last plan put the ego now
        while the ego is within stitch_tolerance_m of it, else where the ego is. Starting each
        plan from the measured offset would leave the tracker nothing to correct, and its small
        errors would add up tick by tick (0.8 m in a 5 m radius turn)."""
        target = float(plan.offset_at(s_m)) if plan is not None else 0.0
        error = lateral_m - target
        if self._lateral_anchor is not None:
            t0, e0 = self._lateral_anchor
            planned = e0 * float(np.exp(-(self._time_s - t0) / LATERAL_RECOVERY_S))
            if abs(error - planned) <= self.params.stitch_tolerance_m:
                return target + planned
        self._lateral_anchor = (self._time_s, error)
        return lateral_m
