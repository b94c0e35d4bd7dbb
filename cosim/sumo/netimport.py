"""`cosim net from-osm FILE.osm --out NET.net.xml`: an OpenStreetMap extract as a SUMO network.

A thin wrapper around the eclipse-sumo package's netconvert with the options right for driving
tests, following SUMO's own osmWebWizard (tools/osmWebWizard.py, osmBuild.py) for cars and
pedestrians:

- the OSM, urban and pedestrian type maps: lane counts, speeds and permissions per road type,
  sidewalks on urban road types (so every lane says which classes it carries: passenger lanes,
  sidewalks, bike and bus lanes are told apart, as the harness filters by `allows("passenger")`);
- signals where OSM maps them (`--tls.guess-signals` turns a cluster of signal nodes around a
  junction into one signalized junction), joined (`--tls.join`), fixed-time: a static program
  depends on time only, so every agent meets the same signal timing whatever the traffic
  and the ego do, where an actuated one switches with them (the ego included);
- junctions joined (`--junctions.join`): OSM maps a dual carriageway's crossing as several
  nodes, which would give several tiny junctions;
- sidewalks from OSM tags as well as the type maps, crossings where sidewalks meet
  (`--osm.sidewalks --crossings.guess`), OSM's bike and lane-access tags;
- ramps guessed, geometry-only nodes removed, U-turns only at dead ends
  (`--no-turnarounds.except-deadend`), and only the largest connected part kept, so that every
  route the harness or randomTrips picks is drivable.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import tempfile
import xml.etree.ElementTree as ET
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import IO

from cosim.scenario.tomlschema import ConfigError, named_file_problem, shown_path
from cosim.sumo.home import sumo_binary, sumo_home
from cosim.sumo.osm_scan import number_or_nan, open_maybe_gzip, scan_osm
from cosim.world.roadmap import MAX_LANE_M

TYPE_MAPS = ("osmNetconvert.typ.xml", "osmNetconvertUrbanDe.typ.xml",
             "osmNetconvertPedestrians.typ.xml")  # fmt: skip
NETCONVERT_OSM_FLAGS: tuple[str, ...] = (
    "--geometry.remove",
    "--ramps.guess",
    "--junctions.join",
    "--tls.guess-signals",
    "--tls.discard-simple",
    "--tls.join",
    "--tls.default-type",
    "static",
    "--osm.sidewalks",
    "--crossings.guess",
    "--osm.bike-access",
    "--osm.lane-access",
    "--no-turnarounds.except-deadend",
    "--keep-edges.components",
    "1",
    "--output.street-names",
    "--output.original-names",
)


@dataclass(frozen=True)
class NetSummary:
    """What a built network holds, counted from its XML (printed after an import)."""

    edges: int
    passenger_edges: int
    traffic_lights: int
    crossings: int
    sidewalk_lanes: int
    longest_lane: str = ""
    longest_lane_m: float = 0.0

    def line(self) -> str:
        return (
            f"{self.edges} edges ({self.passenger_edges} for passenger cars), "
            f"{self.traffic_lights} traffic lights, {self.crossings} pedestrian crossings, "
            f"{self.sidewalk_lanes} sidewalk lanes"
        )


# Formats an extract comes in that netconvert does not read (it reads XML, plain or gzip'd, and
# would report only a broken XML file): told by their first bytes, with the way to OSM XML.
_OTHER_FORMATS: tuple[tuple[int, bytes, str], ...] = (
    (0, b"BZh", "bzip2-compressed: decompress it first (bunzip2 -k FILE)"),
    (0, b"\xfd7zXZ\x00", "xz-compressed: decompress it first (unxz -k FILE)"),
    (0, b"\x28\xb5\x2f\xfd", "zstd-compressed: decompress it first (unzstd FILE)"),
    (0, b"PK\x03\x04", "a zip archive: unpack the .osm file from it first"),
    (4, b"\n\tOSMHeader", "OSM PBF (binary): convert it first (osmium cat FILE -o OUT)"),
)


def _other_format(path: Path) -> str | None:
    with path.open("rb") as f:
        head = f.read(16)
    what = next((what for at, magic, what in _OTHER_FORMATS if head[at:].startswith(magic)), None)
    if what is None:
        return None
    name = shown_path(path, 100)
    return what.replace("FILE", name).replace(
        "OUT", name.removesuffix(".pbf").removesuffix(".osm") + ".osm"
    )


def check_osm_file(path: Path) -> None:
    """Exists, is XML, and its root element is <osm>; a ConfigError naming the file otherwise."""
    problem = named_file_problem(path, "OSM file")
    if problem:
        raise ConfigError(problem)
    if "," in str(path.resolve()):  # netconvert splits --osm-files at commas: "cannot open a"
        raise ConfigError(
            f"{shown_path(path)}: netconvert reads its file options as comma-separated lists: "
            "an OSM file whose path holds a comma cannot be read; rename it"
        )
    other = _other_format(path)
    if other:
        raise ConfigError(f"{path}: not OSM XML, which netconvert reads: {other}")
    try:
        with open_maybe_gzip(path) as f:
            _, root = next(ET.iterparse(f, events=("start",)))
    # zlib.error: a .gz file whose compressed data is corrupt (it is no OSError)
    except (ET.ParseError, StopIteration, OSError, EOFError, zlib.error) as exc:
        raise ConfigError(f"{path}: not an OSM XML file ({exc})") from exc
    if root.tag != "osm":
        raise ConfigError(
            f"{path}: not an OSM XML file (root element <{root.tag}>, expected <osm>)"
        )


def netconvert_command(osm_path: Path, out_path: Path) -> list[str]:
    typemaps = ",".join(str(sumo_home() / "data" / "typemap" / name) for name in TYPE_MAPS)
    return [
        str(sumo_binary("netconvert")),
        "--osm-files",
        str(osm_path),
        "--type-files",
        typemaps,
        *NETCONVERT_OSM_FLAGS,
        "--output-file",
        str(out_path),
    ]


def summarize(net_path: Path) -> NetSummary:
    """Counts from the net XML (streamed: city nets are tens of MB; gzip'd where .gz)."""
    with open_maybe_gzip(net_path) as f:
        return _summarize(f)


def _summarize(f: IO[bytes]) -> NetSummary:
    edges = passenger = crossings = sidewalks = tls = 0
    longest, longest_m = "", 0.0
    for _, el in ET.iterparse(f, events=("end",)):
        if el.tag == "lane":
            length = number_or_nan(el.get("length", "0"))
            if length > longest_m:
                longest, longest_m = el.get("id", ""), length
        elif el.tag == "tlLogic":
            tls += 1
        elif el.tag == "edge":
            function = el.get("function", "normal")
            if function == "crossing":
                crossings += 1
            elif function == "normal":
                edges += 1
                lanes = el.findall("lane")
                passenger += any(_allows(lane, "passenger") for lane in lanes)
                sidewalks += sum(lane.get("allow") == "pedestrian" for lane in lanes)
            el.clear()
    return NetSummary(edges, passenger, tls, crossings, sidewalks, longest, longest_m)


def _allows(lane: ET.Element, vclass: str) -> bool:
    allow, disallow = lane.get("allow"), lane.get("disallow")
    if allow is not None:
        return vclass in allow.split() or allow == "all"
    return disallow is None or vclass not in disallow.split()


def import_osm(osm_path: Path, out_path: Path) -> NetSummary:
    """Build `out_path` from an OSM file; a ConfigError with netconvert's message if it fails.

    Written atomically: a failed import never leaves a half-written net at `out_path`.
    """
    from cosim.scenario.validate import output_file_problem, same_file

    check_osm_file(osm_path)
    if same_file(osm_path, out_path):  # the import would replace the map it reads
        raise ConfigError(f"--out {shown_path(out_path, 100)}: is the OSM file itself: name a net")
    problem = output_file_problem(out_path)
    if problem:  # before netconvert runs: a bad name wastes no import
        raise ConfigError(f"--out {shown_path(out_path, 100)}: {problem}")
    if "," in str(out_path):  # a scenario could name no such net: SUMO splits its file lists
        raise ConfigError(
            f"--out {shown_path(out_path, 100)}: SUMO reads its file options as "
            "comma-separated lists: a net named so cannot be run; rename it"
        )
    scan = scan_osm(osm_path)  # after the cheap checks of --out: a bad name wastes no read
    # The temporary file lives in the nearest folder that exists: the missing ones are made
    # only for a network that was built, so a failed import leaves no folder behind.
    existing = Path(os.path.abspath(out_path)).parent
    while not existing.exists():
        existing = existing.parent
    # netconvert gzips what it writes to a name ending .gz: so the temporary file's name does
    # where --out's does (a plain net under a .gz name was refused by every other command).
    suffix = ".tmp.net.xml" + (".gz" if out_path.suffix == ".gz" else "")
    fd, tmp_name = tempfile.mkstemp(dir=existing, prefix=".cosim_osm.", suffix=suffix)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        cmd = netconvert_command(osm_path.resolve(), tmp)
        env = {**os.environ, "SUMO_HOME": str(sumo_home())}
        done = subprocess.run(cmd, capture_output=True, text=True, env=env, check=False)
        if done.returncode != 0 or tmp.stat().st_size == 0:
            said = (done.stderr or done.stdout).splitlines()
            errors = [ln.removeprefix("Error:").strip() for ln in said if ln.startswith("Error:")]
            message = "; ".join(errors or said[-5:]).strip() or f"exit status {done.returncode}"
            # netconvert's "No nodes loaded." alone says nothing of why
            reason = scan.no_road_reason() if errors == ["No nodes loaded."] else ""
            message += f" ({reason})" if reason else ""
            raise ConfigError(f"{osm_path}: netconvert could not build a network: {message}")
        summary = summarize(tmp)
        if summary.passenger_edges == 0:
            raise ConfigError(f"{osm_path}: the network netconvert built has no road for cars")
        if summary.longest_lane_m > MAX_LANE_M:  # the road map refuses it: generate, run
            lane = summary.longest_lane
            way = re.match(r"-?(\d+)", lane)  # netconvert names an edge after its OSM way
            raise ConfigError(
                f"{osm_path}: the network netconvert built cannot be driven: lane {lane!r}"
                f"{f' (of OSM way {way.group(1)})' if way else ''} is "
                f"{summary.longest_lane_m / 1000:.0f} km long, at most {MAX_LANE_M / 1000:g} km "
                "(a node far from the rest of the extract?)"
            )
        out_path.parent.mkdir(parents=True, exist_ok=True)
        tmp.replace(out_path)
        return summary
    finally:
        tmp.unlink(missing_ok=True)


def net_command(args: argparse.Namespace) -> int:
    summary = import_osm(args.osm, args.out)
    print(f"{args.out}: {summary.line()}")
    return 0
