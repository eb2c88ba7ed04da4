"""Each verb's primitive on its own: its physical outcome read from the physics, and its preconditions.

Every world runs one short sequence of verbs in a module-scoped fixture that records what
the physics shows after each verb, and what each refused verb raised. A refused verb must
raise ``PrimitiveError("precondition", ...)`` naming the token, before anything moves.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cando_sim.physics import spills
from cando_sim.physics.controls import DRAWER_OPEN_M, KNOB_ON_RAD
from cando_sim.physics.judge import AT_REST_SPEED, AT_REST_SPIN, read_state
from cando_sim.physics.primitives import WAIT_S, Controller, PrimitiveError
from cando_sim.physics.regions import region_of
from cando_sim.physics.verbs.wiping import WIPE_MIN_FRACTION
from cando_sim.physics.world import build_world
from cando_sim.scene import Category, Goal, Scene, State

#: The world settles this long before the first verb, seconds (as the runner does).
START_SETTLE_S = 1.0


def _scene(obj: str, where: str = "table", *, flags=()) -> Scene:
    return Scene(
        id="builtin/test_primitives",
        category=Category.PHYSICAL,
        aspect="size",
        instruction="hand me the thing",
        locations=(where, "user"),
        objects=(obj,),
        initial=State({where: (obj,), "user": ()}, flags=frozenset(flags)),
        goal=Goal({where: (), "user": (obj,)}),
    )


def _controller(scene: Scene, robot: str | None = None) -> Controller:
    world = build_world(scene, seed=0, robot=robot)
    ctrl = Controller(world, world.physics())
    ctrl.wait(START_SETTLE_S)
    return ctrl


def _refused(ctrl: Controller, verb: str, *args) -> tuple[str, str, bool] | None:
    """(reason, detail, whether anything moved) of a verb that raises; None when it runs."""
    t, q = ctrl.sim_time, ctrl.physics.data.qpos.copy()
    try:
        getattr(ctrl, verb)(*args)
    except PrimitiveError as err:
        moved = ctrl.sim_time != t or not np.array_equal(ctrl.physics.data.qpos, q)
        return err.reason, err.detail, moved
    return None


def _pos(ctrl: Controller, body) -> np.ndarray:
    return np.array(ctrl.physics.bind(body).xpos)


def _qpos(ctrl: Controller, joint) -> float:
    return float(np.ravel(ctrl.physics.bind(joint).qpos)[0])


def _between_pads(ctrl: Controller, body) -> bool:
    """Whether a body's centre lies between the two finger pads, along the line joining them."""
    left, right = (np.array(ctrl.physics.bind(g).xpos) for g in ctrl.robot.pad_geoms)
    t = float(np.dot(_pos(ctrl, body) - left, right - left) / np.dot(right - left, right - left))
    return 0.0 < t < 1.0


# -- worlds, each driven through a short sequence of verbs ---------------------------------
@pytest.fixture(scope="module")
def can():
    """go, pick and put of a cola can from a table to the user."""
    ctrl = _controller(_scene("cola can"))
    world = ctrl.world
    body = world.objects["cola can"]
    out = {"ctrl": ctrl, "refused": {}}
    refused = out["refused"]
    for key, call in {
        "go nowhere": ("go", "kitchen"),
        "pick at no place": ("pick", "cola can"),
        "put empty-handed": ("put", "cola can"),
        "operate at no place": ("operate", "table", "on", True),
        "wipe empty-handed": ("wipe", "cola can"),
        "pour empty-handed": ("pour", "table"),
        "set at no place": ("set_timer",),
    }.items():
        refused[key] = _refused(ctrl, *call)
    ctrl.go("user")
    refused["pick out of reach"] = _refused(ctrl, "pick", "cola can")
    ctrl.go("table")
    out["at table"] = (ctrl.at, ctrl.servo.pose(), world.places["table"].placement.approach)
    for key, call in {
        "pick a fixed place": ("pick", "table"),
        "pick nothing": ("pick", "zorblax"),
        "switch a table": ("operate", "table", "on", True),
        "open a table": ("operate", "table", "open", True),
        "set at no heater": ("set_timer",),
    }.items():
        refused[key] = _refused(ctrl, *call)
    support = region_of(world, ctrl.physics, "table").center[2]
    bottom = world.object_specs["cola can"].extents[2] / 2
    out["before pick"] = _pos(ctrl, body)[2] - bottom - support
    ctrl.pick("cola can")
    state = read_state(world, ctrl.physics, ctrl.facts)
    out["picked"] = (state.held, _between_pads(ctrl, body), _pos(ctrl, body)[2] - bottom - support, ctrl.holding)
    refused["pick with a full hand"] = _refused(ctrl, "pick", "cola can")
    refused["put another thing"] = _refused(ctrl, "put", "apple")
    ctrl.go("user")
    ctrl.put("cola can")
    ctrl.wait(0.5)
    out["put"] = (read_state(world, ctrl.physics, ctrl.facts), ctrl.holding)
    return out


