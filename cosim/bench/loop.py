"""`cosim bench loop|raster|model`: medians and spread of per-tick stage times.

Benchmarks, not tests: they print figures; with --json stdout is one JSON document and nothing
else (it pipes into jq).

`bench loop` drives the dense grid (benchmarks/dense_grid.toml) in closed loop: by default with
its own background flows, with `--actors N` with N cars put on the grid at the start instead
(cosim.bench.traffic), with `--agent` any agent (`chauffeurnet`: the shipped driver). It
reports each stage's time per tick, the harness's cost (every stage but the agent), the
real-time factor of the whole loop and the process's peak memory (this process is the worker:
libsumo runs in it).
"""

from __future__ import annotations

import resource
import statistics
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np

from cosim.loop.closed_loop import ClosedLoop
from cosim.loop.simulation import Episode
from cosim.metrics import evaluate
from cosim.paths import DENSE_GRID_SCENE
from cosim.policy.agents import AgentSpec, make_policy
from cosim.policy.api import Observation, Policy, ScenarioContext, Trajectory
from cosim.scenario.variations import Variation, load_scenarios
from cosim.world.state import TICK_S, EgoState, Snapshot

BENCH_LOOP_TICKS = 300  # a minute of simulated time: enough ticks for stable medians
ACTORS_WARMUP_S = 20.0  # with --actors: SUMO inserts the cars and gets them going first
WALK_SPEED_MPS = 14.0  # the grid's limit: background walks are long enough at this speed
HARNESS_STAGES = ("sumo_step", "snapshot", "controller", "metrics")  # all but the agent

TickHook = Callable[[int, Snapshot, EgoState], None]


def _stats_ms(samples_s: list[float]) -> dict[str, float]:
    ms = np.asarray(samples_s) * 1e3
    if len(ms) == 0:
        return {"median": 0.0, "p10": 0.0, "p90": 0.0}
    return {
        "median": round(float(np.median(ms)), 4),
        "p10": round(float(np.percentile(ms, 10)), 4),
        "p90": round(float(np.percentile(ms, 90)), 4),
    }


def _median_ms(samples_s: list[float]) -> float:
    return round(float(np.median(samples_s)) * 1e3, 4) if samples_s else 0.0


def scene_variation(
    scene_toml: Path = DENSE_GRID_SCENE,
    duration_s: float | None = None,
    actors: int | None = None,
    traffic_dir: Path | None = None,
) -> Variation:
    """The scene's first variation, run for duration_s; with `actors` its background traffic
    is that many cars on random walks (written into traffic_dir) instead of its own."""
    variation = load_scenarios(scene_toml)[0]
    scenario = variation.scenario
    if duration_s is not None:
        scenario = replace(scenario, duration_s=duration_s)
    if actors is not None:
        from cosim.bench.traffic import write_background
        from cosim.scenario.placement import route_for
        from cosim.world.roadmap import RoadMap

        if traffic_dir is None:
            raise ValueError("scene_variation: actors needs a traffic_dir")
        roadmap = RoadMap.load(variation.net_path)
        walk_m = 2.0 * WALK_SPEED_MPS * (ACTORS_WARMUP_S + scenario.duration_s)
        first_edge = route_for(variation, roadmap).edges[0]
        routes = write_background(
            roadmap, actors, traffic_dir, walk_m, scenario.seed, (first_edge,)
        )
        traffic = replace(scenario.traffic, route_files=(str(routes.resolve()),), random=None)
        scenario = replace(scenario, traffic=traffic, warmup_s=ACTORS_WARMUP_S)
    return replace(variation, scenario=scenario)


def run_scene(
    variation: Variation, policy: Policy, on_tick: TickHook | None = None
) -> tuple[Episode, float]:
    """One closed-loop run (outputs in a temporary folder); the episode and its wall time."""
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        episode = ClosedLoop(variation, policy, Path(tmp), on_tick=on_tick).run()
        return episode, time.perf_counter() - t0


class TimedPolicy:
    """A policy whose every act is timed in this thread's CPU time (which a busy machine's
    other processes do not add to, unlike wall time). A user's duck-typed policy may lack
    `name`, `drives_itself` and `reset`, as `cosim run` allows; what else the loop reads of it
    (`lateral_law`) is the policy's own."""

    def __init__(self, policy: Policy, label: str) -> None:
        self.policy = policy
        self.name = label  # the agent as the command line names it, in a failure's message
        self.drives_itself = bool(getattr(policy, "drives_itself", False))
        self.act_cpu_s: list[float] = []

    def __getattr__(self, name: str) -> object:
        if name == "policy":  # not set yet (a copy in the making): never recurse
            raise AttributeError(name)
        return getattr(self.policy, name)

    def reset(self, context: ScenarioContext) -> None:
        reset = getattr(self.policy, "reset", None)
        if reset is not None:
            reset(context)

    def act(self, observation: Observation) -> Trajectory | None:
        c0 = time.thread_time()
        out = self.policy.act(observation)
        self.act_cpu_s.append(time.thread_time() - c0)
        return out


class TickClock:
    """on_tick hook: this thread's CPU time from one tick to the next (the whole tick: agent,
    controller, SUMO step, snapshot), and the actors SUMO has at each tick."""

    def __init__(self) -> None:
        self.tick_cpu_s: list[float] = []
        self.actors: list[int] = []
        self.halting: list[float] = []  # fraction of the actors standing (< 0.1 m/s)
        self._last: float | None = None

    def __call__(self, _tick: int, snap: Snapshot, _ego: EgoState) -> None:
        now = time.thread_time()
        if self._last is not None:
            self.tick_cpu_s.append(now - self._last)
        self._last = now
        self.actors.append(len(snap.actors))
        speed = snap.actors.speed_mps
        self.halting.append(float(np.mean(speed < 0.1)) if len(speed) else 0.0)


