"""Writes the plain-XML sources in sumo_nets/src/ (nodes, edges, connections, flags, demand).

The committed XML is what netconvert reads; this script records how the geometry was made (arc
shapes, grid coordinates) and regenerates it byte for byte:

    python sumo_nets/generate_sources.py [--out DIR]     # default: sumo_nets/src
    python -m cosim.sumo.netbuild                             # then rebuild the .net.xml files
"""

from __future__ import annotations

import argparse
import math
import random
from dataclasses import dataclass, replace
from itertools import pairwise
from pathlib import Path

from netgeom import (
    Pen,
    arc_speed_mps,
    edge_xml,
    flow_xml,
    node_xml,
    two_way_xml,
    write_net_sources,
)

CAR_VTYPE = (
    '    <vType id="car" vClass="passenger" length="4.5" accel="2.6" decel="4.5" sigma="0.5"'
    ' speedDev="0.1"/>'
)
URBAN_MPS = 13.89
RESIDENTIAL_MPS = 11.11
SIDE_ARM_M = 100.0


def grid_signalized() -> dict[str, str]:
    """4x4 traffic-light grid J{col}{row}, 180 m blocks, border nodes W/E/S/N + index."""
    xs = [200.0 + 180.0 * i for i in range(4)]
    nodes = [
        node_xml(f"J{c}{r}", (xs[c], xs[r]), "traffic_light") for r in range(4) for c in range(4)
    ]
    nodes += [node_xml(f"W{r}", (20.0, xs[r])) for r in range(4)]
    nodes += [node_xml(f"E{r}", (920.0, xs[r])) for r in range(4)]
    nodes += [node_xml(f"S{c}", (xs[c], 20.0)) for c in range(4)]
    nodes += [node_xml(f"N{c}", (xs[c], 920.0)) for c in range(4)]
    rows = [[f"W{r}", *(f"J{c}{r}" for c in range(4)), f"E{r}"] for r in range(4)]
    cols = [[f"S{c}", *(f"J{c}{r}" for r in range(4)), f"N{c}"] for c in range(4)]
    edges = []
    for line in rows + cols:
        for a, b in pairwise(line):
            for u, v in ((a, b), (b, a)):
                edges.append(edge_xml(f"{u}_{v}", u, v, lanes=2, speed_mps=URBAN_MPS))
    flows = []
    for line in rows + cols:
        for path in (line, line[::-1]):
            first, last = f"{path[0]}_{path[1]}", f"{path[-2]}_{path[-1]}"
            flows.append(flow_xml(f"{path[0]}_to_{path[-1]}", first, last, 240))
    # Turning flows between border nodes; a border node's only junction is its neighbour.
    neighbour = {f"W{i}": f"J0{i}" for i in range(4)} | {f"E{i}": f"J3{i}" for i in range(4)}
    neighbour |= {f"S{i}": f"J{i}0" for i in range(4)} | {f"N{i}": f"J{i}3" for i in range(4)}
    turns = [("W1", "N1"), ("E2", "S2"), ("S1", "W0"), ("N2", "E3"),
             ("W2", "S0"), ("E1", "N3"), ("S2", "E0"), ("N1", "W3")]  # fmt: skip
    for src, dst in turns:
        first, last = f"{src}_{neighbour[src]}", f"{neighbour[dst]}_{dst}"
        flows.append(flow_xml(f"{src}_to_{dst}", first, last, 120))
    args = ["--tls.green.time 30", "--tls.allred.time 2"]
    return write_net_sources("grid_signalized", nodes, edges, args, {"": [CAR_VTYPE, *flows]})


