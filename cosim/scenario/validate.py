"""Check every variation before anything is simulated: one clear message, nothing half-done.

What the schema (cosim.scenario.tomlschema) cannot know is checked here against the files
themselves: the network (edges, lanes, positions, signals), route files and what SUMO says of
them (cosim.scenario.traffic_checks), agents, their options and weights.
`check_outputs` checks every path a run will write before the first job starts.
"""

from __future__ import annotations

import dataclasses
import errno
import os
import tempfile
from collections.abc import Iterable
from pathlib import Path

from controllers.vehicle import VehicleParams
from cosim.policy.agents import (
    AgentSpec,
    UnknownAgentError,
    check_known,
    declares_options,
    make_policy,
    weights_given_twice,
)
from cosim.policy.agents import options_type as agent_options_type
from cosim.policy.plugins import USER_CODE_ERRORS, raised_at
from cosim.scenario.config import ActorConfig, ExpectConfig
from cosim.scenario.placement import (
    actor_id_of,
    ego_start_off_road_m,
    parked_on_ego_start,
    route_for,
)
from cosim.scenario.tomlschema import (
    FILE_NOT_FOUND,
    ConfigError,
    Where,
    file_problem,
    from_table,
    path_name_problem,
    shown_path,
)
from cosim.scenario.traffic_checks import (
    file_state,
    random_traffic_problem,
    route_file_content_problem,
    route_file_load_problem,
    route_file_problem,
    route_file_timing_problem,
    sumo_load_problem,
    sumo_xml_problem,
    taken_ids,
)
from cosim.scenario.variations import Variation
from cosim.sumo.replay import ReplayError, lights_path_for, load_replay
from cosim.world.netfile import net_failure
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute, RouteError, resolve_route
from cosim.world.state import TICK_S

# Agents already checked in this process (by name, weights and the weight files' state), with
# the problem found or None: each weights file is loaded once however many jobs use it.
_agents_checked: dict[tuple, str | None] = {}
# How far outside the network's bounds a replayed actor may be logged (a car park or a field
# beside the mapped roads); farther, the log is of another network or projection.
REPLAY_MARGIN_M = 10_000.0
# How much of a parked car's box must overlap its lane, at the least (SUMO's own limit is 0).
PARKED_LANE_OVERLAP_M = 0.05


def net_file_problem(path: Path) -> str | None:
    """Why SUMO could not take `path` as its network (before it is parsed), or None."""
    return sumo_xml_problem(path, ("net",), "a SUMO network")


def _net(variation: Variation, source: Path) -> RoadMap:
    path = variation.net_path
    where = f"{source}: scenario {variation.name!r}: net"
    problem = net_file_problem(path)
    if problem:
        raise ConfigError(f"{where}: {problem}")
    try:
        return RoadMap.load(path)
    except Exception as exc:  # noqa: BLE001 - sumolib raises many kinds for a bad file
        raise ConfigError(
            f"{where}: {shown_path(path)} is not a readable SUMO network ({net_failure(exc)})"
        ) from exc


