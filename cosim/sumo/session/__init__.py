"""The SUMO session: the only package that imports libsumo.

One simulation per process (libsumo holds a single global simulation). `Session` starts SUMO
with safe options, inserts the ego, moves it where the harness says, reads snapshots and always
closes; `session.actors` adds scripted actors, `session.signals` drives the traffic lights.
"""

from cosim.sumo.session.core import EgoSpec, Session, SessionConfig, sumo_version
from cosim.sumo.session.errors import SessionError

__all__ = ["EgoSpec", "Session", "SessionConfig", "SessionError", "sumo_version"]
