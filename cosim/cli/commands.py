"""The handlers of the commands that have no module of their own: `cosim report`, `diff`,
`ablation`, and the input checks of `cosim train`, `eval-open-loop` and `datagen` before the
learned agent's code runs. `cosim.cli.command_line.COMMANDS` names them."""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

INDEX_FILE = "index.jsonl"  # agent.datagen's: one JSON line per episode
# What agent.datagen writes on each index line and the training reads back, with its type.
INDEX_FIELDS: dict[str, tuple[type, str]] = {
    "episode": (str, "a string"),
    "file": (str, "a string"),
    "split": (str, "a string"),
    "ticks": (int, "an integer"),
}
# An index is read whole: a line is some 700 bytes, a million episodes (datagen's most) 700 MiB.
MAX_INDEX_BYTES = 1024 * 2**20
MAX_EMPHASIS = 1000.0  # agent.cli_args' bound on the other --*-emphasis options
# The files each learning command writes in its --out folder (agent.train, agent.eval_open_loop):
# checked free before the work, so that no folder in their place fails it half-way.
# Weights go through NAME.pt.tmp (agent.checkpoint.save_checkpoint), so that name is one too.
TRAIN_OUTPUTS = (
    "last.pt", "last.pt.tmp", "last.json", "model.pt", "model.pt.tmp", "model.json",
    "train_log.csv",
)  # fmt: skip
# The weights --keep-checkpoints keeps (agent.train): OUT/checkpoints[/ema]/step_NNNNNN.pt.
KEPT_CHECKPOINT = re.compile(r"step_(\d{6,})\.(pt|pt\.tmp|json)")
EVAL_OUTPUTS = ("open_loop.json", "open_loop.md", "open_loop.png")


def _checked_results(
    folder: Path, role: str, outputs: Callable[[Path, dict], list[Path]]
) -> tuple[Path, dict]:
    """FOLDER/results.json (or FOLDER itself when it is a file), checked, and its folder
    writable with room for `outputs(folder, doc)`: one ConfigError otherwise."""
    from cosim.results.regression import load_checked
    from cosim.results.results_file import RESULTS_FILE
    from cosim.scenario.tomlschema import ConfigError
    from cosim.scenario.validate import check_outputs

    if not folder.exists():
        raise ConfigError(f"{folder}: no such run folder")
    source = folder / RESULTS_FILE if folder.is_dir() else folder
    doc = load_checked(source)
    check_outputs(source.parent, role, outputs(source.parent, doc))
    return source, doc


def report(args: argparse.Namespace) -> int:
    from cosim.results.record import picture_file
    from cosim.results.report import REPORT_FILE, write_report

    def outputs(out: Path, doc: dict) -> list[Path]:  # the page and a picture per record
        pictures = [picture_file(out, r["agent"], r["name"]) for r in doc["results"]]
        return [out / REPORT_FILE, *pictures]

    source, doc = _checked_results(args.dir, "report folder", outputs)
    if not doc["results"]:  # the page would show nothing, and say nothing of why
        from cosim.scenario.tomlschema import ConfigError

        raise ConfigError(
            f"{source}: holds no records (a run stopped before its first job ended?): "
            "nothing to report"
        )
    print(f"report: {write_report(source.parent, doc)}")
    return 0


def ablation(args: argparse.Namespace) -> int:
    from cosim.results.report.model_ablation import FIGURE_FILE, PAGE_FILE, write_ablation

    def outputs(out: Path, doc: dict) -> list[Path]:
        return [out / FIGURE_FILE, out / PAGE_FILE]

    source, doc = _checked_results(args.dir, "ablation folder", outputs)
    for path in write_ablation(source.parent, doc, source):
        print(f"ablation: {path}")
    return 0


def diff(args: argparse.Namespace) -> int:
    from rich.console import Console

    from cosim.results.regression import compare_files, print_comparison

    comparison = compare_files(args.baseline, args.current)
    print_comparison(comparison, Console(file=sys.stdout, width=160), str(args.baseline))
    return 1 if comparison.regressed else 0


