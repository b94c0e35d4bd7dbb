"""Scenario files: `[defaults]` and `[[scenario]]` tables, expanded into variations.

One loader (the tables are cosim.scenario.config). `[scenario.vary]` maps dotted keys (e.g.
"ego.depart_speed_mps", "actor.0.pos_m") to lists; their Cartesian product gives the
variations, each with a stable derived name.
"""

from __future__ import annotations

import copy
import fnmatch
import itertools
import math
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import tomllib

from cosim.scenario.config import SUMO_PREFIX, ScenarioConfig, name_problem
from cosim.scenario.tomlschema import (
    ConfigError,
    Where,
    check_partial,
    from_table,
    named_file_problem,
    shown_value,
)

MAX_VARIATIONS = 10_000  # per file, counted before anything is expanded
MAX_FILE_BYTES = 8 * 1024 * 1024
MAX_NESTING = 32  # tables and lists inside one another
# Keys a vary entry cannot set: the variation's own name and vary would replace the value.
UNVARIED_KEYS = ("name", "vary")


@dataclass(frozen=True)
class Variation:
    """One concrete run: a scenario with its vary values applied."""

    name: str
    scenario: ScenarioConfig
    parameters: dict[str, Any]
    base_dir: Path  # the TOML file's folder: relative paths resolve from here

    def resolve(self, relative: str) -> Path:
        """A path of the file: absolute, relative to the file's folder, or `sumo://rel` for a
        file inside the installed SUMO package (its networks, e.g. sumo://tools/game/...)."""
        if relative.startswith(SUMO_PREFIX):
            from cosim.sumo.home import sumo_home

            return sumo_home() / relative[len(SUMO_PREFIX) :]
        p = Path(relative)
        if p.is_absolute():
            return p
        try:
            return (self.base_dir / p).resolve()
        except (OSError, RuntimeError, ValueError):  # a symlink loop, a NUL: checks name it
            return self.base_dir / p

    @property
    def net_path(self) -> Path:
        return self.resolve(self.scenario.net)


