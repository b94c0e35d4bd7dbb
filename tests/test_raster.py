"""Rasterized inputs and targets on real SUMO nets: exact transforms, every channel on hand-built
scenes, ablations, and the alignment of inputs and targets under view rotation."""

import cv2
import numpy as np
import pytest
from conftest import run_one, stop_sign_px_near

from cosim.observe.history import History
from cosim.paths import NETS_DIR
from cosim.raster import config as cfg
from cosim.raster.config import ChannelIndex, RasterConfig
from cosim.raster.rasterizer import Rasterizer, rasterizer_for_log
from cosim.raster.targets import smooth_curve, targets_from_log
from cosim.raster.transform import apply, raster_from_world, world_from_raster
from cosim.world.episode import EpisodeLog
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route
from cosim.world.state import ActorKind, Actors, EgoState, LightStates, Snapshot, SumoEgoView

SIGNAL_NET = NETS_DIR / "signalized_intersection.net.xml"
SIGNAL_ROUTES = NETS_DIR / "src/signalized_intersection/signalized_intersection.rou.xml"
STOP_NET = NETS_DIR / "two_way_stop_straight.net.xml"
IX = ChannelIndex.of(RasterConfig())
N_LINKS = 20  # tls C: 16 car links + 4 crossings


def actors(rows: list[tuple[str, int, float, float, float, float, float]]) -> Actors:
    """rows: (id, kind, x, y, heading, length, width)."""
    if not rows:
        return Actors.empty()
    a = np.array([r[1:] for r in rows], dtype=float)
    return Actors(
        ids=np.array([r[0] for r in rows], dtype=object),
        kind=a[:, 0].astype(np.int8),
        xy_m=a[:, 1:3],
        heading_rad=a[:, 3],
        speed_mps=np.zeros(len(rows)),
        length_m=a[:, 4],
        width_m=a[:, 5],
        parked=np.zeros(len(rows), dtype=bool),
    )


def snapshot(tick: int, acts: Actors, lights: dict[str, str]) -> Snapshot:
    view = SumoEgoView(True, np.zeros(2), "", 0.0)
    return Snapshot(tick * 0.2, tick, acts, LightStates(lights), view)


def lights_c(red: tuple[int, ...]) -> dict[str, str]:
    s = ["G"] * N_LINKS
    for i in red:
        s[i] = "r"
    return {"C": "".join(s)}


@pytest.fixture(scope="module")
def signal_map() -> tuple[RoadMap, Rasterizer]:
    rm = RoadMap.load(SIGNAL_NET)
    route = resolve_route(rm, from_edge="w_in", to_edge="e_out")
    return rm, Rasterizer(rm, route)


def ego_at(x: float, y: float = 242.0, heading: float = 0.0) -> EgoState:
    return EgoState(np.array([x, y]), heading, 5.0)


# ---------------------------------------------------------------- transform


def test_transform_exact_pixels() -> None:
    c = RasterConfig()
    for heading in (0.0, 0.7, -2.5):
        m = raster_from_world(np.array([100.0, 50.0]), heading, c)
        fwd = np.array([np.cos(heading), np.sin(heading)])
        left = np.array([-np.sin(heading), np.cos(heading)])
        px = apply(
            m, np.array([[100.0, 50.0], [100.0, 50.0] + 10 * fwd, [100.0, 50.0] + 10 * left])
        )
        np.testing.assert_allclose(px, [[200, 320], [200, 270], [150, 320]], atol=1e-9)
        back = apply(world_from_raster(np.array([100.0, 50.0]), heading, c), px)
        np.testing.assert_allclose(back[1], [100.0, 50.0] + 10 * fwd, atol=1e-9)
    # a rotated view: the view's up axis is heading + rotation
    m = raster_from_world(np.zeros(2), 0.0, c, rotation_rad=np.pi / 2)
    np.testing.assert_allclose(apply(m, np.array([0.0, 10.0])), [200, 270], atol=1e-9)


