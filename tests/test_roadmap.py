"""Road map and ego route on real SUMO networks (shipped with SUMO, or built here by netconvert)."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
import sumo
import sumolib
from shapely.geometry import Polygon

from cosim.world.geometry import box_corners, point_at_s, wrap_angle
from cosim.world.roadmap import RoadMap
from cosim.world.route import MAX_SPACING_M, RouteError, resolve_route

GAME = Path(sumo.SUMO_HOME) / "tools" / "game"
CROSS = GAME / "cross" / "cross.net.xml"
GRID6 = GAME / "grid6" / "grid6.net.xml"
INGOLSTADT = GAME / "fkk_in" / "ingolstadt.net.xml.gz"

# Two junctions on a west-east main road: C (priority_stop, side road N-S) and D (allway_stop),
# with guessed sidewalks and crossings.
STOP_NODES = """<nodes>
 <node id="W" x="0" y="100"/> <node id="C" x="100" y="100" type="priority_stop"/>
 <node id="D" x="200" y="100" type="allway_stop"/> <node id="E" x="300" y="100"/>
 <node id="CN" x="100" y="200"/> <node id="CS" x="100" y="0"/>
 <node id="DN" x="200" y="200"/> <node id="DS" x="200" y="0"/>
</nodes>"""
STOP_ROADS = [("W", "C", 3), ("C", "D", 3), ("D", "E", 3)]
STOP_ROADS += [("CN", "C", 1), ("CS", "C", 1), ("DN", "D", 1), ("DS", "D", 1)]
# AB (1 lane) feeds only the right lane of BC, but only BC's left lane goes on to CD.
LC_NODES = """<nodes>
 <node id="A" x="0" y="100"/> <node id="B" x="100" y="100"/> <node id="C" x="200" y="100"/>
 <node id="D" x="300" y="100"/> <node id="R" x="200" y="0"/>
</nodes>"""
LC_EDGES = """<edges>
 <edge id="AB" from="A" to="B" numLanes="1"/> <edge id="BC" from="B" to="C" numLanes="2"/>
 <edge id="CD" from="C" to="D" numLanes="1"/> <edge id="CR" from="C" to="R" numLanes="1"/>
</edges>"""
LC_CONNECTIONS = """<connections>
 <connection from="AB" to="BC" fromLane="0" toLane="0"/>
 <connection from="BC" to="CR" fromLane="0" toLane="0"/>
 <connection from="BC" to="CD" fromLane="1" toLane="0"/>
