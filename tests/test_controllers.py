"""Kinematic bicycle model and trajectory tracker: analytic and closed-loop behaviour."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from controllers import preview_lqr, reactive_lqr
from controllers.bicycle import command_for, curvature_1pm, step, yaw_rate_radps
from controllers.figures import corner_offset_m
from controllers.gain_schedule import cached_schedule
from controllers.tracker import LATERAL_LAWS, TrajectoryTracker
from controllers.vehicle import Command, VehicleParams, VehicleState
from cosim.world.state import TICK_S

P = VehicleParams()
K = 10  # waypoints per trajectory, as the policies emit

Reference = Callable[[VehicleState, float], tuple[np.ndarray, np.ndarray, np.ndarray]]


def line_reference(state: VehicleState, t_s: float, speed_mps: float = 10.0):
    """Waypoints on y = 0 ahead of the ego's projection, spaced for speed_mps."""
    x = state.x_m + speed_mps * TICK_S * np.arange(1, K + 1)
    return np.stack([x, np.zeros(K)], axis=1), np.zeros(K), np.full(K, speed_mps)


def circle_reference(state: VehicleState, speed_mps: float, radius_m: float, ccw: bool):
    """Waypoints on a circle about the origin, starting at the ego's angular position."""
    sign = 1.0 if ccw else -1.0
    phi = (
        math.atan2(state.y_m, state.x_m)
        + sign * speed_mps * TICK_S * np.arange(1, K + 1) / radius_m
    )
    xy = radius_m * np.stack([np.cos(phi), np.sin(phi)], axis=1)
    return xy, phi + sign * math.pi / 2, np.full(K, speed_mps)


def closed_loop(state: VehicleState, reference: Reference, duration_s: float, law: str = "preview"):
    """Run tracker (lateral law `law`) + model for duration_s; the states after each tick."""
    tracker = TrajectoryTracker.for_law(P, TICK_S, law)
    states = []
    for i in range(round(duration_s / TICK_S)):
        xy, heading, speed = reference(state, i * TICK_S)
        state = step(state, tracker.command(state, xy, heading, speed, TICK_S), P, TICK_S)
        states.append(state)
    return states


def run_commands(state: VehicleState, command: Command, n: int, dt_s: float = TICK_S, **kw):
    for _ in range(n):
        state = step(state, command, P, dt_s, **kw)
    return state


# ---------------------------------------------------------------- bicycle model


def test_straight_line_20mps_for_2s_moves_40m():
    end = run_commands(VehicleState(0.0, 0.0, 0.0, 20.0), Command(0.0, 0.0), 10)
    assert end.x_m == pytest.approx(40.0, abs=1e-6)
    assert end.y_m == pytest.approx(0.0, abs=1e-9)
    assert end.speed_mps == 20.0


def test_straight_line_along_any_heading():
    end = run_commands(VehicleState(1.0, 2.0, 2.5, 10.0), Command(0.0, 0.0), 10)
    assert end.x_m - 1.0 == pytest.approx(20.0 * math.cos(2.5), abs=1e-9)
    assert end.y_m - 2.0 == pytest.approx(20.0 * math.sin(2.5), abs=1e-9)


@pytest.mark.parametrize("steer_rad", [0.05, 0.3, -0.3, 0.6])
def test_constant_steer_centre_traces_circle_of_derived_radius(steer_rad: float):
    lr, wheelbase = P.rear_axle_to_center_m, P.wheelbase_m
    rear_radius_m = wheelbase / abs(math.tan(steer_rad))
    centre_radius_m = math.hypot(lr, rear_radius_m)
    beta = math.atan(lr / wheelbase * math.tan(steer_rad))
    state = VehicleState(0.0, 0.0, 0.3, 5.0, steer_rad)
    # The turning centre lies at the centre radius, perpendicular to the velocity (psi + beta).
    side = math.copysign(1.0, steer_rad)
    course = state.heading_rad + beta
    cx = centre_radius_m * math.cos(course + side * math.pi / 2)
    cy = centre_radius_m * math.sin(course + side * math.pi / 2)
    lap_s = 2 * math.pi * centre_radius_m / state.speed_mps
    n = math.ceil(lap_s / TICK_S)
    for _ in range(n):
        state = step(state, Command(0.0, steer_rad), P, TICK_S)
        assert math.hypot(state.x_m - cx, state.y_m - cy) == pytest.approx(
            centre_radius_m, abs=1e-9
        )
        rear_x = state.x_m - lr * math.cos(state.heading_rad)
        rear_y = state.y_m - lr * math.sin(state.heading_rad)
        assert math.hypot(rear_x - cx, rear_y - cy) == pytest.approx(rear_radius_m, abs=1e-9)
    assert yaw_rate_radps(state, P) == pytest.approx(side * 5.0 / centre_radius_m, rel=1e-12)
    # One full lap returns to the start (up to the part of the last tick past the lap).
    overshoot_m = (n * TICK_S - lap_s) * 5.0
    assert math.hypot(state.x_m, state.y_m) == pytest.approx(
        2 * centre_radius_m * math.sin(overshoot_m / (2 * centre_radius_m)), abs=1e-7
    )


