"""Static road map read once from a SUMO network with sumolib.

Lanes (with junction-internal lanes), junction shapes and types, junction links with their stop
lines, crosswalks, the drivable area and a spatial index. Coordinates are SUMO net metres.
Arc lengths (s) along lanes are geometric, measured on the centreline shape.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import shapely
import sumolib
from shapely.geometry import LineString, Point, Polygon
from shapely.geometry.base import BaseGeometry

from cosim.world.geometry import (
    arc_length_m,
    blend_lanes,
    buffer_polyline,
    dedupe_polyline,
    drivable_path,
    fill_small_holes,
    heading_at_s,
    point_at_s,
    project_to_polyline,
    wrap_angle,
)
from cosim.world.netfile import NetFileError, read_net

VEHICLE_CLASS = "passenger"
# The longest lane shape read: the map samples lanes every few centimetres, and no road of a
# driving test is longer (an edge of 100 km and more is a broken or hostile net).
MAX_LANE_M = 100_000.0
# Lane pieces of the drivable area overlap by this much so that adjacent lanes union without
# floating-point slivers between them (a box straddling two lanes must count as inside).
_DRIVABLE_PAD_M = 0.02
# Holes smaller than this in the union are slivers where lane ends meet junction outlines.
_SLIVER_M2 = 1.0
# The ego's route is its lanes smoothed by a Gaussian of this sigma (lane shapes of real
# networks have corners no car can turn); the drivable area holds the same smoothed lanes and
# junction passages, so a car on its route is on the road (SUMO's own cars jump at corners).
PATH_SMOOTHING_M = 1.5
# ... and where that leaves a radius under PATH_MIN_RADIUS_M (a car turns no tighter than ~4 m),
# with these sigmas in turn (a lone 90 degree corner becomes a 3.1 m radius with 3.5 m and a
# 4.5 m one with 5 m: more than the 3.95 m a car turns at full lock).
PATH_TIGHT_SMOOTHING_M = (3.5, 5.0)
PATH_MIN_RADIUS_M = 5.0
# How much of the lanes before and after a junction passage is smoothed with it.
_PASSAGE_MARGIN_M = 3.0 * max(PATH_TIGHT_SMOOTHING_M) + 1.0
# Junctions a passage reaches through before and after its own (short edges between them), and
# the most ways in (and out) kept per link: bounds the work on clusters of tiny OSM edges.
_PASSAGE_DEPTH = 4
_PASSAGE_WAYS = 12


@dataclass(frozen=True, eq=False)
class Lane:
    """One lane. centerline_m: (P, 2); s_m: (P,) geometric arc length along it."""

    id: str
    edge_id: str
    index: int  # 0 = rightmost
    centerline_m: np.ndarray
    s_m: np.ndarray
    width_m: float
    speed_limit_mps: float
    length_m: float  # SUMO's lane length (lanePos units), may differ from s_m[-1]
    is_internal: bool
    allows_vehicles: bool  # passenger cars may use it (False for sidewalks, bike lanes)
    polygon: Polygon


@dataclass(frozen=True, eq=False)
class Link:
    """A junction connection between two normal lanes.

    stop_line_m: (2, 2) right end then left end (relative to travel) of the line across the
    from-lane at its end; stop_xy_m: (2,) its centre. via_lane_ids: the whole chain of internal
    lanes from from_lane to to_lane (a left turn may wait at an internal junction midway).
    """

    from_lane: str
    to_lane: str
    via_lane: str
    via_lane_ids: tuple[str, ...]
    tls_id: str
    link_index: int
    direction: str
    state: str
    junction_id: str
    stop_line_m: np.ndarray
    stop_xy_m: np.ndarray
    stop_heading_rad: float
    is_stop_sign: bool
    allows_vehicles: bool


@dataclass(frozen=True, eq=False)
class Crosswalk:
    """A pedestrian crossing; tls_id/link_index give its signal ('' / -1 if unsignalled)."""

    id: str
    junction_id: str
    polygon: Polygon
    centerline_m: np.ndarray  # (P, 2)
    width_m: float
    tls_id: str
    link_index: int


@dataclass(frozen=True, eq=False, repr=False)
class RoadMap:
    """Everything static about one network. Build with RoadMap.load; treat as read-only.

    drivable: prepared union of vehicle lanes and the junctions they meet (sidewalk corners cut
    out), padded by 2 cm so neighbouring lanes join. net: the sumolib network it came from.
    """

    path: Path
    net: sumolib.net.Net
    lanes: dict[str, Lane]
    edge_lanes: dict[str, tuple[str, ...]]  # normal edge -> its lane ids by index
    junction_polygons: dict[str, BaseGeometry]  # Polygon (Multi- if the outline self-crosses)
    junction_type: dict[str, str]
    links: list[Link]
    crosswalks: list[Crosswalk]
    stop_sign_junctions: set[str]
    drivable: BaseGeometry  # prepared
    bounds_m: tuple[float, float, float, float]
    location_offset: tuple[float, float]
    _drivable_tree: shapely.STRtree
    _lane_tree: shapely.STRtree
    _lane_tree_ids: np.ndarray
    _links_from: dict[str, list[Link]] = field(default_factory=dict)
    _links_to: dict[str, list[Link]] = field(default_factory=dict)
    _link_pair: dict[tuple[str, str], Link] = field(default_factory=dict)

    @staticmethod
    def load(path: str | Path) -> RoadMap:
        """Read a .net.xml or .net.xml.gz; cached per (resolved path, mtime)."""
        p = Path(path).resolve()
        if not p.is_file():
            raise FileNotFoundError(f"road network not found: {p}")
        key = (str(p), p.stat().st_mtime_ns)
        if key not in _CACHE:
            _CACHE[key] = _build(p)
        return _CACHE[key]

    def __repr__(self) -> str:
        return f"RoadMap({str(self.path)!r}, {len(self.lanes)} lanes, {len(self.links)} links)"

    # ------------------------------------------------------------ links

    def with_links(self, links: list[Link], junction_type: dict[str, str] | None = None) -> RoadMap:
        """This map with other links over the same lanes (its stop-sign junctions and link
        lookups follow them), and other junction types where given."""
        rm = replace(
            self,
            links=links,
            junction_type=self.junction_type if junction_type is None else junction_type,
            stop_sign_junctions={lk.junction_id for lk in links if lk.is_stop_sign},
            _links_from={},
            _links_to={},
            _link_pair={},
        )
        rm._index_links()
        return rm

    def _index_links(self) -> None:
        for lk in self.links:
            self._links_from.setdefault(lk.from_lane, []).append(lk)
            self._links_to.setdefault(lk.to_lane, []).append(lk)
            self._link_pair[(lk.from_lane, lk.to_lane)] = lk

    def link_between(self, from_lane: str, to_lane: str) -> Link | None:
        return self._link_pair.get((from_lane, to_lane))

    def links_from_lane(self, lane_id: str) -> list[Link]:
        return list(self._links_from.get(lane_id, ()))

    def links_to_lane(self, lane_id: str) -> list[Link]:
        return list(self._links_to.get(lane_id, ()))

    # ------------------------------------------------------------ drivable area

    def is_drivable_xy(self, xy_m: np.ndarray) -> np.ndarray:
        """(N, 2) points -> (N,) bool inside the drivable area."""
        xy = np.asarray(xy_m, dtype=float).reshape(-1, 2)
        return shapely.contains_xy(self.drivable, xy[:, 0], xy[:, 1])

    def distance_outside_drivable_m(self, polygon: Polygon | np.ndarray) -> float:
        """Max distance of the polygon's corners (or a (K, 2) corner array) from the drivable area;
        0 when every corner is on it."""
        pts = np.asarray(polygon.exterior.coords if isinstance(polygon, Polygon) else polygon)
        pts = np.asarray(pts, dtype=float).reshape(-1, 2)
        if shapely.contains_xy(self.drivable, pts[:, 0], pts[:, 1]).all():
            return 0.0  # the common case, ~20x cheaper than the distance query
        (idx_in, _), dist = self._drivable_tree.query_nearest(
            shapely.points(pts), return_distance=True, all_matches=False
        )
        per_pt = np.full(len(pts), np.inf)
        np.minimum.at(per_pt, idx_in, dist)
        return float(per_pt.max())

    def fraction_outside(self, polygon: Polygon) -> float:
        """Share of the polygon's area off the drivable area, in [0, 1]."""
        if polygon.area <= 0.0:
            return 0.0
        near = self._drivable_tree.geometries.take(self._drivable_tree.query(polygon))
        inside = polygon.intersection(shapely.union_all(near)).area if len(near) else 0.0
        return float(np.clip(1.0 - inside / polygon.area, 0.0, 1.0))

    # ------------------------------------------------------------ spatial queries

    def lanes_near(
        self, xy_m: np.ndarray, radius_m: float, *, vehicles_only: bool = True
    ) -> list[str]:
        """Ids of lanes whose polygon lies within radius_m of the point."""
        hits = self._lane_tree.query(Point(xy_m), predicate="dwithin", distance=radius_m)
        ids = [str(i) for i in self._lane_tree_ids[np.sort(hits)]]
        return [i for i in ids if self.lanes[i].allows_vehicles] if vehicles_only else ids

    def nearest_vehicle_lane(
        self, xy_m: np.ndarray, heading_rad: float | None = None
    ) -> tuple[str, float, float]:
        """(lane_id, s_m, lateral_m) of the closest vehicle lane; with a heading, a lane within
        60 degrees of it (up to 20 m away) wins over closer ones pointing elsewhere (the oncoming
        lane, a crossing road)."""
        best: tuple[float, str, float, float] | None = None
        for radius in (5.0, 20.0, 100.0, np.inf):
            for lane_id in self.lanes_near(xy_m, radius) if radius < np.inf else self.lanes:
                lane = self.lanes[lane_id]
                if not lane.allows_vehicles or len(lane.centerline_m) < 2:
                    continue
                s, lat, seg = project_to_polyline(lane.centerline_m, lane.s_m, xy_m)
                score = abs(lat)
                if heading_rad is not None:
                    d = lane.centerline_m[seg + 1] - lane.centerline_m[seg]
                    h = float(np.arctan2(d[1], d[0]))
                    score += 0.0 if abs(wrap_angle(h - heading_rad)) < np.pi / 3.0 else 1e6
                if best is None or score < best[0]:
                    best = (score, lane_id, s, lat)
            # Look up to 20 m away for a lane that agrees with the heading, then take any.
            if best is not None and (best[0] < 1e6 or radius >= 20.0):
                break
        if best is None:
            raise ValueError("road map has no vehicle lanes")
        return best[1], best[2], best[3]

    # ------------------------------------------------------------ routing

    def shortest_edge_path(self, from_edge: str, to_edge: str) -> list[str]:
        """Shortest path of normal edges for a passenger car; [] if there is none."""
        path, _ = self.net.getShortestPath(
            self.net.getEdge(from_edge), self.net.getEdge(to_edge), vClass=VEHICLE_CLASS
        )
        return [e.getID() for e in path] if path else []


