"""Off-road: the ego footprint outside the road map's drivable area.

A tick is off-road when some corner of the ego box lies more than OFF_ROAD_TOLERANCE_M outside
the drivable area (lanes that admit cars plus the junction areas they meet). Judged on the
four corners: the footprint is convex and road edges are smooth at the ego's scale.
Ticks after the route is complete are not judged: routes often end where the map ends, and the
ego's nose may poke past a dead end on the episode's last tick.
"""

from __future__ import annotations

import numpy as np

from cosim.metrics.progress import completion_tick
from cosim.metrics.registry import Event, MetricOutput, register
from cosim.metrics.view import EpisodeView
from cosim.world.geometry import box_corners
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute

OFF_ROAD_TOLERANCE_M = 0.1  # absorbs lane-edge rounding and a wheel touching the line


def distance_outside_m(view: EpisodeView) -> np.ndarray:
    """(T,) max distance of the ego corners from the drivable area, 0 when all are on it."""
    corners = view.ego_corners_m  # (T, 4, 2)
    roadmap = view.log.roadmap
    inside = roadmap.is_drivable_xy(corners.reshape(-1, 2)).reshape(-1, 4).all(axis=1)
    out = np.zeros(view.n_ticks)
    for t in np.nonzero(~inside)[0]:  # only the ticks with a corner off the area pay the query
        out[t] = roadmap.distance_outside_drivable_m(corners[t])
    return out


def route_box_outside_m(
    roadmap: RoadMap,
    route: EgoRoute,
    length_m: float,
    width_m: float,
    shift_m: float = 0.0,
    step_m: float = 0.5,
) -> float:
    """Largest distance off the drivable area of a box placed on the route's path every step_m
    (3 m clear of its ends), or shift_m to the path's left: what the area leaves a car that
    keeps to its route, or to within shift_m of it."""
    s = np.arange(3.0, route.length_m - 3.0, step_m)
    if not len(s):
        return 0.0
    heading = np.array([route.heading_at(x) for x in s])
    left = np.stack([-np.sin(heading), np.cos(heading)], axis=1)
    xy = np.array([route.point_at(x) for x in s]) + shift_m * left
    corners = box_corners(xy, heading, np.full(len(s), length_m), np.full(len(s), width_m))
    inside = roadmap.is_drivable_xy(corners.reshape(-1, 2)).reshape(-1, 4).all(axis=1)
    return max(
        (roadmap.distance_outside_drivable_m(corners[i]) for i in np.flatnonzero(~inside)),
        default=0.0,
    )


@register("off_road")
def off_road(view: EpisodeView) -> MetricOutput:
    dist = distance_outside_m(view)
    done = completion_tick(view)
    if done is not None:
        dist[done + 1 :] = 0.0
    off = dist > OFF_ROAD_TOLERANCE_M
    events: list[Event] = []
    if off.any():
        t = int(np.argmax(off))
        events.append(
            Event.make(
                "off_road",
                view.time_s[t],
                view.ego_xy_m[t],
                distance_outside_m=float(dist[t]),
                max_distance_outside_m=float(dist.max()),
            )
        )
    return MetricOutput(
        {
            "off_road_s": float(off.sum()) * view.tick_s,
            "off_road_max_m": float(dist.max()) if len(dist) else 0.0,
        },
        events,
    )
