"""The report's tables, computed from the rows of one or more stores, keyed by configuration.

A configuration is the model, planner, guidance, images, goal source and robot profile of
a run (:class:`~.config.Configuration`); stores merge, and every table has one column (or
row) per configuration. Every rate is over runs (scene x seed) of one configuration. A run
that raised or timed out fails each verdict it did not reach (a plan validated before
physics raised keeps its symbolic verdict) and is listed under the run errors, so a
configuration is never flattered by its crashes. Validity is the symbolic verdict (the
paper's metric); success is the physical verdict, judged from the final poses.

Tables (see :func:`build_report`; written by :mod:`.tables`):

  * validity per category and per aspect, symbolic % and physical % side by side, each
    with a 95 % bootstrap interval over scenes (and seeds), and two summary rows: ``all``,
    weighted by samples, and ``mean``, the mean of the categories, as the paper averages;
  * paired comparisons of configurations that ran on the same scenes and differ in one
    field: the exact McNemar test;
  * the symbolic x physical agreement matrix, and failure counts by type;
  * the error taxonomy of invalid plans, partial credit, state prediction, engine use,
    and model calls, tokens and cost (:mod:`.diagnostics`);
  * validity and success by plan length, in the paper's bins;
  * every run where physics and symbols disagree.
"""

from __future__ import annotations

import collections
import dataclasses
import json
import os
import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

from cando_sim.evaluation.config import FIELDS, Configuration, varying_fields
from cando_sim.evaluation.diagnostics import FAILURE_KINDS
from cando_sim.evaluation.store import ResultStore, RunRow, utc_now
from cando_sim.evaluation.uncertainty import bootstrap_ci, mcnemar, stratified_mean_ci
from cando_sim.scene import ASPECTS, Category
from cando_sim.stats import LENGTH_BINS, length_bin

__all__ = [
    "ALL",
    "MEAN",
    "Validity",
    "Agreement",
    "FailureCount",
    "TaxonomyCount",
    "Diagnostics",
    "Comparison",
    "Report",
    "ReportFiles",
    "Section",
    "build_report",
    "natural_key",
    "read_stores",
    "write_report",
]

#: The group of the whole set, weighted by samples.
ALL = "all"
#: The group of the paper's average: the mean of the category rates.
MEAN = "mean"
_CATEGORY_ORDER = tuple(c.value for c in Category)
_ASPECT_ORDER = tuple(f"{c.value}/{a}" for c in Category for a in sorted(ASPECTS[c]))
#: Most frequent details kept per (configuration, failure kind).
TOP_DETAILS = 3


def natural_key(scene_id: str) -> tuple:
    """Sorts ``cando/2`` before ``cando/10``."""
    return tuple(int(t) if t.isdigit() else t for t in re.split(r"(\d+)", scene_id))


def _pct(k: float, n: int) -> float | None:
    return round(100 * k / n, 1) if n else None


def _mean(xs: Iterable[float | None]) -> float | None:
    xs = [x for x in xs if x is not None]
    return round(sum(xs) / len(xs), 4) if xs else None


@dataclasses.dataclass(frozen=True)
class Validity:
    """Symbolic validity and physical success of one configuration on one group of runs.

    Attributes:
        group: a category, ``category/aspect``, a plan-length bin, ``all`` or ``mean``.
        config: the configuration's label.
        runs: runs in the group (scene x seed).
        symbolic_valid: runs with a symbolically valid plan.
        physical_success: runs that succeeded physically; None without physics.
        errors: runs that raised or timed out (counted as failures).
        symbolic_pct, physical_pct: the rates in percent (for ``mean``, the mean of the
            category rates); None where there are no runs or no physics.
        symbolic_ci, physical_ci: their 95 % bootstrap intervals, ``(low, high)`` in percent.
    """

    group: str
    config: str
    runs: int
    symbolic_valid: int
    physical_success: int | None
    errors: int
    symbolic_pct: float | None = None
    physical_pct: float | None = None
    symbolic_ci: tuple[float, float] | None = None
    physical_ci: tuple[float, float] | None = None

    def to_dict(self) -> dict:
        return dataclasses.asdict(self) | {
            "symbolic_ci": list(self.symbolic_ci) if self.symbolic_ci else None,
            "physical_ci": list(self.physical_ci) if self.physical_ci else None,
        }


