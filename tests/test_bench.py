"""`cosim bench loop --actors N / --agent`: its options refused before anything runs, the
background cars really in SUMO, and what one short run reports."""

from pathlib import Path

import pytest

from cosim.bench import loop as bench_loop_module
from cosim.bench import traffic as bench_traffic
from cosim.bench.loop import bench_loop
from cosim.cli import arguments
from cosim.cli import command_line as cli
from cosim.paths import NETS_DIR
from cosim.sumo.session import Session, SessionConfig
from cosim.world.roadmap import RoadMap

GRID = NETS_DIR / "grid_signalized.net.xml"


def refused(argv: list[str], capsys, expected: str) -> None:
    try:
        code = cli.main(argv)
    except SystemExit as exc:  # argparse's own refusal
        code = exc.code
    assert code == 2, argv
    err = capsys.readouterr().err
    assert expected in err, err
    assert "Traceback" not in err


@pytest.mark.parametrize(
    ("value", "expected"),
    [
        ("x", "argument --actors: expected an integer, got 'x'"),
        ("1.5", "argument --actors: expected an integer, got '1.5'"),
        ("0", "argument --actors: expected an integer in [1, 2000], got 0"),
        ("-3", "argument --actors: expected an integer in [1, 2000], got -3"),
        ("2001", "argument --actors: expected an integer in [1, 2000], got 2001"),
    ],
)
def test_bad_actor_counts_are_refused(value, expected, capsys) -> None:
    refused(["bench", "loop", "--actors", value], capsys, expected)


def test_bad_agents_and_misplaced_options_are_refused(capsys) -> None:
    refused(["bench", "loop", "--agent", "nosuch"], capsys, "--agent nosuch: unknown agent")
    refused(
        ["bench", "loop", "--agent", "chauffeurnet:/no/such.pt"],
        capsys,
        "--agent chauffeurnet:/no/such.pt: ChauffeurNet weights not found",
    )
    refused(["bench", "raster", "--actors", "5"], capsys, "apply to `cosim bench loop`")
    # the loop's own default named anyway is not taken for a setting of the model bench
    refused(["bench", "model", "--agent", "idm"], capsys, "--agent: apply to `cosim bench loop`")
    refused(["bench", "raster", "--ticks", "300"], capsys, "--ticks: apply to `cosim bench loop`")


def test_the_command_line_bound_is_the_generator_s() -> None:
    assert arguments.MAX_BENCH_ACTORS == bench_traffic.MAX_ACTORS
    assert arguments.BENCH_LOOP_TICKS == bench_loop_module.BENCH_LOOP_TICKS
    with pytest.raises(ValueError, match="expected 1 to 2000"):
        bench_traffic.write_background(RoadMap.load(GRID), 2001, Path("/nonexistent"), 100.0, 1)


def test_background_cars_are_all_in_sumo_and_stay(tmp_path: Path) -> None:
    roadmap = RoadMap.load(GRID)
    routes = bench_traffic.write_background(roadmap, 60, tmp_path, 2000.0, 5, ("W1_J01",))
    walks = bench_traffic.random_walks(roadmap, 60, 2000.0, 5, ("W1_J01",))
    net = roadmap.net
    for walk in walks:
        assert walk[0] != "W1_J01"
        assert sum(net.getEdge(e).getLength() for e in walk) >= 2000.0
        for a, b in zip(walk, walk[1:], strict=False):
            ea, eb = net.getEdge(a), net.getEdge(b)
            assert eb in ea.getOutgoing() and eb.getToNode() != ea.getFromNode()  # no U-turn
    config = SessionConfig(net_path=GRID, out_dir=tmp_path, route_files=(routes,), seed=5)
    with Session(config) as session:
        seen = []
        for _ in range(150):  # 30 s: all inserted at once, none leaves
            session.step()
            seen.append(len(session.snapshot(0).actors))
    assert seen[0] == 60 and min(seen) == 60 and max(seen) == 60


def test_a_short_loop_reports_its_stages_cars_cpu_and_memory() -> None:
    r = bench_loop(ticks=5, actors=30)
    assert r["actors_requested"] == 30 and r["actors_median"] == 30 == r["actors_min"]
    assert r["ticks"] == 6 and r["agent"] == "idm"
    assert set(r["median_ms"]) == {"sumo_step", "snapshot", "agent", "controller", "metrics"}
    assert all(v > 0 for v in r["median_ms"].values())
    cpu = r["cpu_ms"]
    assert 0 < cpu["agent"] < cpu["tick"] and 0 < cpu["harness_excluding_agent"] < cpu["tick"]
    assert cpu["sumo_alone_step"] > 0
    assert r["peak_memory_mb"] > 50  # SUMO, numpy and the road map live in this process
    assert 0.0 <= r["halting_fraction_median"] <= 1.0
