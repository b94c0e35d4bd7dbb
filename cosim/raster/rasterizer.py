"""The ChauffeurNet input frame: (C, H, W) uint8 in the ego's view, from a History."""

from __future__ import annotations

from collections.abc import Iterable

import cv2
import numpy as np

from cosim.observe.history import History, SceneFrame
from cosim.raster import config as cfg
from cosim.raster import route_projection
from cosim.raster.actor_boxes import actor_table, draw_table_frames
from cosim.raster.config import ChannelIndex, RasterConfig
from cosim.raster.dynamic_layers import (
    LightsPainter,
    LightsSelection,
    SignalLanes,
    draw_dwell_points,
    draw_ego_box,
    draw_points,
    draw_route,
)
from cosim.raster.frame_planes import FramePlanes
from cosim.raster.static_layers import static_layers
from cosim.raster.stop_signs import RouteStopSigns
from cosim.raster.transform import raster_from_world
from cosim.world.episode import EpisodeLog
from cosim.world.roadmap import Link, RoadMap
from cosim.world.route import EgoRoute
from cosim.world.state import EGO_LENGTH_M, EGO_WIDTH_M, Actors, EgoState

ABLATIONS = ("stop_signs", "vehicles")
_ROUTE_BEHIND_M = 0.0  # the route channel starts at the ego (the route ahead only)
LIGHTS_REACH_M = 15.0  # the signal pieces selected for a view serve views centred this near
_NO_TABLE = np.zeros((0, 8))  # an objects plane kept from the frame before draws nothing new