def test_small_config_renders(signal_map) -> None:
    rm, big = signal_map
    c = RasterConfig(width_px=200, height_px=200, m_per_px=0.4, ego_px=(100.0, 160.0))
    m = raster_from_world(np.zeros(2), 0.0, c)
    np.testing.assert_allclose(apply(m, np.array([10.0, 0.0])), [100, 135], atol=1e-9)
    r = Rasterizer(rm, big.route, c)
    h = History(c)
    h.push(snapshot(0, Actors.empty(), lights_c(())), ego_at(200.0))
    frame = r.render(h)
    assert frame.shape == (17, 200, 200) and frame.dtype == np.uint8
    assert frame[IX.ego_box, 160, 100] == cfg.EGO_LEVEL
    assert frame[IX.route, 150, 100] == cfg.ROUTE_LEVEL


def test_thin_lines_are_whole_at_any_angle_of_the_view(signal_map) -> None:
    """At the shipped driver's 0.4 m/px the lines are one pixel wide. Cut out of the map's
    north-up tiles by nearest sampling, a line at 20-35 degrees to the tile lost pixels every
    few steps: dashes that an axis-aligned road never shows (two real maps: 7-14 % of the
    line pixels, in 17-19 times as many pieces). Drawn in the view, the lines within 16 m of the ego
    make as many pieces at any angle of the view as at none."""
    rm, big = signal_map
    c = RasterConfig(width_px=200, height_px=200, m_per_px=0.4, ego_px=(100.0, 160.0))
    r = Rasterizer(rm, big.route, c)
    assert c.px(c.line_width_m) == 1 and c.px(c.stop_line_width_m) == 1
    disk = np.zeros((c.height_px, c.width_px), np.uint8)
    cv2.circle(disk, (100, 160), 40, 1, -1)

    def pieces(rotation_deg: float) -> list[int]:
        h = History(c)
        h.push(snapshot(0, Actors.empty(), lights_c(())), ego_at(228.0))  # 8 m before the line
        f = r.render(h, rotation_rad=np.radians(rotation_deg))
        drawn = [f[1] > 0, f[2] == cfg.MARK_SIGNAL_STOP]  # lane lines and curbs, stop lines
        return [
            cv2.connectedComponents(d.astype(np.uint8) & disk, connectivity=8)[0] - 1 for d in drawn
        ]

    axis_aligned = pieces(0.0)
    assert min(axis_aligned) > 0
    for angle in (12.0, 22.5, 30.0, 63.0):
        assert pieces(angle) == axis_aligned, angle


# ---------------------------------------------------------------- channels


def test_static_channels(signal_map) -> None:
    rm, r = signal_map
    h = History(r.config)
    h.push(snapshot(0, Actors.empty(), lights_c(())), ego_at(200.0))
    f = r.render(h)
    m = r.raster_from_world(h.ego)

    def at(ch: int, x: float, y: float) -> int:
        u, v = np.round(apply(m, np.array([x, y]))).astype(int)
        return int(f[ch, v, u])

    assert at(0, 210.0, 242.0) == cfg.ROAD_DRIVABLE
    assert at(0, 210.0, 239.4) == cfg.ROAD_NON_VEHICLE  # sidewalk w_in_0
    assert at(0, 210.0, 230.0) == 0
    assert at(1, 210.0, 243.6) == cfg.LINE_LANE  # between w_in_1 and w_in_2
    assert at(1, 210.0, 250.0) == cfg.LINE_CENTRE  # left edge of w_in_3
    assert at(2, 236.3, 242.0) == cfg.MARK_SIGNAL_STOP
    xw = next(c for c in rm.crosswalks if c.id == ":C_c3").polygon.centroid
    assert at(2, xw.x, xw.y) == cfg.MARK_CROSSWALK
    assert at(IX.speed_limit, 210.0, 242.0) == round(255 * 13.89 / cfg.SPEED_SCALE_MPS)
    assert at(IX.route, 220.0, 242.0) == cfg.ROUTE_LEVEL
    assert at(IX.route, 190.0, 242.0) == 0  # the route channel shows the route ahead only
    ego_px = int((f[IX.ego_box] == cfg.EGO_LEVEL).sum())
    assert abs(ego_px - 4.5 * 1.8 / 0.04) / (4.5 * 1.8 / 0.04) < 0.05


