"""A fifth held-out round, on the training side of the command line (`cosim datagen`, `train`,
`eval-open-loop`): each class is refused before any work with exit 2, one message naming the
file and the line or key (for the command line, the option) and what is expected, no
traceback, nothing written; or, where the input is one the project makes itself, taken.

The classes: index lines whose optional fields the training and a resumed datagen read are of
another kind or value (a handover_tick "abc" and a lateral_law list stopped the training
mid-run with train_log.csv half-written, a lateral_law no tracker has went into model.json, a
fault "no" skipped the episode unsaid) or whose file lies outside the folder (absolute, "..");
an episode or its file on two index lines (drawn twice as often, unsaid); an index line's
ticks other than its file's (ticks past the file's end were drawn, their future made up);
episode arrays whose actors are NaN, of no size or of no kind, or whose signal codes are no
SUMO letter (the actors were trained on as absent; a byte past ASCII stopped the training on a
UnicodeDecodeError mid-run); a learner's handover past an episode's end (the episode was kept
and its draws fell back on tick 0, the learner's driving); options that were silently ignored
(`datagen --max-reaction-s` or `--start-accel-mps2` with `--expert sumo`, recorded on every
index line as applied; `--handover-s` without `--learner`; `train --keep-plans-weight` without
`--keep-plans-of`); and `eval-open-loop` of weights whose sidecar lacks the optional loss or
step (a KeyError after the weights were loaded; `cosim run` drives them); `eval-open-loop` of
one weights file twice (the two merged into one row); `datagen --max-reaction-s 0`, the
default and "none" by its help (refused as out of (0, 5]); an episode without a usable tick (drawn
as often as any, from its tick 0).
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from test_bad_inputs import WEIGHTS, cli, refused
from test_bad_inputs_corpus import _meta, episode_arrays

T = 20  # ticks of each episode: more than the default model's 10 waypoints + 1


def _arrays(ticks: int = T, **changes: Any) -> dict[str, np.ndarray]:
    """An episode of the ego at 10 m/s along main0 of two_way_stop_straight, one car ahead."""
    ego = np.zeros((ticks, 6))
    ego[:, 0] = 20.0 + 2.0 * np.arange(ticks)
    ego[:, 1], ego[:, 3] = 148.4, 10.0
    # kind 1: ActorKind.VEHICLE
    return episode_arrays(changes.pop("ego", ego), 1, (90.0, 148.4), **changes)


def _line(name: str, split: str = "train", **extra: Any) -> dict[str, Any]:
    """An index line as agent.datagen writes it (the fields the training reads)."""
    line = {"episode": name, "file": f"episodes/{name}.npz", "split": split, "ticks": T}
    line.update(expert="idm", lateral_law="preview", handover_tick=None)
    line["faults"] = {"collisions_ego_fault": 0.0, "off_road_s": 0.0}
    return {**line, **extra}


def _data(tmp_path: Path, lines: list[dict[str, Any]], **changes: Any) -> Path:
    """A datagen folder of these index lines, each file an episode of _arrays(**changes)."""
    data = tmp_path / "data"
    (data / "episodes").mkdir(parents=True, exist_ok=True)
    (data / "index.jsonl").write_text("".join(json.dumps(line) + "\n" for line in lines))
    for name in {line["episode"] for line in lines}:
        np.savez(data / "episodes" / f"{name}.npz", **_arrays(**changes))
    return data


def _train(data: Path, out: Path, *extra: str) -> list[str]:
    return ["train", "--data", str(data), "--out", str(out), "--steps", "1", "--batch", "2",
            "--loader-workers", "0", *extra]  # fmt: skip


def test_the_base_data_folder_is_valid(tmp_path):
    pytest.importorskip("torch")
    from cosim.cli.commands import _check_data

    _check_data(_data(tmp_path, [_line("e1"), _line("e2")]), "train")
    lights = {"meta": _meta(tls_ids=["C"], tls_lengths=[3])}
    lights["lights"] = np.tile(np.frombuffer(b"GrO", np.uint8), (T, 1))
    _check_data(_data(tmp_path / "lights", [_line("e1")], **lights), "train")


# ---- index lines ---------------------------------------------------------------------------

INDEX_CASES = [
    ("handover_tick_str", {"handover_tick": "abc"}, "handover_tick: expected null or an integer"),
    ("handover_tick_negative", {"handover_tick": -1}, "handover_tick: expected null or an int"),
    ("law_list", {"lateral_law": [1]}, "lateral_law: expected null or one of preview, reactive"),
    ("law_unknown", {"lateral_law": "pid"}, "lateral_law: expected null or one of preview, "),
    ("expert_number", {"expert": 5}, "expert: expected one of expert, idm, got 5"),
    ("fault_str", {"faults": {"off_road_s": "no"}}, "faults: expected a table of numbers"),
    ("file_absolute", {"file": "/elsewhere/e1.npz"}, "file: expected a path inside the data"),
    ("file_up", {"file": "../other/episodes/e1.npz"}, "file: expected a path inside the data"),
]


@pytest.mark.parametrize(
    ("extra", "expected"), [c[1:] for c in INDEX_CASES], ids=[c[0] for c in INDEX_CASES]
)
def test_index_fields_the_training_reads(tmp_path, capsys, extra, expected):
    pytest.importorskip("torch")
    data = _data(tmp_path, [_line("e2"), _line("e1", **extra)])
    out = tmp_path / "out"
    refused(_train(data, out), capsys, f"--data {data}: {data}/index.jsonl:2: {expected}", out)


def test_a_resumed_datagen_index_of_another_kind_of_field(tmp_path, capsys):
    """datagen's resume read the lateral laws into a set: a list there was a TypeError."""
    data = _data(tmp_path, [_line("e1", lateral_law=["preview"])])
    argv = ["datagen", "--out", str(data), "--episodes", "1", "--workers", "1"]
    refused(argv, capsys, "index.jsonl:1: lateral_law: expected null or one of preview")
    assert sorted(p.name for p in data.iterdir()) == ["episodes", "index.jsonl"]


