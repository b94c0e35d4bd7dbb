"""A third corpus of bad inputs, found by probing every command with damaged files and odd
values: each class is refused before any work with exit 2, one message naming the file and the
key or line (for the command line, the option) and what is expected, no traceback, nothing
written.

The classes: an empty weights path taken as "none", and empty net, route-file and replay paths
taken as the scenario file's folder; a scenario's `agent = "NAME:"` (refused on the command
line, run with the default weights from a file); route-file departures SUMO checks only
when the vehicle departs (mid-run); results records whose agent names no folder; data folders
whose episode files do not load; outputs whose place holds something of the other kind (a
folder where a file goes, a file where a folder goes); `cosim generate` and `cosim net from-osm`
writing what `cosim run` refuses; a Ray port out of range; a weights sidecar's raster settings
out of kind or range; net lanes SUMO loads but the harness cannot draw or drive; replayed
actors of no real size and a lights log of another kind; a user policy's options_type that
the schema cannot read. Two kinds of damage are not refused but survived, as the project does
for them: a run's damaged trace leaves the report without that picture (noted on the page),
and `--resume` runs a damaged record again instead of reusing it.
"""

from __future__ import annotations

import io
import json
import os
import re
import shutil
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from conftest import net
from test_bad_inputs import LIGHTS, STOP, WEIGHTS, cli, refused, run_args

from cosim.results.regression import load_checked
from cosim.world.episode_io import EPISODE_ARRAYS

NET = Path(net("two_way_stop_straight"))  # main0 -> main1: one lane each, 11.11 m/s


@pytest.fixture
def write(write_toml):
    return lambda text, name="s.toml": write_toml(text, name)


def _listing(folder: Path) -> list[str]:
    """Every path under `folder`, relative: what a refused command must leave as it was."""
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


# ---- an empty weights path is no weights path --------------------------------------------


@pytest.mark.parametrize("weights", ['""', '"   "'])
def test_an_empty_weights_path_is_refused(write, tmp_path, capsys, weights):
    path = write(STOP.replace('agent = "idm"', f'agent = "chauffeurnet"\nweights = {weights}'))
    err = refused(
        run_args(path, tmp_path, "--check"),
        capsys,
        "weights: expected the path of a weights file (or leave weights out)",
        out=tmp_path / "out",
    )
    assert f"{path}:" in err


@pytest.mark.parametrize("agent", ["chauffeurnet:", "chauffeurnet: ", "idm,chauffeurnet:"])
def test_an_agent_with_nothing_after_its_colon_is_refused(write, tmp_path, capsys, agent):
    argv = run_args(write(STOP), tmp_path, "--agent", agent)
    refused(argv, capsys, f"--agent {agent}: 'chauffeurnet:' names no weights file after ':'")
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("agent", ["chauffeurnet:", "idm: "])
def test_a_scenario_agent_with_nothing_after_its_colon_is_refused(write, tmp_path, capsys, agent):
    """As on the command line: the file's `agent = "NAME:"` once ran NAME's default weights."""
    path = write(STOP.replace('agent = "idm"', f'agent = "{agent}"'))
    err = refused(run_args(path, tmp_path, "--check"), capsys, "names no weights file after ':'")
    assert f"{path}:" in err and "agent:" in err


# An empty path resolves to the scenario file's own folder: each is refused as empty.
EMPTY_PATH_CASES = [
    (r'net = "[^"]*"', 'net = ""', "net: expected the path of a SUMO network (.net.xml)"),
    (r"traffic = \{.*\}", 'traffic = { route_files = [""] }', "route_files: expected paths"),
    (r"traffic = \{.*\}", 'traffic = { replay = "" }', "replay: expected the path of an FCD"),
]


@pytest.mark.parametrize(
    ("line", "empty", "expected"), EMPTY_PATH_CASES, ids=["net", "routes", "replay"]
)
def test_an_empty_path_is_refused_as_empty(write, tmp_path, capsys, line, empty, expected):
    path = write(re.sub(line, empty, STOP, count=1))
    err = refused(run_args(path, tmp_path, "--check"), capsys, expected)
    assert f"{path}:" in err and "is a folder" not in err


# ---- route-file departures SUMO checks only when the vehicle departs --------------------

ROUTE = '<route edges="main0 main1"/>'
DEPARTURE_CASES = [
    (
        "speed_above_default_type",
        f'<vehicle id="v" depart="30" departSpeed="999">{ROUTE}</vehicle>',
        ":2: <vehicle> 'v': departSpeed 999 m/s is above the maxSpeed of its vType "
        "'DEFAULT_VEHTYPE' (55.56 m/s)",
    ),
    (
        "speed_above_own_type",
        '<vType id="slow" maxSpeed="5"/>\n'
        f'<vehicle id="v" depart="3" type="slow" departSpeed="8">{ROUTE}</vehicle>',
        ":3: <vehicle> 'v': departSpeed 8 m/s is above the maxSpeed of its vType 'slow'",
    ),
    (
        "speed_above_a_vclass_default",
        '<vType id="bus" vClass="bus"/>\n'
        f'<vehicle id="v" depart="3" type="bus" departSpeed="30">{ROUTE}</vehicle>',
        ":3: <vehicle> 'v': departSpeed 30 m/s is above the maxSpeed of its vType 'bus' "
        "(27.78 m/s)",
    ),
    (
        "flow_lane_beyond_edge",
        '<flow id="f" begin="5" end="20" period="5" departLane="2" from="main0" to="main1"/>',
        ":2: <flow> 'f': departLane 2: edge 'main0' has lanes 0..0",
    ),
    (
        "named_route_lane_beyond_edge",
        '<route id="r" edges="main0 main1"/>\n'
        '<vehicle id="v" depart="3" departLane="1" route="r"/>',
        ":3: <vehicle> 'v': departLane 1: edge 'main0' has lanes 0..0",
    ),
    (
        "trip_lane_beyond_edge",
        '<trip id="t" depart="9" from="main0" to="main1" departLane="4"/>',
        ":2: <trip> 't': departLane 4: edge 'main0' has lanes 0..0",
    ),
]


