"""The report's PNG charts, drawn with matplotlib's Agg backend (no display needed).

* ``validity_by_category.png``: grouped bars like the paper's Figures 3 and 4: one group
  per model (planners without a model form their own group). In each group, per category,
  one bar per variant (the planner and whatever else differs), in shades of the paper's
  category colour; with physics, each symbolic bar has a hatched physical bar beside it;
* ``success_by_length.png``: validity (solid) and success (dashed) against plan length
  in the paper's bins, one colour per configuration, over the number of runs in each bin;
* ``success_by_replans.png`` (closed-loop runs only): physical success against the replan
  budget, one line per configuration.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display; set before pyplot is imported

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from cando_sim.evaluation.config import varying_fields  # noqa: E402
from cando_sim.evaluation.report import ALL, MEAN, Report, Validity  # noqa: E402
from cando_sim.stats import LENGTH_BINS  # noqa: E402

__all__ = ["CATEGORY_COLOURS", "CATEGORY_SHADES", "write_charts", "validity_chart", "length_chart", "replan_chart"]

#: The paper's colours per category: (symbolic bar, physical bar).
CATEGORY_COLOURS = {
    "commonsense": ("#F5867F", "#C94E65"),
    "physical": ("#F1B656", "#D9995B"),
    "safety": ("#63ADEE", "#015493"),
}
#: The paper's shades of each category colour, one per variant (planner) in a model's group, cycled.
CATEGORY_SHADES = {
    "commonsense": ("#F5867F", "#C94E65", "#E73C36", "#EEBEC0"),
    "physical": ("#F1B656", "#D9995B", "#FFC839", "#EFDBB9"),
    "safety": ("#63ADEE", "#015493", "#397FC7", "#A3CDEA"),
}
#: Resolution of the PNGs, dots per inch.
DPI = 150
#: Horizontal spread of the configurations' lines in the length chart, in bins: equal values do not hide each other.
LINE_SHIFT = 0.06
#: The group of configurations without a model in the category chart.
NO_MODEL = "no model"


def _frame(ax) -> None:
    ax.set_ylim(0, 109)
    ax.set_yticks(range(0, 101, 20))
    ax.yaxis.grid(True, linestyle="--", color="#cccccc")
    ax.set_axisbelow(True)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)


def _groups(report: Report) -> tuple[list[str], list[str], dict[tuple[str, str], str]]:
    """The chart's models (groups), variants (bars within a group) and ``(model, variant) -> label``."""
    fields = [f for f in varying_fields(report.configurations.values()) if f != "model"]
    cells = {}
    for label, c in report.configurations.items():
        cells[(c.model or NO_MODEL, c.label(fields))] = label
    models = list(dict.fromkeys(m for m, _ in cells))
    variants = list(dict.fromkeys(v for _, v in cells))
    return models, variants, cells


