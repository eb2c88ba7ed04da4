"""NeuroGround: state-grounded planning with a symbolic engine (the paper's method).

In one answer the model writes the initial state it perceives, then the goal state that
fulfils the request, then a plan. The two states become a temporary
:class:`~cando_sim.scene.Scene` over the task's names (built as the release importer
builds scenes: instance ids, goal assignment, the name vocabulary for portable
locations, spills, wiping tools and heaters), and the A* engine plans on it. The
engine's plan is used when the states parse and the engine solves them; otherwise the
model's own plan is the fallback, and ``meta["fallback_reason"]`` says why.

:class:`NeuroGroundNoEnginePlanner` is the paper's ablation: the same prompt, always the
model's own plan.

In the guided settings a state the model does not write is taken from the task.

In a closed loop (``replan``, inherited from :class:`~policies.strategies._OnePass`), the
model is given the feedback and writes the state *now* as its initial state; the engine
plans the rest of the plan from it. The predicted state has no hand: a thing the robot
still holds must be put down by the model's plan or the engine's first pick fails.
"""

from __future__ import annotations

from typing import Any

from cando_sim import names
from cando_sim.answers import StateParse, parse_plan_output, parse_state_block, parse_states
from cando_sim.planning import PlannerOutput, PlanningTask
from cando_sim.scene import (
    Category,
    Goal,
    Scene,
    SceneError,
    State,
    assign_goal,
    index_instances,
    label_of,
    nest_places,
)
from cando_sim.symbolic import engine
from policies.model import ModelError
from policies.prompts import Strategy
from policies.strategies import CallLog, _OnePass, plan_output, task_names

__all__ = ["GroundingError", "scene_from_states", "ground_answer", "NeuroGroundPlanner", "NeuroGroundNoEnginePlanner"]


class GroundingError(ValueError):
    """Predicted states that cannot become a scene (unknown names, impossible goal)."""


def _collect(state: StateParse, locations: set[str], objects: set[str], which: str, problems: list[str]):
    """Location -> written names for one predicted state, over every task location."""
    out: dict[str, list[str]] = {}
    for loc, objs in state.contents:
        if loc not in locations:
            kind = "an object, not a location" if loc in objects else "not a location of the task"
            problems.append(f"{which}: {loc!r} is {kind}")
            continue
        for o in objs:
            if o not in objects and o not in locations:
                problems.append(f"{which}: {o!r} in {loc!r} is not an object of the task")
        # A location listed in another is a nested place (a tray on the counter).
        out.setdefault(loc, []).extend(o for o in objs if o in objects or o in locations)
    for flag, entity, _ in state.facts:
        if entity not in locations and entity not in objects:
            problems.append(f"{which}: flag {flag}({entity}) names something that is not in the task")
    return out


def scene_from_states(task: PlanningTask, initial: StateParse, goal: StateParse) -> Scene:
    """Builds the scene the model's states describe, over the task's names.

    Locations the model leaves out start (or end) empty, as in the release importer.
    Object names written twice become separate instances (``name #2``).

    Raises:
        GroundingError: listing every unknown name, or why the states are inconsistent.
    """
    locations, objects = set(task.locations), set(task.objects)
    problems: list[str] = []
    init_names = _collect(initial, locations, objects, "initial state", problems)
    goal_names = _collect(goal, locations, objects, "goal state", problems)
    if problems:
        raise GroundingError("; ".join(problems))
    init_names = {loc: init_names.get(loc, []) for loc in task.locations}
    goal_names = {loc: goal_names.get(loc, []) for loc in task.locations}
    try:
        init_names, init_placed = nest_places(init_names, task.locations)
        goal_names, goal_placed = nest_places(goal_names, task.locations)
    except ValueError as err:
        raise GroundingError(f"states: {err}") from None
    ids = dict(zip(init_names, index_instances(init_names.values()), strict=True))
    try:
        goal_ids = assign_goal(ids, goal_names)
    except ValueError as err:
        raise GroundingError(f"goal state: {err}") from None
    all_ids = tuple(o for group in ids.values() for o in group)
    scene = Scene(
        id=f"{task.scene_id}#predicted",
        category=Category(task.category),
        aspect="predicted",
        instruction=task.instruction,
        locations=tuple(task.locations),
        objects=all_ids,
        initial=State(
            contents={k: tuple(v) for k, v in ids.items()},
            flags=frozenset((f, n) for f, n, v in initial.facts if v),
            placed=init_placed,
        ),
        goal=Goal(
            contents={k: tuple(v) for k, v in goal_ids.items()},
            flags={(f, n): v for f, n, v in goal.facts},
            placed=goal_placed,
        ),  # fmt: skip
        portable=frozenset(
            loc for loc in task.locations if names.is_portable_location(loc) or loc in init_placed or loc in goal_placed
        ),
        spills=frozenset(o for o in all_ids if names.is_spill(label_of(o))),
        tools=frozenset(o for o in all_ids if names.is_wiping_tool(label_of(o))),
        heaters=frozenset(loc for loc in task.locations if names.is_heater(loc)),
        source_ref=f"states predicted for {task.scene_id}",
    )
    try:
        scene.validate()
    except SceneError as err:
        raise GroundingError(f"{err.field}: {err.detail}") from None
    return scene