def sumo_alone_step_cpu_s(variation: Variation, steps: int) -> list[float]:
    """SUMO stepping the variation's traffic with no ego and no loop around it: the CPU time
    of each step after the warm-up (the cost that is SUMO's own)."""
    from cosim.sumo.session import Session, SessionConfig

    with tempfile.TemporaryDirectory() as tmp:
        config = SessionConfig(
            net_path=variation.net_path,
            out_dir=Path(tmp),
            route_files=tuple(variation.resolve(f) for f in variation.scenario.traffic.route_files),
            seed=variation.scenario.seed,
        )
        out = []
        with Session(config) as session:
            for _ in range(int(round(variation.scenario.warmup_s / TICK_S))):
                session.step()
            for _ in range(steps):
                c0 = time.thread_time()
                session.step()
                out.append(time.thread_time() - c0)
    return out


def peak_memory_mb() -> float:
    """This process's peak resident memory (ru_maxrss: KiB on Linux, bytes on macOS)."""
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return round(rss / (2**20 if sys.platform == "darwin" else 2**10), 1)


def bench_loop(
    ticks: int = BENCH_LOOP_TICKS,
    actors: int | None = None,
    agent: str = "idm",
    policy: Policy | None = None,
) -> dict:
    """Closed loop on the dense grid: time per tick of each stage, the harness's cost, the
    real-time factor and the peak memory. `policy`: the agent's, when already made."""
    spec = AgentSpec.parse(agent)
    timed = TimedPolicy(policy or make_policy(spec), spec.label)
    clock = TickClock()
    with tempfile.TemporaryDirectory() as tmp:
        variation = scene_variation(DENSE_GRID_SCENE, ticks * TICK_S, actors, Path(tmp))
        episode, wall_s = run_scene(variation, timed, on_tick=clock)
        sumo_alone = sumo_alone_step_cpu_s(variation, ticks) if actors is not None else []
    n_ticks = len(episode.log.ticks)
    t0, c0 = time.perf_counter(), time.thread_time()
    evaluate(episode.log)
    metrics_s = (time.perf_counter() - t0) / max(n_ticks, 1)
    metrics_cpu_s = (time.thread_time() - c0) / max(n_ticks, 1)
    # Tick k's CPU (from its snapshot to the next) holds act k: the rest is the harness's.
    harness_cpu_s = [
        tick - act for tick, act in zip(clock.tick_cpu_s, timed.act_cpu_s, strict=False)
    ]
    st = episode.stage_times
    stages = {
        "sumo_step": _stats_ms(st.sumo_step),
        "snapshot": _stats_ms(st.snapshot),
        "agent": _stats_ms(st.agent),
        "controller": _stats_ms(st.controller),
        "metrics": {"median": round(metrics_s * 1e3, 4)},
    }
    harness = sum(stages[k]["median"] for k in HARNESS_STAGES)
    # The loop's own wall per tick (means: what a suite pays), and with the set-up (SUMO start,
    # warm-up, ego insertion) of this run's length.
    loop_s = sum(map(sum, (st.sumo_step, st.snapshot, st.agent, st.controller)))
    loop_s += metrics_s * n_ticks
    simulated_s = max(n_ticks - 1, 1) * TICK_S
    result = {
        "bench": "loop",
        "agent": spec.label,
        "ticks": n_ticks,
        "ended_by": episode.ended_by,
        "actors_requested": actors,
        "actors_median": int(statistics.median(clock.actors)) if clock.actors else 0,
        "actors_min": min(clock.actors, default=0),
        "actors_max": max(clock.actors, default=0),
        "halting_fraction_median": round(float(np.median(clock.halting)), 3),
        "stages_ms": stages,
        "median_ms": {k: v["median"] for k, v in stages.items()},
        "mean_ms": {
            k: round(float(np.mean(getattr(st, k))) * 1e3, 4) if getattr(st, k) else 0.0
            for k in ("sumo_step", "snapshot", "agent", "controller")
        },
        "harness_ms_excluding_agent": round(harness, 4),
        "realtime_factor_excluding_agent": round(200.0 / harness, 1) if harness else None,
        "realtime_factor": round(simulated_s / loop_s, 2) if loop_s else None,
        "realtime_factor_with_setup": round(simulated_s / (wall_s + metrics_s * n_ticks), 2),
        "setup_s": round(wall_s - (loop_s - metrics_s * n_ticks), 2),
        # CPU time of this thread per tick (robust to a busy machine): the whole tick, the
        # agent's act, and the rest (the harness: SUMO step, snapshot, controller); metrics
        # are computed after the loop and given on their own.
        "cpu_ms": {
            "tick": _median_ms(clock.tick_cpu_s),
            "agent": _median_ms(timed.act_cpu_s),
            "harness_excluding_agent": _median_ms(harness_cpu_s),
            "metrics": round(metrics_cpu_s * 1e3, 4),
        },
        "peak_memory_mb": peak_memory_mb(),
    }
    if sumo_alone:
        result["cpu_ms"]["sumo_alone_step"] = _median_ms(sumo_alone)
    if spec.name == "chauffeurnet":
        import torch  # already imported by the policy

        result["torch_threads"] = torch.get_num_threads()
    return result
