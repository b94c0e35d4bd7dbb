"""ChauffeurNet shapes, decoding, serialization and a tiny overfit run."""

from __future__ import annotations

import dataclasses
import io
import json

import numpy as np
import pytest
import torch

from agent.config import (
    TRAIN_PRESETS,
    LossConfig,
    ModelConfig,
    TrainPreset,
    train_preset,
)
from agent.losses import Targets, total_loss
from agent.model import ChauffeurNet, ChauffeurNetOutput

pytestmark = pytest.mark.usefixtures("one_thread")


TINY = ModelConfig(
    name="tiny",
    input_px=64,
    m_per_px=0.8,
    ego_px=(32, 48),
    output_stride=4,
    feature_widths=(8, 16, 16),
    blocks_per_stage=(0, 1, 1),
    feature_channels=16,
    agent_width=16,
    agent_dilations=(1, 2),
    meta_width=16,
    perception_width=8,
    perception_dilations=(1,),
    road_width=8,
)


def _check_shapes(out: ChauffeurNetOutput, cfg: ModelConfig, batch: int) -> None:
    n, h = cfg.n_waypoints, cfg.output_px
    assert out.waypoint_logits.shape == (batch, n, h, h)
    assert out.box_logits.shape == (batch, n, h, h)
    assert out.subpixel.shape == (batch, n, 2)
    assert out.heading.shape == (batch, n)
    assert out.speed.shape == (batch, n)
    assert out.waypoints_px.shape == (batch, n, 2)


