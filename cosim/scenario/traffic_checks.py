"""The checks of a scenario's traffic against SUMO before anything runs: route files (their
XML, the ids they take, routes that connect), what SUMO itself says when it loads the net with
them, and whether randomTrips can draw trips on the net. Each SUMO load and randomTrips probe is
run once per set of files and their states (cosim.scenario.validate calls them per variation).
"""

from __future__ import annotations

import dataclasses
import gzip
import math
import os
import re
import signal
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path
from typing import IO

from cosim.scenario.config import RandomTrafficConfig
from cosim.scenario.placement import actor_id_of
from cosim.scenario.tomlschema import ConfigError, file_problem, shown_path
from cosim.scenario.variations import Variation
from cosim.sumo.replay import size_problem
from cosim.world.roadmap import RoadMap
from cosim.world.state import (
    EGO_ID,
    EGO_ROUTE_ID,
    EGO_TYPE_ID,
    actor_route_id,
    actor_type_id,
)

ROUTE_ROOTS = ("routes", "additional")  # what SUMO reads from --route-files
# Elements of a route file that put a vehicle or person into SUMO under their `id`; a flow's
# members are `ID.N`.
TRAFFIC_ELEMENTS = ("vehicle", "trip", "person", "container")
FLOW_ELEMENTS = ("flow", "personFlow", "containerFlow")
BACKGROUND_ID = re.compile(r"bg\d+")  # randomTrips' ids (cosim.sumo.demand: --prefix bg)
SUMO_CHECK_TIMEOUT_S = 300.0


def file_state(path: Path) -> tuple[int, int] | None:
    """(mtime, size) of a file, the key of the checks' caches; None when it cannot be read."""
    try:
        st = path.stat()
    except (OSError, ValueError):  # ValueError: a NUL in the name
        return None
    return st.st_mtime_ns, st.st_size


def _open_xml(path: Path) -> IO[bytes]:
    """An XML file for reading, gunzipped when its name ends in .gz (as SUMO reads it)."""
    return gzip.open(path) if path.name.endswith(".gz") else path.open("rb")


def sumo_xml_problem(path: Path, roots: tuple[str, ...], expected: str) -> str | None:
    """Why SUMO could not take `path` as one of its input files (`expected`, e.g. "a SUMO
    network"; its root element one of `roots`), or None: checked before SUMO parses it."""
    problem = file_problem(path)
    if problem:
        return problem
    if "," in str(path):
        return (
            f"{shown_path(path)}: SUMO reads its file options as comma-separated lists: rename it"
        )
    try:
        with _open_xml(path) as f:
            _, root = next(ET.iterparse(f, events=("start",)))
    except (ET.ParseError, StopIteration, OSError, EOFError, UnicodeDecodeError) as exc:
        return f"{shown_path(path)} is not XML ({exc or 'no element found'})"
    if root.tag not in roots:
        return (
            f"{shown_path(path)}: expected {expected} (<{roots[0]}> root element), "
            f"found <{root.tag}>"
        )
    return None


def route_file_problem(path: Path) -> str | None:
    """Why SUMO could not read `path` as a route file, or None."""
    return sumo_xml_problem(path, ROUTE_ROOTS, "a SUMO route file")


def _route_elements(path: Path) -> Iterator[tuple[str, ET.Element, int]]:
    """Every element of a route file as ("start" or "end", element, line): at its end an
    element holds its children (a vehicle its own <route>); ValueError when the file is not
    XML."""
    try:
        with _open_xml(path) as f:
            parser = ET.XMLPullParser(events=("start", "end"))
            line = 1
            for chunk in iter(lambda: f.readline(), b""):
                parser.feed(chunk)
                for event, el in parser.read_events():
                    yield event, el, line
                line += 1
            parser.close()
    except (ET.ParseError, OSError, EOFError) as exc:
        raise ValueError(f"{shown_path(path)} is not XML ({exc})") from exc


