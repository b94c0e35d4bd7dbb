"""The `cosim` command line."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from cosim.cli import arg_types

MAX_BENCH_ACTORS = 2000  # cosim.bench.traffic.MAX_ACTORS: the grid holds about 3,500 cars


def _add_run(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="run a scenario suite in closed loop")
    p.add_argument("scenarios", type=Path, help="scenario file (TOML)")
    p.add_argument(
        "--only",
        action="append",
        default=[],
        metavar="GLOB",
        help="run only variations whose name matches (repeatable)",
    )
    p.add_argument(
        "--agent",
        default=None,
        metavar="NAME[:WEIGHTS][,NAME...]",
        help="agent(s) overriding the file's (comma separated)",
    )
    p.add_argument("--out", type=Path, default=Path("out"), help="output folder (default: out)")
    p.add_argument(
        "--seed", type=arg_types.seed, default=None, help="override every variation's seed"
    )
    p.add_argument(
        "--workers",
        type=arg_types.workers,
        default=None,
        metavar="N",
        help="worker processes, one SUMO each (default: CPU count; 0: in this process)",
    )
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
    p.add_argument("--baseline", type=Path, default=None, help="compare with an older results.json")
    p.add_argument("--junit", type=Path, default=None, help="write JUnit XML here")
    p.add_argument("--no-report", action="store_true", help="skip the HTML report")
    p.add_argument(
        "--check",
        action="store_true",
        help="validate the file, agents, weights and outputs, then exit (0: valid; runs nothing)",
    )


def _add_bench(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="benchmarks: loop, raster, model")
    p.add_argument("what", choices=["loop", "raster", "model"])
    p.add_argument("--json", action="store_true", help="end with one JSON line")
    p.add_argument("--ticks", type=arg_types.int_in(1, 10**6), default=300)
    p.add_argument(
        "--actors",
        type=arg_types.int_in(1, MAX_BENCH_ACTORS),
        default=None,
        metavar="N",
        help=f"loop: N background cars on the grid instead of its flows (1 to {MAX_BENCH_ACTORS})",
    )
    p.add_argument(
        "--agent",
        default="idm",
        metavar="NAME[:WEIGHTS]",
        help="loop: the agent driving the ego (default: idm; chauffeurnet: the shipped driver)",
    )


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="cosim", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    _add_run(sub)
    _add_bench(sub)
    from cosim.cli import commands

    commands.add_commands(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    from cosim.scenario.tomlschema import ConfigError

    try:
        if args.command == "run":
            from cosim.suite.run import run_suite_command

            return run_suite_command(args)
        if args.command == "bench":
            from cosim.bench.command import bench_command

            return bench_command(args)
        from cosim.cli import commands

        return commands.dispatch(args)
    except ConfigError as exc:
        print(f"cosim: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("cosim: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