_CACHE: dict[tuple[str, int], RoadMap] = {}


def smooth_lane_path(pts: np.ndarray) -> np.ndarray:
    """The route's (and the drivable area's) path along a chain of lane centrelines."""
    return drivable_path(pts, (PATH_SMOOTHING_M, *PATH_TIGHT_SMOOTHING_M), PATH_MIN_RADIUS_M)


def _stop_line(lane: Lane) -> tuple[np.ndarray, np.ndarray, float]:
    end = lane.centerline_m[-1]
    heading = float(heading_at_s(lane.centerline_m, lane.s_m, lane.s_m[-1]))
    left = np.array([-np.sin(heading), np.cos(heading)]) * (0.5 * lane.width_m)
    return np.stack([end - left, end + left]), end.copy(), heading


def _lane_problem(lane_id: str, pts: np.ndarray, width_m: float, speed_mps: float) -> str | None:
    """Why a lane cannot be drawn or driven (SUMO loads such a net; the run would fail, or the
    map of a lane thousands of km long fill the memory), or None."""
    if not np.all(np.isfinite(pts)):
        return f"lane {lane_id!r}: its shape holds coordinates that are not finite numbers"
    length = float(arc_length_m(pts)[-1]) if len(pts) else 0.0
    if length > MAX_LANE_M:
        return f"lane {lane_id!r}: its shape is {length:.3g} m long, at most {MAX_LANE_M:g} m"
    if not (np.isfinite(width_m) and width_m > 0):
        return f"lane {lane_id!r}: width {width_m:g} m, expected a width > 0"
    if not (np.isfinite(speed_mps) and speed_mps >= 0):
        return f"lane {lane_id!r}: speed {speed_mps:g} m/s, expected a speed limit >= 0"
    return None