def _actor_problem(actor: ActorConfig, roadmap: RoadMap) -> tuple[str, str] | None:
    """(key, problem) of an actor against the network, or None."""
    all_edges = {e.getID() for e in roadmap.net.getEdges(withInternal=False)}
    for key in ("edge", "from_edge", "to_edge"):
        edge = getattr(actor, key)
        if edge and edge not in roadmap.edge_lanes and edge not in all_edges:
            return key, f"unknown edge {edge!r}"
    for edge in actor.edges or ():
        if edge not in roadmap.edge_lanes:
            return "edges", f"unknown edge {edge!r}"
    if actor.kind == "pedestrian":
        edge, lane_index = actor.from_edge, 0
    else:
        edge, lane_index = actor.edge or actor.edges[0], actor.lane
    lanes = roadmap.edge_lanes.get(edge, ())
    if actor.kind != "pedestrian" and not lane_index < len(lanes):
        return "lane", f"edge {edge!r} has lanes 0..{len(lanes) - 1}, got {lane_index}"
    if not lanes:
        return None  # a pedestrian-only edge: SUMO places the walker
    lane = roadmap.lanes[lanes[lane_index]]
    if actor.kind in ("parked", "slow_vehicle") and not lane.allows_vehicles:
        return "lane", f"lane {lane_index} of edge {edge!r} is not for cars (a sidewalk?)"
    if actor.kind == "slow_vehicle" and actor.speed_mps > lane.speed_limit_mps:
        # SUMO refuses to insert a car faster than its lane allows, mid-run
        return "speed_mps", (
            f"{actor.speed_mps} m/s is above the limit of lane {lane_index} of edge {edge!r} "
            f"({lane.speed_limit_mps:.2f} m/s); a slow_vehicle starts at its speed"
        )
    if actor.kind == "slow_vehicle" and actor.edges:
        try:
            resolve_route(roadmap, edges=list(actor.edges))
        except RouteError as exc:
            return "edges", str(exc)
    if actor.kind == "parked":
        # SUMO keeps a car placed by its pose on its lane only while its box touches the lane;
        # wholly off it, the car leaves the network after the first step (its pose invalid)
        reach_m = 0.5 * (lane.width_m + actor.width_m) - PARKED_LANE_OVERLAP_M
        if abs(actor.lateral_m) > reach_m:
            return "lateral_m", (
                f"{actor.lateral_m} m puts the car wholly off lane {lane_index} of edge "
                f"{edge!r} (|lateral_m| at most {reach_m:.2f} m: half of the lane's width "
                f"{lane.width_m:.2f} m and the car's {actor.width_m:.2f} m, less "
                f"{PARKED_LANE_OVERLAP_M} m): SUMO would take it off the network and it would "
                "vanish from the run"
            )
    # parked and crossing actors are placed on the lane's drawn shape, the others by SUMO
    placed_on_shape = actor.kind in ("parked", "crossing_pedestrian")
    length_m = float(lane.s_m[-1]) if placed_on_shape else lane.length_m
    if actor.pos_m > length_m:
        return "pos_m", f"{actor.pos_m} m is beyond edge {edge!r} ({length_m:.1f} m long)"
    return None


def _check_declared_options(
    options_type: type, options: dict, spec: AgentSpec, source: Path, where: str
) -> None:
    """The scenario's agent_options read into the agent's `options_type`, strictly; a type
    the schema cannot read (not a dataclass, hints that do not resolve, LIMITS that are no
    table, a field of a kind TOML has not) is the policy's fault, named as such."""
    name = getattr(options_type, "__name__", repr(options_type))
    if not dataclasses.is_dataclass(options_type):
        raise ConfigError(
            f"{where}: agent_options: agent {spec.label!r}: its options_type {name} is not a "
            "dataclass (the scenario's agent_options are read into one)"
        )
    text = source.read_text(errors="replace")
    try:
        from_table(options_type, options, Where(source, text, "agent_options"))
    except ConfigError:
        raise
    except KeyboardInterrupt:  # the user's Ctrl-C ends the command
        raise
    except USER_CODE_ERRORS as exc:  # the user's type itself, not the scenario's values
        raise ConfigError(
            f"{where}: agent_options: agent {spec.label!r}: its options_type {name} cannot "
            f"be read ({type(exc).__name__}: {exc})"
        ) from exc


def _check_agent(spec: AgentSpec, variation: Variation, source: Path, where: str) -> None:
    try:
        check_known(spec)
    except UnknownAgentError as exc:
        raise ConfigError(f"{where}: agent: {exc}") from exc
    weights = str(variation.resolve(spec.weights)) if spec.weights is not None else None
    problem = file_problem(Path(weights)) if weights is not None else None
    if problem:
        raise ConfigError(f"{where}: weights: {problem}")
    options = dict(variation.scenario.agent_options)
    options_type = agent_options_type(spec)
    if options_type is not None:
        _check_declared_options(options_type, options, spec, source, where)
    elif (
        options
        and spec.name == AgentSpec.parse(variation.scenario.agent).name
        and not declares_options(spec)
    ):
        raise ConfigError(
            f"{where}: agent_options: unknown key {sorted(options)[0]!r} "
            f"(agent {spec.name!r} takes no options)"
        )
    files = (Path(weights), Path(weights).with_suffix(".json")) if weights else ()
    files += (spec.source_file,) if spec.source_file is not None else ()
    key = (spec.name, weights, *(file_state(f) for f in files))
    if key not in _agents_checked:  # load the weights (tensors only, shapes) once
        try:
            make_policy(AgentSpec(spec.name, weights))
            _agents_checked[key] = None
        except UnknownAgentError as exc:
            _agents_checked[key] = str(exc)
        except KeyboardInterrupt:  # the user's Ctrl-C ends the command
            raise
        except USER_CODE_ERRORS as exc:  # whatever stops the agent from being made
            problem = f"{type(exc).__name__}: {exc}" if not str(exc) else str(exc)
            if spec.is_reference:  # a user's policy: name it, say what it raised and where
                problem = f"{spec.label} failed: {type(exc).__name__}: {exc}{raised_at(exc)}"
            _agents_checked[key] = problem
    problem = _agents_checked[key]
    if problem is not None:
        raise ConfigError(f"{where}: {'weights' if weights else 'agent'}: {problem}")


