"""`cosim ablation DIR`: the ChauffeurNet paper's model-ablation figure, ours beside the paper's.

A row per family (nudge_parked_car, recover_perturbation, slow_car), a column per agent (labelled
by the preset in its weights' sidecar, e.g. "M4"), a pie per cell in the paper's outcome classes
and colours; the paper's published percentages and the difference in points printed under each
of ours. The input-ablation families (ablation_stop_sign, ablation_vehicles) get a table of
outcome counts with the input present and removed. See docs/ablation.md.
"""

from __future__ import annotations

import base64
import json
import re
from collections import Counter
from dataclasses import dataclass
from html import escape
from pathlib import Path
from typing import Any

from cosim.policy.agents import AgentSpec
from cosim.results.record import RunRecord
from cosim.results.results_file import atomic_write_text
from cosim.scenario.families import family_of

FIGURE_FILE = "ablation.png"
PAGE_FILE = "ablation.html"
OTHER = "other"  # any outcome outside a family's paper classes (off_road, timeout, error ...)

# The paper's outcome classes per family, in its slice order; our outcome names.
PAPER_CLASSES: dict[str, tuple[str, ...]] = {
    "nudge_parked_car": ("passes", "collides", "stuck"),
    "recover_perturbation": ("recovers", "stuck"),
    "slow_car": ("slows_down", "collides", "stuck"),
}
CLASS_TITLES = {
    "passes": "Passes",
    "recovers": "Recovers",
    "slows_down": "Slows Down",
    "collides": "Collides",
    "stuck": "Stuck",
    OTHER: "Other",
}
# The paper's colours: "wgreen" for the good outcome, "wblue" for collides, grey for stuck.
CLASS_COLOURS = {
    "passes": "#00c800",
    "recovers": "#00c800",
    "slows_down": "#00c800",
    "collides": "#0078ff",
    "stuck": "#9a9a9a",
    OTHER: "#ff9f1c",
}
# ChauffeurNet (Bansal et al. 2018), the model-ablation figure, percent per class above.
PAPER_PERCENT: dict[str, dict[str, tuple[float, ...]]] = {
    "nudge_parked_car": {
        "M0": (20, 50, 30),
        "M1": (55, 45, 0),
        "M2": (40, 60, 0),
        "M3": (55, 45, 0),
        "M4": (90, 10, 0),
    },
    "recover_perturbation": {
        "M0": (0, 100),
        "M1": (50, 50),
        "M2": (50, 50),
        "M3": (100, 0),
        "M4": (100, 0),
    },
    "slow_car": {
        "M0": (75, 0, 25),
        "M1": (95, 5, 0),
        "M2": (95, 5, 0),
        "M3": (100, 0, 0),
        "M4": (85, 5, 10),
    },
}
INPUT_ABLATION_FAMILIES = ("ablation_stop_sign", "ablation_vehicles")
DIFFERS_POINTS = 20.0  # a class this many points off the paper's is flagged on the page


@dataclass(frozen=True)
class Cell:
    """One pie: our counts and percent per class, the paper's percent (None: no paper column)."""

    family: str
    column: str
    counts: dict[str, int]
    percent: dict[str, float]
    paper: dict[str, float] | None
    other: dict[str, int]  # what the 'other' runs' outcomes were

    @property
    def runs(self) -> int:
        return sum(self.counts.values())

    def diff_points(self) -> dict[str, float] | None:
        """Ours minus the paper's, per class, in percentage points."""
        if self.paper is None:
            return None
        return {c: self.percent[c] - self.paper.get(c, 0.0) for c in self.percent}


@dataclass(frozen=True)
class AblationTable:
    """What the figure and the page draw: cells by (family, column), columns in order."""

    families: tuple[str, ...]
    columns: tuple[str, ...]
    cells: dict[tuple[str, str], Cell]
    input_ablation: dict[tuple[str, str, str], dict[str, int]]  # (family, variant, column)


