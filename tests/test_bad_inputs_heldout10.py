"""A tenth held-out round, on keys that are valid each alone but not together, or that the run
would ignore: each class is refused before anything runs with exit 2, one message naming the
file, the key (its line where the schema knows it) and what is expected, no traceback, nothing
written; the nearest valid file stays valid.

The classes: a perception delay (latency_ticks, + light_lag_ticks for the lights) that leaves
the policy the first tick's world at every tick of the run; false positives under the
`vehicles` ablation, which removes them; an ablation with nothing to remove (a net without stop
signs, a scenario without vehicles); light perception on a net without lights; light stress that
never acts (a dilemma switch no stressed light ahead of the ego takes, random switches after the
run); `[defaults]` tables of the wrong kind, or array items that are no actor, hidden by a
scenario that gives its own; a vary entry over `name` or `vary`, dropped for every variation;
`duration_s` and `warmup_s` that are no whole number of ticks (0.1 s of warm-up ran none);
expectations the run cannot log (a time metric's `min` above it, `stuck` with stuck_after_s not
below it, `min_ttc_s` above its cap); the chauffeurnet `creep` aid with `speed_from = "head"`.
"""

from __future__ import annotations

import pytest
from conftest import net
from test_bad_inputs import STOP, cli, refused, run_args

SIGNALS = f"""
[defaults]
duration_s = 5.0

[[scenario]]
name = "s"
net = "{net("signalized_intersection")}"
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_pos_m = 40.0, depart_speed_mps = 12.0 }}
"""

GRID = f"""
[[scenario]]
name = "g"
net = "{net("grid_signalized")}"
ego = {{ edges = ["J00_J01", "J01_J02"], depart_pos_m = 20.0, depart_speed_mps = 8.0 }}
duration_s = 5.0
lights = {{ only = ["J01"], dilemma = {{ time_to_line_s = 3.0 }} }}
"""

BARE = STOP.split("traffic = ")[0].split("[[scenario.actor]]")[0]  # no traffic, no actor

LATENCY = ("latency_ticks = 1", "latency_ticks = 23")
CASES = [
    (
        "latency_as_long_as_the_run",
        STOP,
        ("latency_ticks = 1", "latency_ticks = 24"),
        ":13: scenario[0].perception.latency_ticks: a delay of 24 ticks (4.8 s) in a run of "
        "25 ticks (duration_s 5): the policy would see the first tick's world at every tick",
    ),
    (
        "light_lag_with_latency_past_the_run",
        SIGNALS,
        (
            "depart_speed_mps = 12.0 }",
            "depart_speed_mps = 12.0 }\nperception = { latency_ticks = 20, light_lag_ticks = 4 }",
        ),
        "perception.light_lag_ticks: a delay of 24 ticks (4.8 s)",
    ),
    (
        "false_positives_ablated",
        STOP,
        ("latency_ticks = 1 }", 'false_positives_per_tick = 2.0 }\nablation = ["vehicles"]'),
        "perception.false_positives_per_tick: the false positives are vehicles, and ablation "
        "'vehicles' removes every vehicle",
    ),
    (
        "stop_signs_on_a_net_without",
        SIGNALS,
        ("depart_speed_mps = 12.0 }", 'depart_speed_mps = 12.0 }\nablation = ["stop_signs"]'),
        "ablation: 'stop_signs': " + net("signalized_intersection") + " has no stop signs",
    ),
    (
        "vehicles_where_there_are_none",
        BARE,
        ("stuck_after_s = 10.0", 'stuck_after_s = 10.0\nablation = ["vehicles"]'),
        "ablation: 'vehicles': the scenario has no vehicle to remove",
    ),
    (
        "light_lag_without_lights",
        STOP,
        ("latency_ticks = 1", "light_lag_ticks = 2"),
        "perception.light_lag_ticks: " + net("two_way_stop_straight") + " has no traffic lights",
    ),
    (
        "light_dropout_without_lights",
        STOP,
        ("latency_ticks = 1", "light_dropout_prob = 0.5"),
        "perception.light_dropout_prob: ",
    ),
    (
        "dilemma_no_stressed_light_ahead",
        GRID,
        ('only = ["J01"]', 'only = ["J33"]'),
        "lights.dilemma: the ego's route crosses no stop line of a stressed traffic light",
    ),
    (
        "random_switches_after_the_run",
        SIGNALS,
        (
            "depart_speed_mps = 12.0 }",
            "depart_speed_mps = 12.0 }\nlights = { random_switch_period_s = 6.0 }",
        ),
        "lights.random_switch_period_s: 6 s is longer than the run (duration_s 5)",
    ),
    (
        "defaults_table_of_the_wrong_kind",
        STOP,
        ("seed = 2", "seed = 2\nperception = 3"),
        ":5: defaults.perception: expected a table, got 3",
    ),
    (
        "defaults_actor_of_no_kind",
        STOP,
        ('agent = "idm"', 'agent = "idm"\n\n[[defaults.actor]]\nkind = "bogus"'),
        ":8: defaults.actor[0].kind: expected one of parked",
    ),
    (
        "vary_over_the_name",
        STOP,
        ("speed_mps = 3.0", 'speed_mps = 3.0\n\n[scenario.vary]\n"name" = ["a", "b"]'),
        ":23: scenario[0].vary.name: 'name' cannot be varied",
    ),
    (
        "vary_over_vary",
        STOP,
        ("speed_mps = 3.0", 'speed_mps = 3.0\n\n[scenario.vary]\n"vary" = [{ x = [1] }]'),
        "scenario[0].vary.vary: 'vary' cannot be varied",
    ),
    (
        "warmup_of_less_than_a_tick",
        STOP,
        ("stuck_after_s = 10.0", "stuck_after_s = 10.0\nwarmup_s = 0.1"),
        ":12: scenario[0].warmup_s: expected a whole number of 0.2 s ticks, got 0.1 s (it would "
        "run 0 s)",
    ),
    (
        "duration_between_ticks",
        STOP,
        ("duration_s = 5.0", "duration_s = 5.3"),
        "duration_s: expected a whole number of 0.2 s ticks, got 5.3 s (it would run 5.2 s)",
    ),
    (
        "time_metric_above_the_run",
        STOP,
        ("collisions = { max = 0 }", "stuck_s = { min = 50 }"),
        "expect.metrics.stuck_s: min 50 can never be met: the run logs 5.2 s",
    ),
    (
        "stuck_after_the_run",
        STOP,
        ('outcome = "passes"', 'outcome = "stuck"'),
        "expect.outcome: 'stuck' can never happen: it takes a stand longer than stuck_after_s "
        "10 s, and the run logs 5.2 s",
    ),
    (
        "ttc_above_its_cap",
        STOP,
        ("collisions = { max = 0 }", "min_ttc_s = { min = 20 }"),
        "expect.metrics.min_ttc_s: min 20 is outside the values min_ttc_s takes ([0, 10])",
    ),
]


