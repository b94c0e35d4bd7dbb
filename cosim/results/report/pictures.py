"""A picture per run, from its trace (cosim.results.trace) and its record's events: the bird's-eye
view (road, route, the ego's path coloured by speed, the other actors' paths and boxes, every event
where it happened) beside speed over time, the signal on the route ahead and the gap to the
leader. Written as OUT/pictures/<agent>/<variation>.png; the report links them."""

from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # files only; never a display
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402

from cosim.results.record import RunRecord, picture_file
from cosim.results.trace import NO_LIGHT, TRACE_FILE, RunTrace, load_trace  # noqa: E402
from cosim.suite.execute import run_folder  # noqa: E402
from cosim.world.geometry import box_corners  # noqa: E402
from cosim.world.state import TICK_S, ActorKind  # noqa: E402

# Events that decide an outcome, drawn large; any other event kind is drawn small.
EVENT_STYLES: dict[str, tuple[str, str]] = {  # kind -> (marker, colour)
    "collision": ("X", "#d62828"),
    "off_road": ("D", "#ff8c00"),
    "red_light": ("s", "#c2185b"),
    "stop_sign": ("h", "#7b2cbf"),
}
MINOR_EVENT_STYLE = ("o", "#3a6ea5")
KEY_EVENTS = tuple(EVENT_STYLES)  # the first of these fixes the moment the boxes are drawn
LIGHT_COLOURS = {
    "G": "#2a9d56",
    "g": "#7bc96f",
    "y": "#f4c430",
    "r": "#d62828",
    "u": "#f08080",
    "s": "#e76f51",
    "o": "#bfc5ca",
    "O": "#e4e7ea",
    NO_LIGHT: "#ffffff",
}
ACTOR_COLOURS = {
    int(ActorKind.VEHICLE): "#e07a1f",
    int(ActorKind.CYCLIST): "#2a9d8f",
    int(ActorKind.PEDESTRIAN): "#9b5de5",
}
PARKED_COLOUR = "#4a4f55"
VIEW_MARGIN_M = 12.0
DETAIL_HALF_M = 20.0  # the close-up shows this far around its centre
EGO_BOX_EVERY_S = 2.0


@dataclass(frozen=True)
class EventMark:
    kind: str
    time_s: float
    xy_m: tuple[float, float]
    marker: str
    colour: str
    major: bool


def event_marks(record: RunRecord) -> list[EventMark]:
    """Every event of the record that has a place, styled by kind."""
    marks = []
    for e in record.get("events") or []:
        xy = e.get("xy_m") or []
        if len(xy) != 2:
            continue
        kind = str(e.get("kind"))
        marker, colour = EVENT_STYLES.get(kind, MINOR_EVENT_STYLE)
        marks.append(
            EventMark(
                kind,
                float(e.get("time_s") or 0.0),
                (float(xy[0]), float(xy[1])),
                marker,
                colour,
                kind in EVENT_STYLES,
            )
        )
    return marks


def speed_range_mps(trace: RunTrace) -> tuple[float, float]:
    """The colour scale of the ego's path: 0 to the fastest of the ego and the limit."""
    top = max(
        float(np.max(trace.ego_speed_mps, initial=0.0)),
        float(np.max(trace.speed_limit_mps, initial=0.0)),
        1.0,
    )
    return 0.0, top


def key_tick(trace: RunTrace, marks: list[EventMark]) -> int:
    """The tick the boxes are drawn at: the first outcome-deciding event, else the last tick."""
    major = [m.time_s for m in marks if m.major]
    if not major or len(trace.time_s) == 0:
        return max(len(trace.time_s) - 1, 0)
    return int(np.clip(np.searchsorted(trace.time_s, min(major) - 1e-6), 0, len(trace.time_s) - 1))


def view_box_m(trace: RunTrace, marks: list[EventMark]) -> tuple[np.ndarray, np.ndarray]:
    """(lower-left, upper-right) of what the bird's-eye view shows: the ego's drive, parked
    actors and events, with a margin."""
    pts = [trace.ego_xy_m, trace.actor_xy_m[trace.actor_parked]]
    pts.append(np.array([m.xy_m for m in marks], dtype=float).reshape(-1, 2))
    xy = np.concatenate([p.reshape(-1, 2) for p in pts])
    if len(xy) == 0:
        xy = trace.route_xy_m
    return xy.min(axis=0) - VIEW_MARGIN_M, xy.max(axis=0) + VIEW_MARGIN_M