def _check_replay(variation: Variation, roadmap: RoadMap, where: str) -> None:
    """The log reads (cosim.sumo.replay), its lights are the net's, no scripted actor takes a
    logged id."""
    path = variation.resolve(variation.scenario.traffic.replay)
    problem = file_problem(path)
    if problem and not problem.startswith(FILE_NOT_FOUND):  # that one: load_replay says it
        raise ConfigError(f"{where}: traffic.replay: {problem}")
    try:
        replay = load_replay(path)
    except ReplayError as exc:
        raise ConfigError(f"{where}: traffic.replay: {exc}") from exc
    # The log's first timestep plays one tick after SUMO's start, so its last one plays at
    # span + one tick: before the ego's insertion at warmup_s, it meets none of the log.
    warmup_s = variation.scenario.warmup_s
    if replay.span_s + TICK_S < warmup_s - 1e-6:
        raise ConfigError(
            f"{where}: traffic.replay: {replay.path}: the log ends {replay.span_s:g} s after its "
            f"first timestep, so its traffic is gone by SUMO time {replay.span_s + TICK_S:g} s, "
            f"before the ego starts (warmup_s {warmup_s:g} s): the run would meet none of it; "
            "set warmup_s within the log"
        )
    outside = replay.pose_outside(roadmap.bounds_m, REPLAY_MARGIN_M)
    if outside:  # a log of another network, or coordinates of another projection
        actor_id, time_s, x, y = outside
        xmin, ymin, xmax, ymax = roadmap.bounds_m
        raise ConfigError(
            f"{where}: traffic.replay: {replay.path}: {actor_id!r} at x={x:.6g}, y={y:.6g} "
            f"(log time {time_s:g} s) is more than {REPLAY_MARGIN_M:g} m outside the network "
            f"{variation.net_path} (x {xmin:g}..{xmax:g}, y {ymin:g}..{ymax:g}): a log of "
            "another network?"
        )
    links = {t.getID(): max(t.getLinks(), default=-1) + 1 for t in roadmap.net.getTrafficLights()}
    for tls_id, light in replay.lights.items():
        lengths = {len(s) for s in light.states} - {links.get(tls_id)}
        if tls_id not in links or lengths:
            raise ConfigError(
                f"{where}: traffic.replay: {lights_path_for(replay.path)}: light {tls_id!r} "
                f"is not a light of {variation.net_path} with {links.get(tls_id, 0)} links "
                "(a log of another network?)"
            )
    logged = set(replay.actor_ids)
    for i, actor in enumerate(variation.scenario.actor):
        actor_id = actor_id_of(actor, i)
        if actor_id in logged:
            raise ConfigError(
                f"{where}: actor[{i}]: id {actor_id!r} is also an actor of the replayed log "
                f"{replay.path}: drop the scripted actor (the log holds it) or rename it"
            )


# What a run can be judged for only where its route crosses a signal's or a stop sign's line.
_NEEDS_SIGNAL = ("ran_red_light", "red_light_violations", "amber_entries")
_NEEDS_STOP_SIGN = ("ran_stop_sign", "stop_sign_violations")


def _unreachable_expectation(
    expect: ExpectConfig, route: EgoRoute, depart_pos_m: float
) -> tuple[str, str] | None:
    """(key, why) where every outcome the scenario expects is a red light or stop sign run,
    or it asks for a count of them above 0, on a route that crosses no such line ahead of the
    ego's start: the judge could never find one, and the expectation would fail for nothing."""
    ahead = [link for line_s, link in route.links if line_s > depart_pos_m]
    missing: dict[str, str] = {}  # an outcome or metric that cannot happen -> why
    for names, has, what in (
        (_NEEDS_SIGNAL, any(link.tls_id for link in ahead), "traffic light's"),
        (_NEEDS_STOP_SIGN, any(link.is_stop_sign for link in ahead), "stop sign's"),
    ):
        if not has:
            why = f"the ego's route crosses no {what} stop line after its start"
            missing |= dict.fromkeys(names, why)
    outcomes = expect.outcomes()
    if outcomes and all(o in missing for o in outcomes):
        return "outcome", f"{outcomes[0]!r} can never happen: {missing[outcomes[0]]}"
    for name, bounds in expect.metrics.items():
        low = bounds.get("min", 0)
        if name in missing and low > 0:
            return f"metrics.{name}", f"min {low} can never be met: {missing[name]} (it stays 0)"
    return None


