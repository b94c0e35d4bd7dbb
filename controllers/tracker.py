"""Trajectory tracker: speed-scheduled LQR steering, PI speed control.

One call per control period turns the policy's waypoints into a Command for the bicycle model.
All gains are designed in __init__; command() does only geometry and table look-ups.

Two lateral laws (LATERAL_LAWS): "preview" (the default, controllers.preview_lqr) turns the
wheel ahead of the curvature the path has over the coming 2 s; "reactive"
(controllers.reactive_lqr) feeds forward the curvature where the car is, the law a learned
driver trained on data driven with it may name (docs/controllers.md, "Which law drives a
policy").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from controllers.bicycle import steer_for_curvature_rad
from controllers.gain_schedule import GainSchedule, cached_schedule
from controllers.path import RefPath, build_path
from controllers.preview_lqr import PreviewWeights
from controllers.reactive_lqr import ReactiveWeights
from controllers.vehicle import Command, VehicleParams, VehicleState

LateralWeights = PreviewWeights | ReactiveWeights
# Each law's name (what a policy or a sidecar names), with its default weights.
LATERAL_LAWS: dict[str, LateralWeights] = {
    "preview": PreviewWeights(),
    "reactive": ReactiveWeights(),
}
DEFAULT_LATERAL_LAW = "preview"


def lateral_weights(law: str) -> LateralWeights:
    """The default weights of the law named `law`; ValueError naming the known laws."""
    try:
        return LATERAL_LAWS[law]
    except (KeyError, TypeError):
        known = ", ".join(map(repr, LATERAL_LAWS))
        raise ValueError(f"unknown lateral law {law!r:.40} (known: {known})") from None


@dataclass(frozen=True)
class SpeedGains:
    """Longitudinal PI and stop handling.

    The law is a = (1 - kp T) a_ff + kp (v_ref(T) - v) + ki I with T the control period: at
    kp = 1 / T it is dead-beat on the profile's next speed, below that it blends the profile's
    own acceleration with a first-order pull onto it.
    """

    kp_1ps: float = 1.2
    ki_1ps2: float = 0.1
    integral_limit_mps2: float = 1.0  # bound on ki * I (anti-windup)
    integral_band_mps: float = 0.5  # integrate only near the target, not through transients
    stop_speed_mps: float = 0.3  # trajectory speeds all below this: a stop
    stop_radius_m: float = 0.25  # waypoints all within this of the ego: a stop
    stop_decel_mps2: float = 4.0  # firm braking to standstill, held once stopped
    hold_steer_below_mps: float = 0.5  # stopping this slowly: keep the wheel where it is
    # Slower than this, a profile that wants more speed than the car has gets no braking
    # feed-forward: a car at rest cannot follow a deceleration, and one ahead of it in the
    # profile (a short move that slows to rest) would cancel the pull onto the profile.
    start_below_mps: float = 0.3


@dataclass(frozen=True)
class TrackerDebug:
    """What the last command() saw: path errors, the coming tick's curvature, speed target."""

    lateral_error_m: float
    heading_error_rad: float  # preview: body heading minus the tangent; reactive: minus slip too
    curvature_1pm: float  # the path's over the coming tick (the feed-forward's, reactive)
    target_speed_mps: float
    stopping: bool


