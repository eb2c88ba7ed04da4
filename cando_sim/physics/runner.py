"""Running a plan in physics and judging it by the final poses: the physical half of the dual verdict.

Physics executes the plan on its own, without consulting the symbolic check. Each action
is attempted as a scripted primitive (:mod:`.primitives`); an action whose *physical*
precondition does not hold (nothing of that name within reach, the hand already full,
nothing held to put, no switch on that thing) is a physical failure at that step, named
``precondition``. After every action the world settles (bounded by
``judge.SETTLE_MAX_S``) and the judge (:mod:`.judge`) checks the action's own physical
effect: the thing picked is between the pads, the thing put rests in the place, the knob
reads on. The first step that fails physically ends execution; ``done()`` ends it too.

The symbolic verdict runs beside it, on the same actions. The divergence step, the first
step where the two judges disagree (one accepts the step and the other does not, or both
accept it and the states differ), is computed side by side and never steers physics.
The physical verdict compares the settled final state with the goal over every object
and every flag physics can show.
"""

from __future__ import annotations

import dataclasses
import time

from cando_sim.physics.controls import control_value
from cando_sim.physics.judge import SETTLE_MAX_S, SETTLE_QUIET_S, PhysicalState, read_state
from cando_sim.physics.liquids import liquid_fractions
from cando_sim.physics.primitives import WAIT_S, Controller, PrimitiveError
from cando_sim.physics.profiles import DEFAULT_ROBOT, ROBOT_LIMIT_FAILURES
from cando_sim.physics.version import PHYSICS_VERSION
from cando_sim.physics.world import World, build_world
from cando_sim.plan import Action, Plan, parse_plan
from cando_sim.scene import Scene, label_of
from cando_sim.symbolic.executor import NativeExecutor, Verdict

__all__ = ["StepRecord", "PhysicalVerdict", "RunResult", "Episode", "run_plan", "FINAL_SETTLE_S"]

#: The world runs this long after the last action, then settles, before it is judged, seconds.
FINAL_SETTLE_S = 0.5
#: Objects settle this long before the first action, seconds (as the compile check does).
START_SETTLE_S = 1.0
#: Verbs with a physical primitive: all of the domain's (a test holds them equal to plan.VERBS).
PHYSICAL_VERBS = frozenset({"go", "pick", "put", "open", "close", "on", "off", "wipe", "pour", "wait", "set", "done"})


@dataclasses.dataclass(frozen=True)
class StepRecord:
    """One action, as both judges saw it.

    Attributes:
        index: 0-based step.
        action: the action's text.
        agrees: both judges accept the step and their states match, or both reject it.
        reason: the physical failure (``precondition``, ``slip``, ``collision``, ...), or
            else the kind of disagreement, or None.
        detail: what happened, in words.
        sim_time_s: simulated time at the end of the step.
        physical_ok: the step succeeded physically.
        symbolic_ok: the step was symbolically applicable.
        liquids: after a pour or a wipe, every liquid's fractions per holder
            (:func:`cando_sim.physics.liquids.liquid_fractions`), else None.
    """

    index: int
    action: str
    agrees: bool
    reason: str | None = None
    detail: str = ""
    sim_time_s: float = 0.0
    physical_ok: bool = True
    symbolic_ok: bool = True
    liquids: dict | None = None


