"""The learning pipeline end to end on a tiny real dataset: datagen -> dataset -> train -> eval."""

from __future__ import annotations

import csv
import dataclasses
import json
import math
import re
import subprocess
import sys

import numpy as np
import pytest
import torch
from conftest import REAL_SUITE, RED_THEN_GREEN, net, run_one, stop_sign_px_near

from agent.checkpoint import load_model, raster_config_for
from agent.config import ModelConfig, train_preset
from agent.datagen import datagen_command, read_index
from agent.dataset import (
    KEEP_STOPPED_S,
    MAX_ROTATION_RAD,
    PERTURB_HALF_SPAN,
    ChauffeurDataset,
    EpisodeStore,
    ExampleRecipe,
    collate,
    hold_lights,
    lagged_log,
    lights_the_expert_saw,
    make_example,
    perturbed_log,
    usable_ticks,
)
from agent.emphasis import (
    APPROACH_AFTER_M,
    APPROACH_BEFORE_M,
    PASS_LATERAL_M,
    STOP_LETTERS,
    STOPPED_MPS,
    DrawEmphasis,
    approaching_stop_line,
    route_front_s,
    starting_on_go,
    tick_weights,
)
from agent.handover import INTERVENE_AFTER_TICKS
from agent.losses import ENVIRONMENT_TERMS, IMITATION_TERMS
from benchmarks.checkpoint_sweep import weights_of
from cosim.cli import main
from cosim.cli.command_line import build_parser
from cosim.paths import REPO_ROOT
from cosim.raster.config import LIGHT_LEVELS, MARK_STOP_SIGN, ChannelIndex
from cosim.raster.rasterizer import history_from_log, rasterizer_for_log
from cosim.scenario.tomlschema import ConfigError
from cosim.world.episode_io import load_episode

RASTER = raster_config_for(ModelConfig.default())
WEIGHTS = REPO_ROOT / "agent" / "weights" / "default.pt"
pytestmark = pytest.mark.slow  # expert episodes for the data, then torch training steps


def _datagen_args(out):
    """`cosim datagen` arguments through the real parser (every option has its default)."""
    argv = ["datagen", "--out", str(out), "--episodes", "2", "--duration-s", "12", "--seed", "3"]
    argv += ["--nets", "two_way_stop_straight,curves", "--workers", "1"]
    # SUMO's own driver: these tests read its stops at signs and lights
    return build_parser().parse_args([*argv, "--expert", "sumo"])


def _train_argv(preset: str, data_dir, out) -> list[str]:
    return ["train", "--preset", preset, "--data", str(data_dir), "--out", str(out),
            "--batch", "2", "--loader-workers", "0", "--threads", "1", "--seed", "0"]  # fmt: skip


STOP_SIGN_AHEAD = f"""
[[scenario]]
name = "stop_sign_ahead"
net = "{net("two_way_stop_straight")}"
ego = {{ edges = ["main0", "main1"], depart_pos_m = 150.0, depart_speed_mps = 8.0 }}
duration_s = 16.0
"""


@pytest.fixture(scope="module")
def stop_sign_log(tmp_path_factory):
    """SUMO's own driver (the expert) up to a stop sign, its stop and on."""
    return run_one(STOP_SIGN_AHEAD, "expert", tmp_path_factory.mktemp("stop_sign")).log


@pytest.fixture(scope="module")
def data_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("expert")
    assert datagen_command(_datagen_args(out)) == 0
    return out


def test_datagen_logs_expert_episodes_with_an_index_and_resumes(data_dir):
    rows = read_index(data_dir)
    assert {r["net"] for r in rows} == {"two_way_stop_straight", "curves"}
    assert all((data_dir / r["file"]).is_file() and r["ticks"] > 30 for r in rows)
    assert datagen_command(_datagen_args(data_dir)) == 0
    assert len(read_index(data_dir)) == 2  # nothing run twice
    assert {r["lateral_law"] for r in rows} == {None}  # SUMO moved the expert, no tracker


def test_weights_are_driven_with_the_lateral_law_their_data_were_driven_with():
    from agent.dataset import lateral_law_of

    idm = {"expert": "idm", "lateral_law": "preview"}
    before = {"expert": "idm"}  # an index line from before the law was recorded
    sumo = {"expert": "expert", "lateral_law": None}  # SUMO's own driver
    assert lateral_law_of([idm, idm, before, sumo]) == "preview"
    assert lateral_law_of([before, before, idm, sumo]) == "reactive"
    assert lateral_law_of([sumo]) is None


def test_long_stops_are_dropped_but_their_start_is_kept(data_dir):
    store = EpisodeStore(data_dir, "train", RASTER)
    log, _, ticks = store.episode(0)
    assert ticks.max() < len(log.ticks) - RASTER.n_waypoints  # a full future for every tick
    speeds = np.array([t.ego.speed_mps for t in log.ticks])
    stopped_run = 0
    kept = set(ticks.tolist())
    n = RASTER.n_waypoints
    for i, v in enumerate(speeds[: len(speeds) - n]):
        stopped_run = stopped_run + 1 if v < 0.1 else 0
        starts_again = bool(np.any(speeds[i + 1 : i + 1 + n] >= 0.1))
        if stopped_run > 15:
            assert (i in kept) == starts_again  # the wait's end, which holds the start, is kept
    assert len(usable_ticks(log, RASTER.n_waypoints)) == len(ticks)


def test_emphasis_draws_braking_starting_and_turning_ticks_more_often(data_dir):
    store = EpisodeStore(data_dir, "train", RASTER)
    log, _, ticks = store.episode(0)
    weights = tick_weights(log, ticks, RASTER.n_waypoints, DrawEmphasis(change=3.0))
    speeds = np.array([t.ego.speed_mps for t in log.ticks])
    changing = np.array([np.ptp(speeds[t : t + RASTER.n_waypoints + 1]) > 2.0 for t in ticks])
    assert changing.any() and (weights[changing] == 3.0).all()
    assert set(np.unique(weights)) <= {1.0, 3.0}
    assert (tick_weights(log, ticks, RASTER.n_waypoints, DrawEmphasis()) == 1.0).all()
    dataset = ChauffeurDataset(
        store, train_preset("M2"), seed=0, length=1, emphasis=DrawEmphasis(change=3.0)
    )
    draws = [dataset._draw_tick(0, np.random.default_rng(i)) for i in range(2000)]
    emphasized = set(ticks[weights > 1].tolist())
    share = np.mean([d in emphasized for d in draws])
    expected = 3.0 * len(emphasized) / (3.0 * len(emphasized) + len(ticks) - len(emphasized))
    assert abs(share - expected) < 0.05


