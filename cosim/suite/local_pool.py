"""Local scale-out: a pool of long-lived spawned worker processes, one libsumo each.

libsumo holds one simulation per process and is not thread safe, so each worker is a separate
process started with the "spawn" method (no forked libsumo state). Workers live for the whole
suite: imports and the per-process road-map cache are paid once per worker, not per job. A worker
that dies (e.g. SIGSEGV inside SUMO), hangs past its job's wall limit (it is killed) or raises
turns that job into an `error` record with the cause and SUMO's log tail; a fresh worker replaces
it and the suite goes on. Records go to `on_record` in the parent as each job finishes. Each
worker gets cpu_count // workers math threads (OMP_NUM_THREADS etc., unless already set).

Fault injection (tests only): COSIM_FAULT_INJECT="variation=segv|hang|raise[,variation=...]" makes
the worker for that exact variation name crash after its run. Nothing else reads the variable.
"""

from __future__ import annotations

import contextlib
import math
import multiprocessing as mp
import os
import signal
import sys
import time
from collections import deque
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from multiprocessing.process import BaseProcess
from typing import Any

from cosim.results.record import RunRecord
from cosim.scenario.tomlschema import ConfigError
from cosim.suite.execute import Job, error_record

FAULT_ENV = "COSIM_FAULT_INJECT"
FAULTS = ("segv", "hang", "raise")
MIN_TIMEOUT_S = 120.0
_MAX_STARTUP_DEATHS = 3  # consecutive workers dying before they are ready: a broken environment
_STOP_GRACE_S = 3.0
_STARTUP_LIMIT_S = 300.0
_THREAD_VARS = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")

OnRecord = Callable[[RunRecord], None]
TimeoutFor = Callable[[Job], float]


class WorkerStartupError(RuntimeError):
    """Worker processes die before they can take a job (the environment is broken)."""


def default_timeout_s(job: Job) -> float:
    """Wall limit of one job: generous against slow machines, finite against hangs."""
    s = job.variation.scenario
    return max(MIN_TIMEOUT_S, 4.0 * (s.warmup_s + s.duration_s))


def timeout_rule(override_s: float | None) -> TimeoutFor:
    return (lambda job: override_s) if override_s else default_timeout_s


def parse_faults(text: str | None) -> dict[str, str]:
    """'a=segv,b=hang' -> {'a': 'segv', 'b': 'hang'}; anything malformed is an error."""
    faults: dict[str, str] = {}
    for part in filter(None, (p.strip() for p in (text or "").split(","))):
        name, sep, kind = part.rpartition("=")
        if not sep or not name or kind not in FAULTS:
            raise ConfigError(f"{FAULT_ENV}: expected 'variation=segv|hang|raise', got {part!r}")
        faults[name] = kind
    return faults


def faults_from_env() -> dict[str, str]:
    return parse_faults(os.environ.get(FAULT_ENV))


def _inject(fault: str) -> None:
    if fault == "segv":
        os.kill(os.getpid(), signal.SIGSEGV)
    elif fault == "hang":
        time.sleep(3600.0)
    elif fault == "raise":
        raise RuntimeError("injected fault")


def work(job: Job, fault: str | None = None) -> RunRecord:
    """Run one job inside a worker; an exception becomes that job's error record."""
    from cosim.suite.execute import run_job

    t0 = time.perf_counter()
    try:
        record = run_job(job)
        if fault:  # after the run, so that SUMO's log exists for the error record
            _inject(fault)
        return record
    except Exception as exc:  # noqa: BLE001 - a raising worker fails only its own job
        cause = f"worker raised {type(exc).__name__}: {exc}"
        return error_record(job, cause, time.perf_counter() - t0)


def death_cause(exitcode: int | None) -> str:
    if exitcode is not None and exitcode < 0:
        try:
            return f"worker killed by signal {signal.Signals(-exitcode).name}"
        except ValueError:
            return f"worker killed by signal {-exitcode}"
    return f"worker exited with code {exitcode}"


def _die_with_parent(parent_pid: int) -> None:
    """Linux: the kernel kills this worker when the parent dies, even by SIGKILL (no orphans)."""
    if not sys.platform.startswith("linux"):
        return
    import ctypes

    pr_set_pdeathsig = 1
    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(pr_set_pdeathsig, signal.SIGKILL)
    if os.getppid() != parent_pid:  # the parent died before prctl took effect
        os._exit(1)


def warm_up() -> None:
    """Pay the imports and per-process caches (the LQR gain designs: seconds) before any job,
    so that a job's wall limit measures the job."""
    import cosim.suite.execute  # noqa: F401
    from controllers.tracker import LATERAL_LAWS, TrajectoryTracker
    from controllers.vehicle import VehicleParams
    from cosim.world.state import TICK_S

    with contextlib.suppress(Exception):  # a real problem shows in the job's own record
        for law in LATERAL_LAWS:
            TrajectoryTracker.for_law(VehicleParams(), TICK_S, law)


def _worker_main(conn: Connection, parent_pid: int, threads: int) -> None:
    # Its own session: terminal signals (Ctrl-C, Ctrl-Z, hang-up) reach only the parent, which
    # stops the workers; and with autogroup scheduling each worker gets a CPU share of its own,
    # as a separate program (or a Ray worker) would, instead of all of them sharing one.
    with contextlib.suppress(OSError):
        os.setsid()
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _die_with_parent(parent_pid)
    for name in _THREAD_VARS:  # N workers x N math threads would oversubscribe the CPUs
        os.environ.setdefault(name, str(threads))
    warm_up()
    conn.send(("ready", os.getpid()))
    while True:
        try:
            message = conn.recv()
        except (EOFError, OSError):
            return
        if message is None:
            return
        job, fault = message
        conn.send(("record", work(job, fault)))


