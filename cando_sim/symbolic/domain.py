"""The symbolic domain written with unified-planning's Python API.

:func:`build_problem` turns a scene into a ``unified_planning`` problem whose actions
mirror the native executor (:mod:`cando_sim.symbolic.executor`) verb for verb. Each
text verb maps to one UP action per argument type (``pick`` becomes ``pick_item`` or
``pick_place``), chosen by :meth:`SymbolicProblem.ground` from the argument's name alone.
Conditions that depend on "the robot's current location" are written as disjunctions
over the scene's locations and conditional effects, so that every action keeps the
single argument the release's plans give it.
"""

from __future__ import annotations

import dataclasses
import re

import unified_planning.shortcuts as ups
from unified_planning.model import Object, Problem
from unified_planning.plans import ActionInstance

from cando_sim.plan import VERBS, Action
from cando_sim.scene import FLAGS, Scene

__all__ = ["SymbolicProblem", "build_problem", "GroundingError"]

ups.get_environment().credits_stream = None  # UP prints engine credits on every call otherwise

_UNSAFE = re.compile(r"[^a-z0-9]+")
_FLAG_OF = {"on": ("on", True), "off": ("on", False), "open": ("open", True), "close": ("open", False)}


class GroundingError(ValueError):
    """A text action that has no counterpart in the UP problem (unknown verb or name)."""


def _ident(prefix: str, name: str, used: set[str]) -> str:
    base = f"{prefix}_{_UNSAFE.sub('_', name.lower()).strip('_') or 'x'}"
    ident, k = base, 2
    while ident in used:
        ident, k = f"{base}_{k}", k + 1
    used.add(ident)
    return ident


@dataclasses.dataclass
class SymbolicProblem:
    """A scene's UP problem plus the maps between scene names and UP objects."""

    scene: Scene
    problem: Problem
    places: dict[str, Object]
    items: dict[str, Object]
    actions: dict[str, ups.InstantaneousAction | None]

    def ground(self, action: Action, choose=None) -> ActionInstance:
        """Maps a text action to a UP action instance.

        Args:
            action: the text action.
            choose: optional ``f(candidates) -> ActionInstance`` used when the argument
                names several objects (duplicates); defaults to the first.

        Raises:
            GroundingError: for an unknown verb, a wrong arity, an unknown name or an
                argument of the wrong kind (``go(apple)``).
        """
        verb, args = action.verb, action.args
        if verb not in VERBS:
            raise GroundingError(f"unknown verb {verb!r}")
        lo, hi = VERBS[verb]
        if not lo <= len(args) <= hi:
            raise GroundingError(f"{verb} takes {lo}..{hi} arguments, got {len(args)}")
        if verb in ("set", "wait", "done"):
            schema = self.actions.get({"set": "set_timer"}.get(verb, verb))
            if schema is None:
                raise GroundingError(f"{verb} was pruned from this search problem")
            return ActionInstance(schema)
        name = args[0]
        if name in self.places:
            kind, cands = "place", [self.places[name]]
        else:
            cands = [self.items[o] for o in self.scene.instances(name)]
            if not cands:
                raise GroundingError(f"unknown name {name!r}")
            kind = "item"
        schema = {
            "go": {"place": "go"},
            "pick": {"item": "pick_item", "place": "pick_place"},
            "put": {"item": "put_item", "place": "put_place"},
            "wipe": {"item": "wipe"},
            "pour": {"item": "pour_into_item", "place": "pour_into_place"},
        }.get(verb) or {"item": f"{verb}_item", "place": f"{verb}_place"}
        if kind not in schema:
            raise GroundingError(f"{verb} does not take a {'location' if kind == 'place' else 'object'}")
        instances = [ActionInstance(self.actions[schema[kind]], (c,)) for c in cands]
        if len(instances) > 1 and choose is not None:
            return choose(instances)
        return instances[0]


