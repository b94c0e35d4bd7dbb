"""`cosim train`: imitation training of ChauffeurNet with the paper's losses and presets.

Every loss term is logged per step to OUT/train_log.csv; OUT/last.pt (with the optimizer) is
written every --checkpoint-every steps and at the end, so `--resume` continues a killed run;
OUT/model.pt (weights only) and OUT/model.json are the result. With --keep-checkpoints each
checkpoint's weights also stay, as OUT/checkpoints/step_NNNNNN.pt, drivable as model.pt is (a
fine-tune's closed-loop behaviour can change from one checkpoint to the next). With
--ema-decay D, model.pt holds the moving average of the weights (agent.weight_ema) and the
kept checkpoints hold it too, under OUT/checkpoints/ema/. Seeded: the same command gives the
same weights on the same machine and thread count, with or without the average.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import math
import time
from pathlib import Path

import torch
from torch.utils.data import DataLoader, Dataset

from agent.checkpoint import load_state, raster_config_for, save_checkpoint
from agent.config import LossConfig, ModelConfig, train_preset
from agent.dataset import (
    KEEP_STOPPED_S,
    ChauffeurDataset,
    EpisodeStore,
    collate,
    lateral_law_of,
)
from agent.emphasis import DrawEmphasis
from agent.keep_plans import load_reference, loss_keep_plans, reference_logits
from agent.losses import ENVIRONMENT_TERMS, IMITATION_TERMS, total_loss
from agent.model import ChauffeurNet
from agent.policy import PolicyOptions
from agent.weight_ema import EMA_DIR, EMA_STATE_KEY, WeightEMA
from cosim.raster.config import RasterConfig

LOG_COLUMNS = (
    "step",
    "wall_s",
    "lr",
    "total",
    "imitation",
    "environment",
    "imitation_keep_fraction",
    *IMITATION_TERMS,
    *ENVIRONMENT_TERMS,
    "loss_keep_plans",
)


KEEP_PLANS_WEIGHT = 1.0  # --keep-plans-weight's default, with --keep-plans-of
CHECKPOINTS_DIR = "checkpoints"  # under OUT: the weights kept at each checkpoint
STEPS_PER_EPOCH = 50  # a fresh, reproducible draw of examples every this many steps
# The policy options recorded with trained weights: the paper's inputs and outputs, no aid.
DRIVEN_WITH = {k: v for k, v in PolicyOptions().to_dict().items() if k != "threads"}


def cosine_lr(step: int, steps: int, lr: float, floor: float = 0.05) -> float:
    """Cosine decay from lr to floor * lr over `steps` (a pure function of the step: resumable)."""
    t = min(step / max(steps, 1), 1.0)
    return lr * (floor + (1.0 - floor) * 0.5 * (1.0 + math.cos(math.pi * t)))


class TrainingDraws(Dataset):
    """Every example of a run from first_step on, in order: step s's examples are those of
    the dataset's epoch s // STEPS_PER_EPOCH, as drawn per (seed, epoch, index). One loader
    serves the whole run, so its workers keep their loaded episodes and sampling weights
    (a loader per epoch started them cold every STEPS_PER_EPOCH steps)."""

    def __init__(self, dataset: ChauffeurDataset, batch: int, first_step: int, steps: int):
        self.dataset = dataset
        self.first = first_step * batch
        self.total = max(steps - first_step, 0) * batch

    def __len__(self) -> int:
        return self.total

    def __getitem__(self, index: int) -> dict:
        epoch, within = divmod(self.first + index, self.dataset.length)
        self.dataset.epoch = epoch
        return self.dataset[within]


def draw_emphasis(args: argparse.Namespace) -> DrawEmphasis:
    """The `cosim train --*-emphasis` factors."""
    return DrawEmphasis(
        change=args.emphasis,
        junction=args.junction_emphasis,
        start=args.start_emphasis,
        interaction=args.interaction_emphasis,
        fast=args.fast_emphasis,
        passing=args.passing_emphasis,
        nudging=args.nudge_emphasis,
        minor_green=args.minor_green_emphasis,
    )


def _loader(dataset: Dataset, batch: int, workers: int, seed: int) -> DataLoader:
    return DataLoader(
        dataset,
        batch_size=batch,
        shuffle=False,
        num_workers=workers,
        collate_fn=collate,
        persistent_workers=workers > 0,
        prefetch_factor=4 if workers > 0 else None,
        generator=torch.Generator().manual_seed(seed),
    )


def train(args: argparse.Namespace) -> Path:
    torch.manual_seed(args.seed)
    torch.set_num_threads(args.threads)
    loss_cfg: LossConfig = train_preset(args.preset.upper())
    model_cfg = ModelConfig.default() if args.model == "default" else ModelConfig.paper()
    raster = raster_config_for(model_cfg)
    if args.min_box_m is not None:  # what the reason for a wait at a crosswalk looks like
        raster = dataclasses.replace(raster, min_box_m=args.min_box_m)
    if args.trail_dwell_step is not None:  # how long the ego stood, e.g. at a stop sign
        raster = dataclasses.replace(raster, trail_dwell_step=args.trail_dwell_step)
    if args.no_signal_stop_lines:  # the lights channel alone says where a signal holds
        raster = dataclasses.replace(raster, signal_stop_lines=False)
    model = ChauffeurNet(model_cfg)
    reference = None
    if args.keep_plans_of is not None:  # a driver whose plans the fine-tune holds on to
        reference = load_reference(args.keep_plans_of, model_cfg)
        if args.keep_plans_weight is None:  # not given: the term at its default weight
            args.keep_plans_weight = KEEP_PLANS_WEIGHT
    optimizer = torch.optim.Adam(model.parameters(), lr=args.lr)
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    step = 0
    state = None
    if args.resume and (out / "last.pt").is_file():
        state = load_state(out / "last.pt")
        model.load_state_dict(state["model"])
        optimizer.load_state_dict(state["optimizer"])
        step = int(state["step"])
    elif args.init is not None:
        model.load_state_dict(load_state(args.init)["model"])  # fine-tune: a fresh schedule
    ema = None
    if args.ema_decay is not None:
        ema = WeightEMA(model, args.ema_decay)
        if state is not None:  # the command line checked that last.pt holds the average
            ema.load_state_dict(state[EMA_STATE_KEY])
    store = EpisodeStore(args.data, "train", raster, args.keep_stopped_s)
    dataset = ChauffeurDataset(
        store,
        loss_cfg,
        args.seed,
        length=args.batch * STEPS_PER_EPOCH,
        emphasis=draw_emphasis(args),
        steady_lights_p=args.steady_lights,
        lag_p=args.lag_perturbation,
        mirror_p=args.mirror,
    )
    # Driven with the lateral law the expert data were driven with (the default where SUMO
    # drove every expert episode).
    law = lateral_law_of(store.entries) or DRIVEN_WITH["lateral_law"]
    driven_with = {**DRIVEN_WITH, "lateral_law": law}
    generator = torch.Generator().manual_seed(args.seed + step)
    log_path = out / "train_log.csv"
    new_log = state is None or not log_path.is_file()  # no checkpoint: the run starts over
    if not new_log:
        _log_up_to(log_path, step)
    info = {
        "preset": loss_cfg.name,
        "data": str(args.data),
        "episodes": len(store),
        "batch": args.batch,
        "lr": args.lr,
        "seed": args.seed,
        "threads": args.threads,
        "emphasis": args.emphasis,
        "junction_emphasis": args.junction_emphasis,
        "start_emphasis": args.start_emphasis,
        "interaction_emphasis": args.interaction_emphasis,
        "fast_emphasis": args.fast_emphasis,
        "passing_emphasis": args.passing_emphasis,
        "nudge_emphasis": args.nudge_emphasis,
        "minor_green_emphasis": args.minor_green_emphasis,
        "steady_lights": args.steady_lights,
        "lag_perturbation": args.lag_perturbation,
        "mirror": args.mirror,
        "keep_stopped_s": args.keep_stopped_s,
        "ema_decay": args.ema_decay,
        "min_box_m": raster.min_box_m,
        "trail_dwell_step": raster.trail_dwell_step,
        "signal_stop_lines": raster.signal_stop_lines,
        "skipped_faulty_episodes": len(store.skipped_faulty),
        "init": str(args.init) if args.init is not None else None,
        "keep_plans_of": str(args.keep_plans_of) if args.keep_plans_of is not None else None,
        "keep_plans_weight": args.keep_plans_weight if args.keep_plans_of is not None else None,
        "command": "cosim train " + " ".join(_argv(args)),
    }
    t_start = time.perf_counter()
    model.train()
    with log_path.open("w" if new_log else "a", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=LOG_COLUMNS, extrasaction="ignore")
        if new_log:
            writer.writeheader()
        draws = TrainingDraws(dataset, args.batch, step, args.steps)
        for inputs, objects_now, targets, _ in _loader(
            draws, args.batch, args.loader_workers, args.seed
        ):
            output = model(
                inputs, objects_now=objects_now, teacher_waypoints_px=targets.waypoints_px
            )
            keep_plans = None
            if reference is not None:
                ref = reference_logits(reference, inputs, targets.waypoints_px)
                keep_plans = args.keep_plans_weight * loss_keep_plans(output.waypoint_logits, ref)
            loss, terms = total_loss(output, targets, loss_cfg, generator, keep_plans)
            optimizer.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), 5.0)
            optimizer.step()
            if ema is not None:
                ema.update(model)
            step += 1
            lr = cosine_lr(step, args.steps, args.lr)
            for group in optimizer.param_groups:
                group["lr"] = lr
            wall = time.perf_counter() - t_start
            writer.writerow({"step": step, "wall_s": round(wall, 2), "lr": lr, **terms})
            if step % 10 == 0:
                f.flush()
                print(
                    f"step {step}/{args.steps}  loss {terms['total']:.3f}  "
                    f"imit {terms['imitation']:.3f}  env {terms['environment']:.3f}  "
                    f"{wall / 60:.1f} min",
                    flush=True,
                )
            if step % args.checkpoint_every == 0:
                save_resumable(out / "last.pt", model, ema, raster, loss_cfg, info, step, optimizer)
                if args.keep_checkpoints:
                    name = f"step_{step:06d}.pt"
                    kept = out / CHECKPOINTS_DIR / name
                    save_checkpoint(kept, model, raster, loss_cfg, info, step, policy=driven_with)
                    if ema is not None:
                        kept = out / CHECKPOINTS_DIR / EMA_DIR / name
                        save_checkpoint(
                            kept, ema.model, raster, loss_cfg, info, step, policy=driven_with
                        )
            if step >= args.steps or (args.minutes is not None and wall > args.minutes * 60):
                break
    info["steps"] = step
    info["train_wall_s"] = round(time.perf_counter() - t_start, 1)
    save_resumable(out / "last.pt", model, ema, raster, loss_cfg, info, step, optimizer)
    result = model if ema is None else ema.model  # the run's weights: the average, if kept
    save_checkpoint(out / "model.pt", result, raster, loss_cfg, info, step, policy=driven_with)
    print(json.dumps({"weights": str(out / "model.pt"), **info}))
    return out / "model.pt"


def _log_up_to(path: Path, step: int) -> None:
    """Cut a resumed run's log after the checkpoint's step: a killed run had logged the steps
    past its last checkpoint too (and maybe half a row), and the resumed run logs them again."""
    data = path.read_bytes()
    lines = data.splitlines(keepends=True)
    end = len(lines[0]) if lines else 0  # the header
    for line in lines[1:]:
        first = line.split(b",", 1)[0]
        if not (line.endswith(b"\n") and first.isdigit() and int(first) <= step):
            break
        end += len(line)
    if end < len(data):
        with path.open("rb+") as f:
            f.truncate(end)


def save_resumable(
    path: Path,
    model: ChauffeurNet,
    ema: WeightEMA | None,
    raster: RasterConfig,
    loss_cfg: LossConfig,
    info: dict[str, object],
    step: int,
    optimizer: torch.optim.Optimizer,
) -> None:
    """last.pt: the weights of this step with the optimizer, and the moving average if kept."""
    extra = None if ema is None else {EMA_STATE_KEY: ema.state_dict()}
    save_checkpoint(path, model, raster, loss_cfg, info, step, optimizer, extra=extra)


def _argv(args: argparse.Namespace) -> list[str]:
    parts = [
        f"--preset {args.preset}",
        f"--data {args.data}",
        f"--out {args.out}",
        f"--model {args.model}",
        f"--steps {args.steps}",
        f"--batch {args.batch}",
        f"--lr {args.lr}",
        f"--seed {args.seed}",
    ]
    if args.emphasis != 1.0:
        parts.append(f"--emphasis {args.emphasis}")
    if args.junction_emphasis != 1.0:
        parts.append(f"--junction-emphasis {args.junction_emphasis}")
    if args.start_emphasis != 1.0:
        parts.append(f"--start-emphasis {args.start_emphasis}")
    if args.interaction_emphasis != 1.0:
        parts.append(f"--interaction-emphasis {args.interaction_emphasis}")
    if args.fast_emphasis != 1.0:
        parts.append(f"--fast-emphasis {args.fast_emphasis}")
    if args.passing_emphasis != 1.0:
        parts.append(f"--passing-emphasis {args.passing_emphasis}")
    if args.nudge_emphasis != 1.0:
        parts.append(f"--nudge-emphasis {args.nudge_emphasis}")
    if args.minor_green_emphasis != 1.0:
        parts.append(f"--minor-green-emphasis {args.minor_green_emphasis}")
    if args.steady_lights:
        parts.append(f"--steady-lights {args.steady_lights}")
    if args.lag_perturbation:
        parts.append(f"--lag-perturbation {args.lag_perturbation}")
    if args.mirror:
        parts.append(f"--mirror {args.mirror}")
    if args.keep_checkpoints:
        parts.append("--keep-checkpoints")
    if args.ema_decay is not None:
        parts.append(f"--ema-decay {args.ema_decay}")
    if args.keep_stopped_s != KEEP_STOPPED_S:
        parts.append(f"--keep-stopped-s {args.keep_stopped_s}")
    if args.min_box_m is not None:
        parts.append(f"--min-box-m {args.min_box_m}")
    if args.trail_dwell_step is not None:
        parts.append(f"--trail-dwell-step {args.trail_dwell_step}")
    if args.no_signal_stop_lines:
        parts.append("--no-signal-stop-lines")
    if args.init is not None:
        parts.append(f"--init {args.init}")
    if args.keep_plans_of is not None:
        parts.append(f"--keep-plans-of {args.keep_plans_of}")
        parts.append(f"--keep-plans-weight {args.keep_plans_weight}")
    if args.minutes is not None:
        parts.append(f"--minutes {args.minutes}")
    return parts


def train_command(args: argparse.Namespace) -> int:
    train(args)
    return 0
