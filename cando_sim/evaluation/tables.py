"""The report's tables as rows (shared by Markdown and HTML), and the files: ``report.md``, ``report.json``, CSVs.

Each ``*_table`` function returns ``(header, rows)``. Validity cells read ``75.0 ±12.3``:
the rate, and half the width of its 95 % bootstrap interval (``report.json`` and the CSVs
have the interval itself, ``[low, high]``).
"""

from __future__ import annotations

import csv
import dataclasses
import json
from collections.abc import Iterable, Sequence
from pathlib import Path

from cando_sim.evaluation.config import FIELDS
from cando_sim.evaluation.report import ALL, MEAN, Agreement, Comparison, Report, Validity, brief
from cando_sim.evaluation.store import RunRow

__all__ = [
    "AVERAGES_NOTE",
    "pct_ci",
    "validity_table",
    "length_table",
    "config_table",
    "comparison_table",
    "failure_table",
    "taxonomy_table",
    "taxonomy_details_table",
    "diagnostics_tables",
    "markdown",
    "write_tables",
]

#: What the two summary rows mean, said under every validity table.
AVERAGES_NOTE = (
    f"`{ALL}`: every run, so categories weigh by their samples. `{MEAN}`: the mean of the category rates, "
    "as the paper averages (its Tables 2 and 3). `±` is half the width of the 95 % bootstrap interval over "
    "scenes (and seeds); report.json has the interval, `[low, high]`."
)
_GROUP_NAMES = {MEAN: "mean (paper's average)"}


def _fmt(x) -> str:
    if x is None:
        return "-"
    if isinstance(x, float):
        return f"{x:.1f}"
    return str(x)


def pct_ci(pct: float | None, ci: tuple[float, float] | None) -> str | None:
    """``75.0 ±12.3``: a rate and half its interval's width; None without a rate."""
    if pct is None:
        return None
    return f"{pct:.1f}" if ci is None else f"{pct:.1f} ±{(ci[1] - ci[0]) / 2:.1f}"


def validity_table(table: Sequence[Validity], configs: Sequence[str], physics: bool, label: str):
    """A validity table pivoted like the paper's figures: one row per group, symbolic and
    physical % (with ``±``) side by side for each configuration. Returns ``(header, rows)``."""
    header = [label, "runs"]
    for c in configs:
        header += [f"{c} symbolic %"] + ([f"{c} physical %"] if physics else [])
    cells = {(v.group, v.config): v for v in table}
    rows = []
    for g in dict.fromkeys(v.group for v in table):
        row = [_GROUP_NAMES.get(g, g), max(cells[(g, c)].runs for c in configs) or None]
        for c in configs:
            v = cells[(g, c)]
            row += [pct_ci(v.symbolic_pct, v.symbolic_ci)] + ([pct_ci(v.physical_pct, v.physical_ci)] if physics
                                                              else [])  # fmt: skip
        rows.append(row)
    return header, rows


def length_table(report: Report) -> tuple[list[str], list[list]]:
    """Validity and success per plan-length bin, pivoted like :func:`validity_table`."""
    return validity_table(report.by_length, report.configs, report.physics, "plan length")


def config_table(report: Report) -> tuple[list[str], list[list]]:
    """One row per configuration: its fields, its runs, and the versions that judged them."""
    header = ["configuration", *FIELDS, "runs", "cando-sim", "commit", "physics", "domain"]
    rows = []
    runs = {d.config: d.runs for d in report.diagnostics}
    for label in report.configs:
        c = report.configurations[label]
        vs = report.versions.get(label, ())
        joined = [", ".join(dict.fromkeys(str(v[k]) for v in vs)) or None
                  for k in ("cando_sim", "commit", "physics_version", "domain_version")]  # fmt: skip
        rows.append([label, c.model or "-", c.planner, c.guidance, c.images, c.goals, c.robot, runs.get(label),
                     *joined])  # fmt: skip
    return header, rows


