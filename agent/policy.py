"""The closed-loop ChauffeurNet driver: render the history, run the model, decode to the world.

Per tick: Rasterizer.render(history) -> (C, H, W) uint8 -> the model without its auxiliary
heads (agent.inference's graph on ONNX Runtime, or the reference forward) -> waypoints_px
(N, 2), heading (relative to the view's up axis), speed -> world frame with the inverse of the
raster transform the frame was drawn with (rotation 0 at inference).

Agent options (the scenario's `agent_options` table), all optional:
  threads       CPU threads of torch and ONNX Runtime, 1..256 (default: OMP_NUM_THREADS,
                which `cosim run` sets to cores / workers in each worker, else 2)
  sample_speed  sample the first waypoint's cell from P_1 (the paper's "Sampling Speed
                Profiles"), seeded by the episode seed; later waypoints follow from the sample
  limit_speed   hard limit: no waypoint-to-waypoint speed above the route's limit + 0.5 m/s
  corridor_m    hard limit, in (0, 50] m: waypoints farther than this from the route
                centreline are moved back onto the corridor's edge
  smooth_lateral  (default true) the waypoints' sideways offsets replaced by a least-squares
                cubic that leaves the ego along its heading (see smooth_lateral)
  past_motion   (default true: the paper's input) false draws only the current pose in the
                past-poses channel, as past-motion dropout does for half the training examples
  stop_sign_state  (aid, default false) true draws each stop sign on the route like a signal
                showing 's' until the ego has made its stop by the judge's own rule, then 'g',
                and clears its line (docs/raster.md, "Stop signs"): the harness telling the
                model whether it has stopped; false draws stop signs as map elements only
  creep         (aid, default false) true turns waypoints that rest ahead of a (nearly)
                standing ego into a creep up to them (waypoint_speeds); false brakes uniformly
  lateral_law   "preview" (default) or "reactive": the tracker's lateral law the waypoints are
                driven with (controllers.tracker); a driver is best judged with the law its
                training data were driven with, which its sidecar records
  inference     "onnx" (default): the inference-only graph (agent.inference) on ONNX Runtime,
                about a third of the reference's cost; "torch": the reference, the trained
                model's own forward in torch. Same outputs within the tolerance of
                docs/performance.md ("Inference"); sample_speed always runs in torch

Defaults are the paper's inputs and outputs; the weights' sidecar (NAME.json, table `policy`)
records the options the weights are driven with, and the scenario's agent_options override it.
Aids are reported separately (docs/policy.md).
"""

from __future__ import annotations

import dataclasses
import os
import time
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import torch
from torch import Tensor

from agent.checkpoint import load_model
from agent.model import ChauffeurNet, _gather_window, _k_plane, area_pool
from agent.onnx_runtime import OnnxChauffeurNet
from controllers.tracker import DEFAULT_LATERAL_LAW, LATERAL_LAWS
from controllers.vehicle import VehicleParams
from cosim.observe.history import History
from cosim.policy.api import Observation, ScenarioContext, Trajectory
from cosim.raster.config import RasterConfig
from cosim.raster.rasterizer import Rasterizer
from cosim.raster.transform import apply, world_from_raster
from cosim.scenario.tomlschema import Limit
from cosim.world.geometry import wrap_angle
from cosim.world.route import EgoRoute
from cosim.world.state import TICK_S

DEFAULT_WEIGHTS = Path(__file__).resolve().parent / "weights" / "default.pt"
SPEED_LIMIT_MARGIN_MPS = 0.5
STOP_TAIL_M = 0.3  # the last two waypoint steps together: less is a trajectory at rest
MIN_STOP_DISTANCE_M = 0.5  # nearer stops are left to the tracker's standstill handling
REST_TOLERANCE_M = 0.1  # waypoints this near the last one have come to rest
CREEP_BELOW_MPS = 0.5  # slower than this, waypoints that rest ahead are a creep up to there
# The tightest turn of the car the harness drives (full steer): bounds sideways offsets.
MAX_CURVATURE_1PM = VehicleParams().max_curvature_1pm
# "onnx": agent.inference's graph on ONNX Runtime (the default); "torch": the reference forward.
INFERENCE_PATHS = ("onnx", "torch")
# Above the cores of the machines the harness runs on (cosim run gives each worker cores /
# workers), far below what crashes: 10^8 threads segfaulted a run; 256 runs both engines.
MAX_THREADS = 256
# Wider than any road's reach from its centreline: a wider corridor clamps nothing.
MAX_CORRIDOR_M = 50.0