@dataclasses.dataclass(frozen=True)
class PhysicalVerdict:
    """The physical verdict: success from the final poses, and what went wrong first.

    Attributes:
        success: every executed step succeeded physically and the settled final state
            meets the goal.
        failure: the first physical failure's reason (or ``goal`` for unmet goal facts).
        detail: what happened.
        failed_step: the step that failed physically, or None.
        divergence_step: the first step where the two judges disagree, or None.
        final: object id -> {"location", "reason"} as the judge read the final state.
        liquids: liquid -> {holder: fraction of its particles, or of a spill's pieces} in the
            final state (:func:`cando_sim.physics.liquids.liquid_fractions`).
    """

    success: bool
    failure: str | None
    detail: str
    divergence_step: int | None
    sim_time_s: float
    wall_time_s: float
    steps: tuple[StepRecord, ...]
    final_contents: dict[str, tuple[str, ...]]
    final_qpos: tuple[float, ...] = ()
    failed_step: int | None = None
    final: dict[str, dict] = dataclasses.field(default_factory=dict)
    physics_version: int = PHYSICS_VERSION
    robot: str = DEFAULT_ROBOT
    liquids: dict[str, dict[str, float]] = dataclasses.field(default_factory=dict)

    @property
    def robot_limited(self) -> bool:
        """The failure is a robot profile's limit (``too_heavy``, ``too_wide``, ``out_of_reach``), not the plan's."""
        return self.failure in ROBOT_LIMIT_FAILURES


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
            "physics_version": p.physics_version,
            "robot": p.robot,
            "symbolic": self.symbolic.to_dict(),
            "physical": {
                "success": p.success,
                "failure": p.failure,
                "detail": p.detail,
                "failed_step": p.failed_step,
                "robot_limited": p.robot_limited,
                "final": p.final,
                "liquids": p.liquids,
            },
            "divergence_step": p.divergence_step,
            "sim_time_s": round(p.sim_time_s, 3),
            "wall_time_s": round(p.wall_time_s, 3),
            "steps": [
                {k: v for k, v in dataclasses.asdict(s).items() if k != "liquids" or v is not None} for s in p.steps
            ],
        }


def _compare(world: World, expected, actual: PhysicalState) -> tuple[str, str] | None:
    """The first difference between a symbolic and a physical state, as (kind, detail).

    Only flags physics can show are compared (switches and doors with a control, fills
    and heat).
    """
    for loc, objs in expected.contents.items():
        have = set(actual.contents.get(loc, ()))
        for o in objs:
            if o in have:
                continue
            if actual.held == o:
                return "state", f"{o} is in the jaws, symbolically in {loc}"
            where = actual.location_of(o)
            why = actual.reasons.get(o, "")
            return "state", f"{o} is in {where or 'no location'}" + (
                f" ({why})" if why else ""
            ) + f", symbolically in {loc}"
        extra = have - set(objs)
        if extra:
            o = sorted(extra)[0]
            return "state", f"{o} is in {loc}, symbolically elsewhere"
    placed = {o for objs in expected.contents.values() for o in objs}
    for o in world.objects:
        if o not in placed and o not in expected.consumed and actual.held != o:
            where = actual.location_of(o)
            return "state", f"{o} is symbolically in the jaws, physically in {where or 'no location'}"
    for p in sorted(world.scene.portable):
        # Symbolically a prop stands in a location, or (unlisted) on its own stand or in the jaws.
        want, now = expected.placed.get(p), actual.location_of(p)
        if want != now or (want is None and p in actual.loose):
            where = now or ("no location" if p in actual.loose else "its own stand or the jaws")
            why = actual.reasons.get(p, "")
            return "state", f"{p} is in {where}" + (f" ({why})" if why else "") + (
                f", symbolically in {want}" if want else ", symbolically on its own stand or in the jaws"
            )
    for flag, entity in sorted(_judged(world, expected.flags) ^ _judged(world, actual.flags)):
        want = (flag, entity) in expected.flags
        now, then = ("not " if want else ""), ("" if want else "not ")
        return "state", f"{entity} is {now}{flag} physically, symbolically {then}{flag}"
    return None


def _judged(world: World, flags) -> set[tuple[str, str]]:
    """The flags physics can show: on/open of things with a control, filled, heated."""
    return {(f, e) for f, e in flags if f in ("filled", "heated") or world.control(f, e) is not None}


