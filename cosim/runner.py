"""The closed loop: the one place that holds both a SUMO session and a policy.

Each 0.2 s tick: snapshot -> (perception) -> policy -> tracker -> bicycle model -> SUMO.
Every tick is recorded in an EpisodeLog; metrics and the outcome are derived from it after.
"""

from __future__ import annotations

import contextlib
import copy
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

from controllers import bicycle
from controllers.tracker import TrajectoryTracker
from controllers.vehicle import VehicleParams, VehicleState
from cosim.ablation import ablate_snapshot
from cosim.actors import place_actors
from cosim.agents import AgentSpec, make_policy
from cosim.demand import random_trips
from cosim.episode import EgoDimensions, EpisodeLog, TickRecord
from cosim.geometry import box_corners
from cosim.history import History
from cosim.lights import LightsController
from cosim.perception import Perception
from cosim.policy import TICK_S, Observation, Policy, ScenarioContext, Trajectory
from cosim.raster.config import RasterConfig
from cosim.replay import lights_path_for, load_replay, vtypes_path_for
from cosim.roadmap import RoadMap
from cosim.route import EgoRoute, resolve_route
from cosim.scenario import Variation
from cosim.session import EgoSpec, Session, SessionConfig
from cosim.session.recording import (
    fcd_output_args,
    lights_recording_file,
    write_vehicle_types,
)
from cosim.start_zone import start_zone
from cosim.video import VideoWriter
from cosim.world import EgoState, Snapshot

ROUTE_END_MARGIN_M = 1.0
EXPERT_INSERT_WAIT_S = 20.0
START_AHEAD_M = 3.0  # free road ahead of the ego's start pose before it is inserted ...
START_BEHIND_M = 25.0  # ... and behind it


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


TickHook = Callable[[int, Snapshot, EgoState], None]


def route_for(variation: Variation, roadmap: RoadMap) -> EgoRoute:
    ego = variation.scenario.ego
    if ego.edges is not None:
        return resolve_route(roadmap, edges=list(ego.edges))
    return resolve_route(roadmap, from_edge=ego.from_edge, to_edge=ego.to_edge)


def initial_ego(route: EgoRoute, variation: Variation) -> EgoState:
    """Box centre at depart_pos_m along the route, shifted and turned by the scenario's offsets."""
    ego = variation.scenario.ego
    s = min(ego.depart_pos_m, route.length_m - 1.0)
    heading = route.heading_at(s)
    left = np.array([-math.sin(heading), math.cos(heading)])
    xy = route.point_at(s) + ego.lateral_offset_m * left
    return EgoState(
        xy_m=xy, heading_rad=heading + ego.heading_offset_rad, speed_mps=ego.depart_speed_mps
    )


def _to_vehicle(ego: EgoState) -> VehicleState:
    return VehicleState(
        float(ego.xy_m[0]),
        float(ego.xy_m[1]),
        float(ego.heading_rad),
        float(ego.speed_mps),
        float(ego.steer_rad),
        float(ego.accel_mps2),
    )


def _to_ego(state: VehicleState, previous: EgoState, dt_s: float) -> EgoState:
    yaw_rate = math.remainder(state.heading_rad - previous.heading_rad, 2 * math.pi) / dt_s
    return EgoState(
        np.array([state.x_m, state.y_m]),
        state.heading_rad,
        state.speed_mps,
        state.accel_mps2,
        state.steer_rad,
        yaw_rate,
    )


def next_light(route: EgoRoute, front_s_m: float, speed_mps: float) -> tuple[str, float] | None:
    """(tls id, time to its stop line at the current speed) of the next signal on the route."""
    for s_line, link in route.links:
        if link.tls_id and s_line >= front_s_m:
            return link.tls_id, (s_line - front_s_m) / max(speed_mps, 0.1)
    return None