def test_junction_emphasis_weights_ticks_before_a_stop_sign_line(stop_sign_log):
    # A route known to pass a stop sign (not one drawn by the data's seed), driven by the
    # expert as the training data is.
    log = stop_sign_log
    ticks = usable_ticks(log, RASTER.n_waypoints)
    controlled = [link for _, link in log.route.links if link.is_stop_sign or link.tls_id]
    assert [link.is_stop_sign for link in controlled] == [True]
    near = approaching_stop_line(log, ticks)
    # Independent of the route's arc length: the ego front's straight-line distance to a line.
    front_xy = np.array(
        [
            np.asarray(log.ticks[t].ego.xy_m)
            + 0.5
            * log.ego_dims.length_m
            * np.array([np.cos(log.ticks[t].ego.heading_rad), np.sin(log.ticks[t].ego.heading_rad)])
            for t in ticks
        ]
    )
    dist = np.min(
        [np.linalg.norm(front_xy - link.stop_xy_m, axis=1) for link in controlled], axis=0
    )
    assert near.any() and (~near).any()
    assert (dist[near] < APPROACH_BEFORE_M + 1.0).all()
    assert (near[dist < APPROACH_AFTER_M - 1.0]).all()
    weights = tick_weights(log, ticks, RASTER.n_waypoints, DrawEmphasis(junction=4.0))
    assert (weights == np.where(near, 4.0, 1.0)).all()


def test_start_emphasis_weights_driving_off_on_green_but_not_creeping_at_red(tmp_path):
    # The expert (SUMO) waits at the red, then drives off on green; as logged it is rolling in
    # the first green tick already (SUMO switches signals before it moves vehicles).
    logged = run_one(RED_THEN_GREEN, "expert", tmp_path).log
    (signal,) = [link for _, link in logged.route.links if link.tls_id]
    letters = [t.lights.letter(signal.tls_id, signal.link_index) for t in logged.ticks]
    first_green = letters.index("G")
    assert letters[first_green - 1] == "r" and logged.ticks[first_green].ego.speed_mps > 0.1
    assert logged.ticks[first_green - 1].ego.speed_mps < 0.1
    log = lights_the_expert_saw(logged)  # tick i shows the signals of tick i + 1
    assert [t.lights for t in log.ticks[:-1]] == [t.lights for t in logged.ticks[1:]]
    n = RASTER.n_waypoints
    ticks = usable_ticks(log, n)
    go = starting_on_go(log, ticks, n)
    letters = np.array(
        [log.ticks[t].lights.letter(signal.tls_id, signal.link_index) for t in ticks]
    )
    speed = np.array([t.ego.speed_mps for t in log.ticks])
    stood = np.array([speed[max(t - n, 0) : t + 1].min() < 0.1 for t in ticks])
    end_speed = speed[np.minimum(ticks + n, len(speed) - 1)]
    drives_off = stood & (speed[ticks] < 2.0) & (end_speed >= 2.0)
    at_red = np.isin(letters, list(STOP_LETTERS))
    assert go.any() and (drives_off & at_red).any()  # both kinds are in this log
    assert (go == (drives_off & ~at_red)).all()
    assert speed[ticks[go]].min() < 0.1  # the standing tick under the first green is one
    weights = tick_weights(log, ticks, n, DrawEmphasis(start=4.0))
    assert (weights == np.where(go, 4.0, 1.0)).all()


def test_a_long_stop_keeps_its_first_seconds_and_the_ticks_before_the_start(tmp_path):
    """The paper leaves long stationary stretches out: of a stop, the first keep_stopped_s
    (`cosim train --keep-stopped-s`) and the ticks whose future moves again stay."""
    log = run_one(RED_THEN_GREEN, "expert", tmp_path).log
    n = RASTER.n_waypoints
    speed = np.array([t.ego.speed_mps for t in log.ticks])
    standing = np.flatnonzero(speed < STOPPED_MPS)
    first, last = int(standing[0]), int(standing[-1])
    assert last - first + 1 == len(standing) and len(standing) * log.tick_s > 20.0  # one stop
    for keep_s in (3.0, 10.0):
        kept = usable_ticks(log, n, keep_s).tolist()
        keep_n = round(keep_s / log.tick_s)
        in_stop = [k for k in kept if first <= k <= last]
        assert in_stop == [*range(first, first + keep_n), *range(last - n + 1, last + 1)]
        assert [k for k in kept if not first <= k <= last] == [
            k for k in range(len(speed) - n) if not first <= k <= last
        ]


def test_the_command_lines_keep_stopped_default_is_the_datasets():
    args = build_parser().parse_args(["train", "--data", "d", "--out", "o"])
    assert args.keep_stopped_s == KEEP_STOPPED_S


def test_augmentation_rates_follow_the_config(data_dir):
    store = EpisodeStore(data_dir, "train", RASTER)
    dataset = ChauffeurDataset(store, train_preset("M4"), seed=1, length=400)
    recipes = [dataset.recipe(i, np.random.default_rng([1, 0, i])) for i in range(400)]
    dropout = np.mean([r.past_dropout for r in recipes])
    assert 0.42 < dropout < 0.58  # past-motion dropout: 50 %
    assert 0.42 < np.mean([r.perturbed for r in recipes]) < 0.58
    assert max(abs(r.rotation_rad) for r in recipes) <= MAX_ROTATION_RAD
    m0 = ChauffeurDataset(store, train_preset("M0"), seed=1, length=50)
    assert not any(m0.recipe(i, np.random.default_rng(i)).perturbed for i in range(50))


def test_steady_lights_show_the_current_state_over_the_whole_history(tmp_path):
    log = run_one(RED_THEN_GREEN, "idm", tmp_path).log
    (signal,) = [link for _, link in log.route.links if link.tls_id]
    letters = [t.lights.letter(signal.tls_id, signal.link_index) for t in log.ticks]
    first_green = next(i for i in range(1, len(letters)) if letters[i] == "G" != letters[i - 1])
    lights = ChannelIndex.of(RASTER).lights
    frame = rasterizer_for_log(log, RASTER).render_from_log(log, first_green)
    current = frame[lights.stop - 1].copy()
    switched = (frame[lights.start] == LIGHT_LEVELS["r"]) & (current == LIGHT_LEVELS["G"])
    assert switched.any()  # the ego's lane: red at the history's start, green now
    not_lights = [c for c in range(frame.shape[0]) if not lights.start <= c < lights.stop]
    others = frame[not_lights]  # a copy (fancy indexing)
    hold_lights(frame, lights)
    assert all((frame[c] == current).all() for c in range(lights.start, lights.stop))
    assert (frame[not_lights] == others).all()


@pytest.mark.parametrize(
    ("share", "field"),
    [("steady_lights_p", "steady_lights"), ("lag_p", "lagged"), ("mirror_p", "mirrored")],
)
def test_an_example_option_is_drawn_at_its_share_and_leaves_other_draws_alone(
    data_dir, share, field
):
    store = EpisodeStore(data_dir, "train", RASTER)
    plain = ChauffeurDataset(store, train_preset("M4"), seed=1, length=400)
    half = ChauffeurDataset(store, train_preset("M4"), seed=1, length=400, **{share: 0.5})
    without = [plain.recipe(i, np.random.default_rng([1, 0, i])) for i in range(400)]
    drawn = [half.recipe(i, np.random.default_rng([1, 0, i])) for i in range(400)]
    assert not any(getattr(r, field) for r in without)
    assert 0.42 < np.mean([getattr(r, field) for r in drawn]) < 0.58
    assert [dataclasses.replace(r, **{field: False}) for r in drawn] == without
    with pytest.raises(ValueError, match=share):
        ChauffeurDataset(store, train_preset("M4"), seed=1, length=1, **{share: 1.5})