@dataclasses.dataclass(frozen=True)
class Agreement:
    """The symbolic x physical matrix of one configuration (or ``all``): run counts.

    ``not_judged`` runs raised or timed out before both verdicts were in.
    """

    config: str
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
    """How often one failure type occurred for one configuration.

    Attributes:
        kind: ``physical``, ``symbolic`` or ``run``.
        type: the failure (``drop``, ``inapplicable action``, ``timeout``, ...).
        config: the configuration's label.
        count: runs with this failure.
        of_valid: for physical failures, how many hit symbolically valid plans (the
            disagreements); None otherwise.
    """

    kind: str
    type: str
    config: str
    count: int
    of_valid: int | None = None

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclasses.dataclass(frozen=True)
class TaxonomyCount:
    """How many invalid plans of one configuration fell in one kind of the error taxonomy.

    Attributes:
        config: the configuration's label.
        kind: one of :data:`~.diagnostics.FAILURE_KINDS`.
        count: invalid plans of this kind.
        pct: ``count`` as a share of the configuration's judged runs, percent.
        top: the most frequent details, ``(detail, count)``: the hallucinated names, the
            failed preconditions, the missing goal facts.
    """

    config: str
    kind: str
    count: int
    pct: float | None
    top: tuple[tuple[str, int], ...] = ()

    def to_dict(self) -> dict:
        return dataclasses.asdict(self) | {"top": [list(t) for t in self.top]}


