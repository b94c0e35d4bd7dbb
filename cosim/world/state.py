"""World snapshot types: what the session reads from SUMO at one tick.

Conventions (used everywhere in cosim):
- Positions are SUMO network coordinates in metres (x east, y north).
- Headings are radians, mathematical convention: 0 = +x (east), counter-clockwise positive.
  (SUMO's compass degrees are converted once, in the session.)
- An actor's pose is the centre of its bounding box, not SUMO's front bumper.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from enum import IntEnum
from functools import cached_property
from types import MappingProxyType

import numpy as np

from controllers.vehicle import VehicleParams

TICK_S = 0.2  # the harness's tick: SUMO's step length, the paper's delta t
EGO_ID = "ego"  # the ego's vehicle id in SUMO
EGO_TYPE_ID = "cosim_ego"  # its vType and route in SUMO (route files must not take them)
EGO_ROUTE_ID = "cosim_ego_route"

UNKNOWN_LIGHT = "?"  # a signal letter the perception model could not read
SIGNAL_LETTERS = "rygGsuoO"  # the letters of a light's state SUMO shows
# The ego's size unless a scenario says otherwise: the vehicle model's passenger car.
EGO_LENGTH_M = VehicleParams().length_m
EGO_WIDTH_M = VehicleParams().width_m

CYCLIST_VCLASSES = frozenset({"bicycle", "moped", "motorcycle"})  # SUMO vClasses drawn as cyclists


def _freeze(*arrays: object) -> None:
    """Make the arrays read-only where they are built: the policy is shown the harness's own
    objects, and a write into one fails in the writer's code instead of moving what the
    metrics are computed on."""
    for a in arrays:
        if isinstance(a, np.ndarray):
            a.flags.writeable = False


def actor_type_id(actor_id: str) -> str:
    """The vType a scripted vehicle gets in SUMO (route files must not take it)."""
    return f"{actor_id}_type"


def actor_route_id(actor_id: str) -> str:
    """The route a scripted vehicle gets in SUMO (route files must not take it)."""
    return f"{actor_id}_route"


class ActorKind(IntEnum):
    """Kind of a dynamic object; the value is also its raster code."""

    VEHICLE = 1
    CYCLIST = 2
    PEDESTRIAN = 3


@dataclass(frozen=True)
class Actors:
    """All non-ego dynamic objects at one tick.

    ids: (N,) str; kind: (N,) int8 ActorKind values; xy_m: (N, 2) box centres;
    heading_rad: (N,); speed_mps: (N,); length_m, width_m: (N,) box sizes;
    parked: (N,) bool, True for scripted stationary obstacles. The arrays are made read-only
    when the Actors are built (the policy reads these very arrays).
    """

    ids: np.ndarray
    kind: np.ndarray
    xy_m: np.ndarray
    heading_rad: np.ndarray
    speed_mps: np.ndarray
    length_m: np.ndarray
    width_m: np.ndarray
    parked: np.ndarray

    def __post_init__(self) -> None:
        _freeze(*(getattr(self, f.name) for f in fields(self)))

    @staticmethod
    def empty() -> Actors:
        return Actors(
            ids=np.zeros(0, dtype=object),
            kind=np.zeros(0, dtype=np.int8),
            xy_m=np.zeros((0, 2)),
            heading_rad=np.zeros(0),
            speed_mps=np.zeros(0),
            length_m=np.zeros(0),
            width_m=np.zeros(0),
            parked=np.zeros(0, dtype=bool),
        )

    def __len__(self) -> int:
        return len(self.ids)

    @cached_property
    def boxes_table(self) -> np.ndarray:
        """(N, 6) float: x_m, y_m, heading_rad, length_m, width_m, kind; built once per tick,
        so that a raster of several ticks stacks one array per tick (treat it as read-only)."""
        out = np.empty((len(self.ids), 6))
        out[:, 0:2] = self.xy_m.reshape(-1, 2)
        out[:, 2] = self.heading_rad
        out[:, 3] = self.length_m
        out[:, 4] = self.width_m
        out[:, 5] = self.kind
        out.flags.writeable = False
        return out

    def concat(self, other: Actors) -> Actors:
        """These actors followed by `other`'s."""
        if len(other) == 0:
            return self
        if len(self) == 0:
            return other
        return Actors(
            ids=np.concatenate([self.ids.astype(object), other.ids]),
            kind=np.concatenate([self.kind, other.kind]).astype(np.int8),
            xy_m=np.concatenate([self.xy_m.reshape(-1, 2), other.xy_m]),
            heading_rad=np.concatenate([self.heading_rad, other.heading_rad]),
            speed_mps=np.concatenate([self.speed_mps, other.speed_mps]),
            length_m=np.concatenate([self.length_m, other.length_m]),
            width_m=np.concatenate([self.width_m, other.width_m]),
            parked=np.concatenate([self.parked, other.parked]),
        )

    def validate(self) -> None:
        n = len(self.ids)
        for name in ("kind", "heading_rad", "speed_mps", "length_m", "width_m", "parked"):
            if getattr(self, name).shape != (n,):
                raise ValueError(f"Actors.{name} must have shape ({n},)")
        if self.xy_m.shape != (n, 2):
            raise ValueError(f"Actors.xy_m must have shape ({n}, 2)")

    def select(self, mask: np.ndarray) -> Actors:
        """The subset of actors where mask (N,) bool is True."""
        return Actors(
            ids=self.ids[mask],
            kind=self.kind[mask],
            xy_m=self.xy_m[mask],
            heading_rad=self.heading_rad[mask],
            speed_mps=self.speed_mps[mask],
            length_m=self.length_m[mask],
            width_m=self.width_m[mask],
            parked=self.parked[mask],
        )


@dataclass(frozen=True)
class EgoState:
    """The ego at one tick, as the harness holds it (the bicycle model's state).

    Pose is the box centre; accel_mps2 and steer_rad are the last applied commands.
    """

    xy_m: np.ndarray  # (2,)
    heading_rad: float
    speed_mps: float
    accel_mps2: float = 0.0
    steer_rad: float = 0.0
    yaw_rate_radps: float = 0.0

    def __post_init__(self) -> None:
        _freeze(self.xy_m)


@dataclass(frozen=True)
class LightStates:
    """Signal state of every traffic-light controlled link at one tick.

    states maps a tls id to its SUMO state string (one letter per link index); it is a
    read-only copy of the mapping given.
    """

    states: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "states", MappingProxyType(dict(self.states)))

    def __reduce__(self) -> tuple[type, tuple[dict[str, str]]]:
        return LightStates, (dict(self.states),)  # a mapping proxy does not pickle

    def letter(self, tls_id: str, link_index: int) -> str:
        s = self.states.get(tls_id, "")
        return s[link_index] if 0 <= link_index < len(s) else "O"


@dataclass(frozen=True)
class SumoEgoView:
    """The ego as SUMO sees it, for health checks only (never for scoring)."""

    exists: bool
    xy_m: np.ndarray  # (2,) box centre as SUMO places it
    lane_id: str
    speed_mps: float

    def __post_init__(self) -> None:
        _freeze(self.xy_m)


@dataclass(frozen=True)
class Snapshot:
    """Everything the harness reads from SUMO at one tick."""

    time_s: float
    tick: int
    actors: Actors
    lights: LightStates
    sumo_ego: SumoEgoView
