"""The expert: SUMO's own driver model drives the ego (reference, and source of training data)."""

from __future__ import annotations

from cosim.policy.api import Observation, ScenarioContext, Trajectory


class ExpertAgent:
    name = "expert"
    drives_itself = True

    def reset(self, context: ScenarioContext) -> None:
        return None

    def act(self, observation: Observation) -> Trajectory | None:
        return None  # the runner lets SUMO move the ego