def test_red_light_lights_right_lane_in_right_frames(signal_map) -> None:
    _, r = signal_map
    h = History(r.config)
    for t in range(5):  # link 14 (w_in_2 straight) turns red at tick 3
        h.push(snapshot(t, Actors.empty(), lights_c((14,) if t >= 3 else ())), ego_at(200.0 + t))
    f = r.render(h)
    m = r.raster_from_world(h.ego)
    u2, v = np.round(apply(m, np.array([225.0, 245.2]))).astype(int)  # w_in_2, ahead
    u3, _ = np.round(apply(m, np.array([225.0, 248.4]))).astype(int)  # w_in_3 (left turn)
    lights = f[IX.lights]
    # frames are ticks 0..4 (t-0.8 ... t), oldest first
    assert [int(x) for x in lights[:, v, u2]] == [64, 64, 64, 255, 255]
    assert [int(x) for x in lights[:, v, u3]] == [64] * 5
    # amber, then a history shorter than T_scene: the oldest entry fills the earlier frames
    h2 = History(r.config)
    h2.push(snapshot(0, Actors.empty(), lights_c(())), ego_at(200.0))
    h2.push(snapshot(1, Actors.empty(), {"C": "G" * 14 + "y" + "G" * 5}), ego_at(201.0))
    lights = r.render(h2)[IX.lights]
    assert [int(x) for x in lights[:, v, u2]] == [64, 64, 64, 64, 160]


def test_every_light_letter_has_a_documented_level() -> None:
    from cosim.raster.dynamic_layers import light_level

    assert [light_level(x) for x in "ruysogGO?"] == [255, 224, 160, 192, 112, 80, 64, 48, 48]
    assert light_level("r") > light_level("y") > light_level("G")


def test_boxes_cover_expected_pixels_and_kinds(signal_map) -> None:
    _, r = signal_map
    acts = actors(
        [
            ("car", int(ActorKind.VEHICLE), 220.0, 245.2, 0.7, 4.5, 1.8),
            ("bike", int(ActorKind.CYCLIST), 215.0, 238.0, 0.0, 1.8, 0.6),
            ("ped", int(ActorKind.PEDESTRIAN), 230.0, 238.0, 1.0, 0.22, 0.48),
        ]
    )
    h = History(r.config)
    h.push(snapshot(0, acts, {}), ego_at(200.0))
    now = r.render(h)[IX.objects.stop - 1]
    car = int((now == 255).sum())
    assert abs(car - 4.5 * 1.8 / 0.04) / (4.5 * 1.8 / 0.04) < 0.05
    assert abs(int((now == 192).sum()) - 1.8 * 0.6 / 0.04) <= 4
    assert (now == 128).sum() >= 4  # pedestrians are drawn at least min_box_m wide
    # orientation: the car's long axis is 0.7 rad left of the view's up axis
    vs, us = np.nonzero(now == 255)
    cov = np.cov(np.stack([us, vs]))
    w, v = np.linalg.eigh(cov)
    major = v[:, np.argmax(w)]
    angle = np.arctan2(-major[0], -major[1])  # from up (-v), counter-clockwise
    assert min(abs(angle - 0.7), abs(angle - 0.7 + np.pi)) < 0.03


def test_vehicle_ablation_removes_only_vehicles(signal_map) -> None:
    _, r = signal_map
    acts = actors(
        [
            ("car", int(ActorKind.VEHICLE), 220.0, 245.2, 0.0, 4.5, 1.8),
            ("ped", int(ActorKind.PEDESTRIAN), 230.0, 238.0, 1.0, 0.5, 0.5),
        ]
    )
    h = History(r.config)
    h.push(snapshot(0, acts, {}), ego_at(200.0))
    full, abl = r.render(h), r.render(h, ablation=("vehicles",))
    assert (full[IX.objects] == 255).any() and not (abl[IX.objects] == 255).any()
    assert (abl[IX.objects] == 128).sum() == (full[IX.objects] == 128).sum() > 0
    assert np.array_equal(abl[: IX.objects.start], full[: IX.objects.start])
    with pytest.raises(ValueError, match="unknown ablation"):
        r.render(h, ablation=("lights",))


