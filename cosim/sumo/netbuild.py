"""Reproducible builds of the road networks in sumo_nets/ from their plain-XML sources.

One network = one folder ``sumo_nets/src/NAME/`` holding ``NAME.nod.xml``, ``NAME.edg.xml``,
optionally ``NAME.con.xml`` and ``NAME.tll.xml``, and optionally ``netconvert.args`` (extra
netconvert flags, one flag with its value per line, ``#`` starts a comment). The build writes
``sumo_nets/NAME.net.xml``.

Reproducible: netconvert's own header comment (build time and absolute input paths) is replaced
by a fixed one carrying a sha256 of the sources, the flags and the netconvert version; a build
whose hash matches the existing file is skipped. Two builds of the same sources are byte-identical.

CLI: ``python -m cosim.sumo.netbuild [--force] [NAME ...]`` rebuilds all networks (or the named
ones).
"""

from __future__ import annotations

import argparse
import hashlib
import os
import re
import shlex
import subprocess
import sys
from functools import cache
from pathlib import Path

from cosim.paths import NETS_DIR
from cosim.sumo.home import sumo_binary, sumo_home

SOURCES_DIR = NETS_DIR / "src"
ARGS_FILE = "netconvert.args"

# Applied to every network. Coordinates stay as written in the sources (all kept positive), so
# scenario files can use source coordinates directly; U-turns at dead ends are never wanted here.
DEFAULT_FLAGS: tuple[str, ...] = ("--offset.disable-normalization", "--no-turnarounds")
# Bump when the post-processing of netconvert's output changes, so committed nets rebuild.
OUTPUT_FORMAT = "cosim.netbuild/2"

# netconvert file option for each optional plain-XML suffix.
_SOURCE_OPTIONS: tuple[tuple[str, str, bool], ...] = (
    ("nod.xml", "--node-files", True),
    ("edg.xml", "--edge-files", True),
    ("con.xml", "--connection-files", False),
    ("tll.xml", "--tllogic-files", False),
)
_NETCONVERT_HEADER = re.compile(r"<!-- generated on .*?-->\n", re.DOTALL)
_OUR_HEADER = re.compile(r"<!-- cosim\.netbuild sources_sha256=([0-9a-f]{64}) ")


class NetBuildError(RuntimeError):
    """netconvert failed or a network folder is incomplete; the message carries netconvert's
    stderr."""


@cache
def netconvert_version() -> str:
    """First line of ``netconvert --version``, e.g. 'Eclipse SUMO netconvert 1.28.0'."""
    done = subprocess.run(
        [str(sumo_binary("netconvert")), "--version"], capture_output=True, text=True, check=True
    )
    return done.stdout.splitlines()[0].strip()


def source_files(source_dir: Path) -> dict[str, Path]:
    """netconvert file option -> path, for the sources present in ``source_dir``."""
    name = source_dir.name
    found: dict[str, Path] = {}
    for suffix, option, required in _SOURCE_OPTIONS:
        path = source_dir / f"{name}.{suffix}"
        if path.is_file():
            found[option] = path
        elif required:
            raise NetBuildError(f"network {name!r}: missing {path}")
    return found


def extra_flags(source_dir: Path) -> list[str]:
    """Flags from ``netconvert.args`` (empty when the file is absent)."""
    path = source_dir / ARGS_FILE
    if not path.is_file():
        return []
    flags: list[str] = []
    for line in path.read_text().splitlines():
        flags.extend(shlex.split(line, comments=True))
    return flags


def sources_sha256(source_dir: Path) -> str:
    """sha256 over everything that decides the built bytes: sources, flags, netconvert version."""
    digest = hashlib.sha256()
    digest.update(OUTPUT_FORMAT.encode() + b"\0" + netconvert_version().encode())
    digest.update("\0".join(DEFAULT_FLAGS).encode())
    paths = sorted(source_files(source_dir).values())
    if (source_dir / ARGS_FILE).is_file():
        paths.append(source_dir / ARGS_FILE)
    for path in paths:
        digest.update(b"\0" + path.name.encode() + b"\0")
        digest.update(path.read_bytes())
    return digest.hexdigest()


def stored_sha256(net_path: Path) -> str | None:
    """The sources hash recorded in a built net's header, or None."""
    if not net_path.is_file():
        return None
    with net_path.open("r", encoding="utf-8") as f:
        match = _OUR_HEADER.search(f.read(4096))
    return match.group(1) if match else None


