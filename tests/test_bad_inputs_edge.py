"""Edge cases of bad input: each refused before anything runs (exit 2, one message naming the
file, the line or key and what is expected, no traceback, nothing written), or, where it can
only show at run time, ending its own run as an `error` record (in `cosim render` and `cosim
bench`, one line on stderr, exit 1) while the other runs go on and what they made is kept.

One test per kind: a user's code that exits or plans absurdly far, messages quoting several
lines, outputs in the place of the run's own tree or behind broken symbolic links, two agents
in one run folder, replay logs whose times run off, JSON nested past the reader, a net asked
for more routes than it holds, a Ray address where nothing answers.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import net
from test_bad_inputs import cli, refused

from cosim.cli import main
from cosim.paths import REPO_ROOT

ROAD = f"""
[[scenario]]
name = "road"
net = "{net("straight_road")}"
ego = {{ edges = ["road"], depart_pos_m = 10.0, depart_speed_mps = 8.0 }}
duration_s = 1.0
"""


def _road_file(folder: Path) -> Path:
    """ROAD written as folder/s.toml."""
    scenario = folder / "s.toml"
    scenario.write_text(ROAD)
    return scenario


def _run_beside(tmp_path, capsys, policies: Path, source: str, agent: str, other: str) -> dict:
    """The records of a run of ROAD, in this process, by `agent` (a policy of `source`,
    written to `policies`) and then `other`; the suite runs to its end (exit 1: a failure)."""
    policies.write_text(source)
    scenario = _road_file(tmp_path)
    out = tmp_path / "out"
    argv = ["run", str(scenario), "--out", str(out), "--no-report", "--workers", "0"]
    code, err = cli([*argv, "--agent", f"{agent},{other}"], capsys)
    assert code == 1, err
    return _records(out)


# A user's policies that leave by the way a script leaves: sys.exit() in their own code.
EXITING_POLICIES = """
import sys

from cosim.policy.agents.idm import IdmAgent


class ExitsInAct(IdmAgent):
    name = "exits-in-act"

    def act(self, obs):
        sys.exit(3)


class ExitsInReset(IdmAgent):
    name = "exits-in-reset"

    def reset(self, context):
        raise SystemExit("no licence")


class ExitsReadingItsLaw(IdmAgent):
    name = "exits-reading-its-law"

    @property
    def lateral_law(self):
        sys.exit(4)
"""


def _records(out: Path) -> dict[str, dict]:
    return {r["agent"]: r for r in json.loads((out / "results.json").read_text())["results"]}


@pytest.mark.parametrize(
    ("attr", "reason"),
    [
        ("ExitsInAct", "raised in act: SystemExit: 3"),
        ("ExitsInReset", "raised in reset: SystemExit: no licence"),
        ("ExitsReadingItsLaw", "raised reading lateral_law: SystemExit: 4"),
    ],
)
def test_a_policy_that_exits_at_run_time_ends_only_its_own_run(tmp_path, capsys, attr, reason):
    """In this process (--workers 0) a policy's sys.exit() would end the whole suite with
    nothing written: it is the policy's error, and the next agent's run is kept."""
    policies = tmp_path / "exiting.py"
    agent = f"{policies}:{attr}"
    records = _run_beside(tmp_path, capsys, policies, EXITING_POLICIES, agent, "idm")
    assert records[agent]["outcome"] == "error"
    assert f"agent '{agent}' {reason}" in records[agent]["error"], records[agent]["error"]
    assert records["idm"]["outcome"] != "error"


@pytest.mark.parametrize(
    ("junit", "expected"),
    [
        ("out", "names a folder the run makes"),
        ("out/runs", "names a folder the run makes"),
        ("out/records/idm", "names a folder the run makes"),
        ("out/results.json/junit.xml", "results.json is a file the run writes, not a folder"),
        ("out/runs/idm/road/junit.xml", "inside the run folder "),
    ],
)
def test_a_junit_file_in_the_place_of_the_runs_own_tree(tmp_path, capsys, junit, expected):
    """The JUnit file is written after every run: where the run has made a folder in its place
    (or a file where its folder goes) it failed with a traceback, the runs done."""
    scenario = _road_file(tmp_path)
    out = tmp_path / "out"
    argv = ["run", str(scenario), "--out", str(out), "--workers", "0", "--agent", "idm"]
    refused([*argv, "--junit", str(tmp_path / junit)], capsys, expected, out)


# Plans whose numbers are finite but so far from the ego that the tracker's squares overflow.
FAR_POLICIES = """
import numpy as np

