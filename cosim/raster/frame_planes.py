"""A rasterizer's frame buffer and what each of its planes holds, so that the next frame keeps
the planes that did not change instead of drawing them again.

Each plane carries a key that names everything its pixels depend on: the layer, the view (the
raster_from_world matrix and the ego position, as bytes) and the layer's inputs (light states,
the id of a tick's actors, the route or trail points as bytes). Two planes with equal keys are
equal pixel for pixel, so a plane is kept where it stands, or copied from another plane of the
same group (a history frame that became the next older one while the ego stood still), only
when its key equals a key of the frame before. A plane whose key is None is never reused.

Keys that name an input by id() are sound because this object holds those inputs (`hold`)
until the frame after: an id cannot be reused while its object lives.
"""

from __future__ import annotations

from collections.abc import Hashable, Sequence
from typing import Any

import numpy as np

Key = Hashable | None


class FramePlanes:
    """The (C, H, W) uint8 frame buffer, its per-plane keys and a number stored per plane
    (the visible-actor count of an objects plane)."""

    def __init__(self, n_planes: int, height_px: int, width_px: int) -> None:
        self.frame = np.zeros((n_planes, height_px, width_px), dtype=np.uint8)
        self._keys: list[Key] = [None] * n_planes
        self._info: list[int] = [0] * n_planes
        self._old_keys: list[Key] = list(self._keys)
        self._old_info: list[int] = list(self._info)
        self._held: tuple[Any, ...] = ()
        self.kept = 0  # planes the last frame kept from the one before (not drawn)
        self._pending_held: tuple[Any, ...] = ()

    # ------------------------------------------------------------ one frame

    def start(self, hold: Sequence[Any]) -> None:
        """Begin a frame that reads the objects in `hold` (named by id in its keys). Until
        `finish`, every plane counts as unknown, so a frame that fails half way is redrawn."""
        self._old_keys, self._old_info = self._keys, self._info
        n = len(self._old_keys)
        self._keys, self._info = [None] * n, [0] * n
        self._new_keys: list[Key] = [None] * n
        self._new_info: list[int] = [0] * n
        self._pending_held = tuple(hold)

    def finish(self) -> None:
        old = set(self._old_keys)
        self.kept = sum(1 for k in self._new_keys if k is not None and k in old)
        self._keys, self._info = self._new_keys, self._new_info
        self._held = self._pending_held  # the frame before's objects may go now

    def forget(self) -> None:
        """Treat every plane as unknown: the next frame draws everything."""
        n = len(self._keys)
        self._keys, self._info = [None] * n, [0] * n
        self._old_keys, self._old_info = list(self._keys), list(self._info)

    def holds(self, plane: int, key: Key) -> bool:
        """Plane `plane` already holds what `key` names."""
        return key is not None and self._old_keys[plane] == key

    def drawn(self, plane: int, key: Key, info: int = 0) -> None:
        """Plane `plane` now holds what `key` names (None: not reusable)."""
        self._new_keys[plane] = key
        self._new_info[plane] = info

    def info(self, plane: int) -> int:
        return self._new_info[plane]

    def reuse(self, planes: Sequence[int], keys: Sequence[Key]) -> list[bool]:
        """Keep or copy, within the group `planes`, every plane whose key some plane of the
        group held before; returns which planes are done (the rest are to be drawn)."""
        old = {self._old_keys[p]: p for p in reversed(planes) if self._old_keys[p] is not None}
        source: dict[int, int] = {}
        for p, key in zip(planes, keys, strict=True):
            if key is None:
                continue
            if self._old_keys[p] == key:
                source[p] = p
            elif key in old:
                source[p] = old[key]
        self._copy_planes({t: s for t, s in source.items() if t != s})
        done = []
        for p, key in zip(planes, keys, strict=True):
            ok = p in source
            if ok:
                self.drawn(p, key, self._old_info[source[p]])
            done.append(ok)
        return done

    def _copy_planes(self, moves: dict[int, int]) -> None:
        """Plane copies target <- source, each source read before it is overwritten (a shift
        of the history frames runs oldest first); a cycle goes through a temporary copy."""
        frame = self.frame
        pending = dict(moves)
        saved: dict[int, np.ndarray] = {}
        while pending:
            read = {s for s in pending.values() if s not in saved}
            free = [t for t in pending if t not in read]
            if not free:  # a cycle: set one source aside, then its plane may be overwritten
                s = next(iter(read))
                saved[s] = frame[s].copy()
                continue
            for t in free:
                s = pending.pop(t)
                np.copyto(frame[t], saved[s] if s in saved else frame[s])