def _header(sha: str, flags: list[str]) -> str:
    # "--" is illegal inside an XML comment, so flags are listed without their leading dashes.
    listed = " ".join(flag.lstrip("-") for flag in flags).replace("--", "- -")
    return (
        # The header's words are part of the built bytes (and of the committed nets): kept as
        # first written, the module's old name included.
        f'<!-- cosim.netbuild sources_sha256={sha} netconvert="{netconvert_version()}"\n'
        f"     netconvert flags (leading dashes dropped): {listed}\n"
        "     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->\n"
    )


def _run_netconvert(source_dir: Path, tmp_path: Path, flags: list[str]) -> None:
    cmd = [str(sumo_binary("netconvert"))]
    for option, path in source_files(source_dir).items():
        cmd += [option, str(path)]
    cmd += [*flags, "--output-file", str(tmp_path)]
    env = {**os.environ, "SUMO_HOME": str(sumo_home())}
    done = subprocess.run(cmd, capture_output=True, text=True, env=env, check=False)
    if done.returncode != 0 or not tmp_path.is_file():
        tmp_path.unlink(missing_ok=True)
        raise NetBuildError(
            f"netconvert failed for {source_dir.name!r} (exit {done.returncode}):\n"
            f"{done.stderr.strip()}\ncommand: {shlex.join(cmd)}"
        )


def build_net(source_dir: Path, out_path: Path | None = None, force: bool = False) -> Path:
    """Build ``source_dir`` (a ``sumo_nets/src/NAME`` folder) into ``out_path``.

    ``out_path`` defaults to ``sumo_nets/NAME.net.xml``. Skips netconvert when the file there
    already records the current sources hash (unless ``force``). Returns ``out_path``.
    """
    source_dir = Path(source_dir)
    out_path = Path(out_path) if out_path is not None else NETS_DIR / f"{source_dir.name}.net.xml"
    sha = sources_sha256(source_dir)
    if not force and stored_sha256(out_path) == sha:
        return out_path
    flags = [*DEFAULT_FLAGS, *extra_flags(source_dir)]
    out_path.parent.mkdir(parents=True, exist_ok=True)
    tmp_path = out_path.with_name(f".{out_path.name}.tmp")
    _run_netconvert(source_dir, tmp_path, flags)
    text, n_replaced = _NETCONVERT_HEADER.subn(_header(sha, flags), tmp_path.read_text(), count=1)
    if n_replaced != 1:
        tmp_path.unlink(missing_ok=True)
        raise NetBuildError(f"unexpected netconvert header in {tmp_path}; cannot strip timestamp")
    tmp_path.write_text(text, encoding="utf-8")
    tmp_path.replace(out_path)  # atomic: readers never see a half-written net
    return out_path


def network_names() -> list[str]:
    """Names of all networks with a source folder."""
    return sorted(p.name for p in SOURCES_DIR.iterdir() if (p / f"{p.name}.nod.xml").is_file())


def net_path(name: str) -> Path:
    """Committed built net of a network, ``sumo_nets/NAME.net.xml``."""
    return NETS_DIR / f"{name}.net.xml"


def source_dir(name: str) -> Path:
    """Source folder of a network (also holds its demand files, ``NAME*.rou.xml``)."""
    return SOURCES_DIR / name


def demand_files(name: str) -> list[Path]:
    """A network's demand files (``NAME.rou.xml`` vehicles, ``NAME.ped.rou.xml`` pedestrians)."""
    return sorted(source_dir(name).glob(f"{name}*.rou.xml"))


def build_all(force: bool = False) -> list[Path]:
    """Build every network in sumo_nets/src/ into sumo_nets/; returns the net paths."""
    return [build_net(source_dir(name), force=force) for name in network_names()]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m cosim.sumo.netbuild", description=__doc__)
    parser.add_argument("names", nargs="*", help="networks to build (default: all)")
    parser.add_argument("--force", action="store_true", help="rebuild even if up to date")
    args = parser.parse_args(argv)
    names = args.names or network_names()
    for name in names:
        out = net_path(name)
        before = stored_sha256(out)
        try:
            build_net(source_dir(name), force=args.force)
        except NetBuildError as err:
            print(err, file=sys.stderr)
            return 1
        state = "up to date" if before == stored_sha256(out) and not args.force else "built"
        print(f"{name}: {state} -> {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