def test_yaw_rate_forms_agree():
    for steer in np.linspace(-0.6, 0.6, 13):
        beta = math.atan(P.rear_axle_to_center_m / P.wheelbase_m * math.tan(steer))
        cg_form = 7.0 * math.cos(beta) * math.tan(steer) / P.wheelbase_m
        s = VehicleState(0.0, 0.0, 0.0, 7.0, float(steer))
        assert yaw_rate_radps(s, P) == pytest.approx(cg_form, abs=1e-12)
        assert 7.0 * curvature_1pm(float(steer), P) == pytest.approx(cg_form, abs=1e-12)


def test_accel_and_brake_limits():
    fast = step(VehicleState(0, 0, 0, 10.0), Command(50.0, 0.0), P, TICK_S)
    assert fast.speed_mps == pytest.approx(10.0 + P.max_accel_mps2 * TICK_S)
    assert fast.accel_mps2 == pytest.approx(P.max_accel_mps2)
    hard = step(VehicleState(0, 0, 0, 10.0), Command(-50.0, 0.0), P, TICK_S)
    assert hard.speed_mps == pytest.approx(10.0 - P.max_brake_mps2 * TICK_S)
    capped = step(VehicleState(0, 0, 0, 29.9), Command(3.0, 0.0), P, TICK_S)
    assert capped.speed_mps == P.max_speed_mps
    # 1/30 s to reach the cap, then cruising: distance is exact.
    assert capped.x_m == pytest.approx(29.9 / 30 + 1.5 / 900 + 30.0 * (0.2 - 1 / 30), abs=1e-12)


def test_steer_rate_and_steer_limits():
    s = step(VehicleState(0, 0, 0, 5.0), Command(0.0, 1.5), P, TICK_S)
    assert s.steer_rad == pytest.approx(P.max_steer_rate_radps * TICK_S)
    s = run_commands(s, Command(0.0, 1.5), 10)
    assert s.steer_rad == pytest.approx(P.max_steer_rad)
    s = step(s, Command(0.0, -1.5), P, TICK_S)
    assert s.steer_rad == pytest.approx(P.max_steer_rad - P.max_steer_rate_radps * TICK_S)


def test_braking_stops_at_zero_and_never_reverses():
    s = VehicleState(0, 0, 0, 1.0)
    s = run_commands(s, Command(-20.0, 0.0), 10)
    assert s.speed_mps == 0.0
    assert s.x_m == pytest.approx(1.0 / (2 * P.max_brake_mps2), abs=1e-12)
    held = run_commands(s, Command(-3.0, 0.3), 25)
    assert held.speed_mps == 0.0 and held.x_m == s.x_m and held.y_m == s.y_m


def test_substep_count_invariance():
    start = VehicleState(0.0, 0.0, 0.0, 8.0, 0.0)
    commands = [Command(1.0, 0.4)] * 5 + [Command(-2.0, -0.3)] * 5  # steer ramps at the rate limit
    coarse, fine = start, start
    for c in commands:
        coarse = step(coarse, c, P, TICK_S, max_substep_s=0.05)
        for _ in range(20):
            fine = step(fine, c, P, 0.01, max_substep_s=0.001)
    assert math.hypot(coarse.x_m - fine.x_m, coarse.y_m - fine.y_m) < 1e-2
    assert coarse.heading_rad == pytest.approx(fine.heading_rad, abs=1e-3)
    assert coarse.speed_mps == pytest.approx(fine.speed_mps, abs=1e-12)
    assert coarse.steer_rad == pytest.approx(fine.steer_rad, abs=1e-12)
    # A constant steer integrates exactly whatever the sub-step.
    steady = VehicleState(0.0, 0.0, 0.0, 8.0, 0.2)
    a = step(steady, Command(1.0, 0.2), P, TICK_S, max_substep_s=TICK_S)
    b = run_commands(steady, Command(1.0, 0.2), 200, dt_s=0.001)
    assert (a.x_m, a.y_m, a.heading_rad) == pytest.approx((b.x_m, b.y_m, b.heading_rad), abs=1e-9)


