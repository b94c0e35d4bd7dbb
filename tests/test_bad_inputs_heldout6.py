"""A sixth held-out round, on the evaluation side: replayed logs, timed traffic and results
files read back. Each class is refused before any work with exit 2, one message naming the
file and the key or line and what is expected, no traceback, nothing written.

The classes: a replay's lights log holding a state of letters SUMO does not show (the run
ended as an `error` record at its first tick); a lights log whose times for one light go back
or repeat (the states were looked up in an unsorted list: the wrong light, silently); a vType
file beside the log whose length or width is no number (the message named no line); a
replayed log that ends before the ego is inserted (`warmup_s` past it: the run met none of its
traffic, silently); `traffic.random` whose window begins at or after the run's end (no random
trip departed, silently) or holds more than 100,000 trips (all drawn and routed first: 2
minutes for a 5 s run); a results record whose `traffic` is not a table (`cosim report` ended
in a traceback); a route file none of whose vehicles, persons or flows departs before the run
ends (the run met none of its traffic, silently).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import net
from test_bad_inputs import ROUTES, STOP, cli, refused, run_args

NET = Path(net("two_way_stop_straight"))  # main0 -> main1 -> main2, one lane each
SIGNALS = Path(net("signalized_intersection"))  # light C: 20 links
GREEN, RED = "G" * 20, "r" * 20


@pytest.fixture
def write(write_toml):
    return lambda text, name="s.toml": write_toml(text, name)


def _replayed(
    write, tmp_path: Path, car: str = 'angle="90"', ticks: int = 10, extra: str = ""
) -> Path:
    """A replay scenario on the signalized net: one car on the ego's road, `ticks` timesteps."""
    body = "".join(
        f'<timestep time="{0.2 * k:.2f}"><vehicle id="v" x="{130 + 0.2 * k:.2f}" y="242.0" '
        f'{car} type="DEFAULT_VEHTYPE"/></timestep>\n'
        for k in range(ticks)
    )
    (tmp_path / "log.fcd.xml").write_text(f"<fcd-export>\n{body}</fcd-export>\n")
    return write(
        f'[[scenario]]\nname = "rp"\nnet = "{SIGNALS}"\nduration_s = 1.0\n{extra}'
        'ego = { from_edge = "w_in", to_edge = "e_out", depart_pos_m = 40.0 }\n'
        'traffic = { replay = "log.fcd.xml" }\n'
    )


def _lights(tmp_path: Path, *entries: tuple[float, str]) -> Path:
    rows = "".join(f'<tlsState time="{t:.2f}" id="C" state="{s}"/>\n' for t, s in entries)
    path = tmp_path / "log.tls.xml"
    path.write_text(f"<tlsStates>\n{rows}</tlsStates>\n")
    return path


def _check(write, tmp_path, capsys, path: Path) -> tuple[int, str]:
    return cli(run_args(path, tmp_path, "--check"), capsys)


# ---- a lights log SUMO cannot show, or whose times go back ---------------------------------


def test_a_logged_light_state_sumo_does_not_show(write, tmp_path, capsys):
    """It ran, and ended as an `error` record at the first tick (SessionError: light C)."""
    path = _replayed(write, tmp_path)
    log = _lights(tmp_path, (0.0, RED), (0.2, "X" * 20))
    expected = f"{log}:3: <tlsState> of light 'C': state '{'X' * 20}', expected letters of"
    refused(run_args(path, tmp_path, "--workers", "0"), capsys, expected, out=tmp_path / "out")


@pytest.mark.parametrize(
    ("entries", "expected"),
    [
        ([(0, RED), (5, GREEN), (1, RED)], ":4: <tlsState> of light 'C' at 1 s after one at 5 s"),
        ([(0, RED), (1, RED), (1, GREEN)], ":4: <tlsState> of light 'C' at 1 s after one at 1 s"),
    ],
    ids=["back", "twice"],
)  # fmt: skip
def test_a_lights_log_whose_times_go_back(write, tmp_path, capsys, entries, expected):
    """Accepted before: green from 1 s on where the log said red until 5 s."""
    path = _replayed(write, tmp_path)
    log = _lights(tmp_path, *entries)
    err = refused(run_args(path, tmp_path), capsys, f"{log}{expected}", out=tmp_path / "out")
    assert "each light's times must rise" in err


def test_a_lights_log_of_rising_times_stays_valid(write, tmp_path, capsys):
    path = _replayed(write, tmp_path)
    _lights(tmp_path, (0.0, RED), (0.2, RED), (1.0, GREEN), (1.2, "yyyyrrrrGGGGuuuuoOsg"))
    code, err = _check(write, tmp_path, capsys, path)
    assert code == 0, err


# ---- a vType file beside the log whose size is no number -----------------------------------


def test_a_replayed_vtype_whose_size_is_no_number(write, tmp_path, capsys):
    """The message named no line (float's own: could not convert string to float: 'abc')."""
    vtypes = tmp_path / "log.vtypes.xml"
    vtypes.write_text(
        '<additional>\n  <vType id="DEFAULT_VEHTYPE" length="abc" width="1.8"/>\n</additional>\n'
    )
    path = _replayed(write, tmp_path)
    expected = (
        f"{vtypes}: not a readable vType file (line 2: vType 'DEFAULT_VEHTYPE': length='abc' "
        "width='1.8': expected numbers of metres)"
    )
    refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")