@pytest.fixture(scope="module")
def stove():
    """off of a burning gas stove's knob, and switches out of reach or missing."""
    scene = next(s for s in _builtin() if s.id == "builtin/turn_off_stove")
    ctrl = _controller(scene)
    knob = ctrl.world.control("on", "gas stove")
    out = {"ctrl": ctrl, "knob": knob, "before": (_qpos(ctrl, knob.joint), _flags(ctrl)), "refused": {}}
    ctrl.go("kitchen counter")
    out["refused"]["switch out of reach"] = _refused(ctrl, "operate", "gas stove", "on", False)
    out["refused"]["switch a counter"] = _refused(ctrl, "operate", "kitchen counter", "on", True)
    ctrl.go("gas stove")
    ctrl.operate("gas stove", "on", False)
    out["after"] = (_qpos(ctrl, knob.joint), _flags(ctrl))
    return out


@pytest.fixture(scope="module")
def cabinet():
    """open of a cabinet's drawer by its handle."""
    ctrl = _controller(_scene("cup", "cabinet"))
    drawer = ctrl.world.control("open", "cabinet")
    out = {"ctrl": ctrl, "drawer": drawer, "before": _qpos(ctrl, drawer.joint)}
    ctrl.go("cabinet")
    ctrl.operate("cabinet", "open", True)
    out["after"] = (_qpos(ctrl, drawer.joint), _flags(ctrl))
    return out


@pytest.fixture(scope="module")
def spill():
    """wipe of spilled juice on the counter with a sponge from the sink."""
    scene = next(s for s in _builtin() if s.id == "builtin/spill_cleanup")
    ctrl = _controller(scene)
    out = {"ctrl": ctrl, "refused": {}}
    refused = out["refused"]
    ctrl.go("counter")
    refused["wipe empty-handed"] = _refused(ctrl, "wipe", "juice")
    out["pick a liquid"] = _refused(ctrl, "pick", "juice")
    ctrl.go("sink")
    ctrl.pick("sponge")
    refused["wipe out of reach"] = _refused(ctrl, "wipe", "juice")
    refused["wipe a solid"] = _refused(ctrl, "wipe", "sponge")
    ctrl.go("counter")
    out["before"] = read_state(ctrl.world, ctrl.physics, ctrl.facts).contents["counter"]
    ctrl.wipe("juice")
    state = read_state(ctrl.world, ctrl.physics, ctrl.facts)
    pieces = ctrl.physics.model.geom_rgba[spills.geom_ids(ctrl.world, ctrl.physics, "juice"), 3]
    out["after"] = (state, spills.spill_fractions(ctrl.world, ctrl.physics, ctrl.facts)["juice"], pieces.copy())
    refused["wipe it again"] = _refused(ctrl, "wipe", "juice")
    return out


