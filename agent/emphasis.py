"""Which logged ticks training draws more often: the kinds of tick that decide a drive.

`cosim train --emphasis ... --passing-emphasis` build a DrawEmphasis; ChauffeurDataset draws
each episode's usable ticks with the weights of tick_weights. Every factor reweighs ticks within
an episode (episodes are drawn uniformly), so raising one lowers the share of the others.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from cosim.world.episode import EpisodeLog
from cosim.world.state import ActorKind

STOPPED_MPS = 0.1
EMPHASIS_DV_MPS = 2.0  # over the N-step future
EMPHASIS_DHEADING_RAD = 0.25
# A tick "approaches a stop line" from this far before a signal's or stop sign's line on the
# route to this far past it: where the light or the sign decides what the future holds.
APPROACH_BEFORE_M = 40.0
APPROACH_AFTER_M = 5.0
# A vehicle this close ahead in the ego's path, or a future this far off the route centre,
# makes a tick an interaction (see interacting): following, braking for, or passing a car.
INTERACTION_AHEAD_M = 35.0
INTERACTION_HALF_WIDTH_M = 2.2
INTERACTION_LATERAL_M = 0.3
# A future this far off the route centre is a pass (see passing): the nudges of a parked
# car that narrows the lane by a metre or more.
PASS_LATERAL_M = 0.6
# A pass with its reason in view (see nudging): a vehicle standing (below STANDING_MPS) from
# NUDGE_BEHIND_M behind the ego (beside it, just passed) to NUDGE_AHEAD_M ahead, within
# NUDGE_HALF_WIDTH_M of the ego's axis (a car parked up to 1.8 m right of a lane centre, the
# ego moved over by as much).
STANDING_MPS = 0.5
NUDGE_AHEAD_M = 40.0
NUDGE_BEHIND_M = 15.0
NUDGE_HALF_WIDTH_M = 3.5
# An ego that stood and drives off within the horizon (see starting_on_go).
DRIVE_OFF_MPS = 2.0
FAST_MPS = 9.0  # above the 30 km/h limit most town streets have
STOP_LETTERS = frozenset("rRyYu")  # SUMO signal letters that hold traffic at the line
GIVE_WAY_LETTER = "g"  # a signal's minor green: go, giving way to traffic with priority
GIVE_WAY_AFTER_M = 25.0  # past the line: through the junction to its far side


def route_front_s(log: EpisodeLog, ticks: np.ndarray) -> np.ndarray:
    """(len(ticks),) arc length along the route of the ego's front at each tick."""
    half_length = 0.5 * log.ego_dims.length_m
    out = np.empty(len(ticks))
    s_hint = None
    for i, tick in enumerate(ticks):
        s, _, _ = log.route.project(np.asarray(log.ticks[tick].ego.xy_m), s_hint=s_hint)
        s_hint = s
        out[i] = s + half_length
    return out


def _near_line(lines_s: np.ndarray, front_s: float) -> np.ndarray:
    ahead = lines_s - front_s
    return (ahead < APPROACH_BEFORE_M) & (ahead > -APPROACH_AFTER_M)


def approaching_stop_line(log: EpisodeLog, ticks: np.ndarray) -> np.ndarray:
    """(len(ticks),) bool: the ego is within APPROACH_BEFORE_M before, or APPROACH_AFTER_M past,
    the stop line of a signalized or stop-sign link on its route (measured from its front)."""
    lines_s = np.array(
        [s for s, link in log.route.links if link.tls_id or link.is_stop_sign], dtype=float
    )
    if not len(lines_s):
        return np.zeros(len(ticks), dtype=bool)
    return np.array([bool(np.any(_near_line(lines_s, f))) for f in route_front_s(log, ticks)])


def starting_on_go(log: EpisodeLog, ticks: np.ndarray, n_future: int) -> np.ndarray:
    """(len(ticks),) bool: the ego drives off. It stood (below STOPPED_MPS) at some tick of the
    last n_future, is still slower than DRIVE_OFF_MPS, is at least that fast at the end of its
    future, and no signal near on its route shows red or amber now.

    These are the seconds after a green or a stop sign's wait where the expert drives off and
    keeps going; a creep up to a junction's inner waiting point, which stops again, is not
    counted (the driver would learn to stop again after it started). The "now" matters: a
    standing ego whose start comes while its light still shows red (the green comes within
    the horizon) teaches to creep at a red, so it is not counted either."""
    speed = np.array([t.ego.speed_mps for t in log.ticks])
    end = np.minimum(ticks + n_future, len(speed) - 1)
    stood = np.array([speed[max(t - n_future, 0) : t + 1].min() < STOPPED_MPS for t in ticks])
    out = stood & (speed[ticks] < DRIVE_OFF_MPS) & (speed[end] >= DRIVE_OFF_MPS)
    signals = [(s, link) for s, link in log.route.links if link.tls_id]
    if not signals or not out.any():
        return out
    lines_s = np.array([s for s, _ in signals], dtype=float)
    candidates = np.flatnonzero(out)
    for i, front_s in zip(candidates, route_front_s(log, ticks[candidates]), strict=True):
        lights = log.ticks[ticks[i]].lights
        near = _near_line(lines_s, front_s)
        if any(
            lights.letter(link.tls_id, link.link_index) in STOP_LETTERS
            for (_, link), n in zip(signals, near, strict=True)
            if n
        ):
            out[i] = False
    return out


