"""Edited copies of an input frame for probes (agent.input_probes), on a real SUMO frame."""

from __future__ import annotations

import numpy as np
from conftest import RED_THEN_GREEN, run_one

from agent.checkpoint import load_model, raster_config_for
from agent.config import ModelConfig
from agent.input_probes import predicted_move_m, probe_edits
from agent.policy import DEFAULT_WEIGHTS
from cosim.raster.config import MARK_CROSSWALK, MARK_SIGNAL_STOP, ChannelIndex, channel_names
from cosim.raster.rasterizer import rasterizer_for_log

RASTER = raster_config_for(ModelConfig.default())


def test_each_edit_changes_only_what_it_names(tmp_path):
    log = run_one(RED_THEN_GREEN, "idm", tmp_path).log
    tick = len(log.ticks) // 2  # standing at the red, the junction's crosswalks in view
    frame = rasterizer_for_log(log, RASTER).render_from_log(log, tick)
    drawn = frame.copy()
    markings = ChannelIndex.of(RASTER).roadmap.start + 2
    lights = ChannelIndex.of(RASTER).lights
    assert (frame[markings] == MARK_CROSSWALK).any() and (frame[markings] == MARK_SIGNAL_STOP).any()
    edits = dict(probe_edits(frame, RASTER))
    assert (frame == drawn).all()  # the frame itself is untouched
    assert len(edits) == 3 + len(channel_names(RASTER))
    for label, code in (
        ("without the crosswalks", MARK_CROSSWALK),
        ("without the signal stop lines", MARK_SIGNAL_STOP),
    ):
        changed = edits[label] != frame
        assert (np.flatnonzero(changed.any(axis=(1, 2))) == [markings]).all()
        assert (changed[markings] == (frame[markings] == code)).all()
        assert (edits[label][changed] == 0).all()
    steady = edits["light history held at the current state"]
    assert all(
        (steady[c] == frame[lights.stop - 1]).all() for c in range(lights.start, lights.stop)
    )
    for channel, name in enumerate(channel_names(RASTER)):
        zeroed = edits[f"without channel {channel} {name}"]
        assert not zeroed[channel].any()
        others = [c for c in range(frame.shape[0]) if c != channel]
        assert (zeroed[others] == frame[others]).all()


def test_predicted_move_is_in_metres_and_follows_the_drive(tmp_path):
    model, raster, _ = load_model(DEFAULT_WEIGHTS)
    log = run_one(RED_THEN_GREEN, "idm", tmp_path).log
    rasterizer = rasterizer_for_log(log, raster)
    moving, standing = 5, len(log.ticks) // 2  # at about 11 m/s; standing at the red
    speed_mps = log.ticks[moving].ego.speed_mps
    assert speed_mps > 9.0 and log.ticks[standing].ego.speed_mps < 0.1
    move_m = predicted_move_m(model, raster, rasterizer.render_from_log(log, moving))
    assert 0.8 * 2.0 * speed_mps < move_m < 1.4 * 2.0 * speed_mps  # 2 s ahead, not pixels
    assert predicted_move_m(model, raster, rasterizer.render_from_log(log, standing)) < 0.5
