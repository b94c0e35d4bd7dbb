"""Every kind of bad input is refused before anything runs: exit 2, one message naming the file,
the line or key (for the command line, the option) and what is expected; nothing written.

One case per kind found by trying the harness as a careless or hostile user would (issue 16).
The cases stop at validation (`cosim run --check` where the file is fine) except where the run
itself must not start: then the output folder is asserted absent.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest
from conftest import net

from cosim.cli import main
from cosim.paths import NETS_DIR
from cosim.scenario.tomlschema import ConfigError
from cosim.scenario.variations import MAX_VARIATIONS, load_scenarios

ROUTES = NETS_DIR / "src" / "two_way_stop_straight" / "two_way_stop_straight.rou.xml"
WEIGHTS = Path(__file__).resolve().parents[1] / "agent" / "weights" / "default.pt"

STOP = f"""
[defaults]
duration_s = 5.0
seed = 2
agent = "idm"

[[scenario]]
name = "follow"
net = "{net("two_way_stop_straight")}"
ego = {{ edges = ["main0", "main1"], depart_pos_m = 10.0, depart_speed_mps = 5.0 }}
stuck_after_s = 10.0
traffic = {{ route_files = ["{ROUTES}"], random = {{ period_s = 2.0, seed = 3 }} }}
perception = {{ position_noise_m = 0.1, latency_ticks = 1 }}
expect = {{ outcome = "passes", metrics = {{ collisions = {{ max = 0 }} }} }}

[[scenario.actor]]
kind = "slow_vehicle"
edge = "main0"
pos_m = 80.0
speed_mps = 3.0
"""

LIGHTS = f"""
[[scenario]]
name = "amber"
net = "{net("signalized_intersection")}"
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_pos_m = 40.0, depart_speed_mps = 12.0 }}
duration_s = 6.0
lights = {{ offset_s = 50.0, random_switch_period_s = 5.0, dilemma = {{ time_to_line_s = 3.0 }} }}
"""


def cli(argv: list[str], capsys) -> tuple[int, str]:
    """Exit status and stderr of `cosim ARGV`, argparse's own exits included."""
    try:
        code = main(argv)
    except SystemExit as exc:
        code = exc.code
    return code, capsys.readouterr().err


def refused(argv: list[str], capsys, expected: str, out: Path | None = None) -> str:
    """Assert exit 2, one message holding `expected`, no traceback, nothing written."""
    code, err = cli(argv, capsys)
    assert code == 2, err
    assert expected in err, err
    assert "Traceback" not in err
    assert len([ln for ln in err.splitlines() if "error:" in ln]) == 1, err
    if out is not None:
        assert not out.exists()
    return err


def run_args(path: Path, tmp_path: Path, *extra: str) -> list[str]:
    return ["run", str(path), "--out", str(tmp_path / "out"), "--no-report", *extra]


@pytest.fixture
def write(write_toml):
    """conftest's write_toml, naming files s.toml unless told otherwise."""
    return lambda text, name="s.toml": write_toml(text, name)


def test_the_base_files_are_valid(write, tmp_path, capsys):
    for text in (STOP, LIGHTS):
        code, err = cli(run_args(write(text), tmp_path, "--check"), capsys)
        assert code == 0, err
    assert not (tmp_path / "out").exists()  # --check writes nothing


