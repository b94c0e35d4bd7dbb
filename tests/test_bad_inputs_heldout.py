"""Kinds of bad input found by probing the command line as a held-out corpus would: each is
refused before anything runs (exit 2, one message naming the file, the line or key and what is
expected, no traceback, nothing written), or, for a policy failing mid-run, ends only its run.

Net files whose elements sumolib cannot read (it raised a bare KeyError or IndexError: now the
line, element and attribute), lanes SUMO loads that the map cannot take (no shape, a length
not > 0, out of index order), user code raising a BaseException that is no Exception, a results
file with an outcome the harness never writes, and replay logs of absurd or foreign coordinates.
"""

from __future__ import annotations

import gzip
import json
import re
from pathlib import Path

import pytest
from conftest import net
from test_bad_inputs import STOP, cli, refused, run_args

NET = Path(net("two_way_stop_straight"))
MAIN0 = 'id="main0_0" index="0" speed="11.11" length="192.80" shape="0.00,148.40 192.80,148.40"'


def lane(old: str, new: str) -> tuple[str, str]:
    """An edit of lane main0_0 only (its attributes are those of other lanes too)."""
    return MAIN0, MAIN0.replace(old, new, 1)


@pytest.fixture
def write(write_toml):
    return lambda text, name="s.toml": write_toml(text, name)


def test_the_base_net_and_its_lane_are_as_the_cases_expect(write, tmp_path, capsys):
    assert MAIN0 in NET.read_text()
    assert cli(run_args(write(STOP), tmp_path, "--check"), capsys)[0] == 0


# ---- net files: what sumolib cannot read, named by line, element and attribute ------------

NET_CASES = [
    # lanes SUMO loads (or names badly) that the map cannot take
    (
        "lane_without_shape",
        lane(' shape="0.00,148.40 192.80,148.40"', ""),
        "line 142: <lane id='main0_0'>: shape of 0 point(s), expected 2 or more",
    ),
    (
        "lane_shape_of_one_point",
        lane("0.00,148.40 192.80,148.40", "0.00,148.40"),
        "line 142: <lane id='main0_0'>: shape of 1 point(s), expected 2 or more",
    ),
    (
        "lane_shape_not_numbers",
        lane("0.00,148.40 192.80", "0.00,abc 192.80"),
        "line 142: <lane id='main0_0'>: shape='0.00,abc 192.80,148.40': expected a number",
    ),
    (  # SUMO ran it: the ego departed 10 m along a lane of 0 m
        "lane_length_zero",
        lane('length="192.80"', 'length="0"'),
        "line 142: <lane id='main0_0'>: length='0': expected a length > 0 m",
    ),
    (
        "lane_length_negative",
        lane('length="192.80"', 'length="-5"'),
        "line 142: <lane id='main0_0'>: length='-5': expected a length > 0 m",
    ),
    (
        "lane_length_missing",
        lane(' length="192.80"', ""),
        "line 142: <lane id='main0_0'>: it lacks the attribute 'length'",
    ),
    (
        "lane_speed_not_a_number",
        lane('speed="11.11" length="192.80"', 'speed="fast" length="192.80"'),
        "line 142: <lane id='main0_0'>: speed='fast': expected a number",
    ),
    (  # SUMO ran it: validation counts a lane by its place, SUMO by its index
        "lane_index_out_of_order",
        lane('id="main0_0" index="0"', 'id="main0_0" index="5"'),
        "line 142: <lane id='main0_0'>: index='5': expected 0 (lanes of an edge are listed",
    ),
    (  # speed -5 m/s was refused without its line
        "lane_problem_with_its_line",
        lane('speed="11.11" length="192.80"', 'speed="-5" length="192.80"'),
        "line 142: lane 'main0_0': speed -5 m/s, expected a speed limit >= 0",
    ),
    # elements sumolib reads without checking
    (
        "edge_without_lanes",
        (re.search(r"\n\s*<lane id=\"main0_0\".*?</lane>", NET.read_text(), re.S).group(0), ""),
        "line 141: <edge id='main0'>: no <lane> in it",
    ),
    (
        "connection_of_an_unknown_edge",
        ('<connection from="main0" to="main1"', '<connection from="mainX" to="main1"'),
        "line 228: <connection>: from='mainX' names no element declared before it",
    ),
    (
        "junction_without_x",
        ('type="allway_stop" x="200.00"', 'type="allway_stop"'),
        "line 182: <junction id='stop_allway'>: it lacks the attribute 'x'",
    ),
    (
        "location_bounds_not_numbers",
        ('convBoundary="0.00,50.00,600.00,250.00"', 'convBoundary="west,east"'),
        "line 9: <location>: convBoundary='west,east': expected 4 finite numbers",
    ),
    (
        "location_offset_not_finite",
        ('netOffset="0.00,0.00"', 'netOffset="nan,0"'),
        "line 9: <location>: netOffset='nan,0': expected 2 finite numbers",
    ),
    (
        "location_missing",
        (re.search(r"\n\s*<location [^>]*/>", NET.read_text()).group(0), ""),
        "no <location> element (SUMO writes one with netOffset and convBoundary)",
    ),
]


