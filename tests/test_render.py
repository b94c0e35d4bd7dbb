"""`cosim render` and the video writer on a real closed-loop run."""

from pathlib import Path

import cv2
import numpy as np

import agent.policy as policy_module
from cosim.cli.command_line import build_parser
from cosim.observe.history import History
from cosim.paths import NETS_DIR
from cosim.raster.config import ChannelIndex, RasterConfig
from cosim.raster.montage import PLAN_BGR, composite, montage
from cosim.results.render import render_command
from cosim.results.video import VideoWriter
from cosim.world.roadmap import RoadMap
from cosim.world.route import resolve_route
from cosim.world.state import Actors, EgoState, LightStates, Snapshot, SumoEgoView

NET = NETS_DIR / "signalized_intersection.net.xml"
SIGNAL_ROUTES = NETS_DIR / "src/signalized_intersection/signalized_intersection.rou.xml"


def _toml(tmp_path: Path) -> Path:
    p = tmp_path / "s.toml"
    p.write_text(
        f"""
[[scenario]]
name = "sig_render"
net = "{NET}"
duration_s = 20.0
warmup_s = 20.0
seed = 2
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_pos_m = 100.0, depart_speed_mps = 6.0 }}
traffic = {{ route_files = ["{SIGNAL_ROUTES}"] }}
perception = {{ position_noise_m = 0.2 }}
"""
    )
    return p


def test_render_command_writes_npy_and_png(tmp_path: Path) -> None:
    out = tmp_path / "frames"
    args = build_parser().parse_args(
        ["render", str(_toml(tmp_path)), "--only", "sig_render", "--tick", "6", "--out", str(out)]
    )
    assert render_command(args) == 0
    frame = np.load(out / "sig_render_tick0006.npy")
    assert frame.shape == (17, 400, 400) and frame.dtype == np.uint8
    ix = ChannelIndex.of(RasterConfig())
    assert frame[ix.ego_box, 320, 200] == 255 and frame[0].any() and frame[ix.route].any()
    png = cv2.imread(str(out / "sig_render_tick0006.png"))
    assert png is not None and png.shape[0] > 1000 and png.shape[1] == 1200
    assert sorted(p.name for p in out.iterdir()) == [
        "sig_render_tick0006.npy",
        "sig_render_tick0006.png",
    ]


def test_render_writes_the_frame_a_chauffeurnet_policy_drew(tmp_path: Path, monkeypatch) -> None:
    """With the learned driver, the frames written are the ones its model was given: at its
    weights' size and scale, with its options, byte for byte."""
    drawn: list[np.ndarray] = []
    plain = policy_module.Rasterizer.render

    def render(self, *args, **kwargs):
        frame = plain(self, *args, **kwargs)
        drawn.append(np.array(frame))
        return frame

    monkeypatch.setattr(policy_module.Rasterizer, "render", render)
    out = tmp_path / "cn"
    argv = ["render", str(_toml(tmp_path)), "--only", "sig_render", "--tick", "6"]
    args = build_parser().parse_args([*argv, "--agent", "chauffeurnet", "--out", str(out)])
    assert render_command(args) == 0
    frame = np.load(out / "sig_render_tick0006.npy")
    assert frame.shape == (17, 200, 200)  # the shipped weights' frame, not the paper's 400
    assert len(drawn) == 7 and np.array_equal(frame, drawn[6])  # ticks 0-6, all the policy's
    png = cv2.imread(str(out / "sig_render_tick0006.png"))
    # The plan of that tick is drawn on the composite (the bottom-right panel) in green.
    panel = png[-frame.shape[1] :, -frame.shape[2] :].astype(int)
    plan = np.abs(panel - np.array(PLAN_BGR)).max(axis=2) <= 40  # lights' green is (60, 200, 60)
    assert plan.sum() >= 10


def test_render_every_n_ticks(tmp_path: Path) -> None:
    toml = _toml(tmp_path)
    text = toml.read_text().replace("duration_s = 20.0", "duration_s = 2.0")
    toml.write_text(text)
    out = tmp_path / "every"
    args = build_parser().parse_args(
        [
            "render",
            str(toml),
            "--only",
            "sig_*",
            "--every",
            "4",
            "--out",
            str(out),
            "--px",
            "200",
            "--m-per-px",
            "0.4",
        ]
    )
    assert render_command(args) == 0
    names = sorted(p.name for p in out.glob("*.npy"))
    assert names == [f"sig_render_tick{k:04d}.npy" for k in (0, 4, 8)]
    assert np.load(out / names[0]).shape == (17, 200, 200)


def test_render_only_takes_the_glob_patterns_run_takes(tmp_path: Path) -> None:
    """`--only` selects by glob and repeats, as in `cosim run`: every match is rendered."""
    toml = _toml(tmp_path)
    text = toml.read_text().replace("duration_s = 20.0", "duration_s = 1.0")
    text = text.replace("warmup_s = 20.0", "warmup_s = 1.0")
    other = text.split("[[scenario]]")[1].replace('"sig_render"', '"other"')
    toml.write_text(
        text.replace("seed = 2", "seed = 2\nvary = { seed = [2, 3] }") + "[[scenario]]" + other
    )
    out = tmp_path / "glob"
    base = ["render", str(toml), "--tick", "0", "--px", "64", "--m-per-px", "1.0"]
    argv = [*base, "--only", "sig_*", "--out", str(out)]
    assert render_command(build_parser().parse_args(argv)) == 0
    assert sorted(p.name for p in out.glob("*.npy")) == [
        "sig_render__seed-2_tick0000.npy",
        "sig_render__seed-3_tick0000.npy",
    ]
    out = tmp_path / "repeated"
    argv = [*base, "--only", "*-3", "--only", "oth?r", "--out", str(out)]
    assert render_command(build_parser().parse_args(argv)) == 0
    assert sorted(p.name for p in out.glob("*.npy")) == [
        "other_tick0000.npy",
        "sig_render__seed-3_tick0000.npy",
    ]


def test_video_writer_writes_an_mp4(tmp_path: Path) -> None:
    rm = RoadMap.load(NET)
    route = resolve_route(rm, from_edge="w_in", to_edge="e_out")
    config = RasterConfig()
    h = History(config)
    path = tmp_path / "ego.mp4"
    view = SumoEgoView(True, np.zeros(2), "", 0.0)
    with VideoWriter(path, rm, route, config) as video:
        for t in range(6):
            ego = EgoState(route.point_at(120.0 + 2.0 * t), route.heading_at(120.0), 10.0)
            h.push(Snapshot(0.2 * t, t, Actors.empty(), LightStates({}), view), ego)
            traj = np.stack([route.point_at(122.0 + 2.0 * t + 2.0 * k) for k in range(10)])
            img = video.add_frame(h, trajectory_xy_m=traj, controller_path_xy_m=traj)
            assert (img[:, :, 1] == 255).any()  # the trajectory dots are drawn
    cap = cv2.VideoCapture(str(path))
    n = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
    cap.release()
    assert n == 6


def test_montage_and_composite_shapes() -> None:
    c = RasterConfig(width_px=200, height_px=200, m_per_px=0.4, ego_px=(100.0, 160.0))
    frame = np.zeros((c.n_channels, 200, 200), dtype=np.uint8)
    frame[ChannelIndex.of(c).ego_box, 150:170, 95:105] = 255
    comp = composite(frame, c)
    assert comp.shape == (200, 200, 3) and tuple(comp[160, 100]) == (0, 0, 255)
    assert montage(frame, c, "title").ndim == 3