# What one scenario's route files may put into SUMO before its run ends: SUMO holds every
# departure it has loaded (a flow of number="100000000" over 10 s is 10^8 vehicles at once, GBs
# and minutes before the first step, and as many again in the check below).
MAX_DEPARTURES = 100_000
FLOW_DEFAULT_SPAN_S = 86400.0  # SUMO's flow end when none is given: its begin plus a day


def _flow_departures(el: ET.Element, run_end_s: float) -> float:
    """How many members of a flow depart before `run_end_s` (an upper bound; 0 where its
    attributes are no plain numbers: SUMO names those itself)."""
    begin = _number(el.get("begin")) or 0.0
    end = _number(el.get("end"))
    span_end = min(end if end is not None else begin + FLOW_DEFAULT_SPAN_S, run_end_s)
    if begin > run_end_s:
        return 0.0
    number = _number(el.get("number"))
    rates = []  # members per second
    period_text = (el.get("period") or "").strip()
    if period_text.startswith("exp(") and period_text.endswith(")"):  # a Poisson rate
        rates.append(_number(period_text[4:-1]) or 0.0)
    elif _number(period_text):
        rates.append(1.0 / float(period_text))
    per_hour = _number(el.get("vehsPerHour") or el.get("personsPerHour"))
    if per_hour:
        rates.append(per_hour / 3600.0)
    if rates:
        count = max(rates) * max(span_end - begin, 0.0) + 1.0
        return min(count, number) if number is not None else count
    if number is not None:  # spread evenly over [begin, end]: the share before the run ends
        if end is None or end <= begin:
            return number
        return number * min(max((span_end - begin) / (end - begin), 0.0), 1.0)
    return 0.0


def _departures(path: Path, run_end_s: float) -> Iterator[tuple[str, ET.Element, float, float]]:
    """(where, element, departures before run_end_s, its first departure s) of each vehicle,
    person, trip and flow of a route file, and (where, element, 0, inf) of each <include>.
    Raises ValueError for a file that is no XML."""
    for event, el, line in _route_elements(path):
        if event != "start":
            continue
        where = f"{shown_path(path)}:{line}"
        if el.tag == "include":
            yield where, el, 0.0, math.inf
        elif el.tag in FLOW_ELEMENTS:
            yield where, el, _flow_departures(el, run_end_s), _number(el.get("begin")) or 0.0
        elif el.tag in TRAFFIC_ELEMENTS:
            depart = _number(el.get("depart"))  # None: "triggered" and the like, any time
            before_end = depart is None or depart <= run_end_s
            yield where, el, float(before_end), depart if depart is not None else 0.0


def route_file_load_problem(path: Path, run_end_s: float) -> str | None:
    """What would stop SUMO itself as it loads a route file, before it is asked to: an
    <include> (SUMO follows it without limit, an include of itself crashes it; the harness
    checks only the files route_files lists), or more departures before the run ends than
    MAX_DEPARTURES. A file that is no XML is left to SUMO's own message."""
    total = 0.0
    try:
        for where, el, count, _ in _departures(path, run_end_s):
            if el.tag == "include":
                return (
                    f"{where}: <include href={el.get('href', '')!r}>: included files are not "
                    "supported (the harness checks only the files it is given): list the file "
                    "in traffic.route_files instead"
                )
            total += count
            if total > MAX_DEPARTURES:
                what = f"<{el.tag}> {el.get('id')!r}" + (
                    f" ({count:.3g} members)" if el.tag in FLOW_ELEMENTS else ""
                )
                return (
                    f"{where}: {what}: more than {MAX_DEPARTURES} departures before the run "
                    f"ends at {run_end_s:g} s (SUMO would hold every one of them in memory): "
                    "expected fewer vehicles (a lower number, a longer period)"
                )
    except ValueError:
        return None  # not XML: SUMO says where
    return None