from cosim import TICK_S, Trajectory


class Far:
    name = "far"
    offset_m = 0.0

    def reset(self, context):
        pass

    def act(self, obs):
        ahead = np.stack([np.arange(1, 11), np.zeros(10)], axis=1)
        xy = obs.ego.xy_m + ahead + self.offset_m
        return Trajectory(xy, np.zeros(10), np.full(10, 5.0), dt_s=TICK_S)


class Overflowing(Far):
    offset_m = 1e160


class Astronomical(Far):
    offset_m = 1e300


class IntegerOverflowing(Far):
    def act(self, obs):
        xy = np.full((10, 2), 2**62, dtype=np.int64)
        return Trajectory(xy, np.zeros(10), np.zeros(10), dt_s=TICK_S)
"""


@pytest.mark.parametrize("attr", ["Overflowing", "Astronomical", "IntegerOverflowing"])
def test_a_plan_too_far_from_the_ego_is_the_policys_error(tmp_path, capsys, attr):
    """A waypoint 1e160 m away is a finite number, and it ended the run with the tracker's
    ZeroDivisionError (at path.py), not naming the policy nor why."""
    policies = tmp_path / "far.py"
    agent = f"{policies}:{attr}"
    records = _run_beside(tmp_path, capsys, policies, FAR_POLICIES, agent, f"{policies}:Far")
    assert records[agent]["outcome"] == "error"
    expected = f"agent '{agent}' returned a bad trajectory: a waypoint "
    assert expected in records[agent]["error"], records[agent]["error"]
    assert "m from the ego, expected at most 100000 m" in records[agent]["error"]
    assert records[f"{policies}:Far"]["outcome"] != "error"  # a plan near the ego is driven


# A user's policy whose failure says more than one line, and a control character.
CHATTY_POLICIES = """
class Chatty:
    def __init__(self):
        raise RuntimeError("no licence\\nfor this host\\n\\x1b[31msee the log\\x1b[0m")

    def act(self, obs):
        pass
"""


def _one_line_refusal(argv: list[str], capsys, expected: str) -> str:
    code, err = cli(argv, capsys)
    assert code == 2, err
    assert err.count("\n") == 1 and err.startswith("cosim: error: "), repr(err)
    assert expected in err, err
    return err


@pytest.mark.parametrize("command", ["run", "bench"])
def test_a_failure_quoted_over_several_lines_is_shown_on_one(tmp_path, capsys, command):
    """What a user's code raises went into the message as it was: three lines, and an
    escape sequence the terminal would obey."""
    policies = tmp_path / "chatty.py"
    policies.write_text(CHATTY_POLICIES)
    scenario = _road_file(tmp_path)
    agent = ["--agent", f"{policies}:Chatty"]
    out = tmp_path / "out"
    argv = ["run", str(scenario), "--out", str(out), "--check", *agent]
    argv = argv if command == "run" else ["bench", "loop", "--ticks", "1", *agent]
    err = _one_line_refusal(argv, capsys, "RuntimeError: no licence | for this host | ")
    assert "\\x1b[31msee the log" in err
    assert not out.exists()


def test_net_import_shows_what_netconvert_said_on_one_line(tmp_path, capsys):
    """netconvert's error and its 'Quitting (on error).' came on lines of their own."""
    osm = tmp_path / "empty.osm"
    osm.write_text('<osm version="0.6"></osm>\n')
    out = tmp_path / "nets" / "empty.net.xml"
    argv = ["net", "from-osm", str(osm), "--out", str(out)]
    err = _one_line_refusal(argv, capsys, "netconvert could not build a network: No nodes loaded.")
    assert "Quitting" not in err
    assert not out.parent.exists()


