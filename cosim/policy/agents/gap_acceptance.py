"""Changing lanes into a gap (idm).

Where the route's lanes do not chain through a junction, its path blends from one lane of an
edge into the next (cosim.world.route). Driven as drawn, that blend takes the ego over the lane
line wherever it happens to be, beside a car in the target lane or just ahead of one. So idm
holds each such change: it keeps to the lane it arrived in (an offset from the route's path)
until the target lane has a gap, which is the test of MOBIL's safety criterion on the
Intelligent Driver Model: neither the ego behind the car it would follow, nor the car that
would follow it, needs to brake harder than a safe deceleration, and no car is beside it. Then
it moves over in a span its speed allows. A change not yet made holds the ego at a point far
enough before the edge's end to move over from a standstill, where it waits for a gap.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace

import numpy as np

from cosim.policy.agents.lane_change import MIN_CHANGE_M, LaneChange, change_length_m
from cosim.policy.agents.path import offset_slope
from cosim.world.geometry import project_to_polyline, smoothstep
from cosim.world.levels import along_lane
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute
from cosim.world.state import ActorKind, Actors

WAIT_MARGIN_M = 1.0  # a change from the waiting point ends this far before the edge's end
SAFE_DECEL_MPS2 = 2.5  # neither the ego nor its new follower brakes harder for the change
INTO_LANE_M = 0.2  # a box that reaches less far over a lane line leaves the lane free

# ego speed, desired speed, gap, leader speed -> the Intelligent Driver Model's acceleration
Accel = Callable[[float, float, float, float], float]


@dataclass(frozen=True)
class LaneFrame:
    """Distance along a lane, extended over the lanes that lead into it and those it leads
    to: each lane's start on that axis (m; negative for the lanes before it)."""

    lane_id: str
    start_m: dict[str, float]

    @staticmethod
    def of(roadmap: RoadMap, lane_id: str) -> LaneFrame:
        start = {lane_id: 0.0}
        for link in roadmap.links_to_lane(lane_id):
            x = 0.0
            for lane in reversed([link.from_lane, *link.via_lane_ids]):
                if lane in roadmap.lanes:
                    x -= float(roadmap.lanes[lane].s_m[-1])
                    start.setdefault(lane, x)
        for link in roadmap.links_from_lane(lane_id):
            x = float(roadmap.lanes[lane_id].s_m[-1])
            for lane in [*link.via_lane_ids, link.to_lane]:
                if lane in roadmap.lanes:
                    start.setdefault(lane, x)
                    x += float(roadmap.lanes[lane].s_m[-1])
        return LaneFrame(lane_id, start)

    def position_m(self, roadmap: RoadMap, actors: Actors, i: int) -> float | None:
        """Where vehicle i is on this axis, or None where its box reaches into none of the
        frame's lanes (or it drives across them)."""
        xy = actors.xy_m[i]
        reach = 0.5 * float(actors.width_m[i])
        for lane_id in roadmap.lanes_near(xy, reach):
            if lane_id not in self.start_m:
                continue
            lane = roadmap.lanes[lane_id]
            on = along_lane(lane, xy, float(actors.heading_rad[i]))
            if (
                on is not None
                and abs(on[1]) < 0.5 * (lane.width_m + actors.width_m[i]) - INTO_LANE_M
            ):
                return self.start_m[lane_id] + on[0]
        return None

    def vehicles(
        self, roadmap: RoadMap, actors: Actors, near: np.ndarray
    ) -> Iterator[tuple[int, float]]:
        """(index, position on this axis) of each vehicle among near in the frame's lanes."""
        for i in near:
            if actors.kind[i] == ActorKind.PEDESTRIAN:
                continue
            x = self.position_m(roadmap, actors, i)
            if x is not None:
                yield int(i), x


def gap_accepted(
    roadmap: RoadMap,
    frames: list[LaneFrame],
    actors: Actors,
    near: np.ndarray,
    ego_xy_m: np.ndarray,
    ego_speed_mps: float,
    ego_desired_mps: float,
    ego_length_m: float,
    accel: Accel,
) -> bool:
    """Whether the ego may move over now into the frames' lanes (the target lane, and any
    crossed on the way): no vehicle beside it there, and neither it behind its new leader nor
    a new follower behind it would brake harder than SAFE_DECEL_MPS2 (each vehicle's
    desired speed taken as the lane's limit). near: indices of the actors close enough to
    matter."""
    for frame in frames:
        lane = roadmap.lanes[frame.lane_id]
        x_ego, _, _ = project_to_polyline(lane.centerline_m, lane.s_m, ego_xy_m)
        ego_front, ego_rear = x_ego + 0.5 * ego_length_m, x_ego - 0.5 * ego_length_m
        for i, x in frame.vehicles(roadmap, actors, near):
            v = max(float(actors.speed_mps[i]), 0.0)
            front, rear = x + 0.5 * float(actors.length_m[i]), x - 0.5 * float(actors.length_m[i])
            if rear >= ego_front:  # a leader to follow
                if accel(ego_speed_mps, ego_desired_mps, rear - ego_front, v) < -SAFE_DECEL_MPS2:
                    return False
            elif front <= ego_rear:  # a follower, who would follow the ego
                desired = max(lane.speed_limit_mps, v)
                if accel(v, desired, ego_rear - front, ego_speed_mps) < -SAFE_DECEL_MPS2:
                    return False
            else:
                return False  # beside the ego
    return True


