"""Scenario files: `[defaults]` and `[[scenario]]` tables, expanded into variations.

One frozen dataclass per TOML table, one loader, unknown keys rejected with file:line context.
`[scenario.vary]` maps dotted keys (e.g. "ego.depart_speed_mps", "actor.0.pos_m") to lists;
their Cartesian product gives the variations, each with a stable derived name.
"""

from __future__ import annotations

import copy
import fnmatch
import itertools
import math
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar

import tomllib

from cosim.outcomes import ALL_OUTCOMES
from cosim.tomlschema import ConfigError, Limit, Where, check_partial, from_table

# A path starting so names a file inside the installed SUMO package (SUMO_HOME).
SUMO_PREFIX = "sumo://"
ACTOR_KINDS = ("parked", "slow_vehicle", "pedestrian", "crossing_pedestrian")
# Variation names become file and folder names (records, run folders, videos, frames) with up
# to ~30 characters added: 200 keeps every one under the 255 bytes a file name may have.
MAX_NAME_CHARS = 200
NAME_PATTERN = r"[A-Za-z0-9_][A-Za-z0-9_.-]*"  # no leading '.' or '-': never '..' nor an option
MAX_VARIATIONS = 10_000  # per file, counted before anything is expanded
MAX_FILE_BYTES = 8 * 1024 * 1024
MAX_NESTING = 32  # tables and lists inside one another
SEED = Limit(0, 2**31 - 1)  # SUMO's --seed and randomTrips' take a signed 32-bit integer
LATERAL = Limit(-20.0, 20.0, unit="m")
SPEED = Limit(0.0, 70.0, unit="m/s")


@dataclass(frozen=True)
class EgoConfig:
    from_edge: str | None = None
    to_edge: str | None = None
    edges: tuple[str, ...] | None = None
    depart_pos_m: float = 0.0
    depart_speed_mps: float = 0.0
    depart_lane: int | None = None  # the route picks the lane; if given, it must be that one
    lateral_offset_m: float = 0.0  # left of the lane centre; starts the ego off the centreline
    heading_offset_rad: float = 0.0

    LIMITS: ClassVar[dict[str, Limit]] = {
        "depart_pos_m": Limit(0.0, 100_000.0, unit="m"),
        "depart_speed_mps": SPEED,
        "depart_lane": Limit(0, 63),
        "lateral_offset_m": LATERAL,
        "heading_offset_rad": Limit(-math.pi, math.pi, unit="rad"),
    }

    def check(self) -> tuple[str, str] | None:
        if self.edges is None and not (self.from_edge and self.to_edge):
            return "from_edge", "give ego.from_edge and ego.to_edge, or ego.edges"
        if self.edges is not None and (self.from_edge or self.to_edge):
            return "edges", "give either ego.edges or ego.from_edge/ego.to_edge, not both"
        if self.edges is not None and len(self.edges) == 0:
            return "edges", "expected at least one edge id"
        if self.depart_speed_mps < 0:
            return "depart_speed_mps", "expected a speed >= 0"
        if self.depart_pos_m < 0:
            return "depart_pos_m", "expected a position >= 0 (m from the start of the first edge)"
        return None


@dataclass(frozen=True)
class RandomTrafficConfig:
    period_s: float = 2.0
    seed: int = 1
    begin_s: float = 0.0
    end_s: float = 3600.0
    fringe_factor: float = 1.0
    min_distance_m: float = 100.0

    LIMITS: ClassVar[dict[str, Limit]] = {
        "period_s": Limit(0.1, 3600.0, unit="s"),
        "seed": SEED,
        "begin_s": Limit(0.0, 86_400.0, unit="s"),
        "end_s": Limit(0.0, 86_400.0, unit="s"),
        "fringe_factor": Limit(0.0, 1e6),
        "min_distance_m": Limit(0.0, 100_000.0, unit="m"),
    }

    def check(self) -> tuple[str, str] | None:
        if self.period_s <= 0:
            return "period_s", "expected a period > 0 s"
        if self.end_s <= self.begin_s:
            return "end_s", "expected end_s > begin_s"
        return None


@dataclass(frozen=True)
class TrafficConfig:
    route_files: tuple[str, ...] = ()
    random: RandomTrafficConfig | None = None
    replay: str | None = None  # an FCD log replayed on its poses, non-reactive (cosim.replay)

    def check(self) -> tuple[str, str] | None:
        if self.replay is not None and (self.route_files or self.random is not None):
            return "replay", "a replayed log is the whole traffic: drop route_files and random"
        return None


