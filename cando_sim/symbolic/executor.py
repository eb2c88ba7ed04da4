"""The native executor: a fast, pure-Python simulator of the symbolic domain.

It implements the semantics documented in the README ("Symbolic semantics") and is kept
in lock-step with :mod:`cando_sim.symbolic.domain`, the same domain written with
unified-planning. A test runs both on every reference plan, every engine plan and
thousands of random and mutated plans, and asserts that their verdicts agree.

In short:
  * the robot starts at no location and has one gripper;
  * ``go(l)`` moves it to location ``l`` (not to a location it is carrying);
  * ``pick(o)`` needs a free hand and ``o`` at the robot's location; a portable
    location (plate) is picked where it stands or by going to it, with its contents
    (a nested place such as a tray on the counter starts standing in that location);
  * ``put(o)`` places the held ``o`` at the robot's current location;
  * ``open``/``close``/``on``/``off`` set a flag on something within reach (at the
    robot's location or held); they do not require the opposite state first;
  * ``wipe(s)`` needs a wiping tool in hand and the spill ``s`` at the robot's location,
    and removes ``s``;
  * ``pour(t)`` needs something in hand and ``t`` within reach; it marks ``t`` filled,
    and moves the liquids (spills) inside a held portable location into ``t`` when
    ``t`` is a location; solids stay where they are;
  * ``set(d)`` switches on the heating appliance (microwave, oven, ...) where the robot
    stands, on a timer; ``wait(d)`` heats everything inside a switched-on heating
    appliance (and inside portable locations standing in it), then timers expire;
  * ``done()`` ends the plan; any action after it is invalid.

A plan is valid when every action is applicable and the final state meets the goal:
every object in its goal location (or consumed when the goal drops it), every portable
location the goal places in its goal location, and every required flag at its
required value.
"""

from __future__ import annotations

import dataclasses

from cando_sim.plan import VERBS, Action, Plan, parse_plan
from cando_sim.scene import Scene, State, label_of

__all__ = ["Verdict", "NativeExecutor", "validate"]

_FLAG_OF = {"on": ("on", True), "off": ("on", False), "open": ("open", True), "close": ("open", False)}


@dataclasses.dataclass(frozen=True)
class Verdict:
    """The symbolic verdict on a plan.

    Attributes:
        valid: every action applicable and the goal met.
        failed_step: 0-based index of the first inapplicable action; None when every
            action applied (the plan may still miss the goal).
        action: the text of the failing action, or None.
        reason: why the plan is invalid, or ``"goal reached"``.
        unmet: the goal facts that are not met, when the plan ran to the end.
    """

    valid: bool
    failed_step: int | None
    action: str | None
    reason: str
    unmet: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        return dataclasses.asdict(self) | {"unmet": list(self.unmet)}


class _Inapplicable(Exception):
    pass


class _World:
    """Mutable working state of one run; cheap to build from the scene."""

    __slots__ = ("robot", "held", "where", "placed", "consumed", "flags", "timers", "done")

    def __init__(self, scene: Scene):
        self.robot: str | None = None
        self.held: str | None = None
        self.where: dict[str, str | None] = {o: loc for loc, objs in scene.initial.contents.items() for o in objs}
        for o in scene.initial.consumed:
            self.where[o] = None
        # A portable location stands in a location (placed there), on its own stand (None), or is held.
        self.placed: dict[str, str | None] = {p: scene.initial.placed.get(p) for p in scene.portable}
        self.consumed: set[str] = set(scene.initial.consumed)
        self.flags: set[tuple[str, str]] = set(scene.initial.flags)
        self.timers: set[str] = set()
        self.done = False


def _copy_world(w: _World) -> _World:
    c = object.__new__(_World)
    c.robot, c.held, c.done = w.robot, w.held, w.done
    c.where, c.placed = dict(w.where), dict(w.placed)
    c.consumed, c.flags, c.timers = set(w.consumed), set(w.flags), set(w.timers)
    return c