def _index_entry_problem(entry: dict[str, Any]) -> str | None:
    """Why an index line's optional fields, which the training and a resumed datagen read, are
    not what agent.datagen writes (each may be absent or null), or None. A wrong one stopped
    the training mid-run (a handover_tick "abc", a lateral_law list), skipped the episode (a
    fault "no") or went into the trained weights' sidecar (a lateral_law no tracker has)."""
    from agent.datagen import EXPERTS
    from controllers.tracker import LATERAL_LAWS

    file = Path(entry["file"])
    if file.is_absolute() or ".." in file.parts:  # a folder moved would read another's files
        return (
            f"file: expected a path inside the data folder (as datagen writes, "
            f"episodes/NAME.npz), got {entry['file']!r:.80}"
        )
    tick = entry.get("handover_tick")
    if tick is not None and (isinstance(tick, bool) or not isinstance(tick, int) or tick < 0):
        return f"handover_tick: expected null or an integer >= 0, got {tick!r:.40}"
    law = entry.get("lateral_law")
    if law is not None and (not isinstance(law, str) or law not in LATERAL_LAWS):
        known = ", ".join(sorted(LATERAL_LAWS))
        return f"lateral_law: expected null or one of {known}, got {law!r:.40}"
    expert = entry.get("expert", EXPERTS["sumo"])  # lines made before it was recorded: SUMO's
    if not isinstance(expert, str) or expert not in EXPERTS.values():
        known = ", ".join(sorted(EXPERTS.values()))
        return f"expert: expected one of {known}, got {expert!r:.40}"
    faults = entry.get("faults") or {}
    if not isinstance(faults, dict) or not all(
        v is None or (isinstance(v, int | float) and not isinstance(v, bool))
        for v in faults.values()
    ):
        return f"faults: expected a table of numbers (or nulls), got {faults!r:.60}"
    return None


def _repeated_problem(
    entry: dict[str, Any], number: int, seen: dict[str, dict[str, int]]
) -> str | None:
    """An episode, or an episode file, on two lines of one index (two datagen runs into one
    folder, indexes pasted together): the training would draw it twice as often, unsaid."""
    keys = {"episode": entry["episode"], "file": os.path.normpath(entry["file"])}
    for key, value in keys.items():
        first = seen[key].setdefault(value, number)
        if first != number:
            return (
                f"{key} {value!r:.80}: already on line {first}; expected each episode and "
                "its file on one line only"
            )
    return None


def _index_problem(folder: Path, episode_files: bool) -> str | None:
    """Why FOLDER/index.jsonl is not a `cosim datagen` index (every line a JSON object with the
    fields the training reads, and with `episode_files` its episode file there), or None."""
    from cosim.scenario.tomlschema import file_problem, whole_read_problem

    path = folder / INDEX_FILE
    problem = whole_read_problem(path, MAX_INDEX_BYTES)
    if problem:
        return f"{path}: cannot be read ({problem})"
    try:
        lines = path.read_text().splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        return f"{path}: cannot be read ({exc})"
    seen: dict[str, dict[str, int]] = {"episode": {}, "file": {}}  # value -> its first line
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            entry: Any = json.loads(line)
        except (ValueError, RecursionError) as exc:
            return f"{path}:{number}: not a JSON line ({exc})"
        if not isinstance(entry, dict):
            return f"{path}:{number}: expected a JSON object, got {type(entry).__name__}"
        for key, (kind, expected) in INDEX_FIELDS.items():
            value = entry.get(key)
            if not isinstance(value, kind) or isinstance(value, bool):
                return f"{path}:{number}: {key}: expected {expected}, got {value!r:.40}"
        problem = _index_entry_problem(entry) or _repeated_problem(entry, number, seen)
        if problem:
            return f"{path}:{number}: {problem}"
        problem = file_problem(folder / entry["file"]) if episode_files else None
        if problem:
            return f"{path}:{number}: episode {entry['episode']!r}: {problem}"
    return None


