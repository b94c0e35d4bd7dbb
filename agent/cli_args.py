"""Argument parsers of the learning commands, free of torch so the CLI starts fast."""

from __future__ import annotations

import argparse
from pathlib import Path

from cosim.cli import arg_types as cli_types

_count = cli_types.int_in(1, 10**9)
_threads = cli_types.int_in(1, 256)
_emphasis = cli_types.float_in(0.0, 1000.0)


def add_train_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("train", help="train ChauffeurNet on datagen episodes")
    p.add_argument("--preset", default="m4", help="paper model M0..M4 (default m4)")
    p.add_argument("--data", type=Path, required=True, help="a `cosim datagen` folder")
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--model", choices=["default", "paper"], default="default")
    p.add_argument("--steps", type=_count, default=2000)
    p.add_argument(
        "--minutes",
        type=cli_types.float_in(0.0, 1e6),
        default=None,
        help="stop after this wall time",
    )
    p.add_argument("--batch", type=cli_types.int_in(1, 4096), default=16)
    p.add_argument("--lr", type=cli_types.float_in(0.0, 10.0), default=1e-3)
    p.add_argument("--seed", type=cli_types.seed, default=0)
    p.add_argument("--threads", type=_threads, default=2, help="torch threads for the model")
    p.add_argument(
        "--loader-workers",
        type=cli_types.int_in(0, 64),
        default=1,
        help="processes rendering examples",
    )
    p.add_argument("--checkpoint-every", type=_count, default=100)
    p.add_argument("--resume", action="store_true", help="continue from OUT/last.pt")
    p.add_argument(
        "--init",
        type=Path,
        default=None,
        help="start from these weights (fine-tuning: step 0, a fresh lr schedule)",
    )
    p.add_argument(
        "--emphasis",
        type=_emphasis,
        default=1.0,
        help="draw ticks whose future brakes, starts or turns this many times as often",
    )
    p.add_argument(
        "--junction-emphasis",
        type=_emphasis,
        default=1.0,
        help="draw ticks 40 m before a signal's or stop sign's line this many times as often",
    )
    p.add_argument(
        "--start-emphasis",
        type=_emphasis,
        default=1.0,
        help="draw ticks where the ego drives off after a stand (on green, after a stop sign, "
        "behind a queue) this many times as often",
    )
    p.add_argument(
        "--interaction-emphasis",
        type=float,
        default=1.0,
        help="draw ticks with a vehicle close ahead, or a future off the route centre "
        "(following, braking for or passing a car) this many times as often",
    )


def add_eval_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("eval-open-loop", help="open-loop L2 waypoint errors on held-out data")
    p.add_argument(
        "--weights",
        type=Path,
        required=True,
        action="append",
        help="weights to evaluate (repeatable: one bar group each)",
    )
    p.add_argument("--data", type=Path, required=True, help="a `cosim datagen` folder")
    p.add_argument("--out", type=Path, required=True, help="folder for the JSON and the plot")
    p.add_argument("--split", default="val")
    p.add_argument("--examples", type=_count, default=400, help="examples per set")
    p.add_argument("--seed", type=cli_types.seed, default=0)
    p.add_argument("--threads", type=_threads, default=2)
