"""Whole-policy cost per tick (render + infer + decode) of several weights, side by side in one
run on the dense scene of `cosim bench model`, each driven with its sidecar's options.

    python benchmarks/policy_cost.py agent/weights/default.pt OTHER.pt [--threads 2]
        [--inference onnx|torch]   (the policy's fast path, the default, or the reference)
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from agent.bench import POLICY_TICKS, _policy_times, scene_ticks
from agent.policy import INFERENCE_PATHS, ChauffeurNetPolicy


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("weights", type=Path, nargs="+")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--inference", choices=INFERENCE_PATHS, default="onnx")
    args = parser.parse_args()
    log, frames = scene_ticks(POLICY_TICKS)
    out = {}
    for path in args.weights:
        policy = ChauffeurNetPolicy.from_weights(path)
        options = policy.weights_options.to_dict()
        out[str(path)] = {
            "options": {k: v for k, v in options.items() if k != "threads"},
            **_policy_times(policy, log, frames, args.threads, inference=args.inference),
        }
    out["torch_threads"] = args.threads
    out["inference"] = args.inference
    out["torch_version"] = torch.__version__
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
