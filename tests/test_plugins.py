"""Users' own policies: the public API, references (FILE.py:ATTR, package.module:ATTR), the
`cosim.agents` entry points, bad references refused before anything runs, and failing policies
that end their own run as an `error` naming them while the suite goes on."""

from __future__ import annotations

import ast
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import net
from test_bad_inputs import cli, refused, run_args

import cosim
from cosim.paths import REPO_ROOT
from cosim.policy.agents import AgentSpec, factory_for, registered_names
from cosim.policy.plugins import entry_points

ROAD = f"""
[[scenario]]
name = "road"
net = "{net("straight_road")}"
ego = {{ edges = ["road"], depart_pos_m = 10.0, depart_speed_mps = 8.0 }}
duration_s = 4.0
"""

# Policies as a user writes them: duck-typed (no cosim base class), reading only the route.
POLICIES = """
from pathlib import Path

import numpy as np
from cosim import AgentFactory, Trajectory

CONSTANT = 3


class Steady:
    name = "steady"

    def reset(self, context):
        self.route = context.route
        self.speed_mps = float(context.agent_options.get("speed_mps", 8.0))

    def waypoints(self, obs):
        s, _, _ = self.route.project(obs.ego.xy_m)
        ahead = s + self.speed_mps * 0.2 * np.arange(1, 11)
        xy = np.array([self.route.point_at(a) for a in ahead])
        heading = np.array([self.route.heading_at(a) for a in ahead])
        return xy, heading, np.full(10, self.speed_mps)

    def act(self, obs):
        return Trajectory(*self.waypoints(obs), 0.2)


class Raises(Steady):
    def act(self, obs):
        return 1 / 0


class NanXY(Steady):
    def act(self, obs):
        xy, heading, speed = self.waypoints(obs)
        xy[3, 0] = np.nan
        return Trajectory(xy, heading, speed, 0.2)


class ShortHeading(Steady):
    def act(self, obs):
        xy, heading, speed = self.waypoints(obs)
        return Trajectory(xy, heading[:9], speed, 0.2)


class ZeroDt(Steady):
    def act(self, obs):
        return Trajectory(*self.waypoints(obs), 0.0)


class NoTrajectory(Steady):
    def act(self, obs):
        return None


class NotATrajectory(Steady):
    def act(self, obs):
        return list(self.waypoints(obs))


class BadReset(Steady):
    def reset(self, context):
        raise KeyError("map")


class Exploding:
    def __init__(self):
        raise RuntimeError("no licence for this agent")


def make_nothing():
    return 3


class FromWeights(Steady):
    # a learned policy in miniature: its speed is in its weights file

    def __init__(self, weights):
        self.weights_speed_mps = float(Path(weights).read_text())

    def reset(self, context):
        super().reset(context)
        self.speed_mps = self.weights_speed_mps


WEIGHTED = AgentFactory(make=FromWeights)
"""


@pytest.fixture
def policies(tmp_path: Path) -> Path:
    path = tmp_path / "policies.py"
    path.write_text(POLICIES)
    return path


@pytest.fixture
def fresh_entry_points():
    entry_points.cache_clear()
    yield
    entry_points.cache_clear()


def _records(out: Path) -> dict[str, dict]:
    return {r["agent"]: r for r in json.loads((out / "results.json").read_text())["results"]}


PROBE = """
import json, sys
watch = {"agent", "torch", "libsumo"}
import cosim
cosim.Policy, cosim.Trajectory, cosim.RoadMap, cosim.EgoRoute
api = sorted(watch & set(sys.modules))
import cosim.suite.run, cosim.suite.execute, cosim.results.render
from cosim.policy.agents import AgentSpec, make_policy, registered_names
assert "chauffeurnet" in registered_names()
make_policy(AgentSpec.parse("idm"))
print(json.dumps([api, sorted(watch & set(sys.modules))]))
"""


def test_the_public_api_is_at_the_top_and_a_run_needs_no_learned_agent() -> None:
    from cosim import Observation, Policy, ScenarioContext, Trajectory

    assert list(Trajectory.__dataclass_fields__) == ["xy_m", "heading_rad", "speed_mps", "dt_s"]
    assert list(Observation.__dataclass_fields__) == ["snapshot", "ego", "history"]
    assert {"name", "roadmap", "route", "seed", "agent_options", "ego_dims", "ablation"} <= set(
        ScenarioContext.__dataclass_fields__
    )
    assert callable(Policy.act) and callable(Policy.reset)
    for name in cosim.__all__:
        assert getattr(cosim, name) is not None, name
    # A fresh interpreter: the API loads neither SUMO nor torch; a run's modules and the
    # registry (which knows chauffeurnet by its entry point) never load the `agent` package.
    done = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True)
    api, run = json.loads(done.stdout)
    assert api == [] and run == ["libsumo"]
    for path in [
        *(REPO_ROOT / "cosim" / "policy" / "agents").glob("*.py"),
        REPO_ROOT / "cosim" / "policy" / "plugins.py",
    ]:
        for node in ast.walk(ast.parse(path.read_text())):
            names = [node.module or ""] if isinstance(node, ast.ImportFrom) else []
            names += [a.name for a in node.names] if isinstance(node, ast.Import) else []
            assert all(n.split(".")[0] != "agent" for n in names), f"{path}:{node.lineno}"