def detail_box_m(trace: RunTrace, marks: list[EventMark]) -> tuple[np.ndarray, np.ndarray]:
    """The close-up: DETAIL_HALF_M around the first outcome-deciding event, else around the
    ego at the end (where a stuck ego waits behind what stopped it)."""
    major = [m for m in marks if m.major]
    if major:
        centre = np.array(min(major, key=lambda m: m.time_s).xy_m)
    else:
        centre = trace.ego_xy_m[key_tick(trace, marks)] if len(trace.ego_xy_m) else np.zeros(2)
    return centre - DETAIL_HALF_M, centre + DETAIL_HALF_M


def _show(ax: Any, box: tuple[np.ndarray, np.ndarray]) -> None:
    """Show that box (the road and the route reach farther), widened to equal axis scales."""
    ax.ignore_existing_data_limits = True
    ax.update_datalim(list(box))
    ax.margins(0.0)
    ax.autoscale_view()
    ax.set_aspect("equal", adjustable="datalim")
    ax.tick_params(labelsize=8)


def _draw_road(ax: Any, trace: RunTrace) -> None:
    colours = ["#d5d9dd" if v else "#eef0f2" for v in trace.road_vehicle]
    ax.add_collection(
        PolyCollection(
            trace.road_polygons(), facecolors=colours, edgecolors="#bcc2c8", linewidths=0.4
        )
    )
    ax.plot(*trace.route_xy_m.T, color="#6c757d", lw=0.9, ls=(0, (4, 3)), zorder=1)
    for line, kind in zip(trace.stop_lines_m, trace.stop_line_kind, strict=True):
        ax.plot(*line.T, color="#c1121f" if kind == "stop_sign" else "#1d2228", lw=2.2, zorder=2)


def _draw_actors(ax: Any, trace: RunTrace, tick: int) -> None:
    """Each actor's path, and its box at `tick` (a parked one where it stands)."""
    for idx in np.unique(trace.actor_id):
        rows = np.nonzero(trace.actor_id == idx)[0]
        parked = bool(trace.actor_parked[rows[0]])
        colour = PARKED_COLOUR if parked else ACTOR_COLOURS.get(int(trace.actor_kind[rows[0]]))
        if not parked and len(rows) > 1:
            ax.plot(*trace.actor_xy_m[rows].T, color=colour, lw=1.0, alpha=0.7, zorder=3)
        at = rows[trace.actor_tick[rows] == tick]
        if len(at) == 0 and not parked:
            continue  # not in the scene at that moment
        row = at[0] if len(at) else rows[0]
        box = box_corners(
            trace.actor_xy_m[row],
            trace.actor_heading_rad[row],
            trace.actor_length_m[row],
            trace.actor_width_m[row],
        )[0]
        ax.fill(*box.T, color=colour, alpha=0.9 if parked else 0.6, zorder=4)


def _draw_ego(ax: Any, trace: RunTrace, tick: int) -> Any:
    """Faint outlines every EGO_BOX_EVERY_S, the path coloured by speed, the box at `tick`;
    returns the path (for its colour bar)."""
    n = len(trace.time_s)
    tick_s = float(trace.time_s[1] - trace.time_s[0]) if n > 1 else TICK_S
    every = np.arange(0, n, max(int(round(EGO_BOX_EVERY_S / tick_s)), 1))
    length, width = np.full(n, trace.ego_length_m), np.full(n, trace.ego_width_m)
    corners = box_corners(trace.ego_xy_m, trace.ego_heading_rad, length, width)
    ax.add_collection(
        PolyCollection(
            list(corners[every]), facecolors="none", edgecolors="#9aa3ab", linewidths=0.5, zorder=5
        )
    )
    segments = np.stack([trace.ego_xy_m[:-1], trace.ego_xy_m[1:]], axis=1)
    path = LineCollection(segments, cmap="viridis", norm=plt.Normalize(*speed_range_mps(trace)))
    path.set(linewidth=3.0, zorder=6)
    path.set_array(0.5 * (trace.ego_speed_mps[:-1] + trace.ego_speed_mps[1:]))
    ax.add_collection(path)
    ax.fill(*corners[tick].T, facecolor="none", edgecolor="black", lw=1.6, zorder=7)
    ax.plot(*trace.ego_xy_m[0], "o", color="black", ms=5, zorder=7)
    ax.annotate("start", trace.ego_xy_m[0], xytext=(4, 4), textcoords="offset points", fontsize=8)
    return path


