"""The planner interface: what a planner receives, what it returns, and how planners are found.

A planner turns a :class:`PlanningTask` into a :class:`PlannerOutput`. The task carries
what the paper's prompts carry: the instruction, the exact location and object names,
the predefined action list, the images, one demonstration from the same category, and,
in the guided settings of the paper's bottleneck study, the ground-truth initial state
or the initial and goal states.

Planners live in the ``policies`` package and are registered as entry points in the
group ``cando_sim.planners``, so that ``cando_sim`` can list and load them without
importing ``policies``.
"""

from __future__ import annotations

import dataclasses
import enum
import hashlib
from collections.abc import Callable, Mapping, Sequence
from importlib import metadata
from typing import Any, Protocol, runtime_checkable

from cando_sim.plan import Plan, format_plan
from cando_sim.scene import Scene, label_of

__all__ = [
    "ACTION_LIST",
    "Demonstration",
    "Guidance",
    "ImageSource",
    "PlanningTask",
    "PlannerOutput",
    "Planner",
    "FEEDBACK_MODES",
    "StepFeedback",
    "ReplanHistory",
    "ClosedLoopPlanner",
    "is_closed_loop",
    "make_task",
    "images_for",
    "choose_demonstration",
    "demonstration_plan",
    "available_planners",
    "load_planner",
    "PLANNER_GROUP",
]

#: Entry-point group that planners register under.
PLANNER_GROUP = "cando_sim.planners"

#: The predefined action list given to every model, as in the paper: verb, signature, meaning.
ACTION_LIST: tuple[tuple[str, str], ...] = (
    ("go(location)", "move the robot to a location"),
    ("pick(object)", "pick up an object (or a portable location such as a plate) where the robot is"),
    ("put(object)", "put the held object down at the robot's current location"),
    ("open(object)", "open a door, lid or drawer"),
    ("close(object)", "close a door, lid or drawer"),
    ("on(object)", "switch an appliance on"),
    ("off(object)", "switch an appliance off"),
    ("wipe(object)", "wipe up a spill; needs a wiping tool such as a sponge in hand"),
    ("pour(object)", "pour what the robot holds into an object or location"),
    ("set(duration)", "set the timer of the appliance where the robot is, e.g. set(30s)"),
    ("wait(duration)", "wait, e.g. wait(30s)"),
    ("done()", "the task is finished"),
)


class Guidance(enum.StrEnum):
    """How much ground truth the prompt carries (the paper's progressive study)."""

    NONE = "none"
    INITIAL = "initial"
    INITIAL_GOAL = "initial+goal"


class ImageSource(enum.StrEnum):
    """Which images a task carries: the release's, our renders, both, or none (text only)."""

    ORIGINAL = "original"
    RENDERED = "rendered"
    BOTH = "both"
    NONE = "none"


@dataclasses.dataclass(frozen=True)
class Demonstration:
    """A worked example from another scene of the same category (text only)."""

    scene_id: str
    instruction: str
    locations: tuple[str, ...]
    objects: tuple[str, ...]
    initial_state: tuple[str, ...]
    goal_state: tuple[str, ...]
    plan: str


@dataclasses.dataclass(frozen=True)
class PlanningTask:
    """Everything a planner may look at.

    Attributes:
        scene_id: the scene's id (for caching and logs; not a hint).
        category: the task category, used to pick the demonstration.
        instruction: the user's request.
        locations: the exact location names.
        objects: the exact object names (as written; duplicates appear once).
        actions: the predefined action list, ``(signature, meaning)`` pairs.
        images: image file paths to show the model; empty for text-only.
        guidance: which ground-truth states are given.
        initial_state: the initial state in ``location[obj, ...]`` form, when guided.
        goal_state: the goal state (plus required flags), when guided with the goal.
        demonstration: one example from the same category.
    """

    scene_id: str
    category: str
    instruction: str
    locations: tuple[str, ...]
    objects: tuple[str, ...]
    actions: tuple[tuple[str, str], ...] = ACTION_LIST
    images: tuple[str, ...] = ()
    guidance: Guidance = Guidance.NONE
    initial_state: tuple[str, ...] | None = None
    goal_state: tuple[str, ...] | None = None
    demonstration: Demonstration | None = None


