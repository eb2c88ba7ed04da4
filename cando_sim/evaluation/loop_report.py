"""The closed-loop part of a report: success against the replan budget, cost per success, failures before and after.

Every closed-loop row (``cando eval --closed-loop``) keeps its loop's record in the
``closed_loop`` column (:meth:`cando_sim.closed_loop.ClosedLoopResult.to_dict`). Rates are
over every run of a configuration, as the rest of the report counts them: a run that
raised (a model that stopped answering mid-loop included) is a failure at every budget
it did not reach, and is counted among the errors, never as an answer of the model.
"""

from __future__ import annotations

import collections
import dataclasses
import json
from collections.abc import Sequence

from cando_sim.evaluation.store import RunRow

__all__ = ["LoopSummary", "loop_record", "success_at_replans", "loop_summaries", "loop_sections", "has_loops"]


def _pct(k: int, n: int) -> float | None:
    return round(100 * k / n, 1) if n else None


def loop_record(row: RunRow) -> dict | None:
    """The row's closed-loop record, or None for an open-loop row."""
    return json.loads(row.closed_loop) if row.closed_loop else None


def has_loops(rows: Sequence[RunRow]) -> bool:
    """Whether any row ran closed-loop."""
    return any(r.closed_loop for r in rows)


def _success_at(row: RunRow, budget: int) -> list[bool]:
    """Physical success within 0..budget replans; unknown (an error) and missing count as failures."""
    record = loop_record(row)
    got = list(record["success_at"]) if record else []
    got += [got[-1] if got and row.status == "ok" else None] * (budget + 1 - len(got))  # a smaller budget's run
    return [bool(x) for x in got[: budget + 1]]


def success_at_replans(rows: Sequence[RunRow], budget: int) -> list[float | None]:
    """Physical success in percent within 0, 1, ..., ``budget`` replans, over ``rows`` (JSON numbers)."""
    hits = [_success_at(r, budget) for r in rows]
    return [_pct(sum(h[k] for h in hits), len(rows)) for k in range(budget + 1)]


@dataclasses.dataclass(frozen=True)
class LoopSummary:
    """One configuration's closed loop.

    Attributes:
        config: the configuration's label.
        runs: its runs; errors: those that raised (a model error mid-loop included).
        success_at: physical success %, within 0, 1, ... replans.
        successes: runs that succeeded physically in the end.
        replans: replans asked for, in all; replans_per_run: their mean.
        model_calls, tokens_in, tokens_out: totals over every plan and replan (None without a model).
        calls_per_success, tokens_per_success: those totals (tokens in and out) per final success.
        failures_before, failures_after: the physical failure types at 0 replans and at the end,
            ``(type, count)``, most frequent first (``success`` and ``error`` included).
        stops: why the loops stopped, ``(stop, count)``.
    """

    config: str
    runs: int
    errors: int
    success_at: tuple[float | None, ...]
    successes: int
    replans: int
    replans_per_run: float | None
    model_calls: int | None
    tokens_in: int | None
    tokens_out: int | None
    calls_per_success: float | None
    tokens_per_success: float | None
    failures_before: tuple[tuple[str, int], ...]
    failures_after: tuple[tuple[str, int], ...]
    stops: tuple[tuple[str, int], ...]

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        for k in ("failures_before", "failures_after", "stops"):
            d[k] = dict(getattr(self, k))
        d["success_at"] = list(self.success_at)
        return d


def _before(row: RunRow) -> str:
    record = loop_record(row)
    attempts = record["attempts"] if record else []
    if attempts and attempts[0].get("physical_success") is not None:
        return "success" if attempts[0]["physical_success"] else attempts[0]["physical_failure"] or "?"
    return "error" if row.status != "ok" else row.physical_failure or "no plan"


def _after(row: RunRow) -> str:
    if row.status != "ok":
        return "error"
    return "success" if row.physical_success else row.physical_failure or "?"