def test_inverse_round_trip():
    rng = np.random.default_rng(7)
    for _ in range(200):
        steer = float(rng.uniform(-0.6, 0.6))
        s = VehicleState(
            *rng.uniform(-100, 100, 2), float(rng.uniform(-3, 3)), float(rng.uniform(2, 25)), steer
        )
        c = Command(float(rng.uniform(-8, 3)), steer)
        nxt = step(s, c, P, TICK_S)
        back = command_for(s, nxt, P, TICK_S)
        assert back.accel_mps2 == pytest.approx(c.accel_mps2, abs=1e-9)
        assert back.steer_rad == pytest.approx(c.steer_rad, abs=1e-9)


def test_invalid_inputs_raise():
    with pytest.raises(ValueError):
        step(VehicleState(0, 0, 0, 1.0), Command(math.nan, 0.0), P, TICK_S)
    with pytest.raises(ValueError):
        VehicleParams(rear_axle_to_center_m=3.0).validate()
    with pytest.raises(ValueError):
        VehicleState(0, 0, 0, -1.0).validate()


@settings(max_examples=300, deadline=None)
@given(
    speed=st.floats(0.0, 30.0),
    steer=st.floats(-0.6, 0.6),
    accel_cmd=st.floats(-1e3, 1e3),
    steer_cmd=st.floats(-10.0, 10.0),
    dt=st.floats(0.01, 1.0),
)
def test_limits_always_respected(speed, steer, accel_cmd, steer_cmd, dt):
    s = VehicleState(0.0, 0.0, 0.0, speed, steer)
    n = step(s, Command(accel_cmd, steer_cmd), P, dt)
    assert 0.0 <= n.speed_mps <= P.max_speed_mps
    assert -P.max_brake_mps2 * dt - 1e-9 <= n.speed_mps - speed <= P.max_accel_mps2 * dt + 1e-9
    assert abs(n.steer_rad) <= P.max_steer_rad + 1e-12
    assert abs(n.steer_rad - steer) <= P.max_steer_rate_radps * dt + 1e-9
    assert -P.max_brake_mps2 - 1e-9 <= n.accel_mps2 <= P.max_accel_mps2 + 1e-9
    assert math.hypot(n.x_m, n.y_m) <= max(speed, n.speed_mps) * dt + 1e-9


# ---------------------------------------------------------------- tracker


def test_preview_lqr_schedule_covers_speed_range_and_is_stable():
    weights = preview_lqr.PreviewWeights()
    schedule = cached_schedule(P, TICK_S, weights)
    assert schedule.speeds_mps[0] <= 0.5 and schedule.speeds_mps[-1] >= 30.0
    # Steer right when left of the path, pointing left or already steering left; steer left
    # for a bend to the left ahead.
    assert np.all(schedule.gains[:, :3] > 0.0)
    assert np.all(schedule.gains[:, 3:].sum(axis=1) < 0.0)
    # Every scheduled speed and every midpoint, where the gains are interpolated. The preview
    # states are not moved by the feedback, so the loop is the error block's.
    mids = 0.5 * (schedule.speeds_mps[1:] + schedule.speeds_mps[:-1])
    for v in np.concatenate([schedule.speeds_mps, mids]):
        ad, bd = preview_lqr.discrete_error_model(float(v), P, TICK_S, weights.preview_ticks)
        k = np.array([schedule.gain_at(float(v))])
        radius = max(abs(np.linalg.eigvals((ad - bd @ k)[:3, :3])))
        assert radius < 0.97, (v, radius)
        if v >= 3.0:  # errors halve in about a second at road speeds
            assert radius < 0.9, (v, radius)


