"""The closed loop: the one place that holds both a Simulation and a policy.

    obs = sim.observe(); trajectory = policy.act(obs); sim.propagate(trajectory)

every 0.2 s tick until the episode ends; callbacks (cosim.loop.callbacks) see the start, each
tick and the end: the video writer, the policy's timing and users' own hooks. The policy is
called through cosim.policy.guard, so a failing policy is an error naming it. Every tick is
recorded in an EpisodeLog; metrics and the outcome are derived from it after.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from controllers.vehicle import VehicleParams
from cosim.loop.callbacks import HookCallback, PolicyTimer, Tick, TickHook, VideoCallback
from cosim.loop.simulation import Episode, Simulation
from cosim.policy import guard as policy_guard
from cosim.policy.agents import AgentSpec, make_policy
from cosim.policy.api import Policy
from cosim.raster.config import RasterConfig
from cosim.scenario.variations import Variation


def _notify(callbacks: Sequence[Any], method: str, *args: Any) -> None:
    for callback in callbacks:
        fn = getattr(callback, method, None)
        if fn is not None:
            fn(*args)


class ClosedLoop:
    """Runs one variation with one policy in one SUMO session."""

    def __init__(
        self,
        variation: Variation,
        policy: Policy,
        out_dir: Path,
        seed: int | None = None,
        vehicle: VehicleParams | None = None,
        on_tick: TickHook | None = None,
        video_path: Path | None = None,
        record_traffic_path: Path | None = None,
        callbacks: Sequence[Any] = (),
        label: str | None = None,
        history_config: RasterConfig | None = None,
    ) -> None:
        self.variation = variation
        self.policy = policy
        self.out_dir = out_dir
        self.seed = seed
        self.vehicle = vehicle or VehicleParams()
        self.video_path = video_path
        self.record_traffic_path = record_traffic_path
        self.history_config = history_config
        # What errors call the policy: its spec's label, else its own name.
        self.label = label or str(getattr(policy, "name", type(policy).__name__))
        self.callbacks: list[Any] = [PolicyTimer()]
        if video_path is not None:
            self.callbacks.append(VideoCallback(video_path))
        if on_tick is not None:
            self.callbacks.append(HookCallback(on_tick))
        self.callbacks.extend(callbacks)

    @property
    def drives_itself(self) -> bool:
        """True only for the expert: SUMO drives the ego, the policy's output is ignored."""
        return bool(getattr(self.policy, "drives_itself", False))

    def simulation(self) -> Simulation:
        return Simulation(
            self.variation,
            self.out_dir,
            seed=self.seed,
            vehicle=self.vehicle,
            drives_itself=self.drives_itself,
            record_traffic_path=self.record_traffic_path,
            history_config=self.history_config,
        )

    def run(self) -> Episode:
        sim = self.simulation()
        policy, label, callbacks = self.policy, self.label, self.callbacks
        episode: Episode | None = None
        try:
            with sim:
                policy_guard.reset_policy(policy, label, sim.context)
                sim.use_lateral_law(policy_guard.lateral_law(policy, label))
                sim.start()
                _notify(callbacks, "on_start", sim)
                while True:
                    obs = sim.observe()
                    if sim.done:
                        _notify(callbacks, "on_tick", Tick(sim.tick, sim.snapshot, obs, None, True))
                        break
                    t0 = time.perf_counter()
                    trajectory = policy_guard.act(policy, label, obs, self.drives_itself)
                    policy_s = time.perf_counter() - t0
                    tick = Tick(sim.tick, sim.snapshot, obs, trajectory, False, policy_s)
                    _notify(callbacks, "on_tick", tick)
                    sim.propagate(trajectory)
                    if sim.done:
                        break
                episode = sim.finish()
        finally:
            _notify(callbacks, "on_end", episode)
        return episode


def run_episode(
    variation: Variation, agent: AgentSpec | Policy, out_dir: Path, seed: int | None = None
) -> Episode:
    if isinstance(agent, AgentSpec):
        return ClosedLoop(
            variation, make_policy(agent), out_dir, seed=seed, label=agent.label
        ).run()
    return ClosedLoop(variation, agent, out_dir, seed=seed).run()