class NativeExecutor:
    """Runs plans on one scene. Build once per scene, then call :meth:`run` many times."""

    def __init__(self, scene: Scene):
        self.scene = scene
        self._locations = frozenset(scene.locations)
        self._instances: dict[str, tuple[str, ...]] = {}
        for o in scene.objects:
            self._instances.setdefault(label_of(o), ())
            self._instances[label_of(o)] += (o,)
        self._goal = {o: scene.goal.location_of(o) for o in scene.objects}

    # -- helpers -----------------------------------------------------------------
    def _kind(self, name: str) -> str:
        if name in self._locations:
            return "location"
        if name in self._instances:
            return "object"
        raise _Inapplicable(f"unknown name {name!r}; this scene has {self._vocabulary()}")

    def _vocabulary(self) -> str:
        return f"locations {sorted(self._locations)} and objects {sorted(self._instances)}"

    def _reachable_obj(self, w: _World, name: str) -> str:
        for o in self._instances[name]:
            if w.held == o or (w.robot is not None and w.where[o] == w.robot):
                return o
        raise _Inapplicable(self._absent(w, name))

    def _reachable_loc(self, w: _World, loc: str) -> bool:
        return w.robot == loc or w.held == loc or (w.placed.get(loc) is not None and w.placed[loc] == w.robot)

    def _absent(self, w: _World, name: str) -> str:
        o = self._instances[name][0]
        if o in w.consumed:
            return f"{name} no longer exists (it was wiped)"
        here = "no location" if w.robot is None else w.robot
        return f"{name} is in {w.where[o]}, but the robot is at {here}"

    def _need_location(self, w: _World) -> str:
        if w.robot is None:
            raise _Inapplicable("the robot is at no location yet: go somewhere first")
        return w.robot

    # -- the verbs -----------------------------------------------------------------
    def _apply(self, w: _World, action: Action) -> None:
        verb = action.verb
        if w.done:
            raise _Inapplicable("the plan goes on after done()")
        if verb not in VERBS:
            raise _Inapplicable(f"unknown verb {verb!r}; known verbs: {', '.join(VERBS)}")
        lo, hi = VERBS[verb]
        if not lo <= len(action.args) <= hi:
            want = str(lo) if lo == hi else f"{lo} to {hi}"
            raise _Inapplicable(f"{verb} takes {want} argument(s), got {len(action.args)}")
        arg = action.arg
        if verb == "go":
            if self._kind(arg) != "location":
                raise _Inapplicable(f"go needs a location; {arg!r} is an object")
            if w.held == arg:
                raise _Inapplicable(f"cannot go to {arg}: the robot is carrying it")
            w.robot = arg
        elif verb == "pick":
            kind = self._kind(arg)
            if w.held is not None:
                raise _Inapplicable(f"the hand is full: the robot holds {label_of(w.held)}")
            self._need_location(w)
            if kind == "object":
                o = self._reachable_obj(w, arg)
                w.where[o] = None
                w.held = o
            else:
                if arg not in self.scene.portable:
                    raise _Inapplicable(f"{arg} is a fixed location and cannot be picked up")
                if not self._reachable_loc(w, arg):
                    raise _Inapplicable(f"{arg} stands in {w.placed[arg] or 'its own place'}, not where the robot is")
                w.placed[arg] = None
                w.held = arg
        elif verb == "put":
            kind = self._kind(arg)
            held_name = label_of(w.held) if w.held is not None and w.held not in self._locations else w.held
            if held_name != arg:
                holding = "nothing" if w.held is None else label_of(w.held)
                raise _Inapplicable(f"the robot is not holding {arg} (it holds {holding})")
            here = self._need_location(w)
            if kind == "object":
                w.where[w.held] = here
            else:
                if here == arg:
                    raise _Inapplicable(f"cannot put {arg} onto itself: go to another location first")
                w.placed[arg] = here
            w.held = None
        elif verb in _FLAG_OF:
            flag, value = _FLAG_OF[verb]
            if self._kind(arg) == "object":
                target = self._reachable_obj(w, arg)
            elif self._reachable_loc(w, arg):
                target = arg
            else:
                raise _Inapplicable(f"{arg} is not within reach of the robot at {w.robot or 'no location'}")
            (w.flags.add if value else w.flags.discard)((flag, target))
        elif verb == "wipe":
            if self._kind(arg) != "object":
                raise _Inapplicable(f"wipe needs a spill; {arg!r} is a location")
            first = self._instances[arg][0]
            if first not in self.scene.spills:
                raise _Inapplicable(f"{arg} is not a spill and cannot be wiped")
            if w.held not in self.scene.tools:
                holding = "nothing" if w.held is None else label_of(w.held)
                raise _Inapplicable(f"wipe needs a wiping tool in hand (the robot holds {holding})")
            self._need_location(w)
            target = next((o for o in self._instances[arg] if w.where[o] == w.robot), None)
            if target is None:
                raise _Inapplicable(self._absent(w, arg))
            w.where[target] = None
            w.consumed.add(target)
        elif verb == "pour":
            if w.held is None:
                raise _Inapplicable("pour needs something in hand to pour from")
            if self._kind(arg) == "object":
                target = next((o for o in self._instances[arg] if w.robot is not None and w.where[o] == w.robot), None)
                if target is None:
                    raise _Inapplicable(self._absent(w, arg) if w.held not in self._instances[arg] else
                                        f"cannot pour {arg} into itself")  # fmt: skip
                w.flags.add(("filled", target))
            else:
                if w.held == arg:
                    raise _Inapplicable(f"cannot pour {arg} into itself")
                if not self._reachable_loc(w, arg):
                    raise _Inapplicable(f"{arg} is not within reach of the robot at {w.robot or 'no location'}")
                w.flags.add(("filled", arg))
                if w.held in self._locations:
                    for o, loc in w.where.items():
                        if loc == w.held and o in self.scene.spills:
                            w.where[o] = arg
        elif verb == "set":
            here = self._need_location(w)
            if here not in self.scene.heaters:
                raise _Inapplicable(f"set needs an appliance with a timer; {here} is not one")
            w.flags.add(("on", here))
            w.timers.add(here)
        elif verb == "wait":
            hot = {loc for flag, loc in w.flags if flag == "on" and loc in self.scene.heaters}
            inside = hot | {p for p, at in w.placed.items() if at in hot}
            for o, loc in w.where.items():
                if loc in inside:
                    w.flags.add(("heated", o))
            for loc in w.timers:
                w.flags.discard(("on", loc))
            w.timers.clear()
        elif verb == "done":
            w.done = True

    # -- public API ----------------------------------------------------------------
    def actions(self) -> tuple[Action, ...]:
        """Every grounded text action of the scene: each verb with each name it can take.

        The list is in a fixed order (verbs as in :data:`VERBS`, then locations, then
        objects), so an index into it is a stable discrete action.
        """
        names = tuple(self.scene.locations) + tuple(self._instances)
        out: list[Action] = []
        for verb, (lo, hi) in VERBS.items():
            if hi == 0 or lo == 0:
                out.append(Action(verb))
            else:
                out.extend(Action(verb, (n,)) for n in names)
        return tuple(out)

    def applicable(self, prefix: Plan, candidates: tuple[Action, ...] | None = None) -> list[bool]:
        """Which ``candidates`` (default: :meth:`actions`) apply after ``prefix``.

        Returns all False when ``prefix`` itself fails.
        """
        candidates = self.actions() if candidates is None else candidates
        w = _World(self.scene)
        try:
            for action in prefix.actions:
                self._apply(w, action)
        except _Inapplicable:
            return [False] * len(candidates)
        mask = []
        for action in candidates:
            trial = _copy_world(w)
            try:
                self._apply(trial, action)
                mask.append(True)
            except _Inapplicable:
                mask.append(False)
        return mask

    def run(self, plan: Plan | str) -> Verdict:
        """Executes a plan from the initial state and judges it against the goal.

        Args:
            plan: a parsed plan, or its text (parsed with :func:`cando_sim.plan.parse_plan`).
        """
        if isinstance(plan, str):
            plan = parse_plan(plan)
        w = _World(self.scene)
        for i, action in enumerate(plan.actions):
            try:
                self._apply(w, action)
            except _Inapplicable as err:
                return Verdict(False, i, str(action), f"step {i} {action}: {err}")
        unmet = self._unmet(w)
        if unmet:
            return Verdict(False, None, None, "goal not reached: " + "; ".join(unmet), tuple(unmet))
        return Verdict(True, None, None, "goal reached")

    def final_state(self, plan: Plan) -> State:
        """The state after the longest applicable prefix of ``plan``."""
        w = _World(self.scene)
        for action in plan.actions:
            try:
                self._apply(w, action)
            except _Inapplicable:
                break
        contents = {loc: tuple(o for o in self.scene.objects if w.where[o] == loc) for loc in self.scene.locations}
        placed = {p: at for p, at in w.placed.items() if at is not None}
        return State(contents=contents, flags=frozenset(w.flags), consumed=frozenset(w.consumed), placed=placed)

    def _unmet(self, w: _World) -> list[str]:
        unmet = []
        for o, goal_loc in self._goal.items():
            now = w.where[o]
            if goal_loc is None:
                if o not in w.consumed:
                    unmet.append(f"{o} should be gone (wiped) but is {'held' if now is None else 'in ' + now}")
            elif now != goal_loc:
                where = "held" if w.held == o else ("gone" if o in w.consumed else f"in {now}")
                unmet.append(f"{o} should be in {goal_loc} but is {where}")
        for p, goal_loc in self.scene.goal.placed.items():
            now = w.placed[p]
            if now != goal_loc:
                where = "held" if w.held == p else f"in {now}" if now is not None else "on its own stand"
                unmet.append(f"{p} should be in {goal_loc} but is {where}")
        for (flag, entity), value in self.scene.goal.flags.items():
            known = entity in self._locations or entity in w.where
            target = entity if known else self._instances.get(entity, (entity,))[0]
            if ((flag, target) in w.flags) != value:
                unmet.append(f"{flag}({entity}) should be {'true' if value else 'false'}")
        return unmet


def validate(scene: Scene, plan: Plan | str) -> Verdict:
    """Validates one plan on one scene with the native executor."""
    return NativeExecutor(scene).run(plan)
