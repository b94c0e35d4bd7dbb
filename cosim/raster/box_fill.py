"""Filled oriented boxes by pixel-centre tests, compiled with numba.

A frame of a busy junction holds some 650 boxes over its five object frames; cv2.fillPoly costs
about a microsecond per polygon (most of it converting each polygon from Python), which alone was
more than half of the 2 ms frame budget. This kernel fills every box of a frame in one call.

Rule: pixel (u, v) has its centre at (u, v), as in `raster_from_world`. A box covers the pixels
whose centres lie inside it or on its edge, and always at least the pixel holding its centre, so a
box smaller than a pixel does not vanish. Boxes are filled in the order given and overwrite what
lies below them (callers sort by level so that brighter levels win overlaps).
"""

from __future__ import annotations

import functools
import math

import numpy as np

# Columns of the per-box parameter array.
CENTRE_U, CENTRE_V, AXIS_U, AXIS_V, HALF_LENGTH, HALF_WIDTH = range(6)


def _fill_boxes(
    planes: np.ndarray, plane_id: np.ndarray, levels: np.ndarray, boxes: np.ndarray
) -> None:
    n_planes, height, width = planes.shape
    for i in range(boxes.shape[0]):
        k = plane_id[i]
        if k < 0 or k >= n_planes:
            continue
        cu, cv = boxes[i, CENTRE_U], boxes[i, CENTRE_V]
        au, av = boxes[i, AXIS_U], boxes[i, AXIS_V]
        hl, hw = boxes[i, HALF_LENGTH], boxes[i, HALF_WIDTH]
        level = levels[i]
        ev = abs(av) * hl + abs(au) * hw  # the box's half extent along v
        v0, v1 = max(int(math.ceil(cv - ev)), 0), min(int(math.floor(cv + ev)), height - 1)
        plane = planes[k]
        for v in range(v0, v1 + 1):
            dv = v - cv
            # A row's pixels inside the box: the du in two slabs, |offset + du * slope| <= half,
            # along the axis (offset dv * av, slope au, half hl) and across it.
            lo, hi = -1e30, 1e30
            for j in range(2):
                offset, slope, half = (dv * av, au, hl) if j == 0 else (dv * au, -av, hw)
                if abs(slope) < 1e-12:
                    if abs(offset) > half:
                        lo = 1e30
                else:
                    a, b = (-half - offset) / slope, (half - offset) / slope
                    lo, hi = max(lo, min(a, b)), min(hi, max(a, b))
            if lo > hi:
                continue
            u0 = max(int(math.ceil(cu + lo - 1e-9)), 0)
            u1 = min(int(math.floor(cu + hi + 1e-9)), width - 1)
            if u0 <= u1:
                plane[v, u0 : u1 + 1] = level
        nu, nv = int(math.floor(cu + 0.5)), int(math.floor(cv + 0.5))
        if 0 <= nu < width and 0 <= nv < height:
            plane[nv, nu] = level


@functools.cache
def _compiled():
    """The kernel, compiled on first use (cached on disk by numba): importing numba costs
    0.6 s that a run without rasters need not pay."""
    import numba

    jit = numba.njit(cache=True, nogil=True)
    return jit(_fill_boxes)


def fill_box_array(
    planes: np.ndarray, plane_id: np.ndarray, levels: np.ndarray, boxes: np.ndarray
) -> None:
    """Box i (a row of `boxes`, columns CENTRE_U ... HALF_WIDTH, pixels) into
    planes[plane_id[i]] of the uint8 array (K, H, W) at levels[i]; plane ids out of range are
    skipped."""
    if planes.dtype != np.uint8 or planes.ndim != 3:
        raise ValueError(f"planes must be (K, H, W) uint8, got {planes.dtype} {planes.shape}")
    _compiled()(
        planes,
        np.ascontiguousarray(plane_id, dtype=np.int64),
        np.ascontiguousarray(levels, dtype=np.uint8),
        np.ascontiguousarray(boxes, dtype=np.float64),
    )
