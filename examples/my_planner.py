"""A plug-in planner: the smallest thing ``--planner MODULE:NAME`` runs.

Usage::

    PYTHONPATH=examples cando plan builtin/turn_off_stove --planner my_planner:BudgetPlanner
    PYTHONPATH=examples cando eval --planner my_planner:BudgetPlanner --option budget=6 \\
        --scenes builtin --out results/mine.sqlite

or from Python (``cando_sim.evaluate`` writes the same store as ``cando eval``)::

    import cando_sim
    from my_planner import BudgetPlanner

    result = cando_sim.evaluate(BudgetPlanner, scenes="builtin", options={"budget": 6}, out="results/mine.sqlite")

A planner is any object with ``plan(task, scene) -> PlannerOutput`` (see
:class:`cando_sim.planning.Planner`). ``--option KEY=VALUE`` reaches the constructor's
keyword of that name. This one is an oracle, as ``astar`` is: it reads the ground-truth
``scene`` and asks the A* engine for a shortest plan, and gives no plan when that plan is
longer than ``budget`` actions. A model strategy would read only ``task``.
"""

from __future__ import annotations

from cando_sim.planning import PlannerOutput, PlanningTask
from cando_sim.scene import Scene
from cando_sim.symbolic.engine import solve


class BudgetPlanner:
    """The engine's shortest plan, if it has at most ``budget`` actions (``done()`` counts)."""

    name = "budget"

    def __init__(self, *, budget: int = 40):
        self.budget = budget

    def plan(self, task: PlanningTask, scene: Scene) -> PlannerOutput:
        result = solve(scene)
        if not result.solved:
            return PlannerOutput.failure(f"the engine found no plan: {result.reason}")
        if len(result.plan) > self.budget:
            return PlannerOutput.failure(f"the shortest plan has {len(result.plan)} actions, over budget={self.budget}")
        return PlannerOutput.from_plan(result.plan, meta={"strategy": self.name, "budget": self.budget})


def make_planner(budget: int = 40) -> BudgetPlanner:
    """A function that returns a planner works as well as a class: ``--planner my_planner:make_planner``."""
    return BudgetPlanner(budget=budget)