@dataclasses.dataclass(frozen=True)
class Diagnostics:
    """Partial credit, state prediction, engine use and cost of one configuration.

    Attributes:
        config: the configuration's label.
        runs, scenes: its runs, and the scenes they cover.
        goal_progress_symbolic, goal_progress_physical: the mean partial credit, percent,
            over the runs where the goal changes something (``progress_runs``).
        state_runs: runs whose planner wrote states.
        initial_precision, initial_recall, initial_f1, initial_exact_pct: the predicted
            initial facts against the truth (means over ``state_runs``, percent).
        goal_precision, goal_recall, goal_f1, goal_exact_pct: the same for the goal.
        engine_runs: runs with an engine flag (NeuroGround); engine_used_pct: how often
            the engine's plan was used, percent.
        model_calls, cached_calls, tokens_in, tokens_out: totals; None without a model.
        calls_per_scene, tokens_in_per_scene, tokens_out_per_scene: per-scene means.
        cost_usd: with a price for the model, the cost of the tokens (cached calls included).
    """

    config: str
    runs: int
    scenes: int
    progress_runs: int = 0
    goal_progress_symbolic: float | None = None
    goal_progress_physical: float | None = None
    state_runs: int = 0
    initial_precision: float | None = None
    initial_recall: float | None = None
    initial_f1: float | None = None
    initial_exact_pct: float | None = None
    goal_precision: float | None = None
    goal_recall: float | None = None
    goal_f1: float | None = None
    goal_exact_pct: float | None = None
    engine_runs: int = 0
    engine_used_pct: float | None = None
    model_calls: int | None = None
    cached_calls: int | None = None
    tokens_in: int | None = None
    tokens_out: int | None = None
    calls_per_scene: float | None = None
    tokens_in_per_scene: float | None = None
    tokens_out_per_scene: float | None = None
    cost_usd: float | None = None

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclasses.dataclass(frozen=True)
class Comparison:
    """A paired test of two configurations that differ in one field, on the runs both have.

    Attributes:
        a, b: the configurations' labels.
        field: the field they differ in.
        verdict: ``symbolic`` or ``physical``.
        pairs: (scene, seed) pairs both ran.
        a_pct, b_pct: their rates on those pairs, percent.
        only_a, only_b: pairs where only ``a`` (only ``b``) succeeded.
        p_value: the exact McNemar test's two-sided p-value.
    """

    a: str
    b: str
    field: str
    verdict: str
    pairs: int
    a_pct: float | None
    b_pct: float | None
    only_a: int
    only_b: int
    p_value: float

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclasses.dataclass(frozen=True)
class Report:
    """Everything the report shows, computed from the rows of one or more stores.

    Attributes:
        stores: the stores' paths.
        generated_at: UTC time of the report.
        configs: the configurations' labels, in order.
        configurations: label -> configuration.
        versions: label -> the distinct versions that judged its runs.
        seeds: the seeds in the rows.
        physics: whether any run was judged in physics.
        rows: every run, by scene (natural order), configuration and seed.
        scenes: scene records by id (see :meth:`ResultStore.scenes`).
        by_category, by_aspect, by_length: validity tables (``by_category`` ends with
            ``all`` and ``mean``).
        comparisons: paired tests.
        agreement: one matrix per configuration, then ``all``.
        failures: failure counts.
        taxonomy: the error taxonomy of invalid plans.
        diagnostics: partial credit, state prediction, engine use and cost per configuration.
        disagreements: runs whose symbolic and physical verdicts differ.
        errors: runs that raised or timed out.
        settings: each store's sweep settings, by path.
        prices: dollars per million tokens in and out, by model.
        notes: what the merge had to say (duplicate rows dropped).
    """

    stores: tuple[str, ...]
    generated_at: str
    configs: tuple[str, ...]
    configurations: Mapping[str, Configuration]
    versions: Mapping[str, tuple[dict, ...]]
    seeds: tuple[int, ...]
    physics: bool
    rows: tuple[RunRow, ...]
    scenes: dict
    by_category: tuple[Validity, ...]
    by_aspect: tuple[Validity, ...]
    by_length: tuple[Validity, ...]
    comparisons: tuple[Comparison, ...]
    agreement: tuple[Agreement, ...]
    failures: tuple[FailureCount, ...]
    taxonomy: tuple[TaxonomyCount, ...]
    diagnostics: tuple[Diagnostics, ...]
    disagreements: tuple[RunRow, ...]
    errors: tuple[RunRow, ...]
    settings: Mapping[str, dict]
    prices: Mapping[str, tuple[float, float]] = dataclasses.field(default_factory=dict)
    notes: tuple[str, ...] = ()

    @property
    def store(self) -> str:
        return ", ".join(self.stores)

    def label_of(self, row: RunRow) -> str:
        return self._labels[row.configuration]

    @property
    def _labels(self) -> dict[Configuration, str]:
        return {c: label for label, c in self.configurations.items()}

    def keyed(self, label: str) -> dict:
        """A table row's key: the label and each field of its configuration (``all`` has none)."""
        c = self.configurations.get(label)
        return {"config": label} | (c.to_dict() if c is not None else dict.fromkeys(FIELDS))

    def to_dict(self) -> dict:
        def keyed(items, key="config"):
            return [self.keyed(getattr(x, key)) | x.to_dict() for x in items]

        averages = {g: keyed(v for v in self.by_category if v.group == g) for g in (ALL, MEAN)}
        return {
            "stores": list(self.stores),
            "generated_at": self.generated_at,
            "configurations": [
                self.keyed(label) | {"versions": list(self.versions.get(label, ()))} for label in self.configs
            ],  # fmt: skip
            "seeds": list(self.seeds),
            "physics": self.physics,
            "runs": len(self.rows),
            "settings": dict(self.settings),
            "averages": averages,
            "validity_by_category": keyed(self.by_category),
            "validity_by_aspect": keyed(self.by_aspect),
            "success_by_length": keyed(self.by_length),
            "comparisons": [c.to_dict() for c in self.comparisons],
            "agreement": keyed(self.agreement),
            "failures": keyed(self.failures),
            "taxonomy": keyed(self.taxonomy),
            "diagnostics": keyed(self.diagnostics),
            "prices": {m: list(p) for m, p in self.prices.items()},
            "disagreements": [self._brief(r) for r in self.disagreements],
            "errors": [self._brief(r) | {"traceback": r.traceback} for r in self.errors],
            "notes": list(self.notes),
        }

    def _brief(self, r: RunRow) -> dict:
        return brief(r) | self.keyed(self.label_of(r))


