"""A learner drives, then the expert takes over: expert data from the states a learned driver
gets itself into.

Why: every stage trained on the expert's own states stands or crawls after a green in closed
loop, from a stand about 1 m short of where the expert stands and a creep from it, states the
expert's episodes barely hold (docs/training_stages.md, "Lagged examples"). An episode whose
first seconds the learned driver drives and whose rest the expert drives from wherever the
learner left the car holds those states, with the expert's answer from the handover on (only
those ticks are examples: agent.dataset.EpisodeStore reads the index line's `handover_tick`).
"""

from __future__ import annotations

from cosim.policy.api import Observation, Policy, ScenarioContext, Trajectory


class Handover:
    """The learner's trajectory for the first handover_tick ticks, the expert's from then on.
    The expert sees every observation, so its waits and timers are those of the car as it was
    driven; the learner is not asked once it has handed over. The tracker's lateral law is the
    expert's, the law the examples are learned for."""

    def __init__(self, learner: Policy, expert: Policy, handover_tick: int) -> None:
        if expert.drives_itself or learner.drives_itself:
            raise ValueError("a handover needs two policies the harness drives")
        self.learner = learner
        self.expert = expert
        self.handover_tick = handover_tick
        self.name = expert.name
        self.drives_itself = False
        self._tick = 0

    @property
    def lateral_law(self) -> str | None:
        return getattr(self.expert, "lateral_law", None)

    def reset(self, context: ScenarioContext) -> None:
        self.learner.reset(context)
        self.expert.reset(context)
        self._tick = 0

    def act(self, observation: Observation) -> Trajectory:
        planned = self.expert.act(observation)
        self._tick += 1
        return self.learner.act(observation) if self._tick <= self.handover_tick else planned