def test_a_mirrored_example_is_the_scene_and_its_future_flipped_about_the_egos_axis(data_dir):
    """Right-hand traffic seen as left-hand (`cosim train --mirror`): the flip keeps every
    plane in register with the waypoints and headings, and the ego where it was."""
    store = EpisodeStore(data_dir, "train", RASTER)
    u0 = RASTER.ego_px[0]
    n = RASTER.n_waypoints
    # A tick of the curves net where the 2 s future bends well off the ego's axis.
    for episode in range(len(store)):
        log, rasterizer, ticks = store.episode(episode)
        found = None
        for tick in ticks:
            recipe = ExampleRecipe(episode, int(tick), 0.0, False, False)
            plain = make_example(store, recipe, train_preset("M0"), np.random.default_rng(0))
            if abs(plain["waypoints_px"][-1, 0] - u0) > 6.0:
                found = recipe, plain
                break
        if found:
            break
    assert found is not None
    recipe, plain = found
    mirrored = make_example(
        store,
        dataclasses.replace(recipe, mirrored=True),
        train_preset("M0"),
        np.random.default_rng(0),
    )
    assert np.allclose(mirrored["waypoints_px"][:, 0], 2 * u0 - plain["waypoints_px"][:, 0])
    assert np.allclose(mirrored["waypoints_px"][:, 1], plain["waypoints_px"][:, 1])
    assert np.allclose(mirrored["heading_rad"], -plain["heading_rad"])
    assert np.array_equal(mirrored["speed_mps"], plain["speed_mps"])
    # The bend goes the other way, and the heading turns with it (u grows to the ego's right,
    # headings count counter-clockwise): a bend to the left has u falling and heading rising.
    for ex in (plain, mirrored):
        assert np.sign(ex["heading_rad"][-1]) == -np.sign(ex["waypoints_px"][-1, 0] - u0)
    # Each future ego box is centred on its waypoint in both, to a tenth of a pixel alike:
    # a flip about the wrong column would put the mirrored boxes a pixel off.
    for ex in (plain, mirrored):
        for k in range(n):
            vs, us = np.nonzero(ex["ego_box_future"][k])
            assert abs(us.mean() - ex["waypoints_px"][k, 0]) < 0.6
    offsets = [
        np.nonzero(ex["ego_box_future"][n - 1])[1].mean() - ex["waypoints_px"][n - 1, 0]
        for ex in (plain, mirrored)
    ]
    assert abs(offsets[0] + offsets[1]) < 0.1
    # The ego's current box stays on its column; the other planes are the plain ones flipped.
    ego_now = np.nonzero(mirrored["inputs"][ChannelIndex.of(RASTER).ego_box])[1]
    assert abs(ego_now.mean() - u0) < 0.6
    src = int(2 * u0) - np.arange(RASTER.width_px)
    inside = (src >= 0) & (src < RASTER.width_px)
    for key in ("inputs", "road_mask", "geom_mask", "objects_now"):
        assert np.array_equal(mirrored[key][..., inside], plain[key][..., src[inside]])
        assert not mirrored[key][..., ~inside].any()


def test_a_perturbed_example_keeps_the_span_ends_and_weighs_a_tenth(data_dir):
    store = EpisodeStore(data_dir, "train", RASTER)
    log, _, ticks = store.episode(0)
    tick = next(t for t in ticks if t >= PERTURB_HALF_SPAN and log.ticks[t].ego.speed_mps > 3)
    changed = None
    for seed in range(20):
        changed = perturbed_log(log, int(tick), np.random.default_rng(seed))
        if changed is not None:
            break
    assert changed is not None
    lo, hi = tick - PERTURB_HALF_SPAN, tick + PERTURB_HALF_SPAN
    assert np.allclose(changed.ticks[lo].ego.xy_m, log.ticks[lo].ego.xy_m)
    assert np.allclose(changed.ticks[hi].ego.xy_m, log.ticks[hi].ego.xy_m)
    assert not np.allclose(changed.ticks[tick].ego.xy_m, log.ticks[tick].ego.xy_m)
    assert changed.ticks[tick].actors is log.ticks[tick].actors  # the world is untouched
    recipe = type(
        ChauffeurDataset(store, train_preset("M1"), 0, 1).recipe(0, np.random.default_rng(0))
    )(0, int(tick), 0.0, False, True)
    example = make_example(store, recipe, train_preset("M1"), np.random.default_rng(seed))
    assert example["perturbed"] and math.isclose(example["weight"], 0.1, rel_tol=1e-6)


def test_a_lagged_example_shifts_only_the_ego_and_rejoins_the_log(data_dir):
    store = EpisodeStore(data_dir, "train", RASTER)
    log, _, ticks = store.episode(0)
    speed = np.array([t.ego.speed_mps for t in log.ticks])
    tick = int(next(t for t in ticks if 1.5 < speed[t] < 10.0 and 5 < t < len(speed) - 21))
    changed = next(
        c for seed in range(40) if (c := lagged_log(log, tick, 10, np.random.default_rng(seed)))
    )
    assert not np.allclose(changed.ticks[tick].ego.xy_m, log.ticks[tick].ego.xy_m)
    assert changed.ticks[tick].actors is log.ticks[tick].actors  # the world is untouched
    assert changed.ticks[tick].lights is log.ticks[tick].lights
    rejoin = tick + 20
    assert np.allclose(changed.ticks[rejoin].ego.xy_m, log.ticks[rejoin].ego.xy_m)
    assert changed.ticks[rejoin + 1] is log.ticks[rejoin + 1]
    recipe = ExampleRecipe(0, tick, 0.0, False, False, lagged=True)
    rng0 = np.random.default_rng(0)
    for seed in range(40):
        example = make_example(store, recipe, train_preset("M4"), np.random.default_rng(seed))
        as_logged = make_example(
            store, dataclasses.replace(recipe, lagged=False), train_preset("M4"), rng0
        )
        if not np.allclose(example["waypoints_px"], as_logged["waypoints_px"]):
            break
    else:
        raise AssertionError("no draw of 40 lagged the example")
    assert math.isclose(example["weight"], 1.0) and not example["perturbed"]
    assert not (example["inputs"] == as_logged["inputs"]).all()  # the ego and its trail moved


