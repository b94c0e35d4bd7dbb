"""The learned agent's entry in cosim's agent registry: `chauffeurnet[:WEIGHTS]`.

Declared in pyproject.toml under [project.entry-points."cosim.agents"]; torch is imported only
when the policy is made or its options are checked.
"""

from __future__ import annotations

from cosim.policy.api import Policy
from cosim.policy.plugins import AgentFactory


def _make(weights: str | None) -> Policy:
    from agent.policy import ChauffeurNetPolicy

    return ChauffeurNetPolicy.from_weights(weights)  # None: the shipped default weights


def _options() -> type:
    from agent.policy import PolicyOptions

    return PolicyOptions


CHAUFFEURNET = AgentFactory(make=_make, options=_options)
