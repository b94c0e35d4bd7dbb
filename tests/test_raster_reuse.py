"""Frames drawn by keeping what did not change (cosim.raster.frame_planes) against full redraws,
byte for byte, on the ticks of real SUMO runs; the frame buffer, the pose arrays and the object
channels' compiled pass."""

from pathlib import Path

import numpy as np
import pytest
from conftest import net, run_one

from cosim.observe.history import History
from cosim.paths import NETS_DIR
from cosim.raster import route_projection
from cosim.raster.actor_boxes import draw_actor_frames
from cosim.raster.config import ChannelIndex, RasterConfig
from cosim.raster.dynamic_layers import draw_boxes
from cosim.raster.frame_planes import FramePlanes
from cosim.raster.rasterizer import rasterizer_for_log
from cosim.raster.transform import raster_from_world
from cosim.world.episode import EpisodeLog
from cosim.world.state import ActorKind, Actors, EgoState, LightStates

IX = ChannelIndex.of(RasterConfig())
SIGNAL_ROUTES = NETS_DIR / "src/signalized_intersection/signalized_intersection.rou.xml"

# The signalized junction with its flows: the ego drives up, waits at the red light (about 9 s),
# drives on.
WAITS_AT_A_LIGHT = f"""
[[scenario]]
name = "waits"
net = "{net("signalized_intersection")}"
warmup_s = 20.0
duration_s = 20.0
seed = 7
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_pos_m = 100.0, depart_speed_mps = 6.0 }}
traffic = {{ route_files = ["{SIGNAL_ROUTES}"] }}
"""

STOP_SIGN = f"""
[[scenario]]
name = "stop_sign"
net = "{net("two_way_stop_straight")}"
ego = {{ edges = ["main0", "main1"], depart_pos_m = 150.0, depart_speed_mps = 8.0 }}
duration_s = 16.0
"""


@pytest.fixture(scope="module")
def waiting_log(tmp_path_factory) -> EpisodeLog:
    return run_one(WAITS_AT_A_LIGHT, "idm", tmp_path_factory.mktemp("waits")).log


def live_histories(log: EpisodeLog, config: RasterConfig) -> list[History]:
    """The history after each tick, as the closed loop holds it (one ring, pushed every tick)."""
    h, out = History(config), []
    for rec in log.ticks:
        h.push_parts(rec.time_s, rec.actors, rec.lights, rec.ego)
        out.append(h.copy())
    return out


def still_ticks(log: EpisodeLog) -> int:
    xy = np.array([r.ego.xy_m for r in log.ticks])
    return int((np.abs(np.diff(xy, axis=0)).sum(axis=1) == 0.0).sum())


def test_kept_frames_equal_full_redraws_along_a_real_run(waiting_log: EpisodeLog) -> None:
    log = waiting_log
    assert 20 <= still_ticks(log) <= len(log.ticks) - 30  # it waits, and it drives
    kept, redrawn = rasterizer_for_log(log), rasterizer_for_log(log)
    kept_planes = []
    for k, h in enumerate(live_histories(log, kept.config)):
        got = kept.render(h, reuse_buffer=True)
        redrawn.forget_frame()
        want = redrawn.render(h)
        assert np.array_equal(got, want), f"tick {k}"
        assert kept.last_visible_actors == redrawn.last_visible_actors
        kept_planes.append(kept.planes_kept)
        if k % 25 == 0:  # a brand-new rasterizer draws the same frame
            assert np.array_equal(got, rasterizer_for_log(log).render(h)), f"tick {k}"
    # While the ego waits nearly every plane is kept (the newest objects frame is drawn, the
    # trail moves on); while it moves the view changes and nothing is.
    assert max(kept_planes) >= IX.past_poses - 1
    assert min(kept_planes[1:]) == 0


