"""Geometry and XML-writing helpers for generate_sources.py (plain-XML SUMO sources)."""

from __future__ import annotations

import math

Point = tuple[float, float]
MAX_ARC_STEP_RAD = math.radians(3.0)  # shape points this close drive smoothly in SUMO
MAX_LATERAL_ACCEL_MPS2 = 2.0


def arc_speed_mps(radius_m: float) -> float:
    """Speed limit of a curve: v = sqrt(a_lat * R), rounded down to the centimetre per second."""
    return math.floor(math.sqrt(MAX_LATERAL_ACCEL_MPS2 * radius_m) * 100.0) / 100.0


def _fmt(value: float) -> str:
    text = f"{value:.2f}"
    return "0.00" if text == "-0.00" else text


def fmt_point(p: Point) -> str:
    return f"{_fmt(p[0])},{_fmt(p[1])}"


class Pen:
    """A turtle along a road centre line: straights and circular arcs with continuous tangent."""

    def __init__(self, xy: Point, heading_rad: float) -> None:
        self.xy = xy
        self.heading_rad = heading_rad

    def straight(self, length_m: float) -> list[Point]:
        start = self.xy
        h = self.heading_rad
        self.xy = (start[0] + length_m * math.cos(h), start[1] + length_m * math.sin(h))
        return [start, self.xy]

    def arc(self, radius_m: float, turn_rad: float, left: bool) -> list[Point]:
        """Arc of ``radius_m`` turning ``turn_rad`` (> 0) to the left or right; its points."""
        side = 1.0 if left else -1.0
        h0 = self.heading_rad
        centre = (
            self.xy[0] - side * radius_m * math.sin(h0),
            self.xy[1] + side * radius_m * math.cos(h0),
        )
        n_steps = math.ceil(turn_rad / MAX_ARC_STEP_RAD)
        points = [self.xy]
        for k in range(1, n_steps + 1):
            h = h0 + side * turn_rad * k / n_steps
            points.append(
                (
                    centre[0] + side * radius_m * math.sin(h),
                    centre[1] - side * radius_m * math.cos(h),
                )
            )
        self.xy = points[-1]
        self.heading_rad = h0 + side * turn_rad
        return points


def node_xml(node_id: str, xy: Point, node_type: str | None = None) -> str:
    kind = f' type="{node_type}"' if node_type else ""
    return f'    <node id="{node_id}" x="{_fmt(xy[0])}" y="{_fmt(xy[1])}"{kind}/>'


def edge_xml(
    edge_id: str,
    from_node: str,
    to_node: str,
    lanes: int,
    speed_mps: float,
    shape: list[Point] | None = None,
    priority: int | None = None,
    lane_width_m: float | None = None,
) -> str:
    attrs = f'id="{edge_id}" from="{from_node}" to="{to_node}" numLanes="{lanes}"'
    attrs += f' speed="{speed_mps:.2f}"'
    if priority is not None:
        attrs += f' priority="{priority}"'
    if lane_width_m is not None:
        attrs += f' width="{lane_width_m:.2f}"'
    if shape is not None and len(shape) > 2:
        attrs += f' shape="{" ".join(fmt_point(p) for p in shape)}"'
    return f"    <edge {attrs}/>"


def two_way_xml(
    edge_id: str,
    from_node: str,
    to_node: str,
    lanes: int,
    speed_mps: float,
    shape: list[Point] | None = None,
    priority: int | None = None,
    reverse_speed_mps: float | None = None,
) -> list[str]:
    """An edge and its reverse ``-edge_id`` on the same centre line (an undivided road)."""
    reverse = shape[::-1] if shape is not None else None
    back_mps = speed_mps if reverse_speed_mps is None else reverse_speed_mps
    return [
        edge_xml(edge_id, from_node, to_node, lanes, speed_mps, shape, priority),
        edge_xml(f"-{edge_id}", to_node, from_node, lanes, back_mps, reverse, priority),
    ]


def flow_xml(flow_id: str, from_edge: str, to_edge: str, veh_per_hour: int) -> str:
    """A one-hour vehicle flow SUMO routes itself (shortest path from_edge -> to_edge)."""
    return (
        f'    <flow id="{flow_id}" type="car" begin="0" end="3600" vehsPerHour="{veh_per_hour}"'
        f' from="{from_edge}" to="{to_edge}" departLane="best" departSpeed="max"/>'
    )


def _document(root: str, lines: list[str]) -> str:
    return "\n".join(
        ['<?xml version="1.0" encoding="UTF-8"?>', f"<{root}>", *lines, f"</{root}>", ""]
    )


def write_net_sources(
    name: str,
    nodes: list[str],
    edges: list[str],
    netconvert_args: list[str],
    demand: dict[str, list[str]],
    connections: list[str] | None = None,
) -> dict[str, str]:
    """Relative path -> text of a network's source folder ``NAME/``.

    ``demand`` maps a file-name infix ('' or '.ped') to the elements of ``NAME<infix>.rou.xml``.
    """
    files = {
        f"{name}/{name}.nod.xml": _document("nodes", nodes),
        f"{name}/{name}.edg.xml": _document("edges", edges),
        f"{name}/netconvert.args": "\n".join(netconvert_args) + "\n",
    }
    if connections:
        files[f"{name}/{name}.con.xml"] = _document("connections", connections)
    for infix, elements in demand.items():
        files[f"{name}/{name}{infix}.rou.xml"] = _document("routes", elements)
    return files
