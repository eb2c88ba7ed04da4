"""The report's tables, computed from a store's rows, and written as Markdown, CSV and JSON.

Every rate is over runs (scene x seed) of one planner. A run that raised or timed out
fails each verdict it did not reach (a plan validated before physics raised keeps its
symbolic verdict) and is listed under the run errors, so a planner is never flattered by
its crashes. Validity is the symbolic verdict (the paper's metric); success is the
physical verdict, judged from the final poses.

Tables (see :func:`build_report`):

  * validity per category and per aspect: symbolic % and physical % side by side, one
    pair of columns per planner, like the paper's per-category figures;
  * the symbolic x physical agreement matrix, per planner;
  * failure counts by type: the physical failure (drop, slip, topple, collision,
    unreachable, timeout, instability, goal, no plan), with how many of them hit
    symbolically valid plans, the symbolic failure (no plan, inapplicable action, goal
    not met) and the run errors;
  * validity and success by plan length, in the paper's bins (``done()`` counts);
  * every run where physics and symbols disagree, with the divergence step and why.
"""

from __future__ import annotations

import collections
import csv
import dataclasses
import json
import os
import re
from collections.abc import Iterable, Sequence
from pathlib import Path

from cando_sim.evaluation.store import ResultStore, RunRow, utc_now
from cando_sim.scene import ASPECTS, Category
from cando_sim.stats import LENGTH_BINS, length_bin

__all__ = [
    "ALL",
    "Validity",
    "Agreement",
    "FailureCount",
    "Report",
    "ReportFiles",
    "build_report",
    "natural_key",
    "write_report",
    "markdown",
]

#: The group name of the whole set in the per-category tables.
ALL = "all"
_CATEGORY_ORDER = tuple(c.value for c in Category)
_ASPECT_ORDER = tuple(f"{c.value}/{a}" for c in Category for a in sorted(ASPECTS[c]))


def natural_key(scene_id: str) -> tuple:
    """Sorts ``cando/2`` before ``cando/10``."""
    return tuple(int(t) if t.isdigit() else t for t in re.split(r"(\d+)", scene_id))


def _pct(k: int, n: int) -> float | None:
    return round(100 * k / n, 1) if n else None


@dataclasses.dataclass(frozen=True)
class Validity:
    """Symbolic validity and physical success of one planner on one group of runs.

    Attributes:
        group: a category, ``category/aspect``, a plan-length bin, or ``all``.
        planner: the planner.
        runs: runs in the group (scene x seed).
        symbolic_valid: runs with a symbolically valid plan.
        physical_success: runs that succeeded physically; None without physics.
        errors: runs that raised or timed out (counted as failures).
    """

    group: str
    planner: str
    runs: int
    symbolic_valid: int
    physical_success: int | None
    errors: int

    @property
    def symbolic_pct(self) -> float | None:
        return _pct(self.symbolic_valid, self.runs)

    @property
    def physical_pct(self) -> float | None:
        return None if self.physical_success is None else _pct(self.physical_success, self.runs)

    def to_dict(self) -> dict:
        return dataclasses.asdict(self) | {"symbolic_pct": self.symbolic_pct, "physical_pct": self.physical_pct}


@dataclasses.dataclass(frozen=True)
class Agreement:
    """The symbolic x physical matrix of one planner (or ``all``): run counts.

    ``not_judged`` runs raised or timed out before both verdicts were in.
    """

    planner: str
    valid_success: int
    valid_failure: int
    invalid_success: int
    invalid_failure: int
    not_judged: int

    @property
    def judged(self) -> int:
        return self.valid_success + self.valid_failure + self.invalid_success + self.invalid_failure

    @property
    def agreement_pct(self) -> float | None:
        """Runs where both verdicts agree (valid and success, or invalid and failure), % of judged."""
        return _pct(self.valid_success + self.invalid_failure, self.judged)

    def to_dict(self) -> dict:
        return dataclasses.asdict(self) | {"judged": self.judged, "agreement_pct": self.agreement_pct}


