"""Map layers that never change: roadmap (3 channels) and speed limit.

The areas (road surface, crosswalks) and the speed-limit lane centres are drawn at the raster
resolution into world-aligned tiles (north up) that overlap by more than a view's diagonal, so
any view, however rotated, lies inside one tile and is cut out with a single cv2.warpAffine.
Tiles are drawn on first use and kept (least recently used out). The thin lines (lane lines,
curbs, stop lines) are drawn into each view itself: a line one pixel wide, cut out of a tile
at an angle by nearest sampling, loses pixels wherever the two grids beat against each other
(on two real OSM nets of the SUMO package, 7-14 % of its pixels, in 17-19 times as many
pieces: benchmarks/thin_lines.py), so a road at 20-35 degrees to the map's axes would be drawn
in dashes that an axis-aligned road never shows.
"""

from __future__ import annotations

import math
import weakref
from collections import OrderedDict
from dataclasses import dataclass

import cv2
import numpy as np
import shapely
from shapely.geometry import Polygon, box

from cosim.raster import config as cfg
from cosim.raster.config import RasterConfig
from cosim.raster.transform import SHIFT_BITS, apply, to_fixed
from cosim.world.roadmap import RoadMap

N_STATIC = 4  # planes per tile: surface, lines (empty: draw_lines), crosswalks, speed limit
MAX_TILES = 24


@dataclass(frozen=True)
class _Lines:
    """Polylines in world metres with one grey level each, and their bounding boxes (K, 4);
    also all their points end to end (P, 2), to transform a view's lines in one operation."""

    pts: tuple[np.ndarray, ...]
    level: np.ndarray
    bbox: np.ndarray
    flat: np.ndarray
    count: np.ndarray
    ends: list[int]  # line k ends before point ends[k] of flat
    levels: tuple[int, ...]  # the distinct levels, lowest first

    @staticmethod
    def of(items: list[tuple[np.ndarray, int]]) -> _Lines:
        pts = tuple(np.asarray(p, dtype=float).reshape(-1, 2) for p, _ in items)
        bb = np.array([[*p.min(0), *p.max(0)] for p in pts]) if pts else np.zeros((0, 4))
        count = np.array([len(p) for p in pts], dtype=int)
        flat = np.concatenate(pts) if pts else np.zeros((0, 2))
        level = np.array([lv for _, lv in items], dtype=int)
        levels = tuple(sorted({int(v) for v in level}))
        return _Lines(pts, level, bb, flat, count, np.cumsum(count).tolist(), levels)

    def fixed_px(self, sel: np.ndarray, to_px: np.ndarray) -> list[np.ndarray]:
        """Lines sel through to_px (world -> pixels) as cv2's fixed-point polylines (a few
        numpy operations in all, not per line: a view holds tens to hundreds of lines)."""
        if len(sel) == len(self.count):  # every line (a small map): no gather
            pts, ends = self.flat, self.ends
        else:
            pts = np.concatenate([self.pts[k] for k in sel.tolist()])
            ends = np.cumsum(self.count[sel]).tolist()
        fixed = to_fixed(apply(to_px, pts))
        return [fixed[a:b] for a, b in zip([0, *ends[:-1]], ends, strict=True)]

    def within(self, bounds: tuple[float, float, float, float]) -> np.ndarray:
        x0, y0, x1, y1 = bounds
        b = self.bbox
        if len(b) == 0:
            return np.zeros(0, dtype=int)
        return np.flatnonzero((b[:, 0] <= x1) & (b[:, 2] >= x0) & (b[:, 1] <= y1) & (b[:, 3] >= y0))


def _rings(geom: shapely.Geometry) -> list[np.ndarray]:
    out: list[np.ndarray] = []
    for g in getattr(geom, "geoms", [geom]):
        if isinstance(g, Polygon) and not g.is_empty:
            out.append(np.asarray(g.exterior.coords)[:, :2])
            out.extend(np.asarray(r.coords)[:, :2] for r in g.interiors)
    return out


def _lane_lines(rm: RoadMap) -> list[tuple[np.ndarray, int]]:
    """Left edges of normal car lanes: dividers between same-direction lanes, else centre line."""
    items: list[tuple[np.ndarray, int]] = []
    for lane_ids in rm.edge_lanes.values():
        cars = [rm.lanes[i] for i in lane_ids if rm.lanes[i].allows_vehicles]
        cars = [ln for ln in cars if len(ln.centerline_m) >= 2]
        top = max((ln.index for ln in cars), default=-1)
        for ln in cars:
            edge = shapely.LineString(ln.centerline_m).offset_curve(0.5 * ln.width_m)
            if edge.is_empty or edge.geom_type != "LineString":
                continue
            level = cfg.LINE_CENTRE if ln.index == top else cfg.LINE_LANE
            items.append((np.asarray(edge.coords), level))
    return items