def _read_lanes(
    net: sumolib.net.Net, lane_lines: dict[str, int]
) -> tuple[dict[str, Lane], dict[str, tuple[str, ...]]]:
    lanes: dict[str, Lane] = {}
    edge_lanes: dict[str, tuple[str, ...]] = {}
    for edge in net.getEdges():
        if edge.getFunction() in ("crossing", "walkingarea"):
            continue
        for ln in edge.getLanes():
            pts = dedupe_polyline(np.asarray(ln.getShape(), dtype=float))
            problem = _lane_problem(ln.getID(), pts, float(ln.getWidth()), float(ln.getSpeed()))
            if problem:  # named with its line in the file
                raise NetFileError(f"line {lane_lines.get(ln.getID(), 0)}: {problem}")
            lanes[ln.getID()] = Lane(
                id=ln.getID(),
                edge_id=edge.getID(),
                index=ln.getIndex(),
                centerline_m=pts,
                s_m=arc_length_m(pts),
                width_m=float(ln.getWidth()),
                speed_limit_mps=float(ln.getSpeed()),
                length_m=float(ln.getLength()),
                is_internal=ln.getID().startswith(":"),
                allows_vehicles=ln.allows(VEHICLE_CLASS),
                polygon=buffer_polyline(pts, 0.5 * ln.getWidth()),
            )
        if edge.getFunction() == "":
            edge_lanes[edge.getID()] = tuple(ln.getID() for ln in edge.getLanes())
    return lanes, edge_lanes