@dataclasses.dataclass(frozen=True)
class FailureCount:
    """How often one failure type occurred for one planner.

    Attributes:
        kind: ``physical``, ``symbolic`` or ``run``.
        type: the failure (``drop``, ``inapplicable action``, ``timeout``, ...).
        planner: the planner.
        count: runs with this failure.
        of_valid: for physical failures, how many hit symbolically valid plans (the
            disagreements); None otherwise.
    """

    kind: str
    type: str
    planner: str
    count: int
    of_valid: int | None = None

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclasses.dataclass(frozen=True)
class Report:
    """Everything the report shows, computed from a store's rows.

    Attributes:
        store: the store's path.
        generated_at: UTC time of the report.
        planners: the planners, in order of first appearance.
        seeds: the seeds in the store.
        physics: whether the runs were judged in physics.
        rows: every run, by scene (natural order), planner and seed.
        scenes: scene records by id (see :meth:`ResultStore.scenes`).
        by_category, by_aspect, by_length: validity tables.
        agreement: one matrix per planner, then ``all``.
        failures: failure counts.
        disagreements: runs whose symbolic and physical verdicts differ.
        errors: runs that raised or timed out.
        settings: the store's sweep settings.
    """

    store: str
    generated_at: str
    planners: tuple[str, ...]
    seeds: tuple[int, ...]
    physics: bool
    rows: tuple[RunRow, ...]
    scenes: dict
    by_category: tuple[Validity, ...]
    by_aspect: tuple[Validity, ...]
    by_length: tuple[Validity, ...]
    agreement: tuple[Agreement, ...]
    failures: tuple[FailureCount, ...]
    disagreements: tuple[RunRow, ...]
    errors: tuple[RunRow, ...]
    settings: dict

    def to_dict(self) -> dict:
        return {
            "store": self.store,
            "generated_at": self.generated_at,
            "planners": list(self.planners),
            "seeds": list(self.seeds),
            "physics": self.physics,
            "runs": len(self.rows),
            "settings": self.settings,
            "validity_by_category": [v.to_dict() for v in self.by_category],
            "validity_by_aspect": [v.to_dict() for v in self.by_aspect],
            "success_by_length": [v.to_dict() for v in self.by_length],
            "agreement": [a.to_dict() for a in self.agreement],
            "failures": [f.to_dict() for f in self.failures],
            "disagreements": [_brief(r) for r in self.disagreements],
            "errors": [_brief(r) | {"traceback": r.traceback} for r in self.errors],
        }


def _brief(r: RunRow) -> dict:
    return {
        "scene": r.scene, "planner": r.planner, "seed": r.seed, "status": r.status, "plan": r.plan,
        "symbolic_valid": r.symbolic_valid, "symbolic_reason": r.symbolic_reason,
        "physical_success": r.physical_success, "physical_failure": r.physical_failure,
        "physical_detail": r.physical_detail, "divergence_step": r.divergence_step,
        "divergence_action": r.divergence_action, "error": r.error,
    }  # fmt: skip


def _validity(group: str, planner: str, rows: Sequence[RunRow], physics: bool) -> Validity:
    return Validity(
        group=group,
        planner=planner,
        runs=len(rows),
        symbolic_valid=sum(bool(r.symbolic_valid) for r in rows),
        physical_success=sum(bool(r.physical_success) for r in rows) if physics else None,
        errors=sum(r.status != "ok" for r in rows),
    )


def _grouped(rows, planners, groups, key, physics, *, keep_empty: bool = False) -> tuple[Validity, ...]:
    by: dict[tuple[str, str], list[RunRow]] = collections.defaultdict(list)
    for r in rows:
        g = key(r)
        if g is not None:
            by[(g, r.planner)].append(r)
    present = [g for g in groups if keep_empty or any((g, p) in by for p in planners)]
    return tuple(_validity(g, p, by[(g, p)], physics) for g in present for p in planners)


def symbolic_failure(r: RunRow) -> str | None:
    """The symbolic failure type of a run: ``no plan``, ``inapplicable action``, ``goal not met``; None if valid."""
    if r.status != "ok" or r.symbolic_valid:
        return None
    if r.plan is None:
        return "no plan"
    return "inapplicable action" if r.symbolic_failed_step is not None else "goal not met"