def _check_ego_start_on_road(
    variation: Variation, roadmap: RoadMap, route: EgoRoute, where: str
) -> None:
    """The ego's box at its start on the drivable area: off it, the off-road judge would fail
    the run at its first tick, whatever the policy does (a start at 0 m of a road that begins
    at a dead end, an offset past the road's edge)."""
    from cosim.metrics.offroad import OFF_ROAD_TOLERANCE_M  # the metrics are heavy to import

    off_m = ego_start_off_road_m(variation, roadmap, route, VehicleParams())
    if off_m <= OFF_ROAD_TOLERANCE_M:
        return
    ego = variation.scenario.ego
    key = next(
        (k for k in ("lateral_offset_m", "heading_offset_rad") if getattr(ego, k) != 0.0),
        "depart_pos_m",
    )
    raise ConfigError(
        f"{where}: ego.{key}: the ego's box at its start (depart_pos_m {ego.depart_pos_m} m, "
        f"lateral_offset_m {ego.lateral_offset_m} m, heading_offset_rad "
        f"{ego.heading_offset_rad} rad) reaches {off_m:.2f} m off the drivable area: the run "
        "would open off the road; start the ego further along its route or nearer its lane"
    )


def _signal_ids(roadmap: RoadMap) -> set[str]:
    return {t.getID() for t in roadmap.net.getTrafficLights()}


def _check_nothing_to_change(
    variation: Variation, roadmap: RoadMap, route: EgoRoute, where: str
) -> None:
    """Settings that would change nothing of the run on this net and route, ignored without a
    word: an ablation of stop signs the net has none of, perception of lights it has none
    of, a dilemma switch no light ahead of the ego takes, random switches after the run."""
    scenario = variation.scenario
    net = shown_path(variation.net_path)
    if "stop_signs" in scenario.ablation and not roadmap.stop_sign_junctions:
        raise ConfigError(
            f"{where}: ablation: 'stop_signs': {net} has no stop signs to remove: the run "
            "would be the same as without the ablation; drop it or use a net with stop signs"
        )
    traffic = scenario.traffic
    vehicles = (
        traffic.route_files
        or traffic.random is not None
        or traffic.replay is not None
        or any(a.kind in ("parked", "slow_vehicle") for a in scenario.actor)
    )
    if "vehicles" in scenario.ablation and not vehicles:
        raise ConfigError(
            f"{where}: ablation: 'vehicles': the scenario has no vehicle to remove (no "
            "traffic, no parked or slow_vehicle actor): the run would be the same as without "
            "the ablation; drop it or add the traffic it is to hide"
        )
    signals = _signal_ids(roadmap)
    p = scenario.perception
    for key in ("light_lag_ticks", "light_dropout_prob"):
        if getattr(p, key) > 0 and not signals:
            raise ConfigError(
                f"{where}: perception.{key}: {net} has no traffic lights for the policy to "
                "see late or miss: the setting would change nothing; drop it"
            )
    lights = scenario.lights
    if lights is None or not signals:  # no signals: the lights check says so
        return
    stressed = set(lights.only) or signals
    ahead = [lk.tls_id for s, lk in route.links if lk.tls_id and s > scenario.ego.depart_pos_m]
    if lights.dilemma is not None and not stressed & set(ahead):
        raise ConfigError(
            f"{where}: lights.dilemma: the ego's route crosses no stop line of a stressed "
            "traffic light after its start (lights.only, or every light of the net): the "
            "switch would never happen"
        )
    period = lights.random_switch_period_s
    if period is not None and max(round(period / TICK_S), 1) > round(scenario.duration_s / TICK_S):
        # the lights switch at each whole period after the ego's start (cosim.sumo.lights)
        raise ConfigError(
            f"{where}: lights.random_switch_period_s: {period:g} s is longer than the run "
            f"(duration_s {scenario.duration_s:g}): no light would switch; at most "
            f"{scenario.duration_s:g} s"
        )


