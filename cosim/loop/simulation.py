"""One episode's world as a policy meets it: the SUMO session, perception, ablation and history.

    sim.start()                      # SUMO up, traffic warmed up, the ego in on a free start
    obs = sim.observe()              # snapshot -> perception -> ablation -> history; logged
    sim.propagate(trajectory)        # tracker + bicycle model move the ego; SUMO steps

until `sim.done`; `sim.finish()` gives the Episode (log, SUMO's command line, stage times). With
`drives_itself` (the expert) SUMO drives the ego and propagate takes no action. The closed loop
(cosim.loop.closed_loop), `cosim render`, the benches and the Gymnasium env (cosim.gym) all run
this.
"""

from __future__ import annotations

import contextlib
import math
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType

import numpy as np

from controllers.tracker import TrajectoryTracker
from controllers.vehicle import Command, VehicleParams
from cosim.loop.ego_motion import actuate, controller_path, follow
from cosim.loop.ego_start import EgoStart
from cosim.observe.ablation import ablate_map, ablate_snapshot
from cosim.observe.history import History
from cosim.observe.perception import Perception
from cosim.policy.api import Observation, ScenarioContext, Trajectory
from cosim.raster.config import RasterConfig
from cosim.scenario.placement import route_for
from cosim.scenario.variations import Variation
from cosim.sumo.actors import place_actors
from cosim.sumo.demand import random_trips
from cosim.sumo.lights import LightsController
from cosim.sumo.replay import lights_path_for, load_replay, vtypes_path_for
from cosim.sumo.session import EgoSpec, Session, SessionConfig
from cosim.sumo.session.recording import fcd_output_args, lights_recording_file, write_vehicle_types
from cosim.world.episode import EgoDimensions, EpisodeLog, SumoHealth, TickRecord
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute
from cosim.world.state import TICK_S, EgoState, Snapshot

# The loop ends the episode when the ego's front is this close to the route's end; the judge's
# COMPLETION_MARGIN_M (cosim.metrics.progress) is wider, so such an episode is always complete.
END_EPISODE_MARGIN_M = 1.0
EXPERT_ARRIVAL_M = 15.0  # SUMO's driver leaving within this of the route's end has arrived


@dataclass
class StageTimes:
    """Wall time per stage of the loop, per tick (s), for `cosim bench loop`."""

    sumo_step: list[float] = field(default_factory=list)
    snapshot: list[float] = field(default_factory=list)
    agent: list[float] = field(default_factory=list)
    controller: list[float] = field(default_factory=list)


@dataclass
class Episode:
    """What one run produced: the log, SUMO's command line, and the loop's own timings."""

    log: EpisodeLog
    sumo_command: list[str]
    sumo_log: Path
    stage_times: StageTimes
    ended_by: str  # duration | route_complete | ego_lost
    ego_vtype: dict[str, float] = field(default_factory=dict)  # the ego as SUMO was told of it
    traffic: dict[str, object] = field(default_factory=dict)  # reactive or replayed, and files
    lateral_law: str | None = None  # the tracker's lateral law that drove the ego; None: SUMO


def next_light(route: EgoRoute, front_s_m: float, speed_mps: float) -> tuple[str, float] | None:
    """(tls id, time to its stop line at the current speed) of the next signal on the route."""
    for s_line, link in route.links:
        if link.tls_id and s_line >= front_s_m:
            return link.tls_id, (s_line - front_s_m) / max(speed_mps, 0.1)
    return None