def _read_links(net: sumolib.net.Net, lanes: dict[str, Lane], jtype: dict[str, str]) -> list[Link]:
    links: list[Link] = []
    for lane in (ln for ln in lanes.values() if not ln.is_internal):
        for conn in net.getLane(lane.id).getOutgoing():
            if conn.getTo().getFunction() != "":
                continue
            chain: list[str] = []
            via = conn.getViaLaneID() or ""
            while via and via not in chain:  # follow internal junctions up to the to-lane
                chain.append(via)
                nxt = net.getLane(via).getConnection(conn.getToLane())
                via = (nxt.getViaLaneID() or "") if nxt is not None else ""
            line, centre, heading = _stop_line(lane)
            junction, state, tls = conn.getJunction().getID(), conn.getState(), conn.getTLSID()
            kind = jtype.get(junction, "")
            links.append(
                Link(
                    from_lane=lane.id,
                    to_lane=conn.getToLane().getID(),
                    via_lane=chain[0] if chain else "",
                    via_lane_ids=tuple(chain),
                    tls_id=tls or "",
                    link_index=int(conn.getTLLinkIndex()) if tls else -1,
                    direction=conn.getDirection(),
                    state=state,
                    junction_id=junction,
                    stop_line_m=line,
                    stop_xy_m=centre,
                    stop_heading_rad=heading,
                    is_stop_sign=(kind, state) in (("priority_stop", "s"), ("allway_stop", "w")),
                    # Both ends: a connection may land on a bus or bike lane beside car lanes.
                    allows_vehicles=conn.allows(VEHICLE_CLASS)
                    and lane.allows_vehicles
                    and lanes[conn.getToLane().getID()].allows_vehicles,
                )
            )
    return links


def _read_pedestrian_areas(
    net: sumolib.net.Net,
) -> tuple[list[Crosswalk], dict[str, list[BaseGeometry]]]:
    """Crosswalks, and the walking-area polygons of each junction."""
    crosswalks: list[Crosswalk] = []
    walk_polys: dict[str, list[BaseGeometry]] = {}
    for edge in net.getEdges():
        ln = edge.getLanes()[0]
        pts = np.asarray(ln.getShape(), dtype=float)
        node_id = edge.getFromNode().getID()
        if edge.getFunction() == "walkingarea" and len(pts) >= 3:
            walk_polys.setdefault(node_id, []).append(Polygon(pts).buffer(0))
        elif edge.getFunction() == "crossing":
            # Its signal sits on the connection from the walking area onto it.
            signal = [c for c in ln.getIncomingConnections() if c.getTLSID()]
            crosswalks.append(
                Crosswalk(
                    id=edge.getID(),
                    junction_id=node_id,
                    polygon=buffer_polyline(pts, 0.5 * ln.getWidth()),
                    centerline_m=pts,
                    width_m=float(ln.getWidth()),
                    tls_id=signal[0].getTLSID() if signal else "",
                    link_index=int(signal[0].getTLLinkIndex()) if signal else -1,
                )
            )
    return crosswalks, walk_polys


