"""Typed, strict reading of TOML tables into frozen dataclasses.

Every problem becomes one `ConfigError` naming the file, the line (when it can be found) and
the key, and saying what was expected. Unknown keys are rejected; numbers must be finite, and a
dataclass may bound its number fields with a `LIMITS` class attribute (name -> `Limit`).
"""

from __future__ import annotations

import dataclasses
import errno
import functools
import math
import os
import re
import stat
import sys
import types
import typing
from pathlib import Path
from typing import Any, get_args, get_origin


class ConfigError(ValueError):
    """A bad scenario file: the message is meant for the user, as is."""


@dataclasses.dataclass(frozen=True)
class Limit:
    """Closed bounds [lo, hi] of a number field; lo_open excludes lo itself."""

    lo: float
    hi: float
    lo_open: bool = False
    unit: str = ""

    def holds(self, value: float) -> bool:
        above = value > self.lo if self.lo_open else value >= self.lo
        return above and value <= self.hi

    def describe(self) -> str:
        def fmt(x: float) -> str:
            return str(int(x)) if float(x).is_integer() and abs(x) < 1e15 else f"{x:g}"

        bracket = "(" if self.lo_open else "["
        unit = f" {self.unit}" if self.unit else ""
        return f"{bracket}{fmt(self.lo)}, {fmt(self.hi)}]{unit}"


def limits_of(cls: type) -> dict[str, Limit]:
    return dict(getattr(cls, "LIMITS", {}))


# ---- files the user names -------------------------------------------------------------------
# pathlib raises for some names instead of answering (a NUL, a name longer than the file system
# allows, a symlink loop): these helpers answer with a message and never raise.
MAX_FILE_NAME_BYTES = 255  # one path component, on every common file system
MAX_PATH_BYTES = 4000  # PATH_MAX is 4096 on Linux
FILE_NOT_FOUND = "file not found"  # how file_problem's answer starts where nothing is there


def shown_path(path: Path | str, limit: int = 400) -> str:
    """A path as a message shows it: one line (control characters escaped), cut in the middle
    when long."""
    text = str(path)
    if not text.isprintable():
        text = ascii(text)[1:-1]
    return text if len(text) <= limit else f"{text[: limit // 2]}...{text[-limit // 2 :]}"


def one_line(message: str) -> str:
    """A message as the command line prints it: one line, whatever it quotes (a user's
    exception, a tool's output over several lines), its lines joined with " | " and any other
    control character escaped."""
    text = " | ".join(line.strip() for line in message.splitlines() if line.strip())
    return "".join(c if c.isprintable() else ascii(c)[1:-1] for c in text)


def path_name_problem(path: Path | str) -> str | None:
    """Why no file can have this name (empty, a NUL, a part or the whole too long), or None."""
    text = str(path)
    if not text:
        return "an empty path"
    if "\x00" in text:
        return f"{shown_path(text)}: a path cannot hold a NUL character"
    try:
        encoded = os.fsencode(text)
    except UnicodeError:
        return f"{shown_path(text)}: not a valid file name"
    longest = max((len(part) for part in encoded.split(b"/")), default=0)
    if longest > MAX_FILE_NAME_BYTES or len(encoded) > MAX_PATH_BYTES:
        return (
            f"{shown_path(text, 100)}: a file name or path longer than the file system allows "
            f"(at most {MAX_FILE_NAME_BYTES} bytes a name, {MAX_PATH_BYTES} a path)"
        )
    return None


def file_problem(path: Path) -> str | None:
    """Why `path` is not an existing regular file, or None (it says what the path is instead)."""
    problem = path_name_problem(path)
    if problem:
        return problem
    try:
        mode = path.stat().st_mode
    except OSError as exc:
        if exc.errno in (errno.ENOENT, errno.ENOTDIR):
            return f"{FILE_NOT_FOUND}: {shown_path(path)}"
        if exc.errno == errno.ELOOP:
            return f"{shown_path(path)}: a loop of symbolic links"
        return f"{shown_path(path)}: cannot be read ({exc.strerror or exc})"
    if stat.S_ISDIR(mode):
        return f"{shown_path(path)} is a folder, expected a file"
    if not stat.S_ISREG(mode):
        return f"{shown_path(path)} is not a regular file (a device or pipe?)"
    return None


