"""A ninth held-out round, on the learning commands' weights and output folders (`cosim
datagen`, `train`, `eval-open-loop`, `average-weights`): each class is refused before any work
with exit 2, one message naming the file or the option and what is expected, no traceback,
nothing written; or, where a resumed run is concerned, nothing computed is logged twice.

The classes: a weights sidecar whose `policy` table `cosim run` refuses (a list, a value out of
kind) was taken by `datagen --learner`, whose every episode then failed after its SUMO run
(exit 1, no episode), and by `eval-open-loop` and `average-weights`, which copied it into the
averaged sidecar; a `loss` that is no table was named as a table of unknown keys; a weights file
that is no torch file printed torch's warning on its pickle protocol above the one message;
files the learning commands write through or keep were not checked free (`model.pt.tmp`,
`last.pt.tmp`, `--keep-checkpoints`' `checkpoints/step_NNNNNN.pt`, `average-weights`'
`OUT.pt.tmp`: a traceback after the training, without model.pt), nor `datagen`'s episode files
and work folders (every episode failed at its end, leaving a half-written `.tmp.npz`); a resumed
training logged the steps a killed run had logged past its last checkpoint twice (and, without
any checkpoint, every step twice), and `--resume` with `--steps` below the checkpoint's step ran
no step yet wrote a model.json of that command.
"""

from __future__ import annotations

import csv
import json
import os
import pickle
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from test_bad_inputs import WEIGHTS, cli, refused
from test_bad_inputs_heldout5 import _data, _line, _train

pytest.importorskip("torch")

DATAGEN = ["datagen", "--episodes", "1", "--workers", "1", "--nets", "straight_road"]


def _listing(folder: Path) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


def _weights_with(tmp_path: Path, key: str, value: Any) -> Path:
    """The shipped weights with their sidecar's `key` set to `value`."""
    weights = tmp_path / "w.pt"
    shutil.copyfile(WEIGHTS, weights)
    meta = json.loads(WEIGHTS.with_suffix(".json").read_text())
    if key == "policy.creep":
        meta["policy"] = {**meta.get("policy", {}), "creep": value}
    else:
        meta[key] = value
    weights.with_suffix(".json").write_text(json.dumps(meta))
    return weights


# ---- weights sidecars and files every reader refuses alike -----------------------------------

SIDECARS = [
    ("policy_list", "policy", [1], "w.json: 'policy' must be a table of settings, got [1]"),
    ("policy_value", "policy.creep", -1, "w.json: bad policy table (agent_options.creep: expected"),
    ("loss_string", "loss", "x", "w.json: 'loss' must be a table of settings, got 'x'"),
]


@pytest.mark.parametrize(
    ("key", "value", "expected"), [c[1:] for c in SIDECARS], ids=[c[0] for c in SIDECARS]
)
@pytest.mark.parametrize("command", ["datagen", "eval-open-loop", "average-weights"])
def test_a_sidecar_table_every_weights_reader_refuses(
    tmp_path, capsys, command, key, value, expected
):
    weights = _weights_with(tmp_path, key, value)
    out = tmp_path / "out"
    argv = {
        "datagen": [*DATAGEN, "--duration-s", "1", "--learner", str(weights), "--out", str(out)],
        "eval-open-loop": [
            *("eval-open-loop", "--weights", str(weights), "--split", "train"),
            *("--data", str(_data(tmp_path, [_line("e1")])), "--out", str(out)),
            *("--examples", "1", "--threads", "1"),
        ],
        "average-weights": ["average-weights", str(weights), str(WEIGHTS), "--out", f"{out}.pt"],
    }[command]
    refused(argv, capsys, expected, out)
    assert not Path(f"{out}.pt").exists()


def test_a_weights_file_that_is_no_torch_file_is_one_message(tmp_path):
    """torch's note on the file's pickle protocol went to stderr above the error."""
    junk = tmp_path / "j.pt"
    junk.write_bytes(pickle.dumps({"a": 1}, protocol=4))
    shutil.copyfile(WEIGHTS.with_suffix(".json"), junk.with_suffix(".json"))
    out = tmp_path / "avg.pt"
    argv = [sys.executable, "-m", "cosim.cli", "average-weights", str(junk), str(WEIGHTS)]
    done = subprocess.run([*argv, "--out", str(out)], capture_output=True, text=True)
    assert done.returncode == 2, done.stderr
    assert done.stderr.splitlines() == [
        f"cosim: error: {junk}: not a readable torch weights file (Unsupported operand 149)"
    ]
    assert not out.exists()


# ---- output files the learning commands write through or keep --------------------------------

TRAIN_TAKEN = [
    ("model_tmp", "model.pt.tmp", True, [], "model.pt.tmp is a folder where a file is written"),
    ("last_tmp", "last.pt.tmp", True, [], "last.pt.tmp is a folder where a file is written"),
    (
        "checkpoints_file",
        "checkpoints",
        False,
        ["--keep-checkpoints"],
        "checkpoints is a file where a folder of outputs is made",
    ),
    (
        "kept_step",
        "checkpoints/step_000001.pt",
        True,
        ["--keep-checkpoints"],
        "checkpoints/step_000001.pt is a folder where a file is written",
    ),
    (
        "kept_ema_sidecar",
        "checkpoints/ema/step_000002.json",
        True,
        ["--keep-checkpoints", "--ema-decay", "0.9"],
        "checkpoints/ema/step_000002.json is a folder where a file is written",
    ),
]


