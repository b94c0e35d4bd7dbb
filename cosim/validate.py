"""Check every variation before anything is simulated: one clear message, nothing half-done."""

from __future__ import annotations

from pathlib import Path

from cosim.actors import actor_id_of
from cosim.agents import AGENTS, AgentSpec
from cosim.replay import ReplayError, lights_path_for, load_replay
from cosim.roadmap import RoadMap
from cosim.route import RouteError
from cosim.runner import route_for
from cosim.scenario import Variation
from cosim.tomlschema import ConfigError


def _net(variation: Variation, source: Path) -> RoadMap:
    path = variation.net_path
    if not path.is_file():
        raise ConfigError(f"{source}: scenario {variation.name!r}: net: file not found: {path}")
    try:
        return RoadMap.load(path)
    except Exception as exc:  # noqa: BLE001 - sumolib raises many kinds for a bad file
        raise ConfigError(
            f"{source}: scenario {variation.name!r}: net: {path} is not a readable SUMO "
            f"network ({type(exc).__name__}: {exc})"
        ) from exc


def validate_variation(variation: Variation, agents: list[AgentSpec], source: Path) -> None:
    where = f"{source}: scenario {variation.name!r}"
    roadmap = _net(variation, source)
    try:
        route = route_for(variation, roadmap)
    except RouteError as exc:
        raise ConfigError(f"{where}: ego: {exc}") from exc
    if variation.scenario.ego.depart_pos_m >= route.length_m:
        raise ConfigError(
            f"{where}: ego.depart_pos_m: {variation.scenario.ego.depart_pos_m} m "
            f"is beyond the route's length ({route.length_m:.1f} m)"
        )
    for f in variation.scenario.traffic.route_files:
        p = variation.resolve(f)
        if not p.is_file():
            raise ConfigError(f"{where}: traffic.route_files: file not found: {p}")
    if variation.scenario.traffic.replay is not None:
        _check_replay(variation, roadmap, where)
    for i, actor in enumerate(variation.scenario.actor):
        for key in ("edge", "from_edge", "to_edge"):
            edge = getattr(actor, key)
            if edge and edge not in roadmap.edge_lanes and edge not in _all_edges(roadmap):
                raise ConfigError(f"{where}: actor[{i}].{key}: unknown edge {edge!r}")
        for edge in actor.edges or ():
            if edge not in roadmap.edge_lanes:
                raise ConfigError(f"{where}: actor[{i}].edges: unknown edge {edge!r}")
    for spec in agents:
        if spec.name not in AGENTS:
            raise ConfigError(
                f"{where}: agent: unknown agent {spec.name!r} "
                f"(expected one of: {', '.join(sorted(AGENTS))})"
            )
        if spec.weights is not None and not variation.resolve(spec.weights).is_file():
            raise ConfigError(
                f"{where}: weights: file not found: {variation.resolve(spec.weights)}"
            )


def _check_replay(variation: Variation, roadmap: RoadMap, where: str) -> None:
    """The log reads (cosim.replay), its lights are the net's, no scripted actor takes a
    logged id."""
    try:
        replay = load_replay(variation.resolve(variation.scenario.traffic.replay))
    except ReplayError as exc:
        raise ConfigError(f"{where}: traffic.replay: {exc}") from exc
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


def _all_edges(roadmap: RoadMap) -> set[str]:
    return {e.getID() for e in roadmap.net.getEdges(withInternal=False)}
