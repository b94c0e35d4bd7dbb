"""The stop-sign ablation applied by the harness: the policy's context has no stop signs, the
judge keeps them, and the learned driver's frame is the one the rasterizer's own ablation drew."""

from __future__ import annotations

import numpy as np
from conftest import net, run_one, variations_from

from cosim.loop.simulation import Simulation
from cosim.metrics import evaluate
from cosim.observe.ablation import ablate_map
from cosim.observe.history import History
from cosim.raster.rasterizer import Rasterizer
from cosim.world.state import Actors, EgoState, LightStates, Snapshot, SumoEgoView

REMOVED = f"""
[[scenario]]
name = "removed"
net = "{net("two_way_stop_straight")}"
ego = {{ edges = ["main0", "main1"], depart_pos_m = 120.0, depart_speed_mps = 8.0 }}
ablation = ["stop_signs"]
duration_s = 14.0
"""


def test_the_policy_s_context_has_no_stop_signs_and_the_log_keeps_them(tmp_path) -> None:
    (variation,) = variations_from(REMOVED, tmp_path)
    sim = Simulation(variation, tmp_path / "run")  # SUMO starts only at sim.start()
    seen_map, seen_route = sim.context.roadmap, sim.context.route
    assert any(lk.is_stop_sign for _, lk in sim.route.links)  # the world's, the log's
    assert sim.log.route is sim.route and sim.roadmap.stop_sign_junctions
    assert not any(lk.is_stop_sign for _, lk in seen_route.links)
    assert not any(lk.is_stop_sign for lk in seen_map.links) and not seen_map.stop_sign_junctions
    # nor do SUMO's letters or junction types tell of them: a two-way stop reads as a yield
    real_letters = {lk.state for lk in sim.roadmap.links if lk.is_stop_sign}
    assert real_letters and real_letters <= {"s", "w"}
    assert not {lk.state for lk in seen_map.links} & {"s", "w"}
    assert {lk.state for _, lk in seen_route.links} <= {"m", "M", "="}
    stop_types = {sim.roadmap.junction_type[j] for j in sim.roadmap.stop_sign_junctions}
    assert stop_types and not set(seen_map.junction_type.values()) & stop_types
    # the route's links are the ablated map's own (links compare by identity)
    ids = {id(lk) for lk in seen_map.links}
    assert all(id(lk) in ids for _, lk in seen_route.links)
    lane = seen_route.links[0][1].from_lane
    assert all(id(lk) in ids for lk in seen_map.links_from_lane(lane))
    # one ablated map per real map, and a variation without ablation sees the real ones
    assert ablate_map(sim.roadmap, sim.route, ("stop_signs",))[0] is seen_map
    assert ablate_map(sim.roadmap, sim.route, ()) == (sim.roadmap, sim.route)


def test_the_frame_of_the_ablated_map_is_the_rasterizer_s_ablated_frame(tmp_path) -> None:
    (variation,) = variations_from(REMOVED, tmp_path)
    sim = Simulation(variation, tmp_path / "run")
    real = Rasterizer(sim.roadmap, sim.route, stop_sign_state=True)
    seen = Rasterizer(sim.context.roadmap, sim.context.route, stop_sign_state=True)
    history = History(real.config)
    s_line = next(s for s, lk in sim.route.links if lk.is_stop_sign)
    view = SumoEgoView(True, np.zeros(2), "", 0.0)
    for tick, s in enumerate(np.linspace(s_line - 30.0, s_line - 3.0, 6)):
        ego = EgoState(sim.route.point_at(s), sim.route.heading_at(s), 4.0)
        history.push(Snapshot(0.2 * tick, tick, Actors.empty(), LightStates({}), view), ego)
        frame = seen.render(history)
        assert np.array_equal(frame, real.render(history, ablation=("stop_signs",)))
        assert not np.array_equal(frame, real.render(history))  # the sign was there to remove


def test_idm_runs_the_ablated_stop_sign_and_the_judge_sees_it(tmp_path) -> None:
    result = evaluate(run_one(REMOVED, "idm", tmp_path).log)
    assert result.metrics["stop_sign_violations"] == 1
    assert result.outcome == "ran_stop_sign"
    kept = REMOVED.replace('ablation = ["stop_signs"]', "")
    present = evaluate(run_one(kept, "idm", tmp_path / "kept").log)
    assert present.metrics["stop_sign_violations"] == 0
