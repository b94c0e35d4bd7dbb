"""Does a learned driver read how long it stood? Closed loop on one `scenarios.toml` variation
with a stop sign, weights trained with `--trail-dwell-step`: at the first tick of the ego's
first stand (below 0.1 m/s), the move the model predicts within 2 s with the stand's dots
redrawn as if it had stood k ticks (k = 1 .. all of T_pose), everything else as drawn; then
the ticks of the stand as they came (docs/training_stages.md).

    .venv/bin/python benchmarks/stop_sign_dwell.py VARIATION WEIGHTS
    e.g. stop_sign_straight__depart_pos_m-40.0__depart_speed_mps-8.0 runs/m4_dwell/model.pt
"""

from __future__ import annotations

import sys

import numpy as np

from agent.input_probes import drive_variation, predicted_move_m
from cosim.policy.agents import AgentSpec, make_policy
from cosim.raster import config as cfg
from cosim.raster.config import ChannelIndex
from cosim.world.state import TICK_S

STAND_MPS = 0.1


def main() -> None:
    name, weights = sys.argv[1], sys.argv[2]
    policy = make_policy(AgentSpec("chauffeurnet", weights))
    config = policy.raster
    if not config.trail_dwell_step:
        sys.exit(f"{weights}: trained without --trail-dwell-step; nothing to probe")
    frames: list[np.ndarray] = []
    act = policy.act

    def act_and_keep_frame(observation):
        trajectory = act(observation)
        history = observation.history if observation.history is not None else policy._history
        frames.append(policy._rasterizer.render(history).copy())
        return trajectory

    policy.act = act_and_keep_frame
    log = drive_variation(name, policy)
    speeds = np.array([t.ego.speed_mps for t in log.ticks[: len(frames)]])
    stands = np.flatnonzero(speeds < STAND_MPS)
    if not len(stands):
        sys.exit(f"{name}: the ego never stood")
    first = int(stands[0])
    trail = ChannelIndex.of(config).past_poses

    def move_m(frame: np.ndarray) -> float:
        return predicted_move_m(policy.model, config, frame)

    # The stand's dots are those below POSE_LEVEL a few ticks in; redraw them at each level.
    probe_tick = min(first + 5, len(frames) - 1)
    spot = (frames[probe_tick][trail] > 0) & (frames[probe_tick][trail] < cfg.POSE_LEVEL)
    print(f"{name}, {weights}: first stand at {first * TICK_S:.1f} s")
    print("stood k ticks (as drawn at the stand's 5th tick)  ->  move within 2 s")
    for k in (1, 2, 3, 5, 8, 12, 16, 21, 26, 31, 36, 41):
        level = max(cfg.POSE_LEVEL - config.trail_dwell_step * (k - 1), cfg.TRAIL_DWELL_FLOOR_LEVEL)
        frame = frames[probe_tick].copy()
        frame[trail][spot] = level
        print(f"  k = {k:2d} (level {level:3d}): {move_m(frame):5.2f} m")
    print("the stand as it came: time, speed, move within 2 s as drawn")
    for i in range(first, min(first + 60, len(frames)), 5):
        print(f"  {i * TICK_S:5.1f} s  {speeds[i]:5.2f} m/s  {move_m(frames[i]):5.2f} m")


if __name__ == "__main__":
    main()
