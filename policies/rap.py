"""Reasoning via Planning (RAP; Hao et al., 2023): Monte Carlo tree search with the model as world model.

The model plays three parts, each asked in its own query:

* **policy** (``propose``): given the state and the actions so far, up to ``width``
  candidate next actions, best first;
* **reward** (``reward``): how useful an action is from a state, a score from 0 to 10
  (RAP's self-evaluation); taking ``done()`` also asks ``goal-check``, a yes/no "is the
  request fulfilled", which adds ``goal_bonus`` to the trajectory's value;
* **world model** (``predict``): the state after an action, in ``location[obj, ...]``
  form plus a ``robot:`` line (where the robot is, what it holds).

The first state comes from the task when it is given (guided settings), else from an
``initial-state`` query on the images.

Search, per iteration (as in RAP's MCTS):

1. *selection*: from the root, unvisited children first (highest score first), then
   UCT, ``Q + exploration * sqrt(ln N / n)``; a child's next state is predicted when
   it is first visited;
2. *expansion*: the leaf's candidate actions are proposed and scored;
3. *simulation*: from the leaf, the highest-scored action is taken until ``done()``, a
   dead end or ``depth`` actions;
4. *back-propagation*: every node on the path adds the trajectory's value, the mean
   step score (in [0, 1]) plus ``goal_bonus`` if it ends in ``done()`` with the goal
   reached.

The answer is the explored path to ``done()`` with the goal reached and the highest
value; if none was found, the path of highest-Q children, with ``done()`` appended.

Every query's user message starts with ``Query: <kind>`` and writes the state after
``State:``, the actions so far after ``Actions so far:`` and the action under judgement
on the last ``Action:`` line (``predict`` shows worked transitions from the
demonstration first), so a scripted model can answer deterministically (see the tests).
The images go with every query but ``predict``: the world model works on the text state.
Ties between equal scores are broken by proposal order, and between equal UCT values
by a generator seeded with ``seed``.

Cost: each node costs one ``reward`` call when proposed, one ``predict`` (or
``goal-check``) call when visited and one ``propose`` call when expanded; with the
defaults a search makes at most a few hundred calls, usually far fewer.
"""

from __future__ import annotations

import dataclasses
import enum
import math
import random
import re
from typing import Any

from cando_sim.answers import extract_actions, find_state_section, parse_state_block, unknown_names
from cando_sim.plan import Action, Plan, PlanParseError, format_plan, parse_plan
from cando_sim.planning import Demonstration, PlannerOutput, PlanningTask
from cando_sim.scene import Scene
from cando_sim.symbolic.executor import NativeExecutor
from policies.model import ChatModel, Message, ModelError
from policies.neuroground import GroundingError, scene_from_states
from policies.prompts import system_text, task_block
from policies.strategies import CallLog, ModelHandle, task_names

__all__ = ["Query", "RAPPlanner", "NO_ROBOT"]

#: The robot line of the first state: the robot starts nowhere with an empty hand.
NO_ROBOT = "robot: at no location, holding nothing"

_ROBOT = re.compile(r"^\W*robot\s*:\s*(?P<rest>.+)$", re.I | re.M)
_NEXT_STATE = re.compile(r"^[\s#*_>\-]*(?:next|new|resulting)\s+state\s*[*_]*\s*[:：]", re.I | re.M)
_SCORE = re.compile(r"score\W{0,3}(\d+(?:\.\d+)?)", re.I)
_NUMBER = re.compile(r"(?<![\w.])(\d+(?:\.\d+)?)")
_YES_NO = re.compile(r"\b(yes|no)\b", re.I)
_ANSWER = re.compile(r"answer\s*[:：]", re.I)
#: Scores are asked on a 0-10 scale and normalised to [0, 1].
MAX_SCORE = 10.0