def _stop_lines(
    rm: RoadMap, with_stop_signs: bool, with_signal_lines: bool
) -> list[tuple[np.ndarray, int]]:
    """Stop lines by their from-lane: a stop sign's (with_stop_signs), a signal's
    (with_signal_lines: without them the lights channel alone says where a signal holds)."""
    level_by_lane: dict[str, int] = {}
    line_by_lane: dict[str, np.ndarray] = {}
    for lk in rm.links:
        if not lk.allows_vehicles:
            continue
        if lk.is_stop_sign:
            level = cfg.MARK_STOP_SIGN if with_stop_signs else 0
        elif lk.tls_id:
            level = cfg.MARK_SIGNAL_STOP if with_signal_lines else 0
        else:
            continue
        level_by_lane[lk.from_lane] = max(level_by_lane.get(lk.from_lane, 0), level)
        line_by_lane[lk.from_lane] = lk.stop_line_m
    return [(line_by_lane[k], v) for k, v in level_by_lane.items() if v > 0]


class StaticLayers:
    """The pre-rendered static planes of one road map at one raster config."""

    def __init__(self, roadmap: RoadMap, config: RasterConfig) -> None:
        self.config = config
        self.roadmap = roadmap
        xmin, ymin, xmax, ymax = roadmap.bounds_m
        self.origin_m = (xmin - 10.0, ymax + 10.0)  # world (x, y) of canvas pixel (0, 0)
        self.stride_px = config.tile_px
        self.tile_size_px = (
            config.tile_px + int(math.ceil(math.hypot(config.width_px, config.height_px))) + 4
        )
        r = 1.0 / config.m_per_px
        x0, y1 = self.origin_m
        self.canvas_from_world = np.array([[r, 0.0, -x0 * r], [0.0, -r, y1 * r], [0.0, 0.0, 1.0]])
        self.world_from_canvas = np.linalg.inv(self.canvas_from_world)
        self._tiles: OrderedDict[tuple[int, int], np.ndarray] = OrderedDict()
        veh = [
            ln for ln in roadmap.lanes.values() if ln.allows_vehicles and len(ln.centerline_m) >= 2
        ]
        self._surface_other = [
            ln.polygon
            for ln in roadmap.lanes.values()
            if not ln.allows_vehicles and not ln.polygon.is_empty
        ]
        # lane lines and curbs, one plane: drawn by level, the curbs (highest) last
        curbs = [(ring, cfg.LINE_CURB) for ring in _rings(roadmap.drivable)]
        self._lines = _Lines.of(_lane_lines(roadmap) + curbs)
        self._stops = {
            flag: _Lines.of(_stop_lines(roadmap, flag, config.signal_stop_lines))
            for flag in (True, False)
        }
        self._speed = _Lines.of(
            [
                (
                    ln.centerline_m,
                    int(np.clip(round(255 * ln.speed_limit_mps / cfg.SPEED_SCALE_MPS), 1, 255)),
                )
                for ln in sorted(veh, key=lambda ln: ln.is_internal)  # normal lanes win overlaps
            ]
        )
        self._crosswalks = [c.polygon for c in roadmap.crosswalks if not c.polygon.is_empty]

    # ------------------------------------------------------------ tiles

    @property
    def cache_bytes(self) -> int:
        return sum(t.nbytes for t in self._tiles.values())

    def tile_bounds_m(self, i: int, j: int) -> tuple[float, float, float, float]:
        m = self.config.m_per_px
        x0, y1 = self.origin_m
        u0, v0 = i * self.stride_px, j * self.stride_px
        size = self.tile_size_px
        return (
            x0 + (u0 - 1) * m,
            y1 - (v0 + size + 1) * m,
            x0 + (u0 + size + 1) * m,
            y1 - (v0 - 1) * m,
        )

    def tile(self, i: int, j: int) -> np.ndarray:
        """(S, S, 4) uint8 tile whose pixel (0, 0) is canvas pixel (i, j) * stride: the areas
        and the speed limit (the thin lines are the view's own, view())."""
        key = (i, j)
        t = self._tiles.get(key)
        if t is None:
            t = self._draw_tile(i, j)
            self._tiles[key] = t
            while len(self._tiles) > MAX_TILES:
                self._tiles.popitem(last=False)
        else:
            self._tiles.move_to_end(key)
        return t

    def _draw_tile(self, i: int, j: int) -> np.ndarray:
        c = self.config
        size = self.tile_size_px
        tile_from_world = self.canvas_from_world.copy()
        tile_from_world[0, 2] -= i * self.stride_px
        tile_from_world[1, 2] -= j * self.stride_px
        bounds = self.tile_bounds_m(i, j)
        clip = box(*bounds)
        planes = np.zeros((N_STATIC, size, size), dtype=np.uint8)

        def fill(plane: np.ndarray, geoms: list, level: int) -> None:
            rings: list[np.ndarray] = []
            for g in geoms:
                if g.intersects(clip):
                    rings.extend(
                        to_fixed(apply(tile_from_world, r)) for r in _rings(g.intersection(clip))
                    )
            if rings:
                cv2.fillPoly(plane, rings, level, cv2.LINE_8, SHIFT_BITS)

        fill(planes[0], self._surface_other, cfg.ROAD_NON_VEHICLE)
        fill(planes[0], [self.roadmap.drivable], cfg.ROAD_DRIVABLE)
        fill(planes[2], self._crosswalks, cfg.MARK_CROSSWALK)
        # Speed: draw in order so that normal lanes overwrite internal ones at their joins.
        idx = self._speed.within(bounds)
        width = c.px(c.lane_centre_width_m)
        for k in idx:
            pts = to_fixed(apply(tile_from_world, self._speed.pts[k]))
            cv2.polylines(
                planes[3], [pts], False, int(self._speed.level[k]), width, cv2.LINE_8, SHIFT_BITS
            )
        return np.ascontiguousarray(planes.transpose(1, 2, 0))

    # ------------------------------------------------------------ views

    def view(self, raster_from_world: np.ndarray, out: np.ndarray) -> None:
        """Cut the view's areas and speed limit out of the right tile into out (H, W, 4) uint8
        (its lines plane left empty: draw_lines)."""
        c = self.config
        m = raster_from_world @ self.world_from_canvas  # raster_from_canvas
        w, h = c.width_px, c.height_px
        x0, y0, _, _ = _view_bounds(m, w, h, 0.0)  # in canvas pixels: they pick the tile
        i = int(math.floor((x0 - 2.0) / self.stride_px))
        j = int(math.floor((y0 - 2.0) / self.stride_px))
        tile = self.tile(i, j)
        m = m[:2].copy()  # raster_from_tile: the tile's pixel (0, 0) is canvas (i, j) * stride
        m[:, 2] += m[:, 0] * (i * self.stride_px) + m[:, 1] * (j * self.stride_px)
        flags = cv2.INTER_NEAREST if c.static_interp == "nearest" else cv2.INTER_LINEAR
        cv2.warpAffine(
            tile, m, (w, h), dst=out, flags=flags, borderMode=cv2.BORDER_CONSTANT, borderValue=0
        )

    def draw_lines(
        self,
        raster_from_world: np.ndarray,
        lines: np.ndarray,
        markings: np.ndarray,
        with_stop_signs: bool = True,
    ) -> None:
        """Draw the view's lane lines and curbs into lines (H, W) and its stop lines into
        markings (H, W), over the crosswalks there; both contiguous uint8 planes."""
        c = self.config
        pad_px = c.px(max(c.line_width_m, c.stop_line_width_m)) + 2
        bounds = _view_bounds(raster_from_world, c.width_px, c.height_px, pad_px)  # world m
        _draw_lines(lines, self._lines, raster_from_world, bounds, c.px(c.line_width_m))
        stops = self._stops[with_stop_signs]
        _draw_lines(markings, stops, raster_from_world, bounds, c.px(c.stop_line_width_m))