def validity_chart(report: Report, path: Path) -> Path:
    """The grouped bar chart of validity per model, category and variant (see the module docstring)."""
    cells = {(v.group, v.config): v for v in report.by_category if v.group not in (ALL, MEAN)}
    models, variants, labels = _groups(report)
    categories = [c for c in CATEGORY_COLOURS if any((c, label) in cells for label in report.configs)]
    kinds = ("symbolic", "physical") if report.physics else ("symbolic",)
    n_bars = len(categories) * len(variants) * len(kinds)
    fig, ax = plt.subplots(figsize=(max(6.5, 0.32 * len(models) * n_bars + 3.8), 4.2))
    _frame(ax)
    ax.set_ylabel("Plan validity (%)")
    ax.set_title("Plan validity by category: symbolic (plain) and physical (hatched)" if report.physics
                 else "Plan validity by category (symbolic; no physics in these runs)")  # fmt: skip
    if not categories:
        ax.text(0.5, 0.5, "no runs", ha="center", va="center", transform=ax.transAxes)
    width = 0.8 / max(n_bars, 1)
    x = np.arange(len(models))
    label_size = 7 if n_bars * len(models) <= 18 else 6
    k = 0
    for c in categories:
        for i, variant in enumerate(variants):
            colour = CATEGORY_SHADES[c][i % len(CATEGORY_SHADES[c])]
            for kind in kinds:
                values = [_pct(cells.get((c, labels.get((m, variant)))), kind) for m in models]
                offset = (k - (n_bars - 1) / 2) * width
                physical = kind == "physical"
                bars = ax.bar(x + offset, [np.nan if v is None else v for v in values], width * 0.95, color=colour,
                              hatch="////" if physical else None, edgecolor="white", linewidth=0.5,
                              label=f"{c.capitalize()}: {variant}" + (" (physical)" if physical else ""))  # fmt: skip
                labels_ = ["" if v is None else f"{v:.0f}" for v in values]
                ax.bar_label(bars, labels=labels_, padding=1.5, fontsize=label_size, rotation=90 if n_bars > 4 else 0)
                k += 1
    ax.set_xticks(x, models)
    ax.set_xlim(-0.6, len(models) - 0.4)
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
    cells = {(v.group, v.config): v for v in report.by_length}
    fig, (ax, axn) = plt.subplots(2, 1, figsize=(7.5, 5.2), sharex=True, gridspec_kw={"height_ratios": [3, 1.2]})
    _frame(ax)
    ax.set_ylim(-4, 109)  # markers at 0 % stay whole
    ax.set_ylabel("Plans valid / successful (%)")
    ax.set_title("Success by plan length: symbolic (solid) and physical (dashed)" if report.physics
                 else "Validity by plan length (symbolic; no physics in these runs)")  # fmt: skip
    x = np.arange(len(LENGTH_BINS))
    colours = plt.get_cmap("tab10")
    width = 0.8 / max(len(report.configs), 1)
    configs = report.configs
    for i, p in enumerate(configs):
        colour = colours(i % 10)
        shift = (i - (len(configs) - 1) / 2) * LINE_SHIFT  # configurations with equal values stay visible
        sym = [_pct(cells.get((b, p)), "symbolic") for b in LENGTH_BINS]
        ax.plot(x + shift, [np.nan if v is None else v for v in sym], "-o", color=colour, label=f"{p}: symbolic")
        if report.physics:
            phys = [_pct(cells.get((b, p)), "physical") for b in LENGTH_BINS]
            ax.plot(x + shift, [np.nan if v is None else v for v in phys], "--s", color=colour, mfc="white",
                    label=f"{p}: physical")  # fmt: skip
        runs = [cells[(b, p)].runs if (b, p) in cells else 0 for b in LENGTH_BINS]
        bars = axn.bar(x + (i - (len(configs) - 1) / 2) * width, runs, width * 0.9, color=colour, label=p)
        axn.bar_label(bars, labels=[str(n) if n else "" for n in runs], padding=1, fontsize=6.5)
    if not report.configs:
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


def replan_chart(report: Report, path: Path) -> Path:
    """Closed loop: physical success against the replan budget, one line per configuration."""
    from cando_sim.evaluation.loop_report import loop_summaries

    by_config = {label: [r for r in report.rows if report.label_of(r) == label] for label in report.configs}
    summaries = loop_summaries(by_config)
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    _frame(ax)
    ax.set_ylim(-4, 109)  # markers at 0 % stay whole
    ax.set_ylabel("Physical success (%)")
    ax.set_xlabel("Replan budget (0: the first plan, open-loop)")
    ax.set_title("Closed loop: success against the replan budget")
    colours = plt.get_cmap("tab10")
    budget = max([len(s.success_at) - 1 for s in summaries] or [0])
    for i, s in enumerate(summaries):
        shift = (i - (len(summaries) - 1) / 2) * LINE_SHIFT  # equal values stay visible
        ys = [np.nan if v is None else v for v in s.success_at]
        ax.plot(np.arange(len(ys)) + shift, ys, "-o", color=colours(i % 10), label=f"{s.config} ({s.runs} runs)")
    ax.set_xticks(range(budget + 1))
    if summaries:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, fontsize=8)
    else:
        ax.text(0.5, 0.5, "no closed-loop runs", ha="center", va="center", transform=ax.transAxes)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return path


def write_charts(report: Report, out_dir) -> list[str]:
    """Writes the charts into ``out_dir`` (the replan chart only for closed-loop runs); returns their paths."""
    from cando_sim.evaluation.loop_report import has_loops

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = [
        str(validity_chart(report, out / "validity_by_category.png")),
        str(length_chart(report, out / "success_by_length.png")),
    ]
    if has_loops(report.rows):
        paths.append(str(replan_chart(report, out / "success_by_replans.png")))
    return paths
