"""The end of `cosim run`: JUnit XML, the HTML report, and the comparison with a baseline.

`finish_run` is called once, after results.json is complete; its return value is the extra exit
status (1 when anything regressed against the baseline, else 0).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

from rich.console import Console

from cosim.results.regression import compare_records, load_baseline, print_comparison
from cosim.results.results_file import RESULTS_FILE, load_results, results_document


def check_baseline(baseline: Path | None) -> None:
    """Raise ConfigError now for a baseline that finish_run would reject later."""
    if baseline is not None:
        load_baseline(baseline)


def _document(out_dir: Path, records: list[dict[str, Any]]) -> dict[str, Any]:
    """results.json as written (for its header), with `records` as its results."""
    header: dict[str, Any] = {}
    path = out_dir / RESULTS_FILE
    if path.is_file():
        try:
            doc = load_results(path)
            header = {k: v for k, v in doc.items() if k not in ("schema", "summary", "results")}
        except ValueError:
            header = {}
    header.pop("cosim_version", None)
    return results_document(records, header)


def finish_run(
    out_dir: Path,
    records: list[dict[str, Any]],
    baseline: Path | None,
    junit: Path | None,
    report: bool,
    console: Console | None = None,
) -> int:
    """Write the JUnit file and out_dir/report.html, compare with the baseline and print what got
    worse and better. Returns 1 on any regression, else 0. A bad baseline raises ConfigError
    (after the JUnit file and report are written)."""
    console = console or Console(file=sys.stdout, width=160)
    out_dir = Path(out_dir)
    if junit is not None:
        from cosim.results.junit import write_junit

        console.print(f"junit: {write_junit(records, junit)}")
    if report:
        from cosim.results.report import write_report

        console.print(f"report: {write_report(out_dir, _document(out_dir, records))}")
    if baseline is None:
        return 0
    old = load_baseline(baseline)
    comparison = compare_records(old["results"], records)
    print_comparison(comparison, console, str(baseline))
    return 1 if comparison.regressed else 0