def brief(r: RunRow) -> dict:
    """The columns of a run a table of runs shows."""
    return {
        "scene": r.scene, "planner": r.planner, "model": r.model or None, "seed": r.seed, "status": r.status,
        "plan": r.plan, "symbolic_valid": r.symbolic_valid, "symbolic_reason": r.symbolic_reason,
        "physical_success": r.physical_success, "physical_failure": r.physical_failure,
        "physical_detail": r.physical_detail, "divergence_step": r.divergence_step,
        "divergence_action": r.divergence_action, "failure_kind": r.failure_kind, "error": r.error,
    }  # fmt: skip


# -- building -------------------------------------------------------------------------------
def _per_scene(rows: Sequence[RunRow], value) -> list[list[float]]:
    by: dict[str, list[float]] = collections.defaultdict(list)
    for r in rows:
        by[r.scene].append(float(value(r)))
    return list(by.values())


def _sym(r: RunRow) -> bool:
    return bool(r.symbolic_valid)


def _phys(r: RunRow) -> bool:
    return bool(r.physical_success)


def _validity(group: str, config: str, rows: Sequence[RunRow], physics: bool) -> Validity:
    n = len(rows)
    sym, phys = sum(map(_sym, rows)), sum(map(_phys, rows))
    return Validity(
        group=group, config=config, runs=n, symbolic_valid=sym, physical_success=phys if physics else None,
        errors=sum(r.status != "ok" for r in rows), symbolic_pct=_pct(sym, n),
        physical_pct=_pct(phys, n) if physics else None, symbolic_ci=bootstrap_ci(_per_scene(rows, _sym)),
        physical_ci=bootstrap_ci(_per_scene(rows, _phys)) if physics else None,
    )  # fmt: skip


def _mean_validity(config: str, by_cat: Mapping[str, Sequence[RunRow]], physics: bool) -> Validity:
    """The paper's average: the mean of the category rates (categories with runs)."""
    cats = [rs for rs in by_cat.values() if rs]
    runs = sum(len(rs) for rs in cats)

    def mean_pct(value) -> float | None:
        return round(sum(100 * sum(map(value, rs)) / len(rs) for rs in cats) / len(cats), 1) if cats else None

    return Validity(
        group=MEAN, config=config, runs=runs, symbolic_valid=sum(sum(map(_sym, rs)) for rs in cats),
        physical_success=sum(sum(map(_phys, rs)) for rs in cats) if physics else None,
        errors=sum(r.status != "ok" for rs in cats for r in rs), symbolic_pct=mean_pct(_sym),
        physical_pct=mean_pct(_phys) if physics else None,
        symbolic_ci=stratified_mean_ci([_per_scene(rs, _sym) for rs in cats]),
        physical_ci=stratified_mean_ci([_per_scene(rs, _phys) for rs in cats]) if physics else None,
    )  # fmt: skip


def _grouped(by_config, groups, key, physics, *, keep_empty: bool = False) -> tuple[Validity, ...]:
    by: dict[tuple[str, str], list[RunRow]] = collections.defaultdict(list)
    for label, rows in by_config.items():
        for r in rows:
            g = key(r)
            if g is not None:
                by[(g, label)].append(r)
    present = [g for g in groups if keep_empty or any((g, c) in by for c in by_config)]
    return tuple(_validity(g, c, by[(g, c)], physics) for g in present for c in by_config)


def symbolic_failure(r: RunRow) -> str | None:
    """The symbolic failure type of a run: ``no plan``, ``inapplicable action``, ``goal not met``; None if valid."""
    if r.status != "ok" or r.symbolic_valid:
        return None
    if r.plan is None:
        return "no plan"
    return "inapplicable action" if r.symbolic_failed_step is not None else "goal not met"


