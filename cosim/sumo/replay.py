"""Log-replayed background traffic: vehicles and pedestrians on their logged poses, non-reactive.

The log is a SUMO FCD file (the `--fcd-output` format): `<fcd-export>` of `<timestep time=..>`
holding `<vehicle>` and `<person>` elements with `id x y angle [speed] [type]`, x/y SUMO's
front-bumper position in network coordinates, angle in compass degrees. `cosim run
--record-traffic` writes one per variation (cosim.sumo.session.recording); real trajectory data
converted to the same format replays the same way. The recorded ego (id `ego`) is never replayed.

Time: SUMO labels the state it reaches in the step that begins at T with `time="T"`, while
TraCI reads that state at simulation time T + one step. A log's first timestep is replayed at
SUMO time one tick after the start (the state after the first step), so a recording replays on
the clock it was recorded on: the same warm-up, the same ego insertion, the same lights.
Timesteps off the 0.2 s tick (real data at 10 Hz, 2 Hz, irregular) are interpolated linearly
per actor (heading along the shorter arc); an actor unseen for more than MAX_GAP_S between two
samples is absent in between.

Sizes: `length`/`width` attributes on an element (converted data with per-agent sizes), else
the `<vType>` of its `type` in the vType file beside the log (`NAME.vtypes.xml` for
`NAME.fcd.xml`, written with every recording), else SUMO's default types; a vehicle of any
other type is an error. The replay is read into per-tick arrays once: a tick costs one slice.

Lights: a recording also logs every light's state every step (SUMO's SaveTLSStates output,
`NAME.tls.xml` beside the log, same time labels); a replay holds them, so actuated signals show
what the logged traffic saw rather than switching for the traffic SUMO no longer has.
"""

from __future__ import annotations

import gzip
import math
import xml.parsers.expat
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import IO

import numpy as np

from cosim.world.state import CYCLIST_VCLASSES, EGO_ID, SIGNAL_LETTERS, TICK_S, ActorKind, Actors

MAX_GAP_S = 1.0  # the coarsest sampling interpolated onto the tick; a longer gap is an absence
# The longest a log may span, first timestep to last (a day, as traffic.random's end_s): its
# ticks are indexed from the first, so a timestep a year on would make arrays of a year's ticks.
MAX_LOG_SPAN_S = 86_400.0
FCD_SUFFIX = ".fcd.xml"
VTYPES_SUFFIX = ".vtypes.xml"
LIGHTS_SUFFIX = ".tls.xml"
# SUMO's built-in types (length_m, width_m, vClass), for logs without a vType file.
SUMO_DEFAULT_TYPES: dict[str, tuple[float, float, str]] = {
    "DEFAULT_VEHTYPE": (5.0, 1.8, "passenger"),
    "DEFAULT_PEDTYPE": (0.215, 0.478, "pedestrian"),
    "DEFAULT_BIKETYPE": (1.6, 0.65, "bicycle"),
    "DEFAULT_TAXITYPE": (5.0, 1.8, "taxi"),
}
_ON_GRID = 1e-6  # s: a sample this close to a tick is that tick's pose
# The sizes an actor of a log may have (a long train; a wide load): a negative, zero or absurd
# size would judge collisions and draw boxes of nothing real.
MAX_LENGTH_M, MAX_WIDTH_M = 1000.0, 100.0
# The largest coordinate a log may hold: beyond any projected position on Earth (UTM northings
# reach 1e7 m), and small enough that the harness's squares of distances do not overflow.
MAX_COORDINATE_M = 1e8


def size_problem(length_m: float, width_m: float) -> str | None:
    """Why (length, width) is no actor's size, or None."""
    if not (math.isfinite(length_m) and 0.0 < length_m <= MAX_LENGTH_M):
        return f"length {length_m:g} m, expected a length in (0, {MAX_LENGTH_M:g}] m"
    if not (math.isfinite(width_m) and 0.0 < width_m <= MAX_WIDTH_M):
        return f"width {width_m:g} m, expected a width in (0, {MAX_WIDTH_M:g}] m"
    return None