def preset_label(agent: str) -> str:
    """The preset of a learned agent's weights (`loss.name` in NAME.json beside NAME.pt), else
    the agent label itself (idm, expert ...) or, without a readable sidecar, NAME:FILE."""
    spec = AgentSpec.parse(agent)
    if not spec.weights:
        return agent
    weights = Path(spec.weights)
    sidecar = weights.with_name(weights.name.removesuffix(".pt") + ".json")
    try:
        name = json.loads(sidecar.read_text()).get("loss", {}).get("name")
    except (OSError, ValueError, AttributeError, RecursionError):  # nested past the parser
        name = None
    return str(name) if isinstance(name, str) and name else f"{spec.name}:{weights.name}"


def column_labels(agents: list[str]) -> dict[str, str]:
    """Agent label -> column label; a preset shared by several weights gets the file name."""
    labels = {a: preset_label(a) for a in agents}
    shared = {v for v in labels.values() if list(labels.values()).count(v) > 1}
    for a, v in labels.items():
        if v in shared and AgentSpec.parse(a).weights:
            labels[a] = f"{v} ({Path(AgentSpec.parse(a).weights or '').name})"
    return labels


def _column_order(label: str) -> tuple[int, str]:
    return (0 if re.fullmatch(r"M\d+", label) else 1, label)


def record_family(r: RunRecord) -> str:
    return family_of(str(r["name"]), r.get("family"))


def _variant(r: RunRecord, family: str) -> str:
    """'present' / 'removed' of ablation_stop_sign_present: the scenario name after its family."""
    scenario = str(r.get("scenario") or r["name"]).split("__")[0]
    return scenario[len(family) :].strip("_") or scenario


def build_table(records: list[RunRecord]) -> AblationTable:
    labels = column_labels(sorted({str(r["agent"]) for r in records}))
    by_cell: dict[tuple[str, str], Counter[str]] = {}
    others: dict[tuple[str, str], Counter[str]] = {}
    inputs: dict[tuple[str, str, str], dict[str, int]] = {}
    used: set[str] = set()
    for r in records:
        family, column = record_family(r), labels[str(r["agent"])]
        if family in PAPER_CLASSES:
            cls = r["outcome"] if r["outcome"] in PAPER_CLASSES[family] else OTHER
            by_cell.setdefault((family, column), Counter())[cls] += 1
            if cls == OTHER:
                others.setdefault((family, column), Counter())[r["outcome"]] += 1
            used.add(column)
        elif family in INPUT_ABLATION_FAMILIES:
            key = (family, _variant(r, family), column)
            counts = inputs.setdefault(key, {})
            counts[r["outcome"]] = counts.get(r["outcome"], 0) + 1
            used.add(column)
    cells = {}
    for (family, column), counts in by_cell.items():
        classes = (*PAPER_CLASSES[family], OTHER)
        total = sum(counts.values())
        paper = PAPER_PERCENT[family].get(column)
        cells[(family, column)] = Cell(
            family,
            column,
            {c: counts.get(c, 0) for c in classes},
            {c: 100.0 * counts.get(c, 0) / total for c in classes},
            None if paper is None else dict(zip(PAPER_CLASSES[family], paper, strict=True)),
            dict(sorted(others.get((family, column), Counter()).items())),
        )
    families = tuple(f for f in PAPER_CLASSES if any(k[0] == f for k in cells))
    return AblationTable(
        families,
        tuple(sorted(used, key=_column_order)),
        cells,
        dict(sorted(inputs.items())),
    )


def _numbers(values: dict[str, float], classes: tuple[str, ...], signed: bool = False) -> str:
    fmt = "{:+.0f}" if signed else "{:.0f}"
    return "/".join(fmt.format(values.get(c, 0.0)) for c in classes)


def _shown_classes(table: AblationTable, family: str) -> tuple[str, ...]:
    """The paper's classes, plus 'other' where any of our runs fell outside them."""
    other = any(c.counts.get(OTHER, 0) for (f, _), c in table.cells.items() if f == family)
    return (*PAPER_CLASSES[family], *((OTHER,) if other else ()))