def _top_details(kind: str, details: Sequence[str]) -> tuple[tuple[str, int], ...]:
    """The most frequent details of one kind; names are counted one by one, step numbers dropped."""
    items: list[str] = []
    for d in details:
        if not d:
            continue
        if kind == "unknown name":
            items += [x.strip() for x in d.split(",") if x.strip()]
        elif kind == "inapplicable action":
            items.append(re.sub(r"^step \d+ ", "", d))
        elif kind == "goal not reached":
            items += [x.strip() for x in d.split(";") if x.strip()]
        else:
            items.append(d)
    return tuple(collections.Counter(items).most_common(TOP_DETAILS))


def _taxonomy(by_config: Mapping[str, Sequence[RunRow]]) -> tuple[TaxonomyCount, ...]:
    out = []
    for label, rows in by_config.items():
        judged = [r for r in rows if r.status == "ok"]
        for kind in FAILURE_KINDS:
            hits = [r for r in judged if r.failure_kind == kind]
            if hits:
                out.append(TaxonomyCount(label, kind, len(hits), _pct(len(hits), len(judged)),
                                         _top_details(kind, [r.failure_detail for r in hits])))  # fmt: skip
    return tuple(out)


def _state_means(rows: Sequence[RunRow], which: str) -> dict:
    stats = [s[which] for s in (json.loads(r.state_prediction) for r in rows if r.state_prediction) if which in s]
    pct = lambda k: None if _mean(s[k] for s in stats) is None else round(100 * _mean(s[k] for s in stats), 1)  # noqa: E731
    return {f"{which}_precision": pct("precision"), f"{which}_recall": pct("recall"), f"{which}_f1": pct("f1"),
            f"{which}_exact_pct": _pct(sum(bool(s["exact"]) for s in stats), len(stats))}  # fmt: skip


def _diagnostics(label: str, config: Configuration, rows: Sequence[RunRow], prices) -> Diagnostics:
    ok = [r for r in rows if r.status == "ok"]
    scenes = len({r.scene for r in rows})
    progress = [r for r in ok if r.goal_progress_symbolic is not None]
    sym_p = _mean(r.goal_progress_symbolic for r in progress)
    phys_p = _mean(r.goal_progress_physical for r in ok)
    engine = [r for r in ok if r.engine_used is not None]
    costed = [r for r in rows if r.model_calls is not None]
    total = lambda k: sum(getattr(r, k) or 0 for r in costed) if costed else None  # noqa: E731
    calls, t_in, t_out = total("model_calls"), total("tokens_in"), total("tokens_out")
    per = lambda x: round(x / scenes, 1) if x is not None and scenes else None  # noqa: E731
    price = prices.get(config.model)
    cost = round((t_in * price[0] + t_out * price[1]) / 1e6, 4) if price and t_in is not None else None
    return Diagnostics(
        config=label, runs=len(rows), scenes=scenes, progress_runs=len(progress),
        goal_progress_symbolic=None if sym_p is None else round(100 * sym_p, 1),
        goal_progress_physical=None if phys_p is None else round(100 * phys_p, 1),
        state_runs=sum(r.state_prediction is not None for r in ok),
        **_state_means(ok, "initial"), **_state_means(ok, "goal"),
        engine_runs=len(engine), engine_used_pct=_pct(sum(bool(r.engine_used) for r in engine), len(engine)),
        model_calls=calls, cached_calls=total("cached_calls"), tokens_in=t_in, tokens_out=t_out,
        calls_per_scene=per(calls), tokens_in_per_scene=per(t_in), tokens_out_per_scene=per(t_out), cost_usd=cost,
    )  # fmt: skip