class ReplayError(ValueError):
    """A replay log that cannot be used; the message names the file (and line) and the fault."""


def _beside(fcd_path: Path, suffix: str) -> Path:
    name = fcd_path.name.removesuffix(".gz")
    stem = name[: -len(FCD_SUFFIX)] if name.endswith(FCD_SUFFIX) else Path(name).stem
    return fcd_path.with_name(stem + suffix)


def _open(path: Path) -> IO[bytes]:
    """A log as bytes; SUMO writes (and reads) gzip-compressed outputs named *.gz."""
    return gzip.open(path, "rb") if path.suffix == ".gz" else path.open("rb")


def vtypes_path_for(fcd_path: Path) -> Path:
    """The vType file beside a log: traffic.fcd.xml -> traffic.vtypes.xml."""
    return _beside(fcd_path, VTYPES_SUFFIX)


def lights_path_for(fcd_path: Path) -> Path:
    """The logged light states beside a log: traffic.fcd.xml -> traffic.tls.xml."""
    return _beside(fcd_path, LIGHTS_SUFFIX)


@dataclass(frozen=True)
class LoggedLight:
    """One signal's logged states: from log tick ticks[i] on, the light shows states[i]."""

    ticks: np.ndarray  # (K,) int, rising
    states: tuple[str, ...]

    def state_at(self, tick: int) -> str | None:
        i = int(np.searchsorted(self.ticks, tick, side="right")) - 1
        return self.states[i] if i >= 0 else None


def _read_lights(path: Path, first_time_s: float) -> dict[str, LoggedLight]:
    """SUMO's SaveTLSStates output (`<tlsState time id state>`), kept where a state changes."""
    changes: dict[str, tuple[list[int], list[str]]] = {}
    last_time_s: dict[str, float] = {}  # each light's latest logged time
    if not path.is_file():
        return {}
    parser = xml.parsers.expat.ParserCreate()
    roots: list[str] = []

    def start(name: str, attrs: dict[str, str]) -> None:
        if not roots:  # another file under this name would replay no light, silently
            roots.append(name)
            if name != "tlsStates":
                raise ReplayError(
                    f"{path}:{parser.CurrentLineNumber}: not a SUMO lights log (root "
                    f"<{name}>, expected <tlsStates>)"
                )
        if name != "tlsState":
            return
        try:
            time_s = float(attrs["time"])
            tick = round((time_s - first_time_s) / TICK_S)
            tls_id, state = attrs["id"], attrs["state"]
        except (KeyError, ValueError, OverflowError):  # OverflowError: a time of inf
            raise ReplayError(
                f"{path}:{parser.CurrentLineNumber}: <tlsState> needs a time (a finite number), "
                "an id and a state"
            ) from None
        # another letter stopped the run at its first tick: SUMO shows no other state
        if not state or set(state) - set(SIGNAL_LETTERS):
            raise ReplayError(
                f"{path}:{parser.CurrentLineNumber}: <tlsState> of light {tls_id!r}: state "
                f"{state!r}, expected letters of {SIGNAL_LETTERS} only"
            )
        if tls_id in last_time_s and time_s <= last_time_s[tls_id]:
            # out of order, the light's states would be looked up in a list that is not sorted
            raise ReplayError(
                f"{path}:{parser.CurrentLineNumber}: <tlsState> of light {tls_id!r} at "
                f"{time_s:g} s after one at {last_time_s[tls_id]:g} s: each light's times must rise"
            )
        last_time_s[tls_id] = time_s
        ticks, states = changes.setdefault(tls_id, ([], []))
        if not states or states[-1] != state:
            ticks.append(tick)
            states.append(state)

    parser.StartElementHandler = start
    try:
        with path.open("rb") as f:
            parser.ParseFile(f)
    except xml.parsers.expat.ExpatError as exc:
        raise ReplayError(f"{path}: not valid XML ({exc})") from exc
    return {t: LoggedLight(np.array(k), tuple(s)) for t, (k, s) in changes.items()}


