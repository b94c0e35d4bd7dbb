"""One run's record: what a job returns, results.json holds per variation, and the report,
JUnit and regression read.

A TypedDict, not a class: records are JSON from the job to the file and back (a results file
written earlier is read as it is), so their shape is declared here once and checked by type
checkers and by tests/test_run_record.py against the records a real run writes.
"""

# No `from __future__ import annotations` here: TypedDict reads NotRequired from evaluated
# annotations only.
import re
from pathlib import Path
from typing import Any, NotRequired, TypedDict


def agent_folder_name(agent_label: str) -> str:
    """The folder name of an agent's runs, records and pictures: its label with what a folder
    name cannot hold replaced (a weights path's slashes)."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", agent_label)


PICTURES_DIR = "pictures"  # the report's run pictures, under the run folder


def picture_file(out_dir: Path, agent: str, name: str) -> Path:
    """OUT/pictures/<agent as a folder name>/<variation>.png: a run's picture in the report."""
    return Path(out_dir) / PICTURES_DIR / agent_folder_name(agent) / f"{name}.png"


class SumoRecord(TypedDict):
    """SUMO's side of a run: its version, command line (run folder as $OUT), the ego's vType
    and its log's warning counts (cosim.suite.execute.sumo_log_counts)."""

    version: str
    command: list[str]
    ego_vtype: dict[str, float]  # the vType SUMO gave the ego: size, speedFactor, sigma
    log: dict[str, int]


class RunRecord(TypedDict):
    """A finished run, or one that failed (outcome "error", with `error` and `sumo_log_tail`
    and no SUMO or traffic part). The comments are the fields' documentation."""

    name: str  # the variation
    scenario: str  # the scenario the variation comes from
    family: str  # the paper's family (cosim.scenario.families), or the scenario's own
    agent: str  # the agent's label (name, reference or name:weights)
    parameters: dict[str, Any]  # the varied keys and their values
    seed: int
    net: str
    outcome: str  # the family's outcome (cosim.scenario.outcomes)
    expectations_met: bool
    expectation_failures: list[str]
    metrics: dict[str, float | None]
    events: list[dict[str, Any]]  # cosim.metrics.Event.to_dict()
    wall_time_s: float
    harness_outcome: NotRequired[str]  # the harness's outcome before the family's
    ended_by: NotRequired[str]  # what ended the episode: duration, route_complete, ...
    # The tracker's lateral law that drove the ego (controllers.tracker.LATERAL_LAWS: the
    # policy's `lateral_law`, else "preview"); absent where SUMO drove it (the expert).
    lateral_law: NotRequired[str]
    duration_s: NotRequired[float]
    sumo: NotRequired[SumoRecord]
    traffic: NotRequired[dict[str, Any]]  # the background traffic: source, counts, recording
    error: NotRequired[str]  # why the run failed: the exception and where it was raised
    sumo_log_tail: NotRequired[list[str]]
