"""The expert's drive-off delay for its data (agent.reaction), on a real SUMO run."""

from __future__ import annotations

import numpy as np

from agent.dataset import expert_moves_with_sumo
from agent.reaction import ReactionDelay
from cosim.policy.agents import AgentSpec, make_policy
from tests.conftest import RED_THEN_GREEN, run_one

RED_THEN_GREEN_SEEDED = RED_THEN_GREEN + "seed = 5\n"  # the delays are drawn from the seed


def _drives_off_s(log, after_s: float) -> float:
    """The first time after after_s that the ego is faster than 0.5 m/s."""
    return next(t.time_s for t in log.ticks if t.time_s > after_s and t.ego.speed_mps > 0.5)


def test_the_delay_holds_the_stand_for_the_drawn_time_then_drives_off(tmp_path):
    plain = run_one(RED_THEN_GREEN_SEEDED, "idm", tmp_path / "plain").log
    delayed_policy = ReactionDelay(make_policy(AgentSpec("idm")), max_reaction_s=1.2)
    delayed = run_one(RED_THEN_GREEN_SEEDED, delayed_policy, tmp_path / "delayed").log
    again = run_one(
        RED_THEN_GREEN_SEEDED, ReactionDelay(make_policy(AgentSpec("idm")), 1.2), tmp_path / "again"
    ).log
    # One stand on this route (the red): one delay, drawn when the planner drives off.
    ((decided_s, delay_s),) = delayed_policy.delays_s.items()
    assert 0.0 <= delay_s <= 1.2
    stood_s = 20.0  # the ego stands at the red from well before the green
    ticks_later = round((_drives_off_s(delayed, stood_s) - _drives_off_s(plain, stood_s)) / 0.2)
    assert ticks_later == int(np.ceil(delay_s / 0.2 - 1e-9))
    assert decided_s < _drives_off_s(delayed, stood_s)
    # seeded by the scenario: the same run twice gives the same poses
    assert np.allclose(
        [t.ego.xy_m for t in delayed.ticks], [t.ego.xy_m for t in again.ticks], atol=1e-9
    )


def test_only_sumos_own_driver_gets_the_next_ticks_signals():
    assert expert_moves_with_sumo({"expert": "expert"})
    assert expert_moves_with_sumo({})  # index lines from before the expert was recorded
    assert not expert_moves_with_sumo({"expert": "idm"})
