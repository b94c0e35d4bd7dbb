"""Compare two results documents: what got worse and what got better, per (variation, agent).

Records are matched by (name, agent). A variation regresses when its expectations stop being met,
when its outcome leaves 'passes', or when a metric of METRIC_RULES moves the worse way by more
than its tolerance. A baseline variation missing from the new run is also a regression (lost
coverage); new variations are listed only. See docs/regression.md.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from rich.console import Console
from rich.table import Table

from cosim.results.record import RunRecord, agent_folder_name
from cosim.results.results_file import SCHEMA
from cosim.scenario.config import name_problem
from cosim.scenario.outcomes import ALL_OUTCOMES as OUTCOMES
from cosim.scenario.tomlschema import (
    MAX_FILE_NAME_BYTES,
    ConfigError,
    path_name_problem,
    shown_path,
    whole_read_problem,
)
from cosim.world.state import TICK_S

Key = tuple[str, str]  # (variation name, agent label)
# A results file is read whole: one of 10,000 variations (a file's most) with their events
# holds some tens of MiB; more is no results file, and would be held in memory several times.
MAX_RESULTS_BYTES = 256 * 2**20
Verdict = Literal["worse", "better", "changed"]


@dataclass(frozen=True)
class MetricRule:
    """A metric whose change matters: `worse` says which way is bad; a change counts only when
    |new - old| > max(abs_tol, rel_tol * |old|)."""

    worse: Literal["higher", "lower"]
    abs_tol: float = 0.0
    rel_tol: float = 0.0

    def tolerance(self, old: float) -> float:
        return max(self.abs_tol, self.rel_tol * abs(old))


METRIC_RULES: dict[str, MetricRule] = {
    "collisions": MetricRule("higher"),
    "collisions_ego_fault": MetricRule("higher"),
    "off_road_s": MetricRule("higher", abs_tol=TICK_S),  # one tick
    "red_light_violations": MetricRule("higher"),
    "stop_sign_violations": MetricRule("higher"),
    "stuck_s": MetricRule("higher", abs_tol=1.0),
    "speeding_s": MetricRule("higher", abs_tol=1.0),
    "progress_m": MetricRule("lower", abs_tol=2.0, rel_tol=0.05),
    "route_completion": MetricRule("lower", abs_tol=0.02),
    "min_ttc_s": MetricRule("lower", abs_tol=0.5, rel_tol=0.1),
}


@dataclass(frozen=True)
class Change:
    """One difference of one (variation, agent): `what` is 'outcome', 'expectations' or a
    metric name."""

    key: Key
    what: str
    old: Any
    new: Any
    verdict: Verdict
    note: str = ""


@dataclass(frozen=True)
class Comparison:
    changes: tuple[Change, ...]
    new: tuple[Key, ...]  # in the new run only
    missing: tuple[Key, ...]  # in the baseline only
    matched: int

    @property
    def regressions(self) -> tuple[Change, ...]:
        return tuple(c for c in self.changes if c.verdict == "worse")

    @property
    def improvements(self) -> tuple[Change, ...]:
        return tuple(c for c in self.changes if c.verdict == "better")

    @property
    def regressed(self) -> bool:
        return bool(self.regressions or self.missing)


def load_checked(path: Path) -> dict[str, Any]:
    """A results document, or one ConfigError naming the file and what is wrong with it."""
    path = Path(path)
    problem = path_name_problem(path)
    if problem:
        raise ConfigError(f"results file: {problem}")
    problem = whole_read_problem(path, MAX_RESULTS_BYTES)
    if problem:
        raise ConfigError(f"{path}: cannot read results file ({problem})")
    try:
        doc = json.loads(path.read_text(), parse_constant=_refuse_constant)
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read results file ({exc.strerror or exc})") from exc
    except RecursionError as exc:
        raise ConfigError(f"{path}: not a cosim results file (nested too deeply)") from exc
    except ValueError as exc:  # JSONDecodeError, UnicodeDecodeError, an integer of 5000 digits
        raise ConfigError(f"{path}: not valid JSON ({exc})") from exc
    if not isinstance(doc, dict) or doc.get("schema") != SCHEMA:
        found = doc.get("schema") if isinstance(doc, dict) else type(doc).__name__
        raise ConfigError(f"{path}: not a cosim results file (schema {found!r}, want {SCHEMA!r})")
    records = doc.get("results")
    if not isinstance(records, list):
        raise ConfigError(f"{path}: 'results' must be a list of records")
    seen: set[Key] = set()
    for i, r in enumerate(records):
        problem = record_problem(r)
        if problem:
            raise ConfigError(f"{path}: results[{i}]{problem}")
        if (r["name"], r["agent"]) in seen:
            raise ConfigError(f"{path}: results[{i}]: {r['name']} / {r['agent']} appears twice")
        seen.add((r["name"], r["agent"]))
    return doc


def _refuse_constant(name: str) -> float:
    """json's NaN, Infinity and -Infinity: cosim writes null for a number that is not finite."""
    raise ValueError(f"{name} is not a number a results file holds (cosim writes null)")


