"""Mirrored training examples: the scene and its future flipped left to right about the ego's
axis, which turns a right-hand-traffic example into a left-hand-traffic one (roads, lanes,
lights, route, other traffic and the expert's future all flip together, so the example stays
true). `cosim train --mirror P` draws a share P of the examples so (off by default).

The flip is about the ego's column u0 (pixel centres are integers, so u -> 2 u0 - u): the ego
stays where the model expects it. Columns whose mirror image falls outside the frame (one, for
a frame of 2 u0 columns) are left empty.
"""

from __future__ import annotations

from typing import Any

import numpy as np

# Per-pixel arrays of an example (agent.dataset.make_example) whose last axis is u.
PLANES = ("inputs", "ego_box_future", "objects_future", "objects_now", "road_mask", "geom_mask")


def mirror_columns(plane: np.ndarray, ego_u_px: int) -> np.ndarray:
    """A copy of `plane` (..., W) flipped about column u0: out[..., i] = plane[..., 2 u0 - i]."""
    width = plane.shape[-1]
    out = np.zeros_like(plane)
    src = 2 * ego_u_px - np.arange(width)
    ok = (src >= 0) & (src < width)
    out[..., ok] = plane[..., src[ok]]
    return out


def mirror_example(example: dict[str, Any], ego_u_px: float) -> dict[str, Any]:
    """The example seen in a mirror: planes flipped, waypoints' u -> 2 u0 - u, headings negated
    (they are relative to the view's up axis), speeds and weights unchanged."""
    u0 = int(round(ego_u_px))
    if abs(u0 - ego_u_px) > 1e-9:
        raise ValueError(f"mirroring needs the ego on a pixel centre, got u0 = {ego_u_px}")
    out = dict(example)
    for key in PLANES:
        out[key] = mirror_columns(example[key], u0)
    waypoints = np.array(example["waypoints_px"], copy=True)
    waypoints[..., 0] = 2 * u0 - waypoints[..., 0]
    out["waypoints_px"] = waypoints
    out["heading_rad"] = -np.asarray(example["heading_rad"])
    return out
