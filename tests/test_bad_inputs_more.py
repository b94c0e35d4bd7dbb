"""More kinds of bad input, each refused before anything runs: exit 2, one message naming the
file, the line or key and what is expected, no traceback, nothing written.

One test per kind found by an adversarial corpus run against the command line: route files
SUMO would stop on mid-run, ids the harness gives its own vehicles, paths the operating system
cannot take, results files the report cannot read, output paths found bad only after the work,
and the learning commands' data folders. Every case fails before SUMO runs a step.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from conftest import net
from test_bad_inputs import LIGHTS, ROUTES, STOP, cli, refused, run_args

from cosim.paths import NETS_DIR

LONG_NAME = "x" * 300  # one path component longer than any file system takes


@pytest.fixture
def write(write_toml):
    return lambda text, name="s.toml": write_toml(text, name)


def _with_routes(tmp_path: Path, body: str, text: str = STOP) -> str:
    """The STOP scenario with its route file replaced by one holding `body`."""
    routes = tmp_path / "r.rou.xml"
    routes.write_text(f"<routes>\n{body}\n</routes>\n")
    return text.replace(str(ROUTES), str(routes))


ROUTE_FILE_CASES = [
    # what SUMO itself refuses when it loads the files (it would end the run as an error)
    (
        '<vehicle id="v" depart="0"><route edges="main0 nope"/></vehicle>',
        "traffic.route_files: SUMO refuses the files: The edge 'nope' within the route for "
        "vehicle 'v' is not known.",
    ),
    (
        '<vehicle id="v" depart="soon"><route edges="main0 main1"/></vehicle>',
        "SUMO refuses the files: Invalid departure time for vehicle 'v';",
    ),
    (
        '<vehicle id="v" depart="0" type="nope"><route edges="main0 main1"/></vehicle>',
        "SUMO refuses the files: The vehicle type 'nope' for vehicle 'v' is not known.",
    ),
    (
        '<vehicle id="v" depart="0"><route edges="main0 main1"/></vehicle>\n'
        '<vehicle id="v" depart="1"><route edges="main0 main1"/></vehicle>',
        "SUMO refuses the files: A vehicle with id 'v' already exists.",
    ),
    ('<vehicle id="v" depart="0"><route edges="main0', "SUMO refuses the files: "),
    # what SUMO would stop on only when the vehicle departs, mid-run
    (
        '<vehicle id="v" depart="30"><route edges="main1 main0"/></vehicle>',
        "r.rou.xml:2: the route of <vehicle> 'v' goes from edge 'main1' to edge 'main0', "
        "which do not connect",
    ),
    # ids the harness gives its own vehicles, routes and types
    (
        '<vehicle id="ego" depart="0"><route edges="main0 main1"/></vehicle>',
        "r.rou.xml:2: <vehicle> id 'ego' is also the ego's: rename one",
    ),
    (
        '<vehicle id="slow_vehicle_0" depart="0"><route edges="main0 main1"/></vehicle>',
        "<vehicle> id 'slow_vehicle_0' is also actor[0]'s: rename one",
    ),
    (
        '<vehicle id="bg4" depart="0"><route edges="main0 main1"/></vehicle>',
        "<vehicle> id 'bg4' is one of the random background traffic's (bg0, bg1, ...)",
    ),
    ('<route id="cosim_ego_route" edges="main1"/>', "<route> id 'cosim_ego_route' is also"),
    (
        '<vType id="slow_vehicle_0_type"/>',
        "<vType> id 'slow_vehicle_0_type' is also actor[0]'s vType",
    ),
]


@pytest.mark.parametrize(
    ("body", "expected"), ROUTE_FILE_CASES, ids=[f"r{i}" for i in range(len(ROUTE_FILE_CASES))]
)
def test_route_file_contents_are_checked_against_the_net(write, tmp_path, capsys, body, expected):
    path = write(_with_routes(tmp_path, body))
    err = refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")
    assert str(path) in err


def test_a_flow_whose_members_take_an_actor_id(write, tmp_path, capsys):
    body = '<flow id="f" begin="0" end="50" period="5"><route edges="main0 main1"/></flow>'
    text = _with_routes(tmp_path, body).replace("speed_mps = 3.0", 'speed_mps = 3.0\nid = "f.3"')
    refused(run_args(write(text), tmp_path), capsys, "<flow> id 'f' is also actor[0]'s")


def test_scripted_actor_ids_never_meet_another_vehicle(write, tmp_path, capsys):
    # a parked car without id is parked_1: the slow car may not take that id itself
    second = '\n[[scenario.actor]]\nkind = "parked"\nedge = "main1"\npos_m = 50.0\n'
    text = STOP.replace("speed_mps = 3.0", 'speed_mps = 3.0\nid = "parked_1"') + second
    refused(run_args(write(text), tmp_path), capsys, "actor[1].id: 'parked_1' is also actor[0]")
    # randomTrips names the background cars bg0, bg1, ...
    text = STOP.replace("speed_mps = 3.0", 'speed_mps = 3.0\nid = "bg0"')
    refused(run_args(write(text), tmp_path), capsys, "actor[0].id: 'bg0' is one of the random")


NET = net("two_way_stop_straight")


def test_random_traffic_the_net_cannot_hold(write, tmp_path, capsys):
    # one edge with no junction: randomTrips finds no edge to start a trip on, mid-run
    text = f"""
