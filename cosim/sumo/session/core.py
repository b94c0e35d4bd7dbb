"""The SUMO session: life cycle, the ego, stepping and snapshots.

The session package is the only place that imports libsumo.

One simulation per process (libsumo holds a single global simulation). The session starts SUMO
with safe options, inserts the ego and scripted actors, moves the ego where the harness says,
reads snapshots, and always closes, whatever happens.
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass, field
from pathlib import Path

import libsumo
import numpy as np

from cosim.sumo.home import sumo_binary
from cosim.sumo.replay import ReplayTraffic
from cosim.sumo.session.errors import SessionError
from cosim.sumo.session.recording import LoggedLightsHolder
from cosim.sumo.session.scripted import ScriptedActors
from cosim.sumo.session.signals import SignalControl
from cosim.world.episode import SumoHealth
from cosim.world.geometry import compass_deg_from_heading_rad, heading_rad_from_compass_deg
from cosim.world.state import (
    CYCLIST_VCLASSES,
    EGO_ID,
    EGO_LENGTH_M,
    EGO_ROUTE_ID,
    EGO_TYPE_ID,
    EGO_WIDTH_M,
    TICK_S,
    ActorKind,
    Actors,
    EgoState,
    LightStates,
    Snapshot,
    SumoEgoView,
)

_LOST = (
    -1e9
)  # libsumo answers -1073741824 for an unknown vehicle's getters: anything below is "lost"
# An ego slower than this is standing: SUMO is told it stays (Session.move_ego).
STANDING_MPS = 0.1


@dataclass(frozen=True)
class EgoSpec:
    """The ego's geometry and SUMO's view of it. SUMO's position is the front bumper."""

    length_m: float = EGO_LENGTH_M
    width_m: float = EGO_WIDTH_M
    # SUMO caps the speed of a moved vehicle at lane limit x speedFactor: keep it high enough
    # that SUMO never "corrects" the harness's speed (SUMO_NOTES: <= 2.5 keeps traffic intact).
    speed_factor: float = 2.0


@dataclass(frozen=True)
class SessionConfig:
    net_path: Path
    out_dir: Path
    route_files: tuple[Path, ...] = ()
    additional_files: tuple[Path, ...] = ()
    seed: int = 42
    step_s: float = TICK_S
    background_teleport_s: float = 120.0
    extra_args: tuple[str, ...] = ()
    ego: EgoSpec = field(default_factory=EgoSpec)

    @property
    def log_path(self) -> Path:
        return self.out_dir / "sumo.log"


def sumo_version() -> str:
    return ".".join(str(p) for p in libsumo.getVersion()[1:2]) or str(libsumo.getVersion())


# How many sessions this process has started: libsumo runs the latest one only, so a session
# started before it no longer owns the simulation (see Session.current).
_starts = 0


