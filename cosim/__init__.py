"""cosim: closed-loop SUMO co-simulation harness for learned driving policies."""

__version__ = "0.1.0"