def route_file_timing_problem(path: Path, run_end_s: float) -> str | None:
    """Traffic none of which departs before the run ends (times of another clock, a warm-up
    forgotten): the run would meet none of it, unsaid. A file of vTypes and routes only holds
    no traffic and is fine. Asked after the file's contents were checked."""
    try:
        rows = [(count, first_s) for _, el, count, first_s in _departures(path, run_end_s)]
    except ValueError:
        return None  # not XML: SUMO has said where
    if not rows or sum(count for count, _ in rows) > 0.0:
        return None
    return (
        f"{shown_path(path)}: none of its {len(rows)} vehicles, persons or flows departs "
        f"before the run ends at {run_end_s:g} s (warmup_s + duration_s; the first at "
        f"{min(first for _, first in rows):g} s): the run would meet none of them; expected "
        "departures within it"
    )


# SUMO's own vType, what a vehicle without `type` gets: a passenger car of 200 km/h at most.
DEFAULT_VTYPE = "DEFAULT_VEHTYPE"
PASSENGER_MAX_SPEED_MPS = 200.0 / 3.6
# The maxSpeed a vType of each vClass gets when it declares none (SUMO 1.28, the pinned version:
# read back from libsumo; tests/test_bad_inputs_corpus.py checks the table against it). A class
# not listed here is not checked.
VCLASS_MAX_SPEED_MPS = {
    **dict.fromkeys(
        [
            "passenger",
            "private",
            "taxi",
            "delivery",
            "motorcycle",
            "evehicle",
            "army",
            "authority",
            "emergency",
            "vip",
            "hov",
            "custom1",
            "custom2",
            "cable_car",
            "aircraft",
            "drone",
            "container",
        ],
        PASSENGER_MAX_SPEED_MPS,
    ),
    **dict.fromkeys(("bus", "coach", "rail_urban", "subway"), 100.0 / 3.6),
    **dict.fromkeys(("truck", "trailer"), 130.0 / 3.6),
    "moped": 60.0 / 3.6,
    "bicycle": 50.0 / 3.6,
    "pedestrian": 37.58 / 3.6,
    "tram": 80.0 / 3.6,
    "rail_electric": 220.0 / 3.6,
    "rail_fast": 330.0 / 3.6,
    "rail": 160.0 / 3.6,
    "ship": 4.123711340206186,
    "wheelchair": 30.0 / 3.6,
    "scooter": 25.0 / 3.6,
}


def _number(text: str | None) -> float | None:
    """An attribute that is a plain number (departSpeed="12.5"), None for a keyword ("max")."""
    try:
        return float(text) if text is not None else None
    except ValueError:
        return None


def _departure_problem(
    el: ET.Element,
    roadmap: RoadMap,
    vtypes: dict[str, tuple[float | None, bool]],
    route_edges: dict[str, list[str]],
) -> str | None:
    """What SUMO checks of a vehicle, trip or flow only when it departs, and stops the run on
    (at 0 s SUMO says it when it loads; later, mid-run): a numeric departSpeed above its vType's
    maxSpeed, a numeric departLane that is no car lane of the edge it departs from.
    `vtypes`: the file's vTypes, (maxSpeed, declared or its vClass's default, or None where
    that is not known here; whether it is a passenger car); a vType of another file is not
    checked."""
    ident = el.get("id")
    type_id = el.get("type") or DEFAULT_VTYPE
    top, passenger = vtypes.get(type_id, (None, False))
    speed = _number(el.get("departSpeed"))
    if speed is not None and top is not None and speed > top + 1e-6:
        return (
            f"<{el.tag}> {ident!r}: departSpeed {speed:g} m/s is above the maxSpeed of its "
            f"vType {type_id!r} ({top:.2f} m/s): SUMO would stop the run when it departs"
        )
    lane_text = el.get("departLane")
    if lane_text is None or not lane_text.strip().isdigit() or el.get("departEdge") is not None:
        return None  # a keyword (best, free, ...): SUMO picks a lane that fits
    inline = el.find("route")
    if inline is not None:
        edges = (inline.get("edges") or "").split()
    elif el.get("route") is not None:
        edges = route_edges.get(el.get("route") or "", [])
    else:
        edges = [el.get("from") or ""]
    edge = edges[0] if edges else ""
    if edge not in roadmap.edge_lanes:
        return None  # no such edge, or a route of another file: SUMO names those itself
    lanes, index = roadmap.edge_lanes[edge], int(lane_text)
    if index >= len(lanes):
        return (
            f"<{el.tag}> {ident!r}: departLane {index}: edge {edge!r} has lanes "
            f"0..{len(lanes) - 1}: SUMO would stop the run when it departs"
        )
    if passenger and not roadmap.lanes[lanes[index]].allows_vehicles:
        return (
            f"<{el.tag}> {ident!r}: departLane {index} of edge {edge!r} is not for cars "
            "(a sidewalk?): SUMO would stop the run when it departs"
        )
    return None


