"""Ray scale-out: each (variation, agent) job is one Ray task on a cluster or a local instance.

A task reserves one CPU and is never retried (a crash is a result, not a glitch): a task whose
worker dies becomes an `error` record, and one that runs past its wall limit is cancelled with
force (its worker is killed). At most as many tasks as the cluster has CPUs are in flight, so a
task's clock starts when it can actually run. Ray worker processes run one task at a time, which
keeps libsumo's one-simulation-per-process rule. Ray is an optional extra, imported lazily.
"""

from __future__ import annotations

import math
import re
import socket
import time
from collections import deque
from typing import Any

from cosim.results.record import RunRecord
from cosim.scenario.tomlschema import ConfigError
from cosim.suite.execute import Job, error_record
from cosim.suite.local_pool import (
    OnRecord,
    TimeoutFor,
    default_timeout_s,
    faults_from_env,
    warm_up,
    work,
)

INSTALL_HINT = "pip install 'cosim[ray]' (or: pip install 'ray[default]')"
# How long the address's port may take to accept a connection: Ray's own client waits minutes
# for a cluster that is not there before it fails.
CONNECT_TIMEOUT_S = 5.0
_HOST_PORT = re.compile(r"(?:rays?://)?\[?(?P<host>[^\[\]]+?)\]?:(?P<port>\d+)")


# Ray's cluster (its GCS) and its client server speak gRPC, over HTTP/2: to a client's
# connection preface an HTTP/2 server answers with a SETTINGS frame (RFC 9113, 3.4).
HTTP2_SETTINGS = 0x04  # the frame type
HTTP2_FRAME_HEADER_BYTES = 9  # length (3 bytes), type, flags, stream id (4 bytes)
# The client's preface: the magic line, then an empty SETTINGS frame.
HTTP2_PREFACE = b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n" + bytes(
    [0, 0, 0, HTTP2_SETTINGS, 0, 0, 0, 0, 0]
)


def unreachable_problem(address: str) -> str | None:
    """Why no Ray cluster can answer at HOST:PORT or ray://HOST:PORT (nothing accepts a
    connection there, or what does gives no gRPC answer, within CONNECT_TIMEOUT_S each), or
    None; `auto` and `local` are not probed."""
    match = _HOST_PORT.fullmatch(address)
    if match is None:
        return None
    host, port = match["host"], int(match["port"])
    try:
        connection = socket.create_connection((host, port), timeout=CONNECT_TIMEOUT_S)
    except OSError as exc:  # refused, unknown host, unreachable, timed out
        why = exc.strerror or str(exc) or type(exc).__name__
        return f"nothing accepts a connection at {host}:{port} ({why})"
    with connection:
        try:
            connection.sendall(HTTP2_PREFACE)
            answer = connection.recv(HTTP2_FRAME_HEADER_BYTES)
        except OSError:  # timed out, reset
            answer = b""
    if len(answer) < 4 or answer[3] != HTTP2_SETTINGS:
        return (
            f"{host}:{port} accepts a connection but gives no gRPC answer within "
            f"{CONNECT_TIMEOUT_S:g} s (Ray's cluster speaks gRPC: another service listens there)"
        )
    return None


def import_ray() -> Any:
    try:
        import ray
    except ImportError as exc:
        raise ConfigError(f"--ray needs the optional Ray extra: {INSTALL_HINT}") from exc
    return ray


def _task_failure(exc: BaseException) -> str:
    """A one-line cause for a task that did not return (its worker died or Ray failed)."""
    first = next((ln.strip() for ln in str(exc).splitlines() if ln.strip()), "")
    sentence = first.split(". ")[0].rstrip(".")  # Ray appends log-file hints after the cause
    return f"ray task failed ({type(exc).__name__}): {sentence[:300]}"


class RayRunner:
    """A suite `Runner` on Ray. `address=None` starts a local instance with `workers` CPUs."""

    def __init__(
        self,
        address: str | None,
        workers: int,
        timeout_for: TimeoutFor = default_timeout_s,
        faults: dict[str, str] | None = None,
    ) -> None:
        self.address = address or None
        self.workers = max(1, workers)
        self.timeout_for = timeout_for
        self.faults = faults_from_env() if faults is None else faults

    def _connect(self, ray: Any) -> bool:
        """Start or join Ray; True when this call did (and so must shut it down)."""
        if ray.is_initialized():
            return False
        if self.address:
            ray.init(address=self.address, log_to_driver=False)
        else:
            ray.init(num_cpus=self.workers, include_dashboard=False, log_to_driver=False)
        return True

    def __call__(self, jobs: list[Job], on_record: OnRecord) -> None:
        ray = import_ray()
        started_here = self._connect(ray)
        task = ray.remote(num_cpus=1, max_retries=0)(work)
        capacity = max(1, int(ray.cluster_resources().get("CPU", self.workers)))
        # One warm-up per CPU: Ray reuses worker processes, so jobs find imports and the LQR
        # design done and their wall limit measures the job (best effort: a failure is ignored).
        warm = ray.remote(num_cpus=1, max_retries=0)(warm_up)
        ray.wait([warm.remote() for _ in range(capacity)], num_returns=capacity, timeout=300.0)
        pending = deque(jobs)
        running: dict[Any, tuple[Job, float]] = {}  # ref -> (job, start on time.monotonic)
        try:
            while pending or running:
                while pending and len(running) < capacity:
                    job = pending.popleft()
                    ref = task.remote(job, self.faults.get(job.variation.name))
                    running[ref] = (job, time.monotonic())
                deadline_s = min(t0 + self.timeout_for(j) for j, t0 in running.values())
                wait_s = max(0.0, deadline_s - time.monotonic())
                done, _ = ray.wait(list(running), num_returns=1, timeout=wait_s)
                for ref in done:
                    job, t0 = running.pop(ref)
                    on_record(self._result(ray, ref, job, t0))
                self._expire(ray, running, on_record)
        finally:
            for ref in running:
                ray.cancel(ref, force=True)
            if started_here:
                ray.shutdown()

    @staticmethod
    def _result(ray: Any, ref: Any, job: Job, t0: float) -> RunRecord:
        try:
            return ray.get(ref)
        except ray.exceptions.RayError as exc:
            return error_record(job, _task_failure(exc), time.monotonic() - t0)

    def _expire(self, ray: Any, running: dict[Any, tuple[Job, float]], on_record: OnRecord) -> None:
        now_s = time.monotonic()
        for ref, (job, t0) in list(running.items()):
            limit_s = self.timeout_for(job)
            if now_s - t0 >= limit_s and not math.isinf(limit_s):
                ray.cancel(ref, force=True)
                del running[ref]
                on_record(error_record(job, f"timed out after {limit_s:g} s", now_s - t0))