@dataclass
class _Worker:
    process: BaseProcess
    conn: Connection
    ready: bool = False
    job: Job | None = None
    started_s: float = 0.0
    deadline_s: float = math.inf


@contextlib.contextmanager
def _sigterm_as_exit() -> Iterator[None]:
    """SIGTERM unwinds like Ctrl-C does, so the workers are stopped on the way out."""
    try:
        previous = signal.signal(signal.SIGTERM, lambda *_: sys.exit(128 + signal.SIGTERM))
    except ValueError:  # not the main thread: leave signals alone
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


class LocalPool:
    """Runs jobs on `workers` spawned processes; usable as a suite `Runner`."""

    def __init__(
        self,
        workers: int,
        timeout_for: TimeoutFor = default_timeout_s,
        faults: dict[str, str] | None = None,
    ) -> None:
        if workers < 1:
            raise ValueError("workers must be >= 1")
        self.workers = workers
        self.timeout_for = timeout_for
        self.faults = faults_from_env() if faults is None else faults
        self._ctx = mp.get_context("spawn")
        self._live: list[_Worker] = []
        self._startup_deaths = 0

    def __call__(self, jobs: list[Job], on_record: OnRecord) -> None:
        pending = deque(jobs)
        with _sigterm_as_exit():
            try:
                self._top_up(len(pending))
                self._dispatch(pending)
                while pending or any(w.job is not None for w in self._live):
                    finished = self._wait_and_collect()
                    # The next jobs go out before the records are handled (written to disk,
                    # shown), so that no worker idles while the parent does its bookkeeping.
                    self._top_up(len(pending))
                    self._dispatch(pending)
                    for record in finished:
                        on_record(record)
            finally:
                self._stop_all()

    def _top_up(self, n_pending: int) -> None:
        busy = sum(1 for w in self._live if w.job is not None)
        want = min(self.workers, busy + n_pending)
        threads = max(1, (os.cpu_count() or 1) // self.workers)
        while len(self._live) < want:
            parent_conn, child_conn = self._ctx.Pipe(duplex=True)
            process = self._ctx.Process(
                target=_worker_main, args=(child_conn, os.getpid(), threads), daemon=True
            )
            process.start()
            child_conn.close()
            now_s = time.monotonic()
            self._live.append(
                _Worker(process, parent_conn, started_s=now_s, deadline_s=now_s + _STARTUP_LIMIT_S)
            )

    def _dispatch(self, pending: deque[Job]) -> None:
        for w in self._live:
            if w.ready and w.job is None and pending:
                job = pending[0]
                try:
                    w.conn.send((job, self.faults.get(job.variation.name)))
                except OSError:
                    continue  # died since it was ready: its sentinel tells, the job waits
                pending.popleft()
                w.job = job
                w.started_s = time.monotonic()
                w.deadline_s = w.started_s + self.timeout_for(job)

    def _wait_and_collect(self) -> list[RunRecord]:
        """Records of the jobs that finished, or failed, by the time anything happens."""
        finished: list[dict[str, Any]] = []
        nearest = min((w.deadline_s for w in self._live), default=math.inf)
        timeout = None if nearest == math.inf else max(0.0, nearest - time.monotonic())
        handles = [w.conn for w in self._live] + [w.process.sentinel for w in self._live]
        wait(handles, timeout=timeout)
        for w in list(self._live):
            self._read(w, finished.append)
            if not w.process.is_alive():
                self._lost(w, finished.append, death_cause(w.process.exitcode))
            elif time.monotonic() >= w.deadline_s:
                limit_s = self.timeout_for(w.job) if w.job else _STARTUP_LIMIT_S
                self._kill(w)
                self._lost(w, finished.append, f"timed out after {limit_s:g} s")
        return finished

    def _read(self, w: _Worker, on_record: OnRecord) -> None:
        try:
            while w.conn.poll():
                kind, payload = w.conn.recv()
                if kind == "ready":
                    w.ready = True
                    w.deadline_s = math.inf
                    self._startup_deaths = 0
                elif kind == "record":
                    w.job = None
                    w.deadline_s = math.inf
                    on_record(payload)
        except (EOFError, OSError):
            pass  # the worker died; its sentinel tells the rest

    def _lost(self, w: _Worker, on_record: OnRecord, cause: str) -> None:
        self._live.remove(w)
        w.conn.close()
        w.process.join(_STOP_GRACE_S)
        if w.job is not None:
            on_record(error_record(w.job, cause, time.monotonic() - w.started_s))
        elif not w.ready:
            self._startup_deaths += 1
            if self._startup_deaths >= _MAX_STARTUP_DEATHS:
                raise WorkerStartupError(f"worker processes die at start-up ({cause})")

    @staticmethod
    def _kill(w: _Worker) -> None:
        with contextlib.suppress(ProcessLookupError, OSError):
            w.process.kill()
        w.process.join(_STOP_GRACE_S)

    def _stop_all(self) -> None:
        """Idle workers get a stop message, busy ones SIGTERM, anything left SIGKILL."""
        for w in self._live:
            with contextlib.suppress(OSError, ValueError):
                if w.job is None:
                    w.conn.send(None)
                else:
                    w.process.terminate()
        end_s = time.monotonic() + _STOP_GRACE_S
        for w in self._live:
            w.process.join(max(0.0, end_s - time.monotonic()))
            if w.process.is_alive():
                self._kill(w)
            w.conn.close()
        self._live.clear()
