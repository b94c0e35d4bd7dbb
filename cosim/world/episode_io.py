"""Episode logs on disk: one compressed .npz per episode, arrays only (no pickles).

Layout: `meta` (a JSON string: scenario, net, route edges, seed, tick, ego size), `ego` (T, 6)
float64 [x, y, heading, speed, accel, yaw_rate], actors flattened over ticks with
`actor_offsets` (T+1,), the actor id table `actor_names`, and lights as (T, L) ASCII codes
of the concatenated state strings of `meta.tls_ids` (lengths in `meta.tls_lengths`).
"""

from __future__ import annotations

import json
import zipfile
from pathlib import Path
from typing import Any

import numpy as np

from cosim.paths import NETS_DIR
from cosim.world.episode import EgoDimensions, EpisodeLog, TickRecord
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route
from cosim.world.state import (
    SIGNAL_LETTERS,
    UNKNOWN_LIGHT,
    ActorKind,
    Actors,
    EgoState,
    LightStates,
    SumoEgoView,
)

FORMAT = "cosim.episode/1"


def save_episode(log: EpisodeLog, path: Path, extra_meta: dict[str, Any] | None = None) -> None:
    ticks = log.ticks
    ego = np.array(
        [
            [
                t.ego.xy_m[0],
                t.ego.xy_m[1],
                t.ego.heading_rad,
                t.ego.speed_mps,
                t.ego.accel_mps2,
                t.ego.yaw_rate_radps,
            ]
            for t in ticks
        ],
        dtype=np.float64,
    )
    counts = np.array([len(t.actors) for t in ticks], dtype=np.int64)
    offsets = np.concatenate([[0], np.cumsum(counts)])
    names: dict[str, int] = {}
    ids = np.array(
        [names.setdefault(str(i), len(names)) for t in ticks for i in t.actors.ids], dtype=np.int32
    )

    def cat(attr: str, dtype: Any, shape: tuple[int, ...] = ()) -> np.ndarray:
        parts = [
            np.asarray(getattr(t.actors, attr), dtype=dtype).reshape(-1, *shape) for t in ticks
        ]
        return np.concatenate(parts) if parts else np.zeros((0, *shape), dtype=dtype)

    tls_ids = sorted({k for t in ticks for k in t.lights.states})
    lengths = [max((len(t.lights.states.get(k, "")) for t in ticks), default=0) for k in tls_ids]
    lights = np.full((len(ticks), sum(lengths)), ord("O"), dtype=np.uint8)
    for i, t in enumerate(ticks):
        col = 0
        for k, n in zip(tls_ids, lengths, strict=True):
            s = t.lights.states.get(k, "O" * n).ljust(n, "O")
            lights[i, col : col + n] = np.frombuffer(s.encode("ascii"), dtype=np.uint8)
            col += n
    meta = {
        "format": FORMAT,
        "scenario": log.scenario_name,
        "net": str(log.roadmap.path),
        "route_edges": list(log.route.edges),
        "tick_s": log.tick_s,
        "ego_length_m": log.ego_dims.length_m,
        "ego_width_m": log.ego_dims.width_m,
        "stuck_after_s": log.stuck_after_s,
        "tls_ids": tls_ids,
        "tls_lengths": lengths,
        **(extra_meta or {}),
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp.npz")
    np.savez_compressed(
        tmp,
        meta=np.array(json.dumps(meta)),
        ego=ego,
        actor_offsets=offsets,
        actor_ids=ids,
        actor_names=np.array(list(names), dtype=str),
        actor_kind=cat("kind", np.int8),
        actor_xy=cat("xy_m", np.float32, (2,)),
        actor_heading=cat("heading_rad", np.float32),
        actor_speed=cat("speed_mps", np.float32),
        actor_length=cat("length_m", np.float32),
        actor_width=cat("width_m", np.float32),
        actor_parked=cat("parked", bool),
        lights=lights,
    )
    tmp.replace(path)


# What load_episode reads of a file: its arrays, and its meta's fields with their types.
EPISODE_ARRAYS = (
    "ego",
    "actor_offsets",
    "actor_ids",
    "actor_names",
    "actor_kind",
    "actor_xy",
    "actor_heading",
    "actor_speed",
    "actor_length",
    "actor_width",
    "actor_parked",
    "lights",
)
_META_FIELDS: dict[str, tuple[tuple[type, ...], str]] = {
    "scenario": ((str,), "a string"),
    "net": ((str,), "a string"),
    "route_edges": ((list,), "a list of edge ids"),
    "tick_s": ((int, float), "a number"),
    "ego_length_m": ((int, float), "a number"),
    "ego_width_m": ((int, float), "a number"),
    "tls_ids": ((list,), "a list of ids"),
    "tls_lengths": ((list,), "a list of integers"),
}


def episode_file_problem(path: Path, net_root: Path | None = None) -> str | None:
    """Why load_episode could not read `path`, or None: a file that is no npz of arrays (cut
    short, a pickle, another format), meta lacking what the log is rebuilt from, a net that is
    not there. The arrays are listed, not read: cheap enough for every file of a data folder."""
    try:
        with np.load(path, allow_pickle=False) as z:
            members = set(z.files)
            meta = json.loads(str(z["meta"])) if "meta" in members else None
    except OSError as exc:
        return f"{path}: cannot be read ({exc.strerror or exc})"
    # numpy would suggest unpickling it; RecursionError: a meta nested past the JSON parser
    except (ValueError, EOFError, RecursionError, zipfile.BadZipFile):
        return f"{path}: not a cosim episode file (no {FORMAT} arrays)"
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        found = meta.get("format") if isinstance(meta, dict) else meta
        return f"{path}: not a cosim episode file (format {found!r:.40}, want {FORMAT!r})"
    missing = [name for name in EPISODE_ARRAYS if name not in members]
    if missing:
        return f"{path}: not a cosim episode file (no {', '.join(missing)} array)"
    for key, (kinds, expected) in _META_FIELDS.items():
        value = meta.get(key)
        if isinstance(value, bool) or not isinstance(value, kinds):
            return f"{path}: meta {key}: expected {expected}, got {value!r:.40}"
    net = stored_net_path(meta["net"], net_root)
    if not net.is_file():
        return f"{path}: its network {meta['net']!r:.200} is not a file here"
    problem = _meta_value_problem(meta) or _arrays_problem(path, meta)
    if problem:
        return f"{path}: {problem}"
    problem = _route_problem(net, meta["route_edges"])
    return f"{path}: meta route_edges: {problem}" if problem else None


_ACTOR_FLOATS = ("actor_xy", "actor_heading", "actor_speed", "actor_length", "actor_width")
# The codes a lights array may hold: SUMO's letters, and the one perception writes unread.
_LIGHT_CODES = np.frombuffer((SIGNAL_LETTERS + UNKNOWN_LIGHT).encode("ascii"), dtype=np.uint8)


def episode_values_problem(path: Path, ticks: int) -> str | None:
    """Why an episode file that episode_file_problem passed would give wrong examples, or
    None: ticks other than its index line's (the index says which ticks have a future: drawn
    past the file's end, their future was made up), actors of no finite place or size or of
    no kind the raster draws (trained on as if absent), signal codes that are no SUMO letter
    (the first such example stopped the training on a UnicodeDecodeError). It reads the
    arrays in full."""
    with np.load(path, allow_pickle=False) as z:
        if len(z["ego"]) != ticks:
            return f"{path}: holds {len(z['ego'])} ticks (ego's rows), its index line says {ticks}"
        for name in _ACTOR_FLOATS:
            values = z[name]
            if not bool(np.isfinite(values).all()):
                return f"{path}: array {name}: holds NaN or infinite values, expected finite ones"
            if name in ("actor_length", "actor_width") and bool((values < 0).any()):
                return f"{path}: array {name}: holds sizes below 0, expected metres >= 0"
        kinds = sorted(int(k) for k in ActorKind)
        other = z["actor_kind"][~np.isin(z["actor_kind"], kinds)]
        if len(other):
            return f"{path}: array actor_kind: holds {other[0]}, expected ActorKind codes {kinds}"
        other = z["lights"][~np.isin(z["lights"], _LIGHT_CODES)]
        if len(other):
            return (
                f"{path}: array lights: holds byte {other[0]}, expected the codes of SUMO's "
                f"signal letters ({SIGNAL_LETTERS + UNKNOWN_LIGHT})"
            )
    return None


# Each array's dtype kinds ("f" float, "iu" integer, ...) and shape, in the episode's ticks T,
# its actor rows N (actor_offsets[-1]) and its light columns L (the sum of meta.tls_lengths).
_ARRAY_LAYOUT: dict[str, tuple[str, tuple[str | int, ...]]] = {
    "ego": ("f", ("T", 6)),
    "actor_offsets": ("iu", ("T+1",)),
    "actor_ids": ("iu", ("N",)),
    "actor_names": ("US", ("M",)),
    "actor_kind": ("iu", ("N",)),
    "actor_xy": ("f", ("N", 2)),
    "actor_heading": ("f", ("N",)),
    "actor_speed": ("f", ("N",)),
    "actor_length": ("f", ("N",)),
    "actor_width": ("f", ("N",)),
    "actor_parked": ("b", ("N",)),
    "lights": ("u", ("T", "L")),
}


def _meta_value_problem(meta: dict[str, Any]) -> str | None:
    """Meta values the log cannot be rebuilt from: a tick of no time (the training divides by
    it), an ego of no size, light lengths that do not fit their ids."""
    for key in ("tick_s", "ego_length_m", "ego_width_m"):
        try:
            value = float(meta[key])
        except OverflowError:  # an integer of hundreds of digits
            value = float("inf")
        if not (np.isfinite(value) and value > 0.0):
            return f"meta {key}: expected a finite number > 0, got {meta[key]!r:.40}"
    lengths, ids = meta["tls_lengths"], meta["tls_ids"]
    if len(lengths) != len(ids) or not all(
        isinstance(n, int) and not isinstance(n, bool) and n >= 0 for n in lengths
    ):
        return "meta tls_lengths: expected one integer >= 0 per tls_ids entry"
    if not meta["route_edges"] or not all(isinstance(e, str) for e in meta["route_edges"]):
        return "meta route_edges: expected a list of edge ids"
    return None


def _array_headers(path: Path) -> dict[str, tuple[tuple[int, ...], np.dtype]]:
    """Each member's (shape, dtype), read from its .npy header alone (nothing decompressed
    past it)."""
    headers = {}
    with zipfile.ZipFile(path) as zf:
        for info in zf.infolist():
            with zf.open(info) as f:
                version = np.lib.format.read_magic(f)
                read = (
                    np.lib.format.read_array_header_1_0
                    if version == (1, 0)
                    else np.lib.format.read_array_header_2_0
                )
                shape, _fortran, dtype = read(f)
            headers[info.filename.removesuffix(".npy")] = (shape, dtype)
    return headers


def _arrays_problem(path: Path, meta: dict[str, Any]) -> str | None:
    """Arrays of another kind or shape than load_episode reads, ego poses that are not finite,
    actor offsets or ids that point past their arrays: the training would stop on them
    mid-run (or learn from NaN). Only the small arrays are read in full."""
    try:
        headers = _array_headers(path)
        with np.load(path, allow_pickle=False) as z:
            sizes = {"T": headers["ego"][0][0] if headers["ego"][0] else -1}
            sizes["T+1"] = sizes["T"] + 1
            sizes["L"] = int(sum(meta["tls_lengths"]))
            sizes["M"] = headers["actor_names"][0][0] if headers["actor_names"][0] else -1
            sizes["N"] = headers["actor_ids"][0][0] if headers["actor_ids"][0] else -1
            for name, (kinds, layout) in _ARRAY_LAYOUT.items():
                shape, dtype = headers[name]
                wanted = tuple(sizes[d] if isinstance(d, str) else d for d in layout)
                if dtype.kind not in kinds or shape != wanted:
                    shown = ", ".join(str(d) for d in layout)
                    return (
                        f"array {name}: {dtype} of shape {shape}, expected {_KIND_NAMES[kinds]} "
                        f"of shape {wanted} ({shown}; T: ego's ticks, N: actor_ids' rows, "
                        "M: actor_names', L: the sum of meta tls_lengths)"
                    )
            offsets = z["actor_offsets"]
            if offsets[0] != 0 or offsets[-1] != sizes["N"] or bool((np.diff(offsets) < 0).any()):
                return (
                    "array actor_offsets: expected counts that start at 0, never decrease and "
                    f"end at the {sizes['N']} actor rows"
                )
            ids = z["actor_ids"]
            if len(ids) and (int(ids.min()) < 0 or int(ids.max()) >= sizes["M"]):
                return f"array actor_ids: expected indices into actor_names (0..{sizes['M'] - 1})"
            if not bool(np.isfinite(z["ego"]).all()):
                return "array ego: holds NaN or infinite values, expected finite poses"
    except (OSError, ValueError, EOFError, KeyError, zipfile.BadZipFile) as exc:
        return f"not a cosim episode file (its arrays do not read: {exc})"
    return None


_KIND_NAMES = {"f": "floats", "iu": "integers", "US": "strings", "b": "booleans", "u": "bytes"}


def _route_problem(net: Path, edges: list[str]) -> str | None:
    """Why the ego's route cannot be rebuilt on the net (an edge it lacks, edges that do not
    connect), or None; the net is read once per process (RoadMap.load caches it)."""
    from cosim.world.route import RouteError

    try:
        resolve_route(RoadMap.load(net), edges=edges)
    except RouteError as exc:
        return str(exc)
    return None


def stored_net_path(stored: str, net_root: Path | None = None) -> Path:
    """The network an episode's meta names: a relative name under net_root; a path into the
    `sumo_nets/` of another checkout that is not there (a data folder made in that checkout,
    since moved or deleted) read from this checkout's `sumo_nets/`, where it has that file."""
    net = Path(stored)
    if not net.is_absolute() and net_root is not None:
        net = net_root / net
    if net.is_file() or NETS_DIR.name not in net.parts:
        return net
    last = len(net.parts) - 1 - net.parts[::-1].index(NETS_DIR.name)
    here = NETS_DIR.joinpath(*net.parts[last + 1 :])
    return here if here.is_file() else net


def load_meta(path: Path) -> dict[str, Any]:
    with np.load(path, allow_pickle=False) as z:
        return json.loads(str(z["meta"]))


def load_episode(path: Path, net_root: Path | None = None) -> EpisodeLog:
    """Read an episode back into an EpisodeLog (road map and route rebuilt from the net)."""
    with np.load(path, allow_pickle=False) as z:
        meta = json.loads(str(z["meta"]))
        if meta.get("format") != FORMAT:
            raise ValueError(f"{path}: not a cosim episode file")
        data = {k: z[k] for k in z.files if k != "meta"}
    roadmap = RoadMap.load(stored_net_path(meta["net"], net_root))
    route = resolve_route(roadmap, edges=meta["route_edges"])
    log = EpisodeLog(
        meta["scenario"],
        roadmap,
        route,
        EgoDimensions(meta["ego_length_m"], meta["ego_width_m"]),
        meta["tick_s"],
        stuck_after_s=meta.get("stuck_after_s", 10.0),
    )
    names = data["actor_names"]
    off = data["actor_offsets"]
    starts = np.concatenate([[0], np.cumsum(meta["tls_lengths"])]).astype(int)
    for i, row in enumerate(data["ego"]):
        a, b = int(off[i]), int(off[i + 1])
        actors = Actors(
            ids=names[data["actor_ids"][a:b]].astype(object),
            kind=data["actor_kind"][a:b],
            xy_m=data["actor_xy"][a:b].astype(np.float64),
            heading_rad=data["actor_heading"][a:b].astype(np.float64),
            speed_mps=data["actor_speed"][a:b].astype(np.float64),
            length_m=data["actor_length"][a:b].astype(np.float64),
            width_m=data["actor_width"][a:b].astype(np.float64),
            parked=data["actor_parked"][a:b],
        )
        codes = data["lights"][i]
        states = {
            k: codes[starts[j] : starts[j + 1]].tobytes().decode("ascii")
            for j, k in enumerate(meta["tls_ids"])
        }
        ego = EgoState(
            row[:2].copy(), float(row[2]), float(row[3]), float(row[4]), 0.0, float(row[5])
        )
        log.ticks.append(
            TickRecord(
                i,
                i * log.tick_s,
                ego,
                actors,
                LightStates(states),
                SumoEgoView(True, row[:2].copy(), "", float(row[3])),
            )
        )
    return log