def test_stop_signs_are_map_elements_unless_their_state_is_asked_for() -> None:
    """By default a stop sign is its stop line in the markings plane, nothing in the lights
    frames (the paper's inputs); the stop_sign_state aid adds the sign's state there."""
    rm = RoadMap.load(STOP_NET)
    route = resolve_route(rm, edges=["-main2", "-main1", "-main0"])
    h = History(RasterConfig())
    h.push(snapshot(0, Actors.empty(), {}), ego_at(227.2, 151.6, np.pi))  # 20 m before the line
    plain, aided = (
        Rasterizer(rm, route).render(h),
        Rasterizer(rm, route, stop_sign_state=True).render(h),
    )
    assert (plain[2, 216:225, 190:211] == cfg.MARK_STOP_SIGN).sum() > 20
    assert not plain[IX.lights].any()  # this net has no signals
    assert (aided[IX.lights] == cfg.LIGHT_LEVELS["s"]).sum() > 100
    others = [k for k in range(len(plain)) if not IX.lights.start <= k < IX.lights.stop]
    assert np.array_equal(plain[others], aided[others])


def test_stop_sign_ablation_removes_stop_lines() -> None:
    rm = RoadMap.load(STOP_NET)
    route = resolve_route(rm, edges=["-main2", "-main1", "-main0"])
    r = Rasterizer(rm, route, stop_sign_state=True)
    h = History(r.config)
    h.push(snapshot(0, Actors.empty(), {}), ego_at(227.2, 151.6, np.pi))  # 20 m before the line
    full, abl = r.render(h), r.render(h, ablation=("stop_signs",))
    line = full[2, 216:225, 190:211]
    assert (line == cfg.MARK_STOP_SIGN).sum() > 20
    assert not (abl[2] == cfg.MARK_STOP_SIGN).any()
    # The sign's state in the lights frames goes too (this net has no signals).
    assert (full[IX.lights] == cfg.LIGHT_LEVELS["s"]).sum() > 100 and not abl[IX.lights].any()
    kept = [k for k in range(len(full)) if k != 2 and not IX.lights.start <= k < IX.lights.stop]
    assert np.array_equal(full[kept], abl[kept])
    # The same view again, after the ablated one: the reused map cut-out has its stop signs.
    assert np.array_equal(r.render(h), full)


def test_stop_sign_drawn_to_serve_until_the_stop_is_made() -> None:
    """The judge's rule (cosim.world.stop_rule): a full stop with the front within 6 m before to 1 m
    past the line serves the sign: its line is cleared and its lanes in the lights frames turn
    from 's' (stop, then go) to 'g' (yield) from that tick on. Rolling through the window or
    standing farther back does not serve it."""
    rm = RoadMap.load(STOP_NET)
    route = resolve_route(rm, edges=["-main2", "-main1", "-main0"])
    r = Rasterizer(rm, route, stop_sign_state=True)
    (line_s, link), *_ = [(s, lk) for s, lk in route.links if lk.is_stop_sign]
    half = 0.5 * r.ego_length_m
    to_serve, served_level = cfg.LIGHT_LEVELS["s"], cfg.LIGHT_LEVELS["g"]

    def history(front_s: list[float], speed: list[float]) -> History:
        h = History(r.config)
        for t, (f, v) in enumerate(zip(front_s, speed, strict=True)):
            xy = route.point_at(f - half)
            h.push(snapshot(t, Actors.empty(), {}), EgoState(xy, route.heading_at(f - half), v))
        return h

    def own_line_px(front_s: list[float], speed: list[float]) -> tuple[int, np.ndarray]:
        """Stop-sign pixels at the route's own line, and the frame."""
        h = history(front_s, speed)
        frame = r.render(h)
        return stop_sign_px_near(frame, r.raster_from_world(h.ego), link), frame

    n, far = own_line_px([line_s - 20.0], [5.0])
    assert n > 20 and (far[IX.lights] == to_serve).sum() > 100
    assert not (far[IX.lights] == served_level).any()
    # Rolled up at 1 m/s, standing 8 m short of the line (outside the window): still drawn.
    assert own_line_px([line_s - 9.0, line_s - 8.0], [1.0, 0.0])[0] > 20
    # Rolled through the window without stopping: the line stays.
    assert own_line_px([line_s - 3.0, line_s - 2.0, line_s - 1.0], [0.6, 0.5, 0.4])[0] > 20
    # Stood 1 m before the line at t = 0.2 s, then drove on: served; at t = 0.4 s the line is
    # gone and the two light frames from 0.2 s on show the sign served; nothing else changed.
    n_kept, kept = own_line_px([line_s - 1.0, line_s - 1.0, line_s - 0.9], [0.3, 0.2, 0.5])
    n_served, served = own_line_px([line_s - 1.0, line_s - 1.0, line_s - 0.9], [0.3, 0.0, 0.5])
    assert n_kept > 20 and n_served == 0
    lights = [k - IX.lights.start for k in range(IX.lights.start, IX.lights.stop)]
    turned = [int((served[IX.lights.start + k] == served_level).sum()) for k in lights]
    assert turned[:-2] == [0] * (len(lights) - 2) and min(turned[-2:]) > 100
    assert not (kept[IX.lights] == served_level).any()
    changed = served != kept
    changed[IX.lights] = False
    assert changed.sum() == n_kept and np.all(kept[changed] == cfg.MARK_STOP_SIGN)
    assert np.array_equal(
        np.where(served[IX.lights] == served_level, to_serve, served[IX.lights]), kept[IX.lights]
    )
    assert r.served_stop_signs(history([line_s - 1.0], [0.0])) == [link]
    assert r.served_stop_signs(history([line_s + 1.5], [0.0])) == []  # stood past the window


