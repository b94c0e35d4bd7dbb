"""Users' own policies: by reference (`path/to/file.py:ATTR`, `package.module:ATTR`) and by name
through the `cosim.agents` entry-point group.

A reference's ATTR is a class or a factory called with no arguments that returns a Policy, or an
`AgentFactory` (which gets the weights, `REF:WEIGHTS` or the scenario's `weights`). An entry
point names either an `AgentFactory` (a policy made from optional weights, with the
dataclass its `agent_options` must fit) or, like a reference, a class or factory.

A source checkout whose installed metadata predates an entry point of its own pyproject.toml
(an editable install made before the entry point was added) still finds it: the checkout's
pyproject.toml is read when the installed metadata lacks the name.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib
import importlib.metadata
import importlib.util
import inspect
import os
import re
import sys
import traceback
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from types import ModuleType
from typing import Any, NoReturn

import numpy as np
import tomllib

from cosim.paths import REPO_ROOT
from cosim.policy.api import Policy

ENTRY_POINT_GROUP = "cosim.agents"
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_MODULE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*")


class PluginError(ValueError):
    """A reference or entry point that does not give a policy (the message says why)."""


# What a user's code may raise while it is imported, makes its policy or drives: anything,
# SystemExit too (a module that parses its own command line at import, a `sys.exit()` left in),
# GeneratorExit and the user's own BaseException subclasses, which would otherwise end the
# command with a traceback; never the user's own Ctrl-C: each `except USER_CODE_ERRORS` comes
# after an `except KeyboardInterrupt: raise`, as in UserCode.
USER_CODE_ERRORS = (BaseException,)


class _KeptProcess:
    """What a user's code must not change of the harness's process while it runs there: the
    working folder (a policy's os.chdir() moved every relative path the harness writes after
    it: results.json went to another folder, `cosim render`'s frames failed) is set back when
    the code returns; its os._exit() raises SystemExit instead (in this process it ended the
    whole command with status 0 and nothing written), except in a child the code forked."""

    __slots__ = ("cwd", "exit", "pid")

    def __init__(self) -> None:
        try:
            self.cwd: str | None = os.getcwd()
        except OSError:  # a working folder removed under the harness: nothing to set back
            self.cwd = None
        self.exit, self.pid = os._exit, os.getpid()
        os._exit = self._exit_raises  # type: ignore[assignment]

    def _exit_raises(self, code: int) -> NoReturn:
        if os.getpid() != self.pid:  # a child process the user's code forked: its own exit
            self.exit(code)
        raise SystemExit(f"os._exit({code})")

    def restore(self) -> None:
        os._exit = self.exit
        if self.cwd is not None:
            with contextlib.suppress(OSError):  # the harness's folder removed meanwhile
                os.chdir(self.cwd)


@contextlib.contextmanager
def kept_process() -> Iterator[None]:
    """_KeptProcess around a user's code that is not called through UserCode (its import,
    its factory)."""
    kept = _KeptProcess()
    try:
        yield
    finally:
        kept.restore()


class UserCode:
    """`with UserCode(Error, "agent {!r} raised in act: {raised}", label):` around a user's
    own code: the user's Ctrl-C ends the command; anything else the code raises (sys.exit()
    and os._exit() too) becomes Error, its message the template with the args and `raised`
    filled in (the exception's type and text); the working folder is the harness's again
    after it (_KeptProcess). A class, not a generator: it wraps the policy every tick, and
    the message is formatted only when something was raised."""

    __slots__ = ("error", "template", "args", "kept")

    def __init__(self, error: Callable[[str], Exception], template: str, *args: Any) -> None:
        self.error, self.template, self.args = error, template, args

    def __enter__(self) -> None:
        self.kept = _KeptProcess()

    def __exit__(
        self, kind: type[BaseException] | None, exc: BaseException | None, _tb: Any
    ) -> bool:
        self.kept.restore()
        if exc is None or isinstance(exc, KeyboardInterrupt):
            return False  # nothing raised, or the user's Ctrl-C: it goes on up
        raised = f"{type(exc).__name__}: {exc}"  # USER_CODE_ERRORS: any other exception
        raise self.error(self.template.format(*self.args, raised=raised)) from exc


# The harness's own code: a user's failure is placed at its last line outside of it.
_HARNESS_DIR = str(Path(__file__).resolve().parents[1]) + os.sep


def raised_at(exc: BaseException) -> str:
    """' (at FILE:LINE)': the last line outside the harness that `exc` passed through (the
    user's own, not the harness's call of it nor its stand-in for os._exit), or ''."""
    frames = traceback.extract_tb(exc.__traceback__)
    mine = [f for f in frames if not f.filename.startswith("<")]  # not <frozen importlib...>
    mine = [f for f in mine if not str(Path(f.filename).resolve()).startswith(_HARNESS_DIR)]
    return f" (at {Path(mine[-1].filename).name}:{mine[-1].lineno})" if mine else ""


def absolute_path(path: Path) -> Path:
    """path.resolve() where it can be resolved; absolute and unresolved where not (a symlink
    loop, a name too long): the check that reads it then names the problem."""
    try:
        return path.resolve()
    except (OSError, RuntimeError, ValueError):
        return Path.cwd() / path if not path.is_absolute() else path


@dataclass(frozen=True)
class AgentFactory:
    """How a registered name makes its policy.

    make: weights path (or None) -> the policy; options: the dataclass its `agent_options` must
    fit, returned by a call so that heavy imports (torch) wait until options are checked.
    """

    make: Callable[[str | None], Policy]
    options: Callable[[], type] | None = None


def is_reference(text: str) -> bool:
    """`FILE.py:ATTR` or `package.module:ATTR` (ATTR an identifier)."""
    target, sep, attr = text.rpartition(":")
    if not sep or not _IDENTIFIER.fullmatch(attr):
        return False
    return target.endswith(".py") or bool(_MODULE.fullmatch(target))


def resolve_reference(text: str, base_dir: Path) -> str:
    """A file reference with its path made absolute against base_dir; others unchanged."""
    target, _, attr = text.rpartition(":")
    if not target.endswith(".py"):
        return text
    return f"{absolute_path(base_dir / Path(target).expanduser())}:{attr}"


def _module_from_file(path: Path) -> ModuleType:
    # One module per file and process, under a name no other import can take.
    name = "cosim_plugin_" + hashlib.sha1(str(path).encode()).hexdigest()[:12]
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise PluginError(f"{path} cannot be loaded as a Python module")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses and pickling look their module up here
    try:
        with kept_process():
            spec.loader.exec_module(module)
    except KeyboardInterrupt:  # the user's Ctrl-C ends the command
        raise
    except USER_CODE_ERRORS as exc:
        del sys.modules[name]
        # the file's own line that raised (a SyntaxError's message names its line itself)
        frames = traceback.extract_tb(exc.__traceback__)
        lines = [f.lineno for f in frames if f.filename == str(path)]
        at = f" (at {path.name}:{lines[-1]})" if lines and not isinstance(exc, SyntaxError) else ""
        raise PluginError(f"importing {path} failed: {type(exc).__name__}: {exc}{at}") from exc
    return module


def load_reference(text: str) -> Callable[[], Any] | AgentFactory:
    """The class, factory or AgentFactory a reference names (imported now: errors come before
    any run)."""
    target, _, attr = text.rpartition(":")
    if target.endswith(".py"):
        path = Path(target)
        try:
            found = path.is_file()
        except (OSError, ValueError):  # a name too long, a NUL
            found = False
        if not found:
            try:
                folder = path.is_dir()
            except (OSError, ValueError):
                folder = False
            if folder:
                raise PluginError(f"{path} is a folder, expected a Python file (FILE.py:ATTR)")
            raise PluginError(f"file not found: {path}")
        module, where = _module_from_file(path), str(path)
    else:
        with UserCode(PluginError, "cannot import module {!r} ({raised})", target):
            module = importlib.import_module(target)
        where = f"module {target!r}"
    try:
        obj = getattr(module, attr)
    except AttributeError:
        raise PluginError(f"{where} defines no {attr!r}") from None
    except KeyboardInterrupt:  # the user's Ctrl-C ends the command
        raise
    except USER_CODE_ERRORS as exc:  # a module __getattr__ of the user's that raises
        raise PluginError(f"{where}: reading {attr!r} raised {type(exc).__name__}: {exc}") from exc
    if not callable(obj) and not isinstance(obj, AgentFactory):
        raise PluginError(
            f"{attr!r} in {where} is a {type(obj).__name__}, not a class, factory or AgentFactory"
        )
    return obj


def as_factory(obj: Any) -> AgentFactory:
    """An AgentFactory as is; a class or factory wrapped: called with no arguments, it takes no
    weights, and weights given to it are refused rather than dropped."""
    if isinstance(obj, AgentFactory):
        return obj
    options = getattr(obj, "options_type", None)

    def make(weights: str | None) -> Any:
        if weights is not None:
            what = "class" if inspect.isclass(obj) else "factory"
            raise PluginError(
                f"takes no weights ({getattr(obj, '__name__', obj)!r} is a {what} called with "
                f"no arguments; got weights {weights}): drop them, pass the policy its files "
                "through agent_options, or make ATTR a cosim.AgentFactory, whose make(weights) "
                "gets them"
            )
        return obj()

    return AgentFactory(make=make, options=(lambda: options) if inspect.isclass(options) else None)


def checked_policy(policy: Any, label: str) -> Policy:
    """What a factory returned, if it can be driven (act, and reset when it has one)."""
    if not callable(getattr(policy, "act", None)):
        raise PluginError(
            f"{label} made a {type(policy).__name__}, not a Policy "
            "(it needs a method act(observation) -> Trajectory)"
        )
    reset = getattr(policy, "reset", None)
    if reset is not None and not callable(reset):
        raise PluginError(f"{label}: its reset is not a method")
    with UserCode(PluginError, "{}: reading its drives_itself raised {raised}", label):
        drives = getattr(policy, "drives_itself", False)  # a property of the policy's: its code
    # Any truthy value (the string "no") made SUMO drive the ego and the policy's plans unused.
    if not isinstance(drives, (bool, np.bool_)):
        raise PluginError(
            f"{label}: its drives_itself is {drives!r}, expected True or False "
            "(True: SUMO drives the ego and act's plans are not used)"
        )
    return policy


def _checkout_entry_points() -> dict[str, str]:
    """name -> 'module:attr' of this source checkout's pyproject.toml (empty when installed
    from a wheel, where metadata is all there is)."""
    pyproject = REPO_ROOT / "pyproject.toml"
    try:
        doc = tomllib.loads(pyproject.read_text())
    except (OSError, tomllib.TOMLDecodeError):
        return {}
    if doc.get("project", {}).get("name") != "cosim":
        return {}
    table = doc["project"].get("entry-points", {}).get(ENTRY_POINT_GROUP, {})
    return {str(k): str(v) for k, v in table.items()}


@lru_cache(maxsize=1)
def entry_points() -> dict[str, str]:
    """name -> 'module:attr' of every `cosim.agents` entry point (read once per process;
    `entry_points.cache_clear()` re-reads)."""
    found = _checkout_entry_points()
    for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
        found[ep.name] = ep.value  # installed metadata wins over the checkout's own file
    return found


def load_entry_point(name: str) -> AgentFactory:
    value = entry_points()[name]
    module, _, attr = value.partition(":")
    failed = "entry point {} = {!r} ({}) does not load ({raised})"
    with UserCode(PluginError, failed, name, value, ENTRY_POINT_GROUP):
        obj = importlib.import_module(module)
        for part in attr.split(".") if attr else ():
            obj = getattr(obj, part)
    return as_factory(obj)
