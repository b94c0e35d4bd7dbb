"""Measured tracking figures and per-call costs, as quoted in docs/controllers.md.

Run: python -m controllers.figures
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np

from controllers.bicycle import curvature_1pm, step
from controllers.tracker import TrajectoryTracker
from controllers.vehicle import VehicleParams, VehicleState

TICK_S = 0.2  # cosim's tick (cosim.world.state.TICK_S); controllers import nothing from cosim
K = 10
Reference = Callable[[VehicleState, float], tuple[np.ndarray, np.ndarray, np.ndarray]]


def line(speed_mps: float) -> Reference:
    def ref(s: VehicleState, t: float):
        x = s.x_m + speed_mps * TICK_S * np.arange(1, K + 1)
        return np.stack([x, np.zeros(K)], axis=1), np.zeros(K), np.full(K, speed_mps)

    return ref


def circle(speed_mps: float, radius_m: float) -> Reference:
    def ref(s: VehicleState, t: float):
        phi = math.atan2(s.y_m, s.x_m) + speed_mps * TICK_S * np.arange(1, K + 1) / radius_m
        xy = radius_m * np.stack([np.cos(phi), np.sin(phi)], axis=1)
        return xy, phi + math.pi / 2, np.full(K, speed_mps)

    return ref


def closed_loop(
    tracker: TrajectoryTracker, state: VehicleState, ref: Reference, duration_s: float
) -> list[VehicleState]:
    tracker.reset()
    out = []
    for i in range(round(duration_s / TICK_S)):
        xy, heading, speed = ref(state, i * TICK_S)
        state = step(
            state, tracker.command(state, xy, heading, speed, TICK_S), tracker.params, TICK_S
        )
        out.append(state)
    return out


def corner_path(radius_m: float, left: bool) -> tuple[np.ndarray, np.ndarray]:
    """A junction corner: 40 m straight along +x, a quarter circle, 40 m straight.

    Densely sampled points (M, 2) and their arc lengths (M,): a curvature step in and out.
    """
    sign = 1.0 if left else -1.0
    straight = np.linspace(-40.0, 0.0, 400)
    angle = np.linspace(0.0, math.pi / 2, 300)[1:]
    after = np.linspace(0.0, 40.0, 400)[1:]
    xy = np.concatenate(
        [
            np.stack([straight, np.zeros_like(straight)], axis=1),
            np.stack([radius_m * np.sin(angle), sign * radius_m * (1 - np.cos(angle))], axis=1),
            np.stack([np.full_like(after, radius_m), sign * (radius_m + after)], axis=1),
        ]
    )
    return xy, np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])


def corner_offset_m(
    tracker: TrajectoryTracker, radius_m: float, speed_mps: float, left: bool
) -> float:
    """Largest distance from a corner_path, driven with a perfect plan at a constant speed.

    Each tick the waypoints lie on the path ahead of the ego's projection, as a planner that
    knows the corner would send them; measured from 10 m before the arc to 20 m before the end.
    """
    xy, s = corner_path(radius_m, left)
    tracker.reset()
    state = VehicleState(-30.0, 0.0, 0.0, speed_mps)
    worst_m = 0.0
    for _ in range(round(70.0 / speed_mps / TICK_S)):
        i = int(np.argmin(np.hypot(xy[:, 0] - state.x_m, xy[:, 1] - state.y_m)))
        if 30.0 < s[i] < s[-1] - 20.0:
            worst_m = max(worst_m, math.hypot(xy[i, 0] - state.x_m, xy[i, 1] - state.y_m))
        ahead = s[i] + speed_mps * TICK_S * np.arange(1, K + 1)
        ref = np.stack([np.interp(ahead, s, xy[:, 0]), np.interp(ahead, s, xy[:, 1])], axis=1)
        command = tracker.command(state, ref, np.zeros(K), np.full(K, speed_mps), TICK_S)
        state = step(state, command, tracker.params, TICK_S)
    return worst_m


def cpu_us_per_call(fn: Callable[[], object], n: int = 2000, repeats: int = 7) -> float:
    """Best-of-repeats CPU time per call, in microseconds."""
    best = math.inf
    for _ in range(repeats):
        t0 = time.process_time()
        for _ in range(n):
            fn()
        best = min(best, (time.process_time() - t0) / n)
    return 1e6 * best


def main() -> None:
    params = VehicleParams()
    tracker = TrajectoryTracker(params, TICK_S)

    print("straight line from e_y = 1 m, e_psi = +-0.1 rad (15 s)")
    for v in (3.0, 5.0, 10.0, 15.0, 20.0, 30.0):
        for h in (0.1, -0.1):
            states = closed_loop(tracker, VehicleState(0, 1, h, v), line(v), 15)
            y = np.array([s.y_m for s in states])
            peak_lat_accel = max(
                s.speed_mps**2 * abs(curvature_1pm(s.steer_rad, params)) for s in states
            )
            print(
                f"  v={v:4.1f} e_psi0={h:+.1f}: crossing {max(0.0, -y.min()):.3f} m, "
                f"max |e_y| after 10 s {np.abs(y[50:]).max():.4f} m, "
                f"peak lateral accel {peak_lat_accel:.2f} m/s^2"
            )

    print("circle R = 30 m, start 0.5 m outside (20 s, steady state from 8 s)")
    for v in (5.0, 8.0, 12.0):
        states = closed_loop(tracker, VehicleState(30.5, 0, math.pi / 2, v), circle(v, 30.0), 20)
        err = np.array([math.hypot(s.x_m, s.y_m) - 30.0 for s in states])[40:]
        print(f"  v={v:4.1f}: max |e_y| {np.abs(err).max() * 1000:.2f} mm")

    print("junction corner: straight into a quarter circle and out, perfect plan")
    for radius, v in ((8.0, 4.0), (12.0, 6.0), (20.0, 8.0), (20.0, 10.0)):
        left, right = (corner_offset_m(tracker, radius, v, side) for side in (True, False))
        print(
            f"  R={radius:4.1f} m v={v:4.1f}: largest offset {left:.3f} m left, {right:.3f} right"
        )

    print("speed steps on a straight line (10 s)")
    for v0, v1 in ((5.0, 10.0), (10.0, 5.0), (0.0, 10.0)):
        v = np.array(
            [s.speed_mps for s in closed_loop(tracker, VehicleState(0, 0, 0, v0), line(v1), 10)]
        )
        outside = np.nonzero(np.abs(v - v1) > 0.3)[0]
        settle = TICK_S * (outside[-1] + 1) if len(outside) else 0.0
        over = (v.max() - v1) if v1 > v0 else (v1 - v.min())
        print(
            f"  {v0:4.1f} -> {v1:4.1f} m/s: within 0.3 m/s after {settle:.1f} s, "
            f"overshoot {over:.3f} m/s"
        )

    def stop_here(s: VehicleState, t: float):
        return np.tile([s.x_m, s.y_m], (K, 1)), np.full(K, s.heading_rad), np.zeros(K)

    states = closed_loop(tracker, VehicleState(0, 0, 0, 10.0), stop_here, 8)
    first = next(i for i, s in enumerate(states) if s.speed_mps == 0.0)
    print(
        f"stop from 10 m/s: standstill after {TICK_S * (first + 1):.1f} s "
        f"and {states[first].x_m:.2f} m, then held"
    )

    s = VehicleState(30.0, 0.3, math.pi / 2, 8.0)
    xy, heading, speed = circle(8.0, 30.0)(s, 0.0)
    c = tracker.command(s, xy, heading, speed, TICK_S)
    tracker_us = cpu_us_per_call(lambda: tracker.command(s, xy, heading, speed, TICK_S))
    print(f"TrajectoryTracker.command: {tracker_us:.0f} us/call (CPU, best of 7)")
    step_us = cpu_us_per_call(lambda: step(s, c, params, TICK_S))
    print(f"bicycle.step (4 sub-steps): {step_us:.0f} us/call")


if __name__ == "__main__":
    main()
