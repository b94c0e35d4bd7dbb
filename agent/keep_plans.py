"""Fine-tuning that keeps a reference driver's plans where the data does not ask otherwise.

`cosim train --init W --keep-plans-of W --keep-plans-weight L`: besides the paper's losses,
each example adds L times the KL divergence from the reference model's waypoint distribution
P_k to the trained model's, summed over the N iterations ("learning without forgetting").
Both models read the same example with the same teacher forcing, so the term compares the
two plans cell for cell. Why: every stage of docs/training_stages.md that taught the shipped
driver something new (passing a parked car, one-way streets) lost its drive-off at the green; this
term holds the model near the reference on every example and leaves the imitation terms to
move it where the expert's future says so. It is a training loss only: the driver at
inference is the trained model alone.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import torch
import torch.nn.functional as nnf
from torch import Tensor

from agent.checkpoint import WeightsError, load_model
from agent.config import ModelConfig
from agent.model import ChauffeurNet
from cosim.scenario.tomlschema import ConfigError


def load_reference(path: Path, model_cfg: ModelConfig) -> ChauffeurNet:
    """The reference model in eval mode, frozen; refused (ConfigError, the differing keys
    named) unless it has the trained model's architecture."""
    try:
        model, _raster, _meta = load_model(path)
    except WeightsError as exc:
        raise ConfigError(f"--keep-plans-of {exc}") from exc
    theirs, ours = dataclasses.asdict(model.cfg), dataclasses.asdict(model_cfg)
    differ = sorted(k for k in ours if theirs.get(k) != ours[k])
    if differ:
        raise ConfigError(
            f"--keep-plans-of {path}: its model differs from the one trained in "
            f"{', '.join(differ)} (expected the same architecture, e.g. the --init weights)"
        )
    for parameter in model.parameters():
        parameter.requires_grad_(False)
    return model


def reference_logits(reference: ChauffeurNet, inputs: Tensor, waypoints_px: Tensor) -> Tensor:
    """The reference's waypoint logits (B, N, h, w) for a batch, teacher-forced on the
    expert's waypoints as the trained model is; no auxiliary heads."""
    with torch.no_grad():
        out = reference(
            inputs, teacher_waypoints_px=waypoints_px, with_perception=False, with_road=False
        )
    return out.waypoint_logits


def loss_keep_plans(waypoint_logits: Tensor, reference_logits: Tensor) -> Tensor:
    """KL(P_ref || P) of the spatial softmaxes, summed over the N iterations. (B, N, h, w) each
    -> (B,); 0 where the two distributions agree."""
    b, n = waypoint_logits.shape[:2]
    log_p = nnf.log_softmax(waypoint_logits.reshape(b, n, -1), dim=-1)
    log_ref = nnf.log_softmax(reference_logits.reshape(b, n, -1), dim=-1)
    kl = (log_ref.exp() * (log_ref - log_p)).sum(dim=-1)  # (B, N)
    return kl.sum(dim=1)
