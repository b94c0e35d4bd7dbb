"""Weights on disk: a torch state file loadable with weights_only=True, and a JSON beside it.

`NAME.pt` holds {"model": state_dict, "step": int, "optimizer": state (training only)} — tensors
and plain containers only, so loading executes no pickled code. `NAME.json` holds the model,
raster and loss configurations and how the weights were made.
"""

from __future__ import annotations

import dataclasses
import json
import pickle
import warnings
from pathlib import Path
from typing import Any

import torch

from agent.config import LossConfig, ModelConfig
from agent.model import ChauffeurNet
from cosim.raster.config import RasterConfig
from cosim.scenario.tomlschema import FILE_NOT_FOUND, file_problem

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


def _raster_fits_model(path: Path, model: ModelConfig, raster: RasterConfig) -> None:
    """The frame the sidecar's raster draws is the one the model reads: same size, ground
    sampling, ego place and horizon, or the policy would feed it another view."""
    expected = raster_config_for(model)
    pairs = {
        "width_px": (raster.width_px, expected.width_px),
        "height_px": (raster.height_px, expected.height_px),
        "m_per_px": (raster.m_per_px, expected.m_per_px),
        "ego_px": (tuple(raster.ego_px), expected.ego_px),
        "n_waypoints": (raster.n_waypoints, model.n_waypoints),
    }
    for key, (theirs, wanted) in pairs.items():
        if theirs != wanted:
            raise WeightsError(
                f"{sidecar(path)}: raster.{key} is {theirs!r} but the model reads {wanted!r}"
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
    extra: dict[str, Any] | None = None,
) -> None:
    """Weights (and the optimizer, to resume) in path, their description in path's .json
    sidecar; `policy` records the options the weights are to be driven with, `extra` more
    training state (tensors and plain containers) for a resumed run."""
    path.parent.mkdir(parents=True, exist_ok=True)
    state: dict[str, Any] = {"model": model.state_dict(), "step": step}
    if optimizer is not None:
        state["optimizer"] = optimizer.state_dict()
    if extra is not None:
        state.update(extra)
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


class WeightsError(ValueError):
    """Weights that cannot be used: the message names the file and what is wrong."""


def load_meta(path: Path) -> dict[str, Any]:
    meta_path = sidecar(path)
    problem = file_problem(meta_path)
    if problem is not None and problem.startswith(FILE_NOT_FOUND):
        raise WeightsError(f"{path}: no {meta_path.name} beside the weights")
    if problem is not None:  # there, but no file: a folder, a loop of links
        raise WeightsError(f"{path}: {meta_path.name} beside the weights is no file ({problem})")
    try:
        meta = json.loads(meta_path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
        raise WeightsError(f"{meta_path}: not readable JSON ({exc})") from exc
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise WeightsError(f"{meta_path}: not a ChauffeurNet weights description")
    for key in ("model", "raster"):
        if not isinstance(meta.get(key), dict):
            raise WeightsError(f"{meta_path}: '{key}' must be a table of settings")
    for key in ("loss", "policy"):  # optional, but read as tables where they are there
        if meta.get(key) is not None and not isinstance(meta[key], dict):
            raise WeightsError(
                f"{meta_path}: '{key}' must be a table of settings, got {meta[key]!r:.40}"
            )
    return meta


def _unpickling_cause(exc: Exception) -> str:
    """torch's message without its advice to load with weights_only=False: that would run
    whatever code the file holds, and is never the fix here."""
    kept = [
        " ".join(p.split())
        for p in str(exc).split("\n\n")
        if p.strip() and "weights_only" not in p and "torch.load" not in p
    ]
    return "; ".join(kept) or type(exc).__name__


def load_state(path: Path) -> dict[str, Any]:
    """The state file, read as tensors and plain containers only (no pickled code runs)."""
    try:
        with warnings.catch_warnings():
            # torch's notes on a file's pickle protocol would print above the one message
            # that says what is wrong with it; a file that loads needs none of them either.
            warnings.simplefilter("ignore")
            state = torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as exc:
        if "GLOBAL" not in str(exc):  # not a pickle of objects: bytes that are no torch file
            raise WeightsError(
                f"{path}: not a readable torch weights file ({_unpickling_cause(exc)})"
            ) from exc
        raise WeightsError(
            f"{path}: holds more than tensors and plain containers ({_unpickling_cause(exc)}); "
            "refused: loading it could run code"
        ) from exc
    except Exception as exc:  # noqa: BLE001 - torch's reader raises many kinds on junk bytes
        first = " ".join(str(exc).split()).split(". ")[0][:200]  # torch goes on for lines
        cause = f"{type(exc).__name__}: {first}"
        raise WeightsError(f"{path}: not a readable torch weights file ({cause})") from exc
    if not isinstance(state, dict) or not isinstance(state.get("model"), dict):
        raise WeightsError(f"{path}: expected a table with the model's state under 'model'")
    return state


def load_model(path: Path) -> tuple[ChauffeurNet, RasterConfig, dict[str, Any]]:
    """The model in eval mode, the raster config of its inputs, and the JSON description.

    Every way the files can be wrong (missing sidecar, not tensors only, tensors whose names or
    shapes do not fit the sidecar's model) is one WeightsError."""
    meta = load_meta(path)
    try:
        model = ChauffeurNet(ModelConfig.from_dict(meta["model"]))
        raster = raster_config_from_dict(meta["raster"])
    except (TypeError, ValueError, KeyError) as exc:
        raise WeightsError(f"{sidecar(path)}: bad model or raster settings ({exc})") from exc
    _raster_fits_model(path, model.cfg, raster)
    if meta.get("policy") is not None:  # what `cosim run` drives the weights with
        from agent.policy import PolicyOptions  # here: agent.policy imports this module

        try:  # checked for every reader (a learner in datagen, an average's sidecar), not
            PolicyOptions.from_dict(dict(meta["policy"]))  # only when a run starts to drive
        except (TypeError, ValueError) as exc:
            raise WeightsError(f"{sidecar(path)}: bad policy table ({exc})") from exc
    if "loss" in meta:  # what the weights were trained with: read by the evaluation's tables
        try:
            LossConfig.from_dict(meta["loss"])
        except (TypeError, ValueError) as exc:
            raise WeightsError(f"{sidecar(path)}: bad loss settings ({exc})") from exc
    try:
        model.load_state_dict(load_state(path)["model"])
    except RuntimeError as exc:  # missing or unexpected tensors, or shapes that differ
        lines = [" ".join(ln.split()) for ln in str(exc).splitlines() if ln.strip()]
        raise WeightsError(
            f"{path}: the tensors do not fit the model {sidecar(path).name} describes "
            f"({(lines[1:2] or lines)[0][:240]})"
        ) from exc
    not_finite = [name for name, t in model.state_dict().items()
                  if t.is_floating_point() and not bool(t.isfinite().all())]  # fmt: skip
    if not_finite:  # a diverged run's weights: every plan would be NaN, every run a failure
        shown = ", ".join(not_finite[:3]) + (" ..." if len(not_finite) > 3 else "")
        raise WeightsError(
            f"{path}: {len(not_finite)} tensor(s) hold NaN or infinite values ({shown}); "
            "expected finite weights (a training run that diverged?)"
        )
    model.eval()
    return model, raster, meta