@pytest.mark.parametrize(
    ("text", "edit", "expected"), [c[1:] for c in CASES], ids=[c[0] for c in CASES]
)
def test_keys_that_cannot_hold_together_or_would_be_ignored(
    write_toml, tmp_path, capsys, text, edit, expected
):
    assert edit[0] in text
    path = write_toml(text.replace(*edit, 1), "s.toml")
    err = refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")
    assert str(path) in err


STUCK = ('outcome = "passes"', 'outcome = "stuck"')
VALID = [
    ("latency_one_tick_short_of_it", STOP, [LATENCY]),
    ("false_positives_unablated", STOP, [("latency_ticks = 1", "false_positives_per_tick = 2.0")]),
    ("vehicles_with_traffic", STOP, [("stuck_after_s = 10.0", 'ablation = ["vehicles"]')]),
    ("dilemma_on_the_route", GRID, []),
    (
        "switches_within_the_run",
        SIGNALS,
        [("12.0 }", "12.0 }\nlights = { random_switch_period_s = 5 }")],
    ),
    ("warmup_of_whole_ticks", STOP, [("seed = 2", "seed = 2\nwarmup_s = 0.4")]),
    ("time_metric_within_the_run", STOP, [("collisions = { max = 0 }", "stuck_s = { min = 5.2 }")]),
    ("stuck_within_the_run", STOP, [("stuck_after_s = 10.0", "stuck_after_s = 4.0"), STUCK]),
    ("stuck_by_a_family_rule", STOP, [('name = "follow"', 'name = "slow_car_follow"'), STUCK]),
]


@pytest.mark.parametrize(("text", "edits"), [c[1:] for c in VALID], ids=[c[0] for c in VALID])
def test_the_nearest_valid_files_stay_valid(write_toml, tmp_path, capsys, text, edits):
    for old, new in edits:
        assert old in text
        text = text.replace(old, new, 1)
    code, err = cli(run_args(write_toml(text, "s.toml"), tmp_path, "--check"), capsys)
    assert code == 0, err


def test_chauffeurnet_options_that_cannot_both_hold(write_toml, tmp_path, capsys):
    options = 'agent = "idm"\nagent_options = { creep = true, speed_from = "head" }'
    path = write_toml(STOP.replace('agent = "idm"', options), "s.toml")
    argv = run_args(path, tmp_path, "--agent", "chauffeurnet")
    err = refused(
        argv,
        capsys,
        ":6: agent_options.creep: the creep aid shapes the speeds taken "
        "from the waypoints, and speed_from = 'head'",
        out=tmp_path / "out",
    )
    assert str(path) in err
    path = write_toml(STOP.replace('agent = "idm"', options.replace("creep = true, ", "")))
    assert cli(run_args(path, tmp_path, "--agent", "chauffeurnet", "--check"), capsys)[0] == 0