def comparison_table(report: Report) -> tuple[list[str], list[list]]:
    """The paired tests: one row per pair of configurations and verdict."""
    header = ["A", "B", "differs in", "verdict", "pairs", "A %", "B %", "only A", "only B", "McNemar p"]
    return header, [[c.a, c.b, c.field, c.verdict, c.pairs, c.a_pct, c.b_pct, c.only_a, c.only_b,
                     f"{c.p_value:.3g}"] for c in report.comparisons]  # fmt: skip


def failure_table(report: Report) -> tuple[list[str], list[list]]:
    """Failure counts: one row per type, one column per configuration (physical: ``count (of valid plans)``)."""
    header = ["kind", "type", *report.configs, "all"]
    by = {(f.kind, f.type, f.config): f for f in report.failures}
    rows = []
    for k, t in dict.fromkeys((f.kind, f.type) for f in report.failures):
        fs = [by[(k, t, c)] for c in report.configs]
        if k == "physical":
            cells = [f"{f.count} ({f.of_valid})" for f in fs]
            total = f"{sum(f.count for f in fs)} ({sum(f.of_valid for f in fs)})"
        else:
            cells, total = [f.count for f in fs], sum(f.count for f in fs)
        rows.append([k, t, *cells, total])
    return header, rows


def taxonomy_table(report: Report) -> tuple[list[str], list[list]]:
    """Invalid plans by kind: one row per kind, ``count (% of judged runs)`` per configuration."""
    by = {(t.config, t.kind): t for t in report.taxonomy}
    kinds = list(dict.fromkeys(t.kind for t in sorted(report.taxonomy, key=lambda t: _KIND_ORDER[t.kind])))
    rows = []
    for kind in kinds:
        cells = [f"{by[(c, kind)].count} ({_fmt(by[(c, kind)].pct)} %)" if (c, kind) in by else "0"
                 for c in report.configs]  # fmt: skip
        rows.append([kind, *cells])
    return ["kind", *report.configs], rows


def taxonomy_details_table(report: Report) -> tuple[list[str], list[list]]:
    """The most frequent details of each kind: hallucinated names, failed preconditions, missing facts."""
    rows = [[t.config, t.kind, detail, n] for t in report.taxonomy for detail, n in t.top]
    return ["configuration", "kind", "detail", "runs"], rows


def diagnostics_tables(report: Report) -> dict[str, tuple[list[str], list[list]]]:
    """Partial credit, state prediction, engine use and cost, one row per configuration (tables with data only)."""
    ds = report.diagnostics
    out = {
        "Partial credit: goal progress (%)": (
            ["configuration", "runs", "runs with goal changes", "symbolic progress %", "physical progress %"],
            [[d.config, d.runs, d.progress_runs, d.goal_progress_symbolic, d.goal_progress_physical] for d in ds],
        ),
    }
    states = [d for d in ds if d.state_runs]
    if states:
        out["State prediction (NeuroGround): predicted facts against the truth (%)"] = (
            ["configuration", "runs with states", "initial precision", "initial recall", "initial F1",
             "initial exact", "goal precision", "goal recall", "goal F1", "goal exact"],
            [[d.config, d.state_runs, d.initial_precision, d.initial_recall, d.initial_f1, d.initial_exact_pct,
              d.goal_precision, d.goal_recall, d.goal_f1, d.goal_exact_pct] for d in states],
        )  # fmt: skip
    engine = [d for d in ds if d.engine_runs]
    if engine:
        out["Engine use (NeuroGround)"] = (
            ["configuration", "runs", "engine plan used %"],
            [[d.config, d.engine_runs, d.engine_used_pct] for d in engine],
        )
    cost = [d for d in ds if d.model_calls is not None]
    if cost:
        out["Model calls and tokens"] = (
            ["configuration", "scenes", "calls", "cached", "tokens in", "tokens out", "calls / scene",
             "tokens in / scene", "tokens out / scene", "cost $"],
            [[d.config, d.scenes, d.model_calls, d.cached_calls, d.tokens_in, d.tokens_out, d.calls_per_scene,
              d.tokens_in_per_scene, d.tokens_out_per_scene,
              None if d.cost_usd is None else f"{d.cost_usd:.4f}"] for d in cost],
        )  # fmt: skip
    return out


