"""Why a learned driver stands at a stop line: the probes behind docs/training_stages.md
("Two longer M4 stages", "What was measured on the way").

    .venv/bin/python benchmarks/stand_at_line.py WEIGHTS --data DATA [--scenario NAME] \
        [--waits DATA2]

1. Under a fresh green, in the `train` ticks of DATA where the expert still stands (first to
   eighth tick after the switch): how often the expert and the model move more than 0.5 m
   within 2 s.
2. On `idm`'s own closed-loop log of a scenarios.toml variation (default `red_light_east` at
   10 m/s), in its first green tick: the model's 2 s move as drawn, with the light history held
   at the current state, without the crosswalks or the signal stop lines, and with each input
   channel zeroed in turn.
3. With --waits: of the ticks an expert stands at a stop sign after its 1 s wait, the share with
   a moving vehicle within the raster's view.
4. In the first green tick of each `train` episode of DATA where the expert stands at a
   signal's line: how many vehicles are within the raster's view (a car waiting alone).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from agent.checkpoint import load_model
from agent.dataset import EpisodeStore, hold_lights
from agent.emphasis import route_front_s
from agent.input_probes import drive_variation, predicted_move_m, probe_edits
from cosim.policy.agents import AgentSpec, make_policy
from cosim.raster.config import ChannelIndex
from cosim.raster.rasterizer import rasterizer_for_log
from cosim.world.state import TICK_S

MOVES_M = 0.5
STANDING_MPS = 0.05
STOP_SIGN_WAIT_TICKS = 6  # idm's 1 s wait and a tick: a stand longer than that waits for traffic


def _first_green_standing(log) -> int | None:
    """The first tick where the route's first signal turns green with the expert standing."""
    signals = [lk for _, lk in log.route.links if lk.tls_id]
    if not signals:
        return None
    letters = [t.lights.letter(signals[0].tls_id, signals[0].link_index) for t in log.ticks]
    for i in range(5, len(letters)):
        standing = log.ticks[i].ego.speed_mps < STANDING_MPS
        if letters[i - 1] in "rRy" and letters[i] in "gG" and standing:
            return i
    return None


def fresh_green(model, raster, data: Path) -> None:
    store = EpisodeStore(data, "train", raster)
    n = raster.n_waypoints
    lights = ChannelIndex.of(raster).lights
    # (ticks after the switch, expert m, model m, model m with the history held, vehicles in view)
    rows: list[tuple[int, float, float, float, int]] = []
    for e in range(0, len(store), 3):
        log, rasterizer, ticks = store.episode(e)
        i = _first_green_standing(log)
        if i is None or i >= len(log.ticks) - n - 2:
            continue
        speed = np.array([t.ego.speed_mps for t in log.ticks])
        usable = set(ticks.tolist())
        for k in range(8):
            t = i + k
            if t not in usable or speed[t] >= STANDING_MPS:
                break
            expert = np.linalg.norm(
                np.asarray(log.ticks[t + n].ego.xy_m) - np.asarray(log.ticks[t].ego.xy_m)
            )
            frame = rasterizer.render_from_log(log, t, 0.0, False)
            drawn = predicted_move_m(model, raster, frame)
            hold_lights(frame, lights)
            steady = predicted_move_m(model, raster, frame)
            company = int(_vehicles_in_view(raster, log.ticks[t]).sum())
            rows.append((k, expert, drawn, steady, company))
    r = np.array(rows)
    print(f"1. standing under a fresh green, {len(r)} ticks of {data}:")
    for k in range(8):
        m = r[:, 0] == k
        if m.any():
            print(
                f"   tick {k} after the switch (n={m.sum()}): moves > {MOVES_M} m in 2 s: "
                f"expert {(r[m, 1] > MOVES_M).mean():.2f}, model {(r[m, 2] > MOVES_M).mean():.2f}"
            )
    print(
        f"   mean 2 s move: expert {r[:, 1].mean():.2f} m, model {r[:, 2].mean():.2f} m, "
        f"model with the light history held {r[:, 3].mean():.2f} m; "
        f"{int((r[:, 4] == 0).sum())} ticks with no vehicle in view"
    )


