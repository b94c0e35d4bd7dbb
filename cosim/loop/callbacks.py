"""What the closed loop tells its callbacks: the start, every tick, the end.

A callback is any object with some of on_start(sim), on_tick(tick) and on_end(episode); the
loop calls what it has. `on_tick` comes once per tick after the policy acted and before the
world moves on (on the last tick, where the episode ends, without a trajectory); `on_end` comes
also when the run failed, with None. The video writer and the old `on_tick(tick, snap, ego)`
hook are callbacks like a user's own.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from cosim.policy.api import Observation, Trajectory
from cosim.raster.config import RasterConfig
from cosim.world.state import EgoState, Snapshot

if TYPE_CHECKING:
    from cosim.loop.simulation import Episode, Simulation
    from cosim.results.video import VideoWriter


@dataclass(frozen=True)
class Tick:
    """One tick as the loop saw it.

    snapshot: SUMO's truth; observation: what the policy saw (after perception and ablation);
    trajectory: what it returned (None when SUMO drives, or on the last tick); final: the
    episode ends at this tick (the policy was not asked); policy_s: the policy's wall time.
    """

    index: int
    snapshot: Snapshot
    observation: Observation
    trajectory: Trajectory | None
    final: bool
    policy_s: float = 0.0


class LoopCallback(Protocol):
    def on_start(self, sim: Simulation) -> None: ...

    def on_tick(self, tick: Tick) -> None: ...

    def on_end(self, episode: Episode | None) -> None: ...


TickHook = Callable[[int, Snapshot, EgoState], None]


class HookCallback:
    """A plain function called as hook(tick, true snapshot, ego) at every tick."""

    def __init__(self, hook: TickHook) -> None:
        self.hook = hook

    def on_tick(self, tick: Tick) -> None:
        self.hook(tick.index, tick.snapshot, tick.observation.ego)


class PolicyTimer:
    """The policy's wall time per tick, into the episode's stage times (`cosim bench loop`)."""

    def __init__(self) -> None:
        self.agent_s: list[float] = []

    def on_tick(self, tick: Tick) -> None:
        if not tick.final:
            self.agent_s.append(tick.policy_s)

    def on_end(self, episode: Episode | None) -> None:
        if episode is not None:
            episode.stage_times.agent = self.agent_s


class VideoCallback:
    """An mp4 of the ego view with the policy's trajectory and the controller's path."""

    def __init__(self, path: Path, config: RasterConfig | None = None) -> None:
        self.path = path
        self.config = config or RasterConfig()
        self.sim: Simulation | None = None
        self.writer: VideoWriter | None = None

    def on_start(self, sim: Simulation) -> None:
        from cosim.results.video import VideoWriter

        self.sim = sim
        ablation = sim.variation.scenario.ablation
        self.writer = VideoWriter(self.path, sim.roadmap, sim.route, self.config, ablation)

    def on_tick(self, tick: Tick) -> None:
        if tick.final or self.writer is None or self.sim is None:
            return
        trajectory = tick.trajectory
        self.writer.add_frame(
            tick.observation.history,
            None if trajectory is None else trajectory.xy_m,
            None if trajectory is None else self.sim.controller_path(trajectory),
        )

    def on_end(self, episode: Episode | None) -> None:
        if self.writer is not None:
            self.writer.close()
            self.writer = None