def build_report(rows: Iterable[RunRow], *, store: str = "", scenes: dict | None = None,
                 settings: dict | None = None, planners: Sequence[str] = ()) -> Report:  # fmt: skip
    """Computes every table from the rows of a store.

    Args:
        rows: the runs.
        store: the store's path, for the record.
        scenes: scene records by id (:meth:`ResultStore.scenes`).
        settings: the store's sweep settings.
        planners: the planners' order in the tables; planners not named follow in order of appearance.
    """
    rows = tuple(sorted(rows, key=lambda r: (natural_key(r.scene), r.planner, r.seed)))
    present = {r.planner for r in rows}
    planners = tuple(dict.fromkeys([*(p for p in planners if p in present), *(r.planner for r in rows)]))
    physics = any(r.physics for r in rows)
    cats = _grouped(rows, planners, _CATEGORY_ORDER, lambda r: r.category, physics)
    cats += _grouped(rows, planners, (ALL,), lambda r: ALL, physics)
    aspects = _grouped(rows, planners, _ASPECT_ORDER, lambda r: f"{r.category}/{r.aspect}", physics)
    lengths = _grouped(rows, planners, LENGTH_BINS, lambda r: length_bin(r.plan_length) if r.plan_length is not None
                       else None, physics, keep_empty=bool(rows))  # fmt: skip
    agreement = tuple(_agreement(p, [r for r in rows if r.planner == p]) for p in planners) if physics else ()
    if physics and len(planners) > 1:
        agreement += (_agreement(ALL, rows),)
    disagreements = tuple(
        r for r in rows if physics and r.status == "ok" and bool(r.symbolic_valid) != bool(r.physical_success)
    )
    return Report(
        store=store, generated_at=utc_now(), planners=planners, seeds=tuple(sorted({r.seed for r in rows})),
        physics=physics, rows=rows, scenes=dict(scenes or {}), by_category=cats, by_aspect=aspects,
        by_length=lengths, agreement=agreement, failures=_failures(rows, planners), disagreements=disagreements,
        errors=tuple(r for r in rows if r.status != "ok"), settings=dict(settings or {}),
    )  # fmt: skip


def _agreement(planner: str, rows: Sequence[RunRow]) -> Agreement:
    c = collections.Counter()
    for r in rows:
        if r.status != "ok" or r.physical_success is None:
            c["not_judged"] += 1
        else:
            sym = "valid" if r.symbolic_valid else "invalid"
            c[f"{sym}_{'success' if r.physical_success else 'failure'}"] += 1
    return Agreement(planner, c["valid_success"], c["valid_failure"], c["invalid_success"], c["invalid_failure"],
                     c["not_judged"])  # fmt: skip


def _failures(rows: Sequence[RunRow], planners: Sequence[str]) -> tuple[FailureCount, ...]:
    counts: collections.Counter = collections.Counter()
    of_valid: collections.Counter = collections.Counter()
    for r in rows:
        if r.status != "ok":
            counts[("run", r.status, r.planner)] += 1
            continue
        if (kind := symbolic_failure(r)) is not None:
            counts[("symbolic", kind, r.planner)] += 1
        if r.physical_success is False:
            counts[("physical", r.physical_failure or "unknown", r.planner)] += 1
            of_valid[("physical", r.physical_failure or "unknown", r.planner)] += bool(r.symbolic_valid)
    kinds = {"physical": 0, "symbolic": 1, "run": 2}
    types = sorted({(k, t) for k, t, _ in counts}, key=lambda kt: (kinds[kt[0]], -sum(
        counts[(kt[0], kt[1], p)] for p in planners), kt[1]))  # fmt: skip
    return tuple(
        FailureCount(k, t, p, counts[(k, t, p)], of_valid[(k, t, p)] if k == "physical" else None)
        for k, t in types
        for p in planners
    )


# -- writing ------------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class ReportFiles:
    """What :func:`write_report` wrote (paths)."""

    out_dir: str
    markdown: str
    html: str
    json: str
    csv: tuple[str, ...]
    charts: tuple[str, ...]
    notes: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


