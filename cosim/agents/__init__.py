"""Reference agents and the name registry for every agent `cosim run` can use.

Learned agents are loaded lazily by name so the harness runs without importing torch.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from cosim.policy import Policy


class UnknownAgentError(ValueError):
    pass


@dataclass(frozen=True)
class AgentSpec:
    """An agent by name, with optional weights: 'chauffeurnet:path/to/weights.pt'."""

    name: str
    weights: str | None = None

    @staticmethod
    def parse(text: str) -> AgentSpec:
        name, _, weights = text.partition(":")
        return AgentSpec(name.strip(), weights.strip() or None)

    @property
    def label(self) -> str:
        return self.name if not self.weights else f"{self.name}:{self.weights}"


def _idm(spec: AgentSpec) -> Policy:
    from cosim.agents.idm import IdmAgent

    return IdmAgent()


def _constant_velocity(spec: AgentSpec) -> Policy:
    from cosim.agents.constant_velocity import ConstantVelocityAgent

    return ConstantVelocityAgent()


def _expert(spec: AgentSpec) -> Policy:
    from cosim.agents.expert import ExpertAgent

    return ExpertAgent()


def _chauffeurnet(spec: AgentSpec) -> Policy:
    from agent.policy import ChauffeurNetPolicy  # torch is imported only here

    return ChauffeurNetPolicy.from_weights(spec.weights)


AGENTS: dict[str, Callable[[AgentSpec], Policy]] = {
    "idm": _idm,
    "constant-velocity": _constant_velocity,
    "expert": _expert,
    "chauffeurnet": _chauffeurnet,
}


def _chauffeurnet_options() -> type:
    from agent.policy import PolicyOptions  # torch is imported only here

    return PolicyOptions


# The dataclass of each agent's `agent_options` (checked before anything runs, strictly, like
# any scenario table); an agent not named here takes no options.
OPTIONS: dict[str, Callable[[], type]] = {"chauffeurnet": _chauffeurnet_options}


def make_policy(spec: AgentSpec) -> Policy:
    factory = AGENTS.get(spec.name)
    if factory is None:
        raise UnknownAgentError(
            f"unknown agent {spec.name!r} (expected one of: {', '.join(sorted(AGENTS))})"
        )
    return factory(spec)