@pytest.mark.parametrize(
    ("edit", "expected"), [c[1:] for c in NET_CASES], ids=[c[0] for c in NET_CASES]
)
def test_a_net_element_the_map_cannot_read_is_named_by_its_line(
    write, tmp_path, capsys, edit, expected
):
    text = NET.read_text()
    assert edit[0] in text
    bad = tmp_path / "bad.net.xml"
    bad.write_text(text.replace(*edit, 1))
    path = write(STOP.replace(str(NET), str(bad)))
    err = refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")
    assert f"{path}: scenario 'follow': net: {bad} is not a readable SUMO network (" in err
    assert "Error:" not in err  # no bare KeyError: / IndexError: / ValueError:


def test_a_net_cut_short_or_with_garbage_after_its_gzip_stream(write, tmp_path, capsys):
    cut = tmp_path / "cut.net.xml"
    cut.write_text(NET.read_text()[:3000])
    path = write(STOP.replace(str(NET), str(cut)))
    refused(run_args(path, tmp_path), capsys, "is not a readable SUMO network (line 48: not XML")
    trailing = tmp_path / "trailing.net.xml.gz"
    trailing.write_bytes(gzip.compress(NET.read_bytes()) + b"garbage")
    path = write(STOP.replace(str(NET), str(trailing)))
    err = refused(run_args(path, tmp_path), capsys, "(not a whole gzip file (", tmp_path / "out")
    assert str(trailing) in err
    whole = tmp_path / "whole.net.xml.gz"
    whole.write_bytes(gzip.compress(NET.read_bytes()))
    assert (
        cli(run_args(write(STOP.replace(str(NET), str(whole))), tmp_path, "--check"), capsys)[0]
        == 0
    )


def test_generate_names_the_line_as_run_does(tmp_path, capsys):
    bad = tmp_path / "bad.net.xml"
    bad.write_text(NET.read_text().replace(' shape="0.00,148.40 192.80,148.40"', "", 1))
    out = tmp_path / "g.toml"
    argv = ["generate", str(bad), "--count", "1", "--out", str(out)]
    refused(argv, capsys, f"{bad}: not a readable SUMO network (line 142: <lane id='main0_0'>")
    assert not out.exists()


# ---- sumo:// paths that leave the SUMO package ----------------------------------------------


@pytest.mark.parametrize(
    ("old", "new", "key"),
    [
        (f'net = "{NET}"', 'net = "sumo://../../etc/passwd"', "net"),
        (f'net = "{NET}"', 'net = "sumo://"', "net"),
        ('route_files = ["', 'route_files = ["sumo:///etc/hosts", "', "traffic.route_files"),
    ],
    ids=["net_climbing_out", "net_empty", "route_file_absolute"],
)
def test_a_sumo_path_outside_the_package_is_refused(write, tmp_path, capsys, old, new, key):
    assert old in STOP
    argv = run_args(write(STOP.replace(old, new, 1)), tmp_path)
    err = refused(argv, capsys, f"{key}: 'sumo://", out=tmp_path / "out")
    assert "a path inside the SUMO package" in err


def test_generate_refuses_a_sumo_path_outside_the_package(tmp_path, capsys):
    out = tmp_path / "g.toml"
    argv = ["generate", "sumo://../../etc/passwd", "--count", "1", "--out", str(out)]
    refused(argv, capsys, "net: 'sumo://../../etc/passwd': expected sumo://REL with REL a path")
    assert not out.exists()


# ---- user code raising a BaseException that is no Exception -------------------------------

POLICY = (
    "class Agent:\n    def reset(self, context):\n        pass\n\n    def act(self, obs):\n{act}\n"
)
OWN_BASE = "class Stop(BaseException):\n    pass\n\n\n"


@pytest.mark.parametrize(
    ("code", "expected"),
    [
        (OWN_BASE + "raise Stop('at import')\n", "importing {py} failed: Stop: at import"),
        (
            "class Agent:\n    def __init__(self):\n        raise GeneratorExit('made')\n",
            "{py}:Agent failed: GeneratorExit: made",
        ),
        (
            "def __getattr__(name):\n    raise RuntimeError('lazy import failed')\n",
            "{py}: reading 'Agent' raised RuntimeError: lazy import failed",
        ),
    ],
    ids=["own_base_exception_at_import", "generator_exit_in_init", "module_getattr_raises"],
)
def test_user_code_that_raises_past_exception_is_refused(write, tmp_path, capsys, code, expected):
    py = tmp_path / "pol.py"
    py.write_text(code)
    path = write(STOP.replace('agent = "idm"', 'agent = "pol.py:Agent"'))
    refused(run_args(path, tmp_path), capsys, expected.format(py=py), out=tmp_path / "out")


def test_ctrl_c_in_user_code_still_interrupts(write, tmp_path, capsys):
    (tmp_path / "pol.py").write_text("raise KeyboardInterrupt\n")
    path = write(STOP.replace('agent = "idm"', 'agent = "pol.py:Agent"'))
    code, err = cli(run_args(path, tmp_path), capsys)
    assert code == 130 and "Traceback" not in err, err
    assert not (tmp_path / "out").exists()


