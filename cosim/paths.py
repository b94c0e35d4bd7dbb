"""Where the checkout's shipped data lives (networks, benchmark scenes, the default suite)."""

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]
NETS_DIR = REPO_ROOT / "sumo_nets"
BENCHMARKS_DIR = REPO_ROOT / "benchmarks"