def build_problem(scene: Scene, *, search: bool = False) -> SymbolicProblem:
    """Builds the unified-planning problem of a scene (initial state and goal included).

    Args:
        scene: the scene.
        search: build the variant the engine searches instead of the one validators
            simulate. It has the same reachable outcomes, written for speed:

            * ``put`` takes the robot's location as a second parameter instead of a
              conditional effect, and ``go`` deletes every ``robot_at`` unconditionally
              (add-after-delete), so that the problem is conditional-effect free and
              Fast Downward's LM-cut heuristic applies;
            * flag actions (on/off/open/close, pour's ``filled``) are kept only for the
              entities whose flag the goal names, and set/wait only when the goal asks
              for something heated. Those flags appear in no precondition except
              heating, so the pruned actions cannot shorten a plan, and pruning them
              keeps A* from exploring every combination of switched appliances;
            * pouring a portable location's liquids into another location is kept only
              when a liquid starts inside a portable location.

            Engine plans are mapped back to text and checked by both validators on the
            full problem.
    """
    Entity = ups.UserType("Entity")
    Place = ups.UserType("Place", Entity)
    Item = ups.UserType("Item", Entity)
    B = ups.BoolType()

    robot_at = ups.Fluent("robot_at", B, l=Place)
    inside = ups.Fluent("inside", B, o=Item, l=Place)
    held = ups.Fluent("held", B, o=Item)
    carried = ups.Fluent("carried", B, p=Place)
    placed = ups.Fluent("placed", B, p=Place, l=Place)
    hand_empty = ups.Fluent("hand_empty", B)
    consumed = ups.Fluent("consumed", B, o=Item)
    finished = ups.Fluent("finished", B)
    timer = ups.Fluent("timer", B, l=Place)
    portable = ups.Fluent("portable", B, p=Place)
    spill = ups.Fluent("spill", B, o=Item)
    flag = {f: ups.Fluent(f, B, e=Entity) for f in FLAGS}
    relevant = {f: ups.Fluent(f"relevant_{f}", B, e=Entity) for f in FLAGS}

    goal_flags = {(f, n) for (f, n), _ in scene.goal.flags.items()}
    heating = any(f == "heated" for f, _ in goal_flags)
    liquid_in_portable = any(o in scene.spills for p in scene.portable for o in scene.initial.contents[p])

    problem = Problem(f"cando_{_UNSAFE.sub('_', scene.id)}")
    fluents = [robot_at, inside, held, carried, placed, hand_empty, consumed, finished, timer, portable, spill]
    fluents += list(flag.values()) + (list(relevant.values()) if search else [])
    for f in fluents:
        problem.add_fluent(f, default_initial_value=False)

    used: set[str] = set()
    places = {loc: Object(_ident("l", loc, used), Place) for loc in scene.locations}
    items = {o: Object(_ident("o", o, used), Item) for o in scene.objects}
    problem.add_objects(list(places.values()) + list(items.values()))
    P, I = list(places.values()), list(items.values())  # noqa: E741
    portables = [places[p] for p in scene.portable]
    tools = [items[t] for t in scene.tools]
    liquids = [items[o] for o in scene.spills]

    def anywhere(cond):
        return ups.Or(*[cond(x) for x in P]) if P else ups.FALSE()

    def reach_item(o):
        return ups.Or(held(o), anywhere(lambda x: ups.And(robot_at(x), inside(o, x))))

    def at_place(p):
        # The robot stands at p, or at the location where the portable p was put.
        return ups.Or(robot_at(p), anywhere(lambda x: ups.And(robot_at(x), placed(p, x))))

    actions: dict[str, ups.InstantaneousAction | None] = {}

    def action(name, *, relevant_flag=None, **params):
        a = ups.InstantaneousAction(name, **params)
        a.add_precondition(ups.Not(finished()))
        if search and relevant_flag is not None:
            a.add_precondition(relevant[relevant_flag](a.parameters[0]))
        actions[name] = a
        problem.add_action(a)
        return a

    a = action("go", l=Place)
    a.add_precondition(ups.Not(carried(a.l)))
    for x in P:
        if search:
            a.add_effect(robot_at(x), False)
        else:
            a.add_effect(robot_at(x), False, condition=ups.Not(ups.Equals(a.l, x)))
    a.add_effect(robot_at(a.l), True)

    a = action("pick_item", o=Item)
    a.add_precondition(hand_empty())
    a.add_precondition(anywhere(lambda x: ups.And(robot_at(x), inside(a.o, x))))
    a.add_effect(held(a.o), True)
    a.add_effect(hand_empty(), False)
    for x in P:
        a.add_effect(inside(a.o, x), False)

    a = action("pick_place", p=Place)
    a.add_precondition(hand_empty())
    a.add_precondition(portable(a.p))
    a.add_precondition(at_place(a.p))
    a.add_effect(carried(a.p), True)
    a.add_effect(hand_empty(), False)
    for x in P:
        a.add_effect(placed(a.p, x), False)

    if search:
        a = action("put_item", o=Item, l=Place)
        a.add_precondition(held(a.o))
        a.add_precondition(robot_at(a.l))
        a.add_effect(inside(a.o, a.l), True)
    else:
        a = action("put_item", o=Item)
        a.add_precondition(held(a.o))
        a.add_precondition(anywhere(robot_at))
        for x in P:
            a.add_effect(inside(a.o, x), True, condition=robot_at(x))
    a.add_effect(held(a.o), False)
    a.add_effect(hand_empty(), True)

    if search:
        a = action("put_place", p=Place, l=Place)
        a.add_precondition(robot_at(a.l))
        a.add_precondition(ups.Not(ups.Equals(a.p, a.l)))
        a.add_effect(placed(a.p, a.l), True)
    else:
        a = action("put_place", p=Place)
        a.add_precondition(ups.Not(robot_at(a.p)))
        a.add_precondition(anywhere(robot_at))
        for x in P:
            a.add_effect(placed(a.p, x), True, condition=robot_at(x))
    a.add_precondition(carried(a.p))
    a.add_effect(carried(a.p), False)
    a.add_effect(hand_empty(), True)

    for verb, (fname, value) in _FLAG_OF.items():
        a = action(f"{verb}_item", relevant_flag=fname, o=Item)
        a.add_precondition(reach_item(a.o))
        a.add_effect(flag[fname](a.o), value)
        a = action(f"{verb}_place", relevant_flag=fname, p=Place)
        a.add_precondition(ups.Or(at_place(a.p), carried(a.p)))
        a.add_effect(flag[fname](a.p), value)

    a = action("wipe", o=Item)
    a.add_precondition(spill(a.o))
    a.add_precondition(ups.Or(*[held(t) for t in tools]) if tools else ups.FALSE())
    a.add_precondition(anywhere(lambda x: ups.And(robot_at(x), inside(a.o, x))))
    a.add_effect(consumed(a.o), True)
    for x in P:
        a.add_effect(inside(a.o, x), False)

    a = action("pour_into_item", relevant_flag="filled", o=Item)
    a.add_precondition(ups.Not(hand_empty()))
    a.add_precondition(anywhere(lambda x: ups.And(robot_at(x), inside(a.o, x))))
    a.add_effect(flag["filled"](a.o), True)

    def pour_into_place(name, *, fills, moves, relevant_flag=None):
        a = action(name, relevant_flag=relevant_flag, p=Place)
        a.add_precondition(ups.Not(hand_empty()))
        a.add_precondition(ups.Not(carried(a.p)))
        a.add_precondition(at_place(a.p))
        if fills:
            a.add_effect(flag["filled"](a.p), True)
        if moves:
            # The liquids inside a held portable location flow into the target.
            for h in portables:
                for o in liquids:
                    moving = ups.And(carried(h), inside(o, h), ups.Not(ups.Equals(a.p, h)))
                    a.add_effect(inside(o, a.p), True, condition=moving)
                    a.add_effect(inside(o, h), False, condition=moving)

    if not search:
        pour_into_place("pour_into_place", fills=True, moves=True)
    else:
        pour_into_place("pour_into_place", fills=True, moves=False, relevant_flag="filled")
        if liquid_in_portable:
            pour_into_place("pour_transfer", fills=False, moves=True)

    if search and not heating:
        actions["set_timer"] = actions["wait"] = None  # cannot help reach this goal
    else:
        heaters = [places[h] for h in scene.heaters]
        a = action("set_timer")
        a.add_precondition(ups.Or(*[robot_at(x) for x in heaters]) if heaters else ups.FALSE())
        for x in heaters:
            a.add_effect(flag["on"](x), True, condition=robot_at(x))
            a.add_effect(timer(x), True, condition=robot_at(x))
        a = action("wait")
        for x in heaters:
            for o in I:
                a.add_effect(flag["heated"](o), True, condition=ups.And(flag["on"](x), inside(o, x)))
                for p in portables:
                    if p is not x:
                        heats = ups.And(flag["on"](x), placed(p, x), inside(o, p))
                        a.add_effect(flag["heated"](o), True, condition=heats)
            a.add_effect(flag["on"](x), False, condition=timer(x))
            a.add_effect(timer(x), False, condition=timer(x))

    a = action("done")
    a.add_effect(finished(), True)

    # Initial state.
    problem.set_initial_value(hand_empty(), True)
    for loc, objs in scene.initial.contents.items():
        for o in objs:
            problem.set_initial_value(inside(items[o], places[loc]), True)
    for o in scene.initial.consumed:
        problem.set_initial_value(consumed(items[o]), True)
    for p in portables:
        problem.set_initial_value(portable(p), True)
    for p, at in scene.initial.placed.items():
        problem.set_initial_value(placed(places[p], places[at]), True)
    for o in liquids:
        problem.set_initial_value(spill(o), True)

    def entity(name):
        if name in places:
            return places[name]
        if name in items:
            return items[name]
        return items[scene.instances(name)[0]]

    for fname, name in scene.initial.flags:
        problem.set_initial_value(flag[fname](entity(name)), True)
    if search:
        for fname, name in goal_flags:
            problem.set_initial_value(relevant[fname](entity(name)), True)
        if heating:
            for h in scene.heaters:
                problem.set_initial_value(relevant["on"](places[h]), True)

    # Goal: exact containment, consumed spills, placed portable locations, required flags.
    for o in scene.objects:
        loc = scene.goal.location_of(o)
        problem.add_goal(consumed(items[o]) if loc is None else inside(items[o], places[loc]))
    for p, at in scene.goal.placed.items():
        problem.add_goal(placed(places[p], places[at]))
    for (fname, name), value in scene.goal.flags.items():
        fact = flag[fname](entity(name))
        problem.add_goal(fact if value else ups.Not(fact))
    return SymbolicProblem(scene, problem, places, items, actions)
