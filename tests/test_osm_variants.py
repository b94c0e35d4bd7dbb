"""`cosim net from-osm` on malformed OSM files as real extracts go wrong: each is refused with
exit 2, a message naming the file (and line) and what is expected, and nothing written; what
netconvert reads (a plain file under a .gz name) is imported."""

from __future__ import annotations

import bz2
from pathlib import Path

import pytest

from cosim.cli import main

HEAD = '<?xml version="1.0" encoding="UTF-8"?>\n<osm version="0.6">\n'
NODES = (
    '<node id="1" lat="52.5" lon="13.400"/>\n'
    '<node id="2" lat="52.5" lon="13.402"/>\n'
    '<node id="3" lat="52.5" lon="13.404"/>\n'
)
ROAD = '<way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><tag k="highway" v="residential"/>'
ROAD += "</way>\n"
GOOD = HEAD + NODES + ROAD + "</osm>\n"


def _node2(attrs: str) -> str:
    """GOOD with node 2 (line 4) given these attributes."""
    return GOOD.replace('<node id="2" lat="52.5" lon="13.402"/>', f'<node id="2" {attrs}/>')


def _import(tmp_path: Path, name: str, content: bytes) -> tuple[int, str, Path]:
    osm = tmp_path / name
    osm.write_bytes(content)
    out = tmp_path / "nets" / "out.net.xml"
    code = main(["net", "from-osm", str(osm), "--out", str(out)])
    return code, str(osm), out


def _refused(tmp_path: Path, capsys: pytest.CaptureFixture[str], name: str, content: bytes) -> str:
    code, osm, out = _import(tmp_path, name, content)
    err = capsys.readouterr().err
    assert code == 2, err
    assert osm in err and "Traceback" not in err
    assert not out.parent.exists() and not list(tmp_path.glob(".cosim_osm.*"))
    return err


@pytest.mark.parametrize(
    ("content", "message"),
    [
        # netconvert dropped this node without a word and built the road past it
        (_node2('lat="nan" lon="13.402"'), "line 4: node '2': lat 'nan': expected a number from"),
        # netconvert named only the way ("Unable to project coordinates for edge '10'")
        (_node2('lat="95.0" lon="13.402"'), "line 4: node '2': lat '95.0': expected a number"),
        (_node2('lat="52.5"'), "line 4: node '2': lon missing (a node needs lat and lon)"),
        # netconvert kept the first of the two places without a word
        (GOOD.replace("</osm>", '<node id="2" lat="52.6" lon="13.5"/>\n</osm>'),
         "line 7: node '2' is defined again at another place (first on line 4)"),
        # netconvert: "unexpected end of input", with no line
        (GOOD[: GOOD.index("<way") + 20], "line 6: not well-formed XML"),
        # Latin-1 bytes in a file declared UTF-8: netconvert said "invalid byte", with no line
        (GOOD.replace('v="residential"/>', 'v="residential"/><tag k="name" v="Stra\xdfe"/>'),
         "line 6: not well-formed XML"),
    ],
)  # fmt: skip
def test_a_broken_node_or_file_is_refused_with_its_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], content: str, message: str
) -> None:
    encoded = content.encode("latin-1")  # the Latin-1 case keeps its one byte
    assert message in _refused(tmp_path, capsys, "city.osm", encoded)


@pytest.mark.parametrize(
    ("name", "content", "message"),
    [
        ("city.osm.bz2", bz2.compress(GOOD.encode()),
         "not OSM XML, which netconvert reads: bzip2-compressed: decompress it first (bunzip2"),
        ("city.osm.pbf", b"\x00\x00\x00\x0d\n\tOSMHeader\x18\x9a\x01" + bytes(range(32)),
         "OSM PBF (binary): convert it first (osmium cat"),
    ],
)  # fmt: skip
def test_an_extract_in_another_format_is_named_as_such(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], name: str, content: bytes, message: str
) -> None:
    assert message in _refused(tmp_path, capsys, name, content)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (HEAD + NODES + '<way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="1"/>'
         '<tag k="building" v="yes"/></way>\n</osm>\n',
         "No nodes loaded. (none of its 1 ways is a road (tagged highway=*))"),
        (HEAD + NODES + '<way id="10"><nd ref="1"/><tag k="highway" v="residential"/></way>\n'
         '<way id="11"><nd ref="98"/><nd ref="99"/><tag k="highway" v="primary"/></way>\n</osm>\n',
         "No nodes loaded. (no road (a way tagged highway=*) has two nodes the file defines: "
         "2 roads, e.g. the way on line 6, nodes: 1)"),
    ],
)  # fmt: skip
def test_a_file_without_a_road_says_why(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], content: str, message: str
) -> None:
    assert message in _refused(tmp_path, capsys, "city.osm", content.encode())


def test_a_node_far_from_the_rest_is_refused_at_import(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Node 3 1000 km south: netconvert built a 1000 km road, which `cosim generate` refused."""
    content = GOOD.replace('lat="52.5" lon="13.404"', 'lat="43.5" lon="13.404"').encode()
    err = _refused(tmp_path, capsys, "city.osm", content)
    assert "(of OSM way 10) is 1001 km long, at most 100 km" in err


def test_a_plain_file_named_gz_imports_as_netconvert_reads_it(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, out = _import(tmp_path, "city.osm.gz", GOOD.encode())
    assert code == 0, capsys.readouterr().err
    assert out.is_file()