def validate_variation(variation: Variation, agents: list[AgentSpec], source: Path) -> None:
    where = f"{source}: scenario {variation.name!r}"
    scenario = variation.scenario
    roadmap = _net(variation, source)
    try:
        route = route_for(variation, roadmap)
    except RouteError as exc:
        raise ConfigError(f"{where}: ego: {exc}") from exc
    ego = scenario.ego
    if ego.depart_pos_m >= route.length_m:
        raise ConfigError(
            f"{where}: ego.depart_pos_m: {ego.depart_pos_m} m "
            f"is beyond the route's length ({route.length_m:.1f} m)"
        )
    problem = _unreachable_expectation(scenario.expect, route, ego.depart_pos_m)
    if problem:
        raise ConfigError(f"{where}: expect.{problem[0]}: {problem[1]}")
    first_lane = roadmap.lanes[route.lane_ids[0]]
    if ego.depart_lane is not None and ego.depart_lane != first_lane.index:
        raise ConfigError(
            f"{where}: ego.depart_lane: the route leaves edge {first_lane.edge_id!r} on lane "
            f"{first_lane.index} (the one leading on to its next edge), got {ego.depart_lane}: "
            f"set it to {first_lane.index} or leave it out"
        )
    route_files = [variation.resolve(f) for f in scenario.traffic.route_files]
    for f in route_files:
        problem = route_file_problem(f)
        if problem:
            raise ConfigError(f"{where}: traffic.route_files: {problem}")
    run_end_s = scenario.warmup_s + scenario.duration_s
    for f in route_files:  # what would stop SUMO in the load below: asked of it only after
        problem = route_file_load_problem(f, run_end_s)
        if problem:
            raise ConfigError(f"{where}: traffic.route_files: {problem}")
    problem = sumo_load_problem(variation.net_path, route_files)
    if problem:
        what = "traffic.route_files" if route_files else "net"
        raise ConfigError(f"{where}: {what}: {problem}")
    random = scenario.traffic.random
    if random is not None and random.begin_s >= run_end_s:  # SUMO would depart none of it
        raise ConfigError(
            f"{where}: traffic.random.begin_s: {random.begin_s:g} s is not before the run's end "
            f"(warmup_s + duration_s = {run_end_s:g} s): no random trip would depart in the run"
        )
    if random is not None:
        problem = random_traffic_problem(variation.net_path, random)
        if problem:
            raise ConfigError(f"{where}: traffic.random: {problem}")
    taken = taken_ids(variation, where)
    for f in route_files:
        try:
            problem = route_file_content_problem(
                f, roadmap, taken, background=scenario.traffic.random is not None
            )
        except ValueError as exc:
            problem = str(exc)
        problem = problem or route_file_timing_problem(f, run_end_s)
        if problem:
            raise ConfigError(f"{where}: traffic.route_files: {problem}")
    if scenario.traffic.replay is not None:
        _check_replay(variation, roadmap, where)
    for i, actor in enumerate(scenario.actor):
        problem = _actor_problem(actor, roadmap)
        if problem:
            raise ConfigError(f"{where}: actor[{i}].{problem[0]}: {problem[1]}")
    _check_ego_start_on_road(variation, roadmap, route, where)
    on_start = parked_on_ego_start(variation, roadmap, route, VehicleParams())
    if on_start is not None:
        actor = scenario.actor[on_start]
        raise ConfigError(
            f"{where}: actor[{on_start}]: the parked car at pos_m {actor.pos_m} m of edge "
            f"{actor.edge or actor.edges[0]!r} overlaps the ego's box at its start "
            f"(ego.depart_pos_m {ego.depart_pos_m} m): the run would open with a collision; "
            "move one of them"
        )
    if scenario.lights is not None:
        signals = _signal_ids(roadmap)
        if not signals:  # the stress would change nothing: the run would test nothing of it
            raise ConfigError(
                f"{where}: lights: {shown_path(variation.net_path)} has no traffic lights "
                "to stress: drop the lights table or use a net with signals"
            )
        for tls in scenario.lights.only:
            if tls not in signals:
                known = ", ".join(sorted(signals)[:10]) or "none"
                raise ConfigError(
                    f"{where}: lights.only: unknown traffic light {tls!r} (the net has: {known})"
                )
    _check_nothing_to_change(variation, roadmap, route, where)
    if weights_given_twice(scenario.agent, scenario.weights):
        raise ConfigError(
            f"{where}: weights: given twice, in agent {scenario.agent!r} and in weights "
            f"{scenario.weights!r}: keep one"
        )
    for spec in agents:
        _check_agent(spec, variation, source, where)


