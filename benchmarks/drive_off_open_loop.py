"""What a model plans at the expert's drive-offs from a red, open loop: for every stand at a
red that the light ended in the episodes of a data folder's split, the expert's move in the
next 1 s and 2 s against the model's plan on the logged input (no rotation, no dropout, no
perturbation), from the tick the light changed and at a few delays after it.

Why: every stage trained on today's data stands or crawls at the green in closed loop. If the
plans on the logged drive-offs are short too, the stage learned too little motion there; if
they match the expert, the closed loop drifts into states the data do not hold.

    .venv/bin/python benchmarks/drive_off_open_loop.py DATA WEIGHTS [WEIGHTS ...] [--split val]
        [--net NAME]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from agent.checkpoint import load_model
from agent.config import train_preset
from agent.dataset import EpisodeStore, ExampleRecipe, collate, make_example
from cosim.metrics.view import EpisodeView
from cosim.results.trace import signal_ahead
from cosim.world.state import TICK_S

STANDING_MPS = 0.05
LINE_AHEAD_M = 20.0
STOOD_S = 2.0  # a stand this long at least before the change
DELAYS_S = (0.0, 0.4, 0.8, 1.6, 3.0)


def drive_off_ticks(view: EpisodeView) -> list[int]:
    """The ticks where a light changes from red while the ego has stood at it STOOD_S."""
    letter, distance_m = signal_ahead(view)
    speed = view.ego_speed_mps
    at_red = (speed < STANDING_MPS) & (letter == "r") & (distance_m < LINE_AHEAD_M)
    stood = int(round(STOOD_S / TICK_S))
    return [k for k in range(stood, len(speed)) if letter[k] != "r" and at_red[k - stood : k].all()]


def plans(weights: Path, data: Path, split: str, net: str | None) -> dict[float, np.ndarray]:
    """Per delay: rows of (expert 1 s, plan 1 s, expert 2 s, plan 2 s) moves in metres."""
    model, raster, _ = load_model(weights)
    store = EpisodeStore(data, split, raster)
    loss = train_preset("M1")
    rng = np.random.default_rng(0)
    n = raster.n_waypoints
    half = n // 2 - 1
    origin = torch.tensor(raster.ego_px)
    rows: dict[float, list[list[float]]] = {d: [] for d in DELAYS_S}
    for episode in range(len(store)):
        if net is not None and store.entries[episode]["net"] != net:
            continue
        log, _, _ = store.episode(episode)
        for k in drive_off_ticks(EpisodeView(log)):
            for delay in DELAYS_S:
                tick = k + int(round(delay / TICK_S))
                if tick + n >= len(log.ticks):
                    continue
                example = make_example(
                    store, ExampleRecipe(episode, tick, 0.0, False, False), loss, rng
                )
                inputs, _, targets, _ = collate([example])
                out = model.infer(inputs)
                planned = torch.linalg.norm(out.waypoints_px[0] - origin, dim=-1) * raster.m_per_px
                logged = (
                    torch.linalg.norm(targets.waypoints_px[0] - origin, dim=-1) * raster.m_per_px
                )
                rows[delay].append(
                    [
                        float(logged[half]),
                        float(planned[half]),
                        float(logged[-1]),
                        float(planned[-1]),
                    ]
                )
    return {d: np.array(r).reshape(-1, 4) for d, r in rows.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data", type=Path)
    parser.add_argument("weights", type=Path, nargs="+")
    parser.add_argument("--split", default="val")
    parser.add_argument("--net", help="only the episodes of this network")
    args = parser.parse_args()
    torch.set_grad_enabled(False)
    for weights in args.weights:
        print(f"{weights} on {args.data} ({args.split}): mean move, expert / plan (m)")
        for delay, r in plans(weights, args.data, args.split, args.net).items():
            if not len(r):
                continue
            short = float((r[:, 3] < 0.5 * r[:, 2]).mean())
            print(
                f"  {delay:3.1f} s after the change, {len(r)} drive-offs: "
                f"1 s {r[:, 0].mean():.2f} / "
                f"{r[:, 1].mean():.2f}, 2 s {r[:, 2].mean():.2f} / {r[:, 3].mean():.2f}; "
                f"plans under half the expert's 2 s move: {short:.0%}"
            )


if __name__ == "__main__":
    main()
