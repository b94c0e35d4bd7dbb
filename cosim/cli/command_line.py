"""The `cosim` command line: one table of every command, its help line, the function that adds
its arguments and its handler.

Both functions are named as "module:function" and imported only when used: building the parser
imports argparse and the argument types (`cosim.cli.arguments`, `agent.cli_args`, none of them
torch), and a command loads its own code alone, so `cosim --help` and `cosim run` never import
torch. Options that several commands share come from `cosim.cli.options`.
"""

from __future__ import annotations

import argparse
import atexit
import importlib
import os
import re
import sys
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Command:
    name: str
    help: str
    arguments: str  # "module:function(parser)"
    handler: str  # "module:function(args) -> exit status"


COMMANDS: tuple[Command, ...] = (
    Command(
        "run",
        "run a scenario suite in closed loop",
        "cosim.cli.arguments:run",
        "cosim.suite.run:run_suite_command",
    ),
    Command(
        "render",
        "write the input frames (npy) and montages (png) the policy sees in chosen variations",
        "cosim.cli.arguments:render",
        "cosim.results.render:render_command",
    ),
    Command(
        "report",
        "write DIR/report.html (outcome pies, driving score, events) from DIR/results.json",
        "cosim.cli.arguments:run_folder",
        "cosim.cli.commands:report",
    ),
    Command(
        "diff",
        "compare two results.json files; exit 1 if the second regressed against the first",
        "cosim.cli.arguments:diff",
        "cosim.cli.commands:diff",
    ),
    Command(
        "ablation",
        "write DIR/ablation.png and DIR/ablation.html: the paper's model-ablation pies beside "
        "ours, from DIR/results.json",
        "cosim.cli.arguments:run_folder",
        "cosim.cli.commands:ablation",
    ),
    Command(
        "generate",
        "write a scenario file of random routes on a network (a regression suite)",
        "cosim.cli.arguments:generate",
        "cosim.scenario.generate:generate_command",
    ),
    Command(
        "net",
        "road networks: import from OpenStreetMap",
        "cosim.cli.arguments:net",
        "cosim.sumo.netimport:net_command",
    ),
    Command(
        "bench",
        "benchmarks: loop, raster, model",
        "cosim.cli.arguments:bench",
        "cosim.bench.command:bench_command",
    ),
    Command(
        "datagen",
        "log expert episodes for training",
        "agent.cli_args:datagen",
        "cosim.cli.commands:datagen",
    ),
    Command(
        "train",
        "train ChauffeurNet on datagen episodes",
        "agent.cli_args:train",
        "cosim.cli.commands:train",
    ),
    Command(
        "average-weights",
        "average the parameters of fine-tunes of the same weights into one driver",
        "agent.cli_args:average_weights",
        "cosim.cli.commands:average_weights",
    ),
    Command(
        "eval-open-loop",
        "open-loop L2 waypoint errors on held-out data",
        "agent.cli_args:eval_open_loop",
        "cosim.cli.commands:eval_open_loop",
    ),
)


def _function(reference: str) -> Callable[..., Any]:
    module, _, name = reference.partition(":")
    return getattr(importlib.import_module(module), name)


# A value that begins with a dash and a digit or a point ("-1,2", "-1e3", "-.5"): argparse takes
# only plain negative numbers for values and would say "expected one argument" of the option
# instead of letting the option's own check name what is wrong. No cosim option looks like one.
_NEGATIVE_VALUE = re.compile(r"^-\.?\d")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="cosim", description="closed-loop driving evaluation")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for command in COMMANDS:
        p = sub.add_parser(command.name, help=command.help, description=command.help)
        p._negative_number_matcher = _NEGATIVE_VALUE  # argparse's own hook (3.10-3.13)
        _function(command.arguments)(p)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    code = _run(argv)
    if argv is None:  # the `cosim` command itself (a caller passing argv goes on running)
        _end_without_waiting_for_threads(code)
    return code


def _end_without_waiting_for_threads(code: int) -> None:
    """Exit now when threads a policy started are still running: Python would wait for them
    at exit, and a policy's worker thread that never ends made a finished `cosim run
    --workers 0` (or `render`, `bench loop`) hang with its results written."""
    left = [t for t in threading.enumerate() if t.is_alive() and not t.daemon]
    left = [t for t in left if t is not threading.main_thread()]
    if not left:
        return
    names = ", ".join(t.name for t in left[:3]) + (", ..." if len(left) > 3 else "")
    print(
        f"cosim: {len(left)} thread(s) started by the policy still running ({names}): "
        "not waiting for them",
        file=sys.stderr,
    )
    atexit._run_exitfuncs()  # what exit would run, then leave without joining the threads
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


def _run(argv: Sequence[str] | None) -> int:
    args = build_parser().parse_args(argv)
    from cosim.scenario.tomlschema import ConfigError, one_line

    handler = next(c.handler for c in COMMANDS if c.name == args.command)
    try:
        return _function(handler)(args)
    except ConfigError as exc:
        print(f"cosim: error: {one_line(str(exc))}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("cosim: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
