"""The road networks: reproducible builds, designed geometry and junctions, and they run in SUMO."""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import sys
from itertools import pairwise
from pathlib import Path

import libsumo
import numpy as np
import pytest
import sumolib

from cosim.paths import NETS_DIR
from cosim.sumo.home import sumo_binary, sumo_home, sumo_tool
from cosim.sumo.netbuild import (
    NetBuildError,
    build_net,
    demand_files,
    net_path,
    network_names,
    source_dir,
    stored_sha256,
)

NETWORKS = [
    "curves",
    "grid_signalized",
    "signalized_intersection",
    "straight_road",
    "town_a",
    "town_b",
    "town_c",
    "town_d",
    "town_e",
    "town_f",
    "town_g",
    "town_h",
    "town_i",
    "town_j",
    "town_k",
    "town_l",
    "two_way_stop_curved",
    "two_way_stop_straight",
]
TWO_WAY_STOP = ["two_way_stop_straight", "two_way_stop_curved"]


def read_net(name: str, pedestrians: bool = False) -> sumolib.net.Net:
    return sumolib.net.readNet(
        str(net_path(name)), withInternal=pedestrians, withPedestrianConnections=pedestrians
    )


def heading_rad(a: tuple[float, float], b: tuple[float, float]) -> float:
    return math.atan2(b[1] - a[1], b[0] - a[0])


def fit_circle_radius_m(points: list[tuple[float, float]]) -> float:
    """Least-squares circle through the points (algebraic fit)."""
    xy = np.asarray(points, dtype=float)
    a = np.column_stack([2.0 * xy[:, 0], 2.0 * xy[:, 1], np.ones(len(xy))])
    cx, cy, c = np.linalg.lstsq(a, (xy**2).sum(axis=1), rcond=None)[0]
    return float(np.sqrt(c + cx**2 + cy**2))


# --- SUMO installation -------------------------------------------------------------------------


def test_sumo_home_resolves_binaries_and_tools() -> None:
    assert (sumo_home() / "bin").is_dir()
    assert os.environ["SUMO_HOME"]
    assert sumo_binary("netconvert").is_file()
    assert sumo_tool("randomTrips.py").is_file()
    with pytest.raises(FileNotFoundError, match="no_such_binary"):
        sumo_binary("no_such_binary")


# --- build ---------------------------------------------------------------------------------------


def test_every_network_has_sources() -> None:
    assert network_names() == NETWORKS


@pytest.mark.parametrize("name", NETWORKS)
def test_build_is_byte_reproducible_and_matches_committed(name: str, tmp_path: Path) -> None:
    first = build_net(source_dir(name), tmp_path / "a.net.xml", force=True).read_bytes()
    second = build_net(source_dir(name), tmp_path / "b.net.xml", force=True).read_bytes()
    assert first == second
    # A stale committed net (sources edited, not rebuilt) fails here.
    assert first == net_path(name).read_bytes()
    assert b"generated on" not in first  # netconvert's timestamp header is gone


def test_build_is_skipped_when_sources_unchanged_and_redone_when_changed(tmp_path: Path) -> None:
    src = tmp_path / "curves"
    shutil.copytree(source_dir("curves"), src)
    out = tmp_path / "curves.net.xml"
    build_net(src, out)
    sha = stored_sha256(out)
    out.write_text(out.read_text() + "<!-- marker -->\n")  # survives only if the build is skipped
    build_net(src, out)
    assert out.read_text().endswith("<!-- marker -->\n")
    edges = src / "curves.edg.xml"
    edges.write_text(edges.read_text().replace('speed="16.67"', 'speed="15.00"'))
    build_net(src, out)
    assert "marker" not in out.read_text()
    assert stored_sha256(out) != sha


