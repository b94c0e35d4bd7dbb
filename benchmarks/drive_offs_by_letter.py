"""How the expert drives off from a red, by the letter its link shows after the change: per
network of a data folder's split, the drive-offs (benchmarks/drive_off_open_loop.py's: a red
the ego stood at for 2 s ends), the median speed 2-12 s after the change and the share still
under 3.5 m/s at 6 s, for a priority green `G` and a minor green `g` (a turn that gives way,
where idm may wait inside the junction: docs/reference_agents.md, "giving way at a junction").

Why: the raster draws the two greens 16 grey levels apart, and a lane's approach at the most
restrictive of its links, so a drive-off at `g` that crawls and waits looks much like one at `G`
(docs/training_stages.md, "Minor greens drawn less often").

    .venv/bin/python benchmarks/drive_offs_by_letter.py DATA [--split train]
"""

from __future__ import annotations

import argparse
from collections import defaultdict
from pathlib import Path

import numpy as np
from drive_off_open_loop import drive_off_ticks

from agent.checkpoint import raster_config_for
from agent.config import ModelConfig
from agent.dataset import EpisodeStore
from cosim.metrics.view import EpisodeView
from cosim.results.trace import signal_ahead
from cosim.world.state import TICK_S

AFTER_S = (2, 4, 6, 8, 10, 12)
CRAWL_MPS = 3.5
CRAWL_AT_S = 6


def speeds_after(data: Path, split: str) -> dict[tuple[str, str], np.ndarray]:
    """(net, letter after the change) -> (drive-offs, len(AFTER_S)) speeds, NaN past the end."""
    store = EpisodeStore(data, split, raster_config_for(ModelConfig.default()))
    rows: dict[tuple[str, str], list[list[float]]] = defaultdict(list)
    for episode in range(len(store)):
        log, _, _ = store.episode(episode)
        view = EpisodeView(log)
        letters, _ = signal_ahead(view)
        speed = view.ego_speed_mps
        for k in drive_off_ticks(view):
            at = [k + int(round(s / TICK_S)) for s in AFTER_S]
            rows[(store.entries[episode]["net"], str(letters[k]))].append(
                [float(speed[t]) if t < len(speed) else np.nan for t in at]
            )
    return {key: np.array(r) for key, r in rows.items()}


def _line(label: str, speeds: np.ndarray) -> str:
    median = np.nanmedian(speeds, axis=0)
    crawl = np.nanmean(speeds[:, AFTER_S.index(CRAWL_AT_S)] < CRAWL_MPS)
    cells = " ".join(f"{m:5.1f}" for m in median)
    return f"{label:34s} {len(speeds):5d} {cells} {crawl:9.2f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("data", type=Path)
    parser.add_argument("--split", default="train")
    args = parser.parse_args()
    groups = speeds_after(args.data, args.split)
    head = " ".join(f"{f'+{s}s':>5s}" for s in AFTER_S)
    print(f"{'net, letter after the red':34s} {'n':>5s} {head} {'<3.5@6s':>9s}")
    for (net, letter), speeds in sorted(groups.items()):
        print(_line(f"{net} {letter}", speeds))
    for letter in sorted({letter for _, letter in groups}):
        every = np.concatenate([s for (_, lt), s in groups.items() if lt == letter])
        print(_line(f"all {letter}", every))


if __name__ == "__main__":
    main()
