"""The safety driver's intervention of agent.handover: the expert takes the wheel early once
the learner's plan and its own have parted by more than the gap for a second, and only then."""

from types import SimpleNamespace

import numpy as np
import pytest

from agent.handover import INTERVENE_AFTER_TICKS, Handover, plan_gap_m, planned_move_m
from cosim.policy.api import Trajectory
from cosim.world.state import EgoState

AT_ORIGIN = SimpleNamespace(ego=EgoState(np.zeros(2), 0.0, 0.0))  # all the rule reads of a tick


def _straight(speed_mps: float, n: int = 10, dt_s: float = 0.2) -> Trajectory:
    t_s = dt_s * np.arange(1, n + 1)
    xy_m = np.stack([speed_mps * t_s, np.zeros(n)], axis=1)
    return Trajectory(xy_m, np.zeros(n), np.full(n, speed_mps), dt_s)


class _Scripted:
    """A policy that plans straight ahead at the speed of its script's next entry."""

    drives_itself = False

    def __init__(self, name: str, speeds_mps: list[float]) -> None:
        self.name, self.speeds_mps, self.asked = name, speeds_mps, 0

    def reset(self, context) -> None:
        self.asked = 0

    def act(self, observation) -> Trajectory:
        self.asked += 1
        return _straight(self.speeds_mps[self.asked - 1])


def test_the_gap_is_measured_at_the_end_both_plans_cover():
    # 2 s at 3 m/s against 2 s standing: 6 m apart at 2 s
    assert plan_gap_m(_straight(3.0), _straight(0.0)) == pytest.approx(6.0)
    # a 1 s plan against a 2 s one: compared at 1 s, 3 m against 5 m
    assert plan_gap_m(_straight(3.0, n=5), _straight(5.0)) == pytest.approx(2.0)
    # a plan of 0.1 s steps against one of 0.2 s steps, both over 2 s
    fine = _straight(4.0, n=20, dt_s=0.1)
    assert plan_gap_m(fine, _straight(4.0)) == pytest.approx(0.0)


def _drive(
    learner_mps: list[float],
    expert_mps: list[float],
    gap_m: float | None,
    drawn: int,
    share: float = 0.0,
):
    learner, expert = _Scripted("learner", learner_mps), _Scripted("idm", expert_mps)
    handover = Handover(learner, expert, drawn, gap_m, share)
    handover.reset(None)
    speeds = [float(handover.act(AT_ORIGIN).speed_mps[0]) for _ in learner_mps]
    return handover, learner, speeds


def test_the_expert_takes_over_after_a_second_of_parted_plans():
    # the learner stands (0 m/s) while the expert would go at 2 m/s: 4 m apart at 2 s
    n = 20
    handover, learner, speeds = _drive([0.0] * n, [2.0] * n, gap_m=2.0, drawn=15)
    first = INTERVENE_AFTER_TICKS - 1  # the fifth tick with the plans apart
    assert handover.intervened and handover.handover_tick == first
    assert speeds[:first] == [0.0] * first and speeds[first:] == [2.0] * (n - first)
    assert learner.asked == first + 1  # not asked once the expert drives


def test_plans_that_part_for_less_than_a_second_leave_the_learner_at_the_wheel():
    # apart for 4 ticks, together for one, apart for 4 again, then together
    apart = [0.0] * (INTERVENE_AFTER_TICKS - 1)
    learner_mps = apart + [2.0] + apart + [2.0] * 6
    handover, _, speeds = _drive(learner_mps, [2.0] * len(learner_mps), gap_m=2.0, drawn=12)
    assert not handover.intervened and handover.handover_tick == 12
    assert speeds[:12] == learner_mps[:12] and speeds[12:] == [2.0] * (len(learner_mps) - 12)


def test_within_the_gap_or_without_one_the_drawn_handover_stands():
    n = 20
    for gap_m in (5.0, None):  # the plans 4 m apart at 2 s throughout
        handover, learner, _ = _drive([0.0] * n, [2.0] * n, gap_m=gap_m, drawn=12)
        assert not handover.intervened and handover.handover_tick == 12
        assert learner.asked == 12
    with pytest.raises(ValueError, match="positive"):
        Handover(_Scripted("a", []), _Scripted("b", []), 3, 0.0)
    with pytest.raises(ValueError, match="negative"):
        Handover(_Scripted("a", []), _Scripted("b", []), 3, 1.0, -0.5)


def test_with_a_share_a_pace_off_at_speed_is_no_intervention_and_a_stand_is():
    n = 20
    # 9 m/s against the expert's 10: 2 m apart at 2 s, a tenth of the expert's 20 m move
    assert planned_move_m(_straight(10.0), _straight(9.0), np.zeros(2)) == pytest.approx(20.0)
    gap_alone, _, _ = _drive([9.0] * n, [10.0] * n, gap_m=1.5, drawn=15)
    assert gap_alone.intervened
    with_share, _, _ = _drive([9.0] * n, [10.0] * n, gap_m=1.5, drawn=15, share=0.5)
    assert not with_share.intervened and with_share.handover_tick == 15
    # standing where the expert would go at 2 m/s: 4 m apart, all of the expert's 4 m move
    stand, _, _ = _drive([0.0] * n, [2.0] * n, gap_m=1.5, drawn=15, share=0.5)
    assert stand.intervened and stand.handover_tick == INTERVENE_AFTER_TICKS - 1
