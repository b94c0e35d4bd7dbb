"""Layers drawn per frame: traffic lights, route, boxes and the pose trail.

Everything is transformed with one matrix product per layer and drawn with one cv2 call per
grey level, in fixed point (SHIFT_BITS) so that positions keep their sub-pixel part.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from cosim.raster import config as cfg
from cosim.raster.config import RasterConfig
from cosim.raster.transform import SHIFT_BITS, apply, to_fixed
from cosim.roadmap import RoadMap
from cosim.world import ActorKind, Actors, LightStates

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

    def fixed_polylines(
        self, pieces: np.ndarray, raster_from_world: np.ndarray
    ) -> list[np.ndarray]:
        if len(pieces) == 0:
            return []
        chunks = [self.pts[self.starts[k] : self.starts[k + 1]] for k in pieces]
        fixed = to_fixed(apply(raster_from_world, np.concatenate(chunks)))
        return np.split(fixed, np.cumsum([len(c) for c in chunks])[:-1])


class LightsPainter:
    """Draws the lights frames of one view. Lane pieces are transformed once per view; a frame
    whose light states equal the previous frame's is a copy of it (lights rarely change
    within T_scene)."""

    def __init__(
        self,
        lanes: SignalLanes,
        raster_from_world: np.ndarray,
        centre_m: np.ndarray,
        config: RasterConfig,
    ) -> None:
        self.lanes = lanes
        pieces = lanes.near(centre_m, config.view_radius_m)
        self.slot = np.full(len(lanes.starts), -1, dtype=int)  # piece -> index in view
        self.slot[pieces] = np.arange(len(pieces))
        via_slot = np.where(lanes.via_piece >= 0, self.slot[np.maximum(lanes.via_piece, 0)], -1)
        appr_slot = self.slot[lanes.approach_piece] if len(lanes.approach_piece) else via_slot
        links = np.flatnonzero((appr_slot >= 0) | (via_slot >= 0))
        self.appr_slot, self.via_slot = appr_slot[links], via_slot[links]
        tls = [lanes.tls_ids[k] for k in links]
        self.tls = sorted(set(tls))
        self.tls_slot = np.array([self.tls.index(t) for t in tls], dtype=int)
        self.link_index = lanes.link_index[links]
        self.n_pieces = len(pieces)
        self.polylines = lanes.fixed_polylines(pieces, raster_from_world)
        self.width_px = config.px(config.lane_centre_width_m)
        self._last: tuple[tuple[str, ...], np.ndarray] | None = None  # (states, plane)

    def piece_levels(self, states: tuple[str, ...]) -> np.ndarray:
        """(Q',) level of each piece in view; an approach lane takes its most restrictive link."""
        lens = np.array([len(s) for s in states], dtype=int)
        offsets = np.concatenate([[0], np.cumsum(lens)[:-1]])
        codes = LETTER_LUT[np.frombuffer("".join(states).encode("latin-1", "replace"), np.uint8)]
        ok = self.link_index < lens[self.tls_slot]
        level = np.full(len(self.link_index), _OFF_LEVEL, dtype=np.uint8)
        level[ok] = codes[offsets[self.tls_slot[ok]] + self.link_index[ok]]
        out = np.zeros(self.n_pieces, dtype=np.uint8)
        a = self.appr_slot >= 0
        np.maximum.at(out, self.appr_slot[a], level[a])
        v = self.via_slot >= 0
        out[self.via_slot[v]] = level[v]
        return out

    def draw(self, plane: np.ndarray, lights: LightStates) -> None:
        if self.n_pieces == 0:
            return
        states = tuple(lights.states.get(t, "") for t in self.tls)
        if self._last is not None and states == self._last[0]:
            np.copyto(plane, self._last[1])
            return
        self._last = (states, plane)
        levels = self.piece_levels(states)
        for level in np.unique(levels):  # ascending: brighter levels win where pieces cross
            group = [self.polylines[i] for i in np.flatnonzero(levels == level)]
            cv2.polylines(plane, group, False, int(level), self.width_px, cv2.LINE_8, SHIFT_BITS)


_CORNER_SIGNS = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])  # (4, 2)


def box_pixels(
    raster_from_world: np.ndarray,
    xy_m: np.ndarray,
    heading_rad: np.ndarray,
    length_m: np.ndarray,
    width_m: np.ndarray,
) -> np.ndarray:
    """Box corners (N, 4, 2) in fixed-point raster pixels, ordered as geometry.box_corners."""
    # cv2 fills a polygon's outline pixels too (about half a pixel too wide on every side):
    # inset each side by half a pixel so a box covers the pixels whose centres it contains.
    inset_m = 0.5 / float(np.hypot(raster_from_world[0, 0], raster_from_world[1, 0]))
    half_l = np.maximum(0.5 * np.asarray(length_m, dtype=float) - inset_m, 0.5 * inset_m)
    half_w = np.maximum(0.5 * np.asarray(width_m, dtype=float) - inset_m, 0.5 * inset_m)
    h = np.asarray(heading_rad, dtype=float)
    fwd = np.stack([np.cos(h), np.sin(h)], axis=-1) * half_l[:, None]
    left = np.stack([-np.sin(h), np.cos(h)], axis=-1) * half_w[:, None]
    corners = (
        np.asarray(xy_m, dtype=float)[:, None, :]
        + _CORNER_SIGNS[None, :, 0:1] * fwd[:, None, :]
        + _CORNER_SIGNS[None, :, 1:2] * left[:, None, :]
    )  # (N, 4, 2) world
    return to_fixed(apply(raster_from_world, corners))


