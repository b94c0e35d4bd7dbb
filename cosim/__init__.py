"""cosim: closed-loop SUMO co-simulation harness for learned driving policies.

The public API for users' own policies (stable; loaded on first use, so `import cosim` stays
light):

    from cosim import Policy, Observation, Trajectory, ScenarioContext

a policy's inputs and output (cosim.policy.api); what it reads of the world, the map and its
route: EgoState, Snapshot, Actors, ActorKind, LightStates and TICK_S (cosim.world.state), RoadMap,
Lane, Link (cosim.world.roadmap), EgoRoute (cosim.world.route); AgentFactory for a package that
registers a name with weights (cosim.policy.plugins); Simulation, for driving the world without
the closed loop (cosim.loop.simulation).
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

_PUBLIC = {
    "Policy": "cosim.policy.api",
    "Observation": "cosim.policy.api",
    "Trajectory": "cosim.policy.api",
    "ScenarioContext": "cosim.policy.api",
    "TICK_S": "cosim.world.state",
    "EgoState": "cosim.world.state",
    "Snapshot": "cosim.world.state",
    "Actors": "cosim.world.state",
    "ActorKind": "cosim.world.state",
    "LightStates": "cosim.world.state",
    "RoadMap": "cosim.world.roadmap",
    "Lane": "cosim.world.roadmap",
    "Link": "cosim.world.roadmap",
    "EgoRoute": "cosim.world.route",
    "AgentFactory": "cosim.policy.plugins",
    "Simulation": "cosim.loop.simulation",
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
    from cosim.loop.simulation import Simulation
    from cosim.policy.api import Observation, Policy, ScenarioContext, Trajectory
    from cosim.policy.plugins import AgentFactory
    from cosim.world.roadmap import Lane, Link, RoadMap
    from cosim.world.route import EgoRoute
    from cosim.world.state import TICK_S, ActorKind, Actors, EgoState, LightStates, Snapshot


def __getattr__(name: str) -> Any:
    module = _PUBLIC.get(name)
    if module is None:
        raise AttributeError(f"module 'cosim' has no attribute {name!r}")
    value = getattr(import_module(module), name)
    globals()[name] = value  # once loaded, a plain attribute
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_PUBLIC])
