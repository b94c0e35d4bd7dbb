"""What holds a learned driver at the green: closed loop on one `scenarios.toml` variation with
a signal on the route, the move the model predicts within 2 s at the first green tick and three
ticks later (or the ticks `--at` names), as drawn, with the light history steady at the
current state, with the past poses dropped, and with each edit of agent.input_probes (the light
history held, crosswalks or stop lines taken out, each channel zeroed); then the ego's speed
every 2 s from the green on, and with `--per-tick N` the speed and the move as drawn and with
the light history held for each of the first N ticks from the green (docs/training.md).

    .venv/bin/python benchmarks/green_channels.py VARIATION WEIGHTS [--at 0,3] [--per-tick N]
    e.g. red_light_west__depart_speed_mps-10.0 agent/weights/default.pt
"""

from __future__ import annotations

import argparse

import numpy as np

from agent.dataset import hold_lights
from agent.input_probes import drive_variation, predicted_move_m, probe_edits
from cosim.policy.agents import AgentSpec, make_policy
from cosim.raster.config import ChannelIndex
from cosim.world.state import TICK_S


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("variation")
    parser.add_argument("weights")
    parser.add_argument("--at", default="0,3", help="ticks from the first green to probe")
    parser.add_argument("--per-tick", type=int, default=0, metavar="N")
    args = parser.parse_args()
    policy = make_policy(AgentSpec("chauffeurnet", args.weights))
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
    log = drive_variation(args.variation, policy)
    (signal,) = [link for _, link in log.route.links if link.tls_id]
    letters = [t.lights.letter(signal.tls_id, signal.link_index) for t in log.ticks]
    green = next(
        i for i in range(1, len(letters)) if letters[i] in "gG" and letters[i - 1] not in "gG"
    )
    config = policy.raster

    def move_m(frame: np.ndarray) -> float:
        return predicted_move_m(policy.model, config, frame)

    for tick in (green + int(k) for k in args.at.split(",")):
        frame = frames[tick]
        speed = log.ticks[tick].ego.speed_mps
        print(
            f"tick {tick} ({letters[tick]}), speed {speed:.2f} m/s: as drawn {move_m(frame):.2f} m"
        )
        print(f"   past poses dropped (current pose only): {move_m(dropped[tick]):.2f} m")
        for what, edited in probe_edits(frame, config):
            print(f"   {what}: {move_m(edited):.2f} m")
    every_2_s = [f"{t.ego.speed_mps:.1f}" for t in log.ticks[green :: round(2.0 / TICK_S)]]
    print(f"speed every 2 s from the green on (m/s): {' '.join(every_2_s)}")
    lights = ChannelIndex.of(config).lights
    for tick in range(green, min(green + args.per_tick, len(frames))):
        held = frames[tick].copy()
        hold_lights(held, lights)
        print(
            f"  +{(tick - green) * TICK_S:.1f} s ({letters[tick]}), "
            f"speed {log.ticks[tick].ego.speed_mps:.2f} m/s: move {move_m(frames[tick]):.2f} m, "
            f"light history held {move_m(held):.2f} m"
        )


if __name__ == "__main__":
    main()
