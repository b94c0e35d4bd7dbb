"""Shared helpers: write small scenario files against the shipped networks and run them."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest
from shapely.geometry import LineString

from cosim.loop.closed_loop import ClosedLoop
from cosim.loop.simulation import Episode
from cosim.metrics.outcome import evaluate
from cosim.paths import NETS_DIR
from cosim.policy.agents import AgentSpec, make_policy
from cosim.policy.agents.idm import IdmAgent
from cosim.policy.api import Policy
from cosim.raster.config import MARK_STOP_SIGN
from cosim.raster.transform import apply
from cosim.scenario.variations import Variation, load_scenarios
from cosim.sumo.netbuild import build_net
from cosim.world.episode import EpisodeLog
from cosim.world.roadmap import Link, RoadMap
from cosim.world.state import ActorKind, Actors


def net(name: str) -> str:
    return str(NETS_DIR / f"{name}.net.xml")


def build_bridge_net(folder: Path) -> Path:
    """A road W->E with a crossroads X at x=100 and, at x=-100, a road S->N crossing it on a
    bridge: no junction there, its shape crosses the main road's (a flyover, as OSM has it).
    Lanes: WX_0, XE_0, SN_0, S2X_0, XN2_0; straight through X: :X_2_0 east, :X_1_0 north."""
    src = folder / "bridge"
    src.mkdir(parents=True, exist_ok=True)
    (src / "bridge.nod.xml").write_text(
        '<nodes><node id="W" x="-300" y="0"/><node id="X" x="100" y="0"/>'
        '<node id="E" x="300" y="0"/><node id="S" x="-100" y="-200"/>'
        '<node id="N" x="-100" y="200"/><node id="S2" x="100" y="-200"/>'
        '<node id="N2" x="100" y="200"/></nodes>'
    )
    (src / "bridge.edg.xml").write_text(
        '<edges><edge id="WX" from="W" to="X" priority="2"/><edge id="XE" from="X" to="E" '
        'priority="2"/><edge id="SN" from="S" to="N" priority="2"/>'
        '<edge id="S2X" from="S2" to="X" priority="1"/><edge id="XN2" from="X" to="N2" '
        'priority="1"/></edges>'
    )
    return build_net(src, src / "bridge.net.xml")


def crossing_of(roadmap: RoadMap, a: str, b: str) -> np.ndarray:
    """Where the centrelines of lanes a and b cross."""
    la, lb = roadmap.lanes[a], roadmap.lanes[b]
    p = LineString(la.centerline_m).intersection(LineString(lb.centerline_m))
    return np.array([p.x, p.y])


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


@pytest.fixture
def one_thread():
    """One torch intra-op thread: a second one only waits when the machine is shared, and the
    numbers stay the same run to run."""
    import torch  # only the tests that ask for it pay torch's import

    previous = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(previous)


def run_one(text: str, agent: str | Policy, tmp_path: Path, **loop: Any) -> Episode:
    """Run the first variation of a scenario text with an agent (by name or as a Policy);
    `loop` goes to ClosedLoop (callbacks, on_tick, seed, ...)."""
    variation = variations_from(text, tmp_path)[0]
    policy = make_policy(AgentSpec.parse(agent)) if isinstance(agent, str) else agent
    label = agent if isinstance(agent, str) else policy.name
    return ClosedLoop(variation, policy, tmp_path / "run" / label, **loop).run()


def idm_passes_without_collision(scenario_text: str, tmp_path: Path) -> EpisodeLog:
    """idm's closed-loop log of the text's first variation, asserted `passes`, no collision."""
    log = run_one(scenario_text, IdmAgent(), tmp_path).log
    result = evaluate(log)
    assert result.outcome == "passes", (result.outcome, result.events[:3])
    assert result.metrics["collisions"] == 0
    return log


def vehicles_on_lanes(
    roadmap: RoadMap,
    placed: list[tuple[str, float, float]],
    kind: ActorKind = ActorKind.VEHICLE,
    length_m: float = 4.5,
    width_m: float = 1.8,
) -> Actors:
    """Actors at (lane, position along it, speed), each heading along its lane there."""
    xy, heading = [], []
    for lane_id, pos_m, _ in placed:
        lane = roadmap.lanes[lane_id]
        xy.append([np.interp(pos_m, lane.s_m, lane.centerline_m[:, k]) for k in (0, 1)])
        k = min(max(int(np.searchsorted(lane.s_m, pos_m)), 1), len(lane.s_m) - 1)
        d = lane.centerline_m[k] - lane.centerline_m[k - 1]
        heading.append(np.arctan2(d[1], d[0]))
    n = len(placed)
    return Actors(
        ids=np.array([f"car{i}" for i in range(n)], dtype=object),
        kind=np.full(n, kind, dtype=np.int8),
        xy_m=np.array(xy).reshape(n, 2),
        heading_rad=np.array(heading),
        speed_mps=np.array([v for _, _, v in placed], dtype=float),
        length_m=np.full(n, length_m),
        width_m=np.full(n, width_m),
        parked=np.zeros(n, dtype=bool),
    )


# A small real suite run once per test session (results files, report, regression, pictures):
# a constant-velocity ego hits the parked car and runs the stop sign; idm does neither.
REAL_SUITE = f"""
[[scenario]]
name = "parked"
family = "parked_car"
net = "{net("two_way_stop_straight")}"
duration_s = 7.0
ego = {{ edges = ["main0", "main1", "main2"], depart_pos_m = 90.0, depart_speed_mps = 8.0 }}
expect = {{ outcome = ["passes", "timeout", "stuck"] }}
[[scenario.actor]]
kind = "parked"
edge = "main0"
pos_m = 120