def test_reactive_lqr_schedule_covers_speed_range_and_is_stable():
    schedule = cached_schedule(P, TICK_S, reactive_lqr.ReactiveWeights())
    assert np.all(schedule.gains > 0.0)  # steer right when left of the path or pointing left
    mids = 0.5 * (schedule.speeds_mps[1:] + schedule.speeds_mps[:-1])
    for v in np.concatenate([schedule.speeds_mps, mids]):
        ad, bd = reactive_lqr.discrete_error_model(float(v), P, TICK_S)
        k = np.array([schedule.gain_at(float(v))])
        radius = max(abs(np.linalg.eigvals(ad - bd @ k)))
        assert radius < 0.97, (v, radius)
        if v >= 3.0:
            assert radius < 0.9, (v, radius)


def test_a_lateral_law_is_named_or_refused_with_the_known_names():
    assert TrajectoryTracker.for_law(P, TICK_S, "reactive").lateral_law == "reactive"
    assert TrajectoryTracker(P, TICK_S).lateral_law == "preview"
    assert set(LATERAL_LAWS) == {"preview", "reactive"}
    with pytest.raises(ValueError, match="unknown lateral law 'lqr'.*'preview', 'reactive'"):
        TrajectoryTracker.for_law(P, TICK_S, "lqr")


@pytest.mark.parametrize("law", ["preview", "reactive"])
@pytest.mark.parametrize("speed_mps", [3.0, 5.0, 10.0, 15.0])
@pytest.mark.parametrize("heading_rad", [0.1, -0.1])
def test_tracker_converges_to_straight_line_without_overshoot(speed_mps, heading_rad, law):
    start = VehicleState(0.0, 1.0, heading_rad, speed_mps)
    states = closed_loop(start, lambda s, t: line_reference(s, t, speed_mps), 15.0, law)
    y = np.array([s.y_m for s in states])
    t = TICK_S * np.arange(1, len(y) + 1)
    assert np.all(np.abs(y[t >= 10.0]) < 0.1)
    assert -y.min() < 0.3  # crossing to the other side of the line
    assert abs(y[-1]) < 0.01
    assert abs(states[-1].heading_rad) < 0.01


@pytest.mark.parametrize("law", ["preview", "reactive"])
@pytest.mark.parametrize("ccw", [True, False])
def test_tracker_follows_30m_circle_at_8mps(ccw: bool, law: str):
    radius_m, speed_mps = 30.0, 8.0
    heading = math.pi / 2 if ccw else -math.pi / 2
    start = VehicleState(radius_m + 0.5, 0.0, heading, speed_mps)
    reference = lambda s, t: circle_reference(s, speed_mps, radius_m, ccw)  # noqa: E731
    states = closed_loop(start, reference, 20.0, law)
    err = np.array([math.hypot(s.x_m, s.y_m) - radius_m for s in states])
    steady = err[round(8.0 / TICK_S) :]
    assert np.all(np.abs(steady) < 0.02)  # requirement 0.2 m; measured ~1 mm
    assert np.all(np.abs(np.array([s.speed_mps for s in states]) - speed_mps) < 0.05)


@pytest.mark.parametrize("left", [True, False])
@pytest.mark.parametrize(("radius_m", "speed_mps"), [(8.0, 4.0), (12.0, 6.0), (20.0, 8.0)])
def test_tracker_takes_a_junction_corner_without_cutting_or_running_wide(
    radius_m: float, speed_mps: float, left: bool
):
    """A straight into an arc is a curvature step: the wheel has to turn before the arc.

    The plan is perfect (waypoints on the path ahead of the ego's projection), as a planner
    that knows the corner would send. A tracker that reacts to the curvature under the car
    cut into the 12 m arc at 6 m/s by 0.41 m; the preview keeps it within 0.1 m.
    """
    worst_m = corner_offset_m(TrajectoryTracker(P, TICK_S), radius_m, speed_mps, left)
    assert worst_m < 0.1, worst_m
    reactive = TrajectoryTracker.for_law(P, TICK_S, "reactive")
    assert corner_offset_m(reactive, radius_m, speed_mps, left) > 2.0 * worst_m


def test_speed_step_5_to_10():
    states = closed_loop(VehicleState(0, 0, 0, 5.0), lambda s, t: line_reference(s, t, 10.0), 10.0)
    v = np.array([s.speed_mps for s in states])
    t = TICK_S * np.arange(1, len(v) + 1)
    outside = np.nonzero(np.abs(v - 10.0) > 0.3)[0]
    settle_s = t[outside[-1]] if len(outside) else 0.0
    assert settle_s < 6.0
    assert v.max() - 10.0 < 0.5
    assert np.all(np.diff(v) <= P.max_accel_mps2 * TICK_S + 1e-9)


