"""The `cosim` command line: the parser and its dispatch (cosim.cli.command_line), the commands
beyond run and bench (commands) and the argument types that refuse a bad value with a clear
message (arg_types). `cosim.cli:main` is the console script's entry point.
"""

from cosim.cli.command_line import main

__all__ = ["main"]
