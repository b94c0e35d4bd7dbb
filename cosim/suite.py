"""`cosim run`: load, validate everything, run every (variation, agent), write results."""

from __future__ import annotations

import argparse
import fnmatch
import sys
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from cosim.agents import AgentSpec
from cosim.execute import Job, run_job
from cosim.results import write_results
from cosim.scenario import Variation, load_scenarios
from cosim.session import sumo_version
from cosim.tomlschema import ConfigError
from cosim.validate import validate_variation

Runner = Callable[[list[Job], Callable[[dict[str, Any]], None]], None]


def parse_agents(text: str | None) -> list[AgentSpec] | None:
    if not text:
        return None
    specs = []
    for part in text.split(","):
        spec = AgentSpec.parse(part)
        if spec.weights:  # weights given on the command line are relative to the cwd
            spec = AgentSpec(spec.name, str(Path(spec.weights).resolve()))
        specs.append(spec)
    return specs


def select(variations: list[Variation], patterns: Iterable[str]) -> list[Variation]:
    patterns = list(patterns)
    if not patterns:
        return variations
    return [v for v in variations if any(fnmatch.fnmatchcase(v.name, p) for p in patterns)]


def plan_jobs(
    variations: list[Variation], agents: list[AgentSpec] | None, out_root: Path, seed: int | None
) -> list[Job]:
    jobs = []
    for v in variations:
        specs = agents or [AgentSpec(v.scenario.agent, v.scenario.weights)]
        jobs.extend(Job(v, spec, out_root, seed) for spec in specs)
    return jobs


def run_sequential(jobs: list[Job], on_record: Callable[[dict[str, Any]], None]) -> None:
    for job in jobs:
        on_record(run_job(job))


def print_summary(records: list[dict[str, Any]], console: Console) -> None:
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


def run_suite_command(args: argparse.Namespace, runner: Runner | None = None) -> int:
    source = args.scenarios.resolve()
    variations = select(load_scenarios(source), args.only)
    if not variations:
        raise ConfigError(f"{source}: no variation matches --only {' '.join(args.only)}")
    agents = parse_agents(args.agent)
    jobs = plan_jobs(variations, agents, args.out.resolve(), args.seed)
    for job in jobs:  # everything is checked before anything is simulated
        validate_variation(job.variation, [job.agent], source)
    header = {
        "scenario_file": str(source),
        "sumo_version": sumo_version(),
        "seed_override": args.seed,
    }
    console = Console(stderr=True)
    records: list[dict[str, Any]] = []
    with Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=console,
        transient=True,
    ) as progress:
        task = progress.add_task("running", total=len(jobs))

        def on_record(record: dict[str, Any]) -> None:
            records.append(record)
            write_results(args.out, records, header)  # after each run: nothing is lost
            progress.update(task, advance=1, description=f"{record['name']}: {record['outcome']}")

        (runner or run_sequential)(jobs, on_record)
    print_summary(records, Console(file=sys.stdout, width=160))
    print(f"results: {args.out / 'results.json'}")
    return 0 if all(r["expectations_met"] for r in records) else 1