def _two_way_stop(name: str, pen: Pen, legs_m: list[float], curvature: list[float]) -> dict:
    """Main street west_end -> stop_allway -> stop_prio -> east_end with crossing side streets.

    ``curvature`` is the signed 1/R of each main leg (0 = straight, > 0 = left turn).
    """
    node_ids = ["west_end", "stop_allway", "stop_prio", "east_end"]
    node_types = {"stop_allway": "allway_stop", "stop_prio": "priority_stop"}
    nodes = [node_xml("west_end", pen.xy)]
    edges = []
    side_tangents = []
    for i, (length_m, kappa) in enumerate(zip(legs_m, curvature, strict=True)):
        shape = (
            pen.straight(length_m)
            if kappa == 0
            else pen.arc(1.0 / abs(kappa), length_m * abs(kappa), kappa > 0)
        )
        to = node_ids[i + 1]
        nodes.append(node_xml(to, pen.xy, node_types.get(to)))
        side_tangents.append((pen.xy, pen.heading_rad))
        # Main street priority 1 < side street at the priority stop (3): the ego must stop there.
        edges += two_way_xml(f"main{i}", node_ids[i], to, 1, RESIDENTIAL_MPS, shape, priority=1)
    side_flows = []
    for (xy, heading), junction, key, prio in zip(
        side_tangents[:2], node_ids[1:3], ("a", "p"), (1, 3), strict=True
    ):
        nx, ny = -math.sin(heading), math.cos(heading)  # left normal of the main street
        south = (xy[0] - SIDE_ARM_M * nx, xy[1] - SIDE_ARM_M * ny)
        north = (xy[0] + SIDE_ARM_M * nx, xy[1] + SIDE_ARM_M * ny)
        nodes += [node_xml(f"{key}_south", south), node_xml(f"{key}_north", north)]
        edges += two_way_xml(
            f"side_{key}0", f"{key}_south", junction, 1, RESIDENTIAL_MPS, None, prio
        )
        edges += two_way_xml(
            f"side_{key}1", junction, f"{key}_north", 1, RESIDENTIAL_MPS, None, prio
        )
        side_flows += [
            flow_xml(f"side_{key}_northbound", f"side_{key}0", f"side_{key}1", 90),
            flow_xml(f"side_{key}_southbound", f"-side_{key}1", f"-side_{key}0", 90),
        ]
    flows = [flow_xml("main_eastbound", "main0", "main2", 120),
             flow_xml("main_westbound", "-main2", "-main0", 120), *side_flows]  # fmt: skip
    args = ["--opposites.guess"]
    return write_net_sources(name, nodes, edges, args, {"": [CAR_VTYPE, *flows]})


def two_way_stop_straight() -> dict[str, str]:
    """Straight 600 m main street at y = 150; stop junctions at x = 200 and x = 400."""
    return _two_way_stop("two_way_stop_straight", Pen((0.0, 150.0), 0.0), [200.0] * 3, [0.0] * 3)


def two_way_stop_curved() -> dict[str, str]:
    """S-shaped main street: three 200 m arcs of radius 200 m (left, right, left).

    Starting at heading -0.5 rad, each arc turns 1 rad, so all four main nodes lie on y = 150
    (chords of 191.77 m along +x) and the road bulges by 24.5 m either side of that line.
    """
    pen = Pen((10.0, 150.0), -0.5)
    kappa = 1.0 / 200.0
    return _two_way_stop("two_way_stop_curved", pen, [200.0] * 3, [kappa, -kappa, kappa])


def curves() -> dict[str, str]:
    """lead_in 150 m, r30 left, s1 80 m, r60 right, s2 80 m, r120 left, lead_out 100 m.

    Radii are those of the forward lane's centre line (1.6 m right of the edge line), so the
    edge line is drawn at R - 1.6 on left turns and R + 1.6 on right turns; the reverse lane
    then has R -/+ 3.2 and its own speed limit for that radius.
    """
    half_lane_m = 1.6
    straight_mps = 16.67
    pen = Pen((0.0, 50.0), 0.0)
    legs: list[tuple[str, float, float, bool]] = [
        ("lead_in", 150.0, 0.0, True), ("r30", 30.0, 90.0, True), ("s1", 80.0, 0.0, True),
        ("r60", 60.0, 90.0, False), ("s2", 80.0, 0.0, True), ("r120", 120.0, 90.0, True),
        ("lead_out", 100.0, 0.0, True),
    ]  # fmt: skip
    nodes = [node_xml("p0", pen.xy)]
    edges = []
    for i, (eid, size, turn_deg, left) in enumerate(legs):
        if turn_deg == 0.0:
            shape, speed, back_speed = pen.straight(size), straight_mps, straight_mps
        else:
            side = -1.0 if left else 1.0  # forward lane outside (left turn) or inside the arc
            shape = pen.arc(size + side * half_lane_m, math.radians(turn_deg), left)
            speed, back_speed = arc_speed_mps(size), arc_speed_mps(size + 2 * side * half_lane_m)
        nodes.append(node_xml(f"p{i + 1}", pen.xy))
        edges += two_way_xml(eid, f"p{i}", f"p{i + 1}", 1, speed, shape, None, back_speed)
    flows = [flow_xml("forward", "lead_in", "lead_out", 120),
             flow_xml("reverse", "-lead_out", "-lead_in", 120)]  # fmt: skip
    return write_net_sources(
        "curves", nodes, edges, ["--opposites.guess"], {"": [CAR_VTYPE, *flows]}
    )