def _view_bounds(
    raster_from: np.ndarray, w: int, h: int, pad_px: float
) -> tuple[float, float, float, float]:
    """Bounds (x0, y0, x1, y1), in the frame raster_from maps to the view, of a view of w x h
    pixels and pad_px around; the 2x2 inverse in plain floats (np.linalg.inv and friends cost
    more than the whole computation here)."""
    a, b, tu = (float(v) for v in raster_from[0])
    cc, d, tv = (float(v) for v in raster_from[1])
    det = a * d - b * cc
    xs, ys = [], []
    for u, v in ((-pad_px, -pad_px), (w + pad_px, -pad_px), (w + pad_px, h + pad_px),
                 (-pad_px, h + pad_px)):  # fmt: skip
        du, dv = u - 0.5 - tu, v - 0.5 - tv
        xs.append((d * du - b * dv) / det)
        ys.append((a * dv - cc * du) / det)
    return min(xs), min(ys), max(xs), max(ys)


def _draw_lines(
    plane: np.ndarray, layer: _Lines, to_px: np.ndarray, bounds: tuple, width_px: int
) -> None:
    """Draw the layer's lines within bounds (world metres) into plane through to_px (world ->
    pixels), each at its level."""
    idx = layer.within(bounds)
    if len(idx) == 0:
        return
    pts = layer.fixed_px(idx, to_px)
    if len(layer.levels) == 1:
        cv2.polylines(plane, pts, False, layer.levels[0], width_px, cv2.LINE_8, SHIFT_BITS)
        return
    levels = layer.level[idx].tolist()
    for level in layer.levels:  # the higher level over the lower
        mine = [p for p, lv in zip(pts, levels, strict=True) if lv == level]
        if mine:
            cv2.polylines(plane, mine, False, level, width_px, cv2.LINE_8, SHIFT_BITS)


_SHARED: weakref.WeakKeyDictionary[RoadMap, dict[RasterConfig, StaticLayers]] = (
    weakref.WeakKeyDictionary()
)


def static_layers(roadmap: RoadMap, config: RasterConfig) -> StaticLayers:
    """The StaticLayers of this map and config, shared by every renderer in the process."""
    per_map = _SHARED.setdefault(roadmap, {})
    if config not in per_map:
        per_map[config] = StaticLayers(roadmap, config)
    return per_map[config]