class Rasterizer:
    """Renders the input frame for one road map and ego route.

    Static layers come from the map's shared pre-rendered tiles; the rest is drawn per frame.
    """

    def __init__(
        self,
        roadmap: RoadMap,
        route: EgoRoute,
        config: RasterConfig | None = None,
        ego_length_m: float = EGO_LENGTH_M,
        ego_width_m: float = EGO_WIDTH_M,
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
        # The raster_from_world whose view _static_buf holds now, or None.
        self._static_key: np.ndarray | None = None
        self._s_hint: float | None = None
        self._route_ahead: tuple[tuple[bytes, float | None], np.ndarray] | None = None
        self.last_visible_actors = 0
        self._lights: LightsSelection | None = None
        self._tables: dict[int, tuple[Actors, np.ndarray]] = {}  # id -> (actors, actor_table)
        self._selection_serial = 0  # counts the selections made: part of the lights planes' keys
        self._planes = FramePlanes(
            self.config.n_channels, self.config.height_px, self.config.width_px
        )
        self.stop_signs = RouteStopSigns(roadmap, route, self.config)
        # The static layers' planes (surface, lines, markings, speed limit) in frame order.
        self._static_channels = (0, 1, 2, self.index.speed_limit)

    def _lights_selection(self, centre_m: np.ndarray) -> LightsSelection:
        sel = self._lights
        if sel is None or not sel.covers(centre_m):
            sel = self._lights = LightsSelection.of(
                self.signals, centre_m, self.config.view_radius_m, LIGHTS_REACH_M
            )
            self._selection_serial += 1
        return sel

    # ------------------------------------------------------------ transforms

    def raster_from_world(self, ego: EgoState, rotation_rad: float = 0.0) -> np.ndarray:
        return raster_from_world(ego.xy_m, ego.heading_rad, self.config, rotation_rad)

    def route_s(self, xy_m: np.ndarray) -> float:
        """Arc length of the ego's projection on the route (windowed near the last answer)."""
        # route_projection gives route.project's answer, compiled.
        if self._s_hint is not None:
            s, lat = route_projection.project_s(self.route, xy_m, self._s_hint)
            if abs(lat) < 5.0:
                self._s_hint = s
                return s
        s, _ = route_projection.project_s(self.route, xy_m, None)
        self._s_hint = s
        return s

    def route_ahead_m(self, xy_m: np.ndarray) -> np.ndarray:
        """Route points (P, 2) from the ego's projection to the end of the view (read-only; the
        same array again while the ego stands still)."""
        key = (np.asarray(xy_m, dtype=float).tobytes(), self._s_hint)
        if self._route_ahead is not None and self._route_ahead[0] == key:
            return self._route_ahead[1]
        r = self.route
        s0 = self.route_s(xy_m) - _ROUTE_BEHIND_M
        s1 = s0 + self.config.view_radius_m
        i0 = int(np.searchsorted(r.s_m, s0, side="right"))
        i1 = int(np.searchsorted(r.s_m, s1, side="right"))
        pts = np.concatenate([route_projection.point_at(r, s0)[None, :], r.centerline_m[i0:i1]])
        pts.flags.writeable = False
        self._route_ahead = (key, pts)  # the answer for this position and search hint
        return pts

    def _static_view(self, raster_from_world: np.ndarray) -> np.ndarray:
        """The static areas of this view in _static_buf (H, W, 4), its lines plane empty; a
        view equal to the last one (a car waiting at a light) is not cut out again."""
        key = self._static_key
        if not (key is not None and np.array_equal(key, raster_from_world)):
            self.static.view(raster_from_world, self._static_buf)
            self._static_key = raster_from_world.copy()
        return self._static_buf

    def road_mask(self, raster_from_world: np.ndarray) -> np.ndarray:
        """(H, W) uint8 0/1 drivable area in this view."""
        self._static_view(raster_from_world)
        return (self._static_buf[..., 0] == cfg.ROAD_DRIVABLE).astype(np.uint8)

    # ------------------------------------------------------------ rendering

    def render(
        self,
        history: History,
        *,
        ablation: Iterable[str] = (),
        rotation_rad: float = 0.0,
        past_dropout: bool = False,
        reuse_buffer: bool = False,
    ) -> np.ndarray:
        """The (C, H, W) uint8 frame of the newest history entry.

        ablation: "vehicles" leaves other vehicles out of the object channels, "stop_signs"
        leaves stop-sign stop lines out of the roadmap and their states out of the lights.
        past_dropout keeps only the current pose in the trail channel (the paper's past-motion
        dropout). reuse_buffer returns the rasterizer's own frame buffer, read-only and valid
        until its next render (no copy: the closed loop's path); by default a new array.

        Planes that equal the previous frame's are kept, not drawn (cosim.raster.frame_planes):
        while the ego stands still its map, route and ego box stay and the light and object
        history frames shift by one; a moving ego's view changes, so everything is drawn.
        """
        ablation = tuple(ablation)
        for a in ablation:
            if a not in ABLATIONS:
                raise ValueError(f"unknown ablation {a!r} (expected {', '.join(ABLATIONS)})")
        ego = history.ego
        m = self.raster_from_world(ego, rotation_rad)
        view = m.tobytes() + np.asarray(ego.xy_m, dtype=float).tobytes()
        scenes = history.scene_frames()
        planes = self._planes
        planes.start(hold=[scene.actors for scene in scenes])
        with_signs = "stop_signs" not in ablation
        sign_states = self.stop_sign_state and bool(self.stop_signs.links) and with_signs
        self._draw_static(m, with_signs)
        self._draw_lights(m, view, ego.xy_m, scenes, reusable=not sign_states)
        if sign_states:
            self._draw_stop_sign_states(history, m, len(scenes))
        self._draw_route_and_ego(m, ego)
        self._draw_objects(m, view, ego.xy_m, scenes, drop_vehicles="vehicles" in ablation)
        if past_dropout:
            trail = np.asarray(ego.xy_m, dtype=float)[None, :]
        else:
            trail, _ = history.past_poses()
        self._draw_trail(m, trail)
        planes.finish()
        if not reuse_buffer:
            return planes.frame.copy()
        out = planes.frame.view()
        out.flags.writeable = False
        return out

    @property
    def planes_kept(self) -> int:
        """How many planes the last frame kept from the frame before instead of drawing."""
        return self._planes.kept

    def forget_frame(self) -> None:
        """Draw every plane of the next frame anew (benchmarks: the full redraw)."""
        self._planes.forget()

    # ------------------------------------------------------------ layers of render

    def _draw_static(self, m: np.ndarray, with_stop_signs: bool) -> None:
        planes = self._planes
        key = ("static", m.tobytes(), with_stop_signs)
        if not all(planes.holds(k, key) for k in self._static_channels):
            buf = self._static_view(m)
            # cv2.split into the planes is several times faster than mixChannels here.
            cv2.split(buf, [planes.frame[k] for k in self._static_channels])
            self.static.draw_lines(m, planes.frame[1], planes.frame[2], with_stop_signs)
        for k in self._static_channels:
            planes.drawn(k, key)

    def _draw_lights(
        self,
        m: np.ndarray,
        view: bytes,
        ego_xy_m: np.ndarray,
        scenes: list[SceneFrame],
        reusable: bool,
    ) -> None:
        planes, frame = self._planes, self._planes.frame
        sel = self._lights_selection(ego_xy_m)
        group = [self.index.lights.start + k for k in range(len(scenes))]
        states = [sel.states_of(scene.lights) for scene in scenes]
        keys = [("lights", view, self._selection_serial, st) if reusable else None for st in states]
        painter = None
        for p, st, key, done in zip(group, states, keys, planes.reuse(group, keys), strict=True):
            if not done:
                painter = painter or LightsPainter(sel, m, self.config)
                painter.draw_states(frame[p], st)
                planes.drawn(p, key)

    def _draw_stop_sign_states(self, history: History, m: np.ndarray, n_frames: int) -> None:
        """Over the lights frames and the markings: the route's stop signs as the ego faces them
        (these planes then depend on the history's stops: not reused)."""
        c, frame = self.config, self._planes.frame
        since = self.stop_signs.served_since_s(history, self.ego_length_m)
        light_planes = [frame[self.index.lights.start + k] for k in range(n_frames)]
        times = [history.time_s + dt for dt in c.scene_offsets_s()]
        self.stop_signs.draw_states(light_planes, times, since, m)
        self.stop_signs.clear_served_lines(frame[2], since <= history.time_s, m)
        for k in (2, *range(self.index.lights.start, self.index.lights.start + n_frames)):
            self._planes.drawn(k, None)

    def _draw_route_and_ego(self, m: np.ndarray, ego: EgoState) -> None:
        c, ix, planes = self.config, self.index, self._planes
        frame = planes.frame
        route_pts = self.route_ahead_m(ego.xy_m)
        key = ("route", m.tobytes(), route_pts.tobytes())
        if not planes.holds(ix.route, key):
            frame[ix.route] = 0
            draw_route(frame[ix.route], m, route_pts, c.px(c.route_width_m))
        planes.drawn(ix.route, key)
        xy = (float(ego.xy_m[0]), float(ego.xy_m[1]))
        heading = float(ego.heading_rad)
        key = ("ego", m.tobytes(), xy, heading)
        if not planes.holds(ix.ego_box, key):
            frame[ix.ego_box] = 0
            draw_ego_box(
                frame[ix.ego_box],
                m,
                xy,
                heading,
                self.ego_length_m,
                self.ego_width_m,
                cfg.EGO_LEVEL,
            )
        planes.drawn(ix.ego_box, key)

    def _draw_objects(
        self,
        m: np.ndarray,
        view: bytes,
        ego_xy_m: np.ndarray,
        scenes: list[SceneFrame],
        drop_vehicles: bool,
    ) -> None:
        planes, ix = self._planes, self.index
        frame = planes.frame
        group = [ix.objects.start + k for k in range(len(scenes))]
        # A tick's actors are immutable and held by `planes` until the frame after: their id
        # names them (see cosim.raster.frame_planes).
        keys = [("objects", view, drop_vehicles, id(scene.actors)) for scene in scenes]
        done = planes.reuse(group, keys)
        if not all(done):
            for p, ok in zip(group, done, strict=True):
                if not ok:
                    frame[p] = 0
            tables = [
                _NO_TABLE if ok else self._actor_table(s.actors)
                for s, ok in zip(scenes, done, strict=True)
            ]
            counts = draw_table_frames(
                frame[group[0] : group[-1] + 1], m, tables, self.config, ego_xy_m, drop_vehicles
            )
            for p, key, ok, n in zip(group, keys, done, counts, strict=True):
                if not ok:
                    planes.drawn(p, key, n)
        # Keep the tables of this frame's ticks only (each holds its actors, so ids stay unique).
        ids = {id(scene.actors) for scene in scenes}
        self._tables = {k: v for k, v in self._tables.items() if k in ids}
        self.last_visible_actors = planes.info(group[-1])

    def _actor_table(self, actors: Actors) -> np.ndarray:
        """The world table of one tick's actors, made once for the frames that show it."""
        entry = self._tables.get(id(actors))
        if entry is None:
            entry = self._tables[id(actors)] = (actors, actor_table(actors, self.config))
        return entry[1]

    def _draw_trail(self, m: np.ndarray, trail_xy_m: np.ndarray) -> None:
        c, p, planes = self.config, self.index.past_poses, self._planes
        trail_xy_m = np.ascontiguousarray(trail_xy_m, dtype=float)
        key = ("trail", m.tobytes(), trail_xy_m.tobytes())
        if not planes.holds(p, key):
            planes.frame[p] = 0
            radius_px = c.pose_radius_m / c.m_per_px
            if c.trail_dwell_step:
                draw_dwell_points(
                    planes.frame[p],
                    m,
                    trail_xy_m,
                    radius_px,
                    cfg.POSE_LEVEL,
                    c.trail_dwell_step,
                )
            else:
                draw_points(planes.frame[p], m, trail_xy_m, radius_px, cfg.POSE_LEVEL)
        planes.drawn(p, key)

    def served_stop_signs(self, history: History) -> list[Link]:
        """The route's stop-sign links whose stop the history shows made (cosim.world.stop_rule)."""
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