def _is_number(v: Any) -> bool:
    """A finite number (or null): what the comparison and the report compute with."""
    if v is None:
        return True
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return False
    try:
        return math.isfinite(v)
    except OverflowError:  # an integer of hundreds of digits
        return False


def _is_event(e: Any) -> bool:
    xy = e.get("xy_m", []) if isinstance(e, dict) else None
    return (
        isinstance(e, dict)
        and _is_number(e.get("time_s", 0.0))
        and e.get("time_s", 0.0) is not None
        and isinstance(xy, list)
        and all(_is_number(x) and x is not None for x in xy)
        and isinstance(e.get("details") or {}, dict)
    )


def _is_list_of(kind: type) -> Any:
    return lambda v: isinstance(v, list) and all(isinstance(x, kind) for x in v)


# What the comparison, the JUnit file and the report read of a record, and its type there.
_RECORD_FIELDS: dict[str, tuple[str, Any]] = {
    "name": ("a string", lambda v: isinstance(v, str)),
    "agent": ("a string", lambda v: isinstance(v, str)),
    "outcome": ("a string", lambda v: isinstance(v, str)),
    "expectations_met": ("true or false", lambda v: isinstance(v, bool)),
    "expectation_failures": ("a list of strings", _is_list_of(str)),
    "metrics": (
        "a table of numbers (or null)",
        lambda v: isinstance(v, dict) and all(_is_number(x) for x in v.values()),
    ),
    "parameters": ("a table", lambda v: isinstance(v, dict)),
    "events": (
        "a list of tables with a numeric time_s, xy_m a list of numbers, details a table",
        lambda v: isinstance(v, list) and all(_is_event(e) for e in v),
    ),
    "sumo_log_tail": ("a list of strings", _is_list_of(str)),
    "family": ("a string or null", lambda v: v is None or isinstance(v, str)),
    "scenario": ("a string", lambda v: isinstance(v, str)),
    "error": ("a string", lambda v: isinstance(v, str)),
    "duration_s": ("a number or null", _is_number),
    "traffic": ("a table", lambda v: isinstance(v, dict)),  # the report reads its replay
}


def record_problem(record: Any) -> str | None:
    """Why `record` is not one a results file holds (the fields the comparison, the JUnit file
    and the report read, of their types; a name and agent that name its files), or None; the
    answer starts with '.KEY: ' or ' lacks KEYS', to follow 'results[i]'."""
    keys = record if isinstance(record, dict) else {}
    missing = [k for k in ("name", "agent", "outcome") if k not in keys]
    if missing:
        return f" lacks {', '.join(missing)}"
    for key, (expected, ok) in _RECORD_FIELDS.items():
        if key in record and not ok(record[key]):
            shown = repr(record[key])
            shown = shown if len(shown) <= 40 else shown[:37] + "..."
            return f".{key}: expected {expected}, got {shown}"
    if record["outcome"] not in OUTCOMES:  # the report's pies and the diff's ranks know these
        shown = repr(record["outcome"])
        shown = shown if len(shown) <= 40 else shown[:37] + "..."
        return f".outcome: expected one of {', '.join(OUTCOMES)}, got {shown}"
    problem = name_problem(record["name"])  # it names the run's folder and picture files
    if problem:
        return f".name: {shown_path(record['name'], 60)}: {problem}"
    folder = agent_folder_name(record["agent"])  # it names the runs', records' and pictures' folder
    if folder in ("", ".", "..") or len(folder.encode()) > MAX_FILE_NAME_BYTES:
        return (
            f".agent: {shown_path(record['agent'], 60)}: expected an agent label that names a "
            f"folder (not empty, '.' or '..', at most {MAX_FILE_NAME_BYTES} bytes)"
        )
    return None


def _number(value: Any) -> float | None:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value)


def _outcome_changes(key: Key, old: RunRecord, new: RunRecord) -> list[Change]:
    changes = []
    old_met, new_met = bool(old.get("expectations_met")), bool(new.get("expectations_met"))
    if old_met != new_met:
        verdict: Verdict = "worse" if old_met else "better"
        why = "; ".join(new.get("expectation_failures") or old.get("expectation_failures") or [])
        changes.append(Change(key, "expectations", old_met, new_met, verdict, why))
    o, n = old["outcome"], new["outcome"]
    if o != n:
        if o == "passes":
            verdict = "worse"
        elif n == "passes":
            verdict = "better"
        elif old_met != new_met:  # left (or reached) the expected outcomes
            verdict = "worse" if old_met else "better"
        else:  # both still (un)expected: the metrics say whether it got worse
            verdict = "changed"
        rank = {name: i for i, name in enumerate(OUTCOMES)}  # lower index = more severe
        severity = "more severe" if rank.get(n, 0) < rank.get(o, 0) else "less severe"
        changes.append(Change(key, "outcome", o, n, verdict, severity))
    return changes


