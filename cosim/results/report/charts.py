"""Outcome pie charts in the manner of the ChauffeurNet paper's ablation figure: one pie per
(family, agent), the same colour for an outcome in every pie, slices labelled in percent."""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")  # files only; never a display
import matplotlib.pyplot as plt  # noqa: E402

from cosim.scenario.outcomes import ALL_OUTCOMES as OUTCOMES  # noqa: E402

# passes / collides / stuck use the paper's colours; the rest are chosen to stay distinct.
OUTCOME_COLOURS: dict[str, str] = {
    "passes": "#00e89d",
    "collides": "#0078ff",
    "stuck": "#949a9f",
    "off_road": "#ff9f1c",
    "ran_red_light": "#e63946",
    "ran_stop_sign": "#9b5de5",
    "timeout": "#f1d302",
    "slows_down": "#2a9d8f",
    "recovers": "#57cc99",
    "error": "#222222",
}
_DARK = {"collides", "error", "ran_stop_sign", "ran_red_light"}  # white labels on these


def pie_png(counts: dict[str, int], size_in: float = 2.0, dpi: int = 110) -> bytes:
    """A PNG of one pie: counts by outcome (zero counts are left out), in OUTCOMES order."""
    slices = [(o, counts.get(o, 0)) for o in OUTCOMES if counts.get(o, 0) > 0]
    fig, ax = plt.subplots(figsize=(size_in, size_in), dpi=dpi)
    try:
        if slices:
            _, _, labels = ax.pie(
                [n for _, n in slices],
                colors=[OUTCOME_COLOURS[o] for o, _ in slices],
                startangle=90,
                counterclock=False,
                autopct=lambda pct: f"{pct:.0f}%" if pct >= 7.0 else "",
                pctdistance=0.65 if len(slices) > 1 else 0.0,
                wedgeprops={"linewidth": 1.0, "edgecolor": "white"},
                textprops={"fontsize": 9, "color": "black"},
            )
            for (outcome, _), label in zip(slices, labels, strict=True):
                if outcome in _DARK:
                    label.set_color("white")
        else:
            ax.text(0.5, 0.5, "no runs", ha="center", va="center", transform=ax.transAxes)
        ax.set_aspect("equal")
        ax.axis("off")
        fig.subplots_adjust(0.02, 0.02, 0.98, 0.98)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", transparent=False, facecolor="white")
        return buf.getvalue()
    finally:
        plt.close(fig)