def _lane_part(lane: Lane, from_s: float, to_s: float) -> np.ndarray:
    inner = lane.centerline_m[(lane.s_m > from_s) & (lane.s_m < to_s)]
    ends = point_at_s(
        lane.centerline_m, lane.s_m, np.array([max(from_s, 0.0), min(to_s, lane.s_m[-1])])
    )
    return dedupe_polyline(np.concatenate([ends[:1], inner, ends[1:]]))


@dataclass(frozen=True)
class _RouteWays:
    """The ways a route can take through the net's junctions, read from its vehicle links."""

    lanes: dict[str, Lane]
    edge_lanes: dict[str, tuple[str, ...]]
    into: dict[str, list[Link]]  # lane id -> the links that end on it
    out_of: dict[str, list[Link]]  # lane id -> the links that start from it

    def _siblings(self, lane: Lane) -> list[Lane]:
        """The lanes of lane's edge a route can arrive on or leave from: a short edge is
        changed across (the route blends over it), a long one is not here."""
        if lane.is_internal or lane.s_m[-1] >= _PASSAGE_MARGIN_M:
            return [lane]
        ids = self.edge_lanes.get(lane.edge_id, (lane.id,))
        return [self.lanes[i] for i in ids if self.lanes[i].allows_vehicles]

    def _via_m(self, link: Link) -> float:
        return sum(float(self.lanes[v].s_m[-1]) for v in link.via_lane_ids)

    def along(self, lane: Lane, need_m: float, depth: int, onward: bool) -> list[list[np.ndarray]]:
        """Each way of need_m metres from lane's start on (onward) or up to its end, as pieces
        in travel order, and the way of a route that ends (starts) on lane."""
        length = float(lane.s_m[-1])
        own = _lane_part(lane, 0.0, need_m) if onward else _lane_part(lane, length - need_m, length)
        if length >= need_m or depth == 0:
            return [[own]]
        found: list[list[np.ndarray]] = [[own]]
        for other in self._siblings(lane):
            here = lane.centerline_m
            if other is not lane:  # changing lanes on this short edge
                pair = (lane, other) if onward else (other, lane)
                here = blend_lanes(pair[0].centerline_m, pair[1].centerline_m)
            for lk in (self.out_of if onward else self.into).get(other.id, []):
                vias = [self.lanes[v].centerline_m for v in lk.via_lane_ids]
                rest = max(need_m - length - self._via_m(lk), 0.0)
                beyond = self.lanes[lk.to_lane if onward else lk.from_lane]
                for far in self.along(beyond, rest, depth - 1, onward):
                    found.append([here, *vias, *far] if onward else [*far, *vias, here])
        return found


def _passage_paths(
    lanes: dict[str, Lane], edge_lanes: dict[str, tuple[str, ...]], links: list[Link]
) -> list[tuple[np.ndarray, float]]:
    """Each vehicle link with each way a route takes _PASSAGE_MARGIN_M into and out of it
    (OSM puts junctions a few metres apart: a route through several is smoothed over all their
    turns at once, a change of lane on a short edge between them included), as (path points,
    the narrowest lane's width)."""
    veh_links = [lk for lk in links if lk.allows_vehicles]
    into: dict[str, list[Link]] = {}
    out_of: dict[str, list[Link]] = {}
    for lk in veh_links:
        into.setdefault(lk.to_lane, []).append(lk)
        out_of.setdefault(lk.from_lane, []).append(lk)
    route_ways = _RouteWays(lanes, edge_lanes, into, out_of)
    paths: list[tuple[np.ndarray, float]] = []
    for lk in veh_links:
        a, b = lanes[lk.from_lane], lanes[lk.to_lane]
        vias = [lanes[v].centerline_m for v in lk.via_lane_ids]
        width = min(ln.width_m for ln in (a, b, *(lanes[v] for v in lk.via_lane_ids)))
        reach = (_PASSAGE_MARGIN_M, _PASSAGE_DEPTH)
        befores = route_ways.along(a, *reach, onward=False)[:_PASSAGE_WAYS]
        afters = route_ways.along(b, *reach, onward=True)[:_PASSAGE_WAYS]
        for way_in in befores:
            for way_out in afters:
                pts = dedupe_polyline(np.concatenate([*way_in, *vias, *way_out]))
                paths.append((pts, width))
        if b.s_m[-1] < 2.0 * _PASSAGE_MARGIN_M:  # both junctions' turns in one smoothing window
            for nxt in out_of.get(b.id, []):
                c = lanes[nxt.to_lane]
                chain = [_lane_part(a, a.s_m[-1] - _PASSAGE_MARGIN_M, a.s_m[-1]), *vias]
                chain += [b.centerline_m, *(lanes[v].centerline_m for v in nxt.via_lane_ids)]
                chain.append(_lane_part(c, 0.0, _PASSAGE_MARGIN_M))
                used = (c, *(lanes[v] for v in nxt.via_lane_ids))
                paths.append(
                    (
                        dedupe_polyline(np.concatenate(chain)),
                        min(width, *(ln.width_m for ln in used)),
                    )
                )
    return paths