def signalized_intersection() -> dict[str, str]:
    """Junction C at (250, 250), 200 m arms to N/E/S/W; 3 lanes in (left lane left-only), 2 out."""
    centre = (250.0, 250.0)
    arms = {"n": (0.0, 1.0), "e": (1.0, 0.0), "s": (0.0, -1.0), "w": (-1.0, 0.0)}
    nodes = [node_xml("C", centre, "traffic_light")]
    edges = []
    for arm, (dx, dy) in arms.items():
        nodes.append(node_xml(arm.upper(), (centre[0] + 200.0 * dx, centre[1] + 200.0 * dy)))
        edges.append(edge_xml(f"{arm}_in", arm.upper(), "C", lanes=3, speed_mps=URBAN_MPS))
        edges.append(edge_xml(f"{arm}_out", "C", arm.upper(), lanes=2, speed_mps=URBAN_MPS))
    # Clockwise order n, e, s, w: coming in from arm k, exits right k-1, straight k+2, left k+1.
    order = list(arms)
    conns, flows, walks = [], [], []
    for k, arm in enumerate(order):
        right, straight, left = order[k - 1], order[(k + 2) % 4], order[(k + 1) % 4]
        conns += [  # lane indices as in the edge file (netconvert shifts them past the sidewalk)
            f'    <connection from="{arm}_in" to="{right}_out" fromLane="0" toLane="0"/>',
            f'    <connection from="{arm}_in" to="{straight}_out" fromLane="0" toLane="0"/>',
            f'    <connection from="{arm}_in" to="{straight}_out" fromLane="1" toLane="1"/>',
            f'    <connection from="{arm}_in" to="{left}_out" fromLane="2" toLane="1"/>',
        ]
        flows += [flow_xml(f"{arm}_straight", f"{arm}_in", f"{straight}_out", 300),
                  flow_xml(f"{arm}_left", f"{arm}_in", f"{left}_out", 90),
                  flow_xml(f"{arm}_right", f"{arm}_in", f"{right}_out", 90)]  # fmt: skip
        walks.append(
            f'    <personFlow id="walk_{arm}_{straight}" begin="0" end="3600" period="40"'
            ' departPos="160">\n'
            f'        <walk from="{arm}_in" to="{straight}_out" arrivalPos="40"/>\n'
            "    </personFlow>"
        )
    args = ["--sidewalks.guess", "--crossings.guess", "--tls.green.time 30", "--tls.allred.time 2"]
    demand = {"": [CAR_VTYPE, *flows], ".ped": walks}
    return write_net_sources("signalized_intersection", nodes, edges, args, demand, conns)


def straight_road() -> dict[str, str]:
    """A 1 km undivided two-way street along +x, no junctions: lane following, slow cars."""
    pen = Pen((0.0, 50.0), 0.0)
    nodes = [node_xml("r0", pen.xy)]
    shape = pen.straight(1000.0)
    nodes.append(node_xml("r1", pen.xy))
    edges = two_way_xml("road", "r0", "r1", 1, URBAN_MPS, shape, None, URBAN_MPS)
    flows = [flow_xml("oncoming", "-road", "-road", 180), flow_xml("with", "road", "road", 90)]
    return write_net_sources(
        "straight_road", nodes, edges, ["--opposites.guess"], {"": [CAR_VTYPE, *flows]}
    )


TOWN_JUNCTIONS = ("traffic_light", "traffic_light", "priority_stop", "allway_stop", "priority")