TWO_ROADS = ROAD + ROAD.replace('name = "road"', 'name = "road2"')


@pytest.mark.parametrize(
    ("attr", "reason"),
    [
        ("ExitsInAct", "raised in act: SystemExit: 3"),
        ("Overflowing", "returned a bad trajectory: a waypoint "),
    ],
)
def test_render_keeps_the_frames_of_the_variations_that_ran(tmp_path, capsys, attr, reason):
    """A policy failing at run time ended `cosim render` with a traceback, the variations after
    it not rendered: now each failure is one line on stderr (exit 1) and every other frame is
    written."""
    (tmp_path / "exiting.py").write_text(EXITING_POLICIES)
    (tmp_path / "far.py").write_text(FAR_POLICIES)
    policies = tmp_path / ("exiting.py" if attr.startswith("Exits") else "far.py")
    scenario = tmp_path / "s.toml"
    scenario.write_text(
        TWO_ROADS.replace('name = "road"\n', f'name = "road"\nagent = "{policies}:{attr}"\n', 1)
    )
    out = tmp_path / "frames"
    code, err = cli(
        ["render", str(scenario), "--only", "road*", "--every", "1", "--out", str(out)], capsys
    )
    assert code == 1, err
    assert "Traceback" not in err
    failures = [line for line in err.splitlines() if line.startswith("cosim render: failed: ")]
    assert len(failures) == 1 and failures[0].startswith("cosim render: failed: road: "), err
    assert reason in failures[0], err
    assert sorted(p.name for p in out.glob("road2_tick*.npy"))[:2] == [
        "road2_tick0000.npy",
        "road2_tick0001.npy",
    ]


# Policies as the README allows them (a class with reset and act, nothing more) and ones that
# fail once the bench's loop runs.
BENCH_POLICIES = """
import numpy as np

from cosim import TICK_S, Trajectory


class Duck:
    def reset(self, context):
        self.route = context.route

    def act(self, obs):
        s, _, _ = self.route.project(obs.ego.xy_m)
        ahead = s + 5.0 * TICK_S * np.arange(1, 11)
        xy = np.array([self.route.point_at(a) for a in ahead])
        heading = np.array([self.route.heading_at(a) for a in ahead])
        return Trajectory(xy, heading, np.full(10, 5.0), dt_s=TICK_S)


class RaisesLater(Duck):
    def act(self, obs):
        raise RuntimeError("boom")


class UnknownLaw(Duck):
    lateral_law = "telepathy"


class Chatty(Duck):
    def act(self, obs):
        import os

        print("tick", obs.snapshot.tick)  # through Python's stdout
        os.write(1, b"raw\\n")  # straight to file descriptor 1, as C code writes
        return super().act(obs)
"""


@pytest.mark.parametrize(
    ("attr", "reason"),
    [
        (None, ""),  # no name, drives_itself: it ended with an AttributeError traceback
        ("RaisesLater", "raised in act: RuntimeError: boom (at bench_policies.py:"),
        ("UnknownLaw", "asks for an unknown lateral law"),  # was driven with another law
    ],
)
def test_bench_loop_drives_a_policy_as_run_does(tmp_path, capsys, attr, reason):
    policies = tmp_path / "bench_policies.py"
    policies.write_text(BENCH_POLICIES)
    agent = f"{policies}:{attr or 'Duck'}"
    code, err = cli(["bench", "loop", "--ticks", "3", "--json", "--agent", agent], capsys)
    assert "Traceback" not in err
    if attr is None:
        assert code == 0, err
        return
    assert code == 1, err
    failures = [line for line in err.splitlines() if line.startswith("cosim bench: failed: ")]
    assert len(failures) == 1, err
    assert f"agent '{agent}' " in failures[0] and reason in failures[0], err


