"""A second held-out round of bad inputs, found by probing the commands and file kinds the
first rounds left alone: each class is refused before any work with exit 2, one message
naming the file and the line or key (for the command line, the option) and what is expected,
no traceback, nothing written.

The classes: route files that SUMO loads (or crashes on) but that stop or swamp the run (a
flow of 10^8 members, an <include>, a trip with no path between its edges, attributes of "nan"
or "inf" SUMO takes silently, vTypes of no real size); scenario files of more [[scenario]]
tables than a file may hold variations (each was read in full first, a minute for 80,000) or
with bare-CR line ends; results files that are devices, pipes (the read never ends) or too
large to read; a `cosim datagen` index that is a device, or whose last line lacks its newline
(the resumed run appended onto it and lost both lines); episode files whose arrays are of
another shape or kind, or whose values the training stops on mid-run; `--init` weights of
another architecture or holding NaN.
"""

from __future__ import annotations

import io
import json
import time
from pathlib import Path

import numpy as np
import pytest
from conftest import net
from test_bad_inputs import ROUTES, STOP, WEIGHTS, cli, refused, run_args
from test_bad_inputs_corpus import _meta, episode_arrays

NET = net("two_way_stop_straight")  # main0 -> main1 -> main2, one lane each; no way back


@pytest.fixture
def write(write_toml):
    return lambda text, name="s.toml": write_toml(text, name)


def _with_routes(tmp_path: Path, body: str) -> str:
    """STOP (a 5 s run) with its route file replaced by one holding `body`."""
    routes = tmp_path / "r.rou.xml"
    routes.write_text(f"<routes>\n{body}\n</routes>\n")
    return STOP.replace(str(ROUTES), str(routes))


# ---- route files SUMO takes but the run cannot --------------------------------------------

ROUTE = '<route edges="main0 main1"/>'
ROUTE_CASES = [
    (
        # 150,000 cars in the run's last 0.01 s: SUMO would hold them all (10^8: 14 GB in the
        # check alone, for minutes)
        "flow_of_too_many",
        f'<flow id="f" begin="4.99" end="5" number="150000">{ROUTE}</flow>',
        "r.rou.xml:2: <flow> 'f' (1.5e+05 members): more than 100000 departures before the run "
        "ends at 5 s",
    ),
    (
        "include",  # SUMO follows includes without limit: one of itself crashed it (SIGSEGV)
        '<include href="r.rou.xml"/>',
        "r.rou.xml:2: <include href='r.rou.xml'>: included files are not supported",
    ),
    (
        "trip_without_a_path",  # SUMO routes a trip when it departs: the run stopped at 3 s
        '<trip id="t" depart="3" from="main1" to="main0"/>',
        "r.rou.xml:2: <trip> 't': no route leads from edge 'main1' to edge 'main0' on this net",
    ),
    (
        "flow_via_without_a_path",
        '<flow id="f" begin="2" end="4" period="1" from="main0" to="main1" via="main2"/>',
        "<flow> 'f': no route leads from edge 'main2' to edge 'main1'",
    ),
    (
        "vtype_min_gap_nan",  # SUMO takes these silently: positions and boxes of NaN
        f'<vType id="t" minGap="nan"/>\n<vehicle id="v" type="t" depart="3">{ROUTE}</vehicle>',
        "r.rou.xml:2: <vType> 't': minGap='nan': expected a finite number",
    ),
    (
        "vtype_max_speed_inf",
        '<vType id="t" maxSpeed="inf"/>',
        "<vType> 't': maxSpeed='inf': expected a finite number",
    ),
    (
        "depart_pos_nan",
        f'<vehicle id="v" depart="3" departPos="nan">{ROUTE}</vehicle>',
        "r.rou.xml:2: <vehicle> 'v': departPos='nan': expected a finite number",
    ),
    (
        "vtype_a_kilometre_long",
        '<vType id="t" length="1e6"/>',
        "<vType> 't': length 1e+06 m, expected a length in (0, 1000] m",
    ),
]


@pytest.mark.parametrize(
    ("body", "expected"), [c[1:] for c in ROUTE_CASES], ids=[c[0] for c in ROUTE_CASES]
)
def test_route_files_sumo_takes_but_the_run_cannot(write, tmp_path, capsys, body, expected):
    path = write(_with_routes(tmp_path, body))
    err = refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")
    assert f"{path}: scenario 'follow': traffic.route_files: " in err


def test_route_files_near_those_limits_stay_valid(write, tmp_path, capsys):
    body = "\n".join(
        [
            '<vType id="bus" length="12" width="2.5" minGap="2.5"/>',
            '<flow id="f" begin="0" end="3600" period="0.5" from="main0" to="main2"/>',
            '<flow id="g" begin="100" end="200" number="1000000">' + ROUTE + "</flow>",
            '<trip id="t" depart="3" from="main1" to="main1" type="bus"/>',
            '<vehicle id="v" depart="2" departPos="last">' + ROUTE + "</vehicle>",
        ]
    )
    code, err = cli(run_args(write(_with_routes(tmp_path, body)), tmp_path, "--check"), capsys)
    assert code == 0, err