def _routes(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "r.rou.xml"
    path.write_text(f"<routes>\n{body}\n</routes>\n")
    return path


def _scenario_with_routes(routes: Path, net_path: Path = NET, ego: str = "") -> str:
    ego = ego or 'ego = { edges = ["main0", "main1"], depart_pos_m = 10.0 }'
    return (
        f'[[scenario]]\nname = "r"\nnet = "{net_path}"\nduration_s = 5.0\n{ego}\n'
        f'traffic = {{ route_files = ["{routes}"] }}\n'
    )


@pytest.mark.parametrize(
    ("body", "expected"),
    [c[1:] for c in DEPARTURE_CASES],
    ids=[c[0] for c in DEPARTURE_CASES],
)
def test_departures_sumo_would_stop_on_mid_run(write, tmp_path, capsys, body, expected):
    routes = _routes(tmp_path, body)
    path = write(_scenario_with_routes(routes))
    err = refused(run_args(path, tmp_path), capsys, f"{routes}{expected}", out=tmp_path / "out")
    assert f"{path}: scenario 'r': traffic.route_files: " in err
    assert "SUMO would stop the run when it departs" in err


def test_a_departure_on_a_sidewalk_lane(write, tmp_path, capsys):
    signals = Path(net("signalized_intersection"))  # w_in's lane 0 is a sidewalk
    body = '<vehicle id="v" depart="3" departLane="0"><route edges="w_in e_out"/></vehicle>'
    ego = 'ego = { from_edge = "w_in", to_edge = "e_out" }'
    path = write(_scenario_with_routes(_routes(tmp_path, body), signals, ego))
    expected = "<vehicle> 'v': departLane 0 of edge 'w_in' is not for cars (a sidewalk?)"
    refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")


@pytest.mark.parametrize(
    "body",
    [
        f'<vehicle id="v" depart="3" departSpeed="max" departLane="best">{ROUTE}</vehicle>',
        f'<vehicle id="v" depart="4" departSpeed="10" departLane="0">{ROUTE}</vehicle>',
        '<vType id="b" vClass="bicycle"/>\n'
        f'<vehicle id="v" type="b" depart="3" departSpeed="13.8">{ROUTE}</vehicle>',
    ],
    ids=["keywords", "lane_and_speed_in_range", "within_a_vclass_default"],
)
def test_departures_sumo_takes_stay_valid(write, tmp_path, capsys, body):
    path = write(_scenario_with_routes(_routes(tmp_path, body)))
    code, err = cli(run_args(path, tmp_path, "--check"), capsys)
    assert code == 0, err


def test_the_vclass_max_speeds_are_sumos_own(tmp_path):
    """The departSpeed check's table of each vClass's default maxSpeed, against what the pinned
    SUMO gives a vType of that class (read back from libsumo, in a process of its own)."""
    import subprocess
    import sys

    from cosim.scenario.traffic_checks import VCLASS_MAX_SPEED_MPS

    vtypes = "".join(f'<vType id="{c}" vClass="{c}"/>' for c in VCLASS_MAX_SPEED_MPS)
    routes = _routes(tmp_path, vtypes)
    script = (
        "import json, sys, libsumo\n"
        "libsumo.start(['sumo', '-n', sys.argv[1], '-r', sys.argv[2], '--no-step-log'])\n"
        "ids = [t for t in libsumo.vehicletype.getIDList() if not t.startswith('DEFAULT_')]\n"
        "print(json.dumps({t: libsumo.vehicletype.getMaxSpeed(t) for t in ids}))\n"
        "libsumo.close()\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", script, str(NET), str(routes)],
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    sumo = json.loads(done.stdout.strip().splitlines()[-1])
    assert sumo.keys() == VCLASS_MAX_SPEED_MPS.keys()
    for vclass, speed in VCLASS_MAX_SPEED_MPS.items():
        assert sumo[vclass] == pytest.approx(speed, abs=1e-9), vclass


# ---- results records whose agent names no folder ----------------------------------------


def _results_file(tmp_path: Path, **record) -> Path:
    base = {"name": "a", "agent": "idm", "outcome": "passes", "expectations_met": True}
    folder = tmp_path / "run"
    folder.mkdir(exist_ok=True)
    path = folder / "results.json"
    path.write_text(json.dumps({"schema": "cosim.results/1", "results": [{**base, **record}]}))
    return path


@pytest.mark.parametrize("agent", ["..", ".", "", "a" * 300])
@pytest.mark.parametrize("command", ["report", "ablation", "diff"])
def test_a_record_whose_agent_names_no_folder(tmp_path, capsys, agent, command):
    path = _results_file(tmp_path, agent=agent)
    argv = [command, str(path.parent)] if command != "diff" else [command, str(path), str(path)]
    refused(argv, capsys, f"{path}: results[0].agent: ")
    assert _listing(path.parent) == ["results.json"]


# ---- data folders whose episode files do not load ---------------------------------------


def _episode_npz(**arrays) -> bytes:
    buf = io.BytesIO()
    np.savez(buf, **arrays)
    return buf.getvalue()


def _meta(**changes) -> np.ndarray:
    meta = {
        "format": "cosim.episode/1",
        "scenario": "s",
        "net": str(NET),
        "route_edges": ["main0", "main1"],
        "tick_s": 0.2,
        "ego_length_m": 4.5,
        "ego_width_m": 1.8,
        "tls_ids": [],
        "tls_lengths": [],
    }
    return np.array(json.dumps({**meta, **changes}))


def episode_arrays(
    ego: np.ndarray, kind: int, actor_xy_m: tuple[float, float], **changes: np.ndarray
) -> dict[str, np.ndarray]:
    """An episode file's arrays: the ego's rows as given, one standing actor of this kind at
    this place in every tick, no lights; `changes` replace any of them (`meta` included)."""
    ticks = len(ego)
    arrays = {
        "meta": _meta(),
        "ego": ego,
        "actor_offsets": np.arange(ticks + 1, dtype=np.int64),
        "actor_ids": np.zeros(ticks, dtype=np.int32),
        "actor_names": np.array(["car"]),
        "actor_kind": np.full(ticks, kind, dtype=np.int8),
        "actor_xy": np.tile(np.array([actor_xy_m], dtype=np.float32), (ticks, 1)),
        "actor_heading": np.zeros(ticks, dtype=np.float32),
        "actor_speed": np.zeros(ticks, dtype=np.float32),
        "actor_length": np.full(ticks, 4.5, dtype=np.float32),
        "actor_width": np.full(ticks, 1.8, dtype=np.float32),
        "actor_parked": np.zeros(ticks, dtype=bool),
        "lights": np.zeros((ticks, 0), dtype=np.uint8),
    }
    arrays.update(changes)
    return arrays


_ARRAYS = {name: np.zeros(3) for name in EPISODE_ARRAYS}
EPISODE_CASES = [
    ("empty", b"", "not a cosim episode file (no cosim.episode/1 arrays)"),
    ("garbage", b"garbage" * 10, "not a cosim episode file (no cosim.episode/1 arrays)"),
    ("cut_short", _episode_npz(meta=_meta(), **_ARRAYS)[:300], "not a cosim episode file"),
    ("other_npz", _episode_npz(x=np.zeros(3)), "not a cosim episode file (format None"),
    (
        "other_format",
        _episode_npz(meta=_meta(format="x/1"), **_ARRAYS),
        "not a cosim episode file (format 'x/1'",
    ),
    (
        "no_ego",
        _episode_npz(meta=_meta(), lights=np.zeros(3)),
        "not a cosim episode file (no ego, actor_offsets",
    ),
    (
        "meta_edges",
        _episode_npz(meta=_meta(route_edges="main0"), **_ARRAYS),
        "meta route_edges: expected a list of edge ids",
    ),
    (
        "net_elsewhere",
        _episode_npz(meta=_meta(net="/nowhere/n.net.xml"), **_ARRAYS),
        "its network '/nowhere/n.net.xml' is not a file here",
    ),
]


@pytest.mark.parametrize(
    ("content", "expected"), [c[1:] for c in EPISODE_CASES], ids=[c[0] for c in EPISODE_CASES]
)
@pytest.mark.parametrize("command", ["train", "eval-open-loop"])
def test_episode_files_that_do_not_load(tmp_path, capsys, content, expected, command):
    pytest.importorskip("torch")
    data = tmp_path / "data"
    (data / "episodes").mkdir(parents=True)
    split = "train" if command == "train" else "val"
    entry = {"episode": "e1", "file": "episodes/e1.npz", "split": split, "ticks": 100}
    (data / "index.jsonl").write_text(json.dumps({**entry, "faults": {}}) + "\n")
    episode = data / "episodes" / "e1.npz"
    episode.write_bytes(content)
    out = tmp_path / "out"
    argv = [command, "--data", str(data), "--out", str(out)]
    argv += ["--steps", "1"] if command == "train" else ["--weights", str(WEIGHTS)]
    refused(argv, capsys, f"--data {data}: episode 'e1': {episode}: {expected}", out=out)


# ---- outputs whose place holds something of the other kind ------------------------------


def _taken(where: Path, as_folder: bool) -> None:
    where.parent.mkdir(parents=True, exist_ok=True)
    where.mkdir() if as_folder else where.write_text("not yours")


A_FOLDER = "is a folder where a file is written"
A_FILE = "is a file where a folder of outputs is made"
RUN_TAKEN = [
    ("results.json", True, A_FOLDER),
    ("records", False, A_FILE),
    ("records/idm/follow.json", True, A_FOLDER),
    ("runs", False, A_FILE),
    ("runs/idm/follow", False, A_FILE),
    ("report.html", True, A_FOLDER),
    ("pictures/idm", False, A_FILE),
]


@pytest.mark.parametrize(
    ("taken", "as_folder", "expected"), RUN_TAKEN, ids=[c[0] for c in RUN_TAKEN]
)
def test_run_outputs_taken_by_the_other_kind(write, tmp_path, capsys, taken, as_folder, expected):
    path = write(STOP)
    out = tmp_path / "out"
    _taken(out / taken, as_folder)
    before = _listing(out)
    argv = ["run", str(path), "--out", str(out), "--workers", "0"]  # with its report
    refused(argv, capsys, f"--out {out}: {out}/{taken} {expected}: move it away")
    assert _listing(out) == before


def _run_folder(tmp_path: Path) -> Path:
    path = _results_file(tmp_path, name="follow", agent="idm", family="nudge_parked_car")
    return path.parent


REPORT_TAKEN = [
    ("report", "report.html", True, A_FOLDER),
    ("report", "pictures", False, A_FILE),
    ("report", "pictures/idm/follow.png", True, A_FOLDER),
    ("ablation", "ablation.png", True, A_FOLDER),
    ("ablation", "ablation.html", True, A_FOLDER),
]


@pytest.mark.parametrize(
    ("command", "taken", "as_folder", "expected"),
    REPORT_TAKEN,
    ids=[f"{c[0]}-{c[1]}" for c in REPORT_TAKEN],
)
def test_report_outputs_taken_by_the_other_kind(
    tmp_path, capsys, command, taken, as_folder, expected
):
    folder = _run_folder(tmp_path)
    _taken(folder / taken, as_folder)
    before = _listing(folder)
    refused([command, str(folder)], capsys, f"folder {folder}: {folder}/{taken} {expected}")
    assert _listing(folder) == before


def test_render_outputs_taken_by_the_other_kind(write, tmp_path, capsys):
    path = write(STOP)
    out = tmp_path / "frames"
    _taken(out / "follow_tick0002.npy", as_folder=True)
    argv = ["render", str(path), "--only", "follow", "--tick", "2", "--out", str(out)]
    refused(argv, capsys, f"{out}/follow_tick0002.npy is a folder where a file is written")
    assert _listing(out) == ["follow_tick0002.npy"]


@pytest.mark.parametrize("taken", ["open_loop.png", "open_loop.json"])
def test_open_loop_outputs_taken_by_the_other_kind(tmp_path, capsys, taken):
    pytest.importorskip("torch")
    data, out = tmp_path / "data", tmp_path / "out"
    data.mkdir()
    _taken(out / taken, as_folder=True)
    argv = ["eval-open-loop", "--data", str(data), "--out", str(out), "--weights", str(WEIGHTS)]
    refused(argv, capsys, f"--out {out}: {out}/{taken} is a folder where a file is written")
    assert _listing(out) == [taken]


def test_average_weights_sidecar_taken_by_a_folder(tmp_path, capsys):
    pytest.importorskip("torch")
    _taken(tmp_path / "avg.json", as_folder=True)
    out = tmp_path / "avg.pt"
    argv = ["average-weights", str(WEIGHTS), str(WEIGHTS), "--out", str(out)]
    refused(argv, capsys, f"{tmp_path}/avg.json is a folder where a file is written")
    assert not out.exists()


# ---- writers of files `cosim run` would refuse --------------------------------------------


def test_generate_refuses_a_net_run_would_refuse(tmp_path, capsys):
    comma = tmp_path / "a,b.net.xml"
    shutil.copy(net("signalized_intersection"), comma)
    out = tmp_path / "suite.toml"
    argv = ["generate", str(comma), "--count", "1", "--out", str(out), "--no-expert-check"]
    refused(argv, capsys, f"{comma}: SUMO reads its file options as comma-separated lists", out)


def test_generate_refuses_a_net_name_a_scenario_file_cannot_hold(tmp_path, capsys):
    name = os.fsdecode(b"bad\xff.net.xml")
    try:
        shutil.copy(net("signalized_intersection"), tmp_path / name)
    except (OSError, UnicodeError):
        pytest.skip("the file system takes no such name")
    out = tmp_path / "suite.toml"
    argv = ["generate", str(tmp_path / name), "--count", "1", "--out", str(out)]
    refused(argv, capsys, "a file name that is not UTF-8 text: a scenario file cannot name it", out)


def test_generate_writes_a_control_character_in_a_net_name_escaped(tmp_path, capsys):
    odd = tmp_path / "new\nline.net.xml"
    shutil.copy(net("signalized_intersection"), odd)
    out = tmp_path / "suite.toml"
    argv = ["generate", str(odd), "--count", "1", "--out", str(out), "--no-expert-check"]
    code, err = cli(argv, capsys)
    assert code == 0, err
    code, err = cli(["run", str(out), "--check", "--out", str(tmp_path / "o")], capsys)
    assert code == 0, err  # the suite names the net as it is, and loads


def test_net_import_refuses_an_output_run_would_refuse(tmp_path, capsys):
    osm = tmp_path / "e.osm"
    osm.write_text('<?xml version="1.0"?>\n<osm version="0.6">\n</osm>\n')
    out = tmp_path / "a,b.net.xml"
    argv = ["net", "from-osm", str(osm), "--out", str(out)]
    refused(argv, capsys, f"--out {out}: SUMO reads its file options as comma-separated", out)


@pytest.mark.parametrize("address", ["localhost:99999", "10.0.0.1:0", "[::1]:70000"])
def test_a_ray_port_out_of_range(write, tmp_path, capsys, address):
    argv = run_args(write(STOP), tmp_path, "--ray", address, "--check")
    refused(argv, capsys, f"--ray {address}: expected HOST:PORT (PORT in 1..65535)")


# ---- a weights sidecar's raster settings ---------------------------------------------------


@pytest.mark.parametrize(
    ("key", "value", "expected"),
    [
        ("width_px", 10**9, "width_px: expected a number in (0, 4096], got 1000000000"),
        ("dt_s", 0, "dt_s: expected a number in (0, 10], got 0"),
        ("m_per_px", "0.4", "m_per_px: expected a number, got '0.4'"),
        ("t_scene_s", float("nan"), "t_scene_s: expected a number in (0, 60], got nan"),
        ("ego_px", [100], "ego_px: expected two numbers (u0, v0)"),
        ("n_waypoints", True, "n_waypoints: expected an integer, got True"),
    ],
)
def test_a_sidecar_raster_out_of_kind_or_range(write, tmp_path, capsys, key, value, expected):
    pytest.importorskip("torch")
    meta = json.loads(WEIGHTS.with_suffix(".json").read_text())
    meta["raster"][key] = value
    pt = tmp_path / "w.pt"
    shutil.copy(WEIGHTS, pt)
    pt.with_suffix(".json").write_text(json.dumps(meta))
    path = write(STOP.replace('agent = "idm"', f'agent = "chauffeurnet"\nweights = "{pt}"'))
    err = refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")
    assert f"{path}: scenario 'follow': weights: {pt.with_suffix('.json')}: bad model" in err


# ---- a weights sidecar's model, loss and policy tables ---------------------------------------


@pytest.mark.parametrize(
    ("table", "key", "value", "expected"),
    [
        ("model", "m_per_px", "zzz", "bad model or raster settings (m_per_px: expected a number"),
        ("model", "input_px", 10**9, "input_px: expected an integer in [8, 4096], got 1000000000"),
        ("model", "agent_width", True, "agent_width: expected an integer in [1, 1024], got True"),
        ("model", "feature_widths", [16, "a", 32, 48], "feature_widths: expected 1..8 integers"),
        ("raster", "m_per_px", 0.2, "raster.m_per_px is 0.2 but the model reads 0.4"),
        ("raster", "ego_px", [100.0, 150.0], "raster.ego_px is (100.0, 150.0) but the model"),
        ("loss", "w_env", "x", "bad loss settings (w_env: expected a number, got 'x')"),
        ("loss", "use_perturbation", 2, "bad loss settings (use_perturbation: expected true or"),
        ("policy", "creep", -1, "bad policy table (agent_options.creep: expected true or false"),
        ("policy", "threads", "2", "bad policy table (agent_options.threads: expected an integer"),
    ],
)
def test_a_sidecar_table_out_of_kind_or_range(write, tmp_path, capsys, table, key, value, expected):
    pytest.importorskip("torch")
    meta = json.loads(WEIGHTS.with_suffix(".json").read_text())
    meta[table][key] = value
    pt = tmp_path / "w.pt"
    shutil.copy(WEIGHTS, pt)
    pt.with_suffix(".json").write_text(json.dumps(meta))
    path = write(STOP.replace('agent = "idm"', f'agent = "chauffeurnet"\nweights = "{pt}"'))
    err = refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")
    assert f"{path}: scenario 'follow': weights: {pt.with_suffix('.json')}: " in err


# ---- damage survived, not refused: traces and resumed records -----------------------------

SHORT = STOP.replace("duration_s = 5.0", "duration_s = 1.0")


@pytest.fixture(scope="module")
def real_run(tmp_path_factory) -> Path:
    """One real run of a second with its trace and record: the damage below is done to copies."""
    from cosim.cli import main

    folder = tmp_path_factory.mktemp("real")
    scenario = folder / "s.toml"
    scenario.write_text(SHORT)
    out = folder / "out"
    argv = ["run", str(scenario), "--out", str(out), "--workers", "0", "--no-report"]
    assert main(argv) in (0, 1)
    return out


TRACE = "runs/idm/follow/trace.npz"


def _trace_arrays(out: Path) -> tuple[dict[str, np.ndarray], dict]:
    with np.load(out / TRACE, allow_pickle=False) as z:
        arrays = {k: z[k] for k in z.files}
    return arrays, json.loads(str(arrays.pop("meta")))


def _save(arrays: dict, meta: dict) -> bytes:
    return _episode_npz(meta=np.array(json.dumps(meta)), **arrays)


def _damaged(kind: str) -> Callable[[Path], bytes]:
    def damage(out: Path) -> bytes:
        arrays, meta = _trace_arrays(out)
        raw = (out / TRACE).read_bytes()
        if kind == "empty":
            return b""
        if kind == "cut_short":
            return raw[: len(raw) // 3]
        if kind == "not_a_zip":
            return b"PK\x03\x04" + b"\0" * 100
        if kind == "no_time":
            arrays.pop("time_s")
        if kind == "no_ego_size":
            meta.pop("ego_length_m")
        if kind == "flat_xy":
            arrays["ego_xy_m"] = arrays["ego_xy_m"].reshape(-1)
        if kind == "nan_time":
            arrays["time_s"] = np.full_like(arrays["time_s"], np.nan)
        if kind == "no_route":
            arrays["route_xy_m"] = arrays["route_xy_m"][:0]
        if kind == "offsets_past_road":
            arrays["road_offsets"] = arrays["road_offsets"] + 1000
        return _save(arrays, meta)

    return damage


TRACE_DAMAGE = [
    "empty",
    "cut_short",
    "not_a_zip",
    "no_time",
    "no_ego_size",
    "flat_xy",
    "nan_time",
    "no_route",
    "offsets_past_road",
]


@pytest.mark.parametrize("kind", TRACE_DAMAGE)
def test_a_damaged_trace_leaves_the_report_without_its_picture(real_run, tmp_path, capsys, kind):
    out = tmp_path / "out"
    shutil.copytree(real_run, out)
    (out / TRACE).write_bytes(_damaged(kind)(real_run))
    code, err = cli(["report", str(out)], capsys)
    assert code == 0, err
    assert "Traceback" not in err
    page = (out / "report.html").read_text()
    assert "not a readable cosim trace" in page
    assert not (out / "pictures" / "idm" / "follow.png").exists()


def test_an_intact_trace_still_draws(real_run, tmp_path, capsys):
    out = tmp_path / "out"
    shutil.copytree(real_run, out)
    code, err = cli(["report", str(out)], capsys)
    assert code == 0, err
    assert (out / "pictures" / "idm" / "follow.png").is_file()


@pytest.mark.parametrize(
    "damage",
    [
        {"metrics": "none"},
        {"expectations_met": "yes"},
        {"name": "../elsewhere"},
        {"name": "another"},
        {"events": [{"time_s": "soon"}]},
    ],
    ids=["metrics", "expectations", "name_path", "name_other", "events"],
)
def test_resume_runs_a_damaged_record_again(real_run, tmp_path, capsys, damage):
    out = tmp_path / "out"
    shutil.copytree(real_run, out)
    record_file = out / "records" / "idm" / "follow.json"
    doc = json.loads(record_file.read_text())
    doc["record"].update(damage)  # its job key still matches: only the contents are bad
    record_file.write_text(json.dumps(doc))
    scenario = real_run.parent / "s.toml"
    argv = ["run", str(scenario), "--out", str(out), "--workers", "0", "--no-report", "--resume"]
    code, err = cli(argv, capsys)
    assert code in (0, 1), err
    assert "Traceback" not in err
    (record,) = load_checked(out / "results.json")["results"]  # raises for a damaged record
    assert record["name"] == "follow"
    assert json.loads(record_file.read_text())["record"] == record  # written afresh


def test_resume_reuses_an_intact_record(real_run, tmp_path, capsys):
    """The control of the test above: an undamaged record is reused, not run again."""
    out = tmp_path / "out"
    shutil.copytree(real_run, out)
    record_file = out / "records" / "idm" / "follow.json"
    before = record_file.read_text()
    scenario = real_run.parent / "s.toml"
    argv = ["run", str(scenario), "--out", str(out), "--workers", "0", "--no-report", "--resume"]
    code, err = cli(argv, capsys)
    assert code in (0, 1), err
    assert record_file.read_text() == before


def test_the_base_files_stay_valid(write, tmp_path, capsys):
    for text in (STOP, LIGHTS):
        code, err = cli(run_args(write(text), tmp_path, "--check"), capsys)
        assert code == 0, err


# ---- nets SUMO loads whose lanes the harness cannot draw or drive -------------------------

LANE_CASES = [
    ("speed_negative", r'(id="main0_0" index="0" speed=")[^"]+', r"\g<1>-5", "speed -5 m/s"),
    ("width_negative", r'(id="main0_0" index="0")', r'\g<1> width="-3"', "width -3 m"),
    (
        "shape_too_long",  # its map, sampled every few centimetres, would fill the memory
        r'(id="main0_0"[^>]*shape=")[^"]+',
        r"\g<1>0,148.4 1e15,148.4",
        "its shape is 1e+15 m long, at most 100000 m",
    ),
]


@pytest.mark.parametrize(
    ("pattern", "replacement", "expected"),
    [c[1:] for c in LANE_CASES],
    ids=[c[0] for c in LANE_CASES],
)
def test_a_net_lane_the_harness_cannot_take(
    write, tmp_path, capsys, pattern, replacement, expected
):
    bad = tmp_path / "bad.net.xml"
    bad.write_text(re.sub(pattern, replacement, NET.read_text(), count=1))
    path = write(STOP.replace(str(NET), str(bad)))
    err = refused(
        run_args(path, tmp_path), capsys, f"lane 'main0_0': {expected}", out=tmp_path / "out"
    )
    assert f"{path}: scenario 'follow': net: {bad} is not a readable SUMO network" in err


def test_a_net_without_edges_is_named_so(write, tmp_path, capsys):
    empty = tmp_path / "empty.net.xml"
    # the <location> kept (sumolib needs it), every edge, junction and connection dropped
    text = re.sub(r"(<location [^>]*/>).*(</net>)", r"\1\2", NET.read_text(), flags=re.S)
    empty.write_text(text)
    path = write(STOP.replace(str(NET), str(empty)))
    refused(run_args(path, tmp_path), capsys, "unknown edge 'main0' in route: the net has no edges")


# ---- replay logs: actor sizes and the lights log ------------------------------------------

FCD = """<fcd-export>
    <timestep time="0.00">
        <vehicle id="v" x="100.0" y="148.4" angle="90.0" type="DEFAULT_VEHTYPE"{size}/>
    </timestep>
    <timestep time="0.20">
        <vehicle id="v" x="101.0" y="148.4" angle="90.0" type="DEFAULT_VEHTYPE"{size}/>
    </timestep>
</fcd-export>
"""


def _replay_scenario(tmp_path: Path, size: str = "", lights: str | None = None) -> str:
    log = tmp_path / "log.fcd.xml"
    log.write_text(FCD.format(size=size))
    if lights is not None:
        (tmp_path / "log.tls.xml").write_text(lights)
    return (
        f'[[scenario]]\nname = "rp"\nnet = "{NET}"\nduration_s = 1.0\n'
        'ego = { edges = ["main0", "main1"], depart_pos_m = 10.0 }\n'
        f'traffic = {{ replay = "{log}" }}\n'
    )


@pytest.mark.parametrize(
    ("size", "expected"),
    [
        (' length="-4" width="2"', "vehicle 'v': length -4 m, expected a length in (0, 1000] m"),
        (' length="1e9" width="2"', "vehicle 'v': length 1e+09 m"),
        (' length="4" width="0"', "vehicle 'v': width 0 m, expected a width in (0, 100] m"),
        (' length="nan" width="2"', "length='nan' is not a finite number"),
    ],
    ids=["negative", "huge", "no_width", "nan"],
)
def test_a_replayed_actor_of_no_real_size(write, tmp_path, capsys, size, expected):
    path = write(_replay_scenario(tmp_path, size))
    err = refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")
    assert f"{path}: scenario 'rp': traffic.replay: {tmp_path / 'log.fcd.xml'}:3: " in err


def test_a_replayed_vtype_of_no_real_size(write, tmp_path, capsys):
    (tmp_path / "log.vtypes.xml").write_text(
        '<additional>\n  <vType id="DEFAULT_VEHTYPE" length="-5" width="1.8"/>\n</additional>\n'
    )
    path = write(_replay_scenario(tmp_path))
    expected = f"{tmp_path / 'log.vtypes.xml'}: not a readable vType file (line 2: vType "
    refused(run_args(path, tmp_path), capsys, expected + "'DEFAULT_VEHTYPE': length -5 m")


def test_a_lights_log_of_another_kind(write, tmp_path, capsys):
    path = write(_replay_scenario(tmp_path, lights="<routes/>\n"))
    expected = f"{tmp_path / 'log.tls.xml'}:1: not a SUMO lights log (root <routes>, expected"
    refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")


def test_a_replay_of_real_sizes_stays_valid(write, tmp_path, capsys):
    path = write(_replay_scenario(tmp_path, ' length="12" width="2.5"'))
    code, err = cli(run_args(path, tmp_path, "--check"), capsys)
    assert code == 0, err


# ---- a user policy's options_type the schema cannot read ----------------------------------

POLICY = """import dataclasses
from cosim import Policy

{options}

class P(Policy):
    name = "p"
    options_type = {options_type}

    def reset(self, context):
        pass

    def act(self, observation):
        pass
"""
OPTIONS_CASES = [
    ("not_a_dataclass", "", "dict", "its options_type dict is not a dataclass"),
    (
        "limits_not_a_table",
        '@dataclasses.dataclass(frozen=True)\nclass O:\n    a: float = 1.0\n    LIMITS = "a"',
        "O",
        "its options_type O cannot be read (ValueError: ",
    ),
    (
        "hint_unresolved",
        "@dataclasses.dataclass(frozen=True)\nclass O:\n    a: 'NoSuch' = None",
        "O",
        "its options_type O cannot be read (NameError: name 'NoSuch' is not defined)",
    ),
    (
        "field_toml_has_not",
        "@dataclasses.dataclass(frozen=True)\nclass O:\n    a: set = None",
        "O",
        "its options_type O cannot be read (TypeError: unsupported field type",
    ),
]


@pytest.mark.parametrize(
    ("options", "options_type", "expected"),
    [c[1:] for c in OPTIONS_CASES],
    ids=[c[0] for c in OPTIONS_CASES],
)
def test_an_options_type_the_schema_cannot_read(
    write, tmp_path, capsys, options, options_type, expected
):
    policy = tmp_path / "mine.py"
    policy.write_text(POLICY.format(options=options, options_type=options_type))
    text = STOP.replace('agent = "idm"', 'agent = "mine.py:P"\nagent_options = { a = 1 }')
    path = write(text)
    err = refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")
    assert f"{path}: scenario 'follow': agent_options: agent '{policy}:P': " in err


# ---- `cosim bench loop --agent`: checked as `cosim run --agent` ---------------------------


def _bench_agents(tmp_path: Path) -> list[tuple[str, str]]:
    (tmp_path / "raises.py").write_text("def make():\n    raise RuntimeError('boom')\n")
    garbage = tmp_path / "w.pt"
    garbage.write_bytes(b"garbage")
    shutil.copy(WEIGHTS.with_suffix(".json"), garbage.with_suffix(".json"))
    return [
        ("chauffeurnet:", "'chauffeurnet:' names no weights file after ':'"),
        ("idm,expert", "the bench drives one agent, got 2"),
        (f"chauffeurnet:{garbage}", f"{garbage}: not a readable torch weights file"),
        (f"{tmp_path / 'raises.py'}:make", "raises.py:make failed: RuntimeError: boom"),
    ]


@pytest.mark.parametrize("case", range(4), ids=["colon", "two", "garbage_weights", "raises"])
def test_bench_agents_are_checked_as_run_checks_them(tmp_path, capsys, case):
    if case == 2:
        pytest.importorskip("torch")
    agent, expected = _bench_agents(tmp_path)[case]
    err = refused(["bench", "loop", "--agent", agent, "--ticks", "1"], capsys, expected)
    assert f"--agent {agent}: " in err


# ---- `cosim train --resume` of a last.pt that is no training checkpoint ------------------


@pytest.mark.parametrize(
    ("last", "expected"),
    [
        (b"garbage", "last.pt: not a readable torch weights file"),
        (None, "last.pt: not a training checkpoint (no optimizer; weights alone"),
    ],
    ids=["garbage", "weights_only"],
)
def test_a_resumed_training_checkpoint_that_does_not_load(tmp_path, capsys, last, expected):
    pytest.importorskip("torch")
    data = tmp_path / "data"
    (data / "episodes").mkdir(parents=True)
    entry = {"episode": "e1", "file": "episodes/e1.npz", "split": "train", "ticks": 100}
    (data / "index.jsonl").write_text(json.dumps({**entry, "faults": {}}) + "\n")
    (data / "episodes" / "e1.npz").write_bytes(_episode_npz(meta=_meta(), **_ARRAYS))
    out = tmp_path / "out"
    out.mkdir()
    if last is None:
        shutil.copy(WEIGHTS, out / "last.pt")  # a model's weights, not a training state
    else:
        (out / "last.pt").write_bytes(last)
    argv = ["train", "--data", str(data), "--out", str(out), "--steps", "1", "--resume"]
    refused(argv, capsys, f"--resume: {out / expected}")
    assert _listing(out) == ["last.pt"]


# ---- an output named as one of the command's own inputs or outputs ------------------------


@pytest.mark.parametrize("junit", ["scenario", "results", "record", "net"])
def test_a_junit_file_that_would_replace_what_the_run_reads_or_writes(
    write, tmp_path, capsys, junit
):
    path = write(STOP)
    out = tmp_path / "out"
    target = {
        "scenario": path,
        "results": out / "results.json",
        "record": out / "records" / "idm" / "follow.json",
        "net": NET,
    }[junit]
    before = path.read_text()
    argv = run_args(path, tmp_path, "--junit", str(target))
    refused(argv, capsys, "is a file the run reads or writes: name another file", out=out)
    assert path.read_text() == before


def test_a_net_import_onto_its_own_map(tmp_path, capsys):
    osm = tmp_path / "m.osm"
    osm.write_text('<?xml version="1.0"?>\n<osm version="0.6">\n</osm>\n')
    refused(["net", "from-osm", str(osm), "--out", str(osm)], capsys, "is the OSM file itself")
    assert osm.read_text().startswith('<?xml version="1.0"?>\n<osm')


@pytest.mark.parametrize("onto", ["weights", "sidecar"])
def test_an_average_onto_one_of_its_files(tmp_path, capsys, onto):
    pytest.importorskip("torch")
    mine = tmp_path / "mine.bin"  # its sidecar is mine.json, as mine.pt's would be
    shutil.copy(WEIGHTS, mine)
    shutil.copy(WEIGHTS.with_suffix(".json"), mine.with_suffix(".json"))
    out = tmp_path / ("mine.pt" if onto == "sidecar" else "other.pt")
    if onto == "weights":
        mine = mine.rename(tmp_path / "other.pt")
        shutil.copy(WEIGHTS.with_suffix(".json"), mine.with_suffix(".json"))
    argv = ["average-weights", str(mine), str(WEIGHTS), "--out", str(out)]
    refused(argv, capsys, "is one of the files averaged: name another file")
    assert mine.read_bytes() == WEIGHTS.read_bytes()
    assert mine.with_suffix(".json").read_text() == WEIGHTS.with_suffix(".json").read_text()