class ClosedLoop:
    """Runs one variation with one policy in one SUMO session."""

    def __init__(
        self,
        variation: Variation,
        policy: Policy,
        out_dir: Path,
        seed: int | None = None,
        vehicle: VehicleParams | None = None,
        on_tick: TickHook | None = None,
        video_path: Path | None = None,
        record_traffic_path: Path | None = None,
    ) -> None:
        self.variation = variation
        self.policy = policy
        self.out_dir = out_dir
        self.seed = variation.scenario.seed if seed is None else seed
        self.vehicle = vehicle or VehicleParams()
        self.on_tick = on_tick
        self.video_path = video_path
        replayed = variation.scenario.traffic.replay is not None
        # A replay run's traffic is already a log (SUMO holds none of it to record).
        self.record_traffic_path = None if replayed else record_traffic_path

    def _traffic(self) -> dict[str, object]:
        """What the results say of the traffic: reactive (SUMO's drivers) or a replayed log."""
        replay = self.variation.scenario.traffic.replay
        if replay is not None:
            return {"reactive": False, "replay": str(self.variation.resolve(replay))}
        recorded = {"recording": str(self.record_traffic_path)} if self.record_traffic_path else {}
        return {"reactive": True, **recorded}

    def _route_files(self) -> tuple[Path, ...]:
        traffic = self.variation.scenario.traffic
        files = [self.variation.resolve(f) for f in traffic.route_files]
        if traffic.random is not None:
            files.append(random_trips(self.variation.net_path, traffic.random, self.out_dir))
        return tuple(files)

    def _speed_factor(self) -> float:
        # SUMO's own driver (the expert) keeps to the limits; a moved ego must never be capped.
        return 1.0 if self.policy.drives_itself else 2.0

    def _session_config(self, tls_ids: tuple[str, ...]) -> SessionConfig:
        speed_factor = self._speed_factor()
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
            ego=EgoSpec(self.vehicle.length_m, self.vehicle.width_m, speed_factor),
            extra_args=fcd_output_args(record) if record else (),
        )

    def _insert_ego(self, session: Session, roadmap: RoadMap, route: EgoRoute) -> EgoState:
        v = self.variation
        ego = initial_ego(route, v)
        first_lane = roadmap.lanes[route.lane_ids[0]]
        session.insert_ego(
            route.edges,
            depart_pos_m=min(
                v.scenario.ego.depart_pos_m + self.vehicle.length_m / 2, first_lane.length_m - 0.1
            ),
            depart_lane=first_lane.index,
            # SUMO refuses a departure above the lane's limit x speed factor.
            depart_speed_mps=min(ego.speed_mps, first_lane.speed_limit_mps * self._speed_factor()),
            pose=None if self.policy.drives_itself else ego,
            sumo_drives=self.policy.drives_itself,
        )
        return ego

    def _start_zone(self, roadmap: RoadMap, route: EgoRoute) -> BaseGeometry:
        ego = self.variation.scenario.ego
        s = min(ego.depart_pos_m, route.length_m - 1.0)
        half = 0.5 * self.vehicle.length_m
        zone = start_zone(roadmap, route.lane_at(s), s, START_BEHIND_M + half, START_AHEAD_M + half)
        shapely.prepare(zone)
        return zone

    @staticmethod
    def _zone_taken(session: Session, zone: BaseGeometry) -> bool:
        actors = session.snapshot(0).actors
        if len(actors) == 0:
            return False
        boxes = box_corners(actors.xy_m, actors.heading_rad, actors.length_m, actors.width_m)
        return bool(np.any(shapely.intersects(zone, shapely.polygons(boxes))))

    def _await_free_start(self, session: Session, zone: BaseGeometry) -> None:
        """Like SUMO's own insertion, wait (bounded) until the start is free: no car on the
        ego's spot, nor on the START_BEHIND_M of lanes behind it (through the junction behind,
        cosim.start_zone) from where one could run into it at once."""
        for _ in range(int(EXPERT_INSERT_WAIT_S / TICK_S)):
            if not self._zone_taken(session, zone):
                return
            session.step()

    def _settle_start(self, session: Session, roadmap: RoadMap, route: EgoRoute) -> None:
        """Put the ego into SUMO one step ahead and keep it only if the start is still free
        after that step. SUMO inserts its own cars without seeing an ego added in the same
        step (one may appear on top of it at its edge's start); once the ego is there, SUMO's
        insertion keeps its gaps to it. Bounded like _await_free_start."""
        zone = self._start_zone(roadmap, route)
        deadline = int(EXPERT_INSERT_WAIT_S / TICK_S)
        steps = 0
        while steps < deadline:
            self._await_free_start(session, zone)
            self._insert_ego(session, roadmap, route)
            session.step()
            steps += 1
            if not self._zone_taken(session, zone):
                return
            session.remove_ego()
            session.step()
            steps += 1

    def _await_expert(self, session: Session, ego: EgoState) -> EgoState:
        """SUMO delays inserting its own ego while the spot is taken: wait a little for it."""
        for _ in range(int(EXPERT_INSERT_WAIT_S / TICK_S)):
            if session.ego_present():
                return session.read_ego_from_sumo()
            session.step()
        raise RuntimeError(
            f"SUMO did not insert the ego within {EXPERT_INSERT_WAIT_S:.0f} s "
            "(its start position stayed occupied)"
        )

    def _drive(
        self,
        session: Session,
        tracker: TrajectoryTracker,
        ego: EgoState,
        trajectory: Trajectory,
        route: EgoRoute,
        s_hint: float,
    ) -> EgoState:
        """Tracker and bicycle model move the ego; SUMO is told the exact new pose."""
        trajectory.validate()
        state = _to_vehicle(ego)
        command = tracker.command(
            state, trajectory.xy_m, trajectory.heading_rad, trajectory.speed_mps, trajectory.dt_s
        )
        ego = _to_ego(bicycle.step(state, command, self.vehicle, TICK_S), ego, TICK_S)
        s, lateral, _ = route.project(ego.xy_m, s_hint=s_hint)
        edge = route.edge_at(s)
        session.move_ego(ego, "" if edge.startswith(":") else edge, lateral)
        return ego

    def run(self) -> Episode:
        v = self.variation
        roadmap = RoadMap.load(v.net_path)
        route = route_for(v, roadmap)
        dims = EgoDimensions(self.vehicle.length_m, self.vehicle.width_m)
        log = EpisodeLog(
            v.name, roadmap, route, dims, TICK_S, stuck_after_s=v.scenario.stuck_after_s
        )
        config = self._session_config(tuple(t.getID() for t in roadmap.net.getTrafficLights()))
        times = StageTimes()
        context = ScenarioContext(
            v.name,
            roadmap,
            route,
            self.seed,
            options={
                "ego_length_m": self.vehicle.length_m,
                "ego_width_m": self.vehicle.width_m,
                "ablation": v.scenario.ablation,
                "agent_options": dict(v.scenario.agent_options),
            },
        )
        tracker = TrajectoryTracker(self.vehicle, TICK_S)
        perception = Perception(v.scenario.perception, self.seed, roadmap)
        history = History(RasterConfig())
        video = (
            VideoWriter(self.video_path, roadmap, route, RasterConfig(), v.scenario.ablation)
            if self.video_path is not None
            else None
        )
        with Session(config) as session, video or contextlib.nullcontext():
            if v.scenario.traffic.replay is not None:
                # a lights table stresses the lights: then SUMO's (stressed) program runs
                replay = load_replay(v.resolve(v.scenario.traffic.replay))
                session.replay_log(replay, with_lights=v.scenario.lights is None)
            for _ in range(int(round(v.scenario.warmup_s / TICK_S))):
                session.step()
            if self.policy.drives_itself:  # SUMO's own insertion keeps its gaps
                self._await_free_start(session, self._start_zone(roadmap, route))
            else:
                self._settle_start(session, roadmap, route)
            ego = self._insert_ego(session, roadmap, route)
            place_actors(session, v, roadmap, route)
            lights = None
            if v.scenario.lights is not None:
                lights = LightsController(v.scenario.lights, session, self.seed, TICK_S)
                lights.start()
            self.policy.reset(context)
            health = session.step()
            if self.policy.drives_itself:
                ego = self._await_expert(session, ego)
            n_ticks = int(round(v.scenario.duration_s / TICK_S))
            ended_by = "duration"
            s_hint: float | None = None
            for tick in range(n_ticks + 1):
                t0 = time.perf_counter()
                snap = session.snapshot(tick)
                seen = ablate_snapshot(perception.observe(snap, ego), v.scenario.ablation)
                history.push(seen, ego)
                times.snapshot.append(time.perf_counter() - t0)
                log.ticks.append(
                    TickRecord(
                        tick, tick * TICK_S, ego, snap.actors, snap.lights, snap.sumo_ego, health
                    )
                )
                if self.on_tick is not None:
                    self.on_tick(tick, snap, ego)
                s, _, _ = route.project(ego.xy_m, s_hint=s_hint)
                s_hint = s
                if lights is not None:
                    lights.on_tick(
                        tick * TICK_S, tick, next_light(route, s + dims.length_m / 2, ego.speed_mps)
                    )
                if s + dims.length_m / 2 >= route.length_m - ROUTE_END_MARGIN_M:
                    ended_by = "route_complete"
                    break
                if tick == n_ticks:
                    break
                if not session.ego_present():
                    ended_by = "ego_lost"
                    break
                t1 = time.perf_counter()
                trajectory = self.policy.act(Observation(seen, ego, history))
                t2 = time.perf_counter()
                times.agent.append(t2 - t1)
                if video is not None:
                    video.add_frame(
                        history,
                        None if trajectory is None else trajectory.xy_m,
                        None
                        if trajectory is None
                        else controller_path(tracker, self.vehicle, ego, trajectory),
                    )
                if not self.policy.drives_itself:
                    if trajectory is None:
                        raise RuntimeError(f"agent {self.policy.name} returned no trajectory")
                    ego = self._drive(session, tracker, ego, trajectory, route, s_hint)
                times.controller.append(time.perf_counter() - t2)
                t3 = time.perf_counter()
                health = session.step()
                times.sumo_step.append(time.perf_counter() - t3)
                if not self.policy.drives_itself:
                    session.restore_ego_route()
                elif session.ego_present():
                    previous = ego
                    ego = session.read_ego_from_sumo()
                    ego = replace(
                        ego,
                        yaw_rate_radps=math.remainder(
                            ego.heading_rad - previous.heading_rad, 2 * math.pi
                        )
                        / TICK_S,
                    )
                else:  # SUMO's driver arrived (or left the network)
                    ended_by = "route_complete" if s + 15.0 >= route.length_m else "ego_lost"
                    break
            command_line = list(session.command)
            if self.record_traffic_path is not None:
                write_vehicle_types(vtypes_path_for(self.record_traffic_path))
        vtype = {
            "length_m": config.ego.length_m,
            "width_m": config.ego.width_m,
            "speed_factor": config.ego.speed_factor,
            "speed_dev": 0.0,
            "sigma": 0.0,
        }
        return Episode(log, command_line, config.log_path, times, ended_by, vtype, self._traffic())


def controller_path(
    tracker: TrajectoryTracker, vehicle: VehicleParams, ego: EgoState, trajectory: Trajectory
) -> np.ndarray:
    """Where tracker and bicycle model would take the ego over the trajectory's horizon (K, 2).

    A copy of the tracker is rolled out, so the real one keeps its integrator state.
    """
    probe = copy.deepcopy(tracker)
    state = _to_vehicle(ego)
    path = []
    for _ in range(len(trajectory)):
        command = probe.command(
            state, trajectory.xy_m, trajectory.heading_rad, trajectory.speed_mps, trajectory.dt_s
        )
        state = bicycle.step(state, command, vehicle, trajectory.dt_s)
        path.append((state.x_m, state.y_m))
    return np.array(path)


def run_episode(
    variation: Variation, agent: AgentSpec | Policy, out_dir: Path, seed: int | None = None
) -> Episode:
    policy = make_policy(agent) if isinstance(agent, AgentSpec) else agent
    return ClosedLoop(variation, policy, out_dir, seed=seed).run()
