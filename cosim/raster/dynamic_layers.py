"""Layers drawn per frame: traffic lights, route, boxes and the pose trail.

Everything is transformed with one matrix product per layer. Lines (lights, route) are drawn
with one cv2 call per grey level, in fixed point (SHIFT_BITS) so that positions keep their
sub-pixel part, as are the trail's dots; boxes by pixel-centre tests in one compiled call
(box_fill).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import cv2
import numpy as np

from cosim.raster import config as cfg
from cosim.raster.box_fill import fill_box_array
from cosim.raster.config import RasterConfig
from cosim.raster.transform import SHIFT_BITS, apply, to_fixed
from cosim.world.roadmap import RoadMap
from cosim.world.state import LightStates

# Light letter (ASCII code) -> grey level.
LETTER_LUT = np.full(256, cfg.LIGHT_DEFAULT_LEVEL, dtype=np.uint8)
for _letter, _level in cfg.LIGHT_LEVELS.items():
    LETTER_LUT[ord(_letter)] = _level
_OFF_LEVEL = cfg.LIGHT_LEVELS["O"]


def light_level(letter: str) -> int:
    return int(LETTER_LUT[ord(letter)]) if len(letter) == 1 and ord(letter) < 256 else _OFF_LEVEL


@dataclass(frozen=True)
class SignalLanes:
    """Lane centres of every signalized car link, split into pieces that do not repeat: one
    approach piece per from-lane (shown at the most restrictive of its links) and one piece per
    link for its internal lanes through the junction.

    pts (P, 2) all piece polylines stacked, starts (Q + 1,) their offsets; per link (K): tls id,
    link_index, approach piece and via piece (-1 when the link has no internal lane).
    """

    tls_ids: tuple[str, ...]
    link_index: np.ndarray
    approach_piece: np.ndarray
    via_piece: np.ndarray
    pts: np.ndarray
    starts: np.ndarray
    centre_m: np.ndarray  # (Q, 2) bounding-circle centres of the pieces
    radius_m: np.ndarray  # (Q,)

    @staticmethod
    def of(roadmap: RoadMap) -> SignalLanes:
        pieces: list[np.ndarray] = []
        approach: dict[str, int] = {}
        tls, idx, appr, via = [], [], [], []
        for lk in roadmap.links:
            if not lk.tls_id or not lk.allows_vehicles or lk.link_index < 0:
                continue
            if lk.from_lane not in approach:
                approach[lk.from_lane] = len(pieces)
                pieces.append(roadmap.lanes[lk.from_lane].centerline_m)
            chain = [roadmap.lanes[v].centerline_m for v in lk.via_lane_ids if v in roadmap.lanes]
            via.append(len(pieces) if chain else -1)
            if chain:
                pieces.append(np.concatenate(chain))
            tls.append(lk.tls_id)
            idx.append(lk.link_index)
            appr.append(approach[lk.from_lane])
        lo = np.array([p.min(0) for p in pieces]).reshape(-1, 2)
        hi = np.array([p.max(0) for p in pieces]).reshape(-1, 2)
        return SignalLanes(
            tuple(tls),
            np.array(idx, dtype=int),
            np.array(appr, dtype=int),
            np.array(via, dtype=int),
            np.concatenate(pieces) if pieces else np.zeros((0, 2)),
            np.cumsum([0] + [len(p) for p in pieces]),
            0.5 * (lo + hi),
            0.5 * np.linalg.norm(hi - lo, axis=1),
        )

    def near(self, xy_m: np.ndarray, radius_m: float) -> np.ndarray:
        """Pieces (Q',) whose bounding circle reaches within radius_m of xy_m."""
        d = np.linalg.norm(self.centre_m - np.asarray(xy_m)[None, :], axis=1)
        return np.flatnonzero(d <= self.radius_m + radius_m)


@dataclass(frozen=True)
class LightsSelection:
    """The signal pieces near a centre and how their levels follow from the light states:
    built once per region (the ego moves a few metres per second) and reused by every frame
    whose view lies inside it."""

    centre_m: np.ndarray
    reach_m: float  # views centred within this distance of centre_m are covered
    appr_slot: np.ndarray  # per link in view: its approach piece's index in view, or -1
    via_slot: np.ndarray  # per link in view: its via piece's index in view, or -1
    tls: tuple[str, ...]
    tls_slot: np.ndarray
    link_index: np.ndarray
    pts_m: np.ndarray  # (P, 2) the pieces' points, stacked
    cuts: list[int]  # piece boundaries in pts_m
    # Light states -> piece levels, filled by LightsPainter (states change every few seconds).
    levels_cache: dict[tuple[str, ...], np.ndarray] = field(default_factory=dict, compare=False)

    @staticmethod
    def of(
        lanes: SignalLanes, centre_m: np.ndarray, view_radius_m: float, reach_m: float
    ) -> LightsSelection:
        pieces = lanes.near(centre_m, view_radius_m + reach_m)
        slot = np.full(len(lanes.starts), -1, dtype=int)  # piece -> index in view
        slot[pieces] = np.arange(len(pieces))
        via_slot = np.where(lanes.via_piece >= 0, slot[np.maximum(lanes.via_piece, 0)], -1)
        appr_slot = slot[lanes.approach_piece] if len(lanes.approach_piece) else via_slot
        links = np.flatnonzero((appr_slot >= 0) | (via_slot >= 0))
        tls_of_link = [lanes.tls_ids[k] for k in links]
        tls = sorted(set(tls_of_link))
        chunks = [lanes.pts[lanes.starts[k] : lanes.starts[k + 1]] for k in pieces]
        return LightsSelection(
            np.asarray(centre_m, dtype=float).copy(),
            reach_m,
            appr_slot[links],
            via_slot[links],
            tuple(tls),
            np.array([tls.index(t) for t in tls_of_link], dtype=int),
            lanes.link_index[links],
            np.concatenate(chunks) if chunks else np.zeros((0, 2)),
            np.cumsum([len(c) for c in chunks]).tolist(),
        )

    @property
    def n_pieces(self) -> int:
        return len(self.cuts)

    def states_of(self, lights: LightStates) -> tuple[str, ...]:
        """The state string of each selected signal ("" when the snapshot lacks it)."""
        return tuple(lights.states.get(t, "") for t in self.tls)

    def covers(self, centre_m: np.ndarray) -> bool:
        d = np.asarray(centre_m, dtype=float) - self.centre_m
        return float(d @ d) <= self.reach_m * self.reach_m


_LEVELS_CACHE_SIZE = 64


class LightsPainter:
    """Draws the lights frames of one view. The selection's points are transformed once per
    view; a frame whose light states equal the previous frame's is a copy of it (lights rarely
    change within T_scene)."""

    def __init__(
        self, selection: LightsSelection, raster_from_world: np.ndarray, config: RasterConfig
    ) -> None:
        sel = self.sel = selection
        self.n_pieces = sel.n_pieces
        fixed = to_fixed(apply(raster_from_world, sel.pts_m))
        bounds = [0, *sel.cuts]
        self.polylines = [fixed[a:b] for a, b in zip(bounds[:-1], bounds[1:], strict=True)]
        self.width_px = config.px(config.lane_centre_width_m)
        self._last: tuple[tuple[str, ...], np.ndarray] | None = None  # (states, plane)

    def piece_levels(self, states: tuple[str, ...]) -> np.ndarray:
        """(Q',) level of each piece in view; an approach lane takes its most restrictive link."""
        cache = self.sel.levels_cache
        levels = cache.get(states)
        if levels is None:
            if len(cache) >= _LEVELS_CACHE_SIZE:
                cache.clear()
            levels = cache[states] = self._piece_levels(states)
        return levels

    def _piece_levels(self, states: tuple[str, ...]) -> np.ndarray:
        sel = self.sel
        lens = np.array([len(s) for s in states], dtype=int)
        offsets = np.concatenate([[0], np.cumsum(lens)[:-1]])
        codes = LETTER_LUT[np.frombuffer("".join(states).encode("latin-1", "replace"), np.uint8)]
        ok = sel.link_index < lens[sel.tls_slot]
        level = np.full(len(sel.link_index), _OFF_LEVEL, dtype=np.uint8)
        level[ok] = codes[offsets[sel.tls_slot[ok]] + sel.link_index[ok]]
        out = np.zeros(self.n_pieces, dtype=np.uint8)
        a = sel.appr_slot >= 0
        np.maximum.at(out, sel.appr_slot[a], level[a])
        v = sel.via_slot >= 0
        out[sel.via_slot[v]] = level[v]
        return out

    def draw(self, plane: np.ndarray, lights: LightStates) -> None:
        self.draw_states(plane, self.sel.states_of(lights))

    def draw_states(self, plane: np.ndarray, states: tuple[str, ...]) -> None:
        """The pieces at these states (one per selected signal) into `plane`, overwritten."""
        if self._last is not None and states == self._last[0]:
            np.copyto(plane, self._last[1])
            return
        plane[...] = 0
        if self.n_pieces == 0:
            return
        self._last = (states, plane)
        levels = self.piece_levels(states)
        for level in np.unique(levels):  # ascending: brighter levels win where pieces cross
            group = [self.polylines[i] for i in np.flatnonzero(levels == level)]
            cv2.polylines(plane, group, False, int(level), self.width_px, cv2.LINE_8, SHIFT_BITS)


def box_rows(
    raster_from_world: np.ndarray,
    xy_m: np.ndarray,
    heading_rad: np.ndarray,
    length_m: np.ndarray,
    width_m: np.ndarray,
) -> np.ndarray:
    """(N, 6) oriented boxes in raster pixels, the rows box_fill.fill_box_array takes: centre,
    unit forward axis, half length, half width."""
    a = raster_from_world[:2, :2]
    scale = float(np.hypot(a[0, 0], a[1, 0]))  # px per metre (the transform is conformal)
    h = np.asarray(heading_rad, dtype=float)
    c, s = np.cos(h), np.sin(h)
    rows = np.empty((len(h), 6))
    rows[:, 0:2] = apply(raster_from_world, xy_m)
    rows[:, 2] = (a[0, 0] * c + a[0, 1] * s) / scale
    rows[:, 3] = (a[1, 0] * c + a[1, 1] * s) / scale
    rows[:, 4] = (0.5 * scale) * np.asarray(length_m, float)
    rows[:, 5] = (0.5 * scale) * np.asarray(width_m, float)
    return rows


def fill_boxes(
    planes: np.ndarray, plane_id: np.ndarray, boxes: np.ndarray, levels: np.ndarray
) -> None:
    """Boxes into planes (K, H, W), box i into planes[plane_id[i]] at levels[i] (< 256), all in
    one compiled call (box_fill), levels ascending so that brighter levels win overlaps."""
    if len(levels) == 0:
        return
    order = np.argsort(levels, kind="stable")
    fill_box_array(planes, np.asarray(plane_id)[order], np.asarray(levels)[order], boxes[order])


def draw_boxes(
    plane: np.ndarray,
    raster_from_world: np.ndarray,
    xy_m: np.ndarray,
    heading_rad: np.ndarray,
    length_m: np.ndarray,
    width_m: np.ndarray,
    levels: np.ndarray | int,
) -> None:
    """Filled oriented boxes into one plane (H, W)."""
    n = len(xy_m)
    if n == 0:
        return
    boxes = box_rows(raster_from_world, xy_m, heading_rad, length_m, width_m)
    lv = np.broadcast_to(np.asarray(levels, dtype=np.int64), (n,))
    fill_boxes(plane[None], np.zeros(n, dtype=np.int64), boxes, lv)


def draw_ego_box(
    plane: np.ndarray,
    raster_from_world: np.ndarray,
    xy_m: tuple[float, float],
    heading_rad: float,
    length_m: float,
    width_m: float,
    level: int,
) -> None:
    """One box, in plain floats: the array machinery of draw_boxes costs more than the fill."""
    t = raster_from_world
    scale = math.hypot(t[0, 0], t[1, 0])
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    row = np.array(
        [
            [
                t[0, 0] * xy_m[0] + t[0, 1] * xy_m[1] + t[0, 2],
                t[1, 0] * xy_m[0] + t[1, 1] * xy_m[1] + t[1, 2],
                (t[0, 0] * c + t[0, 1] * s) / scale,
                (t[1, 0] * c + t[1, 1] * s) / scale,
                0.5 * scale * length_m,
                0.5 * scale * width_m,
            ]
        ]
    )
    fill_box_array(plane[None], _ZERO_ID, np.array([level], dtype=np.uint8), row)


_ZERO_ID = np.zeros(1, dtype=np.int64)


def draw_route(
    plane: np.ndarray,
    raster_from_world: np.ndarray,
    route_pts_m: np.ndarray,
    width_px: int,
    level: int = cfg.ROUTE_LEVEL,
) -> None:
    if len(route_pts_m) < 2:
        return
    fixed = to_fixed(apply(raster_from_world, route_pts_m))
    cv2.polylines(plane, [fixed], False, level, width_px, cv2.LINE_8, SHIFT_BITS)


def draw_points(
    plane: np.ndarray, raster_from_world: np.ndarray, xy_m: np.ndarray, radius_px: float, level: int
) -> None:
    """Filled dots (the pose trail), octagons of radius_px around sub-pixel centres, one cv2
    call. cv2 fills the outline pixels too, so a dot covers more than its disc; the shipped
    weights were trained on these dots, hence cv2 here and not box_fill's exact discs."""
    if len(xy_m) == 0:
        return
    centres = apply(raster_from_world, xy_m)
    cv2.fillPoly(
        plane, list(to_fixed(centres[:, None, :] + _ring(radius_px))), level, cv2.LINE_8, SHIFT_BITS
    )


def draw_dwell_points(
    plane: np.ndarray,
    raster_from_world: np.ndarray,
    xy_m: np.ndarray,
    radius_px: float,
    level: int,
    dwell_step: int,
) -> None:
    """The pose trail's dots (the same pixels as draw_points), the dots of a stand of k ticks
    reading level - dwell_step x (k - 1), down to cfg.TRAIL_DWELL_FLOOR_LEVEL: a stand dims the
    ego's spot tick by tick, a moving ego's dots read level. xy_m is in time order; consecutive
    poses at most cfg.STAND_STEP_M apart belong to one stand. One cv2 call per level, the
    brighter dots drawn last."""
    if len(xy_m) == 0:
        return
    xy_m = np.asarray(xy_m, dtype=float)
    moved = np.hypot(*np.diff(xy_m, axis=0).T) > cfg.STAND_STEP_M
    stand_of_pose = np.cumsum(np.r_[True, moved]) - 1  # 0, 0, 1, 2, 2, 2, ...
    ticks_of_pose = np.bincount(stand_of_pose)[stand_of_pose]
    levels = np.maximum(level - dwell_step * (ticks_of_pose - 1), cfg.TRAIL_DWELL_FLOOR_LEVEL)
    polygons = to_fixed(apply(raster_from_world, xy_m)[:, None, :] + _ring(radius_px))
    for dot_level in np.unique(levels):  # ascending
        cv2.fillPoly(
            plane, list(polygons[levels == dot_level]), int(dot_level), cv2.LINE_8, SHIFT_BITS
        )


@functools.cache
def _ring(radius_px: float) -> np.ndarray:
    """(1, 8, 2) octagon corners around a dot's centre (made once per radius)."""
    ang = np.arange(8) * (np.pi / 4.0) + np.pi / 8.0
    ring = radius_px * np.stack([np.cos(ang), np.sin(ang)], axis=1)
    ring.flags.writeable = False
    return ring[None]