def test_bench_json_is_the_only_thing_on_stdout_whatever_the_policy_prints(tmp_path, capfd):
    policies = tmp_path / "bench_policies.py"
    policies.write_text(BENCH_POLICIES)
    argv = ["bench", "loop", "--ticks", "3", "--json", "--agent", f"{policies}:Chatty"]
    assert main(argv) == 0
    out, err = capfd.readouterr()
    assert json.loads(out)["bench"] == "loop"  # one document, nothing before or after it
    assert "tick 0" in err and "raw" in err  # the policy's words are kept, on stderr


def _replayed(tmp_path: Path, times_s: list[float]) -> Path:
    """A scenario replaying a log of one car seen at `times_s` (log.fcd.xml beside it)."""
    steps = "".join(
        f'<timestep time="{t}"><vehicle id="v" x="{100.0 + i}" y="-1.6" angle="90" speed="1" '
        'type="DEFAULT_VEHTYPE"/></timestep>\n'
        for i, t in enumerate(times_s)
    )
    (tmp_path / "log.fcd.xml").write_text(f"<fcd-export>\n{steps}</fcd-export>\n")
    scenario = tmp_path / "s.toml"
    scenario.write_text(
        f'[[scenario]]\nname = "rp"\nnet = "{net("two_way_stop_straight")}"\nduration_s = 1.0\n'
        'ego = { edges = ["main0", "main1"], depart_pos_m = 10.0 }\n'
        'traffic = { replay = "log.fcd.xml" }\n'
    )
    return scenario


@pytest.mark.parametrize(
    ("times_s", "lights", "expected"),
    [
        (  # the ticks from the first timestep to the last: 36 TiB of them
            [0.0, 0.2, 0.4, 1e12],
            None,
            "log.fcd.xml:5: timestep 1e+12 s is 1e+12 s after the first (0 s): a log spans at "
            "most 86400 s",
        ),
        (
            [0.0, 0.2],
            '<tlsStates>\n<tlsState time="inf" id="J" state="r"/>\n</tlsStates>\n',
            "log.tls.xml:2: <tlsState> needs a time (a finite number), an id and a state",
        ),
        (
            [0.0, 0.2],
            '<tlsStates>\n<tlsState time="1e400" id="J" state="r"/>\n</tlsStates>\n',
            "log.tls.xml:2: <tlsState> needs a time (a finite number)",
        ),
    ],
    ids=["fcd_span", "tls_inf", "tls_overflow"],
)
def test_a_replayed_log_whose_times_run_off(tmp_path, capsys, times_s, lights, expected):
    """Each ended the check with a traceback (a MemoryError, an OverflowError)."""
    scenario = _replayed(tmp_path, times_s)
    if lights is not None:
        (tmp_path / "log.tls.xml").write_text(lights)
    out = tmp_path / "out"
    argv = ["run", str(scenario), "--out", str(out), "--no-report", "--workers", "0"]
    err = refused(argv, capsys, expected, out)
    assert f"{scenario}: scenario 'rp': traffic.replay: " in err


def test_a_replayed_actor_absent_for_hours_costs_no_ticks_between(tmp_path):
    """Within the day a log may span, an actor seen at its start and again near its end was
    put on every tick between (430,000 of them, in several arrays) before the gap dropped
    them: now the ticks are those of its runs of samples alone."""
    import tracemalloc

    from cosim.sumo.replay import load_replay
    from cosim.world.state import TICK_S

    log = _replayed(tmp_path, [0.0, 0.2, 0.4, 86_000.0, 86_000.2]).parent / "log.fcd.xml"
    tracemalloc.start()
    try:
        replay = load_replay(log)
        peak_bytes = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    # the log's own per-tick index is 2 x 3.4 MB (its 430,000 ticks); the actor's were 18 MB more
    assert peak_bytes < 16_000_000, peak_bytes
    seen = [k for k in range(replay.n_ticks) if len(replay.actors_at((k + 1) * TICK_S).ids)]
    assert seen == [0, 1, 2, 430_000, 430_001]


