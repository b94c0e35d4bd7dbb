"""The perception model: statistics match the settings, delays shift by whole ticks, the
Kalman tracker beats raw noisy detections on a real logged episode."""

from dataclasses import replace

import numpy as np
import pytest
from conftest import run_one

from cosim.observe.perception import Perception
from cosim.paths import NETS_DIR
from cosim.scenario.config import PerceptionConfig
from cosim.world.state import (
    UNKNOWN_LIGHT,
    ActorKind,
    Actors,
    EgoState,
    LightStates,
    Snapshot,
    SumoEgoView,
)

GRID = NETS_DIR / "grid_signalized.net.xml"


def crowd(n: int, tick: int = 0) -> Actors:
    k = np.arange(n, dtype=float)
    return Actors(
        ids=np.array([f"v{i}" for i in range(n)], dtype=object),
        kind=np.full(n, int(ActorKind.VEHICLE), dtype=np.int8),
        xy_m=np.stack([10.0 * k + tick, np.full(n, 5.0)], axis=1),
        heading_rad=np.zeros(n),
        speed_mps=np.full(n, 5.0),
        length_m=np.full(n, 4.5),
        width_m=np.full(n, 1.8),
        parked=np.zeros(n, dtype=bool),
    )


def snap(tick: int, actors: Actors, lights: dict[str, str] | None = None) -> Snapshot:
    view = SumoEgoView(True, np.array([0.0, 0.0]), "", 0.0)
    return Snapshot(0.2 * tick, tick, actors, LightStates(lights or {"J": "rGy"}), view)


def test_perfect_by_default_returns_the_input() -> None:
    s = snap(0, crowd(5))
    assert Perception(PerceptionConfig(), seed=1).observe(s) is s


def test_noise_statistics_match_settings() -> None:
    p = Perception(PerceptionConfig(position_noise_m=0.5, heading_noise_rad=0.05), seed=2)
    dx, dh = [], []
    for t in range(60):
        truth = crowd(200, t)
        seen = p.observe(snap(t, truth)).actors
        dx.append(seen.xy_m - truth.xy_m)
        dh.append(seen.heading_rad - truth.heading_rad)
    dx, dh = np.concatenate(dx), np.concatenate(dh)
    assert abs(dx.std() / 0.5 - 1.0) < 0.1 and abs(dx.mean()) < 0.02
    assert abs(dh.std() / 0.05 - 1.0) < 0.1


def test_miss_rate_and_false_positive_rate() -> None:
    p = Perception(PerceptionConfig(miss_prob=0.3, false_positives_per_tick=2.0), seed=3)
    seen_true, fps = 0, 0
    ticks = 200
    for t in range(ticks):
        a = p.observe(snap(t, crowd(50, t)), EgoState(np.array([100.0, 5.0]), 0.0, 0.0)).actors
        is_fp = np.array([str(i).startswith("fp:") for i in a.ids], dtype=bool)
        seen_true += int((~is_fp).sum())
        fps += int(is_fp.sum())
        d = np.linalg.norm(a.xy_m[is_fp] - [100.0, 5.0], axis=1)
        assert ((d >= 5.0) & (d <= 40.0)).all()
    assert abs(1.0 - seen_true / (50 * ticks) - 0.3) < 0.02
    assert abs(fps / ticks - 2.0) < 0.25


def test_latency_and_light_lag_shift_by_whole_ticks() -> None:
    p = Perception(PerceptionConfig(latency_ticks=3, light_lag_ticks=2), seed=4)
    outs = [p.observe(snap(t, crowd(3, t), {"J": "rGy"[t % 3] * 3})) for t in range(10)]
    for t in range(5, 10):
        assert outs[t].tick == t  # the time stays "now"; the content is old
        np.testing.assert_allclose(outs[t].actors.xy_m, crowd(3, t - 3).xy_m)
        assert outs[t].lights.states["J"] == "rGy"[(t - 5) % 3] * 3
    np.testing.assert_allclose(outs[1].actors.xy_m, crowd(3, 0).xy_m)  # oldest at the start


def test_light_dropout_reads_unknown() -> None:
    p = Perception(PerceptionConfig(light_dropout_prob=0.25), seed=5)
    lights = {f"J{i}": "GGrr" for i in range(40)}
    unknown = 0
    for t in range(50):
        states = p.observe(snap(t, crowd(1), lights)).lights.states
        unknown += sum(s == UNKNOWN_LIGHT * 4 for s in states.values())
        assert all(s in ("GGrr", UNKNOWN_LIGHT * 4) for s in states.values())
    assert abs(unknown / (40 * 50) - 0.25) < 0.03


def test_seeded_and_deterministic() -> None:
    c = PerceptionConfig(
        position_noise_m=0.3, miss_prob=0.2, false_positives_per_tick=1.0, track=True
    )
    runs = []
    for _ in range(2):
        p = Perception(c, seed=11)
        runs.append([p.observe(snap(t, crowd(20, t))).actors.xy_m for t in range(15)])
    for a, b in zip(*runs, strict=True):
        np.testing.assert_array_equal(a, b)


@pytest.fixture(scope="module")
def grid_ticks(tmp_path_factory) -> list:
    text = f"""
[[scenario]]
name = "grid"
net = "{GRID}"
duration_s = 16.0
warmup_s = 60.0
seed = 5
ego = {{ from_edge = "W1_J01", to_edge = "J31_E1", depart_pos_m = 20.0, depart_speed_mps = 8.0 }}
traffic = {{ route_files = ["{NETS_DIR}/src/grid_signalized/grid_signalized.rou.xml"] }}
"""
    return run_one(text, "idm", tmp_path_factory.mktemp("perc_ep")).log.ticks


def test_tracker_reduces_position_error_on_a_real_episode(grid_ticks) -> None:
    noisy = PerceptionConfig(position_noise_m=1.0)
    raw = Perception(noisy, seed=7)
    tracked = Perception(replace(noisy, track=True), seed=7)
    err_raw, err_trk = [], []
    for rec in grid_ticks:
        s = Snapshot(rec.time_s, rec.tick, rec.actors, rec.lights, rec.sumo_ego)
        truth = {str(i): xy for i, xy in zip(rec.actors.ids, rec.actors.xy_m, strict=True)}
        a, b = raw.observe(s).actors, tracked.observe(s).actors
        if rec.tick < 10:
            continue
        err_raw += [np.linalg.norm(xy - truth[str(i)]) for i, xy in zip(a.ids, a.xy_m, strict=True)]
        err_trk += [
            np.linalg.norm(xy - truth[str(i)])
            for i, xy in zip(b.ids, b.xy_m, strict=True)
            if str(i) in truth
        ]
    assert len(err_trk) > 1000
    rmse_raw = float(np.sqrt(np.mean(np.square(err_raw))))
    rmse_trk = float(np.sqrt(np.mean(np.square(err_trk))))
    assert rmse_raw == pytest.approx(np.sqrt(2.0), rel=0.05)
    assert rmse_trk < 0.8 * rmse_raw


def test_tracker_coasts_through_misses_and_hides_one_tick_false_positives() -> None:
    p = Perception(
        PerceptionConfig(miss_prob=0.5, false_positives_per_tick=1.0, track=True), seed=9
    )
    shown = []
    for t in range(40):
        shown.append(p.observe(snap(t, crowd(10, t))).actors)
    late = shown[10:]
    assert all(not any(str(i).startswith("fp:") for i in a.ids) for a in late)
    assert np.mean([len(a) for a in late]) > 9.0  # misses are bridged by coasting tracks