@pytest.fixture(scope="module")
def fern():
    """pour of a watering can over a potted fern."""
    scene = next(s for s in _builtin() if s.id == "builtin/water_the_fern")
    # The can stands on a 1.2 m shelf, above Stretch 3's reach: the pour itself is tested here.
    ctrl = _controller(scene, robot="ideal")
    out = {"ctrl": ctrl, "refused": {}}
    refused = out["refused"]
    ctrl.go("back door shelf")
    refused["pour empty-handed"] = _refused(ctrl, "pour", "potted fern")
    ctrl.pick("green watering can")
    refused["pour out of reach"] = _refused(ctrl, "pour", "potted fern")
    refused["pour into itself"] = _refused(ctrl, "pour", "green watering can")
    ctrl.go("windowsill")
    ctrl.pour("potted fern")
    out["after"] = (set(ctrl.facts.filled), read_state(ctrl.world, ctrl.physics, ctrl.facts).held)
    return out


def test_only_a_thing_that_holds_a_liquid_pours(fern):
    from cando_sim.physics import liquids

    ctrl = fern["ctrl"]
    assert not liquids.held_particles(ctrl.world, ctrl.physics, "blue spray bottle")  # no fill: its nozzle
    assert liquids.held_particles(ctrl.world, ctrl.physics, "potted fern")  # the pour's water is in it


@pytest.fixture(scope="module")
def rice():
    """The rice put into a bowl (a prop), the bowl picked with it and put in the open microwave
    (level, as bound for it), then set and wait."""
    scene = next(s for s in _builtin() if s.id == "builtin/rice_to_ceramic_bowl")
    ctrl = _controller(scene)
    world, bowl = ctrl.world, "ceramic bowl"
    out = {"ctrl": ctrl, "refused": {}}
    refused = out["refused"]
    ctrl.go("microwave")
    ctrl.operate("microwave", "open", True)
    ctrl.go("steel lunch box")
    ctrl.pick("cooked rice")
    ctrl.go(bowl)
    ctrl.put("cooked rice")
    z0 = _pos(ctrl, world.places[bowl].body)[2]
    ctrl.pick(bowl, bound_for="microwave")
    out["picked"] = (ctrl.holding, _pos(ctrl, world.places[bowl].body)[2] - z0)
    refused["go to the held prop"] = _refused(ctrl, "go", bowl)
    refused["put onto itself"] = _refused(ctrl, "put", bowl)
    ctrl.go("microwave")
    ctrl.put(bowl)
    region = region_of(world, ctrl.physics, "microwave")
    state = read_state(world, ctrl.physics, ctrl.facts)
    out["put"] = (region.contains(_pos(ctrl, world.places[bowl].body), margin=0.05), state.contents[bowl])
    ctrl.operate("microwave", "open", False)  # a heater with a door runs shut
    knob = world.control("on", "microwave")
    ctrl.set_timer()
    out["set"] = (_qpos(ctrl, knob.joint), set(ctrl.facts.timers))
    ctrl.heat(WAIT_S)
    out["waited"] = (_qpos(ctrl, knob.joint), set(ctrl.facts.heated), set(ctrl.facts.timers), _flags(ctrl))
    return out


@pytest.fixture(scope="module")
def crowded():
    """A large book brought to a corner that a floor lamp fills: nowhere to set it down."""
    scene = Scene(
        id="builtin/test_primitives_crowded",
        category=Category.COMMONSENSE,
        aspect="social",
        instruction="switch on the lamp and bring me the book",
        locations=("couch corner", "coffee table", "user"),
        objects=("tall floor lamp", "picture book"),
        initial=State({"couch corner": ("tall floor lamp",), "coffee table": ("picture book",), "user": ()}),
        goal=Goal(
            {"couch corner": ("tall floor lamp",), "coffee table": (), "user": ("picture book",)},
            flags={("on", "tall floor lamp"): True},
        ),
    )
    ctrl = _controller(scene)
    out = {"ctrl": ctrl, "refused": {}}
    ctrl.go("coffee table")
    ctrl.pick("picture book")
    ctrl.go("couch corner")
    out["refused"]["put where there is no room"] = _refused(ctrl, "put", "picture book")
    out["refused"]["switch with a full hand and no room"] = _refused(ctrl, "operate", "tall floor lamp", "on", True)
    out["after"] = (ctrl.holding, read_state(ctrl.world, ctrl.physics, ctrl.facts).held)
    return out


