"""A run's trace: what the report's picture of one run needs, saved as RUN_DIR/trace.npz.

Computed once from the episode log at the end of a job (the log itself is not kept): the ego's
path, speed and heading per tick, every other actor per tick, the road around the drive, the
route centreline and its stop lines, the signal on the route ahead of the ego and the gap to
the leader in its path. Events are not repeated here: the record holds them (time and place).
Arrays only, no pickles; a few hundred KB for a 30 s run.
"""

from __future__ import annotations

import json
import math
import zipfile
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np

from cosim.metrics.view import EpisodeView
from cosim.world.episode import EpisodeLog

TRACE_FILE = "trace.npz"
FORMAT = "cosim.trace/1"
ROAD_MARGIN_M = 25.0  # road drawn this far around the ego's path and the parked actors
NO_LIGHT = "-"  # light_letter when no signal lies ahead on the route


@dataclass(frozen=True, eq=False)
class RunTrace:
    """Per tick (T,): time_s, ego_*, light_*, gap_m, leader_speed_mps. Actors flattened over
    ticks (M,) with actor_tick and actor_id (an index into actor_names). The road: polygons
    flattened into road_xy_m with road_offsets (P+1,), road_vehicle (P,) False for sidewalks
    and other lanes a car may not use. stop_lines_m (K, 2, 2) with stop_line_kind (K,) 'tls'
    or 'stop_sign'. NaN where a value is undefined (no leader, no signal ahead)."""

    time_s: np.ndarray
    ego_xy_m: np.ndarray
    ego_heading_rad: np.ndarray
    ego_speed_mps: np.ndarray
    speed_limit_mps: np.ndarray
    light_letter: np.ndarray  # (T,) one SUMO signal letter, NO_LIGHT when none ahead
    light_distance_m: np.ndarray  # (T,) ego front to that signal's stop line
    gap_m: np.ndarray  # (T,) ego front to the rear of the nearest actor in its path
    leader_speed_mps: np.ndarray  # (T,) that actor's speed along the route
    actor_tick: np.ndarray
    actor_id: np.ndarray
    actor_names: np.ndarray
    actor_kind: np.ndarray
    actor_xy_m: np.ndarray
    actor_heading_rad: np.ndarray
    actor_length_m: np.ndarray
    actor_width_m: np.ndarray
    actor_parked: np.ndarray
    route_xy_m: np.ndarray
    road_xy_m: np.ndarray
    road_offsets: np.ndarray
    road_vehicle: np.ndarray
    stop_lines_m: np.ndarray
    stop_line_kind: np.ndarray
    ego_length_m: float
    ego_width_m: float

    def road_polygons(self) -> list[np.ndarray]:
        o = self.road_offsets
        return [self.road_xy_m[o[i] : o[i + 1]] for i in range(len(o) - 1)]


def signal_ahead(view: EpisodeView) -> tuple[np.ndarray, np.ndarray]:
    """The letter of the next signal on the route ahead of the ego's front, and the distance."""
    letters = np.full(view.n_ticks, NO_LIGHT, dtype="<U1")
    distance = np.full(view.n_ticks, np.nan)
    signals = [(s, link) for s, link in view.log.route.links if link.tls_id]
    front = view.ego_front_s_m
    for i, tick in enumerate(view.log.ticks):
        for s_line, link in signals:
            if s_line >= front[i]:
                letters[i] = tick.lights.letter(link.tls_id, int(link.link_index))
                distance[i] = s_line - front[i]
                break
    return letters, distance


def _leader(view: EpisodeView) -> tuple[np.ndarray, np.ndarray]:
    """Per tick, the gap to the nearest actor in the ego's path and its speed along the route."""
    gap = np.full(view.n_ticks, np.inf)
    path = view.actors_in_path
    np.minimum.at(gap, path.tick, path.gap_m)
    speed = np.full(view.n_ticks, np.nan)
    nearest = path.gap_m == gap[path.tick]
    speed[path.tick[nearest]] = path.along_speed_mps[nearest]
    gap[~np.isfinite(gap)] = np.nan
    return gap, speed


def _road_near(log: EpisodeLog, xy_m: np.ndarray) -> tuple[list[np.ndarray], list[bool]]:
    """Outlines of the lanes and junctions within ROAD_MARGIN_M of the points' bounding box."""
    lo, hi = xy_m.min(axis=0) - ROAD_MARGIN_M, xy_m.max(axis=0) + ROAD_MARGIN_M

    def near(bounds: tuple[float, float, float, float]) -> bool:
        return (
            bounds[0] <= hi[0] and bounds[2] >= lo[0] and bounds[1] <= hi[1] and bounds[3] >= lo[1]
        )

    outlines, vehicle = [], []
    shapes = [(lane.polygon, lane.allows_vehicles) for lane in log.roadmap.lanes.values()]
    shapes += [(g, True) for g in log.roadmap.junction_polygons.values()]
    for geometry, for_vehicles in shapes:
        if geometry.is_empty or not near(geometry.bounds):
            continue
        for part in getattr(geometry, "geoms", [geometry]):
            if hasattr(part, "exterior"):
                outlines.append(np.asarray(part.exterior.coords, dtype=np.float32)[:, :2])
                vehicle.append(for_vehicles)
    return outlines, vehicle