@dataclass(frozen=True)
class ActorConfig:
    """A scripted actor.

    parked: edge, lane, pos_m, lateral_m. slow_vehicle: edge (or edges), lane, pos_m,
    speed_mps, and optionally stop_after_m (brakes to a stop that far along its route from
    pos_m) with stop_s (stands that long, then goes on). pedestrian (routed by SUMO over
    sidewalks and crossings): from_edge, to_edge,
    pos_m, depart_s, speed_mps. crossing_pedestrian (walks straight across the lane at pos_m of
    edge/lane, from lateral_m to to_lateral_m, left-positive): edge, lane, pos_m, lateral_m,
    to_lateral_m, depart_s, speed_mps.
    """

    kind: str
    id: str | None = None
    edge: str | None = None
    edges: tuple[str, ...] | None = None
    lane: int = 0
    pos_m: float = 0.0
    lateral_m: float = 0.0
    speed_mps: float = 0.0
    from_edge: str | None = None
    to_edge: str | None = None
    depart_s: float = 0.0
    to_lateral_m: float = 5.0
    length_m: float = 4.5
    width_m: float = 1.8
    stop_after_m: float | None = None
    stop_s: float = 1e5

    LIMITS: ClassVar[dict[str, Limit]] = {
        "lane": Limit(0, 63),
        "pos_m": Limit(0.0, 100_000.0, unit="m"),
        "lateral_m": LATERAL,
        "speed_mps": SPEED,
        "depart_s": Limit(0.0, 3600.0, unit="s"),
        "to_lateral_m": LATERAL,
        "length_m": Limit(0.0, 30.0, lo_open=True, unit="m"),
        "width_m": Limit(0.0, 5.0, lo_open=True, unit="m"),
        "stop_after_m": Limit(0.0, 100_000.0, lo_open=True, unit="m"),
        "stop_s": Limit(0.0, 1e6, lo_open=True, unit="s"),
    }

    def check(self) -> tuple[str, str] | None:
        if self.kind not in ACTOR_KINDS:
            return "kind", f"expected one of {', '.join(ACTOR_KINDS)}"
        if self.kind in ("parked", "slow_vehicle", "crossing_pedestrian") and not (
            self.edge or self.edges
        ):
            return "edge", f"a {self.kind} actor needs 'edge' (or 'edges')"
        if self.kind == "pedestrian" and not (self.from_edge and self.to_edge):
            return "from_edge", "a pedestrian needs 'from_edge' and 'to_edge'"
        if self.kind == "slow_vehicle" and self.speed_mps <= 0:
            return "speed_mps", "a slow_vehicle needs speed_mps > 0"
        if self.stop_after_m is not None and (
            self.kind != "slow_vehicle" or not self.stop_after_m > 0
        ):
            return "stop_after_m", "expected a distance > 0, on a slow_vehicle only"
        if not self.stop_s > 0:
            return "stop_s", "expected a duration > 0"
        if self.id is not None and not re.fullmatch(NAME_PATTERN, self.id):
            return "id", "expected letters, digits, '_', '-' or '.' (not first)"
        if self.id is not None and (self.id == "ego" or len(self.id) > MAX_NAME_CHARS):
            return "id", f"expected an id other than 'ego', at most {MAX_NAME_CHARS} characters"
        return None


@dataclass(frozen=True)
class DilemmaConfig:
    """Turn the ego's next light to `state` when its time to the stop line reaches this."""

    time_to_line_s: float
    state: str = "y"

    LIMITS: ClassVar[dict[str, Limit]] = {"time_to_line_s": Limit(0.0, 60.0, True, "s")}

    def check(self) -> tuple[str, str] | None:
        if self.state not in ("y", "r"):
            return "state", "expected 'y' or 'r'"
        if self.time_to_line_s <= 0:
            return "time_to_line_s", "expected a time > 0 s"
        return None


@dataclass(frozen=True)
class LightsConfig:
    """Traffic-light stress settings applied to every light of the net (or `only` ids)."""

    only: tuple[str, ...] = ()
    duration_scale: float = 1.0
    offset_s: float = 0.0
    amber_s: float | None = None  # None keeps the program's; 0 removes amber
    all_red_s: float | None = None  # an all-red phase after each amber
    mode: str = "program"  # program | blinking | off | all_red
    random_switch_period_s: float | None = None
    dilemma: DilemmaConfig | None = None

    LIMITS: ClassVar[dict[str, Limit]] = {
        "duration_scale": Limit(0.0, 100.0, lo_open=True),
        "offset_s": Limit(-3600.0, 3600.0, unit="s"),
        "amber_s": Limit(0.0, 600.0, unit="s"),
        "all_red_s": Limit(0.0, 600.0, unit="s"),
        "random_switch_period_s": Limit(0.0, 3600.0, lo_open=True, unit="s"),
    }

    def check(self) -> tuple[str, str] | None:
        if self.mode not in ("program", "blinking", "off", "all_red"):
            return "mode", "expected one of program, blinking, off, all_red"
        if self.duration_scale <= 0:
            return "duration_scale", "expected a factor > 0"
        if self.amber_s is not None and self.amber_s < 0:
            return "amber_s", "expected a duration >= 0 s"
        return None