</connections>"""


def _netconvert(folder: Path, name: str, files: dict[str, str], *extra: str) -> Path:
    args = [os.path.join(sumo.SUMO_HOME, "bin", "netconvert"), "--no-turnarounds"]
    for flag, text in files.items():
        path = folder / f"{name}.{flag.strip('-')}.xml"
        path.write_text(text)
        args += [flag, str(path)]
    out = folder / f"{name}.net.xml"
    env = {**os.environ, "SUMO_HOME": sumo.SUMO_HOME}
    subprocess.run([*args, *extra, "-o", str(out)], check=True, capture_output=True, env=env)
    return out


@pytest.fixture(scope="module")
def stop_net(tmp_path_factory) -> RoadMap:
    edges = "".join(
        f'<edge id="{a}{b}" from="{a}" to="{b}" priority="{p}" speed="11.11"/>'
        f'<edge id="{b}{a}" from="{b}" to="{a}" priority="{p}" speed="11.11"/>'
        for a, b, p in STOP_ROADS
    )
    folder = tmp_path_factory.mktemp("stopnet")
    files = {"--node-files": STOP_NODES, "--edge-files": f"<edges>{edges}</edges>"}
    return RoadMap.load(
        _netconvert(folder, "stops", files, "--sidewalks.guess", "--crossings.guess")
    )


@pytest.fixture(scope="module")
def lane_change_net(tmp_path_factory) -> RoadMap:
    files = {
        "--node-files": LC_NODES,
        "--edge-files": LC_EDGES,
        "--connection-files": LC_CONNECTIONS,
    }
    return RoadMap.load(_netconvert(tmp_path_factory.mktemp("lcnet"), "lc", files))


@pytest.fixture(scope="module")
def cross() -> RoadMap:
    return RoadMap.load(CROSS)


# ---------------------------------------------------------------- road map


def test_cross_lanes_and_junctions(cross):
    assert cross.load(str(CROSS)) is cross  # cached
    lane = cross.lanes["1si_0"]
    assert (lane.edge_id, lane.index, lane.is_internal, lane.allows_vehicles) == (
        "1si",
        0,
        False,
        True,
    )
    assert lane.polygon.area == pytest.approx(lane.s_m[-1] * lane.width_m, rel=1e-3)
    assert lane.speed_limit_mps == pytest.approx(13.89)
    assert cross.lanes[":0_6_0"].is_internal
    assert cross.junction_type["0"] == "traffic_light"
    assert cross.junction_polygons["0"].contains(cross.junction_polygons["0"].centroid)
    assert cross.bounds_m == (0.0, 0.0, 400.0, 400.0)
    assert cross.location_offset == (200.0, 200.0)


def test_cross_signal_links_match_sumo(cross):
    tls = cross.net.getTLS("0")
    truth = {(a.getID(), b.getID()): i for a, b, i in tls.getConnections()}
    ours = {(lk.from_lane, lk.to_lane): lk.link_index for lk in cross.links if lk.tls_id == "0"}
    assert ours == truth
    lk = cross.link_between("1si_0", "3o_0")
    assert lk is not None and lk.direction == "r" and lk.via_lane == ":0_6_0"
    assert lk in cross.links_from_lane("1si_0")
    assert cross.link_between("1si_0", "1fo_0") is None


def test_stop_line_across_lane_end(cross):
    lane = cross.lanes["1si_0"]
    lk = cross.links_from_lane("1si_0")[0]
    np.testing.assert_allclose(lk.stop_xy_m, lane.centerline_m[-1])
    across = lk.stop_line_m[1] - lk.stop_line_m[0]
    assert np.linalg.norm(across) == pytest.approx(lane.width_m)
    fwd = np.array([np.cos(lk.stop_heading_rad), np.sin(lk.stop_heading_rad)])
    assert abs(across @ fwd) < 1e-9
    assert fwd[0] * across[1] - fwd[1] * across[0] > 0  # right end first, then left


def test_left_turn_via_chain(cross):
    # The left turn waits at an internal junction: two internal lanes between the edges.
    lk = cross.link_between("1si_2", "4o_0")
    assert lk.direction == "l" and lk.via_lane_ids == (":0_8_0", ":0_14_0")


def test_drivable_area_and_distance_outside(cross):
    lane = cross.lanes["1fi_0"]  # one lane, the opposite lane 1fo_0 on its left
    s_mid = 0.5 * lane.s_m[-1]
    p = point_at_s(lane.centerline_m, lane.s_m, s_mid)
    h = float(np.arctan2(*(lane.centerline_m[-1] - lane.centerline_m[0])[::-1]))
    right = np.array([np.sin(h), -np.cos(h)])
    assert cross.is_drivable_xy(p[None])[0]
    # Straddling both lanes: inside. 4.1 m right of the centre: outer corners 3.0 m off the road.
    on = box_corners((p + 1.6 * -right)[None], np.array([h]), np.array([4.0]), np.array([2.5]))[0]
    assert cross.distance_outside_drivable_m(on) == 0.0
    assert cross.fraction_outside(Polygon(on)) == pytest.approx(0.0, abs=1e-6)
    off = box_corners((p + 4.1 * right)[None], np.array([h]), np.array([4.0]), np.array([1.0]))[0]
    assert cross.distance_outside_drivable_m(Polygon(off)) == pytest.approx(3.0, abs=0.05)
    assert cross.fraction_outside(Polygon(off)) == pytest.approx(1.0)
    assert not cross.is_drivable_xy(np.array([[100.0, 100.0]]))[0]


def test_nearest_lane_prefers_heading(cross):
    lane = cross.lanes["1fi_0"]
    p = point_at_s(lane.centerline_m, lane.s_m, 0.5 * lane.s_m[-1])
    d = lane.centerline_m[-1] - lane.centerline_m[0]
    h = float(np.arctan2(d[1], d[0]))
    mid = p + 1.5 * np.array([-np.sin(h), np.cos(h)])  # 0.1 m short of the lane divider
    assert cross.nearest_vehicle_lane(mid)[0] == "1fi_0"
    assert cross.nearest_vehicle_lane(mid, h + np.pi)[0] == "1fo_0"
    lane_id, s, lat = cross.nearest_vehicle_lane(p, h)
    assert lane_id == "1fi_0" and s == pytest.approx(0.5 * lane.s_m[-1]) and abs(lat) < 1e-9
    assert set(cross.lanes_near(mid, 1.0)) == {"1fi_0", "1fo_0"}


def test_stop_signs(stop_net):
    assert stop_net.junction_type["C"] == "priority_stop"
    assert stop_net.junction_type["D"] == "allway_stop"
    assert stop_net.stop_sign_junctions == {"C", "D"}
    at_c = [lk for lk in stop_net.links if lk.junction_id == "C"]
    side = {
        lk.is_stop_sign for lk in at_c if stop_net.lanes[lk.from_lane].edge_id in ("CNC", "CSC")
    }
    main = {lk.is_stop_sign for lk in at_c if stop_net.lanes[lk.from_lane].edge_id in ("WC", "DC")}
    assert side == {True} and main == {False}
    assert all(
        lk.is_stop_sign and lk.state == "w" for lk in stop_net.links if lk.junction_id == "D"
    )


def test_sidewalks_and_crosswalks(stop_net):
    sidewalk, road = (stop_net.lanes[i] for i in stop_net.edge_lanes["WC"])
    assert not sidewalk.allows_vehicles and road.allows_vehicles and road.index == 1
    mid = point_at_s(sidewalk.centerline_m, sidewalk.s_m, 0.5 * sidewalk.s_m[-1])
    assert not stop_net.is_drivable_xy(mid[None])[0]
    assert "WC_0" not in stop_net.lanes_near(mid, 0.5)
    assert {c.junction_id for c in stop_net.crosswalks} == {"C", "D"}
    assert len(stop_net.crosswalks) == 8
    for cw in stop_net.crosswalks:
        assert cw.id.startswith(f":{cw.junction_id}_c") and cw.tls_id == "" and cw.link_index == -1
        assert stop_net.is_drivable_xy(np.array(cw.polygon.centroid.coords))[0]  # cars cross it
    # The sidewalk corners inside a junction's outline are not drivable.
    for e in stop_net.net.getEdges():
        if e.getFunction() == "walkingarea" and e.getFromNode().getID() in ("C", "D"):
            corner = Polygon(e.getLanes()[0].getShape()).centroid
            assert not stop_net.is_drivable_xy(np.array(corner.coords))[0]


def test_ingolstadt_city_extract():
    rm = RoadMap.load(INGOLSTADT)
    signalled = [c for c in rm.crosswalks if c.tls_id]
    assert signalled and len(rm.crosswalks) > len(signalled)
    for c in signalled:
        tls = {b.getID(): i for a, b, i in rm.net.getTLS(c.tls_id).getConnections()}
        assert tls[rm.net.getEdge(c.id).getLanes()[0].getID()] == c.link_index
    assert {"traffic_light", "right_before_left"} <= set(rm.junction_type.values())
    assert any(not lane.allows_vehicles for lane in rm.lanes.values())


# ---------------------------------------------------------------- ego route


def _assert_continuous(rm: RoadMap, route) -> None:
    steps = np.linalg.norm(np.diff(route.centerline_m, axis=0), axis=1)
    assert steps.max() <= MAX_SPACING_M + 1e-9 and steps.min() > 0
    np.testing.assert_allclose(route.s_m[1:] - route.s_m[:-1], steps)
    for a, b in zip(route.lane_ids[:-1], route.lane_ids[1:], strict=True):
        if rm.lanes[a].edge_id != rm.lanes[b].edge_id:  # no jump from one lane to the next
            assert np.linalg.norm(rm.lanes[a].centerline_m[-1] - rm.lanes[b].centerline_m[0]) < 1.0


def test_route_through_cross_signal(cross):
    r = resolve_route(cross, from_edge="1fi", to_edge="3fo")
    assert r.edges == ("1fi", "1si", "3o", "3fo")
    assert r.lane_ids == ("1fi_0", ":m1_1_0", "1si_0", ":0_6_0", "3o_0", ":m3_2_0", "3fo_0")
    _assert_continuous(cross, r)
    signals = [(s, lk) for s, lk in r.links if lk.tls_id]
    assert len(signals) == 1
    s_stop, lk = signals[0]
    assert lk.tls_id == "0" and (lk.from_lane, lk.to_lane) == ("1si_0", "3o_0")
    programs = sumolib.net.readNet(str(CROSS), withPrograms=True).getTLS("0").getPrograms()
    assert 0 <= lk.link_index < len(programs["0"].getPhases()[0].state)
    # The route is its lanes smoothed past corners (cosim.world.roadmap.smooth_lane_path): the stop
    # line's point moves by centimetres where the lane meets the junction at an angle.
    np.testing.assert_allclose(r.point_at(s_stop), lk.stop_xy_m, atol=0.15)
    assert [s for s, _ in r.links] == sorted(s for s, _ in r.links)
    assert r.remaining_edges("3o") == ("3o", "3fo")
    assert r.remaining_edges(":0_6") == ("3o", "3fo")
    with pytest.raises(RouteError):
        r.remaining_edges("2o")


def test_route_projection_and_speed(cross):
    r = resolve_route(cross, edges=["1fi", "1si", "4o"])  # left turn
    assert ":0_14_0" in r.lane_ids
    _assert_continuous(cross, r)
    pts = r.centerline_m[::7]
    proj = np.array([r.project(p) for p in pts])
    np.testing.assert_allclose(proj[:, 1], 0.0, atol=1e-9)
    assert np.all(np.diff(proj[:, 0]) > 0)
    hinted = np.array([r.project(p, s_hint=s) for p, s in zip(pts, proj[:, 0], strict=True)])
    np.testing.assert_allclose(hinted, proj)
    s, lat, heading = r.project(
        r.point_at(30.0) + np.array([0.0, 0.0]) + 2.0 * _left(r.heading_at(30.0))
    )
    assert (s, lat) == pytest.approx((30.0, 2.0))
    assert wrap_angle(heading - r.heading_at(30.0)) == pytest.approx(0.0)
    s_turn = r.lane_start_s_m[r.lane_ids.index(":0_8_0")] + 1.0
    assert r.speed_limit_at(s_turn) == pytest.approx(cross.lanes[":0_8_0"].speed_limit_mps)
    assert r.speed_limit_at(10.0) == pytest.approx(13.89)
    assert r.lane_at(10.0) == "1fi_0" and r.edge_at(s_turn) == ":0_8"
    # Each lane entry starts where its lane's geometry starts along the path.
    for lane_id, s0 in zip(r.lane_ids, r.lane_start_s_m, strict=True):
        # Smoothed past corners: lane joints move by centimetres.
        np.testing.assert_allclose(r.point_at(s0), cross.lanes[lane_id].centerline_m[0], atol=0.15)


def _left(h: float) -> np.ndarray:
    return np.array([-np.sin(h), np.cos(h)])


def test_route_errors_name_the_edges(cross):
    with pytest.raises(RouteError, match=r"unknown edge '1sx'.*1si"):
        resolve_route(cross, edges=["1fi", "1sx"])
    with pytest.raises(RouteError, match="edge 1fi does not connect to edge 3o"):
        resolve_route(cross, edges=["1fi", "3o"])
    with pytest.raises(RouteError, match="unknown edge 'nope'"):
        resolve_route(cross, from_edge="nope", to_edge="3fo")
    with pytest.raises(RouteError):
        resolve_route(cross, from_edge="1fi")


def test_lane_change_when_connections_do_not_chain(lane_change_net):
    rm = lane_change_net
    r = resolve_route(rm, edges=["AB", "BC", "CD"])
    assert r.lane_ids == ("AB_0", ":B_0_0", "BC_0", "BC_1", ":C_1_0", "CD_0")
    assert [(lk.from_lane, lk.to_lane) for _, lk in r.links] == [("AB_0", "BC_0"), ("BC_1", "CD_0")]
    _assert_continuous(rm, r)
    # The path leaves BC on its left lane, and arrived on its right lane.
    bc0, bc1 = rm.lanes["BC_0"], rm.lanes["BC_1"]
    s_in, s_out = r.links[0][0] + 10.0, r.links[1][0] - 0.5
    assert rm.nearest_vehicle_lane(r.point_at(s_in))[0] == "BC_0"
    assert np.linalg.norm(r.point_at(s_out) - bc1.centerline_m[-1]) < 1.0
    assert bc0.centerline_m[-1][1] < bc1.centerline_m[-1][1]
    # Turning right needs no lane change: the right lane chains.
    assert resolve_route(rm, edges=["AB", "BC", "CR"]).lane_ids[2:4] == ("BC_0", ":C_0_0")


def test_grid_route_through_several_signals():
    rm = RoadMap.load(GRID6)
    r = resolve_route(rm, from_edge="gneE28", to_edge="gneE29")  # the longest shortest route
    _assert_continuous(rm, r)
    tls = [lk.tls_id for _, lk in r.links if lk.tls_id]
    assert r.length_m > 950.0 and len(tls) == 9 and len(set(tls)) == 6


def test_ingolstadt_route_through_both_signals():
    # The shipped extract is ~400 m x 300 m with 41 car edges: its longest shortest route is
    # ~530 m, so this one (~420 m) is about as long as the city extract allows.
    rm = RoadMap.load(INGOLSTADT)
    r = resolve_route(rm, from_edge="29119849#1", to_edge="-30399663#0")
    _assert_continuous(rm, r)
    assert r.length_m > 400.0 and len(r.edges) >= 8
    tls = [(lk.tls_id, lk.link_index) for _, lk in r.links if lk.tls_id]
    assert len(tls) >= 3 and {t for t, _ in tls} == {"335525545", "gneJ21"}
    for tls_id, index in tls:
        assert index in rm.net.getTLS(tls_id).getLinks()
    for s in np.linspace(0.0, r.length_m, 40):
        got = r.project(r.point_at(s), s_hint=s)
        assert got[0] == pytest.approx(s, abs=1e-6) and abs(got[1]) < 1e-6


def test_missing_network_names_the_path(tmp_path):
    with pytest.raises(FileNotFoundError, match="nope.net.xml"):
        RoadMap.load(tmp_path / "nope.net.xml")