@dataclass(frozen=True)
class _Samples:
    """Every logged pose, one row per (timestep, actor), in file order."""

    first_time_s: float  # the log's first timestep: log time 0
    span_s: float  # from the first timestep to the last
    actor_ids: list[str]  # index -> id
    kinds: list[int]  # index -> ActorKind
    sizes: list[tuple[float, float]]  # index -> (length_m, width_m)
    actor: np.ndarray  # (S,) actor index
    time_s: np.ndarray  # (S,) log time from the first timestep
    front_xy_m: np.ndarray  # (S, 2)
    heading_rad: np.ndarray  # (S,)
    speed_mps: np.ndarray  # (S,) NaN where the log gives none


def _read_vtypes(path: Path) -> dict[str, tuple[float, float, str]]:
    types: dict[str, tuple[float, float, str]] = {}
    if not path.is_file():
        return types

    def start(name: str, attrs: dict[str, str]) -> None:
        if name == "vType" and "id" in attrs:
            where = f"line {parser.CurrentLineNumber}: vType {attrs['id']!r}"
            try:
                length, width = float(attrs.get("length", 5.0)), float(attrs.get("width", 1.8))
            except ValueError:  # float's own message names no line
                shown = " ".join(f"{k}={attrs[k]!r}" for k in ("length", "width") if k in attrs)
                raise ValueError(f"{where}: {shown}: expected numbers of metres") from None
            types[attrs["id"]] = (length, width, attrs.get("vClass", "passenger"))
            problem = size_problem(length, width)
            if problem:
                raise ValueError(f"{where}: {problem}")

    parser = xml.parsers.expat.ParserCreate()
    parser.StartElementHandler = start
    try:
        with path.open("rb") as f:
            parser.ParseFile(f)
    except (xml.parsers.expat.ExpatError, ValueError) as exc:
        raise ReplayError(f"{path}: not a readable vType file ({exc})") from exc
    return types


