"""Read a SUMO network with sumolib, naming the line and element of whatever it cannot read.

sumolib's reader raises a bare KeyError, ValueError or IndexError for an attribute that is
missing or not a number, or an id that names nothing ("KeyError: 'length'"): the same reader is
fed here by a SAX parser that knows the line, and each failure becomes a NetFileError naming
the line, the element and its attribute. Also refused here, with their line: what SUMO loads but
the road map cannot take (a lane with no shape of two points, or a length that is not > 0;
lanes of a normal edge out of index order) and a net with no <location> (sumolib needs it).
"""

from __future__ import annotations

import gzip
import math
import re
import xml.sax
import xml.sax.handler
from pathlib import Path
from typing import Any

import sumolib


class NetFileError(ValueError):
    """A network file the road map cannot be read from; the message names the line where it
    can."""


_NOT_A_NUMBER = re.compile(
    r"(?:could not convert string to float|invalid literal for \w+\(\)[^:]*): '(.*)'$"
)


def shown_attr(text: str, limit: int = 60) -> str:
    """An attribute's value as a message quotes it: cut short (a shape holds thousands of
    points)."""
    shown = repr(text)
    return shown if len(shown) <= limit else shown[: limit - 4] + "...'"


def _element(name: str, attrs: Any) -> str:
    element_id = attrs.get("id")
    return f"<{name} id={element_id!r}>" if element_id is not None else f"<{name}>"


def _cause(exc: BaseException, attrs: Any) -> str:
    """What is wrong with the element, in the file's terms (its attribute), from what sumolib
    raised."""
    if isinstance(exc, KeyError) and exc.args:
        key = exc.args[0]
        named_by = [k for k, value in attrs.items() if value == key]
        if named_by:  # a lookup of an id: the element names something not declared before it
            return f"{named_by[0]}={key!r} names no element declared before it"
        return f"it lacks the attribute {key!r}"
    if isinstance(exc, ValueError):
        match = _NOT_A_NUMBER.search(str(exc))
        if match:
            bad = match.group(1)
            for k, value in attrs.items():
                if value == bad or bad in value.replace(",", " ").split():
                    shape = " (x,y points apart by spaces)" if k == "shape" else ""
                    return f"{k}={value!r}: expected a number{shape}"
    if isinstance(exc, IndexError):
        return f"it names a lane its edge does not have ({exc})"
    return f"cannot be read ({type(exc).__name__}: {exc})"


# Coordinates a net may hold (as a replayed log's): farther is no map of the Earth's roads,
# and float arithmetic on the map's geometry loses its centimetres.
MAX_COORDINATE_M = 1e8
# Numbers of the net that sumolib keeps or parses without a check and SUMO takes as they are
# ("nan" included), by element: (attribute, what the number is, its least value or None).
_NUMBERS: dict[str, tuple[tuple[str, str, float | None], ...]] = {
    "junction": (("x", "coordinate", None), ("y", "coordinate", None), ("z", "coordinate", None)),
    "tlLogic": (("offset", "time", None),),
    "phase": (("duration", "duration", 0.0), ("minDur", "duration", 0.0),
              ("maxDur", "duration", 0.0)),
}  # fmt: skip
_SHAPES = {"junction": ("shape", "customShape"), "edge": ("shape",)}


def _integer(text: str | None) -> int | None:
    try:
        return int(text) if text is not None else None
    except ValueError:
        return None


