"""One streamed read of an OSM file before netconvert sees it: the line of broken XML, of a
node with no position or one off the Earth, or of a node id given to two places (netconvert
drops a node at lat="nan" without a word and keeps the first of two), and what the file holds,
to say why netconvert built no road from it (its "No nodes loaded." alone does not)."""

from __future__ import annotations

import gzip
import math
import re
import zlib
from array import array
from dataclasses import dataclass
from pathlib import Path
from typing import IO
from xml.parsers import expat

import numpy as np

from cosim.scenario.tomlschema import ConfigError


def open_maybe_gzip(path: Path) -> IO[bytes]:
    """The file's bytes, decompressed where it is gzip data: told by its first bytes, not its
    name, as netconvert does (it reads a plain file named .gz)."""
    with path.open("rb") as f:
        gzipped = f.read(2) == b"\x1f\x8b"
    return gzip.open(path, "rb") if gzipped else path.open("rb")


@dataclass
class OsmScan:
    """What a streamed read of an OSM file found: enough to say why no road could be built."""

    nodes: int = 0
    ways: int = 0
    roads: int = 0  # ways tagged highway=*
    usable_roads: int = 0  # of those, ways with two nodes the file defines
    first_road: str = ""  # the first road's line and nodes

    def no_road_reason(self) -> str:
        """Why the file gives netconvert nothing to build, in the file's terms."""
        if self.nodes == 0 and self.ways == 0:
            return "the file holds no nodes and no ways"
        if self.roads == 0:
            return f"none of its {self.ways} ways is a road (tagged highway=*)"
        if self.usable_roads == 0:
            return (
                f"no road (a way tagged highway=*) has two nodes the file defines: "
                f"{self.roads} roads, e.g. {self.first_road}"
            )
        return ""


def _coordinate(value: str | None, bound: float) -> str | None:
    """Why a lat/lon value is no coordinate, or None. A value that is no number at all is left
    to netconvert, which names the node ("Invalid Number Format")."""
    if value is None:
        return "missing (a node needs lat and lon)"
    try:
        number = float(value)
    except ValueError:
        return None
    if not math.isfinite(number) or abs(number) > bound:
        return f"{value!r}: expected a number from {-bound:g} to {bound:g}"
    return None


class _Scanner:
    """Streams the file once (expat: the line of every element), checking each node's position
    and collecting node ids and the nodes of roads, which are checked once all is read (an OSM
    file need not list its nodes before its ways)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.parser = expat.ParserCreate()
        self.parser.StartElementHandler = self.start
        self.parser.EndElementHandler = self.end
        self.scan = OsmScan()
        self.node_ids = array("q")
        self.node_lines = array("q")
        self.node_pos = array("d")
        self.road_refs = array("q")
        self.road_of_ref = array("q")  # the index of the road each ref is of
        self.way: tuple[int, list[str], bool] | None = None  # line, refs, is a road

    def fail(self, line: int, what: str) -> ConfigError:
        return ConfigError(f"{self.path}: line {line}: {what}")

    def start(self, name: str, attrs: dict[str, str]) -> None:
        line = self.parser.CurrentLineNumber
        if name == "node":
            self.scan.nodes += 1
            if attrs.get("action") == "delete":  # an editor's deleted node: netconvert skips it
                return
            for key, bound in (("lat", 90.0), ("lon", 180.0)):
                problem = _coordinate(attrs.get(key), bound)
                if problem:
                    raise self.fail(line, f"node {attrs.get('id')!r}: {key} {problem}")
            node_id = _int(attrs.get("id"))
            if node_id is not None:
                self.node_ids.append(node_id)
                self.node_lines.append(line)
                self.node_pos.extend((number_or_nan(attrs["lat"]), number_or_nan(attrs["lon"])))
        elif name == "way":
            self.scan.ways += 1
            self.way = (line, [], False)
        elif self.way is not None and name == "nd" and "ref" in attrs:
            self.way[1].append(attrs["ref"])
        elif self.way is not None and name == "tag" and attrs.get("k") == "highway":
            self.way = (self.way[0], self.way[1], True)

    def end(self, name: str) -> None:
        if name != "way" or self.way is None:
            return
        line, refs, is_road = self.way
        self.way = None
        if not is_road:
            return
        self.scan.roads += 1
        if self.scan.roads == 1:
            self.scan.first_road = f"the way on line {line}, nodes: {' '.join(refs[:3]) or 'none'}"
        index = self.scan.roads - 1
        for ref in refs:
            ref_id = _int(ref)
            if ref_id is not None:
                self.road_refs.append(ref_id)
                self.road_of_ref.append(index)

    def finish(self) -> OsmScan:
        ids = np.frombuffer(self.node_ids, dtype=np.int64)
        order = np.argsort(ids, kind="stable")
        ids_sorted = ids[order]
        pos = np.frombuffer(self.node_pos, dtype=np.float64).reshape(-1, 2)[order]
        # the same node twice at two places: which one netconvert keeps is not the file's say
        again = np.nonzero((ids_sorted[1:] == ids_sorted[:-1]) & np.any(pos[1:] != pos[:-1], 1))[0]
        if len(again):
            first, second = (int(self.node_lines[order[i]]) for i in (again[0], again[0] + 1))
            raise self.fail(
                second,
                f"node '{ids_sorted[again[0]]}' is defined again at another place (first on "
                f"line {first}): a node id must name one node",
            )
        refs = np.frombuffer(self.road_refs, dtype=np.int64)
        known = np.isin(refs, ids_sorted)
        of_road = np.frombuffer(self.road_of_ref, dtype=np.int64)[known]
        counts = np.bincount(of_road, minlength=self.scan.roads)
        self.scan.usable_roads = int(np.count_nonzero(counts >= 2))
        return self.scan


def _int(text: str | None) -> int | None:
    return int(text) if text is not None and re.fullmatch(r"-?\d{1,18}", text) else None


def number_or_nan(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        return math.nan


def scan_osm(path: Path) -> OsmScan:
    """Read the whole file once: a ConfigError naming the line of broken XML (a file cut short,
    bytes not in its encoding), of a node with no position or one off the Earth (netconvert
    drops a node at lat="nan" without a word, and names only the way of one at lat="95"), or
    of a node id given to two places."""
    scanner = _Scanner(path)
    try:
        with open_maybe_gzip(path) as f:
            scanner.parser.ParseFile(f)
    except expat.ExpatError as exc:
        what = f"not well-formed XML, column {exc.offset + 1}: {expat.ErrorString(exc.code)}"
        raise scanner.fail(exc.lineno, what) from exc
    except (OSError, EOFError, zlib.error) as exc:  # a gzip file cut short or corrupt
        raise ConfigError(f"{path}: cannot be read to its end ({exc})") from exc
    return scanner.finish()