@dataclass(frozen=True)
class PerceptionConfig:
    """Imperfect perception between SUMO and the policy (perfect by default)."""

    position_noise_m: float = 0.0
    heading_noise_rad: float = 0.0
    miss_prob: float = 0.0
    false_positives_per_tick: float = 0.0
    latency_ticks: int = 0
    light_lag_ticks: int = 0
    light_dropout_prob: float = 0.0
    track: bool = False  # constant-velocity Kalman tracks before rendering

    LIMITS: ClassVar[dict[str, Limit]] = {
        "position_noise_m": Limit(0.0, 50.0, unit="m"),
        "heading_noise_rad": Limit(0.0, math.pi, unit="rad"),
        "miss_prob": Limit(0.0, 1.0),
        "false_positives_per_tick": Limit(0.0, 100.0),
        "latency_ticks": Limit(0, 100),
        "light_lag_ticks": Limit(0, 100),
        "light_dropout_prob": Limit(0.0, 1.0),
    }

    def check(self) -> tuple[str, str] | None:
        for key in ("miss_prob", "light_dropout_prob"):
            if not 0.0 <= getattr(self, key) <= 1.0:
                return key, "expected a probability in [0, 1]"
        for key in ("latency_ticks", "light_lag_ticks"):
            if getattr(self, key) < 0:
                return key, "expected a number of ticks >= 0"
        return None


@dataclass(frozen=True)
class ExpectConfig:
    outcome: tuple[str, ...] | str | None = None
    metrics: dict[str, Any] = field(default_factory=dict)

    def outcomes(self) -> tuple[str, ...]:
        if self.outcome is None:
            return ()
        return (self.outcome,) if isinstance(self.outcome, str) else tuple(self.outcome)

    def check(self) -> tuple[str, str] | None:
        for o in self.outcomes():
            if o not in ALL_OUTCOMES:
                return (
                    "outcome",
                    f"unknown outcome {o!r} (expected one of {', '.join(ALL_OUTCOMES)})",
                )
        from cosim.metrics.names import METRIC_NAMES  # the metrics package is heavy to import

        for name, bounds in self.metrics.items():
            key = f"metrics.{name}"
            if name not in METRIC_NAMES:
                return key, f"unknown metric (expected one of: {', '.join(METRIC_NAMES)})"
            if not isinstance(bounds, dict) or set(bounds) - {"min", "max"} or not bounds:
                return key, "expected a table like { min = 0, max = 1 }"
            if any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in bounds.values()):
                return key, "bounds must be numbers"
            if not all(math.isfinite(_as_float(v)) for v in bounds.values()):
                return key, "bounds must be finite numbers"
        return None


@dataclass(frozen=True)
class ScenarioConfig:
    name: str
    net: str
    ego: EgoConfig
    duration_s: float = 30.0
    warmup_s: float = 0.0  # SUMO runs this long before the ego is inserted (traffic fills in)
    seed: int = 1
    agent: str = "idm"
    weights: str | None = None
    agent_options: dict[str, Any] = field(default_factory=dict)  # passed to the policy as is
    family: str | None = None
    traffic: TrafficConfig = field(default_factory=TrafficConfig)
    actor: tuple[ActorConfig, ...] = ()
    lights: LightsConfig | None = None
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)
    ablation: tuple[str, ...] = ()  # render-time removals: "stop_signs", "vehicles"
    stuck_after_s: float = 10.0
    expect: ExpectConfig = field(default_factory=ExpectConfig)
    vary: dict[str, Any] = field(default_factory=dict)

    LIMITS: ClassVar[dict[str, Limit]] = {
        "duration_s": Limit(0.0, 3600.0, lo_open=True, unit="s"),
        "warmup_s": Limit(0.0, 3600.0, unit="s"),
        "seed": SEED,
        "stuck_after_s": Limit(0.0, 3600.0, lo_open=True, unit="s"),
    }

    def check(self) -> tuple[str, str] | None:
        problem = name_problem(self.name)
        if problem:
            return "name", problem
        ids = [a.id for a in self.actor if a.id is not None]
        if len(set(ids)) < len(ids):
            return "actor", "actor ids must differ from one another"
        for a in self.ablation:
            if a not in ("stop_signs", "vehicles"):
                return "ablation", "expected a list of 'stop_signs' and/or 'vehicles'"
        for key, values in self.vary.items():
            if not isinstance(values, list) or not values:
                return key, "each vary entry must be a non-empty list of values"
        return None


