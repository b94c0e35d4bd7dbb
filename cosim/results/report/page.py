"""The report as one HTML page: inline CSS, pies as base64 PNG, no scripts, no external assets.
Each run's picture (OUT/pictures/...) and video, where there is one, is linked relative to the
report's folder: the page and those files travel together."""

from __future__ import annotations

import base64
import re
import urllib.parse
from collections import Counter
from html import escape
from pathlib import Path
from typing import Any

from cosim.results.record import RunRecord
from cosim.results.report.charts import OUTCOME_COLOURS, pie_png
from cosim.results.report.pictures import picture_path
from cosim.results.report.score import PENALTIES, driving_score, summarize
from cosim.scenario.outcomes import ALL_OUTCOMES as OUTCOMES

Group = tuple[str, str]  # (family, agent)

CSS = """
body { font: 14px/1.45 system-ui, sans-serif; margin: 24px auto; max-width: 1180px;
       color: #1d2228; padding: 0 16px; }
h1 { font-size: 24px; margin-bottom: 4px; }
h2 { margin-top: 32px; border-bottom: 2px solid #e4e7ea; }
.meta { color: #5c6670; margin-top: 0; }
table { border-collapse: collapse; margin: 8px 0; }
th, td { border-bottom: 1px solid #e4e7ea; padding: 4px 10px; text-align: left; }
th { background: #f4f6f8; font-weight: 600; }
.summary td { white-space: nowrap; } .summary th { vertical-align: bottom; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
td.num, .events th { white-space: nowrap; }
td.zero { color: #b7bec5; }
.pies td, .pies th { border: none; background: none; text-align: center; vertical-align: middle; }
.pies th.family { text-align: right; max-width: 180px; }
.pies img { width: 170px; height: 170px; display: block; margin: 0 auto; }
.pies .cap { color: #5c6670; font-size: 12px; }
.legend span { display: inline-block; margin-right: 14px; }
.sw { display: inline-block; width: 12px; height: 12px; border-radius: 2px; margin-right: 4px;
      vertical-align: -1px; }
.badge { display: inline-block; padding: 0 7px; border-radius: 9px; font-size: 12px; color: #111; }
.badge.dark { color: #fff; }
details { border: 1px solid #e4e7ea; border-radius: 6px; margin: 6px 0; padding: 4px 10px; }
details[open] { background: #fafbfc; }
summary { cursor: pointer; }
summary .name { font-family: ui-monospace, monospace; font-weight: 600; }
.fail { color: #c1121f; } .ok { color: #2a9d56; }
.formula { background: #f4f6f8; padding: 8px 12px; border-radius: 6px;
           font-family: ui-monospace, monospace; }
.metrics { columns: 3; font-size: 12px; font-family: ui-monospace, monospace; margin: 6px 0; }
img.run { width: 100%; max-width: 1150px; display: block; margin: 6px 0; }
pre { background: #f4f6f8; padding: 6px; overflow-x: auto; font-size: 12px; }
"""

_DARK = {"collides", "error", "ran_stop_sign", "ran_red_light"}


def _badge(outcome: str) -> str:
    dark = " dark" if outcome in _DARK else ""
    colour = OUTCOME_COLOURS.get(outcome, "#ccc")
    return f'<span class="badge{dark}" style="background:{colour}">{escape(outcome)}</span>'


def _groups(records: list[RunRecord]) -> dict[Group, list[RunRecord]]:
    out: dict[Group, list[dict[str, Any]]] = {}
    for r in sorted(records, key=lambda r: (_family(r), r["agent"], r["name"])):
        out.setdefault((_family(r), r["agent"]), []).append(r)
    return out


def _family(r: RunRecord) -> str:
    return str(r.get("family") or r.get("scenario") or r["name"])


def _runs(n: int) -> str:
    return f"{n} run" if n == 1 else f"{n} runs"


def _pct(x: float) -> str:
    return f"{100.0 * x:.0f}%"


def _legend(outcomes: list[str]) -> str:
    items = "".join(
        f'<span><i class="sw" style="background:{OUTCOME_COLOURS[o]}"></i>{escape(o)}</span>'
        for o in outcomes
    )
    return f'<p class="legend">{items}</p>'


