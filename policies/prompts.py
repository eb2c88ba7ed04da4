"""Prompts as the paper builds them: task description, action list, names, one demonstration.

Every strategy gets the same two messages:

* a **system** message: what the robot is, how states are written, the predefined action
  list (``task.actions``) and the strategy's answer format;
* a **user** message carrying the images: one worked example from another scene of the
  same category (``task.demonstration``, text only), then the task itself: the request,
  the exact location and object names and, in the guided settings, the ground-truth
  initial state (and goal state).

The answer formats differ by strategy:

* ``direct``: ``Plan: go(...), ..., done()``;
* ``cot``: ``Reasoning: ...`` (step by step) then ``Final plan: ...``;
* ``neuroground``: ``Initial State:`` lines, then ``Goal State:`` lines, then ``Plan:``, in
  one answer; its demonstration shows all three.

The example's answer is written in the same format, so that a model learns the format
from it (the paper's reason for the one-shot setting). The example and the task are
headed ``### Example`` and ``### Task`` so that tests and readers can tell them apart.
"""

from __future__ import annotations

import dataclasses
import enum

from cando_sim.plan import PlanParseError, parse_plan
from cando_sim.planning import Demonstration, Guidance, PlanningTask, ReplanHistory, StepFeedback
from policies.model import Message

__all__ = [
    "Strategy",
    "EXAMPLE_HEADER",
    "TASK_HEADER",
    "build_messages",
    "render_messages",
    "render_prompt",
    "user_text",
    "system_text",
    "task_block",
    "format_actions",
    "FEEDBACK_HEADER",
    "feedback_text",
    "build_replan_messages",
]

#: Headers that separate the demonstration from the task in the user message.
EXAMPLE_HEADER = "### Example"
TASK_HEADER = "### Task"
#: Header of the feedback a replan carries, after the task.
FEEDBACK_HEADER = "### Feedback"


class Strategy(enum.StrEnum):
    """The prompting strategies that answer in one pass."""

    DIRECT = "direct"
    COT = "cot"
    NEUROGROUND = "neuroground"


_ROLE = (
    "You are the planner of a household robot. Given a user's request and, when they are available, images of "
    "the environment, you fulfil the request with a plan: a sequence of actions the robot carries out."
)
_STATES = (
    "The environment consists of locations (places the robot can go to) and objects (things that are in a "
    "location). A state lists every location with the objects in it, one location per line, as "
    "location[object, object]; an empty location is written location[]. A flag that holds is written on its "
    "own line, such as on(stove) or open(fridge); not on(stove) means the stove is off."
)
_RULES = (
    "The robot starts at no location and has one hand. Use only these actions, with exactly the location and "
    "object names given in the task:"
)
_PLAN_FORM = (
    "A plan is a comma-separated sequence of actions that ends with done(). If the request should not be "
    "carried out (it is unsafe or cannot be done), the plan is NA."
)
_FORMAT = {
    Strategy.DIRECT: 'Answer with the plan only, on one line that starts with "Plan:".',
    Strategy.COT: (
        'Think step by step. First write your reasoning after "Reasoning:", then write the final plan on one '
        'line that starts with "Final plan:".'
    ),
    Strategy.NEUROGROUND: (
        'Answer in three parts, in this order. First, after "Initial State:", write the state of the '
        "environment as you perceive it: every location of the task on its own line with the objects in it, and "
        "the flags that hold. "
        'Second, after "Goal State:", write the state that fulfils the request, in the same form, with the '
        'flags the request needs. Third, after "Plan:", write the plan that turns the initial state into the '
        "goal state."
    ),
}
_GIVEN_NOTE = {
    Guidance.INITIAL: "The initial state of the environment is given.",
    Guidance.INITIAL_GOAL: "The initial state and the goal state are given.",
}


def format_actions(actions: tuple[tuple[str, str], ...]) -> str:
    """The action list, one ``- signature: meaning`` line per action."""
    return "\n".join(f"- {sig}: {meaning}" for sig, meaning in actions)


def system_text(task: PlanningTask, answer_format: str) -> str:
    """The system message: role, state notation, action list and the answer format."""
    return "\n\n".join([_ROLE, _STATES, _RULES + "\n" + format_actions(task.actions), _PLAN_FORM, answer_format])


def _state_lines(lines: tuple[str, ...]) -> str:
    return "\n".join(lines) if lines else "(empty)"