def _draw_events(ax: Any, marks: list[EventMark], labels: bool) -> None:
    for m in marks:
        size = 13 if m.major else 7
        ax.plot(*m.xy_m, m.marker, color=m.colour, ms=size, mec="white", mew=1.2, zorder=9)
        if labels:
            ax.annotate(
                f"{m.kind.replace('_', ' ')} {m.time_s:.1f} s",
                m.xy_m,
                xytext=(8, -12),
                textcoords="offset points",
                fontsize=8,
                color=m.colour,
                zorder=9,
                fontweight="bold" if m.major else "normal",
                clip_on=True,
            )


def _draw_scene(ax: Any, trace: RunTrace, marks: list[EventMark], labels: bool) -> Any:
    """The bird's-eye view, boxes at the key moment; returns the ego's path (None: no ticks)."""
    _draw_road(ax, trace)
    tick = key_tick(trace, marks)
    _draw_actors(ax, trace, tick)
    path = _draw_ego(ax, trace, tick) if len(trace.time_s) else None
    _draw_events(ax, marks, labels)
    return path


def _draw_time_plots(axes: list[Any], trace: RunTrace, marks: list[EventMark]) -> None:
    speed_ax, light_ax, gap_ax = axes
    t = trace.time_s
    speed_ax.plot(t, trace.ego_speed_mps, color="black", lw=1.6, label="ego")
    speed_ax.plot(t, trace.speed_limit_mps, color="#6c757d", lw=1.0, ls="--", label="limit")
    if np.any(np.isfinite(trace.leader_speed_mps)):
        speed_ax.plot(t, trace.leader_speed_mps, color="#e07a1f", lw=1.2, label="leader")
    speed_ax.set_ylabel("speed (m/s)")
    speed_ax.set_ylim(bottom=0.0)
    speed_ax.legend(fontsize=8, loc="upper right")
    colours = np.array(
        [matplotlib.colors.to_rgb(LIGHT_COLOURS.get(str(c), "#ffffff")) for c in trace.light_letter]
    ).reshape(1, -1, 3)
    if len(t):
        light_ax.imshow(
            colours,
            aspect="auto",
            extent=(t[0], t[-1] + (t[1] - t[0] if len(t) > 1 else TICK_S), 0, 1),
            interpolation="nearest",
        )
    if np.all(trace.light_letter == NO_LIGHT):
        light_ax.text(
            0.5,
            0.5,
            "no signal on the route ahead",
            ha="center",
            va="center",
            fontsize=8,
            color="#5c6670",
            transform=light_ax.transAxes,
        )
    light_ax.set_yticks([])
    light_ax.set_ylabel("signal\nahead", fontsize=8, rotation=0, ha="right", va="center")
    if np.any(np.isfinite(trace.gap_m)):
        gap_ax.plot(t, trace.gap_m, color="#e07a1f", lw=1.4, label="gap to leader")
    if np.any(np.isfinite(trace.light_distance_m)):
        gap_ax.plot(
            t,
            trace.light_distance_m,
            color="#1d2228",
            lw=1.0,
            ls=":",
            label="to signal's stop line",
        )
    if gap_ax.lines:
        gap_ax.legend(fontsize=8, loc="upper right")
        gap_ax.set_ylim(bottom=0.0)
    else:
        note = "no leader in the path, no signal ahead"
        gap_ax.text(
            0.5,
            0.5,
            note,
            ha="center",
            va="center",
            fontsize=8,
            color="#5c6670",
            transform=gap_ax.transAxes,
        )
    gap_ax.set_ylabel("distance (m)")
    gap_ax.set_xlabel("time (s)")
    for m in marks:
        for ax in axes:
            ax.axvline(m.time_s, color=m.colour, lw=1.5 if m.major else 0.8, alpha=0.8)
        speed_ax.annotate(
            m.kind.replace("_", " "),
            (m.time_s, 1.0),
            xycoords=("data", "axes fraction"),
            rotation=90,
            va="top",
            ha="right",
            fontsize=7,
            color=m.colour,
        )
    for ax in (speed_ax, gap_ax):
        ax.grid(alpha=0.3)


