"""How whole the one-pixel lines of a map are in the views of its roads: drawn in each view (the
raster's way, `StaticLayers.draw_lines`) against cut out of a north-up tile by nearest sampling
(how the raster drew them before, and how the areas still are drawn).

    python benchmarks/thin_lines.py sumo://tools/game/DRT/osm.net.xml [--views 200] [--m-per-px 0.4]

For views centred on random points of the net's car lanes, heading along them, it prints the
line pixels the tile cut-out keeps (against those drawn in the view) and the pieces (8-connected
components) each way, and the median time the raster takes to draw a view's lines.
docs/raster.md, "Speed".
"""

from __future__ import annotations

import argparse
import time

import cv2
import numpy as np

from cosim.raster.config import RasterConfig
from cosim.raster.static_layers import StaticLayers
from cosim.raster.transform import SHIFT_BITS, apply, raster_from_world, to_fixed
from cosim.scenario.config import SUMO_PREFIX
from cosim.sumo.home import sumo_home
from cosim.world.roadmap import RoadMap

TILE_MARGIN_PX = 8


def _net_path(text: str) -> str:
    """A net file, or sumo://REL inside the SUMO package."""
    if text.startswith(SUMO_PREFIX):
        return str(sumo_home() / text[len(SUMO_PREFIX) :])
    return text


def _cut_from_tile(layers: StaticLayers, to_view: np.ndarray, config: RasterConfig) -> np.ndarray:
    """The lines plane as a north-up tile around the view would hold it, cut out by nearest
    sampling."""
    w, h = config.width_px, config.height_px
    corners = np.array([(-0.5, -0.5), (w - 0.5, -0.5), (w - 0.5, h - 0.5), (-0.5, h - 0.5)])
    world = apply(np.linalg.inv(to_view), corners)
    lo = world.min(0) - TILE_MARGIN_PX * config.m_per_px
    hi = world.max(0) + TILE_MARGIN_PX * config.m_per_px
    r = 1.0 / config.m_per_px
    tile_from_world = np.array([[r, 0.0, -lo[0] * r], [0.0, -r, hi[1] * r], [0.0, 0.0, 1.0]])
    size = (int(np.ceil((hi[1] - lo[1]) * r)) + 1, int(np.ceil((hi[0] - lo[0]) * r)) + 1)
    tile = np.zeros(size, np.uint8)
    lines = layers._lines
    for level in lines.levels:
        pts = [
            to_fixed(apply(tile_from_world, p))
            for p, lv in zip(lines.pts, lines.level, strict=True)
            if lv == level
        ]
        cv2.polylines(
            tile, pts, False, level, config.px(config.line_width_m), cv2.LINE_8, SHIFT_BITS
        )
    view_from_tile = (to_view @ np.linalg.inv(tile_from_world))[:2]
    return cv2.warpAffine(tile, view_from_tile, (w, h), flags=cv2.INTER_NEAREST)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("net")
    ap.add_argument("--views", type=int, default=200)
    ap.add_argument("--m-per-px", type=float, default=0.4, help="the shipped driver's: 0.4")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    roadmap = RoadMap.load(_net_path(args.net))
    side = int(round(80.0 / args.m_per_px))  # an 80 m view, as the shipped driver's
    config = RasterConfig(
        width_px=side, height_px=side, m_per_px=args.m_per_px, ego_px=(side / 2, side * 0.8)
    )
    layers = StaticLayers(roadmap, config)
    lanes = [
        ln
        for ln in roadmap.lanes.values()
        if ln.allows_vehicles and not ln.is_internal and len(ln.centerline_m) >= 2
    ]
    rng = np.random.default_rng(args.seed)
    drawn_px = cut_px = drawn_pieces = cut_pieces = 0
    draw_s: list[float] = []  # the raster's own drawing of a view's lines (and stop lines)
    for _ in range(args.views):
        lane = lanes[rng.integers(len(lanes))]
        k = int(rng.integers(len(lane.centerline_m) - 1))
        a, b = lane.centerline_m[k], lane.centerline_m[k + 1]
        at = a + rng.random() * (b - a)
        to_view = raster_from_world(at, float(np.arctan2(*(b - a)[::-1])), config)
        drawn = np.zeros((side, side), np.uint8)
        t0 = time.perf_counter()
        layers.draw_lines(to_view, drawn, np.zeros_like(drawn))
        draw_s.append(time.perf_counter() - t0)
        cut = _cut_from_tile(layers, to_view, config)
        drawn_px += int((drawn > 0).sum())
        cut_px += int((cut > 0).sum())
        drawn_pieces += cv2.connectedComponents((drawn > 0).astype(np.uint8), connectivity=8)[0] - 1
        cut_pieces += cv2.connectedComponents((cut > 0).astype(np.uint8), connectivity=8)[0] - 1
    print(
        f"{args.net}: {args.views} views at {args.m_per_px} m/px, lines "
        f"{config.px(config.line_width_m)} px wide\n"
        f"  line pixels: drawn in the view {drawn_px}, cut from a tile {cut_px} "
        f"({cut_px / max(drawn_px, 1):.3f} of them)\n"
        f"  pieces: drawn in the view {drawn_pieces}, cut from a tile {cut_pieces} "
        f"({cut_pieces / max(drawn_pieces, 1):.1f} times as many)\n"
        f"  drawing a view's lines: median {1e3 * float(np.median(draw_s)):.3f} ms"
    )


if __name__ == "__main__":
    main()
