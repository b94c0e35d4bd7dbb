"""Options that several commands share: one helper each, so an option that means the same is
spelled, typed and checked the same in every command (`--only` takes the same repeatable glob
patterns in `cosim run` and `cosim render`)."""

from __future__ import annotations

import argparse
from pathlib import Path

from cosim.cli import arg_types


def add_scenarios(p: argparse.ArgumentParser) -> None:
    p.add_argument("scenarios", type=arg_types.path, help="scenario file (TOML)")


def add_only(p: argparse.ArgumentParser, required: bool = False) -> None:
    """--only GLOB, repeatable: the variations whose name matches one of the patterns
    (`fnmatch`, case-sensitive; a plain name matches itself)."""
    p.add_argument(
        "--only",
        action="append",
        default=[],
        required=required,
        metavar="GLOB",
        help="only the variations whose name matches (glob, repeatable)",
    )


def add_agent(
    p: argparse.ArgumentParser, default: str | None = None, many: bool = True, help: str = ""
) -> None:
    """--agent: a registered name (NAME[:WEIGHTS]), FILE.py:ATTR or package.module:ATTR;
    with `many`, several separated by commas."""
    metavar = "NAME[:WEIGHTS][,NAME...]" if many else "NAME[:WEIGHTS]"
    p.add_argument("--agent", default=default, metavar=metavar, help=help or "the agent")


def add_seed(p: argparse.ArgumentParser, default: int | None = None, help: str = "") -> None:
    p.add_argument("--seed", type=arg_types.seed, default=default, help=help or "override the seed")


def add_workers(
    p: argparse.ArgumentParser, default: int | None = None, least: int = 0, help: str = ""
) -> None:
    p.add_argument(
        "--workers",
        type=arg_types.int_in(least, arg_types.MAX_WORKERS),
        default=default,
        metavar="N",
        help=help or "worker processes",
    )


def add_out(
    p: argparse.ArgumentParser,
    default: Path | None = None,
    required: bool = False,
    help: str = "",
) -> None:
    p.add_argument(
        "--out",
        type=arg_types.path,
        default=default,
        required=required,
        help=help or "output folder",
    )
