"""Argument types for the command line: each refuses a bad value with a message naming what is
expected, so argparse reports it against the option (exit 2) before anything runs."""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable
from pathlib import Path

SEED_MAX = 2**31 - 1  # SUMO's --seed is a signed 32-bit integer
MAX_WORKERS = 1024
MAX_TIMEOUT_S = 1e6  # about 11 days: beyond it the limit is no limit (and overflows timers)


def int_in(lo: int, hi: int) -> Callable[[str], int]:
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"expected an integer in [{lo}, {hi}], got {value}")
        return value

    parse.__name__ = "integer"
    return parse


def float_in(lo: float, hi: float, lo_open: bool = True) -> Callable[[str], float]:
    """A finite number in (lo, hi] ([lo, hi] with lo_open False)."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        above = value > lo if lo_open else value >= lo
        if not (math.isfinite(value) and above and value <= hi):
            bracket = "(" if lo_open else "["
            raise argparse.ArgumentTypeError(
                f"expected a finite number in {bracket}{lo:g}, {hi:g}], got {text!r}"
            )
        return value

    parse.__name__ = "number"
    return parse


def path(text: str) -> Path:
    """A file or folder name: never empty (Path('') would be the working folder)."""
    if not text.strip():
        raise argparse.ArgumentTypeError(f"expected a file or folder name, got {text!r}")
    return Path(text)


path.__name__ = "path"

seed = int_in(0, SEED_MAX)
workers = int_in(0, MAX_WORKERS)
timeout_s = float_in(0.0, MAX_TIMEOUT_S)
