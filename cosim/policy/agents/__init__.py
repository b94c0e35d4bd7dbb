"""The agents `cosim run` can drive, and how a name or reference becomes a policy.

An agent is one of:
- a built-in reference agent: `idm`, `constant-velocity`, `expert`;
- a name registered by an installed package through the `cosim.agents` entry-point group, with
  optional weights: `chauffeurnet:path/to/weights.pt` (the learned agent registers itself so);
- a reference to a user's policy: `path/to/file.py:ATTR` or `package.module:ATTR`
  (cosim.policy.plugins), with weights (`REF:WEIGHTS`, or the scenario's `weights`) only when
  ATTR is a `cosim.AgentFactory`: a class or plain factory refuses them.

Agents are made lazily, so the harness runs without importing torch.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from cosim.policy.api import Policy
from cosim.policy.plugins import (
    AgentFactory,
    PluginError,
    absolute_path,
    as_factory,
    checked_policy,
    entry_points,
    is_reference,
    kept_process,
    load_entry_point,
    load_reference,
    resolve_reference,
)

if TYPE_CHECKING:
    from cosim.scenario.variations import Variation


class UnknownAgentError(ValueError):
    pass


def _idm() -> Policy:
    from cosim.policy.agents.idm import IdmAgent

    return IdmAgent()


def _constant_velocity() -> Policy:
    from cosim.policy.agents.constant_velocity import ConstantVelocityAgent

    return ConstantVelocityAgent()


def _expert() -> Policy:
    from cosim.policy.agents.expert import ExpertAgent

    return ExpertAgent()


def _without_weights(make: Callable[[], Policy]) -> AgentFactory:
    """A reference agent's factory: it has no weights, and weights given to it (`idm:W.pt`, a
    scenario's `weights`) are refused rather than dropped, as a user's class refuses them."""

    def make_checked(weights: str | None) -> Policy:
        if weights is not None:
            raise PluginError(
                f"takes no weights (a reference agent; got weights {weights}): drop them, or "
                "name a learned agent (chauffeurnet:WEIGHTS)"
            )
        return make()

    return AgentFactory(make_checked)


# The reference agents shipped with the harness; packages add theirs through entry points.
AGENTS: dict[str, AgentFactory] = {
    "idm": _without_weights(_idm),
    "constant-velocity": _without_weights(_constant_velocity),
    "expert": _without_weights(_expert),
}


def registered_names() -> list[str]:
    """Every name an agent can be given: the built-in ones and the entry points'."""
    return sorted({*AGENTS, *entry_points()})


def _expected() -> str:
    return (
        f"expected one of: {', '.join(registered_names())}, "
        "or a reference path/to/file.py:ATTR or package.module:ATTR"
    )


@dataclass(frozen=True)
class AgentSpec:
    """An agent by name, with optional weights ('chauffeurnet:path/to/weights.pt'), or by
    reference ('path/to/file.py:ATTR', 'package.module:ATTR'; then name is the reference, and
    'REF:WEIGHTS' gives it weights)."""

    name: str
    weights: str | None = None

    @staticmethod
    def parse(text: str) -> AgentSpec:
        text = text.strip()
        name, _, weights = text.partition(":")
        name = name.strip()
        registered = name in AGENTS or name in entry_points()
        if not registered and is_reference(text):
            return AgentSpec(text)
        reference, _, ref_weights = text.rpartition(":")
        if not registered and is_reference(reference) and ref_weights.strip():
            return AgentSpec(reference, ref_weights.strip())
        return AgentSpec(name, weights.strip() or None)

    @property
    def is_reference(self) -> bool:
        return self.name not in AGENTS and is_reference(self.name)

    @property
    def label(self) -> str:
        return self.name if not self.weights else f"{self.name}:{self.weights}"

    def resolved(self, base_dir: Path) -> AgentSpec:
        """Files (a reference's, the weights) made absolute against base_dir."""
        name = resolve_reference(self.name, base_dir) if self.is_reference else self.name
        weights = self.weights
        if weights is not None:
            weights = str(absolute_path(base_dir / Path(weights).expanduser()))
        return AgentSpec(name, weights)

    @property
    def source_file(self) -> Path | None:
        """The file a `path/to/file.py:ATTR` reference loads (its state is part of a job)."""
        target = self.name.rpartition(":")[0]
        return Path(target) if self.is_reference and target.endswith(".py") else None


def scenario_agent(variation: Variation) -> AgentSpec:
    """The agent a variation names (`agent`, `weights`, or `agent = "NAME:WEIGHTS"` as on the
    command line), its files relative to the scenario file as its other paths are."""
    scenario = variation.scenario
    spec = AgentSpec.parse(scenario.agent)
    named = scenario.weights or spec.weights
    weights = str(variation.resolve(named)) if named else None
    if spec.is_reference:  # its weights go to its factory, which refuses them if it takes none
        return AgentSpec(spec.resolved(variation.base_dir).name, weights)
    return AgentSpec(spec.name, weights)


def weights_given_twice(agent: str, weights: str | None) -> bool:
    """A scenario's `agent = "NAME:WEIGHTS"` and its `weights` key both name weights."""
    return bool(weights) and AgentSpec.parse(agent).weights is not None


def factory_for(spec: AgentSpec) -> AgentFactory:
    """The factory of a spec; UnknownAgentError (a one-line reason) if there is none."""
    try:
        if spec.name in AGENTS:
            return AGENTS[spec.name]
        if spec.name in entry_points():
            return load_entry_point(spec.name)
        if spec.is_reference:
            return as_factory(load_reference(spec.name))
    except PluginError as exc:
        raise UnknownAgentError(f"agent {spec.name!r}: {exc}") from exc
    if spec.name.endswith(".py"):  # a file with no ATTR, or one that is no Python name
        raise UnknownAgentError(
            f"agent {spec.name!r}: a policy file is named FILE.py:ATTR, ATTR the name of a "
            "class or factory the file defines (letters, digits and _, not first a digit)"
        )
    raise UnknownAgentError(f"unknown agent {spec.name!r} ({_expected()})")


def check_known(spec: AgentSpec) -> None:
    """Raise UnknownAgentError unless the spec names an agent (a reference is imported)."""
    factory_for(spec)


def options_type(spec: AgentSpec) -> type | None:
    """The dataclass the agent's `agent_options` must fit; None: it declares none."""
    factory = factory_for(spec)
    return factory.options() if factory.options is not None else None


def declares_options(spec: AgentSpec) -> bool:
    """Whether the agent takes options: a declared type, or a user's own policy (whose options
    are passed to it unchecked when it declares no `options_type`)."""
    return factory_for(spec).options is not None or spec.is_reference


def make_policy(spec: AgentSpec) -> Policy:
    factory = factory_for(spec)
    try:
        with kept_process():  # the user's constructor runs in the harness's process
            policy = factory.make(spec.weights)
    except PluginError as exc:
        raise UnknownAgentError(f"agent {spec.name!r}: {exc}") from exc
    if spec.name in AGENTS:
        return policy
    try:
        return checked_policy(policy, spec.label)
    except PluginError as exc:
        raise UnknownAgentError(str(exc)) from exc