@pytest.mark.parametrize("cfg", [ModelConfig.default(), TINY], ids=["default", "tiny"])
def test_forward_shapes_and_decoding(cfg: ModelConfig) -> None:
    torch.manual_seed(0)
    model = ChauffeurNet(cfg)
    side = cfg.input_px
    frame = torch.randint(0, 256, (2, cfg.in_channels, side, side), dtype=torch.uint8)
    out = model(frame, objects_now=torch.zeros(2, side, side))
    _check_shapes(out, cfg, 2)
    assert out.objects_logits.shape == (2, cfg.n_waypoints, cfg.output_px, cfg.output_px)
    assert out.road_logits.shape == (2, 1, cfg.output_px, cfg.output_px)
    assert torch.all((out.subpixel >= 0) & (out.subpixel < 1))
    # Without teacher forcing the decoded waypoint is (arg-max cell + sub-pixel) * stride.
    flat = out.waypoint_logits.flatten(2).argmax(-1)  # (B, N)
    h = cfg.output_px
    cell_uv = torch.stack([flat % h, flat // h], -1).float()
    assert torch.allclose(out.waypoints_px, (cell_uv + out.subpixel) * cfg.output_stride)


def test_teacher_forcing_uses_ground_truth_cells() -> None:
    torch.manual_seed(0)
    model = ChauffeurNet(TINY)
    frame = torch.randint(0, 256, (1, 17, 64, 64), dtype=torch.uint8)
    teacher = torch.stack([torch.full((10,), 33.7), 47.0 - 2.5 * torch.arange(1, 11)], -1)[None]
    out = model(frame, teacher_waypoints_px=teacher)
    # Decoded at the ground-truth cell, refined by the predicted sub-pixel offset.
    assert torch.equal(torch.floor(out.waypoints_px / 4), torch.floor(teacher / 4))
    free = model(frame)
    assert not torch.equal(free.waypoints_px, out.waypoints_px)


def test_uint8_and_unit_float_inputs_agree_and_objects_default_to_newest_frame() -> None:
    torch.manual_seed(0)
    model = ChauffeurNet(TINY).eval()
    frame = torch.randint(0, 2, (1, 17, 64, 64), dtype=torch.uint8) * 255
    with torch.no_grad():
        a = model(frame)
        b = model(frame.float() / 255, objects_now=frame[:, 15] > 0)
    assert torch.allclose(a.waypoint_logits, b.waypoint_logits, atol=1e-5)
    assert torch.allclose(a.objects_logits, b.objects_logits, atol=1e-5)


def test_infer_skips_auxiliary_heads_and_keeps_training_mode() -> None:
    torch.manual_seed(0)
    model = ChauffeurNet(TINY).train()
    frame = torch.randint(0, 256, (1, 17, 64, 64), dtype=torch.uint8)
    out = model.infer(frame)
    _check_shapes(out, TINY, 1)
    assert out.objects_logits is None and out.road_logits is None
    assert model.training
    full = model.infer(frame, with_perception=True, with_road=True)
    assert torch.equal(full.waypoints_px, out.waypoints_px)
    assert full.objects_logits is not None and full.road_logits is not None


def test_state_dict_round_trip_weights_only() -> None:
    torch.manual_seed(0)
    model = ChauffeurNet(TINY)
    # A few train-mode passes move the BatchNorm running statistics off their defaults.
    for _ in range(3):
        model(torch.randint(0, 256, (2, 17, 64, 64), dtype=torch.uint8))
    buffer = io.BytesIO()
    torch.save(model.state_dict(), buffer)
    buffer.seek(0)
    restored = ChauffeurNet(TINY)
    restored.load_state_dict(torch.load(buffer, weights_only=True))
    frame = torch.randint(0, 256, (1, 17, 64, 64), dtype=torch.uint8)
    a = model.infer(frame, with_perception=True, with_road=True)
    b = restored.infer(frame, with_perception=True, with_road=True)
    for field in dataclasses.fields(ChauffeurNetOutput):
        assert torch.equal(getattr(a, field.name), getattr(b, field.name)), field.name


def test_configs_round_trip_through_json_and_reject_unknown_keys() -> None:
    for cfg in (ModelConfig.default(), ModelConfig.paper(), TINY):
        assert ModelConfig.from_dict(json.loads(json.dumps(cfg.to_dict()))) == cfg
    for loss_cfg in TRAIN_PRESETS.values():
        assert LossConfig.from_dict(json.loads(json.dumps(loss_cfg.to_dict()))) == loss_cfg
    with pytest.raises(ValueError, match="unknown keys"):
        ModelConfig.from_dict({"input_px": 200, "widht": 3})
    with pytest.raises(ValueError):
        ModelConfig(input_px=202)  # not a multiple of the output stride


def test_train_presets_match_the_paper_table() -> None:
    table = {  # model: (w_imit, w_env, imitation dropout p, perturbation)
        "M0": (1.0, 0.0, 0.0, False),
        "M1": (1.0, 0.0, 0.0, True),
        "M2": (1.0, 1.0, 0.0, True),
        "M3": (0.5, 1.0, 0.0, True),
        "M4": (1.0, 1.0, 0.5, True),
    }
    for name, (w_imit, w_env, p, perturbed) in table.items():
        cfg = train_preset(name)
        assert cfg == TrainPreset(name).loss_config
        assert (cfg.w_imit, cfg.w_env, cfg.imitation_dropout_p, cfg.use_perturbation) == (
            w_imit,
            w_env,
            p,
            perturbed,
        )
        assert cfg.past_dropout_p == 0.5 and cfg.perturbed_weight == 0.1
    with pytest.raises(ValueError):
        train_preset("M5")


def _box(mask: np.ndarray, u: float, v: float, half_w: int, half_l: int) -> None:
    """Axis-aligned box centred on (u, v) pixels, heading up."""
    ui, vi = int(u), int(v)
    mask[max(vi - half_l, 0) : max(vi + half_l, 0), max(ui - half_w, 0) : ui + half_w] = 1


def _straight_examples(steps_px: list[float]) -> tuple[torch.Tensor, Targets]:
    """Synthetic 64 px scenes: straight road, ego at (32, 48) heading up at several speeds; the
    past-poses trail tells the speed, the future is straight ahead at that speed."""
    n, side, u0, v0 = 10, 64, 32.5, 48.5
    frames, waypoints, box_future, objects = [], [], [], []
    for step in steps_px:
        frame = np.zeros((17, side, side), dtype=np.uint8)
        frame[0:3, :, 20:44] = 80  # road surface
        frame[9, :49, 31:34] = 255  # route straight ahead
        _box(frame[10], u0, v0, 2, 4)
        for c in range(11, 16):  # a parked car beside the road, all frames
            _box(frame[c], 12, 20, 2, 4)
        for j in range(1, 6):  # past poses
            frame[16, min(int(v0 + j * step), side - 1), int(u0)] = 255
        wp = np.stack([np.full(n, u0), v0 - step * np.arange(1, n + 1)], -1)
        boxes = np.zeros((n, side, side), dtype=np.float32)
        for k in range(n):
            _box(boxes[k], wp[k, 0], wp[k, 1], 2, 4)
        frames.append(frame)
        waypoints.append(wp)
        box_future.append(boxes)
        objects.append(np.repeat(frame[15:16] / 255.0, n, 0))
    b = len(steps_px)
    road = np.zeros((b, side, side), dtype=np.float32)
    road[:, :, 20:44] = 1
    geom = np.zeros_like(road)
    geom[:, :50, 30:35] = 1
    speeds = torch.tensor(steps_px, dtype=torch.float32)[:, None] * 0.8 / 0.2
    targets = Targets(
        waypoints_px=torch.tensor(np.array(waypoints), dtype=torch.float32),
        heading_rad=torch.zeros(b, n),
        speed_mps=speeds.expand(b, n).clone(),
        ego_box_future=torch.tensor(np.array(box_future)),
        objects_future=torch.tensor(np.array(objects), dtype=torch.float32),
        road_mask=torch.tensor(road),
        geom_mask=torch.tensor(geom),
        weight=torch.ones(b),
    )
    return torch.tensor(np.array(frames)), targets


def _fit_tiny(preset: TrainPreset, steps: int = 200) -> tuple[ChauffeurNet, list[dict]]:
    torch.manual_seed(0)
    frames, targets = _straight_examples([1.75, 3.25])
    objects_now = frames[:, 15] > 0
    model = ChauffeurNet(TINY)
    optimizer = torch.optim.Adam(model.parameters(), lr=5e-3)
    generator = torch.Generator().manual_seed(0)
    logs = []
    for _ in range(steps):
        out = model(frames, objects_now=objects_now, teacher_waypoints_px=targets.waypoints_px)
        loss, log = total_loss(out, targets, preset.loss_config, generator)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        logs.append(log)
    return model, logs


@pytest.mark.slow
def test_tiny_model_overfits_straight_ahead_examples() -> None:
    """Imitation alone (M0) fits the waypoints to within 2 px in 300 steps, free running; with the
    environment losses (M2, per box area) the box heatmaps leave the non-road and
    off-geometry area within the same steps and the whole loss falls fivefold."""
    frames, targets = _straight_examples([1.75, 3.25])
    model, logs = _fit_tiny(TrainPreset.M0, steps=300)  # 200 fit on 2 threads, not on 1
    assert np.mean([g["total"] for g in logs[-5:]]) < np.mean([g["total"] for g in logs[:5]]) / 5
    out = model.infer(frames)  # free running: arg-max memory, eval-mode BatchNorm
    error_px = (out.waypoints_px - targets.waypoints_px).norm(dim=-1)  # (B, N)
    assert error_px.max() < 2.0, error_px
    _, logs = _fit_tiny(TrainPreset.M2)
    assert np.mean([g["total"] for g in logs[-5:]]) < np.mean([g["total"] for g in logs[:5]]) / 5
    assert logs[-1]["environment"] < 0.01 * logs[0]["environment"]
