"""`cosim train --keep-plans-of W`: the KL pull towards a reference driver's plans."""

from __future__ import annotations

import dataclasses
import math

import pytest
import torch

from agent.checkpoint import raster_config_for, save_checkpoint
from agent.config import LossConfig, ModelConfig
from agent.keep_plans import load_reference, loss_keep_plans, reference_logits
from agent.model import ChauffeurNet
from cosim.scenario.tomlschema import ConfigError


def _weights(path, cfg: ModelConfig):
    torch.manual_seed(0)
    save_checkpoint(path, ChauffeurNet(cfg), raster_config_for(cfg), LossConfig(), {}, step=0)
    return path


def test_the_term_is_the_kl_divergence_of_the_two_spatial_softmaxes():
    # one example, one waypoint, a 1 x 2 map: P_ref = (0.5, 0.5), P = (e / (1 + e), 1 / (1 + e))
    ref = torch.zeros(1, 1, 1, 2)
    ours = torch.tensor([[[[1.0, 0.0]]]])
    p = [math.e / (1 + math.e), 1 / (1 + math.e)]
    expected = 0.5 * math.log(0.5 / p[0]) + 0.5 * math.log(0.5 / p[1])
    assert loss_keep_plans(ours, ref).item() == pytest.approx(expected, rel=1e-6)
    assert loss_keep_plans(ref, ref).item() == pytest.approx(0.0, abs=1e-7)


def test_the_term_sums_the_waypoints_and_keeps_one_value_per_example():
    torch.manual_seed(1)
    ours, ref = torch.randn(3, 4, 5, 5), torch.randn(3, 4, 5, 5)
    per_example = loss_keep_plans(ours, ref)
    assert per_example.shape == (3,)
    one_by_one = [loss_keep_plans(ours[:, k : k + 1], ref[:, k : k + 1]) for k in range(4)]
    assert torch.allclose(per_example, torch.stack(one_by_one).sum(0), atol=1e-5)
    assert bool((per_example > 0).all())


def test_its_gradient_moves_the_plan_towards_the_reference_only():
    ref = torch.tensor([[[[2.0, 0.0, 0.0]]]])
    ours = torch.zeros(1, 1, 1, 3, requires_grad=True)
    loss_keep_plans(ours, ref).sum().backward()
    assert ours.grad is not None
    assert ours.grad[0, 0, 0, 0] < 0 < ours.grad[0, 0, 0, 1]  # descent raises the reference's cell


def test_the_reference_is_frozen_and_plans_with_teacher_forcing(tmp_path):
    cfg = ModelConfig.default()
    reference = load_reference(_weights(tmp_path / "ref.pt", cfg), cfg)
    assert not reference.training
    assert not any(p.requires_grad for p in reference.parameters())
    inputs = torch.randint(
        0, 255, (2, cfg.in_channels, cfg.input_px, cfg.input_px), dtype=torch.uint8
    )
    waypoints = torch.full((2, cfg.n_waypoints, 2), 100.0)
    logits = reference_logits(reference, inputs, waypoints)
    assert logits.shape == (2, cfg.n_waypoints, cfg.output_px, cfg.output_px)
    assert not logits.requires_grad


def test_a_reference_of_another_architecture_is_refused_naming_the_keys(tmp_path):
    other = dataclasses.replace(ModelConfig.default(), agent_width=16)
    path = _weights(tmp_path / "other.pt", other)
    with pytest.raises(ConfigError, match=r"--keep-plans-of .*other\.pt.*agent_width"):
        load_reference(path, ModelConfig.default())


def test_a_file_that_is_no_weights_is_refused(tmp_path):
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"not torch")
    with pytest.raises(ConfigError, match=r"--keep-plans-of .*junk"):
        load_reference(junk, ModelConfig.default())
