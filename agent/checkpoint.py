"""Weights on disk: a torch state file loadable with weights_only=True, and a JSON beside it.

`NAME.pt` holds {"model": state_dict, "step": int, "optimizer": state (training only)} — tensors
and plain containers only, so loading executes no pickled code. `NAME.json` holds the model,
raster and loss configurations and how the weights were made.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import Any

import torch

from agent.config import LossConfig, ModelConfig
from agent.model import ChauffeurNet
from cosim.raster.config import RasterConfig

FORMAT = "cosim.chauffeurnet/1"


def raster_config_to_dict(config: RasterConfig) -> dict[str, Any]:
    return {
        k: list(v) if isinstance(v, tuple) else v for k, v in dataclasses.asdict(config).items()
    }


def raster_config_from_dict(data: dict[str, Any]) -> RasterConfig:
    names = {f.name for f in dataclasses.fields(RasterConfig)}
    unknown = sorted(set(data) - names)
    if unknown:
        raise ValueError(f"RasterConfig: unknown keys {unknown}")
    return RasterConfig(**{k: tuple(v) if isinstance(v, list) else v for k, v in data.items()})


def raster_config_for(model: ModelConfig) -> RasterConfig:
    """The rasterizer settings that produce this model's input."""
    return RasterConfig(
        width_px=model.input_px,
        height_px=model.input_px,
        m_per_px=model.m_per_px,
        ego_px=tuple(float(x) for x in model.ego_px),
    )


def sidecar(path: Path) -> Path:
    return path.with_name(path.name.removesuffix(".pt") + ".json")


def save_checkpoint(
    path: Path,
    model: ChauffeurNet,
    raster: RasterConfig,
    loss: LossConfig,
    info: dict[str, Any],
    step: int = 0,
    optimizer: torch.optim.Optimizer | None = None,
    policy: dict[str, Any] | None = None,
) -> None:
    """Weights (and the optimizer, to resume) in path, their description in path's .json
    sidecar; `policy` records the options the weights are to be driven with."""
    path.parent.mkdir(parents=True, exist_ok=True)
    state: dict[str, Any] = {"model": model.state_dict(), "step": step}
    if optimizer is not None:
        state["optimizer"] = optimizer.state_dict()
    tmp = path.with_name(path.name + ".tmp")
    torch.save(state, tmp)
    tmp.replace(path)
    meta = {
        "format": FORMAT,
        "model": model.cfg.to_dict(),
        "raster": raster_config_to_dict(raster),
        "loss": loss.to_dict(),
        "step": step,
        "info": info,
    }
    if policy is not None:
        meta["policy"] = policy
    sidecar(path).write_text(json.dumps(meta, indent=2) + "\n")


def load_meta(path: Path) -> dict[str, Any]:
    meta_path = sidecar(path)
    if not meta_path.is_file():
        raise FileNotFoundError(f"{path}: no {meta_path.name} beside the weights")
    meta = json.loads(meta_path.read_text())
    if meta.get("format") != FORMAT:
        raise ValueError(f"{meta_path}: not a ChauffeurNet weights description")
    return meta


def load_state(path: Path) -> dict[str, Any]:
    return torch.load(path, map_location="cpu", weights_only=True)


def load_model(path: Path) -> tuple[ChauffeurNet, RasterConfig, dict[str, Any]]:
    """The model in eval mode, the raster config of its inputs, and the JSON description."""
    meta = load_meta(path)
    model = ChauffeurNet(ModelConfig.from_dict(meta["model"]))
    model.load_state_dict(load_state(path)["model"])
    model.eval()
    return model, raster_config_from_dict(meta["raster"]), meta