class Episode:
    """One scene in physics, stepped one action at a time: :func:`run_plan` and the gym env use it.

    Each :meth:`step` attempts the action physically (unless physics already failed or
    ``done()`` ended execution), settles the world, checks the action's own physical
    effect, and, side by side, the symbolic verdict on the plan so far and whether the
    two agree. :meth:`verdict` settles the world and judges it against the goal.

    Args:
        scene: the scene.
        seed: perturbs the start poses (±1 cm, ±10°); None for none.
        world: a prebuilt world (built with the same seed and robot) to reuse.
        observer: called as ``observer(physics, sim_time_s)`` every few physics steps.
        robot: the robot profile, or its name or file (default: ``stretch3``); ignored with ``world``.
    """

    def __init__(self, scene: Scene, *, seed: int | None = None, world: World | None = None, observer=None, robot=None):
        self._start = time.perf_counter()
        self.scene = scene
        self.executor = NativeExecutor(scene)
        self.world = world or build_world(scene, seed=seed, robot=robot)
        self.physics = self.world.physics()
        self.ctrl = Controller(self.world, self.physics, observer=observer)
        self.ctrl.wait(START_SETTLE_S)  # objects start a few millimetres up and settle first
        self.actions: list[Action] = []
        self.steps: list[StepRecord] = []
        self.failure: tuple[str, str] | None = None  # the first physical failure (reason, detail)
        self.failed_step: int | None = None
        self.divergence: int | None = None  # the first step where the judges disagree
        self.symbolic_failed: int | None = None  # index of the first symbolically inapplicable action
        self.ended = False  # done() was executed

    def settle(self) -> float:
        """Lets the world come to rest before a check (bounded by ``SETTLE_MAX_S``); returns the seconds."""
        return self.ctrl.settle(SETTLE_MAX_S, quiet_s=SETTLE_QUIET_S)

    def step(self, action: Action, ahead: tuple[Action, ...] = ()) -> StepRecord | None:
        """Runs one action; None when physics no longer runs (after a failure, or after ``done()``).

        ``ahead`` are the actions the plan takes next, where they are known: a pick chooses its
        grasp for where the plan puts the thing (a level one for a microwave). One action at a
        time (the env), a pick grasps for where it is."""
        i = len(self.actions)
        self.actions.append(action)
        prefix = Plan(tuple(self.actions))
        symbolic_ok = True
        if self.symbolic_failed is None and self.executor.run(prefix).failed_step == i:
            self.symbolic_failed = i
        if self.symbolic_failed is not None:
            symbolic_ok = False
        if self.failure is not None or self.ended:
            return None
        failure = None
        if action.verb == "done":
            self.ended = True
        else:
            try:
                target = _execute(self.ctrl, self.world, action, ahead)
            except PrimitiveError as err:
                failure = (err.reason, err.detail)
                target = None
            try:
                self.settle()
            except PrimitiveError as err:
                failure = failure or (err.reason, err.detail)
        state = self.state()
        if failure is None and action.verb != "done":
            failure = _effect(self.ctrl, self.world, action, target, state)
        if failure is not None:
            gave_way = "".join(f" ({loc} gave way under the load)" for loc in sorted(self.ctrl.buckled))
            failure = (failure[0], failure[1] + gave_way)
            self.failure, self.failed_step = failure, i
        physical_ok = failure is None
        disagreement = None
        if physical_ok != symbolic_ok:
            disagreement = failure or ("symbolic", "symbolically inapplicable, physically carried out")
        elif physical_ok and symbolic_ok:
            disagreement = _compare(self.world, self.executor.final_state(prefix), state)
        agrees = disagreement is None
        if not agrees and self.divergence is None:
            self.divergence = i
        shown = failure or disagreement
        liquids = None
        if action.verb in ("pour", "wipe"):
            liquids = liquid_fractions(self.world, self.physics, self.ctrl.facts)
        record = StepRecord(i, str(action), agrees, *(shown or (None, "")), sim_time_s=self.ctrl.sim_time,
                            physical_ok=physical_ok, symbolic_ok=symbolic_ok, liquids=liquids)  # fmt: skip
        self.steps.append(record)
        return record

    def resume(self) -> None:
        """Lets physics step again after a physical failure or ``done()``, from the world as it is.

        A closed loop replans from there (:mod:`cando_sim.closed_loop`). What the jaws hold is
        read again from the judge, since a failed pick or put leaves the script's belief stale.
        The records of the steps so far stay.
        """
        self.failure, self.failed_step, self.ended = None, None, False
        self.ctrl.servo.holding = self.state().held

    def state(self) -> PhysicalState:
        """The physical state now, in symbolic terms."""
        return read_state(self.world, self.physics, self.ctrl.facts)

    def unmet(self, final: PhysicalState | None = None) -> list[str]:
        """The goal facts that do not hold physically now, each with the judge's reason."""
        final = final or self.state()
        out = []
        for o in self.scene.objects:
            goal = self.scene.goal.location_of(o)
            now = final.location_of(o)
            if goal != now:
                why = final.reasons.get(o)
                out.append(f"{o} in {now or 'no location'}" + (f" ({why})" if why and now != goal else "") +
                           f", goal {goal or 'gone'}")  # fmt: skip
        for p, goal in self.scene.goal.placed.items():
            now = final.location_of(p)
            if goal != now:
                why = final.reasons.get(p)
                out.append(f"{p} in {now or 'no location'}" + (f" ({why})" if why else "") + f", goal {goal}")
        for (flag, entity), value in self.scene.goal.flags.items():
            target = _resolve(self.ctrl, self.world, entity, final) if entity not in self.world.places else entity
            if (flag, target) in _judged(self.world, final.flags | {(flag, target)}) and (
                (flag, target) in final.flags
            ) != value:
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
            self.settle()
        except PrimitiveError as err:
            failure = failure or (err.reason, err.detail)
        final = self.state()
        unmet = self.unmet(final)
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
                final_contents=dict(final.contents),
                final_qpos=tuple(float(q) for q in self.physics.data.qpos),
                failed_step=self.failed_step,
                robot=self.world.robot.profile.name,
                liquids=liquid_fractions(self.world, self.physics, self.ctrl.facts),
                final={
                    o: {"location": final.location_of(o), "reason": final.reasons.get(o, "")}
                    for o in (*self.world.objects, *sorted(self.scene.portable))
                },  # fmt: skip
            ),
        )


