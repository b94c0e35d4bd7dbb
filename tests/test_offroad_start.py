"""An ego started off every lane: placed exactly where the scenario says, SUMO holding it there
at every tick, and never queried in a way that crashes libsumo.

A `lateral_offset_m` of 3 m puts the ego's centre 1.4 m past its lane's edge, where SUMO keeps a
moved vehicle with no lane (''); libsumo's getRoadID dereferences that missing lane (SIGSEGV,
SUMO 1.28). The runs go in a child process, so that a crash fails this test instead of pytest.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from conftest import net

from cosim.paths import REPO_ROOT

OFFSETS_M = (3.0, -8.0, 19.0)  # off the network left, right, and at the far bound

SCENARIO = f"""
[[scenario]]
name = "off_lane"
net = "{net("two_way_stop_straight")}"
duration_s = 2.0
ego = {{ edges = ["main0", "main1"], depart_pos_m = 40.0, depart_speed_mps = 8.0 }}
[scenario.vary]
"ego.lateral_offset_m" = [{", ".join(str(x) for x in OFFSETS_M)}]
"""

RUN = """
import json, sys
from pathlib import Path
import numpy as np
from cosim.loop.closed_loop import ClosedLoop
from cosim.policy.agents import AgentSpec, make_policy
from cosim.scenario.variations import load_scenarios
out = []
for v in load_scenarios(Path(sys.argv[1])):
    episode = ClosedLoop(v, make_policy(AgentSpec.parse("idm")), Path(sys.argv[2]) / v.name).run()
    ticks = episode.log.ticks
    out.append({
        "offset": v.scenario.ego.lateral_offset_m,
        "ended_by": episode.ended_by,
        "in_sumo": all(t.sumo_ego.exists for t in ticks),
        "pose_error_m": max(float(np.linalg.norm(t.sumo_ego.xy_m - t.ego.xy_m)) for t in ticks),
        "first_lane": ticks[0].sumo_ego.lane_id,
    })
print(json.dumps(out))
"""


def test_an_ego_started_off_every_lane_runs_where_it_was_placed(tmp_path: Path) -> None:
    scenario = tmp_path / "s.toml"
    scenario.write_text(SCENARIO)
    done = subprocess.run(
        [sys.executable, "-c", RUN, str(scenario), str(tmp_path / "runs")],
        capture_output=True,
        text=True,
        timeout=240,
    )
    assert done.returncode == 0, f"exit status {done.returncode}: {done.stderr[-2000:]}"
    runs = json.loads(done.stdout.splitlines()[-1])
    assert [r["offset"] for r in runs] == list(OFFSETS_M)
    for r in runs:
        assert r["ended_by"] == "duration", r  # not lost: moved every tick, SUMO kept it
        assert r["in_sumo"], r
        assert r["pose_error_m"] < 1e-6, r  # the harness's pose is SUMO's pose
    assert runs[0]["first_lane"] == ""  # 3 m left: off the network, the case that crashed


def test_the_harness_never_asks_sumo_for_a_vehicle_s_road() -> None:
    # getRoadID is the getter that crashes on a moved vehicle with no lane: the session reads
    # the lane (getLaneID checks first) and takes its edge.
    calls = [
        f"{path.relative_to(REPO_ROOT)}:{i}"
        for path in sorted((REPO_ROOT / "cosim").rglob("*.py"))
        for i, line in enumerate(path.read_text().splitlines(), 1)
        if "vehicle.getRoadID(" in line
    ]
    assert calls == []