class _LocatedReader(xml.sax.handler.ContentHandler):
    """sumolib's NetReader behind a handler that knows the line of each element."""

    def __init__(self, **options: Any) -> None:
        super().__init__()
        self.reader = sumolib.net.NetReader(**options)
        self.locator: Any = None
        self.lane_lines: dict[str, int] = {}  # lane id -> its line, for later messages
        self.edge: tuple[str, str, int] | None = None  # (id, function, line) of the open edge
        self.edge_lanes = 0
        self.located = False
        self.junctions: set[str] = set()
        # (line, edge id, 'from' or 'to', junction id) of each normal edge's ends: a junction
        # never declared leaves sumolib a node without a shape, and the map a TypeError
        self.edge_ends: list[tuple[int, str, str, str]] = []

    def setDocumentLocator(self, locator: Any) -> None:  # noqa: N802 - SAX's name
        self.locator = locator

    def line(self) -> int:
        return self.locator.getLineNumber() if self.locator is not None else 0

    def _fail(self, name: str, attrs: Any, why: str) -> NetFileError:
        return NetFileError(f"line {self.line()}: {_element(name, attrs)}: {why}")

    def _check_location(self, attrs: Any) -> None:
        """The numbers sumolib keeps as text and the map reads later (its bounds, offset)."""
        # A net shifted in height (netconvert --offset.z) has an offset of x, y and z; the map
        # reads its x and y.
        for key, counts, also in (
            ("netOffset", (2, 3), " (3 with a height)"),
            ("convBoundary", (4,), ""),
        ):
            text = attrs.get(key)
            if text is None:
                continue  # sumolib names the missing attribute
            try:
                numbers = [float(v) for v in text.split(",")]
            except ValueError:
                numbers = []
            if len(numbers) not in counts or not all(math.isfinite(v) for v in numbers):
                raise self._fail(
                    "location", attrs, f"{key}={text!r}: expected {counts[0]} finite numbers "
                    f"apart by commas{also}"
                )  # fmt: skip
        self.located = True

    def _check_numbers(self, name: str, attrs: Any) -> None:
        """The element's numbers finite (coordinates within MAX_COORDINATE_M, durations not
        below 0) and its shapes points of two such numbers."""
        for key, what, least in _NUMBERS.get(name, ()):
            text = attrs.get(key)
            if text is None:
                continue
            try:
                value = float(text)
            except ValueError:
                continue  # sumolib names a number it cannot read
            bound = MAX_COORDINATE_M if what == "coordinate" else math.inf
            if not (math.isfinite(value) and abs(value) <= bound):
                within = f" of at most {bound:g} m in size" if what == "coordinate" else ""
                raise self._fail(name, attrs, f"{key}={text!r}: expected a finite {what}{within}")
            if least is not None and value < least:
                raise self._fail(name, attrs, f"{key}={text!r}: expected a {what} >= {least:g}")
        for key in _SHAPES.get(name, ()):
            text = attrs.get(key)
            if not text:
                continue
            try:
                values = [float(v) for point in text.split() for v in point.split(",")]
            except ValueError:
                continue  # sumolib names a number it cannot read
            if not all(math.isfinite(v) and abs(v) <= MAX_COORDINATE_M for v in values):
                raise self._fail(
                    name, attrs, f"{key}={shown_attr(text)}: expected points of finite "
                    f"coordinates of at most {MAX_COORDINATE_M:g} m in size"
                )  # fmt: skip

    def _check_lane(self, attrs: Any) -> None:
        """What sumolib reads of a lane but does not check, and the map needs."""
        shape = (attrs.get("shape") or "").split()
        if len(shape) < 2:  # the map takes a lane's ends and headings from its shape
            raise self._fail("lane", attrs, f"shape of {len(shape)} point(s), expected 2 or more")
        length = attrs.get("length")
        try:
            length_m = float(length) if length is not None else math.nan
        except ValueError:
            length_m = math.nan
        if length is not None and not (math.isfinite(length_m) and length_m > 0):
            # SUMO loads it, and places cars along a lane by it
            raise self._fail("lane", attrs, f"length={length!r}: expected a length > 0 m")
        if self.edge is not None and self.edge[1] == "":
            index = attrs.get("index")
            if (
                _integer(index) != self.edge_lanes
            ):  # validation counts lanes by place, SUMO by index
                raise self._fail(
                    "lane", attrs, f"index={index!r}: expected {self.edge_lanes} (lanes of an "
                    "edge are listed by index from 0)"
                )  # fmt: skip
        self.edge_lanes += 1
        self.lane_lines[attrs.get("id")] = self.line()

    def startElement(self, name: str, attrs: Any) -> None:  # noqa: N802 - SAX's name
        try:
            self._check_numbers(name, attrs)
            if name == "location":
                self._check_location(attrs)
            elif name == "edge":
                self.edge = (attrs.get("id"), attrs.get("function", ""), self.line())
                self.edge_lanes = 0
                if self.edge[1] == "":
                    for end in ("from", "to"):
                        if attrs.get(end) is not None:
                            self.edge_ends.append((self.line(), attrs["id"], end, attrs[end]))
            elif name == "lane":
                self._check_lane(attrs)
            elif name == "junction":
                self.junctions.add(attrs.get("id"))
            elif name == "connection" and attrs.get("via") is not None:
                via = attrs.get("via")
                if via not in self.lane_lines:  # sumolib looks it up only when asked, by edge
                    raise self._fail(name, attrs, f"via={via!r} names no lane declared before it")
            self.reader.startElement(name, attrs)
        except NetFileError:
            raise
        except (KeyError, ValueError, IndexError, TypeError, AttributeError) as exc:
            raise self._fail(name, attrs, _cause(exc, attrs)) from exc

    def endElement(self, name: str) -> None:  # noqa: N802 - SAX's name
        if name == "edge" and self.edge is not None:
            edge_id, function, line = self.edge
            self.edge = None
            if function == "" and self.edge_lanes == 0:  # its connections would name lanes
                raise NetFileError(f"line {line}: <edge id={edge_id!r}>: no <lane> in it")
        try:
            self.reader.endElement(name)
        except (KeyError, ValueError, IndexError, TypeError, AttributeError) as exc:
            raise NetFileError(f"line {self.line()}: </{name}>: {_cause(exc, {})}") from exc


def _is_gzip(path: Path) -> bool:
    with open(path, "rb") as f:
        return f.read(2) == b"\x1f\x8b"


def read_net(path: Path, **options: Any) -> tuple[sumolib.net.Net, dict[str, int]]:
    """The sumolib network of `path` (.net.xml or .net.xml.gz; `options` those of
    sumolib.net.readNet) and the line of each lane; NetFileError naming the line otherwise."""
    handler = _LocatedReader(**options)
    opener = gzip.open if _is_gzip(path) else open
    try:
        with opener(path, "rb") as f:
            xml.sax.parse(f, handler)
    except xml.sax.SAXParseException as exc:
        raise NetFileError(f"line {exc.getLineNumber()}: not XML ({exc.getMessage()})") from exc
    except (OSError, EOFError) as exc:  # a gzip file cut short, or garbage after its end
        kind = "a whole gzip file" if opener is gzip.open else "readable"
        raise NetFileError(f"not {kind} ({exc})") from exc
    if not handler.located:
        raise NetFileError(
            "line 1: no <location> element (SUMO writes one with netOffset and convBoundary)"
        )
    for line, edge_id, end, junction in handler.edge_ends:
        if junction not in handler.junctions:
            raise NetFileError(
                f"line {line}: <edge id={edge_id!r}>: {end}={junction!r} names no <junction> "
                "of the net"
            )
    net = handler.reader.getNet()
    net.initRoutingCache(1000)  # as sumolib.net.readNet does
    return net, handler.lane_lines


def net_failure(exc: BaseException) -> str:
    """What a failure to read a net says: a NetFileError its line and element; anything else
    (sumolib raises many kinds) its type too."""
    return str(exc) if isinstance(exc, NetFileError) else f"{type(exc).__name__}: {exc}"
