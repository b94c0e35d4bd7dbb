"""Scenario files: `[defaults]` and `[[scenario]]` tables, expanded into variations.

One frozen dataclass per TOML table, one loader, unknown keys rejected with file:line context.
`[scenario.vary]` maps dotted keys (e.g. "ego.depart_speed_mps", "actor.0.pos_m") to lists;
their Cartesian product gives the variations, each with a stable derived name.
"""

from __future__ import annotations

import copy
import itertools
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import tomllib

from cosim.outcomes import ALL_OUTCOMES
from cosim.tomlschema import ConfigError, Where, check_partial, from_table

ACTOR_KINDS = ("parked", "slow_vehicle", "pedestrian", "crossing_pedestrian")


@dataclass(frozen=True)
class EgoConfig:
    from_edge: str | None = None
    to_edge: str | None = None
    edges: tuple[str, ...] | None = None
    depart_pos_m: float = 0.0
    depart_speed_mps: float = 0.0
    depart_lane: int = 0
    lateral_offset_m: float = 0.0  # left of the lane centre; starts the ego off the centreline
    heading_offset_rad: float = 0.0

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
    speed_mps. pedestrian (routed by SUMO over sidewalks and crossings): from_edge, to_edge,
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
        return None


@dataclass(frozen=True)
class DilemmaConfig:
    """Turn the ego's next light to `state` when its time to the stop line reaches this."""

    time_to_line_s: float
    state: str = "y"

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
        for name, bounds in self.metrics.items():
            if not isinstance(bounds, dict) or set(bounds) - {"min", "max"} or not bounds:
                return name, "expected a table like { min = 0, max = 1 }"
            if any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in bounds.values()):
                return name, "bounds must be numbers"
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

    def check(self) -> tuple[str, str] | None:
        if not re.fullmatch(r"[A-Za-z0-9_.-]+", self.name):
            return "name", "expected letters, digits, '_', '-' or '.' only"
        if self.duration_s <= 0:
            return "duration_s", "expected a duration > 0 s"
        if self.warmup_s < 0:
            return "warmup_s", "expected a duration >= 0 s"
        for a in self.ablation:
            if a not in ("stop_signs", "vehicles"):
                return "ablation", "expected a list of 'stop_signs' and/or 'vehicles'"
        for key, values in self.vary.items():
            if not isinstance(values, list) or not values:
                return key, "each vary entry must be a non-empty list of values"
        return None


@dataclass(frozen=True)
class Variation:
    """One concrete run: a scenario with its vary values applied."""

    name: str
    scenario: ScenarioConfig
    parameters: dict[str, Any]
    base_dir: Path  # the TOML file's folder: relative paths resolve from here

    def resolve(self, relative: str) -> Path:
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
        if part not in node:
            if nxt_is_index:
                raise where.error(dotted, f"vary key: '{part}' has no items to index")
            node[part] = {}
        node = node[part]
    last = parts[-1]
    if last.isdigit():
        raise where.error(dotted, "vary key must end in a field name")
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


def load_scenarios(path: str | Path) -> list[Variation]:
    """Read a scenario file and expand it; every problem raises one ConfigError."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{path}: scenario file not found")
    text = path.read_text()
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML: {exc}") from exc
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
        raise top.error(None, "expected at least one [[scenario]] table")
    headers = _header_lines(text)
    variations: list[Variation] = []
    seen: dict[str, int] = {}
    for i, raw in enumerate(scenarios):
        line = headers[i] if i < len(headers) else 0
        where = Where(path, text, f"scenario[{i}]", line)
        merged = _deep_merge(defaults, raw)
        base = from_table(ScenarioConfig, merged, where)
        for variation in _expand(base, merged, where, path.parent.resolve()):
            if variation.name in seen:
                raise where.error("name", f"variation name {variation.name!r} is used twice")
            seen[variation.name] = i
            variations.append(variation)
    return variations


def _expand(base: ScenarioConfig, merged: dict, where: Where, base_dir: Path) -> list[Variation]:
    if not base.vary:
        return [Variation(base.name, base, {}, base_dir)]
    keys = sorted(base.vary)
    out = []
    for values in itertools.product(*(base.vary[k] for k in keys)):
        table = copy.deepcopy(merged)
        table.pop("vary")
        params = dict(zip(keys, values, strict=True))
        for k, v in params.items():
            _set_dotted(table, k, v, where.child("vary"))
        label = "__".join(f"{k.split('.')[-1]}-{_value_label(v)}" for k, v in params.items())
        table["name"] = f"{base.name}__{label}"
        out.append(
            Variation(table["name"], from_table(ScenarioConfig, table, where), params, base_dir)
        )
    return out
