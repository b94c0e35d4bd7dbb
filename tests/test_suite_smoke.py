"""A smoke subset of the shipped suite: one variation of every family, idm and the negative
control, each with the outcome its family must give."""

from __future__ import annotations

import pytest

from cosim.paths import REPO_ROOT
from cosim.policy.agents import AgentSpec
from cosim.scenario.families import KNOWN_FAMILIES, family_of
from cosim.scenario.variations import load_scenarios
from cosim.suite.execute import Job, run_job

SUITE = load_scenarios(REPO_ROOT / "scenarios.toml")
BY_NAME = {v.name: v for v in SUITE}

IDM_EXPECTED = {
    "stop_sign_straight__depart_pos_m-40.0__depart_speed_mps-8.0": {"passes"},
    "stop_sign_curved__depart_pos_m-120.0__depart_speed_mps-10.0": {"passes"},
    "red_light_west__depart_speed_mps-10.0": {"passes"},
    "red_light_north__depart_speed_mps-8.0": {"passes"},
    "lane_follow_straight__depart_pos_m-150.0__depart_speed_mps-12.0": {"passes", "timeout"},
    "lane_follow_curved__depart_pos_m-20.0__depart_speed_mps-7.0": {"passes", "timeout"},
    "nudge_parked_car_straight__pos_m-100.0__depart_speed_mps-8.0": {"passes"},  # it nudges
    "recover_perturbation__heading_offset_rad-0.12__lateral_offset_m-1.2": {"recovers"},
    "slow_car__speed_mps-3.0__depart_speed_mps-13.5": {"slows_down"},
    "ablation_stop_sign_present__depart_pos_m-60.0__depart_speed_mps-8.0": {"passes"},
    "ablation_stop_sign_removed__depart_pos_m-60.0__depart_speed_mps-8.0": {"ran_stop_sign"},
    "ablation_vehicles_present__pos_m-120.0__depart_speed_mps-10.0": {"timeout"},
    "ablation_vehicles_removed__pos_m-120.0__depart_speed_mps-10.0": {"collides"},
    "lights_stress_amber__amber_s-0.0": {"passes"},
    "lights_stress_blinking": {"passes"},
    # It stops for the amber, then waits out the red that follows: no entry at all.
    "lights_stress_dilemma_amber__time_to_line_s-4.5": {"passes", "timeout"},
}

# The negative control must fail each family it cannot pass, with the right outcome.
CV_EXPECTED = {
    "stop_sign_straight__depart_pos_m-40.0__depart_speed_mps-8.0": "ran_stop_sign",
    "red_light_west__depart_speed_mps-10.0": "ran_red_light",
    "slow_car__speed_mps-3.0__depart_speed_mps-13.5": "collides",
    "nudge_parked_car_straight__pos_m-100.0__depart_speed_mps-8.0": "collides",
}


def test_the_suite_has_twenty_variations_of_each_family():
    counts: dict[str, int] = {}
    for v in SUITE:
        family = family_of(v.name, v.scenario.family)  # one key to count and to look up
        counts[family] = counts.get(family, 0) + 1
    assert counts == {family: 20 for family in KNOWN_FAMILIES}


def _run(name: str, agent: str, tmp_path) -> dict:
    return run_job(Job(BY_NAME[name], AgentSpec(agent), tmp_path))


@pytest.mark.parametrize("name", sorted(IDM_EXPECTED))
def test_idm_gives_each_family_its_outcome(name, tmp_path):
    record = _run(name, "idm", tmp_path)
    assert record["outcome"] in IDM_EXPECTED[name], record.get("error") or record["events"]
    assert record["metrics"]["red_light_violations"] == 0
    if "ablation_vehicles_removed" not in name:
        assert record["metrics"]["collisions"] == 0


@pytest.mark.parametrize("name", sorted(CV_EXPECTED))
def test_constant_velocity_fails_with_the_right_outcome(name, tmp_path):
    assert _run(name, "constant-velocity", tmp_path)["outcome"] == CV_EXPECTED[name]


def test_a_red_light_0_6_s_before_the_line_is_an_unavoidable_red_entry(tmp_path):
    record = _run("lights_stress_dilemma_red__time_to_line_s-0.6", "idm", tmp_path)
    assert record["metrics"]["red_light_violations"] == 1
