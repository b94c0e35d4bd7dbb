"""Background traffic of a chosen size for `cosim bench loop --actors N`.

N cars are put on the network at once at the start (SUMO inserts each at a random free spot
of its first edge, on its freest lane, from standstill), each on a random walk through the
network long enough to keep it there for the whole run: no U-turns and no edge that leads out
of the network, so the count stays N while the loop is timed (the bench reports the count it
saw). Starting edges are drawn in proportion to their lane length, so the cars spread evenly;
the ego's first edge is left free for the ego.
"""

from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from cosim.world.roadmap import RoadMap

MAX_ACTORS = 2000  # the 4x4 grid's 26 km of lanes hold about 3,500 cars bumper to bumper
CAR_VTYPE = (
    '<vType id="bench_car" vClass="passenger" length="4.5" accel="2.6" decel="4.5" '
    'sigma="0.5" speedDev="0.1"/>'
)


def _drivable_edges(roadmap: RoadMap) -> list:
    return [
        e for e in roadmap.net.getEdges() if e.getFunction() != "internal" and e.allows("passenger")
    ]


def _onward(edge) -> list:  # noqa: ANN001 (sumolib edges carry no type hints)
    """Edges a car can take after `edge`: no U-turn, and not one that only leads out."""
    out = []
    for nxt in edge.getOutgoing():
        if not nxt.allows("passenger") or nxt.getToNode() == edge.getFromNode():
            continue
        if not any(n.allows("passenger") for n in nxt.getOutgoing()):
            continue  # an exit: the car would leave the network
        out.append(nxt)
    return sorted(out, key=lambda e: e.getID())


def random_walks(
    roadmap: RoadMap, count: int, min_length_m: float, seed: int, avoid_edges: tuple[str, ...]
) -> list[list[str]]:
    """`count` routes (edge ids), each a random walk of at least min_length_m (shorter only
    where a walk meets a dead end)."""
    rng = np.random.default_rng(seed)
    edges = sorted(_drivable_edges(roadmap), key=lambda e: e.getID())
    starts = [e for e in edges if e.getID() not in avoid_edges and _onward(e)]
    if not starts:
        raise ValueError(f"{roadmap.path}: no edge to start background cars on")
    weight = np.array([e.getLength() * e.getLaneNumber() for e in starts])
    first = rng.choice(len(starts), size=count, p=weight / weight.sum())
    onward = {e.getID(): _onward(e) for e in edges}
    routes = []
    for k in first:
        edge = starts[int(k)]
        route, length_m = [edge.getID()], edge.getLength()
        while length_m < min_length_m and onward[edge.getID()]:
            options = onward[edge.getID()]
            edge = options[int(rng.integers(len(options)))]
            route.append(edge.getID())
            length_m += edge.getLength()
        routes.append(route)
    return routes


def write_background(
    roadmap: RoadMap,
    count: int,
    out_dir: Path,
    min_length_m: float,
    seed: int,
    avoid_edges: tuple[str, ...] = (),
) -> Path:
    """A SUMO route file of `count` cars departing at 0 s on random walks (see module doc)."""
    if not 1 <= count <= MAX_ACTORS:
        raise ValueError(f"background cars: expected 1 to {MAX_ACTORS}, got {count}")
    routes = random_walks(roadmap, count, min_length_m, seed, avoid_edges)
    lines = ["<routes>", f"    {CAR_VTYPE}"]
    for i, route in enumerate(routes):
        lines.append(
            f'    <vehicle id="bench{i}" type="bench_car" depart="0.00" departLane="free" '
            f'departPos="random_free" departSpeed="0">'
            f"<route edges={quoteattr(' '.join(route))}/></vehicle>"
        )
    lines.append("</routes>")
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"background_{count}.rou.xml"
    path.write_text("\n".join(lines) + "\n")
    return path
