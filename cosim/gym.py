"""A Gymnasium environment over the Simulation: one variation of a scenario file, the ego driven
by the agent's actions through the harness's own tracker and bicycle model.

    env = cosim.gym.CosimEnv("scenarios.toml", "red_light_west__depart_speed_mps-10.0")
    env = gymnasium.make("cosim/ClosedLoop-v0", scenario_file=..., variation=...)

Observation, a Dict: "raster" the (C, H, W) uint8 frame the model sees (cosim.raster, drawn from
the history after the scenario's perception model and ablations); "ego" the ego's state,
EGO_FIELDS in float64. Action: with action="trajectory" (the default) a Box (K, 2) of waypoints
in the ego's frame (forward, left; m), one every 0.2 s tick, K = the raster's n_waypoints, their
headings and speeds implied by the waypoints; with action="controls" a Box (2,) of acceleration
(m/s^2) and front-wheel steer (rad) within the vehicle's limits, applied without the tracker.
lateral_law names the tracker's lateral law for waypoints ("preview", the default, or
"reactive"; docs/controllers.md).
Reward and termination come from the harness's own metrics (cosim.metrics.evaluate) on the
episode so far (each tick's route position projected once, kept in a RouteTrack):
RewardWeights per metre of route progress, per collision, second off the road, red-light
violation and for completing the route; a collision, leaving the road, running a red
light or completing the route terminates, the scenario's duration (or losing the ego) truncates.
`info` holds the tick, its time, the events new at this tick (as results.json writes them), the
metrics and the outcome so far. Seeded: reset(seed=s) runs SUMO and perception with seed s (the
scenario's own seed when never seeded); two resets with one seed give identical observations.

libsumo runs one simulation per process: resetting an env ends the episode of any other, and
an env whose simulation another start in the process replaced (a `cosim run` job, a
Simulation) refuses to step. Misuse is refused with a ValueError, TypeError or RuntimeError
naming what is expected: an action of another shape, not finite or outside the action space,
reset options (there are none), a seed outside SUMO's range, pickling; a bad scenario file is
a ConfigError naming the file, checked as `cosim run` checks it.
"""

from __future__ import annotations

import fnmatch
import math
import operator
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
except ImportError as exc:  # an optional extra
    raise ImportError("cosim.gym needs gymnasium: pip install 'cosim[gym]'") from exc

from controllers.tracker import DEFAULT_LATERAL_LAW, lateral_weights
from controllers.vehicle import Command, VehicleParams
from cosim.loop.simulation import Simulation
from cosim.metrics import evaluate
from cosim.metrics.view import RouteTrack
from cosim.policy.api import Trajectory
from cosim.raster.config import RasterConfig
from cosim.raster.montage import composite
from cosim.raster.rasterizer import Rasterizer
from cosim.scenario.placement import route_for
from cosim.scenario.validate import validate_variation
from cosim.scenario.variations import Variation, load_scenarios
from cosim.world.geometry import wrap_angle
from cosim.world.roadmap import RoadMap
from cosim.world.state import TICK_S, EgoState

ENV_ID = "cosim/ClosedLoop-v0"
EGO_FIELDS = ("x_m", "y_m", "heading_rad", "speed_mps", "accel_mps2", "steer_rad", "yaw_rate_radps")
ACTIONS = ("trajectory", "controls")
FORWARD_M = (-5.0, 60.0)  # waypoint bounds in the ego frame: 2 s at the car's 30 m/s top speed
LEFT_M = (-20.0, 20.0)
OFF_NET_M = 1000.0  # how far beyond the net's extent the ego's position may be observed
MAX_SEED = 2**31 - 1  # SUMO's seeds are signed 32-bit
_ROUNDING = 1e-6
_MIN_STEP_M = 1e-3  # a waypoint nearer its predecessor keeps the heading before it

_holder: CosimEnv | None = None  # the env whose simulation libsumo runs now


@dataclass(frozen=True)
class RewardWeights:
    progress_per_m: float = 0.1
    collision: float = -10.0
    off_road_per_s: float = -1.0
    red_light: float = -10.0
    route_complete: float = 10.0