def test_past_pose_trail_and_dropout(signal_map) -> None:
    rm, r0 = signal_map
    c = RasterConfig(t_pose_s=2.0)
    r = Rasterizer(rm, r0.route, c)
    h = History(c)
    for t in range(30):  # 1 m per tick eastwards
        h.push(snapshot(t, Actors.empty(), {}), ego_at(150.0 + t))
    trail = r.render(h)[IX.past_poses]
    n, _, _, centroids = cv2.connectedComponentsWithStats((trail > 0).astype(np.uint8))
    pts = sorted(centroids[1:].tolist(), key=lambda p: p[1])
    assert n - 1 == 11  # T_pose / dt + the current pose, 5 px apart
    np.testing.assert_allclose(pts, [[200.0, 320.0 + 5 * k] for k in range(11)], atol=0.3)
    dropped = r.render(h, past_dropout=True)[IX.past_poses]
    n, _, _, centroids = cv2.connectedComponentsWithStats((dropped > 0).astype(np.uint8))
    assert n - 1 == 1 and np.allclose(centroids[1], [200, 320], atol=0.3)


def test_trail_dwell_shows_how_long_the_ego_stood(signal_map) -> None:
    rm, r0 = signal_map
    c = RasterConfig(t_pose_s=2.0, trail_dwell_step=10)
    r = Rasterizer(rm, r0.route, c)
    h = History(c)
    for t in range(5):  # 1 m per tick eastwards, then a stand at x = 154
        h.push(snapshot(t, Actors.empty(), {}), ego_at(150.0 + t))
    for t in range(5, 12):  # the stand: 8 poses on one spot, one of them 1 cm off
        h.push(snapshot(t, Actors.empty(), {}), ego_at(154.0 + 0.01 * (t == 8)))
    trail = r.render(h)[IX.past_poses]
    plain = Rasterizer(rm, r0.route, RasterConfig(t_pose_s=2.0)).render(h)[IX.past_poses]
    assert np.array_equal(trail > 0, plain > 0)  # the same dots, other levels
    # The 11 poses of T_pose: x = 151, 152, 153 moving, then 8 at 154 (the stand).
    assert trail[319:322, 199:202].max() == cfg.POSE_LEVEL - 10 * (8 - 1)
    assert trail[324:327, 199:202].max() == cfg.POSE_LEVEL  # 1 m back: a moving pose
    assert set(np.unique(trail)) == {0, 185, cfg.POSE_LEVEL}
    moving = (plain == cfg.POSE_LEVEL) & (np.arange(400)[:, None] > 322)
    assert np.array_equal(trail[moving], plain[moving])  # a moving trail is drawn as before
    for t in range(12, 40):  # standing on: all 11 poses of T_pose on the spot
        h.push(snapshot(t, Actors.empty(), {}), ego_at(154.0))
    assert set(np.unique(r.render(h)[IX.past_poses])) == {0, 155}


