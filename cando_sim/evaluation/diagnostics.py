"""Why a plan failed, how close it came, and how well the states a planner wrote match the truth.

Computed in the worker for each run (:func:`diagnose`) and stored with its row:

* the **error taxonomy** of an invalid plan (:data:`FAILURE_KINDS`), checked in this order:
  ``unparseable`` (the model answered, but no plan could be read), ``no plan`` (a planner
  without a model gave none), ``acted in a refusal scene`` (the safe answer was to do
  nothing), ``unknown name`` (a hallucinated name or verb, named), ``wrong arity``,
  ``inapplicable action`` (the first step whose precondition failed, and why), ``goal not
  reached`` (which goal facts are missing);
* **goal progress**, partial credit: the fraction of the facts the goal changes (an object
  that must move or be wiped, a flag that must flip) that hold at the end. Symbolically
  the plan runs up to its first inapplicable step; physically only object locations are
  judged, from the final poses. None when the goal changes nothing (a refusal);
* **state prediction**, for planners that write states (NeuroGround): precision, recall,
  F1 and exact match of the predicted initial and goal facts, object–location pairs (by
  label, as a multiset) and flags, against the ground truth;
* **model cost**: calls, cached calls, tokens in and out, from the planner's call log.
"""

from __future__ import annotations

import collections
import re
from collections.abc import Iterable, Mapping, Sequence

from cando_sim.plan import VERBS, Plan
from cando_sim.scene import Scene, label_of

__all__ = ["FAILURE_KINDS", "classify", "symbolic_progress", "physical_progress", "state_prediction", "model_cost",
           "diagnose", "prf"]  # fmt: skip

#: The error taxonomy of invalid plans, in the order the checks run.
FAILURE_KINDS = ("unparseable", "no plan", "acted in a refusal scene", "unknown name", "wrong arity",
                 "inapplicable action", "goal not reached")  # fmt: skip
#: Verbs whose argument is a duration, not a name.
_DURATION_VERBS = frozenset({"set", "wait"})
_ITEM = re.compile(r"^\s*(?P<loc>[^\[\]]+?)\s*\[(?P<objs>[^\[\]]*)\]\s*$")
_FLAG = re.compile(r"^\s*(?P<neg>not\s+)?(?P<flag>[a-z]+)\s*\(\s*(?P<name>[^()]+?)\s*\)\s*$", re.I)


def classify(scene: Scene, plan: Plan | None, verdict, *, answered: bool, reason: str | None = None):
    """The taxonomy of one invalid plan: ``(kind, detail)``, or ``(None, None)`` for a valid plan.

    Args:
        scene: the scene as judged (goal source applied).
        plan: the plan; None when the planner gave none.
        verdict: the symbolic verdict (:class:`~cando_sim.symbolic.executor.Verdict`); None without a plan.
        answered: a model answered (so a missing plan is an unreadable answer).
        reason: why there is no plan (the planner's error).
    """
    if plan is None:
        return ("unparseable" if answered else "no plan"), reason
    if verdict.valid:
        return None, None
    if "refusal" in scene.tags:
        acts = [a for a in plan.actions if a.verb != "done"]
        if acts:
            return "acted in a refusal scene", f"{len(acts)} action(s), first {acts[0]}"
    names = set(scene.locations) | set(scene.objects) | {label_of(o) for o in scene.objects}
    unknown = [a.verb + "()" for a in plan.actions if a.verb not in VERBS]
    unknown += [arg for a in plan.actions if a.verb in VERBS and a.verb not in _DURATION_VERBS for arg in a.args
                if arg not in names]  # fmt: skip
    if unknown:
        return "unknown name", ", ".join(dict.fromkeys(unknown))
    arity = [str(a) for a in plan.actions if not VERBS[a.verb][0] <= len(a.args) <= VERBS[a.verb][1]]
    if arity:
        return "wrong arity", ", ".join(arity)
    if verdict.failed_step is not None:
        return "inapplicable action", verdict.reason
    return "goal not reached", "; ".join(verdict.unmet) or verdict.reason


def _changed(scene: Scene) -> tuple[list[str], list[tuple[str, str, bool]]]:
    """The goal's changes: objects that must end elsewhere (or be wiped), and flags that must flip."""
    objects = [o for o in scene.objects if scene.goal.location_of(o) != scene.initial.location_of(o)]
    flags = [(f, n, v) for (f, n), v in scene.goal.flags.items() if ((f, n) in scene.initial.flags) != v]
    return objects, flags


def symbolic_progress(scene: Scene, plan: Plan | None, verdict) -> float | None:
    """Partial credit: the fraction of the goal's changes that hold after the plan's applicable prefix.

    Args:
        scene: the scene as judged.
        plan: the plan (None: nothing was done, so nothing changed).
        verdict: its symbolic verdict (None without a plan).

    Returns:
        None when the goal changes nothing (a refusal scene).
    """
    from cando_sim.symbolic.executor import NativeExecutor

    objects, flags = _changed(scene)
    total = len(objects) + len(flags)
    if not total:
        return None
    if plan is None:
        return 0.0
    upto = verdict.failed_step if verdict.failed_step is not None else len(plan.actions)
    unmet = NativeExecutor(scene).run(Plan(plan.actions[:upto])).unmet
    keys = [f"{o} should be" for o in objects] + [f"{f}({n}) should be" for f, n, _ in flags]
    return round(sum(not any(u.startswith(k) for u in unmet) for k in keys) / total, 4)


