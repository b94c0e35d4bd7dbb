"""Inference-only ChauffeurNet: what the closed-loop policy reads, and nothing else.

The policy decodes waypoints_px, heading and speed. At inference nothing reads the
PerceptionRNN, the road head, the logit maps, or the box prediction of the last iteration.
FastChauffeurNet is built from a trained ChauffeurNet and computes the same function with far
fewer operations (docs/performance.md, "Inference"):

- BatchNorm folded into the convolution before it; the 1/255 of the uint8 input folded into
  the first convolution's weights;
- in the AgentRNN, the k-plane part of the state's 1x1 convolution is a per-iteration bias
  (the conv sees only the memory and B_{k-1}); the meta-prediction (3x3 conv + FC) is taken
  out of the loop and run once on the N windows (nothing in the loop reads it), each window a
  single gather through a precomputed cell -> window-pixels table;
- every map channels-last (NHWC) in torch, where its CPU convolutions are fastest.

`forward` is traceable (no Python value is read from a tensor): agent.onnx_runtime exports it
with the AgentRNN's loop unrolled. `forward_eager` is the same function for torch eager at
batch 1, with the arg-max read out as Python ints (slicing instead of gathers).

Shapes: N waypoints, W agent width, h = w = input_px / output_stride; batch 1.
"""

from __future__ import annotations

import copy

import torch
import torch.nn.functional as nnf
from torch import Tensor, nn
from torch.nn.utils.fusion import fuse_conv_bn_eval

from agent.model import ChauffeurNet, FeatureNet, ResBlock

CHANNELS_LAST = torch.channels_last
# Input channels per chunk of the first conv in the exported graph: a multiple of ONNX
# Runtime's NCHWc block on AVX2 (8), fewer than its block on AVX-512 (16).
FIRST_CONV_CHUNK = 8


def _fold(conv: nn.Conv2d, bn: nn.BatchNorm2d) -> nn.Conv2d:
    return fuse_conv_bn_eval(conv.eval(), bn.eval())  # a folded copy


class _FoldedResBlock(nn.Module):
    def __init__(self, block: ResBlock) -> None:
        super().__init__()
        self.conv1 = _fold(block.conv1, block.bn1)
        self.conv2 = _fold(block.conv2, block.bn2)

    def forward(self, x: Tensor) -> Tensor:
        return torch.relu(self.conv2(torch.relu(self.conv1(x))) + x)


class FoldedFeatureNet(nn.Module):
    """FeatureNet with BatchNorm folded: takes the raw 0..255 frame as float."""

    def __init__(self, net: FeatureNet) -> None:
        super().__init__()
        self.downs = nn.ModuleList()
        self.blocks = nn.ModuleList()
        for i, stage in enumerate(net.stages):
            down = _fold(stage[0][0], stage[0][1])
            if i == 0:  # conv(x / 255) = conv'(x) with the weights / 255
                down.weight.data /= 255.0
            self.downs.append(down)
            self.blocks.append(nn.Sequential(*(_FoldedResBlock(b) for b in list(stage)[1:])))
        self.top = copy.deepcopy(net.top)
        self.lateral = copy.deepcopy(net.lateral)
        self.fuse = nn.ModuleList(_FoldedResBlock(f[0]) for f in net.fuse)

    def _first_conv_split(self, frame_u8: Tensor) -> Tensor:
        """The first conv as a sum of convs over chunks of FIRST_CONV_CHUNK input channels.
        Same function; ONNX Runtime runs its blocked-layout (NCHWc) convs only on inputs of
        fewer channels than its block or a multiple of it, and 17 is neither: one conv over
        all 17 falls back to a far slower path, the chunks each take the fast one."""
        conv = self.downs[0]
        y = None
        for c0 in range(0, frame_u8.shape[1], FIRST_CONV_CHUNK):
            part = frame_u8[:, c0 : c0 + FIRST_CONV_CHUNK].float()
            weight = conv.weight[:, c0 : c0 + FIRST_CONV_CHUNK]
            bias = conv.bias if y is None else None
            z = nnf.conv2d(part, weight, bias, conv.stride, conv.padding)
            y = z if y is None else z + y
        return torch.relu(y)

    def forward(self, frame_u8: Tensor, split_first_conv: bool = False) -> Tensor:
        """frame (1, C, H, W) uint8 -> F (1, Cf, h, w)."""
        if split_first_conv:
            x = self._first_conv_split(frame_u8)
        else:
            x = torch.relu(self.downs[0](frame_u8.to(torch.float32, memory_format=CHANNELS_LAST)))
        skips = [self.blocks[0](x)]
        for down, blocks in zip(self.downs[1:], self.blocks[1:], strict=True):
            skips.append(blocks(torch.relu(down(skips[-1]))))
        y = self.top(skips[-1])
        for lateral, fuse, skip in zip(self.lateral, self.fuse, reversed(skips[:-1]), strict=False):
            y = nnf.interpolate(y, size=skip.shape[-2:], mode="nearest")
            y = fuse(y + lateral(skip))
        return y


def window_table(h: int, w: int, size: int) -> Tensor:
    """(h * w, size * size) long: for each flat cell, the flat indices of the size x size
    window centred on it, h * w (one extra zero cell) where the window leaves the map."""
    offsets = torch.arange(size) - size // 2
    rows = torch.arange(h).repeat_interleave(w)[:, None, None] + offsets[None, :, None]
    cols = torch.arange(w).repeat(h)[:, None, None] + offsets[None, None, :]
    inside = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
    return torch.where(inside, rows * w + cols, h * w).reshape(h * w, size * size)


