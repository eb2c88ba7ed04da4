"""Oracle and control baselines: they read the ground-truth scene, which model strategies never do.

* :class:`ReferencePlanner`: the scene's human plan, an upper reference for the release;
* :class:`AStarPlanner`: the A* engine on the true states (shortest valid plans);
* :class:`RandomPlanner`: uniform grounded actions, a floor;
* :class:`PerturbedPlanner`: a valid plan with ``k`` random edits, to measure how
  sharply validity falls off near a correct plan.

The random baselines are deterministic per ``(seed, scene id)``: each scene draws from
its own generator, so results do not depend on the order scenes are planned in.
"""

from __future__ import annotations

import hashlib
import random

from cando_sim.plan import Action, Plan
from cando_sim.planning import PlannerOutput, PlanningTask
from cando_sim.scene import Scene
from cando_sim.symbolic import engine
from cando_sim.symbolic.executor import NativeExecutor

__all__ = ["ReferencePlanner", "AStarPlanner", "RandomPlanner", "PerturbedPlanner", "EDITS"]

#: The edits :class:`PerturbedPlanner` draws from.
EDITS = ("drop", "swap", "insert", "replace")
#: Plan length of :class:`RandomPlanner` when the engine cannot solve the scene (the
#: release's median human plan length).
DEFAULT_RANDOM_LENGTH = 8


def _rng(kind: str, seed: int, scene_id: str) -> random.Random:
    digest = hashlib.sha256(f"{kind}:{seed}:{scene_id}".encode()).digest()
    return random.Random(int.from_bytes(digest[:8], "big"))


class ReferencePlanner:
    """The scene's human reference plan, as written (``NA.`` stays the empty refusal plan)."""

    name = "reference"

    def plan(self, task: PlanningTask, scene: Scene) -> PlannerOutput:
        if scene.reference_plan is None:
            return PlannerOutput.failure("no reference plan")
        return PlannerOutput.from_plan(scene.reference_plan, meta={"strategy": self.name})


class AStarPlanner:
    """The A* engine on the ground-truth states: shortest plans where the goal is reachable.

    Args:
        use_cache: reuse the engine's on-disk cache.
    """

    name = "astar"

    def __init__(self, *, use_cache: bool = True):
        self.use_cache = use_cache

    def plan(self, task: PlanningTask, scene: Scene) -> PlannerOutput:
        result = engine.solve(scene, use_cache=self.use_cache)
        meta = {"strategy": self.name, "seconds": result.seconds, "cached": result.cached, "reason": result.reason}
        if not result.solved:
            return PlannerOutput.failure(result.reason, meta=meta)
        return PlannerOutput.from_plan(result.plan, meta=meta)


def _engine_length(scene: Scene) -> int:
    """The engine plan's length, or the default when the scene is unsolvable."""
    result = engine.solve(scene)
    return result.length if result.solved else DEFAULT_RANDOM_LENGTH


class RandomPlanner:
    """Uniformly random grounded actions (:meth:`NativeExecutor.actions`).

    The goal is read only through the engine plan's length, which sets the default plan
    length, so the baseline is as long as a shortest solution but blind otherwise.

    Args:
        seed: the random seed; each scene draws from ``(seed, scene id)``.
        length: the plan length; default: the engine plan's length, or 8 when unsolvable.
    """

    name = "random"

    def __init__(self, *, seed: int = 0, length: int | None = None):
        if length is not None and length < 0:
            raise ValueError(f"length must be >= 0, got {length}")
        self.seed = seed
        self.length = length

    def plan(self, task: PlanningTask, scene: Scene) -> PlannerOutput:
        actions = NativeExecutor(scene).actions()
        n = self.length if self.length is not None else _engine_length(scene)
        rng = _rng(self.name, self.seed, scene.id)
        plan = Plan(tuple(rng.choice(actions) for _ in range(n)))
        return PlannerOutput.from_plan(plan, meta={"strategy": self.name, "seed": self.seed, "length": n})


def perturb(plan: Plan, k: int, rng: random.Random, pool: tuple[Action, ...]) -> tuple[Plan, list[str]]:
    """Applies ``k`` random edits to ``plan``; returns the new plan and the edits made.

    Each edit changes the plan: a swap exchanges two different actions, a replacement
    draws a different action. An edit that cannot apply (a swap in a plan whose actions
    are all alike, a drop from an empty plan) becomes an insertion.
    """
    steps = list(plan.actions)
    edits = []
    for _ in range(k):
        edit = rng.choice(EDITS)
        distinct = [(i, j) for i in range(len(steps)) for j in range(i + 1, len(steps)) if steps[i] != steps[j]]
        if (edit == "drop" and not steps) or (edit == "replace" and not steps) or (edit == "swap" and not distinct):
            edit = "insert"
        if edit == "drop":
            i = rng.randrange(len(steps))
            edits.append(f"drop {i} {steps.pop(i)}")
        elif edit == "swap":
            i, j = rng.choice(distinct)
            steps[i], steps[j] = steps[j], steps[i]
            edits.append(f"swap {i} {j}")
        elif edit == "insert":
            i = rng.randrange(len(steps) + 1)
            steps.insert(i, rng.choice(pool))
            edits.append(f"insert {i} {steps[i]}")
        else:
            i = rng.randrange(len(steps))
            new = rng.choice([a for a in pool if a != steps[i]])
            edits.append(f"replace {i} {steps[i]} -> {new}")
            steps[i] = new
    return Plan(tuple(steps)), edits


class PerturbedPlanner:
    """A valid plan (the reference or the engine's) with ``k`` random edits.

    Args:
        k: the number of edits (drop, swap, insert or replace, drawn uniformly).
        seed: the random seed; each scene draws from ``(seed, scene id)``.
        base: ``"reference"`` (the human plan) or ``"astar"`` (the engine's plan).
    """

    name = "perturbed"

    def __init__(self, *, k: int = 1, seed: int = 0, base: str = "reference"):
        if base not in ("reference", "astar"):
            raise ValueError(f"base must be 'reference' or 'astar', got {base!r}")
        if k < 0:
            raise ValueError(f"k must be >= 0, got {k}")
        self.k = k
        self.seed = seed
        self.base = base

    def plan(self, task: PlanningTask, scene: Scene) -> PlannerOutput:
        if self.base == "reference":
            if scene.reference_plan is None:
                return PlannerOutput.failure("no reference plan")
            base = scene.reference_plan
        else:
            result = engine.solve(scene)
            if not result.solved:
                return PlannerOutput.failure(result.reason)
            base = result.plan
        rng = _rng(f"{self.name}-{self.base}", self.seed, scene.id)
        plan, edits = perturb(base, self.k, rng, NativeExecutor(scene).actions())
        meta = {"strategy": self.name, "seed": self.seed, "k": self.k, "base": self.base, "edits": edits}
        return PlannerOutput.from_plan(plan, meta=meta)
