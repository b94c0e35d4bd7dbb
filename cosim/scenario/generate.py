"""`cosim generate`: a regression suite of random routes on any SUMO network.

Routes are shortest passenger-car paths between random edges, cut to the requested length
window around a junction of the requested kind (signals, stop signs, turns or any). Every
route resolves on passenger-car lanes (cosim.world.route), takes no U-turn, and each scenario gets
seeded random background traffic and the expectation a clean driver meets: `passes`, with
no red-light, stop-sign or collision. By default each candidate is first run once with SUMO's
own driver and kept only if it meets that: a route SUMO's traffic blocks (a jam, a signal
program holding red for 1000 s) tests SUMO, not the ego. The file is validated by the same
loader `cosim run` uses before it is written.
"""

from __future__ import annotations

import argparse
import math
import os
import random
import re
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from controllers.vehicle import VehicleParams
from cosim.scenario.config import (
    SEED,
    SUMO_PREFIX,
    ScenarioConfig,
    name_problem,
    sumo_path_problem,
)
from cosim.scenario.tomlschema import ConfigError, named_file_problem, shown_path
from cosim.scenario.validate import net_file_problem, output_file_problem
from cosim.scenario.variations import MAX_VARIATIONS, load_scenarios
from cosim.sumo.home import sumo_home
from cosim.world.netfile import net_failure
from cosim.world.roadmap import Link, RoadMap
from cosim.world.route import EgoRoute, RouteError, resolve_route

THROUGH_KINDS = ("signals", "stop_signs", "turns", "any")
START_MAX_M = 40.0  # the ego starts this far into its first edge at most ...
START_FRACTION = 0.5  # ... and at most this share of it (SUMO inserts its cars at edge starts)
START_SPEED_MPS = 5.0  # or the first lane's limit where that is lower
MIN_FIRST_EDGE_M = 20.0  # room on the first edge for the ego and a gap behind it
TRIES_PER_ROUTE = 400
# Tries in a row that find no new route before the net is taken to hold no more: a small net
# holds a few distinct routes, and 400 tries for each of 10,000 asked for ran for hours.
DRY_TRIES = 10 * TRIES_PER_ROUTE
EXPERT_TRIES_PER_ROUTE = 4  # candidates run with the expert per route wanted, at most
# Time allowed per route: driving at a modest average speed, plus a full signal cycle per
# signal passed (SUMO programs of real nets run cycles of 60-120 s).
PLANNED_SPEED_MPS = 4.0
WAIT_PER_SIGNAL_S = 90.0
WARMUP_S = 30.0
# What the written file may hold: a longer route's duration_s, or a larger traffic seed, was
# refused only by the check of the finished file, after every route was tried.
MAX_DURATION_S = ScenarioConfig.LIMITS["duration_s"].hi
MAX_MIN_LENGTH_M = MAX_DURATION_S * PLANNED_SPEED_MPS  # a route just this long fills it


@dataclass(frozen=True)
class GenerateOptions:
    net: Path
    count: int
    seed: int
    out: Path
    through: str = "signals"
    min_length_m: float = 150.0
    max_length_m: float = 800.0
    traffic_period_s: float = 3.0
    prefix: str | None = None  # scenario names start with it (default: the net file's stem)
    expert_check: bool = True  # keep only routes SUMO's own driver completes cleanly

    def check(self) -> None:
        if not 1 <= self.count <= MAX_VARIATIONS:  # a file holds no more, and it bounds the work
            raise ConfigError(
                f"--count: expected a number of routes in [1, {MAX_VARIATIONS}], got {self.count}"
            )
        if self.through not in THROUGH_KINDS:
            raise ConfigError(f"--through: expected one of {', '.join(THROUGH_KINDS)}")
        if self.min_length_m <= 0 or self.max_length_m <= self.min_length_m:
            raise ConfigError(
                f"--min-length-m/--max-length-m: expected 0 < min < max, "
                f"got {self.min_length_m} and {self.max_length_m}"
            )
        if self.min_length_m > MAX_MIN_LENGTH_M:
            raise ConfigError(
                f"--min-length-m: expected at most {MAX_MIN_LENGTH_M:g} m, got "
                f"{self.min_length_m:g}: a scenario runs {MAX_DURATION_S:g} s at most, and a "
                f"route is given {PLANNED_SPEED_MPS:g} m/s to drive"
            )
        if self.traffic_period_s <= 0:
            raise ConfigError(f"--traffic-period-s: expected > 0, got {self.traffic_period_s}")
        problem = named_file_problem(self.net, "network file")
        if problem:
            raise ConfigError(problem)
        problem = net_file_problem(self.net)  # what `cosim run` refuses of the suite's net
        if problem:
            raise ConfigError(problem)
        try:
            str(self.net).encode("utf-8")  # it is written into the file, in UTF-8
        except UnicodeEncodeError:
            raise ConfigError(
                f"{shown_path(self.net)}: a file name that is not UTF-8 text: a scenario file "
                "cannot name it; rename it"
            ) from None
        last = f"{self.stem}_{self.through}_{self.seed}_{self.count - 1:03d}"
        problem = name_problem(last)
        if problem:  # found now, not when the file is checked after every route was tried
            raise ConfigError(
                f"--prefix {shown_path(self.stem, 60)}: the scenarios' names "
                f"({shown_path(last, 60)}): {problem}"
            )
        if self.out.suffix != ".toml":
            raise ConfigError(f"--out: expected a .toml file name, got {self.out}")
        for path in (self.out, self.out.with_name(self.out.name + ".tmp")):  # written, replaced
            problem = output_file_problem(path)
            if problem:
                raise ConfigError(f"--out {shown_path(self.out, 100)}: {problem}")

    @property
    def stem(self) -> str:
        """What scenario names (and the family) start with."""
        return self.prefix or re.sub(r"[^A-Za-z0-9_.-]", "_", self.net.name.split(".")[0])