def figure_png(table: AblationTable, dpi: int = 110) -> bytes:
    """The paper's layout as one PNG: pies, our / the paper's percent and the points between."""
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    rows, cols = max(len(table.families), 1), max(len(table.columns), 1)
    fig, axes = plt.subplots(
        rows, cols, figsize=(2.3 * cols + 1.6, 2.9 * rows + 0.6), dpi=dpi, squeeze=False
    )
    try:
        for i, family in enumerate(table.families):
            classes = _shown_classes(table, family)
            key = "/".join(CLASS_TITLES[c] for c in classes)  # the order of the numbers
            axes[i][0].set_ylabel(f"{family.replace('_', ' ')}\n({key})", fontsize=9)
            for j, column in enumerate(table.columns):
                ax = axes[i][j]
                ax.set_xticks([])
                ax.set_yticks([])
                for side in ax.spines.values():
                    side.set_visible(False)
                if i == 0:
                    ax.set_title(column, fontsize=12, fontweight="bold")
                cell = table.cells.get((family, column))
                if cell is None:
                    ax.text(0.5, 0.5, "not run", ha="center", va="center", transform=ax.transAxes)
                    continue
                shown = [c for c in classes if cell.counts.get(c, 0) > 0]
                ax.pie(
                    [cell.counts[c] for c in shown],
                    colors=[CLASS_COLOURS[c] for c in shown],
                    startangle=90,
                    counterclock=False,
                    radius=0.9,
                    center=(0, 0.15),
                    autopct=lambda p: f"{p:.0f}%" if p >= 8 else "",
                    pctdistance=0.62,
                    wedgeprops={"linewidth": 1.0, "edgecolor": "white"},
                    textprops={"fontsize": 8, "color": "white", "fontweight": "bold"},
                )
                ax.set_xlim(-1.1, 1.1)
                ax.set_ylim(-1.45, 1.1)
                ax.set_aspect("equal")
                lines = [f"ours  {_numbers(cell.percent, classes)}  (n={cell.runs})"]
                if cell.other:  # name what 'other' was: an error is no driving result
                    lines.append("other: " + ", ".join(f"{o} {n}" for o, n in cell.other.items()))
                if cell.paper is not None:
                    diff = cell.diff_points() or {}
                    lines.append(f"paper {_numbers(cell.paper, classes)}")
                    lines.append(f"diff  {_numbers(diff, classes, signed=True)} pts")
                ax.text(
                    0.5, 0.02, "\n".join(lines), ha="center", va="bottom",
                    transform=ax.transAxes, fontsize=7.5, family="monospace",
                )  # fmt: skip
        if not table.families:
            axes[0][0].axis("off")
            axes[0][0].text(0.5, 0.5, "no model-ablation families in these results\n(the "
                            "input ablation is in the page's table)", ha="center", va="center",
                            transform=axes[0][0].transAxes)  # fmt: skip
        handles = [
            Patch(color=CLASS_COLOURS[c], label=CLASS_TITLES[c])
            for c in ("passes", "collides", "stuck", OTHER)
        ]
        fig.legend(
            handles=handles,
            labels=["Passes / Recovers / Slows Down", "Collides", "Stuck", "Other"],
            loc="lower center",
            ncol=4,
            fontsize=9,
            frameon=False,
        )
        fig.suptitle(
            "Model ablation: our runs (pies, 'ours') and the paper's percentages", fontsize=11
        )
        fig.tight_layout(rect=(0, 0.05, 1, 0.96))
        buf = io.BytesIO()
        fig.savefig(buf, format="png", facecolor="white")
        return buf.getvalue()
    finally:
        plt.close(fig)


CSS = """
body { font: 14px/1.45 system-ui, sans-serif; margin: 24px auto; max-width: 1180px;
       color: #1d2228; padding: 0 16px; }
h2 { margin-top: 28px; border-bottom: 2px solid #e4e7ea; }
table { border-collapse: collapse; margin: 8px 0; }
th, td { border-bottom: 1px solid #e4e7ea; padding: 4px 10px; text-align: left; }
th { background: #f4f6f8; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
td.differs { background: #fff1d6; } .meta { color: #5c6670; }
img { max-width: 100%; }
"""


