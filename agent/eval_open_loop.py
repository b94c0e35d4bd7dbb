"""`cosim eval-open-loop`: mean L2 waypoint error (input pixels) per future step, on held-out
unperturbed and perturbed examples, as in the paper's "Open Loop Evaluation".

Examples are drawn without view rotation or past dropout (as at inference); the perturbed set
keeps only examples whose perturbation passed the curvature filter. Writes OUT/open_loop.json,
OUT/open_loop.md (the paper's table: ours converted to the paper's 0.2 m pixels, the paper's
published rows beside) and OUT/open_loop.png (grouped bars per waypoint, in the paper's pixels).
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
UNKNOWN = "unknown preset"  # the label of weights whose sidecar names no loss preset

PAPER_M_PER_PX = 0.2  # the paper's rasters: 400 px at 0.2 m
# The paper's "Open loop evaluation results" figure (mean L2 per waypoint w0..w9, its pixels):
# M0 and M4 on unperturbed examples, M0 and M1 on perturbed ones (the rows it plots).
PAPER_OPEN_LOOP_PX: dict[str, dict[str, list[float]]] = {
    "unperturbed": {
        "M0": [0.164, 0.397, 0.661, 0.949, 1.271, 1.646, 2.050, 2.507, 3.011, 3.552],
        "M4": [0.390, 0.690, 0.990, 1.348, 1.732, 2.146, 2.586, 3.066, 3.583, 4.143],
    },
    "perturbed": {
        "M0": [0.370, 0.980, 1.543, 1.979, 2.291, 2.538, 2.825, 3.171, 3.567, 4.005],
        "M1": [0.284, 0.672, 1.066, 1.377, 1.623, 1.875, 2.164, 2.508, 2.915, 3.365],
    },
}
SETS = ("unperturbed", "perturbed")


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
    results: dict[str, Any] = {
        "data": str(data),
        "split": split,
        "paper_m_per_px": PAPER_M_PER_PX,
        "paper_mean_l2_px": PAPER_OPEN_LOOP_PX,
        "weights": {},
    }
    for path in weights:
        model, raster, meta = load_model(path)
        store = EpisodeStore(data, split, raster)
        to_paper_px = raster.m_per_px / PAPER_M_PER_PX
        # Sidecars without the optional loss or step (load_model reads them, `cosim run`
        # drives them): the table's label says so instead of a KeyError after the load.
        loss = meta.get("loss")
        step = meta.get("step")
        entry: dict[str, Any] = {
            "preset": loss.get("name", UNKNOWN) if isinstance(loss, dict) else UNKNOWN,
            "step": step if isinstance(step, int) and not isinstance(step, bool) else None,
            "m_per_px": raster.m_per_px,
        }
        for name, perturbed in (("unperturbed", False), ("perturbed", True)):
            err = _errors(model, store, perturbed, n, seed)
            mean = err.mean(axis=0) if len(err) else np.zeros(0)
            entry[name] = {
                "examples": int(len(err)),
                "mean_l2_px": [round(float(x), 3) for x in mean],
                "mean_l2_px_all": round(float(err.mean()), 3) if len(err) else None,
                "mean_l2_paper_px": [round(float(x) * to_paper_px, 3) for x in mean],
            }
        results["weights"][str(path)] = entry
    return results


def _label(results: dict[str, Any], weights: str) -> str:
    return f"{results['weights'][weights]['preset']} ({Path(weights).name})"


def table_markdown(results: dict[str, Any]) -> str:
    """The paper's open-loop table: a row per model and set, ours in the paper's 0.2 m pixels
    (ours scaled by our m/px over 0.2), the paper's published rows under ours."""
    lines: list[str] = []
    for name in SETS:
        ours = [(w, e[name]) for w, e in results["weights"].items() if e[name]["examples"]]
        n = max((len(s["mean_l2_paper_px"]) for _, s in ours), default=10)
        lines += [
            f"**{name}** examples, mean L2 per waypoint, pixels of {PAPER_M_PER_PX} m",
            "",
            "| model | examples | " + " | ".join(f"w{k}" for k in range(n)) + " |",
            "|---|---|" + "---|" * n,
        ]
        for weights, s in ours:
            values = " | ".join(f"{x:.2f}" for x in s["mean_l2_paper_px"])
            lines.append(f"| ours {_label(results, weights)} | {s['examples']} | {values} |")
        for preset, row in PAPER_OPEN_LOOP_PX[name].items():
            lines.append(
                f"| paper {preset} | 10,000 | " + " | ".join(f"{x:.2f}" for x in row) + " |"
            )
        lines.append("")
    return "\n".join(lines)


def plot(results: dict[str, Any], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), dpi=110, sharey=True)
    for ax, name in zip(axes, SETS, strict=True):
        bars = [
            (f"ours {_label(results, w)}", e[name]["mean_l2_paper_px"], None)
            for w, e in results["weights"].items()
        ]
        bars += [(f"paper {p}", row, "//") for p, row in PAPER_OPEN_LOOP_PX[name].items()]
        width = 0.8 / len(bars)
        for g, (label, values, hatch) in enumerate(bars):
            x = np.arange(len(values)) + g * width
            ax.bar(x, values, width, label=label, hatch=hatch, fill=hatch is None)
        n = len(bars[-1][1])
        ax.set_xticks(np.arange(n) + 0.4 - width / 2, [f"w{k}" for k in range(n)])
        ax.set_xlabel("future waypoint (0.2 s apart)")
        ax.set_title(f"{name} examples of '{results['split']}'")
        ax.legend(fontsize=7)
    axes[0].set_ylabel(f"mean L2 error (pixels of {PAPER_M_PER_PX} m)")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def eval_command(args: argparse.Namespace) -> int:
    torch.set_num_threads(args.threads)
    results = evaluate_open_loop(args.weights, args.data, args.split, args.examples, args.seed)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "open_loop.json").write_text(json.dumps(results, indent=2) + "\n")
    (args.out / "open_loop.md").write_text(table_markdown(results))
    plot(results, args.out / "open_loop.png")
    print(json.dumps(results))
    return 0
