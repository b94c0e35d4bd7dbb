"""The paper's training losses ("Imitating the Expert", "Beyond Pure Imitation").

Every loss function returns one value per example, shape (B,), summed over the N unrolled
iterations; total_loss averages over the batch. Targets come at the input resolution. The
imitation and perception terms downsample them to the heatmap resolution (area fractions for
masks, px / stride for points); "W H" in the paper's 1/WH is then the heatmap's pixel count.
The environment terms (collision, on-road, geometry) instead upsample the ego box heatmaps B_k
to the input resolution, where the ego box covers many pixels (at 1/4 resolution a 0.8 m
nudge would be half a cell), and divide the overlap by the ego box's area rather than the
view's (LossConfig.env_per_box_area): the paper's term times WH / box area, so that a step
whose box lies wholly on an obstacle costs 1, not the 1e-3 that is the box's share of the view.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
import torch.nn.functional as nnf
from torch import Tensor

from agent.config import LossConfig
from agent.model import ChauffeurNetOutput, area_pool

IMITATION_TERMS = ("loss_p", "loss_B", "loss_theta", "loss_p_subpixel", "loss_speed")
ENVIRONMENT_TERMS = ("loss_collision", "loss_onroad", "loss_geom", "loss_objects", "loss_road")


@dataclass(frozen=True)
class Targets:
    """Ground truth for a batch, at the input resolution H = W (batch first).

    waypoints_px (B, N, 2) (u, v) with fractional parts; heading_rad (B, N) relative to the view's
    up axis; speed_mps (B, N); ego_box_future (B, N, H, W) {0, 1}; objects_future (B, N, H, W)
    {0, 1} for k = 1..N; road_mask (B, H, W) {0, 1}; geom_mask (B, H, W) {0, 1};
    weight (B,) 1 for real examples, LossConfig.perturbed_weight for perturbed ones.
    """

    waypoints_px: Tensor
    heading_rad: Tensor
    speed_mps: Tensor
    ego_box_future: Tensor
    objects_future: Tensor
    road_mask: Tensor
    geom_mask: Tensor
    weight: Tensor

    def to(self, device: torch.device | str) -> Targets:
        return Targets(**{k: v.to(device) for k, v in self.__dict__.items()})


def _mean_hw(x: Tensor) -> Tensor:
    """(B, N, h, w) -> (B,): the paper's 1/WH sum over pixels, summed over iterations."""
    return x.mean(dim=(-2, -1)).sum(dim=1)


def loss_p(waypoint_logits: Tensor, waypoints_px: Tensor, stride: int) -> Tensor:
    """Cross-entropy of the spatial softmax P_k against the one-hot at floor(p_gt / stride).

    waypoint_logits (B, N, h, w); waypoints_px (B, N, 2) (u, v) input pixels -> (B,).
    """
    b, n, h, w = waypoint_logits.shape
    cells = torch.floor(waypoints_px / stride).long()  # (B, N, 2) (col, row)
    col, row = cells[..., 0].clamp(0, w - 1), cells[..., 1].clamp(0, h - 1)
    flat_logits = waypoint_logits.reshape(b, n, h * w)  # (B, N, hw)
    target = (row * w + col).reshape(b * n)  # (B N,)
    ce = nnf.cross_entropy(flat_logits.reshape(b * n, h * w), target, reduction="none")
    return ce.view(b, n).sum(dim=1)


def loss_B(box_logits: Tensor, ego_box_future: Tensor, stride: int) -> Tensor:  # noqa: N802
    """Per-pixel BCE of the ego box heatmaps B_k, averaged over W H. (B, N, h, w) -> (B,)."""
    target = area_pool(ego_box_future, stride)  # (B, N, h, w)
    return _mean_hw(nnf.binary_cross_entropy_with_logits(box_logits, target, reduction="none"))


