"""cosim: closed-loop SUMO co-simulation harness for learned driving policies.

The public API for users' own policies (stable; loaded on first use, so `import cosim` stays
light):

    from cosim import Policy, Observation, Trajectory, ScenarioContext

a policy's inputs and output (cosim.policy); what it reads of the world, the map and its route:
EgoState, Snapshot, Actors, ActorKind, LightStates (cosim.world), RoadMap, Lane, Link
(cosim.roadmap), EgoRoute (cosim.route), and TICK_S; AgentFactory for a package that registers a
name with weights (cosim.plugins); Simulation, for driving the world without the closed loop
(cosim.simulation).
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

_PUBLIC = {
    "Policy": "cosim.policy",
    "Observation": "cosim.policy",
    "Trajectory": "cosim.policy",
    "ScenarioContext": "cosim.policy",
    "TICK_S": "cosim.policy",
    "EgoState": "cosim.world",
    "Snapshot": "cosim.world",
    "Actors": "cosim.world",
    "ActorKind": "cosim.world",
    "LightStates": "cosim.world",
    "RoadMap": "cosim.roadmap",
    "Lane": "cosim.roadmap",
    "Link": "cosim.roadmap",
    "EgoRoute": "cosim.route",
    "AgentFactory": "cosim.plugins",
    "Simulation": "cosim.simulation",
}

__all__ = [
    "TICK_S",
    "ActorKind",
    "Actors",
    "AgentFactory",
    "EgoRoute",
    "EgoState",
    "Lane",
    "LightStates",
    "Link",
    "Observation",
    "Policy",
    "RoadMap",
    "ScenarioContext",
    "Simulation",
    "Snapshot",
    "Trajectory",
    "__version__",
]

if TYPE_CHECKING:
    from cosim.plugins import AgentFactory
    from cosim.policy import TICK_S, Observation, Policy, ScenarioContext, Trajectory
    from cosim.roadmap import Lane, Link, RoadMap
    from cosim.route import EgoRoute
    from cosim.simulation import Simulation
    from cosim.world import ActorKind, Actors, EgoState, LightStates, Snapshot


def __getattr__(name: str) -> Any:
    module = _PUBLIC.get(name)
    if module is None:
        raise AttributeError(f"module 'cosim' has no attribute {name!r}")
    value = getattr(import_module(module), name)
    globals()[name] = value  # once loaded, a plain attribute
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_PUBLIC])
