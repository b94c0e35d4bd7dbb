"""The arguments of each `cosim` command the harness owns (the learned agent's are in
`agent.cli_args`); `cosim.cli.command_line.COMMANDS` names which function serves which command.
Nothing here imports more than argparse and the argument types, so `cosim --help` starts fast."""

from __future__ import annotations

import argparse
from pathlib import Path

from cosim.cli import arg_types
from cosim.cli.options import add_agent, add_only, add_out, add_scenarios, add_seed, add_workers

MAX_BENCH_ACTORS = 2000  # cosim.bench.traffic.MAX_ACTORS: the grid holds about 3,500 cars
BENCH_LOOP_TICKS = 300  # cosim.bench.loop.BENCH_LOOP_TICKS (not imported: it loads SUMO)
MIN_PX, MAX_PX = 32, 4096  # `cosim render --px`
MIN_M_PER_PX = 1e-3  # `cosim render --m-per-px`: a 4096 px frame then spans 4 m
THROUGH_KINDS = ("signals", "stop_signs", "turns", "any")  # cosim.scenario.generate's
MAX_ROUTE_M = 100_000.0  # an ego's depart_pos_m is at most this too


def run(p: argparse.ArgumentParser) -> None:
    add_scenarios(p)
    add_only(p)
    add_agent(p, help="agent(s) overriding the file's (comma separated)")
    add_out(p, default=Path("out"), help="output folder (default: out)")
    add_seed(p, help="override every variation's seed")
    add_workers(p, help="worker processes, one SUMO each (default: CPU count; 0: in this process)")
    p.add_argument(
        "--variation-timeout",
        type=arg_types.timeout_s,
        default=None,
        metavar="S",
        help="wall limit per variation (default: max(120, 4 x (warmup_s + duration_s)))",
    )
    p.add_argument(
        "--ray",
        nargs="?",
        const="",
        default=None,
        metavar="ADDRESS",
        help="run jobs as Ray tasks on the cluster at ADDRESS (none: a local Ray instance)",
    )
    p.add_argument("--resume", action="store_true", help="skip variations already complete")
    p.add_argument("--video", action="store_true", help="write an mp4 per variation")
    p.add_argument(
        "--record-traffic",
        action="store_true",
        help="write each run's traffic as runs/AGENT/VARIATION/traffic.fcd.xml (for replay)",
    )
    p.add_argument(
        "--baseline", type=arg_types.path, default=None, help="compare with an older results.json"
    )
    p.add_argument("--junit", type=arg_types.path, default=None, help="write JUnit XML here")
    p.add_argument("--no-report", action="store_true", help="skip the HTML report")
    p.add_argument(
        "--check",
        action="store_true",
        help="validate the file, agents, weights and outputs, then exit (0: valid; runs nothing)",
    )


def render(p: argparse.ArgumentParser) -> None:
    add_scenarios(p)
    add_only(p, required=True)
    which = p.add_mutually_exclusive_group()
    tick = arg_types.int_in(0, 10**6)
    which.add_argument("--tick", type=tick, default=None, help="render this tick only")
    every = arg_types.int_in(1, 10**6)
    which.add_argument("--every", type=every, default=None, help="render every N-th tick")
    add_out(p, default=Path("out/render"), help="output folder (default: out/render)")
    add_agent(p, many=False, help="the agent overriding the file's")
    add_seed(p, help="override every variation's seed")
    px = arg_types.int_in(MIN_PX, MAX_PX)
    p.add_argument(
        "--px",
        type=px,
        default=None,
        help="draw the frame at this size in pixels (square; default: the policy's own "
        "frame where it draws one, else 400)",
    )
    # finer than a millimetre a pixel the frame's transform overflows (1e-320: NaN pixels)
    m_per_px = arg_types.float_in(MIN_M_PER_PX, 10.0, lo_open=False)
    p.add_argument(
        "--m-per-px",
        type=m_per_px,
        default=None,
        help="... and this ground sampling (default: the policy's, else 0.2 m/px)",
    )


def bench(p: argparse.ArgumentParser) -> None:
    p.add_argument("what", choices=["loop", "raster", "model"])
    p.add_argument("--json", action="store_true", help="end with one JSON line")
    p.add_argument(
        "--ticks",
        type=arg_types.int_in(1, 10**6),
        default=None,
        help=f"loop: ticks driven (default: {BENCH_LOOP_TICKS})",
    )
    p.add_argument(
        "--actors",
        type=arg_types.int_in(1, MAX_BENCH_ACTORS),
        default=None,
        metavar="N",
        help=f"loop: N background cars on the grid instead of its flows (1 to {MAX_BENCH_ACTORS})",
    )
    add_agent(
        p,
        many=False,
        help="loop: the agent driving the ego (default: idm; chauffeurnet: the shipped driver)",
    )


def generate(p: argparse.ArgumentParser) -> None:
    p.add_argument("net", help="SUMO network (.net.xml or .net.xml.gz; sumo://REL inside SUMO)")
    p.add_argument("--count", type=int, required=True, help="number of routes (1 to 10000)")
    add_seed(p, default=1, help="random seed (routes and traffic; default: 1)")
    add_out(p, required=True, help="scenario file to write (.toml)")
    p.add_argument("--through", choices=THROUGH_KINDS, default="signals",
                   help="kind of junction every route passes (default: signals)")  # fmt: skip
    length_m = arg_types.float_in(0.0, MAX_ROUTE_M)
    p.add_argument("--min-length-m", type=length_m, default=150.0, help="shortest route (m)")
    p.add_argument("--max-length-m", type=length_m, default=800.0, help="longest route (m)")
    period_s = arg_types.float_in(0.1, 3600.0, lo_open=False)  # traffic.random.period_s's
    p.add_argument("--traffic-period-s", type=period_s, default=3.0,
                   help="one random background trip every this many seconds")  # fmt: skip
    p.add_argument("--no-expert-check", dest="expert_check", action="store_false",
                   help="keep routes without running SUMO's own driver on them first")  # fmt: skip
    p.add_argument("--prefix", default=None,
                   help="scenario names start with this (default: the net stem)")  # fmt: skip


def net(p: argparse.ArgumentParser) -> None:
    net_sub = p.add_subparsers(dest="net_command", required=True)
    q = net_sub.add_parser(
        "from-osm", help="build a SUMO network for driving tests from an OpenStreetMap file"
    )
    osm_help = "OpenStreetMap XML file (.osm, .osm.xml, .osm.gz)"
    q.add_argument("osm", type=arg_types.path, help=osm_help)
    add_out(q, required=True, help="network to write (NAME.net.xml)")


def run_folder(p: argparse.ArgumentParser) -> None:
    """`cosim report DIR`, `cosim ablation DIR`."""
    p.add_argument("dir", type=arg_types.path, help="a run folder holding results.json")


def diff(p: argparse.ArgumentParser) -> None:
    p.add_argument("baseline", type=arg_types.path, help="the older results.json (A)")
    p.add_argument("current", type=arg_types.path, help="the newer results.json (B)")
