"""The tables of a scenario file: one frozen dataclass per TOML table, with its limits.

Unknown keys are rejected with file:line context (cosim.scenario.tomlschema); loading a file and
expanding its `[scenario.vary]` lists into variations is cosim.scenario.variations.
"""

from __future__ import annotations

import math
import re
from collections import Counter
from dataclasses import dataclass, field, fields
from typing import Any, ClassVar

from controllers.vehicle import VehicleParams
from cosim.scenario.outcomes import ALL_OUTCOMES, FAMILY_OF_OUTCOME
from cosim.scenario.tomlschema import Limit
from cosim.world.state import TICK_S

# A path starting so names a file inside the installed SUMO package (SUMO_HOME).
SUMO_PREFIX = "sumo://"


def sumo_path_problem(text: str) -> str | None:
    """What is wrong with a `sumo://REL` path (None for one that is fine or not of that kind):
    REL names a file inside the installed SUMO package, so it is relative, not empty, and
    does not climb out of the package with '..'."""
    if not text.startswith(SUMO_PREFIX):
        return None
    rel = text[len(SUMO_PREFIX) :]
    parts = rel.replace("\\", "/").split("/")
    if not rel.strip() or rel.startswith(("/", "\\")) or ".." in parts:
        return (
            f"{text!r}: expected sumo://REL with REL a path inside the SUMO package "
            "(e.g. sumo://tools/game/...), not empty, absolute or climbing out with '..'"
        )
    return None


ACTOR_KINDS = ("parked", "slow_vehicle", "pedestrian", "crossing_pedestrian")
# The keys each kind of actor is placed by (cosim.sumo.actors); `kind` and `id` are every
# kind's. Another key set on it would be ignored without a word.
ACTOR_KEYS = {
    "parked": ("edge", "edges", "lane", "pos_m", "lateral_m", "length_m", "width_m"),
    "slow_vehicle": ("edge", "edges", "lane", "pos_m", "speed_mps", "stop_after_m", "stop_s"),
    "pedestrian": ("from_edge", "to_edge", "pos_m", "depart_s", "speed_mps"),
    "crossing_pedestrian": (
        "edge", "edges", "lane", "pos_m", "lateral_m", "to_lateral_m", "depart_s", "speed_mps",
    ),
}  # fmt: skip
# Variation names become file and folder names (records, run folders, videos, frames) with up
# to ~30 characters added: 200 keeps every one under the 255 bytes a file name may have.
MAX_NAME_CHARS = 200
NAME_PATTERN = r"[A-Za-z0-9_][A-Za-z0-9_.-]*"  # no leading '.' or '-': never '..' nor an option
SEED = Limit(0, 2**31 - 1)  # SUMO's --seed and randomTrips' take a signed 32-bit integer
LATERAL = Limit(-20.0, 20.0, unit="m")
# Where the ego's box centre starts unless told: the car wholly on its first edge, as SUMO's
# own default departure ('base'); at 0 m its rear would hang past a road that begins at a dead
# end, and the run would open off the road.
DEFAULT_DEPART_POS_M = VehicleParams().length_m / 2
SPEED = Limit(0.0, 70.0, unit="m/s")
# randomTrips draws and routes every trip of [begin_s, end_s] before the run starts, whatever the
# run's length: 864,000 (a day at period 0.1 s) took 2 minutes for a 5 s run. As many as route
# files may put into SUMO (cosim.scenario.traffic_checks.MAX_DEPARTURES).
MAX_RANDOM_TRIPS = 100_000


@dataclass(frozen=True)
class EgoConfig:
    from_edge: str | None = None
    to_edge: str | None = None
    edges: tuple[str, ...] | None = None
    depart_pos_m: float = DEFAULT_DEPART_POS_M  # of the box centre along the route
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
        trips = (self.end_s - self.begin_s) / self.period_s
        if trips > MAX_RANDOM_TRIPS:
            return "end_s", (
                f"(end_s - begin_s) / period_s is {trips:.0f} trips, at most {MAX_RANDOM_TRIPS} "
                "(all are drawn and routed before the run starts): shorten the window or "
                "raise period_s"
            )
        return None


