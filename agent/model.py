"""ChauffeurNet: FeatureNet, AgentRNN, PerceptionRNN and the road-mask head.

Shapes: B batch, C input channels, H = W = input_px, N = n_waypoints, h = w = H / output_stride.
Pixel conventions: a point (u, v) in input pixels lies in pixel (floor(u), floor(v)); heatmap cell
(i, j) covers input pixels [j*s, (j+1)*s) x [i*s, (i+1)*s), so a waypoint decodes to
(cell + subpixel) * s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
import torch.nn.functional as nnf
from torch import Tensor, nn

from agent.config import ModelConfig


@dataclass(frozen=True)
class ChauffeurNetOutput:
    """Everything the model predicts; heads that were skipped are None.

    waypoints_px = (cell + subpixel) * stride, cell = the arg-max of P_k, or the ground-truth
    cell under teacher forcing (where the sub-pixel, heading and speed were read as well).
    """

    waypoint_logits: Tensor  # (B, N, h, w) before the spatial softmax
    box_logits: Tensor  # (B, N, h, w) before the per-pixel sigmoid
    subpixel: Tensor  # (B, N, 2) (du, dv) in [0, 1) heatmap cells
    heading: Tensor  # (B, N) radians, relative to the view's up axis
    speed: Tensor  # (B, N) m/s
    waypoints_px: Tensor  # (B, N, 2) (u, v) in input pixels
    objects_logits: Tensor | None  # (B, N, h, w) future objects, k = 1..N
    road_logits: Tensor | None  # (B, 1, h, w)


def _conv(c_in: int, c_out: int, stride: int = 1, dilation: int = 1) -> nn.Conv2d:
    return nn.Conv2d(c_in, c_out, 3, stride=stride, padding=dilation, dilation=dilation)


class ResBlock(nn.Module):
    def __init__(self, channels: int) -> None:
        super().__init__()
        self.conv1 = nn.Conv2d(channels, channels, 3, padding=1, bias=False)
        self.bn1 = nn.BatchNorm2d(channels)
        self.conv2 = nn.Conv2d(channels, channels, 3, padding=1, bias=False)
        self.bn2 = nn.BatchNorm2d(channels)

    def forward(self, x: Tensor) -> Tensor:
        y = nnf.relu(self.bn1(self.conv1(x)))
        return nnf.relu(x + self.bn2(self.conv2(y)))


def _down(c_in: int, c_out: int) -> nn.Sequential:
    return nn.Sequential(
        nn.Conv2d(c_in, c_out, 3, stride=2, padding=1, bias=False),
        nn.BatchNorm2d(c_out),
        nn.ReLU(inplace=True),
    )


class FeatureNet(nn.Module):
    """Strided residual encoder down to 1/2**len(widths), U-Net decoder back to output_stride."""

    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        widths = cfg.feature_widths
        self.stages = nn.ModuleList()
        c_prev = cfg.in_channels
        for c, n_blocks in zip(widths, cfg.blocks_per_stage, strict=True):
            blocks = [ResBlock(c) for _ in range(n_blocks)]
            self.stages.append(nn.Sequential(_down(c_prev, c), *blocks))
            c_prev = c
        n_skip = int(math.log2(cfg.output_stride))
        # Decoder: from the deepest stage up to the stage whose stride is output_stride.
        self.lateral = nn.ModuleList()
        self.fuse = nn.ModuleList()
        c_out = cfg.feature_channels
        self.top = nn.Conv2d(widths[-1], c_out, 1)
        for c in reversed(widths[n_skip - 1 : -1]):
            self.lateral.append(nn.Conv2d(c, c_out, 1))
            self.fuse.append(nn.Sequential(ResBlock(c_out)))

    def forward(self, x: Tensor) -> Tensor:
        """x (B, C, H, W) float -> F (B, feature_channels, h, w)."""
        skips = []
        for stage in self.stages:
            x = stage(x)
            skips.append(x)
        y = self.top(skips[-1])
        for lateral, fuse, skip in zip(self.lateral, self.fuse, reversed(skips[:-1]), strict=False):
            y = nnf.interpolate(y, size=skip.shape[-2:], mode="nearest")
            y = fuse(y + lateral(skip))
        return y


def _k_plane(like: Tensor, k: int, n: int) -> Tensor:
    """(B, 1, h, w) constant plane k / N: tells the recurrent nets which iteration they run."""
    return torch.full_like(like[:, :1], k / n)


def _gather_window(features: Tensor, cell_ij: Tensor, size: int) -> Tensor:
    """features (B, C, h, w), cell_ij (B, 2) long (row, col) -> (B, C, size, size) window centred
    on the cell, zero outside the map."""
    _, _, h, w = features.shape
    offsets = torch.arange(size, device=features.device) - size // 2
    rows = cell_ij[:, 0:1] + offsets  # (B, size)
    cols = cell_ij[:, 1:2] + offsets
    inside = ((rows >= 0) & (rows < h)).unsqueeze(2) & ((cols >= 0) & (cols < w)).unsqueeze(1)
    batch = torch.arange(features.shape[0], device=features.device).view(-1, 1, 1)
    rows, cols = rows.clamp(0, h - 1).unsqueeze(2), cols.clamp(0, w - 1).unsqueeze(1)
    window = features.permute(0, 2, 3, 1)[batch, rows, cols]  # (B, size, size, C)
    return (window * inside.unsqueeze(3)).permute(0, 3, 1, 2)


class AgentRNN(nn.Module):
    """p_k, B_k = AgentRNN(k, F, M_{k-1}, B_{k-1}) with an explicit additive memory M.

    The first conv is linear in its concatenated input, so its F part is computed once per
    forward and the per-iteration part sees only (M, B, k): same function, far less work.
    The meta-prediction net (one 3x3 conv + one FC layer) runs only on the window around the
    chosen cell, which is all the FC layer reads.
    """

    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        w = cfg.agent_width
        self.n = cfg.n_waypoints
        self.crop = cfg.meta_crop_px
        self.in_features = _conv(cfg.feature_channels, w)
        # (M_{k-1}, B_{k-1}, k plane): a 1x1 conv, the body convs give it spatial extent.
        self.in_state = nn.Conv2d(3, w, 1)
        self.body = nn.ModuleList(_conv(w, w, dilation=d) for d in cfg.agent_dilations)
        self.heads = nn.Conv2d(w, 2, 1)  # waypoint logit, box logit
        self.meta_conv = nn.Conv2d(w, cfg.meta_width, 3)  # valid conv on a (crop + 2) window
        # FC input: the meta conv's window at the cell + the map-wide mean of the agent features.
        self.meta_fc = nn.Linear(cfg.meta_width * self.crop * self.crop + w, 4)  # du, dv, theta, s

    def forward(
        self, features: Tensor, box0: Tensor, teacher_cells: Tensor | None = None
    ) -> tuple[Tensor, Tensor, Tensor, Tensor]:
        """features (B, Cf, h, w); box0 (B, 1, h, w) in [0, 1]; teacher_cells (B, N, 2) long
        (row, col) or None.

        With teacher_cells the memory update and the meta-prediction window use the ground-truth
        cell (teacher forcing); otherwise the arg-max of P_k. Returns waypoint logits (B, N, h, w),
        box logits (B, N, h, w), meta (B, N, 4) raw and the cells used (B, N, 2) long.
        """
        b, _, h, w = features.shape
        f_part = self.in_features(features)  # (B, W, h, w)
        memory = torch.zeros_like(box0)  # (B, 1, h, w)
        box_prev = box0
        wp_all, box_all, meta_all, cells_all = [], [], [], []
        for k in range(1, self.n + 1):
            state = torch.cat([memory, box_prev, _k_plane(box0, k, self.n)], dim=1)
            x = nnf.relu(f_part + self.in_state(state))  # (B, W, h, w)
            for conv in self.body:
                x = nnf.relu(x + conv(x))
            logits = self.heads(x)  # (B, 2, h, w)
            wp_logits, box_logits = logits[:, 0], logits[:, 1]  # (B, h, w) each
            if teacher_cells is None:
                flat = wp_logits.detach().flatten(1).argmax(dim=1)  # (B,)
                cell = torch.stack([flat // w, flat % w], dim=1)  # (B, 2) row, col
            else:
                cell = teacher_cells[:, k - 1]
                flat = cell[:, 0] * w + cell[:, 1]
            window = _gather_window(x, cell, self.crop + 2)  # (B, W, crop + 2, crop + 2)
            local = nnf.relu(self.meta_conv(window)).flatten(1)  # (B, Wm * crop * crop)
            meta = self.meta_fc(torch.cat([local, x.mean(dim=(2, 3))], dim=1))  # (B, 4)
            hit = torch.zeros(b, h * w, dtype=memory.dtype, device=memory.device)
            memory = memory + hit.scatter_(1, flat[:, None], 1.0).view(b, 1, h, w)
            box_prev = torch.sigmoid(box_logits).unsqueeze(1)
            wp_all.append(wp_logits)
            box_all.append(box_logits)
            meta_all.append(meta)
            cells_all.append(cell)
        return (
            torch.stack(wp_all, 1),
            torch.stack(box_all, 1),
            torch.stack(meta_all, 1),
            torch.stack(cells_all, 1),
        )


class PerceptionRNN(nn.Module):
    """Obj_k = PerceptionRNN(k, F, Obj_{k-1}); Obj_0 is the ground-truth objects at t = 0."""

    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        w = cfg.perception_width
        self.n = cfg.n_waypoints
        self.in_features = _conv(cfg.feature_channels, w)
        self.in_state = nn.Conv2d(2, w, 1)  # (Obj_{k-1}, k plane)
        self.body = nn.ModuleList(_conv(w, w, dilation=d) for d in cfg.perception_dilations)
        self.head = nn.Conv2d(w, 1, 1)

    def forward(self, features: Tensor, objects0: Tensor) -> Tensor:
        """features (B, Cf, h, w), objects0 (B, 1, h, w) in [0, 1] -> logits (B, N, h, w)."""
        f_part = self.in_features(features)
        prev = objects0
        out = []
        for k in range(1, self.n + 1):
            x = nnf.relu(f_part + self.in_state(torch.cat([prev, _k_plane(prev, k, self.n)], 1)))
            for conv in self.body:
                x = nnf.relu(x + conv(x))
            logits = self.head(x)  # (B, 1, h, w)
            prev = torch.sigmoid(logits)
            out.append(logits[:, 0])
        return torch.stack(out, 1)


class RoadHead(nn.Module):
    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        self.net = nn.Sequential(
            _conv(cfg.feature_channels, cfg.road_width),
            nn.ReLU(inplace=True),
            nn.Conv2d(cfg.road_width, 1, 1),
        )

    def forward(self, features: Tensor) -> Tensor:
        return self.net(features)  # (B, 1, h, w)


class ChauffeurNet(nn.Module):
    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        self.cfg = cfg
        self.feature_net = FeatureNet(cfg)
        self.agent_rnn = AgentRNN(cfg)
        self.perception_rnn = PerceptionRNN(cfg)
        self.road_head = RoadHead(cfg)
        # NHWC runs the CPU (oneDNN) convolutions markedly faster at these sizes.
        self.to(memory_format=torch.channels_last)

    def normalize(self, inputs: Tensor) -> Tensor:
        """uint8 rasters -> float in [0, 1]; float inputs are taken as already in [0, 1]."""
        x = inputs.float() / 255.0 if inputs.dtype == torch.uint8 else inputs.float()
        return x.contiguous(memory_format=torch.channels_last)

    def forward(
        self,
        inputs: Tensor,
        *,
        objects_now: Tensor | None = None,
        teacher_waypoints_px: Tensor | None = None,
        with_perception: bool = True,
        with_road: bool = True,
    ) -> ChauffeurNetOutput:
        """inputs (B, C, H, W) uint8 or float; objects_now (B, H, W) {0, 1} ground-truth objects
        at t = 0 (None: the raster's newest objects channel > 0); teacher_waypoints_px (B, N, 2)
        ground-truth (u, v) for teacher forcing in training, None at inference."""
        cfg = self.cfg
        x = self.normalize(inputs)  # (B, C, H, W)
        features = self.feature_net(x)  # (B, Cf, h, w)
        s = cfg.output_stride
        box0 = area_pool(x[:, cfg.ego_box_channel] > 0, s).unsqueeze(1)  # (B, 1, h, w)
        teacher_cells = None
        if teacher_waypoints_px is not None:
            teacher_cells = waypoint_cells(teacher_waypoints_px, s, cfg.output_px)
        wp, box, meta, cells = self.agent_rnn(features, box0, teacher_cells)
        subpixel = torch.sigmoid(meta[..., :2])  # (B, N, 2) du, dv
        # cells are (row, col) = (v, u); flip to (u, v).
        waypoints_px = (cells.flip(-1).float() + subpixel) * s
        objects_logits = None
        if with_perception:
            if objects_now is None:
                objects_now = x[:, cfg.objects_now_channel] > 0
            objects0 = area_pool(objects_now, s).unsqueeze(1)  # (B, 1, h, w)
            objects_logits = self.perception_rnn(features, objects0)
        road_logits = self.road_head(features) if with_road else None
        return ChauffeurNetOutput(
            waypoint_logits=wp,
            box_logits=box,
            subpixel=subpixel,
            heading=meta[..., 2],
            speed=meta[..., 3],
            waypoints_px=waypoints_px,
            objects_logits=objects_logits,
            road_logits=road_logits,
        )

    def infer(
        self, inputs: Tensor, *, with_perception: bool = False, with_road: bool = False
    ) -> ChauffeurNetOutput:
        """Closed-loop path: eval mode, no autograd, arg-max memory; optional auxiliary heads."""
        was_training = self.training
        self.eval()
        try:
            with torch.inference_mode():
                return self.forward(inputs, with_perception=with_perception, with_road=with_road)
        finally:
            self.train(was_training)


def waypoint_cells(waypoints_px: Tensor, stride: int, size: int) -> Tensor:
    """(B, N, 2) (u, v) input pixels -> (B, N, 2) long (row, col) heatmap cells, clamped inside."""
    cells = torch.floor(waypoints_px / stride).long().clamp(0, size - 1)
    return cells.flip(-1)


def area_pool(mask: Tensor, stride: int) -> Tensor:
    """(..., H, W) input-resolution mask -> (..., H/stride, W/stride) covered area fractions."""
    lead, (h, w) = mask.shape[:-2], mask.shape[-2:]
    flat = mask.float().reshape(-1, 1, h, w)
    return nnf.avg_pool2d(flat, stride, stride).reshape(*lead, h // stride, w // stride)
