"""The command table: every command in `cosim --help`, no torch to build it, and shared options
that behave the same in every command."""

from __future__ import annotations

import json
import subprocess
import sys

from test_bad_inputs import STOP, refused

from cosim.cli import arguments
from cosim.cli.command_line import COMMANDS, build_parser
from cosim.scenario import generate

PROBE = """
import contextlib, io, json, sys
from cosim.cli.command_line import build_parser
help = io.StringIO()
with contextlib.redirect_stdout(help), contextlib.suppress(SystemExit):
    build_parser().parse_args(["--help"])
print(json.dumps([help.getvalue(), sorted({"torch", "libsumo", "cv2"} & set(sys.modules))]))
"""


def test_help_lists_every_command_and_loads_no_torch() -> None:
    done = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True)
    text, loaded = json.loads(done.stdout)
    assert loaded == []
    for command in COMMANDS:
        assert f"    {command.name} " in text or f"    {command.name}\n" in text, command.name
    assert len({c.name for c in COMMANDS}) == len(COMMANDS)


def test_shared_options_parse_the_same_in_every_command() -> None:
    parser = build_parser()
    run = parser.parse_args(["run", "s.toml", "--only", "a*", "--only", "b", "--seed", "3"])
    render = parser.parse_args(["render", "s.toml", "--only", "a*", "--only", "b", "--seed", "3"])
    assert run.only == render.only == ["a*", "b"] and run.seed == render.seed == 3
    generated = parser.parse_args(["generate", "n.net.xml", "--count", "1", "--out", "o.toml"])
    assert generated.seed == 1
    assert arguments.THROUGH_KINDS == generate.THROUGH_KINDS


def test_shared_options_refuse_the_same(write_toml, tmp_path, capsys) -> None:
    path = str(write_toml(STOP))
    out = tmp_path / "out"
    seed = "argument --seed: expected an integer in [0, 2147483647], got -1"
    for argv in (
        ["run", path, "--seed", "-1"],
        ["render", path, "--only", "follow", "--seed", "-1"],
        ["generate", path, "--count", "1", "--out", str(out), "--seed", "-1"],
    ):
        refused([*argv, "--out", str(out)] if argv[0] != "generate" else argv, capsys, seed, out)
    refused(
        ["render", path, "--only", "nothing*", "--out", str(out)],
        capsys,
        "--only nothing*: no variation matches (have: follow)",
        out,
    )
    refused(["render", path, "--out", str(out)], capsys, "the following arguments are required")
