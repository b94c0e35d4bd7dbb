"""Traffic-light stress: programs rewritten as asked, and applied in a real SUMO run."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import net, run_one

from cosim.metrics import evaluate
from cosim.scenario.config import LightsConfig
from cosim.sumo.lights import stressed_program

PROGRAM = [(30.0, "GGrr"), (3.0, "yyrr"), (30.0, "rrGG"), (3.0, "rryy")]


def test_durations_scale_but_amber_keeps_its_length():
    out = stressed_program(PROGRAM, LightsConfig(duration_scale=0.5))
    assert [d for d, _ in out] == [15.0, 3.0, 15.0, 3.0]


def test_amber_shortened_removed_and_all_red_inserted():
    assert [d for d, _ in stressed_program(PROGRAM, LightsConfig(amber_s=1.5))] == [
        30,
        1.5,
        30,
        1.5,
    ]
    removed = stressed_program(PROGRAM, LightsConfig(amber_s=0.0))
    assert [s for _, s in removed] == ["GGrr", "rrGG"]
    red = stressed_program(PROGRAM, LightsConfig(all_red_s=2.0))
    assert [s for _, s in red] == ["GGrr", "yyrr", "rrrr", "rrGG", "rryy", "rrrr"]
    assert red[2][0] == 2.0


def _scenario(lights: str, duration_s: float = 20.0) -> str:
    return f"""
[[scenario]]
name = "lights"
net = "{net("signalized_intersection")}"
duration_s = {duration_s}
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_pos_m = 40, depart_speed_mps = 12 }}
lights = {lights}
"""


@pytest.mark.parametrize(("mode", "letter"), [("blinking", "o"), ("off", "O"), ("all_red", "r")])
def test_modes_hold_every_signal_at_one_letter(tmp_path, mode, letter):
    log = run_one(_scenario(f'{{ mode = "{mode}" }}', 3.0), "idm", tmp_path).log
    assert all(set(t.lights.states["C"]) == {letter} for t in log.ticks[1:])


@pytest.mark.parametrize(("time_to_line_s", "feasible"), [(3.0, True), (1.5, False)])
def test_a_dilemma_amber_shows_when_the_ego_is_that_far_from_its_line(
    tmp_path, time_to_line_s, feasible
):
    dilemma = f'{{ time_to_line_s = {time_to_line_s}, state = "y" }}'
    text = _scenario(f"{{ offset_s = 50.0, dilemma = {dilemma} }}")
    log = run_one(text, "constant-velocity", tmp_path).log
    s_line, link = log.route.links[0]
    letters = [t.lights.letter(link.tls_id, link.link_index) for t in log.ticks]
    onset = letters.index("y")
    assert all(c in "Gg" for c in letters[1:onset])  # green until the switch
    ego = log.ticks[onset - 1].ego
    s, _, _ = log.route.project(ego.xy_m)
    time_to_line = (s_line - (s + 2.25)) / ego.speed_mps
    assert time_to_line == pytest.approx(time_to_line_s, abs=0.25)
    result = evaluate(log)
    amber = [e for e in result.events if e.kind == "amber_entry"]
    # At 12 m/s a stop at 3 m/s^2 takes 24 m: feasible from 36 m (3 s), not from 18 m (1.5 s).
    assert len(amber) == 1 and amber[0].details["stop_feasible"] is feasible


def test_random_switches_change_the_phase_reproducibly(tmp_path):
    text = _scenario("{ random_switch_period_s = 2.0 }", 12.0)
    a = run_one(text, "idm", tmp_path / "a").log
    b = run_one(text, "idm", tmp_path / "b").log
    states_a = [t.lights.states["C"] for t in a.ticks]
    assert len(set(states_a)) > 2
    assert states_a == [t.lights.states["C"] for t in b.ticks]
    assert np.array_equal(a.ticks[-1].ego.xy_m, b.ticks[-1].ego.xy_m)