class Simulation:
    """One variation's world in one SUMO session, observed and moved one tick at a time."""

    def __init__(
        self,
        variation: Variation,
        out_dir: Path,
        seed: int | None = None,
        vehicle: VehicleParams | None = None,
        drives_itself: bool = False,
        record_traffic_path: Path | None = None,
        history_config: RasterConfig | None = None,
        roadmap: RoadMap | None = None,
    ) -> None:
        """roadmap: the variation's net already loaded (an env resetting often keeps one)."""
        v = variation
        self.variation = v
        self.out_dir = out_dir
        self.seed = v.scenario.seed if seed is None else seed
        self.vehicle = vehicle or VehicleParams()
        self.drives_itself = drives_itself
        # A replay run's traffic is already a log (SUMO holds none of it to record).
        replayed = v.scenario.traffic.replay is not None
        self.record_traffic_path = None if replayed else record_traffic_path
        self.roadmap = roadmap or RoadMap.load(v.net_path)
        self.route = route_for(v, self.roadmap)
        self.dims = EgoDimensions(self.vehicle.length_m, self.vehicle.width_m)
        self.log = EpisodeLog(
            v.name,
            self.roadmap,
            self.route,
            self.dims,
            TICK_S,
            stuck_after_s=v.scenario.stuck_after_s,
        )
        # The policy's map and route: without the factors the scenario ablates (the log, the
        # metrics and SUMO keep the real ones).
        seen_map, seen_route = ablate_map(self.roadmap, self.route, v.scenario.ablation)
        self.context = ScenarioContext(
            v.name,
            seen_map,
            seen_route,
            self.seed,
            agent_options=MappingProxyType(dict(v.scenario.agent_options)),
            ego_dims=self.dims,
            ablation=tuple(v.scenario.ablation),
        )
        self.tracker = TrajectoryTracker(self.vehicle, TICK_S)
        self.perception = Perception(v.scenario.perception, self.seed, self.roadmap)
        self.history = History(history_config or RasterConfig())
        self.stage_times = StageTimes()
        self.n_ticks = int(round(v.scenario.duration_s / TICK_S))
        self.tick = 0  # the tick observe() reads next
        self.done = False
        self.ended_by = "duration"
        self.ego: EgoState | None = None  # the harness's ego (SUMO's, for the expert)
        self.snapshot: Snapshot | None = None  # SUMO's truth at the last observed tick
        self._session: Session | None = None
        self._config: SessionConfig | None = None
        self._lights: LightsController | None = None
        self._health = SumoHealth()
        self._s_m: float | None = None  # the ego's route position at the last observed tick
        self._stack = contextlib.ExitStack()

    # ---------------------------------------------------------------- SUMO's set-up
    def _speed_factor(self) -> float:
        # SUMO's own driver (the expert) keeps to the limits; a moved ego must never be capped.
        return 1.0 if self.drives_itself else 2.0

    def _route_files(self) -> tuple[Path, ...]:
        traffic = self.variation.scenario.traffic
        files = [self.variation.resolve(f) for f in traffic.route_files]
        if traffic.random is not None:
            files.append(random_trips(self.variation.net_path, traffic.random, self.out_dir))
        return tuple(files)

    def _session_config(self) -> SessionConfig:
        tls_ids = tuple(t.getID() for t in self.roadmap.net.getTrafficLights())
        record, additional = self.record_traffic_path, ()
        if record is not None and tls_ids:
            self.out_dir.mkdir(parents=True, exist_ok=True)
            add = self.out_dir / "record_lights.add.xml"
            additional = (lights_recording_file(add, tls_ids, lights_path_for(record)),)
        return SessionConfig(
            net_path=self.variation.net_path,
            out_dir=self.out_dir,
            route_files=self._route_files(),
            additional_files=additional,
            seed=self.seed,
            ego=EgoSpec(self.vehicle.length_m, self.vehicle.width_m, self._speed_factor()),
            extra_args=fcd_output_args(record) if record else (),
        )

    def traffic(self) -> dict[str, object]:
        """What the results say of the traffic: reactive (SUMO's drivers) or a replayed log."""
        replay = self.variation.scenario.traffic.replay
        if replay is not None:
            return {"reactive": False, "replay": str(self.variation.resolve(replay))}
        recorded = {"recording": str(self.record_traffic_path)} if self.record_traffic_path else {}
        return {"reactive": True, **recorded}

    @property
    def session(self) -> Session:
        if self._session is None:
            raise RuntimeError("Simulation.start() first")
        return self._session

    def start(self) -> None:
        """Start SUMO, warm the traffic up, insert the ego on a free start, place the
        scenario's actors and light stress, and take the first step."""
        v = self.variation
        self._config = self._session_config()
        session = self._stack.enter_context(Session(self._config))
        self._session = session
        if v.scenario.traffic.replay is not None:
            # a lights table stresses the lights: then SUMO's (stressed) program runs
            replay = load_replay(v.resolve(v.scenario.traffic.replay))
            session.replay_log(replay, with_lights=v.scenario.lights is None)
        for _ in range(int(round(v.scenario.warmup_s / TICK_S))):
            session.step()
        start = EgoStart(
            session,
            v,
            self.roadmap,
            self.route,
            self.vehicle,
            self.drives_itself,
            self._speed_factor(),
        )
        ego = start.insert()
        place_actors(session, v, self.roadmap, self.route)
        if v.scenario.lights is not None:
            self._lights = LightsController(v.scenario.lights, session, self.seed, TICK_S)
            self._lights.start()
        self._health = session.step()
        self.ego = start.await_expert(ego) if self.drives_itself else ego

    # ---------------------------------------------------------------- one tick
    def observe(self) -> Observation:
        """Read the tick: SUMO's snapshot through perception and ablation into the history,
        logged; sets `done` (and `ended_by`) when the episode ends at this tick."""
        if self.done:
            raise RuntimeError("the episode has ended")
        session, ego, tick = self.session, self.ego, self.tick
        t0 = time.perf_counter()
        snap = session.snapshot(tick)
        seen = ablate_snapshot(self.perception.observe(snap, ego), self.variation.scenario.ablation)
        self.history.push(seen, ego)
        self.stage_times.snapshot.append(time.perf_counter() - t0)
        self.log.ticks.append(
            TickRecord(
                tick, tick * TICK_S, ego, snap.actors, snap.lights, snap.sumo_ego, self._health
            )
        )
        self.snapshot = snap
        s, _, _ = self.route.project(ego.xy_m, s_hint=self._s_m)
        self._s_m = s
        front_s = s + self.dims.length_m / 2
        if self._lights is not None:
            self._lights.on_tick(
                tick * TICK_S, tick, next_light(self.route, front_s, ego.speed_mps)
            )
        if front_s >= self.route.length_m - END_EPISODE_MARGIN_M:
            self._end("route_complete")
        elif tick == self.n_ticks:
            self._end("duration")
        elif not session.ego_present():
            self._end("ego_lost")
        return Observation(seen, ego, self.history)

    def propagate(self, action: Trajectory | Command | None) -> None:
        """Move the ego by the action (a trajectory to track, or a direct acceleration and
        steering command; None only when SUMO drives) and step SUMO to the next tick."""
        if self.done:
            raise RuntimeError("the episode has ended")
        session = self.session
        t0 = time.perf_counter()
        if not self.drives_itself:
            self._move(action)
        self.stage_times.controller.append(time.perf_counter() - t0)
        t1 = time.perf_counter()
        self._health = session.step()
        self.stage_times.sumo_step.append(time.perf_counter() - t1)
        self.tick += 1
        if not self.drives_itself:
            session.restore_ego_route()
        elif session.ego_present():
            previous = self.ego
            ego = session.read_ego_from_sumo()
            yaw = math.remainder(ego.heading_rad - previous.heading_rad, 2 * math.pi) / TICK_S
            self.ego = replace(ego, yaw_rate_radps=yaw)
        else:  # SUMO's driver arrived (or left the network)
            arrived = self._s_m + EXPERT_ARRIVAL_M >= self.route.length_m
            self._end("route_complete" if arrived else "ego_lost")

    def _move(self, action: Trajectory | Command | None) -> None:
        """Tracker and bicycle model move the ego; SUMO is told the exact new pose."""
        if isinstance(action, Trajectory):
            action.validate()
            ego = follow(self.tracker, self.vehicle, self.ego, action, TICK_S)
        elif isinstance(action, Command):
            ego = actuate(self.vehicle, self.ego, action, TICK_S)
        else:
            raise TypeError(f"expected a Trajectory or a Command, got {type(action).__name__}")
        s, lateral, _ = self.route.project(ego.xy_m, s_hint=self._s_m)
        self.ego = ego
        if s + self.dims.length_m / 2 >= self.route.length_m:
            # past the route's end: arrived, as SUMO's own driver arrives (judged complete by
            # the tick before, as that driver's last tick is)
            self.session.ego_arrives()
            self._end("route_complete")
            return
        edge = self.route.edge_at(s)
        self.session.move_ego(ego, "" if edge.startswith(":") else edge, lateral)

    def _end(self, ended_by: str) -> None:
        self.done, self.ended_by = True, ended_by

    def use_lateral_law(self, law: str) -> None:
        """Track with the lateral law named `law` (controllers.tracker.LATERAL_LAWS)."""
        if law != self.tracker.lateral_law:
            self.tracker = TrajectoryTracker.for_law(self.vehicle, TICK_S, law)

    def controller_path(self, trajectory: Trajectory) -> np.ndarray:
        """Where the tracker would take the ego over the trajectory (its state kept)."""
        return controller_path(self.tracker, self.vehicle, self.ego, trajectory)

    # ---------------------------------------------------------------- the end
    def finish(self) -> Episode:
        """Close SUMO and return the episode (also when it ended before `done`)."""
        command_line = list(self.session.command)
        config = self._config
        if self.record_traffic_path is not None:
            write_vehicle_types(vtypes_path_for(self.record_traffic_path))
        self.close()
        vtype = {
            "length_m": config.ego.length_m,
            "width_m": config.ego.width_m,
            "speed_factor": config.ego.speed_factor,
            "speed_dev": 0.0,
            "sigma": 0.0,
        }
        return Episode(
            self.log,
            command_line,
            config.log_path,
            self.stage_times,
            self.ended_by,
            vtype,
            self.traffic(),
            None if self.drives_itself else self.tracker.lateral_law,
        )

    def close(self) -> None:
        self._stack.close()

    def __enter__(self) -> Simulation:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
