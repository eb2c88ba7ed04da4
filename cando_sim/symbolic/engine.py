"""The symbolic engine: optimal A* planning with Fast Downward through unified-planning.

Fast Downward runs ``astar(hmax())``: A* with an admissible heuristic that supports the
domain's conditional effects (LM-cut, UP's default optimal configuration, does not), so
the plans are shortest. The engine appends ``done()``, which the release's plans end
with; plan lengths count it.

Results are cached on disk, keyed by a hash of the scene's symbolic content and of the
domain's and engine's source code, so that re-running a sweep costs nothing and any
change to the domain invalidates old plans. Set ``CANDO_CACHE=0`` to disable the cache.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import hashlib
import json
import os
import tempfile
import time
from pathlib import Path

import unified_planning.shortcuts as ups
from unified_planning.engines import PlanGenerationResultStatus as Status

from cando_sim.plan import Action, Plan, format_plan, parse_plan
from cando_sim.scene import Scene, label_of
from cando_sim.symbolic.domain import SymbolicProblem, build_problem

__all__ = ["EngineResult", "solve", "SEARCH", "diagnose_unsolvable"]

#: Fast Downward search: A* with LM-cut (admissible), for conditional-effect-free problems.
SEARCH = "astar(lmcut())"
#: A* with h^max (admissible) for the few problems that keep conditional effects
#: (heating, pouring liquids out of a carried container): LM-cut does not support them.
SEARCH_CONDITIONAL = "astar(hmax())"
#: Wall-clock limit for one search, seconds. The largest release scene needs under 2 s.
TIME_LIMIT_S = 120
_CACHE_VERSION = 1


@dataclasses.dataclass(frozen=True)
class EngineResult:
    """What the engine found for one scene.

    Attributes:
        solved: a plan was found.
        plan: the plan, ending in ``done()``; None when unsolved.
        reason: ``"optimal plan found"`` or why there is none.
        seconds: planning time (0 when served from the cache).
        cached: whether the result came from the cache.
    """

    solved: bool
    plan: Plan | None
    reason: str
    seconds: float
    cached: bool = False

    @property
    def length(self) -> int:
        return len(self.plan) if self.plan is not None else 0


def _cache_dir() -> Path | None:
    if os.environ.get("CANDO_CACHE", "1") == "0":
        return None
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "cando-sim" / "engine"


@functools.cache
def _code_version() -> str:
    # Any change to the domain or the engine invalidates cached plans.
    here = Path(__file__).resolve().parent
    text = "".join((here / f).read_text(encoding="utf-8") for f in ("domain.py", "engine.py"))
    return hashlib.sha256(text.encode()).hexdigest()


def _key(scene: Scene) -> str:
    """A cheap content key: the scene's symbolic content plus the engine's code version."""
    content = {
        "locations": scene.locations,
        "objects": scene.objects,
        "initial": {k: list(v) for k, v in scene.initial.contents.items()},
        "initial_flags": sorted(scene.initial.flags),
        "consumed": sorted(scene.initial.consumed),
        "goal": {k: list(v) for k, v in scene.goal.contents.items()},
        "goal_flags": sorted([f, n, v] for (f, n), v in scene.goal.flags.items()),
        "placed": [sorted(scene.initial.placed.items()), sorted(scene.goal.placed.items())],
        "kinds": [sorted(scene.portable), sorted(scene.spills), sorted(scene.tools), sorted(scene.heaters)],
    }
    text = json.dumps([_CACHE_VERSION, SEARCH, SEARCH_CONDITIONAL, _code_version(), content], sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def diagnose_unsolvable(scene: Scene) -> str | None:
    """Explains, where it can, why a goal is unreachable in this domain."""
    problems = []
    for o in scene.objects:
        if scene.goal.location_of(o) is None and o not in scene.initial.consumed:
            if o not in scene.spills:
                problems.append(f"{o!r} is missing from the goal but is not a spill, so it cannot be removed")
            elif not scene.tools:
                problems.append(f"spill {o!r} must be wiped but the scene has no wiping tool")
    return "; ".join(problems) or None


_VERB_OF = {"set_timer": "set", "pour_into_item": "pour", "pour_into_place": "pour", "pour_transfer": "pour"}


def _to_text(sp: SymbolicProblem, plan) -> Plan:
    """Maps a UP plan back to text actions (``pick_place(l_plate)`` -> ``pick(plate)``)."""
    names = {v: k for k, v in sp.places.items()} | {v: label_of(k) for k, v in sp.items.items()}
    actions = []
    for ai in plan.actions:
        name = ai.action.name
        verb = _VERB_OF.get(name) or name.removesuffix("_item").removesuffix("_place")
        # put's second parameter (the robot's location) is implicit in the text form.
        params = ai.actual_parameters[:1]
        actions.append(Action(verb, tuple(names[p.object()] for p in params)))
    if not actions or actions[-1].verb != "done":
        actions.append(Action("done"))
    return Plan(tuple(actions))


def solve(scene: Scene, *, use_cache: bool = True) -> EngineResult:
    """Finds a shortest plan from the scene's initial state to its goal."""
    cache = _cache_dir() if use_cache else None
    key = _key(scene)
    if cache is not None and (cache / f"{key}.json").is_file():
        data = json.loads((cache / f"{key}.json").read_text())
        plan = parse_plan(data["plan"]) if data["solved"] else None
        return EngineResult(data["solved"], plan, data["reason"], 0.0, cached=True)
    sp = build_problem(scene, search=True)
    search = SEARCH_CONDITIONAL if sp.problem.kind.has_conditional_effects() else SEARCH
    start = time.perf_counter()
    # Fast Downward's translator leaves output.sas in the working directory.
    with (
        tempfile.TemporaryDirectory(prefix="cando-fd-") as tmp,
        contextlib.chdir(tmp),
        ups.OneshotPlanner(
            name="fast-downward",
            params={"fast_downward_search_config": search, "fast_downward_search_time_limit": f"{TIME_LIMIT_S}s"},
        ) as planner,
    ):
        planner.skip_checks = True  # UP's kind check does not know that h^max handles conditional effects
        result = planner.solve(sp.problem)
    seconds = time.perf_counter() - start
    if result.status in (Status.SOLVED_SATISFICING, Status.SOLVED_OPTIMALLY):
        out = EngineResult(True, _to_text(sp, result.plan), "optimal plan found", seconds)
    elif result.status == Status.UNSOLVABLE_PROVEN or result.status == Status.UNSOLVABLE_INCOMPLETELY:
        why = diagnose_unsolvable(scene) or "no sequence of actions reaches the goal"
        out = EngineResult(False, None, f"unsolvable: {why}", seconds)
    else:
        out = EngineResult(False, None, f"engine gave up: {result.status.name}", seconds)
    if cache is not None and not out.reason.startswith("engine gave up"):
        cache.mkdir(parents=True, exist_ok=True)
        tmp = cache / f"{key}.json.tmp{os.getpid()}"
        tmp.write_text(json.dumps({"solved": out.solved, "plan": format_plan(out.plan) if out.plan else None,
                                   "reason": out.reason}))  # fmt: skip
        os.replace(tmp, cache / f"{key}.json")
    return out
