"""The ego's start: never taken by a car SUMO inserts in the same step or one close behind."""

from __future__ import annotations

import numpy as np
from conftest import net, run_one

from cosim.metrics.outcome import evaluate

CHASER = """<routes>
  <vType id="car" length="5" speedDev="0"/>
  <route id="r" edges="road"/>
  <vehicle id="chaser" type="car" route="r" depart="{depart}" departPos="0" departSpeed="max"/>
</routes>
"""


def _scenario(tmp_path, depart_s: float, warmup_s: float) -> str:
    (tmp_path / "chaser.rou.xml").write_text(CHASER.format(depart=depart_s))
    return f"""
[[scenario]]
name = "start_behind"
net = "{net("straight_road")}"
duration_s = 6.0
warmup_s = {warmup_s}
ego = {{ edges = ["road"], depart_pos_m = 5.0, depart_speed_mps = 0.0 }}
traffic = {{ route_files = ["chaser.rou.xml"] }}
"""


def test_car_inserted_in_the_ego_start_step_does_not_hit_it(tmp_path):
    # The chaser departs at the edge start, at full speed, in the very step the ego is put
    # 5 m into that edge: SUMO's insertion does not see an ego added in the same step.
    episode = run_one(_scenario(tmp_path, 0.0, 0.0), "idm", tmp_path)
    result = evaluate(episode.log)
    assert result.metrics["collisions"] == 0.0
    # The ego started where the scenario says, not moved.
    s0, _, _ = episode.log.route.project(episode.log.ticks[0].ego.xy_m)
    assert abs(s0 - 5.0) < 0.5
    chaser_seen = [("chaser" in set(t.actors.ids)) for t in episode.log.ticks]
    assert any(chaser_seen)  # it drove on behind the ego, not removed


def test_car_inserted_one_step_later_keeps_its_gap(tmp_path):
    episode = run_one(_scenario(tmp_path, 1.2, 1.0), "idm", tmp_path)
    assert evaluate(episode.log).metrics["collisions"] == 0.0
    assert np.isfinite(episode.log.ticks[-1].ego.xy_m).all()


class SumoEgoSpeed:
    """SUMO's own speed of the ego after each tick's step (what its cars react to)."""

    def __init__(self) -> None:
        self.speeds_mps: list[float] = []

    def on_tick(self, tick) -> None:
        import libsumo

        self.speeds_mps.append(libsumo.vehicle.getSpeed("ego"))


def test_sumo_sees_the_ego_arrive_at_its_start_at_its_departure_speed(tmp_path):
    """SUMO reckons a moved car's speed from how far it moved in a step: an ego put in at its
    start and moved there again read 0 m/s for a step, an emergency stop from 9 m/s in SUMO's
    log, with the cars behind it braking for it."""
    text = f"""
[[scenario]]
name = "moving_start"
net = "{net("straight_road")}"
duration_s = 3.0
ego = {{ edges = ["road"], depart_pos_m = 40.0, depart_speed_mps = 9.0 }}
"""
    probe = SumoEgoSpeed()
    episode = run_one(text, "idm", tmp_path, callbacks=[probe])
    harness_mps = [t.ego.speed_mps for t in episode.log.ticks]
    assert abs(probe.speeds_mps[0] - 9.0) < 0.1
    # every tick after: SUMO's speed is the tick's mean, within the change of one tick
    assert np.allclose(probe.speeds_mps[: len(harness_mps)], harness_mps, atol=0.35)
    log_lines = episode.sumo_log.read_text().splitlines()
    assert not [ln for ln in log_lines if "emergency braking" in ln and "'ego'" in ln]