def _comparisons(by_config: Mapping[str, Sequence[RunRow]], configurations, physics: bool) -> tuple[Comparison, ...]:
    """Paired tests of every two configurations that differ in exactly one field and share runs."""
    labels = list(by_config)
    out = []
    for i, a in enumerate(labels):
        for b in labels[i + 1 :]:
            ca, cb = configurations[a], configurations[b]
            differs = [f for f in FIELDS if getattr(ca, f) != getattr(cb, f)]
            if len(differs) != 1:
                continue
            ra = {(r.scene, r.seed): r for r in by_config[a]}
            rb = {(r.scene, r.seed): r for r in by_config[b]}
            shared = sorted(set(ra) & set(rb))
            if not shared:
                continue
            for verdict, value in (("symbolic", _sym), ("physical", _phys))[: 2 if physics else 1]:
                xa = [value(ra[k]) for k in shared]
                xb = [value(rb[k]) for k in shared]
                only_a = sum(x and not y for x, y in zip(xa, xb, strict=True))
                only_b = sum(y and not x for x, y in zip(xa, xb, strict=True))
                out.append(Comparison(a, b, differs[0], verdict, len(shared), _pct(sum(xa), len(shared)),
                                      _pct(sum(xb), len(shared)), only_a, only_b,
                                      round(mcnemar(only_a, only_b), 4)))  # fmt: skip
    return tuple(out)


def _agreement(label: str, rows: Sequence[RunRow]) -> Agreement:
    c = collections.Counter()
    for r in rows:
        if r.status != "ok" or r.physical_success is None:
            c["not_judged"] += 1
        else:
            sym = "valid" if r.symbolic_valid else "invalid"
            c[f"{sym}_{'success' if r.physical_success else 'failure'}"] += 1
    return Agreement(label, c["valid_success"], c["valid_failure"], c["invalid_success"], c["invalid_failure"],
                     c["not_judged"])  # fmt: skip


def _failures(by_config: Mapping[str, Sequence[RunRow]]) -> tuple[FailureCount, ...]:
    counts: collections.Counter = collections.Counter()
    of_valid: collections.Counter = collections.Counter()
    for label, rows in by_config.items():
        for r in rows:
            if r.status != "ok":
                counts[("run", r.status, label)] += 1
                continue
            if (kind := symbolic_failure(r)) is not None:
                counts[("symbolic", kind, label)] += 1
            if r.physical_success is False:
                counts[("physical", r.physical_failure or "unknown", label)] += 1
                of_valid[("physical", r.physical_failure or "unknown", label)] += bool(r.symbolic_valid)
    kinds = {"physical": 0, "symbolic": 1, "run": 2}
    types = sorted({(k, t) for k, t, _ in counts}, key=lambda kt: (kinds[kt[0]], -sum(
        counts[(kt[0], kt[1], c)] for c in by_config), kt[1]))  # fmt: skip
    return tuple(
        FailureCount(k, t, c, counts[(k, t, c)], of_valid[(k, t, c)] if k == "physical" else None)
        for k, t in types
        for c in by_config
    )


