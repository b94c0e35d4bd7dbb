"""The HTML report of a run folder: outcome pies per family and agent, a summary table with the
driving score, and every variation's events and picture (OUT/pictures/, drawn from each run's
trace). See docs/report.md."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from cosim.results.report.score import (
    PENALTIES,
    DrivingScore,
    ScoreSummary,
    driving_score,
    summarize,
)

REPORT_FILE = "report.html"


__all__ = [
    "PENALTIES",
    "REPORT_FILE",
    "DrivingScore",
    "ScoreSummary",
    "driving_score",
    "render_report",
    "summarize",
    "write_report",
]


def render_report(
    doc: dict[str, Any], out_dir: Path, picture_problems: dict[tuple[str, str], str] | None = None
) -> str:
    """The page for a results document; out_dir is where it will live (for the links to the
    run pictures and videos found there); picture_problems: unreadable traces by (name, agent)."""
    from cosim.results.report.page import render  # matplotlib loads only when a report is made

    return render(doc, Path(out_dir), picture_problems or {})


def write_report(out_dir: Path, doc: dict[str, Any] | None = None) -> Path:
    """Write out_dir/report.html from doc, or from out_dir/results.json when doc is None."""
    from cosim.results.regression import load_checked
    from cosim.results.results_file import RESULTS_FILE, atomic_write_text

    out_dir = Path(out_dir)
    if doc is None:
        doc = load_checked(out_dir / RESULTS_FILE)
    from cosim.results.report.pictures import write_pictures

    path = out_dir / REPORT_FILE
    problems = write_pictures(out_dir, list(doc.get("results") or []))
    atomic_write_text(path, render_report(doc, out_dir, problems))
    return path
