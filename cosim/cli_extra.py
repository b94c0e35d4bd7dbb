"""Sub-commands beyond run and bench, registered in one place so cli.py stays small."""

from __future__ import annotations

import argparse

COMMANDS: dict[str, str] = {}


def add_commands(sub: argparse._SubParsersAction) -> None:
    return None


def dispatch(args: argparse.Namespace) -> int:
    raise SystemExit(f"cosim: unknown command {args.command}")
