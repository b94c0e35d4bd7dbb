"""Scenario files: expansion, and one clear error (file, line or key, expectation) per mistake."""

from __future__ import annotations

import gzip
from pathlib import Path

import pytest
from conftest import net

from cosim.cli import main
from cosim.scenario.tomlschema import ConfigError
from cosim.scenario.variations import load_scenarios

GOOD = f"""
[defaults]
duration_s = 5
seed = 2

[[scenario]]
name = "follow"
net = "{net("two_way_stop_straight")}"
ego = {{ edges = ["main0", "main1"], depart_pos_m = 10, depart_speed_mps = 5 }}

[scenario.vary]
"ego.depart_speed_mps" = [3, 6]
"ego.depart_pos_m" = [10, 20, 30]
"""


def test_vary_expands_into_the_cartesian_product_with_stable_names(write_toml):
    variations = load_scenarios(write_toml(GOOD))
    assert len(variations) == 6
    names = [v.name for v in variations]
    assert names[0] == "follow__depart_pos_m-10__depart_speed_mps-3"
    assert len(set(names)) == 6
    by_name = {v.name: v for v in variations}
    v = by_name["follow__depart_pos_m-30__depart_speed_mps-6"]
    assert v.scenario.ego.depart_pos_m == 30.0 and v.scenario.ego.depart_speed_mps == 6.0
    assert v.scenario.duration_s == 5.0 and v.scenario.seed == 2  # from [defaults]
    assert v.parameters == {"ego.depart_pos_m": 30, "ego.depart_speed_mps": 6}
    assert [x.name for x in load_scenarios(write_toml(GOOD, "again.toml"))] == names


@pytest.mark.parametrize(
    ("edit", "expected"),
    [
        (("duration_s = 5", "duraton_s = 5"), r"s\.toml:3: .*duraton_s: unknown key"),
        (("seed = 2", 'seed = "two"'), r"s\.toml:4: .*seed: expected an integer"),
        (("depart_speed_mps = 5 }", "depart_speed_mps = -1 }"), r"speed_mps: expected a speed"),
        (('edges = ["main0", "main1"], ', ""), r"ego.from_edge: give ego.from_edge"),
        (("[3, 6]", "3"), r"depart_speed_mps: each vary entry must be a non-empty list"),
        (('"ego.depart_pos_m"', '"ego.nope"'), r"ego.nope: unknown key"),
    ],
)
def test_schema_errors_name_the_file_the_line_and_the_key(write_toml, edit, expected):
    path = write_toml(GOOD.replace(*edit), "s.toml")
    with pytest.raises(ConfigError, match=expected):
        load_scenarios(path)


def test_invalid_toml_is_reported_with_its_position(write_toml):
    with pytest.raises(ConfigError, match=r"not valid TOML.*line 3"):
        load_scenarios(write_toml("[defaults]\nseed = 1\nseed = = 2\n"))


def _run_cli(path, tmp_path) -> int:
    return main(["run", str(path), "--out", str(tmp_path / "out"), "--no-report"])


@pytest.mark.parametrize(
    ("edit", "expected"),
    [
        (("two_way_stop_straight.net.xml", "missing.net.xml"), "net: file not found"),
        (('"main1"]', '"nope"]'), "unknown edge 'nope'"),
        (('"main1"]', '"main2"]'), "does not connect"),
        (("[10, 20, 30]", "[10, 5000]"), "beyond the route's length"),
        (
            ("speed_mps = 5 }", 'speed_mps = 5 }\nexpect = { outcome = "ran_red_light" }'),
            "expect.outcome: 'ran_red_light' can never happen: the ego's route crosses no "
            "traffic light's stop line after its start",
        ),
        (
            ("speed_mps = 5 }", "speed_mps = 5 }\nexpect.metrics.amber_entries = { min = 1 }"),
            "expect.metrics.amber_entries: min 1 can never be met",
        ),
    ],
)
def test_bad_inputs_exit_2_with_one_message_and_nothing_written(
    write_toml, tmp_path, capsys, edit, expected
):
    path = write_toml(GOOD.replace(*edit))
    assert _run_cli(path, tmp_path) == 2
    err = capsys.readouterr().err
    assert expected in err and "Traceback" not in err
    assert str(path) in err
    assert not (tmp_path / "out").exists()  # nothing simulated, nothing half-written


@pytest.mark.parametrize(
    "expect",
    [
        'outcome = "ran_stop_sign"',  # the route's own junction has the stop sign
        'outcome = ["passes", "ran_red_light"]',  # one of them can happen
        "metrics = { red_light_violations = { max = 0 } }",
    ],
)
def test_an_expectation_the_route_can_meet_is_accepted(write_toml, tmp_path, capsys, expect):
    path = write_toml(GOOD.replace("speed_mps = 5 }", f"speed_mps = 5 }}\nexpect = {{ {expect} }}"))
    assert main(["run", str(path), "--check"]) == 0, capsys.readouterr().err


def test_a_truncated_network_is_a_clear_error(write_toml, tmp_path, capsys):
    text = Path(net("two_way_stop_straight")).read_text()
    broken = tmp_path / "broken.net.xml.gz"
    with gzip.open(broken, "wt") as f:
        f.write(text[: len(text) // 2])
    path = write_toml(GOOD.replace(net("two_way_stop_straight"), str(broken)))
    assert _run_cli(path, tmp_path) == 2
    err = capsys.readouterr().err
    assert "is not a readable SUMO network" in err and "broken.net.xml.gz" in err


def test_unknown_agent_is_a_clear_error(write_toml, tmp_path, capsys):
    path = write_toml(GOOD)
    code = main(["run", str(path), "--out", str(tmp_path / "out"), "--agent", "nobody"])
    assert code == 2
    assert "unknown agent 'nobody'" in capsys.readouterr().err


def test_a_missing_scenario_file_is_a_clear_error(tmp_path, capsys):
    assert _run_cli(tmp_path / "nope.toml", tmp_path) == 2
    assert "scenario file not found" in capsys.readouterr().err