def _deep_merge(base: dict, override: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in override.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = _deep_merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def _set_dotted(table: dict, dotted: str, value: Any, where: Where) -> None:
    parts = dotted.split(".")
    node: Any = table
    for i, part in enumerate(parts[:-1]):
        nxt_is_index = parts[i + 1].isdigit()
        if part.isdigit():
            idx = int(part)
            if not isinstance(node, list) or idx >= len(node):
                raise where.error(
                    dotted, f"vary key: no item {idx} at '{'.'.join(parts[: i + 1])}'"
                )
            node = node[idx]
            continue
        if not isinstance(node, dict):
            raise where.error(dotted, f"vary key: '{'.'.join(parts[:i])}' is not a table")
        if part not in node:
            if nxt_is_index:
                raise where.error(dotted, f"vary key: '{part}' has no items to index")
            node[part] = {}
        node = node[part]
    last = parts[-1]
    if last.isdigit() or not last:
        raise where.error(dotted, "vary key must end in a field name")
    if not isinstance(node, dict):
        raise where.error(dotted, f"vary key: '{'.'.join(parts[:-1])}' is not a table")
    node[last] = value


def _value_label(value: Any) -> str:
    if isinstance(value, (int, float)) and not isinstance(value, bool) and value < 0:
        return f"m{_value_label(-value)}"  # keep the sign: "-0.2" and "0.2" must differ
    text = str(value).replace(" ", "")
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", text).strip("-") or "x"


def _header_lines(text: str) -> list[int]:
    return [
        i + 1 for i, ln in enumerate(text.splitlines()) if re.match(r"^\s*\[\[scenario\]\]", ln)
    ]


def _nesting_depth(doc: Any) -> int:
    """How deeply tables and lists sit inside one another (iterative: no recursion limit)."""
    deepest, stack = 0, [(doc, 0)]
    while stack:
        node, depth = stack.pop()
        deepest = max(deepest, depth)
        if depth > MAX_NESTING:
            break
        children = node.values() if isinstance(node, dict) else node
        stack.extend((c, depth + 1) for c in children if isinstance(c, (dict, list)))
    return deepest


def read_toml(path: Path) -> tuple[dict[str, Any], str]:
    """The parsed document and its text: UTF-8 (a leading BOM is dropped), within size and
    nesting limits, valid TOML; anything else is one ConfigError."""
    problem = named_file_problem(path, "scenario file")
    if problem:
        raise ConfigError(problem)
    try:
        if path.stat().st_size > MAX_FILE_BYTES:
            raise ConfigError(f"{path}: larger than {MAX_FILE_BYTES // 2**20} MiB: not a scenario")
        data = path.read_bytes().removeprefix(b"\xef\xbb\xbf")
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read the scenario file ({exc.strerror or exc})") from exc
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise ConfigError(
            f"{path}:{line}: not UTF-8 text (byte {data[exc.start]:#04x} at offset {exc.start}): "
            "expected a TOML file in UTF-8"
        ) from exc
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        if "\r" in text and "\n" not in text:  # old Mac line ends: TOML knows LF and CRLF only
            raise ConfigError(
                f"{path}: not valid TOML: its lines end in a bare CR (carriage return); "
                "expected LF or CRLF line ends"
            ) from exc
        raise ConfigError(f"{path}: not valid TOML: {exc}") from exc
    except RecursionError as exc:
        raise ConfigError(f"{path}: not valid TOML: nested too deeply") from exc
    if _nesting_depth(doc) > MAX_NESTING:
        raise ConfigError(f"{path}: tables or lists nested deeper than {MAX_NESTING} levels")
    return doc, text


def load_scenarios(path: str | Path, only: Iterable[str] = ()) -> list[Variation]:
    """Read a scenario file and expand it; every problem raises one ConfigError.

    `only` (glob patterns) keeps the variations whose name matches one: names are derived
    before anything is expanded, and the file's variation count is checked against
    MAX_VARIATIONS before that.
    """
    path = Path(path)
    doc, text = read_toml(path)
    top = Where(path, text, "")
    unknown = sorted(set(doc) - {"defaults", "scenario"})
    if unknown:
        raise top.error(unknown[0], "unknown top-level key (expected [defaults] and [[scenario]])")
    defaults = doc.get("defaults", {})
    if not isinstance(defaults, dict):
        raise top.error("defaults", "expected a table")
    defaults_line = next(
        (i + 1 for i, ln in enumerate(text.splitlines()) if re.match(r"^\s*\[defaults\]", ln)), 0
    )
    check_partial(ScenarioConfig, defaults, Where(path, text, "defaults", defaults_line))
    scenarios = doc.get("scenario", [])
    if not isinstance(scenarios, list) or not scenarios:
        raise top.error("scenario", "expected at least one [[scenario]] table")
    if len(scenarios) > MAX_VARIATIONS:  # each is one variation at least: refused unread
        raise ConfigError(
            f"{path}: {len(scenarios)} [[scenario]] tables, each at least one variation; "
            f"at most {MAX_VARIATIONS} variations per file"
        )
    headers = _header_lines(text)
    bases: list[tuple[ScenarioConfig, dict, Where]] = []
    for i, raw in enumerate(scenarios):
        line = headers[i] if i < len(headers) else 0
        where = Where(path, text, f"scenario[{i}]", line)
        if not isinstance(raw, dict):
            raise where.error(None, f"expected a [[scenario]] table, got {type(raw).__name__}")
        merged = _deep_merge(defaults, raw)
        bases.append((from_table(ScenarioConfig, merged, where), merged, where))
    total = sum(math.prod(len(v) for v in base.vary.values()) for base, _, _ in bases)
    if total > MAX_VARIATIONS:
        raise ConfigError(
            f"{path}: {total} variations (the product of each [scenario.vary]'s list lengths, "
            f"summed over the scenarios); at most {MAX_VARIATIONS} per file"
        )
    patterns = list(only)
    variations: list[Variation] = []
    seen: set[str] = set()
    for base, merged, where in bases:
        for name, params in _variation_names(base, where):
            if name in seen:
                raise where.error("name", f"variation name {name!r} is used twice")
            seen.add(name)
            if patterns and not any(fnmatch.fnmatchcase(name, p) for p in patterns):
                continue
            variations.append(_variation(base, merged, name, params, where, path.parent.resolve()))
    return variations


def _variation_names(base: ScenarioConfig, where: Where) -> Iterator[tuple[str, dict[str, Any]]]:
    """(name, vary values) of each variation of one scenario, without building any."""
    if not base.vary:
        yield base.name, {}
        return
    keys = sorted(base.vary)
    for key in keys:
        if key.split(".")[0] in UNVARIED_KEYS:  # each variation's name and vary are its own
            line = _vary_entry_line(where, key) or where.header_line
            raise ConfigError(
                f"{where.path}:{line}: {where.child('vary').key_path}.{key}: {key!r} cannot be "
                "varied: a variation is named from the scenario's name and its vary values and "
                "has no vary of its own, so the values would be dropped and every variation "
                "would run the same scenario"
            )
        repeated = _repeated_value(base.vary[key])
        if repeated is not None:  # 1 and 1.0: two names for one scenario, run twice
            line = _vary_entry_line(where, key) or where.header_line
            shown = shown_value(repeated)
            raise ConfigError(
                f"{where.path}:{line}: {where.child(key).key_path}: the value {shown} is in the "
                "vary list twice (each value once)"
            )
    for values in itertools.product(*(base.vary[k] for k in keys)):
        params = dict(zip(keys, values, strict=True))
        label = "__".join(f"{k.split('.')[-1]}-{_value_label(v)}" for k, v in params.items())
        name = f"{base.name}__{label}"
        problem = name_problem(name)
        if problem:
            raise where.error("vary", f"variation name {name[:60]!r}...: {problem}")
        yield name, params


def _repeated_value(values: list[Any]) -> Any:
    """The first value of a vary list equal to an earlier one, else None."""
    seen: set[Any] = set()
    for value in values:
        key = _value_key(value)
        if key in seen:
            return value
        seen.add(key)
    return None


def _value_key(value: Any) -> Any:
    """A TOML value as a scenario reads it, hashable: 1 and 1.0 alike, true apart from 1."""
    if isinstance(value, bool) or not isinstance(value, (int, float, list, dict)):
        return (type(value).__name__, value)
    if isinstance(value, (int, float)):
        return ("number", float(value) if abs(value) < 1e300 else value)
    if isinstance(value, list):
        return ("list", tuple(_value_key(v) for v in value))
    return ("table", tuple(sorted((k, _value_key(v)) for k, v in value.items())))


def _variation(
    base: ScenarioConfig, merged: dict, name: str, params: dict, where: Where, base_dir: Path
) -> Variation:
    if not params:
        return Variation(base.name, base, {}, base_dir)
    table = copy.deepcopy(merged)
    table.pop("vary")
    for k, v in params.items():
        _set_dotted(table, k, v, where.child("vary"))
    table["name"] = name
    try:
        scenario = from_table(ScenarioConfig, table, where)
    except ConfigError as exc:  # a vary value: say which variation it made
        message = _at_vary_line(str(exc), params, where)
        raise ConfigError(f"{message} (in variation {name!r}, from [scenario.vary])") from exc
    return Variation(name, scenario, params, base_dir)


def _at_vary_line(message: str, params: dict[str, Any], where: Where) -> str:
    """The message of an error in a varied key, with the line of its vary entry: the line of
    the scenario's own key holds the value the variation replaced, not the bad one."""
    for key in params:
        if f" {where.child(key).key_path}:" not in message:
            continue
        line = _vary_entry_line(where, key)
        located = re.match(rf"{re.escape(str(where.path))}(:\d+)?: ", message)
        if line and located:
            return f"{where.path}:{line}: {message[located.end() :]}"
    return message


def _vary_entry_line(where: Where, key: str) -> int:
    """1-based line of the vary entry `"key" = [...]`: in the scenario's own table (at or after
    its header), else in [defaults] (before it); 0 if not found."""
    lines = where.text.splitlines()
    entry = re.compile(rf"(^|[{{,])\s*\"{re.escape(key)}\"\s*=")
    start = max(where.header_line - 1, 0)
    for i in [*range(start, len(lines)), *range(start)]:
        if entry.search(lines[i]):
            return i + 1
    return 0