class FastChauffeurNet(nn.Module):
    """frame (1, C, H, W) uint8 -> waypoints_px (N, 2) (u, v), heading (N,) rad relative to
    the view's up axis, speed (N,) m/s: ChauffeurNet.forward's arg-max inference, those three
    outputs only. A copy: later changes to the source model do not reach it."""

    def __init__(self, model: ChauffeurNet) -> None:
        super().__init__()
        cfg = model.cfg
        self.cfg = cfg
        rnn = model.agent_rnn
        self.n = cfg.n_waypoints
        self.stride = cfg.output_stride
        self.window_px = rnn.crop + 2
        h = w = cfg.output_px
        with torch.no_grad():
            self.feature_net = FoldedFeatureNet(model.feature_net)
            self.in_features = copy.deepcopy(rnn.in_features)
            w_state = rnn.in_state.weight  # (W, 3, 1, 1): memory, box, k plane
            self.in_state = nn.Conv2d(2, w_state.shape[0], 1, bias=False)
            self.in_state.weight.copy_(w_state[:, :2])
            k = torch.arange(1, self.n + 1, dtype=w_state.dtype) / self.n
            # (N, W): the state conv's bias + its k-plane part at iteration k.
            k_bias = rnn.in_state.bias[None] + k[:, None] * w_state[:, 2, 0, 0]
            self.register_buffer("k_bias", k_bias)
            self.body = copy.deepcopy(rnn.body)
            self.heads = copy.deepcopy(rnn.heads)
            self.meta_conv = copy.deepcopy(rnn.meta_conv)
            self.meta_fc = copy.deepcopy(rnn.meta_fc)
            table = window_table(h, w, self.window_px)
            self.register_buffer("windows_of", table.clamp(max=h * w - 1))
            self.register_buffer("inside_of", (table < h * w).float())
        self.to(memory_format=CHANNELS_LAST)
        self.eval()
        self.requires_grad_(False)

    def _box0(self, frame_u8: Tensor) -> Tensor:
        c = self.cfg.ego_box_channel
        ego = (frame_u8[:, c : c + 1] > 0).float()
        return nnf.avg_pool2d(ego, self.stride, self.stride)  # (1, 1, h, w) area fractions

    def _step(self, base: Tensor, k: int, memory: Tensor, box: Tensor) -> tuple[Tensor, Tensor]:
        """One AgentRNN iteration without its meta-prediction: the agent features x
        (1, W, h, w) and the logits (1, 2, h, w)."""
        state = torch.cat([memory, box], dim=1)  # (1, 2, h, w)
        # conv + add + relu, in the order ONNX Runtime fuses into one blocked-layout conv.
        x = torch.relu(nnf.conv2d(state, self.in_state.weight, self.k_bias[k]) + base)
        for conv in self.body:
            x = torch.relu(conv(x) + x)
        return x, self.heads(x)

    def _meta(
        self, windows: list[Tensor], means: list[Tensor], cell_uv: Tensor
    ) -> tuple[Tensor, Tensor, Tensor]:
        """windows N x (W, s, s), means N x (W,), cell_uv (N, 2) -> the three outputs."""
        local = torch.relu(self.meta_conv(torch.stack(windows))).flatten(1)
        meta = self.meta_fc(torch.cat([local, torch.stack(means)], dim=1))  # (N, 4)
        waypoints_px = (cell_uv + torch.sigmoid(meta[:, :2])) * self.stride
        return waypoints_px, meta[:, 2], meta[:, 3]

    def forward(self, frame_u8: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        features = self.feature_net(frame_u8, split_first_conv=True)
        _, _, h, w = features.shape
        width, s = self.k_bias.shape[1], self.window_px
        base = self.in_features(features)
        box = self._box0(frame_u8)
        memory = torch.zeros_like(box)
        cell_ids = torch.arange(h * w)
        windows, means, flats = [], [], []
        for k in range(self.n):
            x, logits = self._step(base, k, memory, box)
            flat = logits[0, 0].reshape(-1).argmax()
            # The window: a gather of its cells, zero where it leaves the map.
            cells, inside = self.windows_of[flat], self.inside_of[flat]
            window = x.reshape(width, h * w).index_select(1, cells) * inside
            windows.append(window.view(width, s, s))
            means.append(x.mean(dim=(2, 3))[0])
            flats.append(flat)
            memory = memory + (cell_ids == flat).float().view(1, 1, h, w)
            box = torch.sigmoid(logits[:, 1:2])
        flat_all = torch.stack(flats)
        cell_uv = torch.stack([flat_all % w, torch.div(flat_all, w, rounding_mode="floor")], 1)
        return self._meta(windows, means, cell_uv.float())

    def forward_eager(self, frame_u8: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        """forward for torch eager: the arg-max read as Python ints, windows sliced."""
        features = self.feature_net(frame_u8)
        _, _, h, w = features.shape
        width, r = self.k_bias.shape[1], self.window_px // 2
        base = self.in_features(features)
        box = self._box0(frame_u8)
        memory = torch.zeros_like(box)
        windows, means, cells = [], [], []
        for k in range(self.n):
            x, logits = self._step(base, k, memory, box)
            row, col = divmod(int(logits[0, 0].argmax()), w)
            window = torch.zeros(width, 2 * r + 1, 2 * r + 1)
            r0, r1 = max(row - r, 0), min(row + r + 1, h)  # the window's rows inside the map
            c0, c1 = max(col - r, 0), min(col + r + 1, w)
            window[:, r0 - row + r : r1 - row + r, c0 - col + r : c1 - col + r] = x[
                0, :, r0:r1, c0:c1
            ]
            windows.append(window)
            means.append(x.mean(dim=(2, 3))[0])
            cells.append((col, row))
            memory = memory.clone()
            memory[0, 0, row, col] += 1.0
            box = torch.sigmoid(logits[:, 1:2])
        return self._meta(windows, means, torch.tensor(cells, dtype=torch.float32))