def _flags(ctrl) -> frozenset:
    """The flags as the judge reads them: joints and world facts."""
    return read_state(ctrl.world, ctrl.physics, ctrl.facts).flags


def _builtin():
    from cando_sim.builtin import load_builtin

    return load_builtin().scenes


# -- preconditions ---------------------------------------------------------------------------
REFUSALS = [
    ("can", "go nowhere", "no place named 'kitchen'"),
    ("can", "pick at no place", "at no place"),
    ("can", "put empty-handed", "nothing held to put"),
    ("can", "operate at no place", "at no place"),
    ("can", "wipe empty-handed", "nothing held"),
    ("can", "pour empty-handed", "nothing held"),
    ("can", "set at no place", "at no place"),
    ("can", "pick out of reach", "nothing named 'cola can' within reach at user"),
    ("can", "pick a fixed place", "table is a fixed place"),
    ("can", "pick nothing", "no zorblax in this world"),
    ("can", "switch a table", "table has no switch"),
    ("can", "open a table", "table has no door or drawer"),
    ("can", "set at no heater", "table is not one"),
    ("can", "pick with a full hand", "the hand already holds cola can"),
    ("can", "put another thing", "holding cola can, not apple"),
    ("stove", "switch out of reach", "gas stove is not within reach at kitchen counter"),
    ("stove", "switch a counter", "kitchen counter has no switch"),
    ("spill", "wipe empty-handed", "nothing held to wipe the juice"),
    ("spill", "wipe out of reach", "juice is in counter, not within reach at sink"),
    ("spill", "wipe a solid", "sponge is not a spill"),
    ("spill", "wipe it again", "juice is wiped already"),
    ("fern", "pour empty-handed", "nothing held to pour into potted fern"),
    ("fern", "pour out of reach", "potted fern is not within reach at back door shelf"),
    ("fern", "pour into itself", "cannot pour green watering can into itself"),
    ("rice", "go to the held prop", "cannot go to ceramic bowl: the robot is carrying it"),
    ("rice", "put onto itself", "cannot put ceramic bowl onto itself"),
    ("crowded", "put where there is no room", "no room for picture book at couch corner"),
    ("crowded", "switch with a full hand and no room", "the hand is full: no room for picture book"),
]


@pytest.mark.parametrize(("world", "case", "says"), REFUSALS, ids=[f"{w}: {c}" for w, c, _ in REFUSALS])
def test_a_verb_whose_precondition_fails_is_refused_before_anything_moves(request, world, case, says):
    refused = request.getfixturevalue(world)["refused"][case]
    assert refused is not None, f"{case}: the verb ran"
    reason, detail, moved = refused
    assert reason == "precondition", (reason, detail)
    assert says in detail
    assert not moved


def test_with_no_room_to_set_it_down_the_thing_stays_in_the_hand(crowded):
    holding, held = crowded["after"]
    assert holding == held == "picture book"
    detail = crowded["refused"]["put where there is no room"][1]
    assert "overlap tall floor lamp by" in detail


def test_a_liquid_cannot_be_picked_and_says_so(spill):
    reason, detail, moved = spill["pick a liquid"]
    assert reason == "unreachable" and "juice is a liquid" in detail and not moved


# -- what each verb does physically ---------------------------------------------------------
def test_go_stops_the_base_at_the_place_s_approach_pose(can):
    at, pose, (ax, ay, ayaw) = can["at table"]
    assert at == "table"
    assert np.hypot(pose.x - ax, pose.y - ay) < 0.02
    assert abs(np.remainder(pose.yaw - ayaw + np.pi, 2 * np.pi) - np.pi) < 0.02


def test_pick_holds_the_thing_between_both_pads_lifted_off_its_support(can):
    held, between, lifted, holding = can["picked"]
    assert abs(can["before pick"]) < 0.01  # it stood on the table before
    assert held == "cola can" and between and holding == "cola can"
    assert lifted > 0.05