# ---- scenario files --------------------------------------------------------------------


def test_more_scenario_tables_than_a_file_holds_variations(write, tmp_path, capsys):
    table = '[[scenario]]\nname = "s{i}"\nnet = "{net}"\nego = {{ edges = ["main0"] }}\n'
    path = write("".join(table.format(i=i, net=NET) for i in range(10_001)))
    started = time.monotonic()
    err = refused(run_args(path, tmp_path), capsys, "10001 [[scenario]] tables", tmp_path / "out")
    assert "at most 10000 variations per file" in err
    assert time.monotonic() - started < 3.0  # refused before any table is read


def test_line_ends(tmp_path, capsys):
    crlf = tmp_path / "crlf.toml"
    crlf.write_bytes(b"\xef\xbb\xbf" + STOP.replace("\n", "\r\n").encode())
    code, err = cli(run_args(crlf, tmp_path, "--check"), capsys)
    assert code == 0, err
    cr = tmp_path / "cr.toml"
    cr.write_bytes(STOP.replace("\n", "\r").encode())
    err = refused(run_args(cr, tmp_path), capsys, "its lines end in a bare CR", tmp_path / "out")
    assert f"{cr}: not valid TOML" in err and "expected LF or CRLF line ends" in err


# ---- results files read whole -----------------------------------------------------------


def _results_dir(tmp_path: Path, kind: str) -> Path:
    folder = tmp_path / kind
    folder.mkdir()
    results = folder / "results.json"
    if kind == "device":  # /dev/zero's read never ends (and fills memory); a pipe's never starts
        results.symlink_to("/dev/null")
    else:  # sparse: 300 MiB on no disk
        with results.open("wb") as f:
            f.truncate(300 * 2**20)
    return folder


@pytest.mark.parametrize(
    ("kind", "expected"),
    [
        ("device", "cannot read results file (a device or pipe, not a regular file)"),
        ("huge", "cannot read results file (300 MiB, larger than the 256 MiB read)"),
    ],
)
@pytest.mark.parametrize("command", ["report", "ablation", "diff", "baseline"])
def test_a_results_file_that_cannot_be_read_whole(write, tmp_path, capsys, kind, expected, command):
    folder = _results_dir(tmp_path, kind)
    results = folder / "results.json"
    argv = {
        "report": ["report", str(folder)],
        "ablation": ["ablation", str(folder)],
        "diff": ["diff", str(results), str(results)],
        "baseline": run_args(write(STOP), tmp_path, "--baseline", str(results)),
    }[command]
    refused(argv, capsys, f"{results}: {expected}", out=tmp_path / "out")
    assert sorted(p.name for p in folder.iterdir()) == ["results.json"]


# ---- a `cosim datagen` folder resumed ---------------------------------------------------


def test_a_datagen_index_that_is_a_device(tmp_path, capsys):
    data = tmp_path / "data"
    data.mkdir()
    (data / "index.jsonl").symlink_to("/dev/null")
    argv = ["datagen", "--out", str(data), "--episodes", "1", "--workers", "1"]
    refused(argv, capsys, "index.jsonl: cannot be read (a device or pipe, not a regular file)")
    assert [p.name for p in data.iterdir()] == ["index.jsonl"]


def test_a_resumed_index_without_its_last_newline_is_appended_to_whole(tmp_path, capsys):
    data = tmp_path / "data"
    data.mkdir()
    first = {"episode": "straight_road_000001", "file": "episodes/x.npz", "split": "train"}
    (data / "index.jsonl").write_text(json.dumps({**first, "ticks": 5}))  # no "\n"
    argv = ["datagen", "--out", str(data), "--episodes", "2", "--workers", "1"]
    code, err = cli([*argv, "--nets", "straight_road", "--duration-s", "1"], capsys)
    assert code == 0, err
    lines = (data / "index.jsonl").read_text().splitlines()
    assert [json.loads(ln)["episode"] for ln in lines] == [first["episode"], "straight_road_000002"]


# ---- episode files the training would stop on -------------------------------------------

T = 3  # ticks; one actor in each


def _episode(**changes) -> dict[str, np.ndarray]:
    meta = _meta(**changes.pop("meta", {}))  # the corpus's episode meta, on this net
    ego = np.zeros((T, 6))
    ego[:, 0] = [10.0, 11.0, 12.0]
    return episode_arrays(changes.pop("ego", ego), 0, (30.0, 30.0), meta=meta, **changes)


def _nan_ego() -> np.ndarray:
    ego = _episode()["ego"]
    ego[1, 1] = np.nan
    return ego