def _as_float(value: int | float) -> float:
    try:
        return float(value)
    except OverflowError:  # an integer of hundreds of digits
        return math.inf


def name_problem(name: str) -> str | None:
    """Why `name` cannot name a variation (and so its files), or None."""
    if not re.fullmatch(NAME_PATTERN, name):
        return "expected letters, digits, '_', '-' or '.' only, not starting with '.' or '-'"
    if len(name) > MAX_NAME_CHARS:
        return f"{len(name)} characters, at most {MAX_NAME_CHARS} (it names files)"
    return None


@dataclass(frozen=True)
class Variation:
    """One concrete run: a scenario with its vary values applied."""

    name: str
    scenario: ScenarioConfig
    parameters: dict[str, Any]
    base_dir: Path  # the TOML file's folder: relative paths resolve from here

    def resolve(self, relative: str) -> Path:
        """A path of the file: absolute, relative to the file's folder, or `sumo://rel` for a
        file inside the installed SUMO package (its networks, e.g. sumo://tools/game/...)."""
        if relative.startswith(SUMO_PREFIX):
            from cosim.sumo_home import sumo_home

            return sumo_home() / relative[len(SUMO_PREFIX) :]
        p = Path(relative)
        return p if p.is_absolute() else (self.base_dir / p).resolve()

    @property
    def net_path(self) -> Path:
        return self.resolve(self.scenario.net)


