"""`cosim bench loop|raster|model`: run one bench, print its figures (with --json one JSON
document on stdout and nothing else, so that it pipes into jq).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
from collections.abc import Iterator

from cosim.bench.loop import BENCH_LOOP_TICKS, bench_loop
from cosim.paths import DENSE_JUNCTION_SCENE
from cosim.policy.agents import UnknownAgentError, make_policy
from cosim.policy.api import Policy
from cosim.policy.guard import PolicyError, failure_cause
from cosim.policy.plugins import USER_CODE_ERRORS
from cosim.scenario.tomlschema import ConfigError, one_line, shown_path


def _print_human(result: dict) -> None:
    for key, value in result.items():
        if isinstance(value, dict):
            print(f"{key}:")
            for k, v in value.items():
                print(f"  {k}: {v}")
        else:
            print(f"{key}: {value}")


def _bench_policy(text: str) -> Policy:
    """--agent of `cosim bench loop`: one agent, parsed and checked as `cosim run --agent`
    checks it, made now; whatever stops it from being made is one ConfigError."""
    from cosim.suite.run import parse_agents

    specs = parse_agents(text) or []
    if len(specs) != 1:
        raise ConfigError(
            f"--agent {shown_path(text)}: the bench drives one agent, got {len(specs)}"
        )
    spec = specs[0]
    try:
        return make_policy(spec)
    except UnknownAgentError as exc:
        raise ConfigError(f"--agent {shown_path(text)}: {exc}") from exc
    except KeyboardInterrupt:  # the user's Ctrl-C ends the command
        raise
    except USER_CODE_ERRORS as exc:  # a weights file that does not load, a factory that raises
        said = f"{spec.label} failed: {type(exc).__name__}: {exc}" if spec.is_reference else exc
        raise ConfigError(f"--agent {shown_path(text)}: {said}") from exc


def bench_command(args: argparse.Namespace) -> int:
    loop_only = {"--actors": args.actors, "--agent": args.agent, "--ticks": args.ticks}
    given = [flag for flag, value in loop_only.items() if value is not None]
    if args.what != "loop" and given:  # a value given and then ignored would mislead
        print(
            f"cosim: error: {', '.join(given)}: apply to `cosim bench loop` only, "
            f"not to `cosim bench {args.what}`",
            file=sys.stderr,
        )
        return 2
    # With --json, whatever else writes to stdout while the bench runs (a policy's prints,
    # a library's, SUMO's own at the C level) goes to stderr: stdout holds the document only.
    with _stdout_to_stderr() if args.json else contextlib.nullcontext():
        result = _bench(args)
    if result is None:
        return 1
    if args.json:
        print(json.dumps(result, sort_keys=True))
    else:
        _print_human(result)
    return 0


def _bench(args: argparse.Namespace) -> dict | None:
    """The bench's figures, or None where the policy it drives failed (said on stderr)."""
    if args.what == "loop":
        agent = args.agent or "idm"
        policy = _bench_policy(agent)  # refused as `cosim run` refuses it, before SUMO runs
        try:
            return bench_loop(args.ticks or BENCH_LOOP_TICKS, args.actors, agent, policy)
        except PolicyError as exc:  # at run time: said as a run record says it
            print(f"cosim bench: failed: {one_line(failure_cause(exc))}", file=sys.stderr)
            return None
    if args.what == "raster":
        from cosim.bench.raster import bench_raster

        return bench_raster(DENSE_JUNCTION_SCENE)
    from agent.bench import bench_model_command

    return bench_model_command()


@contextlib.contextmanager
def _stdout_to_stderr() -> Iterator[None]:
    """Python's stdout and file descriptor 1 both point at stderr for the duration."""
    sys.stdout.flush()
    saved_fd = os.dup(1)
    os.dup2(2, 1)
    try:
        with contextlib.redirect_stdout(sys.stderr):
            yield
    finally:
        sys.stderr.flush()
        os.dup2(saved_fd, 1)
        os.close(saved_fd)