# PolicyOptions' true/false fields.
_SWITCHES = (
    "sample_speed",
    "limit_speed",
    "smooth_lateral",
    "past_motion",
    "stop_sign_state",
    "creep",
)


@dataclass(frozen=True)
class PolicyOptions:
    threads: int | None = None  # None: OMP_NUM_THREADS if set (cosim run's workers), else 2
    sample_speed: bool = False
    limit_speed: bool = False
    corridor_m: float | None = None
    # "waypoints": speeds implied by the waypoint spacing, so the tracker gets a trajectory
    # whose timing agrees with its geometry; "head": the meta-prediction's speed output.
    speed_from: str = "waypoints"
    # Replace the waypoints' sideways offsets by a least-squares fit that leaves the ego along
    # its heading (smooth_lateral); False passes the arg-max cells through as they are.
    smooth_lateral: bool = True
    # False: the past-poses channel holds only the current pose, as in the half of the training
    # examples drawn with past-motion dropout.
    past_motion: bool = True
    # Aids, off by default: each hands the model something the paper's inputs do not hold.
    stop_sign_state: bool = False
    creep: bool = False
    # The tracker's lateral law (controllers.tracker): the controls layer, not an aid. The
    # law the expert data were driven with is the one the model learned its motion under.
    lateral_law: str = DEFAULT_LATERAL_LAW
    # Which engine runs the model: not a driving option, the outputs are the same.
    inference: str = "onnx"

    # The number options' bounds: a scenario's are checked with their line when the file is
    # validated (cosim.scenario.tomlschema reads LIMITS), any other source's (a sidecar) here.
    LIMITS: ClassVar[dict[str, Limit]] = {
        "threads": Limit(1, MAX_THREADS),
        "corridor_m": Limit(0.0, MAX_CORRIDOR_M, lo_open=True, unit="m"),
    }

    def __post_init__(self) -> None:
        # A sidecar's `policy` table is read into this too: a switch that is no true/false
        # (1, "no") would be taken for its truth value without a word.
        for name in _SWITCHES:
            value = getattr(self, name)
            if not isinstance(value, bool):
                raise ValueError(f"agent_options.{name}: expected true or false, got {value!r:.40}")
        if self.threads is not None and (
            isinstance(self.threads, bool) or not isinstance(self.threads, int)
        ):
            raise ValueError(
                f"agent_options.threads: expected an integer, got {self.threads!r:.40}"
            )
        corridor = self.corridor_m
        if corridor is not None and (
            isinstance(corridor, bool) or not isinstance(corridor, (int, float))
        ):
            raise ValueError(f"agent_options.corridor_m: expected a number, got {corridor!r:.40}")
        if self.speed_from not in ("waypoints", "head"):
            raise ValueError("agent_options.speed_from must be 'waypoints' or 'head'")
        if self.lateral_law not in LATERAL_LAWS:
            raise ValueError(
                f"agent_options.lateral_law must be one of {', '.join(map(repr, LATERAL_LAWS))}"
            )
        if self.inference not in INFERENCE_PATHS:
            raise ValueError(
                f"agent_options.inference must be one of {', '.join(map(repr, INFERENCE_PATHS))}"
            )
        for name, limit in self.LIMITS.items():
            value = getattr(self, name)
            if value is not None and not limit.holds(value):  # holds() is False for nan, inf
                raise ValueError(
                    f"agent_options.{name}: expected a number in {limit.describe()}, got {value!r}"
                )

    def check(self) -> tuple[str, str] | None:
        """Options that cannot both hold (a scenario's are named with their line by
        cosim.scenario.tomlschema, which calls this; from_dict raises for the others)."""
        if self.creep and self.speed_from == "head":
            # creep reshapes the speeds taken from the waypoints (waypoint_speeds), which
            # speed_from = "head" replaces by the model's own: the aid would do nothing
            return "creep", (
                "the creep aid shapes the speeds taken from the waypoints, and speed_from = "
                "'head' takes the model's speed output instead: it would do nothing (drop one)"
            )
        return None

    @staticmethod
    def from_dict(data: dict[str, Any], base: PolicyOptions | None = None) -> PolicyOptions:
        """base (default: the defaults) with the entries of data replaced."""
        names = {f.name for f in fields(PolicyOptions)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise ValueError(
                f"chauffeurnet: unknown agent_options {unknown} (known: {', '.join(sorted(names))})"
            )
        options = dataclasses.replace(base or PolicyOptions(), **data)
        problem = options.check()
        if problem:
            raise ValueError(f"agent_options.{problem[0]}: {problem[1]}")
        return options

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


# ---------------------------------------------------------------- decoding and hard limits


def waypoint_speeds(
    ego_xy_m: np.ndarray,
    xy_m: np.ndarray,
    dt_s: float,
    ego_speed_mps: float | None = None,
    creep: bool = False,
) -> np.ndarray:
    """(K,) speeds at p_1 .. p_K (every dt_s) implied by the waypoints' geometry, without the
    waypoint-to-waypoint noise of a learned planner that would jerk the tracker around.

    Waypoints that come to rest (the last two steps cover under STOP_TAIL_M together) are a
    stop at their arc length d: with the ego's speed v known the profile brakes uniformly,
    a = -v^2 / (2 d), so that the tracker stops where the model stops; a (nearly) standing ego
    (below CREEP_BELOW_MPS) gets the speeds of the waypoints' own spacing (braking from v would
    be no move at all), or with `creep` (an aid, off by default) a triangle of speeds that
    covers d by the time the waypoints rest. Otherwise: a
    constant-acceleration fit s(t) = v0 t + a t^2 / 2 to the arc length along ego, p_1 .. p_K
    (a fit through a stop would overshoot it by a metre or two).
    """
    points = np.vstack([np.asarray(ego_xy_m, float)[None], xy_m])
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    t = dt_s * np.arange(len(points))
    at_rest = len(xy_m) >= 3 and s[-1] - s[-3] < STOP_TAIL_M and s[-1] > MIN_STOP_DISTANCE_M
    if ego_speed_mps is not None and at_rest:
        v, d = max(float(ego_speed_mps), 0.0), float(s[-1])
        if v >= CREEP_BELOW_MPS:
            return np.maximum(v - v * v / (2.0 * d) * t[1:], 0.0)
        if not creep:
            # A (nearly) standing ego whose waypoints move d ahead and rest: braking from v
            # would be no move at all, against what the waypoints say. Their own spacing gives
            # the speeds (the model's trajectory as drawn: a slow start, a short move up).
            return np.maximum(np.diff(s) / dt_s, 0.0)
        # The creep aid: a triangle of speeds that covers d by the time the waypoints rest.
        k_rest = int(np.argmax(s >= d - REST_TOLERANCE_M))
        t_rest = max(float(t[k_rest]), 2.0 * dt_s)
        peak = 2.0 * d / t_rest
        return np.maximum(peak * (1.0 - np.abs(2.0 * t[1:] / t_rest - 1.0)), 0.0) * (t[1:] < t_rest)
    design = np.stack([t, 0.5 * t * t], axis=1)[1:]  # s(0) = 0 by construction
    (v0, a), *_ = np.linalg.lstsq(design, s[1:], rcond=None)
    return np.maximum(v0 + a * t[1:], 0.0)


def smooth_lateral(
    xy_m: np.ndarray,
    ego_xy_m: np.ndarray,
    ego_heading_rad: float,
    max_curvature_1pm: float = MAX_CURVATURE_1PM,
) -> np.ndarray:
    """Waypoints (K, 2) with their sideways offsets in the ego frame replaced by the
    least-squares cubic in the forward offset x, l(x) = b2 x^2 + b3 x^3: it leaves the ego at
    its position along its heading, l(0) = l'(0) = 0. Forward offsets are kept (made
    non-decreasing and non-negative: the ego does not reverse), so stops and speeds are
    untouched. Each offset is then bounded by what full steer reaches from the heading within
    x: |l| <= kappa_max x^2 / 2, never below the exact reach (1 - cos(kappa_max x)) / kappa_max.

    Why: arg-max cells on a 0.4 m grid put the first waypoints a few tenths of a metre off a
    smooth line; the tracker extrapolates the path back to the ego along the circle through
    the first three waypoints, and such noise turns that circle into an S whose heading and
    offset errors cancel in the steering law, so a car 0.4 m off the lane centre stays there
    although the waypoints lead back to it. A function of x, not of time: waypoints bunched at
    a stop (equal x) get equal offsets, where a fit in time stacked them sideways into a path
    at right angles to the lane that steered the braking car to full lock.
    """
    c, s = np.cos(ego_heading_rad), np.sin(ego_heading_rad)
    d = np.asarray(xy_m, dtype=float) - np.asarray(ego_xy_m, dtype=float)[None, :]
    # The ego never reverses: a cell a few centimetres behind the one before it (waypoints
    # around a stop) would fold the path back on itself.
    forward = np.maximum.accumulate(np.maximum(d[:, 0] * c + d[:, 1] * s, 0.0))
    left = -d[:, 0] * s + d[:, 1] * c
    fitted = np.zeros_like(left)
    reach_m = float(forward[-1])
    if reach_m > 1e-6:
        u = forward / reach_m  # scaled to [0, 1] for a well-conditioned fit
        design = np.stack([u * u, u * u * u], axis=1)
        coeffs, *_ = np.linalg.lstsq(design, left, rcond=None)
        bound = 0.5 * max_curvature_1pm * forward * forward
        fitted = np.clip(design @ coeffs, -bound, bound)
    return np.asarray(ego_xy_m, dtype=float)[None, :] + np.stack(
        [forward * c - fitted * s, forward * s + fitted * c], axis=1
    )


def world_from_prediction(
    waypoints_px: np.ndarray,
    heading_view_rad: np.ndarray,
    ego_xy_m: np.ndarray,
    ego_heading_rad: float,
    config: RasterConfig,
) -> tuple[np.ndarray, np.ndarray]:
    """(N, 2) raster (u, v) and (N,) view-relative headings -> world xy_m (N, 2), heading_rad."""
    xy_m = apply(world_from_raster(ego_xy_m, ego_heading_rad, config), waypoints_px)
    return xy_m, wrap_angle(np.asarray(heading_view_rad, dtype=float) + ego_heading_rad)


def clamp_to_corridor(xy_m: np.ndarray, route: EgoRoute, corridor_m: float) -> np.ndarray:
    """Waypoints (N, 2) farther than corridor_m from the route centreline, moved along the
    line to their closest centreline point onto the corridor's edge."""
    out = np.array(xy_m, dtype=float)
    s_hint = None
    for i, p in enumerate(out):
        s, lateral_m, _ = route.project(p, s_hint=s_hint)
        s_hint = s
        if abs(lateral_m) > corridor_m:
            closest = route.point_at(s)
            out[i] = closest + (p - closest) * (corridor_m / abs(lateral_m))
    return out


def limit_speed(
    xy_m: np.ndarray,
    speed_mps: np.ndarray,
    ego_xy_m: np.ndarray,
    route: EgoRoute,
    dt_s: float,
    margin_mps: float = SPEED_LIMIT_MARGIN_MPS,
) -> tuple[np.ndarray, np.ndarray]:
    """Slow the trajectory to the route's speed limit (+ margin) without changing its path.

    Waypoints slide back along the polyline ego -> p_1 -> ... -> p_N: arc position
    a_k = min(a_k(original), a_{k-1} + v_max(p_k) dt), so a trajectory that already keeps the
    limit is unchanged and one that stops keeps its stopping point.
    """
    path = np.vstack([np.asarray(ego_xy_m, dtype=float)[None, :], xy_m])  # (N + 1, 2)
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])
    new_arc = np.empty(len(xy_m))
    v_max = np.empty(len(xy_m))
    previous, s_hint = 0.0, None
    for k, p in enumerate(xy_m):
        s, _, _ = route.project(p, s_hint=s_hint)
        s_hint = s
        v_max[k] = route.speed_limit_at(s) + margin_mps
        previous = min(arc[k + 1], previous + v_max[k] * dt_s)
        new_arc[k] = previous
    out = np.column_stack(
        [np.interp(new_arc, arc, path[:, 0]), np.interp(new_arc, arc, path[:, 1])]
    )
    return out, np.minimum(speed_mps, v_max)


