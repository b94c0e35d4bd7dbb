"""The session's error type (its own module so every part of the session can raise it)."""


class SessionError(RuntimeError):
    """SUMO refused to start or failed mid-run; the message names the cause from SUMO's log."""
