"""Where the checkout's shipped data lives (networks, benchmark scenes, the default suite)."""

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]
NETS_DIR = REPO_ROOT / "sumo_nets"
BENCHMARKS_DIR = REPO_ROOT / "benchmarks"
DENSE_GRID_SCENE = BENCHMARKS_DIR / "dense_grid.toml"  # bench loop and model: 150+ vehicles
# bench raster: 100+ actors inside the ego's 80 m x 80 m view at a signalized junction
DENSE_JUNCTION_SCENE = BENCHMARKS_DIR / "dense_junction.toml"