@dataclass(frozen=True)
class TrafficConfig:
    route_files: tuple[str, ...] = ()
    random: RandomTrafficConfig | None = None
    replay: str | None = None  # an FCD log replayed on its poses, non-reactive (cosim.sumo.replay)

    def check(self) -> tuple[str, str] | None:
        # An empty path would resolve to the scenario file's own folder.
        if any(not f.strip() for f in self.route_files):
            return "route_files", "expected paths of SUMO route files, got an empty one"
        if self.replay is not None and not self.replay.strip():
            return "replay", "expected the path of an FCD log (or leave replay out)"
        for f in self.route_files:
            if problem := sumo_path_problem(f):
                return "route_files", problem
        if self.replay is not None and (problem := sumo_path_problem(self.replay)):
            return "replay", problem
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
        if self.edge is not None and self.edges is not None:
            return "edges", "give either 'edge' or 'edges', not both"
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
        unset = ActorConfig(self.kind)
        for key in (f.name for f in fields(self)):
            if key in ("kind", "id") or key in ACTOR_KEYS[self.kind]:
                continue
            if getattr(self, key) != getattr(unset, key):
                takers = [k for k, keys in ACTOR_KEYS.items() if key in keys]
                named = ", ".join(takers[:-1]) + " and " * (len(takers) > 1) + takers[-1]
                return key, (
                    f"applies to {named} actors only (this one is a "
                    f"{self.kind!r}, which would ignore it)"
                )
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
        repeated = sorted(t for t, n in Counter(self.only).items() if n > 1)
        if repeated:
            return "only", f"traffic light {repeated[0]!r} named twice (each id at most once)"
        if self.mode != "program":
            # The other settings change a running program: with none running they would be
            # ignored without a word.
            unset = LightsConfig()
            for key in PROGRAM_ONLY_LIGHT_KEYS:
                if getattr(self, key) != getattr(unset, key):
                    return key, f"applies to mode = 'program' only (the lights are {self.mode!r})"
        return None


