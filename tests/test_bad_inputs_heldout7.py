"""A seventh held-out round, on `cosim generate` and `cosim net from-osm`: each class is refused
before any work with exit 2, one message naming the file or the option and what is expected,
no traceback, nothing written; or, where the input is one the command's help takes, made into
a file the other commands read.

The classes: a gzip'd OSM file whose compressed data is corrupt (a zlib.error traceback);
`net from-osm --out NAME.net.xml.gz` (a plain net written under a .gz name, which `cosim run`
and `generate` then refused as "Not a gzipped file"); `generate` values that made the written
file break the scenario schema, refused only by the check of the finished file, after every
route was tried, naming the temporary file: a `--seed` above 2,147,483 (the traffic seeds
seed * 1000 + i passed SUMO's 32-bit limit), routes whose planned duration passed a
scenario's 3600 s (now never chosen), a `--min-length-m` no such route can reach.
"""

from __future__ import annotations

import gzip
import subprocess

from test_bad_inputs import cli, refused

from cosim.paths import NETS_DIR
from cosim.scenario.validate import net_file_problem
from cosim.scenario.variations import load_scenarios
from cosim.sumo.home import sumo_binary
from cosim.world.roadmap import RoadMap

TOWN = str(NETS_DIR / "town_a.net.xml")
OSM = """<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6" generator="cosim-test">
  <node id="1" lat="52.5000" lon="13.3980"/>
  <node id="2" lat="52.5000" lon="13.4000"/>
  <node id="3" lat="52.5000" lon="13.4020"/>
  <way id="10">
    <nd ref="1"/><nd ref="2"/><nd ref="3"/>
    <tag k="highway" v="residential"/>
  </way>
</osm>
"""


# ---- `cosim net from-osm` ----------------------------------------------------------------


def test_from_osm_refuses_gzip_of_corrupt_data(tmp_path, capsys):
    osm = tmp_path / "bad.osm.gz"
    osm.write_bytes(b"\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03" + bytes(range(256)) * 2)
    out = tmp_path / "o.net.xml"
    argv = ["net", "from-osm", str(osm), "--out", str(out)]
    err = refused(argv, capsys, "not an OSM XML file", out)
    assert "bad.osm.gz" in err


def test_from_osm_gzips_a_net_named_gz(tmp_path, capsys):
    osm = tmp_path / "small.osm"
    osm.write_text(OSM)
    out = tmp_path / "small.net.xml.gz"
    code, err = cli(["net", "from-osm", str(osm), "--out", str(out)], capsys)
    assert code == 0, err
    assert out.read_bytes()[:2] == b"\x1f\x8b"  # gzip, as its name says
    with gzip.open(out) as f:
        assert b"<net " in f.read()
    assert net_file_problem(out) is None  # what `cosim run` and `generate` refused of it
    assert RoadMap.load(out).edge_lanes


# ---- `cosim generate`: what the written file holds is within the schema ------------------


def test_generate_takes_the_largest_seed(tmp_path, capsys):
    out = tmp_path / "s.toml"
    argv = ["generate", TOWN, "--count", "2", "--seed", "2147483647", "--through", "any"]
    code, err = cli([*argv, "--no-expert-check", "--out", str(out)], capsys)
    assert code == 0, err
    seeds = [v.scenario.traffic.random.seed for v in load_scenarios(out)]
    assert len(set(seeds)) == 2 and all(0 <= s <= 2**31 - 1 for s in seeds)


def test_generate_refuses_a_minimum_no_scenario_can_drive(tmp_path, capsys):
    out = tmp_path / "s.toml"
    argv = ["generate", TOWN, "--count", "1", "--min-length-m", "16000"]
    argv += ["--max-length-m", "40000", "--out", str(out)]
    refused(argv, capsys, "--min-length-m: expected at most 14400 m", out)


def test_generate_keeps_routes_within_a_scenarios_duration(tmp_path, capsys):
    big = tmp_path / "big.net.xml"
    grid = [str(sumo_binary("netgenerate")), "--grid", "--grid.number", "12"]
    grid += ["--grid.length", "2000", "--no-turnarounds", "-o", str(big)]
    subprocess.run(grid, check=True, capture_output=True)
    out = tmp_path / "b.toml"
    argv = ["generate", str(big), "--count", "2", "--through", "any", "--no-expert-check"]
    argv += ["--min-length-m", "10000", "--max-length-m", "40000", "--out", str(out)]
    code, err = cli(argv, capsys)
    assert code == 0, err
    assert all(v.scenario.duration_s <= 3600 for v in load_scenarios(out))