def link_matches(link: Link, through: str) -> bool:
    """Whether passing this junction link counts as passing the named kind of junction."""
    if through == "signals":
        return bool(link.tls_id)
    if through == "stop_signs":
        return link.is_stop_sign
    if through == "turns":
        return link.direction in ("l", "r", "L", "R")
    return True


def _edge_length_m(roadmap: RoadMap, edge: str) -> float:
    return min(roadmap.lanes[lane].length_m for lane in roadmap.edge_lanes[edge])


def _start_pos_m(roadmap: RoadMap, edge: str) -> float:
    return round(min(START_MAX_M, START_FRACTION * _edge_length_m(roadmap, edge)), 1)


def _start_speed_mps(route: EgoRoute) -> float:
    return round(min(START_SPEED_MPS, float(route.lane_speed_mps[0])), 1)


def _duration_s(to_drive_m: float, n_signals: int) -> float:
    """The scenario's duration_s: driving at a modest speed plus a signal cycle per signal."""
    planned = to_drive_m / PLANNED_SPEED_MPS + WAIT_PER_SIGNAL_S * n_signals
    return math.ceil(planned / 10.0) * 10.0


def _traffic_seed(opts: GenerateOptions, i: int) -> int:
    """Route i's traffic seed: distinct per route, within what SUMO takes for any --seed."""
    return (opts.seed * 1000 + i) % (int(SEED.hi) + 1)


def _cut_to_window(
    roadmap: RoadMap, route: EgoRoute, opts: GenerateOptions, rng: random.Random
) -> list[str] | None:
    """A sub-sequence of the route's edges around one matching link, within the length window
    (measured from the ego's start to the route's end), or None."""
    edges = list(route.edges)
    # Where along s each route edge begins (its first lane piece).
    edge_start = {}
    for lane_edge, start in zip(route.lane_edge_ids, route.lane_start_s_m, strict=True):
        edge_start.setdefault(lane_edge, float(start))
    starts = [edge_start[e] for e in edges] + [route.length_m]
    matching = [k for k, (_, link) in enumerate(route.links) if link_matches(link, opts.through)]
    if not matching:
        return None
    k = rng.choice(matching)  # link k joins edges[k] to edges[k + 1]
    first_choices = list(range(0, k + 1))
    rng.shuffle(first_choices)
    for i in first_choices:
        if _edge_length_m(roadmap, edges[i]) < MIN_FIRST_EDGE_M:
            continue
        depart = _start_pos_m(roadmap, edges[i])
        for j in range(len(edges) - 1, k, -1):
            length = starts[j + 1] - starts[i] - depart
            signals = len({link.tls_id for _, link in route.links[i:j] if link.tls_id})
            if _duration_s(length, signals) > MAX_DURATION_S:
                continue  # longer than a scenario may run
            if opts.min_length_m <= length <= opts.max_length_m:
                return edges[i : j + 1]
    return None


def _acceptable(route: EgoRoute) -> bool:
    """No turnaround and no bend a car cannot turn: SUMO's turnarounds are tighter than a car
    turns, and it names some of them left turns (a junction split by an internal junction),
    so the path's own radius over a car length decides as well."""
    if any(link.direction in ("t", "T") for _, link in route.links):
        return False
    car = VehicleParams()
    return route.tightest_radius_m(car.length_m) >= 1.0 / car.max_curvature_1pm