FILE_CASES = [
    # non-finite and absurd numbers, in every kind of field
    (
        "duration_nan",
        STOP,
        ("duration_s = 5.0", "duration_s = nan"),
        ":3: defaults.duration_s: expected a finite number, got nan",
    ),
    (
        "duration_inf",
        STOP,
        ("duration_s = 5.0", "duration_s = inf"),
        "expected a finite number, got inf",
    ),
    (
        "duration_400_digits",
        STOP,
        ("duration_s = 5.0", "duration_s = 1" + "0" * 400),
        "defaults.duration_s: expected a finite number, got 1000",
    ),
    (
        "duration_huge",
        STOP,
        ("duration_s = 5.0", "duration_s = 1e9"),
        "duration_s: expected a number in [0.2, 3600] s, got 1000000000.0",
    ),
    (
        "speed_nan",
        STOP,
        ("depart_speed_mps = 5.0", "depart_speed_mps = nan"),
        "ego.depart_speed_mps: expected a finite number",
    ),
    (
        "ego_pos_huge",
        STOP,
        ("depart_pos_m = 10.0", "depart_pos_m = 1e12"),
        "ego.depart_pos_m: expected a number in [0, 100000] m",
    ),
    (
        "heading_huge",
        STOP,
        ("depart_speed_mps = 5.0", "depart_speed_mps = 5.0, heading_offset_rad = 1e9"),
        "ego.heading_offset_rad: expected a number in [-3.14159, 3.14159] rad",
    ),
    (
        "actor_pos_inf",
        STOP,
        ("pos_m = 80.0", "pos_m = inf"),
        ":19: scenario[0].actor[0].pos_m: expected a finite number",
    ),
    (
        "stuck_nan",
        STOP,
        ("stuck_after_s = 10.0", "stuck_after_s = nan"),
        "stuck_after_s: expected a finite number",
    ),
    (
        "slow_speed_nan",
        STOP,
        ("speed_mps = 3.0", "speed_mps = nan"),
        "actor[0].speed_mps: expected a finite number",
    ),
    (
        "lights_offset_nan",
        LIGHTS,
        ("offset_s = 50.0", "offset_s = nan"),
        "lights.offset_s: expected a finite number",
    ),
    (
        "switch_period_negative",
        LIGHTS,
        ("random_switch_period_s = 5.0", "random_switch_period_s = -1"),
        "lights.random_switch_period_s: expected a number in (0, 3600] s, got -1.0",
    ),
    (
        "latency_float",
        STOP,
        ("latency_ticks = 1", "latency_ticks = 1e11"),
        "perception.latency_ticks: expected an integer, got 100000000000.0",
    ),
    (
        "latency_huge",
        STOP,
        ("latency_ticks = 1", "latency_ticks = 100000000000"),
        "perception.latency_ticks: expected a number in [0, 100]",
    ),
    (
        "seed_negative",
        STOP,
        ("seed = 2", "seed = -1"),
        ":4: defaults.seed: expected a number in [0, 2147483647], got -1",
    ),
    (
        "seed_above_2_31",
        STOP,
        ("seed = 2", "seed = 4294967296"),
        "defaults.seed: expected a number in [0, 2147483647]",
    ),
    (
        "random_seed_huge",
        STOP,
        ("seed = 3 }", "seed = 99999999999 }"),
        "traffic.random.seed: expected a number in [0, 2147483647]",
    ),
    (
        "expect_bound_nan",
        STOP,
        ("max = 0", "max = nan"),
        "expect.metrics.collisions: bounds must be finite numbers",
    ),
    # errors inside nested tables name the bad key
    (
        "lights_unknown_key",
        LIGHTS,
        ("offset_s = 50.0", "ofset_s = 50.0"),
        "lights.ofset_s: unknown key",
    ),
    (
        "lights_bad_mode",
        LIGHTS,
        ("offset_s = 50.0", 'mode = "disco"'),
        "lights.mode: expected one of program, blinking, off, all_red",
    ),
    (
        "dilemma_bad_state",
        LIGHTS,
        ("time_to_line_s = 3.0", 'time_to_line_s = 3.0, state = "g"'),
        "lights.dilemma.state: expected 'y' or 'r'",
    ),
    (
        "dilemma_string",
        LIGHTS,
        ("time_to_line_s = 3.0", 'time_to_line_s = "soon"'),
        "lights.dilemma.time_to_line_s: expected a number, got 'soon'",
    ),
    (
        "dilemma_without_a_program",
        LIGHTS,
        ("offset_s = 50.0, random_switch_period_s = 5.0, ", 'mode = "blinking", '),
        "lights.dilemma: applies to mode = 'program' only (the lights are 'blinking')",
    ),
    (
        "program_offset_with_lights_off",
        LIGHTS,
        ("random_switch_period_s = 5.0, dilemma = { time_to_line_s = 3.0 }", 'mode = "off"'),
        "lights.offset_s: applies to mode = 'program' only (the lights are 'off')",
    ),
    (
        "lights_negative_scale",
        LIGHTS,
        ("offset_s = 50.0", "duration_scale = -2.0"),
        "lights.duration_scale: expected a factor > 0",
    ),
    (
        "random_string",
        STOP,
        ("period_s = 2.0", 'period_s = "often"'),
        "traffic.random.period_s: expected a number, got 'often'",
    ),
    (
        "random_unknown_key",
        STOP,
        ("period_s = 2.0", "periods = 2.0"),
        "traffic.random.periods: unknown key",
    ),
    # names: bounded in length (they name files), never '..'
    (
        "name_dotdot",
        STOP,
        ('name = "follow"', 'name = ".."'),
        "name: expected letters, digits, '_', '-' or '.' only, not starting",
    ),
    (
        "name_too_long",
        STOP,
        ('name = "follow"', f'name = "{"n" * 201}"'),
        "201 characters, at most 200 (it names files)",
    ),
    (
        "vary_label_too_long",
        STOP,
        (
            'name = "follow"',
            f'name = "{"n" * 180}"\nvary = {{ "agent" = ["{"i" * 60}"] }}',
        ),
        "characters, at most 200 (it names files)",
    ),
    (
        "actor_id_ego",
        STOP,
        ('kind = "slow_vehicle"', 'kind = "slow_vehicle"\nid = "ego"'),
        "actor[0].id: expected an id other than 'ego'",
    ),
    # files that are not what they claim
    (
        "scenario_not_tables",
        "scenario = [1, 2]\n",
        None,
        "scenario[0]: expected a [[scenario]] table, got int",
    ),
    (
        "scenario_a_table",
        'scenario = { name = "x" }\n',
        None,
        "scenario: expected at least one [[scenario]] table",
    ),
    (
        "deep_nesting",
        "x = " + "[" * 100_000 + "]" * 100_000 + "\n",
        None,
        "not valid TOML: nested too deeply",
    ),
    (
        "nesting_past_limit",
        "x = " + "[" * 40 + "]" * 40 + "\n",
        None,
        "nested deeper than 32 levels",
    ),
    (
        "vary_value_nan",
        STOP,
        ('name = "follow"', 'name = "follow"\nvary = { "ego.depart_speed_mps" = [1.0, nan] }'),
        # the line of the vary entry (9), not of the ego table (11) whose value it replaced
        ":9: scenario[0].ego.depart_speed_mps: expected a finite number, got nan (in variation "
        "'follow__depart_speed_mps-nan', from [scenario.vary])",
    ),
    (
        "vary_value_of_the_defaults",
        STOP,
        ("[defaults]\n", '[defaults]\nvary = { "ego.depart_speed_mps" = [1.0, "fast"] }\n'),
        ":3: scenario[0].ego.depart_speed_mps: expected a number, got 'fast'",
    ),
    (
        "vary_value_twice",
        STOP,
        ('name = "follow"', 'name = "follow"\nvary = { "ego.depart_speed_mps" = [1.0, 2.0, 1] }'),
        # 1 and 1.0 would name two variations of one scenario, run twice
        ":9: scenario[0].ego.depart_speed_mps: the value 1 is in the vary list twice",
    ),
    (
        "vary_value_twice_in_the_defaults",
        STOP,
        ("[defaults]\n", '[defaults]\nvary = { "seed" = [1, true, 1.0] }\n'),
        # true is not 1 here: the repeat is 1.0, on the line of the defaults' vary entry
        ":3: scenario[0].seed: the value 1.0 is in the vary list twice",
    ),
    (
        "vary_into_a_number",
        STOP,
        ('name = "follow"', 'name = "follow"\nvary = { "duration_s.x" = [1] }'),
        "vary key: 'duration_s' is not a table",
    ),
    # checked against the network and the metric list before anything runs
    (
        "actor_lane_beyond_edge",
        STOP,
        ("pos_m = 80.0", "pos_m = 80.0\nlane = 3"),
        "actor[0].lane: edge 'main0' has lanes 0..0, got 3",
    ),
    (
        "actor_edges_disconnected",
        STOP,
        ('edge = "main0"', 'edges = ["main1", "main0"]'),
        "actor[0].edges: ",
    ),
    (
        "parked_car_on_a_sidewalk",
        LIGHTS,
        (
            "duration_s = 6.0",
            'duration_s = 6.0\nactor = [{ kind = "parked", edge = "e_in", pos_m = 5.0 }]',
        ),
        "actor[0].lane: lane 0 of edge 'e_in' is not for cars (a sidewalk?)",
    ),
    (
        "actor_pos_beyond_edge",
        STOP,
        ("pos_m = 80.0", "pos_m = 5000.0"),
        "actor[0].pos_m: 5000.0 m is beyond edge 'main0' (192.8 m long)",
    ),
    (
        "slow_vehicle_above_its_lane_limit",
        STOP,
        ("speed_mps = 3.0", "speed_mps = 12.0"),
        "actor[0].speed_mps: 12.0 m/s is above the limit of lane 0 of edge 'main0' (11.11 m/s)",
    ),
    (
        "expect_unknown_metric",
        STOP,
        ("collisions = {", "colisions = {"),
        "expect.metrics.colisions: unknown metric (expected one of: amber_entries",
    ),
    (
        "ego_depart_lane",
        STOP,
        ("depart_speed_mps = 5.0", "depart_speed_mps = 5.0, depart_lane = 1"),
        "ego.depart_lane: the route leaves edge 'main0' on lane 0",
    ),
    (
        "unknown_agent_option",
        STOP,
        ("stuck_after_s = 10.0", "stuck_after_s = 10.0\nagent_options = { threads = 1 }"),
        "agent_options: unknown key 'threads' (agent 'idm' takes no options)",
    ),
    (
        "chauffeurnet_unknown_option",
        STOP,
        ('agent = "idm"', 'agent = "chauffeurnet"\nagent_options = { sampel_speed = true }'),
        "agent_options.sampel_speed: unknown key (expected one of",
    ),
    (
        "chauffeurnet_option_type",
        STOP,
        ('agent = "idm"', 'agent = "chauffeurnet"\nagent_options = { threads = "two" }'),
        "agent_options.threads: expected an integer, got 'two'",
    ),
    (
        "chauffeurnet_threads_too_many",  # 10^8 threads crashed the run with SIGSEGV
        STOP,
        ('agent = "idm"', 'agent = "chauffeurnet"\nagent_options = { threads = 100000000 }'),
        ":6: agent_options.threads: expected a number in [1, 256], got 100000000",
    ),
    (
        "chauffeurnet_corridor_too_wide",
        STOP,
        ('agent = "idm"', 'agent = "chauffeurnet"\nagent_options = { corridor_m = 1e300 }'),
        ":6: agent_options.corridor_m: expected a number in (0, 50] m, got 1e+300",
    ),
    (
        "chauffeurnet_corridor_zero",
        STOP,
        ('agent = "idm"', 'agent = "chauffeurnet"\nagent_options = { corridor_m = 0.0 }'),
        ":6: agent_options.corridor_m: expected a number in (0, 50] m, got 0.0",
    ),
    (
        "chauffeurnet_inference_path",
        STOP,
        ('agent = "idm"', 'agent = "chauffeurnet"\nagent_options = { inference = "gpu" }'),
        "agent_options.inference must be one of 'onnx', 'torch'",
    ),
    (
        "chauffeurnet_lateral_law",
        STOP,
        ('agent = "idm"', 'agent = "chauffeurnet"\nagent_options = { lateral_law = "pid" }'),
        "agent_options.lateral_law must be one of 'preview', 'reactive'",
    ),
    (
        "lights_only_unknown",
        LIGHTS,
        ("offset_s = 50.0", 'only = ["Q"]'),
        "lights.only: unknown traffic light 'Q'",
    ),
    (
        "lights_only_twice",
        LIGHTS,
        ("offset_s = 50.0", 'only = ["C", "C"]'),
        "lights.only: traffic light 'C' named twice (each id at most once)",
    ),
]