def pick_variation(variations: list[Variation], which: int | str) -> Variation:
    """By index, exact name, or the first name matching a glob."""
    if not isinstance(which, str):
        # an int or numpy integer; not a bool, nor a float that would be cut to one
        if isinstance(which, bool) or not hasattr(which, "__index__"):
            raise TypeError(f"variation {which!r}: expected an index (int) or a name (str)")
        which = operator.index(which)
        if not 0 <= which < len(variations):
            raise ValueError(f"variation {which}: the file has variations 0..{len(variations) - 1}")
        return variations[which]
    hits = [v for v in variations if v.name == which] or [
        v for v in variations if fnmatch.fnmatchcase(v.name, which)
    ]
    if not hits:
        names = ", ".join(v.name for v in variations[:10])
        raise ValueError(f"variation {which!r}: no variation matches (have: {names})")
    return hits[0]


def trajectory_in_world(waypoints_ego_m: np.ndarray, ego: EgoState, dt_s: float) -> Trajectory:
    """Waypoints (K, 2) in the ego frame (forward, left) -> a world-frame Trajectory whose
    headings follow the path and whose speeds are the spacing over dt_s."""
    w = np.asarray(waypoints_ego_m, dtype=float).reshape(-1, 2)
    c, s = math.cos(ego.heading_rad), math.sin(ego.heading_rad)
    xy = np.asarray(ego.xy_m, dtype=float) + np.stack(
        [w[:, 0] * c - w[:, 1] * s, w[:, 0] * s + w[:, 1] * c], axis=1
    )
    steps = np.diff(np.vstack([np.asarray(ego.xy_m, dtype=float)[None], xy]), axis=0)
    length = np.linalg.norm(steps, axis=1)
    heading = np.empty(len(xy))
    previous = float(ego.heading_rad)
    for k, (dx, dy) in enumerate(steps):
        previous = math.atan2(dy, dx) if length[k] >= _MIN_STEP_M else previous
        heading[k] = previous
    return Trajectory(xy, heading, length / dt_s, dt_s)