NESTED_JSON = "[" * 100_000 + "]" * 100_000  # valid JSON, deeper than Python's reader goes
SHIPPED_WEIGHTS = Path(__file__).resolve().parents[1] / "agent" / "weights" / "default.pt"


@pytest.fixture(scope="module")
def road_run(tmp_path_factory) -> Path:
    """One finished `cosim run` of ROAD with idm (its report left out)."""
    folder = tmp_path_factory.mktemp("road_run")
    scenario = _road_file(folder)
    out = folder / "out"
    argv = ["run", str(scenario), "--out", str(out), "--workers", "0", "--no-report"]
    code = main(argv)
    assert code == 0
    return folder


def _copied_run(road_run: Path, tmp_path: Path) -> tuple[Path, Path]:
    shutil.copytree(road_run, tmp_path / "run")
    return tmp_path / "run" / "s.toml", tmp_path / "run" / "out"


def test_resume_runs_again_a_record_nested_past_the_reader(road_run, tmp_path, capsys):
    scenario, out = _copied_run(road_run, tmp_path)
    (out / "records" / "idm" / "road.json").write_text(NESTED_JSON)
    argv = ["run", str(scenario), "--out", str(out), "--workers", "0", "--no-report"]
    code, err = cli([*argv, "--resume"], capsys)
    assert code == 0 and "Traceback" not in err, err
    assert _records(out)["idm"]["outcome"] != "error"
    assert json.loads((out / "records" / "idm" / "road.json").read_text())["record"]


def test_a_report_leaves_out_a_trace_nested_past_the_reader(road_run, tmp_path, capsys):
    _, out = _copied_run(road_run, tmp_path)
    trace = out / "runs" / "idm" / "road" / "trace.npz"
    with np.load(trace, allow_pickle=False) as z:
        arrays = {name: z[name] for name in z.files}
    np.savez(trace, **{**arrays, "meta": np.array(NESTED_JSON)})
    code, err = cli(["report", str(out)], capsys)
    assert code == 0 and "Traceback" not in err, err
    assert "not a readable cosim trace" in (out / "report.html").read_text()


def test_ablation_labels_weights_whose_sidecar_is_nested_past_the_reader(
    road_run, tmp_path, capsys
):
    _, out = _copied_run(road_run, tmp_path)
    weights = tmp_path / "nested.pt"
    weights.write_bytes(b"")
    weights.with_suffix(".json").write_text(NESTED_JSON)
    doc = json.loads((out / "results.json").read_text())
    for record in doc["results"]:
        record.update(agent=f"chauffeurnet:{weights}", name="nudge_parked_car_1")
        record["family"] = "nudge_parked_car"
    (out / "results.json").write_text(json.dumps(doc))
    code, err = cli(["ablation", str(out)], capsys)
    assert code == 0 and "Traceback" not in err, err
    assert "chauffeurnet:nested.pt" in (out / "ablation.html").read_text()


@pytest.mark.parametrize("command", ["run", "eval-open-loop"])
def test_a_weights_sidecar_nested_past_the_reader(tmp_path, capsys, command):
    weights = tmp_path / "nested.pt"
    shutil.copyfile(SHIPPED_WEIGHTS, weights)
    weights.with_suffix(".json").write_text(NESTED_JSON)
    scenario = _road_file(tmp_path)
    out = tmp_path / "out"
    argv = ["eval-open-loop", "--weights", str(weights), "--data", str(tmp_path), "--out", str(out)]
    if command == "run":
        argv = ["run", str(scenario), "--out", str(out), "--agent", f"chauffeurnet:{weights}"]
    refused(
        argv, capsys, f"{weights.with_suffix('.json')}: not readable JSON (maximum recursion", out
    )


