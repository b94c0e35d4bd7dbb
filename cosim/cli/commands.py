"""Sub-commands beyond run and bench, registered in one place so cli.py stays small.

cosim report DIR          write DIR/report.html from DIR/results.json
cosim diff A.json B.json  what got worse / better in B against A (exit 1 if B regressed)
cosim ablation DIR        write DIR/ablation.png and .html: the paper's model ablation beside ours
cosim net from-osm F.osm  build a SUMO network for driving tests from OpenStreetMap data
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

COMMANDS: dict[str, str] = {
    "report": "write DIR/report.html (outcome pies, driving score, events) from DIR/results.json",
    "diff": "compare two results.json files; exit 1 if the second regressed against the first",
    "ablation": "write DIR/ablation.png and DIR/ablation.html: the paper's model-ablation pies "
    "beside ours, from DIR/results.json",
}


def add_commands(sub: argparse._SubParsersAction) -> None:
    from agent.cli_args import add_eval_parser, add_train_parser  # no torch here
    from agent.datagen import add_datagen_parser
    from cosim.results.render import add_render_parser
    from cosim.scenario.generate import add_generate_parser
    from cosim.sumo.netimport import add_net_parser

    add_datagen_parser(sub)
    add_render_parser(sub)
    add_generate_parser(sub)
    add_train_parser(sub)
    add_eval_parser(sub)
    add_net_parser(sub)
    p = sub.add_parser("report", help=COMMANDS["report"])
    p.add_argument("dir", type=Path, help="a run folder holding results.json")
    p = sub.add_parser("diff", help=COMMANDS["diff"])
    p.add_argument("baseline", type=Path, help="the older results.json (A)")
    p.add_argument("current", type=Path, help="the newer results.json (B)")
    p = sub.add_parser("ablation", help=COMMANDS["ablation"])
    p.add_argument("dir", type=Path, help="a run folder holding results.json")


def _checked_results(folder: Path, role: str) -> tuple[Path, dict]:
    """FOLDER/results.json (or FOLDER itself when it is a file), checked, and its folder
    writable: one ConfigError otherwise."""
    from cosim.results.regression import load_checked
    from cosim.results.results_file import RESULTS_FILE
    from cosim.scenario.tomlschema import ConfigError
    from cosim.scenario.validate import check_outputs

    if not folder.exists():
        raise ConfigError(f"{folder}: no such run folder")
    source = folder / RESULTS_FILE if folder.is_dir() else folder
    doc = load_checked(source)
    check_outputs(source.parent, role)
    return source, doc


def _report(args: argparse.Namespace) -> int:
    from cosim.results.report import write_report

    source, doc = _checked_results(args.dir, "report folder")
    print(f"report: {write_report(source.parent, doc)}")
    return 0


def _ablation(args: argparse.Namespace) -> int:
    from cosim.results.report.model_ablation import write_ablation

    source, doc = _checked_results(args.dir, "ablation folder")
    for path in write_ablation(source.parent, doc, source):
        print(f"ablation: {path}")
    return 0


def _diff(args: argparse.Namespace) -> int:
    from rich.console import Console

    from cosim.results.regression import compare_files, print_comparison

    comparison = compare_files(args.baseline, args.current)
    print_comparison(comparison, Console(file=sys.stdout, width=160), str(args.baseline))
    return 1 if comparison.regressed else 0


def _check_learning_inputs(args: argparse.Namespace, weights: list[Path], full: bool) -> None:
    """--data a folder, --out writable, weights loadable as tensors only (and, `full`, fitting
    their sidecar's model): refused before any training or evaluation starts."""
    from agent.checkpoint import WeightsError, load_model, load_state  # imports torch
    from cosim.scenario.tomlschema import ConfigError
    from cosim.scenario.validate import check_outputs

    if not args.data.is_dir():
        raise ConfigError(f"--data {args.data}: no such folder (expected a `cosim datagen` one)")
    check_outputs(args.out, "--out")
    for path in weights:
        if not path.is_file():
            raise ConfigError(f"{path}: weights file not found")
        try:
            load_model(path) if full else load_state(path)
        except WeightsError as exc:
            raise ConfigError(str(exc)) from exc


def _train(args: argparse.Namespace) -> int:
    from agent.config import TRAIN_PRESETS
    from agent.train import train_command  # imports torch
    from cosim.scenario.tomlschema import ConfigError

    if args.preset.upper() not in TRAIN_PRESETS:
        known = ", ".join(p.lower() for p in TRAIN_PRESETS)
        raise ConfigError(f"--preset {args.preset}: expected one of {known}")
    _check_learning_inputs(args, [args.init] if args.init is not None else [], full=False)
    return train_command(args)


def _eval_open_loop(args: argparse.Namespace) -> int:
    from agent.eval_open_loop import eval_command  # imports torch

    _check_learning_inputs(args, list(args.weights), full=True)
    return eval_command(args)


def _datagen(args: argparse.Namespace) -> int:
    from agent.datagen import datagen_command

    return datagen_command(args)


def _render(args: argparse.Namespace) -> int:
    from cosim.results.render import render_command

    return render_command(args)


def _generate(args: argparse.Namespace) -> int:
    from cosim.scenario.generate import generate_command

    return generate_command(args)


def _net(args: argparse.Namespace) -> int:
    from cosim.sumo.netimport import net_command

    return net_command(args)


def dispatch(args: argparse.Namespace) -> int:
    handlers = {
        "report": _report,
        "diff": _diff,
        "ablation": _ablation,
        "datagen": _datagen,
        "render": _render,
        "generate": _generate,
        "train": _train,
        "eval-open-loop": _eval_open_loop,
        "net": _net,
    }
    if args.command not in handlers:
        raise SystemExit(f"cosim: unknown command {args.command}")
    return handlers[args.command](args)
