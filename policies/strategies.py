"""One-pass prompting strategies: direct planning and chain-of-thought.

Both send :func:`policies.prompts.build_messages` to the model once and read the plan
with :func:`cando_sim.answers.parse_plan_output`. Both are closed-loop planners too
(:class:`cando_sim.planning.ClosedLoopPlanner`): ``replan(task, history)`` sends
:func:`policies.prompts.build_replan_messages` (the feedback as text, the current views as
images) and reads the rest of the plan the same way. A failed call (:class:`ModelError`)
or an answer without a plan becomes :meth:`PlannerOutput.failure` with the reason and
the raw answer; a planner never raises on what a model returns. A failed call is marked
``meta["model_error"]``, so a sweep records it as a run error, not as an invalid plan.

Before a sweep, :meth:`ModelHandle.preflight` checks a model's configuration: the spec
is well formed, the key is set, and the server answers one cheap request.

:class:`ModelHandle` and :class:`CallLog` are shared with the other model planners
(:mod:`policies.rap`, :mod:`policies.neuroground`).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import Any

from cando_sim.answers import PlanParse, parse_plan_output
from cando_sim.planning import PlannerOutput, PlanningTask, ReplanHistory
from cando_sim.scene import Scene
from policies.model import ChatModel, Completion, Message, ModelError
from policies.prompts import Strategy, build_messages, build_replan_messages

__all__ = ["ModelHandle", "CallLog", "plan_output", "task_names", "DirectPlanner", "ChainOfThoughtPlanner"]

#: Models whose preflight passed in this process, by (name, base URL): their notes.
_PREFLIGHT_PASSED: dict[tuple[str, str | None], list[str]] = {}


class ModelHandle:
    """The chat model a planner talks to, built on first use when given as a spec string.

    Args:
        model: a ``"provider:model"`` spec, a :class:`ChatModel`, or None (an error at
            plan time: there is nothing to ask).
        base_url: the server for OpenAI-compatible specs.
        temperature: sampling temperature for every call.
        seed: sampling seed passed to every call (where the provider supports one).
        max_tokens: the answer length limit of every call.
        planner: the owning planner's name, for error messages.
    """

    def __init__(
        self,
        model: str | ChatModel | None,
        *,
        base_url: str | None,
        temperature: float,
        seed: int | None,
        max_tokens: int,
        planner: str,
    ):
        self.spec = model
        self.base_url = base_url
        self.temperature = temperature
        self.seed = seed
        self.max_tokens = max_tokens
        self.planner = planner
        self._model: ChatModel | None = model if model is not None and not isinstance(model, str) else None

    def preflight(self, *, network: bool = True) -> list[str]:
        """Checks the model before any run: it is given and well formed, and (with ``network``)
        its client's :meth:`~policies.clients.base.BaseClient.preflight` passes. A spec is
        checked once per process, however many planners share it.

        Returns:
            Notes worth printing (e.g. a model the server does not list).

        Raises:
            ValueError: no model, or a malformed spec (naming it).
            ModelError: a missing key (naming the variable), an unreachable server (naming
                the URL), or a refused key.
        """
        model = self.get()
        check = getattr(model, "preflight", None)
        if not network or check is None:
            return []
        key = (self.name, getattr(model, "base_url", None))
        if key not in _PREFLIGHT_PASSED:
            _PREFLIGHT_PASSED[key] = check()
        return list(_PREFLIGHT_PASSED[key])

    def get(self) -> ChatModel:
        """The model, built from the spec on first use.

        Raises:
            ValueError: when no model was configured.
        """
        if self._model is None:
            if self.spec is None:
                raise ValueError(
                    f"planner {self.planner!r} needs a model: pass model='provider:name' "
                    "(e.g. 'openai:gpt-4o') or a ChatModel instance"
                )
            # Imported here: the clients package is optional and pulls in provider SDKs.
            from policies.clients import model_from_spec

            self._model = model_from_spec(self.spec, base_url=self.base_url)
        return self._model

    @property
    def name(self) -> str:
        if self._model is not None:
            return self._model.name
        return self.spec if isinstance(self.spec, str) else "none"

    def ask(self, messages: Sequence[Message], log: CallLog, *, kind: str = "plan") -> str:
        """Sends one request and returns the answer's text.

        Raises:
            ModelError: when the call failed for good.
        """
        model = self.get()
        completion = model.complete(
            list(messages), temperature=self.temperature, seed=self.seed, max_tokens=self.max_tokens
        )
        log.record(kind, completion)
        return completion.text


@dataclasses.dataclass
class CallLog:
    """What one ``plan()`` call cost: calls by kind, cached answers, summed token usage."""

    calls: dict[str, int] = dataclasses.field(default_factory=dict)
    cached: int = 0
    usage: dict[str, float] = dataclasses.field(default_factory=dict)
    model: str = ""

    def record(self, kind: str, completion: Completion) -> None:
        self.calls[kind] = self.calls.get(kind, 0) + 1
        self.cached += int(completion.cached)
        self.model = completion.model
        for key, value in completion.usage.items():
            if isinstance(value, int | float) and not isinstance(value, bool):
                self.usage[key] = self.usage.get(key, 0) + value

    def meta(self) -> dict[str, Any]:
        return {
            "model": self.model,
            "calls": sum(self.calls.values()),
            "calls_by_kind": dict(self.calls),
            "cached_calls": self.cached,
            "usage": dict(self.usage),
        }


def plan_output(parse: PlanParse, raw: str | None, meta: dict[str, Any] | None = None, **fields: Any) -> PlannerOutput:
    """Turns a plan parse into a planner output (a failure when there is no plan).

    Hallucinated names and verbs stay in the plan (the validator names the failing step)
    and are listed in ``meta["unknown_names"]`` / ``meta["unknown_verbs"]``.
    """
    meta = dict(meta or {})
    meta["parse_source"] = parse.source
    if parse.unknown_names:
        meta["unknown_names"] = list(parse.unknown_names)
    if parse.unknown_verbs:
        meta["unknown_verbs"] = list(parse.unknown_verbs)
    if parse.note:
        meta["warning"] = parse.note
    if parse.plan is None:
        return PlannerOutput.failure(parse.error or "no plan", raw_output=raw, meta=meta, **fields)
    return PlannerOutput.from_plan(parse.plan, raw_output=raw, meta=meta, **fields)


def task_names(task: PlanningTask) -> tuple[str, ...]:
    """Every name a plan may use: the task's locations and objects."""
    return tuple(task.locations) + tuple(task.objects)