_KIND_ORDER = {k: i for i, k in enumerate(("unparseable", "no plan", "acted in a refusal scene", "unknown name",
                                           "wrong arity", "inapplicable action", "goal not reached"))}  # fmt: skip


def _md_table(header: Sequence[str], rows: Iterable[Sequence]) -> list[str]:
    """A Markdown table; columns of numbers are right-aligned."""
    rows = [list(r) for r in rows]
    numeric = [
        bool(rows) and all(r[i] is None or isinstance(r[i], int | float) for r in rows) for i in range(len(header))
    ]
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---:" if n else "---" for n in numeric) + "|"]
    out += ["| " + " | ".join(_fmt(x).replace("|", "\\|") for x in r) + " |" for r in rows]
    return out


def markdown(report: Report, sections: Sequence = ()) -> str:
    """The report as Markdown; ``sections`` (:class:`~.report.Section`) come first."""
    ok = sum(r.status == "ok" for r in report.rows)
    lines = [
        "# cando-sim evaluation report",
        "",
        f"Stores `{report.store}`: {len(report.rows)} runs ({ok} judged, {len(report.errors)} errors or timeouts) "
        f"of {len(report.configs)} configurations; seeds {', '.join(map(str, report.seeds))}; "
        f"physics {'on' if report.physics else 'off'}. Generated {report.generated_at}.",
        "",
        "Validity is the symbolic verdict (the paper's metric); success is the physical verdict, judged from "
        "the final poses. A run that raised or timed out fails each verdict it did not reach.",
        "",
        *[f"Note: {n}" for n in report.notes],
    ]
    for sec in sections:
        lines += [f"## {sec.title}", "", sec.note, "", *_md_table(sec.header, sec.rows), ""]
    lines += [
        "## Configurations",
        "",
        *_md_table(*config_table(report)),
        "",
        "## Plan validity by category (%)",
        "",
        AVERAGES_NOTE,
        "",
        *_md_table(*validity_table(report.by_category, report.configs, report.physics, "category")),
        "",
        "## Plan validity by aspect (%)",
        "",
        *_md_table(*validity_table(report.by_aspect, report.configs, report.physics, "aspect")),
        "",
        "## Success by plan length (%), in the paper's bins",
        "",
        "Runs with a plan, binned by its length (`done()` counts); `runs` is the most runs of any configuration "
        "in the bin.",
        "",
        *_md_table(*length_table(report)),
        "",
    ]
    if report.comparisons:
        lines += ["## Paired comparisons", "",
                  "Configurations that differ in one field, on the (scene, seed) pairs both ran: the exact McNemar "
                  "test on the discordant pairs.", "", *_md_table(*comparison_table(report)), ""]  # fmt: skip
    lines += ["## Error taxonomy of invalid plans", ""]
    if report.taxonomy:
        lines += [*_md_table(*taxonomy_table(report)), "", "Most frequent details:", "",
                  *_md_table(*taxonomy_details_table(report)), ""]  # fmt: skip
    else:
        lines += ["No invalid plans.", ""]
    for title, table in diagnostics_tables(report).items():
        lines += [f"## {title}", "", *_md_table(*table), ""]
    if report.physics:
        lines += ["## Symbolic x physical agreement", ""]
        for a in report.agreement:
            lines += [f"**{a.config}**: both verdicts agree on {_fmt(a.agreement_pct)} % of {a.judged} judged runs"
                      + (f" ({a.not_judged} not judged)" if a.not_judged else ""), ""]  # fmt: skip
            lines += _md_table(
                ["", "physical success", "physical failure"],
                [["symbolic valid", a.valid_success, a.valid_failure],
                 ["symbolic invalid", a.invalid_success, a.invalid_failure]],
            )  # fmt: skip
            lines.append("")
    lines += ["## Failures by type", ""]
    if report.failures:
        if report.physics:
            lines += ["Physical failures read `count (of them, symbolically valid plans)`.", ""]
        lines += [*_md_table(*failure_table(report)), ""]
    else:
        lines += ["No failures.", ""]
    if report.physics:
        lines += ["## Where physics disagrees with symbols", ""]
        if report.disagreements:
            lines += _md_table(
                ["scene", "configuration", "seed", "symbolic", "physical", "failure", "divergence", "detail"],
                [[r.scene, report.label_of(r), r.seed, "valid" if r.symbolic_valid else "invalid",
                  "success" if r.physical_success else "failure", r.physical_failure,
                  f"step {r.divergence_step}: {r.divergence_action}" if r.divergence_step is not None else None,
                  r.physical_detail] for r in report.disagreements],
            )  # fmt: skip
        else:
            lines.append("None: every judged run has the same verdict in physics as in symbols.")
        lines.append("")
    if report.errors:
        lines += ["## Run errors", ""]
        lines += _md_table(["scene", "configuration", "seed", "status", "error"],
                           [[r.scene, report.label_of(r), r.seed, r.status, r.error]
                            for r in report.errors])  # fmt: skip
        lines.append("")
    return "\n".join(lines)


