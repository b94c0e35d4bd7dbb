"""CPU timing of ChauffeurNet's parts at batch 1 (closed-loop inference).

.venv/bin/python -m agent.bench --preset default --threads 2
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from collections.abc import Callable

import torch

from agent.config import ModelConfig
from agent.model import ChauffeurNet, area_pool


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