@pytest.mark.parametrize(
    ("second", "expected"),
    [
        (_line("e1"), "index.jsonl:2: episode 'e1': already on line 1"),
        (_line("e2", file="episodes/./e1.npz"), "index.jsonl:2: file 'episodes/e1.npz': already"),
    ],
    ids=["episode", "file"],
)
def test_an_episode_on_two_index_lines(tmp_path, capsys, second, expected):
    pytest.importorskip("torch")
    data = _data(tmp_path, [_line("e1"), second])
    out = tmp_path / "out"
    err = refused(_train(data, out), capsys, expected, out)
    assert "expected each episode and its file on one line only" in err


def test_index_ticks_other_than_the_files(tmp_path, capsys):
    """The index says which ticks have a future: 30 said, 20 there, ticks 20-29 were drawn."""
    pytest.importorskip("torch")
    data = _data(tmp_path, [_line("e1", ticks=30)])
    out = tmp_path / "out"
    expected = f"episode 'e1': {data}/episodes/e1.npz: holds 20 ticks (ego's rows), its index"
    refused(_train(data, out), capsys, expected, out)


# ---- episode arrays --------------------------------------------------------------------------


def _with(name: str, index: int, value: Any) -> dict[str, np.ndarray]:
    array = _arrays()[name]
    array[index] = value
    return {name: array}


SIGNAL = {"meta": _meta(tls_ids=["C"], tls_lengths=[1])}
EPISODE_CASES = [
    ("actor_xy_nan", _with("actor_xy", 4, np.nan), "array actor_xy: holds NaN or infinite"),
    ("actor_speed_inf", _with("actor_speed", 0, np.inf), "array actor_speed: holds NaN or inf"),
    ("actor_width_negative", _with("actor_width", 2, -1.0), "array actor_width: holds sizes"),
    ("actor_kind_99", _with("actor_kind", 3, 99), "array actor_kind: holds 99, expected Actor"),
    (
        "light_past_ascii",
        {**SIGNAL, "lights": np.full((T, 1), 200, np.uint8)},
        "array lights: holds byte 200, expected the codes of SUMO's signal letters",
    ),
    (
        "light_no_letter",
        {**SIGNAL, "lights": np.full((T, 1), ord("Z"), np.uint8)},
        "array lights: holds byte 90",
    ),
]


@pytest.mark.parametrize(
    ("changes", "expected"), [c[1:] for c in EPISODE_CASES], ids=[c[0] for c in EPISODE_CASES]
)
@pytest.mark.parametrize("command", ["train", "eval-open-loop"])
def test_episode_arrays_the_training_would_learn_wrong_from(
    tmp_path, capsys, changes, expected, command
):
    pytest.importorskip("torch")
    data = _data(tmp_path, [_line("e1", "train" if command == "train" else "val")], **changes)
    out = tmp_path / "out"
    argv = _train(data, out)
    if command == "eval-open-loop":
        argv = [command, "--data", str(data), "--out", str(out), "--weights", str(WEIGHTS)]
    refused(argv, capsys, f"--data {data}: episode 'e1': {data}/episodes/e1.npz: {expected}", out)


# ---- a learner's handover past the episode's end ----------------------------------------------


def test_a_handover_past_the_episodes_end_leaves_it_no_examples(tmp_path, capsys):
    pytest.importorskip("torch")
    from agent.dataset import EpisodeStore
    from cosim.raster.config import RasterConfig

    data = _data(tmp_path, [_line("e1", handover_tick=500), _line("e2", handover_tick=5)])
    store = EpisodeStore(data, "train", RasterConfig())
    assert [e["episode"] for e in store.entries] == ["e2"]  # e1 is the learner's alone
    _, _, ticks = store.episode(0)
    assert len(ticks) and ticks.min() >= 5
    (data / "index.jsonl").write_text(json.dumps(_line("e1", handover_tick=500)) + "\n")
    out = tmp_path / "out"
    refused(_train(data, out), capsys, "no usable 'train' episodes in index.jsonl", out)


