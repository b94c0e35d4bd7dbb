"""Real networks that ship inside eclipse-sumo: route lanes, drivable geometry, generated suites.

The nets are city extracts nobody here wrote (OpenStreetMap: DRT, A10KW), named through the
`sumo://` prefix that scenario files use.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from cosim.cli import main
from cosim.loop.start_zone import start_zone
from cosim.metrics.offroad import route_box_outside_m
from cosim.scenario.variations import load_scenarios
from cosim.sumo.home import sumo_home
from cosim.world.geometry import polyline_curvature_1pm
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route

DRT = sumo_home() / "tools/game/DRT/osm.net.xml"
A10KW = sumo_home() / "tools/game/A10KW/osm.net.xml"


@pytest.fixture(scope="module")
def drt() -> RoadMap:
    return RoadMap.load(DRT)


def _route_boxes_outside_m(rm: RoadMap, route, step_m: float = 0.5) -> float:
    """Max distance off the drivable area of a 4.5 x 1.8 m car placed on the route path."""
    return route_box_outside_m(rm, route, 4.5, 1.8, step_m=step_m)


@pytest.mark.slow
def test_lane_change_moves_off_a_3_m_edge(drt):
    # 670062907#5 is 3.2 m long; the route must reach lane 2 of 670062907#6. The old rule
    # changed lanes on the 3 m edge (a 3.2 m sideways jump); the lane change now happens on
    # the long edge after it.
    edges = ["143308493#3", "670062907#5", "670062907#6", "-142575674#5"]
    route = resolve_route(drt, edges=edges)
    on_short = {lane for lane, e in zip(route.lane_ids, route.lane_edge_ids, strict=True)
                if e == "670062907#5"}  # fmt: skip
    assert len(on_short) == 1
    assert _route_boxes_outside_m(drt, route) <= 0.1


@pytest.mark.slow
def test_sharp_lane_corner_becomes_a_drivable_curve(drt):
    # 180789857#5_0 turns by about 90 degrees 5.8 m after its junction: no car turns so tight.
    raw = drt.lanes["180789857#5_0"].centerline_m
    assert (
        np.degrees(np.abs(np.diff(np.unwrap(np.arctan2(*np.diff(raw, axis=0).T[::-1]))))).max() > 80
    )
    route = resolve_route(drt, edges=["180789857#4", "180789857#5", "180789857#6"])
    radius_m = 1.0 / np.maximum(polyline_curvature_1pm(route.centerline_m[::2]), 1e-9)
    # The raw corner has a radius of centimetres; the path's is close to the tightest the
    # bicycle model turns (2.7 / tan(0.6) = 4.0 m), and the car on it stays on the road.
    assert radius_m.min() > 3.0
    assert _route_boxes_outside_m(drt, route) <= 0.1


def _shifted_boxes_outside_m(rm: RoadMap, route, shift_m: float) -> float:
    """Max distance off the drivable area of the car moved shift_m sideways from the path."""
    return route_box_outside_m(rm, route, 4.5, 1.8, shift_m, step_m=0.25)


def test_two_junctions_a_few_metres_apart_are_one_smoothed_passage(drt):
    # Junctions 1523542379 and 1560224383 are joined by a 0.2 m lane; the route smooths both
    # turns as one curve, which once left the road by 0.18 m on its own path (each junction's
    # passage was smoothed alone) and by 0.51 m half a metre inside it.
    route = resolve_route(drt, edges=["143308542#11", "143308542#13", "142575704#0"])
    assert drt.lanes["143308542#13_1"].length_m < 1.0
    for shift_m in (0.0, -0.5, 0.5):
        assert _shifted_boxes_outside_m(drt, route, shift_m) <= 0.01


def test_a_chain_of_junctions_a_few_metres_apart_is_one_smoothed_passage():
    # A10KW: four junctions joined by edges of 1.9, 2.7 and 2.3 m, the route changing lanes on
    # the last of them. Smoothed as the route is over all four, the passage holds the car on
    # its path and beside it; smoothed a junction or two at a time, the car on the path was
    # 0.07 m off the area, and 0.37 m when 0.3 m to its left.
    rm = RoadMap.load(A10KW)
    route = resolve_route(rm, edges=["253109038", "253109040", "4935289", "253109041", "4935299#0"])
    assert all(rm.lanes[f"{e}_0"].length_m < 3.0 for e in ("253109040", "4935289", "253109041"))
    assert len({lane for lane in route.lane_ids if lane.startswith("253109041_")}) == 2
    for shift_m in (0.0, -0.3, 0.3):
        assert _shifted_boxes_outside_m(rm, route, shift_m) <= 0.01


def test_route_never_ends_on_a_bus_lane():
    # fokr_bs edge 7: sidewalk, bike lane, bus lane (index 2), then two car lanes. The junction
    # connection from 2_3 lands on the bus lane too; a route must take the car lanes.
    rm = RoadMap.load(sumo_home() / "tools/game/fokr_bs_demo/fokr_bs.net.xml.gz")
    assert not rm.lanes["7_2"].allows_vehicles
    route = resolve_route(rm, edges=["-1.7", "-1.23", "2", "7"])
    assert all(rm.lanes[lane].allows_vehicles for lane in route.lane_ids)
    assert route.lane_ids[-1] in ("7_3", "7_4")
    assert all(rm.lanes[lk.to_lane].allows_vehicles for _, lk in route.links)
    assert _route_boxes_outside_m(rm, route) <= 0.1


@pytest.mark.slow
def test_start_zone_reaches_through_the_junction_behind(drt):
    # A start 5 m into an edge: the 25 m behind it lie mostly on the lanes before the junction.
    lane = drt.lanes["143308493#2_1"]
    zone = start_zone(drt, lane.id, 5.0, 27.0, 5.0)
    incoming = [lk for lk in drt.links if lk.to_lane == lane.id and lk.allows_vehicles]
    assert incoming
    for lk in incoming:
        end_of_lane_before = shapely.Point(drt.lanes[lk.from_lane].centerline_m[-1])
        assert zone.area.distance(end_of_lane_before) < 1e-6


def test_generate_writes_a_valid_suite_through_signals(tmp_path):
    out = tmp_path / "suite.toml"
    argv = ["generate", "sumo://tools/game/A10KW/osm.net.xml", "--count", "3", "--seed", "2",
            "--out", str(out), "--min-length-m", "200", "--max-length-m", "600",
            "--no-expert-check"]  # fmt: skip
    assert main(argv) == 0
    variations = load_scenarios(out)
    assert len(variations) == 3
    rm = RoadMap.load(A10KW)
    for v in variations:
        assert v.scenario.net == "sumo://tools/game/A10KW/osm.net.xml"
        assert v.net_path == A10KW
        ego = v.scenario.ego
        route = resolve_route(rm, edges=list(ego.edges))
        assert 200 <= route.length_m - ego.depart_pos_m <= 600
        assert any(lk.tls_id for _, lk in route.links)
        assert all(rm.lanes[lane].allows_vehicles for lane in route.lane_ids)
        assert v.scenario.expect.outcomes() == ("passes",)
        assert v.scenario.traffic.random is not None
    argv[argv.index("--out") + 1] = str(tmp_path / "again.toml")
    assert main(argv) == 0
    assert (tmp_path / "again.toml").read_text() == out.read_text()  # seeded


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--count", "0"], "--count"),
        (["--count", "2", "--min-length-m", "500", "--max-length-m", "100"], "--min-length-m"),
        (["--count", "2", "--through", "stop_signs"], "found 0 of 2 routes through stop_signs"),
    ],
)
def test_generate_refuses_bad_arguments(tmp_path, capsys, args, message):
    out = tmp_path / "s.toml"
    code = main(["generate", str(A10KW), "--out", str(out), *args])
    assert code == 2
    assert message in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.slow
def test_generate_keeps_only_routes_sumos_driver_completes(tmp_path, capsys):
    # RiLSA1: its signal routes are clean; bs3d: its programs hold red for 1000 s, so SUMO's own
    # driver completes none of them and no route is written.
    out = tmp_path / "rilsa.toml"
    rilsa = "sumo://tools/sumolib/scenario/scenarios/RiLSA1/rilsa1.net.xml"
    assert main(["generate", rilsa, "--count", "1", "--out", str(out)]) == 0
    assert "SUMO's own driver did" in out.read_text()
    bs3d = tmp_path / "bs3d.toml"
    argv = ["generate", "sumo://tools/game/bs3d/bs.net.xml", "--count", "1", "--out", str(bs3d),
            "--max-length-m", "300"]  # fmt: skip
    assert main(argv) == 2
    assert "SUMO's own driver failed 4 of the 4 tried" in capsys.readouterr().err
    assert not bs3d.exists()


def test_generate_missing_net(tmp_path, capsys):
    assert main(["generate", str(tmp_path / "no.net.xml"), "--count", "1",
                 "--out", str(tmp_path / "s.toml")]) == 2  # fmt: skip
    assert "network file not found" in capsys.readouterr().err


def test_shipped_real_suite_is_valid():
    from cosim.paths import REPO_ROOT

    variations = load_scenarios(REPO_ROOT / "scenarios_real.toml")
    nets = {v.net_path for v in variations}
    assert nets == {DRT, A10KW}
    assert all(v.net_path.is_file() for v in variations)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["drt_signals_1_002", "a10kw_signals_1_003"])
def test_idm_meets_the_real_suite(tmp_path, name):
    """CI's share of scenarios_real.toml: one route on each OSM net, through its signals."""
    from cosim.loop.closed_loop import ClosedLoop
    from cosim.metrics.outcome import evaluate
    from cosim.paths import REPO_ROOT
    from cosim.policy.agents import AgentSpec, make_policy

    variation = next(v for v in load_scenarios(REPO_ROOT / "scenarios_real.toml") if v.name == name)
    episode = ClosedLoop(variation, make_policy(AgentSpec.parse("idm")), tmp_path).run()
    result = evaluate(episode.log)
    assert result.outcome == "passes", (result.outcome, result.events[:3])
    assert result.metrics["off_road_s"] == 0.0
    assert any(lk.tls_id for _, lk in episode.log.route.links)


