"""Vectorized projection of many points onto one polyline, each within its own s window."""

from __future__ import annotations

import numpy as np

_CHUNK = 4096  # points per block: bounds the (N, W) temporaries


def project_windowed(
    pts_m: np.ndarray, s_m: np.ndarray, xy_m: np.ndarray, s_lo_m: np.ndarray, s_hi_m: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closest point of polyline pts_m (P, 2) with arc length s_m (P,) to each of xy_m (N, 2),
    searching only the segments that overlap [s_lo_m[i], s_hi_m[i]].

    Returns s (N,), lateral (N,) signed left-positive distance, segment index (N,).
    """
    xy = np.asarray(xy_m, dtype=float).reshape(-1, 2)
    lo = np.broadcast_to(np.asarray(s_lo_m, dtype=float), (len(xy),))
    hi = np.broadcast_to(np.asarray(s_hi_m, dtype=float), (len(xy),))
    parts = [
        _project_block(pts_m, s_m, xy[i : i + _CHUNK], lo[i : i + _CHUNK], hi[i : i + _CHUNK])
        for i in range(0, len(xy), _CHUNK)
    ]
    if not parts:
        return np.zeros(0), np.zeros(0), np.zeros(0, dtype=int)
    return tuple(np.concatenate(c) for c in zip(*parts, strict=True))  # type: ignore[return-value]


def _project_block(
    pts_m: np.ndarray, s_m: np.ndarray, xy_m: np.ndarray, s_lo_m: np.ndarray, s_hi_m: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    xy = xy_m
    n = len(xy)
    n_seg = len(pts_m) - 1
    lo = np.clip(np.searchsorted(s_m, s_lo_m, side="right") - 1, 0, n_seg - 1)
    hi = np.clip(np.searchsorted(s_m, s_hi_m, side="left"), lo + 1, n_seg)  # exclusive
    width = int((hi - lo).max())
    seg = lo[:, None] + np.arange(width)[None, :]  # (N, W)
    valid = seg < hi[:, None]
    seg = np.minimum(seg, n_seg - 1)
    a = pts_m[seg]  # (N, W, 2)
    d = pts_m[seg + 1] - a
    len2 = np.einsum("nwk,nwk->nw", d, d)
    q = xy[:, None, :] - a
    t = np.clip(np.einsum("nwk,nwk->nw", q, d) / np.where(len2 > 0.0, len2, 1.0), 0.0, 1.0)
    off = q - t[..., None] * d
    dist2 = np.where(valid, np.einsum("nwk,nwk->nw", off, off), np.inf)
    k = np.argmin(dist2, axis=1)
    r = np.arange(n)
    best_seg = seg[r, k]
    dk, qk = d[r, k], q[r, k]
    cross = dk[:, 0] * qk[:, 1] - dk[:, 1] * qk[:, 0]
    lateral = np.sqrt(dist2[r, k]) * np.where(cross >= 0.0, 1.0, -1.0)
    s = s_m[best_seg] + t[r, k] * np.sqrt(len2[r, k])
    return s, lateral, best_seg


def corner_vertices(pts_m: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """Indices (Q,) of the polyline's first, last and direction-changing points.

    A path densified with collinear points projects the same onto these vertices alone, with
    s at each vertex kept from the full path, at a fraction of the cost.
    """
    d = np.diff(pts_m, axis=0)
    n = np.linalg.norm(d, axis=1, keepdims=True)
    u = d / np.where(n > 0.0, n, 1.0)
    turn = np.abs(u[:-1, 0] * u[1:, 1] - u[:-1, 1] * u[1:, 0]) > tol
    turn |= np.einsum("ij,ij->i", u[:-1], u[1:]) < 0.0  # a reversal is a vertex too
    return np.concatenate([[0], np.nonzero(turn)[0] + 1, [len(pts_m) - 1]])