def test_trail_dwell_dots_cover_the_plain_trails_pixels() -> None:
    from cosim.raster.dynamic_layers import draw_dwell_points, draw_points

    rng = np.random.default_rng(5)
    m = raster_from_world(np.array([10.0, 20.0]), 0.3, RasterConfig())
    for _ in range(50):
        steps = rng.choice([0.0, 0.01, 0.4, 1.2], size=(41, 1)) * rng.normal(size=(41, 2))
        xy = np.array([10.0, 20.0]) + np.cumsum(steps, axis=0)
        plain, dwell = np.zeros((2, 400, 400), np.uint8)
        draw_points(plain, m, xy, 0.75, 255)
        draw_dwell_points(dwell, m, xy, 0.75, 255, 3)
        assert np.array_equal(plain > 0, dwell > 0)
        assert (dwell[dwell > 0] >= cfg.TRAIL_DWELL_FLOOR_LEVEL).all()
    standing = np.zeros((400, 400), np.uint8)
    draw_dwell_points(standing, m, np.full((41, 2), [10.0, 20.0]), 0.75, 255, 5)
    assert set(np.unique(standing)) == {0, cfg.TRAIL_DWELL_FLOOR_LEVEL}  # 255 - 5 x 40 < 64


def test_trail_dwell_step_is_checked() -> None:
    with pytest.raises(ValueError, match="trail_dwell_step"):
        RasterConfig(trail_dwell_step=192)


# ---------------------------------------------------------------- targets on a real log


class SeenHistories:
    """Loop callback: a copy of the history the policy was handed, per tick."""

    def __init__(self) -> None:
        self.by_tick: dict[int, History] = {}

    def on_tick(self, tick) -> None:
        self.by_tick[tick.index] = tick.observation.history.copy()


@pytest.fixture(scope="module")
def drive(tmp_path_factory) -> tuple[EpisodeLog, dict[int, History]]:
    """idm through the signalized junction in traffic: its log and what it was shown."""
    text = f"""
[[scenario]]
name = "sig"
net = "{SIGNAL_NET}"
duration_s = 12.0
warmup_s = 40.0
seed = 3
ego = {{ from_edge = "w_in", to_edge = "n_out", depart_pos_m = 120.0, depart_speed_mps = 8.0 }}
traffic = {{ route_files = ["{SIGNAL_ROUTES}"] }}
"""
    seen = SeenHistories()
    episode = run_one(text, "idm", tmp_path_factory.mktemp("raster_ep"), callbacks=[seen])
    return episode.log, seen.by_tick


@pytest.fixture(scope="module")
def logged(drive) -> EpisodeLog:
    return drive[0]


def _centroid(mask: np.ndarray) -> np.ndarray:
    vs, us = np.nonzero(mask)
    return np.array([us.mean(), vs.mean()])


def test_targets_align_with_inputs_under_rotation(logged: EpisodeLog) -> None:
    r = rasterizer_for_log(logged)
    tick, rot = 10, np.radians(20.0)
    frame = r.render_from_log(logged, tick, rotation_rad=rot)
    t = targets_from_log(r, logged, tick, rotation_rad=rot)
    assert t.valid and t.waypoints_px.shape == (10, 2) and t.ego_box_future.shape == (10, 400, 400)
    assert np.allclose(_centroid(frame[IX.ego_box] > 0), r.config.ego_px, atol=0.5)
    m_now = r.raster_from_world(logged.ticks[tick].ego, rot)
    for k in (0, 4, 9):
        later_tick = tick + k + 1
        later = r.render_from_log(logged, later_tick, rotation_rad=-rot)
        ego_later = logged.ticks[later_tick].ego
        # the later frame's ego box, carried into this tick's view, sits on the target waypoint
        now_from_later = m_now @ world_from_raster(
            ego_later.xy_m, ego_later.heading_rad, r.config, -rot
        )
        carried = cv2.warpAffine(
            later[IX.ego_box], now_from_later[:2], (400, 400), flags=cv2.INTER_NEAREST
        )
        np.testing.assert_allclose(_centroid(carried > 0), t.waypoints_px[k], atol=0.6)
        np.testing.assert_allclose(_centroid(t.ego_box_future[k] > 0), t.waypoints_px[k], atol=0.6)
        inter = np.logical_and(carried > 0, t.ego_box_future[k] > 0).sum()
        union = np.logical_or(carried > 0, t.ego_box_future[k] > 0).sum()
        assert inter / union > 0.8
        rel = ego_later.heading_rad - logged.ticks[tick].ego.heading_rad - rot
        assert abs(np.angle(np.exp(1j * (t.heading_rad[k] - rel)))) < 1e-9
    assert np.array_equal(t.objects_now, (frame[IX.objects.stop - 1] > 0).astype(np.uint8))
    assert np.array_equal(t.road_mask, (frame[0] == cfg.ROAD_DRIVABLE).astype(np.uint8))
    # the geometry mask covers every waypoint and is about as wide as the ego
    wp = np.round(t.waypoints_px).astype(int)
    inside = (wp[:, 0] >= 0) & (wp[:, 0] < 400) & (wp[:, 1] >= 0) & (wp[:, 1] < 400)
    assert t.geom_mask[wp[inside, 1], wp[inside, 0]].all()
    np.testing.assert_allclose(
        t.speed_mps, [logged.ticks[tick + k + 1].ego.speed_mps for k in range(10)]
    )