class Session:
    """A running SUMO simulation. Use as a context manager so it closes on every exit path."""

    def __init__(self, config: SessionConfig) -> None:
        self.config = config
        self.command: list[str] = []
        self._running = False
        self._start_number = 0  # which of this process's starts is this session's
        self._static: dict[str, tuple[float, float, int]] = {}  # id -> (length, width, kind)
        self._ego_route: tuple[str, ...] = ()
        self.actors = ScriptedActors()
        self.signals = SignalControl()
        self.replay: ReplayTraffic | None = None  # logged traffic shown beside SUMO's own
        self._logged_lights: LoggedLightsHolder | None = None

    # ---- life cycle -------------------------------------------------------------------
    def build_command(self) -> list[str]:
        c = self.config
        cmd = [
            str(sumo_binary("sumo")),
            "--net-file",
            str(c.net_path),
            "--step-length",
            f"{c.step_s}",
            "--seed",
            str(c.seed),
            "--collision.action",
            "warn",
            "--collision.mingap-factor",
            "0",
            "--collision.check-junctions",
            "true",
            # Jammed background cars are removed rather than re-inserted elsewhere: bounded.
            "--time-to-teleport",
            f"{c.background_teleport_s}",
            "--time-to-teleport.remove",
            "true",
            "--log",
            str(c.log_path),
            "--no-step-log",
            "true",
            "--duration-log.disable",
            "true",
            "--begin",
            "0",
        ]
        if c.route_files:
            cmd += ["--route-files", ",".join(str(p) for p in c.route_files)]
        additional = [self.config.out_dir / "ego_vtype.add.xml", *c.additional_files]
        cmd += ["--additional-files", ",".join(str(p) for p in additional)]
        cmd += list(c.extra_args)
        return cmd

    def start(self) -> None:
        for path in (self.config.net_path, *self.config.route_files, *self.config.additional_files):
            if not Path(path).is_file():
                raise SessionError(f"SUMO input file not found: {path}")
        self.config.out_dir.mkdir(parents=True, exist_ok=True)
        self._write_ego_type()
        self.command = self.build_command()
        global _starts
        _starts += 1  # counted before the start: even a failed one ends the earlier simulation
        self._start_number = _starts
        try:
            libsumo.start(self.command)
        except libsumo.TraCIException as exc:
            raise SessionError(f"SUMO did not start: {exc}; {self.log_tail()}") from exc
        self._running = True

    @property
    def current(self) -> bool:
        """Whether libsumo still runs this session's simulation: not closed, and no session
        started after it in this process (libsumo holds one simulation at a time)."""
        return self._running and self._start_number == _starts

    def close(self) -> None:
        if self._running:
            current = self.current
            self._running = False
            if not current:  # libsumo.close() would end the later session's simulation
                return
            # Closing must never mask the error that brought us here.
            with contextlib.suppress(Exception):
                libsumo.close()

    def __enter__(self) -> Session:
        self.start()
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    def log_tail(self, n_lines: int = 12) -> str:
        try:
            lines = self.config.log_path.read_text(errors="replace").splitlines()
        except OSError:
            return "(no SUMO log)"
        tail = [ln for ln in lines if ln.strip()][-n_lines:]
        return "SUMO log: " + " | ".join(tail) if tail else "SUMO log is empty"

    def replay_log(self, replay: ReplayTraffic, with_lights: bool) -> None:
        """Show a log's actors in every snapshot from now on and, `with_lights`, hold its
        lights' logged states (cosim.sumo.replay)."""
        self.replay = replay
        self._logged_lights = LoggedLightsHolder(self.signals) if with_lights else None

    # ---- ego --------------------------------------------------------------------------
    def _write_ego_type(self) -> Path:
        """The ego's own vType: exact speeds (no deviation), never teleported (SUMO_NOTES.md)."""
        e = self.config.ego
        path = self.config.out_dir / "ego_vtype.add.xml"
        path.write_text(
            "<additional>\n"
            f'  <vType id="{EGO_TYPE_ID}" length="{e.length_m}" width="{e.width_m}" minGap="2.0"'
            f' speedFactor="{e.speed_factor}" speedDev="0" sigma="0" timeToTeleport="-1"'
            ' color="1,0,0"/>\n'
            "</additional>\n"
        )
        return path

    def insert_ego(
        self,
        route_edges: tuple[str, ...],
        depart_pos_m: float,
        depart_lane: int,
        depart_speed_mps: float,
        pose: EgoState | None,
        sumo_drives: bool,
        lateral_m: float = 0.0,
    ) -> None:
        """Add the ego before the first step; place it at `pose` when the harness drives it,
        `lateral_m` left of its route (moved as every tick moves it, move_ego). An ego already
        in SUMO (a settled start) is only placed."""
        self._ego_route = tuple(route_edges)
        if self._ego_exists():
            assert pose is not None and not sumo_drives
            self.move_ego(pose, route_edges[0], lateral_m)
            return
        if EGO_ROUTE_ID not in libsumo.route.getIDList():
            libsumo.route.add(EGO_ROUTE_ID, list(route_edges))
        libsumo.vehicle.add(
            EGO_ID,
            EGO_ROUTE_ID,
            typeID=EGO_TYPE_ID,
            depart="now",
            departLane=str(depart_lane),
            departPos=f"{depart_pos_m}",
            departSpeed=f"{depart_speed_mps}",
        )
        if sumo_drives:
            libsumo.vehicle.setSpeedMode(EGO_ID, 31)
            return
        libsumo.vehicle.setSpeedMode(EGO_ID, 0)
        libsumo.vehicle.setLaneChangeMode(EGO_ID, 0)
        assert pose is not None
        self.move_ego(pose, route_edges[0], lateral_m)

    def remove_ego(self) -> None:
        """Take the ego out again (its start was taken); it can be inserted after a step."""
        if self._ego_exists():
            libsumo.vehicle.remove(EGO_ID)

    def ego_arrives(self) -> None:
        """The ego has driven past its route's end: out of SUMO as an arrived car. Moved
        there, SUMO would hold it at the lane's end instead (a stop from speed in one step,
        logged as the ego's emergency braking, with its followers braking for it)."""
        if self._ego_exists():
            libsumo.vehicle.remove(EGO_ID, libsumo.constants.REMOVE_ARRIVED)

    def move_ego(self, ego: EgoState, edge_hint: str, lateral_m: float) -> None:
        """Put SUMO's ego exactly at the harness's pose for the next step.

        keepRoute=3 (exact pose, match route edges) while the ego is near its route, so SUMO
        keeps its route and background traffic keeps yielding; keepRoute=2 (exact pose, any
        edge) when it is far off, where route matching would snap it (SUMO_NOTES.md).
        """
        length = self.config.ego.length_m
        front = ego.xy_m + 0.5 * length * np.array(
            [math.cos(ego.heading_rad), math.sin(ego.heading_rad)]
        )
        keep_route = 3 if abs(lateral_m) <= 4.0 else 2
        libsumo.vehicle.moveToXY(
            EGO_ID,
            edge_hint,
            -1,
            float(front[0]),
            float(front[1]),
            compass_deg_from_heading_rad(ego.heading_rad),
            keep_route,
        )
        libsumo.vehicle.setPreviousSpeed(EGO_ID, float(ego.speed_mps))
        # A moved ego still asks SUMO's junctions for its way, standing or not, and SUMO's cars
        # with a lower priority wait for it: one that waits inside the junction, in the path of
        # an ego that stands for it, waits for good. A standing ego asks for nothing until it
        # moves (speed 0 commanded: SUMO plans no passage), as a driver waves a car on.
        libsumo.vehicle.setSpeed(EGO_ID, 0.0 if ego.speed_mps < STANDING_MPS else -1.0)

    def restore_ego_route(self) -> None:
        """After a move SUMO may cut the ego's route to one edge: give back the remaining route."""
        lane = self._ego_lane()
        if not lane:  # gone, or off the network: no route edge to restore from
            return
        edge = libsumo.lane.getEdgeID(lane)
        if edge.startswith(":") or edge not in self._ego_route:
            return
        remaining = list(self._ego_route[self._ego_route.index(edge) :])
        if (
            list(libsumo.vehicle.getRoute(EGO_ID)[libsumo.vehicle.getRouteIndex(EGO_ID) :])
            != remaining
        ):
            # SUMO refuses while the ego sits where it sees no connection: retried next tick.
            with contextlib.suppress(libsumo.TraCIException):
                libsumo.vehicle.setRoute(EGO_ID, remaining)

    def _ego_exists(self) -> bool:
        return EGO_ID in libsumo.vehicle.getIDList()

    def _ego_lane(self) -> str | None:
        """SUMO's lane of the ego: None when SUMO holds no ego, '' when a move put it off the
        network. The one safe way to ask where the ego is: libsumo's getRoadID dereferences
        the lane of any moved vehicle, and an ego moved off every lane has none (SIGSEGV, SUMO
        1.28); getLaneID checks first. Never call getRoadID on the ego."""
        if not self._ego_exists():
            return None
        return libsumo.vehicle.getLaneID(EGO_ID)

    def read_ego_from_sumo(self) -> EgoState:
        """The ego as SUMO drives it (expert agent only)."""
        x, y = libsumo.vehicle.getPosition(EGO_ID)
        heading = heading_rad_from_compass_deg(libsumo.vehicle.getAngle(EGO_ID))
        centre = np.array([x, y]) - 0.5 * self.config.ego.length_m * np.array(
            [math.cos(heading), math.sin(heading)]
        )
        return EgoState(
            xy_m=centre,
            heading_rad=heading,
            speed_mps=libsumo.vehicle.getSpeed(EGO_ID),
            accel_mps2=libsumo.vehicle.getAcceleration(EGO_ID),
        )

    def ego_present(self) -> bool:
        return self._ego_exists()

    # ---- stepping and reading ---------------------------------------------------------
    def step(self) -> SumoHealth:
        self.actors.move_walkers()
        if self.replay is not None and self._logged_lights is not None:
            # the state SUMO reports after this step is the one logged for that time
            self._logged_lights.show(
                self.replay.light_states_at(self.time_s() + self.config.step_s)
            )
        try:
            libsumo.simulationStep()
        except (libsumo.TraCIException, libsumo.FatalTraCIError) as exc:
            # a SessionError of plain text: libsumo's errors hold SWIG objects that cannot
            # be pickled back from a worker process
            raise SessionError(f"SUMO step failed: {exc}; {self.log_tail()}") from exc
        self._subscribe_new()
        teleported = tuple(libsumo.simulation.getStartingTeleportIDList())
        braking = tuple(libsumo.simulation.getEmergencyStoppingVehiclesIDList())
        collisions = tuple((c.collider, c.victim) for c in libsumo.simulation.getCollisions())
        return SumoHealth(teleported, braking, collisions)

    def time_s(self) -> float:
        return libsumo.simulation.getTime()

    def snapshot(self, tick: int) -> Snapshot:
        actors = self._read_actors()
        if self.replay is not None:
            actors = actors.concat(self.replay.actors_at(self.time_s()))
        return Snapshot(
            time_s=self.time_s(),
            tick=tick,
            actors=actors,
            lights=self._read_lights(),
            sumo_ego=self._read_sumo_ego(),
        )

    def _subscribe_new(self) -> None:
        """Subscribe each newly departed vehicle/person once: one bulk read per tick after."""
        tc = libsumo.constants
        for vid in libsumo.simulation.getDepartedIDList():
            if vid != EGO_ID:
                libsumo.vehicle.subscribe(vid, (tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED))
                cls = libsumo.vehicle.getVehicleClass(vid)
                k = ActorKind.CYCLIST if cls in CYCLIST_VCLASSES else ActorKind.VEHICLE
                self._static[vid] = (
                    libsumo.vehicle.getLength(vid),
                    libsumo.vehicle.getWidth(vid),
                    int(k),
                )
        # Persons added through the API never show in getDepartedPersonIDList: diff the list.
        for pid in libsumo.person.getIDList():
            if pid in self._static:
                continue
            libsumo.person.subscribe(pid, (tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED))
            self._static[pid] = (
                libsumo.person.getLength(pid),
                libsumo.person.getWidth(pid),
                int(ActorKind.PEDESTRIAN),
            )

    def _read_actors(self) -> Actors:
        pos, ang, spd = (libsumo.constants.VAR_POSITION, libsumo.constants.VAR_ANGLE,
                         libsumo.constants.VAR_SPEED)  # fmt: skip
        static = self._static
        ids: list[str] = []
        rows: list[tuple[float, float, float, float, float, float, int]] = []
        # libsumo keeps the last results of a closed simulation: read only this session's own.
        for results in (libsumo.vehicle.getAllSubscriptionResults(),
                        libsumo.person.getAllSubscriptionResults()):  # fmt: skip
            for actor_id, r in results.items():
                fixed = static.get(actor_id)
                if fixed is None or actor_id == EGO_ID:
                    continue
                ids.append(actor_id)
                x, y = r[pos]
                rows.append((x, y, r[ang], r[spd], *fixed))
        if not rows:
            return Actors.empty()
        a = np.array(rows)  # (N, 7): front x, y, compass deg, speed, length, width, kind
        heading = np.radians(90.0 - a[:, 2])
        length = a[:, 4]
        # SUMO's position is the front bumper; the harness's pose is the box centre.
        xy = a[:, :2] - 0.5 * length[:, None] * np.stack([np.cos(heading), np.sin(heading)], 1)
        parked = self.actors.parked
        return Actors(
            ids=np.array(ids, dtype=object), kind=a[:, 6].astype(np.int8), xy_m=xy,
            heading_rad=np.arctan2(np.sin(heading), np.cos(heading)), speed_mps=a[:, 3],
            length_m=length, width_m=a[:, 5],
            parked=np.array([i in parked for i in ids], dtype=bool) if parked
            else np.zeros(len(ids), dtype=bool),
        )  # fmt: skip

    def _read_lights(self) -> LightStates:
        return LightStates(
            {
                t: libsumo.trafficlight.getRedYellowGreenState(t)
                for t in libsumo.trafficlight.getIDList()
            }
        )

    def _read_sumo_ego(self) -> SumoEgoView:
        if not self._ego_exists():
            return SumoEgoView(False, np.full(2, np.nan), "", 0.0)
        fx, fy = libsumo.vehicle.getPosition(EGO_ID)
        if fx < _LOST:
            return SumoEgoView(False, np.full(2, np.nan), "", 0.0)
        h = heading_rad_from_compass_deg(libsumo.vehicle.getAngle(EGO_ID))
        half = 0.5 * self.config.ego.length_m
        centre = np.array([fx - half * math.cos(h), fy - half * math.sin(h)])
        return SumoEgoView(
            True, centre, libsumo.vehicle.getLaneID(EGO_ID), libsumo.vehicle.getSpeed(EGO_ID)
        )
