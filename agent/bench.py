"""CPU timing of ChauffeurNet's parts at batch 1 and of the whole closed-loop policy per tick.

.venv/bin/python -m agent.bench --preset default --threads 2   (model parts only)
.venv/bin/cosim bench model [--json]     (parts + policy on a real scene, reference vs fast path)
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
import torch

from agent.checkpoint import raster_config_for
from agent.config import ModelConfig
from agent.model import ChauffeurNet, area_pool
from cosim.bench.scene_record import SceneTick, record_scene
from cosim.paths import DENSE_GRID_SCENE
from cosim.policy.api import ScenarioContext
from cosim.world.episode import EpisodeLog
from cosim.world.state import TICK_S

if TYPE_CHECKING:
    from agent.policy import ChauffeurNetPolicy

POLICY_TICKS = 40  # closed-loop ticks of the dense scene whose histories the policy is timed on


def _times_ms(fn: Callable[[], object], repeats: int, warmup: int = 3) -> list[float]:
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t0) * 1e3)
    return times


def bench_model(config: ModelConfig, threads: int = 2, repeats: int = 20) -> dict[str, float]:
    """Median (and minimum) ms per call of FeatureNet (with the uint8 -> float step),
    AgentRNN (N iterations), PerceptionRNN (N iterations) and the whole infer() with the
    PerceptionRNN, on a random uint8 frame at batch 1."""
    previous_threads = torch.get_num_threads()
    torch.set_num_threads(threads)
    try:
        torch.manual_seed(0)
        model = ChauffeurNet(config).eval()
        side = config.input_px
        frame = torch.randint(0, 256, (1, config.in_channels, side, side), dtype=torch.uint8)
        with torch.inference_mode():
            x = model.normalize(frame)
            features = model.feature_net(x)
            box0 = area_pool(x[:, config.ego_box_channel] > 0, config.output_stride)[:, None]
            obj0 = area_pool(x[:, config.objects_now_channel] > 0, config.output_stride)[:, None]
            parts = {
                "featurenet": lambda: model.feature_net(model.normalize(frame)),
                "agent_rnn": lambda: model.agent_rnn(features, box0),
                "perception_rnn": lambda: model.perception_rnn(features, obj0),
            }
            times = {name: _times_ms(fn, repeats) for name, fn in parts.items()}
        times["total"] = _times_ms(lambda: model.infer(frame, with_perception=True), repeats)
        result: dict[str, float] = {}
        for name, values in times.items():
            result[f"{name}_ms"] = statistics.median(values)
        for name, values in times.items():  # the floor: robust to other load on the machine
            result[f"{name}_min_ms"] = min(values)
        result["threads"] = float(threads)
        result["input_px"] = float(side)
        return result
    finally:
        torch.set_num_threads(previous_threads)


def scene_ticks(ticks: int) -> tuple[EpisodeLog, list[SceneTick]]:
    """The dense benchmark scene driven by idm for `ticks` ticks: its log and every tick as the
    policy met it (its history in the model's raster config)."""
    episode, frames = record_scene(
        DENSE_GRID_SCENE,
        duration_s=ticks * TICK_S,
        history_config=raster_config_for(ModelConfig.default()),
    )
    return episode.log, frames


def _context(log: EpisodeLog, threads: int, inference: str) -> ScenarioContext:
    options = {"threads": threads, "inference": inference}
    return ScenarioContext(
        log.scenario_name, log.roadmap, log.route, 0, agent_options=options, ego_dims=log.ego_dims
    )


def _summary_ms(total: list[float], parts: list[np.ndarray]) -> dict[str, float]:
    p = np.median(np.asarray(parts), axis=0)
    return {
        "policy_act_ms": round(float(np.median(total)), 3),
        "policy_act_p10_ms": round(float(np.percentile(total, 10)), 3),
        "policy_act_p90_ms": round(float(np.percentile(total, 90)), 3),
        "policy_act_min_ms": round(float(np.min(total)), 3),
        "render_ms": round(float(p[0]), 3),
        "infer_ms": round(float(p[1]), 3),
        "decode_ms": round(float(p[2]), 3),
    }


def policy_times_side_by_side(
    policies: dict[str, ChauffeurNetPolicy],
    log: EpisodeLog,
    frames: list[SceneTick],
    threads: int,
    repeats: int = 2,
) -> tuple[dict[str, dict[str, float]], float]:
    """Median and spread (ms) of policy.act per tick and of its render / infer / decode parts
    for each (inference path name -> policy), the paths taking turns tick by tick so that a
    change in the machine's load reaches all alike; and the largest distance (m) between the
    paths' waypoints on the same tick."""
    for inference, policy in policies.items():
        policy.reset(_context(log, threads, inference))
    observations = [frame.observation for frame in frames]
    apart_m = 0.0
    for obs in observations:  # untimed: static tiles, oneDNN kernels, ONNX Runtime arenas
        xy = [policy.act(obs).xy_m for policy in policies.values()]
        apart_m = max([apart_m] + [float(np.abs(a - xy[0]).max()) for a in xy[1:]])
    total: dict[str, list[float]] = {name: [] for name in policies}
    parts: dict[str, list[np.ndarray]] = {name: [] for name in policies}
    for _ in range(repeats):
        for obs in observations:
            for name, policy in policies.items():
                t0 = time.perf_counter()
                policy.act(obs)
                total[name].append((time.perf_counter() - t0) * 1e3)
                parts[name].append(np.asarray(policy.last_times_s) * 1e3)
    return {name: _summary_ms(total[name], parts[name]) for name in policies}, apart_m


def _policy_times(
    policy: ChauffeurNetPolicy,
    log: EpisodeLog,
    frames: list[SceneTick],
    threads: int,
    repeats: int = 2,
    inference: str = "onnx",
) -> dict[str, float]:
    """policy_times_side_by_side of one policy on one inference path."""
    times, _ = policy_times_side_by_side({inference: policy}, log, frames, threads, repeats)
    return times[inference]


def _load_policy() -> tuple[ChauffeurNetPolicy, str]:
    from agent.policy import DEFAULT_WEIGHTS, ChauffeurNetPolicy

    if DEFAULT_WEIGHTS.is_file():
        return ChauffeurNetPolicy.from_weights(None), str(DEFAULT_WEIGHTS)
    torch.manual_seed(0)
    config = ModelConfig.default()
    model = ChauffeurNet(config)
    return ChauffeurNetPolicy(model, raster_config_for(config), "random-init"), "random-init"


def bench_model_command(threads: int = 2, ticks: int = POLICY_TICKS) -> dict:
    """`cosim bench model`: per-stage medians of the reference model (shipped weights' config,
    else the default), then the whole policy per tick (render + infer + decode) on the dense
    scene, the reference path ("torch") and the fast one ("onnx") side by side in one run.

    The policy is also timed on one thread: on a machine shared with other work, a second
    thread waiting for a busy core costs more than it gains.
    """
    reference, weights = _load_policy()
    fast, _ = _load_policy()
    config = reference.model.cfg
    previous_threads = torch.get_num_threads()
    try:
        stages = bench_model(config, threads=threads)
        log, frames = scene_ticks(ticks)
        t0 = time.perf_counter()
        fast.reset(_context(log, threads, "onnx"))  # the graph: exported, or read from cache
        fast_load_s = time.perf_counter() - t0
        policies = {"torch": reference, "onnx": fast}
        on_n, apart_n = policy_times_side_by_side(policies, log, frames, threads)
        on_1, apart_1 = policy_times_side_by_side(policies, log, frames, 1)
    finally:
        torch.set_num_threads(previous_threads)
    result: dict = {
        "bench": "model",
        "weights": weights,
        "model": config.name,
        "input_px": config.input_px,
        "threads": threads,
        "feature_net_ms": round(stages["featurenet_ms"], 3),
        "agent_rnn_ms": round(stages["agent_rnn_ms"], 3),
        "perception_rnn_ms": round(stages["perception_rnn_ms"], 3),
        "total_ms": round(stages["total_ms"], 3),
        "feature_net_min_ms": round(stages["featurenet_min_ms"], 3),
        "agent_rnn_min_ms": round(stages["agent_rnn_min_ms"], 3),
        "perception_rnn_min_ms": round(stages["perception_rnn_min_ms"], 3),
        "total_min_ms": round(stages["total_min_ms"], 3),
        "scene": "benchmarks/dense_grid.toml",
        "scene_ticks": len(frames),
        "actors_median": int(np.median([len(frame.snapshot.actors) for frame in frames])),
        "fast_path": "onnx",
        "fast_load_s": round(fast_load_s, 3),
        "reference": on_n["torch"],
        "fast": on_n["onnx"],
        "policy_speedup": round(on_n["torch"]["policy_act_ms"] / on_n["onnx"]["policy_act_ms"], 2),
        "infer_speedup": round(on_n["torch"]["infer_ms"] / on_n["onnx"]["infer_ms"], 2),
        "reference_one_thread": on_1["torch"],
        "fast_one_thread": on_1["onnx"],
        "policy_speedup_one_thread": round(
            on_1["torch"]["policy_act_ms"] / on_1["onnx"]["policy_act_ms"], 2
        ),
        # The two paths' waypoints on the same ticks (the tolerance is 1e-3 m).
        "waypoints_apart_max_m": float(f"{max(apart_n, apart_1):.2e}"),
    }
    # Figures from a busy machine mean little: say how busy it was.
    result["load_average_1min"] = round(os.getloadavg()[0], 2)
    result["cpu_count"] = os.cpu_count()
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--preset", choices=["default", "paper"], default="default")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args()
    config = ModelConfig.default() if args.preset == "default" else ModelConfig.paper()
    print(json.dumps(bench_model(config, args.threads, args.repeats), indent=2))


if __name__ == "__main__":
    main()
