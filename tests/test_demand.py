"""Seeded random trips: written where asked, whatever the caller's working folder."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
import sumolib

from cosim.scenario.config import RandomTrafficConfig
from cosim.sumo.demand import random_trips
from cosim.sumo.netbuild import net_path


def test_random_trips_with_relative_paths(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # datagen passes folders relative to where the user stands (`--out data/expert`), while
    # randomTrips runs inside the output folder: the relative paths must not be read from there.
    net = net_path("grid_signalized")
    monkeypatch.chdir(tmp_path)
    relative_net = Path(os.path.relpath(net, tmp_path))
    config = RandomTrafficConfig(period_s=5.0, seed=7, end_s=100.0)
    trips = random_trips(relative_net, config, Path("data") / "episode")
    assert trips.is_file()
    assert trips.resolve() == (tmp_path / "data" / "episode" / "random.trips.xml").resolve()
    edges = {edge.getID() for edge in sumolib.net.readNet(str(net)).getEdges()}
    parsed = list(sumolib.xml.parse(str(trips), "trip"))
    assert len(parsed) >= 5  # a trip every 5 s over 100 s, less the unroutable ones
    assert all(t.attr_from in edges and t.to in edges for t in parsed)
