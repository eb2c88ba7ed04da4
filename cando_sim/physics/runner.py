"""Running a plan in physics and judging it by the final poses: the physical half of the dual verdict.

Each action runs as a scripted primitive (:mod:`.primitives`). After every step the
physical state is mapped back to symbolic facts (:mod:`.predicates`) and compared with
the symbolic state after the same step; the first step where they differ is the
divergence step, with a reason (slip, drop, topple, collision, unreachable, timeout,
instability). The physical verdict compares the final physical state with
the goal over every object, independently of what the script believes happened.
"""

from __future__ import annotations

import dataclasses
import time

from cando_sim.physics.predicates import PhysicalState, read_state
from cando_sim.physics.primitives import WAIT_S, Controller, PrimitiveError
from cando_sim.physics.world import World, build_world
from cando_sim.plan import Action, Plan, parse_plan
from cando_sim.scene import Scene, label_of
from cando_sim.symbolic.executor import NativeExecutor, Verdict

__all__ = ["StepRecord", "PhysicalVerdict", "RunResult", "Episode", "run_plan", "FINAL_SETTLE_S"]

#: The world settles this long after the last action before it is judged, seconds.
FINAL_SETTLE_S = 0.5
#: Objects settle this long before the first action, seconds (as the compile check does).
START_SETTLE_S = 1.0
#: Verbs with a physical primitive: all of the domain's (a test holds them equal to plan.VERBS).
PHYSICAL_VERBS = frozenset({"go", "pick", "put", "open", "close", "on", "off", "wipe", "pour", "wait", "set", "done"})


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


def _compare(world: World, expected, actual: PhysicalState, flags: frozenset) -> tuple[str, str] | None:
    """The first difference between a symbolic and a physical state, as (reason, detail).

    ``flags`` are the flags that hold physically; only flags physics can show are compared
    (switches and doors with a control, fills and heat).
    """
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
    placed = {o for objs in expected.contents.values() for o in objs}
    for o in world.objects:
        if o not in placed and o not in expected.consumed and actual.held != o:
            # Symbolically in the jaws: physically it slipped out on the way.
            where = actual.location_of(o)
            return "drop", f"{o} fell out of the jaws" + (f" into {where}" if where else "")
    for flag, entity in sorted(_judged(world, expected.flags) ^ _judged(world, flags)):
        want = (flag, entity) in expected.flags
        return "slip", f"{entity} is {'not ' if want else ''}{flag} physically, expected {'' if want else 'not '}{flag}"
    return None


def _judged(world: World, flags) -> set[tuple[str, str]]:
    """The flags physics can show: on/open of things with a control, filled, heated."""
    return {(f, e) for f, e in flags if f in ("filled", "heated") or world.control(f, e) is not None}


