"""`cosim net from-osm`: a small OSM extract written here becomes a net the harness drives on."""

from __future__ import annotations

from pathlib import Path

import pytest
import sumolib

from cosim.cli import main
from cosim.sumo.home import sumo_home
from cosim.sumo.netimport import import_osm
from tests.conftest import run_one

# Two streets crossing at a mapped signal (node 2), 130 m and 110 m arms; Main Street is tagged
# with sidewalks on both sides, Cross Street has none.
SMALL_OSM = """<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6" generator="cosim-test">
  <node id="1" lat="52.5000" lon="13.3980"/>
  <node id="2" lat="52.5000" lon="13.4000"><tag k="highway" v="traffic_signals"/></node>
  <node id="3" lat="52.5000" lon="13.4020"/>
  <node id="4" lat="52.4990" lon="13.4000"/>
  <node id="5" lat="52.5010" lon="13.4000"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/>
    <tag k="highway" v="secondary"/><tag k="name" v="Main Street"/>
    <tag k="maxspeed" v="50"/><tag k="sidewalk" v="both"/></way>
  <way id="20"><nd ref="4"/><nd ref="2"/><nd ref="5"/>
    <tag k="highway" v="residential"/><tag k="name" v="Cross Street"/></way>
</osm>
"""


@pytest.fixture(scope="module")
def small_net(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("osm")
    (folder / "small.osm").write_text(SMALL_OSM)
    out = folder / "nets" / "small.net.xml"
    assert main(["net", "from-osm", str(folder / "small.osm"), "--out", str(out)]) == 0
    return out


def test_small_osm_gives_signal_sidewalks_crossings_and_passenger_lanes(small_net: Path) -> None:
    net = sumolib.net.readNet(str(small_net), withInternal=True, withPedestrianConnections=True)
    normal = {e.getID(): e for e in net.getEdges(withInternal=False)}
    # both directions of both streets, split at the signal
    assert set(normal) == {"10#0", "10#1", "-10#0", "-10#1", "20#0", "20#1", "-20#0", "-20#1"}
    assert [t.getID() for t in net.getTrafficLights()] == ["2"]
    assert net.getNode("2").getType() == "traffic_light"
    for edge_id in ("10#0", "-10#1"):  # Main Street: sidewalk lane 0, car lane 1
        lanes = normal[edge_id].getLanes()
        assert [ln.allows("pedestrian") for ln in lanes] == [True, False]
        assert [ln.allows("passenger") for ln in lanes] == [False, True]
    for edge_id in ("20#0", "-20#1"):  # Cross Street: one car lane, no pedestrians on it
        (lane,) = normal[edge_id].getLanes()
        assert lane.allows("passenger") and not lane.allows("pedestrian")
    crossings = [e for e in net.getEdges(withInternal=True) if e.getFunction() == "crossing"]
    assert len(crossings) == 4  # where Main Street's sidewalks meet the signal


def test_idm_drives_through_the_imported_signal(small_net: Path, tmp_path: Path) -> None:
    episode = run_one(
        f"""
[[scenario]]
name = "osm_through"
net = "{small_net}"
duration_s = 30.0
ego = {{ from_edge = "10#0", to_edge = "10#1", depart_pos_m = 10.0, depart_speed_mps = 5.0 }}
""",
        "idm",
        tmp_path,
    )
    assert episode.ended_by == "route_complete"


def test_the_osm_file_inside_the_sumo_package_imports(tmp_path: Path) -> None:
    osm = sumo_home() / "tools" / "game" / "racing" / "spreewaldring.osm"
    summary = import_osm(osm, tmp_path / "spreewaldring.net.xml")
    assert summary.passenger_edges > 0
    net = sumolib.net.readNet(str(tmp_path / "spreewaldring.net.xml"))
    assert any(ln.allows("passenger") for e in net.getEdges() for ln in e.getLanes())


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (None, "OSM file not found"),
        ("just text", "not an OSM XML file"),
        ('<?xml version="1.0"?>\n<net version="1.20"/>\n', "root element <net>, expected <osm>"),
        # valid OSM XML netconvert refuses: its own message is shown
        ('<?xml version="1.0"?>\n<osm version="0.6"><node id="1" lat="x" lon="13"/></osm>\n',
         "Invalid Number Format"),
        ('<?xml version="1.0"?>\n<osm version="0.6"></osm>\n', "No nodes loaded"),
    ],
)  # fmt: skip
def test_bad_input_exits_2_naming_the_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], content: str | None, message: str
) -> None:
    osm = tmp_path / "input.osm"
    if content is not None:
        osm.write_text(content)
    out = tmp_path / "out.net.xml"
    assert main(["net", "from-osm", str(osm), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert str(osm) in err and message in err
    assert not out.exists() and not list(tmp_path.glob(".out.net.xml*"))