@dataclasses.dataclass(frozen=True)
class PlannerOutput:
    """What a planner produced.

    Attributes:
        plan: the parsed plan; None when the output could not be read (an invalid plan).
        plan_text: the plan as text (empty when there is none).
        raw_output: the model's raw output, if a model was involved.
        error: why there is no plan (parse failure, empty answer, API error), or None.
        engine_used: for NeuroGround, whether the symbolic engine's plan was used.
        predicted_initial: states the model wrote (NeuroGround), as text lines.
        predicted_goal: the goal the model wrote (NeuroGround), as text lines.
        meta: anything else worth recording (calls made, tokens, search statistics).
    """

    plan: Plan | None
    plan_text: str = ""
    raw_output: str | None = None
    error: str | None = None
    engine_used: bool | None = None
    predicted_initial: tuple[str, ...] | None = None
    predicted_goal: tuple[str, ...] | None = None
    meta: Mapping[str, Any] = dataclasses.field(default_factory=dict)

    @classmethod
    def from_plan(cls, plan: Plan, **kw) -> PlannerOutput:
        return cls(plan=plan, plan_text=format_plan(plan), **kw)

    @classmethod
    def failure(cls, error: str, **kw) -> PlannerOutput:
        return cls(plan=None, error=error, **kw)


@runtime_checkable
class Planner(Protocol):
    """A planner. ``scene`` is the ground truth: only oracle baselines (reference, A*,
    perturbed) may read it; model strategies must plan from ``task`` alone."""

    name: str

    def plan(self, task: PlanningTask, scene: Scene) -> PlannerOutput: ...


#: What a closed-loop planner is told after each step: the symbolic verdict, the physical one, or both.
FEEDBACK_MODES = ("symbolic", "physical", "both")


@dataclasses.dataclass(frozen=True)
class StepFeedback:
    """One executed step as a closed-loop planner sees it. A field the feedback mode hides is None.

    Attributes:
        index: 0-based position in the executed trajectory (over every plan given so far).
        action: the action's text.
        attempt: which plan it came from: 0 for the first, ``k`` for the ``k``-th replan.
        symbolic_ok: whether the step was symbolically applicable after the steps that took effect.
        symbolic_reason: why it was not (the executor's words), or None.
        physical_ok: whether the step succeeded physically.
        physical_failure: the physical failure's kind (``precondition``, ``slip``, ``drop``, ...), or None.
        physical_detail: what physics saw, in words ("" when it went well).
    """

    index: int
    action: str
    attempt: int
    symbolic_ok: bool | None = None
    symbolic_reason: str | None = None
    physical_ok: bool | None = None
    physical_failure: str | None = None
    physical_detail: str | None = None


@dataclasses.dataclass(frozen=True)
class ReplanHistory:
    """What a closed-loop planner is given when it is asked for the rest of the plan.

    Attributes:
        steps: every step executed so far, in order.
        trigger: why the planner is asked: ``failed step`` (the last step failed physically) or
            ``goal not met`` (``done()``, or the plan's end, with the goal unmet physically).
        kept: the actions that took effect: the executed steps less each failed step and each
            ``done()`` that ended a plan too early. The rest of the plan continues from them.
        plans: the plans given so far (text), the first plan first.
        replan: the number of this replan (1 for the first).
        max_replans: the replan budget of the run.
        feedback: which verdicts the steps carry (one of :data:`FEEDBACK_MODES`).
        unmet_symbolic: the goal facts not met symbolically after ``kept`` (None when hidden).
        unmet_physical: the goal facts not met physically now (None when hidden).
        holding: what the robot holds now, as physics sees it ("" for nothing; None when hidden).
        images: the current rendered views after the last step (PNG paths); empty for text only.
    """

    steps: tuple[StepFeedback, ...]
    trigger: str
    kept: tuple[str, ...]
    plans: tuple[str, ...]
    replan: int
    max_replans: int
    feedback: str = "both"
    unmet_symbolic: tuple[str, ...] | None = None
    unmet_physical: tuple[str, ...] | None = None
    holding: str | None = None
    images: tuple[str, ...] = ()

    @property
    def failed(self) -> StepFeedback | None:
        """The step that failed and triggered this replan, or None when the goal was unmet at the end."""
        return self.steps[-1] if self.trigger == "failed step" and self.steps else None


@runtime_checkable
class ClosedLoopPlanner(Planner, Protocol):
    """A planner that replans from feedback: ``replan`` returns the rest of the plan, from the state now.

    A planner without ``replan`` is open-loop: in a closed-loop run its first plan is its only one.
    """

    def replan(self, task: PlanningTask, history: ReplanHistory) -> PlannerOutput: ...


def is_closed_loop(planner) -> bool:
    """Whether ``planner`` replans from feedback (has a callable ``replan``)."""
    return callable(getattr(planner, "replan", None))


def _stable_index(key: str, n: int) -> int:
    return int.from_bytes(hashlib.sha256(key.encode()).digest()[:8], "big") % n