def _fmt(x) -> str:
    if x is None:
        return "-"
    if isinstance(x, float):
        return f"{x:.1f}"
    return str(x)


def _md_table(header: Sequence[str], rows: Iterable[Sequence]) -> list[str]:
    """A Markdown table; columns of numbers are right-aligned."""
    rows = [list(r) for r in rows]
    numeric = [
        bool(rows) and all(r[i] is None or isinstance(r[i], int | float) for r in rows) for i in range(len(header))
    ]
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---:" if n else "---" for n in numeric) + "|"]
    out += ["| " + " | ".join(_fmt(x).replace("|", "\\|") for x in r) + " |" for r in rows]
    return out


def validity_table(table: Sequence[Validity], planners: Sequence[str], physics: bool, label: str):
    """A validity table pivoted like the paper's figures: one row per group, symbolic and
    physical % side by side for each planner. Returns ``(header, rows)``."""
    header = [label, "runs"]
    for p in planners:
        header += [f"{p} symbolic %"] + ([f"{p} physical %"] if physics else [])
    cells = {(v.group, v.planner): v for v in table}
    rows = []
    for g in dict.fromkeys(v.group for v in table):
        row = [g, max(cells[(g, p)].runs for p in planners) or None]
        for p in planners:
            v = cells[(g, p)]
            row += [v.symbolic_pct] + ([v.physical_pct] if physics else [])
        rows.append(row)
    return header, rows


def failure_table(report: Report) -> tuple[list[str], list[list]]:
    """Failure counts: one row per type, one column per planner (physical: ``count (of valid plans)``)."""
    header = ["kind", "type", *report.planners, "all"]
    by = {(f.kind, f.type, f.planner): f for f in report.failures}
    rows = []
    for k, t in dict.fromkeys((f.kind, f.type) for f in report.failures):
        fs = [by[(k, t, p)] for p in report.planners]
        if k == "physical":
            cells = [f"{f.count} ({f.of_valid})" for f in fs]
            total = f"{sum(f.count for f in fs)} ({sum(f.of_valid for f in fs)})"
        else:
            cells, total = [f.count for f in fs], sum(f.count for f in fs)
        rows.append([k, t, *cells, total])
    return header, rows


def markdown(report: Report) -> str:
    """The report as Markdown."""
    ok = sum(r.status == "ok" for r in report.rows)
    lines = [
        "# cando-sim evaluation report",
        "",
        f"Store `{report.store}`: {len(report.rows)} runs ({ok} judged, {len(report.errors)} errors or timeouts); "
        f"planners {', '.join(report.planners)}; seeds {', '.join(map(str, report.seeds))}; "
        f"physics {'on' if report.physics else 'off'}. Generated {report.generated_at}.",
        "",
        "Validity is the symbolic verdict (the paper's metric); success is the physical verdict, judged from "
        "the final poses. A run that raised or timed out fails each verdict it did not reach.",
        "",
        "## Plan validity by category (%)",
        "",
        *_md_table(*validity_table(report.by_category, report.planners, report.physics, "category")),
        "",
        "## Plan validity by aspect (%)",
        "",
        *_md_table(*validity_table(report.by_aspect, report.planners, report.physics, "aspect")),
        "",
        "## Success by plan length (%), in the paper's bins",
        "",
        "Runs with a plan, binned by its length (`done()` counts); `runs` is the most runs of any planner in the bin.",
        "",
        *_md_table(*length_table(report)),
        "",
    ]
    if report.physics:
        lines += ["## Symbolic x physical agreement", ""]
        for a in report.agreement:
            lines += [f"**{a.planner}**: both verdicts agree on {_fmt(a.agreement_pct)} % of {a.judged} judged runs"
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
                ["scene", "planner", "seed", "symbolic", "physical", "failure", "divergence", "detail"],
                [[r.scene, r.planner, r.seed, "valid" if r.symbolic_valid else "invalid",
                  "success" if r.physical_success else "failure", r.physical_failure,
                  f"step {r.divergence_step}: {r.divergence_action}" if r.divergence_step is not None else None,
                  r.physical_detail] for r in report.disagreements],
            )  # fmt: skip
        else:
            lines.append("None: every judged run has the same verdict in physics as in symbols.")
        lines.append("")
    if report.errors:
        lines += ["## Run errors", ""]
        lines += _md_table(["scene", "planner", "seed", "status", "error"],
                           [[r.scene, r.planner, r.seed, r.status, r.error] for r in report.errors])  # fmt: skip
        lines.append("")
    return "\n".join(lines)