def loss_theta(heading: Tensor, heading_rad: Tensor) -> Tensor:
    """L1 of the heading error, wrapped to [-pi, pi]. (B, N) -> (B,)."""
    diff = torch.remainder(heading - heading_rad + math.pi, 2 * math.pi) - math.pi
    return diff.abs().sum(dim=1)


def loss_p_subpixel(subpixel: Tensor, waypoints_px: Tensor, stride: int) -> Tensor:
    """L1 of the sub-pixel refinement against the fractional part of p_gt / stride.

    subpixel (B, N, 2) (du, dv); waypoints_px (B, N, 2) -> (B,).
    """
    scaled = waypoints_px / stride
    return (subpixel - (scaled - torch.floor(scaled))).abs().sum(dim=(1, 2))


def loss_speed(speed: Tensor, speed_mps: Tensor) -> Tensor:
    """L1 of the speed. (B, N) -> (B,)."""
    return (speed - speed_mps).abs().sum(dim=1)


def box_probabilities(box_logits: Tensor, side_px: int) -> Tensor:
    """B_k at the input resolution: (B, N, h, w) logits -> (B, N, H, W) probabilities,
    bilinearly upsampled logits through the sigmoid."""
    up = nnf.interpolate(box_logits, size=(side_px, side_px), mode="bilinear", align_corners=False)
    return torch.sigmoid(up)


def _overlap(box_prob: Tensor, mask: Tensor, area_px: Tensor | None) -> Tensor:
    """sum_k 1/A sum_xy B_k(x, y) * mask_k(x, y), at the input resolution; mask (B, N or 1,
    H, W); A is the view's pixel count W H, or (area_px (B,) given) the ego box's area."""
    per_step = (box_prob * mask).sum(dim=(-2, -1))  # (B, N)
    norm = box_prob.shape[-1] * box_prob.shape[-2] if area_px is None else area_px[:, None]
    return (per_step / norm).sum(dim=1)


def loss_collision(box_prob: Tensor, objects_future: Tensor, area_px: Tensor | None) -> Tensor:
    """Overlap of B_k with the other objects at step k. objects_future (B, N, H, W) -> (B,)."""
    return _overlap(box_prob, objects_future, area_px)


def loss_onroad(box_prob: Tensor, road_mask: Tensor, area_px: Tensor | None) -> Tensor:
    """Overlap of B_k with the non-road area. road_mask (B, H, W) -> (B,)."""
    return _overlap(box_prob, 1.0 - road_mask.unsqueeze(1), area_px)


def loss_geom(box_prob: Tensor, geom_mask: Tensor, area_px: Tensor | None) -> Tensor:
    """Overlap of B_k with everything outside the target geometry. geom_mask (B, H, W) -> (B,)."""
    return _overlap(box_prob, 1.0 - geom_mask.unsqueeze(1), area_px)


def ego_box_area_px(ego_box_future: Tensor) -> Tensor:
    """(B, N, H, W) target boxes -> (B,) the ego box's area in input pixels (at least 1)."""
    return ego_box_future.sum(dim=(-2, -1)).amax(dim=1).clamp(min=1.0)


def loss_objects(objects_logits: Tensor, objects_future: Tensor, stride: int) -> Tensor:
    """Per-pixel BCE of PerceptionRNN's Obj_k, averaged over W H. (B, N, h, w) -> (B,)."""
    target = area_pool(objects_future, stride)
    return _mean_hw(nnf.binary_cross_entropy_with_logits(objects_logits, target, reduction="none"))


def loss_road(road_logits: Tensor, road_mask: Tensor, stride: int) -> Tensor:
    """Per-pixel BCE of the road mask head. road_logits (B, 1, h, w); road_mask (B, H, W)."""
    target = area_pool(road_mask, stride).unsqueeze(1)
    return _mean_hw(nnf.binary_cross_entropy_with_logits(road_logits, target, reduction="none"))