def _check_data(data: Path, split: str) -> None:
    """--data (a folder): a `cosim datagen` one, its index read and holding usable episodes of
    `split`, each file of them one load_episode reads (not cut short, of this format)."""
    from agent.dataset import EpisodeStore  # imports torch
    from cosim.raster.config import RasterConfig
    from cosim.scenario.tomlschema import ConfigError, file_problem
    from cosim.world.episode_io import episode_file_problem

    problem = file_problem(data / INDEX_FILE)
    if problem:
        raise ConfigError(f"--data {data}: not a `cosim datagen` folder ({problem})")
    problem = _index_problem(data, episode_files=True)
    if problem:
        raise ConfigError(f"--data {data}: {problem}")
    try:  # the store the training and evaluation draw from: lazy, it loads no episode
        store = EpisodeStore(data, split, RasterConfig())
    except ValueError as exc:
        lines = (data / INDEX_FILE).read_text().splitlines()
        splits = sorted({json.loads(ln)["split"] for ln in lines if ln.strip()})
        raise ConfigError(
            f"--data {data}: {exc} (splits there: {', '.join(splits) or 'none'})"
        ) from exc
    for entry in store.entries:  # loaded only when drawn: a bad one would stop the work late
        problem = episode_file_problem(data / entry["file"])
        if problem:
            raise ConfigError(f"--data {data}: episode {entry['episode']!r}: {problem}")


def _check_episode_values(data: Path, split: str) -> None:
    """--data's episodes of `split` (their files checked by _check_data): values the examples
    would be drawn wrong from. Last of the checks: it reads every episode's arrays in full."""
    from agent.dataset import EpisodeStore
    from cosim.raster.config import RasterConfig
    from cosim.scenario.tomlschema import ConfigError
    from cosim.world.episode_io import episode_values_problem

    for entry in EpisodeStore(data, split, RasterConfig()).entries:
        problem = episode_values_problem(data / entry["file"], entry["ticks"])
        if problem:
            raise ConfigError(f"--data {data}: episode {entry['episode']!r}: {problem}")


def _check_learning_inputs(
    args: argparse.Namespace, weights: list[Path], full: bool, split: str, outputs: tuple[str, ...]
) -> None:
    """--data a datagen folder with episodes of `split`, --out writable, weights loadable as
    tensors only (and, `full`, fitting their sidecar's model): refused before any training or
    evaluation starts."""
    from agent.checkpoint import WeightsError, load_model, load_state  # imports torch
    from cosim.scenario.tomlschema import ConfigError, named_file_problem
    from cosim.scenario.validate import check_outputs

    if not args.data.is_dir():
        raise ConfigError(f"--data {args.data}: no such folder (expected a `cosim datagen` one)")
    check_outputs(args.out, "--out", [args.out / name for name in outputs])
    for path in weights:
        problem = named_file_problem(path, "weights file")
        if problem:
            raise ConfigError(problem)
        try:
            load_model(path) if full else load_state(path)
        except WeightsError as exc:
            raise ConfigError(str(exc)) from exc
    _check_data(args.data, split)  # last: the index is read in full


def train(args: argparse.Namespace) -> int:
    from agent.config import TRAIN_PRESETS
    from agent.train import train_command  # imports torch
    from cosim.scenario.tomlschema import ConfigError

    if args.preset.upper() not in TRAIN_PRESETS:
        known = ", ".join(p.lower() for p in TRAIN_PRESETS)
        raise ConfigError(f"--preset {args.preset}: expected one of {known}")
    emphasis = args.interaction_emphasis  # the one emphasis agent.cli_args types as any float
    if not (math.isfinite(emphasis) and 0.0 < emphasis <= MAX_EMPHASIS):
        raise ConfigError(
            f"--interaction-emphasis {emphasis}: expected a finite number in "
            f"(0, {MAX_EMPHASIS:g}], as the other emphases"
        )
    if args.keep_plans_weight is not None and args.keep_plans_of is None:  # it weighs nothing
        raise ConfigError(
            "--keep-plans-weight: needs the weights whose plans it keeps (--keep-plans-of)"
        )
    if args.resume and (args.out / "last.pt").is_file():  # before the data: it reads it all
        _check_resumed(args.out / "last.pt", args.model, args.ema_decay is not None, args.steps)
    init = [args.init] if args.init is not None else []
    outputs = (*TRAIN_OUTPUTS, *_kept_checkpoints(args))
    _check_learning_inputs(args, init, full=False, split="train", outputs=outputs)
    if args.init is not None:
        _check_init(args.init, args.model)
    if args.keep_plans_of is not None:
        _check_reference(args)
    _check_episode_values(args.data, "train")
    return train_command(args)


