"""How the logged expert handles the stop signs of a datagen folder, and what a driver predicts
there: the figures behind docs/raster.md, "Stop signs".

    .venv/bin/python benchmarks/stop_signs_in_data.py DATA [--split train] [--weights W.pt]

For every stop (cosim.world.stop_rule) at a stop sign on a route: how long the expert stood, and
whether it stopped again within 15 m past the line. With --weights, for each of those stops
the model's predicted pose at 2 s from the tick the sign is served (drawn without the past
poses, as the policy drives): a prediction farther than 3 m ahead counts as driving off.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch

from agent.checkpoint import load_model
from agent.datagen import read_index
from agent.dataset import expert_moves_with_sumo, lights_the_expert_saw
from agent.emphasis import route_front_s
from cosim.raster.rasterizer import rasterizer_for_log
from cosim.world.episode_io import load_episode
from cosim.world.stop_rule import FULL_STOP_MPS, in_stop_window

RESTOP_WITHIN_M = 15.0
DRIVES_OFF_M = 3.0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("data", type=Path)
    ap.add_argument("--split", default="train")
    ap.add_argument("--weights", type=Path)
    args = ap.parse_args()
    model = raster = None
    if args.weights:
        model, raster, _ = load_model(args.weights)
        model.eval()
    stands_s, restops, drives_off = [], 0, []
    for entry in read_index(args.data):
        if entry["split"] != args.split:
            continue
        log = load_episode(args.data / entry["file"])
        if expert_moves_with_sumo(entry):
            log = lights_the_expert_saw(log)
        signs = [s for s, link in log.route.links if link.is_stop_sign]
        if not signs:
            continue
        speed = np.array([t.ego.speed_mps for t in log.ticks])
        front = route_front_s(log, np.arange(len(log.ticks)))
        standing = speed < FULL_STOP_MPS
        for line_s in signs:
            hits = np.flatnonzero(standing & in_stop_window(front, line_s))
            if not len(hits):
                continue
            first = int(hits[0])
            go = (
                first + int(np.argmax(~standing[first:]))
                if (~standing[first:]).any()
                else len(speed)
            )
            stands_s.append((go - first) * log.tick_s)
            later = np.arange(len(speed)) > go
            restops += bool(np.any(later & standing & (front < line_s + RESTOP_WITHIN_M)))
            if model is not None:
                frame = rasterizer_for_log(log, raster).render_from_log(log, first, 0.0, True)
                with torch.inference_mode():
                    out = model(
                        torch.from_numpy(frame).unsqueeze(0), with_perception=False, with_road=False
                    )
                reach_px = out.waypoints_px[0, -1].numpy() - np.asarray(raster.ego_px, float)
                drives_off.append(float(np.linalg.norm(reach_px)) * raster.m_per_px > DRIVES_OFF_M)
    stands = np.array(stands_s)
    result = {
        "stops": len(stands),
        "stand_s_percentiles_10_25_50_75_90": np.percentile(stands, [10, 25, 50, 75, 90])
        .round(2)
        .tolist(),
        "stopped_again_within_15_m": restops,
    }
    if drives_off:
        result["served_tick_predicted_drive_off"] = int(sum(drives_off))
    print(json.dumps(result))


if __name__ == "__main__":
    main()