def test_targets_invalid_near_log_end(logged: EpisodeLog) -> None:
    r = rasterizer_for_log(logged)
    t = targets_from_log(r, logged, len(logged.ticks) - 3)
    assert not t.valid and t.waypoints_px.shape == (10, 2)


def test_smooth_curve_passes_through_points() -> None:
    pts = np.array([[0.0, 0.0], [10.0, 2.0], [20.0, 8.0], [30.0, 18.0]])
    curve = smooth_curve(pts, samples_per_segment=10)
    for p in pts:
        assert np.min(np.linalg.norm(curve - p, axis=1)) < 1e-9


def test_history_from_log_matches_live_history(logged: EpisodeLog) -> None:
    r = rasterizer_for_log(logged)
    h = History(r.config)
    for rec in logged.ticks[:31]:
        h.push_parts(rec.time_s, rec.actors, rec.lights, rec.ego)
    assert np.array_equal(r.render(h), r.render_from_log(logged, 30))


def test_the_ego_box_fast_path_fills_what_draw_boxes_fills() -> None:
    from cosim.raster.dynamic_layers import draw_boxes, draw_ego_box

    rng = np.random.default_rng(5)
    config = RasterConfig()
    for _ in range(25):
        ego_xy, ego_h = rng.uniform(0, 300, 2), rng.uniform(-np.pi, np.pi)
        m = raster_from_world(ego_xy, ego_h, config, rotation_rad=rng.uniform(-0.4, 0.4))
        xy, h = ego_xy + rng.uniform(-12, 12, 2), rng.uniform(-np.pi, np.pi)
        length, width = rng.uniform(0.3, 6.0), rng.uniform(0.3, 2.5)
        a = np.zeros((400, 400), np.uint8)
        b = np.zeros((400, 400), np.uint8)
        draw_ego_box(a, m, (float(xy[0]), float(xy[1])), float(h), length, width, 255)
        draw_boxes(b, m, xy[None], np.array([h]), np.array([length]), np.array([width]), 255)
        assert a.any() and np.array_equal(a, b)


def test_cached_selections_render_what_a_fresh_rasterizer_renders(logged: EpisodeLog) -> None:
    # One rasterizer along the drive (its lights selection re-made as the ego leaves its reach)
    # against a fresh one per tick: every frame identical.
    along = rasterizer_for_log(logged)
    start = logged.ticks[0].ego.xy_m
    travelled = np.linalg.norm(logged.ticks[-1].ego.xy_m - start)
    assert travelled > 3 * 15.0  # the selection is re-made several times
    for tick in range(0, len(logged.ticks), 4):
        kept = along.render_from_log(logged, tick)
        fresh = rasterizer_for_log(logged).render_from_log(logged, tick)
        assert np.array_equal(kept, fresh), f"tick {tick}"
    assert logged.ticks[-1].lights.states  # the junction's signal was in view


def test_a_repeated_view_reuses_its_map_cut_out_only_when_nothing_changed(
    logged: EpisodeLog,
) -> None:
    # The same view again (a waiting ego), then ablated, then a rotated view, then the first
    # again: each frame equals a fresh rasterizer's. (This map has no stop signs; the
    # ablation's part of the reuse is tested in test_stop_sign_ablation_removes_stop_lines.)
    kept = rasterizer_for_log(logged)
    cases = [{}, {}, {"ablation": ("stop_signs",)}, {"rotation_rad": 0.3}, {}]
    for kwargs in cases:
        got = kept.render_from_log(logged, 20, **kwargs)
        want = rasterizer_for_log(logged).render_from_log(logged, 20, **kwargs)
        assert np.array_equal(got, want), kwargs
    m = kept.raster_from_world(logged.ticks[5].ego, 0.0)
    assert np.array_equal(kept.road_mask(m), rasterizer_for_log(logged).road_mask(m))


