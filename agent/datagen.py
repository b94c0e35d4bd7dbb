"""`cosim datagen`: expert driving logged for imitation.

Each episode picks a network, a random route (shortest path between two random edges, at least
MIN_ROUTE_M long), a random start position and speed, a seeded background demand and warm-up,
randomized situations on the route (agent.situations: parked cars, slow and stopping leaders,
crossing pedestrians), runs the expert, and writes one .npz chunk (cosim.world.episode_io) plus a
line in `index.jsonl`. The expert is the `idm` reference planner driven by the harness as in
closed loop (`--expert idm`, the default: it nudges past parked cars), or SUMO's own driver
(`--expert sumo`, the `expert` agent: it never leaves its lane, so its episodes get no parked
cars). `--lateral-law` names the tracker's law the idm expert is driven with (agent.lateral_law;
default: the tracker's). `--amber-share` turns the route's signals amber as the ego nears them
in a share of the episodes. Episodes are split into train/val by network (`--holdout-nets`) and
by seed (every VAL_EVERY-th seed). Re-running resumes: episodes already in the index are
skipped (with the same lateral law only). No torch here.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import random
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from agent.gentle_start import GentleStart
from agent.handover import Handover
from agent.lateral_law import DrivenWithLaw
from agent.reaction import ReactionDelay
from agent.situations import SUMO_EXPERT_ODDS, draw_situations
from cosim.paths import NETS_DIR
from cosim.scenario.tomlschema import ConfigError
from cosim.world.state import TICK_S

if TYPE_CHECKING:
    from cosim.scenario.config import TrafficConfig

DEFAULT_NETS = (
    "grid_signalized",
    "two_way_stop_straight",
    "two_way_stop_curved",
    "curves",
    "signalized_intersection",
    "straight_road",
)
MIN_ROUTE_M = 250.0
# Metrics that say the expert did wrong (recorded per episode; agent.dataset skips such episodes).
EXPERT_FAULTS = (
    "collisions_ego_fault",
    "off_road_s",
    "red_light_violations",
    "stop_sign_violations",
)
EXPERTS = {"idm": "idm", "sumo": "expert"}  # --expert value -> agent name
DEFAULT_HANDOVER_S = (5.0, 40.0)  # --learner's time at the wheel, drawn in this range
VAL_EVERY = 10
# An amber episode's signals turn amber when the ego's time to their line (at its speed) falls
# to a time drawn here: from a go the expert must take (it cannot stop comfortably) to a stop
# with room to spare. Without it the 640 episodes of expert_v2p hold 12 amber onsets while the
# ego drives within 40 m of the line (benchmarks/amber_onsets.py).
AMBER_TIME_TO_LINE_S = (1.0, 6.0)


@dataclass(frozen=True)
class EpisodeSpec:
    index: int
    net: str
    seed: int
    duration_s: float
    out_dir: Path
    split: str
    expert: str = "idm"  # an agent name: "idm", or "expert" (SUMO's own driver)
    max_reaction_s: float = 0.0  # drive-off delay drawn in [0, this] (agent.reaction)
    quiet_share: float = 0.0  # the chance that the episode has no background traffic
    # each drive-off's acceleration drawn in this range (agent.gentle_start); None: the planner's
    start_accel_mps2: tuple[float, float] | None = None
    amber_share: float = 0.0  # the chance that the route's signals turn amber as the ego nears
    learner: str | None = None  # weights of a learned driver that drives until the handover
    handover_s: tuple[float, float] = (0.0, 0.0)  # its time at the wheel, drawn in this range
    intervene_gap_m: float | None = None  # metres the plans may part before the expert takes over
    intervene_share: float = 0.0  # ... and the share of the expert's planned move they may part
    lateral_law: str | None = None  # the tracker's law for the whole episode; None: its default

    @property
    def episode_id(self) -> str:
        return f"{self.net}_{self.seed:06d}"


def _random_route(roadmap, rng: random.Random) -> list[str]:
    edges = sorted(
        e
        for e, lanes in roadmap.edge_lanes.items()
        if any(roadmap.lanes[lane].allows_vehicles for lane in lanes)
    )
    for _ in range(200):
        a, b = rng.choice(edges), rng.choice(edges)
        # A single long edge (a straight road) is a route of its own.
        path = [a] if a == b else roadmap.shortest_edge_path(a, b)
        length = sum(roadmap.lanes[roadmap.edge_lanes[e][-1]].length_m for e in path)
        if path and length >= MIN_ROUTE_M:
            return path
    raise RuntimeError(f"no route of {MIN_ROUTE_M} m found on {roadmap.path}")


def _background(
    demand: list[str], few_edges: bool, quiet: bool, spec: EpisodeSpec, rng: random.Random
) -> TrafficConfig:
    """The episode's background traffic: the net's demand files (70 % of episodes; all of a
    net of one road each way's traffic) and seeded random trips; none in a quiet episode (a
    signal or a stop sign at an empty junction, as on a quiet street at night)."""
    from cosim.scenario.config import RandomTrafficConfig, TrafficConfig

    route_files = tuple(demand) if few_edges or rng.random() < 0.7 else ()
    random_trips = None
    if not few_edges:
        random_trips = RandomTrafficConfig(
            period_s=rng.uniform(1.5, 6.0), seed=spec.seed, end_s=spec.duration_s + 120.0
        )
    if quiet:
        return TrafficConfig(route_files=(), random=None)
    return TrafficConfig(route_files=route_files, random=random_trips)


class EpisodeError(RuntimeError):
    """An episode's error as plain text, so that any error crosses back from its worker
    (libsumo's hold SWIG objects that cannot be pickled, and the message was lost)."""


def _run_in_worker(spec: EpisodeSpec) -> dict:
    try:
        return run_episode_spec(spec)
    except Exception as exc:  # noqa: BLE001 - the caller reports it as this episode's failure
        raise EpisodeError(f"{type(exc).__name__}: {exc}") from None


def run_episode_spec(spec: EpisodeSpec) -> dict:
    """Run one expert episode and save it; returns its index line."""
    from cosim.loop.closed_loop import ClosedLoop
    from cosim.metrics import evaluate
    from cosim.policy.agents import AgentSpec, make_policy
    from cosim.scenario.config import DilemmaConfig, EgoConfig, LightsConfig, ScenarioConfig
    from cosim.scenario.variations import Variation
    from cosim.world.episode_io import save_episode
    from cosim.world.roadmap import RoadMap
    from cosim.world.route import resolve_route

    rng = random.Random(spec.seed)
    net_path = NETS_DIR / f"{spec.net}.net.xml"
    roadmap = RoadMap.load(net_path)
    route = _random_route(roadmap, rng)
    first = roadmap.lanes[roadmap.edge_lanes[route[0]][-1]]
    demand = sorted(str(p) for p in (NETS_DIR / "src" / spec.net).glob("*.rou.xml"))
    depart_pos_m = rng.uniform(0.0, max(first.length_m * 0.5, 1.0))
    # A net of one road each way has no random trips: its demand file is all its traffic.
    few_edges = len(roadmap.edge_lanes) <= 2
    # Its own stream, so that datasets made without quiet episodes keep their draws.
    quiet = random.Random(f"{spec.seed}:quiet").random() < spec.quiet_share
    amber_rng = random.Random(f"{spec.seed}:amber")
    amber = amber_rng.random() < spec.amber_share
    amber_s = amber_rng.uniform(*AMBER_TIME_TO_LINE_S) if amber else None
    odds = SUMO_EXPERT_ODDS if spec.expert == EXPERTS["sumo"] else None
    actors = draw_situations(roadmap, resolve_route(roadmap, edges=route), depart_pos_m, rng, odds)
    scenario = ScenarioConfig(
        name=spec.episode_id,
        net=str(net_path),
        ego=EgoConfig(
            edges=tuple(route),
            depart_pos_m=depart_pos_m,
            depart_speed_mps=rng.uniform(0.0, 0.8 * first.speed_limit_mps),
        ),
        duration_s=spec.duration_s,
        warmup_s=rng.choice([0.0, 30.0, 60.0]),
        seed=spec.seed,
        agent=spec.expert,
        actor=actors,
        traffic=_background(demand, few_edges, quiet, spec, rng),
        lights=None if amber_s is None else LightsConfig(dilemma=DilemmaConfig(amber_s, "y")),
    )
    variation = Variation(spec.episode_id, scenario, {}, NETS_DIR)
    work = spec.out_dir / "work" / spec.episode_id
    policy = make_policy(AgentSpec(spec.expert))
    if spec.max_reaction_s > 0.0 and not policy.drives_itself:
        policy = ReactionDelay(policy, spec.max_reaction_s)
    if spec.start_accel_mps2 is not None and not policy.drives_itself:
        policy = GentleStart(policy, spec.start_accel_mps2)  # outside: it paces the start
    handover_tick = None
    if spec.learner is not None:
        handover_s = random.Random(f"{spec.seed}:handover").uniform(*spec.handover_s)
        handover_tick = int(round(handover_s / TICK_S))
        learner = make_policy(AgentSpec("chauffeurnet", spec.learner))
        policy = Handover(
            learner, policy, handover_tick, spec.intervene_gap_m, spec.intervene_share
        )
    if spec.lateral_law is not None:
        policy = DrivenWithLaw(policy, spec.lateral_law)  # outermost: the loop reads it there
    episode = ClosedLoop(variation, policy, work).run()
    intervened = None
    if isinstance(policy, Handover):
        handover_tick, intervened = policy.handover_tick, policy.intervened
    rel = Path("episodes") / f"{spec.episode_id}.npz"
    meta = {"seed": spec.seed, "split": spec.split, "agent": spec.expert}
    save_episode(episode.log, spec.out_dir / rel, meta)
    moving = sum(1 for t in episode.log.ticks if t.ego.speed_mps > 0.1)
    judged = evaluate(episode.log)  # the expert's own record: what examples it gives
    return {
        "episode": spec.episode_id,
        "file": str(rel),
        "net": spec.net,
        "seed": spec.seed,
        "split": spec.split,
        "ticks": len(episode.log.ticks),
        "moving_ticks": moving,
        "route_edges": route,
        "expert": spec.expert,
        "lateral_law": episode.lateral_law,  # the tracker's, None where SUMO moved the ego
        "max_reaction_s": spec.max_reaction_s,
        "start_accel_mps2": spec.start_accel_mps2,
        "quiet": quiet,
        "amber_time_to_line_s": amber_s,
        "learner": spec.learner,
        "handover_tick": handover_tick,  # ticks before it are the learner's, no examples
        "intervene_gap_m": spec.intervene_gap_m,
        "intervene_share": spec.intervene_share,
        "intervened": intervened,  # the plans parted before the drawn handover
        "actors": [a.kind for a in actors],
        "outcome": judged.outcome,
        "faults": {k: judged.metrics.get(k) for k in EXPERT_FAULTS},
    }


def plan(
    nets: list[str],
    episodes: int,
    base_seed: int,
    duration_s: float,
    out_dir: Path,
    holdout_nets: set[str],
    expert: str = "idm",
    max_reaction_s: float = 0.0,
    quiet_share: float = 0.0,
    start_accel_mps2: tuple[float, float] | None = None,
    amber_share: float = 0.0,
    learner: str | None = None,
    handover_s: tuple[float, float] = (0.0, 0.0),
    intervene_gap_m: float | None = None,
    intervene_share: float = 0.0,
    lateral_law: str | None = None,
) -> list[EpisodeSpec]:
    specs = []
    for i in range(episodes):
        net = nets[i % len(nets)]
        seed = base_seed + i
        split = "val" if net in holdout_nets or seed % VAL_EVERY == 0 else "train"
        specs.append(
            EpisodeSpec(
                i,
                net,
                seed,
                duration_s,
                out_dir,
                split,
                expert,
                max_reaction_s,
                quiet_share,
                start_accel_mps2,
                amber_share,
                learner,
                handover_s,
                intervene_gap_m,
                intervene_share,
                lateral_law,
            )
        )
    return specs


def _check_episode_outputs(out_dir: Path, todo: list[EpisodeSpec]) -> None:
    """Every file the episodes to run write, free before the first runs: one taken by the other
    kind (a folder named as an episode's file, a file where `episodes` or `work` goes) failed
    every episode at its end, after its SUMO run, and left half-written files."""
    from cosim.scenario.validate import check_outputs

    written: list[Path] = []
    for spec in todo:
        episode = out_dir / "episodes" / f"{spec.episode_id}.npz"  # as run_episode_spec saves it
        work = out_dir / "work" / spec.episode_id / "sumo.log"  # the episode's SUMO folder
        written += [episode, episode.with_suffix(".tmp.npz"), work]  # save_episode's temporary
    check_outputs(out_dir, "--out", written)


def read_index(out_dir: Path) -> list[dict]:
    path = out_dir / "index.jsonl"
    if not path.is_file():
        return []
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def _end_last_line(path: Path) -> None:
    """End an index's last line (a file edited by hand, or cut short by a full disk after its
    last whole line): the next line appended would run on into it, and both be lost."""
    if not path.is_file() or path.stat().st_size == 0:
        return
    with path.open("rb+") as f:
        f.seek(-1, os.SEEK_END)
        if f.read(1) != b"\n":
            f.write(b"\n")


def _checked_learner(args: argparse.Namespace) -> str | None:
    """The learner's weights as a path string, loaded once here so that a bad file is an error
    before any episode runs; None without --learner."""
    if args.intervene_share > 0.0 and args.intervene_m is None:
        raise ConfigError("--intervene-share: needs the gap it adds to (--intervene-m)")
    if args.learner is None:
        if args.intervene_m is not None:
            raise ConfigError("--intervene-m: needs a learner to take the wheel from (--learner)")
        return None
    if EXPERTS[args.expert] != EXPERTS["idm"]:
        raise ConfigError("--learner: the expert that takes over must be idm (--expert idm)")
    from agent.checkpoint import WeightsError, load_model

    try:
        load_model(args.learner)
    except (OSError, WeightsError) as exc:
        raise ConfigError(f"--learner {args.learner}: {exc}") from None
    return str(args.learner.resolve())


def check_planner_options(args: argparse.Namespace) -> None:
    """Options that shape what the idm planner or the learner does, refused where there is
    none: SUMO's driver drives itself (the delay and the drive-off rate were never applied,
    yet recorded on every index line as if they were), --handover-s without --learner."""
    if EXPERTS[args.expert] != EXPERTS["idm"]:
        for option, given in (
            ("--max-reaction-s", args.max_reaction_s > 0.0),
            ("--start-accel-mps2", args.start_accel_mps2 is not None),
        ):
            if given:
                raise ConfigError(
                    f"{option}: SUMO's driver moves the ego itself, the planner's option does "
                    "not apply (use --expert idm)"
                )
    if args.handover_s is not None and args.learner is None:
        raise ConfigError("--handover-s: needs a learner to hand over from (--learner)")


def _check_same_law(made: list[dict], law: str | None, out_dir: Path) -> None:
    """A folder resumed with another lateral law would mix two motions in one driver's data."""
    from controllers.tracker import DEFAULT_LATERAL_LAW

    wanted = law or DEFAULT_LATERAL_LAW
    other = {r["lateral_law"] for r in made if r.get("lateral_law")} - {wanted}
    if other:
        raise ConfigError(
            f"--lateral-law {wanted}: {out_dir} holds episodes driven with "
            f"{', '.join(sorted(other))}; resume it with that law or use another --out"
        )


def datagen_command(args: argparse.Namespace) -> int:
    from rich.progress import Progress

    out_dir: Path = args.out
    if args.nets is None:
        nets = list(DEFAULT_NETS)
    else:
        nets = [n.strip() for n in args.nets.split(",")]
        if not any(nets):  # an empty list is not "the default ones"
            raise ConfigError("--nets: expected a comma list of network names, got none")
        if not all(nets):
            raise ConfigError(f"--nets {args.nets}: an empty name in the list")
    holdout = {n.strip() for n in (args.holdout_nets or "").split(",") if n.strip()}
    for option, names in (("--nets", nets), ("--holdout-nets", sorted(holdout))):
        for n in names:
            if not (NETS_DIR / f"{n}.net.xml").is_file():
                shipped = (f.name.removesuffix(".net.xml") for f in NETS_DIR.glob("*.net.xml"))
                known = ", ".join(sorted(shipped))
                raise ConfigError(f"{option} {n}: unknown network (expected one of: {known})")
    if missing := sorted(holdout - set(nets)):  # held out of what? no episode would be made
        raise ConfigError(
            f"--holdout-nets {','.join(missing)}: not among the networks made (--nets "
            f"{','.join(nets)}): a held-out network is one of --nets whose episodes go to 'val'"
        )
    learner = _checked_learner(args)
    if args.lateral_law is not None and EXPERTS[args.expert] != EXPERTS["idm"]:
        raise ConfigError("--lateral-law: SUMO's driver moves the ego itself (use --expert idm)")
    if out_dir.exists() and not out_dir.is_dir():
        raise ConfigError(f"--out {out_dir}: is a file, expected a folder")
    out_dir.mkdir(parents=True, exist_ok=True)
    made = read_index(out_dir)
    _check_same_law(made, args.lateral_law, out_dir)
    done = {r["episode"] for r in made}
    todo = [
        s
        for s in plan(
            nets,
            args.episodes,
            args.seed,
            args.duration_s,
            out_dir,
            holdout,
            EXPERTS[args.expert],
            args.max_reaction_s,
            args.quiet_share,
            args.start_accel_mps2,
            args.amber_share,
            learner,
            args.handover_s or DEFAULT_HANDOVER_S,
            args.intervene_m,
            args.intervene_share,
            args.lateral_law,
        )
        if s.episode_id not in done
    ]
    _check_episode_outputs(out_dir, todo)
    failed = 0
    _end_last_line(out_dir / "index.jsonl")
    with Progress() as progress, (out_dir / "index.jsonl").open("a") as index:
        task = progress.add_task(f"{args.expert} expert episodes", total=len(todo))
        ctx = mp.get_context("spawn")
        with ProcessPoolExecutor(max_workers=args.workers, mp_context=ctx) as pool:
            futures = {pool.submit(_run_in_worker, s): s for s in todo}
            for future in as_completed(futures):
                spec = futures[future]
                try:
                    line = future.result()
                except Exception as exc:  # noqa: BLE001 - one bad episode must not stop the rest
                    failed += 1
                    progress.console.print(f"episode {spec.episode_id} failed: {exc}")
                else:
                    index.write(json.dumps(line) + "\n")
                    index.flush()
                progress.advance(task)
    total = read_index(out_dir)
    print(
        f"{len(total)} episodes in {out_dir} "
        f"({sum(r['ticks'] for r in total)} ticks); {failed} failed this run"
    )
    return 0 if failed == 0 else 1