class TrajectoryTracker:
    """Turns a waypoint trajectory into accel and steer targets once per tick_s.

    weights picks the lateral law by its type (PreviewWeights, ReactiveWeights); the default is
    the preview law's. TrajectoryTracker.for_law builds one from a law's name.
    """

    def __init__(
        self,
        params: VehicleParams | None,
        tick_s: float,
        weights: LateralWeights | None = None,
        speed_gains: SpeedGains | None = None,
    ) -> None:
        self.params = params or VehicleParams()
        self.params.validate()
        if not (math.isfinite(tick_s) and tick_s > 0.0):
            raise ValueError(f"tick_s must be > 0, got {tick_s}")
        self.tick_s = tick_s
        self.speed_gains = speed_gains or SpeedGains()
        self.weights = weights or LATERAL_LAWS[DEFAULT_LATERAL_LAW]
        self.schedule: GainSchedule = cached_schedule(self.params, tick_s, self.weights)
        self._previews = isinstance(self.weights, PreviewWeights)
        self._max_curvature_1pm = self.params.max_curvature_1pm
        self._integral_mps = 0.0
        self.last_debug: TrackerDebug | None = None

    @classmethod
    def for_law(
        cls, params: VehicleParams | None, tick_s: float, law: str = DEFAULT_LATERAL_LAW
    ) -> TrajectoryTracker:
        return cls(params, tick_s, lateral_weights(law))

    @property
    def lateral_law(self) -> str:
        return "preview" if self._previews else "reactive"

    def reset(self) -> None:
        self._integral_mps = 0.0
        self.last_debug = None

    def command(
        self,
        state: VehicleState,
        ref_xy_m: np.ndarray,
        ref_heading_rad: np.ndarray,
        ref_speed_mps: np.ndarray,
        ref_dt_s: float,
    ) -> Command:
        """Command for the next tick from K waypoints (K, 2), (K,), (K,), the first at ref_dt_s."""
        xy = np.asarray(ref_xy_m, dtype=float)
        heading = np.asarray(ref_heading_rad, dtype=float)
        speed = np.asarray(ref_speed_mps, dtype=float)
        _check_inputs(state, xy, heading, speed, ref_dt_s)
        g = self.speed_gains
        v = state.speed_mps
        xy_list: list[list[float]] = xy.tolist()
        speeds: list[float] = speed.tolist()

        spread_m = max(math.hypot(x - state.x_m, y - state.y_m) for x, y in xy_list)
        stopping = max(speeds) < g.stop_speed_mps or spread_m < g.stop_radius_m
        if stopping and v < g.hold_steer_below_mps:
            steer, e_y, e_psi, kappa = state.steer_rad, 0.0, 0.0, 0.0
        else:
            steer, e_y, e_psi, kappa = self._steer(state, xy_list, float(heading[0]), ref_dt_s)

        if stopping:
            self._integral_mps = 0.0
            v_target = 0.0
            accel = -min(g.stop_decel_mps2, self.params.max_brake_mps2)
        else:
            accel, v_target = self._accel(v, speeds, ref_dt_s)
        self.last_debug = TrackerDebug(e_y, e_psi, kappa, v_target, stopping)
        return Command(accel, steer)

    def _steer(
        self, state: VehicleState, xy: list[list[float]], heading0_rad: float, ref_dt_s: float
    ) -> tuple[float, float, float, float]:
        v = state.speed_mps
        # The ego is about v * ref_dt behind waypoint 0.
        extension_m = 5.0 + 3.0 * v * ref_dt_s
        if self._previews:
            # The preview reaches one tick past the last waypoint, where the path goes on as
            # an arc with its end curvature.
            extension_m += v * self.tick_s
        path = build_path(xy, heading0_rad, extension_m, self._max_curvature_1pm)
        if self._previews:
            steer, e_y, e_h, kappa = self._steer_preview(state, path)
        else:
            steer, e_y, e_h, kappa = self._steer_reactive(state, path)
        max_steer = self.params.max_steer_rad
        return max(-max_steer, min(max_steer, steer)), e_y, e_h, kappa

    def _steer_preview(
        self, state: VehicleState, path: RefPath
    ) -> tuple[float, float, float, float]:
        v = state.speed_mps
        step_m = v * self.tick_s
        here = path.project(state.x_m, state.y_m)
        e_h = math.remainder(state.heading_rad - here.tangent_rad, 2.0 * math.pi)
        e_y = here.lateral_m
        # Curvature over each coming tick, averaged over at least 2 m: a learned plan's
        # centimetre jitter must not read as a bend.
        half_window_m = max(1.0, 0.5 * step_m)
        gains = self.schedule.gain_at(v)
        change = gains[0] * e_y + gains[1] * e_h + gains[2] * state.steer_rad
        kappa_next = 0.0
        for j, gain in enumerate(gains[3:]):
            kappa = path.curvature_at(here.s_m + (j + 0.5) * step_m, half_window_m)
            change += gain * kappa
            if j == 0:
                kappa_next = kappa
        return state.steer_rad - change, e_y, e_h, kappa_next

    def _steer_reactive(
        self, state: VehicleState, path: RefPath
    ) -> tuple[float, float, float, float]:
        p = self.params
        v = state.speed_mps
        here = path.project(state.x_m, state.y_m)
        half_window_m = max(1.0, v * self.tick_s)
        kappa_here = path.curvature_at(here.s_m, half_window_m)
        # Feed-forward for the middle of the coming tick, when the command is half applied.
        kappa_ahead = path.curvature_at(here.s_m + 0.5 * v * self.tick_s, half_window_m)
        # On a bend the body points inside the path tangent by the slip angle.
        beta_ref = math.asin(max(-1.0, min(1.0, p.rear_axle_to_center_m * kappa_here)))
        e_psi = math.remainder(state.heading_rad - (here.tangent_rad - beta_ref), 2.0 * math.pi)
        e_y = here.lateral_m
        k_ey, k_epsi = self.schedule.gain_at(v)
        steer = steer_for_curvature_rad(kappa_ahead, p) - (k_ey * e_y + k_epsi * e_psi)
        return steer, e_y, e_psi, kappa_ahead

    def _accel(self, v: float, speed: list[float], ref_dt_s: float) -> tuple[float, float]:
        g, p, t = self.speed_gains, self.params, self.tick_s
        k = len(speed)
        lead = t  # speed the profile wants at the end of the coming tick
        pos = lead / ref_dt_s - 1.0  # fractional waypoint index of the lead time
        i = min(max(int(math.floor(pos)), 0), k - 1)
        frac = min(max(pos - i, 0.0), 1.0)
        nxt = min(i + 1, k - 1)
        v_target = speed[i] + frac * (speed[nxt] - speed[i])
        # Profile acceleration around the lead time (0 for a one-waypoint trajectory).
        j = min(max(i, 0), k - 2) if k > 1 else 0
        a_ff = (speed[j + 1] - speed[j]) / ref_dt_s if k > 1 else 0.0

        error = v_target - v
        if v < g.start_below_mps and error > 0.0:
            a_ff = max(a_ff, 0.0)  # starting from (near) rest: only the pull onto the profile
        unclipped = (1.0 - g.kp_1ps * t) * a_ff + g.kp_1ps * error
        integral_term = g.ki_1ps2 * self._integral_mps
        accel = unclipped + integral_term
        clipped = max(-p.max_brake_mps2, min(p.max_accel_mps2, accel))
        # Anti-windup: integrate only while the output is not pushed against a limit.
        pushing_limit = clipped != accel and (accel > clipped) == (error > 0.0)
        if abs(error) < g.integral_band_mps and not pushing_limit:
            bound = g.integral_limit_mps2 / max(g.ki_1ps2, 1e-12)
            self._integral_mps = max(-bound, min(bound, self._integral_mps + error * t))
        return clipped, v_target


def _check_inputs(
    state: VehicleState, xy: np.ndarray, heading: np.ndarray, speed: np.ndarray, ref_dt_s: float
) -> None:
    k = len(xy) if xy.ndim == 2 else 0
    if k == 0 or xy.shape != (k, 2) or heading.shape != (k,) or speed.shape != (k,):
        raise ValueError(
            f"reference arrays must be (K, 2), (K,), (K,) with K >= 1; got "
            f"{xy.shape}, {heading.shape}, {speed.shape}"
        )
    # One sum catches NaN and inf anywhere (inf - inf is NaN) at a fraction of isfinite's cost.
    if not math.isfinite(float(xy.sum()) + float(heading.sum()) + float(speed.sum())):
        raise ValueError("reference trajectory holds non-finite (or overflowing) values")
    if not (math.isfinite(ref_dt_s) and ref_dt_s > 0.0):
        raise ValueError(f"ref_dt_s must be > 0, got {ref_dt_s}")
    state.validate()
