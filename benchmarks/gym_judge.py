"""What the Gymnasium env's judge costs per step: the whole log judged afresh each step against
one kept RouteTrack (cosim.metrics.view), side by side on one recorded episode.

    .venv/bin/python benchmarks/gym_judge.py [--scenario NAME] [--json]

It runs `idm` through the variation once, then replays the env's judging: at every tick t the
metrics of the log's first t ticks, (a) with a fresh view, (b) with one track extended tick by
tick. Both give the same metrics (checked here, and in tests/test_gym.py).
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from cosim.loop.closed_loop import ClosedLoop
from cosim.metrics import evaluate
from cosim.metrics.view import RouteTrack
from cosim.policy.agents import AgentSpec, make_policy
from cosim.scenario.variations import load_scenarios


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="red_light_west__depart_speed_mps-10.0")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    (variation,) = [v for v in load_scenarios(Path("scenarios.toml")) if v.name == args.scenario]
    with tempfile.TemporaryDirectory() as tmp:
        log = ClosedLoop(variation, make_policy(AgentSpec("idm")), Path(tmp)).run().log
    n = len(log.ticks)
    fresh_s, kept_s = np.zeros(n), np.zeros(n)
    track = RouteTrack(log.route)
    for t in range(1, n + 1):
        prefix = replace(log, ticks=log.ticks[:t])
        t0 = time.perf_counter()
        a = evaluate(prefix)
        t1 = time.perf_counter()
        b = evaluate(prefix, track)
        t2 = time.perf_counter()
        fresh_s[t - 1], kept_s[t - 1] = t1 - t0, t2 - t1
        if a.metrics != b.metrics or a.outcome != b.outcome:
            raise SystemExit(f"tick {t}: the kept track judged differently")
    out = {
        "scenario": args.scenario,
        "ticks": n,
        "fresh_ms_per_step_mean": round(1e3 * fresh_s.mean(), 2),
        "kept_ms_per_step_mean": round(1e3 * kept_s.mean(), 2),
        "fresh_ms_last_step": round(1e3 * np.median(fresh_s[-10:]), 2),
        "kept_ms_last_step": round(1e3 * np.median(kept_s[-10:]), 2),
        "fresh_s_episode": round(float(fresh_s.sum()), 2),
        "kept_s_episode": round(float(kept_s.sum()), 2),
    }
    if args.json:
        print(json.dumps(out))
        return
    print(
        f"{args.scenario}, {n} ticks: judged afresh {out['fresh_ms_per_step_mean']} ms a step "
        f"(last steps {out['fresh_ms_last_step']} ms, {out['fresh_s_episode']} s the episode); "
        f"with a kept track {out['kept_ms_per_step_mean']} ms (last {out['kept_ms_last_step']} "
        f"ms, {out['kept_s_episode']} s)"
    )


if __name__ == "__main__":
    main()
