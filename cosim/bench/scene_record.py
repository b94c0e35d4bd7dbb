"""A scene driven once in closed loop, every tick kept as the policy met it: for benches that time
a stage on real ticks (the raster, the learned policy) without rebuilding perception and history.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass, replace
from pathlib import Path

from cosim.loop.callbacks import Tick
from cosim.loop.closed_loop import ClosedLoop
from cosim.loop.simulation import Episode
from cosim.policy.agents import AgentSpec, make_policy
from cosim.policy.api import Observation
from cosim.raster.config import RasterConfig
from cosim.scenario.variations import load_scenarios
from cosim.world.state import Snapshot


@dataclass(frozen=True)
class SceneTick:
    """snapshot: SUMO's truth; observation: what the policy was handed, its history a copy."""

    snapshot: Snapshot
    observation: Observation


class _Keep:
    def __init__(self) -> None:
        self.ticks: list[SceneTick] = []

    def on_tick(self, tick: Tick) -> None:
        obs = tick.observation
        kept = replace(obs, history=obs.history.copy())  # the ring moves on; entries are kept
        self.ticks.append(SceneTick(tick.snapshot, kept))


def record_scene(
    scene_toml: Path,
    duration_s: float | None = None,
    history_config: RasterConfig | None = None,
    agent: str = "idm",
) -> tuple[Episode, list[SceneTick]]:
    """Drive the file's first variation with `agent`; its episode and every tick."""
    variation = load_scenarios(scene_toml)[0]
    if duration_s is not None:
        variation = replace(variation, scenario=replace(variation.scenario, duration_s=duration_s))
    spec = AgentSpec.parse(agent)
    keep = _Keep()
    with tempfile.TemporaryDirectory() as tmp:
        episode = ClosedLoop(
            variation,
            make_policy(spec),
            Path(tmp),
            callbacks=[keep],
            label=spec.label,
            history_config=history_config,
        ).run()
    return episode, keep.ticks