# LightsConfig's settings of a running program (set: other than LightsConfig's default).
PROGRAM_ONLY_LIGHT_KEYS = (
    "duration_scale",
    "offset_s",
    "amber_s",
    "all_red_s",
    "random_switch_period_s",
    "dilemma",
)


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
        if self.outcome is not None and not self.outcomes():  # [] would expect nothing at all
            return "outcome", "expected at least one outcome (or leave outcome out)"
        for o in self.outcomes():
            if o not in ALL_OUTCOMES:
                return (
                    "outcome",
                    f"unknown outcome {o!r} (expected one of {', '.join(ALL_OUTCOMES)})",
                )
        # the metrics package is heavy to import
        from cosim.metrics.names import METRIC_NAMES, metric_range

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
            if "min" in bounds and "max" in bounds and bounds["min"] > bounds["max"]:
                return key, f"min {bounds['min']} is above max {bounds['max']}: no run can meet it"
            lo, hi = metric_range(name)
            if bounds.get("max", lo) < lo or bounds.get("min", hi) > hi:
                side = "max" if bounds.get("max", lo) < lo else "min"
                span = f"[{lo:g}, {hi:g}]" if hi < float("inf") else f">= {lo:g}"
                return key, (
                    f"{side} {bounds[side]} is outside the values {name} takes ({span}): "
                    "no run can meet it"
                )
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
        "duration_s": Limit(TICK_S, 3600.0, unit="s"),  # at least one tick
        "warmup_s": Limit(0.0, 3600.0, unit="s"),
        "seed": SEED,
        "stuck_after_s": Limit(0.0, 3600.0, lo_open=True, unit="s"),
    }

    def check(self) -> tuple[str, str] | None:
        problem = name_problem(self.name)
        if problem:
            return "name", problem
        if not self.net.strip():  # it would resolve to the scenario file's own folder
            return "net", "expected the path of a SUMO network (.net.xml), got an empty one"
        if problem := sumo_path_problem(self.net):
            return "net", problem
        if self.agent.strip().endswith(":"):  # as on the command line (cosim.suite.run)
            return "agent", (
                f"{self.agent!r} names no weights file after ':' (give NAME:WEIGHTS, or NAME "
                "alone for its default weights)"
            )
        if self.weights is not None and not self.weights.strip():  # else the default's used
            return "weights", "expected the path of a weights file (or leave weights out)"
        if self.weights is not None and (problem := sumo_path_problem(self.weights)):
            return "weights", problem
        ids = [a.id for a in self.actor if a.id is not None]
        if len(set(ids)) < len(ids):
            return "actor", "actor ids must differ from one another"
        for a in self.ablation:
            if a not in ("stop_signs", "vehicles"):
                return "ablation", "expected a list of 'stop_signs' and/or 'vehicles'"
        if len(set(self.ablation)) < len(self.ablation):
            return "ablation", "each of 'stop_signs' and 'vehicles' at most once"
        for key, values in self.vary.items():
            if not isinstance(values, list) or not values:
                return key, "each vary entry must be a non-empty list of values"
        for key in ("duration_s", "warmup_s"):
            value, limit = getattr(self, key), self.LIMITS[key]
            ticks = value / TICK_S
            if limit.holds(value) and abs(ticks - round(ticks)) > 1e-6:
                # the run steps in whole ticks: 0.1 s of warm-up would be none, 0.3 s of run 0.2
                return key, (
                    f"expected a whole number of {TICK_S:g} s ticks, got {value:g} s (it would "
                    f"run {round(ticks) * TICK_S:g} s)"
                )
        return (
            self._perception_problem()
            or self._family_outcome_problem()
            or self._beyond_the_run_problem()
        )

    def _beyond_the_run_problem(self) -> tuple[str, str] | None:
        """Where an expectation needs more time than the run logs (ticks 0 .. duration_s /
        tick): a time metric's `min` above it, or 'stuck' alone with stuck_after_s not below
        it (outside the families whose own rule says 'stuck')."""
        logged_s = (round(self.duration_s / TICK_S) + 1) * TICK_S
        if not self.expect.metrics and self.expect.outcomes() != ("stuck",):
            return None  # what follows imports the metrics package, which is heavy
        from cosim.metrics.names import TIME_IN_RUN_METRICS
        from cosim.scenario.families import FAMILY_RULES, family_of

        for name, bounds in self.expect.metrics.items():
            low = bounds.get("min", 0)
            if name in TIME_IN_RUN_METRICS and low > logged_s + 1e-9:
                return f"expect.metrics.{name}", (
                    f"min {low} can never be met: the run logs {logged_s:g} s (duration_s "
                    f"{self.duration_s:g} and its first tick), and {name} counts time within it"
                )
        if (
            self.expect.outcomes() == ("stuck",)
            and family_of(self.name, self.family) not in FAMILY_RULES
            and self.stuck_after_s >= logged_s - 1e-9
        ):
            return "expect.outcome", (
                f"'stuck' can never happen: it takes a stand longer than stuck_after_s "
                f"{self.stuck_after_s:g} s, and the run logs {logged_s:g} s (duration_s "
                f"{self.duration_s:g} and its first tick); lower stuck_after_s"
            )
        return None

    def _perception_problem(self) -> tuple[str, str] | None:
        """Perception settings the run could not show: a delay that leaves the policy the
        first tick's world at every tick it acts, false positives the ablation removes."""
        p = self.perception
        acted = int(round(self.duration_s / TICK_S))  # the policy acts at ticks 0 .. acted - 1
        # at tick t the policy sees tick max(0, t - delay): at most acted - 2 shows another
        for key, delay in (
            ("latency_ticks", p.latency_ticks),
            ("light_lag_ticks", p.latency_ticks + p.light_lag_ticks),
        ):
            if getattr(p, key) > 0 and delay > acted - 2:
                what = "world" if key == "latency_ticks" else "lights"
                return f"perception.{key}", (
                    f"a delay of {delay} ticks ({delay * TICK_S:g} s) in a run of {acted} ticks "
                    f"(duration_s {self.duration_s:g}): the policy would see the first tick's "
                    f"{what} at every tick; at most {max(acted - 2, 0)} ticks in all "
                    "(latency_ticks + light_lag_ticks for the lights), or a longer duration_s"
                )
        if p.false_positives_per_tick > 0 and "vehicles" in self.ablation:
            return "perception.false_positives_per_tick", (
                "the false positives are vehicles, and ablation 'vehicles' removes every "
                "vehicle from what the policy sees: they would never reach it (drop one)"
            )
        return None

    def _family_outcome_problem(self) -> tuple[str, str] | None:
        """Where every outcome expected is a family outcome (slows_down, recovers) that the
        scenario's family never gives: the expectation would fail in every run."""
        outcomes = self.expect.outcomes()
        if not outcomes or not all(o in FAMILY_OF_OUTCOME for o in outcomes):
            return None
        from cosim.scenario.families import family_of  # imports the metrics: heavy

        family = family_of(self.name, self.family)
        if any(FAMILY_OF_OUTCOME[o] == family for o in outcomes):
            return None
        first = outcomes[0]
        return "expect.outcome", (
            f"{first!r} can never happen: only family {FAMILY_OF_OUTCOME[first]!r} gives it, and "
            f"this scenario's family is {family!r} (set family = "
            f"{FAMILY_OF_OUTCOME[first]!r}, name it so, or expect a harness outcome)"
        )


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
