"""The stop signs on the ego's route as the ego faces them: to be served, or served.

A stop sign asks for a full stop, then for going on when the junction is clear (SUMO's junction
model serves it the same way). Its state follows the judge's own rule (cosim.world.stop_rule): the
stop is made once the ego stood, front within the line's window, at a tick the history holds.
Until then the sign is drawn like a signal showing 's' (stop, then go) on its approach lane and
through the junction, and its stop line is drawn; from then on like one showing 'g' (green,
yield to priority traffic), and the line is cleared. Drawn unchanged, a car standing at the
line would look the same before its stop and after it (docs/raster.md, "Stop signs").
"""

from __future__ import annotations

from collections.abc import Sequence

import cv2
import numpy as np

from cosim.observe.history import History
from cosim.raster import config as cfg
from cosim.raster.config import RasterConfig
from cosim.raster.transform import SHIFT_BITS, apply, to_fixed
from cosim.world.roadmap import Link, RoadMap
from cosim.world.route import EgoRoute
from cosim.world.stop_rule import FULL_STOP_MPS, in_stop_window

TO_SERVE_LEVEL = cfg.LIGHT_LEVELS["s"]
SERVED_LEVEL = cfg.LIGHT_LEVELS["g"]
_ERASE_MARGIN_PX = 2  # a served stop line is cleared over a band this much wider than drawn
_NEVER = np.inf
_CACHE_SIZE = 256


class RouteStopSigns:
    """The stop-sign links of one ego route, with the lanes their state is drawn on."""

    def __init__(self, roadmap: RoadMap, route: EgoRoute, config: RasterConfig) -> None:
        self.config = config
        self.route = route
        self.links: list[tuple[float, Link]] = [(s, lk) for s, lk in route.links if lk.is_stop_sign]
        # Per link: its approach lane and internal lanes, one polyline each.
        self._lanes_m = [
            [roadmap.lanes[lk.from_lane].centerline_m]
            + [roadmap.lanes[v].centerline_m for v in lk.via_lane_ids if v in roadmap.lanes]
            for _, lk in self.links
        ]
        # Route s of ego centres by position: a standing ego is projected once, not every frame.
        self._s_by_xy: dict[tuple[float, float], float] = {}

    def _centre_s(self, xy_m: np.ndarray) -> float:
        key = (float(xy_m[0]), float(xy_m[1]))
        s = self._s_by_xy.get(key)
        if s is None:
            if len(self._s_by_xy) >= _CACHE_SIZE:
                self._s_by_xy.clear()
            s = self._s_by_xy[key] = self.route.project(xy_m)[0]
        return s

    def served_since_s(self, history: History, ego_length_m: float) -> np.ndarray:
        """(L,) per link the earliest history time its stop was made, inf where not (yet)."""
        out = np.full(len(self.links), _NEVER)
        if not self.links:
            return out
        standing = [(t, e) for t, e in history.timed_ego_states() if e.speed_mps < FULL_STOP_MPS]
        for t, ego in standing:  # oldest first: the first hit per link is its earliest
            front_s = self._centre_s(ego.xy_m) + 0.5 * ego_length_m
            for i, (line_s, _) in enumerate(self.links):
                if out[i] == _NEVER and in_stop_window(front_s, line_s):
                    out[i] = t
        return out

    def draw_states(
        self,
        planes: Sequence[np.ndarray],
        frame_times_s: Sequence[float],
        served_since_s: np.ndarray,
        raster_from_world: np.ndarray,
    ) -> None:
        """Each light frame: the signs' lanes at TO_SERVE_LEVEL, or SERVED_LEVEL from the time
        the stop was made."""
        if not self.links:
            return
        width_px = self.config.px(self.config.lane_centre_width_m)
        lines = [[to_fixed(apply(raster_from_world, p)) for p in lanes] for lanes in self._lanes_m]
        for plane, t in zip(planes, frame_times_s, strict=True):
            for pts, since in zip(lines, served_since_s, strict=True):
                level = SERVED_LEVEL if since <= t else TO_SERVE_LEVEL
                cv2.polylines(plane, pts, False, level, width_px, cv2.LINE_8, SHIFT_BITS)

    def clear_served_lines(
        self, plane: np.ndarray, served: np.ndarray, raster_from_world: np.ndarray
    ) -> None:
        """Clear the stop-sign marking of the served links' stop lines from the markings plane
        (other approaches' lines stay)."""
        links = [lk for (_, lk), yes in zip(self.links, served, strict=True) if yes]
        if not links:
            return
        c = self.config
        mask = np.zeros_like(plane)
        lines = [to_fixed(apply(raster_from_world, lk.stop_line_m)) for lk in links]
        width_px = c.px(c.stop_line_width_m) + 2 * _ERASE_MARGIN_PX
        cv2.polylines(mask, lines, False, 1, width_px, cv2.LINE_8, SHIFT_BITS)
        plane[(mask > 0) & (plane == cfg.MARK_STOP_SIGN)] = 0