# Attributes that hold names, not numbers: an edge may be called "inf"; every other attribute
# a route file gives as a number SUMO reads as one, and takes "nan" and "inf" for some of them
# (a vType's minGap or decel, a departPos) without a word: positions and boxes of nothing real.
NAME_ATTRIBUTES = frozenset(
    [
        "id",
        "type",
        "route",
        "edges",
        "from",
        "to",
        "via",
        "fromJunction",
        "toJunction",
        "fromTaz",
        "toTaz",
        "color",
        "line",
        "lines",
        "lane",
        "edge",
        "busStop",
        "containerStop",
        "parkingArea",
        "chargingStation",
        "trainStop",
        "vClass",
        "name",
        "key",
        "value",
        "href",
        "group",
        "modes",
        "vTypes",
        "emissionClass",
        "guiShape",
        "imgFile",
        "carFollowModel",
        "laneChangeModel",
        "permitted",
    ]
)


def _attribute_problem(el: ET.Element) -> str | None:
    """A numeric attribute that is not a finite number, or a vType of no real size."""
    for key, text in el.attrib.items():
        value = _number(text)
        if key not in NAME_ATTRIBUTES and value is not None and not math.isfinite(value):
            ident = f" {el.get('id')!r}" if el.get("id") is not None else ""
            return f"<{el.tag}>{ident}: {key}={text!r}: expected a finite number"
    if el.tag == "vType":
        length, width = _number(el.get("length")), _number(el.get("width"))
        problem = size_problem(length or 5.0, width or 1.8)  # SUMO's passenger car's size
        if problem:  # zero and below SUMO refuses itself; above, boxes of nothing real
            return f"<vType> {el.get('id')!r}: {problem}"
    return None


def _reachable(roadmap: RoadMap, edge: str, cache: dict[str, set[str]]) -> set[str]:
    """The edges a vehicle of some class can reach from `edge` (itself included)."""
    if edge not in cache:
        seen, todo = {edge}, [roadmap.net.getEdge(edge)]
        while todo:
            for nxt in todo.pop().getOutgoing():
                if nxt.getID() not in seen:
                    seen.add(nxt.getID())
                    todo.append(nxt)
        cache[edge] = seen
    return cache[edge]


def _trip_problem(el: ET.Element, roadmap: RoadMap, cache: dict[str, set[str]]) -> str | None:
    """A trip or flow routed from `from` over `via` to `to` with no path between two of them:
    SUMO finds no route when it departs and stops the run (at 0 s it says so when it loads)."""
    if el.tag not in ("trip", "flow") or el.find("route") is not None or el.get("route"):
        return None
    if el.get("from") is None or el.get("to") is None:
        return None
    stops = [el.get("from") or "", *(el.get("via") or "").split(), el.get("to") or ""]
    for a, b in zip(stops, stops[1:], strict=False):
        if not (roadmap.net.hasEdge(a) and roadmap.net.hasEdge(b)):
            continue  # unknown edges: SUMO names them when it loads the file
        if b not in _reachable(roadmap, a, cache):
            return (
                f"<{el.tag}> {el.get('id')!r}: no route leads from edge {a!r} to edge {b!r} "
                "on this net: SUMO would stop the run when it departs"
            )
    return None


