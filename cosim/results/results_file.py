"""results.json: one record per (variation, agent), written atomically after each one.

Records are sorted by (name, agent) so a run's document does not depend on the order in
which workers finished. Only fields named `wall_time_s` hold timings.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

import cosim
from cosim.results.record import RunRecord

RESULTS_FILE = "results.json"
SCHEMA = "cosim.results/1"


def atomic_write_text(path: Path, text: str) -> None:
    """Write via a temporary file in the same folder and rename: never a half-written file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.chmod(tmp, 0o644)  # mkstemp makes 0600; results and reports are meant to be shared
        # UTF-8 whatever the locale (the pages and the JUnit file declare it); a lone
        # surrogate (a policy's message about an undecodable file name) written as \udcff
        # rather than failing the write after the runs
        with os.fdopen(fd, "w", encoding="utf-8", errors="backslashreplace") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def summary_of(records: list[RunRecord]) -> dict[str, Any]:
    outcomes: dict[str, int] = {}
    for r in records:
        outcomes[r["outcome"]] = outcomes.get(r["outcome"], 0) + 1
    failed = sum(1 for r in records if not r["expectations_met"])
    return {
        "variations": len(records),
        "outcomes": dict(sorted(outcomes.items())),
        "expectations_failed": failed,
    }


def results_document(records: list[RunRecord], header: dict[str, Any]) -> dict[str, Any]:
    ordered = sorted(records, key=lambda r: (r["name"], r["agent"]))
    return {
        "schema": SCHEMA,
        "cosim_version": cosim.__version__,
        **header,
        "summary": summary_of(ordered),
        "results": ordered,
    }


def document_text(doc: dict[str, Any]) -> str:
    """The document as JSON: the header indented, then one record per line.

    The file is rewritten after every finished job; the C encoder (no indent) on each record
    keeps that cheap where an indented dump of a long suite cost the parent seconds of CPU
    that the workers needed.
    """
    head = json.dumps({k: v for k, v in doc.items() if k != "results"}, indent=2)
    rows = ",\n".join("    " + json.dumps(r) for r in doc.get("results", []))
    body = f'"results": [\n{rows}\n  ]' if rows else '"results": []'
    return head[:-2] + f",\n  {body}\n}}\n"


def write_results(out_dir: Path, records: list[dict[str, Any]], header: dict[str, Any]) -> Path:
    path = out_dir / RESULTS_FILE
    atomic_write_text(path, document_text(results_document(records, header)))
    return path


def load_results(path: Path) -> dict[str, Any]:
    doc = json.loads(Path(path).read_text())
    if doc.get("schema") != SCHEMA:
        raise ValueError(f"{path}: not a cosim results file (schema {doc.get('schema')!r})")
    return doc


def strip_timing(value: Any) -> Any:
    """A copy without timing fields, for comparing two runs."""
    if isinstance(value, dict):
        return {k: strip_timing(v) for k, v in value.items() if k != "wall_time_s"}
    if isinstance(value, list):
        return [strip_timing(v) for v in value]
    return value
