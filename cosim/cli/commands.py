"""The handlers of the commands that have no module of their own: `cosim report`, `diff`,
`ablation`, and the input checks of `cosim train` and `eval-open-loop` before the learned
agent's code (torch) runs. `cosim.cli.command_line.COMMANDS` names them."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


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


def report(args: argparse.Namespace) -> int:
    from cosim.results.report import write_report

    source, doc = _checked_results(args.dir, "report folder")
    print(f"report: {write_report(source.parent, doc)}")
    return 0


def ablation(args: argparse.Namespace) -> int:
    from cosim.results.report.model_ablation import write_ablation

    source, doc = _checked_results(args.dir, "ablation folder")
    for path in write_ablation(source.parent, doc, source):
        print(f"ablation: {path}")
    return 0


def diff(args: argparse.Namespace) -> int:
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


def train(args: argparse.Namespace) -> int:
    from agent.config import TRAIN_PRESETS
    from agent.train import train_command  # imports torch
    from cosim.scenario.tomlschema import ConfigError

    if args.preset.upper() not in TRAIN_PRESETS:
        known = ", ".join(p.lower() for p in TRAIN_PRESETS)
        raise ConfigError(f"--preset {args.preset}: expected one of {known}")
    _check_learning_inputs(args, [args.init] if args.init is not None else [], full=False)
    return train_command(args)


def eval_open_loop(args: argparse.Namespace) -> int:
    from agent.eval_open_loop import eval_command  # imports torch

    _check_learning_inputs(args, list(args.weights), full=True)
    return eval_command(args)
