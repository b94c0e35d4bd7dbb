"""`cosim render SCENARIOS.toml --only NAME [--tick K | --every N] --out DIR`.

Runs one variation in closed loop with its agent and writes, for each chosen tick, the input
frame the policy would see (after the scenario's perception model and ablations) as
DIR/NAME_tick####.npy ((C, H, W) uint8) and a labelled montage DIR/NAME_tick####.png.
"""

from __future__ import annotations

import argparse
import fnmatch
import tempfile
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np

from cosim import cli_types
from cosim.agents import AgentSpec, make_policy
from cosim.history import History
from cosim.perception import Perception
from cosim.policy import TICK_S
from cosim.raster.config import RasterConfig
from cosim.raster.montage import montage
from cosim.raster.rasterizer import Rasterizer
from cosim.roadmap import RoadMap
from cosim.runner import ClosedLoop, route_for
from cosim.scenario import Variation, load_scenarios
from cosim.tomlschema import ConfigError
from cosim.validate import check_outputs, validate_variation
from cosim.world import EgoState, Snapshot


def add_render_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    p = subparsers.add_parser("render", help="write input frames (npy) and montages (png)")
    p.add_argument("scenarios", type=Path, help="scenario file (TOML)")
    p.add_argument("--only", required=True, metavar="NAME", help="variation name (or glob)")
    which = p.add_mutually_exclusive_group()
    tick = cli_types.int_in(0, 10**6)
    which.add_argument("--tick", type=tick, default=None, help="render this tick only")
    every = cli_types.int_in(1, 10**6)
    which.add_argument("--every", type=every, default=None, help="render every N-th tick")
    p.add_argument("--out", type=Path, default=Path("out/render"), help="output folder")
    p.add_argument("--agent", default=None, metavar="NAME[:WEIGHTS]", help="override the agent")
    p.add_argument("--seed", type=cli_types.seed, default=None, help="override the seed")
    px = cli_types.int_in(MIN_PX, MAX_PX)
    p.add_argument("--px", type=px, default=400, help="raster size in pixels (square)")
    m_per_px = cli_types.float_in(0.0, 10.0)
    p.add_argument("--m-per-px", type=m_per_px, default=0.2, help="ground sampling (m/px)")
    return p


MIN_PX, MAX_PX = 32, 4096


def _pick(variations: list[Variation], name: str) -> Variation:
    exact = [v for v in variations if v.name == name]
    hits = exact or [v for v in variations if fnmatch.fnmatchcase(v.name, name)]
    if not hits:
        names = ", ".join(v.name for v in variations[:10])
        raise ConfigError(f"--only {name}: no variation matches (have: {names})")
    return hits[0]


def _config(px: int, m_per_px: float) -> RasterConfig:
    scale = px / 400.0
    return RasterConfig(
        width_px=px, height_px=px, m_per_px=m_per_px, ego_px=(200.0 * scale, 320.0 * scale)
    )


def render_variation(
    variation: Variation,
    out_dir: Path,
    ticks: set[int] | None,
    every: int | None,
    agent: AgentSpec | None = None,
    seed: int | None = None,
    config: RasterConfig | None = None,
) -> list[Path]:
    """Run the variation and write the chosen ticks; returns the .npy paths written."""
    config = config or RasterConfig()
    scenario = variation.scenario
    if ticks:
        # Stop the run just after the last tick asked for.
        scenario = replace(scenario, duration_s=min(scenario.duration_s, (max(ticks) + 1) * TICK_S))
        variation = replace(variation, scenario=scenario)
    roadmap = RoadMap.load(variation.net_path)
    route = route_for(variation, roadmap)
    run_seed = scenario.seed if seed is None else seed
    rasterizer = Rasterizer(roadmap, route, config)
    perception = Perception(scenario.perception, run_seed, roadmap)
    history = History(config)
    out_dir.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []

    def on_tick(tick: int, snap: Snapshot, ego: EgoState) -> None:
        history.push(perception.observe(snap, ego), ego)
        wanted = tick in ticks if ticks else (every is not None and tick % every == 0)
        if not wanted:
            return
        frame = rasterizer.render(history, ablation=scenario.ablation)
        # Variation names hold dots ("speed-8.0"): never derive paths with with_suffix.
        stem = f"{variation.name}_tick{tick:04d}"
        np.save(out_dir / f"{stem}.npy", frame)
        title = f"{variation.name}  tick {tick}  t={snap.time_s:.1f} s  ego {ego.speed_mps:.1f} m/s"
        cv2.imwrite(str(out_dir / f"{stem}.png"), montage(frame, config, title))
        written.append(out_dir / f"{stem}.npy")

    policy = make_policy(agent or AgentSpec(scenario.agent, scenario.weights))
    with tempfile.TemporaryDirectory() as tmp:
        ClosedLoop(variation, policy, Path(tmp), seed=seed, on_tick=on_tick).run()
    return written


def render_command(args: argparse.Namespace) -> int:
    from cosim.suite import parse_agents

    source = args.scenarios.resolve()
    variation = _pick(load_scenarios(source), args.only)
    ticks = {args.tick} if args.tick is not None else None
    every = args.every if args.every is not None else (None if ticks else 10)
    agents = parse_agents(args.agent)
    if agents is not None and len(agents) != 1:
        raise ConfigError(f"--agent {args.agent}: render drives one agent, got {len(agents)}")
    scenario = variation.scenario
    weights = str(variation.resolve(scenario.weights)) if scenario.weights else None
    agent = agents[0] if agents else AgentSpec(scenario.agent, weights)
    validate_variation(variation, [agent], source)  # what `cosim run` checks, before running
    last_tick = int(round(scenario.duration_s / TICK_S))
    if args.tick is not None and args.tick > last_tick:
        raise ConfigError(
            f"--tick {args.tick}: {variation.name} has ticks 0..{last_tick} "
            f"(duration_s {scenario.duration_s} at {TICK_S} s a tick)"
        )
    check_outputs(args.out, "--out", [args.out.resolve() / f"{variation.name}_tick0000.png"])
    written = render_variation(
        variation,
        args.out,
        ticks,
        every,
        agent,
        args.seed,
        _config(args.px, args.m_per_px),
    )
    for path in written:
        print(f"{path}  {path.with_suffix('.png')}")
    if not written:
        print("cosim render: no tick was rendered (the episode ended earlier?)")
        return 1
    return 0