def _deep_merge(base: dict, override: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in override.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = _deep_merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def _set_dotted(table: dict, dotted: str, value: Any, where: Where) -> None:
    parts = dotted.split(".")
    node: Any = table
    for i, part in enumerate(parts[:-1]):
        nxt_is_index = parts[i + 1].isdigit()
        if part.isdigit():
            idx = int(part)
            if not isinstance(node, list) or idx >= len(node):
                raise where.error(
                    dotted, f"vary key: no item {idx} at '{'.'.join(parts[: i + 1])}'"
                )
            node = node[idx]
            continue
        if not isinstance(node, dict):
            raise where.error(dotted, f"vary key: '{'.'.join(parts[:i])}' is not a table")
        if part not in node:
            if nxt_is_index:
                raise where.error(dotted, f"vary key: '{part}' has no items to index")
            node[part] = {}
        node = node[part]
    last = parts[-1]
    if last.isdigit() or not last:
        raise where.error(dotted, "vary key must end in a field name")
    if not isinstance(node, dict):
        raise where.error(dotted, f"vary key: '{'.'.join(parts[:-1])}' is not a table")
    node[last] = value


def _value_label(value: Any) -> str:
    if isinstance(value, (int, float)) and not isinstance(value, bool) and value < 0:
        return f"m{_value_label(-value)}"  # keep the sign: "-0.2" and "0.2" must differ
    text = str(value).replace(" ", "")
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", text).strip("-") or "x"


def _header_lines(text: str) -> list[int]:
    return [
        i + 1 for i, ln in enumerate(text.splitlines()) if re.match(r"^\s*\[\[scenario\]\]", ln)
    ]


def _nesting_depth(doc: Any) -> int:
    """How deeply tables and lists sit inside one another (iterative: no recursion limit)."""
    deepest, stack = 0, [(doc, 0)]
    while stack:
        node, depth = stack.pop()
        deepest = max(deepest, depth)
        if depth > MAX_NESTING:
            break
        children = node.values() if isinstance(node, dict) else node
        stack.extend((c, depth + 1) for c in children if isinstance(c, (dict, list)))
    return deepest


def read_toml(path: Path) -> tuple[dict[str, Any], str]:
    """The parsed document and its text: UTF-8 (a leading BOM is dropped), within size and
    nesting limits, valid TOML; anything else is one ConfigError."""
    if not path.is_file():
        raise ConfigError(f"{path}: scenario file not found")
    try:
        if path.stat().st_size > MAX_FILE_BYTES:
            raise ConfigError(f"{path}: larger than {MAX_FILE_BYTES // 2**20} MiB: not a scenario")
        data = path.read_bytes().removeprefix(b"\xef\xbb\xbf")
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read the scenario file ({exc.strerror or exc})") from exc
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise ConfigError(
            f"{path}:{line}: not UTF-8 text (byte {data[exc.start]:#04x} at offset {exc.start}): "
            "expected a TOML file in UTF-8"
        ) from exc
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML: {exc}") from exc
    except RecursionError as exc:
        raise ConfigError(f"{path}: not valid TOML: nested too deeply") from exc
    if _nesting_depth(doc) > MAX_NESTING:
        raise ConfigError(f"{path}: tables or lists nested deeper than {MAX_NESTING} levels")
    return doc, text


def load_scenarios(path: str | Path, only: Iterable[str] = ()) -> list[Variation]:
    """Read a scenario file and expand it; every problem raises one ConfigError.

    `only` (glob patterns) keeps the variations whose name matches one: names are derived
    before anything is expanded, and the file's variation count is checked against
    MAX_VARIATIONS before that.
    """
    path = Path(path)
    doc, text = read_toml(path)
    top = Where(path, text, "")
    unknown = sorted(set(doc) - {"defaults", "scenario"})
    if unknown:
        raise top.error(unknown[0], "unknown top-level key (expected [defaults] and [[scenario]])")
    defaults = doc.get("defaults", {})
    if not isinstance(defaults, dict):
        raise top.error("defaults", "expected a table")
    defaults_line = next(
        (i + 1 for i, ln in enumerate(text.splitlines()) if re.match(r"^\s*\[defaults\]", ln)), 0
    )
    check_partial(ScenarioConfig, defaults, Where(path, text, "defaults", defaults_line))
    scenarios = doc.get("scenario", [])
    if not isinstance(scenarios, list) or not scenarios:
        raise top.error("scenario", "expected at least one [[scenario]] table")
    headers = _header_lines(text)
    bases: list[tuple[ScenarioConfig, dict, Where]] = []
    for i, raw in enumerate(scenarios):
        line = headers[i] if i < len(headers) else 0
        where = Where(path, text, f"scenario[{i}]", line)
        if not isinstance(raw, dict):
            raise where.error(None, f"expected a [[scenario]] table, got {type(raw).__name__}")
        merged = _deep_merge(defaults, raw)
        bases.append((from_table(ScenarioConfig, merged, where), merged, where))
    total = sum(math.prod(len(v) for v in base.vary.values()) for base, _, _ in bases)
    if total > MAX_VARIATIONS:
        raise ConfigError(
            f"{path}: {total} variations (the product of each [scenario.vary]'s list lengths, "
            f"summed over the scenarios); at most {MAX_VARIATIONS} per file"
        )
    patterns = list(only)
    variations: list[Variation] = []
    seen: set[str] = set()
    for base, merged, where in bases:
        for name, params in _variation_names(base, where):
            if name in seen:
                raise where.error("name", f"variation name {name!r} is used twice")
            seen.add(name)
            if patterns and not any(fnmatch.fnmatchcase(name, p) for p in patterns):
                continue
            variations.append(_variation(base, merged, name, params, where, path.parent.resolve()))
    return variations


def _variation_names(base: ScenarioConfig, where: Where) -> Iterator[tuple[str, dict[str, Any]]]:
    """(name, vary values) of each variation of one scenario, without building any."""
    if not base.vary:
        yield base.name, {}
        return
    keys = sorted(base.vary)
    for values in itertools.product(*(base.vary[k] for k in keys)):
        params = dict(zip(keys, values, strict=True))
        label = "__".join(f"{k.split('.')[-1]}-{_value_label(v)}" for k, v in params.items())
        name = f"{base.name}__{label}"
        problem = name_problem(name)
        if problem:
            raise where.error("vary", f"variation name {name[:60]!r}...: {problem}")
        yield name, params


def _variation(
    base: ScenarioConfig, merged: dict, name: str, params: dict, where: Where, base_dir: Path
) -> Variation:
    if not params:
        return Variation(base.name, base, {}, base_dir)
    table = copy.deepcopy(merged)
    table.pop("vary")
    for k, v in params.items():
        _set_dotted(table, k, v, where.child("vary"))
    table["name"] = name
    try:
        scenario = from_table(ScenarioConfig, table, where)
    except ConfigError as exc:  # a vary value: say which variation it made
        raise ConfigError(f"{exc} (in variation {name!r}, from [scenario.vary])") from exc
    return Variation(name, scenario, params, base_dir)
