"""A learner drives, then the expert takes over: expert data from the states a learned driver
gets itself into.

Why: every stage trained on the expert's own states stands or crawls after a green in closed
loop, from a stand about 1 m short of where the expert stands and a creep from it, states the
expert's episodes barely hold (docs/training_stages.md, "Lagged examples"). An episode whose
first seconds the learned driver drives and whose rest the expert drives from wherever the
learner left the car holds those states, with the expert's answer from the handover on (only
those ticks are examples: agent.dataset.EpisodeStore reads the index line's `handover_tick`).

The handover comes at a drawn tick or, with an intervention gap, earlier: once the learner's
plan and the expert's have parted by more than the gap for a second, as a safety driver takes
the wheel; with a share too, only where the gap is also more than that share of the expert's
own planned move (a pace 1 m/s off at 10 m/s is not a stand under a green). Why: the states
where the learner starts to go wrong (a stand under a green, a car kept at speed towards a red,
a parked car held in the lane) are the ones its examples lack, and a drawn handover lands on
them by chance only.
"""

from __future__ import annotations

import numpy as np

from cosim.policy.api import Observation, Policy, ScenarioContext, Trajectory

INTERVENE_AFTER_TICKS = 5  # 1 s of parted plans: a safety driver's reaction, not noise


def _ends(a: Trajectory, b: Trajectory) -> tuple[int, int]:
    """Each plan's waypoint at the later end of the horizon both cover."""
    horizon_s = min(len(a) * a.dt_s, len(b) * b.dt_s)
    return max(0, int(round(horizon_s / a.dt_s)) - 1), max(0, int(round(horizon_s / b.dt_s)) - 1)


def plan_gap_m(a: Trajectory, b: Trajectory) -> float:
    """How far apart two plans put the car at the later end of the horizon both cover."""
    ia, ib = _ends(a, b)
    return float(np.linalg.norm(a.xy_m[ia] - b.xy_m[ib]))


def planned_move_m(plan: Trajectory, other: Trajectory, start_xy_m: np.ndarray) -> float:
    """How far `plan` moves the car from start_xy_m over the horizon both plans cover."""
    i, _ = _ends(plan, other)
    return float(np.linalg.norm(plan.xy_m[i] - start_xy_m))


class Handover:
    """The learner's trajectory until the handover, the expert's from then on.
    The expert sees every observation, so its waits and timers are those of the car as it was
    driven; the learner is not asked once it has handed over. The tracker's lateral law is the
    expert's, the law the examples are learned for. `handover_tick` is, after the episode, the
    first tick the expert drove (0-based, as the log's ticks)."""

    def __init__(
        self,
        learner: Policy,
        expert: Policy,
        handover_tick: int,
        intervene_gap_m: float | None = None,
        intervene_share: float = 0.0,
    ) -> None:
        if expert.drives_itself or learner.drives_itself:
            raise ValueError("a handover needs two policies the harness drives")
        if intervene_gap_m is not None and intervene_gap_m <= 0.0:
            raise ValueError("the intervention gap must be positive metres")
        if intervene_share < 0.0:
            raise ValueError("the intervention share must not be negative")
        self.learner = learner
        self.expert = expert
        self.drawn_tick = handover_tick
        self.intervene_gap_m = intervene_gap_m
        self.intervene_share = intervene_share
        self.name = expert.name
        self.drives_itself = False
        self._reset_counters()

    def _reset_counters(self) -> None:
        self._tick = 0
        self._parted_ticks = 0
        self.handover_tick = self.drawn_tick
        self.intervened = False

    @property
    def lateral_law(self) -> str | None:
        return getattr(self.expert, "lateral_law", None)

    def reset(self, context: ScenarioContext) -> None:
        self.learner.reset(context)
        self.expert.reset(context)
        self._reset_counters()

    def act(self, observation: Observation) -> Trajectory:
        planned = self.expert.act(observation)
        tick = self._tick
        self._tick += 1
        if tick >= self.handover_tick:
            return planned
        learned = self.learner.act(observation)
        if self.intervene_gap_m is not None:
            gap_m = plan_gap_m(learned, planned)
            move_m = planned_move_m(planned, learned, observation.ego.xy_m)
            parted = gap_m > max(self.intervene_gap_m, self.intervene_share * move_m)
            self._parted_ticks = self._parted_ticks + 1 if parted else 0
            if self._parted_ticks >= INTERVENE_AFTER_TICKS:
                self.handover_tick, self.intervened = tick, True
                return planned
        return learned