def test_a_policy_raising_its_own_base_exception_mid_run_ends_only_its_run(write, tmp_path, capsys):
    py = tmp_path / "pol.py"
    py.write_text(OWN_BASE + POLICY.format(act="        raise Stop('in act')"))
    text = STOP.replace("duration_s = 5.0", "duration_s = 1.0")
    text = text.replace("traffic = ", "# ").replace("perception = ", "# ")
    path = write(text.replace('agent = "idm"', 'agent = "pol.py:Agent"'))
    out = tmp_path / "out"
    code, err = cli(["run", str(path), "--out", str(out), "--no-report", "--workers", "1"], capsys)
    assert code == 1 and "Traceback" not in err, err
    (record,) = json.loads((out / "results.json").read_text())["results"]
    assert record["outcome"] == "error"
    assert "raised in act: Stop: in act" in record["error"], record["error"]


# ---- results files: an outcome the harness never writes -----------------------------------


def test_a_results_record_of_an_unknown_outcome(write, tmp_path, capsys):
    record = {"name": "a", "agent": "idm", "outcome": "weird", "expectations_met": True}
    folder = tmp_path / "run"
    folder.mkdir()
    results = folder / "results.json"
    results.write_text(json.dumps({"schema": "cosim.results/1", "results": [record]}))
    expected = "results.json: results[0].outcome: expected one of error, collides, "
    for command in (["report", str(folder)], ["diff", str(results), str(results)]):
        err = refused(command, capsys, expected)
        assert "got 'weird'" in err
    assert sorted(p.name for p in folder.iterdir()) == ["results.json"]  # no report.html
    argv = run_args(write(STOP), tmp_path, "--baseline", str(results))
    refused(argv, capsys, expected, out=tmp_path / "out")
    record["outcome"] = "recovers"  # a family's outcome is one
    results.write_text(json.dumps({"schema": "cosim.results/1", "results": [record]}))
    assert cli(["diff", str(results), str(results)], capsys)[0] == 0


# ---- replay logs: coordinates no network has ----------------------------------------------

CAR = '<vehicle id="{id}" x="{x}" y="{y}" angle="90" type="DEFAULT_VEHTYPE"/>'


def _replay(write, tmp_path: Path, *steps: str) -> Path:
    log = tmp_path / "log.fcd.xml"
    body = "".join(f'<timestep time="{0.2 * i:.1f}">{s}</timestep>\n' for i, s in enumerate(steps))
    log.write_text(f"<fcd-export>\n{body}</fcd-export>\n")
    return write(
        f'[[scenario]]\nname = "rp"\nnet = "{NET}"\nduration_s = 1.0\nagent = "idm"\n'
        'ego = { edges = ["main0", "main1"], depart_pos_m = 10.0 }\n'
        f'traffic = {{ replay = "{log}" }}\n'
    )


def test_a_replayed_coordinate_past_any_projection(write, tmp_path, capsys):
    # 1e300 ran with overflows in the tracker and the trace
    path = _replay(write, tmp_path, CAR.format(id="v", x="1e300", y="148.4"))
    refused(
        run_args(path, tmp_path),
        capsys,
        "log.fcd.xml:2: vehicle 'v' at x=1e+300, y=148.4: expected coordinates of at most 1e+08 m",
        out=tmp_path / "out",
    )


def test_a_replay_log_of_another_network(write, tmp_path, capsys):
    near = CAR.format(id="v", x="100", y="148.4")
    path = _replay(write, tmp_path, near, near + CAR.format(id="w", x="500000", y="5500000"))
    err = refused(
        run_args(path, tmp_path),
        capsys,
        "'w' at x=499998, y=5.5e+06 (log time 0.2 s) is more than 10000 m outside the network",
        out=tmp_path / "out",
    )
    assert "(x 0..600, y 50..250): a log of another network?" in err
    path = _replay(write, tmp_path, near, CAR.format(id="v", x="101", y="148.4"))
    assert cli(run_args(path, tmp_path, "--check"), capsys)[0] == 0


# ---- weights: a diverged run's tensors -----------------------------------------------------


def test_weights_holding_nan_are_refused_before_anything_runs(write, tmp_path, capsys):
    torch = pytest.importorskip("torch")
    from test_bad_inputs import WEIGHTS

    state = torch.load(WEIGHTS, weights_only=True)
    name = next(k for k, t in state["model"].items() if t.is_floating_point())
    state["model"][name] = torch.full_like(state["model"][name], float("nan"))
    folder = tmp_path / "diverged"
    folder.mkdir()
    torch.save(state, folder / "w.pt")
    (folder / "w.json").write_text(WEIGHTS.with_suffix(".json").read_text())
    argv = run_args(write(STOP), tmp_path, "--agent", f"chauffeurnet:{folder / 'w.pt'}")
    refused(argv, capsys, f"1 tensor(s) hold NaN or infinite values ({name})", out=tmp_path / "out")
