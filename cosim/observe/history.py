"""The history ring the renderer reads: perceived scenes over T_scene, ego poses over T_pose.

Entries are kept by time, not by count, so any tick length works; a frame asked for a time
before the oldest entry gets the oldest one (the scene is assumed unchanged before it).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from cosim.world.state import Actors, EgoState, LightStates, Snapshot

_EPS_S = 1e-6


class HistoryWindow(Protocol):
    """What the ring needs to know of the frames read from it: how far back scenes and poses
    reach and how they are sampled. cosim.raster.config.RasterConfig is one (the history does
    not import the raster, which reads it)."""

    @property
    def t_scene_s(self) -> float: ...

    @property
    def t_pose_s(self) -> float: ...

    @property
    def dt_s(self) -> float: ...

    @property
    def n_pose_points(self) -> int: ...

    def scene_offsets_s(self) -> tuple[float, ...]: ...


@dataclass(frozen=True)
class SceneFrame:
    """The perceived scene at one tick."""

    time_s: float
    actors: Actors
    lights: LightStates


class _PoseArrays:
    """The ego entries' times (K,), positions (K, 2) and headings (K,) as arrays, appended at
    the end and dropped at the front, so that the trail (read every frame) is a slice."""

    def __init__(self, capacity: int = 64) -> None:
        self.time_s = np.empty(capacity)
        self.xy_m = np.empty((capacity, 2))
        self.heading_rad = np.empty(capacity)
        self.lo = self.hi = 0

    def copy(self) -> _PoseArrays:
        out = _PoseArrays(max(2 * (self.hi - self.lo), 16))
        n = out.hi = self.hi - self.lo
        out.time_s[:n] = self.time_s[self.lo : self.hi]
        out.xy_m[:n] = self.xy_m[self.lo : self.hi]
        out.heading_rad[:n] = self.heading_rad[self.lo : self.hi]
        return out

    def append(self, time_s: float, ego: EgoState) -> None:
        if self.hi == len(self.time_s):  # full: the live entries to the front of new arrays
            live = self.copy()
            self.time_s, self.xy_m, self.heading_rad = live.time_s, live.xy_m, live.heading_rad
            self.lo, self.hi = 0, live.hi
        self.time_s[self.hi] = time_s
        self.xy_m[self.hi] = np.asarray(ego.xy_m, dtype=float).reshape(2)
        self.heading_rad[self.hi] = ego.heading_rad
        self.hi += 1

    def popleft(self) -> None:
        self.lo += 1

    def clear(self) -> None:
        self.lo = self.hi = 0


class History:
    """Ring of the last T_scene of perceived snapshots and the last T_pose of ego states."""

    def __init__(self, config: HistoryWindow) -> None:
        self.config = config
        self._scenes: deque[SceneFrame] = deque()
        self._egos: deque[tuple[float, EgoState]] = deque()
        self._poses = _PoseArrays()  # the same entries as _egos
        # Trail sample times relative to now, oldest first.
        self._trail_offsets_s = -config.dt_s * np.arange(config.n_pose_points - 1, -1, -1)

    def __len__(self) -> int:
        return len(self._egos)

    def copy(self) -> History:
        """A snapshot of the ring (entries are immutable, so the copy is shallow)."""
        out = History(self.config)
        out._scenes = deque(self._scenes)
        out._egos = deque(self._egos)
        out._poses = self._poses.copy()
        return out

    def clear(self) -> None:
        self._scenes.clear()
        self._egos.clear()
        self._poses.clear()

    def push(self, snapshot: Snapshot, ego: EgoState) -> None:
        """Add one tick (times must increase)."""
        self.push_parts(snapshot.time_s, snapshot.actors, snapshot.lights, ego)

    def push_parts(self, time_s: float, actors: Actors, lights: LightStates, ego: EgoState) -> None:
        if self._egos and time_s <= self._egos[-1][0]:
            raise ValueError(f"history times must increase ({time_s} after {self._egos[-1][0]})")
        self._scenes.append(SceneFrame(time_s, actors, lights))
        self._egos.append((time_s, ego))
        self._poses.append(time_s, ego)
        # Keep one entry older than the window so that the oldest frame is exact.
        while len(self._scenes) > 1 and self._scenes[1].time_s <= time_s - self.config.t_scene_s:
            self._scenes.popleft()
        while len(self._egos) > 1 and self._egos[1][0] <= time_s - self.config.t_pose_s:
            self._egos.popleft()
            self._poses.popleft()

    @property
    def time_s(self) -> float:
        if not self._egos:
            raise ValueError("history is empty")
        return self._egos[-1][0]

    @property
    def ego(self) -> EgoState:
        """The newest ego state."""
        if not self._egos:
            raise ValueError("history is empty")
        return self._egos[-1][1]

    def scene_frames(self) -> list[SceneFrame]:
        """One frame per scene offset (oldest first): the newest entry at or before each time."""
        now = self.time_s
        out: list[SceneFrame] = []
        for offset in self.config.scene_offsets_s():
            want = now + offset + _EPS_S
            pick = self._scenes[0]
            for frame in self._scenes:
                if frame.time_s <= want:
                    pick = frame
                else:
                    break
            out.append(pick)
        return out

    def timed_ego_states(self) -> list[tuple[float, EgoState]]:
        """(time_s, ego state) over T_pose (plus the one just older), oldest first."""
        return list(self._egos)

    def past_poses(self) -> tuple[np.ndarray, np.ndarray]:
        """Ego poses sampled every dt_s over T_pose, oldest first, current last, only where the
        history reaches: xy_m (K, 2), heading_rad (K,)."""
        now = self.time_s
        p = self._poses
        times = p.time_s[p.lo : p.hi]
        want = now + self._trail_offsets_s
        want = want[want >= times[0] - _EPS_S]
        idx = np.searchsorted(times, want + _EPS_S, side="right") - 1 + p.lo
        return p.xy_m[idx], p.heading_rad[idx]