# ---- a replayed log that ends before the ego starts -----------------------------------------


def test_a_replayed_log_that_ends_before_the_ego_starts(write, tmp_path, capsys):
    """A 1.8 s log under warmup_s = 30: the run drove a free road, silently."""
    path = _replayed(write, tmp_path, extra="warmup_s = 30.0\n")
    expected = (
        "traffic.replay: " + str(tmp_path / "log.fcd.xml") + ": the log ends 1.8 s after its "
        "first timestep, so its traffic is gone by SUMO time 2 s, before the ego starts "
        "(warmup_s 30 s)"
    )
    refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")


def test_a_warmup_within_the_log_stays_valid(write, tmp_path, capsys):
    path = _replayed(write, tmp_path, ticks=20, extra="warmup_s = 4.0\n")  # the last at 4 s
    code, err = _check(write, tmp_path, capsys, path)
    assert code == 0, err


# ---- random traffic the run cannot use ------------------------------------------------------

RANDOM = "random = { period_s = 2.0, seed = 3 }"  # STOP's; its run ends at 5 s


def test_random_traffic_that_begins_after_the_run_ends(write, tmp_path, capsys):
    path = write(STOP.replace(RANDOM, RANDOM.replace("seed = 3", "seed = 3, begin_s = 5.0")))
    expected = (
        "scenario 'follow': traffic.random.begin_s: 5 s is not before the run's end (warmup_s "
        "+ duration_s = 5 s): no random trip would depart in the run"
    )
    refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")


def test_random_traffic_begun_within_a_varied_run_stays_valid(write, tmp_path, capsys):
    text = STOP.replace(RANDOM, RANDOM.replace("seed = 3", "seed = 3, begin_s = 8.0"))
    text = text.replace("speed_mps = 3.0", 'speed_mps = 3.0\n\n[scenario.vary]\n"warmup_s" = [5.0]')
    code, err = _check(write, tmp_path, capsys, write(text))  # checked per variation: 10 s
    assert code == 0, err


def test_random_traffic_of_more_trips_than_a_run_takes(write, tmp_path, capsys):
    path = write(STOP.replace(RANDOM, "random = { period_s = 0.1, end_s = 86400.0 }"))
    expected = (
        ":12: scenario[0].traffic.random.end_s: (end_s - begin_s) / period_s is 864000 trips, "
        "at most 100000"
    )
    refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")
    path = write(STOP.replace(RANDOM, "random = { period_s = 0.1, end_s = 10000.0 }"))
    assert _check(write, tmp_path, capsys, path)[0] == 0


# ---- route files whose traffic comes after the run ------------------------------------------

LATE = """<routes>
  <vType id="car" length="4.5"/>
  <route id="r" edges="main0 main1"/>
  <vehicle id="v" type="car" route="r" depart="{depart}"/>
  <flow id="f" type="car" route="r" begin="{depart}" end="{end}" period="5"/>
</routes>
"""


def _routes(tmp_path: Path, text: str) -> str:
    routes = tmp_path / "late.rou.xml"
    routes.write_text(text)
    return STOP.replace(str(ROUTES), str(routes))


def test_a_route_file_whose_traffic_departs_after_the_run_ends(write, tmp_path, capsys):
    """Times of another clock, a warm-up forgotten: the run met none of it, silently."""
    path = write(_routes(tmp_path, LATE.format(depart=3600, end=3700)))
    expected = (
        "late.rou.xml: none of its 2 vehicles, persons or flows departs before the run ends at "
        "5 s (warmup_s + duration_s; the first at 3600 s)"
    )
    refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")


def test_route_files_of_departures_within_the_run_or_of_definitions_only_stay_valid(
    write, tmp_path, capsys
):
    only_types = '<routes>\n  <vType id="car" length="4.5"/>\n</routes>\n'
    for text in (LATE.format(depart=3, end=9), only_types):
        code, err = _check(write, tmp_path, capsys, write(_routes(tmp_path, text)))
        assert code == 0, err


# ---- a results record whose traffic is not a table ------------------------------------------


@pytest.mark.parametrize("traffic", [[1], "replayed", 3])
def test_a_results_record_whose_traffic_is_no_table(tmp_path, capsys, traffic):
    """`cosim report` ended in AttributeError: 'list' object has no attribute 'get'."""
    record = {"name": "a", "agent": "idm", "outcome": "passes", "expectations_met": True}
    folder = tmp_path / "run"
    folder.mkdir()
    results = folder / "results.json"
    doc = {"schema": "cosim.results/1", "results": [{**record, "traffic": traffic}]}
    results.write_text(json.dumps(doc))
    expected = f"{results}: results[0].traffic: expected a table, got {traffic!r}"
    for command in (["report", str(folder)], ["diff", str(results), str(results)]):
        refused(command, capsys, expected)
    assert sorted(p.name for p in folder.iterdir()) == ["results.json"]  # no report.html
    doc["results"][0]["traffic"] = {"reactive": False, "replay": "log.fcd.xml"}
    results.write_text(json.dumps(doc))
    code, err = cli(["report", str(folder)], capsys)
    assert code == 0, err