def test_switching_options_between_frames_never_reuses_a_wrong_plane(
    waiting_log: EpisodeLog,
) -> None:
    # The same waiting ticks with ablations, rotations, past dropout, a road mask cut out and
    # logged histories in between: each frame equals a fresh rasterizer's.
    log = waiting_log
    xy = np.array([r.ego.xy_m for r in log.ticks])
    still = np.flatnonzero(np.abs(np.diff(xy, axis=0)).sum(axis=1) == 0.0) + 1
    kept = rasterizer_for_log(log)
    cases = [
        {},
        {"ablation": ("vehicles",)},
        {},
        {"rotation_rad": 0.2},
        {"past_dropout": True},
        {},
        {"ablation": ("vehicles", "stop_signs")},
    ]
    for n, tick in enumerate(still[: 2 * len(cases)]):
        kwargs = cases[n % len(cases)]
        got = kept.render_from_log(log, int(tick), **kwargs)
        want = rasterizer_for_log(log).render_from_log(log, int(tick), **kwargs)
        assert np.array_equal(got, want), (int(tick), kwargs)
        if n % 3 == 0:
            kept.road_mask(kept.raster_from_world(log.ticks[0].ego))


def test_stop_sign_states_are_redrawn_as_the_stop_is_made(tmp_path: Path) -> None:
    # With the stop-sign aid the lights frames and markings follow the stops the history
    # shows: kept frames along an expert's stop equal full redraws.
    log = run_one(STOP_SIGN, "expert", tmp_path).log
    assert still_ticks(log) >= 1
    kept = rasterizer_for_log(log, stop_sign_state=True)
    redrawn = rasterizer_for_log(log, stop_sign_state=True)
    for k, h in enumerate(live_histories(log, kept.config)):
        redrawn.forget_frame()
        assert np.array_equal(kept.render(h), redrawn.render(h)), f"tick {k}"


def test_the_frame_buffer_is_reused_and_read_only(waiting_log: EpisodeLog) -> None:
    r = rasterizer_for_log(waiting_log)
    histories = live_histories(waiting_log, r.config)[:3]
    a = r.render(histories[0], reuse_buffer=True)
    assert not a.flags.writeable
    with pytest.raises(ValueError):
        a[0, 0, 0] = 1
    b = r.render(histories[1], reuse_buffer=True)
    assert np.shares_memory(a, b)
    fresh = r.render(histories[2])  # the default: a new array of its own
    assert fresh.flags.writeable and not np.shares_memory(fresh, b)
    fresh[:] = 7  # writing into it leaves the next frame alone
    again = r.render(histories[2])
    r.forget_frame()
    assert np.array_equal(again, r.render(histories[2]))


def test_plane_moves_run_in_an_order_that_reads_every_source_first() -> None:
    planes = FramePlanes(4, 2, 3)
    planes.start(hold=())
    for p in range(4):
        planes.frame[p] = p + 1
        planes.drawn(p, ("k", p))
    planes.finish()
    # A reversal (two swaps: cycles) and a shift, each against the frame before.
    for order in ([3, 2, 1, 0], [1, 2, 3, 3]):
        before = planes.frame.copy()
        keys_before = [planes._keys[p] for p in range(4)]
        planes.start(hold=())
        done = planes.reuse(range(4), [keys_before[p] for p in order])
        planes.finish()
        assert all(done)
        assert [int(planes.frame[p, 0, 0]) for p in range(4)] == [
            int(before[q, 0, 0]) for q in order
        ]


def test_the_pose_arrays_follow_the_history_over_many_ticks() -> None:
    # past_poses from the arrays the history keeps, against the poses recomputed from its
    # entries, while the ring compacts its arrays many times over; copies stay independent.
    config = RasterConfig()
    rng = np.random.default_rng(3)
    h = History(config)
    snapshot_copy = None
    for k in range(300):
        ego = EgoState(rng.uniform(-50, 50, 2), float(rng.uniform(-3, 3)), 5.0)
        h.push_parts(0.2 * k + rng.uniform(0, 0.05), Actors.empty(), LightStates({}), ego)
        if k == 150:
            snapshot_copy, frozen = h.copy(), h.past_poses()
        times = np.array([t for t, _ in h.timed_ego_states()])
        xy = np.array([e.xy_m for _, e in h.timed_ego_states()])
        heading = np.array([e.heading_rad for _, e in h.timed_ego_states()])
        want = h.time_s - config.dt_s * np.arange(config.n_pose_points - 1, -1, -1)
        want = want[want >= times[0] - 1e-6]
        idx = np.searchsorted(times, want + 1e-6, side="right") - 1
        got_xy, got_heading = h.past_poses()
        assert np.array_equal(got_xy, xy[idx]) and np.array_equal(got_heading, heading[idx])
    assert snapshot_copy is not None
    assert all(
        np.array_equal(a, b) for a, b in zip(snapshot_copy.past_poses(), frozen, strict=True)
    )


