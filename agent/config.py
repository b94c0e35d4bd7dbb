"""Model and training-loss configuration for ChauffeurNet, JSON-serializable (saved beside weights).

Presets:
- ModelConfig.default(): 200 px at 0.4 m/px (the paper's 80 m x 80 m view), heatmaps at 1/4 input
  resolution, sized so FeatureNet + AgentRNN (N=10) + PerceptionRNN runs in ~35 ms on 2 CPU threads.
- ModelConfig.paper(): the paper's 400 px at 0.2 m/px, ego at (200, 320), wider nets.
- LossConfig M0..M4: the paper's model-configuration table ("Experiments/Models").
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, fields
from enum import Enum
from typing import Any

# Input channel layout of the rasterizer's default frame (17 channels).
EGO_BOX_CHANNEL = 10  # current ego box, t = 0
OBJECTS_NOW_CHANNEL = 15  # dynamic objects, newest frame of T_scene
PAST_POSES_CHANNEL = 16  # trail of past ego poses


def _from_dict(cls: type, data: dict[str, Any]) -> Any:
    """Build a frozen dataclass from a JSON dict; unknown keys are an error, lists become tuples."""
    names = {f.name for f in fields(cls)}
    unknown = sorted(set(data) - names)
    if unknown:
        raise ValueError(f"{cls.__name__}: unknown keys {unknown}")
    values = {k: tuple(v) if isinstance(v, list) else v for k, v in data.items()}
    return cls(**values)


MAX_WIDTH = 1024  # channels of any one layer
MAX_INPUT_PX = 4096  # `cosim render --px`'s bound too
# ModelConfig's integer fields and their bounds, inclusive: a sidecar is read into it, and a
# width of a billion or a text stride would only show when the model is built or run.
_INT_BOUNDS: dict[str, tuple[int, int]] = {
    "in_channels": (1, 256),
    "input_px": (8, MAX_INPUT_PX),
    "output_stride": (1, 64),
    "feature_channels": (1, MAX_WIDTH),
    "agent_width": (1, MAX_WIDTH),
    "meta_width": (1, MAX_WIDTH),
    "meta_crop_px": (1, 63),
    "perception_width": (1, MAX_WIDTH),
    "road_width": (1, MAX_WIDTH),
    "n_waypoints": (1, 100),
    "ego_box_channel": (0, 255),
    "objects_now_channel": (0, 255),
}
# Tuple fields: (least value, greatest value, least length, greatest length).
_TUPLE_BOUNDS: dict[str, tuple[int, int, int, int]] = {
    "feature_widths": (1, MAX_WIDTH, 1, 8),
    "blocks_per_stage": (0, 16, 1, 8),
    "agent_dilations": (1, 64, 1, 8),
    "perception_dilations": (1, 64, 1, 8),
    "ego_px": (0, MAX_INPUT_PX, 2, 2),
}


def _is_int(value: object) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _check_model_fields(cfg: ModelConfig) -> None:
    """Every field of its kind and within bounds; ValueError naming the field otherwise."""
    if not isinstance(cfg.name, str):
        raise ValueError(f"name: expected a string, got {cfg.name!r:.40}")
    for name, (lo, hi) in _INT_BOUNDS.items():
        value = getattr(cfg, name)
        if not _is_int(value) or not lo <= value <= hi:
            raise ValueError(f"{name}: expected an integer in [{lo}, {hi}], got {value!r:.40}")
    for name, (lo, hi, n_lo, n_hi) in _TUPLE_BOUNDS.items():
        value = getattr(cfg, name)
        if not (
            isinstance(value, tuple)
            and n_lo <= len(value) <= n_hi
            and all(_is_int(v) and lo <= v <= hi for v in value)
        ):
            raise ValueError(
                f"{name}: expected {n_lo}..{n_hi} integers in [{lo}, {hi}], got {value!r:.60}"
            )
    m = cfg.m_per_px
    if (
        isinstance(m, bool)
        or not isinstance(m, (int, float))
        or not (0 < m <= 10 and math.isfinite(m))
    ):
        raise ValueError(f"m_per_px: expected a number in (0, 10], got {m!r:.40}")


def _to_dict(obj: Any) -> dict[str, Any]:
    return {k: list(v) if isinstance(v, tuple) else v for k, v in dataclasses.asdict(obj).items()}


@dataclass(frozen=True)
class ModelConfig:
    """Architecture of ChauffeurNet.

    Heatmaps (waypoints, boxes, objects, road) live at input_px / output_stride per side.
    feature_widths are the encoder widths at strides 2, 4, 8, ...; the decoder upsamples with skip
    connections back to output_stride and emits feature_channels channels (F).
    """

    name: str = "default"
    in_channels: int = 17
    input_px: int = 200  # H = W
    m_per_px: float = 0.4  # ground sampling of the rasterizer (informational for the model)
    ego_px: tuple[int, int] = (100, 160)  # (u0, v0): ego position in input pixels
    output_stride: int = 4
    feature_widths: tuple[int, ...] = (16, 24, 32, 48)
    blocks_per_stage: tuple[int, ...] = (0, 1, 1, 1)  # residual blocks after each stride
    feature_channels: int = 32
    agent_width: int = 24
    agent_dilations: tuple[int, ...] = (1, 2)  # one residual 3x3 conv each, per iteration
    meta_width: int = 16
    meta_crop_px: int = 3  # odd side of the window around the waypoint cell fed to the FC layer
    perception_width: int = 16
    perception_dilations: tuple[int, ...] = (2,)
    road_width: int = 16
    n_waypoints: int = 10
    ego_box_channel: int = EGO_BOX_CHANNEL  # B_0 for the AgentRNN
    objects_now_channel: int = OBJECTS_NOW_CHANNEL  # Obj_0 when objects_now is not given

    def __post_init__(self) -> None:
        _check_model_fields(self)
        n_down = len(self.feature_widths)
        stride_log2 = math.log2(self.output_stride)
        if not stride_log2.is_integer() or not 1 <= stride_log2 <= n_down:
            raise ValueError(f"output_stride must be 2**k with 1 <= k <= {n_down}")
        if self.input_px % self.output_stride:
            raise ValueError("input_px must be a multiple of output_stride")
        if len(self.blocks_per_stage) != n_down:
            raise ValueError("blocks_per_stage needs one entry per feature_widths entry")
        if self.meta_crop_px % 2 == 0:
            raise ValueError("meta_crop_px must be odd")
        for ch in (self.ego_box_channel, self.objects_now_channel):
            if not 0 <= ch < self.in_channels:
                raise ValueError(f"channel index {ch} outside in_channels={self.in_channels}")

    @property
    def output_px(self) -> int:
        """Side of every heatmap (h = w)."""
        return self.input_px // self.output_stride

    @staticmethod
    def default() -> ModelConfig:
        return ModelConfig()

    @staticmethod
    def paper() -> ModelConfig:
        return ModelConfig(
            name="paper",
            input_px=400,
            m_per_px=0.2,
            ego_px=(200, 320),
            output_stride=4,
            feature_widths=(32, 64, 96, 128, 128),
            blocks_per_stage=(1, 2, 2, 2, 2),
            feature_channels=64,
            agent_width=64,
            agent_dilations=(1, 2, 4, 8),
            meta_width=32,
            perception_width=32,
            perception_dilations=(1, 2, 4),
            road_width=32,
        )

    def to_dict(self) -> dict[str, Any]:
        return _to_dict(self)

    @staticmethod
    def from_dict(data: dict[str, Any]) -> ModelConfig:
        return _from_dict(ModelConfig, data)


@dataclass(frozen=True)
class LossConfig:
    """Weights of the two loss groups and the training-data ingredients of one ablation model.

    imitation_dropout_p: probability that an example's imitation weight is 0 (else w_imit).
    past_dropout_p: fraction of examples whose past-poses channel keeps only (u0, v0).
    perturbed_weight: weight of a perturbed example's imitation terms relative to a real one's.
    env_per_box_area: environment overlaps divided by the ego box's area instead of the view's
    (agent.losses); False is the paper's literal 1/WH.
    """

    name: str = "M4"
    w_imit: float = 1.0
    w_env: float = 1.0
    imitation_dropout_p: float = 0.5
    use_perturbation: bool = True
    past_dropout_p: float = 0.5
    perturbed_weight: float = 0.1
    env_per_box_area: bool = True

    def __post_init__(self) -> None:
        if not isinstance(self.name, str):
            raise ValueError(f"name: expected a string, got {self.name!r:.40}")
        for name in ("use_perturbation", "env_per_box_area"):
            if not isinstance(getattr(self, name), bool):
                raise ValueError(f"{name}: expected true or false, got {getattr(self, name)!r:.40}")
        for name in (
            "w_imit",
            "w_env",
            "perturbed_weight",
            "imitation_dropout_p",
            "past_dropout_p",
        ):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"{name}: expected a number, got {value!r:.40}")
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"{name}: expected a finite number >= 0, got {value!r}")
        for p in (self.imitation_dropout_p, self.past_dropout_p):
            if not 0.0 <= p <= 1.0:
                raise ValueError("dropout probabilities must lie in [0, 1]")

    def to_dict(self) -> dict[str, Any]:
        return _to_dict(self)

    @staticmethod
    def from_dict(data: dict[str, Any]) -> LossConfig:
        return _from_dict(LossConfig, data)


# The paper's model-configuration table; every model uses past-motion dropout (50 %).
TRAIN_PRESETS: dict[str, LossConfig] = {
    "M0": LossConfig("M0", w_imit=1.0, w_env=0.0, imitation_dropout_p=0.0, use_perturbation=False),
    "M1": LossConfig("M1", w_imit=1.0, w_env=0.0, imitation_dropout_p=0.0, use_perturbation=True),
    "M2": LossConfig("M2", w_imit=1.0, w_env=1.0, imitation_dropout_p=0.0, use_perturbation=True),
    "M3": LossConfig("M3", w_imit=0.5, w_env=1.0, imitation_dropout_p=0.0, use_perturbation=True),
    "M4": LossConfig("M4", w_imit=1.0, w_env=1.0, imitation_dropout_p=0.5, use_perturbation=True),
}


class TrainPreset(str, Enum):
    """Ablation model names of the paper; .loss_config gives the matching LossConfig."""

    M0 = "M0"  # imitation with past dropout
    M1 = "M1"  # M0 + trajectory perturbation
    M2 = "M2"  # M1 + environment losses
    M3 = "M3"  # M2 with less imitation (w_imit 0.5)
    M4 = "M4"  # M2 with imitation dropout (p = 0.5)

    @property
    def loss_config(self) -> LossConfig:
        return TRAIN_PRESETS[self.value]


def train_preset(name: str) -> LossConfig:
    """The LossConfig of ablation model `name` (M0..M4)."""
    try:
        return TRAIN_PRESETS[TrainPreset(name).value]
    except ValueError:
        raise ValueError(f"unknown train preset {name!r}; known: {sorted(TRAIN_PRESETS)}") from None