def at_minor_green(log: EpisodeLog, ticks: np.ndarray) -> np.ndarray:
    """(len(ticks),) bool: a signalized link of the route whose line the ego's front is within
    APPROACH_BEFORE_M before or GIVE_WAY_AFTER_M past shows a minor green now. There the
    expert may wait inside the junction for oncoming cars or people crossing, under the same
    green that elsewhere means drive on."""
    signals = [(s, link) for s, link in log.route.links if link.tls_id]
    if not signals:
        return np.zeros(len(ticks), dtype=bool)
    out = np.zeros(len(ticks), dtype=bool)
    for i, front_s in enumerate(route_front_s(log, ticks)):
        lights = log.ticks[ticks[i]].lights
        out[i] = any(
            -GIVE_WAY_AFTER_M < line_s - front_s < APPROACH_BEFORE_M
            and lights.letter(link.tls_id, link.link_index) == GIVE_WAY_LETTER
            for line_s, link in signals
        )
    return out


def route_lateral_m(log: EpisodeLog) -> np.ndarray:
    """(T,) the ego's signed offset from the route centreline at every logged tick (left +)."""
    lateral = np.zeros(len(log.ticks))
    s_hint = None
    for i, rec in enumerate(log.ticks):
        s, lateral[i], _ = log.route.project(np.asarray(rec.ego.xy_m), s_hint=s_hint)
        s_hint = s
    return lateral


def future_off_centre_m(log: EpisodeLog, ticks: np.ndarray, n_future: int) -> np.ndarray:
    """(len(ticks),) the largest |offset| from the route centre from each tick to its horizon."""
    lateral = np.abs(route_lateral_m(log))
    end = np.minimum(ticks + n_future, len(lateral) - 1)
    return np.array([lateral[a : b + 1].max() for a, b in zip(ticks, end, strict=True)])


def passing(off_centre_m: np.ndarray) -> np.ndarray:
    """Bool per tick of future_off_centre_m: the future leaves the route centre by more than
    PASS_LATERAL_M, the expert moves over around a parked or stopped car (or comes back)."""
    return off_centre_m > PASS_LATERAL_M


def standing_vehicle_near(log: EpisodeLog, ticks: np.ndarray) -> np.ndarray:
    """(len(ticks),) bool: a vehicle stands (below STANDING_MPS) in the zone of nudging: from
    NUDGE_BEHIND_M behind to NUDGE_AHEAD_M ahead of the ego, within NUDGE_HALF_WIDTH_M of its
    axis. Read from the boxes the driver sees (position, speed), not from a scenario's list."""
    out = np.zeros(len(ticks), dtype=bool)
    for j, tick in enumerate(ticks):
        rec = log.ticks[tick]
        actors = rec.actors
        if not len(actors):
            continue
        standing = (actors.kind != ActorKind.PEDESTRIAN) & (actors.speed_mps < STANDING_MPS)
        rel = actors.xy_m[standing] - np.asarray(rec.ego.xy_m)
        c, s = np.cos(rec.ego.heading_rad), np.sin(rec.ego.heading_rad)
        ahead, side = rel @ np.array([c, s]), rel @ np.array([-s, c])
        zone = (ahead > -NUDGE_BEHIND_M) & (ahead < NUDGE_AHEAD_M)
        out[j] = bool(np.any(zone & (np.abs(side) < NUDGE_HALF_WIDTH_M)))
    return out


def nudging(log: EpisodeLog, ticks: np.ndarray, off_centre_m: np.ndarray) -> np.ndarray:
    """(len(ticks),) bool: a pass (passing) with a standing vehicle near (standing_vehicle_near).

    Measured on the train split of data/expert_v2r, 57 % of the passing ticks have no standing
    vehicle near: the expert's own line through junction turns and lane changes. Drawn more
    often, those teach moving over with nothing to move around (a driver that leaves the
    centre of an empty lane); these keep the move and its reason in the same examples."""
    out = passing(off_centre_m)
    candidates = np.flatnonzero(out)
    out[candidates] = standing_vehicle_near(log, ticks[candidates])
    return out