def build_report(rows: Iterable[RunRow], *, stores: Sequence[str] = (), scenes: dict | None = None,
                 settings: Mapping[str, dict] | None = None, configurations: Sequence[Configuration] = (),
                 prices: Mapping[str, tuple[float, float]] | None = None,
                 notes: Sequence[str] = ()) -> Report:  # fmt: skip
    """Computes every table from the rows of one or more stores.

    Args:
        rows: the runs.
        stores: the stores' paths, for the record.
        scenes: scene records by id (:meth:`ResultStore.scenes`).
        settings: each store's sweep settings, by path.
        configurations: the configurations' order in the tables; those not named follow
            in order of appearance.
        prices: dollars per million tokens in and out, by model (``--price``).
        notes: notes from reading the stores.
    """
    rows = tuple(sorted(rows, key=lambda r: (natural_key(r.scene), r.configuration, r.seed)))
    present = dict.fromkeys(r.configuration for r in rows)
    order = [c for c in dict.fromkeys(configurations) if c in present] + [c for c in present]
    order = list(dict.fromkeys(order))
    fields = varying_fields(order)
    labels = {c: c.label(fields) for c in order}
    by_config: dict[str, list[RunRow]] = {labels[c]: [] for c in order}
    for r in rows:
        by_config[labels[r.configuration]].append(r)
    physics = any(r.physics for r in rows)
    cats = _grouped(by_config, _CATEGORY_ORDER, lambda r: r.category, physics)
    cats += _grouped(by_config, (ALL,), lambda r: ALL, physics)
    if rows:
        cats += tuple(_mean_validity(label, {c: [r for r in rs if r.category == c] for c in _CATEGORY_ORDER},
                                     physics) for label, rs in by_config.items())  # fmt: skip
    aspects = _grouped(by_config, _ASPECT_ORDER, lambda r: f"{r.category}/{r.aspect}", physics)
    lengths = _grouped(by_config, LENGTH_BINS, lambda r: length_bin(r.plan_length) if r.plan_length is not None
                       else None, physics, keep_empty=bool(rows))  # fmt: skip
    agreement = tuple(_agreement(label, rs) for label, rs in by_config.items()) if physics else ()
    if physics and len(by_config) > 1:
        agreement += (_agreement(ALL, rows),)
    disagreements = tuple(
        r for r in rows if physics and r.status == "ok" and bool(r.symbolic_valid) != bool(r.physical_success)
    )
    versions = {labels[c]: tuple({json.dumps(r.version_dict(), sort_keys=True): r.version_dict() for r in rows
                                  if r.configuration == c}.values()) for c in order}  # fmt: skip
    configs_by_label = {labels[c]: c for c in order}
    return Report(
        stores=tuple(stores), generated_at=utc_now(), configs=tuple(by_config), configurations=configs_by_label,
        versions=versions, seeds=tuple(sorted({r.seed for r in rows})), physics=physics, rows=rows,
        scenes=dict(scenes or {}), by_category=cats, by_aspect=aspects, by_length=lengths,
        comparisons=_comparisons(by_config, configs_by_label, physics), agreement=agreement,
        failures=_failures(by_config), taxonomy=_taxonomy(by_config),
        diagnostics=tuple(_diagnostics(label, configs_by_label[label], rs, dict(prices or {}))
                          for label, rs in by_config.items()),
        disagreements=disagreements, errors=tuple(r for r in rows if r.status != "ok"),
        settings=dict(settings or {}), prices=dict(prices or {}), notes=tuple(notes),
    )  # fmt: skip


# -- reading and writing --------------------------------------------------------------------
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


def read_stores(paths: Sequence, *, prices=None) -> tuple[Report, str | None]:
    """Merges stores into one report; returns it and the release folder the first sweep read.

    A row whose key an earlier store already has is dropped, with a note.

    Raises:
        cando_sim.evaluation.store.StoreError: when a path is not a store.
    """
    rows: dict[tuple, RunRow] = {}
    scenes: dict = {}
    settings: dict = {}
    configurations: list[Configuration] = []
    notes: list[str] = []
    data = None
    for path in paths:
        with ResultStore(path, readonly=True) as store:
            dropped = 0
            for r in store.rows():
                if r.key in rows:
                    dropped += 1
                else:
                    rows[r.key] = r
            if dropped:
                notes.append(f"{path}: {dropped} rows dropped; an earlier store has the same runs")
            scenes = store.scenes() | scenes
            settings[str(path)] = store.settings() or {}
            configurations += store.configurations()
            data = data or store.meta("data")
    report = build_report(rows.values(), stores=[str(p) for p in paths], scenes=scenes, settings=settings,
                          configurations=configurations, prices=prices, notes=notes)  # fmt: skip
    return report, data


def _user_scenes(paths) -> list[str]:
    """The user scene files the stores' sweeps read (recorded by :func:`~.sweep.run_sweep`)."""
    files: list[str] = []
    for path in paths:
        with ResultStore(path, readonly=True) as store:
            files += json.loads(store.meta("user_scenes") or "[]")
    return list(dict.fromkeys(files))


@dataclasses.dataclass(frozen=True)
class Section:
    """A table a caller puts first in the report (``cando reproduce paper``'s tables of the paper)."""

    title: str
    note: str
    header: tuple[str, ...]
    rows: tuple[tuple, ...]


