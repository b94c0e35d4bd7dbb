"""The harness calls a policy only through here. What it raises (a `sys.exit()` too), and a
trajectory the harness cannot drive (not a Trajectory, arrays of the wrong shape or type,
non-finite values, a dt_s that is not a positive number, waypoints in another frame or unit),
become a PolicyError naming the policy: the run ends as an `error` record and the suite goes on.
"""

from __future__ import annotations

import math
import numbers
import traceback
from pathlib import Path
from typing import Any

import numpy as np

from controllers.tracker import DEFAULT_LATERAL_LAW, lateral_weights
from cosim.policy.api import Observation, Policy, ScenarioContext, Trajectory
from cosim.policy.plugins import UserCode, raised_at

# The farthest a waypoint may lie from the ego (a route's length at most: an ego departs at most
# 100 km along its route): beyond it no plan is meant, and the tracker's squares overflow.
MAX_WAYPOINT_DISTANCE_M = 100_000.0
# The most waypoints a trajectory may hold (2000 s at the 0.2 s tick): the tracker walks them
# all each tick, and 10^7 of them stalled a 5-tick run for a minute past any timeout's notice.
MAX_WAYPOINTS = 10_000
# A plan's waypoint spacing and speeds the tracker can mean something by: from 10 ms to 10 s
# apart (the harness ticks every 0.2 s), at most 100 m/s either way (360 km/h).
DT_RANGE_S = (0.01, 10.0)
MAX_PLAN_SPEED_MPS = 100.0
# How much farther than that speed reaches a waypoint may lie: a plan drawn from another point
# of the car than its box centre (its front, its rear axle).
PLAN_REACH_SLACK_M = 10.0


class PolicyError(RuntimeError):
    """A policy failed; the message names it and says how."""


def failure_cause(exc: BaseException) -> str:
    """What one run's failure says: its type, message and where it was raised; a policy's
    failure is placed where the policy raised, not where the harness called it."""
    if isinstance(exc, PolicyError):  # where the policy's own code raised, if it did
        return f"{type(exc).__name__}: {exc}{raised_at(exc.__cause__) if exc.__cause__ else ''}"
    last = traceback.extract_tb(exc.__traceback__)[-1] if exc.__traceback__ else None
    where = f" (at {Path(last.filename).name}:{last.lineno})" if last else ""
    return f"{type(exc).__name__}: {exc}{where}"


def _array_problem(name: str, value: Any, shape: tuple[int, ...]) -> str | None:
    if not isinstance(value, np.ndarray):
        return f"{name} is a {type(value).__name__}, expected a numpy array of shape {shape}"
    if value.shape != shape:
        return f"{name} has shape {value.shape}, expected {shape}"
    if not (np.issubdtype(value.dtype, np.floating) or np.issubdtype(value.dtype, np.integer)):
        return f"{name} has dtype {value.dtype}, expected numbers"
    if not np.all(np.isfinite(value)):
        return f"{name} holds non-finite values"
    return None