def interacting(log: EpisodeLog, ticks: np.ndarray, off_centre_m: np.ndarray) -> np.ndarray:
    """(len(ticks),) bool: a vehicle is within INTERACTION_AHEAD_M ahead of the ego and within
    INTERACTION_HALF_WIDTH_M of its axis (a leader, a slow or parked car), or the ego's future
    leaves the route centre by more than INTERACTION_LATERAL_M (off_centre_m of
    future_off_centre_m; passing one)."""
    out = off_centre_m > INTERACTION_LATERAL_M
    for j in np.flatnonzero(~out):
        rec = log.ticks[ticks[j]]
        actors = rec.actors
        if not len(actors):
            continue
        vehicles = actors.kind != ActorKind.PEDESTRIAN
        rel = actors.xy_m[vehicles] - np.asarray(rec.ego.xy_m)
        c, s = np.cos(rec.ego.heading_rad), np.sin(rec.ego.heading_rad)
        ahead, side = rel @ np.array([c, s]), rel @ np.array([-s, c])
        in_path = np.abs(side) < INTERACTION_HALF_WIDTH_M
        near = (ahead > 0) & (ahead < INTERACTION_AHEAD_M) & in_path
        out[j] = bool(np.any(near))
    return out


@dataclass(frozen=True)
class DrawEmphasis:
    """How much more often tick_weights draws each kind of tick (all 1: uniformly).

    change: the future changes speed by more than EMPHASIS_DV_MPS (braking for a light or a
    stop sign, starting again) or heading by more than EMPHASIS_DHEADING_RAD (curves, turns);
    junction: the ego approaches a signal's or stop sign's line (approaching_stop_line);
    start: the ego drives off after a stand (starting_on_go); interaction: a vehicle close
    ahead or a future off the route centre (interacting); fast: the future averages FAST_MPS
    or more (roads of 40-50 km/h, fewer than the town streets of 30: without it the driver
    settles near the common speed); passing: the future leaves the route centre by more than
    PASS_LATERAL_M (passing); nudging: such a future with a standing vehicle near (nudging);
    minor_green: the ego at or in a junction whose link of its route shows a minor green
    (at_minor_green; below 1 draws those ticks less often).
    """

    change: float = 1.0
    junction: float = 1.0
    start: float = 1.0
    interaction: float = 1.0
    fast: float = 1.0
    passing: float = 1.0
    nudging: float = 1.0
    minor_green: float = 1.0

    def is_uniform(self) -> bool:
        return all(getattr(self, kind) == 1.0 for kind in KINDS)


KINDS = tuple(f.name for f in fields(DrawEmphasis))  # the kinds of tick, as tick_kinds names them


def tick_kinds(
    log: EpisodeLog,
    ticks: np.ndarray,
    n_future: int,
    kinds: tuple[str, ...] = KINDS,
    off_centre_m: np.ndarray | None = None,
) -> dict[str, np.ndarray]:
    """Each asked kind's (len(ticks),) bool mask (DrawEmphasis tells what each kind is).
    off_centre_m: future_off_centre_m of these ticks, when the caller has it already."""
    speed = np.array([t.ego.speed_mps for t in log.ticks])
    end = np.minimum(ticks + n_future, len(speed) - 1)
    if off_centre_m is None and {"interaction", "passing", "nudging"} & set(kinds):
        off_centre_m = future_off_centre_m(log, ticks, n_future)
    out: dict[str, np.ndarray] = {}
    for kind in kinds:
        if kind == "change":
            heading = np.unwrap(np.array([t.ego.heading_rad for t in log.ticks]))
            dv = np.array([np.ptp(speed[a : b + 1]) for a, b in zip(ticks, end, strict=True)])
            turning = np.abs(heading[end] - heading[ticks]) > EMPHASIS_DHEADING_RAD
            out[kind] = (dv > EMPHASIS_DV_MPS) | turning
        elif kind == "junction":
            out[kind] = approaching_stop_line(log, ticks)
        elif kind == "start":
            out[kind] = starting_on_go(log, ticks, n_future)
        elif kind == "interaction":
            out[kind] = interacting(log, ticks, off_centre_m)
        elif kind == "fast":
            mean_mps = [speed[a + 1 : b + 1].mean() for a, b in zip(ticks, end, strict=True)]
            out[kind] = np.array(mean_mps) >= FAST_MPS
        elif kind == "passing":
            out[kind] = passing(off_centre_m)
        elif kind == "nudging":
            out[kind] = nudging(log, ticks, off_centre_m)
        elif kind == "minor_green":
            out[kind] = at_minor_green(log, ticks)
        else:
            raise ValueError(f"unknown kind of tick {kind!r} (known: {', '.join(KINDS)})")
    return out


def tick_weights(
    log: EpisodeLog, ticks: np.ndarray, n_future: int, emphasis: DrawEmphasis
) -> np.ndarray:
    """Sampling weight per usable tick: the product of the emphasis factors of every kind the
    tick is (DrawEmphasis), 1 for a tick of none. Most driving is cruising straight at the
    limit; without this the few seconds that decide a stop, the fewer that decide going on
    after it, and the fewer still of moving over around a parked car are rare draws."""
    active = tuple(kind for kind in KINDS if getattr(emphasis, kind) != 1.0)
    weights = np.ones(len(ticks))
    for kind, mask in tick_kinds(log, ticks, n_future, active).items():
        weights *= np.where(mask, getattr(emphasis, kind), 1.0)
    return weights