def length_table(report: Report) -> tuple[list[str], list[list]]:
    """Validity and success per plan-length bin, pivoted like :func:`validity_table`."""
    return validity_table(report.by_length, report.planners, report.physics, "plan length")


def _write_csv(path: Path, header: Sequence[str], rows: Iterable[Sequence]) -> str:
    with path.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return str(path)


def _validity_csv(path: Path, table: Sequence[Validity], label: str) -> str:
    header = [label, "planner", "runs", "symbolic_valid", "symbolic_pct", "physical_success", "physical_pct", "errors"]
    return _write_csv(path, header, [[v.group, v.planner, v.runs, v.symbolic_valid, v.symbolic_pct,
                                      v.physical_success, v.physical_pct, v.errors] for v in table])  # fmt: skip


def write_tables(report: Report, out: Path) -> tuple[str, str, tuple[str, ...]]:
    """Writes ``report.md``, ``report.json`` and the CSV tables into ``out``; returns their paths."""
    out.mkdir(parents=True, exist_ok=True)
    md = out / "report.md"
    md.write_text(markdown(report), encoding="utf-8")
    js = out / "report.json"
    js.write_text(json.dumps(report.to_dict(), indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    csvs = [
        _validity_csv(out / "validity_by_category.csv", report.by_category, "category"),
        _validity_csv(out / "validity_by_aspect.csv", report.by_aspect, "aspect"),
        _validity_csv(out / "success_by_length.csv", report.by_length, "plan_length"),
        _write_csv(out / "failures.csv", ["kind", "type", "planner", "count", "of_valid"],
                   [[f.kind, f.type, f.planner, f.count, f.of_valid] for f in report.failures]),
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
        keys = list(_brief(report.rows[0])) if report.rows else []
        csvs.append(_write_csv(out / "disagreements.csv", keys, [list(_brief(r).values()) for r in
                                                                 report.disagreements]))  # fmt: skip
    fields = [f.name for f in dataclasses.fields(RunRow)]
    csvs.append(_write_csv(out / "runs.csv", fields, [dataclasses.astuple(r) for r in report.rows]))
    return str(md), str(js), tuple(csvs)


def write_report(store_path, out_dir, *, render: bool = True, data=None) -> ReportFiles:
    """Reads a store and writes the whole report into ``out_dir``.

    Writes ``report.md``, ``report.json``, the CSV tables, ``charts/*.png`` and
    ``index.html`` with its images under ``media/`` (the release's originals copied, our
    rendered overviews, the runs' videos).

    Args:
        store_path: the results store.
        out_dir: the report folder (created).
        render: render each scene's overview (needs an OpenGL backend; cached).
        data: the release folder, for rendering release scenes (default: ``$CANDO_DATA``,
            then the folder the sweep read).

    Raises:
        cando_sim.evaluation.store.StoreError: when ``store_path`` is not a store.
    """
    from cando_sim.evaluation import charts, html_page, media
    from cando_sim.release.source import ENV_VAR

    out = Path(out_dir)
    with ResultStore(store_path, create=False) as store:
        report = build_report(store.rows(), store=str(store_path), scenes=store.scenes(),
                              settings=store.settings() or {}, planners=store.planners())  # fmt: skip
        if data is None and not os.environ.get(ENV_VAR):
            data = store.meta("data")  # the release the sweep read
    md, js, csvs = write_tables(report, out)
    chart_paths = charts.write_charts(report, out / "charts")
    assets = media.collect(report, out, render=render, data=data)
    html = html_page.write_page(report, out, charts=chart_paths, media=assets)
    return ReportFiles(out_dir=str(out), markdown=md, html=html, json=js, csv=csvs, charts=tuple(chart_paths),
                       notes=assets.notes)  # fmt: skip
