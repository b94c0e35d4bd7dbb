"""The expert's drive-offs at a drawn pace, for its data (agent.gentle_start)."""

from __future__ import annotations

import numpy as np
import pytest

from agent.gentle_start import RAMP_END_MPS, GentleStart, retimed
from cosim.metrics import evaluate
from cosim.policy.agents import AgentSpec, make_policy
from cosim.policy.api import Trajectory
from tests.conftest import RED_THEN_GREEN, run_one

# longer than the other tests' run: the drive-off must reach its end
RED_THEN_GREEN_SEEDED = (
    RED_THEN_GREEN.replace("duration_s = 48.0", "duration_s = 64.0") + "seed = 5\n"
)


def _straight(speeds: list[float], dt_s: float = 0.2) -> Trajectory:
    """A plan along +x from the origin whose waypoints follow the given speeds."""
    v = np.asarray(speeds, dtype=float)
    x = np.cumsum(dt_s * 0.5 * (np.concatenate(([0.0], v[:-1])) + v))
    return Trajectory(np.column_stack([x, np.zeros_like(x)]), np.zeros_like(x), v, dt_s)


def test_retimed_keeps_the_path_and_caps_the_speed_by_the_pace():
    plan = _straight([0.3 * k for k in range(1, 11)])  # 1.5 m/s^2 from rest
    slow = retimed(plan, np.zeros(2), 0.0, accel_mps2=0.5)
    t_s = 0.2 * np.arange(1, 11)
    assert np.allclose(slow.speed_mps, 0.5 * t_s)
    assert np.allclose(slow.xy_m[:, 0], 0.25 * t_s**2)  # x = a t^2 / 2
    assert np.allclose(slow.xy_m[:, 1], 0.0)
    assert np.all(slow.xy_m[:, 0] <= plan.xy_m[:, 0] + 1e-12)


def test_retimed_never_outruns_a_plan_that_brakes():
    plan = _straight([1.0, 1.2, 1.0, 0.6, 0.2, 0.0, 0.0, 0.0, 0.0, 0.0])
    slow = retimed(plan, np.zeros(2), 0.8, accel_mps2=1.0)
    assert np.all(slow.speed_mps <= plan.speed_mps + 1e-12)
    assert np.all(slow.xy_m[:, 0] <= plan.xy_m[:, 0] + 1e-12)
    assert np.all(np.diff(slow.xy_m[:, 0]) >= -1e-12)


def test_a_bad_range_is_refused():
    with pytest.raises(ValueError, match="0 < low <= high"):
        GentleStart(make_policy(AgentSpec("idm")), (1.0, 0.5))


def _drive_off_tick(log, after_s: float) -> int:
    return next(i for i, t in enumerate(log.ticks) if t.time_s > after_s and t.ego.speed_mps > 0.05)


def test_the_drive_off_after_the_green_keeps_the_drawn_pace_then_goes_on(tmp_path):
    plain = run_one(RED_THEN_GREEN_SEEDED, "idm", tmp_path / "plain").log
    gentle_policy = GentleStart(make_policy(AgentSpec("idm")), (0.5, 0.5))
    gentle = run_one(RED_THEN_GREEN_SEEDED, gentle_policy, tmp_path / "gentle").log
    assert len(gentle_policy.accels_mps2) == 1  # one stand on the route: the red
    stood_s = 20.0  # the ego stands at the red from well before the green
    start_plain, start_gentle = _drive_off_tick(plain, stood_s), _drive_off_tick(gentle, stood_s)
    assert start_gentle == start_plain  # the same moment: only the pace differs
    three_s = 15  # ticks
    plain_speed = plain.ticks[start_plain + three_s].ego.speed_mps
    gentle_speed = gentle.ticks[start_gentle + three_s].ego.speed_mps
    assert gentle_speed == pytest.approx(0.5 * 3.0, abs=0.4)  # the tracker follows the pace
    assert plain_speed > gentle_speed + 1.5
    # past the walking pace the planner drives again, and no light is run on the way
    assert gentle.ticks[-1].ego.speed_mps > RAMP_END_MPS + 1.0
    judged = evaluate(gentle).metrics
    assert judged["red_light_violations"] == judged["collisions"] == 0