def build_trace(log: EpisodeLog) -> RunTrace:
    view = EpisodeView(log)
    letters, light_distance = signal_ahead(view)
    gap, leader_speed = _leader(view)
    names: dict[str, int] = {}
    ids = np.array([names.setdefault(str(i), len(names)) for i in view.actor("ids")], np.int32)
    parked = view.actor("parked")
    focus = np.concatenate([view.ego_xy_m, view.actor("xy")[parked]]).reshape(-1, 2)
    if len(focus) == 0:
        focus = log.route.centerline_m[:1]
    outlines, vehicle = _road_near(log, focus)
    lines = [(link.stop_line_m, link.is_stop_sign) for _, link in log.route.links]
    lines = [(m, stop) for m, stop in lines if m is not None and np.asarray(m).shape == (2, 2)]
    return RunTrace(
        time_s=view.time_s,
        ego_xy_m=view.ego_xy_m,
        ego_heading_rad=view.ego_heading_rad,
        ego_speed_mps=view.ego_speed_mps,
        speed_limit_mps=np.array([log.route.speed_limit_at(s) for s in view.ego_s_m]),
        light_letter=letters,
        light_distance_m=light_distance,
        gap_m=gap,
        leader_speed_mps=leader_speed,
        actor_tick=view.actor("tick").astype(np.int32),
        actor_id=ids,
        actor_names=np.array(list(names), dtype=str),
        actor_kind=view.actor("kind").astype(np.int8),
        actor_xy_m=view.actor("xy").astype(np.float32),
        actor_heading_rad=view.actor("heading").astype(np.float32),
        actor_length_m=view.actor("length").astype(np.float32),
        actor_width_m=view.actor("width").astype(np.float32),
        actor_parked=parked.astype(bool),
        route_xy_m=view.route_path[0],
        road_xy_m=np.concatenate(outlines) if outlines else np.zeros((0, 2), np.float32),
        road_offsets=np.concatenate([[0], np.cumsum([len(o) for o in outlines])]).astype(int),
        road_vehicle=np.array(vehicle, dtype=bool),
        stop_lines_m=np.array([m for m, _ in lines], dtype=float).reshape(-1, 2, 2),
        stop_line_kind=np.array(["stop_sign" if s else "tls" for _, s in lines], dtype="<U9"),
        ego_length_m=float(log.ego_dims.length_m),
        ego_width_m=float(log.ego_dims.width_m),
    )


def save_trace(trace: RunTrace, path: Path) -> None:
    arrays = {f.name: getattr(trace, f.name) for f in fields(trace)}
    meta = {"format": FORMAT, "ego_length_m": trace.ego_length_m, "ego_width_m": trace.ego_width_m}
    arrays = {k: v for k, v in arrays.items() if isinstance(v, np.ndarray)}
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp.npz")
    np.savez_compressed(tmp, meta=np.array(json.dumps(meta)), **arrays)
    tmp.replace(path)  # never a half-written trace


# The arrays of a trace file: name -> (leading length's group, trailing shape, dtype kinds,
# finite). "T": one per tick, "M": one per actor sample, None: its own length; NaN is allowed
# where `finite` is False (no leader, no signal ahead). What the picture indexes and draws.
_NUMBER, _INTEGER, _BOOL, _TEXT = "fiu", "iu", "b", "U"
_ARRAYS: dict[str, tuple[str | None, tuple[int, ...], str, bool]] = {
    "time_s": ("T", (), _NUMBER, True),
    "ego_xy_m": ("T", (2,), _NUMBER, True),
    "ego_heading_rad": ("T", (), _NUMBER, True),
    "ego_speed_mps": ("T", (), _NUMBER, True),
    "speed_limit_mps": ("T", (), _NUMBER, True),
    "light_letter": ("T", (), _TEXT, False),
    "light_distance_m": ("T", (), _NUMBER, False),
    "gap_m": ("T", (), _NUMBER, False),
    "leader_speed_mps": ("T", (), _NUMBER, False),
    "actor_tick": ("M", (), _INTEGER, True),
    "actor_id": ("M", (), _INTEGER, True),
    "actor_names": (None, (), _TEXT, False),
    "actor_kind": ("M", (), _INTEGER, True),
    "actor_xy_m": ("M", (2,), _NUMBER, True),
    "actor_heading_rad": ("M", (), _NUMBER, True),
    "actor_length_m": ("M", (), _NUMBER, True),
    "actor_width_m": ("M", (), _NUMBER, True),
    "actor_parked": ("M", (), _BOOL, False),
    "route_xy_m": (None, (2,), _NUMBER, True),
    "road_xy_m": (None, (2,), _NUMBER, True),
    "road_offsets": (None, (), _INTEGER, True),
    "road_vehicle": (None, (), _BOOL, False),
    "stop_lines_m": (None, (2, 2), _NUMBER, True),
    "stop_line_kind": (None, (), _TEXT, False),
}
_ARRAYS_OF = {"T": "time_s", "M": "actor_tick"}  # the array that sets each group's length