class CosimEnv(gymnasium.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 1.0 / TICK_S}

    def __init__(
        self,
        scenario_file: str | Path,
        variation: int | str = 0,
        *,
        action: str = "trajectory",
        raster: RasterConfig | None = None,
        reward: RewardWeights | None = None,
        vehicle: VehicleParams | None = None,
        render_mode: str | None = None,
        lateral_law: str = DEFAULT_LATERAL_LAW,
    ) -> None:
        lateral_weights(lateral_law)  # an unknown law: ValueError naming the known ones
        if action not in ACTIONS:
            raise ValueError(f"action {action!r}: expected one of {', '.join(ACTIONS)}")
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode {render_mode!r}: expected None or 'rgb_array'")
        self.variation = pick_variation(load_scenarios(Path(scenario_file)), variation)
        # what `cosim run` checks before it starts SUMO: a bad net, route or actor is a
        # ConfigError naming the file here, not a SUMO failure (or a wrong episode) at reset
        validate_variation(self.variation, [], Path(scenario_file))
        self.action_kind = action
        self.lateral_law = lateral_law
        self.raster_config = raster or RasterConfig()
        self.weights = reward or RewardWeights()
        self.vehicle = vehicle or VehicleParams()
        self.render_mode = render_mode
        self.roadmap = RoadMap.load(self.variation.net_path)  # kept across resets
        route = route_for(self.variation, self.roadmap)
        v = self.vehicle
        self.rasterizer = Rasterizer(self.roadmap, route, self.raster_config, v.length_m, v.width_m)
        c = self.raster_config
        self.observation_space = spaces.Dict(
            {
                "raster": spaces.Box(0, 255, (c.n_channels, c.height_px, c.width_px), np.uint8),
                "ego": spaces.Box(*self._ego_bounds(), dtype=np.float64),
            }
        )
        if action == "trajectory":
            low = np.tile(np.array([FORWARD_M[0], LEFT_M[0]], np.float32), (c.n_waypoints, 1))
            high = np.tile(np.array([FORWARD_M[1], LEFT_M[1]], np.float32), (c.n_waypoints, 1))
            self.action_space = spaces.Box(low, high, dtype=np.float32)
        else:
            low = np.array([-v.max_brake_mps2, -v.max_steer_rad], np.float32)
            high = np.array([v.max_accel_mps2, v.max_steer_rad], np.float32)
            self.action_space = spaces.Box(low, high, dtype=np.float32)
        self._work = tempfile.TemporaryDirectory(prefix="cosim-gym-")
        self.sim: Simulation | None = None
        self._no_episode = "no episode has started"  # why step() has no simulation
        self._raster: np.ndarray | None = None
        self._metrics: dict[str, float] = {}
        self._route_track: RouteTrack | None = None
        self._events_seen: set[tuple[str, float]] = set()

    def _ego_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """EGO_FIELDS' bounds: the net's extent (with room to leave it), angles wrapped, the
        car's limits (a start may be faster than its top speed: it slows down to it)."""
        v = self.vehicle
        x0, y0, x1, y1 = self.roadmap.net.getBoundary()
        top = max(v.max_speed_mps, self.variation.scenario.ego.depart_speed_mps)
        yaw = math.pi / TICK_S  # a heading change of at most pi per tick
        low = [x0 - OFF_NET_M, y0 - OFF_NET_M, -math.pi, 0.0, -v.max_brake_mps2, -v.max_steer_rad]
        high = [x1 + OFF_NET_M, y1 + OFF_NET_M, math.pi, top, v.max_accel_mps2, v.max_steer_rad]
        # the bicycle model's realised values can pass its limits by a rounding error
        return np.array([*low, -yaw]) - _ROUNDING, np.array([*high, yaw]) + _ROUNDING

    # ---------------------------------------------------------------- episodes
    def _run_seed(self, seed: int | None) -> int:
        if seed is not None:
            return int(seed)
        if self._np_random is None:  # never seeded: the scenario's own seed
            return int(self.variation.scenario.seed)
        return int(self.np_random.integers(0, MAX_SEED))

    def _end_simulation(self, why: str = "the episode was ended") -> None:
        global _holder
        if self.sim is not None:
            self.sim.close()
            self.sim = None
            self._no_episode = why
        if _holder is self:
            _holder = None

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        global _holder
        # checked before gymnasium seeds np_random: a refused reset changes nothing
        if isinstance(seed, int) and not isinstance(seed, bool) and not 0 <= seed <= MAX_SEED:
            raise ValueError(f"seed {seed}: SUMO takes seeds 0..{MAX_SEED}")
        if options is not None and (not isinstance(options, dict) or options):
            # none are read: a key given would be ignored without a word
            raise ValueError(f"options {options!r}: CosimEnv.reset takes none (None or {{}})")
        super().reset(seed=seed)
        run_seed = self._run_seed(seed)
        self._end_simulation()
        if _holder is not None:  # one libsumo simulation per process
            _holder._end_simulation(
                "another CosimEnv's reset ended this env's episode (libsumo runs one "
                "simulation per process)"
            )
        sim = Simulation(
            self.variation,
            Path(self._work.name),
            seed=run_seed,
            vehicle=self.vehicle,
            history_config=self.raster_config,
            roadmap=self.roadmap,
        )
        sim.use_lateral_law(self.lateral_law)
        try:
            sim.start()
            sim.observe()
        except BaseException:
            sim.close()  # a failed start leaves no half-started episode to step
            raise
        self.sim, _holder = sim, self
        self._metrics, self._events_seen = {}, set()
        self._route_track = RouteTrack(sim.log.route)  # the judge projects each tick once
        _, info = self._judge()
        return self._observation(), info

    def step(
        self, action: np.ndarray
    ) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        sim = self.sim
        if sim is None:
            raise RuntimeError(f"{self._no_episode}: reset() first")
        if sim.done:
            raise RuntimeError(f"the episode has ended ({sim.ended_by}): reset() first")
        if not sim.session.current:  # stepping would move the other simulation's ego
            self._end_simulation()
            raise RuntimeError(
                "another SUMO simulation started in this process replaced this env's "
                "(libsumo runs one at a time): reset() first"
            )
        sim.propagate(self._command(self._checked_action(action)))
        sim.observe()
        reward, info = self._judge()
        m = self._metrics
        decided = any((m.get(k) or 0.0) > 0.0 for k in ("collisions", "off_road_s"))
        decided |= (m.get("red_light_violations") or 0.0) > 0.0
        decided |= (m.get("route_complete") or 0.0) > 0.0 or sim.ended_by == "route_complete"
        terminated = bool(decided)
        truncated = bool(sim.done and not terminated)
        return self._observation(), reward, terminated, truncated, info

    def _checked_action(self, action: Any) -> np.ndarray:
        """The action as float64 of the space's shape, finite and within its bounds, else a
        ValueError saying what is expected: another shape would be reshaped into other
        waypoints, and a value outside the space would be driven without a word."""
        space = self.action_space
        if self.action_kind == "trajectory":
            expected = f"{space.shape}: (forward, left) metres of each waypoint in the ego frame"
        else:
            expected = f"{space.shape}: acceleration m/s^2 and front-wheel steer rad"
        try:
            a = np.asarray(action)
        except ValueError as exc:  # a ragged list
            raise ValueError(f"action: expected numbers of shape {expected} ({exc})") from exc
        if a.dtype.kind not in "iuf":
            raise ValueError(f"action: expected numbers of shape {expected}, got dtype {a.dtype}")
        if a.shape != space.shape:
            raise ValueError(f"action: expected shape {expected}, got {a.shape}")
        a = a.astype(np.float64)
        if not np.isfinite(a).all():
            at = tuple(int(i) for i in np.argwhere(~np.isfinite(a))[0])
            raise ValueError(f"action{list(at)} is {a[at]}: expected finite numbers")
        single = a.astype(np.float32)  # the space's own precision: its bounds are float32
        outside = (single < space.low) | (single > space.high)
        if outside.any():
            at = tuple(int(i) for i in np.argwhere(outside)[0])
            raise ValueError(
                f"action{list(at)} = {a[at]:g} is outside the action space "
                f"[{space.low[at]:g}, {space.high[at]:g}]: clip it first "
                "(gymnasium.wrappers.ClipAction)"
            )
        return a

    def _command(self, action: np.ndarray) -> Trajectory | Command:
        if self.action_kind == "controls":
            accel, steer = (float(x) for x in action.reshape(2))
            return Command(accel, steer)
        return trajectory_in_world(action, self.sim.ego, TICK_S)

    # ---------------------------------------------------------------- what the agent gets
    def _observation(self) -> dict[str, np.ndarray]:
        sim = self.sim
        scenario = self.variation.scenario
        self._raster = self.rasterizer.render(sim.history, ablation=scenario.ablation)
        ego = sim.ego
        state = [*np.asarray(ego.xy_m, dtype=float), wrap_angle(ego.heading_rad)]
        state += [ego.speed_mps, ego.accel_mps2, ego.steer_rad, ego.yaw_rate_radps]
        return {"raster": self._raster.copy(), "ego": np.array(state, dtype=np.float64)}

    def _judge(self) -> tuple[float, dict[str, Any]]:
        """The harness's metrics on the episode so far: this tick's reward and info."""
        sim = self.sim
        result = evaluate(sim.log, self._route_track)
        now = {k: float(v or 0.0) for k, v in result.metrics.items()}
        before = self._metrics

        def delta(name: str) -> float:
            return now.get(name, 0.0) - before.get(name, 0.0) if before else 0.0

        w = self.weights
        reward = (
            w.progress_per_m * delta("progress_m")
            + w.collision * delta("collisions")
            + w.off_road_per_s * delta("off_road_s")
            + w.red_light * delta("red_light_violations")
            + w.route_complete * delta("route_complete")
        )
        self._metrics = now
        new = [e for e in result.events if (e.kind, e.time_s) not in self._events_seen]
        self._events_seen |= {(e.kind, e.time_s) for e in new}
        info = {
            "tick": sim.tick,
            "time_s": sim.tick * TICK_S,
            "events": [e.to_dict() for e in new],
            "metrics": dict(result.metrics),
            "outcome": result.outcome,
            "ended_by": sim.ended_by if sim.done else None,
        }
        return float(reward), info

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array" or self._raster is None:
            return None
        return composite(self._raster, self.raster_config)[..., ::-1].copy()  # BGR -> RGB

    def close(self) -> None:
        self._end_simulation()
        self._no_episode = "the env was closed"
        self._work.cleanup()
        super().close()

    def __getstate__(self) -> dict[str, Any]:
        # a copy would share the one libsumo simulation and the work folder with this env
        raise TypeError(
            "a CosimEnv cannot be pickled or copied: it holds the process's SUMO simulation; "
            "make one in each process from its arguments (gymnasium.make, a vector env's "
            "env_fns)"
        )


def register() -> None:
    """Make ENV_ID known to gymnasium.make (done when this module is imported)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="cosim.gym:CosimEnv")


register()
