"""A scripted fake model for closed-loop tests and benchmarks: flawed first, repaired only from feedback.

What it does, exactly (so the numbers it produces are honest about being a fake):

* It knows each scene's A* engine plan ``E`` (given at construction, keyed by the request
  and the location names of the prompt's task part). It never sees the ground truth
  otherwise.
* Its first answer is ``E`` with ``k`` deliberate flaws, ``k`` = 1, 2 or 3 chosen from a
  hash of the scene id (``flaws=K`` fixes it). A flaw at step ``j`` is either a *dropped
  step* (a ``go(l)`` right before a ``pick``: the pick then fails, the thing is out of
  reach) or a *wrong name* (the step's argument replaced by an unknown name, ``left
  <name>``: physics finds nothing of that name). Flawed steps are at least two apart.
* Asked again with feedback (the prompt has :data:`policies.prompts.FEEDBACK_HEADER`), it
  reads two lines of it: ``Actions that took effect: ...`` and ``Execution stopped at step
  N, ACTION: it failed.`` If the feedback names a failed action, it *repairs the next
  flaw only*: it answers ``E`` from the first step where the actions that took effect stop
  matching ``E``, with the flaws after that step still in. Without a named failure (the
  goal unmet at ``done()``) it answers the same rest again, unrepaired.

So a scene with ``k`` flaws needs ``k`` replans, if physics carries out ``E`` itself; the
success at ``r`` replans is (about) the share of scenes with ``k <= r`` whose engine plan
succeeds physically.
"""

from __future__ import annotations

import hashlib
import re
from collections.abc import Mapping

from cando_sim.plan import Action, Plan, parse_plan
from policies.prompts import FEEDBACK_HEADER

__all__ = ["RepairingModel", "flawed", "task_key"]

_STOPPED = re.compile(r"Execution stopped at step \d+, (.+): it failed\.")
_KEPT = re.compile(r"Actions that took effect: (.*)")


def task_key(text: str) -> tuple[str, str]:
    """(request, locations) of a prompt's task part: which scene the prompt is about."""
    request = re.search(r"^Request: (.*)$", text, re.M)
    locations = re.search(r"^Locations: (.*)$", text, re.M)
    return (request.group(1).strip() if request else "", locations.group(1).strip() if locations else "")


def _flaw_count(scene_id: str) -> int:
    return int.from_bytes(hashlib.sha256(scene_id.encode()).digest()[:4], "big") % 3 + 1


def flawed(plan: Plan, scene_id: str, flaws: int | None = None) -> tuple[int, ...]:
    """The steps of ``plan`` the fake spoils for ``scene_id``: ``flaws`` (default 1 to 3 by hash) positions."""
    k = _flaw_count(scene_id) if flaws is None else flaws
    acts = [a for a in plan.actions if a.verb != "done"]
    order = sorted(range(len(acts)), key=lambda j: hashlib.sha256(f"{scene_id}:{j}".encode()).digest())
    chosen: list[int] = []
    for j in order:
        if len(chosen) == k:
            break
        if acts[j].args and all(abs(j - c) >= 2 for c in chosen):
            chosen.append(j)
    return tuple(sorted(chosen))


def _spoil(actions: tuple[Action, ...], start: int, positions: tuple[int, ...]) -> list[str]:
    """``actions[start:]`` as text, with the flaws at ``positions`` (absolute indices) after ``start``."""
    out = []
    for j in range(start, len(actions)):
        a = actions[j]
        if j in positions:
            nxt = actions[j + 1] if j + 1 < len(actions) else None
            if a.verb == "go" and nxt is not None and nxt.verb == "pick":
                continue  # the dropped step
            out.append(f"{a.verb}(left {a.arg})")  # the wrong name
        else:
            out.append(str(a))
    return out


class RepairingModel:
    """The answer function of a fake model server (``FakeModelServer({"repair": model})``), or a
    :class:`policies.model.ScriptedModel` answer function through :meth:`from_messages`.

    Args:
        plans: ``(request, locations)`` (see :func:`task_key`) -> (scene id, engine plan).
        flaws: flaws per scene; None for 1 to 3 by a hash of the scene id.
    """

    def __init__(self, plans: Mapping[tuple[str, str], tuple[str, Plan]], *, flaws: int | None = None):
        self.plans = dict(plans)
        self.flaws = flaws
        self.asked: list[str] = []  # every task text received, in order

    def __call__(self, text: str) -> str:
        self.asked.append(text)
        key = task_key(text)
        if key not in self.plans:
            return "Plan: done()"
        scene_id, plan = self.plans[key]
        actions = plan.actions
        positions = flawed(plan, scene_id, self.flaws)
        if FEEDBACK_HEADER not in text:
            return "Plan: " + ", ".join(_spoil(actions, 0, positions))
        kept_line = _KEPT.search(text)
        kept = [] if kept_line is None or kept_line.group(1).strip() == "none" else list(
            parse_plan(kept_line.group(1)).actions)  # fmt: skip
        start = 0
        while start < len(kept) and start < len(actions) and kept[start] == actions[start]:
            start += 1
        named = _STOPPED.search(text)
        if named is not None:  # the failure is named: repair the flaw at this point, keep the later ones
            positions = tuple(p for p in positions if p > start)
        return "Plan: " + ", ".join(_spoil(actions, start, positions))

    def from_messages(self, messages) -> str:
        """For :class:`policies.model.ScriptedModel`: the answer to chat messages."""
        from policies.prompts import TASK_HEADER

        return self(messages[-1].text.split(TASK_HEADER)[-1])


def engine_plans(scenes) -> dict[tuple[str, str], tuple[str, Plan]]:
    """The :class:`RepairingModel` table of ``scenes``: their A* engine plans, keyed as prompts name them."""
    from cando_sim.symbolic.engine import solve

    out = {}
    for s in scenes:
        result = solve(s)
        if result.solved:
            out[(s.instruction.strip(), ", ".join(s.locations))] = (s.id, result.plan)
    return out


__all__ += ["engine_plans"]