def test_netconvert_error_is_raised_with_its_message(tmp_path: Path) -> None:
    src = tmp_path / "broken"
    src.mkdir()
    (src / "broken.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/></nodes>')
    (src / "broken.edg.xml").write_text('<edges><edge id="e" from="a" to="nowhere"/></edges>')
    with pytest.raises(NetBuildError, match="nowhere"):
        build_net(src, tmp_path / "broken.net.xml")
    assert not (tmp_path / "broken.net.xml").exists()


def test_committed_sources_are_what_the_generator_writes(tmp_path: Path) -> None:
    script = NETS_DIR / "generate_sources.py"
    subprocess.run(
        [sys.executable, str(script), "--out", str(tmp_path)], check=True, capture_output=True
    )
    for generated in tmp_path.rglob("*"):
        if generated.is_file():
            committed = NETS_DIR / "src" / generated.relative_to(tmp_path)
            assert generated.read_bytes() == committed.read_bytes(), committed


@pytest.mark.parametrize("name", NETWORKS)
def test_net_coordinates_are_non_negative(name: str) -> None:
    text = net_path(name).read_text()
    assert 'netOffset="0.00,0.00"' in text  # net space == source space
    values = [float(v) for s in re.findall(r'shape="([^"]+)"', text) for v in re.split("[ ,]", s)]
    assert min(values) >= 0.0


# --- designed geometry and right of way ----------------------------------------------------------


@pytest.mark.parametrize("name", TWO_WAY_STOP)
def test_two_way_stop_junctions_and_right_of_way(name: str) -> None:
    net = read_net(name)
    assert net.getNode("stop_allway").getType() == "allway_stop"
    assert net.getNode("stop_prio").getType() == "priority_stop"

    def link_states(edge_id: str) -> set[str]:
        return {c.getState() for c in net.getEdge(edge_id).getLane(0).getOutgoing()}

    assert link_states("main0") == {"w"}  # all-way stop
    assert link_states("side_a0") == {"w"}
    assert link_states("main1") == {"s"}  # the main street stops at the priority stop...
    assert link_states("-main2") == {"s"}
    assert "s" not in link_states("side_p0")  # ...the side street there is the major road
    for edge_id in ("main0", "main1", "main2", "side_a0", "side_p1"):
        lane = net.getEdge(edge_id).getLane(0)
        assert lane.getNeigh() == f"-{edge_id}_0"  # opposite lanes are neighbours
        assert lane.getWidth() == pytest.approx(3.2)
        assert lane.getSpeed() == pytest.approx(11.11)
    assert net.getEdge("main0").getLane(0).getLength() >= 150.0


def test_straight_main_street_is_straight_along_x() -> None:
    net = read_net("two_way_stop_straight")
    shape = [p for e in ("main0", "main1", "main2") for p in net.getEdge(e).getLane(0).getShape()]
    assert {round(y, 2) for _, y in shape} == {148.4}
    assert shape[0][0] == pytest.approx(0.0) and shape[-1][0] == pytest.approx(600.0)


def test_curved_main_street_arcs() -> None:
    net = read_net("two_way_stop_curved")
    for edge_id in ("main0", "main1", "main2"):
        shape = net.getEdge(edge_id).getShape()
        assert fit_circle_radius_m(shape) == pytest.approx(200.0, rel=0.05)
        steps = [heading_rad(a, b) for a, b in pairwise(shape)]
        assert max(abs(b - a) for a, b in pairwise(steps)) <= math.radians(5.0)


def test_curves_radii_speed_limits_and_shape_resolution() -> None:
    net = read_net("curves")
    sequence = ["lead_in", "r30", "s1", "r60", "s2", "r120", "lead_out"]
    for a, b in pairwise(sequence):
        assert net.getEdge(a).getToNode() == net.getEdge(b).getFromNode()
    assert net.getEdge("lead_in").getLength() >= 100.0
    for edge_id in ("s1", "s2"):
        assert net.getEdge(edge_id).getLength() >= 60.0
    for radius_m in (30.0, 60.0, 120.0):
        for edge_id, lane_radius_m in ((f"r{radius_m:.0f}", radius_m), (f"-r{radius_m:.0f}", None)):
            lane = net.getEdge(edge_id).getLane(0)
            shape = lane.getShape()
            fitted = fit_circle_radius_m(shape)
            if lane_radius_m is not None:  # the design radius is the forward lane's
                assert fitted == pytest.approx(lane_radius_m, rel=0.05)
            assert lane.getSpeed() ** 2 / fitted <= 2.05  # lateral acceleration, m/s^2
            steps = [heading_rad(a, b) for a, b in pairwise(shape)]
            turn = [abs(math.remainder(b - a, math.tau)) for a, b in pairwise(steps)]
            assert max(turn) <= math.radians(5.0)
            # 90 degrees, less the ends that the junctions at either end take over
            assert math.radians(80.0) <= sum(turn) <= math.radians(90.5)


def test_grid_has_two_lanes_each_way_and_signals() -> None:
    net = read_net("grid_signalized")
    assert {e.getLaneNumber() for e in net.getEdges()} == {2}
    assert {e.getSpeed() for e in net.getEdges()} == {13.89}
    signals = {t.getID() for t in net.getTrafficLights()}
    assert signals == {f"J{c}{r}" for c in range(4) for r in range(4)}
    path = ["W1_J01", "J01_J11", "J11_J21", "J21_J31", "J31_E1"]
    for a, b in pairwise(path):
        assert net.getEdge(b) in net.getEdge(a).getOutgoing()
    assert 150.0 <= net.getEdge("J11_J21").getLength() + 20.0 <= 200.0  # block, junction incl.


@pytest.mark.parametrize("name", ["town_d", "town_e", "town_f"])
def test_mixed_towns_have_one_way_streets_and_varied_lane_widths(name: str) -> None:
    net = read_net(name)
    edges = [e for e in net.getEdges() if not e.isSpecial()]
    ids = {e.getID() for e in edges}
    one_way = [e for e in edges if f"{e.getToNode().getID()}_{e.getFromNode().getID()}" not in ids]
    assert 0.1 * len(edges) <= len(one_way) <= 0.6 * len(edges)
    widths = {round(lane.getWidth(), 2) for e in edges for lane in e.getLanes()}
    assert widths <= {2.8, 3.0, 3.2, 3.5} and len(widths) >= 3
    # A one-way street's border node only feeds it or only drains it: every junction of the
    # grid keeps a way in and a way out, so random routes exist.
    for node in net.getNodes():
        if node.getID().startswith("J"):
            assert node.getIncoming() and node.getOutgoing()


@pytest.mark.parametrize("name", ["town_g", "town_h", "town_i", "town_j", "town_k", "town_l"])
def test_crosswalk_towns_have_sidewalks_crosswalks_and_few_walkers(name: str) -> None:
    net = read_net(name, pedestrians=True)
    streets = [e for e in net.getEdges() if not e.isSpecial() and e.getFunction() != "crossing"]
    assert all(not e.getLane(0).allows("passenger") for e in streets)  # index 0: the sidewalk
    assert all(e.getLane(0).allows("pedestrian") for e in streets)
    crossings = [e for e in net.getEdges() if e.getFunction() == "crossing"]
    junctions = [n for n in net.getNodes() if n.getID().startswith("J")]
    # every arm of every grid junction has one (4 arms each, fewer at none)
    assert len(crossings) == 4 * len(junctions)
    assert sum(n.getType() == "traffic_light" for n in junctions) >= 5
    walks = (source_dir(name) / f"{name}.ped.rou.xml").read_text()
    assert walks.count("<personFlow") >= 2 * 3 and 'period="90"' in walks


@pytest.mark.parametrize("name", ["town_j", "town_k", "town_l"])
def test_avenue_towns_have_long_blocks_at_50_kmh(name: str) -> None:
    net = read_net(name)
    streets = [e for e in net.getEdges() if not e.isSpecial()]
    assert {e.getSpeed() for e in streets} == {13.89}
    between_junctions = [
        e.getLength()
        for e in streets
        if e.getFromNode().getID().startswith("J") and e.getToNode().getID().startswith("J")
    ]
    # blocks of 240-400 m, less the junctions at either end and the 25 m jitter of each node
    assert min(between_junctions) >= 240.0 - 2 * 25.0 - 40.0
    assert np.median(between_junctions) >= 240.0
    assert sum(n.getType() == "traffic_light" for n in net.getNodes()) >= 7


def test_intersection_lanes_turn_lanes_and_crossings() -> None:
    net = read_net("signalized_intersection", pedestrians=True)
    exits = {"w": ("e_out", "n_out", "s_out"), "n": ("s_out", "e_out", "w_out")}
    for arm in ("n", "e", "s", "w"):
        approach = net.getEdge(f"{arm}_in")
        vehicle_lanes = [lane for lane in approach.getLanes() if lane.allows("passenger")]
        assert len(vehicle_lanes) == 3
        assert not approach.getLane(0).allows("passenger")  # index 0 is the sidewalk
        dirs = [{c.getDirection() for c in lane.getOutgoing()} for lane in vehicle_lanes]
        assert dirs[-1] == {"l"}  # leftmost lane: left turns only
        assert all("l" not in d for d in dirs[:-1])
        assert net.getEdge(f"{arm}_in").getLength() >= 180.0
    for arm, (straight, left, right) in exits.items():
        by_dir = {}
        for lane in net.getEdge(f"{arm}_in").getLanes():
            for c in lane.getOutgoing():
                by_dir[c.getDirection()] = c.getTo().getID()
        assert (by_dir["s"], by_dir["l"], by_dir["r"]) == (straight, left, right)
    crossings = [e for e in net.getEdges() if e.getFunction() == "crossing"]
    assert len(crossings) == 4
    tls = net.getTLS("C")
    signalled = {conn[1].getID() for conn in tls.getConnections()}  # (walkingarea, crossing)
    assert {c.getLane(0).getID() for c in crossings} <= signalled  # crossings have signals


# --- they run in SUMO ----------------------------------------------------------------------------


def run_sumo(name: str, steps: int, step_length_s: float = 0.2) -> dict[str, int]:
    """Runs a net with all its demand files; the peak vehicle / person counts and teleports."""
    routes = ",".join(str(p) for p in demand_files(name))
    cmd = [str(sumo_binary("sumo")), "-n", str(net_path(name)), "-r", routes]
    cmd += ["--step-length", str(step_length_s), "--no-step-log", "true", "--seed", "7"]
    libsumo.start(cmd)  # one simulation per process: always closed below
    peak = {"vehicles": 0, "persons": 0, "teleports": 0}
    try:
        for _ in range(steps):
            libsumo.simulationStep()
            peak["vehicles"] = max(peak["vehicles"], libsumo.vehicle.getIDCount())
            peak["persons"] = max(peak["persons"], len(libsumo.person.getIDList()))
            peak["teleports"] += libsumo.simulation.getStartingTeleportNumber()
    finally:
        libsumo.close()
    return peak


@pytest.mark.parametrize("name", NETWORKS)
def test_net_runs_in_sumo_with_its_demand(name: str) -> None:
    peak = run_sumo(name, steps=300)
    assert peak["vehicles"] > 0
    assert peak["teleports"] == 0
    if name == "signalized_intersection":
        assert peak["persons"] > 0


def test_grid_demand_is_dense() -> None:
    # The dense benchmark needs 100+ vehicles in the network at once.
    assert run_sumo("grid_signalized", steps=150, step_length_s=1.0)["vehicles"] >= 100