@pytest.mark.parametrize(
    ("text", "edit", "expected"),
    [c[1:] for c in FILE_CASES],
    ids=[c[0] for c in FILE_CASES],
)
def test_a_bad_scenario_file_is_refused_before_anything_runs(
    write, tmp_path, capsys, text, edit, expected
):
    if edit is not None:
        assert edit[0] in text
        text = text.replace(*edit, 1)
    path = write(text)
    err = refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")
    assert str(path) in err


PARKED = '[[scenario.actor]]\nkind = "parked"\nedge = "main0"\npos_m = {pos}\nlateral_m = {lat}\n'


def test_a_parked_car_on_the_ego_start_is_refused_and_one_beside_or_ahead_is_not(
    write, tmp_path, capsys
):
    # STOP's ego starts with its box centre 10 m along main0; boxes 4.5 x 1.8 m
    path = write(STOP + PARKED.format(pos=12.0, lat=-0.5))
    err = refused(run_args(path, tmp_path), capsys, "actor[1]: the parked car at pos_m 12.0 m")
    assert "overlaps the ego's box at its start (ego.depart_pos_m 10.0 m)" in err
    for pos, lat in ((15.0, 0.0), (10.0, 2.0)):  # 0.5 m ahead of it; 0.2 m beside it
        code, err = cli(
            run_args(write(STOP + PARKED.format(pos=pos, lat=lat)), tmp_path, "--check"), capsys
        )
        assert code == 0, err


