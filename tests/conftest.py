"""Shared helpers: write small scenario files against the shipped networks and run them."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from cosim.agents import AgentSpec, make_policy
from cosim.paths import NETS_DIR
from cosim.policy import Policy
from cosim.raster.config import MARK_STOP_SIGN
from cosim.raster.transform import apply
from cosim.roadmap import Link
from cosim.runner import ClosedLoop, Episode
from cosim.scenario import Variation, load_scenarios


def net(name: str) -> str:
    return str(NETS_DIR / f"{name}.net.xml")


@pytest.fixture
def write_toml(tmp_path: Path):
    def write(text: str, name: str = "scenarios.toml") -> Path:
        path = tmp_path / name
        path.write_text(text)
        return path

    return write


def variations_from(text: str, tmp_path: Path) -> list[Variation]:
    tmp_path.mkdir(parents=True, exist_ok=True)
    path = tmp_path / "s.toml"
    path.write_text(text)
    return load_scenarios(path)


def run_one(text: str, agent: str | Policy, tmp_path: Path) -> Episode:
    """Run the first variation of a scenario text with an agent (by name or as a Policy)."""
    variation = variations_from(text, tmp_path)[0]
    policy = make_policy(AgentSpec.parse(agent)) if isinstance(agent, str) else agent
    label = agent if isinstance(agent, str) else policy.name
    return ClosedLoop(variation, policy, tmp_path / "run" / label).run()


def stop_sign_px_near(frame: np.ndarray, raster_from_world: np.ndarray, link: Link) -> int:
    """Stop-sign marking pixels of a frame within 5 px of one link's stop line (the opposite
    approach's line is often in view too)."""
    near = np.zeros(frame.shape[1:], np.uint8)
    px = apply(raster_from_world, link.stop_line_m).astype(np.int32)
    cv2.polylines(near, [px], False, 1, 10)
    return int(((frame[2] == MARK_STOP_SIGN) & (near > 0)).sum())
