"""The inference-only paths (agent.inference in torch, its graph on ONNX Runtime) give the
reference's outputs: on frames of a recorded SUMO scene with the shipped weights, on other
architectures, through the policy, and in closed loop on the lane families."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import torch

from agent import onnx_runtime
from agent.bench import scene_ticks
from agent.checkpoint import raster_config_for
from agent.config import ModelConfig
from agent.inference import FastChauffeurNet, window_table
from agent.model import ChauffeurNet, _gather_window
from agent.onnx_runtime import OnnxChauffeurNet, graph_key
from agent.policy import ChauffeurNetPolicy, PolicyOptions
from cosim.paths import REPO_ROOT
from cosim.policy.agents import AgentSpec
from cosim.policy.api import ScenarioContext
from cosim.raster.rasterizer import Rasterizer
from cosim.scenario.variations import load_scenarios
from cosim.suite.execute import Job, run_job

# The stated tolerance (docs/performance.md, "Inference"); measured differences are ~100x less.
WAYPOINT_TOL_M = 1e-3
HEADING_TOL_RAD = 1e-4
SPEED_TOL_MPS = 1e-3
TICKS = 12


pytestmark = pytest.mark.usefixtures("one_thread")


@pytest.fixture(scope="module")
def shipped() -> ChauffeurNetPolicy:
    return ChauffeurNetPolicy.from_weights(None)


@pytest.fixture(scope="module")
def recorded(shipped):
    """Ticks of the dense benchmark scene (a 4x4 signalized grid in traffic): the context,
    the observations the runner hands a policy, and the frames the policy draws of them."""
    log, frames = scene_ticks(TICKS)
    context = ScenarioContext(
        log.scenario_name,
        log.roadmap,
        log.route,
        0,
        agent_options={"threads": 1},
        ego_dims=log.ego_dims,
    )
    rasterizer = Rasterizer(log.roadmap, log.route, shipped.raster, log.ego_dims.length_m)
    observations = [frame.observation for frame in frames]
    rendered = np.stack(
        [rasterizer.render(frame.observation.history) for frame in frames]
    )  # (T, C, H, W) uint8
    return context, observations, rendered


def _reference(model: ChauffeurNet, frame: np.ndarray) -> tuple[np.ndarray, ...]:
    out = model.infer(torch.from_numpy(frame)[None])
    return out.waypoints_px[0].numpy(), out.heading[0].numpy(), out.speed[0].numpy()


def _torch_fast(fast: FastChauffeurNet, frame: np.ndarray, eager: bool) -> tuple[np.ndarray, ...]:
    with torch.inference_mode():
        batch = torch.from_numpy(frame)[None]
        outputs = fast.forward_eager(batch) if eager else fast(batch)
    return tuple(t.numpy() for t in outputs)


def _assert_same_outputs(reference, candidate, m_per_px: float, stride: int, where: str) -> None:
    (wp_ref, heading_ref, speed_ref), (wp, heading, speed) = reference, candidate
    # The arg-max cells are the same, the sub-pixel offsets within the tolerance.
    np.testing.assert_array_equal(np.floor(wp / stride), np.floor(wp_ref / stride), err_msg=where)
    assert np.abs(wp - wp_ref).max() * m_per_px <= WAYPOINT_TOL_M, where
    assert np.abs(heading - heading_ref).max() <= HEADING_TOL_RAD, where
    assert np.abs(speed - speed_ref).max() <= SPEED_TOL_MPS, where


def test_the_window_table_gathers_what_the_model_gathers():
    h, w, size, width = 7, 9, 5, 3
    features = torch.randn(1, width, h, w)
    table = window_table(h, w, size)
    padded = torch.cat([features.reshape(width, h * w), torch.zeros(width, 1)], dim=1)
    for flat in range(h * w):  # every cell, the corners and edges included
        cell = torch.tensor([[flat // w, flat % w]])
        expected = _gather_window(features, cell, size)[0]
        got = padded.index_select(1, table[flat]).view(width, size, size)
        torch.testing.assert_close(got, expected, rtol=0, atol=0)


def test_every_fast_path_gives_the_reference_outputs_on_recorded_frames(shipped, recorded):
    _, _, frames = recorded
    model, m_per_px = shipped.model, shipped.raster.m_per_px
    fast = FastChauffeurNet(model)
    onnx = OnnxChauffeurNet(model, threads=1)
    stride = model.cfg.output_stride
    for t, frame in enumerate(frames):
        reference = _reference(model, frame)
        for name, outputs in (
            ("torch", _torch_fast(fast, frame, eager=False)),
            ("torch eager", _torch_fast(fast, frame, eager=True)),
            ("onnx", onnx(frame)),
        ):
            _assert_same_outputs(reference, outputs, m_per_px, stride, f"{name}, tick {t}")


def test_folding_and_the_graph_hold_for_another_architecture():
    """Blocks at stride 2, three dilations, a wider window, stride 2 heatmaps, and BatchNorm
    statistics far from their initial values (folding an identity would prove nothing)."""
    torch.manual_seed(3)
    cfg = replace(
        ModelConfig.default(),
        input_px=64,
        output_stride=2,
        blocks_per_stage=(1, 1, 2, 1),
        agent_dilations=(1, 2, 4),
        meta_crop_px=5,
        n_waypoints=6,
    )
    model = ChauffeurNet(cfg).eval()
    for module in model.modules():
        if isinstance(module, torch.nn.BatchNorm2d):
            module.running_mean.uniform_(-0.5, 0.5)
            module.running_var.uniform_(0.5, 2.0)
            module.weight.data.uniform_(0.5, 1.5)
            module.bias.data.uniform_(-0.2, 0.2)
    frames = (torch.rand(4, cfg.in_channels, 64, 64) < 0.1).to(torch.uint8) * 255
    fast, onnx = FastChauffeurNet(model), OnnxChauffeurNet(model, threads=1)
    m_per_px = raster_config_for(cfg).m_per_px
    for t, frame in enumerate(frames.numpy()):
        reference = _reference(model, frame)
        for name, outputs in (
            ("torch", _torch_fast(fast, frame, eager=False)),
            ("torch eager", _torch_fast(fast, frame, eager=True)),
            ("onnx", onnx(frame)),
        ):
            _assert_same_outputs(reference, outputs, m_per_px, cfg.output_stride, f"{name} {t}")


def test_the_policy_drives_onnx_by_default_and_torch_on_request(recorded):
    context, observations, _ = recorded
    assert PolicyOptions().inference == "onnx"
    trajectories = {}
    for path in ("onnx", "torch"):
        policy = ChauffeurNetPolicy.from_weights(None)
        options = {**context.agent_options, "inference": path}
        policy.reset(replace(context, agent_options=options))
        assert (policy._onnx is not None) == (path == "onnx")
        trajectories[path] = [policy.act(obs) for obs in observations]
    for a, b in zip(trajectories["onnx"], trajectories["torch"], strict=True):
        assert np.abs(a.xy_m - b.xy_m).max() <= WAYPOINT_TOL_M
        assert np.abs(a.speed_mps - b.speed_mps).max() <= SPEED_TOL_MPS
        assert np.abs(a.heading_rad - b.heading_rad).max() <= HEADING_TOL_RAD
    with pytest.raises(ValueError, match="agent_options.inference must be one of"):
        PolicyOptions(inference="gpu")


def test_the_graph_cache_follows_the_weights(tmp_path, monkeypatch):
    monkeypatch.setenv("COSIM_CACHE_DIR", str(tmp_path))
    torch.manual_seed(0)
    cfg = replace(ModelConfig.default(), input_px=32, n_waypoints=3)
    model = ChauffeurNet(cfg).eval()
    key = graph_key(model)
    assert graph_key(model) == key
    first = OnnxChauffeurNet(model, threads=1)
    assert first.key == key and (tmp_path / "onnx" / f"chauffeurnet-{key}.onnx").is_file()
    assert OnnxChauffeurNet(model, threads=1)._session is first._session  # kept per process
    frame = (torch.rand(cfg.in_channels, 32, 32) < 0.2).to(torch.uint8).numpy() * 255
    with torch.no_grad():
        model.agent_rnn.meta_fc.bias.add_(1.0)  # one changed tensor: another graph
    assert graph_key(model) != key
    onnx_runtime._graphs.clear()  # read back from disk, as a fresh process would
    again = OnnxChauffeurNet(model, threads=1)
    assert len(list((tmp_path / "onnx").glob("*.onnx"))) == 2
    np.testing.assert_allclose(again(frame)[2], _reference(model, frame)[2], atol=SPEED_TOL_MPS)


LANE_FAMILIES = (
    "lane_follow_straight__depart_pos_m-150.0__depart_speed_mps-12.0",
    "lane_follow_curved__depart_pos_m-20.0__depart_speed_mps-7.0",
)


@pytest.mark.parametrize("name", LANE_FAMILIES)
def test_the_lane_families_end_alike_with_both_paths(name, tmp_path):
    """The same outcome, the same expectations met, the same family metrics. Not the same
    track to the millimetre: the closed loop has discrete steps (a pixel drawn or not, a
    braking branch taken or not), so outputs 1e-5 m apart can part the two drives late in a
    run (0.2 m along the road in the last 6 s of the curved one; the reference at 1 and at 2
    threads parts too, by millimetres)."""
    variation = {v.name: v for v in load_scenarios(REPO_ROOT / "scenarios.toml")}[name]
    records = {}
    for path in ("onnx", "torch"):
        scenario = replace(variation.scenario, agent_options={"threads": 1, "inference": path})
        job = Job(replace(variation, scenario=scenario), AgentSpec("chauffeurnet"), tmp_path / path)
        records[path] = run_job(job)
    onnx, ref = records["onnx"], records["torch"]
    assert ref["outcome"] in variation.scenario.expect.outcomes(), ref.get("error")
    assert (onnx["outcome"], onnx["expectations_met"]) == (ref["outcome"], ref["expectations_met"])
    for metric in ("collisions", "off_road_s", "red_light_violations"):
        assert onnx["metrics"][metric] == ref["metrics"][metric], metric
    deviation = onnx["metrics"]["lane_deviation_max_m"] - ref["metrics"]["lane_deviation_max_m"]
    assert abs(deviation) <= 0.05
