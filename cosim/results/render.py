"""`cosim render SCENARIOS.toml --only GLOB [--only GLOB...] [--tick K | --every N] --out DIR`.

Runs each variation whose name matches a pattern (`--only` as in `cosim run`) in closed loop with
its agent and writes, for each chosen tick, the input frame the policy sees (after the
scenario's perception model and ablations) as DIR/NAME_tick####.npy ((C, H, W) uint8) and a
labelled montage DIR/NAME_tick####.png.

A policy that draws its own frames (ChauffeurNet: `last_frame`, `raster`) is shown the frame it
drew, at its weights' size and scale and with its options (past poses, stop-sign state), on
every tick it acted; the last tick of an episode, where no policy acts, has none. For any
other agent, or with `--px` / `--m-per-px`, the frame is drawn from the same observation at
that size (default: the paper's 400 x 400 px at 0.2 m/px).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np

from cosim.loop.callbacks import Tick
from cosim.loop.closed_loop import ClosedLoop
from cosim.loop.simulation import Simulation
from cosim.policy.agents import AgentSpec, make_policy, scenario_agent
from cosim.policy.guard import failure_cause
from cosim.raster.config import RasterConfig
from cosim.raster.montage import montage
from cosim.raster.rasterizer import Rasterizer
from cosim.raster.transform import apply
from cosim.scenario.tomlschema import ConfigError, one_line, resolved
from cosim.scenario.validate import check_outputs, validate_variation
from cosim.scenario.variations import Variation, load_scenarios
from cosim.world.state import TICK_S

PAPER_PX, PAPER_M_PER_PX = 400, 0.2  # the paper's frame, drawn where the policy draws none


def _config(px: int, m_per_px: float) -> RasterConfig:
    scale = px / 400.0
    return RasterConfig(
        width_px=px, height_px=px, m_per_px=m_per_px, ego_px=(200.0 * scale, 320.0 * scale)
    )


def _own_frames(policy: object) -> bool:
    """Whether the policy draws its own input frames and keeps the last one."""
    return isinstance(getattr(policy, "raster", None), RasterConfig) and hasattr(
        policy, "last_frame"
    )


class FrameWriter:
    """Loop callback: the chosen ticks' input frames. The policy's own frame where it draws
    one (config None); else drawn from the policy's observation (the Simulation's history,
    after perception and ablation) at config."""

    def __init__(
        self,
        variation: Variation,
        out_dir: Path,
        ticks: set[int] | None,
        every: int | None,
        config: RasterConfig | None,
        policy: object | None = None,
    ) -> None:
        self.variation = variation
        self.out_dir = out_dir
        self.ticks = ticks
        self.every = every
        self.policy = policy if config is None and _own_frames(policy) else None
        self.config = self.policy.raster if self.policy is not None else config or RasterConfig()
        self.rasterizer: Rasterizer | None = None
        self.written: list[Path] = []

    def on_start(self, sim: Simulation) -> None:
        length_m, width_m = sim.dims.length_m, sim.dims.width_m
        self.rasterizer = Rasterizer(sim.roadmap, sim.route, self.config, length_m, width_m)

    def on_tick(self, tick: Tick) -> None:
        k = tick.index
        wanted = k in self.ticks if self.ticks else (self.every is not None and k % self.every == 0)
        if not wanted or self.rasterizer is None:
            return
        if self.policy is not None:
            if tick.final or self.policy.last_frame is None:
                return  # the policy did not act on this tick: it drew nothing
            frame = np.array(self.policy.last_frame)  # its buffer is drawn over next tick
        else:
            scenario = self.variation.scenario
            frame = self.rasterizer.render(tick.observation.history, ablation=scenario.ablation)
        # Variation names hold dots ("speed-8.0"): never derive paths with with_suffix.
        stem = f"{self.variation.name}_tick{k:04d}"
        np.save(self.out_dir / f"{stem}.npy", frame)
        ego = tick.observation.ego
        title = (
            f"{self.variation.name}  tick {k}  t={tick.snapshot.time_s:.1f} s  "
            f"ego {ego.speed_mps:.1f} m/s"
        )
        plan_px = None
        if tick.trajectory is not None:  # what the policy planned from this frame
            to_raster = self.rasterizer.raster_from_world(tick.observation.history.ego)
            plan_px = apply(to_raster, np.asarray(tick.trajectory.xy_m, dtype=float))
        png = montage(frame, self.config, title, plan_px)
        cv2.imwrite(str(self.out_dir / f"{stem}.png"), png)
        self.written.append(self.out_dir / f"{stem}.npy")


class RenderError(RuntimeError):
    """A variation's episode failed while it was rendered (its policy, SUMO): the message says
    how; `written` holds the frames drawn before, kept."""

    def __init__(self, message: str, written: list[Path]) -> None:
        super().__init__(message)
        self.written = written


def render_variation(
    variation: Variation,
    out_dir: Path,
    ticks: set[int] | None,
    every: int | None,
    agent: AgentSpec | None = None,
    seed: int | None = None,
    config: RasterConfig | None = None,
) -> list[Path]:
    """Run the variation and write the chosen ticks; returns the .npy paths written. config
    None: the policy's own frames where it draws them, else the paper's frame."""
    scenario = variation.scenario
    if ticks:
        # Stop the run just after the last tick asked for.
        scenario = replace(scenario, duration_s=min(scenario.duration_s, (max(ticks) + 1) * TICK_S))
        variation = replace(variation, scenario=scenario)
    out_dir.mkdir(parents=True, exist_ok=True)
    spec = agent or scenario_agent(variation)
    policy = make_policy(spec)
    frames = FrameWriter(variation, out_dir, ticks, every, config, policy)
    with tempfile.TemporaryDirectory() as tmp:
        loop = ClosedLoop(
            variation,
            policy,
            Path(tmp),
            seed=seed,
            callbacks=[frames],
            label=spec.label,
            # As `cosim run` keeps it where the policy draws its own frames.
            history_config=None if frames.policy is not None else frames.config,
        )
        try:
            loop.run()
        except Exception as exc:  # noqa: BLE001 - one variation's failure is its own, as in run
            raise RenderError(f"{variation.name}: {failure_cause(exc)}", frames.written) from exc
    return frames.written


def render_command(args: argparse.Namespace) -> int:
    from cosim.suite.run import parse_agents

    source = resolved(args.scenarios, "scenario file")
    variations = load_scenarios(source, only=args.only)
    if not variations:
        names = ", ".join(v.name for v in load_scenarios(source)[:10])
        raise ConfigError(f"--only {' '.join(args.only)}: no variation matches (have: {names})")
    ticks = {args.tick} if args.tick is not None else None
    every = args.every if args.every is not None else (None if ticks else 10)
    agents = parse_agents(args.agent)
    if agents is not None and len(agents) != 1:
        raise ConfigError(f"--agent {args.agent}: render drives one agent, got {len(agents)}")
    chosen = []
    for variation in variations:  # every variation checked before any runs
        agent = agents[0] if agents else scenario_agent(variation)
        validate_variation(variation, [agent], source)  # what `cosim run` checks
        last_tick = int(round(variation.scenario.duration_s / TICK_S))
        if args.tick is not None and args.tick > last_tick:
            raise ConfigError(
                f"--tick {args.tick}: {variation.name} has ticks 0..{last_tick} "
                f"(duration_s {variation.scenario.duration_s} at {TICK_S} s a tick)"
            )
        chosen.append((variation, agent))
    frames = []  # every frame file the episodes can write: none taken by a folder
    out = resolved(args.out, "--out")
    for variation, _ in chosen:
        last_tick = int(round(variation.scenario.duration_s / TICK_S))
        for k in sorted(ticks) if ticks else range(0, last_tick + 1, every or 1):
            stem = f"{variation.name}_tick{k:04d}"
            frames += [out / f"{stem}.npy", out / f"{stem}.png"]
    check_outputs(args.out, "--out", frames)
    config = None  # the policy's own frames where it draws them
    if args.px is not None or args.m_per_px is not None:
        config = _config(args.px or PAPER_PX, args.m_per_px or PAPER_M_PER_PX)
    written: list[Path] = []
    failures: list[str] = []
    for variation, agent in chosen:  # one that fails keeps its frames; the others still run
        try:
            written += render_variation(variation, args.out, ticks, every, agent, args.seed, config)
        except RenderError as failure:
            written += failure.written
            failures.append(str(failure))
    for path in written:
        print(f"{path}  {path.with_suffix('.png')}")
    for failure in failures:
        print(f"cosim render: failed: {one_line(failure)}", file=sys.stderr)
    if failures:
        return 1
    if not written:
        print("cosim render: no tick was rendered (the episodes ended earlier?)")
        return 1
    return 0
