"""What holds a learned driver at the green: closed loop on one `scenarios.toml` variation with
a signal on the route, the move the model predicts within 2 s at the first green tick and three
ticks later, as drawn, with the light history steady at the current state, with the past
poses dropped, without the crosswalks or the signal stop lines, and with each input channel
zeroed in turn (docs/training.md).

    .venv/bin/python benchmarks/green_channels.py VARIATION WEIGHTS
    e.g. red_light_west__depart_speed_mps-10.0 agent/weights/default.pt
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np
import torch

from cosim.loop.closed_loop import ClosedLoop
from cosim.policy.agents import AgentSpec, make_policy
from cosim.raster.config import MARK_CROSSWALK, MARK_SIGNAL_STOP, channel_names
from cosim.scenario.variations import load_scenarios

MARKINGS = 2  # the roadmap's markings channel: stop lines, crosswalks


def main() -> None:
    name, weights = sys.argv[1], sys.argv[2]
    (variation,) = [v for v in load_scenarios(Path("scenarios.toml")) if v.name == name]
    policy = make_policy(AgentSpec("chauffeurnet", weights))
    frames: list[np.ndarray] = []
    dropped: list[np.ndarray] = []  # the same ticks with the past-poses trail dropped
    act = policy.act

    def act_and_keep_frame(observation):
        trajectory = act(observation)
        history = observation.history if observation.history is not None else policy._history
        past_dropout = not policy.options.past_motion
        frames.append(policy._rasterizer.render(history, past_dropout=past_dropout).copy())
        dropped.append(policy._rasterizer.render(history, past_dropout=True).copy())
        return trajectory

    policy.act = act_and_keep_frame
    with tempfile.TemporaryDirectory() as tmp:
        log = ClosedLoop(variation, policy, Path(tmp)).run().log
    (signal,) = [link for _, link in log.route.links if link.tls_id]
    letters = [t.lights.letter(signal.tls_id, signal.link_index) for t in log.ticks]
    green = next(
        i for i in range(1, len(letters)) if letters[i] in "gG" and letters[i - 1] not in "gG"
    )
    config = policy.raster

    def move_m(frame: np.ndarray) -> float:
        with torch.inference_mode():
            out = policy.model(
                torch.from_numpy(frame[None]), with_perception=False, with_road=False
            )
        last_px = out.waypoints_px[0, -1].numpy()
        return float(np.linalg.norm(last_px - np.array(config.ego_px))) * config.m_per_px

    lights = [i for i, n in enumerate(channel_names(config)) if n.startswith("lights")]
    for tick in (green, green + 3):
        frame = frames[tick]
        speed = log.ticks[tick].ego.speed_mps
        print(
            f"tick {tick} ({letters[tick]}), speed {speed:.2f} m/s: as drawn {move_m(frame):.2f} m"
        )
        # the light history as if the current state had held for all of T_scene
        steady = frame.copy()
        steady[lights] = frame[lights[-1]]
        print(f"   every lights frame as the current one: {move_m(steady):.2f} m")
        print(f"   past poses dropped (current pose only): {move_m(dropped[tick]):.2f} m")
        for code, what in ((MARK_CROSSWALK, "crosswalks"), (MARK_SIGNAL_STOP, "signal stop lines")):
            unmarked = frame.copy()
            unmarked[MARKINGS][unmarked[MARKINGS] == code] = 0
            print(f"   without the {what} (markings level {code}): {move_m(unmarked):.2f} m")
        for channel, channel_name in enumerate(channel_names(config)):
            zeroed = frame.copy()
            zeroed[channel] = 0
            print(f"   without {channel} {channel_name}: {move_m(zeroed):.2f} m")


if __name__ == "__main__":
    main()