@pytest.mark.parametrize(
    ("taken", "as_folder", "extra", "expected"),
    [c[1:] for c in TRAIN_TAKEN],
    ids=[c[0] for c in TRAIN_TAKEN],
)
def test_training_outputs_taken_by_the_other_kind(
    tmp_path, capsys, taken, as_folder, extra, expected
):
    data = _data(tmp_path, [_line("e1")])
    out = tmp_path / "out"
    (out / taken).parent.mkdir(parents=True, exist_ok=True)
    (out / taken).mkdir() if as_folder else (out / taken).write_text("x")
    before = _listing(out)
    argv = [*_train(data, out, "--threads", "1", "--steps", "2", "--checkpoint-every", "1")]
    err = refused([*argv, *extra], capsys, f"/{expected}: move it away")
    assert f"--out {out}: " in err
    assert _listing(out) == before


def test_an_average_written_through_a_folder(tmp_path, capsys):
    out = tmp_path / "avg.pt"
    (tmp_path / "avg.pt.tmp").mkdir()
    argv = ["average-weights", str(WEIGHTS), str(WEIGHTS), "--out", str(out)]
    refused(argv, capsys, f"{tmp_path}/avg.pt.tmp is a folder where a file is written", out)
    assert _listing(tmp_path) == ["avg.pt.tmp"]


DATAGEN_TAKEN = [
    ("episodes_file", "episodes", False, "episodes is a file where a folder of outputs is made"),
    ("work_file", "work", False, "work is a file where a folder of outputs is made"),
    (
        "episode_folder",
        "episodes/straight_road_000001.npz",
        True,
        "episodes/straight_road_000001.npz is a folder where a file is written",
    ),
    (
        "episode_tmp_folder",
        "episodes/straight_road_000001.tmp.npz",
        True,
        "episodes/straight_road_000001.tmp.npz is a folder where a file is written",
    ),
]


@pytest.mark.parametrize(
    ("taken", "as_folder", "expected"),
    [c[1:] for c in DATAGEN_TAKEN],
    ids=[c[0] for c in DATAGEN_TAKEN],
)
def test_datagen_outputs_taken_by_the_other_kind(tmp_path, capsys, taken, as_folder, expected):
    out = tmp_path / "data"
    (out / taken).parent.mkdir(parents=True, exist_ok=True)
    (out / taken).mkdir() if as_folder else (out / taken).write_text("x")
    before = _listing(out)
    argv = [*DATAGEN, "--duration-s", "1", "--out", str(out)]
    err = refused(argv, capsys, f"/{expected}: move it away")  # long paths are shortened
    assert f"--out {out}: " in err
    assert _listing(out) == before  # no index, no half-written episode


# ---- a resumed training ---------------------------------------------------------------------


def _logged_steps(out: Path) -> list[int]:
    with (out / "train_log.csv").open(newline="") as f:
        return [int(row["step"]) for row in csv.DictReader(f)]


@pytest.mark.parametrize("checkpoint", [True, False], ids=["past_the_checkpoint", "none_made"])
def test_a_resumed_training_logs_each_step_once(tmp_path, capsys, checkpoint):
    data = _data(tmp_path, [_line("e1")])
    out = tmp_path / "out"
    argv = _train(data, out, "--threads", "1")
    code, err = cli([*argv, "--steps", "2"], capsys)
    assert code == 0, err
    log = out / "train_log.csv"
    rows = log.read_text().splitlines()
    # A run killed after its checkpoint of step 2 had logged steps 3 and 4 and half of 5.
    past = [rows[-1].replace("2,", f"{n},", 1) for n in (3, 4)]
    log.write_text("\n".join([*rows, *past, "5,0.1,0.0"]))
    if not checkpoint:  # killed before its first checkpoint: it starts over
        (out / "last.pt").unlink()
    code, err = cli([*argv, "--steps", "4", "--resume"], capsys)
    assert code == 0, err
    assert _logged_steps(out) == [1, 2, 3, 4]
    assert json.loads((out / "model.json").read_text())["step"] == 4


def test_a_resume_past_its_steps_is_refused(tmp_path, capsys):
    data = _data(tmp_path, [_line("e1")])
    out = tmp_path / "out"
    argv = _train(data, out, "--threads", "1")
    code, err = cli([*argv, "--steps", "2"], capsys)
    assert code == 0, err
    stamps = {p.name: os.stat(p).st_mtime_ns for p in out.iterdir()}
    refused(
        [*argv, "--steps", "1", "--resume"],
        capsys,
        f"--resume: {out}/last.pt: the checkpoint is at step 2, past --steps 1: expected "
        "--steps 2 or more",
    )
    assert {p.name: os.stat(p).st_mtime_ns for p in out.iterdir()} == stamps