def test_train_logs_every_term_checkpoints_resumes_and_loads_safely(data_dir, tmp_path):
    out = tmp_path / "run"
    common = _train_argv("m4", data_dir, out)
    assert main([*common, "--steps", "2"]) == 0
    rows = list(csv.DictReader((out / "train_log.csv").open()))
    assert [int(r["step"]) for r in rows] == [1, 2]
    for term in (*IMITATION_TERMS, *ENVIRONMENT_TERMS):
        assert math.isfinite(float(rows[0][term]))
    assert main([*common, "--steps", "3", "--resume"]) == 0
    rows = list(csv.DictReader((out / "train_log.csv").open()))
    assert [int(r["step"]) for r in rows] == [1, 2, 3]
    model, raster, meta = load_model(out / "model.pt")
    assert meta["step"] == 3 and meta["loss"]["name"] == "M4" and raster == RASTER
    assert meta["policy"]["lateral_law"] == "preview"  # the default: SUMO drove the data
    state = torch.load(out / "last.pt", weights_only=True)
    assert "optimizer" in state and state["step"] == 3


def test_train_keep_checkpoints_leaves_each_checkpoints_weights_drivable(data_dir, tmp_path):
    from agent.policy import ChauffeurNetPolicy

    out = tmp_path / "run"
    argv = [*_train_argv("m4", data_dir, out), "--checkpoint-every", "2", "--keep-checkpoints"]
    assert main([*argv, "--steps", "4"]) == 0
    kept = sorted(p.name for p in (out / "checkpoints").glob("*.pt"))
    assert kept == ["step_000002.pt", "step_000004.pt"]
    second, _, meta = load_model(out / "checkpoints" / "step_000002.pt")
    fourth, _, _ = load_model(out / "checkpoints" / "step_000004.pt")
    final, _, final_meta = load_model(out / "model.pt")
    assert meta["step"] == 2 and "--keep-checkpoints" in meta["info"]["command"]
    assert meta["policy"] == final_meta["policy"]  # driven with the options model.pt is
    state = torch.load(out / "checkpoints" / "step_000002.pt", weights_only=True)
    assert "optimizer" not in state  # weights only: --resume reads last.pt

    def same(a, b) -> bool:
        pairs = zip(a.state_dict().values(), b.state_dict().values(), strict=True)
        return all(torch.equal(x, y) for x, y in pairs)

    assert same(fourth, final) and not same(second, final)  # each checkpoint its own weights
    ChauffeurNetPolicy.from_weights(out / "checkpoints" / "step_000002.pt")
    assert main([*_train_argv("m4", data_dir, tmp_path / "plain"), "--steps", "2"]) == 0
    assert not (tmp_path / "plain" / "checkpoints").exists()  # off by default

    # benchmarks/checkpoint_sweep.py drives each kept checkpoint (here every 4th step) and
    # model.pt through the same variation, each in its own folder, and runs none twice.
    suite = tmp_path / "suite.toml"
    suite.write_text(REAL_SUITE)
    sweep = [sys.executable, str(REPO_ROOT / "benchmarks" / "checkpoint_sweep.py"), str(out)]
    sweep += [str(suite), "--only", "stop", "--out", str(tmp_path / "sweep")]
    sweep += ["--every", "4", "--workers", "1"]
    first = subprocess.run(sweep, capture_output=True, text=True, cwd=REPO_ROOT, check=True)
    lines = first.stdout.splitlines()
    assert [line.split(":")[0] for line in lines] == ["step_000004.pt", "model.pt"]
    assert all(re.search(r": [01] of 1 met; stop_sign 1 [a-z_]+$", line) for line in lines), lines
    results = tmp_path / "sweep" / "step_000004" / "results.json"
    agents = {r["agent"] for r in json.loads(results.read_text())["results"]}
    assert agents == {f"chauffeurnet:{out / 'checkpoints' / 'step_000004.pt'}"}
    written = results.stat().st_mtime_ns
    again = subprocess.run(sweep, capture_output=True, text=True, cwd=REPO_ROOT, check=True)
    assert again.stdout == first.stdout and results.stat().st_mtime_ns == written


def test_train_ema_decay_keeps_the_moving_average_and_resumes_it(data_dir, tmp_path, capsys):
    def floats(path):  # the tensors the average moves (BatchNorm's step count is an integer)
        state = torch.load(path, weights_only=True)["model"]
        return {k: v for k, v in state.items() if v.is_floating_point()}

    every_step = ["--steps", "3", "--checkpoint-every", "1", "--keep-checkpoints"]
    averaged = tmp_path / "averaged"
    ema = ["--ema-decay", "0.5"]
    assert main([*_train_argv("m4", data_dir, averaged), *every_step, *ema]) == 0
    raw = [floats(averaged / "checkpoints" / f"step_00000{k}.pt") for k in (1, 2, 3)]
    # W_ema starts at the first step's weights, then W_ema <- 0.5 W_ema + 0.5 W
    second = {k: 0.5 * raw[0][k] + 0.5 * raw[1][k] for k in raw[0]}
    third = {k: 0.5 * second[k] + 0.5 * raw[2][k] for k in raw[0]}
    for kept, expected in ((averaged / "checkpoints" / "ema" / "step_000002.pt", second),
                           (averaged / "model.pt", third)):  # fmt: skip
        got = floats(kept)
        assert all(torch.allclose(got[k], expected[k], atol=1e-6) for k in expected), kept
    assert not all(torch.equal(floats(averaged / "model.pt")[k], raw[2][k]) for k in raw[2])
    meta = json.loads((averaged / "model.json").read_text())
    assert meta["info"]["ema_decay"] == 0.5 and "--ema-decay 0.5" in meta["info"]["command"]
    swept = [w.relative_to(averaged).as_posix() for w in weights_of(averaged, 2, ema=True)]
    assert swept == ["checkpoints/ema/step_000002.pt", "model.pt"]  # what `--ema` sweeps

    # The average does not move the optimizer's path: the same run without it ends on the
    # raw weights of the third step.
    plain = tmp_path / "plain"
    assert main([*_train_argv("m4", data_dir, plain), "--steps", "3"]) == 0
    assert all(torch.equal(floats(plain / "model.pt")[k], raw[2][k]) for k in raw[2])

    # Killed after the first step (--minutes 1e-5 ends the run there) and resumed: the average
    # goes on from last.pt (begun afresh, it would be 0.5 W2 + 0.5 W3).
    resumed = tmp_path / "resumed"
    argv = [*_train_argv("m4", data_dir, resumed), *every_step, *ema]
    assert main([*argv, "--minutes", "1e-5"]) == 0
    assert torch.load(resumed / "last.pt", weights_only=True)["step"] == 1
    assert main([*_train_argv("m4", data_dir, resumed), *every_step, "--resume"]) == 2
    assert "the run was started with --ema-decay; resume it with the option" in (
        capsys.readouterr().err
    )
    assert main([*argv, "--resume"]) == 0
    raw = [floats(resumed / "checkpoints" / f"step_00000{k}.pt") for k in (1, 2, 3)]
    expected = {k: 0.25 * raw[0][k] + 0.25 * raw[1][k] + 0.5 * raw[2][k] for k in raw[0]}
    got = floats(resumed / "model.pt")
    assert all(torch.allclose(got[k], expected[k], atol=1e-6) for k in expected)
    assert main([*_train_argv("m4", data_dir, plain), "--steps", "4", "--resume", *ema]) == 2
    assert "started without --ema-decay" in capsys.readouterr().err