[[scenario]]
name = "stop"
family = "stop_sign"
net = "{net("two_way_stop_straight")}"
duration_s = 6.0
ego = {{ edges = ["main0", "main1", "main2"], depart_pos_m = 160.0, depart_speed_mps = 10.0 }}
"""
REAL_SUITE_AGENTS = ("idm", "constant-velocity")

# The ego arrives at a red and the light turns green while it waits (about 44 s in).
RED_THEN_GREEN = f"""
[[scenario]]
name = "red_then_green"
net = "{net("signalized_intersection")}"
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_pos_m = 60.0, depart_speed_mps = 10.0 }}
duration_s = 48.0
"""


def run_real_suite(out_dir: Path) -> Path:
    """Run REAL_SUITE with both agents in this process and write out_dir/results.json."""
    from cosim.results.results_file import write_results
    from cosim.suite.execute import Job, run_job

    out_dir.mkdir(parents=True, exist_ok=True)
    toml = out_dir / "suite.toml"
    toml.write_text(REAL_SUITE)
    variations = load_scenarios(toml)
    jobs = [Job(v, AgentSpec(a), out_dir) for v in variations for a in REAL_SUITE_AGENTS]
    header = {"scenario_file": str(toml), "sumo_version": "", "seed_override": None}
    return write_results(out_dir, [run_job(j) for j in jobs], header)


@pytest.fixture(scope="session")
def real_suite(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """results.json of REAL_SUITE, run once for the reports', regression and pictures' tests
    (they may write reports beside it, never change the records or traces)."""
    return run_real_suite(tmp_path_factory.mktemp("real_suite"))


def stop_sign_px_near(frame: np.ndarray, raster_from_world: np.ndarray, link: Link) -> int:
    """Stop-sign marking pixels of a frame within 5 px of one link's stop line (the opposite
    approach's line is often in view too)."""
    near = np.zeros(frame.shape[1:], np.uint8)
    px = apply(raster_from_world, link.stop_line_m).astype(np.int32)
    cv2.polylines(near, [px], False, 1, 10)
    return int(((frame[2] == MARK_STOP_SIGN) & (near > 0)).sum())
