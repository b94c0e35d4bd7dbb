"""The episode log: what the runner records each tick; metrics are pure functions of it."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from cosim.world.state import EGO_LENGTH_M, EGO_WIDTH_M, Actors, EgoState, LightStates, SumoEgoView

if TYPE_CHECKING:
    from cosim.world.roadmap import RoadMap
    from cosim.world.route import EgoRoute


@dataclass(frozen=True)
class SumoHealth:
    """SUMO's own reports at one tick (kept apart from the harness's judgement).

    teleported_ids: vehicles SUMO teleported this step; emergency_braking_ids: vehicles that
    braked harder than their decel this step; sumo_collisions: (collider, victim) pairs SUMO
    reported this step (it repeats a pair while it lasts).
    """

    teleported_ids: tuple[str, ...] = ()
    emergency_braking_ids: tuple[str, ...] = ()
    sumo_collisions: tuple[tuple[str, str], ...] = ()


@dataclass(frozen=True)
class TickRecord:
    """The world at one tick, after SUMO's step: ego state (harness truth), actors, lights."""

    tick: int
    time_s: float
    ego: EgoState
    actors: Actors
    lights: LightStates
    sumo_ego: SumoEgoView
    health: SumoHealth = field(default_factory=SumoHealth)


@dataclass(frozen=True)
class EgoDimensions:
    length_m: float = EGO_LENGTH_M
    width_m: float = EGO_WIDTH_M


@dataclass
class EpisodeLog:
    """A whole episode, tick 0 first: `ticks[i].time_s == i * tick_s` from the ego's insertion."""

    scenario_name: str
    roadmap: RoadMap
    route: EgoRoute
    ego_dims: EgoDimensions
    tick_s: float
    ticks: list[TickRecord] = field(default_factory=list)
    stuck_after_s: float = 10.0