def _cell_html(cell: Cell | None, cls: str) -> str:
    if cell is None:
        return '<td class="num">&ndash;</td>'
    ours = f"{cell.percent[cls]:.0f}% ({cell.counts[cls]}/{cell.runs})"
    if cls == OTHER and cell.other:
        ours += "<br><small>" + escape(", ".join(f"{o} {n}" for o, n in cell.other.items()))
        ours += "</small>"
    if cell.paper is None:
        return f'<td class="num">{ours}</td>'
    diff = (cell.diff_points() or {})[cls]
    flag = " differs" if abs(diff) >= DIFFERS_POINTS else ""
    return (
        f'<td class="num{flag}">{ours}<br><small>paper {cell.paper.get(cls, 0.0):.0f}%, '
        f"{diff:+.0f} pts</small></td>"
    )


def _model_table(table: AblationTable) -> str:
    head = "".join(f"<th>{escape(c)}</th>" for c in table.columns)
    rows = []
    for family in table.families:
        for cls in _shown_classes(table, family):
            cells = "".join(_cell_html(table.cells.get((family, c)), cls) for c in table.columns)
            rows.append(
                f"<tr><td>{escape(family)}</td><td>{escape(CLASS_TITLES[cls])}</td>{cells}</tr>"
            )
    return (
        f"<table><tr><th>family</th><th>outcome</th>{head}</tr>{''.join(rows)}</table>"
        f'<p class="meta">Each cell: our share of runs (count / runs), the paper\'s share and '
        f"ours minus the paper's in points; shaded where they differ by {DIFFERS_POINTS:.0f} "
        "points or more. 'Other': outcomes outside the paper's classes (off road, timeout, "
        "error). Paper columns exist for M0..M4 only.</p>"
    )


def _input_table(table: AblationTable) -> str:
    if not table.input_ablation:
        return ""
    columns = sorted({k[2] for k in table.input_ablation}, key=_column_order)
    head = "".join(f"<th>{escape(c)}</th>" for c in columns)
    rows = []
    for family, variant in sorted({(k[0], k[1]) for k in table.input_ablation}):
        cells = []
        for column in columns:
            counts = table.input_ablation.get((family, variant, column), {})
            shown = ", ".join(f"{escape(o)} {n}" for o, n in sorted(counts.items()))
            cells.append(f"<td>{shown or '&ndash;'}</td>")
        rows.append(f"<tr><td>{escape(family)}</td><td>{escape(variant)}</td>{''.join(cells)}</tr>")
    return (
        "<h2>Input ablation</h2><p>The same world with the causal input present and removed "
        "from what the model sees (never from the world): with it present the model should stop, "
        "with it removed it should not.</p>"
        f"<table><tr><th>family</th><th>input</th>{head}</tr>{''.join(rows)}</table>"
    )


def render_page(table: AblationTable, png: bytes, source: str) -> str:
    image = base64.b64encode(png).decode("ascii")
    return (
        '<!DOCTYPE html><html lang="en"><head><meta charset="utf-8">'
        f"<title>cosim model ablation</title><style>{CSS}</style></head><body>"
        "<h1>Model ablation</h1>"
        f'<p class="meta">from {escape(source)} &middot; paper: ChauffeurNet (Bansal et al. '
        "2018), model-ablation figure</p>"
        f'<img alt="model ablation pies, ours against the paper" '
        f'src="data:image/png;base64,{image}">'
        "<h2>Ours beside the paper's</h2>" + _model_table(table) + _input_table(table) + "</body>"
        "</html>\n"
    )


def write_ablation(out_dir: Path, doc: dict[str, Any], source: Path) -> tuple[Path, Path]:
    """Write out_dir/ablation.png and out_dir/ablation.html; ConfigError without family rows."""
    from cosim.scenario.tomlschema import ConfigError

    table = build_table(list(doc.get("results") or []))
    if not table.cells and not table.input_ablation:
        found = sorted({record_family(r) for r in doc.get("results") or []})
        wanted = ", ".join((*PAPER_CLASSES, *INPUT_ABLATION_FAMILIES))
        raise ConfigError(
            f"{source}: no records of the ablation families ({wanted}); "
            f"found {', '.join(found) or 'no records'}"
        )
    png = figure_png(table)
    png_path, page_path = out_dir / FIGURE_FILE, out_dir / PAGE_FILE
    tmp = png_path.with_name(f".{png_path.name}.tmp")
    tmp.write_bytes(png)
    tmp.replace(png_path)  # never a half-written figure
    atomic_write_text(page_path, render_page(table, png, str(source)))
    return png_path, page_path