def pies_section(groups: dict[Group, list[RunRecord]], outcomes: list[str]) -> str:
    families = sorted({f for f, _ in groups})
    agents = sorted({a for _, a in groups})
    head = "".join(f"<th>{escape(a)}</th>" for a in agents)
    rows = []
    for fam in families:
        cells = []
        for agent in agents:
            runs = groups.get((fam, agent))
            if not runs:
                cells.append("<td></td>")
                continue
            counts = Counter(r["outcome"] for r in runs)
            png = base64.b64encode(pie_png(dict(counts))).decode("ascii")
            passes = counts.get("passes", 0) / len(runs)
            alt = f"{fam} / {agent}: " + ", ".join(f"{n} {o}" for o, n in sorted(counts.items()))
            cells.append(
                f'<td><img class="pie" alt="{escape(alt)}" src="data:image/png;base64,{png}">'
                f'<div class="cap">{_runs(len(runs))}, {_pct(passes)} pass</div></td>'
            )
        rows.append(f'<tr><th class="family">{escape(fam)}</th>{"".join(cells)}</tr>')
    return (
        "<h2>Outcomes per family and agent</h2>"
        + _legend(outcomes)
        + f'<table class="pies"><tr><th></th>{head}</tr>{"".join(rows)}</table>'
    )


def summary_section(groups: dict[Group, list[RunRecord]], outcomes: list[str]) -> str:
    head = "".join(f'<th class="num">{escape(o.replace("_", " "))}</th>' for o in outcomes)
    rows = []
    for (fam, agent), runs in groups.items():
        counts = Counter(r["outcome"] for r in runs)
        met = sum(1 for r in runs if r.get("expectations_met"))
        s = summarize(runs)
        cells = "".join(
            f'<td class="num{" zero" if not counts.get(o) else ""}">{counts.get(o, 0)}</td>'
            for o in outcomes
        )
        rows.append(
            f"<tr><td>{escape(fam)}</td><td>{escape(agent)}</td>"
            f'<td class="num">{len(runs)}</td>{cells}'
            f'<td class="num">{_pct(counts.get("passes", 0) / len(runs))}</td>'
            f'<td class="num">{met}/{len(runs)}</td>'
            f'<td class="num">{s.completion:.3f}</td><td class="num">{s.penalty:.3f}</td>'
            f'<td class="num"><b>{s.score:.3f}</b></td></tr>'
        )
    return (
        "<h2>Summary</h2><table class=summary><tr><th>family</th><th>agent</th>"
        f'<th class="num">runs</th>{head}<th class="num">pass rate</th>'
        '<th class="num">expectations met</th><th class="num">completion</th>'
        '<th class="num">penalty</th><th class="num">driving score</th></tr>'
        + "".join(rows)
        + "</table><p class=meta>completion, penalty and driving score are means over runs.</p>"
    )


def formula_section() -> str:
    coeffs = "".join(
        f'<tr><td>{escape(k.replace("_", " "))}</td><td class="num">{v:.2f}</td></tr>'
        for k, v in PENALTIES.items()
    )
    return (
        "<h2>Driving score</h2>"
        '<p class="formula">driving score = completion &times; &prod; coefficient<sub>i</sub>'
        "<sup>count<sub>i</sub></sup><br>completion = route_completion &times; "
        "(1 &minus; off_road_s / duration_s)</p>"
        f"<table><tr><th>infraction</th><th class=num>coefficient</th></tr>{coeffs}</table>"
        "<p>Stuck and timeout carry no penalty of their own: the score is the completion "
        "reached. An error run scores 0. Coefficients follow the CARLA leaderboard.</p>"
    )


def video_href(out_dir: Path, agent: str, name: str) -> str | None:
    """Relative link to videos/<agent>/<variation>.mp4 when recorded (agent as written or
    with the characters a folder name cannot hold replaced, as run folders are)."""
    for folder in (agent, re.sub(r"[^A-Za-z0-9_.-]+", "_", agent)):
        if (out_dir / "videos" / folder / f"{name}.mp4").is_file():
            return "videos/" + "/".join(urllib.parse.quote(p) for p in (folder, f"{name}.mp4"))
    return None


def picture_href(out_dir: Path, agent: str, name: str) -> str | None:
    """Relative link to the run's picture, when one was drawn."""
    path = picture_path(out_dir, agent, name)
    if not path.is_file():
        return None
    return "/".join(urllib.parse.quote(p) for p in path.relative_to(out_dir).parts)


def _events_table(events: list[dict[str, Any]]) -> str:
    if not events:
        return "<p class=meta>no events</p>"
    rows = "".join(
        f'<tr><td class="num">{e.get("time_s", 0.0):.1f}</td><td>{escape(str(e.get("kind")))}</td>'
        f'<td class="num">{", ".join(f"{v:.1f}" for v in e.get("xy_m") or [])}</td>'
        "<td>"
        + escape(", ".join(f"{k}={v}" for k, v in (e.get("details") or {}).items()))
        + "</td></tr>"
        for e in events
    )
    return (
        '<table class="events"><tr><th class="num">time s</th><th>event</th>'
        '<th class="num">x, y m</th>'
        f"<th>details</th></tr>{rows}</table>"
    )


