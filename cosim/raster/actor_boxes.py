"""The object channels: the actor boxes of several history frames, each into its plane.

A tick's actors become a world table once (`actor_table`: centre, unit heading, drawn size,
grey level, vehicle flag); every frame that shows that tick (T_scene / dt consecutive frames)
only transforms its rows into the view. One compiled pass per frame culls the rows to the
view's radius, transforms them and orders them by level (ascending, so that brighter kinds win
overlaps); box_fill then fills them.

The view transform is applied per box in plain float arithmetic. The earlier path applied it as
one BLAS product, whose result can differ from this in the last bit; a pixel differs only where
its centre lies on a box edge to within that bit, which the frames of a whole SUMO run do not
show (tests/test_raster_reuse.py compares them).
"""

from __future__ import annotations

import functools

import numpy as np

from cosim.raster import config as cfg
from cosim.raster.box_fill import fill_box_array
from cosim.raster.config import RasterConfig
from cosim.world.state import ActorKind, Actors

# Columns of an actor table.
X, Y, COS, SIN, LENGTH, WIDTH, LEVEL, IS_VEHICLE = range(8)
CULL_MARGIN_M = 5.0  # actors this far beyond the view's radius are still drawn (their box may)

KIND_LUT = np.zeros(256, dtype=np.uint8)
for _kind, _level in cfg.KIND_LEVELS.items():
    KIND_LUT[_kind] = _level
_KIND_ORDER = np.unique(KIND_LUT).astype(np.float64)  # every level a kind can take, ascending
_BINARY_ORDER = np.ones(1)


def actor_table(actors: Actors, config: RasterConfig, binary: bool = False) -> np.ndarray:
    """(N, 8) float world boxes of one tick's actors (columns X ... IS_VEHICLE): sizes at least
    config.min_box_m, level by kind (1 when binary)."""
    n = len(actors)
    out = np.empty((n, 8))
    out[:, X:Y + 1] = np.asarray(actors.xy_m, dtype=float).reshape(n, 2)  # fmt: skip
    heading = np.asarray(actors.heading_rad, dtype=float)
    out[:, COS] = np.cos(heading)
    out[:, SIN] = np.sin(heading)
    out[:, LENGTH] = np.maximum(actors.length_m, config.min_box_m)
    out[:, WIDTH] = np.maximum(actors.width_m, config.min_box_m)
    kind = np.asarray(actors.kind).astype(np.int64)
    out[:, LEVEL] = 1.0 if binary else KIND_LUT[kind & 0xFF]
    out[:, IS_VEHICLE] = kind == int(ActorKind.VEHICLE)
    return out


def _view_rows(
    table: np.ndarray,
    plane_of_row: np.ndarray,
    t: np.ndarray,
    scale: float,
    centre_x: float,
    centre_y: float,
    radius2: float,
    drop_vehicles: bool,
    level_order: np.ndarray,
    rows: np.ndarray,
    row_plane: np.ndarray,
    row_level: np.ndarray,
    counts: np.ndarray,
) -> int:
    """Rows of `table` within the radius into box_fill rows (pixels), by level ascending;
    counts[k] += the rows kept of plane k. Returns how many rows were written."""
    m = table.shape[0]
    keep = np.zeros(m, dtype=np.bool_)
    for i in range(m):
        dx, dy = table[i, X] - centre_x, table[i, Y] - centre_y
        if dx * dx + dy * dy <= radius2 and not (drop_vehicles and table[i, IS_VEHICLE] != 0.0):
            keep[i] = True
            counts[plane_of_row[i]] += 1
    a00, a01, a02 = t[0, 0], t[0, 1], t[0, 2]
    a10, a11, a12 = t[1, 0], t[1, 1], t[1, 2]
    n = 0
    for level in level_order:
        for i in range(m):
            if not keep[i] or table[i, LEVEL] != level:
                continue
            x, y, c, s = table[i, X], table[i, Y], table[i, COS], table[i, SIN]
            rows[n, 0] = a00 * x + a01 * y + a02
            rows[n, 1] = a10 * x + a11 * y + a12
            rows[n, 2] = (a00 * c + a01 * s) / scale
            rows[n, 3] = (a10 * c + a11 * s) / scale
            rows[n, 4] = (0.5 * scale) * table[i, LENGTH]
            rows[n, 5] = (0.5 * scale) * table[i, WIDTH]
            row_plane[n] = plane_of_row[i]
            row_level[n] = np.uint8(level)
            n += 1
    return n


@functools.cache
def _compiled():
    """Compiled on first use and cached on disk, as box_fill's kernel."""
    import numba

    return numba.njit(cache=True, nogil=True)(_view_rows)


def draw_actor_frames(
    planes: np.ndarray,
    raster_from_world: np.ndarray,
    frames: list[Actors],
    config: RasterConfig,
    centre_m: np.ndarray,
    *,
    drop_vehicles: bool = False,
    binary: bool = False,
) -> list[int]:
    """The actors of frame k in view into planes[k] of (K, H, W) (level by kind, or 1 when
    binary); returns how many actors each frame has within the view's radius (plus
    CULL_MARGIN_M)."""
    tables = [actor_table(a, config, binary) for a in frames]
    return draw_table_frames(
        planes, raster_from_world, tables, config, centre_m, drop_vehicles, binary
    )


def draw_table_frames(
    planes: np.ndarray,
    raster_from_world: np.ndarray,
    tables: list[np.ndarray],
    config: RasterConfig,
    centre_m: np.ndarray,
    drop_vehicles: bool = False,
    binary: bool = False,
) -> list[int]:
    """draw_actor_frames from the frames' actor tables (binary: the tables' levels are 1)."""
    sizes = [len(tb) for tb in tables]
    if sum(sizes) == 0:
        return [0] * len(tables)
    table = np.concatenate(tables)
    plane_of_row = np.repeat(np.arange(len(tables), dtype=np.int64), sizes)
    t = np.ascontiguousarray(raster_from_world, dtype=np.float64)
    radius_m = config.view_radius_m + CULL_MARGIN_M
    rows = np.empty((len(table), 6))
    row_plane = np.empty(len(table), dtype=np.int64)
    row_level = np.empty(len(table), dtype=np.uint8)
    counts = np.zeros(len(tables), dtype=np.int64)
    n = _compiled()(
        table,
        plane_of_row,
        t,
        float(np.hypot(t[0, 0], t[1, 0])),  # px per metre (the transform is conformal)
        float(centre_m[0]),
        float(centre_m[1]),
        radius_m * radius_m,
        bool(drop_vehicles),
        _BINARY_ORDER if binary else _KIND_ORDER,
        rows,
        row_plane,
        row_level,
        counts,
    )
    if n:
        fill_box_array(planes, row_plane[:n], row_level[:n], rows[:n])
    return counts.tolist()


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
    """Boxes of the actors in view into one plane (H, W); returns how many."""
    return draw_actor_frames(
        plane[None],
        raster_from_world,
        [actors],
        config,
        centre_m,
        drop_vehicles=drop_vehicles,
        binary=binary,
    )[0]
