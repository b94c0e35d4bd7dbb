"""`cosim bench loop|raster|model`: run one bench, print its figures (with --json one JSON
document on stdout and nothing else, so that it pipes into jq).
"""

from __future__ import annotations

import argparse
import json
import sys

from cosim.bench.loop import bench_loop
from cosim.paths import DENSE_JUNCTION_SCENE
from cosim.policy.agents import AgentSpec, UnknownAgentError, make_policy


def _print_human(result: dict) -> None:
    for key, value in result.items():
        if isinstance(value, dict):
            print(f"{key}:")
            for k, v in value.items():
                print(f"  {k}: {v}")
        else:
            print(f"{key}: {value}")


def bench_command(args: argparse.Namespace) -> int:
    if args.what != "loop" and (args.actors is not None or args.agent != "idm"):
        print("cosim: error: --actors and --agent apply to `cosim bench loop`", file=sys.stderr)
        return 2
    if args.what == "loop":
        try:  # an unknown agent or missing weights are refused before SUMO runs
            policy = make_policy(AgentSpec.parse(args.agent))
        except (UnknownAgentError, FileNotFoundError) as exc:
            print(f"cosim: error: --agent {args.agent}: {exc}", file=sys.stderr)
            return 2
        result = bench_loop(args.ticks, args.actors, args.agent, policy)
    elif args.what == "raster":
        from cosim.bench.raster import bench_raster

        result = bench_raster(DENSE_JUNCTION_SCENE)
    else:
        from agent.bench import bench_model_command

        result = bench_model_command()
    if args.json:
        print(json.dumps(result, sort_keys=True))
    else:
        _print_human(result)
    return 0