def _smoothed_passages(
    lanes: dict[str, Lane],
    edge_lanes: dict[str, tuple[str, ...]],
    links: list[Link],
    veh: list[Lane],
) -> list[BaseGeometry]:
    """Each vehicle lane, and each junction passage with the ways into and out of it,
    smoothed as the route is (smooth_lane_path) and buffered to lane width where that moves
    it."""
    paths = [(ln.centerline_m, ln.width_m) for ln in veh]
    paths += _passage_paths(lanes, edge_lanes, links)
    out: list[BaseGeometry] = []
    for pts, width in paths:
        if len(pts) < 3:
            continue
        smooth = smooth_lane_path(pts)
        if np.abs(smooth - pts).max() > 0.05:
            out.append(LineString(smooth).buffer(0.5 * width + _DRIVABLE_PAD_M, cap_style="flat"))
    return out


def _drivable_pieces(
    net: sumolib.net.Net,
    lanes: dict[str, Lane],
    edge_lanes: dict[str, tuple[str, ...]],
    links: list[Link],
    junctions: dict[str, BaseGeometry],
    walk_polys: dict[str, list[BaseGeometry]],
) -> list[BaseGeometry]:
    """Vehicle lanes plus the junctions they meet, minus the junctions' sidewalk corners."""
    veh = [ln for ln in lanes.values() if ln.allows_vehicles and len(ln.centerline_m) >= 2]
    pieces = list(
        shapely.buffer(
            [LineString(ln.centerline_m) for ln in veh],
            [0.5 * ln.width_m + _DRIVABLE_PAD_M for ln in veh],
            cap_style="flat",
        )
    )
    pieces += _smoothed_passages(lanes, edge_lanes, links, veh)
    veh_edges = [net.getEdge(ln.edge_id) for ln in veh if not ln.is_internal]
    veh_nodes = {n.getID() for e in veh_edges for n in (e.getFromNode(), e.getToNode())}
    for nid in sorted(veh_nodes & junctions.keys()):
        poly = junctions[nid]
        if nid in walk_polys:
            poly = poly.difference(shapely.union_all(walk_polys[nid]))
        if not poly.is_empty:
            pieces.append(poly)
    return pieces


def _build(path: Path) -> RoadMap:
    net, lane_lines = read_net(path, withInternal=True, withPedestrianConnections=True)
    lanes, edge_lanes = _read_lanes(net, lane_lines)
    junction_type = {nd.getID(): nd.getType() for nd in net.getNodes()}
    junctions = {
        nd.getID(): Polygon(nd.getShape()).buffer(0)
        for nd in net.getNodes()
        if len(nd.getShape()) >= 3
    }
    junctions = {k: v for k, v in junctions.items() if v.area > 1e-3}  # skip degenerate outlines
    links = _read_links(net, lanes, junction_type)
    crosswalks, walk_polys = _read_pedestrian_areas(net)
    pieces = _drivable_pieces(net, lanes, edge_lanes, links, junctions, walk_polys)
    drivable = fill_small_holes(shapely.union_all(pieces), _SLIVER_M2)
    shapely.prepare(drivable)
    lane_ids = np.array(list(lanes), dtype=object)
    xmin, ymin, xmax, ymax = net.getBoundary()
    off = net.getLocationOffset()
    rm = RoadMap(
        path=path,
        net=net,
        lanes=lanes,
        edge_lanes=edge_lanes,
        junction_polygons=junctions,
        junction_type=junction_type,
        links=links,
        crosswalks=crosswalks,
        stop_sign_junctions={lk.junction_id for lk in links if lk.is_stop_sign},
        drivable=drivable,
        bounds_m=(xmin, ymin, xmax, ymax),
        location_offset=(float(off[0]), float(off[1])),
        _drivable_tree=shapely.STRtree(pieces),
        _lane_tree=shapely.STRtree([lanes[i].polygon for i in lane_ids]),
        _lane_tree_ids=lane_ids,
    )
    rm._index_links()
    return rm