def test_chauffeurnet_is_found_through_its_entry_point() -> None:
    from agent.plugin import CHAUFFEURNET

    assert entry_points()["chauffeurnet"] == "agent.plugin:CHAUFFEURNET"
    assert factory_for(AgentSpec.parse("chauffeurnet:w.pt")) is CHAUFFEURNET
    assert CHAUFFEURNET.options is not None  # its agent_options are checked (docs/policy.md)


@pytest.mark.parametrize(
    ("text", "name", "weights"),
    [
        ("idm", "idm", None),
        ("chauffeurnet:weights/m4.pt", "chauffeurnet", "weights/m4.pt"),
        ("my/dir/policy.py:Steady", "my/dir/policy.py:Steady", None),
        ("mypackage.agents:make", "mypackage.agents:make", None),
    ],
)
def test_agent_texts_are_names_with_weights_or_references(text, name, weights) -> None:
    assert AgentSpec.parse(text) == AgentSpec(name, weights)


def test_readme_example_is_the_shipped_file_and_stops_at_a_red_light(tmp_path, capsys) -> None:
    example = REPO_ROOT / "examples" / "route_follower.py"
    readme = (REPO_ROOT / "README.md").read_text()
    block = re.search(r"<!-- examples/route_follower\.py -->\n```python\n(.*?)```", readme, re.S)
    assert block is not None and block.group(1) == example.read_text()
    assert len(example.read_text().splitlines()) <= 25
    argv = [
        "run",
        str(REPO_ROOT / "scenarios.toml"),
        "--only",
        "red_light_west__depart_speed_mps-10.0",
    ]
    argv += ["--agent", f"{example}:RouteFollower", "--workers", "0", "--out", str(tmp_path)]
    assert main_status(argv + ["--no-report"]) == 0, capsys.readouterr().err
    (record,) = _records(tmp_path).values()
    assert record["outcome"] == "passes" and record["metrics"]["red_light_violations"] == 0


def main_status(argv: list[str]) -> int:
    from cosim.cli import main

    return main(argv)


def test_a_scenario_names_a_policy_file_relative_to_itself(write_toml, policies, tmp_path):
    own = 'agent = "policies.py:Steady"\nagent_options = { speed_mps = 3.0 }\nduration_s'
    path = write_toml(ROAD.replace("duration_s", own))  # beside policies.py
    assert main_status(run_args(path, tmp_path, "--workers", "0")) == 0
    (record,) = _records(tmp_path / "out").values()
    assert record["agent"] == f"{policies}:Steady"
    assert record["outcome"] == "timeout" and record["metrics"]["collisions"] == 0
    # its options reached it: it slowed from 8 to 3 m/s (at 8 m/s it would cover 32 m)
    assert 12.0 < record["metrics"]["progress_m"] < 25.0


def test_weights_reach_a_reference_to_an_agent_factory(write_toml, policies, tmp_path, monkeypatch):
    slow = policies.parent / "slow.txt"
    slow.write_text("3.0")
    own = 'agent = "policies.py:WEIGHTED"\nweights = "slow.txt"\nduration_s'
    path = write_toml(ROAD.replace("duration_s", own))  # both files beside it
    assert main_status(run_args(path, tmp_path, "--workers", "0")) == 0
    (record,) = _records(tmp_path / "out").values()
    assert record["agent"] == f"{policies}:WEIGHTED:{slow}"
    assert 12.0 < record["metrics"]["progress_m"] < 25.0  # 3 m/s, not Steady's 8 m/s
    # the command line's REF:WEIGHTS, relative to the cwd
    monkeypatch.chdir(policies.parent)
    argv = ["run", str(path), "--agent", "policies.py:WEIGHTED:slow.txt", "--no-report"]
    assert main_status([*argv, "--out", str(tmp_path / "cli"), "--workers", "0"]) == 0
    assert _records(tmp_path / "cli")[f"{policies}:WEIGHTED:{slow}"]["metrics"] == record["metrics"]


def test_weights_for_a_policy_that_takes_none_are_refused(write_toml, policies, tmp_path, capsys):
    (policies.parent / "w.pt").write_bytes(b"not for Steady")
    own = 'agent = "policies.py:Steady"\nweights = "w.pt"\nduration_s'
    path = write_toml(ROAD.replace("duration_s", own))
    expected = f"{path}: scenario 'road': weights: agent '{policies}:Steady': takes no weights"
    for extra in ([], ["--check"]):
        err = refused(run_args(path, tmp_path, *extra), capsys, expected, tmp_path / "out")
        assert "('Steady' is a class called with no arguments" in err
        assert "cosim.AgentFactory" in err