def _total(values: list[int | None]) -> int | None:
    known = [v for v in values if v is not None]
    return sum(known) if known else None


def loop_summaries(by_config: dict[str, Sequence[RunRow]]) -> tuple[LoopSummary, ...]:
    """One summary per configuration with closed-loop rows, in the given order."""
    out = []
    for label, rows in by_config.items():
        rows = [r for r in rows if r.closed_loop]
        if not rows:
            continue
        records = [loop_record(r) for r in rows]
        budget = max(rec["settings"]["max_replans"] for rec in records)
        successes = sum(bool(r.status == "ok" and r.physical_success) for r in rows)
        replans = sum(rec["replans"] for rec in records)
        calls, tin, tout = (_total([getattr(r, k) for r in rows]) for k in ("model_calls", "tokens_in", "tokens_out"))
        tokens = None if tin is None and tout is None else (tin or 0) + (tout or 0)
        out.append(LoopSummary(
            config=label, runs=len(rows), errors=sum(r.status != "ok" for r in rows),
            success_at=tuple(success_at_replans(rows, budget)), successes=successes, replans=replans,
            replans_per_run=round(replans / len(rows), 2),
            model_calls=calls, tokens_in=tin, tokens_out=tout,
            calls_per_success=round(calls / successes, 2) if calls is not None and successes else None,
            tokens_per_success=round(tokens / successes, 1) if tokens is not None and successes else None,
            failures_before=tuple(collections.Counter(_before(r) for r in rows).most_common()),
            failures_after=tuple(collections.Counter(_after(r) for r in rows).most_common()),
            stops=tuple(collections.Counter(rec["stop"] for rec in records).most_common()),
        ))  # fmt: skip
    return tuple(out)


def loop_sections(summaries: Sequence[LoopSummary]) -> list:
    """The report's closed-loop tables, as :class:`~.report.Section` objects (Markdown, HTML and JSON)."""
    from cando_sim.evaluation.report import Section

    if not summaries:
        return []
    budget = max(len(s.success_at) for s in summaries) - 1
    success = Section(
        title="Closed loop: physical success against the replan budget",
        note="Physical success in percent within 0, 1, ... replans (0 is the open-loop result: the first plan run "
        "step by step). Errors (a model that stopped answering mid-loop included) count as failures and are "
        "listed under the run errors. Chart: charts/success_by_replans.png.",
        header=("configuration", "runs", *(f"{k} replans %" for k in range(budget + 1)), "replans per run",
                "errors"),
        rows=tuple((s.config, s.runs, *s.success_at, *[None] * (budget + 1 - len(s.success_at)), s.replans_per_run,
                    s.errors) for s in summaries),
    )  # fmt: skip
    cost = Section(
        title="Closed loop: cost per success",
        note="Model calls and tokens (in + out) over every plan and replan, per run that succeeded physically in "
        "the end.",
        header=("configuration", "successes", "model calls", "tokens in", "tokens out", "calls per success",
                "tokens per success"),
        rows=tuple((s.config, s.successes, s.model_calls, s.tokens_in, s.tokens_out, s.calls_per_success,
                    s.tokens_per_success) for s in summaries),
    )  # fmt: skip
    kinds = list(dict.fromkeys(k for s in summaries for k, _ in (*s.failures_before, *s.failures_after)))
    failures = Section(
        title="Closed loop: failure types before and after replanning",
        note="Runs by physical outcome of the first plan (before) and at the end of the loop (after); then why "
        "the loops stopped.",
        header=("configuration", "outcome", "before", "after"),
        rows=tuple((s.config, k, dict(s.failures_before).get(k, 0), dict(s.failures_after).get(k, 0))
                   for s in summaries for k in kinds
                   if k in dict(s.failures_before) or k in dict(s.failures_after))
        + tuple((s.config, f"stop: {k}", None, n) for s in summaries for k, n in s.stops),
    )  # fmt: skip
    return [success, cost, failures]