def candidate_routes(
    roadmap: RoadMap, opts: GenerateOptions
) -> Iterator[tuple[list[str], EgoRoute]]:
    """Distinct routes (edge lists, resolved) in an order reproducible from opts.seed."""
    rng = random.Random(opts.seed)
    edges = sorted(
        e
        for e, lanes in roadmap.edge_lanes.items()
        if any(roadmap.lanes[lane].allows_vehicles for lane in lanes)
    )
    seen: set[tuple[str, ...]] = set()
    if len(edges) < 2:
        return
    dry = 0  # tries since the last route found
    for _ in range(TRIES_PER_ROUTE * opts.count):
        if dry == DRY_TRIES:
            return
        dry += 1
        path = roadmap.shortest_edge_path(rng.choice(edges), rng.choice(edges))
        if len(path) < 2:
            continue
        try:
            full = resolve_route(roadmap, edges=path)
        except RouteError:
            continue
        if any(link.direction in ("t", "T") for _, link in full.links):
            continue
        cut = _cut_to_window(roadmap, full, opts, rng)
        if cut is None or tuple(cut) in seen:
            continue
        seen.add(tuple(cut))
        route = resolve_route(roadmap, edges=cut)
        if _acceptable(route):
            dry = 0
            yield cut, route


def net_reference(net: Path, out: Path) -> str:
    """How the scenario file names the network: `sumo://...` inside the SUMO package (works on
    any machine with eclipse-sumo), else relative to the file when it can be, else absolute."""
    net = net.resolve()
    home = sumo_home()
    if net.is_relative_to(home):
        return SUMO_PREFIX + net.relative_to(home).as_posix()
    try:
        return Path(os.path.relpath(net, out.parent.resolve())).as_posix()
    except ValueError:  # another drive (Windows)
        return str(net)


def _toml_str(value: str) -> str:
    """A TOML basic string: quotes, backslashes and control characters (a newline in a file
    name) escaped."""
    escaped = value.replace("\\", "\\\\").replace('"', '\\"')
    return '"' + re.sub(r"[\x00-\x1f\x7f]", lambda m: f"\\u{ord(m.group()):04x}", escaped) + '"'


def _n_signals(route: EgoRoute) -> int:
    return len({link.tls_id for _, link in route.links if link.tls_id})


def _header(opts: GenerateOptions, stem: str) -> list[str]:
    check = "" if opts.expert_check else " --no-expert-check"
    return [
        f"# Generated by: cosim generate {shown_path(opts.net.name)} --count {opts.count} "
        f"--seed {opts.seed}"
        f" --through {opts.through} --min-length-m {opts.min_length_m:g}"
        f" --max-length-m {opts.max_length_m:g} --traffic-period-s {opts.traffic_period_s:g}"
        f"{check}",
        "# Each route: a shortest passenger-car path through the named kind of junction, with",
        "# seeded random background traffic; a clean driver completes it with no violation"
        + (" (SUMO's own driver did)." if opts.expert_check else "."),
        "",
        "[defaults]",
        f"warmup_s = {WARMUP_S:g}",
        f"seed = {opts.seed}",
        'agent = "idm"',
        f'family = "generated_{stem}"',
        "",
    ]


def _scenario_block(
    roadmap: RoadMap,
    edges: list[str],
    route: EgoRoute,
    opts: GenerateOptions,
    name: str,
    i: int,
    net_ref: str,
) -> list[str]:
    depart = _start_pos_m(roadmap, edges[0])
    to_drive = route.length_m - depart
    duration = _duration_s(to_drive, _n_signals(route))
    edge_list = ", ".join(_toml_str(e) for e in edges)
    return [
        "[[scenario]]",
        f'name = "{name}"',
        f"net = {_toml_str(net_ref)}",
        f"# {to_drive:.0f} m, {len(route.links)} junction links, {_n_signals(route)} signals",
        f"duration_s = {duration:g}",
        f"ego = {{ edges = [{edge_list}], depart_pos_m = {depart:g}, "
        f"depart_speed_mps = {_start_speed_mps(route):g} }}",
        f"traffic = {{ random = {{ period_s = {opts.traffic_period_s:g}, "
        f"seed = {_traffic_seed(opts, i)}, end_s = {WARMUP_S + duration + 60:g} }} }}",
        'expect = { outcome = "passes", metrics = { red_light_violations = { max = 0 }, '
        "stop_sign_violations = { max = 0 }, collisions = { max = 0 } } }",
        "",
    ]


