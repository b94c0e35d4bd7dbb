"""`cosim run`: load, validate everything, run every (variation, agent), write results.

Each finished job is kept as OUT/records/<agent>/<variation>.json (atomic write) and results.json
is re-assembled from them after every job, so a run killed at any moment loses no completed job
and `--resume` re-runs only what is missing, changed (job key) or ended in `error`.
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import json
import os
import re
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

import cosim
from cosim.policy.agents import AgentSpec, UnknownAgentError, check_known, scenario_agent
from cosim.results.finish import check_baseline, finish_run
from cosim.results.record import RunRecord, picture_file
from cosim.results.regression import record_problem
from cosim.results.report import REPORT_FILE
from cosim.results.results_file import RESULTS_FILE, atomic_write_text, write_results
from cosim.scenario.tomlschema import ConfigError, resolved, shown_path
from cosim.scenario.validate import check_outputs, same_file, validate_variation
from cosim.scenario.variations import Variation, load_scenarios
from cosim.suite.execute import Job, run_job
from cosim.sumo.replay import lights_path_for, vtypes_path_for
from cosim.sumo.session import sumo_version

Runner = Callable[[list[Job], Callable[[dict[str, Any]], None]], None]
RECORDS_DIR = "records"
RECORD_SCHEMA = "cosim.record/1"


def parse_agents(text: str | None) -> list[AgentSpec] | None:
    """--agent AGENT[,AGENT...]: each NAME[:WEIGHTS], FILE.py:ATTR or package.module:ATTR
    known, each once."""
    if text is None:
        return None
    specs = []
    for part in text.split(","):
        if part.strip().endswith(":"):  # parsed alone, it would drop the weights it names
            raise ConfigError(
                f"--agent {shown_path(text)}: {shown_path(part.strip())!r} names no weights "
                "file after ':' (give NAME:WEIGHTS, or NAME alone for its default weights)"
            )
        # files named on the command line (weights, a policy's .py) are relative to the cwd
        spec = AgentSpec.parse(part).resolved(Path.cwd())
        try:
            check_known(spec)  # a reference is imported now: its errors come before any run
        except UnknownAgentError as exc:
            raise ConfigError(f"--agent {shown_path(text)}: {exc}") from exc
        if spec in specs:
            raise ConfigError(f"--agent {shown_path(text)}: {spec.label} is named twice")
        specs.append(spec)
    return specs


def plan_jobs(
    variations: list[Variation],
    agents: list[AgentSpec] | None,
    out_root: Path,
    seed: int | None,
    video: bool = False,
    record_traffic: bool = False,
) -> list[Job]:
    jobs = []
    for v in variations:
        specs = agents or [scenario_agent(v)]
        jobs.extend(Job(v, spec, out_root, seed, video, record_traffic) for spec in specs)
    return jobs


def shared_run_folder(jobs: list[Job]) -> tuple[Job, Job] | None:
    """Two jobs of different agents whose runs would write one run folder (the second's
    record, trace and picture replacing the first's; with workers, both SUMOs in it at once),
    or None."""
    seen: dict[Path, Job] = {}
    for job in jobs:
        first = seen.setdefault(job.run_dir, job)
        if first.agent.label != job.agent.label:
            return first, job
    return None


def run_sequential(jobs: list[Job], on_record: Callable[[RunRecord], None]) -> None:
    for job in jobs:
        on_record(run_job(job))


def make_runner(args: argparse.Namespace) -> Runner:
    """--ray [ADDRESS] -> Ray tasks; --workers 0 -> this process (no isolation); else a pool."""
    from cosim.suite.local_pool import LocalPool, timeout_rule

    workers = getattr(args, "workers", None)
    workers = (os.cpu_count() or 1) if workers is None else workers
    timeout_for = timeout_rule(getattr(args, "variation_timeout", None))
    address = getattr(args, "ray", None)
    if address is not None:
        from cosim.suite.ray_pool import RayRunner, import_ray

        import_ray()  # a missing extra fails before anything runs
        return RayRunner(address or None, workers or os.cpu_count() or 1, timeout_for)
    if workers <= 0:
        return run_sequential
    return LocalPool(workers, timeout_for)


def _file_digest(path: Path, cache: dict[Path, str]) -> str:
    if path not in cache:
        try:
            cache[path] = hashlib.sha256(path.read_bytes()).hexdigest()
        except OSError:
            cache[path] = "missing"
    return cache[path]


def input_files(job: Job) -> list[Path]:
    """The files a job reads: its net, route files, replayed log (with its vTypes and lights),
    weights and a user's policy file."""
    v = job.variation
    files = [v.net_path, *(v.resolve(f) for f in v.scenario.traffic.route_files)]
    if v.scenario.traffic.replay is not None:
        log = v.resolve(v.scenario.traffic.replay)
        files += [log, vtypes_path_for(log), lights_path_for(log)]
    if job.agent.weights:
        files.append(Path(job.agent.weights))
    if job.agent.source_file is not None:  # a user's policy file: changed, run again
        files.append(job.agent.source_file)
    return files


def job_key(job: Job, digests: dict[Path, str] | None = None) -> str:
    """What a record depends on: the variation's full config, its input files, agent and seed."""
    digests = {} if digests is None else digests
    v = job.variation
    files = input_files(job)
    identity = {
        "job": job.key,
        "seed": job.seed,
        "scenario": dataclasses.asdict(v.scenario),
        "parameters": v.parameters,
        "files": {str(f): _file_digest(f, digests) for f in files},
        "cosim": cosim.__version__,
        "sumo": sumo_version(),
    }
    if job.record_traffic:  # a record made without its recording is no reuse for one with
        identity["record_traffic"] = True
    text = json.dumps(identity, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def record_path(job: Job) -> Path:
    return job.out_root / RECORDS_DIR / job.run_dir.parent.name / f"{job.variation.name}.json"


def write_record(job: Job, key: str, record: RunRecord) -> None:
    doc = {"schema": RECORD_SCHEMA, "job_key": key, "record": record}
    atomic_write_text(record_path(job), json.dumps(doc, indent=2) + "\n")


def reusable_record(job: Job, key: str) -> RunRecord | None:
    """The stored record of this exact job if it completed (error records are run again)."""
    if not record_path(job).is_file():  # nothing there, or a pipe whose read never ends
        return None
    try:
        doc = json.loads(record_path(job).read_text())
    except (OSError, ValueError, RecursionError):  # RecursionError: nested past the parser
        return None
    if not isinstance(doc, dict) or doc.get("schema") != RECORD_SCHEMA:
        return None
    if doc.get("job_key") != key or not isinstance(doc.get("record"), dict):
        return None
    record = doc["record"]
    if record_problem(record) is not None:  # an edited or damaged file: run it again
        return None
    if (record["name"], record["agent"]) != (job.variation.name, job.agent.label):
        return None
    return None if record.get("outcome") == "error" else record


def _baseline_kept_aside(baseline: Path | None, out: Path) -> Path | None:
    """A baseline that is this run's own results.json is copied first: the run rewrites it."""
    if baseline is None or baseline.resolve() != (out / RESULTS_FILE).resolve():
        return baseline
    kept = out / f"baseline.{RESULTS_FILE}"
    atomic_write_text(kept, baseline.read_text())
    return kept


def _prior_records(
    jobs: list[Job], keys: dict[tuple[str, str], str], resume: bool
) -> dict[tuple[str, str], dict[str, Any]]:
    """--resume: the reusable records by (name, agent). The others' files are removed, so that
    the records folder only ever holds this run's."""
    done = {}
    for job in jobs:
        name_agent = (job.variation.name, job.agent.label)
        reused = reusable_record(job, keys[name_agent]) if resume else None
        if reused is not None:
            done[name_agent] = reused
        else:
            record_path(job).unlink(missing_ok=True)
    return done


def print_summary(records: list[RunRecord], console: Console) -> None:
    table = Table(title="cosim results")
    for col in ("variation", "agent", "outcome", "expected", "progress m", "notes"):
        table.add_column(col)
    for r in sorted(records, key=lambda r: (r["name"], r["agent"])):
        ok = "[green]yes[/]" if r["expectations_met"] else "[red]no[/]"
        progress = r["metrics"].get("progress_m")
        notes = "; ".join(r.get("expectation_failures", []))[:80]
        table.add_row(
            r["name"],
            r["agent"],
            r["outcome"],
            ok,
            "" if progress is None else f"{progress:.1f}",
            notes,
        )
    console.print(table)


def planned_outputs(job: Job, report: bool = False) -> list[Path]:
    """The paths a job writes, the longest of each kind (its record and the record's temporary
    file, in its run folder, its video; with `report`, its picture)."""
    record = record_path(job)
    paths = [record, record.with_name(f".{record.name}.xxxxxxxx.tmp")]
    paths.append(job.run_dir / "random.trips.xml")
    paths += [job.video_path] if job.video_path is not None else []
    paths += [picture_file(job.out_root, job.agent.label, job.variation.name)] if report else []
    return paths


# What ray.init takes as an address: a running cluster's HOST:PORT (a bracketed IPv6 host
# too), a Ray Client ray://HOST:PORT, or auto / local.
RAY_ADDRESS = re.compile(r"auto|local|rays?://\S+|(\[[0-9A-Fa-f:.]+\]|[^\s:/\[\]]+):\d{1,5}")


def check_suite(args: argparse.Namespace) -> tuple[Path, list[Job]]:
    """Everything checked before anything is simulated or written: the scenario file and
    every variation, agents and their weights, the baseline, every output path."""
    address = getattr(args, "ray", None)
    limit_s = getattr(args, "variation_timeout", None)
    if limit_s and address is None and getattr(args, "workers", None) == 0:
        # In this process a policy that hangs cannot be stopped: the limit was silently ignored.
        raise ConfigError(
            f"--variation-timeout {limit_s:g}: needs worker processes (--workers 1 or more); "
            "with --workers 0 the runs are in this process and cannot be stopped"
        )
    port = re.search(r":(\d+)$", address or "")
    if address and (
        not RAY_ADDRESS.fullmatch(address) or (port is not None and not 0 < int(port[1]) < 65536)
    ):  # Ray itself says so only after the start
        raise ConfigError(
            f"--ray {shown_path(address)}: expected HOST:PORT (PORT in 1..65535), "
            "ray://HOST:PORT, auto or local (or no address: a local Ray instance)"
        )
    if address:
        from cosim.suite.ray_pool import unreachable_problem

        problem = unreachable_problem(address)
        if problem:
            raise ConfigError(
                f"--ray {shown_path(address)}: no Ray cluster there: {problem} (start one with "
                "`ray start --head`, or give --ray no address for a local instance)"
            )
    source = resolved(args.scenarios, "scenario file")
    agents = parse_agents(args.agent)
    variations = load_scenarios(source, only=args.only)
    if not variations:
        raise ConfigError(f"{source}: no variation matches --only {' '.join(args.only)}")
    record = getattr(args, "record_traffic", False)
    out_root = resolved(args.out, "--out")
    jobs = plan_jobs(variations, agents, out_root, args.seed, args.video, record)
    shared = shared_run_folder(jobs)
    if shared is not None:
        first, second = shared
        raise ConfigError(
            f"{source}: agents {first.agent.label!r} and {second.agent.label!r} would share the "
            f"run folder, record and picture of {first.variation.name!r} "
            f"({shown_path(first.run_dir, 100)}): their names differ only where a folder name "
            "cannot hold them (each run of characters other than letters, digits, '_', '-' and "
            "'.' becomes '_'): rename one of their files"
        )
    for job in jobs:  # everything is checked before anything is simulated
        validate_variation(job.variation, [job.agent], source)
    check_baseline(getattr(args, "baseline", None))
    report = not getattr(args, "no_report", True)
    outputs = [p for job in jobs for p in planned_outputs(job, report)]
    outputs += [args.out / RESULTS_FILE] + ([args.out / REPORT_FILE] if report else [])
    junit = getattr(args, "junit", None)
    check_outputs(args.out, "--out", outputs, junit)
    if junit is not None:  # written last: it would replace a file the run reads or writes
        baseline = getattr(args, "baseline", None)
        taken = [source, *([baseline] if baseline else [])]
        taken += [f for job in jobs for f in input_files(job)] + outputs
        taken += [Path(j.agent.weights).with_suffix(".json") for j in jobs if j.agent.weights]
        clash = next((f for f in taken if same_file(junit, f)), None)
        if clash is not None:
            raise ConfigError(
                f"--junit {shown_path(junit, 100)}: {shown_path(clash, 100)} is a file the run "
                "reads or writes: name another file"
            )
        problem = output_tree_problem(junit, args.out, outputs, [job.run_dir for job in jobs])
        if problem:
            raise ConfigError(f"--junit {shown_path(junit, 100)}: {problem}: name another file")
    return source, jobs


def output_tree_problem(
    junit: Path, out: Path, outputs: list[Path], run_dirs: list[Path]
) -> str | None:
    """Why the JUnit file, written after every run, would meet the run's own tree under OUT: a
    folder the run makes (OUT itself, its runs and records folders), a name inside a run
    folder (the run's own files), or a name below a file the run writes; or None."""
    mine = Path(os.path.realpath(junit))  # realpath: never raises, a symlink loop included
    root = Path(os.path.realpath(out))
    folders = {root}
    for path in outputs:
        real = Path(os.path.realpath(path))
        if real in mine.parents:
            return f"{shown_path(path, 100)} is a file the run writes, not a folder"
        folders.update(p for p in real.parents if p == root or root in p.parents)
    if mine in folders:
        return "names a folder the run makes"
    for run_dir in run_dirs:
        real = Path(os.path.realpath(run_dir))
        if mine == real or real in mine.parents:
            return f"inside the run folder {shown_path(run_dir, 100)}, which holds the run's files"
    return None


def run_suite_command(args: argparse.Namespace, runner: Runner | None = None) -> int:
    source, jobs = check_suite(args)
    if getattr(args, "check", False):
        n = len({j.variation.name for j in jobs})
        print(f"{source}: {n} variation(s), {len(jobs)} job(s): valid (nothing was run)")
        return 0
    baseline = _baseline_kept_aside(getattr(args, "baseline", None), args.out)
    chosen = runner or make_runner(args)
    header = {
        "scenario_file": str(source),
        "sumo_version": sumo_version(),
        "seed_override": args.seed,
    }
    digests: dict[Path, str] = {}
    keys = {(j.variation.name, j.agent.label): job_key(j, digests) for j in jobs}
    done = _prior_records(jobs, keys, resume=getattr(args, "resume", False))
    todo = [j for j in jobs if (j.variation.name, j.agent.label) not in done]
    by_name_agent = {(j.variation.name, j.agent.label): j for j in todo}
    write_results(args.out, list(done.values()), header)
    console = Console(stderr=True)
    with Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=console,
        transient=True,
        refresh_per_second=2,  # its redraws take CPU from the workers on a small machine
    ) as progress:
        task = progress.add_task("running", total=len(jobs), completed=len(done))

        def on_record(record: RunRecord) -> None:
            name_agent = (record["name"], record["agent"])
            write_record(by_name_agent[name_agent], keys[name_agent], record)
            done[name_agent] = record
            # re-assembled from the records after each one: a kill at any moment loses nothing
            write_results(args.out, list(done.values()), header)
            progress.update(task, advance=1, description=f"{record['name']}: {record['outcome']}")

        if todo:
            chosen(todo, on_record)
    records = list(done.values())
    if len(done) < len(jobs):
        missing = sorted(set(keys) - set(done))
        print(f"cosim: {len(missing)} job(s) returned no record: {missing[:5]}", file=sys.stderr)
    print_summary(records, Console(file=sys.stdout, width=160))
    print(f"results: {args.out / 'results.json'}")
    regressed = finish_run(
        args.out,
        records,
        baseline,
        getattr(args, "junit", None),
        report=not getattr(args, "no_report", True),
    )
    complete = len(done) == len(jobs) and all(r["expectations_met"] for r in records)
    return 0 if complete and not regressed else 1