def draw_imitation_keep(
    batch: int, dropout_p: float, generator: torch.Generator | None = None
) -> Tensor:
    """Imitation dropout: (B,) float, 0 with probability dropout_p per example, else 1."""
    if dropout_p <= 0.0:
        return torch.ones(batch)
    return (torch.rand(batch, generator=generator) >= dropout_p).float()


def loss_terms(
    output: ChauffeurNetOutput, targets: Targets, env_per_box_area: bool = True
) -> dict[str, Tensor]:
    """Every paper loss, each (B,). Environment terms whose head was skipped are left out."""
    h = output.box_logits.shape[-1]
    side = targets.road_mask.shape[-1]
    if side % h:
        raise ValueError(f"target side {side} is not a multiple of heatmap side {h}")
    s = side // h
    t = targets
    box_prob = box_probabilities(output.box_logits, side)  # (B, N, H, W)
    area = ego_box_area_px(t.ego_box_future) if env_per_box_area else None
    terms = {
        "loss_p": loss_p(output.waypoint_logits, t.waypoints_px, s),
        "loss_B": loss_B(output.box_logits, t.ego_box_future, s),
        "loss_theta": loss_theta(output.heading, t.heading_rad),
        "loss_p_subpixel": loss_p_subpixel(output.subpixel, t.waypoints_px, s),
        "loss_speed": loss_speed(output.speed, t.speed_mps),
        "loss_collision": loss_collision(box_prob, t.objects_future, area),
        "loss_onroad": loss_onroad(box_prob, t.road_mask, area),
        "loss_geom": loss_geom(box_prob, t.geom_mask, area),
    }
    if output.objects_logits is not None:
        terms["loss_objects"] = loss_objects(output.objects_logits, t.objects_future, s)
    if output.road_logits is not None:
        terms["loss_road"] = loss_road(output.road_logits, t.road_mask, s)
    return terms


def total_loss(
    output: ChauffeurNetOutput,
    targets: Targets,
    loss_cfg: LossConfig,
    generator: torch.Generator | None = None,
    keep_plans: Tensor | None = None,
) -> tuple[Tensor, dict[str, float]]:
    """L = weight * w_imit * sum(L_imit) + w_env * sum(L_env) per example, averaged over the
    batch: the example weight (1/10 for perturbed examples) scales the imitation terms only,
    since a perturbed example's environment losses are the very signal it exists for.

    w_imit is drawn per example as w_imit * {0, 1} with imitation dropout. keep_plans (B,), the
    weighted pull towards a reference driver's plans (agent.keep_plans), joins the imitation
    group: it is imitation of another driver, and dropped with it. Returns the scalar loss and
    the batch mean of every unweighted term plus the group sums.
    """
    terms = loss_terms(output, targets, loss_cfg.env_per_box_area)
    if loss_cfg.w_env > 0 and len(terms) < len(IMITATION_TERMS) + len(ENVIRONMENT_TERMS):
        raise ValueError("w_env > 0 needs the PerceptionRNN and road outputs")
    batch = targets.weight.shape[0]
    device = targets.weight.device
    imitation = torch.stack([terms[k] for k in IMITATION_TERMS]).sum(0)  # (B,)
    if keep_plans is not None:
        terms["loss_keep_plans"] = keep_plans
        imitation = imitation + keep_plans
    environment = torch.stack([terms[k] for k in ENVIRONMENT_TERMS if k in terms]).sum(0)
    keep = draw_imitation_keep(batch, loss_cfg.imitation_dropout_p, generator).to(device)
    per_example = targets.weight * loss_cfg.w_imit * keep * imitation + loss_cfg.w_env * environment
    total = per_example.sum() / batch
    log = {k: v.detach().mean().item() for k, v in terms.items()}
    log["imitation"] = imitation.detach().mean().item()
    log["environment"] = environment.detach().mean().item()
    log["imitation_keep_fraction"] = keep.mean().item()
    log["total"] = total.detach().item()
    return total, log
