"""A fourth held-out round, on scenario files, nets and the command line: each class is
refused before any work with exit 2, one message naming the file and the key or line (for the
command line, the option) and what is expected, no traceback, nothing written.

The classes: an actor key its kind ignores (a slow_vehicle's lateral_m did nothing, without a
word); a family outcome the scenario's family can never give (every run failed its
expectation); subnormal numbers (SUMO stopped the run at the ego's insertion: "Invalid
departSpeed"); a parked car wholly off its lane (SUMO took it off the network after the first
step: it vanished from the run); an ego whose box starts off the drivable area (`off_road` at
the first tick, whatever the policy did); `--m-per-px` finer than a millimetre (NaN pixels);
an OSM path holding a comma (netconvert splits its file list there); nets holding coordinates
or times of "nan", "inf" or below zero, edges ending at junctions never declared, connections
through lanes never declared (sumolib's TypeError or SUMO's own abort mid-run).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from conftest import net
from test_bad_inputs import STOP, cli, refused, run_args

NET = Path(net("two_way_stop_straight"))  # main0 -> main1 -> main2, one lane each
SIGNALS = Path(net("signalized_intersection"))
LIGHTS = f"""
[[scenario]]
name = "through"
net = "{SIGNALS}"
ego = {{ from_edge = "w_in", to_edge = "e_out", depart_pos_m = 40.0, depart_speed_mps = 12.0 }}
duration_s = 5.0
"""
SLOW_ACTOR = "speed_mps = 3.0"  # the last line of STOP's slow_vehicle


@pytest.fixture
def write(write_toml):
    return lambda text, name="s.toml": write_toml(text, name)


def _check(write, tmp_path, capsys, text: str) -> tuple[int, str]:
    return cli(run_args(write(text), tmp_path, "--check"), capsys)


# ---- actor keys its kind ignores -----------------------------------------------------------

ACTOR_KEY_CASES = [
    ("slow_vehicle_lateral", "lateral_m = 1.0", "lateral_m: applies to parked and "
     "crossing_pedestrian actors only (this one is a 'slow_vehicle', which would ignore it)"),
    ("slow_vehicle_length", "length_m = 12.0", "length_m: applies to parked actors only"),
    ("slow_vehicle_depart", "depart_s = 3.0", "depart_s: applies to pedestrian and "
     "crossing_pedestrian actors only"),
]  # fmt: skip


@pytest.mark.parametrize(("line", "expected"), [c[1:] for c in ACTOR_KEY_CASES],
                         ids=[c[0] for c in ACTOR_KEY_CASES])  # fmt: skip
def test_an_actor_key_its_kind_ignores_is_refused(write, tmp_path, capsys, line, expected):
    path = write(STOP.replace(SLOW_ACTOR, f"{SLOW_ACTOR}\n{line}"))
    refused(run_args(path, tmp_path), capsys, f"actor[0].{expected}", out=tmp_path / "out")


def test_the_keys_of_each_kind_stay_accepted(write, tmp_path, capsys):
    text = STOP.replace(SLOW_ACTOR, f"{SLOW_ACTOR}\nlane = 0\nstop_after_m = 40.0\nstop_s = 3.0")
    text += '\n[[scenario.actor]]\nkind = "parked"\nedge = "main1"\npos_m = 50.0\n'
    text += "lateral_m = -1.2\nlength_m = 6.0\nwidth_m = 2.0\n"
    code, err = _check(write, tmp_path, capsys, text)
    assert code == 0, err


# ---- a family outcome the scenario's family never gives ------------------------------------


def test_a_family_outcome_of_another_family_is_refused(write, tmp_path, capsys):
    path = write(STOP.replace('outcome = "passes"', 'outcome = "slows_down"'))
    refused(
        run_args(path, tmp_path),
        capsys,
        "expect.outcome: 'slows_down' can never happen: only family 'slow_car' gives it, and "
        "this scenario's family is 'follow'",
        out=tmp_path / "out",
    )


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ('name = "follow"', 'name = "follow"\nfamily = "slow_car"'),
        ('name = "follow"', 'name = "slow_car_follow"'),
        ('outcome = "slows_down"', 'outcome = ["slows_down", "passes"]'),
    ],
    ids=["family_set", "family_named", "with_a_harness_outcome"],
)
def test_a_family_outcome_its_family_can_give_is_accepted(write, tmp_path, capsys, old, new):
    text = STOP.replace('outcome = "passes"', 'outcome = "slows_down"').replace(old, new)
    code, err = _check(write, tmp_path, capsys, text)
    assert code == 0, err


def test_every_family_outcome_names_a_family_with_a_rule():
    from cosim.scenario.families import FAMILY_RULES
    from cosim.scenario.outcomes import FAMILY_OF_OUTCOME, FAMILY_OUTCOMES

    assert set(FAMILY_OF_OUTCOME) == set(FAMILY_OUTCOMES)
    assert set(FAMILY_OF_OUTCOME.values()) <= set(FAMILY_RULES)


# ---- numbers SUMO stops on ---------------------------------------------------------------


@pytest.mark.parametrize("value", ["1e-310", "-4e-320"])
def test_a_subnormal_number_is_refused(write, tmp_path, capsys, value):
    path = write(STOP.replace("depart_speed_mps = 5.0", f"depart_speed_mps = {value}"))
    refused(
        run_args(path, tmp_path),
        capsys,
        "ego.depart_speed_mps: expected 0 or a number of at least 2.225e-308 in size",
        out=tmp_path / "out",
    )


def test_zero_and_small_normal_numbers_stay_accepted(write, tmp_path, capsys):
    for value in ("0.0", "-0.0", "1e-300"):
        text = STOP.replace("depart_speed_mps = 5.0", f"depart_speed_mps = {value}")
        code, err = _check(write, tmp_path, capsys, text)
        assert code == 0, (value, err)


# ---- placements the run would lose or fail at once ----------------------------------------


def _parked(lateral_m: float) -> str:
    actor = 'kind = "parked"\nedge = "main1"\npos_m = 50.0'
    return f"{STOP}\n[[scenario.actor]]\n{actor}\nlateral_m = {lateral_m}\n"


def test_a_parked_car_wholly_off_its_lane_is_refused(write, tmp_path, capsys):
    path = write(_parked(-4.0))
    refused(
        run_args(path, tmp_path),
        capsys,
        "actor[1].lateral_m: -4.0 m puts the car wholly off lane 0 of edge 'main1' "
        "(|lateral_m| at most 2.45 m",
        out=tmp_path / "out",
    )


def test_a_parked_car_half_off_its_lane_stays_accepted(write, tmp_path, capsys):
    code, err = _check(write, tmp_path, capsys, _parked(-2.4))
    assert code == 0, err


@pytest.mark.parametrize(
    ("old", "new", "key"),
    [
        # main0 begins at a dead end: centred at 0 m the box reaches 2.4 m behind the road
        ("depart_pos_m = 10.0", "depart_pos_m = 0.0", "depart_pos_m"),
        ("depart_pos_m = 10.0", "depart_pos_m = 10.0, lateral_offset_m = -4.0", "lateral_offset_m"),
    ],
    ids=["at_a_dead_end", "beside_the_road"],
)
def test_an_ego_starting_off_the_road_is_refused(write, tmp_path, capsys, old, new, key):
    path = write(STOP.replace(old, new))
    err = refused(
        run_args(path, tmp_path),
        capsys,
        f"ego.{key}: the ego's box at its start",
        out=tmp_path / "out",
    )
    assert "off the drivable area" in err


def test_the_default_start_puts_the_ego_wholly_on_its_road(write, tmp_path, capsys):
    """Without depart_pos_m the ego starts as SUMO's own default departure does, its rear at
    the start of its first edge: at a dead end it is on the road from the first tick."""
    path = write(STOP.replace("depart_pos_m = 10.0, ", ""))
    code, err = cli(run_args(path, tmp_path), capsys)
    assert code in (0, 1), err  # a 5 s run: it times out before the route's end
    (record,) = json.loads((tmp_path / "out" / "results.json").read_text())["results"]
    assert record["metrics"]["off_road_s"] == 0.0
    assert record["outcome"] == "timeout"


def test_an_ego_starting_on_the_road_stays_accepted(write, tmp_path, capsys):
    for new in ("depart_pos_m = 3.0", "depart_pos_m = 10.0, lateral_offset_m = 0.6"):
        code, err = _check(write, tmp_path, capsys, STOP.replace("depart_pos_m = 10.0", new))
        assert code == 0, (new, err)


# ---- the command line ----------------------------------------------------------------------


def test_render_refuses_a_scale_finer_than_a_millimetre(write, tmp_path, capsys):
    path = write(STOP)
    frames = tmp_path / "frames"
    base = ["render", str(path), "--only", "follow", "--tick", "1", "--out", str(frames)]
    expected = "argument --m-per-px: expected a finite number in [0.001, 10]"
    refused([*base, "--m-per-px", "1e-320"], capsys, expected, out=frames)
    refused([*base, "--m-per-px", "0.0001"], capsys, expected, out=frames)


def test_an_osm_path_with_a_comma_is_refused(tmp_path, capsys):
    osm = tmp_path / "a,b.osm"
    osm.write_text('<?xml version="1.0"?>\n<osm version="0.6">\n</osm>\n')
    out = tmp_path / "n.net.xml"
    refused(
        ["net", "from-osm", str(osm), "--out", str(out)],
        capsys,
        "an OSM file whose path holds a comma cannot be read; rename it",
        out=out,
    )


# ---- nets sumolib reads but the map or SUMO cannot take -----------------------------------

NET_CASES = [
    ("junction_x_nan", NET, r'(<junction id="a_north" type="dead_end" x=")[^"]+', r"\g<1>nan",
     "<junction id='a_north'>: x='nan': expected a finite coordinate"),
    ("junction_y_huge", NET, r'(<junction id="a_north" type="dead_end" x="[^"]+" y=")[^"]+',
     r"\g<1>1e12", "y='1e12': expected a finite coordinate of at most 1e+08 m in size"),
    ("junction_shape_inf", NET, r'(<junction id="a_north"[^>]*shape=")[^"]+',
     r"\g<1>200.00,250.00 inf,250.00", "shape='200.00,250.00 inf,250.00': expected points"),
    ("edge_to_no_junction", NET, r'(<edge id="main0" from="west_end" to=")[^"]+',
     r"\g<1>nowhere", "<edge id='main0'>: to='nowhere' names no <junction> of the net"),
    ("tl_offset_inf", SIGNALS, r'(<tlLogic id="C"[^>]*offset=")[^"]+', r"\g<1>inf",
     "<tlLogic id='C'>: offset='inf': expected a finite time"),
    ("phase_duration_negative", SIGNALS, r'(<phase duration=")[^"]+', r"\g<1>-5",
     "<phase>: duration='-5': expected a duration >= 0"),
    ("connection_via_unknown", SIGNALS, r'( via=")[^"]+', r"\g<1>:nowhere_0",
     "<connection>: via=':nowhere_0' names no lane declared before it"),
]  # fmt: skip


@pytest.mark.parametrize(("source", "pattern", "replacement", "expected"),
                         [c[1:] for c in NET_CASES], ids=[c[0] for c in NET_CASES])  # fmt: skip
def test_a_net_sumolib_reads_but_the_run_cannot_take_is_refused(
    write, tmp_path, capsys, source, pattern, replacement, expected
):
    text = source.read_text()
    changed = re.sub(pattern, replacement, text, count=1)
    assert changed != text, "the case no longer matches its net"
    bad = tmp_path / "bad.net.xml"
    bad.write_text(changed)
    scenario = STOP if source == NET else LIGHTS
    path = write(scenario.replace(str(source), str(bad)))
    err = refused(run_args(path, tmp_path), capsys, expected, out=tmp_path / "out")
    assert f"{bad} is not a readable SUMO network" in err
    assert re.search(r"line \d+: <", err), err