# ---------------------------------------------------------------- sampled speed profile


def infer_sampled(
    model: ChauffeurNet, frame: Tensor, generator: torch.Generator | None
) -> tuple[Tensor, Tensor, Tensor]:
    """Like model.infer at batch 1, but the first waypoint's cell is drawn from P_1 (the spatial
    softmax) instead of its arg-max; later cells are arg-maxes given the memory of that draw.

    frame (1, C, H, W) uint8 -> waypoints_px (1, N, 2), heading (1, N), speed (1, N).
    Mirrors ChauffeurNet.forward and AgentRNN.forward; generator None takes the arg-max at k = 1
    too, which must reproduce model.infer exactly (tested).
    """
    cfg, rnn = model.cfg, model.agent_rnn
    with torch.inference_mode():
        x = model.normalize(frame)  # (1, C, H, W)
        features = model.feature_net(x)  # (1, Cf, h, w)
        s = cfg.output_stride
        box0 = area_pool(x[:, cfg.ego_box_channel] > 0, s).unsqueeze(1)  # (1, 1, h, w)
        _, _, h, w = features.shape
        f_part = rnn.in_features(features)
        memory, box_prev = torch.zeros_like(box0), box0
        cells, metas = [], []
        for k in range(1, rnn.n + 1):
            state = torch.cat([memory, box_prev, _k_plane(box0, k, rnn.n)], dim=1)
            z = torch.relu(f_part + rnn.in_state(state))
            for conv in rnn.body:
                z = torch.relu(z + conv(z))
            logits = rnn.heads(z)  # (1, 2, h, w)
            flat_logits = logits[:, 0].flatten(1)  # (1, h * w)
            if k == 1 and generator is not None:
                probs = torch.softmax(flat_logits.double(), dim=1)
                flat = torch.multinomial(probs, 1, generator=generator)[:, 0]  # (1,)
            else:
                flat = flat_logits.argmax(dim=1)
            cell = torch.stack([flat // w, flat % w], dim=1)  # (1, 2) row, col
            window = _gather_window(z, cell, rnn.crop + 2)
            local = torch.relu(rnn.meta_conv(window)).flatten(1)
            metas.append(rnn.meta_fc(torch.cat([local, z.mean(dim=(2, 3))], dim=1)))  # (1, 4)
            memory = memory.clone()
            memory.view(1, -1)[0, flat] += 1.0
            box_prev = torch.sigmoid(logits[:, 1]).unsqueeze(1)
            cells.append(cell)
        meta = torch.stack(metas, 1)  # (1, N, 4)
        waypoints_px = (torch.stack(cells, 1).flip(-1).float() + torch.sigmoid(meta[..., :2])) * s
        return waypoints_px, meta[..., 2], meta[..., 3]


# ---------------------------------------------------------------- the policy


class ChauffeurNetPolicy:
    name = "chauffeurnet"
    drives_itself = False

    def __init__(
        self,
        model: ChauffeurNet,
        raster: RasterConfig,
        weights: str,
        weights_options: PolicyOptions | None = None,
    ) -> None:
        self.model = model.eval()
        self.raster = raster
        self.weights = weights
        # The options the weights are driven with (their sidecar's `policy` table).
        self.weights_options = weights_options or PolicyOptions()
        self.options = self.weights_options
        self._context: ScenarioContext | None = None
        self._rasterizer: Rasterizer | None = None
        self._history: History | None = None  # only when observations carry none
        self._generator: torch.Generator | None = None
        # The ONNX Runtime path (options.inference = "onnx"), made at the first reset that
        # asks for it; the graph is built from self.model as it is then.
        self._onnx: OnnxChauffeurNet | None = None
        self._graph_key: str | None = None
        # Seconds spent in the last act(): render, infer, decode (for `cosim bench model`).
        self.last_times_s: tuple[float, float, float] = (0.0, 0.0, 0.0)
        # The input frame of the last act(), (C, H, W) uint8, as the model saw it (for
        # `cosim render`); the rasterizer may draw the next one into the same buffer.
        self.last_frame: np.ndarray | None = None

    @property
    def lateral_law(self) -> str:
        """The tracker's lateral law for this run (the harness reads it after reset)."""
        return self.options.lateral_law

    @staticmethod
    def from_weights(path: str | Path | None) -> ChauffeurNetPolicy:
        """Load a checkpoint (NAME.pt + NAME.json); None means the shipped default weights."""
        weights = Path(path) if path is not None else DEFAULT_WEIGHTS
        if not weights.is_file():
            if path is None:
                raise FileNotFoundError(
                    f"no shipped ChauffeurNet weights at {weights}: produce them with "
                    f"`cosim train --data DATA --out RUN` and copy RUN/model.pt and "
                    f"RUN/model.json to {weights} and {weights.with_suffix('.json')}; "
                    f"or name a file: --agent chauffeurnet:PATH"
                )
            raise FileNotFoundError(f"ChauffeurNet weights not found: {weights}")
        model, raster, meta = load_model(weights)
        # The options the weights are driven with (load_model checked the table).
        recorded = PolicyOptions.from_dict(dict(meta.get("policy") or {}))
        return ChauffeurNetPolicy(model, raster, str(weights), recorded)

    def reset(self, context: ScenarioContext) -> None:
        self.options = PolicyOptions.from_dict(dict(context.agent_options), self.weights_options)
        threads = self.options.threads or int(os.environ.get("OMP_NUM_THREADS", 2))
        torch.set_num_threads(threads)
        self._onnx = None
        if self.options.inference == "onnx" and not self.options.sample_speed:
            self._onnx = OnnxChauffeurNet(self.model, threads, self._graph_key)
            self._graph_key = self._onnx.key
        self._context = context
        self._rasterizer = Rasterizer(
            context.roadmap,
            context.route,
            self.raster,
            context.ego_dims.length_m,
            context.ego_dims.width_m,
            stop_sign_state=self.options.stop_sign_state,
        )
        self._history = History(self.raster)
        self._generator = None
        if self.options.sample_speed:
            self._generator = torch.Generator().manual_seed(int(context.seed))

    def act(self, observation: Observation) -> Trajectory:
        if self._rasterizer is None or self._context is None:
            raise RuntimeError("ChauffeurNetPolicy.act before reset")
        t0 = time.perf_counter()
        history = observation.history
        if history is None:
            history = self._history
            history.push(observation.snapshot, observation.ego)
        # The harness applied the scenario's ablation: the context's map and route carry no
        # ablated stop signs, the observations no ablated vehicles.
        frame = self._rasterizer.render(
            history, past_dropout=not self.options.past_motion
        )  # (C, H, W) uint8
        self.last_frame = frame
        t1 = time.perf_counter()
        if self._onnx is not None:
            wp, heading, speed = self._onnx(frame)
        else:
            wp, heading, speed = self._infer_torch(frame)
        t2 = time.perf_counter()
        trajectory = self._decode(
            history.ego.xy_m, history.ego.heading_rad, history.ego.speed_mps, wp, heading, speed
        )
        self.last_times_s = (t1 - t0, t2 - t1, time.perf_counter() - t2)
        return trajectory

    def _infer_torch(self, frame: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The reference: (C, H, W) uint8 -> waypoints_px (N, 2), heading (N,), speed (N,)."""
        batch = torch.from_numpy(frame).unsqueeze(0)  # (1, C, H, W), no copy
        if self._generator is not None:
            wp, heading, speed = infer_sampled(self.model, batch, self._generator)
        else:
            # model.infer without its per-call eval()/train() walk over the module tree: the
            # policy's model stays in eval mode.
            with torch.inference_mode():
                out = self.model(batch, with_perception=False, with_road=False)
            wp, heading, speed = out.waypoints_px, out.heading, out.speed
        return wp[0].numpy(), heading[0].numpy(), speed[0].numpy()

    def _decode(
        self,
        ego_xy_m: np.ndarray,
        ego_heading_rad: float,
        ego_speed_mps: float,
        waypoints_px: np.ndarray,
        heading_view_rad: np.ndarray,
        speed_mps: np.ndarray,
    ) -> Trajectory:
        xy_m, heading_rad = world_from_prediction(
            waypoints_px.astype(float), heading_view_rad, ego_xy_m, ego_heading_rad, self.raster
        )
        if self.options.smooth_lateral and len(xy_m) >= 3:
            xy_m = smooth_lateral(xy_m, ego_xy_m, ego_heading_rad)
        if self.options.speed_from == "waypoints":
            speed_mps = waypoint_speeds(ego_xy_m, xy_m, TICK_S, ego_speed_mps, self.options.creep)
        speed = np.maximum(speed_mps.astype(float), 0.0)  # the ego never reverses here
        route = self._context.route
        if self.options.corridor_m is not None:
            xy_m = clamp_to_corridor(xy_m, route, self.options.corridor_m)
        if self.options.limit_speed:
            xy_m, speed = limit_speed(xy_m, speed, ego_xy_m, route, TICK_S)
        return Trajectory(xy_m, heading_rad, speed, TICK_S)