def test_bytes_that_are_not_utf8(write, tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_bytes(b'[defaults]\nseed = 1\nname = "\xff\xfe\x00garbage"\n')
    err = refused(run_args(path, tmp_path), capsys, ":3: not UTF-8 text (byte 0xff at offset 28)")
    assert str(path) in err


def test_a_utf8_bom_is_accepted(write, tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_bytes(b"\xef\xbb\xbf" + STOP.encode())
    assert cli(run_args(path, tmp_path, "--check"), capsys)[0] == 0


def test_a_route_file_that_is_not_route_xml(write, tmp_path, capsys):
    text_file = tmp_path / "notes.rou.xml"
    text_file.write_text("just some words\n")
    path = write(STOP.replace(str(ROUTES), str(text_file)))
    refused(run_args(path, tmp_path), capsys, "notes.rou.xml is not XML (syntax error")
    path = write(STOP.replace(str(ROUTES), net("two_way_stop_straight")))
    refused(run_args(path, tmp_path), capsys, "expected a SUMO route file (<routes> root element)")
    comma = tmp_path / "a,b.rou.xml"
    shutil.copy(ROUTES, comma)
    path = write(STOP.replace(str(ROUTES), str(comma)))
    refused(run_args(path, tmp_path), capsys, "comma-separated lists: rename it")


def _weights(tmp_path: Path, state_bytes: bytes | None = None, meta: dict | None = None) -> Path:
    pt = tmp_path / "w.pt"
    pt.write_bytes(WEIGHTS.read_bytes() if state_bytes is None else state_bytes)
    sidecar = json.loads(WEIGHTS.with_suffix(".json").read_text())
    (tmp_path / "w.json").write_text(json.dumps(meta or sidecar))
    return pt


class _RunsCode:
    def __reduce__(self):
        return (os.system, ("touch pwned",))


def test_weights_are_checked_at_validation(write, tmp_path, capsys):
    torch = pytest.importorskip("torch")
    path = write(STOP)
    corrupt = _weights(tmp_path, b"PK\x03\x04 truncated" * 50)
    argv = run_args(path, tmp_path, "--agent", f"chauffeurnet:{corrupt}")
    refused(argv, capsys, "w.pt: not a readable torch weights file", out=tmp_path / "out")

    evil = tmp_path / "evil"
    evil.mkdir()
    torch.save({"model": _RunsCode()}, evil / "w.pt")
    shutil.copy(WEIGHTS.with_suffix(".json"), evil / "w.json")
    argv = run_args(path, tmp_path, "--agent", f"chauffeurnet:{evil / 'w.pt'}")
    err = refused(argv, capsys, "refused: loading it could run code")
    assert "weights_only=False" not in err and "False" not in err
    assert not Path("pwned").exists()

    meta = json.loads(WEIGHTS.with_suffix(".json").read_text())
    meta["model"]["feature_channels"] = 2 * meta["model"]["feature_channels"]
    mismatched = tmp_path / "mm"
    mismatched.mkdir()
    pt = _weights(mismatched, meta=meta)
    argv = run_args(path, tmp_path, "--agent", f"chauffeurnet:{pt}")
    refused(argv, capsys, "the tensors do not fit the model w.json describes")

    (mismatched / "w.json").unlink()
    refused(argv, capsys, "no w.json beside the weights")


def test_a_scenario_names_weights_as_the_command_line_does(write, tmp_path, capsys):
    """`agent = "chauffeurnet:WEIGHTS"` in a scenario is the --agent form, the path relative to
    the scenario file; with a `weights` key beside it the weights are named twice."""
    pytest.importorskip("torch")
    from cosim.policy.agents import scenario_agent

    folder = tmp_path / "suite"
    folder.mkdir()
    pt = _weights(folder)
    text = STOP.replace('agent = "idm"', 'agent = "chauffeurnet:w.pt"')
    path = write(text, "suite/s.toml")
    (variation,) = load_scenarios(path)
    spec = scenario_agent(variation)
    assert (spec.name, spec.weights) == ("chauffeurnet", str(pt))
    code, err = cli(run_args(path, tmp_path, "--check"), capsys)
    assert code == 0, err

    pt.write_bytes(b"PK\x03\x04 truncated" * 50)
    refused(run_args(path, tmp_path), capsys, "w.pt: not a readable torch weights file")
    twice = write(text.replace("[[scenario]]", '[[scenario]]\nweights = "w.pt"'), "suite/t.toml")
    refused(run_args(twice, tmp_path), capsys, "weights: given twice", out=tmp_path / "out")


def _results(tmp_path: Path, record: dict) -> Path:
    base = {"name": "a", "agent": "idm", "outcome": "passes", "expectations_met": True}
    doc = {"schema": "cosim.results/1", "results": [{**base, **record}]}
    path = tmp_path / "base.json"
    path.write_text(json.dumps(doc))
    return path


def test_command_line_options_are_checked(write, tmp_path, capsys):
    path = write(STOP)
    out = tmp_path / "out"
    bad_options = [
        (["--workers", "-1"], "argument --workers: expected an integer in [0, 1024], got -1"),
        (["--variation-timeout", "-5"], "argument --variation-timeout: expected a finite number"),
        (["--variation-timeout", "nan"], "argument --variation-timeout: expected a finite number"),
        (["--variation-timeout", "1e12"], "in (0, 1e+06], got '1e12'"),
        (["--agent", "idm,idm"], "--agent idm,idm: idm is named twice"),
        (["--agent", "idm,"], "--agent idm,: unknown agent ''"),
        (["--seed", "-1"], "argument --seed: expected an integer in [0, 2147483647], got -1"),
        (["--seed", str(2**31)], "argument --seed: expected an integer in [0, 2147483647]"),
    ]
    for extra, expected in bad_options:
        refused(run_args(path, tmp_path, *extra), capsys, expected, out=out)

    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    refused(["run", str(path), "--out", str(a_file)], capsys, f"--out {a_file}: is a file")
    refused(
        ["run", str(path), "--out", "/proc/cosim/out"],
        capsys,
        "--out /proc/cosim/out: cannot write in /proc",
    )
    refused(run_args(path, tmp_path, "--junit", str(tmp_path)), capsys, "--junit", out=out)
    deep = tmp_path.joinpath(*["d" * 200] * 20)  # each name legal, the whole path too long
    refused(["run", str(path), "--out", str(deep)], capsys, "longer than the file system allows")


def test_a_read_only_output_folder(write, tmp_path, capsys):
    if os.geteuid() == 0:
        pytest.skip("root writes into read-only folders (the /proc case above covers it)")
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o555)
    try:
        refused(["run", str(write(STOP)), "--out", str(locked / "out")], capsys, "cannot write in")
    finally:
        locked.chmod(0o755)


@pytest.mark.parametrize(
    ("record", "expected"),
    [
        (
            {"metrics": "fast"},
            "results[0].metrics: expected a table of numbers (or null), got 'fast'",
        ),
        ({"metrics": {"progress_m": "far"}}, "results[0].metrics: expected a table of numbers"),
        ({"expectations_met": "yes"}, "results[0].expectations_met: expected true or false"),
        ({"events": [{"time_s": "late"}]}, "results[0].events: expected a list of tables"),
        ({"name": 3}, "results[0].name: expected a string, got 3"),
    ],
)
def test_baselines_with_wrong_types(write, tmp_path, capsys, record, expected):
    baseline = _results(tmp_path, record)
    argv = run_args(write(STOP), tmp_path, "--baseline", str(baseline))
    refused(argv, capsys, expected, out=tmp_path / "out")
    (tmp_path / "good").mkdir()
    good = _results(tmp_path / "good", {})
    refused(["diff", str(baseline), str(good)], capsys, expected)
    refused(["diff", str(good), str(baseline)], capsys, expected)


def test_a_binary_baseline(write, tmp_path, capsys):
    binary = tmp_path / "b.json"
    binary.write_bytes(os.urandom(512) + b"\xff")
    refused(run_args(write(STOP), tmp_path, "--baseline", str(binary)), capsys, "not valid JSON")
    refused(["diff", str(binary), str(binary)], capsys, "b.json: not valid JSON")
    refused(["report", str(binary)], capsys, "b.json: not valid JSON")


def test_render_validates_as_run_does(write, tmp_path, capsys):
    out = tmp_path / "pics"
    base = ["render", "--out", str(out), "--only", "follow"]
    cases = [
        (STOP.replace('"main1"]', '"nope"]'), [], "ego: unknown edge 'nope'"),
        (
            STOP.replace("two_way_stop_straight.net.xml", "missing.net.xml"),
            [],
            "net: file not found",
        ),
        (STOP, ["--agent", "nobody"], "--agent nobody: unknown agent 'nobody'"),
        (STOP, ["--px", "0"], "argument --px: expected an integer in [32, 4096], got 0"),
        (STOP, ["--tick", "-5"], "argument --tick: expected an integer in [0, 1000000], got -5"),
        (STOP, ["--tick", "500"], "--tick 500: follow has ticks 0..25"),
        (STOP.replace("pos_m = 80.0", "pos_m = 80.0\nlane = 2"), [], "actor[0].lane: edge 'main0'"),
    ]
    for text, extra, expected in cases:
        refused([*base[:1], str(write(text)), *base[1:], *extra], capsys, expected, out=out)


def test_the_variation_count_is_checked_before_expansion(write, tmp_path, capsys):
    values = ", ".join(str(float(i)) for i in range(100))
    vary = "\n".join(f'"{k}" = [{values}]' for k in ("ego.depart_pos_m", "seed", "stuck_after_s"))
    path = write(
        STOP.replace("[[scenario.actor]]", f"[scenario.vary]\n{vary}\n\n[[scenario.actor]]")
    )
    expected = "1000000 variations (the product of each [scenario.vary]'s list lengths"
    err = refused(run_args(path, tmp_path, "--only", "nothing"), capsys, expected)
    assert f"at most {MAX_VARIATIONS} per file" in err


def test_only_is_applied_before_expansion(write):
    values = ", ".join(str(float(i)) for i in range(1, 100))
    path = write(
        STOP.replace(
            "[[scenario.actor]]",
            f'[scenario.vary]\n"ego.depart_pos_m" = [{values}]\n\n[[scenario.actor]]',
        )
    )
    assert len(load_scenarios(path)) == 99
    (only,) = load_scenarios(path, only=["follow__depart_pos_m-42.0"])
    assert only.scenario.ego.depart_pos_m == 42.0
    assert load_scenarios(path, only=["nothing"]) == []


def test_every_number_field_has_documented_bounds():
    """Each number field of the scenario tables has a Limit, and the README lists it."""
    import dataclasses
    import typing

    from cosim.scenario import config as sc
    from cosim.scenario.tomlschema import limits_of

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    tables = [
        sc.ScenarioConfig,
        sc.EgoConfig,
        sc.RandomTrafficConfig,
        sc.ActorConfig,
        sc.DilemmaConfig,
        sc.LightsConfig,
        sc.PerceptionConfig,
    ]
    for cls in tables:
        hints = typing.get_type_hints(cls)
        for f in dataclasses.fields(cls):
            kinds = set(typing.get_args(hints[f.name]) or (hints[f.name],))
            if kinds & {int, float} and bool not in kinds:
                limit = limits_of(cls).get(f.name)
                assert limit is not None, f"{cls.__name__}.{f.name} has no Limit"
                assert f"`{f.name}` | {limit.describe()}" in readme, f"README lacks {f.name}"


def test_the_metric_names_are_the_ones_evaluate_returns(tmp_path):
    from conftest import run_one

    from cosim.metrics import evaluate
    from cosim.metrics.names import METRIC_NAMES, metric_range

    text = STOP.replace("traffic = ", "# ").replace("perception = ", "# ")
    episode = run_one(text, "idm", tmp_path)
    metrics = evaluate(episode.log).metrics
    assert sorted(metrics) == sorted(METRIC_NAMES)
    for name, value in metrics.items():  # an expect bound outside these is refused
        lo, hi = metric_range(name)
        assert value is None or lo <= value <= hi, (name, value)


def test_config_error_is_what_load_scenarios_raises(write):
    with pytest.raises(ConfigError, match="scenario file not found"):
        load_scenarios(write(STOP).with_name("missing.toml"))


def test_the_learning_commands_check_their_inputs_first(tmp_path, capsys):
    pytest.importorskip("torch")
    data = tmp_path / "data"
    data.mkdir()
    out = tmp_path / "run"
    train = ["train", "--data", str(data), "--out", str(out)]
    refused(
        ["train", "--data", str(tmp_path / "nope"), "--out", str(out)],
        capsys,
        "no such folder",
        out,
    )
    refused([*train, "--preset", "m9"], capsys, "--preset m9: expected one of m0, m1", out)
    refused([*train, "--lr", "nan"], capsys, "argument --lr: expected a finite number", out)
    refused(
        [*train, "--batch", "0"], capsys, "argument --batch: expected an integer in [1, 4096]", out
    )
    corrupt = _weights(tmp_path, b"not a torch file" * 10)
    refused([*train, "--init", str(corrupt)], capsys, "not a readable torch weights file", out)
    evaluate = ["eval-open-loop", "--data", str(data), "--out", str(out), "--weights", str(corrupt)]
    refused(evaluate, capsys, "w.pt: not a readable torch weights file", out)


@pytest.mark.parametrize(
    ("argv", "expected"),
    [
        (["--episodes", "-1"], "--episodes"),
        (["--duration-s", "nan"], "--duration-s"),
        (["--seed", "-1"], "--seed"),
        (["--workers", "0"], "--workers"),
        (["--nets", "nowhere"], "--nets nowhere: unknown network"),
        (["--nets", ""], "--nets: expected a comma list of network names, got none"),
        (["--nets", "curves,,town_a"], "--nets curves,,town_a: an empty name in the list"),
        (["--amber-share", "1.5"], "--amber-share"),
        (["--holdout-nets", "nowhere"], "--holdout-nets nowhere: unknown network"),
        (
            ["--nets", "curves", "--holdout-nets", "town_a"],
            "--holdout-nets town_a: not among the networks made (--nets curves)",
        ),
        (["--learner", "nowhere.pt"], "--learner nowhere.pt: "),
        (
            ["--learner", str(WEIGHTS), "--expert", "sumo"],
            "--learner: the expert that takes over must be idm",
        ),
        (["--handover-s", "5"], "argument --handover-s: expected LOW,HIGH"),
        (["--handover-s", "9,3"], "argument --handover-s: expected LOW <= HIGH"),
        (["--intervene-m", "2"], "--intervene-m: needs a learner to take the wheel from"),
        (["--learner", str(WEIGHTS), "--intervene-m", "0"], "argument --intervene-m: expected"),
        (["--intervene-share", "0.5"], "--intervene-share: needs the gap it adds to"),
        (["--lateral-law", "pid"], "argument --lateral-law: invalid choice: 'pid'"),
        (["--lateral-law", "reactive", "--expert", "sumo"], "--lateral-law: SUMO's driver"),
    ],
)
def test_datagen_refuses_bad_arguments_before_running(tmp_path, capsys, argv, expected):
    out = tmp_path / "data"
    refused(["datagen", "--out", str(out), *argv], capsys, expected, out)