def test_stop_trajectory_brakes_to_zero_and_holds():
    def stop_here(s: VehicleState, t: float):
        return np.tile([s.x_m, s.y_m], (K, 1)), np.full(K, s.heading_rad), np.zeros(K)

    states = closed_loop(VehicleState(0, 0, 0, 10.0), stop_here, 12.0)
    v = np.array([s.speed_mps for s in states])
    stopped = np.nonzero(v == 0.0)[0]
    assert len(stopped) > 0 and np.all(v[stopped[0] :] == 0.0)
    assert stopped[0] * TICK_S < 4.0  # firm braking, not a coast
    x_stop = states[stopped[0]].x_m
    assert all(s.x_m == x_stop for s in states[stopped[0] :])  # no creeping


def test_decelerating_plan_stops_at_its_end_and_holds():
    # A fixed plan: 10 m/s, braking at 2.5 m/s^2 from t = 1 s, so it halts at x = 30 m.
    def plan_x(t):
        tb = np.clip(t - 1.0, 0.0, 4.0)
        return 10.0 * np.minimum(t, 1.0) + 10.0 * tb - 1.25 * tb * tb

    def plan_v(t):
        return np.where(t < 1.0, 10.0, np.clip(10.0 - 2.5 * (t - 1.0), 0.0, None))

    def replay(s: VehicleState, t: float):
        tk = t + TICK_S * np.arange(1, K + 1)
        return np.stack([plan_x(tk), np.zeros(K)], axis=1), np.zeros(K), plan_v(tk)

    states = closed_loop(VehicleState(0, 0, 0, 10.0), replay, 12.0)
    assert states[-1].speed_mps == 0.0
    assert states[-1].x_m == pytest.approx(30.0, abs=0.5)
    assert all(s.speed_mps == 0.0 and s.x_m == states[-1].x_m for s in states[-15:])


def test_short_move_from_rest_is_driven_although_its_profile_slows_to_rest():
    # The learned driver's trajectory at a green, as it decoded (arc lengths of its waypoints,
    # speeds from their spacing), re-planned every tick from the car's pose: 1.17 m ahead,
    # fastest at the start, at rest by 1.8 s (a move up to the line). Its profile decelerates
    # from the first waypoint on; a car at rest cannot follow that deceleration, and fed
    # forward it cancelled the pull onto the profile, so the car never moved.
    arc_m = np.array([0.39, 0.55, 0.71, 0.91, 0.98, 1.06, 1.11, 1.15, 1.17, 1.17])
    speeds = np.diff(np.concatenate([[0.0], arc_m])) / TICK_S  # 1.95, 0.8, ... 0 m/s

    def move_up(s: VehicleState, t: float):
        remaining = max(1.17 - s.x_m, 0.0) / 1.17
        x = s.x_m + remaining * arc_m
        return np.stack([x, np.zeros(K)], axis=1), np.zeros(K), remaining * speeds

    states = closed_loop(VehicleState(0, 0, 0, 0.0), move_up, 6.0)
    assert states[0].speed_mps > 0.0  # it starts in the first tick
    assert 0.6 < states[-1].x_m < 1.5  # and moves up to about where the trajectory rests
    assert states[-1].speed_mps < 0.3


@pytest.mark.parametrize("spacing_m", [0.05, 0.1, 0.3])
def test_path_ends_read_direction_from_points_a_metre_apart(spacing_m: float):
    # A straight line sampled densely with +-1 cm of sideways jitter: the path's tangent and
    # curvature at the ego (behind the first point) must be the line's, not the jitter's.
    from controllers.path import build_path

    n = int(round(3.0 / spacing_m))
    jitter = 0.01 * np.where(np.arange(n) % 2 == 0, 1.0, -1.0)
    xy = [[spacing_m * (k + 1), float(jitter[k])] for k in range(n)]
    path = build_path(xy, 0.0, 5.0, VehicleParams().max_curvature_1pm)
    here = path.project(0.0, 0.0)
    assert abs(here.tangent_rad) < math.radians(1.5)
    assert abs(path.curvature_at(here.s_m, 1.0)) < 0.02


