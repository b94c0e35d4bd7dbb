"""Each paper loss on hand-built tensors with known values, and the loss combination."""

from __future__ import annotations

import math

import pytest
import torch

from agent.config import LossConfig, TrainPreset
from agent.losses import (
    Targets,
    box_probabilities,
    draw_imitation_keep,
    ego_box_area_px,
    loss_B,
    loss_collision,
    loss_geom,
    loss_objects,
    loss_onroad,
    loss_p,
    loss_p_subpixel,
    loss_road,
    loss_speed,
    loss_theta,
    total_loss,
)
from agent.model import ChauffeurNetOutput

B, N, S, H = 2, 10, 4, 8  # batch, iterations, stride, heatmap side (input side 32)
BIG = 50.0  # |logit| at which sigmoid is 0 or 1 to float precision


def _box_logits(rows: slice, cols: slice) -> torch.Tensor:
    """(B, N, H, H) logits: probability 1 inside the cell block, 0 outside."""
    logits = torch.full((B, N, H, H), -BIG)
    logits[:, :, rows, cols] = BIG
    return logits


def test_loss_p_uniform_gives_log_hw_and_peaked_gives_zero() -> None:
    torch.manual_seed(0)
    waypoints = torch.rand(B, N, 2) * S * H
    uniform = loss_p(torch.zeros(B, N, H, H), waypoints, S)
    assert torch.allclose(uniform, torch.full((B,), N * math.log(H * H)))
    # (7.9, 4.2) px -> cell column 1, row 1 (floor, not round).
    waypoints = torch.tensor([7.9, 4.2]).expand(B, N, 2)
    peaked = torch.full((B, N, H, H), -BIG)
    peaked[:, :, 1, 1] = BIG
    assert torch.allclose(loss_p(peaked, waypoints, S), torch.zeros(B), atol=1e-6)
    wrong = torch.full((B, N, H, H), -BIG)
    wrong[:, :, 1, 2] = BIG
    assert torch.all(loss_p(wrong, waypoints, S) > N * BIG)


def test_box_and_pixel_bce_terms_at_zero_logits_give_log2() -> None:
    targets = (torch.rand(B, N, S * H, S * H) > 0.5).float()
    expected = torch.full((B,), N * math.log(2.0))
    assert torch.allclose(loss_B(torch.zeros(B, N, H, H), targets, S), expected)
    assert torch.allclose(loss_objects(torch.zeros(B, N, H, H), targets, S), expected)
    road = torch.ones(B, S * H, S * H)
    road_loss = loss_road(torch.zeros(B, 1, H, H), road, S)
    assert torch.allclose(road_loss, torch.full((B,), math.log(2)))
    # A confident, correct box heatmap costs (almost) nothing.
    box = torch.zeros(B, N, S * H, S * H)
    box[..., 8:16, 4:12] = 1  # cells rows 2..3, cols 1..2
    assert torch.all(loss_B(_box_logits(slice(2, 4), slice(1, 3)), box, S) < 1e-6)


def test_loss_theta_wraps_and_l1_terms() -> None:
    heading = torch.full((B, N), math.pi - 0.1)
    target = torch.full((B, N), -math.pi + 0.1)
    assert torch.allclose(loss_theta(heading, target), torch.full((B,), N * 0.2), atol=1e-5)
    speed = torch.full((B, N), 5.0)
    assert torch.allclose(loss_speed(speed, torch.full((B, N), 3.5)), torch.full((B,), N * 1.5))
    # Ground truth at cell (3, 2) + (0.25, 0.75): predicting (0.25, 0.5) misses by 0.25 in v.
    waypoints = torch.tensor([(3 + 0.25) * S, (2 + 0.75) * S]).expand(B, N, 2)
    subpixel = torch.tensor([0.25, 0.5]).expand(B, N, 2)
    assert torch.allclose(loss_p_subpixel(subpixel, waypoints, S), torch.full((B,), N * 0.25))


def _box_prob(rows: slice, cols: slice) -> torch.Tensor:
    """(B, N, side, side) ego box probabilities at the input resolution: 1 in the block."""
    prob = torch.zeros(B, N, S * H, S * H)
    prob[:, :, rows, cols] = 1.0
    return prob


BOX_PX = 8 * 12  # the block below
BOX = (slice(8, 16), slice(4, 16))
VIEW_PX = (S * H) ** 2


