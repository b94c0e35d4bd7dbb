"""The ChauffeurNet input frame: (C, H, W) uint8 in the ego's view, from a History."""

from __future__ import annotations

from collections.abc import Iterable

import cv2
import numpy as np

from cosim.episode import EpisodeLog
from cosim.history import History
from cosim.raster import config as cfg
from cosim.raster.config import ChannelIndex, RasterConfig
from cosim.raster.dynamic_layers import (
    LightsPainter,
    LightsSelection,
    SignalLanes,
    draw_actor_frames,
    draw_ego_box,
    draw_points,
    draw_route,
)
from cosim.raster.static_layers import static_layers
from cosim.raster.stop_signs import RouteStopSigns
from cosim.raster.transform import raster_from_world
from cosim.roadmap import Link, RoadMap
from cosim.route import EgoRoute
from cosim.world import EgoState

ABLATIONS = ("stop_signs", "vehicles")
_ROUTE_BEHIND_M = 0.0  # the route channel starts at the ego (the route ahead only)
LIGHTS_REACH_M = 15.0  # the signal pieces selected for a view serve views centred this near


class Rasterizer:
    """Renders the input frame for one road map and ego route.

    Static layers come from the map's shared pre-rendered tiles; the rest is drawn per frame.
    """

    def __init__(
        self,
        roadmap: RoadMap,
        route: EgoRoute,
        config: RasterConfig | None = None,
        ego_length_m: float = 4.5,
        ego_width_m: float = 1.8,
        stop_sign_state: bool = False,
    ) -> None:
        self.roadmap = roadmap
        # Draw route stop signs as to be served / served (an aid, cosim.raster.stop_signs);
        # False draws them as the map has them, stop lines only.
        self.stop_sign_state = stop_sign_state
        self.route = route
        self.config = config or RasterConfig()
        self.ego_length_m = ego_length_m
        self.ego_width_m = ego_width_m
        self.index = ChannelIndex.of(self.config)
        self.static = static_layers(roadmap, self.config)
        self.signals = SignalLanes.of(roadmap)
        self._static_buf = np.zeros((self.config.height_px, self.config.width_px, 4), np.uint8)
        # What _static_buf holds now: (raster_from_world, with_stop_signs), or None.
        self._static_key: tuple[np.ndarray, bool] | None = None
        self._s_hint: float | None = None
        self.last_visible_actors = 0
        self._lights: LightsSelection | None = None
        self.stop_signs = RouteStopSigns(roadmap, route, self.config)
        # The static layers' planes (surface, lines, markings, speed limit) in frame order.
        self._static_channels = (0, 1, 2, self.index.speed_limit)
        dynamic = [k for k in range(self.config.n_channels) if k not in self._static_channels]
        self._dynamic_runs = [  # contiguous runs of the channels drawn per frame
            slice(run[0], run[-1] + 1)
            for run in np.split(dynamic, np.flatnonzero(np.diff(dynamic) > 1) + 1)
        ]

    def _lights_selection(self, centre_m: np.ndarray) -> LightsSelection:
        sel = self._lights
        if sel is None or not sel.covers(centre_m):
            sel = self._lights = LightsSelection.of(
                self.signals, centre_m, self.config.view_radius_m, LIGHTS_REACH_M
            )
        return sel

    # ------------------------------------------------------------ transforms

    def raster_from_world(self, ego: EgoState, rotation_rad: float = 0.0) -> np.ndarray:
        return raster_from_world(ego.xy_m, ego.heading_rad, self.config, rotation_rad)

    def route_s(self, xy_m: np.ndarray) -> float:
        """Arc length of the ego's projection on the route (windowed near the last answer)."""
        if self._s_hint is not None:
            s, lat, _ = self.route.project(xy_m, s_hint=self._s_hint)
            if abs(lat) < 5.0:
                self._s_hint = s
                return s
        s, _, _ = self.route.project(xy_m)
        self._s_hint = s
        return s

    def route_ahead_m(self, xy_m: np.ndarray) -> np.ndarray:
        """Route points (P, 2) from the ego's projection to the end of the view."""
        r = self.route
        s0 = self.route_s(xy_m) - _ROUTE_BEHIND_M
        s1 = s0 + self.config.view_radius_m
        i0 = int(np.searchsorted(r.s_m, s0, side="right"))
        i1 = int(np.searchsorted(r.s_m, s1, side="right"))
        return np.concatenate([r.point_at(s0)[None, :], r.centerline_m[i0:i1]])

    def _static_view(self, raster_from_world: np.ndarray, with_stop_signs: bool) -> np.ndarray:
        """The static layers of this view in _static_buf (H, W, 4); a view equal to the last
        one (a car waiting at a light) is not cut out again."""
        key = self._static_key
        same = key is not None and key[1] == with_stop_signs
        if not (same and np.array_equal(key[0], raster_from_world)):
            self.static.view(raster_from_world, self._static_buf, with_stop_signs=with_stop_signs)
            self._static_key = (raster_from_world.copy(), with_stop_signs)
        return self._static_buf

    def road_mask(self, raster_from_world: np.ndarray) -> np.ndarray:
        """(H, W) uint8 0/1 drivable area in this view."""
        self._static_view(raster_from_world, True)
        return (self._static_buf[..., 0] == cfg.ROAD_DRIVABLE).astype(np.uint8)

    # ------------------------------------------------------------ rendering

    def render(
        self,
        history: History,
        *,
        ablation: Iterable[str] = (),
        rotation_rad: float = 0.0,
        past_dropout: bool = False,
    ) -> np.ndarray:
        """The (C, H, W) uint8 frame of the newest history entry.

        ablation: "vehicles" leaves other vehicles out of the object channels, "stop_signs"
        leaves stop-sign stop lines out of the roadmap and their states out of the lights.
        past_dropout keeps only the current pose in the trail channel (the paper's past-motion
        dropout).
        """
        ablation = tuple(ablation)
        for a in ablation:
            if a not in ABLATIONS:
                raise ValueError(f"unknown ablation {a!r} (expected {', '.join(ABLATIONS)})")
        c, ix = self.config, self.index
        ego = history.ego
        m = self.raster_from_world(ego, rotation_rad)
        frame = np.empty((c.n_channels, c.height_px, c.width_px), dtype=np.uint8)
        for run in self._dynamic_runs:
            frame[run] = 0  # the static channels are overwritten whole below

        buf = self._static_view(m, "stop_signs" not in ablation)
        # cv2.split into the planes is several times faster than mixChannels here.
        cv2.split(buf, [frame[k] for k in self._static_channels])

        scenes = history.scene_frames()
        lights = LightsPainter(self._lights_selection(ego.xy_m), m, c)
        for k, scene in enumerate(scenes):
            lights.draw(frame[ix.lights.start + k], scene.lights)
        if self.stop_sign_state and self.stop_signs.links and "stop_signs" not in ablation:
            since = self.stop_signs.served_since_s(history, self.ego_length_m)
            light_planes = [frame[ix.lights.start + k] for k in range(len(scenes))]
            times = [history.time_s + dt for dt in c.scene_offsets_s()]
            self.stop_signs.draw_states(light_planes, times, since, m)
            self.stop_signs.clear_served_lines(frame[2], since <= history.time_s, m)

        draw_route(frame[ix.route], m, self.route_ahead_m(ego.xy_m), c.px(c.route_width_m))
        draw_ego_box(
            frame[ix.ego_box],
            m,
            (float(ego.xy_m[0]), float(ego.xy_m[1])),
            float(ego.heading_rad),
            self.ego_length_m,
            self.ego_width_m,
            cfg.EGO_LEVEL,
        )
        drop = "vehicles" in ablation
        counts = draw_actor_frames(
            frame[ix.objects.start : ix.objects.start + len(scenes)],
            m,
            [scene.actors for scene in scenes],
            c,
            ego.xy_m,
            drop_vehicles=drop,
        )
        self.last_visible_actors = counts[-1]

        if past_dropout:
            trail = np.asarray(ego.xy_m, dtype=float)[None, :]
        else:
            trail, _ = history.past_poses()
        draw_points(frame[ix.past_poses], m, trail, c.pose_radius_m / c.m_per_px, cfg.POSE_LEVEL)
        return frame

    def served_stop_signs(self, history: History) -> list[Link]:
        """The route's stop-sign links whose stop the history shows made (cosim.stop_rule)."""
        since = self.stop_signs.served_since_s(history, self.ego_length_m)
        return [lk for (_, lk), t in zip(self.stop_signs.links, since, strict=True) if t < np.inf]

    def render_from_log(
        self,
        log: EpisodeLog,
        tick: int,
        rotation_rad: float = 0.0,
        past_dropout: bool = False,
        ablation: Iterable[str] = (),
    ) -> np.ndarray:
        """The frame at a logged tick, from the logged (true) scene."""
        return self.render(
            history_from_log(log, tick, self.config),
            ablation=ablation,
            rotation_rad=rotation_rad,
            past_dropout=past_dropout,
        )


def history_from_log(log: EpisodeLog, tick: int, config: RasterConfig) -> History:
    """A History filled with the logged ticks up to and including `tick`."""
    if not 0 <= tick < len(log.ticks):
        raise IndexError(f"tick {tick} outside the log (0..{len(log.ticks) - 1})")
    span_s = max(config.t_pose_s, config.t_scene_s)
    first = max(0, tick - int(np.ceil(span_s / log.tick_s)) - 1)
    h = History(config)
    for rec in log.ticks[first : tick + 1]:
        h.push_parts(rec.time_s, rec.actors, rec.lights, rec.ego)
    return h


def rasterizer_for_log(
    log: EpisodeLog, config: RasterConfig | None = None, stop_sign_state: bool = False
) -> Rasterizer:
    return Rasterizer(
        log.roadmap,
        log.route,
        config,
        log.ego_dims.length_m,
        log.ego_dims.width_m,
        stop_sign_state=stop_sign_state,
    )
