"""Throughput of `cosim run`: variations per minute at 1 and 2 local workers, and on Ray.

    .venv/bin/python benchmarks/throughput.py [--variations 48] [--agent idm] [--no-ray] [--json]

The suite is `--variations` seeds of a 4x4 signalized grid with background traffic (60 s of
warm-up, 20 s driven by the agent: about 0.6 s of work each with idm; `--agent chauffeurnet`
drives it with the shipped learned driver). Two rates per backend: end to end (starting the
workers included) and steady (after every worker finished its first job: the rate a long suite
approaches), and each worker's real-time factor (the 20 s driven over its mean job time, set-up
included). Results of all backends are checked to be identical. Each worker gets
cpu_count // workers math threads, as `cosim run` gives them (cosim.suite.local_pool); so do the two
processes of the machine ceiling. `--threads N` gives every worker N instead: a learned agent's
outputs depend on its thread count, so only then are its results identical across backends.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import json
import os
import statistics
import sys
import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cosim.paths import NETS_DIR
from cosim.results.results_file import results_document, strip_timing
from cosim.scenario.variations import load_scenarios
from cosim.suite.execute import Job
from cosim.suite.local_pool import LocalPool
from cosim.suite.run import Runner, plan_jobs

SUITE = """
[[scenario]]
name = "grid"
net = "{nets}/grid_signalized.net.xml"
agent = "{agent}"
warmup_s = 60.0
duration_s = {duration_s}
ego = {{ from_edge = "W1_J01", to_edge = "J31_E1", depart_pos_m = 20.0, depart_speed_mps = 8.0 }}
traffic = {{ route_files = ["{nets}/src/grid_signalized/grid_signalized.rou.xml"] }}
vary = {{ seed = {seeds} }}
"""
DURATION_S = 20.0
THREAD_VARS = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")


@dataclass(frozen=True)
class Timing:
    backend: str
    slots: int  # parallel workers / Ray CPUs
    wall_s: float
    record_times_s: tuple[float, ...]  # since the start, in arrival order
    job_mean_s: float  # mean wall_time_s inside the workers
    document: dict[str, Any]

    @property
    def per_minute(self) -> float:
        return 60.0 * len(self.record_times_s) / self.wall_s

    @property
    def steady_per_minute(self) -> float:
        """Records after each worker's first one, over the time they took."""
        t = self.record_times_s
        k = min(self.slots, len(t) - 1)
        return 60.0 * (len(t) - k) / (t[-1] - t[k - 1])


def run_timed(backend: str, slots: int, runner: Runner, jobs: list[Job]) -> Timing:
    records: list[dict[str, Any]] = []
    arrivals: list[float] = []
    t0 = time.perf_counter()

    def on_record(record: dict[str, Any]) -> None:
        arrivals.append(time.perf_counter() - t0)
        records.append(record)

    runner(jobs, on_record)
    wall_s = time.perf_counter() - t0
    job_mean_s = statistics.fmean(r["wall_time_s"] for r in records)
    doc = strip_timing(results_document(records, {}))
    return Timing(backend, slots, wall_s, tuple(arrivals), job_mean_s, doc)


def _time_jobs(jobs: list[Job], out: Any) -> None:
    """In a spawned process: warm up as a worker does, then time each job's run_job."""
    from cosim.suite.execute import run_job
    from cosim.suite.local_pool import warm_up

    warm_up()
    times = []
    for job in jobs:
        t0 = time.perf_counter()
        run_job(job)
        times.append(time.perf_counter() - t0)
    out.put(times)


