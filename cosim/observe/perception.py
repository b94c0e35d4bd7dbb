"""The perception model between SUMO's truth and the policy's view of it.

Perfect by default (observe returns its input). Otherwise, in this order each tick:
latency (the snapshot from latency_ticks ago), light lag (lights a further light_lag_ticks
older), light drop-out (a whole signal reads unknown: every letter UNKNOWN_LIGHT = "?"),
missed detections (each actor independently with miss_prob), Gaussian noise on box centre
(per axis, position_noise_m) and heading, false positives (a Poisson number per tick of
car-sized boxes 5-40 m from the ego, on a nearby lane when a road map is given), and with
track=True a constant-velocity Kalman filter per actor id whose tracks are what the policy sees
(tracks coast through misses for up to MAX_COAST_TICKS; a track shows after MIN_HITS detections,
so one-tick false positives never show). Seeded: the same seed gives the same output.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field, replace

import numpy as np

from cosim.scenario.config import PerceptionConfig
from cosim.world.geometry import heading_at_s, point_at_s
from cosim.world.roadmap import RoadMap
from cosim.world.state import (
    TICK_S,
    UNKNOWN_LIGHT,
    ActorKind,
    Actors,
    EgoState,
    LightStates,
    Snapshot,
)

MAX_COAST_TICKS = 5
MIN_HITS = 2
ACCEL_STD_MPS2 = 2.0  # process noise of the constant-velocity model
FP_RANGE_M = (5.0, 40.0)
FP_SPEED_STD_MPS = 0.0


def _is_perfect(c: PerceptionConfig) -> bool:
    return c == PerceptionConfig()


@dataclass
class _Track:
    kf: object  # filterpy.kalman.KalmanFilter, state [x, y, vx, vy]
    kind: int
    length_m: float
    width_m: float
    heading_rad: float
    parked: bool
    hits: int = 1
    misses: int = 0


@dataclass
class Tracker:
    """Constant-velocity Kalman tracks keyed by actor id (association by id)."""

    position_std_m: float
    tracks: dict[str, _Track] = field(default_factory=dict)
    last_time_s: float | None = None

    def _new(self, a: Actors, i: int) -> _Track:
        from filterpy.kalman import KalmanFilter

        kf = KalmanFilter(dim_x=4, dim_z=2)
        h = float(a.heading_rad[i])
        v = float(a.speed_mps[i])
        kf.x = np.array([a.xy_m[i, 0], a.xy_m[i, 1], v * np.cos(h), v * np.sin(h)])
        kf.H = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0]])
        kf.R = np.eye(2) * self.position_std_m**2
        kf.P = np.diag([self.position_std_m**2] * 2 + [4.0, 4.0])
        return _Track(
            kf, int(a.kind[i]), float(a.length_m[i]), float(a.width_m[i]), h, bool(a.parked[i])
        )

    def _predict(self, track: _Track, dt_s: float) -> None:
        kf = track.kf
        kf.F = np.array([[1, 0, dt_s, 0], [0, 1, 0, dt_s], [0, 0, 1, 0], [0, 0, 0, 1.0]])
        g = np.array([[0.5 * dt_s**2, 0], [0, 0.5 * dt_s**2], [dt_s, 0], [0, dt_s]])
        kf.Q = g @ g.T * ACCEL_STD_MPS2**2
        kf.predict()

    def step(self, time_s: float, detections: Actors) -> Actors:
        dt = TICK_S if self.last_time_s is None else max(time_s - self.last_time_s, 1e-3)
        self.last_time_s = time_s
        for track in self.tracks.values():
            self._predict(track, dt)
        seen: set[str] = set()
        for i, actor_id in enumerate(detections.ids):
            key = str(actor_id)
            seen.add(key)
            track = self.tracks.get(key)
            if track is None:
                self.tracks[key] = self._new(detections, i)
                continue
            track.kf.update(detections.xy_m[i])
            track.hits += 1
            track.misses = 0
            track.heading_rad = float(detections.heading_rad[i])
        for key in [k for k in self.tracks if k not in seen]:
            self.tracks[key].misses += 1
            if self.tracks[key].misses > MAX_COAST_TICKS:
                del self.tracks[key]
        shown = [(k, t) for k, t in self.tracks.items() if t.hits >= MIN_HITS]
        if not shown:
            return Actors.empty()
        states = np.array([t.kf.x.reshape(-1) for _, t in shown])  # (M, 4)
        speed = np.hypot(states[:, 2], states[:, 3])
        return Actors(
            ids=np.array([k for k, _ in shown], dtype=object),
            kind=np.array([t.kind for _, t in shown], dtype=np.int8),
            xy_m=states[:, :2].copy(),
            heading_rad=np.array([t.heading_rad for _, t in shown]),
            speed_mps=speed,
            length_m=np.array([t.length_m for _, t in shown]),
            width_m=np.array([t.width_m for _, t in shown]),
            parked=np.array([t.parked for _, t in shown], dtype=bool),
        )


class Perception:
    """observe(snapshot) -> the snapshot the policy sees (see the module docstring)."""

    def __init__(self, config: PerceptionConfig, seed: int, roadmap: RoadMap | None = None) -> None:
        self.config = config
        self.rng = np.random.default_rng(seed)
        self.roadmap = roadmap
        self.perfect = _is_perfect(config)
        depth = config.latency_ticks + config.light_lag_ticks + 1
        self._past: deque[Snapshot] = deque(maxlen=depth)
        self._n_fp = 0
        self.tracker = Tracker(max(config.position_noise_m, 0.05)) if config.track else None

    def observe(self, snapshot: Snapshot, ego: EgoState | None = None) -> Snapshot:
        if self.perfect:
            return snapshot
        c = self.config
        self._past.append(snapshot)
        past = list(self._past)
        late = past[max(0, len(past) - 1 - c.latency_ticks)]
        late_lights = past[max(0, len(past) - 1 - c.latency_ticks - c.light_lag_ticks)].lights
        ego_xy = np.asarray(ego.xy_m if ego is not None else snapshot.sumo_ego.xy_m, dtype=float)
        actors = self._detect(late.actors, ego_xy, snapshot.tick)
        if self.tracker is not None:
            actors = self.tracker.step(snapshot.time_s, actors)
        return replace(snapshot, actors=actors, lights=self._read_lights(late_lights))

    def _read_lights(self, lights: LightStates) -> LightStates:
        p = self.config.light_dropout_prob
        if p <= 0.0:
            return lights
        out = {}
        for tls_id in sorted(lights.states):
            state = lights.states[tls_id]
            out[tls_id] = UNKNOWN_LIGHT * len(state) if self.rng.random() < p else state
        return LightStates(out)

    def _detect(self, actors: Actors, ego_xy: np.ndarray, tick: int) -> Actors:
        c = self.config
        rng = self.rng
        n = len(actors)
        if c.miss_prob > 0.0 and n:
            actors = actors.select(rng.random(n) >= c.miss_prob)
            n = len(actors)
        if (c.position_noise_m > 0.0 or c.heading_noise_rad > 0.0) and n:
            xy = actors.xy_m + rng.normal(0.0, c.position_noise_m, size=(n, 2))
            hd = actors.heading_rad + rng.normal(0.0, c.heading_noise_rad, size=n)
            actors = replace(actors, xy_m=xy, heading_rad=(hd + np.pi) % (2 * np.pi) - np.pi)
        if c.false_positives_per_tick > 0.0:
            k = int(rng.poisson(c.false_positives_per_tick))
            if k:
                actors = actors.concat(self._false_positives(k, ego_xy, tick))
        return actors

    def _false_positives(self, k: int, ego_xy: np.ndarray, tick: int) -> Actors:
        rng = self.rng
        r = rng.uniform(*FP_RANGE_M, size=k)
        a = rng.uniform(-np.pi, np.pi, size=k)
        xy = ego_xy[None, :] + np.stack([r * np.cos(a), r * np.sin(a)], axis=1)
        heading = rng.uniform(-np.pi, np.pi, size=k)
        if self.roadmap is not None:  # snap onto the nearest car lane, along it
            for i in range(k):
                lane_id, s, _ = self.roadmap.nearest_vehicle_lane(xy[i])
                lane = self.roadmap.lanes[lane_id]
                xy[i] = point_at_s(lane.centerline_m, lane.s_m, s)
                heading[i] = heading_at_s(lane.centerline_m, lane.s_m, s)
        ids = [f"fp:{tick}:{self._n_fp + i}" for i in range(k)]
        self._n_fp += k
        return Actors(
            ids=np.array(ids, dtype=object),
            kind=np.full(k, int(ActorKind.VEHICLE), dtype=np.int8),
            xy_m=xy,
            heading_rad=heading,
            speed_mps=np.abs(rng.normal(0.0, FP_SPEED_STD_MPS, size=k)),
            length_m=rng.uniform(4.0, 5.0, size=k),
            width_m=rng.uniform(1.7, 2.0, size=k),
            parked=np.zeros(k, dtype=bool),
        )
