"""benchmarks/red_stands.py: how each stand at a red ends, read from a run's trace."""

from __future__ import annotations

import numpy as np
import pytest

from benchmarks.red_stands import stands
from cosim.results.trace import build_trace
from tests.conftest import RED_THEN_GREEN, run_one


def test_idm_stands_at_the_red_until_the_light_changes_and_drives_off_on_the_switch(tmp_path):
    trace = build_trace(run_one(RED_THEN_GREEN, "idm", tmp_path).log)
    found = list(stands(trace.ego_speed_mps, trace.light_letter, trace.light_distance_m))
    assert len(found) == 1
    duration_s, ending, delay_s, pace_mps = found[0]
    assert ending == "light"
    assert duration_s > 5.0  # it came to the line well before the green
    assert delay_s is not None and delay_s <= 1.0
    assert pace_mps is not None and pace_mps > 5.0  # under way through the junction


def _stand_then(after_m: list[float], letters: str) -> tuple:
    """A car stands 10 ticks 10 m before a red line, then its front is at after_m."""
    distance = np.array([10.0] * 10 + after_m)
    speed = np.array([0.0] * 10 + [1.0] * len(after_m))
    letter = np.array(["r"] * 10 + list(letters))
    (found,) = stands(speed, letter, distance)
    return found


def test_a_move_off_at_red_that_reaches_the_line_is_told_from_one_up_a_queue():
    assert _stand_then([9.0, 5.0, 0.5, -2.0], "rrrr") == pytest.approx((2.0, "line", None, None))
    # it moves up 4 m behind a car that stops again: a queue, whatever comes later
    assert _stand_then([8.0, 6.0, 6.0], "rrr")[1] == "queue"
    # the light changed as it moved: not a move-off at red; delay 0 (it moves at once)
    # (its pace: the top speed after the change, 1 m/s here)
    assert _stand_then([9.0, 7.0], "GG") == pytest.approx((2.0, "light", 0.0, 1.0))


def test_a_stand_the_run_ends_in_has_no_ending_of_its_own():
    speed, letter, distance = np.zeros(8), np.array(["r"] * 8), np.full(8, 3.0)
    assert list(stands(speed, letter, distance)) == [pytest.approx((1.6, "end", None, None))]