def run_plan(
    scene: Scene, plan: Plan | str, *, seed: int | None = None, world: World | None = None, observer=None, robot=None
) -> RunResult:
    """Runs ``plan`` on ``scene`` symbolically and in physics, and judges both.

    Physics attempts every action, whatever the symbolic check says, up to its first
    physical failure or ``done()``.

    Args:
        scene: the scene.
        plan: the plan (or its text).
        seed: perturbs the start poses (±1 cm, ±10°); None for none.
        world: a prebuilt world (built with the same seed) to reuse.
        observer: called as ``observer(physics, sim_time_s)`` every few physics steps
            (every 20 ms of simulated time), e.g. to record a video.
        robot: the robot profile, or its name or file (default: ``stretch3``); ignored with ``world``.
    """
    if isinstance(plan, str):
        plan = parse_plan(plan)
    episode = Episode(scene, seed=seed, world=world, observer=observer, robot=robot)
    for i, action in enumerate(plan.actions):
        episode.step(action, ahead=plan.actions[i + 1 :])
        if episode.failure is not None or episode.ended:
            break
    return episode.verdict(plan)


_SWITCH = {"on": ("on", True), "off": ("on", False), "open": ("open", True), "close": ("open", False)}


def _execute(ctrl: Controller, world: World, action, ahead: tuple[Action, ...] = ()) -> str | None:
    """Runs one action's primitive; returns the id it acted on (None for go, wait and set)."""
    verb, arg = action.verb, action.arg
    if verb == "go":
        ctrl.go(arg)
        return None
    if verb == "pick":
        target = _resolve(ctrl, world, arg)
        ctrl.pick(target, bound_for=_bound_for(ctrl.at, ahead))
    elif verb == "put":
        target = ctrl.holding  # put checks that what is held is what is named
        ctrl.put(arg)
    elif verb in _SWITCH:
        target = _resolve(ctrl, world, arg)
        ctrl.operate(target, *_SWITCH[verb])
    elif verb == "wipe":
        target = _resolve(ctrl, world, arg)
        ctrl.wipe(target)
    elif verb == "pour":
        target = _resolve(ctrl, world, arg)
        ctrl.pour(target)
    elif verb == "set":
        ctrl.set_timer()  # the heater here, on: its timer switches it off after the next wait
        return ctrl.at
    elif verb == "wait":
        ctrl.heat(WAIT_S)
        return None
    else:
        raise PrimitiveError("precondition", f"{verb} has no physical primitive")
    return target


