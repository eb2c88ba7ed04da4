"""Validation with unified-planning's own simulator, on the problem from :mod:`.domain`.

This is the reference the native executor is held to: the same plan, grounded into the
UP problem, is stepped with ``SequentialSimulator``; the first inapplicable action, or
the unmet goals at the end, make the verdict.
"""

from __future__ import annotations

import unified_planning.shortcuts as ups

from cando_sim.plan import Plan, parse_plan
from cando_sim.scene import Scene
from cando_sim.symbolic.domain import GroundingError, SymbolicProblem, build_problem
from cando_sim.symbolic.executor import Verdict

__all__ = ["UPValidator"]


class UPValidator:
    """Validates plans on one scene with unified-planning. Build once, call :meth:`run` often.

    Use as a context manager, or call :meth:`close`, to release the simulator.
    """

    def __init__(self, scene: Scene | SymbolicProblem):
        self.symbolic = scene if isinstance(scene, SymbolicProblem) else build_problem(scene)
        self._sim = ups.SequentialSimulator(problem=self.symbolic.problem, name="sequential_simulator")
        self._init = self._sim.get_initial_state()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        self._sim.destroy()

    def run(self, plan: Plan | str) -> Verdict:
        """Simulates ``plan`` from the initial state and checks the goal."""
        if isinstance(plan, str):
            plan = parse_plan(plan)
        sim, state = self._sim, self._init
        for i, action in enumerate(plan.actions):
            try:
                inst = self.symbolic.ground(action, choose=lambda c, s=state: _first_applicable(sim, s, c))
            except GroundingError as err:
                return Verdict(False, i, str(action), f"step {i} {action}: {err}")
            if not sim.is_applicable(state, inst):
                return Verdict(False, i, str(action), f"step {i} {action}: {inst} is not applicable")
            state = sim.apply(state, inst)
        if sim.is_goal(state):
            return Verdict(True, None, None, "goal reached")
        unmet = tuple(str(g) for g in sim.get_unsatisfied_goals(state))
        return Verdict(False, None, None, "goal not reached: " + "; ".join(unmet), unmet)

    def plan_validator_agrees(self, plan: Plan) -> bool:
        """Runs UP's ``PlanValidator`` on the grounded plan; True when it says valid.

        Only meaningful for plans that ground fully (every step known and applicable).
        """
        from unified_planning.plans import SequentialPlan

        state, sim, insts = self._init, self._sim, []
        for action in plan.actions:
            inst = self.symbolic.ground(action, choose=lambda c, s=state: _first_applicable(sim, s, c))
            insts.append(inst)
            if sim.is_applicable(state, inst):
                state = sim.apply(state, inst)
        with ups.PlanValidator(problem_kind=self.symbolic.problem.kind, name="sequential_plan_validator") as v:
            return bool(v.validate(self.symbolic.problem, SequentialPlan(insts)))


def _first_applicable(sim, state, candidates):
    """For a name written several times: the first object the action applies to."""
    return next((c for c in candidates if sim.is_applicable(state, c)), candidates[0])
