"""Where the SUMO installation lives: the `eclipse-sumo` wheel, never a system SUMO.

Every SUMO binary and tool the harness runs is resolved here, so one Python environment
always pairs with one SUMO version.
"""

from __future__ import annotations

import os
import sys
from functools import cache
from pathlib import Path


@cache
def sumo_home() -> Path:
    """SUMO_HOME of the installed `sumo` package; exports SUMO_HOME if it is unset.

    SUMO's tools and XML schema validation look for the environment variable; without it every
    binary warns and skips validation.
    """
    import sumo  # the eclipse-sumo wheel; imported lazily so importing cosim stays cheap

    home = Path(sumo.SUMO_HOME).resolve()
    os.environ.setdefault("SUMO_HOME", str(home))
    return home


def sumo_binary(name: str) -> Path:
    """Path of a SUMO executable, e.g. ``sumo_binary("netconvert")``.

    Raises FileNotFoundError naming the path looked at when the wheel lacks it.
    """
    suffix = ".exe" if sys.platform == "win32" else ""
    path = sumo_home() / "bin" / f"{name}{suffix}"
    if not path.is_file():
        raise FileNotFoundError(
            f"SUMO binary {name!r} not found at {path}; is the eclipse-sumo package installed?"
        )
    return path


def sumo_tool(rel: str) -> Path:
    """Path of a script under SUMO's tools folder, e.g. ``sumo_tool("randomTrips.py")``."""
    path = sumo_home() / "tools" / rel
    if not path.is_file():
        raise FileNotFoundError(f"SUMO tool {rel!r} not found at {path}")
    return path
