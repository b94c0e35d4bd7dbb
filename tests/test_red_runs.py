"""benchmarks/red_runs.py: each red light run told as a creep from a stand, an amber not
stopped for, or a red not heeded from afar, from a trace's per-tick arrays."""

from __future__ import annotations

import numpy as np

from benchmarks.red_runs import classify
from cosim.world.state import TICK_S


def _approach(letters: str, start_m: float, speed_mps: list[float]) -> tuple[str, str]:
    """A car from start_m before a line, at the given speed each tick, crossing in the last."""
    speed = np.array(speed_mps)
    distance = start_m - np.concatenate([[0.0], np.cumsum(speed[:-1] * TICK_S)])
    time_s = np.arange(len(speed)) * TICK_S
    return classify(time_s, np.array(list(letters)), distance, speed, float(time_s[-1]))


def test_an_amber_met_near_the_line_and_driven_through_is_an_amber_run():
    # amber 28 m ahead at 7 m/s (3.5 m needed at 2 m/s^2: room), red 2 s later, no stand
    kind, details = _approach("G" * 2 + "y" * 15 + "r" * 4, 35.0, [7.0] * 21)
    assert kind == "amber" and "room to stop" in details and "no room" not in details
    kind, details = _approach("G" * 2 + "y" * 3 + "r" * 2, 6.0, [8.0] * 7)
    assert kind == "amber" and "no room" in details


def test_a_creep_over_the_line_after_a_stand_is_a_stand_run():
    speed = [6.0] * 10 + [0.0] * 30 + [0.5] * 5
    kind, details = _approach("y" * 5 + "r" * 40, 12.5, speed)
    assert kind == "stand" and "stood 6.0 s" in details


def test_a_red_seen_from_far_and_driven_through_is_a_far_run():
    assert _approach("r" * 60, 100.0, [8.5] * 60)[0] == "far"
    # the amber began too far ahead to be the dilemma: the red was there to be seen
    assert _approach("y" * 15 + "r" * 45, 100.0, [8.5] * 60)[0] == "far"