def closed_loop_sections(report: Report) -> list[Section]:
    """The closed-loop tables of the report's closed-loop runs (:mod:`.loop_report`); none without them."""
    from cando_sim.evaluation.loop_report import loop_sections, loop_summaries

    by_config = {label: [r for r in report.rows if report.label_of(r) == label] for label in report.configs}
    return loop_sections(loop_summaries(by_config))


def robot_limit_sections(report: Report) -> list[Section]:
    """Physical success with the robot's own limits set aside, per configuration (none without physics).

    A ``too_heavy``, ``too_wide`` or ``out_of_reach`` failure is the robot profile's, not the
    plan's (:data:`cando_sim.physics.profiles.ROBOT_LIMIT_FAILURES`): the table counts them
    apart, and gives the physical success of the runs that no robot limit stopped.
    """
    from cando_sim.physics.profiles import ROBOT_LIMIT_FAILURES

    rows = []
    for label in report.configs:
        rs = [r for r in report.rows if report.label_of(r) == label and r.physics]
        if not rs:
            continue
        ok = sum(bool(r.physical_success) for r in rs)
        by = {f: sum(r.physical_failure == f for r in rs) for f in ROBOT_LIMIT_FAILURES}
        limited = sum(by.values())
        aside = _pct(ok, len(rs) - limited)
        rows.append((label, report.configurations[label].robot, len(rs), _pct(ok, len(rs)), *by.values(), limited,
                     aside))  # fmt: skip
    if not rows:
        return []
    note = ("Failures that are the robot profile's limits, not the plan's: too heavy for its payload, too wide for "
            "its gripper, out of its reach. The last column is the physical success of the runs no robot limit "
            "stopped, so that a planner is not blamed for the robot.")  # fmt: skip
    header = ("configuration", "robot", "runs", "physical %", *ROBOT_LIMIT_FAILURES, "robot limits",
              "physical % (robot limits aside)")  # fmt: skip
    return [Section("Robot limits", note, header, tuple(rows))]


def write_report(store_paths, out_dir, *, render: bool = True, data=None, prices=None,
                 sections: Sequence[Section] = ()) -> ReportFiles:  # fmt: skip
    """Reads one or more stores and writes the whole report into ``out_dir``.

    Writes ``report.md``, ``report.json``, the CSV tables, ``charts/*.png`` and
    ``index.html`` with its images under ``media/`` (the release's originals copied, our
    rendered overviews, the runs' videos).

    Args:
        store_paths: the results store, or a list of stores to merge.
        out_dir: the report folder (created).
        render: render each scene's overview (needs an OpenGL backend; cached).
        data: the release folder, for rendering release scenes (default: ``$CANDO_DATA``,
            then the folder the first sweep read).
        prices: dollars per million tokens in and out, by model.
        sections: tables shown first, in the Markdown and on the page.

    Raises:
        cando_sim.evaluation.store.StoreError: when a path is not a store.
    """
    from cando_sim.evaluation import charts, html_page, media, tables
    from cando_sim.release.source import ENV_VAR

    paths = [store_paths] if isinstance(store_paths, str | os.PathLike) else list(store_paths)
    out = Path(out_dir)
    report, stored_data = read_stores(paths, prices=prices)
    if data is None and not os.environ.get(ENV_VAR):
        data = stored_data  # the release the sweep read
    # Robot-limit failures apart from the plan's; closed-loop runs: success by replans, cost, failures.
    sections = [*sections, *robot_limit_sections(report), *closed_loop_sections(report)]
    md, js, csvs = tables.write_tables(report, out, sections=sections)
    chart_paths = charts.write_charts(report, out / "charts")
    assets = media.collect(report, out, render=render, data=data, user=_user_scenes(paths))
    html = html_page.write_page(report, out, charts=chart_paths, media=assets, sections=sections)
    return ReportFiles(out_dir=str(out), markdown=md, html=html, json=js, csv=csvs, charts=tuple(chart_paths),
                       notes=report.notes + assets.notes)  # fmt: skip