@pytest.mark.parametrize(
    ("kind", "expected"), [("folder", "is a folder"), ("loop", "a loop of symbolic links")]
)
def test_a_weights_sidecar_that_is_there_but_no_file(tmp_path, capsys, kind, expected):
    """A sidecar that is a folder, or a link to itself, was reported as missing."""
    weights = tmp_path / "w.pt"
    shutil.copyfile(SHIPPED_WEIGHTS, weights)
    meta = weights.with_suffix(".json")
    if kind == "folder":
        meta.mkdir()
    else:
        meta.symlink_to(meta.name)
    scenario = _road_file(tmp_path)
    out = tmp_path / "out"
    argv = ["run", str(scenario), "--out", str(out), "--agent", f"chauffeurnet:{weights}"]
    err = refused(argv, capsys, f"{weights}: w.json beside the weights is no file (", out)
    assert expected in err, err


def test_an_episode_whose_meta_is_nested_past_the_reader(tmp_path, capsys):
    data = tmp_path / "data"
    (data / "episodes").mkdir(parents=True)
    entry = {"episode": "e1", "file": "episodes/e1.npz", "split": "val", "ticks": 100}
    (data / "index.jsonl").write_text(json.dumps(entry) + "\n")
    episode = data / "episodes" / "e1.npz"
    np.savez(episode, meta=np.array(NESTED_JSON), ego=np.zeros(3))
    out = tmp_path / "out"
    argv = ["eval-open-loop", "--weights", str(SHIPPED_WEIGHTS), "--data", str(data)]
    expected = f"--data {data}: episode 'e1': {episode}: not a cosim episode file"
    refused([*argv, "--out", str(out)], capsys, expected, out)


@pytest.mark.parametrize(("first", "second"), [("c/d.py", "c_d.py"), ("c d.py", "c_d.py")])
def test_two_agents_whose_runs_would_share_one_folder(tmp_path, capsys, first, second):
    """Both ran into runs/_..._c_d.py_Duck/road: the second's record, trace and picture
    replaced the first's (and with workers both SUMOs wrote there at once)."""
    for name in (first, second):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(BENCH_POLICIES)
    scenario = _road_file(tmp_path)
    out = tmp_path / "out"
    agents = f"{tmp_path / first}:Duck,{tmp_path / second}:Duck"
    argv = ["run", str(scenario), "--out", str(out), "--workers", "0", "--agent", agents]
    expected = (
        f"{scenario}: agents '{tmp_path / first}:Duck' and '{tmp_path / second}:Duck' would "
        "share the run folder, record and picture of 'road'"
    )
    refused(argv, capsys, expected, out)


def test_generate_stops_when_the_net_holds_no_more_routes(tmp_path):
    """signalized_intersection holds 12 routes through its signal; 10,000 asked for made 400
    tries for each (about half an hour here) before it said so."""
    out = tmp_path / "many.toml"
    argv = [sys.executable, "-m", "cosim.cli", "generate", net("signalized_intersection")]
    argv += ["--count", "10000", "--no-expert-check", "--out", str(out)]
    env = {**os.environ, "PYTHONPATH": str(REPO_ROOT)}  # this checkout's cosim
    done = subprocess.run(argv, capture_output=True, text=True, env=env, timeout=60, check=False)
    assert done.returncode == 2, done.stderr
    assert "found 12 of 10000 routes through signals" in done.stderr
    assert "Traceback" not in done.stderr and not out.exists()


def _broken_link(tmp_path: Path, kind: str) -> Path:
    """A symbolic link where an output folder goes: a loop of two links, or one to nothing."""
    link = tmp_path / "outlink"
    if kind == "loop":
        (tmp_path / "other").symlink_to(link)
        link.symlink_to(tmp_path / "other")
    else:
        link.symlink_to(tmp_path / "gone" / "away")
    return link