def test_the_object_pass_fills_what_one_box_at_a_time_fills() -> None:
    # Several frames of random actors (all kinds, overlapping, some beyond the view, a few
    # smaller than min_box_m) in one compiled pass, against each box drawn by draw_boxes in
    # level order: the same pixels, and the same counts within the view's radius.
    config = RasterConfig()
    rng = np.random.default_rng(8)
    for trial in range(20):
        ego_xy = rng.uniform(-100, 100, 2)
        m = raster_from_world(ego_xy, float(rng.uniform(-np.pi, np.pi)), config, 0.1 * trial)
        frames = []
        for _ in range(3):
            n = int(rng.integers(0, 60))
            kinds = rng.choice([ActorKind.VEHICLE, ActorKind.CYCLIST, ActorKind.PEDESTRIAN], n)
            frames.append(
                Actors(
                    ids=np.array([f"a{i}" for i in range(n)], dtype=object),
                    kind=np.array(kinds, dtype=np.int8),
                    xy_m=ego_xy + rng.uniform(-110, 110, (n, 2)),
                    heading_rad=rng.uniform(-np.pi, np.pi, n),
                    speed_mps=np.zeros(n),
                    length_m=rng.uniform(0.1, 6.0, n),
                    width_m=rng.uniform(0.1, 2.5, n),
                    parked=np.zeros(n, dtype=bool),
                )
            )
        drop = trial % 2 == 1
        got = np.zeros((3, 400, 400), np.uint8)
        counts = draw_actor_frames(got, m, frames, config, ego_xy, drop_vehicles=drop)
        want = np.zeros_like(got)
        want_counts = []
        levels = {ActorKind.VEHICLE: 255, ActorKind.CYCLIST: 192, ActorKind.PEDESTRIAN: 128}
        for k, a in enumerate(frames):
            near = np.linalg.norm(a.xy_m - ego_xy, axis=1) <= config.view_radius_m + 5.0
            if drop:
                near &= a.kind != ActorKind.VEHICLE
            want_counts.append(int(near.sum()))
            size = np.maximum(np.stack([a.length_m, a.width_m], 1), config.min_box_m)
            for kind in sorted(levels, key=levels.get):  # brighter kinds drawn last
                i = np.flatnonzero(near & (a.kind == kind))
                draw_boxes(want[k], m, a.xy_m[i], a.heading_rad[i], size[i, 0], size[i, 1],
                           levels[kind])  # fmt: skip
        assert counts == want_counts
        assert np.array_equal(got, want), trial


def test_the_compiled_route_projection_is_the_route_s_own(waiting_log: EpisodeLog) -> None:
    # Bit for bit: arc length and lateral offset of route.project (with and without a search
    # hint), and route.point_at, on points around a real route and beyond its ends.
    route = waiting_log.route
    rng = np.random.default_rng(4)
    for k in range(3000):
        s = float(rng.uniform(-20.0, route.length_m + 20.0))
        xy = route.point_at(min(max(s, 0.0), route.length_m)) + rng.normal(0.0, 4.0, 2)
        hint = None if k % 3 == 0 else s + float(rng.normal(0.0, 10.0))
        assert route_projection.project_s(route, xy, hint) == route.project(xy, s_hint=hint)[:2]
        assert np.array_equal(route_projection.point_at(route, s), route.point_at(s))
    for s in route.s_m:  # exactly on the vertices
        assert np.array_equal(route_projection.point_at(route, s), route.point_at(s))
