"""`cosim eval-open-loop`: mean L2 waypoint error (input pixels) per future step, on held-out
unperturbed and perturbed examples, as in the paper's "Open Loop Evaluation".

Examples are drawn without view rotation or past dropout (as at inference); the perturbed set
keeps only examples whose perturbation passed the curvature filter. Writes OUT/open_loop.json
and OUT/open_loop.png (grouped bars per waypoint, one colour per weights file and set).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np
import torch

from agent.checkpoint import load_model
from agent.config import train_preset
from agent.dataset import ChauffeurDataset, EpisodeStore, collate

BATCH = 16


def _errors(model, store: EpisodeStore, perturbed: bool, n: int, seed: int) -> np.ndarray:
    """(M, N) L2 errors in input pixels of M examples."""
    dataset = ChauffeurDataset(
        store,
        train_preset("M1"),
        seed,
        length=n * (3 if perturbed else 1),
        augment=False,
        perturb_fraction=1.0 if perturbed else 0.0,
    )
    rows: list[np.ndarray] = []
    batch: list[dict[str, Any]] = []
    for i in range(len(dataset)):
        example = dataset[i]
        if example["perturbed"] != perturbed:
            continue  # the curvature filter rejected this draw
        batch.append(example)
        if len(batch) == BATCH or (i == len(dataset) - 1 and batch):
            inputs, _, targets, _ = collate(batch)
            out = model.infer(inputs)
            err = torch.linalg.norm(out.waypoints_px - targets.waypoints_px, dim=-1)  # (B, N)
            rows.append(err.numpy())
            batch = []
        if sum(len(r) for r in rows) >= n:
            break
    return np.concatenate(rows)[:n] if rows else np.zeros((0, store.raster.n_waypoints))


def evaluate_open_loop(
    weights: list[Path], data: Path, split: str, n: int, seed: int
) -> dict[str, Any]:
    results: dict[str, Any] = {"data": str(data), "split": split, "weights": {}}
    for path in weights:
        model, raster, meta = load_model(path)
        store = EpisodeStore(data, split, raster)
        entry: dict[str, Any] = {"preset": meta["loss"]["name"], "step": meta["step"]}
        for name, perturbed in (("unperturbed", False), ("perturbed", True)):
            err = _errors(model, store, perturbed, n, seed)
            mean = err.mean(axis=0) if len(err) else np.zeros(0)
            entry[name] = {
                "examples": int(len(err)),
                "mean_l2_px": [round(float(x), 3) for x in mean],
                "mean_l2_px_all": round(float(err.mean()), 3) if len(err) else None,
            }
        results["weights"][str(path)] = entry
    return results


def plot(results: dict[str, Any], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    groups = [(w, s) for w in results["weights"] for s in ("unperturbed", "perturbed")]
    fig, ax = plt.subplots(figsize=(9, 4.5), dpi=110)
    width = 0.8 / max(len(groups), 1)
    for g, (w, s) in enumerate(groups):
        values = results["weights"][w][s]["mean_l2_px"]
        x = np.arange(len(values)) + g * width
        label = f"{results['weights'][w]['preset']} ({Path(w).parent.name}) {s}"
        ax.bar(x, values, width, label=label)
    ax.set_xlabel("future waypoint k (0.2 s apart)")
    ax.set_ylabel("mean L2 error (input pixels)")
    ax.set_title(f"open-loop waypoint error on '{results['split']}'")
    n = len(results["weights"][groups[0][0]]["unperturbed"]["mean_l2_px"]) if groups else 0
    ax.set_xticks(np.arange(n) + 0.4 - width / 2, [str(k + 1) for k in range(n)])
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def eval_command(args: argparse.Namespace) -> int:
    torch.set_num_threads(args.threads)
    results = evaluate_open_loop(args.weights, args.data, args.split, args.examples, args.seed)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "open_loop.json").write_text(json.dumps(results, indent=2) + "\n")
    plot(results, args.out / "open_loop.png")
    print(json.dumps(results))
    return 0