def test_box_probabilities_upsample_to_the_input_side() -> None:
    logits = _box_logits(slice(0, H), slice(0, H // 2))  # left half of the heatmap on
    prob = box_probabilities(logits, S * H)
    assert prob.shape == (B, N, S * H, S * H)
    assert torch.all(prob[..., : S * H // 2 - S] > 0.999)
    assert torch.all(prob[..., S * H // 2 + S :] < 1e-3)
    area = ego_box_area_px(_box_prob(*BOX))
    assert torch.all(area == BOX_PX)


def test_onroad_zero_inside_road_and_box_fraction_outside() -> None:
    prob = _box_prob(*BOX)
    road = torch.zeros(B, S * H, S * H)
    road[:, 4:20, 0:20] = 1  # holds the whole box
    area = torch.full((B,), float(BOX_PX))
    assert torch.allclose(loss_onroad(prob, road, area), torch.zeros(B))
    off_road = torch.zeros(B, S * H, S * H)
    # Per box area, a box wholly off the road costs 1 per step; the paper's 1/WH its share.
    assert torch.allclose(loss_onroad(prob, off_road, area), torch.full((B,), float(N)))
    assert torch.allclose(loss_onroad(prob, off_road, None), torch.full((B,), N * BOX_PX / VIEW_PX))


def test_geom_penalizes_only_the_box_outside_the_target_curve() -> None:
    prob = _box_prob(*BOX)
    geom = torch.zeros(B, S * H, S * H)
    geom[:, :, 4:12] = 1  # box columns 12..15 (8 x 4 px) stick out
    area = torch.full((B,), float(BOX_PX))
    assert torch.allclose(loss_geom(prob, geom, area), torch.full((B,), N * 32 / BOX_PX))
    assert torch.allclose(loss_geom(prob, geom, None), torch.full((B,), N * 32 / VIEW_PX))


def test_collision_counts_the_overlapped_share_of_the_box() -> None:
    prob = _box_prob(*BOX)
    objects = torch.zeros(B, N, S * H, S * H)
    objects[..., 8:16, 4:10] = 1  # half of the box
    objects[..., 28:32, 28:32] = 1  # far away: no overlap
    area = torch.full((B,), float(BOX_PX))
    assert torch.allclose(loss_collision(prob, objects, area), torch.full((B,), N * 0.5))


def test_imitation_dropout_rate_matches_p() -> None:
    generator = torch.Generator().manual_seed(0)
    for p in (0.1, 0.5, 0.8):
        keep = torch.cat([draw_imitation_keep(64, p, generator) for _ in range(200)])
        assert set(keep.unique().tolist()) <= {0.0, 1.0}
        assert abs((1 - keep.mean().item()) - p) < 0.02
    assert torch.all(draw_imitation_keep(8, 0.0, generator) == 1)
    assert torch.all(draw_imitation_keep(8, 1.0, generator) == 0)


def _random_case(weight: torch.Tensor) -> tuple[ChauffeurNetOutput, Targets]:
    torch.manual_seed(1)
    side = S * H

    def heat() -> torch.Tensor:
        return torch.randn(B, N, H, H)

    output = ChauffeurNetOutput(
        waypoint_logits=heat(),
        box_logits=heat(),
        subpixel=torch.rand(B, N, 2),
        heading=torch.randn(B, N),
        speed=torch.randn(B, N),
        waypoints_px=torch.rand(B, N, 2) * side,
        objects_logits=heat(),
        road_logits=torch.randn(B, 1, H, H),
    )
    targets = Targets(
        waypoints_px=torch.rand(B, N, 2) * side,
        heading_rad=torch.randn(B, N),
        speed_mps=torch.rand(B, N) * 10,
        ego_box_future=(torch.rand(B, N, side, side) > 0.9).float(),
        objects_future=(torch.rand(B, N, side, side) > 0.9).float(),
        road_mask=(torch.rand(B, side, side) > 0.3).float(),
        geom_mask=(torch.rand(B, side, side) > 0.7).float(),
        weight=weight,
    )
    return output, targets


def test_total_loss_combines_groups_with_weights() -> None:
    output, targets = _random_case(torch.ones(B))
    _, log = total_loss(output, targets, TrainPreset.M2.loss_config)
    imit, env = log["imitation"], log["environment"]
    assert imit > 0 and env > 0
    total_m0, log_m0 = total_loss(output, targets, TrainPreset.M0.loss_config)
    assert total_m0.item() == pytest.approx(imit, rel=1e-5)
    total_m3, _ = total_loss(output, targets, TrainPreset.M3.loss_config)
    assert total_m3.item() == pytest.approx(0.5 * imit + env, rel=1e-5)
    all_dropped = LossConfig("drop", imitation_dropout_p=1.0)
    total_dropped, log_dropped = total_loss(output, targets, all_dropped)
    assert total_dropped.item() == pytest.approx(env, rel=1e-5)
    assert log_dropped["imitation_keep_fraction"] == 0.0
    # Perturbed examples weigh 1/10 in their imitation terms only: the environment losses are
    # what they are for. The batch mean is divided by B, not by the weight sum.
    output, targets = _random_case(torch.full((B,), 0.1))
    total_perturbed, _ = total_loss(output, targets, TrainPreset.M2.loss_config)
    assert total_perturbed.item() == pytest.approx(0.1 * imit + env, rel=1e-5)


def test_total_loss_needs_auxiliary_heads_when_env_weighted() -> None:
    output, targets = _random_case(torch.ones(B))
    fields = {**output.__dict__, "objects_logits": None, "road_logits": None}
    no_aux = ChauffeurNetOutput(**fields)
    total_loss(no_aux, targets, TrainPreset.M0.loss_config)  # imitation only: fine
    with pytest.raises(ValueError, match="w_env"):
        total_loss(no_aux, targets, TrainPreset.M2.loss_config)
