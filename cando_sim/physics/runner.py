"""Running a plan in physics and judging it by the final poses: the physical half of the dual verdict.

Each action runs as a scripted primitive (:mod:`.primitives`). After every step the
physical state is mapped back to symbolic facts (:mod:`.predicates`) and compared with
the symbolic state after the same step; the first step where they differ is the
divergence step, with a reason (slip, drop, topple, collision, unreachable, timeout,
instability, unsupported). The physical verdict compares the final physical state with
the goal over every object, independently of what the script believes happened.
"""

from __future__ import annotations

import dataclasses
import time

from cando_sim.physics.predicates import PhysicalState, read_state
from cando_sim.physics.primitives import Controller, PrimitiveError
from cando_sim.physics.world import World, build_world
from cando_sim.plan import Plan, parse_plan
from cando_sim.scene import Scene, label_of
from cando_sim.symbolic.executor import NativeExecutor, Verdict

__all__ = ["StepRecord", "PhysicalVerdict", "RunResult", "run_plan", "FINAL_SETTLE_S"]

#: The world settles this long after the last action before it is judged, seconds.
FINAL_SETTLE_S = 0.5
#: Objects settle this long before the first action, seconds (as the compile check does).
START_SETTLE_S = 1.0
#: Verbs with a physical primitive. The others change only flags or liquids, which this
#: version does not simulate yet; they are reported as ``unsupported``.
PHYSICAL_VERBS = frozenset({"go", "pick", "put", "done", "wait", "set"})


@dataclasses.dataclass(frozen=True)
class StepRecord:
    """One executed action: whether physics agreed with symbols afterwards."""

    index: int
    action: str
    agrees: bool
    reason: str | None = None
    detail: str = ""
    sim_time_s: float = 0.0


@dataclasses.dataclass(frozen=True)
class PhysicalVerdict:
    """The physical verdict: success from the final poses, and what went wrong first."""

    success: bool
    failure: str | None
    detail: str
    divergence_step: int | None
    sim_time_s: float
    wall_time_s: float
    steps: tuple[StepRecord, ...]
    final_contents: dict[str, tuple[str, ...]]
    final_qpos: tuple[float, ...] = ()


@dataclasses.dataclass(frozen=True)
class RunResult:
    """The dual verdict on one plan."""

    scene_id: str
    plan: str
    symbolic: Verdict
    physical: PhysicalVerdict

    def to_dict(self) -> dict:
        p = self.physical
        return {
            "scene": self.scene_id,
            "plan": self.plan,
            "symbolic": self.symbolic.to_dict(),
            "physical": {"success": p.success, "failure": p.failure, "detail": p.detail},
            "divergence_step": p.divergence_step,
            "sim_time_s": round(p.sim_time_s, 3),
            "wall_time_s": round(p.wall_time_s, 3),
            "steps": [dataclasses.asdict(s) for s in p.steps],
        }


def _expected(executor: NativeExecutor, plan: Plan, upto: int):
    prefix = Plan(plan.actions[: upto + 1])
    return executor.final_state(prefix)


def _compare(world: World, expected, actual: PhysicalState) -> tuple[str, str] | None:
    """The first difference between a symbolic and a physical state, as (reason, detail)."""
    for loc, objs in expected.contents.items():
        have = set(actual.contents.get(loc, ()))
        for o in objs:
            if o in have:
                continue
            if actual.held == o:
                return "drop", f"{o} is still in the jaws, expected in {loc}"
            where = actual.location_of(o)
            if where is not None:
                return "collision", f"{o} is in {where}, expected in {loc}"
            return ("topple" if o not in actual.moving else "drop"), f"{o} is in no location, expected in {loc}"
        extra = have - set(objs)
        if extra:
            o = sorted(extra)[0]
            return "collision", f"{o} is in {loc}, expected elsewhere"
    return None


def run_plan(scene: Scene, plan: Plan | str, *, seed: int | None = None, world: World | None = None) -> RunResult:
    """Runs ``plan`` on ``scene`` symbolically and in physics, and judges both.

    Args:
        scene: the scene.
        plan: the plan (or its text).
        seed: perturbs the start poses (±1 cm, ±10°); None for none.
        world: a prebuilt world (built with the same seed) to reuse.
    """
    if isinstance(plan, str):
        plan = parse_plan(plan)
    start = time.perf_counter()
    executor = NativeExecutor(scene)
    symbolic = executor.run(plan)
    world = world or build_world(scene, seed=seed)
    physics = world.physics()
    ctrl = Controller(world, physics)
    ctrl.wait(START_SETTLE_S)  # objects start a few millimetres up and settle first
    steps: list[StepRecord] = []
    failure: tuple[str, str] | None = None
    divergence: int | None = None
    last = len(plan.actions) if symbolic.failed_step is None else symbolic.failed_step
    for i, action in enumerate(plan.actions[:last]):
        try:
            _execute(ctrl, world, action)
        except PrimitiveError as err:
            failure = (err.reason, err.detail)
        if failure is None:
            diff = _compare(world, _expected(executor, plan, i), read_state(world, physics))
            if diff is not None:
                failure = diff
        steps.append(StepRecord(i, str(action), failure is None, *(failure or (None, "")), sim_time_s=ctrl.sim_time))
        if failure is not None:
            divergence = i
            break
    try:
        ctrl.wait(FINAL_SETTLE_S)
    except PrimitiveError as err:
        failure = failure or (err.reason, err.detail)
    final = read_state(world, physics)
    unmet = []
    for o in scene.objects:
        goal = scene.goal.location_of(o)
        now = final.location_of(o)
        if goal != now:
            unmet.append(f"{o} in {now or 'no location'}, goal {goal or 'gone'}")
    success = not unmet and failure is None
    if failure is None and unmet:
        failure = ("goal", "; ".join(unmet))
    return RunResult(
        scene_id=scene.id,
        plan=str(plan),
        symbolic=symbolic,
        physical=PhysicalVerdict(
            success=success,
            failure=None if success else failure[0],
            detail="" if success else failure[1],
            divergence_step=divergence,
            sim_time_s=ctrl.sim_time,
            wall_time_s=time.perf_counter() - start,
            steps=tuple(steps),
            final_contents=dict(final.contents),
            final_qpos=tuple(float(q) for q in physics.data.qpos),
        ),
    )


def _execute(ctrl: Controller, world: World, action) -> None:
    verb, arg = action.verb, action.arg
    if verb not in PHYSICAL_VERBS:
        raise PrimitiveError("unsupported", f"{verb} has no physical primitive yet")
    if verb == "go":
        ctrl.go(arg)
    elif verb == "pick":
        ctrl.pick(_resolve(ctrl, world, arg))
    elif verb == "put":
        ctrl.put(ctrl.holding if ctrl.holding is not None and label_of(ctrl.holding) == arg else arg)
    elif verb in ("wait", "set"):
        ctrl.wait(1.0)


def _resolve(ctrl: Controller, world: World, name: str) -> str:
    """The object id a written name means here: the instance in the robot's place."""
    if name in world.places:
        return name
    ids = [o for o in world.objects if label_of(o) == name]
    state = read_state(world, ctrl.physics)
    return next((o for o in ids if state.location_of(o) == ctrl.at), ids[0] if ids else name)
