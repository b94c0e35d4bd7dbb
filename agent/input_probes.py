"""Edited copies of one input frame, for asking what in it a learned driver answers to
(benchmarks/green_channels.py, benchmarks/stand_at_line.py, benchmarks/stop_sign_dwell.py;
benchmarks/nudge_plans.py, benchmarks/offroad_plans.py; docs/training_stages.md), the move the model
predicts for a frame, and one closed-loop drive of a `scenarios.toml` variation to take the
frames (or the plans) from.

Each edit removes or changes one thing and leaves the rest of the frame as drawn: the light
history held at the current state, the crosswalks or the signals' stop lines taken out of the
markings, and each channel zeroed in turn.
"""

from __future__ import annotations

import tempfile
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import torch

import agent.policy as policy_module
from agent.dataset import hold_lights
from agent.model import ChauffeurNet
from cosim.loop.closed_loop import ClosedLoop
from cosim.policy.agents import AgentSpec, make_policy
from cosim.policy.api import Policy
from cosim.raster.config import (
    MARK_CROSSWALK,
    MARK_SIGNAL_STOP,
    ChannelIndex,
    RasterConfig,
    channel_names,
)
from cosim.scenario.variations import load_scenarios
from cosim.world.episode import EpisodeLog

MARKINGS_IN_ROADMAP = 2  # the roadmap's third channel holds stop lines and crosswalks


def drive_variation(
    name: str, policy: Policy, scenarios: Path = Path("scenarios.toml")
) -> EpisodeLog:
    """The episode log of one closed-loop run of the named variation of a scenario file."""
    (variation,) = [v for v in load_scenarios(scenarios) if v.name == name]
    with tempfile.TemporaryDirectory() as tmp:
        return ClosedLoop(variation, policy, Path(tmp)).run().log


def drive_keeping_plans(
    name: str, weights: str, scenarios: Path = Path("scenarios.toml")
) -> tuple[EpisodeLog, list[np.ndarray], list[np.ndarray]]:
    """drive_variation with the learned driver of `weights`, and per planned tick the waypoints
    (N, 2, world) as sent and as the model's arg-max cells decoded, before the smoothing. The
    log has one tick more than the plans: the first is SUMO's insertion."""
    policy = make_policy(AgentSpec("chauffeurnet", weights))
    sent: list[np.ndarray] = []
    raw: list[np.ndarray] = []
    act, decode_raw = policy.act, policy_module.world_from_prediction

    def act_and_keep(observation):
        trajectory = act(observation)
        sent.append(trajectory.xy_m.copy())
        return trajectory

    def decode_and_keep(*a, **k):
        xy_m, heading = decode_raw(*a, **k)
        raw.append(xy_m.copy())
        return xy_m, heading

    policy.act = act_and_keep
    policy_module.world_from_prediction = decode_and_keep
    try:
        log = drive_variation(name, policy, scenarios)
    finally:
        policy_module.world_from_prediction = decode_raw
    return log, sent, raw


def predicted_move_m(model: ChauffeurNet, config: RasterConfig, frame: np.ndarray) -> float:
    """How far from the ego the model's last waypoint (2 s ahead) lies, in metres."""
    out = model.infer(torch.from_numpy(frame[None]))
    last_px = out.waypoints_px[0, -1].numpy()
    return float(np.linalg.norm(last_px - np.array(config.ego_px))) * config.m_per_px


def without_marking(frame: np.ndarray, config: RasterConfig, code: int) -> np.ndarray:
    """A copy of frame whose markings channel no longer shows the given marking code."""
    out = frame.copy()
    markings = out[ChannelIndex.of(config).roadmap.start + MARKINGS_IN_ROADMAP]
    markings[markings == code] = 0
    return out


def probe_edits(frame: np.ndarray, config: RasterConfig) -> Iterator[tuple[str, np.ndarray]]:
    """(what was changed, the edited copy) for every edit, the frame itself untouched."""
    steady = frame.copy()
    hold_lights(steady, ChannelIndex.of(config).lights)
    yield "light history held at the current state", steady
    yield "without the crosswalks", without_marking(frame, config, MARK_CROSSWALK)
    yield "without the signal stop lines", without_marking(frame, config, MARK_SIGNAL_STOP)
    for channel, name in enumerate(channel_names(config)):
        zeroed = frame.copy()
        zeroed[channel] = 0
        yield f"without channel {channel} {name}", zeroed