def choose_demonstration(
    scene: Scene, pool: Sequence[Scene], plans: Mapping[str, Plan] | Callable[[Scene], Plan | None]
) -> Demonstration | None:
    """Picks one demonstration for ``scene``: another scene of the same category.

    The choice is deterministic: candidates are sorted by id and visited from a start
    index given by a hash of the scene id; the first that has a plan to show wins. It is
    never the scene itself.

    Args:
        scene: the scene being planned.
        pool: candidate scenes (usually the same source).
        plans: a valid plan to show per candidate: a mapping by scene id, or a function
            (e.g. the reference plan if valid, else the engine's; None to skip).
    """
    cands = sorted((s for s in pool if s.category == scene.category and s.id != scene.id), key=lambda s: s.id)
    if not cands:
        return None
    plan_for = plans if callable(plans) else (lambda s: plans.get(s.id))
    start = _stable_index(scene.id, len(cands))
    for k in range(len(cands)):
        demo = cands[(start + k) % len(cands)]
        plan = plan_for(demo)
        if plan is None:
            continue
        return Demonstration(
            scene_id=demo.id,
            instruction=demo.instruction,
            locations=demo.locations,
            objects=_labels(demo),
            initial_state=tuple(demo.initial.as_text()) + _flag_lines(demo),
            goal_state=tuple(demo.goal.as_text()),
            plan=format_plan(plan),
        )
    return None


def _labels(scene: Scene) -> tuple[str, ...]:
    return tuple(dict.fromkeys(label_of(o) for o in scene.objects))


def _flag_lines(scene: Scene) -> tuple[str, ...]:
    return tuple(sorted(f"{f}({n})" for f, n in scene.initial.flags))


def make_task(
    scene: Scene,
    *,
    guidance: Guidance | str = Guidance.NONE,
    images: Sequence[str] | None = None,
    demonstration: Demonstration | None = None,
) -> PlanningTask:
    """Builds the task a planner sees for ``scene``.

    Args:
        scene: the scene.
        guidance: which ground-truth states to include.
        images: the image paths to show; default: the scene's own (release) images.
        demonstration: the one-shot example (see :func:`choose_demonstration`).
    """
    guidance = Guidance(guidance)
    initial = tuple(scene.initial.as_text()) + _flag_lines(scene) if guidance is not Guidance.NONE else None
    goal = tuple(scene.goal.as_text()) if guidance is Guidance.INITIAL_GOAL else None
    return PlanningTask(
        scene_id=scene.id,
        category=scene.category.value,
        instruction=scene.instruction,
        locations=scene.locations,
        objects=_labels(scene),
        images=tuple(scene.images if images is None else images),
        guidance=guidance,
        initial_state=initial,
        goal_state=goal,
        demonstration=demonstration,
    )


def available_planners() -> dict[str, metadata.EntryPoint]:
    """Installed planners by name (entry-point group ``cando_sim.planners``)."""
    return {ep.name: ep for ep in metadata.entry_points(group=PLANNER_GROUP)}


def load_planner(name: str, **options) -> Planner:
    """Instantiates the planner ``name`` names (an installed name or ``MODULE:NAME``) with ``options``.

    Raises:
        KeyError: for an unknown planner; the message lists the installed ones.
    """
    from cando_sim.planners import PlannerLookupError, planner_factory

    try:
        factory = planner_factory(name)
    except PlannerLookupError as err:
        raise KeyError(str(err)) from None
    return factory(**options)


def images_for(scene: Scene, source: ImageSource | str = ImageSource.ORIGINAL, *, renderer=None) -> tuple[str, ...]:
    """The image paths a prompt carries for ``scene``.

    Args:
        scene: the scene.
        source: the release's images, rendered views, both, or none (text only).
        renderer: ``f(scene) -> list of image paths`` producing rendered views; default:
            :func:`cando_sim.render.renderer` (the overview and each occupied location).
    """
    source = ImageSource(source)
    if source is ImageSource.NONE:
        return ()
    out: list[str] = list(scene.images) if source in (ImageSource.ORIGINAL, ImageSource.BOTH) else []
    if source in (ImageSource.RENDERED, ImageSource.BOTH):
        if renderer is None:
            from cando_sim.render import renderer
        out += [str(p) for p in renderer(scene)]
    return tuple(out)


def demonstration_plan(scene: Scene) -> Plan | None:
    """The plan a demonstration shows: the reference plan if it is valid, else the engine's."""
    from cando_sim.symbolic.engine import solve
    from cando_sim.symbolic.executor import NativeExecutor

    if scene.reference_plan is not None and NativeExecutor(scene).run(scene.reference_plan).valid:
        return scene.reference_plan
    result = solve(scene)
    return result.plan if result.solved else None