[[scenario]]
name = "alone"
net = "{net("straight_road")}"
ego = {{ edges = ["road"], depart_pos_m = 10.0 }}
traffic = {{ random = {{ period_s = 2.0 }} }}
"""
    err = refused(run_args(write(text), tmp_path), capsys, "traffic.random: randomTrips.py failed")
    assert "no valid edges for generating source or destination" in err


def test_net_files_sumo_cannot_take(write, tmp_path, capsys):
    comma = tmp_path / "a,b.net.xml"
    comma.write_bytes(Path(NET).read_bytes())
    cases = [
        (
            str(comma),
            "net: " + str(comma) + ": SUMO reads its file options as comma-separated lists",
        ),
        (str(ROUTES), "expected a SUMO network (<net> root element), found <routes>"),
        (str(tmp_path), f"net: {tmp_path} is a folder, expected a file"),
        ("a\\u0000b.net.xml", "a\\x00b.net.xml: a path cannot hold a NUL character"),
        (f"{LONG_NAME}.net.xml", "a file name or path longer than the file system allows"),
        ("a\\nb.net.xml", "net: file not found: "),  # shown on one line: a\nb escaped
    ]
    for name, expected in cases:
        err = refused(run_args(write(STOP.replace(NET, name)), tmp_path), capsys, expected)
        assert err.count("\n") == 1, err


def test_scenario_files_that_are_no_files(tmp_path, capsys):
    loop = tmp_path / "loop.toml"
    loop.symlink_to(loop)
    refused(run_args(loop, tmp_path), capsys, "loop.toml cannot be resolved")
    refused(run_args(Path("/dev/null"), tmp_path), capsys, "/dev/null is not a regular file")
    folder = tmp_path / "d.toml"
    folder.mkdir()
    refused(run_args(folder, tmp_path), capsys, "d.toml is a folder, expected a file")
    refused(["run", "", "--check"], capsys, "expected a file or folder name, got ''")


SCENARIO_CASES = [
    (
        "actor_edge_and_edges",
        STOP,
        ('edge = "main0"', 'edge = "main0"\nedges = ["main0", "main1"]'),
        "actor[0].edges: give either 'edge' or 'edges', not both",
    ),
    (
        "no_outcome_at_all",
        STOP,
        ('outcome = "passes"', "outcome = []"),
        "expect.outcome: expected at least one outcome",
    ),
    (
        "bounds_no_run_meets",
        STOP,
        ("collisions = { max = 0 }", "collisions = { min = 5, max = 1 }"),
        "expect.metrics.collisions: min 5 is above max 1: no run can meet it",
    ),
    (
        "bound_below_every_value",
        STOP,
        ("collisions = { max = 0 }", "collisions = { max = -1 }"),
        "expect.metrics.collisions: max -1 is outside the values collisions takes (>= 0)",
    ),
    (
        "share_bound_above_one",
        STOP,
        ("collisions = { max = 0 }", "route_completion = { min = 1.5 }"),
        "expect.metrics.route_completion: min 1.5 is outside the values route_completion takes "
        "([0, 1])",
    ),
    (
        "ablation_twice",
        STOP,
        ("stuck_after_s = 10.0", 'stuck_after_s = 10.0\nablation = ["vehicles", "vehicles"]'),
        "ablation: each of 'stop_signs' and 'vehicles' at most once",
    ),
    (
        "duration_under_a_tick",
        STOP,
        ("duration_s = 5.0", "duration_s = 1e-300"),
        "defaults.duration_s: expected a number in [0.2, 3600] s",
    ),
    (
        "lights_without_signals",
        STOP,
        ("stuck_after_s = 10.0", 'stuck_after_s = 10.0\nlights = { mode = "off" }'),
        "lights: " + NET + " has no traffic lights to stress",
    ),
    (
        "weights_for_idm",
        STOP,
        ('agent = "idm"', f'agent = "idm"\nweights = "{ROUTES}"'),
        "weights: agent 'idm': takes no weights",
    ),
]


@pytest.mark.parametrize(
    ("text", "edit", "expected"),
    [c[1:] for c in SCENARIO_CASES],
    ids=[c[0] for c in SCENARIO_CASES],
)
def test_scenarios_that_would_run_to_no_purpose(write, tmp_path, capsys, text, edit, expected):
    assert edit[0] in text
    path = write(text.replace(*edit, 1))
    err = refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")
    assert str(path) in err


def test_the_base_files_stay_valid(write, tmp_path, capsys):
    for text in (STOP, LIGHTS):
        assert cli(run_args(write(text), tmp_path, "--check"), capsys)[0] == 0


def test_weights_for_a_reference_agent_on_the_command_line(write, tmp_path, capsys):
    argv = run_args(write(STOP), tmp_path, "--agent", f"constant-velocity:{ROUTES}")
    refused(argv, capsys, "agent 'constant-velocity': takes no weights", out=tmp_path / "out")


@pytest.mark.parametrize(
    ("code", "expected"),
    [
        ("import sys\nsys.exit(3)\n", "importing {py} failed: SystemExit: 3"),
        (
            "import sys\nclass Agent:\n    def __init__(self):\n        sys.exit('no')\n",
            "{py}:Agent failed: SystemExit: no",
        ),
    ],
)
def test_a_user_policy_that_exits(write, tmp_path, capsys, code, expected):
    py = tmp_path / "pol.py"
    py.write_text(code)
    path = write(STOP.replace('agent = "idm"', 'agent = "pol.py:Agent"'))
    refused(run_args(path, tmp_path), capsys, expected.format(py=py), out=tmp_path / "out")


RECORD = {"name": "a", "agent": "idm", "outcome": "passes", "expectations_met": True}


def _results_text(**record) -> str:
    return json.dumps({"schema": "cosim.results/1", "results": [{**RECORD, **record}]})


RESULTS_CASES = [
    ("[" * 100_000 + "]" * 100_000, "not a cosim results file (nested too deeply)"),
    (_results_text(metrics={"collisions": 0}).replace("0}", "9" * 5000 + "}"), "not valid JSON"),
    (
        _results_text(metrics={"collisions": 0}).replace("0}", "9" * 400 + "}"),
        "results[0].metrics: expected a table of numbers (or null)",
    ),
    (_results_text(metrics={"progress_m": float("nan")}), "NaN is not a number a results file"),
    (_results_text(metrics={"min_ttc_s": float("inf")}), "Infinity is not a number"),
    (_results_text(name="../../elsewhere"), "results[0].name: ../../elsewhere: expected letters"),
    (_results_text(name="a\x00b"), "results[0].name: a\\x00b: expected letters"),
    (_results_text(name="n" * 5000), "results[0].name: nnn"),
]


@pytest.mark.parametrize(
    ("text", "expected"), RESULTS_CASES, ids=[f"res{i}" for i in range(len(RESULTS_CASES))]
)
def test_results_files_the_report_cannot_read(write, tmp_path, capsys, text, expected):
    folder = tmp_path / "run"
    folder.mkdir()
    results = folder / "results.json"
    results.write_text(text)
    for command in (["report", str(folder)], ["ablation", str(folder)]):
        refused(command, capsys, expected)
    assert sorted(p.name for p in folder.iterdir()) == ["results.json"]
    good = tmp_path / "good.json"
    good.write_text(_results_text())
    refused(["diff", str(results), str(good)], capsys, expected)
    refused(run_args(write(STOP), tmp_path, "--baseline", str(results)), capsys, expected)


def test_output_paths_the_file_system_cannot_take(write, tmp_path, capsys):
    path = write(STOP)
    refused(run_args(path, tmp_path)[:2] + ["--out", str(tmp_path / LONG_NAME)], capsys, "--out")
    argv = run_args(path, tmp_path, "--junit", str(tmp_path / f"{LONG_NAME}.xml"))
    refused(argv, capsys, "longer than the file system allows", out=tmp_path / "out")
    refused(["run", str(path), "--out", "", "--check"], capsys, "argument --out: expected a file")
    argv = run_args(path, tmp_path, "--ray", "notanaddress")
    refused(argv, capsys, "--ray notanaddress: expected HOST:PORT", out=tmp_path / "out")


SIGNALS = str(NETS_DIR / "signalized_intersection.net.xml")


def test_generate_checks_its_output_and_names_before_searching(tmp_path, capsys):
    base = ["generate", SIGNALS, "--count", "1", "--no-expert-check"]
    (tmp_path / "dir.toml").mkdir()
    (tmp_path / "a_file").write_text("x")
    cases = [
        (["--out", str(tmp_path / "dir.toml")], "dir.toml is a folder, expected a file name"),
        (["--out", str(tmp_path / "a_file" / "g.toml")], "a_file is a file, not a folder"),
        (["--out", str(tmp_path / f"{LONG_NAME}.toml")], "longer than the file system allows"),
        (["--out", "/proc/cosim/g.toml"], "cannot write in /proc"),
        (["--out", str(tmp_path / "g.toml"), "--prefix", "p" * 190], "at most 200"),
    ]
    for extra, expected in cases:
        refused([*base, *extra], capsys, expected)
    # the numbers: a file holds at most 10000 variations, lengths and the period are finite
    out = ["--out", str(tmp_path / "g.toml")]
    refused(["generate", SIGNALS, "--count", "100000", *out], capsys, "--count: expected")
    for option in ("--min-length-m", "--max-length-m", "--traffic-period-s"):
        argv = ["generate", SIGNALS, "--count", "1", option, "nan", *out]
        refused(argv, capsys, f"argument {option}: expected a finite number")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file", "dir.toml"]


OSM = '<?xml version="1.0"?>\n<osm version="0.6">\n</osm>\n'


def test_net_import_checks_its_output_first_and_leaves_nothing(tmp_path, capsys):
    osm = tmp_path / "e.osm"
    osm.write_text(OSM)
    (tmp_path / "a_file").write_text("x")
    (tmp_path / "d.net.xml").mkdir()
    base = ["net", "from-osm", str(osm), "--out"]
    refused([*base, str(tmp_path / "d.net.xml")], capsys, "d.net.xml is a folder")
    refused([*base, str(tmp_path / "a_file" / "n.net.xml")], capsys, "a_file is a file")
    refused([*base, str(tmp_path / f"{LONG_NAME}.net.xml")], capsys, "longer than the file")
    # netconvert fails on a map without roads: the folders named for the net are not made
    refused([*base, str(tmp_path / "new" / "sub" / "n.net.xml")], capsys, "netconvert could not")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file", "d.net.xml", "e.osm"]


def _index_line(episode: str, split: str, **extra) -> str:
    entry = {"episode": episode, "file": f"episodes/{episode}.npz", "split": split, "ticks": 100}
    return json.dumps({**entry, "faults": {}, **extra}) + "\n"


def test_learning_commands_check_the_data_folder(tmp_path, capsys):
    pytest.importorskip("torch")
    data = tmp_path / "data"
    data.mkdir()
    out = tmp_path / "run"
    train = ["train", "--data", str(data), "--out", str(out), "--steps", "1"]
    refused(train, capsys, "not a `cosim datagen` folder (file not found: ", out)
    index = data / "index.jsonl"
    index.write_text("{garbage\n")
    refused(train, capsys, "index.jsonl:1: not a JSON line", out)
    index.write_text('{"episode": 3}\n')
    refused(train, capsys, "index.jsonl:1: episode: expected a string, got 3", out)
    index.write_text(_index_line("e1", "train"))
    refused(train, capsys, "index.jsonl:1: episode 'e1': file not found: ", out)
    (data / "episodes").mkdir()
    (data / "episodes" / "e1.npz").write_bytes(b"")
    index.write_text(_index_line("e1", "val"))
    refused(train, capsys, "no usable 'train' episodes in index.jsonl (splits there: val)", out)
    emphasis = [*train, "--interaction-emphasis", "nan"]
    refused(emphasis, capsys, "--interaction-emphasis nan: expected a finite number", out)
    weights = Path(__file__).resolve().parents[1] / "agent" / "weights" / "default.pt"
    evaluate = ["eval-open-loop", "--data", str(data), "--out", str(out), "--weights", str(weights)]
    refused([*evaluate, "--split", "test"], capsys, "no usable 'test' episodes", out)


def test_datagen_checks_its_folder_before_any_episode(tmp_path, capsys):
    (tmp_path / "a_file").write_text("x")
    argv = ["datagen", "--episodes", "1", "--out"]
    refused([*argv, str(tmp_path / "a_file" / "data")], capsys, "a_file is a file, not a folder")
    refused([*argv, "/proc/cosim/data"], capsys, "--out /proc/cosim/data: cannot write in /proc")
    resumed = tmp_path / "data"
    resumed.mkdir()
    (resumed / "index.jsonl").write_text("{garbage\n")
    refused([*argv, str(resumed)], capsys, "index.jsonl:1: not a JSON line")
    assert os.listdir(resumed) == ["index.jsonl"]