@contextlib.contextmanager
def threads_per_process(n_procs: int) -> Iterator[None]:
    """Spawned children get cpu_count // n_procs math threads (what LocalPool gives its
    workers), unless the caller set them."""
    threads = str(max(1, (os.cpu_count() or 1) // n_procs))
    saved = {k: os.environ.get(k) for k in THREAD_VARS}
    for k in THREAD_VARS:
        if saved[k] is None:
            os.environ[k] = threads
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)


def machine_ceiling(suite: Path, out: Path, jobs_each: int) -> dict[str, float]:
    """What two independent processes get out of this machine's cores on the same work, no
    pool involved: mean job time alone against two at once (the best a 2-worker pool can do)."""
    import multiprocessing as mp

    ctx = mp.get_context("spawn")

    def run(n_procs: int) -> float:
        queue = ctx.Queue()
        procs = []
        for k in range(n_procs):
            jobs = _jobs(suite, out / f"ceiling{n_procs}_{k}")[:jobs_each]
            procs.append(ctx.Process(target=_time_jobs, args=(jobs, queue)))
        for p in procs:
            p.start()
        times = [t for _ in procs for t in queue.get()]
        for p in procs:
            p.join()
        return statistics.fmean(times)

    with threads_per_process(1):
        alone_s = run(1)
    with threads_per_process(2):
        together_s = run(2)
    return {
        "job_alone_s": round(alone_s, 3),
        "job_two_at_once_s": round(together_s, 3),
        "ceiling_speedup_2": round(2.0 * alone_s / together_s, 2),
    }


def _jobs(suite: Path, out: Path) -> list[Job]:
    return plan_jobs(load_scenarios(suite), None, out.resolve(), None)


def run_ray(suite: Path, out: Path, slots: int) -> tuple[Timing, float]:
    import ray

    from cosim.suite.ray_pool import RayRunner

    t0 = time.perf_counter()
    ray.init(num_cpus=slots, include_dashboard=False, log_to_driver=False)
    init_s = time.perf_counter() - t0
    try:
        return run_timed("ray", slots, RayRunner(None, slots), _jobs(suite, out)), init_s
    finally:
        ray.shutdown()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variations", type=int, default=48)
    parser.add_argument(
        "--agent", default="idm", help="the agent of the suite (chauffeurnet: the shipped driver)"
    )
    parser.add_argument(
        "--threads",
        type=int,
        default=None,
        help="math threads of every worker (default: cpu_count // workers, as `cosim run`)",
    )
    parser.add_argument("--no-ray", action="store_true", help="local workers only")
    parser.add_argument(
        "--json", action="store_true", help="stdout: one JSON document (the table goes to stderr)"
    )
    args = parser.parse_args()
    if args.threads is not None:
        if args.threads < 1:
            parser.error(f"--threads: expected an integer >= 1, got {args.threads}")
        for name in THREAD_VARS:  # the workers and the ceiling's processes inherit these
            os.environ[name] = str(args.threads)
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="cosim_throughput_") as tmp:
        root = Path(tmp)
        suite = root / "suite.toml"
        seeds = list(range(1, args.variations + 1))
        suite.write_text(
            SUITE.format(
                nets=NETS_DIR.as_posix(), seeds=seeds, agent=args.agent, duration_s=DURATION_S
            )
        )
        timings = [
            run_timed(f"local x{n}", n, LocalPool(n), _jobs(suite, root / f"w{n}")) for n in (1, 2)
        ]
        ceiling = machine_ceiling(suite, root / "ceiling", max(2, args.variations // 2))
        ray_init_s = None
        if not args.no_ray:
            ray_timing, ray_init_s = run_ray(suite, root / "ray", 2)
            timings.append(ray_timing)
    one, two = timings[0], timings[1]
    identical = all(t.document == one.document for t in timings)
    # With --json stdout is the JSON document alone; the human-readable lines go to stderr.
    say = functools.partial(print, file=sys.stderr if args.json else sys.stdout)
    load = f"{load_before:.1f} -> {os.getloadavg()[0]:.1f}"
    say(
        f"{args.variations} variations ({args.agent}), {os.cpu_count()} CPUs, "
        f"1-min load average {load}"
    )
    say(
        f"{'backend':<10} {'wall s':>8} {'var/min':>8} {'steady var/min':>15} {'job s':>7}"
        f" {'x real time':>12}"
    )
    for t in timings:
        say(
            f"{t.backend:<10} {t.wall_s:8.1f} {t.per_minute:8.1f} {t.steady_per_minute:15.1f}"
            f" {t.job_mean_s:7.2f} {DURATION_S / t.job_mean_s:12.1f}"
        )
    summary: dict[str, Any] = {
        "variations": args.variations,
        "agent": args.agent,
        "threads_per_worker": args.threads or "cpu_count // workers",
        # Per worker: the 20 s driven over the mean job time inside a worker (set-up included).
        "realtime_factor_per_worker": {
            t.backend: round(DURATION_S / t.job_mean_s, 1) for t in timings
        },
        "cpus": os.cpu_count(),
        "load_average": [round(load_before, 2), round(os.getloadavg()[0], 2)],
        "per_minute": {t.backend: round(t.per_minute, 1) for t in timings},
        "steady_per_minute": {t.backend: round(t.steady_per_minute, 1) for t in timings},
        "speedup_2_workers": round(one.wall_s / two.wall_s, 2),
        "steady_speedup_2_workers": round(two.steady_per_minute / one.steady_per_minute, 2),
        "identical_results": identical,
        **ceiling,
    }
    say(
        f"speed-up at 2 workers: {summary['speedup_2_workers']:.2f}x end to end, "
        f"{summary['steady_speedup_2_workers']:.2f}x steady"
    )
    say(
        f"machine ceiling (two independent processes, no pool): job {ceiling['job_alone_s']:.2f} s "
        f"alone, {ceiling['job_two_at_once_s']:.2f} s two at once: "
        f"{ceiling['ceiling_speedup_2']:.2f}x"
    )
    if ray_init_s is not None:
        ray_t = timings[2]
        overhead_s = (ray_t.wall_s - two.wall_s) / args.variations
        steady_overhead_s = 60.0 / ray_t.steady_per_minute - 60.0 / two.steady_per_minute
        summary |= {
            "ray_init_s": round(ray_init_s, 2),
            "ray_overhead_per_variation_s": round(overhead_s, 3),
            "ray_steady_overhead_per_variation_s": round(steady_overhead_s, 3),
        }
        say(
            f"ray: init {ray_init_s:.1f} s (not in its wall); overhead vs 2 local workers "
            f"{overhead_s:+.3f} s/variation end to end, {steady_overhead_s:+.3f} s steady"
        )
    say(f"identical results across backends: {'yes' if identical else 'NO'}")
    if not identical and args.threads is None and args.agent != "idm":
        say(
            "  (a learned agent's outputs depend on its math threads, which differ with the "
            "worker count here: compare with --threads 1)"
        )
    if args.json:
        print(json.dumps(summary))
    return 0 if identical else 1


if __name__ == "__main__":
    sys.exit(main())