class Episode:
    """One scene in physics, stepped one action at a time: :func:`run_plan` and the gym env use it.

    Each :meth:`step` checks the action symbolically on the plan so far, runs it as a
    primitive unless physics already diverged, and compares the physical state with the
    symbolic one. :meth:`verdict` settles the world and judges it against the goal.

    Args:
        scene: the scene.
        seed: perturbs the start poses (±1 cm, ±10°); None for none.
        world: a prebuilt world (built with the same seed) to reuse.
        observer: called as ``observer(physics, sim_time_s)`` every few physics steps.
    """

    def __init__(self, scene: Scene, *, seed: int | None = None, world: World | None = None, observer=None):
        self._start = time.perf_counter()
        self.scene = scene
        self.executor = NativeExecutor(scene)
        self.world = world or build_world(scene, seed=seed)
        self.physics = self.world.physics()
        self.ctrl = Controller(self.world, self.physics, observer=observer)
        self.ctrl.wait(START_SETTLE_S)  # objects start a few millimetres up and settle first
        self.actions: list[Action] = []
        self.steps: list[StepRecord] = []
        self.failure: tuple[str, str] | None = None  # the first physical failure (reason, detail)
        self.divergence: int | None = None
        self.symbolic_failed: int | None = None  # index of the first inapplicable action

    def step(self, action: Action) -> StepRecord | None:
        """Runs one action; None when it is not run (symbolically inapplicable, or after a divergence)."""
        i = len(self.actions)
        self.actions.append(action)
        if self.symbolic_failed is None and self.executor.run(Plan(tuple(self.actions))).failed_step == i:
            self.symbolic_failed = i
        if self.symbolic_failed is not None or self.failure is not None:
            return None
        try:
            _execute(self.ctrl, self.world, action)
        except PrimitiveError as err:
            self.failure = (err.reason, err.detail)
        if self.failure is None:
            expected = _expected(self.executor, Plan(tuple(self.actions)), i)
            diff = _compare(self.world, expected, self.state(), self.ctrl.flags())
            if diff is not None:
                gave_way = "".join(f" ({loc} gave way under the load)" for loc in sorted(self.ctrl.buckled))
                self.failure = (diff[0], diff[1] + gave_way)
        record = StepRecord(i, str(action), self.failure is None, *(self.failure or (None, "")),
                            sim_time_s=self.ctrl.sim_time)  # fmt: skip
        self.steps.append(record)
        if self.failure is not None:
            self.divergence = i
        return record

    def state(self) -> PhysicalState:
        """The physical state now, in symbolic terms."""
        return read_state(self.world, self.physics, self.ctrl.liquids)

    def unmet(self) -> list[str]:
        """The goal facts that do not hold physically now."""
        final = self.state()
        out = []
        for o in self.scene.objects:
            goal = self.scene.goal.location_of(o)
            now = final.location_of(o)
            if goal != now:
                out.append(f"{o} in {now or 'no location'}, goal {goal or 'gone'}")
        now = self.ctrl.flags()
        for (flag, entity), value in self.scene.goal.flags.items():
            target = _resolve(self.ctrl, self.world, entity) if entity not in self.world.places else entity
            if (flag, target) in _judged(self.world, now | {(flag, target)}) and ((flag, target) in now) != value:
                out.append(f"{entity} {'not ' if value else ''}{flag}, goal {'' if value else 'not '}{flag}")
        return out

    def verdict(self, plan: Plan | None = None) -> RunResult:
        """Settles the world and returns the dual verdict.

        Args:
            plan: the whole plan to judge symbolically (default: the actions stepped so far).
        """
        plan = plan if plan is not None else Plan(tuple(self.actions))
        symbolic = self.executor.run(plan)
        failure = self.failure
        try:
            self.ctrl.wait(FINAL_SETTLE_S)
        except PrimitiveError as err:
            failure = failure or (err.reason, err.detail)
        unmet = self.unmet()
        success = not unmet and failure is None
        if failure is None and unmet:
            failure = ("goal", "; ".join(unmet))
        return RunResult(
            scene_id=self.scene.id,
            plan=str(plan),
            symbolic=symbolic,
            physical=PhysicalVerdict(
                success=success,
                failure=None if success else failure[0],
                detail="" if success else failure[1],
                divergence_step=self.divergence,
                sim_time_s=self.ctrl.sim_time,
                wall_time_s=time.perf_counter() - self._start,
                steps=tuple(self.steps),
                final_contents=dict(self.state().contents),
                final_qpos=tuple(float(q) for q in self.physics.data.qpos),
            ),
        )


def run_plan(
    scene: Scene, plan: Plan | str, *, seed: int | None = None, world: World | None = None, observer=None
) -> RunResult:
    """Runs ``plan`` on ``scene`` symbolically and in physics, and judges both.

    Physics runs up to the first symbolically inapplicable action, and stops at the first
    divergence.

    Args:
        scene: the scene.
        plan: the plan (or its text).
        seed: perturbs the start poses (±1 cm, ±10°); None for none.
        world: a prebuilt world (built with the same seed) to reuse.
        observer: called as ``observer(physics, sim_time_s)`` every few physics steps
            (every 20 ms of simulated time), e.g. to record a video.
    """
    if isinstance(plan, str):
        plan = parse_plan(plan)
    episode = Episode(scene, seed=seed, world=world, observer=observer)
    for action in plan.actions:
        episode.step(action)
        if episode.failure is not None or episode.symbolic_failed is not None:
            break
    return episode.verdict(plan)


_SWITCH = {"on": ("on", True), "off": ("on", False), "open": ("open", True), "close": ("open", False)}


def _execute(ctrl: Controller, world: World, action) -> None:
    verb, arg = action.verb, action.arg
    if verb == "go":
        ctrl.go(arg)
    elif verb == "pick":
        ctrl.pick(_resolve(ctrl, world, arg))
    elif verb == "put":
        ctrl.put(ctrl.holding if ctrl.holding is not None and label_of(ctrl.holding) == arg else arg)
    elif verb in _SWITCH:
        ctrl.operate(_resolve(ctrl, world, arg), *_SWITCH[verb])
    elif verb == "wipe":
        ctrl.wipe(_resolve(ctrl, world, arg))
    elif verb == "pour":
        ctrl.pour(_resolve(ctrl, world, arg))
    elif verb == "set":
        ctrl.operate(ctrl.at, "on", True)
        ctrl.timers.add(ctrl.at)
    elif verb == "wait":
        ctrl.heat(WAIT_S)
    elif verb != "done":
        raise PrimitiveError("unreachable", f"{verb} has no physical primitive")


def _resolve(ctrl: Controller, world: World, name: str) -> str:
    """The object id a written name means here: the instance in the robot's place."""
    if name in world.places:
        return name
    ids = [o for o in world.objects if label_of(o) == name]
    state = read_state(world, ctrl.physics, ctrl.liquids)
    return next((o for o in ids if state.location_of(o) == ctrl.at), ids[0] if ids else name)