@pytest.mark.slow
@pytest.mark.parametrize("agent", ["expert", "idm"])
def test_the_signal_the_route_reads_is_the_one_sumo_drives_by(tmp_path, agent):
    """Long waits at real signals are SUMO's programs, not a wrong link: at every tick, SUMO's
    own next signal for the ego (getNextTLS) is a link of the route, and the letter the harness
    reads for it is SUMO's."""
    import libsumo

    from cosim.loop.closed_loop import ClosedLoop
    from cosim.paths import REPO_ROOT
    from cosim.policy.agents import AgentSpec, make_policy

    variation = next(
        v
        for v in load_scenarios(REPO_ROOT / "scenarios_real.toml")
        if v.name == "a10kw_signals_1_001"
    )
    seen: list[tuple[str, int, str, str]] = []

    def on_tick(tick, snap, ego):
        for tls, index, _, state in libsumo.vehicle.getNextTLS("ego")[:1]:
            seen.append((tls, index, state, snap.lights.letter(tls, index)))

    loop = ClosedLoop(variation, make_policy(AgentSpec.parse(agent)), tmp_path, on_tick=on_tick)
    route_links = {(lk.tls_id, lk.link_index) for _, lk in loop.run().log.route.links if lk.tls_id}
    assert len({(t, i) for t, i, _, _ in seen}) >= 1
    assert {(t, i) for t, i, _, _ in seen} <= route_links
    assert all(sumo == ours for _, _, sumo, ours in seen)


def test_generate_checks_a_net_outside_the_output_folder(tmp_path):
    # The expert's check runs from a scratch folder: a net named relative to the output file
    # must still be found there (it once was not, and every candidate "failed").
    import shutil

    from cosim.paths import NETS_DIR

    (tmp_path / "nets").mkdir()
    net = tmp_path / "nets" / "cross.net.xml"
    shutil.copy(NETS_DIR / "signalized_intersection.net.xml", net)
    out = tmp_path / "suites" / "cross.toml"
    argv = ["generate", str(net), "--count", "1", "--min-length-m", "100", "--out", str(out)]
    assert main(argv) == 0
    variation = load_scenarios(out)[0]
    assert variation.scenario.net == "../nets/cross.net.xml"
    assert variation.net_path == net.resolve()