def _expert_failure(header: list[str], block: list[str], work_dir: Path) -> str | None:
    """Run the scenario once with SUMO's own driver (in this process); None when it meets the
    expectations, else why not. Routes blocked by SUMO's traffic or signal programs are no
    test of an ego."""
    from cosim.loop.closed_loop import ClosedLoop
    from cosim.metrics.outcome import check_expectations, evaluate
    from cosim.policy.agents import AgentSpec, make_policy

    path = work_dir / "candidate.toml"
    path.write_text("\n".join(header + block))
    variation = load_scenarios(path)[0]
    try:
        episode = ClosedLoop(variation, make_policy(AgentSpec.parse("expert")), work_dir).run()
    except Exception as exc:  # noqa: BLE001 - any failure of the candidate disqualifies it
        return f"error: {type(exc).__name__}: {exc}"
    expect = {"outcome": "passes", "metrics": variation.scenario.expect.metrics}
    failures = check_expectations(evaluate(episode.log), expect)
    return "; ".join(failures) if failures else None


def generate(opts: GenerateOptions) -> tuple[Path, int, int]:
    """Write the scenario file; (its path, number of routes, candidates SUMO's own driver did
    not complete). Raises ConfigError."""
    opts.check()
    try:
        roadmap = RoadMap.load(opts.net)
    except Exception as exc:  # noqa: BLE001 - sumolib raises many kinds for a bad file
        raise ConfigError(f"{opts.net}: not a readable SUMO network ({net_failure(exc)})") from exc
    stem = opts.stem
    header = _header(opts, stem)
    blocks: list[str] = []
    n, tried = 0, 0
    errors: list[str] = []  # candidates whose check raised: a harness fault, shown to the user
    net_ref = net_reference(opts.net, opts.out)
    with tempfile.TemporaryDirectory(prefix="cosim_generate_") as work:
        for edges, route in candidate_routes(roadmap, opts):
            if n == opts.count or tried >= EXPERT_TRIES_PER_ROUTE * opts.count:
                break
            name = f"{stem}_{opts.through}_{opts.seed}_{n:03d}"
            if opts.expert_check:
                tried += 1
                # The check's file lives elsewhere: it names the net by its absolute path.
                probe = _scenario_block(
                    roadmap, edges, route, opts, name, n, str(opts.net.resolve())
                )
                failure = _expert_failure(header, probe, Path(work))
                if failure is not None:
                    if failure.startswith("error:"):
                        errors.append(failure)
                    continue
            blocks += _scenario_block(roadmap, edges, route, opts, name, n, net_ref)
            n += 1
    if n < opts.count:
        why = "try fewer routes, a wider length window or --through any"
        if opts.expert_check and tried > n:
            why = (
                f"SUMO's own driver failed {tried - n} of the {tried} tried: its traffic or "
                f"signal programs block them; {why}, or --no-expert-check"
            )
        if errors:
            why += f"; {len(errors)} of the runs failed, the first with {errors[0]}"
        raise ConfigError(
            f"{opts.net}: found {n} of {opts.count} routes through {opts.through} "
            f"of {opts.min_length_m:g}-{opts.max_length_m:g} m on passenger-car lanes ({why})"
        )
    text = "\n".join(header + blocks)
    tmp = opts.out.with_name(opts.out.name + ".tmp")
    opts.out.parent.mkdir(parents=True, exist_ok=True)
    tmp.write_text(text)
    try:
        load_scenarios(tmp)  # the same checks `cosim run` makes; never leave a bad file
    except ConfigError:
        tmp.unlink()
        raise
    tmp.replace(opts.out)
    return opts.out, n, max(tried - n, 0)


def generate_command(args: argparse.Namespace) -> int:
    net = str(args.net)
    if problem := sumo_path_problem(net):
        raise ConfigError(f"net: {problem}")
    if net.startswith(SUMO_PREFIX):
        net = str(sumo_home() / net[len(SUMO_PREFIX) :])
    opts = GenerateOptions(
        net=Path(net),
        count=args.count,
        seed=args.seed,
        out=args.out,
        through=args.through,
        min_length_m=args.min_length_m,
        max_length_m=args.max_length_m,
        traffic_period_s=args.traffic_period_s,
        prefix=args.prefix,
        expert_check=args.expert_check,
    )
    path, n, dropped = generate(opts)
    note = f" ({dropped} candidates dropped: SUMO's own driver failed them)" if dropped else ""
    shown = f"{shown_path(opts.net.name)} -> {shown_path(path)}"
    print(f"generate: {n} routes through {opts.through} on {shown}{note}")
    return 0