def _metric_changes(
    key: Key, old: dict[str, Any], new: dict[str, Any], rules: dict[str, MetricRule]
) -> list[Change]:
    changes = []
    old_m, new_m = old.get("metrics") or {}, new.get("metrics") or {}
    for name, rule in rules.items():
        a, b = _number(old_m.get(name)), _number(new_m.get(name))
        if a is None or b is None:
            continue  # undefined on one side (e.g. an error run): the outcome says it all
        delta = b - a
        if abs(delta) <= rule.tolerance(a) or delta == 0.0:
            continue
        got_higher = delta > 0
        verdict: Verdict = "worse" if got_higher == (rule.worse == "higher") else "better"
        changes.append(Change(key, name, a, b, verdict, f"{delta:+.4g}"))
    return changes


def _setup_notes(key: Key, old: RunRecord, new: RunRecord) -> list[Change]:
    notes = []
    for field in ("parameters", "seed", "net"):
        if field in old and field in new and old[field] != new[field]:
            notes.append(Change(key, field, old[field], new[field], "changed", "setup differs"))
    return notes


def compare_records(
    old: Iterable[dict[str, Any]],
    new: Iterable[dict[str, Any]],
    rules: dict[str, MetricRule] | None = None,
) -> Comparison:
    rules = METRIC_RULES if rules is None else rules
    old_by = {(r["name"], r["agent"]): r for r in old}
    new_by = {(r["name"], r["agent"]): r for r in new}
    changes: list[Change] = []
    matched = sorted(old_by.keys() & new_by.keys())
    for key in matched:
        a, b = old_by[key], new_by[key]
        changes += _outcome_changes(key, a, b)
        changes += _metric_changes(key, a, b, rules)
        changes += _setup_notes(key, a, b)
    return Comparison(
        changes=tuple(changes),
        new=tuple(sorted(new_by.keys() - old_by.keys())),
        missing=tuple(sorted(old_by.keys() - new_by.keys())),
        matched=len(matched),
    )


def load_baseline(path: Path) -> dict[str, Any]:
    """A results document to compare with: checked, and holding records. One without (a run
    stopped before its first job ended) made every comparison "no regression", exit 0."""
    doc = load_checked(path)
    if not doc["results"]:
        raise ConfigError(
            f"{path}: holds no records (a run stopped before its first job ended?): nothing to "
            "compare with; give a results file of a run that finished jobs"
        )
    return doc


def compare_files(old_path: Path, new_path: Path) -> Comparison:
    return compare_records(load_baseline(old_path)["results"], load_checked(new_path)["results"])


def _fmt(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


def _changes_table(title: str, changes: Iterable[Change], style: str) -> Table:
    table = Table(title=title, title_style=style, title_justify="left")
    for col in ("variation", "agent", "what", "baseline", "now", "note"):
        table.add_column(col, overflow="fold")
    for c in changes:
        table.add_row(c.key[0], c.key[1], c.what, _fmt(c.old), _fmt(c.new), c.note)
    return table


def _keys_table(title: str, keys: Iterable[Key], style: str) -> Table:
    table = Table(title=title, title_style=style, title_justify="left", min_width=len(title) + 2)
    table.add_column("variation")
    table.add_column("agent")
    for name, agent in keys:
        table.add_row(name, agent)
    return table


def print_comparison(cmp: Comparison, console: Console, baseline_label: str) -> None:
    """Rich tables of what got worse, what got better, other changes, new and missing runs."""
    console.print(f"[bold]compared with {baseline_label}[/]: {cmp.matched} matched runs")
    groups = (
        ("got worse", cmp.regressions, "bold red"),
        ("got better", cmp.improvements, "bold green"),
        (
            "changed (neither worse nor better)",
            [c for c in cmp.changes if c.verdict == "changed"],
            "bold yellow",
        ),
    )
    for title, changes, style in groups:
        if changes:
            console.print(_changes_table(title, changes, style))
    if cmp.missing:
        console.print(_keys_table("missing from this run (counted as worse)", cmp.missing, "red"))
    if cmp.new:
        console.print(_keys_table("new in this run", cmp.new, "cyan"))
    worse_keys = {c.key for c in cmp.regressions} | set(cmp.missing)
    better_keys = {c.key for c in cmp.improvements}
    verdict = "[bold red]REGRESSED[/]" if cmp.regressed else "[bold green]no regression[/]"
    console.print(
        f"{verdict}: {len(worse_keys)} run(s) worse, {len(better_keys)} better, "
        f"{len(cmp.new)} new, {len(cmp.missing)} missing"
    )