def whole_read_problem(path: Path, limit_bytes: int) -> str | None:
    """Why a file that is read whole must not be (a pipe or device: the read never ends, or
    reads forever from /dev/zero; more than `limit_bytes`: memory), or None. A missing file or
    a folder is None: the read itself says so."""
    try:
        st = path.stat()
    except (OSError, ValueError):
        return None
    if stat.S_ISDIR(st.st_mode):
        return None
    if not stat.S_ISREG(st.st_mode):
        return "a device or pipe, not a regular file"
    if st.st_size > limit_bytes:
        return f"{st.st_size / 2**20:.0f} MiB, larger than the {limit_bytes // 2**20} MiB read"
    return None


def named_file_problem(path: Path, what: str) -> str | None:
    """file_problem worded for a file the user gave as `what` ("scenario file", "OSM file"):
    "PATH: WHAT not found" where nothing is there, "PATH: not a WHAT: why" otherwise."""
    problem = file_problem(path)
    if problem is None:
        return None
    if problem.startswith(FILE_NOT_FOUND):
        return f"{shown_path(path)}: {what} not found"
    article = "an" if what[0].lower() in "aeio" else "a"
    return f"{shown_path(path)}: not {article} {what}: {problem}"


def resolved(path: Path, what: str) -> Path:
    """path.resolve(), or one ConfigError (`what` names the option or file) where the name
    cannot be resolved (a symlink loop, a name too long)."""
    problem = path_name_problem(path)
    if problem:
        raise ConfigError(f"{what}: {problem}")
    try:
        return path.resolve()
    except (OSError, RuntimeError) as exc:  # RuntimeError: a symlink loop (Python < 3.13)
        raise ConfigError(f"{what}: {shown_path(path)} cannot be resolved ({exc})") from exc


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

    def item(self, key: str, index: int) -> Where:
        """Item `index` of the array of tables `key`: its own `[[...key]]` header when it has
        one (before the next top-level `[[...]]` that is not one of them), else this table's."""
        lines = self.text.splitlines()
        header = re.compile(rf"^\s*\[\[\s*([\w.]+\.)?{re.escape(key)}\s*\]\]")
        line, seen = self.header_line, -1
        for i in range(self.header_line, len(lines)):  # header_line is 1-based: starts after it
            if header.match(lines[i]):
                seen += 1
                if seen == index:
                    line = i + 1
                    break
            elif re.match(r"^\s*\[\[", lines[i]):
                break
        joined = f"{self.key_path}.{key}[{index}]" if self.key_path else f"{key}[{index}]"
        return Where(self.path, self.text, joined, line)

    def line_of(self, key: str) -> int:
        """Best-effort line number of `key = ...` at or after the table header."""
        lines = self.text.splitlines()
        # a quoted dotted key ("ego.depart_speed_mps" = ...) as written, else its last part
        for name in dict.fromkeys((key, key.rsplit(".", 1)[-1])):
            pattern = re.compile(rf"^\s*\"?{re.escape(name)}\"?\s*=")
            inline = re.compile(rf"[{{,]\s*\"?{re.escape(name)}\"?\s*=")
            for i in range(max(self.header_line - 1, 0), len(lines)):
                if pattern.match(lines[i]) or inline.search(lines[i]):
                    return i + 1
        return self.header_line

    def error(self, key: str | None, message: str) -> ConfigError:
        line = self.line_of(key) if key else self.header_line
        where = f"{self.path}:{line}" if line else str(self.path)
        dotted = self.child(key).key_path if key else (self.key_path or "(top level)")
        if not dotted.isprintable():  # a key with control characters: still one line
            dotted = ascii(dotted)
        return ConfigError(f"{where}: {dotted}: {message}")


def _type_name(tp: Any) -> str:
    origin = get_origin(tp)
    if origin in (list, tuple):
        args = get_args(tp)
        if not args:
            return "a list"
        item = args[0]
        plural = {str: "strings", int: "integers", float: "numbers", bool: "true/false values"}
        items = plural.get(item, "tables" if dataclasses.is_dataclass(item) else "values")
        return f"a list of {items}"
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


