"""The Policy seam: agents see observations and return trajectories; they never see libsumo.

The runner is the only place that holds both a session and a policy.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np

from cosim.world.episode import EgoDimensions
from cosim.world.state import TICK_S, EgoState, Snapshot

if TYPE_CHECKING:
    from cosim.observe.history import History
    from cosim.world.roadmap import RoadMap
    from cosim.world.route import EgoRoute


@dataclass(frozen=True)
class Trajectory:
    """Future ego poses in the world frame, one row per waypoint.

    xy_m: (K, 2) box centres; heading_rad: (K,); speed_mps: (K,); dt_s: spacing in time,
    the first waypoint lies dt_s after the current tick.
    """

    xy_m: np.ndarray
    heading_rad: np.ndarray
    speed_mps: np.ndarray
    dt_s: float = TICK_S

    def __len__(self) -> int:
        return len(self.xy_m)

    def validate(self) -> None:
        k = len(self.xy_m)
        if k == 0:
            raise ValueError("Trajectory needs at least one waypoint")
        if self.xy_m.shape != (k, 2) or self.heading_rad.shape != (k,):
            raise ValueError("Trajectory arrays disagree in length")
        if self.speed_mps.shape != (k,):
            raise ValueError("Trajectory.speed_mps must have shape (K,)")
        if not (np.all(np.isfinite(self.xy_m)) and np.all(np.isfinite(self.speed_mps))):
            raise ValueError("Trajectory holds non-finite values")


@dataclass(frozen=True)
class ScenarioContext:
    """What a policy may know about the episode before it starts.

    roadmap and route are the map as the policy may see it: without what the scenario ablates
    (`ablation` names it; the harness has removed it already). agent_options: the scenario's
    `agent_options` table, for the policy to read. ego_dims: the ego's box."""

    name: str
    roadmap: RoadMap
    route: EgoRoute
    seed: int
    agent_options: Mapping[str, Any] = field(default_factory=lambda: MappingProxyType({}))
    ego_dims: EgoDimensions = field(default_factory=EgoDimensions)
    ablation: tuple[str, ...] = ()


@dataclass(frozen=True)
class Observation:
    """What a policy sees at one tick.

    snapshot is the perceived world (after the perception model); ego is the ego's true state;
    history holds the past perceived scenes and ego poses, for agents that render them (None
    where a caller builds observations without one).
    """

    snapshot: Snapshot
    ego: EgoState
    history: History | None = None


@runtime_checkable
class Policy(Protocol):
    """A driving policy. `drives_itself` is True only for the expert (SUMO drives the ego).

    Optional: `lateral_law`, the name of the tracker's lateral law the trajectory is to be
    driven with ("preview", the default, or "reactive"; controllers.tracker.LATERAL_LAWS),
    read after each reset.
    """

    name: str
    drives_itself: bool

    def reset(self, context: ScenarioContext) -> None: ...

    def act(self, observation: Observation) -> Trajectory | None: ...