@dataclass(frozen=True)
class HeldChange:
    """A route lane change held back: the ego's offset from the route's path that keeps it on
    the lane it arrived in until release_s_m, then moves it over in span_m (a smoothstep) onto
    the target lane, where the route's path joins it by the change's end. An offset plan like
    cosim.policy.agents.nudge.LateralPlan."""

    change: LaneChange
    frames: tuple[LaneFrame, ...]  # the target lane and any crossed on the way
    s_m: np.ndarray  # (K,) route s over the change
    to_arrival_m: np.ndarray  # (K,) offset from the route's path to the arrival lane's centre
    to_target_m: np.ndarray  # (K,) ... and to the target lane's
    release_s_m: float = math.inf
    span_m: float = MIN_CHANGE_M
    obstacle_ids: frozenset[str] = frozenset()

    @staticmethod
    def of(roadmap: RoadMap, route: EgoRoute, change: LaneChange) -> HeldChange:
        arrival = roadmap.lanes[route.lane_at(change.start_s_m + 1e-3)]
        target = roadmap.lanes[change.target_lane]
        lo, hi = sorted((arrival.index, target.index))
        crossed = [
            ln
            for ln in roadmap.edge_lanes[target.edge_id]
            if lo <= roadmap.lanes[ln].index <= hi and ln != arrival.id
        ]
        span_m = change.end_s_m - change.start_s_m
        s = np.linspace(change.start_s_m, change.end_s_m, int(span_m) + 2)
        to_lane = []
        for lane in (arrival, target):
            lateral = [
                project_to_polyline(lane.centerline_m, lane.s_m, route.point_at(float(x)))[1]
                for x in s
            ]
            to_lane.append(-np.asarray(lateral))  # the route's point is lateral left of the lane
        frames = tuple(LaneFrame.of(roadmap, ln) for ln in crossed)
        return HeldChange(change, frames, s, to_lane[0], to_lane[1])

    @property
    def released(self) -> bool:
        return math.isfinite(self.release_s_m)

    @property
    def wait_s_m(self) -> float:
        """Where the ego's centre waits for a gap: room for a change from a standstill."""
        return self.change.end_s_m - MIN_CHANGE_M - WAIT_MARGIN_M

    def release_at(self, s_m: float, speed_mps: float) -> HeldChange | None:
        """The change moving over from s_m, or None where the edge has no room for it."""
        room_m = self.change.end_s_m - WAIT_MARGIN_M - s_m
        span = min(change_length_m(self.change.lanes_apart_m, speed_mps), room_m)
        if span < MIN_CHANGE_M - 1e-6:
            return None
        return replace(self, release_s_m=s_m, span_m=span)

    def moved_over(self, s_m: np.ndarray | float) -> np.ndarray:
        """How far over the ego is at s (0: on the arrival lane, 1: on the target lane)."""
        s = np.asarray(s_m, dtype=float)
        if not self.released:
            return np.zeros_like(s)
        return smoothstep((s - self.release_s_m) / self.span_m)

    def offset_at(self, s_m: np.ndarray | float) -> np.ndarray:
        s = np.asarray(s_m, dtype=float)
        w = self.moved_over(s)
        arrival = np.interp(s, self.s_m, self.to_arrival_m)
        return (1.0 - w) * arrival + w * np.interp(s, self.s_m, self.to_target_m)

    def slope_at(self, s_m: np.ndarray | float) -> np.ndarray:
        return offset_slope(self.offset_at, s_m)

    def clearance_to_target_m(self, s_m: float, ego_width_m: float) -> float:
        """Side clearance at s between the ego's box on this plan and a car of its width
        centred in the target lane (negative: they overlap)."""
        apart = abs(float(self.offset_at(s_m)) - float(np.interp(s_m, self.s_m, self.to_target_m)))
        return apart - ego_width_m

    def as_lane_change(self) -> LaneChange:
        """The change as the ego now makes it (for cosim.policy.agents.lane_change)."""
        return LaneChange(
            self.release_s_m,
            self.release_s_m + self.span_m,
            self.change.target_lane,
            self.change.lanes_apart_m,
        )
