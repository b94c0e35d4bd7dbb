"""Every inference path tried for the closed-loop ChauffeurNet, side by side in one run: the
same rendered frames of the dense scene of `cosim bench model`, the same threads, the paths
taking turns frame by frame. Per path: ms per inference (median, p10, min), its build time,
and its outputs' largest difference from the reference (waypoints in m, heading, speed, and
how many waypoint cells differ). docs/performance.md ("Inference") has the figures.

    python benchmarks/inference_candidates.py [--threads 2] [--repeats 3] [--compile]

--compile adds torch.compile (inductor, C++ codegen): it compiles for tens of seconds, so it
is measured only on request.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import torch

from agent.bench import POLICY_TICKS, scene_ticks
from agent.inference import FastChauffeurNet
from agent.onnx_runtime import cached_graph
from agent.policy import ChauffeurNetPolicy
from cosim.raster.rasterizer import Rasterizer

Outputs = tuple[np.ndarray, np.ndarray, np.ndarray]  # waypoints_px (N, 2), heading, speed
Infer = Callable[[np.ndarray], Outputs]


def _torch_path(fn: Callable[[torch.Tensor], tuple[torch.Tensor, ...]]) -> Infer:
    def infer(frame: np.ndarray) -> Outputs:
        with torch.inference_mode():
            out = fn(torch.from_numpy(frame)[None])
        return tuple(t.numpy() for t in out)

    return infer


def _reference(model) -> Callable[[torch.Tensor], tuple[torch.Tensor, ...]]:
    def fn(batch: torch.Tensor) -> tuple[torch.Tensor, ...]:
        out = model(batch, with_perception=False, with_road=False)
        return out.waypoints_px[0], out.heading[0], out.speed[0]

    return fn


def _ort_session(graph: bytes | str, threads: int, spinning: bool):
    import onnxruntime as ort

    options = ort.SessionOptions()
    options.intra_op_num_threads = threads
    options.inter_op_num_threads = 1
    options.add_session_config_entry("session.intra_op.allow_spinning", "1" if spinning else "0")
    options.log_severity_level = 3
    session = ort.InferenceSession(graph, options, providers=["CPUExecutionProvider"])
    return lambda frame: tuple(session.run(None, {"frame": frame[None]}))


def _int8_feature_net(graph: bytes, frames: np.ndarray, threads: int) -> Infer:
    """The graph with FeatureNet's convolutions quantized to int8 (static, QDQ, per channel),
    calibrated on the benchmark's own frames (the most favourable calibration there is)."""
    import onnx
    from onnxruntime.quantization import CalibrationDataReader, QuantFormat, quantize_static

    class Frames(CalibrationDataReader):
        def __init__(self) -> None:
            self.it = iter(frames)

        def get_next(self):
            frame = next(self.it, None)
            return None if frame is None else {"frame": frame[None]}

    folder = Path(tempfile.mkdtemp())
    source, target = folder / "fp32.onnx", folder / "int8.onnx"
    source.write_bytes(graph)
    nodes = [n.name for n in onnx.load(str(source)).graph.node]
    quantize_static(
        str(source),
        str(target),
        Frames(),
        quant_format=QuantFormat.QDQ,
        per_channel=True,
        op_types_to_quantize=["Conv"],
        nodes_to_quantize=[n for n in nodes if "feature_net" in n],
    )
    return _ort_session(str(target), threads, spinning=False)