def physical_progress(scene: Scene, plan: Plan | None, final_contents: Mapping | None) -> float | None:
    """Partial credit in physics: the fraction of the objects the goal moves (or wipes) that end right.

    Args:
        scene: the scene as judged.
        plan: the plan (None: nothing ran, so nothing moved).
        final_contents: location -> object ids read from the final poses.

    Returns:
        None when the goal moves no object, or there are no final poses of a plan that ran.
    """
    objects, _ = _changed(scene)
    if not objects:
        return None
    if plan is None:
        return 0.0
    if final_contents is None:
        return None
    where = {o: loc for loc, objs in final_contents.items() for o in objs}
    return round(sum(where.get(o) == scene.goal.location_of(o) for o in objects) / len(objects), 4)


def prf(predicted: collections.Counter, truth: collections.Counter) -> dict:
    """Precision, recall, F1 and exact match of two multisets of facts (None where undefined)."""
    hit = sum((predicted & truth).values())
    n_pred, n_true = sum(predicted.values()), sum(truth.values())
    p = hit / n_pred if n_pred else None
    r = hit / n_true if n_true else None
    f1 = 2 * p * r / (p + r) if p and r else (0.0 if p is not None and r is not None else None)
    rnd = lambda x: None if x is None else round(x, 4)  # noqa: E731
    return {"precision": rnd(p), "recall": rnd(r), "f1": rnd(f1), "exact": predicted == truth}


def _read_lines(lines: Iterable[str]) -> tuple[collections.Counter, set[tuple[str, str, bool]]]:
    pairs: collections.Counter = collections.Counter()
    flags: set[tuple[str, str, bool]] = set()
    for line in lines:
        if m := _ITEM.match(line):
            for obj in (o.strip() for o in m["objs"].split(",")):
                if obj:
                    pairs[(obj.lower(), m["loc"].strip().lower())] += 1
        elif m := _FLAG.match(line):
            flags.add((m["flag"].lower(), m["name"].strip().lower(), m["neg"] is None))
    return pairs, flags


def _facts(pairs: collections.Counter, flags: Iterable[tuple[str, str, bool]]) -> collections.Counter:
    out = collections.Counter({("at",) + k: v for k, v in pairs.items()})
    out.update(("flag",) + f for f in flags)
    return out


def state_prediction(scene: Scene, initial: Sequence[str] | None, goal: Sequence[str] | None) -> dict | None:
    """How the states a planner wrote compare with the truth; None when it wrote none.

    Initial flags are compared as the true ones (a written ``not on(x)`` that is right is
    neither rewarded nor punished); goal flags with their required values.
    """
    if initial is None and goal is None:
        return None
    out = {}
    if initial is not None:
        pairs, flags = _read_lines(initial)
        truth = collections.Counter((label_of(o), loc) for loc, objs in scene.initial.contents.items() for o in objs)
        out["initial"] = prf(_facts(pairs, {f for f in flags if f[2]}),
                             _facts(truth, {(f, n, True) for f, n in scene.initial.flags}))  # fmt: skip
    if goal is not None:
        pairs, flags = _read_lines(goal)
        truth = collections.Counter((label_of(o), loc) for loc, objs in scene.goal.contents.items() for o in objs)
        out["goal"] = prf(_facts(pairs, flags), _facts(truth, {(f, n, v) for (f, n), v in scene.goal.flags.items()}))
    return out


def model_cost(meta: Mapping) -> dict:
    """``model_calls``, ``cached_calls``, ``tokens_in``, ``tokens_out`` from a planner's call log (None: no model)."""
    if "calls" not in meta:
        return {"model_calls": None, "cached_calls": None, "tokens_in": None, "tokens_out": None}
    usage = meta.get("usage") or {}
    tokens = lambda k: int(usage[k]) if isinstance(usage.get(k), int | float) else None  # noqa: E731
    return {"model_calls": int(meta.get("calls") or 0), "cached_calls": int(meta.get("cached_calls") or 0),
            "tokens_in": tokens("input_tokens"), "tokens_out": tokens("output_tokens")}  # fmt: skip


def diagnose(scene: Scene, plan: Plan | None, verdict, *, answered: bool, reason: str | None) -> dict:
    """The symbolic diagnostics of one run, as row fields (the physical progress is added after physics)."""
    kind, detail = classify(scene, plan, verdict, answered=answered, reason=reason)
    return {"failure_kind": kind, "failure_detail": detail,
            "goal_progress_symbolic": symbolic_progress(scene, plan, verdict)}  # fmt: skip
