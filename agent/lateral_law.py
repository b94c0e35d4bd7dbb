"""A planner driven with a named lateral law, for the expert's data (`cosim datagen --lateral-law`).

The harness tracks a policy's waypoints with the law the policy names (`lateral_law`, read after
each reset), else the tracker's default, the preview law. The reference planners name none, so
their episodes are driven with the default. A learned driver imitates the motion in its data,
law included (`docs/controllers.md`, "Which law drives a policy"): to make data for a driver
that is to be driven with the other law, the expert is driven with it too.
"""

from __future__ import annotations

from controllers.tracker import lateral_weights
from cosim.policy.api import Observation, Policy, ScenarioContext, Trajectory


class DrivenWithLaw:
    """Wraps a planner the harness drives: the same plans, tracked with `law`."""

    def __init__(self, planner: Policy, law: str) -> None:
        if planner.drives_itself:
            raise ValueError("a lateral law needs a planner the harness drives, not SUMO's")
        lateral_weights(law)  # an unknown law: ValueError naming the known ones
        self.planner = planner
        self.name = planner.name
        self.drives_itself = False
        self.lateral_law = law

    def reset(self, context: ScenarioContext) -> None:
        self.planner.reset(context)

    def act(self, observation: Observation) -> Trajectory | None:
        return self.planner.act(observation)
