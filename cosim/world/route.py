"""The ego's intended route: edges, the lanes driven on them and the path through junctions.

Lane choice. The route follows lanes that chain through junction connections; where no chain
exists (a connection lands on a lane that cannot reach the next turn) the path changes lanes:
it blends from the arrival lane to the departure lane along that edge, and both lanes appear
in lane_ids. Which connection to take at each junction, and so on which edge to change lanes,
is a least-cost choice over the whole route: each lane crossed costs one, many more on an edge
too short for it (real networks have edges of a few metres between junctions), and a little
per lane index keeps the route to the right. So a lane change moves to the longest edge that
can host it instead of the 3 m edge where the need arises.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass

import numpy as np

from cosim.world.geometry import (
    arc_length_m,
    blend_lanes,
    heading_at_s,
    point_at_s,
    project_to_polyline,
    smoothstep,
)
from cosim.world.roadmap import Link, RoadMap, smooth_lane_path

# Path points are at most this far apart (vertices of the lane shapes are all kept).
MAX_SPACING_M = 1.0
# Room a car needs to move over by one lane at town speeds (the path's blend is a smoothstep,
# whose peak lateral acceleration at 10 m/s over 30 m is ~2 m/s^2).
LANE_CHANGE_M = 30.0
SHORT_CHANGE_PENALTY = 10.0
RIGHT_LANE_COST = 0.01


class RouteError(ValueError):
    """An ego route that cannot be driven on this road map."""


@dataclass(frozen=True, eq=False)
class EgoRoute:
    """A resolved route. centerline_m: (P, 2), points <= MAX_SPACING_M apart; s_m: (P,) arc length.

    lane_start_s_m: (L,) where each entry of lane_ids begins along s.
    links: (s of the stop line, Link) for every junction link passed, in driving order.
    """

    edges: tuple[str, ...]
    lane_ids: tuple[str, ...]
    lane_start_s_m: np.ndarray
    lane_speed_mps: np.ndarray
    lane_edge_ids: tuple[str, ...]
    centerline_m: np.ndarray
    s_m: np.ndarray
    length_m: float
    links: tuple[tuple[float, Link], ...]

    def _lane_slot(self, s: float) -> int:
        i = int(np.searchsorted(self.lane_start_s_m, s, side="right")) - 1
        return min(max(i, 0), len(self.lane_ids) - 1)

    def speed_limit_at(self, s: float) -> float:
        return float(self.lane_speed_mps[self._lane_slot(s)])

    def lane_at(self, s: float) -> str:
        return self.lane_ids[self._lane_slot(s)]

    def junction_spans_m(self) -> list[tuple[float, float]]:
        """(s of the stop line, s where the path is on a normal lane again) of each junction
        link the route passes, in driving order."""
        out = []
        for s_line, _ in self.links:
            after = [
                float(start)
                for start, edge in zip(self.lane_start_s_m, self.lane_edge_ids, strict=True)
                if start > s_line - 1e-6 and not edge.startswith(":")
            ]
            out.append((float(s_line), after[0] if after else self.length_m))
        return out

    def lane_end_at(self, s: float) -> float:
        """Where the path leaves the lane it is on at s (the route's end on its last lane)."""
        i = self._lane_slot(s)
        return float(self.lane_start_s_m[i + 1]) if i + 1 < len(self.lane_ids) else self.length_m

    def edge_at(self, s: float) -> str:
        """The edge (internal ':' ids included) the path is on at s."""
        return self.lane_edge_ids[self._lane_slot(s)]

    def point_at(self, s: float) -> np.ndarray:
        return point_at_s(self.centerline_m, self.s_m, s)

    def heading_at(self, s: float) -> float:
        return float(heading_at_s(self.centerline_m, self.s_m, s))

    def project(
        self, xy_m: np.ndarray, s_hint: float | None = None, window_m: float = 30.0
    ) -> tuple[float, float, float]:
        """(s_m, lateral_m left-positive, heading_rad of the path there) of the closest point.

        With s_hint only the path within window_m of it is searched (faster, and it cannot jump
        to a distant part of a route that passes close to itself).
        """
        lo, hi = 0, None
        if s_hint is not None:
            lo = int(np.searchsorted(self.s_m, s_hint - window_m, side="right")) - 1
            hi = int(np.searchsorted(self.s_m, s_hint + window_m, side="left")) + 1
        s, lat, seg = project_to_polyline(self.centerline_m, self.s_m, xy_m, lo, hi)
        d = self.centerline_m[seg + 1] - self.centerline_m[seg]
        return s, lat, float(np.arctan2(d[1], d[0]))

    def tightest_radius_m(self, window_m: float) -> float:
        """Smallest radius of the path, as its heading change over any window_m of it."""
        step_m = 0.5
        n = max(1, int(round(window_m / step_m)))
        s = np.arange(0.0, self.length_m, step_m)
        if len(s) <= n:
            return np.inf
        heading = np.unwrap([self.heading_at(float(x)) for x in s])
        turn_rad = np.abs(heading[n:] - heading[:-n]).max()
        return n * step_m / turn_rad if turn_rad > 0.0 else np.inf

    def remaining_edges(self, from_edge: str) -> tuple[str, ...]:
        """Route edges from from_edge on; an internal edge gives the edges after its junction."""
        if from_edge in self.edges:
            return self.edges[self.edges.index(from_edge) :]
        if from_edge in self.lane_edge_ids:
            passed = self.lane_edge_ids[: self.lane_edge_ids.index(from_edge)]
            done = sum(1 for e in self.edges if e in passed)
            return self.edges[done:]
        raise RouteError(f"edge {from_edge!r} is not on the route {' '.join(self.edges)}")


def _vehicle_lanes(rm: RoadMap, edge: str) -> list[str]:
    return [i for i in rm.edge_lanes[edge] if rm.lanes[i].allows_vehicles]


def _links_to(rm: RoadMap, lane_id: str, edge: str) -> list[Link]:
    return [
        lk
        for lk in rm.links_from_lane(lane_id)
        if lk.allows_vehicles and rm.lanes[lk.to_lane].edge_id == edge
    ]


def lanes_onward(rm: RoadMap, edge: str, next_edge: str | None) -> list[str]:
    """The vehicle lanes of edge with a connection to next_edge (all of them for None: the
    route ends on edge)."""
    lanes = _vehicle_lanes(rm, edge)
    return lanes if next_edge is None else [ln for ln in lanes if _links_to(rm, ln, next_edge)]


def _check_edges(rm: RoadMap, edges: list[str]) -> None:
    if not edges:
        raise RouteError("route has no edges")
    for e in edges:
        if e not in rm.edge_lanes:
            if not rm.edge_lanes:
                raise RouteError(f"unknown edge {e!r} in route: the net has no edges")
            close = difflib.get_close_matches(e, list(rm.edge_lanes), n=5, cutoff=0.3)
            hint = ", ".join(close) if close else ", ".join(sorted(rm.edge_lanes)[:5])
            raise RouteError(f"unknown edge {e!r} in route; valid ids close to it: {hint}")
        if not _vehicle_lanes(rm, e):
            raise RouteError(f"edge {e!r} has no lane open to passenger cars")
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        if not any(_links_to(rm, lane, b) for lane in _vehicle_lanes(rm, a)):
            raise RouteError(f"edge {a} does not connect to edge {b} for passenger cars")


def _lane_change_cost(n_lanes: int, length_m: float) -> float:
    """Cost of crossing n_lanes on an edge of this length: one per lane, and much more where
    the edge is shorter than LANE_CHANGE_M per lane (a car cannot shift a lane in 3 m)."""
    if n_lanes == 0:
        return 0.0
    squeeze = max(0.0, n_lanes * LANE_CHANGE_M / max(length_m, 0.1) - 1.0)
    return n_lanes * (1.0 + SHORT_CHANGE_PENALTY * squeeze)


def _choose_links(
    rm: RoadMap, edges: list[str], first_lanes: list[str] | None = None
) -> tuple[str, list[Link]]:
    """First lane (one of first_lanes, if given) and the connection taken at each junction
    (see module docstring).

    A shortest-path search over (edge, arrival lane): on each edge the route may move from its
    arrival lane to any lane with a connection onward, at _lane_change_cost; a small cost per
    lane index keeps it to the right where all else is equal.
    """
    # best[i][lane] = (cost, previous arrival lane, link into this lane) for arrival lanes on edge i
    best: list[dict[str, tuple[float, str | None, Link | None]]] = [
        {
            ln: (RIGHT_LANE_COST * rm.lanes[ln].index, None, None)
            for ln in (first_lanes or _vehicle_lanes(rm, edges[0]))
        }
    ]
    for i in range(len(edges) - 1):
        # The ego starts part-way along its first edge: less room to change lanes there.
        room_m = rm.lanes[_vehicle_lanes(rm, edges[i])[0]].length_m * (0.5 if i == 0 else 1.0)
        nxt: dict[str, tuple[float, str | None, Link | None]] = {}
        for arrive, (cost, _, _) in best[i].items():
            for depart in _vehicle_lanes(rm, edges[i]):
                shift = abs(rm.lanes[depart].index - rm.lanes[arrive].index)
                base = cost + _lane_change_cost(shift, room_m)
                for lk in _links_to(rm, depart, edges[i + 1]):
                    c = base + RIGHT_LANE_COST * rm.lanes[lk.to_lane].index
                    if lk.to_lane not in nxt or c < nxt[lk.to_lane][0] - 1e-9:
                        nxt[lk.to_lane] = (c, arrive, lk)
        if not nxt:
            raise RouteError(f"no lane of edge {edges[i]} on this route connects to {edges[i + 1]}")
        best.append(nxt)
    lane = min(best[-1], key=lambda ln: best[-1][ln][0])
    chosen: list[Link] = []
    for i in range(len(edges) - 1, 0, -1):
        _, prev, lk = best[i][lane]
        assert lk is not None and prev is not None
        chosen.append(lk)
        lane = prev
    return lane, chosen[::-1]


def _densify(
    pts: np.ndarray, owner: np.ndarray, max_step_m: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Insert points on long segments so that no two neighbours are over max_step_m apart;
    also where each input point is in the output."""
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    extra = np.maximum(np.ceil(seg / max_step_m).astype(int) - 1, 0)
    at = np.arange(len(pts)) + np.concatenate([[0], np.cumsum(extra)])
    if not extra.any():
        return pts, owner, at
    out, own = [pts[:1]], [owner[:1]]
    for k, n in enumerate(extra):
        u = np.arange(1, n + 2)[:, None] / (n + 1)
        out.append(pts[k] + u * (pts[k + 1] - pts[k]))
        own.append(np.full(n + 1, owner[k + 1]))
    return np.concatenate(out), np.concatenate(own), at


def _assemble(rm: RoadMap, edges: list[str], first: str, chosen: list[Link]) -> EgoRoute:
    # pieces: (lane id, points, is the stop line of chosen[k] at this piece's end)
    pieces: list[tuple[str, np.ndarray, int]] = []
    for i in range(len(edges)):
        start = chosen[i - 1].to_lane if i > 0 else first
        depart = chosen[i].from_lane if i < len(chosen) else start
        a = rm.lanes[start].centerline_m
        if depart == start:
            pieces.append((start, a, i if i < len(chosen) else -1))
        else:
            path = blend_lanes(a, rm.lanes[depart].centerline_m)
            half = len(path) // 2
            pieces.append((start, path[: half + 1], -1))
            pieces.append((depart, path[half:], i if i < len(chosen) else -1))
        if i < len(chosen):
            for via in chosen[i].via_lane_ids:
                pieces.append((via, rm.lanes[via].centerline_m, -1))

    pts = np.concatenate([p for _, p, _ in pieces])
    owner = np.concatenate([np.full(len(p), k) for k, (_, p, _) in enumerate(pieces)])
    keep = np.concatenate([[True], np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-3])
    first_raw = np.cumsum([0] + [len(p) for _, p, _ in pieces[:-1]])  # each piece's first point
    # 1 % below the bound: the smoothing below stretches a path by far less than that.
    pts, owner, at = _densify(pts[keep], owner[keep], 0.99 * MAX_SPACING_M)
    # A path a car can follow: no corner of the lane shapes or of their joints survives.
    pts = smooth_lane_path(pts)
    s = arc_length_m(pts)
    last_idx = np.searchsorted(owner, np.arange(len(pieces)), side="right") - 1
    # Pieces are contiguous: each starts where the previous one ends (its shared first point
    # was dropped as a duplicate).
    starts = np.concatenate([[0.0], s[np.maximum(last_idx[:-1], 0)]])
    # A piece that does not begin where the one before ends begins at its own first point:
    # a net built without internal lanes leaves the whole junction between a link's two
    # lanes (SUMO's cars jump it), and the path across it is the junction's, not the
    # to-lane's (junction_spans_m: a junction the ego takes no time to cross gives way to no one).
    gap = keep[first_raw[1:]]
    starts[1:][gap] = s[at[np.cumsum(keep)[first_raw[1:][gap]] - 1]]
    links = tuple(
        (float(s[last_idx[k]]), chosen[link_k])
        for k, (_, _, link_k) in enumerate(pieces)
        if link_k >= 0
    )
    ids = tuple(lane for lane, _, _ in pieces)
    return _route_of(rm, tuple(edges), ids, starts, pts, links)


def _route_of(
    rm: RoadMap,
    edges: tuple[str, ...],
    lane_ids: tuple[str, ...],
    lane_start_s_m: np.ndarray,
    centerline_m: np.ndarray,
    links: tuple[tuple[float, Link], ...],
) -> EgoRoute:
    """An EgoRoute of this path and these lanes, the rest read off the road map."""
    s = arc_length_m(centerline_m)
    return EgoRoute(
        edges=edges,
        lane_ids=lane_ids,
        lane_start_s_m=lane_start_s_m,
        lane_speed_mps=np.array([rm.lanes[i].speed_limit_mps for i in lane_ids]),
        lane_edge_ids=tuple(rm.lanes[i].edge_id for i in lane_ids),
        centerline_m=centerline_m,
        s_m=s,
        length_m=float(s[-1]),
        links=links,
    )


def resolve_route(
    roadmap: RoadMap,
    *,
    from_edge: str | None = None,
    to_edge: str | None = None,
    edges: list[str] | tuple[str, ...] | None = None,
) -> EgoRoute:
    """An explicit edge list (validated), or the shortest passenger-car path from/to."""
    if edges is not None:
        if from_edge is not None or to_edge is not None:
            raise RouteError("give either edges or from_edge/to_edge, not both")
        edge_list = list(edges)
    else:
        if from_edge is None or to_edge is None:
            raise RouteError("a route needs edges, or both from_edge and to_edge")
        _check_edges(roadmap, [from_edge])
        _check_edges(roadmap, [to_edge])
        edge_list = roadmap.shortest_edge_path(from_edge, to_edge)
        if not edge_list:
            raise RouteError(f"no path for passenger cars from edge {from_edge} to edge {to_edge}")
    _check_edges(roadmap, edge_list)
    first, chosen = _choose_links(roadmap, edge_list)
    return _assemble(roadmap, edge_list, first, chosen)


def route_via_lane(
    roadmap: RoadMap, route: EgoRoute, s_m: float, lane_id: str, change_m: float
) -> EgoRoute:
    """The route with its path moved, from s_m on, into lane_id, another lane of the edge it is
    on there: a smoothstep over change_m from the old path to that lane's centre, then that
    lane's connections onward. Up to s_m the path, and so every s, is the old route's.
    RouteError where the change does not fit on the edge."""
    edge = route.edge_at(s_m)
    if roadmap.lanes[lane_id].edge_id != edge:
        raise RouteError(f"lane {lane_id} is not on edge {edge}, where the route is at {s_m:.1f} m")
    edges = list(route.remaining_edges(edge))
    first, chosen = _choose_links(roadmap, edges, first_lanes=[lane_id])
    tail = _assemble(roadmap, edges, first, chosen)
    s_tail0, _, _ = tail.project(route.point_at(s_m), s_hint=0.0, window_m=tail.length_m)
    if s_m + change_m > route.lane_end_at(s_m) or s_tail0 + change_m > tail.lane_end_at(0.0):
        raise RouteError(f"no room on edge {edge} for a lane change of {change_m:.0f} m")
    # Points closer than MAX_SPACING_M along the blend too: it is longer than change_m by the
    # lateral move (1.1 x holds up to a slope of 0.45, a lane in 7 m).
    u = np.linspace(0.0, 1.0, int(np.ceil(1.1 * change_m / MAX_SPACING_M)) + 1)
    old = point_at_s(route.centerline_m, route.s_m, s_m + u * change_m)
    new = point_at_s(tail.centerline_m, tail.s_m, s_tail0 + u * change_m)
    w = smoothstep(u)[:, None]
    before = route.s_m < s_m
    after = tail.s_m > s_tail0 + change_m + 1e-6
    pts = np.concatenate(
        [route.centerline_m[before], (1.0 - w) * old + w * new, tail.centerline_m[after]]
    )
    s = arc_length_m(pts)
    s_joined = float(s[int(before.sum()) + len(u) - 1])  # where the path is on the new lane
    shift_m = s_joined - (s_tail0 + change_m)  # the tail's s to the new route's, from there on
    kept = route.lane_start_s_m < s_m
    lane_ids = (*route.lane_ids[: int(kept.sum())], *tail.lane_ids)
    starts = np.concatenate(
        [route.lane_start_s_m[kept], [s_m + 0.5 * change_m], tail.lane_start_s_m[1:] + shift_m]
    )
    links = (
        *((s_line, lk) for s_line, lk in route.links if s_line < s_m),
        *((s_line + shift_m, lk) for s_line, lk in tail.links),
    )
    return _route_of(roadmap, route.edges, lane_ids, starts, pts, links)