@pytest.mark.parametrize("kind", ["loop", "to_nothing"])
@pytest.mark.parametrize("command", ["run", "render", "junit", "generate", "datagen"])
def test_an_output_through_a_broken_symbolic_link(tmp_path, capsys, command, kind):
    """A loop ended run, render and generate with a RuntimeError traceback; either kind
    ended datagen with a FileExistsError, and a --junit below one failed after the runs."""
    link = _broken_link(tmp_path, kind)
    scenario = _road_file(tmp_path)
    out = link / "sub" if kind == "loop" and command == "run" else link
    argv = {
        "run": ["run", str(scenario), "--out", str(out), "--check"],
        "render": ["render", str(scenario), "--only", "road", "--tick", "1", "--out", str(out)],
        "junit": ["run", str(scenario), "--out", str(tmp_path / "o"), "--junit", str(out / "j")],
        "generate": ["generate", net("signalized_intersection"), "--count", "1"],
        "datagen": ["datagen", "--out", str(out), "--episodes", "1"],
    }[command]
    if command == "generate":
        argv += ["--out", str(out / "g.toml")]
    if command == "junit":
        argv += ["--check"]
    expected = {"loop": "loop", "to_nothing": "a symbolic link to nothing"}[kind]
    refused(argv, capsys, expected)
    assert not (tmp_path / "o").exists() and not (tmp_path / "gone").exists()


def _closed_port() -> int:
    """A local TCP port nothing listens on (bound, then let go)."""
    import socket

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


@pytest.mark.parametrize("scheme", ["", "ray://"])
def test_a_ray_address_where_no_cluster_answers(tmp_path, capsys, scheme):
    """Ray's client waited minutes for the cluster (and results.json was written first) before
    it failed with a ConnectionError traceback."""
    scenario = _road_file(tmp_path)
    out = tmp_path / "out"
    address = f"{scheme}127.0.0.1:{_closed_port()}"
    argv = ["run", str(scenario), "--out", str(out), "--workers", "1", "--ray", address]
    expected = f"--ray {address}: no Ray cluster there: nothing accepts a connection at 127.0.0.1:"
    refused(argv, capsys, expected, out)


@contextlib.contextmanager
def _listening(answer: bytes | None):
    """A local TCP port that accepts connections and answers each with `answer` once the
    client has spoken (None: never answers); yields the port."""
    import socket
    import threading

    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(4)
    held: list[socket.socket] = []

    def serve() -> None:
        while True:
            try:
                connection, _ = server.accept()
            except OSError:  # the server closed
                return
            held.append(connection)  # kept open: a service that says nothing
            if answer is not None:
                connection.recv(64)
                connection.sendall(answer)

    threading.Thread(target=serve, daemon=True).start()
    try:
        yield server.getsockname()[1]
    finally:
        server.close()
        for connection in held:
            connection.close()


def test_a_ray_address_where_another_service_listens(tmp_path, capsys):
    """A port that accepts connections but is no Ray cluster: Ray's client retried for minutes,
    results.json already written, then a ConnectionError traceback."""
    scenario = _road_file(tmp_path)
    out = tmp_path / "out"
    with _listening(None) as port:
        address = f"127.0.0.1:{port}"
        argv = ["run", str(scenario), "--out", str(out), "--workers", "1", "--ray", address]
        expected = f"--ray {address}: no Ray cluster there: {address} accepts a connection but "
        refused([*argv, "--check"], capsys, expected + "gives no gRPC answer within 5 s", out)


def test_a_grpc_answer_is_taken_for_a_cluster():
    """What a gRPC server (Ray's GCS among them) says first: an HTTP/2 SETTINGS frame."""
    from cosim.suite.ray_pool import unreachable_problem

    settings = bytes([0, 0, 0, 0x04, 0, 0, 0, 0, 0])
    with _listening(settings) as port:
        assert unreachable_problem(f"127.0.0.1:{port}") is None
        assert unreachable_problem(f"ray://127.0.0.1:{port}") is None
    with _listening(b"HTTP/1.1 400 Bad Request\r\n\r\n") as port:
        assert "gives no gRPC answer" in unreachable_problem(f"127.0.0.1:{port}")