def _trace_problem(arrays: dict[str, np.ndarray], meta: dict) -> str | None:
    """Why these arrays are no trace the report can draw (a file cut short, edited, of another
    version), or None: every array there, of its kind and shape, lengths and indices agreeing."""
    for key in ("ego_length_m", "ego_width_m"):
        value = meta.get(key)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return f"meta {key}: expected a number, got {value!r:.40}"
        if not (math.isfinite(value) and value > 0):
            return f"meta {key}: expected a length > 0, got {value!r}"
    lengths = {"T": len(arrays["time_s"]) if "time_s" in arrays else 0}
    lengths["M"] = len(arrays["actor_tick"]) if "actor_tick" in arrays else 0
    for name, (group, trailing, kinds, finite) in _ARRAYS.items():
        a = arrays.get(name)
        if a is None:
            return f"no {name!r} array"
        if a.dtype.kind not in kinds or a.ndim != 1 + len(trailing) or a.shape[1:] != trailing:
            return f"{name}: an array of {a.dtype} {a.shape}, not what a {FORMAT} trace holds"
        if group is not None and len(a) != lengths[group]:
            return f"{name}: {len(a)} rows, expected {lengths[group]} (as {_ARRAYS_OF[group]})"
        if a.dtype.kind in "fiu" and not np.all(np.isfinite(a) | (~finite & np.isnan(a))):
            return f"{name}: holds values that are not finite numbers"
    t, offsets = arrays["time_s"], arrays["road_offsets"]
    if len(t) > 1 and not np.all(np.diff(t) > 0):
        return "time_s: expected increasing times"
    if len(arrays["route_xy_m"]) == 0:
        return "route_xy_m: expected at least one point"
    if np.any((arrays["actor_tick"] < 0) | (arrays["actor_tick"] >= max(len(t), 1))):
        return "actor_tick: a tick outside the trace"
    if np.any((arrays["actor_id"] < 0) | (arrays["actor_id"] >= len(arrays["actor_names"]))):
        return "actor_id: an index outside actor_names"
    if (
        len(offsets) != len(arrays["road_vehicle"]) + 1
        or offsets[0] != 0
        or offsets[-1] != len(arrays["road_xy_m"])
        or np.any(np.diff(offsets) < 0)
    ):
        return "road_offsets: do not cut road_xy_m into road_vehicle's polygons"
    if len(arrays["stop_line_kind"]) != len(arrays["stop_lines_m"]):
        return "stop_line_kind: not one per stop line"
    return None


def load_trace(path: Path) -> RunTrace:
    """A saved trace; ValueError when the file is not one (unreadable, cut short, arrays
    missing or of the wrong kind or shape)."""
    try:
        with np.load(path, allow_pickle=False) as z:
            meta = json.loads(str(z["meta"]))
            arrays = {f.name: z[f.name] for f in fields(RunTrace) if f.name in z.files}
    except OSError as exc:
        raise ValueError(f"{path}: not a readable cosim trace ({exc.strerror or exc})") from exc
    except (KeyError, ValueError, EOFError, RecursionError, zipfile.BadZipFile) as exc:
        # numpy's own words would suggest unpickling it; an empty or cut file is no zip
        raise ValueError(f"{path}: not a readable cosim trace (no {FORMAT} arrays)") from exc
    found = meta.get("format") if isinstance(meta, dict) else type(meta).__name__
    if found != FORMAT:
        raise ValueError(f"{path}: not a cosim trace (format {found!r}, want {FORMAT!r})")
    problem = _trace_problem(arrays, meta)
    if problem:
        raise ValueError(f"{path}: not a readable cosim trace ({problem})")
    return RunTrace(
        **arrays, ego_length_m=float(meta["ego_length_m"]), ego_width_m=float(meta["ego_width_m"])
    )