class Query(enum.StrEnum):
    """The kinds of question RAP asks; each user message starts with ``Query: <kind>``."""

    INITIAL = "initial-state"
    PROPOSE = "propose"
    PREDICT = "predict"
    REWARD = "reward"
    GOAL = "goal-check"


_SYSTEM_FORMAT = (
    "You take part in a search for the plan. Each message asks one question, named on its first line "
    "(Query: initial-state, propose, predict, reward or goal-check). Answer exactly in the form that "
    "question asks for. States are written as described above, followed by one line "
    '"robot: at <location>, holding <object>" (or "at no location", "holding nothing").'
)


@dataclasses.dataclass(eq=False)
class _Node:
    """A search node: the action that led here, its score, and the state after it."""

    action: Action | None
    parent: _Node | None
    depth: int
    score: float = 0.0
    state: str | None = None
    children: list[_Node] | None = None
    visits: int = 0
    value_sum: float = 0.0
    goal: bool | None = None
    order: int = 0

    def history(self) -> list[Action]:
        out, node = [], self
        while node is not None and node.action is not None:
            out.append(node.action)
            node = node.parent
        return out[::-1]

    @property
    def q(self) -> float:
        return self.value_sum / self.visits if self.visits else self.score


def _state_text(answer: str, *, names: tuple[str, ...], section: re.Pattern | None = None) -> str:
    """The canonical text of a state the model wrote: its items and flags, then the robot line.

    Falls back to the answer as written when it holds no ``location[...]`` item.
    """
    text = answer
    if section is not None:
        heads = list(section.finditer(answer))
        if heads:
            text = answer[heads[-1].end() :]
        robots = _ROBOT.findall(text)
    else:
        block = find_state_section(answer, "initial")
        text = block if block is not None else answer
        robots = _ROBOT.findall(answer)
    parsed = parse_state_block(_ROBOT.sub("", text), names=names)
    if parsed.empty:
        return answer.strip()
    robot_line = (f"robot: {robots[-1].strip()}",) if robots else ()
    return "\n".join(parsed.lines() + robot_line)


def _score(answer: str) -> float | None:
    m = _SCORE.search(answer) or _NUMBER.search(answer)
    if not m:
        return None
    return min(max(float(m.group(1)), 0.0), MAX_SCORE) / MAX_SCORE


def _yes(answer: str) -> bool:
    m = _ANSWER.search(answer)
    found = _YES_NO.search(answer, m.end() if m else 0) or _YES_NO.search(answer)
    return bool(found) and found.group(1).lower() == "yes"


def _actions_text(actions: list[Action]) -> str:
    return format_plan(actions) if actions else "none"


def _example_transitions(task: PlanningTask) -> str | None:
    """Worked ``predict`` examples from the demonstration: its first two actions, executed."""
    demo = task.demonstration
    if demo is None:
        return None
    try:
        plan = parse_plan(demo.plan)
        scene = scene_from_states(_demo_task(task, demo), *(parse_state_block("\n".join(s)) for s in
                                                              (demo.initial_state, demo.goal_state)))  # fmt: skip
    except (PlanParseError, GroundingError):
        return None
    steps = [a for a in plan.actions if a.verb != "done"][:2]
    if not steps:
        return None
    ex = NativeExecutor(scene)
    out = []
    for k, action in enumerate(steps):
        before, after = (_executed_state(ex, steps[:j]) for j in (k, k + 1))
        out.append(f"State:\n{before}\nAction: {action}\nNext State:\n{after}")
    return "\n\n".join(out)


def _demo_task(task: PlanningTask, demo: Demonstration) -> PlanningTask:
    return dataclasses.replace(
        task,
        scene_id=demo.scene_id,
        instruction=demo.instruction,
        locations=demo.locations,
        objects=demo.objects,
        initial_state=None,
        goal_state=None,
        demonstration=None,
    )