def test_an_episode_without_a_usable_tick_is_never_drawn(tmp_path):
    """Under --keep-stopped-s 0 an ego that stood throughout has no usable tick; its draws
    fell back on tick 0, a stand the data left out, as often as any other episode's."""
    pytest.importorskip("torch")
    from agent.config import train_preset
    from agent.dataset import ChauffeurDataset, EpisodeStore
    from cosim.raster.config import RasterConfig

    data = _data(tmp_path, [_line("moving"), _line("standing")])
    standing = _arrays()["ego"].copy()
    standing[:, 0], standing[:, 3] = 20.0, 0.0  # at x = 20 m, 0 m/s at every tick
    np.savez(data / "episodes" / "standing.npz", **_arrays(ego=standing))
    store = EpisodeStore(data, "train", RasterConfig(), keep_stopped_s=0.0)
    names = [e["episode"] for e in store.entries]
    assert len(store.episode(names.index("standing"))[2]) == 0
    dataset = ChauffeurDataset(store, train_preset("M4"), seed=1, length=60)
    rng = np.random.default_rng(0)
    drawn = {names[dataset.recipe(i, rng).episode] for i in range(60)}
    assert drawn == {"moving"}


# ---- options that were silently ignored ------------------------------------------------------


@pytest.mark.parametrize(
    ("argv", "expected"),
    [
        (
            ["--expert", "sumo", "--max-reaction-s", "2"],
            "--max-reaction-s: SUMO's driver moves the ego itself, the planner's option does not",
        ),
        (
            ["--expert", "sumo", "--start-accel-mps2", "1,2"],
            "--start-accel-mps2: SUMO's driver moves the ego itself",
        ),
        (["--handover-s", "1,2"], "--handover-s: needs a learner to hand over from (--learner)"),
    ],
    ids=["sumo_reaction", "sumo_start_accel", "handover_without_learner"],
)
def test_datagen_options_that_would_be_ignored(tmp_path, capsys, argv, expected):
    out = tmp_path / "data"
    base = ["datagen", "--out", str(out), "--episodes", "1", "--workers", "1"]
    refused([*base, "--nets", "straight_road", "--duration-s", "1", *argv], capsys, expected, out)


def test_datagen_takes_no_reaction_time_as_its_help_says(tmp_path, capsys):
    """`--max-reaction-s 0` is the default and means none; it was refused as out of (0, 5]."""
    out = tmp_path / "data"
    base = ["datagen", "--out", str(out), "--episodes", "1", "--workers", "1"]
    refused(
        [*base, "--nets", "straight_road", "--max-reaction-s", "-1"],
        capsys,
        "argument --max-reaction-s: expected a finite number in [0, 5]",
        out,
    )


def test_eval_open_loop_of_one_weights_file_twice(tmp_path, capsys):
    """Its results are kept per file: the second --weights merged into the first's bars."""
    data = _data(tmp_path, [_line("e1")])
    out = tmp_path / "eval"
    argv = ["eval-open-loop", "--weights", str(WEIGHTS), "--weights", str(WEIGHTS)]
    refused(
        [*argv, "--data", str(data), "--split", "train", "--out", str(out)],
        capsys,
        f"--weights {WEIGHTS}: given twice; expected each weights file once",
        out,
    )


def test_train_keep_plans_weight_without_the_weights_it_weighs(tmp_path, capsys):
    pytest.importorskip("torch")
    data = _data(tmp_path, [_line("e1")])
    out = tmp_path / "out"
    argv = _train(data, out, "--keep-plans-weight", "5")
    refused(argv, capsys, "--keep-plans-weight: needs the weights whose plans it keeps", out)


# ---- weights sidecars without their optional fields -----------------------------------------


def test_eval_open_loop_of_weights_whose_sidecar_lacks_loss_and_step(tmp_path, capsys):
    pytest.importorskip("torch")
    weights = tmp_path / "bare.pt"
    shutil.copyfile(WEIGHTS, weights)
    meta = json.loads(WEIGHTS.with_suffix(".json").read_text())
    del meta["loss"], meta["step"]  # load_model takes it so; `cosim run` drives it
    weights.with_suffix(".json").write_text(json.dumps(meta))
    data = _data(tmp_path, [_line("e1", "val")])
    out = tmp_path / "out"
    argv = ["eval-open-loop", "--data", str(data), "--out", str(out), "--weights", str(weights)]
    code, err = cli([*argv, "--examples", "1", "--threads", "1"], capsys)
    assert code == 0, err
    entry = json.loads((out / "open_loop.json").read_text())["weights"][str(weights)]
    assert entry["preset"] == "unknown preset" and entry["step"] is None
    assert entry["unperturbed"]["examples"] == 1
    assert "unknown preset (bare.pt)" in (out / "open_loop.md").read_text()