def route_file_content_problem(
    path: Path, roadmap: RoadMap, taken: dict[tuple[str, str], str], background: bool
) -> str | None:
    """What SUMO would stop on mid-run: an id the harness adds itself (`taken`: (kind, id) ->
    who holds it, kind 'vehicle', 'vType' or 'route'; with `background`, randomTrips' bgN),
    or a route whose consecutive edges do not connect for any vehicle class (SUMO checks the
    routes departing at 0 when it starts, the others when they depart)."""
    owner = ""  # the vehicle or flow an anonymous route belongs to
    # this file's vTypes and named routes' edges, for the departures; a vType without a
    # vClass is a passenger car
    vtypes = {DEFAULT_VTYPE: (PASSENGER_MAX_SPEED_MPS, True)}
    route_edges: dict[str, list[str]] = {}
    starts: dict[int, int] = {}  # an element's first line, by id(element)
    reach: dict[str, set[str]] = {}  # the edges reachable from an edge, asked once each
    for event, el, line in _route_elements(path):
        if event == "end":
            if el.tag in TRAFFIC_ELEMENTS or el.tag in FLOW_ELEMENTS:
                problem = _departure_problem(el, roadmap, vtypes, route_edges) or _trip_problem(
                    el, roadmap, reach
                )
                if problem:
                    return f"{shown_path(path)}:{starts.get(id(el), line)}: {problem}"
            continue
        starts[id(el)] = line
        where = f"{shown_path(path)}:{line}"
        problem = _attribute_problem(el)
        if problem:
            return f"{where}: {problem}"
        ident = el.get("id")
        if el.tag == "vType" and ident is not None:
            vclass = el.get("vClass", "passenger")
            declared = _number(el.get("maxSpeed"))
            default = VCLASS_MAX_SPEED_MPS.get(vclass)
            vtypes[ident] = (declared if declared is not None else default, vclass == "passenger")
        if el.tag == "route" and ident is not None:
            route_edges[ident] = (el.get("edges") or "").split()
        kind = "vehicle" if el.tag in TRAFFIC_ELEMENTS or el.tag in FLOW_ELEMENTS else el.tag
        if kind == "vehicle":
            owner = f" of <{el.tag}> {ident!r}"
        if ident is not None and kind in ("vehicle", "vType", "route"):
            for (other_kind, other), holder in taken.items():
                member = el.tag in FLOW_ELEMENTS and re.fullmatch(
                    rf"{re.escape(ident)}\.\d+", other
                )
                if other_kind == kind and (other == ident or member):
                    return f"{where}: <{el.tag}> id {ident!r} is also {holder}: rename one"
            if background and el.tag in TRAFFIC_ELEMENTS and BACKGROUND_ID.fullmatch(ident):
                return (
                    f"{where}: <{el.tag}> id {ident!r} is one of the random background traffic's "
                    "(bg0, bg1, ...): rename it"
                )
        edges = (el.get("edges") or "").split() if el.tag == "route" else []
        for a, b in zip(edges, edges[1:], strict=False):
            if not (roadmap.net.hasEdge(a) and roadmap.net.hasEdge(b)):
                continue  # unknown edges: SUMO names them when it loads the file
            if roadmap.net.getEdge(b) not in roadmap.net.getEdge(a).getOutgoing():
                name = f"route {ident!r}" if ident else f"the route{owner}"
                return (
                    f"{where}: {name} goes from edge {a!r} to edge {b!r}, which do not "
                    "connect: SUMO would stop the run when a vehicle takes it"
                )
    return None


def taken_ids(variation: Variation, where: str) -> dict[tuple[str, str], str]:
    """The ids the harness gives the ego and the scripted actors in SUMO, checked to differ:
    (kind, id) -> who holds it."""
    taken = {
        ("vehicle", EGO_ID): "the ego's",
        ("vType", EGO_TYPE_ID): "the ego's vType",
        ("route", EGO_ROUTE_ID): "the ego's route",
    }
    background = variation.scenario.traffic.random is not None
    for i, actor in enumerate(variation.scenario.actor):
        actor_id = actor_id_of(actor, i)
        holder = taken.get(("vehicle", actor_id))
        if holder is not None:
            raise ConfigError(
                f"{where}: actor[{i}].id: {actor_id!r} is also {holder} id: give it another id"
            )
        if background and BACKGROUND_ID.fullmatch(actor_id):
            raise ConfigError(
                f"{where}: actor[{i}].id: {actor_id!r} is one of the random background "
                "traffic's ids (bg0, bg1, ...): give it another id"
            )
        taken[("vehicle", actor_id)] = f"actor[{i}]'s"
        if actor.kind in ("parked", "slow_vehicle"):  # cosim.sumo.session.scripted
            taken[("vType", actor_type_id(actor_id))] = f"actor[{i}]'s vType"
            taken[("route", actor_route_id(actor_id))] = f"actor[{i}]'s route"
    return taken


