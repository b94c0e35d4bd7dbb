"""The environment losses' scale against imitation, with the paper's 1/WH and per box area.

    python benchmarks/env_loss_scale.py [--data data/expert_v2] [--weights W] [--examples 32]

Draws training examples (half perturbed, as M4 does), runs the model as in training (teacher
forcing) and prints the batch mean of every loss term under both normalizations.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from agent.checkpoint import load_model
from agent.config import train_preset
from agent.dataset import ChauffeurDataset, EpisodeStore, collate
from agent.losses import loss_terms
from agent.policy import DEFAULT_WEIGHTS


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--data", type=Path, default=Path("data/expert_v2"))
    parser.add_argument("--weights", type=Path, default=DEFAULT_WEIGHTS)
    parser.add_argument("--examples", type=int, default=32)
    args = parser.parse_args()
    model, raster, _ = load_model(args.weights)
    store = EpisodeStore(args.data, "train", raster)
    dataset = ChauffeurDataset(store, train_preset("M4"), 0, args.examples)
    inputs, objects_now, targets, _ = collate([dataset[i] for i in range(args.examples)])
    model.train()
    with torch.no_grad():
        out = model(inputs, objects_now=objects_now, teacher_waypoints_px=targets.waypoints_px)
    report = {}
    for name, per_box in (("paper_1_over_wh", False), ("per_box_area", True)):
        terms = loss_terms(out, targets, per_box)
        report[name] = {k: round(v.mean().item(), 5) for k, v in terms.items()}
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
