"""Layers drawn per frame: traffic lights, route, boxes and the pose trail.

Everything is transformed with one matrix product per layer and drawn with one cv2 call per
grey level, in fixed point (SHIFT_BITS) so that positions keep their sub-pixel part.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from cosim.geometry import box_corners
from cosim.raster import config as cfg
from cosim.raster.config import RasterConfig
from cosim.raster.transform import SHIFT_BITS, apply, to_fixed
from cosim.roadmap import RoadMap
from cosim.world import Actors, LightStates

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

    def fixed_polylines(self, pieces: np.ndarray, raster_from_world: np.ndarray) -> list[np.ndarray]:
        if len(pieces) == 0:
            return []
        chunks = [self.pts[self.starts[k] : self.starts[k + 1]] for k in pieces]
        fixed = to_fixed(apply(raster_from_world, np.concatenate(chunks)))
        return np.split(fixed, np.cumsum([len(c) for c in chunks])[:-1])


class LightsPainter:
    """Draws the lights frames of one view: the pieces in view are drawn once into a label
    image, each frame is then a lookup of every label's level (cv2.LUT)."""

    def __init__(self, lanes: SignalLanes, raster_from_world: np.ndarray, centre_m: np.ndarray,
                 config: RasterConfig) -> None:
        self.lanes = lanes
        pieces = lanes.near(centre_m, config.view_radius_m)
        self.slot = np.full(len(lanes.starts), -1, dtype=int)  # piece -> label - 1
        self.slot[pieces] = np.arange(len(pieces))
        uses = (self.slot[lanes.approach_piece] >= 0) | (
            (lanes.via_piece >= 0) & (self.slot[np.maximum(lanes.via_piece, 0)] >= 0)
        )
        self.links = np.flatnonzero(uses)
        self.n_pieces = len(pieces)
        self.polylines = lanes.fixed_polylines(pieces, raster_from_world)
        self.width_px = config.px(config.lane_centre_width_m)
        self.label: np.ndarray | None = None
        self._last: tuple[np.ndarray, np.ndarray] | None = None  # (levels, plane) drawn last
        if 0 < self.n_pieces < 256:
            self.label = np.zeros((config.height_px, config.width_px), dtype=np.uint8)
            for k, pts in enumerate(self.polylines):
                cv2.polylines(self.label, [pts], False, k + 1, self.width_px, cv2.LINE_8, SHIFT_BITS)

    def piece_levels(self, lights: LightStates) -> np.ndarray:
        """(Q',) level of each piece in view for this frame's light states."""
        ln = self.lanes
        links = self.links
        level = np.full(len(links), _OFF_LEVEL, dtype=np.uint8)
        tls = [ln.tls_ids[k] for k in links]
        for tls_id in set(tls):
            state = lights.states.get(tls_id, "")
            if not state:
                continue
            codes = LETTER_LUT[np.frombuffer(state.encode("latin-1", "replace"), dtype=np.uint8)]
            mine = np.array([t == tls_id for t in tls])
            li = ln.link_index[links[mine]]
            ok = li < len(codes)
            level[np.flatnonzero(mine)[ok]] = codes[li[ok]]
        out = np.zeros(self.n_pieces, dtype=np.uint8)
        appr = self.slot[ln.approach_piece[links]]
        a = appr >= 0
        np.maximum.at(out, appr[a], level[a])
        via = np.where(ln.via_piece[links] >= 0, self.slot[np.maximum(ln.via_piece[links], 0)], -1)
        v = via >= 0
        out[via[v]] = level[v]
        return out

    def draw(self, plane: np.ndarray, lights: LightStates) -> None:
        if self.n_pieces == 0:
            return
        levels = self.piece_levels(lights)
        if self._last is not None and np.array_equal(levels, self._last[0]):
            np.copyto(plane, self._last[1])  # lights rarely change within T_scene
            return
        self._last = (levels, plane)
        if self.label is not None:
            lut = np.zeros(256, dtype=np.uint8)
            lut[1 : self.n_pieces + 1] = levels
            cv2.LUT(self.label, lut, dst=plane)
            return
        for level in np.unique(levels):  # too many pieces for 8-bit labels: draw directly
            group = [self.polylines[i] for i in np.flatnonzero(levels == level)]
            cv2.polylines(plane, group, False, int(level), self.width_px, cv2.LINE_8, SHIFT_BITS)


def draw_boxes(
    plane: np.ndarray,
    raster_from_world: np.ndarray,
    xy_m: np.ndarray,
    heading_rad: np.ndarray,
    length_m: np.ndarray,
    width_m: np.ndarray,
    levels: np.ndarray | int,
) -> None:
    """Filled oriented boxes, one fillPoly per distinct level."""
    if len(xy_m) == 0:
        return
    corners = apply(raster_from_world, box_corners(xy_m, heading_rad, length_m, width_m))
    fixed = to_fixed(corners)  # (N, 4, 2)
    lv = np.broadcast_to(np.asarray(levels), (len(xy_m),))
    for level in np.unique(lv):
        cv2.fillPoly(plane, list(fixed[lv == level]), int(level), cv2.LINE_8, SHIFT_BITS)


def visible(xy_m: np.ndarray, centre_m: np.ndarray, radius_m: float) -> np.ndarray:
    """(N,) bool: within radius_m of centre_m (a cheap cull before drawing)."""
    d = np.asarray(xy_m).reshape(-1, 2) - np.asarray(centre_m)[None, :]
    return np.einsum("ij,ij->i", d, d) <= radius_m * radius_m


def draw_actors(
    plane: np.ndarray,
    raster_from_world: np.ndarray,
    actors: Actors,
    config: RasterConfig,
    centre_m: np.ndarray,
    *,
    drop_vehicles: bool = False,
    binary: bool = False,
) -> int:
    """Boxes of the actors in view (level by kind, or 1 when binary); returns how many."""
    if len(actors) == 0:
        return 0
    keep = visible(actors.xy_m, centre_m, config.view_radius_m + 5.0)
    if drop_vehicles:
        keep &= actors.kind != 1
    if not keep.any():
        return 0
    a = actors.select(keep)
    if binary:
        levels: np.ndarray | int = 1
    else:
        levels = np.array([cfg.KIND_LEVELS.get(int(k), 255) for k in a.kind])
    draw_boxes(
        plane,
        raster_from_world,
        a.xy_m,
        a.heading_rad,
        np.maximum(a.length_m, config.min_box_m),
        np.maximum(a.width_m, config.min_box_m),
        levels,
    )
    return len(a)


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
    """Filled dots (the pose trail), octagons of radius_px around sub-pixel centres, one call."""
    if len(xy_m) == 0:
        return
    ang = np.arange(8) * (np.pi / 4.0) + np.pi / 8.0
    ring = radius_px * np.stack([np.cos(ang), np.sin(ang)], axis=1)  # (8, 2)
    centres = apply(raster_from_world, xy_m)
    cv2.fillPoly(plane, list(to_fixed(centres[:, None, :] + ring[None])), level, cv2.LINE_8, SHIFT_BITS)
