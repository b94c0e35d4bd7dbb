"""Typed, strict reading of TOML tables into frozen dataclasses.

Every problem becomes one `ConfigError` naming the file, the line (when it can be found) and
the key, and saying what was expected. Unknown keys are rejected.
"""

from __future__ import annotations

import dataclasses
import re
import types
import typing
from pathlib import Path
from typing import Any, get_args, get_origin


class ConfigError(ValueError):
    """A bad scenario file: the message is meant for the user, as is."""


@dataclasses.dataclass(frozen=True)
class Where:
    """Where a table lives: the file, its text, and the dotted key path to it."""

    path: Path
    text: str
    key_path: str
    header_line: int = 0  # 1-based line of the table header, 0 if unknown

    def child(self, key: str) -> Where:
        joined = f"{self.key_path}.{key}" if self.key_path else key
        return Where(self.path, self.text, joined, self.header_line)

    def line_of(self, key: str) -> int:
        """Best-effort line number of `key = ...` at or after the table header."""
        lines = self.text.splitlines()
        pattern = re.compile(rf"^\s*\"?{re.escape(key)}\"?\s*=")
        for i in range(max(self.header_line - 1, 0), len(lines)):
            if pattern.match(lines[i]) or re.search(rf"[{{,]\s*{re.escape(key)}\s*=", lines[i]):
                return i + 1
        return self.header_line

    def error(self, key: str | None, message: str) -> ConfigError:
        line = self.line_of(key) if key else self.header_line
        where = f"{self.path}:{line}" if line else str(self.path)
        dotted = self.child(key).key_path if key else (self.key_path or "(top level)")
        return ConfigError(f"{where}: {dotted}: {message}")


def _type_name(tp: Any) -> str:
    origin = get_origin(tp)
    if origin in (list, tuple):
        args = get_args(tp)
        return f"a list of {_type_name(args[0])}" if args else "a list"
    if origin in (typing.Union, types.UnionType):
        return " or ".join(_type_name(a) for a in get_args(tp) if a is not type(None))
    if dataclasses.is_dataclass(tp):
        return "a table"
    return {
        str: "a string",
        int: "an integer",
        float: "a number",
        bool: "true or false",
        dict: "a table",
    }.get(tp, getattr(tp, "__name__", str(tp)))


def _coerce(value: Any, tp: Any, where: Where, key: str) -> Any:
    origin = get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        options = get_args(tp)
        if value is None and type(None) in options:
            return None
        errors = []
        for option in options:
            if option is type(None):
                continue
            try:
                return _coerce(value, option, where, key)
            except ConfigError as exc:
                errors.append(exc)
        raise where.error(key, f"expected {_type_name(tp)}, got {value!r}")
    if origin in (list, tuple):
        if not isinstance(value, list):
            raise where.error(key, f"expected {_type_name(tp)}, got {value!r}")
        (item_tp, *_) = get_args(tp) or (Any,)
        return tuple(_coerce(v, item_tp, where, key) for v in value)
    if origin is dict or tp is dict:
        if not isinstance(value, dict):
            raise where.error(key, f"expected a table, got {value!r}")
        return dict(value)
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, dict):
            raise where.error(key, f"expected a table, got {value!r}")
        return from_table(tp, value, where.child(key))
    if tp is Any:
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise where.error(key, f"expected a number, got {value!r}")
        return float(value)
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise where.error(key, f"expected an integer, got {value!r}")
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise where.error(key, f"expected true or false, got {value!r}")
        return value
    if tp is str:
        if not isinstance(value, str):
            raise where.error(key, f"expected a string, got {value!r}")
        return value
    raise TypeError(f"unsupported field type {tp!r}")


def check_partial(cls: type, table: dict[str, Any], where: Where) -> None:
    """Check the keys and types of a partial table (e.g. [defaults]) against `cls`."""
    hints = typing.get_type_hints(cls)
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(table) - names)
    if unknown:
        raise where.error(unknown[0], f"unknown key (expected one of: {', '.join(sorted(names))})")
    for name, value in table.items():
        tp = hints[name]
        nested = [a for a in (get_args(tp) or (tp,)) if dataclasses.is_dataclass(a)]
        if nested and isinstance(value, dict):
            check_partial(nested[0], value, where.child(name))
        elif not nested:
            _coerce(value, tp, where, name)


def from_table(cls: type, table: dict[str, Any], where: Where) -> Any:
    """Build dataclass `cls` from a TOML table, strictly."""
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(table) - set(fields))
    if unknown:
        known = ", ".join(sorted(fields))
        raise where.error(unknown[0], f"unknown key (expected one of: {known})")
    kwargs = {}
    for name, f in fields.items():
        if name in table:
            kwargs[name] = _coerce(table[name], hints[name], where, name)
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise where.error(None, f"missing required key '{name}'")
    obj = cls(**kwargs)
    check = getattr(obj, "check", None)
    if check is not None:
        problem = check()
        if problem:
            key, message = problem
            raise where.error(key, message)
    return obj