def shown_value(value: Any, limit: int = 60) -> str:
    """repr of a value, cut short: a message stays one readable line."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _fits(value: Any, tp: Any) -> bool:
    """Whether `value` is of the kind `tp` takes (a table for a table, a list for a list ...)."""
    origin = get_origin(tp)
    if dataclasses.is_dataclass(tp) or tp is dict or origin is dict:
        return isinstance(value, dict)
    if origin in (list, tuple):
        return isinstance(value, list)
    if tp is float:
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if tp is int:
        return isinstance(value, int) and not isinstance(value, bool)
    return tp is Any or (isinstance(tp, type) and isinstance(value, tp))


def _check_limit(cls: type, name: str, value: Any, where: Where) -> None:
    limit = limits_of(cls).get(name)
    if limit is None or value is None or isinstance(value, bool):
        return
    if isinstance(value, (int, float)) and not limit.holds(value):
        shown = shown_value(value)
        raise where.error(name, f"expected a number in {limit.describe()}, got {shown}")


def _coerce(value: Any, tp: Any, where: Where, key: str) -> Any:
    origin = get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        options = get_args(tp)
        if value is None and type(None) in options:
            return None
        fitting = [o for o in options if o is not type(None) and _fits(value, o)]
        if len(fitting) == 1:  # its own, more precise message (e.g. the bad key of a table)
            return _coerce(value, fitting[0], where, key)
        for option in fitting:
            try:
                return _coerce(value, option, where, key)
            except ConfigError:
                continue
        raise where.error(key, f"expected {_type_name(tp)}, got {shown_value(value)}")
    if origin in (list, tuple):
        if not isinstance(value, list):
            raise where.error(key, f"expected {_type_name(tp)}, got {shown_value(value)}")
        (item_tp, *_) = get_args(tp) or (Any,)
        if dataclasses.is_dataclass(item_tp):
            items = []
            for i, v in enumerate(value):
                if not isinstance(v, dict):
                    raise where.error(key, f"item {i}: expected a table, got {shown_value(v)}")
                items.append(from_table(item_tp, v, where.item(key, i)))
            return tuple(items)
        return tuple(_coerce(v, item_tp, where, key) for v in value)
    if origin is dict or tp is dict:
        if not isinstance(value, dict):
            raise where.error(key, f"expected a table, got {shown_value(value)}")
        return dict(value)
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, dict):
            raise where.error(key, f"expected a table, got {shown_value(value)}")
        return from_table(tp, value, where.child(key))
    if tp is Any:
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise where.error(key, f"expected a number, got {shown_value(value)}")
        try:
            number = float(value)  # an integer of 400 digits is valid TOML to tomllib
        except OverflowError:
            number = math.inf
        if not math.isfinite(number):
            raise where.error(key, f"expected a finite number, got {shown_value(value)}")
        if number != 0.0 and abs(number) < sys.float_info.min:
            # a subnormal number: SUMO refuses it mid-run ("Invalid departSpeed '1e-310'")
            raise where.error(
                key,
                f"expected 0 or a number of at least {sys.float_info.min:.4g} in size, got "
                f"{shown_value(value)} (write 0)",
            )
        return number
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise where.error(key, f"expected an integer, got {shown_value(value)}")
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise where.error(key, f"expected true or false, got {shown_value(value)}")
        return value
    if tp is str:
        if not isinstance(value, str):
            raise where.error(key, f"expected a string, got {shown_value(value)}")
        return value
    raise TypeError(f"unsupported field type {tp!r}")


@functools.cache
def _type_hints(cls: type) -> dict[str, Any]:
    """typing.get_type_hints of a dataclass, once: it evaluates every annotation each call, the
    most of reading a file of many scenarios."""
    return typing.get_type_hints(cls)


def check_partial(cls: type, table: dict[str, Any], where: Where) -> None:
    """Check the keys and types of a partial table (e.g. [defaults]) against `cls`."""
    hints = _type_hints(cls)
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(table) - names)
    if unknown:
        raise where.error(unknown[0], f"unknown key (expected one of: {', '.join(sorted(names))})")
    for name, value in table.items():
        tp = hints[name]
        nested = [a for a in (get_args(tp) or (tp,)) if dataclasses.is_dataclass(a)]
        if nested and get_origin(tp) in (list, tuple):
            # an array of tables replaces the scenario's whole (never merged): each item whole
            _coerce(value, tp, where, name)
        elif nested and isinstance(value, dict):
            check_partial(nested[0], value, where.child(name))
        elif nested:  # else a scenario that gives its own table would hide it without a word
            raise where.error(name, f"expected a table, got {shown_value(value)}")
        else:
            _check_limit(cls, name, _coerce(value, tp, where, name), where)


def from_table(cls: type, table: dict[str, Any], where: Where) -> Any:
    """Build dataclass `cls` from a TOML table, strictly."""
    hints = _type_hints(cls)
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
    try:
        obj = cls(**kwargs)
    except (TypeError, ValueError) as exc:  # a __post_init__ of its own
        for name in kwargs:  # a bound it enforces too: named here with its key and line
            _check_limit(cls, name, kwargs[name], where)
        raise where.error(None, str(exc)) from exc
    check = getattr(obj, "check", None)
    if check is not None:
        problem = check()
        if problem:
            key, message = problem
            raise where.error(key, message)
    for name in kwargs:  # after check(): its messages say more where both apply
        _check_limit(cls, name, kwargs[name], where)
    return obj