@dataclass(frozen=True)
class StreetStyle:
    """What varies between streets besides lanes, speed and priority (town_a..c: nothing).

    one_way_share: the chance that a street is one-way (its lanes end at the road's edge on
    the left as well, as on real one-way streets and ramps, where a car drifting left leaves
    the road); lane_widths_m: drawn per street (None: SUMO's 3.2 m); crosswalks: sidewalks on
    every street and a crosswalk over every arm of every junction (netconvert's guess), with
    a person walking each street each way every walk_period_s; block_scale: every block's
    length times this (town_a..c: 120-200 m); speeds_mps: each street's limit drawn from these
    instead (None: 30, 40 or 50 km/h).
    """

    one_way_share: float = 0.0
    lane_widths_m: tuple[float, ...] | None = None
    crosswalks: bool = False
    walk_period_s: float = 90.0
    block_scale: float = 1.0
    speeds_mps: tuple[float, ...] | None = None


def procedural_town(
    name: str, seed: int, cols: int, rows: int, style: StreetStyle = StreetStyle()
) -> dict[str, str]:
    """A seeded town for training data: a grid of cols x rows junctions whose positions are
    jittered (so streets meet at odd angles and blocks differ in length), each junction a
    random kind (signal, stop sign for the minor road, all-way stop, priority), streets of 1
    or 2 lanes at 30-50 km/h, each way or (with the style) one-way, and border nodes on every
    side."""
    rng = random.Random(seed)
    # The style's draws come from their own stream, so a town without one keeps its sources.
    style_rng = random.Random(seed + 1_000_003)
    block = [style.block_scale * rng.uniform(120.0, 200.0) for _ in range(max(cols, rows) + 1)]
    xs = [250.0 + sum(block[:i]) for i in range(cols)]  # border nodes stay at x, y > 0
    ys = [250.0 + sum(block[::-1][:j]) for j in range(rows)]
    pos = {
        f"J{c}{r}": (xs[c] + rng.uniform(-25, 25), ys[r] + rng.uniform(-25, 25))
        for c in range(cols)
        for r in range(rows)
    }
    nodes = [node_xml(n, xy, rng.choice(TOWN_JUNCTIONS)) for n, xy in pos.items()]
    lines = [[f"W{r}", *(f"J{c}{r}" for c in range(cols)), f"E{r}"] for r in range(rows)]
    lines += [[f"S{c}", *(f"J{c}{r}" for r in range(rows)), f"N{c}"] for c in range(cols)]
    for r in range(rows):
        nodes.append(node_xml(f"W{r}", (pos[f"J0{r}"][0] - 120.0, pos[f"J0{r}"][1])))
        nodes.append(
            node_xml(f"E{r}", (pos[f"J{cols - 1}{r}"][0] + 120.0, pos[f"J{cols - 1}{r}"][1]))
        )
    for c in range(cols):
        nodes.append(node_xml(f"S{c}", (pos[f"J{c}0"][0], pos[f"J{c}0"][1] - 120.0)))
        nodes.append(
            node_xml(f"N{c}", (pos[f"J{c}{rows - 1}"][0], pos[f"J{c}{rows - 1}"][1] + 120.0))
        )
    edges = []
    one_way = {}
    for i, line in enumerate(lines):
        lanes = rng.choice([1, 1, 2])
        speed = rng.choice([8.33, 11.11, 13.89])
        priority = rng.choice([1, 2, 3])
        one_way[i] = style_rng.random() < style.one_way_share
        width_m = style_rng.choice(style.lane_widths_m) if style.lane_widths_m else None
        if style.speeds_mps:
            speed = style_rng.choice(style.speeds_mps)
        for a, b in pairwise(line):
            for u, v in ((a, b),) if one_way[i] else ((a, b), (b, a)):
                edges.append(
                    edge_xml(
                        f"{u}_{v}", u, v, lanes, speed, priority=priority, lane_width_m=width_m
                    )
                )
    flows = []
    for i, line in enumerate(lines):  # traffic along every street, each way it runs
        for path in (line,) if one_way[i] else (line, line[::-1]):
            first, last = f"{path[0]}_{path[1]}", f"{path[-2]}_{path[-1]}"
            flows.append(flow_xml(f"{path[0]}_to_{path[-1]}", first, last, 120))
    args = ["--tls.green.time 25", "--tls.allred.time 2", "--junctions.corner-detail 5"]
    demand = {"": [CAR_VTYPE, *flows]}
    if style.crosswalks:
        args += ["--sidewalks.guess", "--crossings.guess"]
        demand[".ped"] = [walk_xml(line, one_way[i], style.walk_period_s) for i, line in
                          enumerate(lines)]  # fmt: skip
    return write_net_sources(name, nodes, edges, args, demand)