def run_png(trace: RunTrace, record: RunRecord, dpi: int = 100) -> bytes:
    """The picture of one run, as PNG bytes."""
    marks = event_marks(record)
    fig = plt.figure(figsize=(15.0, 5.4), dpi=dpi)
    grid = fig.add_gridspec(1, 3, width_ratios=(1.0, 1.0, 1.15), wspace=0.3)
    try:
        overview = fig.add_subplot(grid[0, 0])
        _draw_scene(overview, trace, marks, labels=False)
        _show(overview, view_box_m(trace, marks))
        overview.set_title("the whole drive", fontsize=9)
        detail = fig.add_subplot(grid[0, 1])
        path = _draw_scene(detail, trace, marks, labels=True)
        box = detail_box_m(trace, marks)
        _show(detail, box)
        overview.add_patch(
            matplotlib.patches.Rectangle(
                box[0], *(box[1] - box[0]), fill=False, ec="black", lw=0.8, ls="--"
            )
        )
        k = key_tick(trace, marks)
        t_key = float(trace.time_s[k]) if len(trace.time_s) else 0.0
        detail.set_title(
            f"close-up, boxes at {t_key:.1f} s (black outline: ego; dark grey: parked)", fontsize=9
        )
        if path is not None:
            fig.colorbar(path, ax=detail, fraction=0.04, pad=0.02, label="ego speed (m/s)")
        grid_t = grid[0, 2].subgridspec(3, 1, height_ratios=(3.0, 0.5, 2.2), hspace=0.12)
        speed_ax = fig.add_subplot(grid_t[0])
        axes = [
            speed_ax,
            fig.add_subplot(grid_t[1], sharex=speed_ax),
            fig.add_subplot(grid_t[2], sharex=speed_ax),
        ]
        _draw_time_plots(axes, trace, marks)
        for ax in axes[:2]:
            ax.tick_params(labelbottom=False)
        fig.suptitle(f"{record['name']} @ {record['agent']}: {record['outcome']}", fontsize=11)
        fig.subplots_adjust(left=0.04, right=0.985, top=0.9, bottom=0.09)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", facecolor="white")
        return buf.getvalue()
    finally:
        plt.close(fig)


picture_path = picture_file  # OUT/pictures/<agent as a folder name>/<variation>.png


def write_pictures(out_dir: Path, records: list[RunRecord]) -> dict[tuple[str, str], str]:
    """Draw the picture of every record whose run left a trace (kept when newer than the
    trace); returns the problems of traces that could not be read, by (name, agent)."""
    problems = {}
    for r in records:
        if r["outcome"] == "error":  # a failed run saves no trace: one there is an older run's
            continue
        trace_path = run_folder(out_dir, r["agent"], r["name"]) / TRACE_FILE
        target = picture_path(out_dir, r["agent"], r["name"])
        if not trace_path.is_file():
            if not target.is_file():  # say why the run has no picture rather than omit it
                problems[(r["name"], r["agent"])] = f"no trace at {trace_path}"
            continue
        if target.is_file() and target.stat().st_mtime_ns >= trace_path.stat().st_mtime_ns:
            continue
        try:
            trace = load_trace(trace_path)
        except ValueError as exc:
            problems[(r["name"], r["agent"])] = str(exc)
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        tmp = target.with_name(f".{target.name}.tmp")
        tmp.write_bytes(run_png(trace, r))
        tmp.replace(target)  # never a half-written picture
    return problems
