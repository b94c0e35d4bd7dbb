"""One driver from several fine-tunes of the same weights: their parameters averaged.

`cosim average-weights A.pt B.pt --mix 0.5,0.5 --out C.pt`. Weights fine-tuned from one start
often stay close enough in parameter space that a weighted mean of them is itself a working
model (the "model soup" of fine-tuning). Each stage of docs/training_stages.md trades one family
for another; the mean is a cheap way to try keeping what two stages learned, and the closed loop
says whether it did. Every floating tensor, BatchNorm's running statistics included, is the
weighted mean; the integer counters are the first file's."""

from __future__ import annotations

import argparse
import dataclasses
import math
from pathlib import Path
from typing import Any

import torch

from agent.checkpoint import (
    WeightsError,
    load_meta,
    load_model,
    raster_config_from_dict,
    save_checkpoint,
)
from agent.config import LossConfig, ModelConfig
from cosim.scenario.tomlschema import ConfigError

MIX_TOLERANCE = 1e-6  # how far from 1 the shares may sum (they are typed in decimals)


def parse_mix(text: str | None, n_files: int) -> list[float]:
    """--mix "0.7,0.3": one share in [0, 1] per file, summing to 1; None: equal shares."""
    if text is None:
        return [1.0 / n_files] * n_files
    try:
        shares = [float(part) for part in text.split(",")]
    except ValueError as exc:
        raise ConfigError(f"--mix {text}: expected comma-separated numbers ({exc})") from exc
    if len(shares) != n_files:
        raise ConfigError(f"--mix {text}: expected {n_files} shares, one per weights file")
    if not all(math.isfinite(s) and 0.0 <= s <= 1.0 for s in shares):
        raise ConfigError(f"--mix {text}: every share must be a number in [0, 1]")
    if abs(sum(shares) - 1.0) > MIX_TOLERANCE:
        raise ConfigError(f"--mix {text}: the shares must sum to 1 (they sum to {sum(shares):g})")
    return shares


def average_states(
    states: list[dict[str, torch.Tensor]], shares: list[float]
) -> dict[str, torch.Tensor]:
    """The weighted mean of state dicts with the same names and shapes (floating tensors);
    integer tensors (BatchNorm's num_batches_tracked) are taken from the first."""
    first = states[0]
    out: dict[str, torch.Tensor] = {}
    for name, tensor in first.items():
        if not tensor.is_floating_point():
            out[name] = tensor.clone()
            continue
        total = torch.zeros_like(tensor, dtype=torch.float64)
        for state, share in zip(states, shares, strict=True):
            total += share * state[name].to(torch.float64)
        out[name] = total.to(tensor.dtype)
    return out


def _same_model(paths: list[Path], metas: list[dict[str, Any]]) -> None:
    """Averaging means anything only between weights of one architecture drawn from one
    raster: refuse files whose settings differ there (read with their defaults filled in, so
    a sidecar older than a setting matches a newer one at its default), naming the keys."""
    readers = {"model": ModelConfig.from_dict, "raster": raster_config_from_dict}
    for key, read in readers.items():
        try:
            settings = [dataclasses.asdict(read(meta[key])) for meta in metas]
        except (TypeError, ValueError, KeyError) as exc:
            shown = " or ".join(map(str, paths))
            raise ConfigError(f"{shown}: bad {key} settings ({exc})") from exc
        for path, these in zip(paths[1:], settings[1:], strict=True):
            differ = sorted(k for k in these if these[k] != settings[0][k])
            if differ:
                raise ConfigError(
                    f"{path}: its '{key}' settings differ from {paths[0]}'s ({', '.join(differ)}); "
                    "only weights of the same model and raster can be averaged"
                )


def average_command(args: argparse.Namespace) -> int:
    paths: list[Path] = list(args.weights)
    if len(paths) < 2:
        raise ConfigError("average-weights: expected two or more weights files")
    shares = parse_mix(args.mix, len(paths))
    try:
        metas = [load_meta(path) for path in paths]
        _same_model(paths, metas)
        models = [load_model(path)[0] for path in paths]  # each checked against its sidecar
    except WeightsError as exc:
        raise ConfigError(str(exc)) from exc
    model = models[0]
    model.load_state_dict(average_states([m.state_dict() for m in models], shares))
    first = metas[0]
    raster = raster_config_from_dict(first["raster"])
    loss = LossConfig.from_dict(first["loss"]) if "loss" in first else LossConfig()
    info = {
        "average_of": [
            {"weights": str(path), "share": share, "step": meta.get("step")}
            for path, share, meta in zip(paths, shares, metas, strict=True)
        ],
        "command": "cosim average-weights "
        + " ".join(str(p) for p in paths)
        + f" --mix {','.join(f'{s:g}' for s in shares)} --out {args.out}",
    }
    save_checkpoint(args.out, model, raster, loss, info, policy=first.get("policy"))
    parts = ", ".join(f"{share:g} x {path}" for path, share in zip(paths, shares, strict=True))
    print(f"wrote {args.out} ({parts})")
    return 0