def test_a_package_module_reference_runs(write_toml, tmp_path, monkeypatch):
    package = tmp_path / "site" / "userpolicies"
    package.mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "steady.py").write_text(POLICIES)
    monkeypatch.syspath_prepend(str(tmp_path / "site"))
    argv = run_args(write_toml(ROAD), tmp_path, "--agent", "userpolicies.steady:Steady")
    assert main_status([*argv, "--workers", "0"]) == 0
    assert _records(tmp_path / "out")["userpolicies.steady:Steady"]["outcome"] != "error"


def test_an_installed_package_registers_a_name_through_the_entry_point_group(
    write_toml, tmp_path, monkeypatch, fresh_entry_points
):
    # What `pip install` of a package declaring [project.entry-points."cosim.agents"] leaves
    # on sys.path: a dist-info folder whose entry_points.txt importlib.metadata reads.
    site = tmp_path / "site"
    dist = site / "user_agents-1.0.dist-info"
    dist.mkdir(parents=True)
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: user-agents\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text("[cosim.agents]\nsteady = user_agents_mod:Steady\n")
    (site / "user_agents_mod.py").write_text(POLICIES)
    monkeypatch.syspath_prepend(str(site))
    entry_points.cache_clear()
    assert "steady" in registered_names()
    argv = run_args(write_toml(ROAD), tmp_path, "--agent", "steady,idm", "--workers", "0")
    assert main_status(argv) == 0
    records = _records(tmp_path / "out")
    assert records["steady"]["outcome"] != "error" and records["idm"]["outcome"] != "error"


@pytest.mark.parametrize(
    ("ref", "expected"),
    [
        ("missing.py:Steady", "file not found: "),
        ("policies.py:Nobody", "defines no 'Nobody'"),
        ("policies.py:CONSTANT", "'CONSTANT' in "),
        ("broken.py:Steady", "failed: SyntaxError"),
        ("no_such_package.policies:Steady", "cannot import module 'no_such_package.policies'"),
        ("policies.py:make_nothing", "made a int, not a Policy"),
        ("policies.py:Exploding", "failed: RuntimeError: no licence for this agent"),
    ],
)
def test_a_bad_reference_is_refused_before_anything_runs(
    ref, expected, write_toml, policies, tmp_path, capsys, monkeypatch
):
    (policies.parent / "broken.py").write_text("class Steady(:\n")
    monkeypatch.chdir(policies.parent)  # command-line files are relative to the cwd
    err = refused(
        run_args(write_toml(ROAD), tmp_path, "--agent", ref), capsys, expected, tmp_path / "out"
    )
    assert ref.split(":")[0] in err  # the message names the reference


def test_failing_policies_end_their_own_run_as_an_error_naming_them(
    write_toml, policies, tmp_path, capsys
):
    why = {
        "Raises": "raised in act: ZeroDivisionError: division by zero",
        "NanXY": "returned a bad trajectory: xy_m holds non-finite values",
        "ShortHeading": "returned a bad trajectory: heading_rad has shape (9,), expected (10,)",
        "ZeroDt": "returned a bad trajectory: dt_s is 0.0, expected a positive number",
        "NoTrajectory": "returned no trajectory",
        "NotATrajectory": "returned a list, expected a cosim.Trajectory",
        "BadReset": "raised in reset: KeyError: 'map'",
    }
    agents = ",".join([*(f"{policies}:{name}" for name in why), "idm"])
    code, _ = cli(run_args(write_toml(ROAD), tmp_path, "--agent", agents, "--workers", "0"), capsys)
    assert code == 1  # the suite ran to its end: failed expectations, not a crash
    records = _records(tmp_path / "out")
    for name, reason in why.items():
        record = records[f"{policies}:{name}"]
        assert record["outcome"] == "error"
        assert f"agent '{policies}:{name}' {reason}" in record["error"], record["error"]
        if name in ("Raises", "BadReset"):  # placed where the policy raised
            assert "(at policies.py:" in record["error"]
    assert records["idm"]["outcome"] != "error" and records["idm"]["expectations_met"]


def test_a_changed_policy_file_is_a_changed_job_for_resume(write_toml, policies) -> None:
    from cosim.scenario.variations import load_scenarios
    from cosim.suite.execute import Job
    from cosim.suite.run import job_key

    variation = load_scenarios(write_toml(ROAD))[0]
    job = Job(variation, AgentSpec.parse(f"{policies}:Steady"), policies.parent / "out")
    before = job_key(job)
    assert job_key(job) == before
    policies.write_text(POLICIES.replace("0.2 * np.arange", "0.2 * 1.0 * np.arange"))
    assert job_key(job) != before  # --resume runs it again
