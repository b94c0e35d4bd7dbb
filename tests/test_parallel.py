"""Scale-out of `cosim run`: worker faults, resume after a kill, identical results everywhere.

Real SUMO runs on the shipped nets; faults are injected through the test-only COSIM_FAULT_INJECT.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
from conftest import net

from cosim.cli.command_line import build_parser
from cosim.results.results_file import strip_timing
from cosim.suite.local_pool import FAULT_ENV, parse_faults
from cosim.suite.run import reusable_record, write_record

SPEEDS = [4.0, 6.0, 8.0, 10.0, 12.0]
SUITE = f"""
[defaults]
duration_s = 5.0
agent = "idm"

[[scenario]]
name = "straight"
net = "{net("two_way_stop_straight")}"
ego = {{ edges = ["main0", "main1", "main2"] }}
vary = {{ "ego.depart_speed_mps" = {SPEEDS} }}

[[scenario]]
name = "signal"
net = "{net("signalized_intersection")}"
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_speed_mps = 8.0 }}

[[scenario]]
name = "curves"
net = "{net("curves")}"
ego = {{ edges = ["lead_in", "r30", "s1"], depart_speed_mps = 6.0 }}
"""
N_JOBS = len(SPEEDS) + 2


def straight(speed: float) -> str:
    return f"straight__depart_speed_mps-{speed}"


@pytest.fixture
def suite(tmp_path: Path) -> Path:
    path = tmp_path / "suite.toml"
    path.write_text(SUITE)
    return path


def run_cosim(*argv: str | Path) -> int:
    from cosim.suite.run import run_suite_command

    args = ["run", *map(str, argv), "--no-report"]
    return run_suite_command(build_parser().parse_args(args))


def results(out: Path) -> dict[str, Any]:
    return json.loads((out / "results.json").read_text())


def by_name(doc: dict[str, Any]) -> dict[str, dict[str, Any]]:
    return {r["name"]: r for r in doc["results"]}


def record_files(out: Path) -> dict[Path, tuple[int, str]]:
    return {p: (p.stat().st_mtime_ns, p.read_text()) for p in (out / "records").rglob("*.json")}


def children_of(pid: int) -> set[int]:
    found = set()
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            found.add(int(stat.parent.name))
    return found


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def assert_all_gone(pids: set[int], within_s: float = 10.0) -> None:
    end = time.monotonic() + within_s
    while any(alive(p) for p in pids) and time.monotonic() < end:
        time.sleep(0.05)
    assert not [p for p in pids if alive(p)], "worker processes outlived the run"


def start_cosim(suite: Path, out: Path, *extra: str) -> subprocess.Popen:
    args = [
        sys.executable,
        "-m",
        "cosim.cli",
        "run",
        str(suite),
        "--out",
        str(out),
        "--no-report",
    ]
    args += extra
    # As from a terminal: a test session started in the background (`cmd &` in a script,
    # nohup) has SIGINT ignored, and the run would inherit that and finish under the Ctrl-C.
    return subprocess.Popen(
        args,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )


def watch(
    proc: subprocess.Popen, out: Path, stop_after_records: int | None = None
) -> tuple[int, set[int]]:
    """Parse results.json over and over while the run goes (it must always be valid JSON);
    return how many versions were seen and the run's worker pids seen on the way."""
    versions, workers = 0, set()
    last = None
    while proc.poll() is None:
        workers |= children_of(proc.pid)
        try:
            text = (out / "results.json").read_text()
        except FileNotFoundError:
            continue
        doc = json.loads(text)  # a half-written file fails here
        assert doc["summary"]["variations"] == len(doc["results"])
        if text != last:
            versions, last = versions + 1, text
        if stop_after_records is not None and len(doc["results"]) >= stop_after_records:
            break
        time.sleep(0.01)
    return versions, workers


def test_fault_spec_is_strict() -> None:
    assert parse_faults("a=segv, b.c=hang") == {"a": "segv", "b.c": "hang"}
    assert parse_faults(None) == {} == parse_faults("")
    for bad in ("a", "a=explode", "=segv"):
        with pytest.raises(ValueError, match=FAULT_ENV):
            parse_faults(bad)


def test_missing_ray_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    from cosim.scenario.tomlschema import ConfigError
    from cosim.suite.ray_pool import import_ray

    monkeypatch.setitem(sys.modules, "ray", None)  # what an environment without Ray gives
    with pytest.raises(ConfigError, match=r"cosim\[ray\]"):
        import_ray()