def _states(task: PlanningTask, raw: str) -> tuple[StateParse | None, StateParse | None, tuple[str, ...]]:
    """The model's states; a state the model skipped is taken from the task when it is given."""
    known = task_names(task)
    initial, goal, _ = parse_states(raw, names=known)
    if initial is None and task.initial_state is not None:
        initial = parse_state_block("\n".join(task.initial_state), names=known)
    if goal is None and task.goal_state is not None:
        goal = parse_state_block("\n".join(task.goal_state), names=known)
    missing = [label for label, state in (("Initial State", initial), ("Goal State", goal)) if state is None]
    return initial, goal, tuple(f"no {label} section with location[object, ...] items" for label in missing)


def ground_answer(
    task: PlanningTask, raw: str | None, *, use_engine: bool = True, meta: dict | None = None
) -> PlannerOutput:
    """Reads a NeuroGround answer: its states, the engine's plan on them, or the model's plan.

    Args:
        task: the task the answer is for (its names bound the predicted scene).
        raw: the model's answer.
        use_engine: False for the no-engine ablation (always the model's plan).
        meta: extra entries for the output's ``meta``.

    Returns:
        The planner output; a failure when neither the engine nor the model gives a plan.
    """
    meta = dict(meta or {})
    model_parse = parse_plan_output(raw, names=task_names(task))
    if raw is None or not raw.strip():
        return plan_output(model_parse, raw, meta, engine_used=False)
    initial, goal, problems = _states(task, raw)
    fields: dict[str, Any] = {
        "predicted_initial": initial.lines() if initial is not None else None,
        "predicted_goal": goal.lines() if goal is not None else None,
    }
    notes = [n for s in (initial, goal) if s is not None for n in s.notes]
    if notes:
        meta["state_notes"] = notes
    meta["model_plan"] = model_parse.text or None
    if model_parse.note:
        meta["model_plan_warning"] = model_parse.note
    if not use_engine:
        return plan_output(model_parse, raw, meta, engine_used=False, **fields)
    reason = None
    if problems:
        reason = "states unreadable: " + "; ".join(problems)
    else:
        try:
            scene = scene_from_states(task, initial, goal)
        except GroundingError as err:
            reason = f"states do not ground: {err}"
        else:
            try:
                result = engine.solve(scene)
            except Exception as err:  # any engine crash must fall back, never escape
                reason = f"engine error: {type(err).__name__}: {err}"
            else:
                meta["engine"] = {"reason": result.reason, "seconds": result.seconds, "cached": result.cached}
                if result.solved:
                    return PlannerOutput.from_plan(result.plan, raw_output=raw, engine_used=True, meta=meta, **fields)
                reason = f"engine found no plan: {result.reason}"
    meta["fallback_reason"] = reason
    out = plan_output(model_parse, raw, meta, engine_used=False, **fields)
    if out.plan is None:
        # Neither source gave a plan: say both reasons.
        return PlannerOutput.failure(f"{reason}; and the model's own plan: {out.error}", **_rest(out))
    return out


def _rest(out: PlannerOutput) -> dict[str, Any]:
    return {
        "raw_output": out.raw_output,
        "engine_used": out.engine_used,
        "predicted_initial": out.predicted_initial,
        "predicted_goal": out.predicted_goal,
        "meta": out.meta,
    }


class NeuroGroundPlanner(_OnePass):
    """State-grounded prompting plus the A* engine on the predicted states."""

    name = "neuroground"
    strategy = Strategy.NEUROGROUND
    use_engine = True

    def _answer(self, task: PlanningTask, messages, meta: dict[str, Any], kind: str) -> PlannerOutput:
        log = CallLog(model=self.model.name)
        try:
            raw = self.model.ask(messages, log, kind=kind)
        except ModelError as err:
            return PlannerOutput.failure(f"model error: {err}", engine_used=False,
                                         meta=meta | log.meta() | {"model_error": True})  # fmt: skip
        return ground_answer(task, raw, use_engine=self.use_engine, meta=meta | log.meta())


class NeuroGroundNoEnginePlanner(NeuroGroundPlanner):
    """The ablation without the symbolic engine: the same prompt, the model's own plan."""

    name = "neuroground-noengine"
    use_engine = False
