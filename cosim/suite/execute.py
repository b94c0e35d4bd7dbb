"""Run one (variation, agent) pair into a JSON-ready record; never raises for a bad run.

A failing run becomes an `error` record with the cause and the tail of SUMO's log, so nothing
already computed by other runs is lost.
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cosim.loop.closed_loop import ClosedLoop
from cosim.loop.simulation import Episode
from cosim.metrics import check_expectations, evaluate
from cosim.metrics.registry import clean
from cosim.policy.agents import AgentSpec, make_policy
from cosim.policy.guard import failure_cause
from cosim.results.record import RunRecord, agent_folder_name
from cosim.results.trace import TRACE_FILE, build_trace, save_trace
from cosim.scenario.families import family_of, family_outcome
from cosim.scenario.variations import Variation
from cosim.sumo.session import sumo_version

TRAFFIC_FILE = "traffic.fcd.xml"  # --record-traffic: each run's traffic, for replay
SUMO_LOG_FILE = "sumo.log"  # cosim.sumo.session: SUMO's own messages, tailed in error records


@dataclass(frozen=True)
class Job:
    """One unit of work: a variation driven by one agent."""

    variation: Variation
    agent: AgentSpec
    out_root: Path
    seed: int | None = None
    video: bool = False
    record_traffic: bool = False  # write the run's traffic as RUN_DIR/traffic.fcd.xml

    @property
    def video_path(self) -> Path | None:
        """OUT/videos/<agent>/<variation>.mp4 when videos are asked for (the report links it)."""
        if not self.video:
            return None
        return self.out_root / "videos" / self.run_dir.parent.name / f"{self.variation.name}.mp4"

    @property
    def traffic_path(self) -> Path | None:
        return self.run_dir.resolve() / TRAFFIC_FILE if self.record_traffic else None

    @property
    def key(self) -> str:
        return f"{self.variation.name}@{self.agent.label}"

    @property
    def run_dir(self) -> Path:
        return run_folder(self.out_root, self.agent.label, self.variation.name)


def run_folder(out_root: Path, agent_label: str, variation_name: str) -> Path:
    """OUT/runs/<agent>/<variation>: the agent label with what a folder name cannot hold
    replaced (the report finds a run's trace here from its record)."""
    return Path(out_root) / "runs" / agent_folder_name(agent_label) / variation_name


def _base_record(job: Job) -> dict[str, Any]:
    s = job.variation.scenario
    return {
        "name": job.variation.name,
        "scenario": s.name.split("__")[0],
        "family": family_of(s.name, s.family),
        "agent": job.agent.label,
        "parameters": clean(job.variation.parameters),
        "seed": s.seed if job.seed is None else job.seed,
        "net": str(job.variation.net_path),
    }


def _sumo_log_tail(run_dir: Path, n_lines: int = 10) -> list[str]:
    try:
        lines = (run_dir / SUMO_LOG_FILE).read_text(errors="replace").splitlines()
    except OSError:
        return []
    return [ln for ln in lines if ln.strip()][-n_lines:]


def record_from_episode(job: Job, episode: Episode, wall_time_s: float) -> RunRecord:
    harness = evaluate(episode.log)
    family = _base_record(job)["family"]
    result = dataclasses.replace(harness, outcome=family_outcome(family, episode.log, harness))
    expect = job.variation.scenario.expect
    wanted: dict[str, Any] = {"metrics": expect.metrics}
    if expect.outcomes():
        wanted["outcome"] = list(expect.outcomes())
    failures = check_expectations(result, wanted)
    return {
        **_base_record(job),
        "outcome": result.outcome,
        "harness_outcome": harness.outcome,
        "expectations_met": not failures,
        "expectation_failures": failures,
        "ended_by": episode.ended_by,
        **({"lateral_law": episode.lateral_law} if episode.lateral_law else {}),
        "duration_s": clean(episode.log.ticks[-1].time_s if episode.log.ticks else 0.0),
        "metrics": result.metrics,
        "events": [e.to_dict() for e in result.events],
        "sumo": {
            "version": sumo_version(),
            "command": _portable(episode.sumo_command, job),
            "ego_vtype": episode.ego_vtype,
            "log": sumo_log_counts(episode.sumo_log),
        },
        "traffic": _portable_traffic(episode.traffic, job),
        "wall_time_s": round(wall_time_s, 3),
    }


def _portable_traffic(traffic: dict[str, Any], job: Job) -> dict[str, Any]:
    """The recording's path written relative to the run's output ($OUT), as the command."""
    root = str(job.out_root.resolve())
    return {k: v.replace(root, "$OUT") if k == "recording" else v for k, v in traffic.items()}


def sumo_log_counts(log_path: Path) -> dict[str, int]:
    """SUMO's own warnings, counted from its log (kept apart from the harness's judgement)."""
    try:
        lines = log_path.read_text(errors="replace").splitlines()
    except OSError:
        return {}
    warnings = [ln for ln in lines if ln.startswith("Warning")]
    braking = [ln for ln in warnings if "emergency braking" in ln]
    return {
        "warnings": len(warnings),
        "emergency_braking": len(braking),
        "emergency_braking_ego": sum(1 for ln in braking if "'ego'" in ln),
        "collision_warnings": sum(1 for ln in warnings if "collision with" in ln),
        "teleport_warnings": sum(1 for ln in warnings if "Teleporting" in ln),
    }


def _portable(command: list[str], job: Job) -> list[str]:
    """SUMO's command line with the run folder written relative, so results are comparable."""
    root = str(job.out_root.resolve())
    return [c.replace(root, "$OUT") for c in command]


def error_record(job: Job, cause: str, wall_time_s: float) -> RunRecord:
    failures = [f"error: {cause}"]
    return {
        **_base_record(job),
        "outcome": "error",
        "expectations_met": "error" in job.variation.scenario.expect.outcomes(),
        "expectation_failures": []
        if "error" in job.variation.scenario.expect.outcomes()
        else failures,
        "error": cause,
        "sumo_log_tail": _sumo_log_tail(job.run_dir),
        "metrics": {},
        "events": [],
        "wall_time_s": round(wall_time_s, 3),
    }


def run_job(job: Job) -> RunRecord:
    environment = dict(os.environ)
    try:
        return _run_job(job)
    finally:
        # A policy's os.environ changes end with its run: the next run in this process (all
        # of them with --workers 0, a worker's next job) must not depend on the order.
        if os.environ != environment:
            os.environ.clear()
            os.environ.update(environment)


def _clear_earlier_outputs(job: Job) -> None:
    """Take out what an earlier run of this job left in its place: a run that fails before it
    writes its own would otherwise show the earlier run's picture, video and SUMO log tail as
    its own (a run into the same --out after a change that made it fail)."""
    earlier = [job.run_dir / TRACE_FILE, job.run_dir / SUMO_LOG_FILE, job.run_dir / TRAFFIC_FILE]
    if job.video_path is not None:
        earlier.append(job.video_path)
    for path in earlier:
        with contextlib.suppress(OSError):  # none there; one that cannot go is overwritten
            path.unlink()


def _run_job(job: Job) -> RunRecord:
    t0 = time.perf_counter()
    _clear_earlier_outputs(job)
    try:
        policy = make_policy(job.agent)
        episode = ClosedLoop(
            job.variation,
            policy,
            job.run_dir.resolve(),
            seed=job.seed,
            video_path=job.video_path,
            record_traffic_path=job.traffic_path,
            label=job.agent.label,
        ).run()
        record = record_from_episode(job, episode, time.perf_counter() - t0)
        # what the report draws of this run (the log itself is not kept)
        save_trace(build_trace(episode.log), job.run_dir / TRACE_FILE)
        return record
    except KeyboardInterrupt:
        raise
    except Exception as exc:  # noqa: BLE001 - any failure of one run is that run's error
        return error_record(job, failure_cause(exc), time.perf_counter() - t0)