EPISODE_CASES = [
    (
        "ego_of_four_columns",
        {"ego": np.zeros((T, 4))},
        "array ego: float64 of shape (3, 4), expected floats of shape (3, 6) (T, 6;",
    ),
    (
        "ego_of_strings",
        {"ego": np.array(["a"] * T)},
        "array ego: <U1 of shape (3,), expected floats of shape",
    ),
    (
        "offsets_of_other_ticks",
        {"actor_offsets": np.arange(T + 4)},
        "array actor_offsets: int64 of shape (7,), expected integers of shape (4,) (T+1;",
    ),
    (
        "offsets_past_the_actors",
        {"actor_offsets": np.arange(T + 1) * 5},
        "array actor_offsets: expected counts that start at 0, never decrease and end at the 3",
    ),
    (
        "actor_id_past_the_names",
        {"actor_ids": np.array([0, 7, 0], dtype=np.int32)},
        "array actor_ids: expected indices into actor_names (0..0)",
    ),
    (
        "lights_of_no_signal",
        {"lights": np.zeros((T, 4), dtype=np.uint8)},
        "array lights: uint8 of shape (3, 4), expected bytes of shape (3, 0)",
    ),
    ("ego_nan", {"ego": _nan_ego()}, "array ego: holds NaN or infinite values"),
    ("tick_of_no_time", {"meta": {"tick_s": 0}}, "meta tick_s: expected a finite number > 0"),
    (
        "tls_lengths_of_other_ids",
        {"meta": {"tls_ids": ["C"], "tls_lengths": []}},
        "meta tls_lengths: expected one integer >= 0 per tls_ids entry",
    ),
    (
        "route_off_the_net",
        {"meta": {"route_edges": ["main0", "nope"]}},
        "meta route_edges: unknown edge 'nope' in route",
    ),
    (
        "route_that_does_not_connect",
        {"meta": {"route_edges": ["main1", "main0"]}},
        "meta route_edges: ",
    ),
]


def _data(tmp_path: Path, split: str, **changes) -> tuple[Path, Path]:
    data = tmp_path / "data"
    (data / "episodes").mkdir(parents=True)
    entry = {"episode": "e1", "file": "episodes/e1.npz", "split": split, "ticks": 100}
    (data / "index.jsonl").write_text(json.dumps({**entry, "faults": {}}) + "\n")
    buf = io.BytesIO()
    np.savez(buf, **_episode(**changes))
    episode = data / "episodes" / "e1.npz"
    episode.write_bytes(buf.getvalue())
    return data, episode


def test_the_base_episode_loads(tmp_path):
    from cosim.world.episode_io import episode_file_problem, load_episode

    _, episode = _data(tmp_path, "train")
    assert episode_file_problem(episode) is None
    assert len(load_episode(episode).ticks) == T


@pytest.mark.parametrize(
    ("changes", "expected"), [c[1:] for c in EPISODE_CASES], ids=[c[0] for c in EPISODE_CASES]
)
@pytest.mark.parametrize("command", ["train", "eval-open-loop"])
def test_episode_files_the_training_would_stop_on(tmp_path, capsys, changes, expected, command):
    pytest.importorskip("torch")
    data, episode = _data(tmp_path, "train" if command == "train" else "val", **changes)
    out = tmp_path / "out"
    argv = [command, "--data", str(data), "--out", str(out)]
    argv += ["--steps", "1"] if command == "train" else ["--weights", str(WEIGHTS)]
    refused(argv, capsys, f"--data {data}: episode 'e1': {episode}: {expected}", out=out)


# ---- --init weights the trained model cannot start from ---------------------------------


def test_init_weights_of_another_architecture(tmp_path, capsys):
    pytest.importorskip("torch")
    data, _ = _data(tmp_path, "train")
    out = tmp_path / "out"
    argv = ["train", "--data", str(data), "--out", str(out), "--steps", "1"]
    expected = f"--init {WEIGHTS}: does not fit the --model paper being trained ("
    err = refused([*argv, "--model", "paper", "--init", str(WEIGHTS)], capsys, expected, out)
    assert "expected weights of that architecture" in err


def test_init_weights_holding_nan(tmp_path, capsys):
    torch = pytest.importorskip("torch")
    data, _ = _data(tmp_path, "train")
    state = torch.load(WEIGHTS, map_location="cpu", weights_only=True)
    first = next(k for k, t in state["model"].items() if t.is_floating_point())
    state["model"][first] = torch.full_like(state["model"][first], float("nan"))
    nan = tmp_path / "nan.pt"
    torch.save(state, nan)
    out = tmp_path / "out"
    argv = ["train", "--data", str(data), "--out", str(out), "--steps", "1", "--init", str(nan)]
    refused(argv, capsys, f"--init {nan}: 1 tensor(s) hold NaN or infinite values ({first}", out)