class _FcdReader:
    """Streams an FCD file with expat (line numbers for every error) into _Samples."""

    def __init__(self, path: Path, vtypes: dict[str, tuple[float, float, str]]) -> None:
        self.path = path
        self.types = {**SUMO_DEFAULT_TYPES, **vtypes}
        self.parser = xml.parsers.expat.ParserCreate()
        self.parser.StartElementHandler = self._start
        self.root: str | None = None
        self.time_s: float | None = None
        self.step_times: list[float] = []
        self.seen_now: set[str] = set()
        self.index: dict[str, int] = {}
        self.ids: list[str] = []
        self.kinds: list[int] = []
        self.sizes: list[tuple[float, float]] = []
        self.rows: list[tuple[int, float, float, float, float, float]] = []

    def error(self, message: str) -> ReplayError:
        return ReplayError(f"{self.path}:{self.parser.CurrentLineNumber}: {message}")

    def _number(self, attrs: dict[str, str], key: str, element: str) -> float:
        try:
            value = float(attrs[key])
        except KeyError:
            raise self.error(f"<{element}> without '{key}'") from None
        except ValueError:
            raise self.error(f"<{element}> {key}={attrs[key]!r} is not a number") from None
        if not math.isfinite(value):
            raise self.error(f"<{element}> {key}={attrs[key]!r} is not a finite number")
        return value

    def _start(self, name: str, attrs: dict[str, str]) -> None:
        if self.root is None:
            self.root = name
            if name != "fcd-export":
                raise self.error(f"not an FCD file (root <{name}>, expected <fcd-export>)")
            return
        if name == "timestep":
            t = self._number(attrs, "time", "timestep")
            if self.step_times and t <= self.step_times[-1]:
                raise self.error(f"timestep {t} s after {self.step_times[-1]} s: times must rise")
            if self.step_times and t - self.step_times[0] > MAX_LOG_SPAN_S:
                raise self.error(
                    f"timestep {t:g} s is {t - self.step_times[0]:g} s after the first "
                    f"({self.step_times[0]:g} s): a log spans at most {MAX_LOG_SPAN_S:g} s"
                )
            self.step_times.append(t)
            self.time_s = t
            self.seen_now = set()
        elif name in ("vehicle", "person"):
            self._actor(name, attrs)

    def _actor(self, element: str, attrs: dict[str, str]) -> None:
        if self.time_s is None:
            raise self.error(f"<{element}> outside a <timestep>")
        actor_id = attrs.get("id")
        if not actor_id:
            raise self.error(f"<{element}> without 'id'")
        if actor_id == EGO_ID:
            return  # the recorded ego: the policy drives the ego now
        if "x" not in attrs and "lon" in attrs:
            raise self.error(
                f"{element} {actor_id!r} has geo-coordinates (lon/lat): write x/y in the "
                "network's coordinates (SUMO's --fcd-output without --fcd-output.geo)"
            )
        if actor_id in self.seen_now:
            raise self.error(f"{element} {actor_id!r} twice in timestep {self.time_s} s")
        self.seen_now.add(actor_id)
        x = self._number(attrs, "x", element)
        y = self._number(attrs, "y", element)
        if max(abs(x), abs(y)) > MAX_COORDINATE_M:
            raise self.error(
                f"{element} {actor_id!r} at x={x:g}, y={y:g}: expected coordinates of at most "
                f"{MAX_COORDINATE_M:g} m (the network's x/y, metres)"
            )
        angle_deg = self._number(attrs, "angle", element)
        speed = self._number(attrs, "speed", element) if "speed" in attrs else math.nan
        i = self.index.get(actor_id)
        if i is None:
            i = self._new_actor(actor_id, element, attrs)
        self.rows.append((i, self.time_s, x, y, math.radians(90.0 - angle_deg), speed))

    def _new_actor(self, actor_id: str, element: str, attrs: dict[str, str]) -> int:
        type_id = attrs.get("type", "DEFAULT_PEDTYPE" if element == "person" else "")
        known = self.types.get(type_id)
        if "length" in attrs and "width" in attrs:
            size = (self._number(attrs, "length", element), self._number(attrs, "width", element))
        elif known is not None:
            size = known[:2]
        elif element == "person":
            size = SUMO_DEFAULT_TYPES["DEFAULT_PEDTYPE"][:2]
        else:
            raise self.error(
                f"vehicle {actor_id!r} of type {type_id!r}: its size is unknown (give "
                f"length/width attributes, or the type in {vtypes_path_for(self.path).name})"
            )
        problem = size_problem(*size)
        if problem:
            raise self.error(f"{element} {actor_id!r}: {problem}")
        if element == "person":
            kind = ActorKind.PEDESTRIAN
        elif known is not None and known[2] in CYCLIST_VCLASSES:
            kind = ActorKind.CYCLIST
        else:
            kind = ActorKind.VEHICLE
        self.index[actor_id] = len(self.ids)
        self.ids.append(actor_id)
        self.kinds.append(int(kind))
        self.sizes.append(size)
        return self.index[actor_id]

    def read(self) -> _Samples:
        try:
            with _open(self.path) as f:
                self.parser.ParseFile(f)
        except (xml.parsers.expat.ExpatError, OSError, EOFError) as exc:
            raise ReplayError(f"{self.path}: not valid XML ({exc})") from exc
        if self.root is None or not self.step_times:
            raise ReplayError(f"{self.path}: no <timestep> in the file (an empty FCD log)")
        if len(self.step_times) > 1 and np.median(np.diff(self.step_times)) > MAX_GAP_S:
            period = float(np.median(np.diff(self.step_times)))
            raise ReplayError(
                f"{self.path}: timesteps every {period:g} s: too coarse to interpolate onto "
                f"the {TICK_S} s tick (at most {MAX_GAP_S} s apart)"
            )
        rows = np.array(self.rows, dtype=float).reshape(-1, 6)
        return _Samples(
            self.step_times[0],
            self.step_times[-1] - self.step_times[0],
            self.ids,
            self.kinds,
            self.sizes,
            rows[:, 0].astype(np.int64),
            rows[:, 1] - self.step_times[0],
            rows[:, 2:4],
            rows[:, 4],
            rows[:, 5],
        )