def _variation(r: RunRecord, out_dir: Path, picture_problem: str | None = None) -> str:
    ds = driving_score(r)
    met = r.get("expectations_met")
    mark = '<span class="ok">&#10003;</span>' if met else '<span class="fail">&#10007;</span>'
    parts = []
    if r.get("parameters"):
        parts.append(f"<p>parameters: <code>{escape(str(r['parameters']))}</code></p>")
    for f in r.get("expectation_failures") or []:
        parts.append(f'<p class="fail">{escape(f)}</p>')
    if r.get("error"):
        log = "\n".join(r.get("sumo_log_tail") or [])
        parts.append(f"<pre>{escape(str(r['error']))}\n{escape(log)}</pre>")
    traffic = r.get("traffic") or {}
    if traffic.get("reactive") is False:
        parts.append(
            "<p>traffic: non-reactive, replayed from "
            f"<code>{escape(str(traffic.get('replay')))}</code> (it does not yield to the ego)</p>"
        )
    # a failed run draws no picture: one on disk is of an earlier run of the same name
    picture = None if r["outcome"] == "error" else picture_href(out_dir, r["agent"], r["name"])
    if picture:
        alt = f"{r['name']} @ {r['agent']}: bird's-eye view, speed, signal and gap over time"
        parts.append(
            f'<a href="{escape(picture)}"><img class="run" loading="lazy" '
            f'src="{escape(picture)}" alt="{escape(alt)}"></a>'
        )
    elif picture_problem:
        parts.append(f'<p class="fail">no picture: {escape(picture_problem)}</p>')
    href = video_href(out_dir, r["agent"], r["name"])
    if href:
        parts.append(f'<p><a href="{escape(href)}">video</a></p>')
    infr = ", ".join(f"{k.replace('_', ' ')} &times;{n}" for k, n in ds.infractions.items())
    parts.append(
        f"<p>score {ds.score:.3f} = completion {ds.completion:.3f} &times; penalty "
        f"{ds.penalty:.3f}{' (' + infr + ')' if infr else ''}</p>"
    )
    metrics = r.get("metrics") or {}
    if metrics:
        items = "".join(f"<div>{escape(k)}: {escape(str(v))}</div>" for k, v in metrics.items())
        parts.append(f'<div class="metrics">{items}</div>')
    parts.append(_events_table(r.get("events") or []))
    n_events = len(r.get("events") or [])
    return (
        f'<details><summary>{mark} <span class="name">{escape(r["name"])}</span> @ '
        f"{escape(r['agent'])} {_badge(r['outcome'])} score {ds.score:.2f}, "
        f"{n_events} event{'s' if n_events != 1 else ''}</summary>{''.join(parts)}</details>"
    )


def render(
    doc: dict[str, Any], out_dir: Path, picture_problems: dict[tuple[str, str], str] | None = None
) -> str:
    problems = picture_problems or {}
    records = list(doc.get("results") or [])
    groups = _groups(records)
    present = {r["outcome"] for r in records}
    outcomes = [o for o in OUTCOMES if o in present] or ["passes"]
    meta = " &middot; ".join(
        escape(str(x))
        for x in (
            doc.get("scenario_file", ""),
            f"cosim {doc.get('cosim_version', '?')}",
            doc.get("sumo_version", ""),
            _runs(len(records)),
            f"{sum(not r.get('expectations_met') for r in records)} with expectations not met",
        )
        if x
    )
    by_family: dict[str, list[str]] = {}
    for r in sorted(records, key=lambda r: (_family(r), r["name"], r["agent"])):
        problem = problems.get((r["name"], r["agent"]))
        by_family.setdefault(_family(r), []).append(_variation(r, out_dir, problem))
    variations = "".join(
        f"<h3>{escape(fam)}</h3>{''.join(items)}" for fam, items in by_family.items()
    )
    return (
        '<!DOCTYPE html><html lang="en"><head><meta charset="utf-8">'
        f"<title>cosim report</title><style>{CSS}</style></head><body>"
        f'<h1>cosim report</h1><p class="meta">{meta}</p>'
        + pies_section(groups, outcomes)
        + summary_section(groups, outcomes)
        + formula_section()
        + f"<h2>Variations</h2>{variations}</body></html>\n"
    )