def broken_link_problem(path: Path) -> str | None:
    """Why no folder or file can be made at `path` for a symbolic link on the way to it (a
    loop, or a link to nothing: making a folder does not follow it), or None."""
    for part in (path, *path.parents):
        if os.path.islink(part) and not os.path.exists(part):
            try:
                os.stat(part)
            except OSError as exc:
                if exc.errno == errno.ELOOP:
                    return f"{shown_path(part)}: a loop of symbolic links"
            target = shown_path(os.readlink(part))
            return f"{shown_path(part)}: a symbolic link to nothing (to {target})"
    return None


def _writable_problem(folder: Path) -> str | None:
    """Why files cannot be made in `folder` (made if missing), or None: tried, not guessed
    from permission bits (root, read-only mounts), and nothing is left behind."""
    existing = folder
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        return f"{shown_path(existing)} is a file, not a folder"
    try:
        with tempfile.TemporaryFile(dir=existing):
            pass
    except OSError as exc:
        return f"cannot write in {shown_path(existing)} ({exc.strerror or exc})"
    return None


def same_file(a: Path, b: Path) -> bool:
    """Whether two names are one file (the same path, or one that exists under both names):
    an output named as one of the command's inputs would replace it."""
    try:
        if Path(os.path.abspath(a)) == Path(os.path.abspath(b)):
            return True
        return os.path.exists(a) and os.path.exists(b) and os.path.samefile(a, b)
    except (OSError, ValueError):  # a name the system cannot take: not the same as any
        return False


def output_file_problem(path: Path) -> str | None:
    """Why `path` cannot be written as one file (its folders made as needed), or None; checked
    before the work that makes it, so that a bad name wastes no run and leaves nothing."""
    problem = path_name_problem(path)
    if problem:
        return problem
    path = Path(os.path.abspath(path))
    if path.is_dir():
        return f"{shown_path(path)} is a folder, expected a file name"
    return broken_link_problem(path.parent) or _writable_problem(path.parent)


def _taken_problem(path: Path) -> str | None:
    """Why the file `path` cannot be written because something of the other kind is there: a
    folder where the file goes, a file where one of its folders goes; or None. Found before
    the work, not when the first write fails."""
    if path.is_dir():
        return f"{shown_path(path, 100)} is a folder where a file is written"
    for folder in path.parents:  # the nearest that is there decides: those below it are made
        if os.path.lexists(folder):
            if folder.is_dir():
                return None
            return f"{shown_path(folder, 100)} is a file where a folder of outputs is made"
    return None


def check_outputs(
    out: Path, option: str, paths: Iterable[Path] = (), junit: Path | None = None
) -> None:
    """Refuse, before anything runs, an output folder (`option` names it) that is a file, not
    writable, or holds a comma (SUMO's file lists), and any of `paths` (files to be written in
    it) too long to create or taken by a folder (or a file where their folder goes)."""
    problem = path_name_problem(out)
    if problem:
        raise ConfigError(f"{option}: {problem}")
    out = Path(os.path.abspath(out))  # not resolve(): a symlink loop in it must not raise
    option = f"{option} {shown_path(out, 100)}"
    if out.exists() and not out.is_dir():
        raise ConfigError(f"{option}: is a file, expected a folder")
    if "," in str(out):
        raise ConfigError(f"{option}: SUMO reads file lists split at commas: rename it")
    problem = broken_link_problem(out) or _writable_problem(out)
    if problem:
        raise ConfigError(f"{option}: {problem}")
    for path in paths:
        if path_name_problem(path):
            raise ConfigError(
                f"{option}: the run would write {shown_path(path, 100)}, a path or file name "
                "longer than the file system allows: use shorter names or a shorter folder"
            )
        problem = _taken_problem(Path(os.path.abspath(path)))
        if problem:
            raise ConfigError(f"{option}: {problem}: move it away or choose another folder")
    if junit is not None:
        problem = output_file_problem(junit)
        if problem:
            raise ConfigError(f"--junit {shown_path(junit, 100)}: {problem}")