def test_train_min_box_m_is_recorded_and_the_policy_draws_with_it(data_dir, tmp_path):
    import dataclasses

    from agent.policy import ChauffeurNetPolicy
    from cosim.raster.actor_boxes import WIDTH, actor_table
    from cosim.world.state import ActorKind, Actors

    out = tmp_path / "run"
    assert main([*_train_argv("m4", data_dir, out), "--steps", "1", "--min-box-m", "1.2"]) == 0
    _, raster, meta = load_model(out / "model.pt")
    assert raster == dataclasses.replace(RASTER, min_box_m=1.2)
    assert meta["info"]["min_box_m"] == 1.2 and "--min-box-m 1.2" in meta["info"]["command"]
    policy = ChauffeurNetPolicy.from_weights(out / "model.pt")
    walker = Actors(
        ids=np.array(["walker"]),
        kind=np.array([ActorKind.PEDESTRIAN], dtype=np.int8),
        xy_m=np.zeros((1, 2)),
        heading_rad=np.zeros(1),
        speed_mps=np.zeros(1),
        length_m=np.array([0.3]),
        width_m=np.array([0.5]),
        parked=np.zeros(1, dtype=bool),
    )
    assert actor_table(walker, policy.raster)[0, WIDTH] == pytest.approx(1.2)  # 3 px, not 1
    with pytest.raises(SystemExit) as refused:  # argparse's exit, before anything runs
        main([*_train_argv("m4", data_dir, tmp_path / "bad"), "--min-box-m", "-1"])
    assert refused.value.code == 2 and not (tmp_path / "bad").exists()


def test_train_trail_dwell_step_is_recorded_and_the_policy_draws_with_it(data_dir, tmp_path):
    import dataclasses

    from agent.policy import ChauffeurNetPolicy

    out = tmp_path / "run"
    argv = [*_train_argv("m4", data_dir, out), "--steps", "1", "--trail-dwell-step", "3"]
    assert main(argv) == 0
    _, raster, meta = load_model(out / "model.pt")
    assert raster == dataclasses.replace(RASTER, trail_dwell_step=3)
    assert meta["info"]["trail_dwell_step"] == 3
    assert "--trail-dwell-step 3" in meta["info"]["command"]
    assert ChauffeurNetPolicy.from_weights(out / "model.pt").raster.trail_dwell_step == 3
    with pytest.raises(SystemExit) as refused:  # argparse's exit, before anything runs
        main([*_train_argv("m4", data_dir, tmp_path / "bad"), "--trail-dwell-step", "192"])
    assert refused.value.code == 2 and not (tmp_path / "bad").exists()


def test_eval_open_loop_writes_json_and_a_plot(data_dir, tmp_path):
    out = tmp_path / "train"
    assert main([*_train_argv("m1", data_dir, out), "--steps", "1"]) == 0
    ev = tmp_path / "eval"
    assert (
        main(
            [
                "eval-open-loop",
                "--weights",
                str(out / "model.pt"),
                "--data",
                str(data_dir),
                "--split",
                "train",
                "--examples",
                "4",
                "--out",
                str(ev),
                "--threads",
                "1",
            ]
        )
        == 0
    )
    result = json.loads((ev / "open_loop.json").read_text())
    entry = result["weights"][str(out / "model.pt")]
    assert entry["unperturbed"]["examples"] == 4
    assert len(entry["unperturbed"]["mean_l2_px"]) == 10
    # Each figure is the mean over the examples of one waypoint's distance (px) to the
    # expert's: recomputed here one example at a time, from the same held examples.
    model, raster, _ = load_model(out / "model.pt")
    store = EpisodeStore(data_dir, "train", raster)
    examples = ChauffeurDataset(
        store, train_preset("M1"), 0, length=4, augment=False, perturb_fraction=0.0
    )
    errors = []
    for i in range(4):
        inputs, _, targets, _ = collate([examples[i]])
        predicted = model.infer(inputs).waypoints_px
        errors.append(torch.linalg.norm(predicted - targets.waypoints_px, dim=-1)[0].numpy())
    mean = np.mean(errors, axis=0)
    assert (mean > 0.0).all()  # one training step: no waypoint is exact
    np.testing.assert_allclose(entry["unperturbed"]["mean_l2_px"], mean, atol=2e-3)
    assert entry["unperturbed"]["mean_l2_px_all"] == pytest.approx(float(mean.mean()), abs=2e-3)
    assert (ev / "open_loop.png").stat().st_size > 1000


def test_training_frames_show_a_stop_sign_served_once_the_expert_stopped(stop_sign_log):
    # With the stop_sign_state aid the bridge draws a stop sign as to be served until the
    # judge's stop rule holds (cosim.world.stop_rule); examples rendered from a logged expert show
    # it served from the very tick it stops. Without it (the default) the line stays drawn.
    log = stop_sign_log
    rasterizer = rasterizer_for_log(log, RASTER, stop_sign_state=True)
    (line_s, link), *_ = [(s, lk) for s, lk in log.route.links if lk.is_stop_sign]
    front = route_front_s(log, np.arange(len(log.ticks)))
    speed = np.array([t.ego.speed_mps for t in log.ticks])
    stop = int(np.flatnonzero((speed < 0.1) & (np.abs(front - line_s) < 6.0))[0])
    assert abs(front[stop] - line_s) < 1.0  # the expert stops at the line
    before = history_from_log(log, stop - 1, RASTER)
    at = history_from_log(log, stop, RASTER)
    assert rasterizer.served_stop_signs(before) == []
    assert rasterizer.served_stop_signs(at) == [link]
    for tick in (stop, min(stop + 10, len(log.ticks) - 1)):  # still gone as it drives off
        assert rasterizer.served_stop_signs(history_from_log(log, tick, RASTER)) == [link]
    drawn, cleared = (rasterizer.render_from_log(log, t) for t in (stop - 1, stop))
    view = [rasterizer.raster_from_world(log.ticks[t].ego) for t in (stop - 1, stop)]
    assert stop_sign_px_near(drawn, view[0], link) >= 5  # 3 m of line at 0.4 m/px
    assert stop_sign_px_near(cleared, view[1], link) == 0
    others = (cleared[2] == MARK_STOP_SIGN).sum()
    assert others == (drawn[2] == MARK_STOP_SIGN).sum() - stop_sign_px_near(drawn, view[0], link)
    now = ChannelIndex.of(RASTER).lights.stop - 1  # the sign's lanes: 's', then 'g' (yield)
    to_serve, served = LIGHT_LEVELS["s"], LIGHT_LEVELS["g"]
    assert (drawn[now] == to_serve).sum() > 20 and not (drawn[now] == served).any()
    assert (cleared[now] == served).sum() > 20
    plain = rasterizer_for_log(log, RASTER).render_from_log(log, stop)  # the paper's inputs
    assert stop_sign_px_near(plain, view[1], link) >= 5 and not plain[now].any()