def _bound_for(at: str | None, ahead: tuple[Action, ...]) -> str | None:
    """Where the plan ahead puts down what is picked now: the place of its next ``put`` (the
    last ``go`` before it, else here); None where no put follows before another pick."""
    where = at
    for action in ahead:
        if action.verb == "go":
            where = action.arg
        elif action.verb == "put":
            return where
        elif action.verb in ("pick", "done"):
            return None
    return None


def _effect(ctrl: Controller, world: World, action, target: str | None, state: PhysicalState):
    """Whether an action had its own physical effect, read by the judge after settling.

    Returns (reason, detail) for a step that failed physically, or None.
    """
    verb = action.verb
    things = world.scene.portable | world.objects.keys()  # a prop is picked and put as a thing is
    if verb == "pick" and target in things and state.held != target:
        return "slip", f"{target} is not between both pads after the pick ({state.reasons.get(target, '')})"
    if verb == "put" and target in things:
        where = state.location_of(target)
        if where == ctrl.at:
            return None
        why = state.reasons.get(target, "")
        if where is not None:
            return "misplaced", f"{target} is in {where}, put at {ctrl.at}"
        kind = "toppled" if why.startswith("toppled") else "drop" if target in state.moving else "misplaced"
        return kind, f"{target} is in no location after the put at {ctrl.at}: {why}"
    held = ctrl.holding
    if verb not in ("pick", "put") and held in things and state.held != held:
        # The script still believes it carries it; the judge sees where it went.
        where = state.location_of(held) or "no location"
        return "drop", f"{held} fell out of the jaws during {action}: now in {where} ({state.reasons.get(held, '')})"
    if verb in _SWITCH or verb == "set":
        flag, value = _SWITCH.get(verb, ("on", True))
        control = world.control(flag, target) if target is not None else None
        if control is not None and control_value(ctrl.physics, control) != value:
            now = ("on" if flag == "on" else "open") if not value else ("off" if flag == "on" else "closed")
            return "stuck", f"{target}'s {control.kind} does not read {now} after {action}"
    if verb == "pour" and target is not None and target not in ctrl.facts.filled:
        return "missed", f"nothing was poured into {target}"
    if verb == "wipe" and target is not None and ctrl.facts.liquids.get(target) is not None:
        return "missed", f"{target} is still in {ctrl.facts.liquids[target]} after the wipe"
    return None


def _resolve(ctrl: Controller, world: World, name: str, state: PhysicalState | None = None) -> str:
    """The object id a written name means here: the instance in the robot's place."""
    if name in world.places:
        return name
    ids = [o for o in world.objects if label_of(o) == name]
    if len(ids) <= 1:
        return ids[0] if ids else name
    state = state or read_state(world, ctrl.physics, ctrl.facts)
    return next((o for o in ids if state.location_of(o) == ctrl.at), ids[0])
