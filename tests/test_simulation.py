"""The Simulation seam on real libsumo runs: the closed loop is observe -> act -> propagate and
nothing else, callbacks see start, every tick and end, the expert is a mode of the Simulation,
and a direct command drives the bicycle model."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import net, run_one, variations_from

from controllers.vehicle import Command
from cosim.bench.scene_record import record_scene
from cosim.loop.simulation import Simulation
from cosim.metrics.outcome import evaluate
from cosim.policy.agents.constant_velocity import ConstantVelocityAgent
from cosim.policy.guard import PolicyError

ROAD = f"""
[[scenario]]
name = "road"
net = "{net("straight_road")}"
duration_s = 3.0
ego = {{ edges = ["road"], depart_pos_m = 10.0, depart_speed_mps = 8.0 }}
perception = {{ position_noise_m = 0.3, latency_ticks = 1 }}
[[scenario.actor]]
kind = "slow_vehicle"
edge = "road"
pos_m = 80.0
speed_mps = 4.0
"""


class Recorder:
    def __init__(self) -> None:
        self.calls: list[tuple] = []

    def on_start(self, sim) -> None:
        self.calls.append(("start", sim.tick))

    def on_tick(self, tick) -> None:
        self.calls.append(("tick", tick.index, tick.final, tick.trajectory is None, tick.policy_s))

    def on_end(self, episode) -> None:
        self.calls.append(("end", None if episode is None else len(episode.log.ticks)))


class RaisesAtTick3(ConstantVelocityAgent):
    def act(self, observation):
        if len(observation.history) > 3:
            raise RuntimeError("tick 3")
        return super().act(observation)


class OnTheReactiveLaw(ConstantVelocityAgent):
    lateral_law = "reactive"


def test_a_policy_names_the_lateral_law_its_trajectories_are_driven_with(tmp_path) -> None:
    assert run_one(ROAD, "constant-velocity", tmp_path / "a").lateral_law == "preview"
    assert run_one(ROAD, OnTheReactiveLaw(), tmp_path / "b").lateral_law == "reactive"
    unknown = OnTheReactiveLaw()
    unknown.lateral_law = "pid"
    asks = "agent 'cv-pid' asks for an unknown lateral law 'pid' \\(known: 'preview', 'reactive'"
    with pytest.raises(PolicyError, match=asks):
        run_one(ROAD, unknown, tmp_path / "c", label="cv-pid")
    assert run_one(ROAD, "expert", tmp_path / "d").lateral_law is None  # SUMO drives


def test_the_closed_loop_is_observe_act_propagate(tmp_path) -> None:
    looped = run_one(ROAD, "constant-velocity", tmp_path / "loop")
    sim = Simulation(variations_from(ROAD, tmp_path / "hand")[0], tmp_path / "hand" / "run")
    policy = ConstantVelocityAgent()
    policy.reset(sim.context)
    with sim:
        sim.start()
        while True:
            obs = sim.observe()
            if sim.done:
                break
            sim.propagate(policy.act(obs))
        by_hand = sim.finish()
    assert by_hand.ended_by == looped.ended_by == "duration"
    assert len(by_hand.log.ticks) == len(looped.log.ticks) == 16
    for a, b in zip(by_hand.log.ticks, looped.log.ticks, strict=True):
        assert np.array_equal(a.ego.xy_m, b.ego.xy_m) and a.ego.speed_mps == b.ego.speed_mps
        assert np.array_equal(a.actors.xy_m, b.actors.xy_m)


def test_callbacks_see_the_start_every_tick_and_the_end(tmp_path) -> None:
    recorder = Recorder()
    episode = run_one(ROAD, "constant-velocity", tmp_path, callbacks=[recorder])
    calls = recorder.calls
    assert calls[0] == ("start", 0) and calls[-1] == ("end", 16)
    ticks = calls[1:-1]
    assert [c[1] for c in ticks] == list(range(16))
    assert [c[2] for c in ticks] == [False] * 15 + [True]  # the last tick is not acted on
    assert [c[3] for c in ticks] == [False] * 15 + [True]
    assert all(c[4] > 0.0 for c in ticks[:-1])
    assert len(episode.stage_times.agent) == 15 == len(episode.stage_times.sumo_step)


def test_a_failing_policy_ends_the_run_and_the_session(tmp_path) -> None:
    recorder = Recorder()
    with pytest.raises(PolicyError, match="agent 'cv-raises' raised in act: RuntimeError: tick 3"):
        run_one(ROAD, RaisesAtTick3(), tmp_path / "a", callbacks=[recorder], label="cv-raises")
    assert recorder.calls[-1] == ("end", None)
    assert [c[1] for c in recorder.calls if c[0] == "tick"] == [0, 1, 2]
    # SUMO was closed: the next run in this process starts its own simulation
    assert run_one(ROAD, "constant-velocity", tmp_path / "b").ended_by == "duration"


def test_the_expert_is_a_mode_of_the_simulation(tmp_path) -> None:
    variation = variations_from(ROAD, tmp_path)[0]
    with Simulation(variation, tmp_path / "expert", drives_itself=True) as sim:
        sim.start()
        first = sim.observe().ego
        for _ in range(5):
            sim.propagate(None)  # SUMO drives: the ego is read back from it
            ego = sim.observe().ego
        assert ego.xy_m[0] - first.xy_m[0] > 5 * 0.2 * 5.0 and ego.speed_mps > 5.0
    with Simulation(variation, tmp_path / "driven") as sim:
        sim.start()
        sim.observe()
        with pytest.raises(TypeError, match="expected a Trajectory or a Command, got NoneType"):
            sim.propagate(None)


def test_a_command_drives_the_bicycle_model_without_the_tracker(tmp_path) -> None:
    with Simulation(variations_from(ROAD, tmp_path)[0], tmp_path / "run") as sim:
        sim.start()
        start = sim.observe().ego
        for _ in range(5):
            sim.propagate(Command(accel_mps2=1.0, steer_rad=0.0))
            ego = sim.observe().ego
    assert ego.speed_mps == pytest.approx(start.speed_mps + 1.0)
    assert ego.accel_mps2 == pytest.approx(1.0) and ego.heading_rad == start.heading_rad


def test_a_recorded_scene_keeps_every_tick_as_the_policy_met_it(write_toml) -> None:
    episode, ticks = record_scene(write_toml(ROAD), duration_s=2.0)
    assert len(ticks) == len(episode.log.ticks) == 11
    for k, (tick, logged) in enumerate(zip(ticks, episode.log.ticks, strict=True)):
        assert tick.snapshot.tick == k and tick.observation.history.ego is logged.ego
        assert np.array_equal(tick.snapshot.actors.xy_m, logged.actors.xy_m)  # the truth
    # the perceived scene is the noisy one, a tick late (latency_ticks = 1)
    seen = ticks[5].observation.snapshot.actors.xy_m
    assert not np.array_equal(seen, ticks[5].snapshot.actors.xy_m)
    assert np.linalg.norm(seen - ticks[4].snapshot.actors.xy_m) < 2.0
    assert len(ticks[2].observation.history) == 3 and len(ticks[10].observation.history) == 11


def test_a_fatal_sumo_error_in_a_step_is_a_session_error_that_pickles(tmp_path) -> None:
    """SUMO refuses a car faster than its lane allows with a fatal error; it reaches the caller
    as a SessionError of plain text, which crosses back from a worker process (libsumo's own
    error holds SWIG objects that do not pickle, and datagen lost the message)."""
    import pickle
    from pathlib import Path

    from cosim.sumo.session.core import Session, SessionConfig
    from cosim.sumo.session.errors import SessionError

    config = SessionConfig(net_path=Path(net("curves")), out_dir=tmp_path)
    with Session(config) as session:
        # -r30 allows 7.32 m/s
        session.actors.add_constant_speed_vehicle("too_fast", ("-r30",), 0, 10.0, 12.0)
        with pytest.raises(SessionError, match="too high for the departure edge") as raised:
            session.step()
    assert "too high for the departure edge" in str(pickle.loads(pickle.dumps(raised.value)))


def test_a_constant_speed_car_departs_at_its_lane_limit_whatever_the_seed(tmp_path) -> None:
    """A scripted lead car holds its speed: its speed factor is 1 in every seed.

    SUMO draws a car's speed factor (DEFAULT_VEHTYPE: deviation 0.1) when it inserts it and
    refuses a depart speed above limit x factor, so a leader at its lane's limit departs only
    because its vType's deviation is 0 before the first step."""
    from pathlib import Path

    import libsumo

    from cosim.sumo.session.core import Session, SessionConfig

    limit_mps = 7.32  # -r30 of `curves`
    for seed in range(6):
        config = SessionConfig(
            net_path=Path(net("curves")), out_dir=tmp_path / str(seed), seed=seed
        )
        config.out_dir.mkdir()
        with Session(config) as session:
            session.actors.add_constant_speed_vehicle("lead", ("-r30",), 0, 10.0, limit_mps)
            session.step()
            assert libsumo.vehicle.getSpeedFactor("lead") == 1.0
            assert libsumo.vehicle.getSpeed("lead") == pytest.approx(limit_mps, abs=0.01)


def test_an_ego_driven_past_its_routes_end_arrives_in_sumo(tmp_path) -> None:
    """Moved past a dead end, SUMO held the ego at the lane's end: a stop from 10 m/s in one
    step in its log (decel 35 m/s^2). Past its route's end the ego arrives, as SUMO's own
    driver does, and the run is complete with SUMO's ego seen to the last tick."""
    text = f"""
[[scenario]]
name = "moving_end"
net = "{net("straight_road")}"
duration_s = 6.0
ego = {{ edges = ["road"], depart_pos_m = 960.0, depart_speed_mps = 10.0 }}
"""
    episode = run_one(text, "idm", tmp_path)
    assert episode.ended_by == "route_complete"
    result = evaluate(episode.log)
    assert result.outcome == "passes"
    assert result.metrics["sumo_ego_lost_ticks"] == 0.0
    log_lines = episode.sumo_log.read_text().splitlines()
    assert not [ln for ln in log_lines if "emergency braking" in ln and "'ego'" in ln]