def _on_ticks(
    t: np.ndarray, xy: np.ndarray, heading: np.ndarray, speed: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """One actor's samples (sorted by time) on the tick grid: (ticks, xy, heading, speed)."""
    if np.isnan(speed).any():  # the log gives no speed: from the motion
        speed = np.hypot(*np.gradient(xy, t, axis=0).T) if len(t) > 1 else np.zeros(len(t))
    heading = np.unwrap(heading)
    # Ticks only within each run of samples at most MAX_GAP_S apart (the others are absences):
    # an actor seen at the start and again hours on costs no ticks for the hours between.
    runs = np.split(t, np.flatnonzero(np.diff(t) > MAX_GAP_S + _ON_GRID) + 1)
    spans = [
        (math.ceil(r[0] / TICK_S - _ON_GRID), math.floor(r[-1] / TICK_S + _ON_GRID)) for r in runs
    ]
    ticks = np.concatenate([np.zeros(0, np.int64), *(np.arange(a, b + 1) for a, b in spans)])
    g = ticks * TICK_S
    right = np.clip(np.searchsorted(t, g - _ON_GRID), 0, len(t) - 1)  # first sample >= g
    left = np.maximum(right - 1, 0)
    exact = np.abs(t[right] - g) <= _ON_GRID
    gap = t[right] - t[left]
    keep = exact | (gap <= MAX_GAP_S + _ON_GRID)
    w = np.where(exact | (gap <= 0), 1.0, (g - t[left]) / np.where(gap > 0, gap, 1.0))
    l_, r_, w = left[keep], right[keep], w[keep]

    def lerp(v: np.ndarray) -> np.ndarray:
        wv = w.reshape(-1, *([1] * (v.ndim - 1)))
        return v[l_] * (1.0 - wv) + v[r_] * wv

    return ticks[keep], lerp(xy), lerp(heading), lerp(speed)


class ReplayTraffic:
    """A log on the tick grid: `actors_at(sumo_time_s)` gives that tick's logged actors."""

    def __init__(
        self, path: Path, samples: _Samples, lights: dict[str, LoggedLight] | None = None
    ) -> None:
        self.path = path
        self.first_time_s = samples.first_time_s
        self.span_s = samples.span_s  # first timestep to last, whether or not actors are logged
        self.actor_ids = tuple(samples.actor_ids)
        self.lights = lights or {}  # the recording's light states, when logged beside it
        ticks, actor, xy, heading, speed = [], [], [], [], []
        order = np.argsort(samples.actor, kind="stable")
        bounds = np.searchsorted(samples.actor[order], np.arange(len(samples.actor_ids) + 1))
        for i, (length, _) in enumerate(samples.sizes):
            rows = order[bounds[i] : bounds[i + 1]]
            k, front, h, v = _on_ticks(
                samples.time_s[rows], samples.front_xy_m[rows], samples.heading_rad[rows],
                samples.speed_mps[rows],
            )  # fmt: skip
            ticks.append(k)
            actor.append(np.full(len(k), i))
            # The harness's pose is the box centre; the log's is the front bumper.
            xy.append(front - 0.5 * length * np.stack([np.cos(h), np.sin(h)], 1))
            heading.append(h)
            speed.append(v)
        tick = np.concatenate([np.zeros(0, np.int64), *ticks])
        by_tick = np.argsort(tick, kind="stable")
        rows = np.concatenate([np.zeros(0, np.int64), *actor])[by_tick]
        self.n_ticks = int(tick.max()) + 1 if len(tick) else 0
        self._bounds = np.searchsorted(tick[by_tick], np.arange(self.n_ticks + 1))
        sizes = np.array(samples.sizes, dtype=float).reshape(-1, 2)
        h = np.concatenate([np.zeros(0), *heading])[by_tick]
        self._ids = np.array(self.actor_ids, dtype=object)[rows]
        self._kind = np.array(samples.kinds, dtype=np.int8)[rows]
        self._xy = np.concatenate([np.zeros((0, 2)), *xy])[by_tick]
        self._heading = np.arctan2(np.sin(h), np.cos(h))
        self._speed = np.concatenate([np.zeros(0), *speed])[by_tick]
        self._length, self._width = sizes[rows, 0], sizes[rows, 1]
        self._parked = np.zeros(len(rows), dtype=bool)
        for a in (self._ids, self._kind, self._xy, self._heading, self._speed, self._length,
                  self._width, self._parked):  # fmt: skip
            a.setflags(write=False)  # every tick's Actors are views of these

    def pose_outside(
        self, bounds_m: tuple[float, float, float, float], margin_m: float
    ) -> tuple[str, float, float, float] | None:
        """The first logged pose more than `margin_m` outside `bounds_m` (xmin, ymin, xmax,
        ymax) as (actor id, log time s, x, y), or None."""
        xmin, ymin, xmax, ymax = bounds_m
        x, y = self._xy[:, 0], self._xy[:, 1]
        dx = np.maximum(np.maximum(xmin - x, x - xmax), 0.0)
        dy = np.maximum(np.maximum(ymin - y, y - ymax), 0.0)
        far = np.flatnonzero(np.hypot(dx, dy) > margin_m)
        if not len(far):
            return None
        row = int(far[0])  # rows are by tick: the first tick with a pose that far
        tick = int(np.searchsorted(self._bounds, row, side="right")) - 1
        time_s = self.first_time_s + tick * TICK_S
        return str(self._ids[row]), time_s, float(x[row]), float(y[row])

    @property
    def duration_s(self) -> float:
        return self.n_ticks * TICK_S

    def tick_of(self, sumo_time_s: float) -> int:
        """The log tick SUMO's clock reads at `sumo_time_s` (see the module docstring)."""
        return round(sumo_time_s / TICK_S) - 1

    def light_states_at(self, sumo_time_s: float) -> dict[str, str]:
        """Each logged light's state at SUMO time `sumo_time_s` (none before its first entry)."""
        k = self.tick_of(sumo_time_s)
        states = {tls: light.state_at(k) for tls, light in self.lights.items()}
        return {tls: s for tls, s in states.items() if s is not None}

    def actors_at(self, sumo_time_s: float) -> Actors:
        k = self.tick_of(sumo_time_s)
        if not 0 <= k < self.n_ticks:
            return Actors.empty()
        s = slice(self._bounds[k], self._bounds[k + 1])
        return Actors(
            ids=self._ids[s], kind=self._kind[s], xy_m=self._xy[s],
            heading_rad=self._heading[s], speed_mps=self._speed[s],
            length_m=self._length[s], width_m=self._width[s], parked=self._parked[s],
        )  # fmt: skip


@lru_cache(maxsize=4)
def _load_cached(path: Path, _stamp: tuple[int, ...]) -> ReplayTraffic:
    samples = _FcdReader(path, _read_vtypes(vtypes_path_for(path))).read()
    return ReplayTraffic(path, samples, _read_lights(lights_path_for(path), samples.first_time_s))


def load_replay(path: Path) -> ReplayTraffic:
    """Read and check a log (cached per file version: validation and the run share one read)."""
    path = Path(path).resolve()
    if not path.is_file():
        raise ReplayError(f"{path}: replay file not found")
    stamp: tuple[int, ...] = ()
    for p in (path, vtypes_path_for(path), lights_path_for(path)):
        st = p.stat() if p.is_file() else None
        stamp += (st.st_mtime_ns, st.st_size) if st else (0, 0)
    return _load_cached(path, stamp)