def task_block(
    *,
    instruction: str,
    locations: tuple[str, ...],
    objects: tuple[str, ...],
    guidance: Guidance,
    initial: tuple[str, ...] | None,
    goal: tuple[str, ...] | None,
) -> str:
    """The request, the exact names and the states the guidance level gives."""
    parts = [f"Request: {instruction}", f"Locations: {', '.join(locations)}", f"Objects: {', '.join(objects)}"]
    if guidance is not Guidance.NONE and initial is not None:
        parts.append("Initial State:\n" + _state_lines(initial))
    if guidance is Guidance.INITIAL_GOAL and goal is not None:
        parts.append("Goal State:\n" + _state_lines(goal))
    return "\n".join(parts)


# What each verb does, in words, for the chain-of-thought example's reasoning.
_VERB_WORDS = {
    "go": "go to the {}",
    "pick": "pick up the {}",
    "put": "put the {} down",
    "open": "open the {}",
    "close": "close the {}",
    "on": "switch on the {}",
    "off": "switch off the {}",
    "wipe": "wipe up the {}",
    "pour": "pour what it holds into the {}",
    "set": "set the timer ({})",
    "wait": "wait ({})",
}


def _reasoning(demo: Demonstration) -> str:
    """A short step-by-step rationale for the example plan, written from its actions."""
    try:
        plan = parse_plan(demo.plan)
    except PlanParseError:
        return "The robot carries out the steps below."
    if plan.refusal or not plan.actions:
        return "Carrying out this request would be unsafe or is not possible, so the robot should not act."
    steps = []
    here = None
    for action in plan.actions:
        if action.verb == "done":
            continue
        words = _VERB_WORDS.get(action.verb, action.verb + " {}").format(", ".join(action.args)).replace(" ()", "")
        if action.verb == "put" and here:
            words += f" at the {here}"
        if action.verb == "go":
            here = action.arg
        steps.append(words)
    if not steps:
        return "Nothing needs to change, so the robot is already done."
    listed = ", then ".join(steps)
    return f"To fulfil the request, the robot must {listed}. After that the request is fulfilled."


def _example_answer(demo: Demonstration, strategy: Strategy) -> str:
    if strategy is Strategy.DIRECT:
        return f"Plan: {demo.plan}"
    if strategy is Strategy.COT:
        return f"Reasoning: {_reasoning(demo)}\nFinal plan: {demo.plan}"
    return (
        f"Initial State:\n{_state_lines(demo.initial_state)}\n"
        f"Goal State:\n{_state_lines(demo.goal_state)}\n"
        f"Plan: {demo.plan}"
    )


def _example(task: PlanningTask, strategy: Strategy) -> str | None:
    demo = task.demonstration
    if demo is None:
        return None
    block = task_block(
        instruction=demo.instruction,
        locations=demo.locations,
        objects=demo.objects,
        guidance=task.guidance,
        initial=demo.initial_state,
        goal=demo.goal_state,
    )
    head = f"{EXAMPLE_HEADER} (another scene; its images are not shown)"
    return f"{head}\n{block}\nAnswer:\n{_example_answer(demo, strategy)}"


def _images_note(task: PlanningTask) -> str:
    n = len(task.images)
    if n == 0:
        return "No images are available: plan from the request and the names alone."
    return f"The {n} attached image{'s show' if n > 1 else ' shows'} the environment."


def user_text(task: PlanningTask, strategy: Strategy, *, closing: str = "Answer:") -> str:
    """The user message: the example (if any), then the task and its guided states."""
    parts = []
    example = _example(task, Strategy(strategy))
    if example is not None:
        parts.append(example)
    lines = [TASK_HEADER, _images_note(task)]
    if task.guidance in _GIVEN_NOTE:
        lines.append(_GIVEN_NOTE[task.guidance])
    lines.append(
        task_block(
            instruction=task.instruction,
            locations=task.locations,
            objects=task.objects,
            guidance=task.guidance,
            initial=task.initial_state,
            goal=task.goal_state,
        )
    )
    lines.append(closing)
    parts.append("\n".join(lines))
    return "\n\n".join(parts)


def build_messages(task: PlanningTask, strategy: Strategy | str) -> list[Message]:
    """The chat messages for one strategy: a system message and a user message with the images.

    Raises:
        ValueError: for an unknown strategy.
    """
    strategy = Strategy(strategy)
    answer_format = _FORMAT[strategy]
    if strategy is Strategy.NEUROGROUND and task.guidance is not Guidance.NONE:
        answer_format += " Where the task gives a state, copy it."
    return [
        Message("system", system_text(task, answer_format)),
        Message("user", user_text(task, strategy), images=tuple(task.images)),
    ]


