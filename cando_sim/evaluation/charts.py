"""The report's PNG charts, drawn with matplotlib's Agg backend (no display needed).

* ``validity_by_category.png``: grouped bars like the paper's main figure: one group per
  planner, and in it, per category, the symbolic validity (plain bar) beside the
  physical success (hatched, darker), in the paper's colours;
* ``success_by_length.png``: validity (solid) and success (dashed) against plan length
  in the paper's bins, one colour per planner, over the number of runs in each bin.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display; set before pyplot is imported

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from cando_sim.evaluation.report import ALL, Report, Validity  # noqa: E402
from cando_sim.stats import LENGTH_BINS  # noqa: E402

__all__ = ["CATEGORY_COLOURS", "write_charts", "validity_chart", "length_chart"]

#: The paper's colours per category: (symbolic bar, physical bar).
CATEGORY_COLOURS = {
    "commonsense": ("#F5867F", "#C94E65"),
    "physical": ("#F1B656", "#D9995B"),
    "safety": ("#63ADEE", "#015493"),
}
#: Resolution of the PNGs, dots per inch.
DPI = 150
#: Horizontal spread of the planners' lines in the length chart, in bins: equal values do not hide each other.
LINE_SHIFT = 0.06


def _frame(ax) -> None:
    ax.set_ylim(0, 109)
    ax.set_yticks(range(0, 101, 20))
    ax.yaxis.grid(True, linestyle="--", color="#cccccc")
    ax.set_axisbelow(True)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)


def validity_chart(report: Report, path: Path) -> Path:
    """The grouped bar chart of validity per category and planner (see the module docstring)."""
    cells = {(v.group, v.planner): v for v in report.by_category if v.group != ALL}
    categories = [c for c in CATEGORY_COLOURS if any((c, p) in cells for p in report.planners)]
    kinds = ("symbolic", "physical") if report.physics else ("symbolic",)
    n_bars = len(categories) * len(kinds)
    fig, ax = plt.subplots(figsize=(max(6.5, 1.25 * len(report.planners) * n_bars / 3 + 3.8), 4.2))
    _frame(ax)
    ax.set_ylabel("Plan validity (%)")
    ax.set_title("Plan validity by category: symbolic (plain) and physical (hatched)" if report.physics
                 else "Plan validity by category (symbolic; no physics in this store)")  # fmt: skip
    if not categories:
        ax.text(0.5, 0.5, "no runs", ha="center", va="center", transform=ax.transAxes)
    width = 0.8 / max(n_bars, 1)
    x = np.arange(len(report.planners))
    label_size = 7 if n_bars * len(report.planners) <= 18 else 6
    k = 0
    for c in categories:
        for kind in kinds:
            values = [_pct(cells.get((c, p)), kind) for p in report.planners]
            offset = (k - (n_bars - 1) / 2) * width
            bars = ax.bar(x + offset, [np.nan if v is None else v for v in values], width * 0.95,
                          color=CATEGORY_COLOURS[c][kind == "physical"], hatch="////" if kind == "physical" else None,
                          edgecolor="white", linewidth=0.5, label=f"{c.capitalize()}: {kind}")  # fmt: skip
            labels = ["" if v is None else f"{v:.0f}" for v in values]
            ax.bar_label(bars, labels=labels, padding=1.5, fontsize=label_size, rotation=90 if n_bars > 4 else 0)
            k += 1
    ax.set_xticks(x, report.planners)
    ax.set_xlim(-0.6, len(report.planners) - 0.4)
    if categories:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI, bbox_inches="tight")  # the title and the outside legend stay whole
    plt.close(fig)
    return path


def _pct(v: Validity | None, kind: str) -> float | None:
    if v is None or v.runs == 0:
        return None
    return v.symbolic_pct if kind == "symbolic" else v.physical_pct


def length_chart(report: Report, path: Path) -> Path:
    """Validity and success against plan length (the paper's bins), over the runs per bin."""
    cells = {(v.group, v.planner): v for v in report.by_length}
    fig, (ax, axn) = plt.subplots(2, 1, figsize=(7.5, 5.2), sharex=True, gridspec_kw={"height_ratios": [3, 1.2]})
    _frame(ax)
    ax.set_ylim(-4, 109)  # markers at 0 % stay whole
    ax.set_ylabel("Plans valid / successful (%)")
    ax.set_title("Success by plan length: symbolic (solid) and physical (dashed)" if report.physics
                 else "Validity by plan length (symbolic; no physics in this store)")  # fmt: skip
    x = np.arange(len(LENGTH_BINS))
    colours = plt.get_cmap("tab10")
    width = 0.8 / max(len(report.planners), 1)
    for i, p in enumerate(report.planners):
        colour = colours(i % 10)
        shift = (i - (len(report.planners) - 1) / 2) * LINE_SHIFT  # planners with equal values stay visible
        sym = [_pct(cells.get((b, p)), "symbolic") for b in LENGTH_BINS]
        ax.plot(x + shift, [np.nan if v is None else v for v in sym], "-o", color=colour, label=f"{p}: symbolic")
        if report.physics:
            phys = [_pct(cells.get((b, p)), "physical") for b in LENGTH_BINS]
            ax.plot(x + shift, [np.nan if v is None else v for v in phys], "--s", color=colour, mfc="white",
                    label=f"{p}: physical")  # fmt: skip
        runs = [cells[(b, p)].runs if (b, p) in cells else 0 for b in LENGTH_BINS]
        bars = axn.bar(x + (i - (len(report.planners) - 1) / 2) * width, runs, width * 0.9, color=colour, label=p)
        axn.bar_label(bars, labels=[str(n) if n else "" for n in runs], padding=1, fontsize=6.5)
    if not report.planners:
        ax.text(0.5, 0.5, "no runs", ha="center", va="center", transform=ax.transAxes)
    else:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, fontsize=8)
    axn.set_ylabel("runs")
    axn.yaxis.set_major_locator(MaxNLocator(integer=True))
    axn.set_ylim(0, max([1] + [v.runs for v in report.by_length]) * 1.3)
    for side in ("top", "right"):
        axn.spines[side].set_visible(False)
    axn.set_xticks(x, LENGTH_BINS)
    axn.set_xlabel("Number of actions (done() included)")
    fig.tight_layout()
    fig.savefig(path, dpi=DPI, bbox_inches="tight")  # the title and the outside legend stay whole
    plt.close(fig)
    return path


def write_charts(report: Report, out_dir) -> list[str]:
    """Writes both charts into ``out_dir``; returns their paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    return [
        str(validity_chart(report, out / "validity_by_category.png")),
        str(length_chart(report, out / "success_by_length.png")),
    ]