@pytest.mark.slow
def test_dead_hung_and_raising_workers_fail_only_their_variation(
    suite: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    faults = {straight(4.0): "segv", straight(6.0): "raise", "signal": "hang"}
    monkeypatch.setenv(FAULT_ENV, ",".join(f"{k}={v}" for k, v in faults.items()))
    out = tmp_path / "out"
    rc = run_cosim(suite, "--out", out, "--workers", "2", "--variation-timeout", "5")
    assert rc == 1  # error records do not meet expectations
    got = by_name(results(out))
    assert set(got) == {straight(s) for s in SPEEDS} | {"signal", "curves"}
    assert got[straight(4.0)]["error"] == "worker killed by signal SIGSEGV"
    assert got[straight(6.0)]["error"] == "worker raised RuntimeError: injected fault"
    assert got["signal"]["error"] == "timed out after 5 s"
    for name in faults:
        assert got[name]["outcome"] == "error"
        assert got[name]["sumo_log_tail"], "an error record carries SUMO's log tail"
    for name in set(got) - set(faults):
        assert got[name]["outcome"] != "error", got[name].get("error")
        assert got[name]["metrics"]["progress_m"] > 0


def test_resume_reuses_only_matching_completed_records(suite: Path, tmp_path: Path) -> None:
    from cosim.scenario.variations import load_scenarios
    from cosim.suite.run import job_key, plan_jobs

    jobs = plan_jobs(load_scenarios(suite), None, tmp_path / "out", None)
    done = {"name": jobs[0].variation.name, "agent": "idm", "outcome": "passes"}
    write_record(jobs[0], job_key(jobs[0]), done)
    assert reusable_record(jobs[0], job_key(jobs[0])) == done
    assert reusable_record(jobs[0], "another key") is None
    assert job_key(jobs[0]) != job_key(jobs[1])
    write_record(jobs[0], job_key(jobs[0]), {**done, "outcome": "error"})
    assert reusable_record(jobs[0], job_key(jobs[0])) is None


@dataclass(frozen=True)
class Interrupted:
    """One suite run three times: Ctrl-C, then --resume killed by SIGKILL, then --resume."""

    suite: Path
    out: Path
    sigint_rc: int
    workers_left_after: dict[str, list[int]]  # signal -> worker pids still alive after it
    records_after: dict[str, dict[Path, tuple[int, str]]]  # run -> {record: (mtime_ns, text)}
    results_after: dict[str, int]  # run -> number of results in results.json
    versions_seen: int  # distinct results.json versions parsed while the runs were going
    final_rc: int


def _run_until(suite: Path, out: Path, stop_at: int, sig: int, *extra: str) -> tuple:
    proc = start_cosim(suite, out, *extra)
    try:
        versions, workers = watch(proc, out, stop_after_records=stop_at)
        workers |= children_of(proc.pid)
        proc.send_signal(sig)
        rc = proc.wait(30)
    finally:
        proc.kill()
    return rc, versions, workers


@pytest.fixture(scope="module")
def interrupted(tmp_path_factory: pytest.TempPathFactory) -> Interrupted:
    root = tmp_path_factory.mktemp("interrupted")
    suite, out = root / "suite.toml", root / "out"
    suite.write_text(SUITE)
    records, counts, left = {}, {}, {}
    sigint_rc, v1, workers = _run_until(suite, out, 1, signal.SIGINT, "--workers", "1")
    assert workers, "the run had worker processes"
    assert_all_gone(workers, within_s=2.0)  # multiprocessing's helper exits when cosim does
    left["SIGINT"] = [p for p in workers if alive(p)]
    records["sigint"], counts["sigint"] = record_files(out), len(results(out)["results"])
    stop_at = counts["sigint"] + 2
    _, v2, workers = _run_until(suite, out, stop_at, signal.SIGKILL, "--workers", "2", "--resume")
    assert_all_gone(workers)  # the kernel kills them with their parent (PR_SET_PDEATHSIG)
    left["SIGKILL"] = [p for p in workers if alive(p)]
    records["sigkill"], counts["sigkill"] = record_files(out), len(results(out)["results"])
    proc = start_cosim(suite, out, "--workers", "2", "--resume")
    v3, _ = watch(proc, out)
    final_rc = proc.wait(60)
    records["final"], counts["final"] = record_files(out), len(results(out)["results"])
    return Interrupted(suite, out, sigint_rc, left, records, counts, v1 + v2 + v3, final_rc)


@pytest.mark.slow
def test_ctrl_c_stops_the_workers_and_keeps_what_finished(interrupted: Interrupted) -> None:
    assert interrupted.sigint_rc == 130
    assert interrupted.workers_left_after["SIGINT"] == []
    n = interrupted.results_after["sigint"]
    assert 1 <= n < N_JOBS, "interrupt the run while it is going"
    assert len(interrupted.records_after["sigint"]) == n


def test_a_sigkilled_run_resumes_without_losing_or_rerunning_anything(
    interrupted: Interrupted,
) -> None:
    assert interrupted.workers_left_after["SIGKILL"] == []
    assert interrupted.final_rc in (0, 1)  # 1: some expectation not met, not a failure to run
    stages = ["sigint", "sigkill", "final"]
    for earlier, later in zip(stages, stages[1:], strict=False):
        before, after = interrupted.records_after[earlier], interrupted.records_after[later]
        assert len(after) > len(before)
        for path, stamp in before.items():
            assert after[path] == stamp, f"{path.name} was run again after {earlier}"
    assert len(interrupted.records_after["sigkill"]) < N_JOBS
    assert interrupted.results_after["final"] == N_JOBS == len(interrupted.records_after["final"])
    doc = results(interrupted.out)
    assert doc["summary"]["variations"] == N_JOBS
    assert all(r["outcome"] != "error" for r in doc["results"])


@pytest.mark.slow
def test_results_json_is_valid_at_every_moment(interrupted: Interrupted) -> None:
    # watch() parsed every version it saw while the three runs were writing
    assert interrupted.versions_seen >= 3


@pytest.mark.slow
def test_results_are_identical_for_one_worker_two_workers_and_ray(
    interrupted: Interrupted, tmp_path: Path
) -> None:
    """Two workers, interrupted and resumed twice, give the same document as one worker."""
    runs = {"1 worker": ["--workers", "1"]}
    try:
        import ray  # noqa: F401
    except ImportError:
        ray_missing = True
    else:
        ray_missing = False
        runs["ray"] = ["--workers", "2", "--ray"]
    reference = json.dumps(strip_timing(results(interrupted.out)))
    for label, argv in runs.items():
        out = tmp_path / label.replace(" ", "_")
        run_cosim(interrupted.suite, "--out", out, *argv)
        assert json.dumps(strip_timing(results(out))) == reference, f"{label} differs"
    if ray_missing:
        pytest.skip("ray is not installed (pip install 'cosim[ray]'): Ray run not compared")