# (net, route files and their states) -> SUMO's complaint or None: each pair is loaded once
_sumo_loads: dict[tuple, str | None] = {}


def sumo_load_problem(net: Path, route_files: list[Path]) -> str | None:
    """What SUMO itself says when it loads the net and every route of the route files (all at
    once: --route-steps 0; no step is run), or None. The harness starts SUMO on the same files,
    so a file it refuses is refused here, before anything runs or is written."""
    files = (net, *route_files)
    key = tuple((str(f), file_state(f)) for f in files)
    if key in _sumo_loads:
        return _sumo_loads[key]
    from cosim.sumo.home import sumo_binary, sumo_home

    cmd = [str(sumo_binary("sumo")), "--net-file", str(net)]
    if route_files:
        cmd += ["--route-files", ",".join(str(f) for f in route_files), "--route-steps", "0"]
    cmd += ["--begin", "0", "--end", "0", "--no-step-log", "true", "--no-warnings", "true"]
    cmd += ["--duration-log.disable", "true"]
    env = {**os.environ, "SUMO_HOME": str(sumo_home())}
    try:
        done = subprocess.run(
            cmd, capture_output=True, text=True, env=env, timeout=SUMO_CHECK_TIMEOUT_S
        )
    except (OSError, subprocess.TimeoutExpired):
        return None  # no verdict: the run itself will say
    problem = None
    if done.returncode != 0:
        lines = (done.stderr + done.stdout).splitlines()
        first = next((i for i, ln in enumerate(lines) if ln.startswith("Error:")), None)
        if first is None and done.returncode < 0:  # a signal: SUMO crashed on the files
            said = f"SUMO crashed ({_signal_name(-done.returncode)}) loading them"
        elif first is None:
            said = f"exit status {done.returncode}"
        else:  # an error goes on over indented lines until the next message
            rest = []
            for ln in lines[first + 1 :]:
                if not ln.startswith(" "):
                    break
                rest.append(ln.strip())
            said = " ".join([lines[first].removeprefix("Error:").strip(), *rest])
        problem = f"SUMO refuses the files: {said[:500]}"
    _sumo_loads[key] = problem
    return problem


def _signal_name(number: int) -> str:
    try:
        return signal.Signals(number).name
    except ValueError:
        return f"signal {number}"


# (net and its state, the settings that decide whether trips can be drawn) -> problem or None
_random_checked: dict[tuple, str | None] = {}
RANDOM_PROBE_TRIPS = 5  # drawn, not routed: whether randomTrips finds sources and sinks at all


def random_traffic_problem(net: Path, config: RandomTrafficConfig) -> str | None:
    """Why randomTrips cannot draw trips on this net with these settings (a net of fringe
    edges only, ...), or None. A few trips are drawn, not routed; once per net and settings."""
    key = (str(net), file_state(net), config.fringe_factor, config.min_distance_m)
    if key not in _random_checked:
        from cosim.sumo.demand import DemandError, random_trips

        window = dataclasses.replace(
            config, begin_s=0.0, end_s=RANDOM_PROBE_TRIPS * config.period_s
        )
        with tempfile.TemporaryDirectory(prefix="cosim_check_") as tmp:
            try:
                random_trips(net, window, Path(tmp), validate=False)
                _random_checked[key] = None
            except (DemandError, OSError) as exc:
                _random_checked[key] = str(exc)
    return _random_checked[key]
