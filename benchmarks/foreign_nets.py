"""Closed-loop runs on real networks that ship inside eclipse-sumo (networks this project did
not write): per net, `cosim generate` a suite of routes through signals, `cosim run` it with
`idm` and SUMO's own driver, and print the figures of docs/real_maps.md:

    python benchmarks/foreign_nets.py --out out/foreign --count 8 --seed 11

Per net and for all nets together: routes run, idm passes (and the outcomes of the others),
idm off-road, collisions in the first second (a start hit), harness errors, and the median
and the maximum of idm's completion time over the expert's on the routes both completed.
Kühne and fokr_bs were held out while the real-map faults were fixed.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

NETS = {
    "kuehne": "tools/game/kuehne/kuehne.net.xml",
    "fokr": "tools/game/fokr_bs_demo/fokr_bs.net.xml.gz",
    "drt": "tools/game/DRT/osm.net.xml",
    "a10kw": "tools/game/A10KW/osm.net.xml",
    "ingolstadt": "tools/game/fkk_in/ingolstadt.net.xml.gz",
    "rilsa1": "tools/sumolib/scenario/scenarios/RiLSA1/rilsa1.net.xml",
}


def _cosim(*args: str) -> int:
    return subprocess.run([sys.executable, "-m", "cosim.cli", *args], check=False).returncode


def _records(run_dir: Path) -> dict[str, dict[str, dict]]:
    """{variation: {agent: record}} of one net's run folder."""
    records: dict[str, dict[str, dict]] = {}
    for path in run_dir.glob("records/*/*.json"):
        rec = json.loads(path.read_text())["record"]
        records.setdefault(rec["name"], {})[rec["agent"]] = rec
    return records


def _ratios(records: dict[str, dict[str, dict]]) -> list[float]:
    """idm's completion time over the expert's, on the routes both completed cleanly."""
    return [
        r["idm"]["metrics"]["completion_time_s"] / r["expert"]["metrics"]["completion_time_s"]
        for r in records.values()
        if r.get("idm", {}).get("outcome") == "passes"
        and r.get("expert", {}).get("outcome") == "passes"
    ]


def summarize(records: dict[str, dict[str, dict]]) -> dict[str, float | int | None]:
    """Figures of one net (or of all): idm's outcomes and its time over the expert's."""
    idm = [r["idm"] for r in records.values() if "idm" in r]
    ratios = _ratios(records)
    return {
        "routes": len(records),
        "idm_passes": sum(r["outcome"] == "passes" for r in idm),
        "expert_passes": sum(
            r.get("expert", {}).get("outcome") == "passes" for r in records.values()
        ),
        "idm_outcomes_not_passes": sorted(
            f"{r['name']}:{r['outcome']}" for r in idm if r["outcome"] != "passes"
        ),
        "idm_off_road": sum((r["metrics"].get("off_road_s") or 0.0) > 0.0 for r in idm),
        "start_collisions": sum(
            any(e["kind"] == "collision" and e["time_s"] < 1.0 for e in r["events"]) for r in idm
        ),
        "idm_errors": sum(r["outcome"] == "error" for r in idm),
        "time_ratio_median": round(statistics.median(ratios), 3) if ratios else None,
        "time_ratio_max": round(max(ratios), 3) if ratios else None,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=Path("out/foreign"))
    parser.add_argument("--count", type=int, default=8)
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--nets", default=",".join(NETS), help="comma-separated keys of NETS")
    args = parser.parse_args()
    figures: dict[str, dict] = {}
    every: dict[str, dict[str, dict]] = {}
    for key in args.nets.split(","):
        suite = args.out / f"{key}.toml"
        if _cosim("generate", f"sumo://{NETS[key]}", "--count", str(args.count), "--seed",
                  str(args.seed), "--prefix", key, "--out", str(suite)) != 0:  # fmt: skip
            figures[key] = {"error": "cosim generate failed"}
            continue
        _cosim("run", str(suite), "--agent", "idm,expert", "--workers", str(args.workers),
               "--out", str(args.out / key), "--no-report")  # fmt: skip
        records = _records(args.out / key)
        figures[key] = summarize(records)
        every.update({f"{key}/{name}": r for name, r in records.items()})
    figures["all"] = summarize(every)
    print(json.dumps(figures, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