def channels_at_green(model, raster, scenario: str) -> None:
    log = drive_variation(scenario, make_policy(AgentSpec("idm")))
    rasterizer = rasterizer_for_log(log, raster)
    (signal,) = [lk for _, lk in log.route.links if lk.tls_id]
    letters = [t.lights.letter(signal.tls_id, signal.link_index) for t in log.ticks]
    green = letters.index("G")
    frame = rasterizer.render_from_log(log, green, 0.0, False)
    print(f"2. {scenario}, idm's log, first green tick ({green * TICK_S:.1f} s):")
    print(f"   as drawn: the model moves {predicted_move_m(model, raster, frame):.2f} m in 2 s")
    for what, edited in probe_edits(frame, raster):
        print(f"   {what}: {predicted_move_m(model, raster, edited):.2f} m")


def _vehicles_in_view(raster, rec) -> np.ndarray:
    """Which of the tick's actors are within the raster's view of the ego."""
    actors = rec.actors
    if not len(actors):
        return np.zeros(0, dtype=bool)
    ahead_m = raster.ego_px[1] * raster.m_per_px
    behind_m = (raster.height_px - raster.ego_px[1]) * raster.m_per_px
    half_width_m = raster.ego_px[0] * raster.m_per_px
    rel = actors.xy_m - np.asarray(rec.ego.xy_m)
    c, s = np.cos(rec.ego.heading_rad), np.sin(rec.ego.heading_rad)
    fwd, side = rel @ np.array([c, s]), rel @ np.array([-s, c])
    return (fwd < ahead_m) & (fwd > -behind_m) & (np.abs(side) < half_width_m)


def company_at_green(raster, data: Path) -> None:
    store = EpisodeStore(data, "train", raster)
    counts: list[int] = []
    for e in range(0, len(store), 3):
        log, _, _ = store.episode(e)
        i = _first_green_standing(log)
        if i is not None:
            counts.append(int(_vehicles_in_view(raster, log.ticks[i]).sum()))
    c = np.array(counts)
    print(
        f"4. {len(c)} first green ticks with the expert standing at the line ({data}, every "
        f"third train episode): vehicles in view median {np.median(c):.0f}, none in "
        f"{int((c == 0).sum())}"
    )


def waits_in_view(raster, data: Path) -> None:
    store = EpisodeStore(data, "train", raster)
    seen: list[int] = []
    for e in range(0, len(store), 2):
        log, _, _ = store.episode(e)
        lines = np.array([s for s, lk in log.route.links if lk.is_stop_sign])
        if not len(lines):
            continue
        speed = np.array([t.ego.speed_mps for t in log.ticks])
        front = route_front_s(log, np.arange(len(speed)))
        stood = 0
        for t in range(len(speed)):
            at_line = np.any((lines - front[t] < 3.0) & (lines - front[t] > -1.0))
            if not (speed[t] < STANDING_MPS and at_line):
                stood = 0
                continue
            stood += 1
            if stood <= STOP_SIGN_WAIT_TICKS:
                continue
            rec = log.ticks[t]
            in_view = _vehicles_in_view(raster, rec)
            seen.append(int(np.sum(in_view & (rec.actors.speed_mps > 0.3))) if len(in_view) else 0)
    seen_arr = np.array(seen)
    print(
        f"3. {len(seen_arr)} ticks standing at a stop sign after the wait ({data}, every second "
        f"train episode): a moving vehicle in view in {(seen_arr > 0).mean():.2f}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("weights", type=Path)
    parser.add_argument("--data", type=Path, required=True, help="a datagen folder")
    parser.add_argument("--scenario", default="red_light_east__depart_speed_mps-10.0")
    parser.add_argument("--waits", type=Path, help="a datagen folder for probe 3")
    args = parser.parse_args()
    torch.set_num_threads(1)
    model, raster, _ = load_model(args.weights)
    fresh_green(model, raster, args.data)
    channels_at_green(model, raster, args.scenario)
    if args.waits:
        waits_in_view(raster, args.waits)
    company_at_green(raster, args.data)


if __name__ == "__main__":
    main()