def _write_csv(path: Path, header: Sequence[str], rows: Iterable[Sequence]) -> str:
    with path.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return str(path)


def _keyed_csv(path: Path, report: Report, items: Sequence, label: str | None = None) -> str:
    """A long-format CSV of dataclass rows, each keyed by its configuration's fields."""
    dicts = [report.keyed(x.config) | x.to_dict() for x in items]
    for d in dicts:
        for k in [k for k, v in d.items() if k.endswith("_ci")]:
            ci = d.pop(k)
            d[f"{k}_low"], d[f"{k}_high"] = (ci[0], ci[1]) if ci else (None, None)
        if label is not None:
            d[label] = d.pop("group")
        d.pop("top", None)
    header = list(dicts[0]) if dicts else ["config", *FIELDS]
    return _write_csv(path, header, [[d.get(k) for k in header] for d in dicts])


def write_tables(report: Report, out: Path, *, sections: Sequence = ()) -> tuple[str, str, tuple[str, ...]]:
    """Writes ``report.md``, ``report.json`` and the CSV tables into ``out``; returns their paths."""
    out.mkdir(parents=True, exist_ok=True)
    md = out / "report.md"
    md.write_text(markdown(report, sections), encoding="utf-8")
    js = out / "report.json"
    data = report.to_dict()
    if sections:
        data["sections"] = [{"title": s.title, "note": s.note, "rows": [dict(zip(s.header, r, strict=True))
                                                                       for r in s.rows]} for s in sections]  # fmt: skip
    js.write_text(json.dumps(data, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    csvs = [
        _keyed_csv(out / "validity_by_category.csv", report, report.by_category, "category"),
        _keyed_csv(out / "validity_by_aspect.csv", report, report.by_aspect, "aspect"),
        _keyed_csv(out / "success_by_length.csv", report, report.by_length, "plan_length"),
        _keyed_csv(out / "failures.csv", report, report.failures),
        _keyed_csv(out / "taxonomy.csv", report, report.taxonomy),
        _keyed_csv(out / "diagnostics.csv", report, report.diagnostics),
        _write_csv(out / "comparisons.csv", [f.name for f in dataclasses.fields(Comparison)],
                   [list(c.to_dict().values()) for c in report.comparisons]),
    ]  # fmt: skip
    if report.physics:
        fields = [f.name for f in dataclasses.fields(Agreement)]
        csvs.append(
            _write_csv(
                out / "agreement.csv",
                [*fields, "judged", "agreement_pct"],
                [[*dataclasses.astuple(a), a.judged, a.agreement_pct] for a in report.agreement],
            )
        )
        keys = list(brief(report.rows[0])) if report.rows else []
        csvs.append(_write_csv(out / "disagreements.csv", keys, [list(brief(r).values()) for r in
                                                                 report.disagreements]))  # fmt: skip
    fields = [f.name for f in dataclasses.fields(RunRow)]
    csvs.append(_write_csv(out / "runs.csv", fields, [dataclasses.astuple(r) for r in report.rows]))
    return str(md), str(js), tuple(csvs)