def _executed_state(ex: NativeExecutor, prefix: list[Action]) -> str:
    state = ex.final_state(Plan(tuple(prefix)))
    flags = sorted(f"{f}({n})" for f, n in state.flags)
    at, held = "no location", "nothing"
    for a in prefix:  # the executor does not expose the robot; replay it from the actions
        if a.verb == "go":
            at = a.arg
        elif a.verb == "pick":
            held = a.arg
        elif a.verb == "put":
            held = "nothing"
    return "\n".join(state.as_text() + flags + [f"robot: at {at}, holding {held}"])


class _Search:
    """One MCTS run for one task."""

    def __init__(self, planner: RAPPlanner, task: PlanningTask, log: CallLog):
        self.p = planner
        self.task = task
        self.log = log
        self.names = task_names(task)
        self.rng = random.Random(planner.seed if planner.seed is not None else 0)
        self.system = system_text(task, _SYSTEM_FORMAT + self._demo_text())
        self.context = task_block(
            instruction=task.instruction,
            locations=task.locations,
            objects=task.objects,
            guidance=task.guidance,
            initial=task.initial_state,
            goal=task.goal_state,
        )
        self.examples = _example_transitions(task)
        self.nodes = 0
        self.unscored = 0
        self.done_nodes: list[_Node] = []

    def _demo_text(self) -> str:
        demo = self.task.demonstration
        if demo is None:
            return ""
        return f"\n\nA full plan for another scene of the same kind:\nRequest: {demo.instruction}\nPlan: {demo.plan}"

    # -- queries -------------------------------------------------------------------
    def _ask(self, kind: Query, body: str, *, images: bool) -> str:
        msgs = [
            Message("system", self.system),
            Message("user", f"Query: {kind}\n{body}", images=tuple(self.task.images) if images else ()),
        ]
        return self.p.model.ask(msgs, self.log, kind=str(kind))

    def initial_state(self) -> str:
        if self.task.initial_state is not None:
            return "\n".join(self.task.initial_state) + "\n" + NO_ROBOT
        answer = self._ask(
            Query.INITIAL,
            f'{self.context}\nLook at the images and write the current state after "Initial State:": every '
            "location on its own line with the objects in it, and the flags that hold.",
            images=True,
        )
        text = _state_text(answer, names=self.names)
        return text if _ROBOT.search(text) else text + "\n" + NO_ROBOT

    def propose(self, node: _Node) -> list[Action]:
        answer = self._ask(
            Query.PROPOSE,
            f"{self.context}\nState:\n{node.state}\nActions so far: {_actions_text(node.history())}\n"
            f"Propose up to {self.p.width} different next actions from the action list, one per line, best "
            "first. Propose done() when the request is fulfilled or should not be carried out.\nActions:",
            images=True,
        )
        out: list[Action] = []
        for text in extract_actions(answer):
            try:
                action = parse_plan(text).actions[0]
            except (PlanParseError, IndexError):
                continue
            if action not in out:
                out.append(action)
        return out[: self.p.width]

    def reward(self, node: _Node, action: Action) -> float:
        answer = self._ask(
            Query.REWARD,
            f"{self.context}\nState:\n{node.state}\nActions so far: {_actions_text(node.history())}\n"
            f"Action: {action}\nHow much does this action help to fulfil the request from this state? Answer "
            'with a score from 0 (useless, impossible or harmful) to 10 (the right next step) after "Score:".',
            images=True,
        )
        score = _score(answer)
        if score is None:
            self.unscored += 1
            return 0.0
        return score

    def predict(self, node: _Node) -> str:
        """The world model: the state after ``node``'s action, from its parent's state."""
        example = f"Examples from another scene:\n{self.examples}\n\n" if self.examples else ""
        answer = self._ask(
            Query.PREDICT,
            f"{example}State:\n{node.parent.state}\nActions so far: {_actions_text(node.parent.history())}\n"
            f'Action: {node.action}\nWrite the state after this action after "Next State:", in the same form, '
            "with the robot line.",
            images=False,
        )
        return _state_text(answer, names=self.names, section=_NEXT_STATE)

    def goal_reached(self, node: _Node) -> bool:
        answer = self._ask(
            Query.GOAL,
            f"{self.context}\nState:\n{node.state}\nActions so far: {_actions_text(node.history())}\n"
            "Is the request now fulfilled (or, if it should not be carried out, has the robot rightly left "
            'everything as it was)? Answer yes or no after "Answer:".',
            images=True,
        )
        return _yes(answer)

    # -- the tree ------------------------------------------------------------------
    def _terminal(self, node: _Node) -> bool:
        return (
            (node.action is not None and node.action.verb == "done")
            or node.depth >= self.p.depth
            or node.children == []
        )

    def _visit(self, node: _Node) -> None:
        """Predicts the state after the node's action, on its first visit."""
        if node.state is not None:
            return
        if node.action.verb == "done":
            node.state = node.parent.state
            node.goal = self.goal_reached(node.parent)
            self.done_nodes.append(node)
        else:
            node.state = self.predict(node)

    def _expand(self, node: _Node) -> None:
        if node.children is not None:
            return
        node.children = []
        for action in self.propose(node):
            self.nodes += 1
            child = _Node(action, node, node.depth + 1, score=self.reward(node, action), order=self.nodes)
            node.children.append(child)

    def _select(self, node: _Node) -> _Node:
        unvisited = [c for c in node.children if c.visits == 0]
        if unvisited:
            return max(unvisited, key=lambda c: (c.score, -c.order))
        log_n = math.log(max(node.visits, 1))
        best = max(c.q + self.p.exploration * math.sqrt(log_n / c.visits) for c in node.children)
        ties = [c for c in node.children if math.isclose(c.q + self.p.exploration * math.sqrt(log_n / c.visits), best)]
        return ties[0] if len(ties) == 1 else self.rng.choice(ties)

    def iterate(self, root: _Node) -> None:
        path, node = [root], root
        while node.children and not self._terminal(node):  # selection
            node = self._select(node)
            self._visit(node)
            path.append(node)
        if not self._terminal(node):  # expansion, then greedy simulation
            self._expand(node)
            while node.children and not self._terminal(node):
                node = max(node.children, key=lambda c: (c.score, -c.order))
                self._visit(node)
                path.append(node)
                if not self._terminal(node):
                    self._expand(node)
        value = self.value(path[-1])
        for n in path:  # back-propagation
            n.visits += 1
            n.value_sum += value

    def value(self, node: _Node) -> float:
        scores, n = [], node
        while n.parent is not None:
            scores.append(n.score)
            n = n.parent
        mean = sum(scores) / len(scores) if scores else 0.0
        return mean + (self.p.goal_bonus if node.goal else 0.0)

    def best(self, root: _Node) -> tuple[list[Action], float | None]:
        """The answer and its value: the best path to a reached goal, else the highest-Q path plus done()."""
        reached = [n for n in self.done_nodes if n.goal]
        if reached:
            node = max(reached, key=lambda n: (self.value(n), n.visits, -n.order))
            return node.history(), self.value(node)
        node = root
        while node.children and any(c.visits for c in node.children):
            node = max((c for c in node.children if c.visits), key=lambda c: (c.q, c.visits, -c.order))
        actions = node.history()
        if not actions or actions[-1].verb != "done":
            actions.append(Action("done"))
        return actions, None