def _candidates(policy: ChauffeurNetPolicy, frames: np.ndarray, threads: int, compile_: bool):
    """(name -> (infer, build seconds)); each build is timed."""
    model = policy.model
    built: dict[str, tuple[Infer, float]] = {}

    def add(name: str, build: Callable[[], Infer]) -> None:
        t0 = time.perf_counter()
        infer = build()
        infer(frames[0])  # first call: kernels chosen, arenas sized, compiles finished
        built[name] = (infer, time.perf_counter() - t0)

    add("reference (torch, channels-last, inference_mode)", lambda: _torch_path(_reference(model)))

    def nchw() -> Infer:
        import copy

        contiguous = copy.deepcopy(model).to(memory_format=torch.contiguous_format)
        contiguous.normalize = lambda x: x.float() / 255.0 if x.dtype == torch.uint8 else x
        return _torch_path(_reference(contiguous))

    add("reference, NCHW (no channels-last)", nchw)
    fast = FastChauffeurNet(model)
    add(
        "inference-only torch eager (folded, streamlined loop)",
        lambda: _torch_path(fast.forward_eager),
    )
    add("inference-only torch, traceable graph run eagerly", lambda: _torch_path(fast))
    if compile_:
        import torch._inductor.config as inductor

        inductor.freezing = True  # weights as constants: conv + bias + relu fused by oneDNN
        add(
            "torch.compile (inductor, freezing) of the graph",
            lambda: _torch_path(torch.compile(fast)),
        )
    graph_holder: dict[str, bytes] = {}

    def onnx(spinning: bool) -> Infer:
        if "graph" not in graph_holder:
            graph_holder["graph"] = cached_graph(model)[1]
        return _ort_session(graph_holder["graph"], threads, spinning)

    add("ONNX Runtime, no spinning (the policy's default)", lambda: onnx(False))
    add("ONNX Runtime, spinning threads", lambda: onnx(True))
    add(
        "ONNX Runtime, FeatureNet int8 (static QDQ)",
        lambda: _int8_feature_net(graph_holder["graph"], frames, threads),
    )
    return built


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--compile", action="store_true", help="also torch.compile (slow)")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    policy = ChauffeurNetPolicy.from_weights(None)
    log, scene = scene_ticks(POLICY_TICKS)
    rasterizer = Rasterizer(log.roadmap, log.route, policy.raster, log.ego_dims.length_m)
    frames = np.stack([rasterizer.render(tick.observation.history) for tick in scene])
    paths = _candidates(policy, frames, args.threads, args.compile)
    names = list(paths)
    reference = [paths[names[0]][0](f) for f in frames]
    times: dict[str, list[float]] = {name: [] for name in names}
    for _ in range(args.repeats):
        for frame in frames:
            for name in names:
                t0 = time.perf_counter()
                paths[name][0](frame)
                times[name].append((time.perf_counter() - t0) * 1e3)
    m_per_px, stride = policy.raster.m_per_px, policy.model.cfg.output_stride
    out: dict = {"threads": args.threads, "frames": len(frames), "repeats": args.repeats}
    base_ms = float(np.median(times[names[0]]))
    for name in names:
        outputs = [paths[name][0](f) for f in frames]
        wp = np.stack([o[0] for o in outputs]), np.stack([r[0] for r in reference])
        heading = np.stack([o[1] for o in outputs]) - np.stack([r[1] for r in reference])
        speed = np.stack([o[2] for o in outputs]) - np.stack([r[2] for r in reference])
        ms = np.asarray(times[name])
        out[name] = {
            "median_ms": round(float(np.median(ms)), 3),
            "p10_ms": round(float(np.percentile(ms, 10)), 3),
            "min_ms": round(float(ms.min()), 3),
            "speedup_median": round(base_ms / float(np.median(ms)), 2),
            "build_s": round(paths[name][1], 2),
            "waypoints_max_diff_m": float(f"{np.abs(wp[0] - wp[1]).max() * m_per_px:.2e}"),
            "heading_max_diff_rad": float(f"{np.abs(heading).max():.2e}"),
            "speed_max_diff_mps": float(f"{np.abs(speed).max():.2e}"),
            "cells_differing": int(
                (np.floor(wp[0] / stride) != np.floor(wp[1] / stride)).any(-1).sum()
            ),
        }
    out["cells_total"] = int(np.prod(reference[0][0].shape[:1]) * len(frames))
    out["load_average_1min"] = round(os.getloadavg()[0], 2)
    out["torch_version"] = torch.__version__
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