def walk_xml(line: list[str], one_way: bool, period_s: float) -> str:
    """People walking a street's sidewalks end to end, each way; on their way they cross the
    side streets at the crosswalks. A one-way street's edges run one way only, and a walk
    follows the edges, so its people walk that way (sidewalks serve both directions)."""
    first, last = f"{line[0]}_{line[1]}", f"{line[-2]}_{line[-1]}"
    ways = [(first, last)]
    if not one_way:
        ways.append((f"{line[-1]}_{line[-2]}", f"{line[1]}_{line[0]}"))
    return "\n".join(
        f'    <personFlow id="walk_{a}_{b}" begin="0" end="3600" period="{period_s:g}">\n'
        f'        <walk from="{a}" to="{b}"/>\n'
        "    </personFlow>"
        for a, b in ways
    )


def town_a() -> dict[str, str]:
    return procedural_town("town_a", 11, 4, 3)


def town_b() -> dict[str, str]:
    return procedural_town("town_b", 12, 3, 4)


def town_c() -> dict[str, str]:
    """Kept for validation: no training episode is drawn on it."""
    return procedural_town("town_c", 13, 4, 4)


# One-way streets and lanes of 2.8-3.5 m, as real city maps have them.
MIXED_STREETS = StreetStyle(one_way_share=0.4, lane_widths_m=(2.8, 3.0, 3.2, 3.5))


def town_d() -> dict[str, str]:
    return procedural_town("town_d", 14, 4, 3, MIXED_STREETS)


def town_e() -> dict[str, str]:
    return procedural_town("town_e", 15, 3, 4, MIXED_STREETS)


def town_f() -> dict[str, str]:
    """Kept for validation, as town_c."""
    return procedural_town("town_f", 16, 4, 4, MIXED_STREETS)


# Sidewalks and a crosswalk on every arm of every junction, as on real city maps, and few
# people on them: most crosswalks a car meets are empty. Seeds whose draw gives 5 or more
# signals: crosswalks in front of a signal's stop line are what these towns are for.
CROSSWALK_STREETS = StreetStyle(crosswalks=True, walk_period_s=90.0)


def town_g() -> dict[str, str]:
    return procedural_town("town_g", 20, 4, 3, CROSSWALK_STREETS)


def town_h() -> dict[str, str]:
    return procedural_town("town_h", 21, 3, 4, CROSSWALK_STREETS)


def town_i() -> dict[str, str]:
    """Kept for validation, as town_c."""
    return procedural_town("town_i", 19, 4, 4, CROSSWALK_STREETS)


# The crosswalk towns' streets with blocks twice as long, all at 50 km/h, as on a
# city's main roads: in town_g..i the expert seldom nears 50 km/h between two junctions (free
# road at a 50 km/h limit: median 0.80 of it), so the data held few cars keeping a main road's
# speed after a junction. Seeds chosen for 7 or more signals (town_g..i: 5 or more).
AVENUE_STREETS = replace(CROSSWALK_STREETS, block_scale=2.0, speeds_mps=(13.89,))


def town_j() -> dict[str, str]:
    return procedural_town("town_j", 31, 4, 3, AVENUE_STREETS)


def town_k() -> dict[str, str]:
    return procedural_town("town_k", 44, 3, 4, AVENUE_STREETS)


def town_l() -> dict[str, str]:
    """Kept for validation, as town_c."""
    return procedural_town("town_l", 23, 4, 4, AVENUE_STREETS)


NETWORKS = (grid_signalized, two_way_stop_straight, two_way_stop_curved, curves,
            signalized_intersection, straight_road, town_a, town_b, town_c,
            town_d, town_e, town_f, town_g, town_h, town_i,
            town_j, town_k, town_l)  # fmt: skip


def generate_all(out_dir: Path) -> list[Path]:
    """Write every network's source folder under ``out_dir``; returns the files written."""
    written: list[Path] = []
    for make in NETWORKS:
        for rel, text in make().items():
            path = out_dir / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
            written.append(path)
    return written


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=Path(__file__).resolve().parent / "src")
    for path in generate_all(parser.parse_args().out):
        print(path)