def draw_boxes(
    plane: np.ndarray,
    raster_from_world: np.ndarray,
    xy_m: np.ndarray,
    heading_rad: np.ndarray,
    length_m: np.ndarray,
    width_m: np.ndarray,
    levels: np.ndarray | int,
) -> None:
    """Filled oriented boxes, one fillPoly per level."""
    if len(xy_m) == 0:
        return
    fixed = box_pixels(raster_from_world, xy_m, heading_rad, length_m, width_m)
    lv = np.asarray(levels)
    if lv.ndim == 0:
        cv2.fillPoly(plane, list(fixed), int(lv), cv2.LINE_8, SHIFT_BITS)
        return
    for level in np.unique(lv):
        cv2.fillPoly(plane, list(fixed[lv == level]), int(level), cv2.LINE_8, SHIFT_BITS)


def visible(xy_m: np.ndarray, centre_m: np.ndarray, radius_m: float) -> np.ndarray:
    """(N,) bool: within radius_m of centre_m (a cheap cull before drawing)."""
    d = np.asarray(xy_m).reshape(-1, 2) - np.asarray(centre_m)[None, :]
    return np.einsum("ij,ij->i", d, d) <= radius_m * radius_m


KIND_LUT = np.zeros(256, dtype=np.uint8)
for _kind, _level in cfg.KIND_LEVELS.items():
    KIND_LUT[_kind] = _level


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
        keep &= actors.kind != int(ActorKind.VEHICLE)
    idx = np.flatnonzero(keep)
    if len(idx) == 0:
        return 0
    kind = actors.kind[idx].astype(np.int64) & 0xFF
    levels: np.ndarray | int = 1 if binary else KIND_LUT[kind]
    draw_boxes(
        plane,
        raster_from_world,
        actors.xy_m[idx],
        actors.heading_rad[idx],
        np.maximum(actors.length_m[idx], config.min_box_m),
        np.maximum(actors.width_m[idx], config.min_box_m),
        levels,
    )
    return len(idx)


def draw_actor_frames(
    planes: list[np.ndarray],
    raster_from_world: np.ndarray,
    frames: list[Actors],
    config: RasterConfig,
    centre_m: np.ndarray,
    *,
    drop_vehicles: bool = False,
    binary: bool = False,
) -> list[int]:
    """draw_actors for several frames at once (one vectorised pass); boxes drawn per frame."""
    sizes = [len(a) for a in frames]
    if sum(sizes) == 0:
        return [0] * len(frames)
    xy = np.concatenate([a.xy_m.reshape(-1, 2) for a in frames])
    kind = np.concatenate([a.kind for a in frames]).astype(np.int64) & 0xFF
    keep = visible(xy, centre_m, config.view_radius_m + 5.0)
    if drop_vehicles:
        keep &= kind != int(ActorKind.VEHICLE)
    idx = np.flatnonzero(keep)
    frame_id = np.repeat(np.arange(len(frames)), sizes)[idx]
    counts = np.bincount(frame_id, minlength=len(frames)).tolist()
    if len(idx) == 0:
        return counts
    heading = np.concatenate([a.heading_rad for a in frames])[idx]
    length = np.maximum(np.concatenate([a.length_m for a in frames])[idx], config.min_box_m)
    width = np.maximum(np.concatenate([a.width_m for a in frames])[idx], config.min_box_m)
    fixed = box_pixels(raster_from_world, xy[idx], heading, length, width)
    level = np.ones(len(idx), dtype=np.int64) if binary else KIND_LUT[kind[idx]].astype(np.int64)
    key = frame_id * 256 + level
    order = np.argsort(key, kind="stable")
    key, fixed = key[order], fixed[order]
    cuts = np.flatnonzero(np.diff(key)) + 1
    for a, b in zip(np.concatenate([[0], cuts]), np.concatenate([cuts, [len(key)]]), strict=True):
        f, lv = divmod(int(key[a]), 256)
        cv2.fillPoly(planes[f], list(fixed[a:b]), lv, cv2.LINE_8, SHIFT_BITS)
    return counts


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
    cv2.fillPoly(
        plane, list(to_fixed(centres[:, None, :] + ring[None])), level, cv2.LINE_8, SHIFT_BITS
    )