def test_situations_are_drawn_on_the_route_ahead_and_away_from_junctions():
    import random

    from agent.situations import JUNCTION_KEEP_OUT_M, PARKED_LATERAL_M, draw_situations
    from cosim.world.roadmap import RoadMap
    from cosim.world.route import resolve_route

    roadmap = RoadMap.load(net("town_a"))
    route = resolve_route(roadmap, edges=["W0_J00", "J00_J10", "J10_J20", "J20_J30"])
    kinds = set()
    for seed in range(40):
        for actor in draw_situations(roadmap, route, 10.0, random.Random(seed)):
            kinds.add(actor.kind)
            assert actor.edge in route.edges
            length = roadmap.lanes[roadmap.edge_lanes[actor.edge][0]].length_m
            if actor.kind == "parked":
                assert PARKED_LATERAL_M[0] <= actor.lateral_m <= PARKED_LATERAL_M[1]
                assert actor.pos_m <= length - JUNCTION_KEEP_OUT_M
            if actor.kind == "slow_vehicle":
                assert 2.0 <= actor.speed_mps <= 8.0
    assert kinds == {"parked", "slow_vehicle", "crossing_pedestrian"}


def test_sumo_expert_episodes_get_no_parked_cars(tmp_path):
    """SUMO's driver cannot leave its lane, so a parked car would only teach standing behind
    it: its episodes draw the other situations and no parked car."""
    import random

    from agent.situations import SUMO_EXPERT_ODDS, draw_situations
    from cosim.world.roadmap import RoadMap
    from cosim.world.route import resolve_route

    roadmap = RoadMap.load(net("town_a"))
    route = resolve_route(roadmap, edges=["W0_J00", "J00_J10", "J10_J20", "J20_J30"])
    kinds = {
        a.kind
        for seed in range(40)
        for a in draw_situations(roadmap, route, 10.0, random.Random(seed), SUMO_EXPERT_ODDS)
    }
    assert kinds == {"slow_vehicle", "crossing_pedestrian"}
    # datagen gives SUMO's driver those odds: the same seeds, each expert, 1 s episodes
    actors = {}
    for expert in ("idm", "sumo"):
        args = _datagen_args(tmp_path / expert)
        args.expert, args.nets, args.episodes, args.duration_s = expert, "town_a", 4, 1.0
        assert datagen_command(args) == 0
        actors[expert] = [kind for row in read_index(tmp_path / expert) for kind in row["actors"]]
    assert "parked" in actors["idm"] and "parked" not in actors["sumo"]


def test_amber_episodes_turn_the_light_ahead_amber_at_the_drawn_time_to_line(tmp_path):
    """--amber-share 1: the route's next signal turns amber in the tick the ego's time to its
    line, at its speed, falls to the drawn time (the light stress's dilemma switch)."""
    from cosim.metrics.view import EpisodeView
    from cosim.results.trace import signal_ahead

    args = _datagen_args(tmp_path)
    args.expert, args.nets, args.episodes = "idm", "signalized_intersection", 1
    args.duration_s, args.amber_share = 10.0, 1.0
    args.seed = 1  # the ego reaches its signal at a green
    assert datagen_command(args) == 0
    (row,) = read_index(tmp_path)
    drawn_s = row["amber_time_to_line_s"]
    assert 1.0 <= drawn_s <= 6.0
    view = EpisodeView(load_episode(tmp_path / row["file"]))
    letters, distance_m = signal_ahead(view)
    onsets = [i for i in range(1, len(letters)) if letters[i] == "y" != letters[i - 1]]
    assert len(onsets) == 1 and letters[onsets[0] - 1] in "gG"
    before = onsets[0] - 1  # the switch is made after this tick's observation
    speed_mps = view.log.ticks[before].ego.speed_mps
    assert drawn_s - 0.5 < distance_m[before] / speed_mps <= drawn_s


def test_a_learner_drives_until_the_handover_and_only_the_experts_ticks_are_examples(tmp_path):
    """--learner: the shipped driver drives the first 4 s, idm the rest; the index records
    the handover tick, and the dataset draws no tick before it. With an intervention gap no
    two plans stay within, the expert takes over after the first second."""
    runs = {}
    for name, learner, at_s, gap_m in (
        ("idm", None, 4.0, None),
        ("handover", WEIGHTS, 4.0, None),
        ("at0", WEIGHTS, 0.0, None),
        ("intervened", WEIGHTS, 8.0, 1e-6),
    ):
        args = _datagen_args(tmp_path / name)
        args.expert, args.nets, args.episodes = "idm", "signalized_intersection", 1
        args.duration_s, args.seed = 10.0, 1
        args.learner, args.handover_s, args.intervene_m = learner, (at_s, at_s), gap_m
        assert datagen_command(args) == 0
        (row,) = read_index(tmp_path / name)
        runs[name] = (row, load_episode(tmp_path / name / row["file"]))
    (plain_row, plain), (row, handed) = runs["idm"], runs["handover"]
    assert plain_row["learner"] is None and plain_row["handover_tick"] is None
    assert row["learner"] == str(WEIGHTS.resolve()) and row["handover_tick"] == 20
    assert row["lateral_law"] == plain_row["lateral_law"]  # the expert's law drove both
    first = range(1, 21)  # the learner's ticks
    assert not all(np.allclose(handed.ticks[i].ego.xy_m, plain.ticks[i].ego.xy_m) for i in first)
    # handed over at once, the episode is the expert's own, tick for tick
    _, at_once = runs["at0"]
    assert len(at_once.ticks) == len(plain.ticks)
    assert all(
        np.allclose(a.ego.xy_m, b.ego.xy_m) for a, b in zip(at_once.ticks, plain.ticks, strict=True)
    )
    store = EpisodeStore(tmp_path / "handover", "train", RASTER)
    _, _, ticks = store.episode(0)
    assert len(ticks) and ticks.min() >= 20
    plain_store = EpisodeStore(tmp_path / "idm", "train", RASTER)
    assert plain_store.episode(0)[2].min() < 20
    assert row["intervened"] is False and plain_row["intervened"] is None
    early, _ = runs["intervened"]
    assert early["intervened"] is True and early["intervene_gap_m"] == 1e-6
    assert early["handover_tick"] == INTERVENE_AFTER_TICKS - 1  # not the drawn 40