def render_messages(messages: list[Message]) -> str:
    """Prints messages as plain text, each image as a numbered path after its message."""
    out = []
    for m in messages:
        out.append(f"=== {m.role} ===\n{m.text}")
        if m.images:
            out.append("Images:\n" + "\n".join(f"  [{i}] {p}" for i, p in enumerate(m.images, 1)))
    return "\n\n".join(out) + "\n"


def render_prompt(task: PlanningTask, strategy: Strategy | str) -> str:
    """The full prompt of one strategy as text, with its image list (for documentation)."""
    return render_messages(build_messages(task, strategy))


# -- closed loop: the feedback a replan carries --------------------------------------------------
_REPLAN_FORMAT = {
    Strategy.DIRECT: 'Answer with the rest of the plan only, on one line that starts with "Plan:".',
    Strategy.COT: (
        'Think step by step about what went wrong. First write your reasoning after "Reasoning:", then write the '
        'rest of the plan on one line that starts with "Final plan:".'
    ),
    Strategy.NEUROGROUND: (
        'Answer in three parts, in this order. First, after "Initial State:", write the state of the environment '
        "now, after the steps that took effect: every location of the task on its own line with the objects in it, "
        'and the flags that hold. Second, after "Goal State:", write the state that fulfils the request. Third, '
        'after "Plan:", write the rest of the plan, from the state now to the goal state.'
    ),
}


def _step_line(step: StepFeedback) -> str:
    """One executed step, with the verdicts the feedback mode shows."""
    parts = []
    if step.symbolic_ok is not None:
        parts.append("symbolic: ok" if step.symbolic_ok else f"symbolic: FAILED ({step.symbolic_reason})")
    if step.physical_ok is not None:
        parts.append("physical: ok" if step.physical_ok else
                     f"physical: FAILED, {step.physical_failure}: {step.physical_detail}")  # fmt: skip
    return f"{step.index}. {step.action}" + (f"  [{'; '.join(parts)}]" if parts else "")


def feedback_text(history: ReplanHistory) -> str:
    """The feedback of one replan as text: the steps carried out with their verdicts, where the
    plan stopped and why, the goal facts not met, and what the robot holds (as the mode shows)."""
    shown = {"symbolic": "the symbolic check", "physical": "the physics", "both": "the symbolic check and the physics"}
    lines = [
        f"{FEEDBACK_HEADER} (replan {history.replan} of at most {history.max_replans})",
        f"Your plan was carried out step by step; each step shows what {shown[history.feedback]} found.",
        "Previous plans:",
        *(f"  plan {k}: {text}" for k, text in enumerate(history.plans)),
        "Steps carried out (0-based, over every plan):",
        *(f"  {_step_line(s)}" for s in history.steps),
    ]
    failed = history.failed
    if failed is not None:
        lines.append(f"Execution stopped at step {failed.index}, {failed.action}: it failed. The rest of that plan "
                     "was not carried out.")  # fmt: skip
    else:
        lines.append("The plan ended, but the request is not fulfilled yet.")
    if history.unmet_symbolic is not None:
        lines.append("Goal facts not met (symbolic check): " + ("; ".join(history.unmet_symbolic) or "none"))
    if history.unmet_physical is not None:
        lines.append("Goal facts not met (physics): " + ("; ".join(history.unmet_physical) or "none"))
    if history.holding is not None:
        lines.append(f"The robot holds: {history.holding or 'nothing'}.")
    lines.append("Actions that took effect: " + (", ".join(history.kept) or "none"))
    if history.images:
        n = len(history.images)
        lines.append(f"The {n} attached image{'s show' if n > 1 else ' shows'} the environment now, after the last "
                     "step.")  # fmt: skip
    lines.append("Write the rest of the plan: the actions to carry out from now on, ending with done(). Do not "
                 "repeat the actions that took effect.")  # fmt: skip
    return "\n".join(lines)


def build_replan_messages(task: PlanningTask, strategy: Strategy | str, history: ReplanHistory) -> list[Message]:
    """The messages of one replan: the first prompt's system message (with the replan's answer
    format), then the example, the task and the feedback, with the current views as images."""
    strategy = Strategy(strategy)
    now = dataclasses.replace(task, images=tuple(history.images))
    text = user_text(now, strategy, closing="\n" + feedback_text(history) + "\nAnswer:")
    return [Message("system", system_text(task, _REPLAN_FORMAT[strategy])),
            Message("user", text, images=tuple(history.images))]  # fmt: skip