def trajectory_problem(value: Any, ego_xy_m: np.ndarray | None = None) -> str | None:
    """Why the harness cannot drive `value` as a trajectory (with `ego_xy_m`, waypoints that
    far from the ego too), or None."""
    if not isinstance(value, Trajectory):
        return f"returned a {type(value).__name__}, expected a cosim.Trajectory"
    xy = value.xy_m
    if not isinstance(xy, np.ndarray):  # a list or generator is not "without waypoints"
        return (
            f"returned a bad trajectory: xy_m is a {type(xy).__name__}, "
            "expected a numpy array of shape (K, 2)"
        )
    k = xy.shape[0] if xy.ndim >= 1 else 0
    if k == 0:
        return "returned a trajectory without waypoints (xy_m must be (K, 2), K >= 1)"
    if xy.ndim != 2 or xy.shape[1] != 2:  # else K is read off a (2, K) array: "expected (2, 2)"
        return f"returned a bad trajectory: xy_m has shape {xy.shape}, expected (K, 2)"
    if k > MAX_WAYPOINTS:
        return f"returned a trajectory of {k} waypoints, expected at most {MAX_WAYPOINTS}"
    for name, shape in (("xy_m", (k, 2)), ("heading_rad", (k,)), ("speed_mps", (k,))):
        problem = _array_problem(name, getattr(value, name), shape)
        if problem:
            return f"returned a bad trajectory: {problem}"
    dt = value.dt_s
    if isinstance(dt, bool) or not isinstance(dt, numbers.Real) or not math.isfinite(dt) or dt <= 0:
        return f"returned a bad trajectory: dt_s is {dt!r}, expected a positive number of seconds"
    if not DT_RANGE_S[0] <= dt <= DT_RANGE_S[1]:
        return (
            f"returned a bad trajectory: dt_s is {dt:g} s, expected {DT_RANGE_S[0]:g} to "
            f"{DT_RANGE_S[1]:g} s between waypoints"
        )
    fastest_mps = float(np.abs(value.speed_mps).max())
    if fastest_mps > MAX_PLAN_SPEED_MPS:
        return (
            f"returned a bad trajectory: a speed of {fastest_mps:.3g} m/s, expected at most "
            f"{MAX_PLAN_SPEED_MPS:g} m/s either way"
        )
    if ego_xy_m is not None:
        distances_m = np.hypot(*(xy.astype(np.float64) - ego_xy_m).T)
        distance_m = distances_m.max()
        if not distance_m <= MAX_WAYPOINT_DISTANCE_M:  # an overflow to inf too
            return (
                f"returned a bad trajectory: a waypoint {distance_m:.3g} m from the ego, "
                f"expected at most {MAX_WAYPOINT_DISTANCE_M:g} m (world coordinates, metres)"
            )
        # Waypoint i is (i + 1) dt_s ahead. A plan none of whose waypoints the fastest plan
        # reaches by its time is in another frame or unit (the ego's frame, centimetres,
        # degrees), which the tracker drove off the road as if the policy had meant it; a
        # learned model's stray waypoint among near ones is driven, as before.
        reach_m = MAX_PLAN_SPEED_MPS * dt * np.arange(1, k + 1) + PLAN_REACH_SLACK_M
        if np.all(distances_m > reach_m):
            return (
                f"returned a bad trajectory: waypoint 0 ({dt:g} s ahead) lies "
                f"{distances_m[0]:.4g} m from the ego at {_xy_text(ego_xy_m)}, and no waypoint "
                f"is within what {MAX_PLAN_SPEED_MPS:g} m/s reaches by its time (with "
                f"{PLAN_REACH_SLACK_M:g} m to spare): waypoints are world coordinates in metres, "
                "not the ego's frame"
            )
    return None


def _xy_text(xy_m: np.ndarray) -> str:
    return f"({float(xy_m[0]):.1f}, {float(xy_m[1]):.1f})"


def reset_policy(policy: Policy, label: str, context: ScenarioContext) -> None:
    reset = getattr(policy, "reset", None)
    if reset is None:
        return
    with UserCode(PolicyError, "agent {!r} raised in reset: {raised}", label):
        reset(context)  # a sys.exit() too: it would end the whole suite


def lateral_law(policy: Policy, label: str) -> str:
    """The tracker's lateral law the policy asks for (its `lateral_law`, read after reset: a
    scenario's options may change it), else the default."""
    with UserCode(PolicyError, "agent {!r} raised reading lateral_law: {raised}", label):
        law = getattr(policy, "lateral_law", None)  # a property of the policy's: its code
    if law is None:
        return DEFAULT_LATERAL_LAW
    try:
        lateral_weights(law)
    except ValueError as exc:
        raise PolicyError(f"agent {label!r} asks for an {exc}") from None
    return law


def act(policy: Policy, label: str, observation: Observation, drives_itself: bool) -> Any:
    """The policy's trajectory (None allowed only for a policy that lets SUMO drive)."""
    with UserCode(PolicyError, "agent {!r} raised in act: {raised}", label):
        trajectory = policy.act(observation)  # its arrays are read-only (world.state)
    if drives_itself:
        return trajectory
    if trajectory is None:
        raise PolicyError(f"agent {label!r} returned no trajectory")
    unreadable = "agent {!r} returned a trajectory that cannot be read: {raised}"
    with UserCode(PolicyError, unreadable, label):  # an ndarray or Trajectory subclass's code
        problem = trajectory_problem(trajectory, observation.ego.xy_m)
        if not problem:
            trajectory = _owned(trajectory)
    if problem:
        raise PolicyError(f"agent {label!r} {problem}")
    return trajectory


def _owned(trajectory: Trajectory) -> Trajectory:
    """The plan as plain float arrays of the harness's own: a policy that hands back the same
    arrays each tick and writes them later does not rewrite what was recorded."""
    return Trajectory(
        np.array(trajectory.xy_m, dtype=np.float64, subok=False),
        np.array(trajectory.heading_rad, dtype=np.float64, subok=False),
        np.array(trajectory.speed_mps, dtype=np.float64, subok=False),
        float(trajectory.dt_s),
    )