def test_slow_leaders_are_slower_than_their_lane_allows():
    """On the 30 m curve (7.74 m/s) a leader drawn at up to 8 m/s would be refused by SUMO
    mid-episode: the draw stays below 0.8 of its lane's limit (room for SUMO's speed factor)."""
    import random

    from agent.situations import draw_situations
    from cosim.world.roadmap import RoadMap
    from cosim.world.route import resolve_route

    roadmap = RoadMap.load(net("curves"))
    route = resolve_route(roadmap, edges=["r30", "s1"])
    leaders = [
        a
        for seed in range(60)
        for a in draw_situations(roadmap, route, 0.0, random.Random(seed))
        if a.kind == "slow_vehicle"
    ]
    assert any(a.edge == "r30" for a in leaders)
    for a in leaders:
        limit = roadmap.lanes[roadmap.edge_lanes[a.edge][a.lane]].speed_limit_mps
        assert 2.0 <= a.speed_mps <= 0.8 * limit


def test_idm_expert_episodes_pass_the_parked_cars_they_meet(tmp_path):
    """datagen with the idm expert: the harness drives the ego with the planner; where the
    logged ego got past a parked car, it left the lane centre to do so."""
    args = _datagen_args(tmp_path)
    # Seed 528 on straight_road draws a parked car the ego reaches within seconds.
    args.expert, args.nets, args.episodes, args.duration_s = "idm", "straight_road", 1, 20.0
    args.seed = 528
    assert datagen_command(args) == 0
    rows = read_index(tmp_path)
    assert all(r["expert"] == "idm" and "faults" in r for r in rows)
    passed = 0
    for row in rows:
        log = load_episode(tmp_path / row["file"])
        first = log.ticks[0].actors
        parked_s = [log.route.project(xy)[0] for xy in first.xy_m[first.parked]]
        ego = [log.route.project(t.ego.xy_m) for t in log.ticks]
        for s_car in parked_s:
            if ego[-1][0] > s_car + 5.0:
                beside = [abs(lat) for s, lat, _ in ego if abs(s - s_car) < 3.0]
                assert max(beside) > 0.4
                passed += 1
    assert passed > 0


def test_lateral_law_drives_the_idm_expert_with_it_and_a_resume_keeps_it(tmp_path):
    """--lateral-law reactive: the index names the law, the same seed's ego moves otherwise
    than with the default law on the same curves, and the folder refuses the other law."""
    args = _datagen_args(tmp_path / "reactive")
    args.expert, args.nets, args.episodes, args.duration_s = "idm", "curves", 1, 12.0
    args.lateral_law = "reactive"
    assert datagen_command(args) == 0
    (reactive,) = read_index(tmp_path / "reactive")
    assert reactive["lateral_law"] == "reactive"
    args.out, args.lateral_law = tmp_path / "default", None
    assert datagen_command(args) == 0
    (preview,) = read_index(tmp_path / "default")
    assert preview["lateral_law"] == "preview" and preview["route_edges"] == reactive["route_edges"]
    paths = [
        np.array([t.ego.xy_m for t in load_episode(tmp_path / d / r["file"]).ticks])
        for d, r in (("reactive", reactive), ("default", preview))
    ]
    n = min(len(p) for p in paths)
    assert np.abs(paths[0][:n] - paths[1][:n]).max() > 0.05  # the law steered (0.17 m)
    args.lateral_law = "reactive"  # the default-law folder, resumed with the other law
    with pytest.raises(ConfigError, match="driven with preview"):
        datagen_command(args)
    args.expert = "sumo"
    with pytest.raises(ConfigError, match="--lateral-law"):
        datagen_command(args)


def test_quiet_episodes_have_no_background_traffic_but_keep_their_situations(tmp_path):
    args = _datagen_args(tmp_path)
    args.nets, args.episodes, args.duration_s, args.quiet_share = "grid_signalized", 2, 8.0, 1.0
    assert datagen_command(args) == 0
    rows = read_index(tmp_path)
    assert len(rows) == 2 and all(r["quiet"] for r in rows)
    for row in rows:
        log = load_episode(tmp_path / row["file"])
        seen = {i for t in log.ticks for i in t.actors.ids}
        assert len(seen) <= len(row["actors"]), sorted(seen)[:5]  # no car of SUMO's demand
    # the same seeds without the quiet share: SUMO's demand drives through the grid
    loud = tmp_path / "loud"
    args.out, args.quiet_share = loud, 0.0
    assert datagen_command(args) == 0
    cars = [{i for t in load_episode(loud / r["file"]).ticks for i in t.actors.ids}
            for r in read_index(loud)]  # fmt: skip
    assert all(not r["quiet"] for r in read_index(loud)) and sum(len(c) for c in cars) > 10


def test_fast_emphasis_weights_ticks_whose_future_is_fast(data_dir):
    store = EpisodeStore(data_dir, "train", RASTER)
    log, _, ticks = store.episode(0)
    n = RASTER.n_waypoints
    weights = tick_weights(log, ticks, n, DrawEmphasis(fast=4.0))
    speeds = np.array([t.ego.speed_mps for t in log.ticks])
    fast = np.array([speeds[t + 1 : t + 1 + n].mean() >= 9.0 for t in ticks])
    assert fast.any() and not fast.all()
    assert (weights[fast] == 4.0).all() and (weights[~fast] == 1.0).all()


PASS_PARKED_CAR = f"""
[[scenario]]
name = "pass_parked_car"
net = "{net("two_way_stop_straight")}"
ego = {{ edges = ["main0", "main1"], depart_pos_m = 20.0, depart_speed_mps = 8.0 }}
duration_s = 20.0
actor = [{{ kind = "parked", id = "parked_car", edge = "main0", pos_m = 100.0, lateral_m = -1.2 }}]
"""


def test_passing_emphasis_weights_the_ticks_that_move_over_around_a_parked_car(tmp_path):
    log = run_one(PASS_PARKED_CAR, "idm", tmp_path).log
    n = RASTER.n_waypoints
    ticks = usable_ticks(log, n)
    weights = tick_weights(log, ticks, n, DrawEmphasis(passing=4.0))
    assert set(np.unique(weights)) == {1.0, 4.0}
    # Independent of the route: the ego's sideways distance from the straight street's lane
    # centre (the eastbound lane of main0 / main1 runs along y = 148.4).
    off_m = np.array([abs(t.ego.xy_m[1] - 148.4) for t in log.ticks])
    assert off_m.max() > 0.9  # the expert moved over by most of the car's intrusion
    future_off = np.array([off_m[t : t + n + 1].max() for t in ticks])
    assert (weights[future_off > PASS_LATERAL_M + 0.05] == 4.0).all()
    assert (weights[future_off < PASS_LATERAL_M - 0.05] == 1.0).all()
    parked_x = next(t.actors.xy_m[0][0] for t in log.ticks if len(t.actors))
    ego_x = np.array([log.ticks[t].ego.xy_m[0] for t in ticks])
    assert (weights[ego_x < parked_x - 60.0] == 1.0).all()  # cruising far before it: no pass