def _kept_checkpoints(args: argparse.Namespace) -> list[str]:
    """The files under OUT that --keep-checkpoints writes and that something of the other
    kind may already take: the first checkpoint's (its folders), and each folder there now
    under the name of a checkpoint this run keeps. A kept file that cannot be written stopped
    the training at that checkpoint with a traceback, without its model.pt."""
    from agent.train import CHECKPOINTS_DIR
    from agent.weight_ema import EMA_DIR

    every = args.checkpoint_every
    if not args.keep_checkpoints or every > args.steps:
        return []
    ema = [f"{CHECKPOINTS_DIR}/{EMA_DIR}"] if args.ema_decay is not None else []
    folders = [CHECKPOINTS_DIR, *ema]
    kept = [f"{folder}/step_{every:06d}.pt" for folder in folders]
    for folder in folders:
        there = args.out / folder
        for entry in sorted(there.iterdir()) if there.is_dir() else ():  # what is there
            match = KEPT_CHECKPOINT.fullmatch(entry.name)
            if match and int(match[1]) % every == 0 and int(match[1]) <= args.steps:
                kept.append(f"{folder}/{entry.name}")
    return kept


def _check_resumed(last: Path, model: str, ema: bool, steps: int) -> None:
    """--resume: OUT/last.pt a training checkpoint (tensors only, the model's state with its
    optimizer's and step, at most --steps) of the architecture being trained, with a moving
    average of the weights where --ema-decay asks to go on with one, before any step."""
    import torch

    from agent.checkpoint import WeightsError, load_state
    from agent.config import ModelConfig
    from agent.model import ChauffeurNet
    from agent.weight_ema import EMA_STATE_KEY
    from cosim.scenario.tomlschema import ConfigError

    try:
        state = load_state(last)
    except WeightsError as exc:
        raise ConfigError(f"--resume: {exc}") from exc
    missing = [key for key in ("optimizer", "step") if key not in state]
    if missing or isinstance(state["step"], bool) or not isinstance(state["step"], int):
        raise ConfigError(
            f"--resume: {last}: not a training checkpoint (no {' or '.join(missing) or 'step'}"
            "; weights alone, e.g. a model.pt, go to --init)"
        )
    if state["step"] > steps:  # no step would run, yet model.json would say --steps STEPS
        raise ConfigError(
            f"--resume: {last}: the checkpoint is at step {state['step']}, past --steps "
            f"{steps}: expected --steps {state['step']} or more to go on"
        )
    if ema != (EMA_STATE_KEY in state):  # model.pt would silently be the other kind of weights
        started = "with" if EMA_STATE_KEY in state else "without"
        raise ConfigError(
            f"--resume: {last}: the run was started {started} --ema-decay; resume it {started} "
            "the option"
        )
    net = ChauffeurNet(ModelConfig.default() if model == "default" else ModelConfig.paper())
    try:
        net.load_state_dict(state["model"])
        torch.optim.Adam(net.parameters()).load_state_dict(state["optimizer"])
    except (RuntimeError, ValueError, KeyError, TypeError) as exc:
        said = " ".join(str(exc).split())[:240]
        raise ConfigError(
            f"--resume: {last}: does not fit the --model {model} being trained ({said})"
        ) from exc