def test_tracker_degenerate_inputs():
    tracker = TrajectoryTracker(P, TICK_S)
    ego = VehicleState(5.0, 2.0, 0.3, 6.0, 0.05)
    xy, heading, speed = line_reference(VehicleState(5.0, 0.0, 0.0, 6.0), 0.0, 6.0)
    base = tracker.command(ego, xy, heading, speed, TICK_S)
    # Every waypoint twice: the same path, the same steer.
    tracker.reset()
    dup = tracker.command(
        ego, np.repeat(xy, 2, axis=0), np.repeat(heading, 2), np.repeat(speed, 2), TICK_S
    )
    assert dup.steer_rad == pytest.approx(base.steer_rad, abs=1e-9)
    # All waypoints at the ego: a stop, braking, wheel held.
    at_ego = tracker.command(ego, np.tile([5.0, 2.0], (K, 1)), np.zeros(K), np.zeros(K), TICK_S)
    assert at_ego.accel_mps2 < -1.0 and abs(at_ego.steer_rad) <= P.max_steer_rad
    # Waypoints behind the ego and a single waypoint still give bounded, finite commands.
    behind = tracker.command(ego, xy - [30.0, 0.0], heading, speed, TICK_S)
    single = tracker.command(ego, xy[:1], heading[:1], speed[:1], TICK_S)
    for c in (behind, single):
        assert math.isfinite(c.accel_mps2) and abs(c.steer_rad) <= P.max_steer_rad
        assert c.steer_rad < 0.0  # ego is left of the line y = 0: steer right
    for bad in (np.nan, np.inf):
        broken = xy.copy()
        broken[3, 1] = bad
        with pytest.raises(ValueError):
            tracker.command(ego, broken, heading, speed, TICK_S)
    with pytest.raises(ValueError):
        tracker.command(ego, xy, heading[:3], speed, TICK_S)
    with pytest.raises(ValueError):
        tracker.command(ego, xy[:0], heading[:0], speed[:0], TICK_S)


@settings(max_examples=150, deadline=None)
@given(
    data=st.lists(
        st.tuples(st.floats(-40, 40), st.floats(-40, 40), st.floats(-4, 4), st.floats(-2, 30)),
        min_size=1,
        max_size=12,
    ),
    repeat=st.integers(1, 3),
    speed=st.floats(0.0, 30.0),
    steer=st.floats(-0.6, 0.6),
)
def test_tracker_commands_stay_finite_and_within_limits(data, repeat, speed, steer):
    """Arbitrary waypoint sets (scattered, behind, repeated, reversed speeds) never break it."""
    rows = np.repeat(np.array(data), repeat, axis=0)
    tracker = TrajectoryTracker(P, TICK_S)
    ego = VehicleState(0.0, 0.0, 0.2, speed, steer)
    for _ in range(3):  # a few ticks, so the integrator takes part
        c = tracker.command(ego, rows[:, :2], rows[:, 2], rows[:, 3], TICK_S)
        assert math.isfinite(c.accel_mps2) and math.isfinite(c.steer_rad)
        assert abs(c.steer_rad) <= P.max_steer_rad
        assert -P.max_brake_mps2 <= c.accel_mps2 <= P.max_accel_mps2
        ego = step(ego, c, P, TICK_S)


@pytest.mark.slow
def test_gain_table_cached_on_disk_equals_the_designed_one(tmp_path, monkeypatch):
    from controllers.gain_schedule import _cache_file, design_schedule

    monkeypatch.setenv("COSIM_CACHE_DIR", str(tmp_path))
    params, weights = VehicleParams(), preview_lqr.PreviewWeights()
    cached_schedule.cache_clear()
    first = cached_schedule(params, 0.2, weights)
    assert _cache_file(params, 0.2, weights).is_file()
    cached_schedule.cache_clear()
    again = cached_schedule(params, 0.2, weights)  # read back from the file
    designed = design_schedule(params, 0.2, weights)
    assert np.array_equal(again.gains, designed.gains)
    assert np.array_equal(first.speeds_mps, again.speeds_mps)
    # Each law its own table, though both have the same vehicle and tick.
    reactive = reactive_lqr.ReactiveWeights()
    assert _cache_file(params, 0.2, reactive) != _cache_file(params, 0.2, weights)
    assert cached_schedule(params, 0.2, reactive).gains.shape == (40, 2)
    cached_schedule.cache_clear()