def test_nudge_emphasis_weights_a_pass_only_with_the_standing_car_in_view(tmp_path):
    import dataclasses

    log = run_one(PASS_PARKED_CAR, "idm", tmp_path).log
    n = RASTER.n_waypoints
    ticks = usable_ticks(log, n)
    passing_w = tick_weights(log, ticks, n, DrawEmphasis(passing=4.0))
    nudging_w = tick_weights(log, ticks, n, DrawEmphasis(nudging=4.0))
    # Every tick of this pass sees the parked car within the zone (15 m behind to 40 m
    # ahead): the nudging ticks are the passing ones, bar those whose car is still far ahead.
    assert (nudging_w == 4.0).sum() >= 0.8 * (passing_w == 4.0).sum() > 0
    assert not np.any((nudging_w == 4.0) & (passing_w == 1.0))
    # The same moves with the car driving at 5 m/s, or with no car at all: the expert's line
    # is there but not its reason, so nothing is drawn more often.
    for actors_of in (
        lambda a: dataclasses.replace(a, speed_mps=np.full(len(a), 5.0)),
        lambda a: a.select(np.zeros(len(a), dtype=bool)),
    ):
        other = dataclasses.replace(
            log, ticks=[dataclasses.replace(t, actors=actors_of(t.actors)) for t in log.ticks]
        )
        assert np.array_equal(tick_weights(other, ticks, n, DrawEmphasis(passing=4.0)), passing_w)
        assert (tick_weights(other, ticks, n, DrawEmphasis(nudging=4.0)) == 1.0).all()


def _at_signal_c(to_edge: str) -> str:
    """A drive from 120 m along w_in to the signal of junction C; the signal program shifted so
    that its red ends 4 s into the run (then a minor green for the left turn to n_out, a
    priority green for the through links to e_out)."""
    return f"""
[[scenario]]
name = "to_{to_edge}"
net = "{net("signalized_intersection")}"
ego = {{ from_edge = "w_in", to_edge = "{to_edge}", depart_pos_m = 120.0, depart_speed_mps = 8.0 }}
duration_s = 20.0
lights = {{ offset_s = 40.0 }}
"""


def test_minor_green_emphasis_weights_the_approach_and_junction_of_a_turn_that_gives_way(
    tmp_path,
):
    n = RASTER.n_waypoints
    left = run_one(_at_signal_c("n_out"), "idm", tmp_path / "left").log
    ticks = usable_ticks(left, n)
    weights = tick_weights(left, ticks, n, DrawEmphasis(minor_green=0.1))
    assert set(np.unique(weights)) == {0.1, 1.0}
    # Read from the log, independent of the route's arc length: link 15 (w_in lane 3 to n_out)
    # letter, and the ego's front while it still heads east before the line at x = 236.4.
    letter = np.array([left.ticks[t].lights.letter("C", 15) for t in ticks])
    front_x = np.array([left.ticks[t].ego.xy_m[0] + 2.25 for t in ticks])
    heading_east = np.array([abs(left.ticks[t].ego.heading_rad) < 0.1 for t in ticks])
    assert (weights[letter != "g"] == 1.0).all()  # the red of the first 4 s: drawn as any tick
    approach = (letter == "g") & heading_east & (front_x > 236.4 - 39.5) & (front_x < 236.4)
    assert approach.sum() >= 5
    assert (weights[approach] == 0.1).all()
    assert (weights[(letter == "g") & (front_x < 236.4 - 40.5) & heading_east] == 1.0).all()
    # The same light's priority green for the through links: no tick is a minor green's.
    through = run_one(_at_signal_c("e_out"), "idm", tmp_path / "through").log
    through_ticks = usable_ticks(through, n)
    assert {through.ticks[t].lights.letter("C", 13) for t in through_ticks} >= {"G"}
    assert (tick_weights(through, through_ticks, n, DrawEmphasis(minor_green=0.1)) == 1.0).all()


def test_one_loader_for_the_run_draws_what_each_epoch_drew(data_dir):
    """TrainingDraws serves a whole run (resumed at any step) with the examples the
    per-epoch datasets drew: step s holds epoch s // STEPS_PER_EPOCH's."""
    from agent.train import TrainingDraws

    store = EpisodeStore(data_dir, "train", RASTER)
    dataset = ChauffeurDataset(store, train_preset("M0"), seed=0, length=4)  # 2 steps of 2
    draws = TrainingDraws(dataset, batch=2, first_step=1, steps=4)
    assert len(draws) == 6
    for i, (epoch, within) in enumerate([(0, 2), (0, 3), (1, 0), (1, 1)]):
        dataset.epoch = epoch
        expected = dataset[within]["waypoints_px"]
        assert np.array_equal(draws[i]["waypoints_px"], expected)


def test_train_without_signal_stop_lines_is_recorded_and_the_policy_draws_so(data_dir, tmp_path):
    import dataclasses

    from agent.policy import ChauffeurNetPolicy

    out = tmp_path / "run"
    argv = [*_train_argv("m4", data_dir, out), "--steps", "1", "--no-signal-stop-lines"]
    assert main(argv) == 0
    _, raster, meta = load_model(out / "model.pt")
    assert raster == dataclasses.replace(RASTER, signal_stop_lines=False)
    assert meta["info"]["signal_stop_lines"] is False
    assert "--no-signal-stop-lines" in meta["info"]["command"]
    assert ChauffeurNetPolicy.from_weights(out / "model.pt").raster.signal_stop_lines is False


def test_train_keep_plans_of_logs_the_pull_records_it_and_refuses_another_model(
    data_dir, tmp_path, capsys
):
    import dataclasses

    from agent.checkpoint import save_checkpoint
    from agent.config import LossConfig
    from agent.model import ChauffeurNet

    first = tmp_path / "first"
    assert main([*_train_argv("m4", data_dir, first), "--steps", "1"]) == 0
    ref = first / "model.pt"
    out = tmp_path / "kept"
    argv = [*_train_argv("m4", data_dir, out), "--steps", "2", "--init", str(ref)]
    assert main([*argv, "--keep-plans-of", str(ref), "--keep-plans-weight", "3"]) == 0
    rows = list(csv.DictReader((out / "train_log.csv").open()))
    assert len(rows) == 2 and all(float(r["loss_keep_plans"]) >= 0.0 for r in rows)
    _, _, meta = load_model(out / "model.pt")
    assert meta["info"]["keep_plans_of"] == str(ref)
    assert meta["info"]["keep_plans_weight"] == 3.0
    assert f"--keep-plans-of {ref} --keep-plans-weight 3.0" in meta["info"]["command"]

    other_cfg = dataclasses.replace(ModelConfig.default(), agent_width=16)
    other = tmp_path / "other.pt"
    model = ChauffeurNet(other_cfg)
    save_checkpoint(other, model, raster_config_for(other_cfg), LossConfig(), {}, step=0)
    refused = tmp_path / "refused"
    capsys.readouterr()
    argv = [*_train_argv("m4", data_dir, refused), "--steps", "1", "--keep-plans-of", str(other)]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "--keep-plans-of" in err and "agent_width" in err and "Traceback" not in err
    assert not (refused / "train_log.csv").exists()