class _OnePass:
    """A strategy that asks once and reads the plan from the answer."""

    name = ""
    strategy = Strategy.DIRECT

    def __init__(
        self,
        *,
        model: str | ChatModel | None = None,
        base_url: str | None = None,
        temperature: float = 0.0,
        seed: int | None = None,
        max_tokens: int = 1024,
    ):
        self.model = ModelHandle(
            model, base_url=base_url, temperature=temperature, seed=seed, max_tokens=max_tokens, planner=self.name
        )

    def preflight(self, *, network: bool = True) -> list[str]:
        """Checks the model's configuration before a sweep (see :meth:`ModelHandle.preflight`)."""
        return self.model.preflight(network=network)

    def cost_estimate(self, task: PlanningTask) -> dict[str, int]:
        """What planning ``task`` costs, without asking: one call, its prompt's characters and images,
        and the most output tokens it may take (``calls``, ``input_chars``, ``images``, ``max_output_tokens``)."""
        messages = build_messages(task, self.strategy)
        return {"calls": 1, "input_chars": sum(len(m.text) for m in messages),
                "images": sum(len(m.images) for m in messages), "max_output_tokens": self.model.max_tokens}  # fmt: skip

    def plan(self, task: PlanningTask, scene: Scene | None = None) -> PlannerOutput:
        """Plans from ``task`` alone; ``scene`` (the ground truth) is never read."""
        del scene  # model strategies must not see the ground truth
        return self._answer(task, build_messages(task, self.strategy), {"strategy": self.name}, "plan")

    def replan(self, task: PlanningTask, history: ReplanHistory) -> PlannerOutput:
        """The rest of the plan, from the feedback (:func:`policies.prompts.build_replan_messages`)."""
        meta = {"strategy": self.name, "replan": history.replan}
        return self._answer(task, build_replan_messages(task, self.strategy, history), meta, "replan")

    def _answer(self, task: PlanningTask, messages, meta: dict[str, Any], kind: str) -> PlannerOutput:
        log = CallLog(model=self.model.name)
        try:
            raw = self.model.ask(messages, log, kind=kind)
        except ModelError as err:
            return PlannerOutput.failure(f"model error: {err}", meta=meta | log.meta() | {"model_error": True})
        return self._read(task, raw, meta | log.meta())

    def _read(self, task: PlanningTask, raw: str, meta: dict[str, Any]) -> PlannerOutput:
        """The planner output of an answer (NeuroGround grounds its states here)."""
        return plan_output(parse_plan_output(raw, names=task_names(task)), raw, meta)


class DirectPlanner(_OnePass):
    """The paper's baseline: the model writes the plan directly."""

    name = "direct"
    strategy = Strategy.DIRECT


class ChainOfThoughtPlanner(_OnePass):
    """Chain-of-thought (Wei et al., 2022): reasoning step by step, then a final plan."""

    name = "cot"
    strategy = Strategy.COT