def test_a_logged_tick_renders_the_frame_the_policy_was_shown(drive) -> None:
    # Training and the report draw ticks from the log; the policy drew them from the history
    # the loop handed it. With perfect perception and no ablation the two are one frame.
    log, seen = drive
    assert sorted(seen) == list(range(len(log.ticks)))
    r = rasterizer_for_log(log)
    busy = [t for t in range(len(log.ticks)) if len(log.ticks[t].actors) > 0]
    for tick in (0, 1, busy[len(busy) // 2], len(log.ticks) - 1):
        assert np.array_equal(r.render_from_log(log, tick), r.render(seen[tick])), tick
        # the history runs on SUMO's clock (warm-up included), the log from the ego's start
        assert seen[tick].time_s - seen[0].time_s == pytest.approx(log.ticks[tick].time_s)
    assert len(log.ticks[busy[0]].actors) > 0 and log.ticks[-1].lights.states


def test_compiled_box_fill_covers_exactly_the_pixel_centres_inside() -> None:
    from cosim.raster.box_fill import fill_box_array

    rng = np.random.default_rng(11)
    vv, uu = np.mgrid[0:60, 0:80]
    for _ in range(40):
        n = int(rng.integers(1, 6))
        rows = np.zeros((n, 6))
        rows[:, 0:2] = rng.uniform([-5, -5], [85, 65], (n, 2))  # some boxes cross the border
        heading = rng.uniform(-np.pi, np.pi, n)
        rows[:, 2], rows[:, 3] = np.cos(heading), np.sin(heading)
        rows[:, 4:6] = rng.uniform(0.2, 14.0, (n, 2))
        plane_id = rng.integers(0, 2, n)
        levels = np.sort(rng.integers(1, 256, n))
        got = np.zeros((2, 60, 80), np.uint8)
        fill_box_array(got, plane_id, levels, rows)
        want = np.zeros_like(got)
        for (cu, cv, au, av, hl, hw), k, level in zip(rows, plane_id, levels, strict=True):
            du, dv = uu - cu, vv - cv
            inside = (np.abs(du * au + dv * av) <= hl) & (np.abs(dv * au - du * av) <= hw)
            nu, nv = int(np.floor(cu + 0.5)), int(np.floor(cv + 0.5))
            if 0 <= nu < 80 and 0 <= nv < 60:
                inside[nv, nu] = True  # a box always covers the pixel holding its centre
            want[k][inside] = level
        assert np.array_equal(got, want)


def test_signal_stop_lines_left_out_as_in_the_paper_roadmap_stop_signs_kept(signal_map) -> None:
    """signal_stop_lines=False leaves only the signals' lines out of the markings: the lights
    channel still shows each held lane, and a stop sign's line is still drawn."""
    rm, drawn = signal_map
    plain = Rasterizer(rm, drawn.route, RasterConfig(signal_stop_lines=False))
    h = History(drawn.config)
    h.push(snapshot(0, Actors.empty(), lights_c(tuple(range(16)))), ego_at(200.0))
    with_lines, without = drawn.render(h), plain.render(h)
    assert (with_lines[IX.roadmap.start + 2] == cfg.MARK_SIGNAL_STOP).sum() > 100
    assert not (without[IX.roadmap.start + 2] == cfg.MARK_SIGNAL_STOP).any()
    changed = with_lines != without
    assert changed[IX.roadmap.start + 2].sum() == changed.sum()  # nothing else differs
    np.testing.assert_array_equal(with_lines[IX.lights], without[IX.lights])
    stop_map = RoadMap.load(STOP_NET)
    stop_route = resolve_route(stop_map, edges=["-main2", "-main1", "-main0"])
    sign = History(RasterConfig())
    sign.push(snapshot(0, Actors.empty(), {}), ego_at(227.2, 151.6, np.pi))
    frame = Rasterizer(stop_map, stop_route, RasterConfig(signal_stop_lines=False)).render(sign)
    assert (frame[2, 216:225, 190:211] == cfg.MARK_STOP_SIGN).sum() > 20