class RAPPlanner:
    """Reasoning via Planning: MCTS over actions with the model as policy, reward and world model.

    Args:
        model: a ``"provider:model"`` spec or a :class:`ChatModel`.
        base_url: the server for OpenAI-compatible specs.
        temperature: sampling temperature for every call.
        seed: the sampling seed, also the seed of the search's tie-breaking.
        max_tokens: the answer length limit of every call.
        iterations: MCTS iterations.
        depth: the most actions in a path (``done()`` included).
        width: the most candidate actions proposed per state.
        exploration: the UCT exploration constant ``c``.
        goal_bonus: the value added to a trajectory that ends with the goal reached.
    """

    name = "rap"

    def __init__(
        self,
        *,
        model: str | ChatModel | None = None,
        base_url: str | None = None,
        temperature: float = 0.0,
        seed: int | None = None,
        max_tokens: int = 1024,
        iterations: int = 10,
        depth: int = 16,
        width: int = 3,
        exploration: float = 1.0,
        goal_bonus: float = 1.0,
    ):
        for label, value in (("iterations", iterations), ("depth", depth), ("width", width)):
            if value < 1:
                raise ValueError(f"{label} must be >= 1, got {value}")
        if exploration < 0:
            raise ValueError(f"exploration must be >= 0, got {exploration}")
        self.model = ModelHandle(
            model, base_url=base_url, temperature=temperature, seed=seed, max_tokens=max_tokens, planner=self.name
        )
        self.seed = seed
        self.iterations = iterations
        self.depth = depth
        self.width = width
        self.exploration = exploration
        self.goal_bonus = goal_bonus

    def preflight(self, *, network: bool = True) -> list[str]:
        """Checks the model's configuration before a sweep (see :meth:`ModelHandle.preflight`)."""
        return self.model.preflight(network=network)

    def cost_estimate(self, task: PlanningTask) -> dict[str, int]:
        """The most a search of ``task`` may cost, without asking (see the module docstring).

        Each iteration visits, expands and simulates at most ``depth`` nodes, each costing one
        ``propose``, ``width`` ``reward`` calls and one ``predict``; plus the first state's
        query. Every call carries the system prompt, the task, and (but ``predict``) the images.
        """
        search = _Search(self, task, CallLog())
        calls = 1 + self.iterations * self.depth * (2 + self.width)
        per_call = len(search.system) + len(search.context)
        return {"calls": calls, "input_chars": calls * per_call, "images": calls * len(task.images),
                "max_output_tokens": calls * self.model.max_tokens}  # fmt: skip

    def plan(self, task: PlanningTask, scene: Scene | None = None) -> PlannerOutput:
        """Searches from ``task`` alone; ``scene`` (the ground truth) is never read."""
        del scene  # model strategies must not see the ground truth
        log = CallLog(model=self.model.name)
        search = _Search(self, task, log)
        meta: dict[str, Any] = {"strategy": self.name}
        root = _Node(None, None, 0)
        done_iterations = 0
        try:
            root.state = search.initial_state()
            for _ in range(self.iterations):
                search.iterate(root)
                done_iterations += 1
        except ModelError as err:
            stats = self._stats(search, root, done_iterations)
            meta |= {"search": stats} | log.meta() | {"model_error": True}
            return PlannerOutput.failure(f"model error: {err}", meta=meta)
        stats = self._stats(search, root, done_iterations)
        if not root.children:
            return PlannerOutput.failure(
                "the model proposed no actions from the initial state",
                meta=meta | {"search": stats} | log.meta(),
            )
        actions, value = search.best(root)
        plan = Plan(tuple(actions))
        stats |= {"goal_reached": value is not None, "value": value}
        meta |= {"search": stats, "initial_state": root.state} | log.meta()
        bad = unknown_names(plan, task_names(task))
        if bad:
            meta["unknown_names"] = list(bad)
            meta["warning"] = f"plan uses unknown names {list(bad)}"
        return PlannerOutput.from_plan(plan, meta=meta)

    @staticmethod
    def _stats(search: _Search, root: _Node, iterations: int) -> dict[str, Any]:
        return {
            "iterations": iterations,
            "nodes": search.nodes,
            "terminal_paths": len(search.done_nodes),
            "goal_paths": sum(1 for n in search.done_nodes if n.goal),
            "unscored": search.unscored,
            "root_visits": root.visits,
            "root_children": [
                {"action": str(c.action), "visits": c.visits, "q": round(c.q, 4), "score": c.score}
                for c in root.children or []
            ],
        }