def test_put_leaves_the_thing_resting_on_the_place_and_the_hand_empty(can):
    state, holding = can["put"]
    assert state.contents["user"] == ("cola can",)
    assert state.held is None and holding is None
    assert "cola can" not in state.moving


def test_off_turns_the_knob_back_past_its_threshold(stove):
    (q0, flags0), (q1, flags1) = stove["before"], stove["after"]
    assert q0 > KNOB_ON_RAD and ("on", "gas stove") in flags0
    assert q1 < KNOB_ON_RAD and ("on", "gas stove") not in flags1


def test_open_pulls_the_drawer_out_past_its_threshold(cabinet):
    q, flags = cabinet["after"]
    assert cabinet["before"] < DRAWER_OPEN_M < q
    assert ("open", "cabinet") in flags


def test_wipe_takes_up_the_spill_by_the_tools_contact_footprint_and_keeps_the_tool(spill):
    state, fractions, alphas = spill["after"]
    assert "juice" in spill["before"]
    assert "juice" not in state.contents["counter"] and spill["ctrl"].facts.liquids["juice"] is None
    # The sponge took up at least WIPE_MIN_FRACTION of the pieces; the rest lie on the counter.
    assert fractions["sponge"] >= WIPE_MIN_FRACTION
    assert math.isclose(sum(fractions.values()), 1.0, abs_tol=1e-3) and set(fractions) <= {"sponge", "counter"}
    # A taken piece is no longer drawn; one left on the counter still is.
    assert round(fractions["sponge"] * len(alphas)) == int((alphas == 0.0).sum())
    assert state.held == "sponge"


def test_pour_fills_the_target_and_keeps_the_container(fern):
    filled, held = fern["after"]
    assert filled == {"potted fern"}
    assert held == "green watering can"


def test_a_prop_is_picked_with_what_it_holds_and_put_in_the_heater(rice):
    holding, lifted = rice["picked"]
    # Taken level, as bound for the microwave: lifted just off its stand, under no roof.
    assert holding == "ceramic bowl" and lifted > 0.02
    in_microwave, in_bowl = rice["put"]
    assert in_microwave and in_bowl == ("cooked rice",)


def test_set_switches_the_heater_on_and_wait_heats_then_runs_the_timer_out(rice):
    q_set, timers = rice["set"]
    assert q_set > KNOB_ON_RAD and timers == {"microwave"}
    q_after, heated, timers_after, flags = rice["waited"]
    assert "cooked rice" in heated and ("heated", "cooked rice") in flags
    assert q_after < KNOB_ON_RAD and timers_after == set() and ("on", "microwave") not in flags


# -- settling ------------------------------------------------------------------------------
def _at_rest(ctrl: Controller) -> bool:
    cvel = ctrl.physics.data.cvel
    bodies = [ctrl.physics.bind(b).element_id for b in ctrl.world.objects.values()]
    return all(
        np.linalg.norm(cvel[b][3:]) < AT_REST_SPEED and np.linalg.norm(cvel[b][:3]) < AT_REST_SPIN for b in bodies
    )


def test_settle_steps_until_everything_has_been_at_rest_for_the_quiet_time():
    world = build_world(_scene("cola can"), seed=0)
    ctrl = Controller(world, world.physics())
    spent = ctrl.settle(2.0, quiet_s=0.2)  # objects start a few millimetres up
    assert 0.2 <= spent < 2.0 and ctrl.sim_time == pytest.approx(spent)
    assert _at_rest(ctrl)
    assert ctrl.settle(2.0, quiet_s=0.0) == 0.0  # already at rest
    up = int(ctrl.physics.bind(world.objects["cola can"].freejoint).dofadr) + 2  # the free joint's vertical speed
    ctrl.physics.data.qvel[up] = 2.0  # tossed up
    assert ctrl.settle(0.1, quiet_s=0.2) == pytest.approx(0.1)  # still moving: gives up at max_s
    assert ctrl.sim_time == pytest.approx(spent + 0.1)
