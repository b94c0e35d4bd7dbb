"""Networks netconvert builds with options the project's own nets do not use: a real network
rebuilt without internal junction lanes, and one shifted in height. SUMO loads and drives
both; the harness reads them as it reads any other."""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest

from cosim.policy.agents.give_way import give_ways
from cosim.sumo.home import sumo_binary, sumo_home
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route

RILSA1 = "tools/sumolib/scenario/scenarios/RiLSA1/rilsa1.net.xml"


def rebuilt(tmp_path: Path, name: str, *flags: str) -> Path:
    """RiLSA1 (one signalized crossroads) converted again by netconvert with these flags."""
    out = tmp_path / f"{name}.net.xml"
    subprocess.run(
        [str(sumo_binary("netconvert")), "-s", str(sumo_home() / RILSA1), *flags, "-o", str(out)],
        check=True,
        capture_output=True,
    )
    return out


@pytest.fixture(scope="module")
def no_internal_net(tmp_path_factory) -> Path:
    return rebuilt(tmp_path_factory.mktemp("no_internal"), "rilsa1_noint", "--no-internal-links")


def test_a_junction_without_internal_lanes_spans_its_width_on_the_route(no_internal_net):
    """Built with --no-internal-links, a link's two lanes end at the junction's sides and SUMO's
    cars jump the gap between them; the ego drives it, and that part of the path is the
    junction: it starts at the stop line and ends where the to-lane begins."""
    rm = RoadMap.load(no_internal_net)
    assert not any(lane.is_internal for lane in rm.lanes.values())
    route = resolve_route(rm, edges=["wm", "me"])  # straight on, eastwards
    ((s_line, link),) = route.links
    assert link.via_lane_ids == ()
    ((line, exit_s),) = route.junction_spans_m()
    gap_m = float(np.linalg.norm(rm.lanes[link.to_lane].centerline_m[0] - link.stop_xy_m))
    assert gap_m > 10.0  # the junction is 4 lanes wide
    assert line == pytest.approx(s_line)
    assert exit_s - line == pytest.approx(gap_m, abs=0.2)  # was 0: a junction of no length
    # The path across the junction is not the to-lane's (its speed limit, its edge for SUMO).
    assert route.lane_at(line + 0.5 * gap_m) == link.from_lane
    assert route.lane_at(exit_s + 0.1) == link.to_lane


def test_a_left_turn_without_internal_lanes_gives_way_until_it_has_crossed(no_internal_net):
    """idm's left turn across oncoming traffic waits at the line and goes only if it can clear
    the junction in time: with a junction of no length it would have cleared it at once."""
    rm = RoadMap.load(no_internal_net)
    route = resolve_route(rm, edges=["wm", "mn"])  # left, across the traffic from the east
    (give_way,) = give_ways(rm, route)
    ((s_line, _),) = route.links
    assert give_way.wait_s_m == pytest.approx(s_line)
    assert give_way.exit_s_m - give_way.wait_s_m > 10.0
    assert "em_1" in give_way.approach_lanes or "em_2" in give_way.approach_lanes


def test_a_net_shifted_in_height_loads(tmp_path):
    """netconvert --offset.z writes an offset of three numbers (x, y, z); SUMO loads the net,
    and the map reads it as the same roads."""
    flat = RoadMap.load(rebuilt(tmp_path, "rilsa1_flat"))
    high = RoadMap.load(rebuilt(tmp_path, "rilsa1_high", "--offset.z", "120"))
    assert high.location_offset == flat.location_offset
    assert set(high.lanes) == set(flat.lanes)
    for lane_id in ("wm_1", "me_1"):
        assert np.allclose(high.lanes[lane_id].centerline_m, flat.lanes[lane_id].centerline_m)
