"""Left-hand traffic: RiLSA1's nodes and edges rebuilt by netconvert with `--lefthand`, its
connections and signal programs computed afresh for driving on the left. Right of way, the
route and idm's driving all come from the network, so they mirror with it."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from cosim.policy.agents.junction_paths import Relation, relation
from cosim.sumo.home import sumo_binary, sumo_home
from cosim.sumo.netbuild import ARGS_FILE, build_net
from cosim.world.roadmap import RoadMap
from tests.conftest import idm_passes_without_collision

RILSA1 = "tools/sumolib/scenario/scenarios/RiLSA1/rilsa1.net.xml"


@pytest.fixture(scope="module")
def left_hand_net(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("left_hand")
    plain = out / "rilsa1"  # netconvert's plain output, beside the source folder
    subprocess.run(
        [str(sumo_binary("netconvert")), "-s", str(sumo_home() / RILSA1)]
        + ["--plain-output-prefix", str(plain), "-o", os.devnull],
        check=True,
        capture_output=True,
    )
    # Nodes and edges only: RiLSA1's connections and programs would keep right-hand lane use.
    src = out / "rilsa1_left"
    src.mkdir()
    for suffix in ("nod.xml", "edg.xml"):
        shutil.copy(f"{plain}.{suffix}", src / f"rilsa1_left.{suffix}")
    (src / ARGS_FILE).write_text("--lefthand\n")
    return build_net(src, out / "rilsa1_left.net.xml")


def test_lanes_and_right_of_way_mirror_on_a_left_hand_network(left_hand_net):
    rm = RoadMap.load(left_hand_net)
    # On the west arm, wm runs east (+x) into the junction and mw west out of it: wm's car
    # lanes lie north of mw's, on the left of the traffic that uses them.
    y_m = {lane: rm.lanes[lane].centerline_m[:, 1] for lane in ("wm_2", "mw_1")}
    assert y_m["wm_2"].min() > y_m["mw_1"].max() + 2.0
    ego = rm.link_between("wm_1", "me_1")  # straight on, eastwards
    # The oncoming right turn (the far-side turn here) crosses the ego's path and gives way.
    assert relation(rm, ego, rm.link_between("em_2", "mn_1")) is Relation.EGO_FIRST
    # The oncoming left turn keeps to its own side.
    assert relation(rm, ego, rm.link_between("em_1", "ms_1")) is Relation.APART
    # The ego's own right turn gives way to the oncoming straight on.
    right = rm.link_between("wm_2", "ms_1")
    assert relation(rm, right, rm.link_between("em_1", "mw_1")) is Relation.OTHER_FIRST


def test_idm_turns_across_oncoming_traffic_on_a_left_hand_network(left_hand_net, tmp_path):
    text = f"""
[[scenario]]
name = "rilsa1_left_hand_right_turn"
net = "{left_hand_net.as_posix()}"
warmup_s = 30
seed = 5
duration_s = 120
ego = {{ edges = ["wm", "ms"], depart_pos_m = 40, depart_speed_mps = 5 }}
traffic = {{ random = {{ period_s = 3, seed = 5005, end_s = 200 }} }}
"""
    log = idm_passes_without_collision(text, tmp_path)
    # It kept to the left: on wm (eastwards) its centre stayed north of the road's middle.
    lanes = log.roadmap.lanes
    middle_y = 0.5 * sum(lanes[lane].centerline_m[:, 1].mean() for lane in ("wm_2", "mw_1"))
    wm_end_x = lanes["wm_1"].centerline_m[-1, 0]
    on_wm = np.array([t.ego.xy_m for t in log.ticks if t.ego.xy_m[0] < wm_end_x])
    assert len(on_wm) and on_wm[:, 1].min() > middle_y + 1.0