def _check_init(init: Path, model: str) -> None:
    """--init: tensors of the architecture being trained, all finite, before any step (the
    training loads them into a fresh model of --model, which fails on another's)."""
    import torch

    from agent.checkpoint import load_state
    from agent.config import ModelConfig
    from agent.model import ChauffeurNet
    from cosim.scenario.tomlschema import ConfigError

    tensors = load_state(init)["model"]  # checked readable by _check_learning_inputs
    net = ChauffeurNet(ModelConfig.default() if model == "default" else ModelConfig.paper())
    try:
        net.load_state_dict(tensors)
    except (RuntimeError, ValueError, TypeError) as exc:
        lines = [" ".join(ln.split()) for ln in str(exc).splitlines() if ln.strip()]
        raise ConfigError(
            f"--init {init}: does not fit the --model {model} being trained "
            f"({(lines[1:2] or lines)[0][:240]}; expected weights of that architecture)"
        ) from exc
    bad = [k for k, t in tensors.items() if isinstance(t, torch.Tensor)
           and t.is_floating_point() and not bool(t.isfinite().all())]  # fmt: skip
    if bad:  # a diverged run's weights: every step would train on NaN
        raise ConfigError(
            f"--init {init}: {len(bad)} tensor(s) hold NaN or infinite values ({bad[0]}, ...): "
            "expected finite weights"
        )


def _check_reference(args: argparse.Namespace) -> None:
    """--keep-plans-of: a weights file of the architecture being trained, before any step."""
    from agent.config import ModelConfig
    from agent.keep_plans import load_reference
    from cosim.scenario.tomlschema import ConfigError, named_file_problem

    problem = named_file_problem(args.keep_plans_of, "weights file")
    if problem:
        raise ConfigError(f"--keep-plans-of {problem}")
    model_cfg = ModelConfig.default() if args.model == "default" else ModelConfig.paper()
    load_reference(args.keep_plans_of, model_cfg)


def eval_open_loop(args: argparse.Namespace) -> int:
    from agent.eval_open_loop import eval_command  # imports torch
    from cosim.scenario.tomlschema import ConfigError

    seen: set[Path] = set()
    for path in args.weights:  # results are kept per file: a second one would merge into it
        if path.resolve() in seen:
            raise ConfigError(f"--weights {path}: given twice; expected each weights file once")
        seen.add(path.resolve())
    _check_learning_inputs(
        args, list(args.weights), full=True, split=args.split, outputs=EVAL_OUTPUTS
    )
    _check_episode_values(args.data, args.split)
    return eval_command(args)


def average_weights(args: argparse.Namespace) -> int:
    """`cosim average-weights`: every weights file there, --out a .pt file in a folder that can
    be written, before any tensor is read."""
    from agent.weight_average import average_command  # imports torch
    from cosim.scenario.tomlschema import ConfigError, named_file_problem
    from cosim.scenario.validate import check_outputs, same_file

    for path in args.weights:
        problem = named_file_problem(path, "weights file")
        if problem:
            raise ConfigError(problem)
    if args.out.suffix != ".pt":
        raise ConfigError(f"--out {args.out}: expected a .pt file (its .json goes beside it)")
    sidecar = args.out.with_suffix(".json")  # agent.checkpoint writes it beside the weights
    through = args.out.with_name(args.out.name + ".tmp")  # and the weights through this one
    check_outputs(args.out.parent, "--out's folder", [args.out, through, sidecar])
    for path in args.weights:  # the average would replace a file it reads
        for mine in (args.out, sidecar):
            if same_file(mine, path) or same_file(mine, path.with_suffix(".json")):
                raise ConfigError(
                    f"--out {args.out}: {mine} is one of the files averaged: name another file"
                )
    return average_command(args)


def datagen(args: argparse.Namespace) -> int:
    """`cosim datagen`: --out a folder that can be written and, when it holds an index already
    (a resumed run), an index that reads, before any episode runs."""
    from agent.datagen import check_planner_options, datagen_command
    from cosim.scenario.tomlschema import ConfigError
    from cosim.scenario.validate import check_outputs

    check_planner_options(args)  # options that would be ignored: before the folder is made
    check_outputs(args.out, "--out")
    if (args.out / INDEX_FILE).exists():
        problem = _index_problem(args.out, episode_files=False)
        if problem:
            raise ConfigError(f"--out {args.out}: {problem} (a `cosim datagen` folder resumed)")
    return datagen_command(args)
