"""Lagged examples (agent.lag): analytic paths, no SUMO."""

from __future__ import annotations

import math

import numpy as np
import pytest

from agent.lag import MAX_ACCEL_MPS2, REJOIN_HORIZONS, arc_length_m, catch_up_clock, lag_poses

DT_S = 0.2
HORIZON = 10


def straight(speed_mps: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Poses along +x driven at the given per-tick speeds (x advances by v * dt per tick)."""
    x = np.concatenate([[0.0], np.cumsum(speed_mps[:-1] * DT_S)])
    return np.stack([x, np.zeros_like(x)], axis=1), np.zeros_like(x), speed_mps


def drive_off(stand_ticks: int = 20, accel_mps2: float = 1.5, n: int = 80) -> np.ndarray:
    moving = np.minimum(np.arange(n - stand_ticks) * accel_mps2 * DT_S, 12.0)
    return np.concatenate([np.zeros(stand_ticks), moving])


@pytest.mark.parametrize("lag_ticks", [-5, -1, 3, 5])
def test_the_catch_up_clock_starts_lagged_ends_on_time_and_never_runs_backwards(lag_ticks):
    rejoin = REJOIN_HORIZONS * HORIZON
    clock, rate = catch_up_clock(lag_ticks, rejoin)
    assert clock[-1] == pytest.approx(rejoin) and rate[-1] == pytest.approx(1.0)
    before = np.concatenate([[-lag_ticks], clock])  # tau = 0: the lagged tick
    assert np.all(np.diff(before) > 0)
    assert np.diff(before) == pytest.approx(
        (rate + np.concatenate([[1.0], rate[:-1]])) / 2, abs=0.05
    )


def test_a_lag_behind_at_a_drive_off_places_the_ego_earlier_and_catches_up_on_the_path():
    xy, heading, speed = straight(drive_off())
    current, lag = 30, 4  # 2 s into the drive-off, 0.8 s behind
    out = lag_poses(xy, heading, speed, current, lag, HORIZON, DT_S)
    assert out is not None and out.shift_m > 0
    # now and before: the logged poses of 4 ticks earlier
    assert out.xy_m[: current + 1] == pytest.approx(
        xy[np.clip(np.arange(current + 1) - lag, 0, None)]
    )
    assert out.speed_mps[current] == pytest.approx(speed[current - lag])
    rejoin = current + REJOIN_HORIZONS * HORIZON
    assert len(out.xy_m) == rejoin + 1
    assert out.xy_m[-1] == pytest.approx(xy[rejoin]) and out.speed_mps[-1] == pytest.approx(
        speed[rejoin]
    )
    assert np.all(out.xy_m[:, 1] == 0.0)  # on the expert's own path
    assert np.all(np.diff(out.xy_m[current:, 0]) >= 0)  # never backwards
    ahead = slice(current, current + HORIZON + 1)
    lagged_move = out.xy_m[ahead][-1, 0] - out.xy_m[current, 0]
    expert_move = xy[current - lag + HORIZON, 0] - xy[current - lag, 0]  # from the same state
    assert lagged_move > expert_move  # being behind asks for more in the next 2 s
    accel = np.diff(out.speed_mps[current:]) / DT_S
    assert np.abs(accel).max() <= MAX_ACCEL_MPS2 + 1e-6


def test_a_lead_towards_a_stop_eases_off_and_stops_where_the_expert_stopped():
    v = np.concatenate([np.linspace(8.0, 0.0, 30), np.zeros(40)])  # braking to a stand
    xy, heading, speed = straight(v)
    stop_x = xy[-1, 0]
    current, lead = 18, 3
    out = lag_poses(xy, heading, speed, current, -lead, HORIZON, DT_S)
    assert out is not None and out.shift_m < 0
    assert out.xy_m[current] == pytest.approx(xy[current + lead])
    assert out.xy_m[:, 0].max() <= stop_x + 1e-9  # never past the expert's stop
    assert out.xy_m[-1, 0] == pytest.approx(stop_x)
    # ahead of the expert's timing: each future tick behind where the expert went on from the
    # same pose
    future = np.arange(1, HORIZON + 1)
    same_state = current + lead + future
    moving = speed[same_state] > 0
    assert np.all(out.xy_m[current + future, 0] <= xy[same_state, 0] + 1e-9)
    assert np.all(out.xy_m[current + future, 0][moving] < xy[same_state, 0][moving])


def test_no_lag_where_it_shows_no_shift_asks_too_much_or_runs_past_the_log():
    xy, heading, speed = straight(drive_off())
    assert lag_poses(xy, heading, speed, 10, 3, HORIZON, DT_S) is None  # standing: no shift
    fast = straight(np.full(80, 15.0))
    assert lag_poses(*fast, 40, 5, HORIZON, DT_S) is None  # 15 m/s for 1 s: 15 m, over 2 m
    assert lag_poses(xy, heading, speed, 70, 3, HORIZON, DT_S) is None  # the rejoin: past the end
    assert lag_poses(xy, heading, speed, 30, 0, HORIZON, DT_S) is None
    assert lag_poses(xy, heading, speed, 2, 3, HORIZON, DT_S) is None  # no tick 3 before


def test_on_a_curve_the_future_keeps_to_the_logged_arc_and_its_headings():
    radius = 20.0
    v = drive_off(stand_ticks=5, accel_mps2=1.0)
    s = np.concatenate([[0.0], np.cumsum(v[:-1] * DT_S)])
    angle = s / radius
    xy = np.stack([radius * np.sin(angle), radius * (1 - np.cos(angle))], axis=1)
    heading = angle.copy()
    out = lag_poses(xy, heading, v, 15, 3, HORIZON, DT_S)  # at 2 m/s
    assert out is not None
    r = np.linalg.norm(out.xy_m - np.array([0.0, radius]), axis=1)
    assert r == pytest.approx(radius, abs=0.01)  # chords of a 20 m circle at < 1 m spacing
    tangent = np.arctan2(out.xy_m[:, 0], radius - out.xy_m[:, 1])  # the angle along the arc
    assert out.heading_rad[15:] == pytest.approx(tangent[15:], abs=math.radians(1.0))
    assert arc_length_m(out.xy_m)[-1] == pytest.approx(s[15 + REJOIN_HORIZONS * HORIZON], abs=0.05)


def test_headings_across_the_wrap_at_pi_stay_as_logged_in_minus_pi_to_pi():
    xy, _, speed = straight(drive_off())
    xy = -xy  # westwards
    heading = np.where(np.arange(len(xy)) % 2 == 0, math.pi - 0.01, -math.pi + 0.01)
    out = lag_poses(xy, heading, speed, 30, 4, HORIZON, DT_S)
    assert out is not None
    assert np.all((-math.pi <= out.heading_rad) & (out.heading_rad < math.pi))
    off_west = np.angle(np.exp(1j * (out.heading_rad - math.pi)))
    assert np.abs(off_west).max() <= 0.01 + 1e-9
