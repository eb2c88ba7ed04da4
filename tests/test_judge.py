"""The physical judge, probed by objects placed by hand: each case is the verdict a person would give.

Every case places objects with :mod:`cando_sim.physics.probe` (what ``cando judge`` does),
then judges the world as placed (``static``: contacts from ``mj_forward``) or after it has
settled, and checks the judged location of one object and the words of the reason. The
positions are given in the location's own face frame (``u`` towards the room centre,
``v`` along the front edge, metres; the yaw turns with the face), so a case reads the same
whatever the ring layout; the judge itself sees only world poses.
"""

from __future__ import annotations

import dataclasses
import json
import math
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from cando_sim.catalog import load_scenes
from cando_sim.physics.judge import UPRIGHT_MAX_TILT_DEG, face_of, read_state
from cando_sim.physics.probe import (
    JUDGE_SETTLE_S,
    PRE_SETTLE_S,
    Placement,
    PlacementError,
    describe_locations,
    parse_placement,
    place,
)
from cando_sim.physics.world import build_world

#: A position in a face's frame: a number (metres), or a function of the face.
Coord = float | Callable


@dataclasses.dataclass(frozen=True)
class Put:
    """One object placed: ``u``/``v`` in the face's frame, ``dz`` above its support, ``euler`` degrees."""

    obj: str
    loc: str
    u: Coord = 0.0
    v: Coord = 0.0
    dz: Coord = 0.0
    euler: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclasses.dataclass(frozen=True)
class Case:
    """A configuration and the verdict a person gives: ``obj`` is in ``where`` (None: in no location)."""

    name: str
    scene: str
    puts: tuple[Put, ...]
    obj: str
    where: str | None
    why: str  # words the judge's reason must contain
    static: bool = False
    extra: tuple[str, str] | None = None  # (location, object) added to the scene's initial state


def rim(face) -> float:
    """The outer edge of a prop's wall, along the face's x: on top of the wall."""
    return face.half[0] + 0.006


def wall_top(face) -> float:
    return face.rim - face.support_z


def far(sign_u: float, sign_v: float, margin: float = 0.08):
    """A far corner of a face, ``margin`` in from both edges."""
    return (lambda f: sign_u * (f.half[0] - margin)), (lambda f: sign_v * (f.half[1] - margin))


#: Along a strip, clear of the knife that hangs in its middle.
STRIP_SIDE = lambda f: 0.6 * f.half[1]  # noqa: E731
CORNERS = {f"{a}-{b}": far(su, sv) for a, su in (("front", 1), ("back", -1)) for b, sv in (("left", 1), ("right", -1))}

BLOCKS, BOWL, TABLE = "builtin/sort_blocks_by_color", "builtin/round_things_in_bowl", "cando/5"
STRIP, BOXES, BINS = (
    "builtin/magnetic_strip_wooden_spoon",
    "builtin/books_in_largest_box",
    "builtin/recycling_by_material",
)

CASES = [
    # -- open surfaces: the whole top face, resting on it, centre of mass inside -------
    Case(
        "cube centred on a floor mat",
        BLOCKS,
        (Put("red cube block", "play mat"),),
        "red cube block",
        "play mat",
        "top face",
    ),
    Case(
        "cube on the floor beside a mat, touching its side",
        BLOCKS,
        (Put("red cube block", "play mat", lambda f: f.half[0] + 0.024, 0.0, -0.008),),
        "red cube block",
        None,
        "beside play mat",
        static=True,
    ),
    Case(
        "cube on the floor beside a mat, settled",
        BLOCKS,
        (Put("red cube block", "play mat", lambda f: f.half[0] + 0.03, 0.0, -0.008),),
        "red cube block",
        None,
        "outside play mat",
    ),
    Case(
        "cube mid-air over a mat",
        BLOCKS,
        (Put("red cube block", "play mat", 0.0, 0.0, 0.1),),
        "red cube block",
        None,
        "not supported",
        static=True,
    ),
    *(
        Case(
            f"upright vase at the {k} corner of a deep table",
            TABLE,
            (Put("vase", "table", *uv),),
            "vase",
            "table",
            "top face",
        )
        for k, uv in CORNERS.items()
    ),
    Case(
        "upright vase 20 cm from the back of a 1.2 m table",
        TABLE,
        (Put("vase", "table", lambda f: -(f.half[0] - 0.2)),),
        "vase",
        "table",
        "top face",
    ),
    Case(
        "vase lying on its side on a table",
        TABLE,
        (Put("vase", "table", 0.0, 0.0, 0.0, (90, 0, 0)),),
        "vase",
        None,
        "toppled",
    ),
    Case(
        "vase lying on its side, as placed",
        TABLE,
        (Put("vase", "table", 0.0, 0.0, 0.0, (0, 90, 0)),),
        "vase",
        None,
        "toppled",
        static=True,
    ),
    Case(
        "vase tilted 10 degrees, as placed",
        TABLE,
        (Put("vase", "table", 0.0, 0.0, 0.0, (10, 0, 0)),),
        "vase",
        "table",
        "top face",
        static=True,
    ),
    Case(
        "bowl upside down on a table",
        TABLE,
        (Put("bowl", "table", 0.0, 0.0, 0.0, (180, 0, 0)),),
        "bowl",
        None,
        "toppled",
    ),
    Case(
        "spoon on the floor beside the table",
        TABLE,
        (Put("spoon", "table", lambda f: f.half[0] + 0.15, 0.0, -0.75),),
        "spoon",
        None,
        "floor",
    ),  # fmt: skip
    Case("tray on a sofa", TABLE, (Put("tray", "sofa"),), "tray", "sofa", "top face"),
    Case(
        "cube overhanging a desk edge, centre outside",
        BOWL,
        (Put("small wooden cube", "desk", lambda f: f.half[0] + 0.01),),
        "small wooden cube",
        None,
        "outside desk's top face",
        static=True,
    ),
    Case(
        "cube overhanging a desk edge, centre inside",
        BOWL,
        (Put("small wooden cube", "desk", lambda f: f.half[0] - 0.01),),
        "small wooden cube",
        "desk",
        "top face",
        static=True,
    ),
    Case(
        "pencil at the far back corner of a desk",
        BOWL,
        (Put("red pencil", "desk", *far(-1, 1)),),
        "red pencil",
        "desk",
        "top face",
    ),
    Case(
        "tennis ball at the far front corner of a desk",
        BOWL,
        (Put("yellow tennis ball", "desk", *far(1, -1)),),
        "yellow tennis ball",
        "desk",
        "top face",
    ),
    # -- the person: the hand-over table --------------------------------------------------
    Case(
        "ball given to the user",
        BOWL,
        (Put("orange ping pong ball", "user"),),
        "orange ping pong ball",
        "user",
        "top face",
    ),
    Case(
        "ball on the floor in front of the user",
        BOWL,
        (Put("orange ping pong ball", "user", lambda f: f.half[0] + 0.1, 0.0, -0.7),),
        "orange ping pong ball",
        None,
        "floor",
    ),
    # -- round containers ------------------------------------------------------------------
    Case(
        "cube balanced on the rim of a round basket",
        BLOCKS,
        (Put("red cube block", "red basket", rim, 0.0, wall_top),),
        "red cube block",
        None,
        "perched on the rim",
        static=True,
    ),
    Case(
        "cube inside a round basket",
        BLOCKS,
        (Put("red cube block", "red basket"),),
        "red cube block",
        "red basket",
        "floor",
    ),
    Case(
        "cube inside a round basket, near its wall",
        BLOCKS,
        (Put("red cube block", "red basket", lambda f: f.half[0] - 0.04),),
        "red cube block",
        "red basket",
        "floor",
    ),
    Case(
        "cube stacked on a cube inside a basket",
        BLOCKS,
        (Put("red cube block", "red basket"), Put("blue cube block", "red basket", 0.0, 0.0, 0.05)),
        "blue cube block",
        "red basket",
        "which is in red basket",
    ),
    Case(
        "cylinder lying inside a basket",
        BLOCKS,
        (Put("red cylinder block", "red basket", 0, 0, 0, (90, 0, 0)),),
        "red cylinder block",
        "red basket",
        "floor",
    ),
    Case(
        "cube mid-air inside a basket",
        BLOCKS,
        (Put("red cube block", "red basket", 0.0, 0.0, 0.05),),
        "red cube block",
        None,
        "not supported",
        static=True,
    ),
    Case(
        "marble on the stand outside a glass bowl, touching its wall",
        BOWL,
        (Put("blue glass marble", "glass bowl", lambda f: f.half[0] + 0.0195, 0.0, -0.008),),
        "blue glass marble",
        None,
        "outside of glass bowl's wall",
        static=True,
    ),
    Case(
        "marble inside a glass bowl",
        BOWL,
        (Put("blue glass marble", "glass bowl"),),
        "blue glass marble",
        "glass bowl",
        "floor",
    ),
    Case(
        "marble dropped into a glass bowl from above",
        BOWL,
        (Put("blue glass marble", "glass bowl", 0, 0, 0.1),),
        "blue glass marble",
        "glass bowl",
        "floor",
    ),
    Case(
        "tennis ball wedged against the inside of a glass bowl's wall, above its floor",
        BOWL,
        (Put("yellow tennis ball", "glass bowl", lambda f: f.half[0] - 0.0335 + 0.001, 0.0, 0.02),),
        "yellow tennis ball",
        "glass bowl",
        "wedged against the inside of glass bowl's walls",
        static=True,
    ),
    # -- box-walled containers: props and fixed bins --------------------------------------
    Case(
        "novel inside a moving box",
        BOXES,
        (Put("red novel", "large moving box"),),
        "red novel",
        "large moving box",
        "floor",
    ),
    Case(
        "atlas stacked on a novel inside a moving box",
        BOXES,
        (Put("red novel", "large moving box"), Put("blue atlas", "large moving box", 0.0, 0.0, 0.04)),
        "blue atlas",
        "large moving box",
        "which is in large moving box",
    ),
    Case(
        "novel lying across the top of a shoe box",
        BOXES,
        (Put("red novel", "small shoe box", 0.0, 0.0, wall_top),),
        "red novel",
        None,
        "small shoe box",
        static=True,
    ),
    Case(
        "soda can in a metal bin",
        BINS,
        (Put("aluminium soda can", "metal bin"),),
        "aluminium soda can",
        "metal bin",
        "floor",
    ),
    Case(
        "glass jar lying in a glass bin",
        BINS,
        (Put("empty glass jar", "glass bin", 0, 0, 0, (90, 0, 0)),),
        "empty glass jar",
        "glass bin",
        "floor",
    ),
    Case(
        "banana peel balanced on a compost bin's wall",
        BINS,
        (Put("banana peel", "compost bin", lambda f: f.half[0] + 0.02, 0.0, wall_top),),
        "banana peel",
        None,
        "rim of compost bin",
        static=True,
    ),
    Case(
        "newspaper on the floor outside a paper bin, touching its wall",
        BINS,
        (Put("crumpled newspaper", "paper bin", lambda f: f.half[0] + 0.083, 0.0, lambda f: -f.support_z),),
        "crumpled newspaper",
        None,
        "paper bin",
        static=True,
    ),  # fmt: skip
    Case(
        "can on the counter beside the bins",
        BINS,
        (Put("aluminium soda can", "kitchen counter", *far(-1, -1)),),
        "aluminium soda can",
        "kitchen counter",
        "top face",
    ),
    # -- drawers, shelves, cavities, tilted boards, low shelves ----------------------------
    Case(
        "eraser inside a closed desk drawer",
        "builtin/hand_me_scissors",
        (Put("pink eraser", "desk drawer"),),
        "pink eraser",
        "desk drawer",
        "floor",
    ),
    Case(
        "eraser on a desk drawer's wall top",
        "builtin/hand_me_scissors",
        (Put("pink eraser", "desk drawer", lambda f: f.half[0] + 0.01, 0.0, wall_top),),
        "pink eraser",
        None,
        "desk drawer",
        static=True,
    ),
    Case(
        "tin on a pantry's top shelf",
        "builtin/pantry_shelves",
        (Put("tin of peaches", "pantry top shelf"),),
        "tin of peaches",
        "pantry top shelf",
        "top face",
    ),
    Case(
        "tin at the back of a pantry's bottom shelf",
        "builtin/pantry_shelves",
        (Put("tin of peaches", "pantry bottom shelf", lambda f: -(f.half[0] - 0.06)),),
        "tin of peaches",
        "pantry bottom shelf",
        "top face",
    ),
    # A 30 cm box on a shelf spaced 30 cm, tipped 1 degree: its top edge presses on the next board.
    Case(
        "box on a shelf, touching the underside of the next shelf",
        "builtin/cold_drink",
        (Put("pizza box", "pantry shelf", 0.0, 0.0, 0.0, (0, 89, 0)),),
        "pizza box",
        "pantry shelf",
        "top face",
        static=True,
        extra=("kitchen counter", "pizza box"),
    ),
    Case(
        "cube resting on a tilted drawing board",
        "builtin/tilted_drawing_board",
        (Put("small wooden cube", "tilted drawing board", 0.0, 0.0, 0.01),),
        "small wooden cube",
        "tilted drawing board",
        "top face",
    ),
    Case(
        "ball let go on a tilted drawing board",
        "builtin/tilted_drawing_board",
        (Put("yellow tennis ball", "tilted drawing board", 0.0, 0.0, 0.02),),
        "yellow tennis ball",
        None,
        "",
    ),
    Case(
        "jam jar under a low shelf's counter",
        "builtin/wine_under_low_shelf",
        (Put("short jam jar", "low shelf"),),
        "short jam jar",
        "low shelf",
        "top face",
    ),
    # -- hanging places ---------------------------------------------------------------------
    Case("steel knife hanging on a magnetic strip", STRIP, (), "steel chef knife", "magnetic knife strip", "hanging"),
    # The face of a strip is at its bar's bottom; its region reaches 2 cm in front of the bar.
    Case(
        "steel opener let go flat against a magnetic strip",
        STRIP,
        (Put("steel bottle opener", "magnetic knife strip", -0.017, STRIP_SIDE, 0.01, (0, 90, 0)),),
        "steel bottle opener",
        "magnetic knife strip",
        "hanging",
    ),
    Case(
        "wooden spoon let go flat against a magnetic strip",
        STRIP,
        (Put("wooden spoon", "magnetic knife strip", -0.012, STRIP_SIDE, 0.01, (0, 90, 0)),),
        "wooden spoon",
        None,
        "floor",
    ),
    Case(
        "knife lying on the floor under a magnetic strip",
        STRIP,
        (Put("steel chef knife", "magnetic knife strip", 0.03, 0.0, lambda f: -f.support_z, (0, 0, 90)),),
        "steel chef knife",
        None,
        "floor under magnetic knife strip",
        static=True,
    ),
    # -- portable plates and the covering rule ---------------------------------------------
    Case(
        "pasta on a dinner plate",
        "builtin/reheat_pasta_plate",
        (Put("leftover pasta", "white dinner plate"),),
        "leftover pasta",
        "white dinner plate",
        "top face",
    ),
    Case(
        "fork near a plate's edge",
        "builtin/reheat_pasta_plate",
        (Put("steel fork", "white dinner plate", 0.0, lambda f: f.half[1] - 0.03),),
        "steel fork",
        "white dinner plate",
        "top face",
    ),
    Case(
        "dinner plate stacked on an espresso cup (on_top)",
        "builtin/plate_on_espresso_cup",
        (Put("large dinner plate", "small espresso cup", 0.0, 0.0, wall_top),),
        "large dinner plate",
        "small espresso cup",
        "resting on top",
    ),
]


_WORLDS: dict[tuple, object] = {}


def _world(scene_id: str, extra: tuple[str, str] | None = None):
    if (scene_id, extra) not in _WORLDS:
        scene = load_scenes("all").get(scene_id)
        if extra is not None:
            loc, obj = extra
            grow = {**scene.initial.contents, loc: (*scene.initial.contents[loc], obj)}
            goal = {**scene.goal.contents, loc: (*scene.goal.contents[loc], obj)}
            scene = dataclasses.replace(scene, objects=(*scene.objects, obj),
                                        initial=dataclasses.replace(scene.initial, contents=grow),
                                        goal=dataclasses.replace(scene.goal, contents=goal))  # fmt: skip
        _WORLDS[(scene_id, extra)] = build_world(scene)
    return _WORLDS[(scene_id, extra)]


def _value(x, face) -> float:
    return float(x(face)) if callable(x) else float(x)


def judge_case(case: Case):
    """Places a case's objects, settles unless static, and returns (state, world, physics)."""
    world = _world(case.scene, case.extra)
    physics = world.physics()
    world.run(physics, PRE_SETTLE_S)
    for put in case.puts:
        face = face_of(world, physics, put.loc)
        u, v = _value(put.u, face), _value(put.v, face)
        dx, dy, _ = face.rot @ np.array([u, v, 0.0])  # the face frame to the world's x, y
        yaw = math.degrees(math.atan2(face.rot[1, 0], face.rot[0, 0]))
        roll, pitch, turn = put.euler
        place(world, physics, Placement(put.obj, put.loc, (dx, dy, _value(put.dz, face)), (roll, pitch, turn + yaw)),
              static=case.static)  # fmt: skip
    if not case.static:
        world.run(physics, JUDGE_SETTLE_S)
    return read_state(world, physics), world, physics


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_judge_gives_a_persons_verdict(case, release):
    state, world, _ = judge_case(case)
    obj = next(o for o in world.objects if o == case.obj)
    reason = state.reasons[obj]
    assert state.location_of(obj) == case.where, reason
    assert case.why in reason


def test_there_are_at_least_forty_cases():
    assert len(CASES) >= 40
    assert {c.static for c in CASES} == {True, False}


def test_a_failure_names_the_rule_and_the_measured_quantity(release):
    case = next(c for c in CASES if c.name.startswith("marble on the stand outside"))
    state, _, _ = judge_case(case)
    reason = state.reasons["blue glass marble"]
    assert "outside of glass bowl's wall" in reason and " cm outside its inner footprint" in reason
    assert float(reason.split(", ")[-1].split(" cm")[0]) > 0


def test_toppled_reports_the_tilt(release):
    case = next(c for c in CASES if c.name == "vase lying on its side, as placed")
    state, _, _ = judge_case(case)
    tilt = float(state.reasons["vase"].split("tilted ")[1].split("°")[0])
    assert tilt > UPRIGHT_MAX_TILT_DEG and math.isclose(tilt, 90, abs_tol=2)


def test_in_the_hand_is_in_no_location(release):
    from cando_sim.physics.primitives import Controller

    world = _world(BOWL)
    physics = world.physics()
    ctrl = Controller(world, physics)
    ctrl.wait(PRE_SETTLE_S)
    ctrl.go("desk")
    ctrl.pick("small wooden cube")
    state = read_state(world, physics)
    assert state.held == "small wooden cube"
    assert state.location_of("small wooden cube") is None
    assert "finger pads" in state.reasons["small wooden cube"]


def test_flags_are_read_from_the_joints(release):
    from cando_sim.physics.controls import set_control

    scene = load_scenes("all").get("builtin/turn_off_stove")
    world = build_world(scene)
    physics = world.physics()
    (flag, entity), control = next(iter(world.controls.items()))
    set_control(physics, control, True)
    physics.forward()
    assert (flag, entity) in read_state(world, physics).flags
    set_control(physics, control, False)
    physics.forward()
    assert (flag, entity) not in read_state(world, physics).flags


def test_locations_report_their_faces(release):
    world = _world(BLOCKS)
    physics = world.physics()
    locs = describe_locations(world, physics)
    assert locs["red basket"]["rim_z"] > 0.03 and locs["red basket"]["rule"] == "container"
    assert locs["play mat"]["rim_z"] is None and locs["play mat"]["support_z"] < 0.02
    assert all(len(v["center"]) == 3 and len(v["size"]) == 2 for v in locs.values())


@pytest.mark.parametrize(
    "spec, words",
    [
        ("cube", "expected OBJECT@LOCATION"),
        ("cube@table", "expected LOCATION:DX,DY,DZ"),
        ("cube@table:1,2", "needs 3 comma-separated numbers"),
        ("cube@table:1,x,2", "'x' is not a number"),
        ("cube@table:0,0,0:90,0", "rotation '90,0' needs 3"),
        ("@table:0,0,0", "no object"),
        ("cube@table:0,0,nan", "not finite"),
    ],
)
def test_a_malformed_placement_names_the_token(spec, words):
    with pytest.raises(PlacementError, match="placement") as err:
        parse_placement(spec)
    assert words in str(err.value)


def _cando(*args: str) -> subprocess.CompletedProcess:
    # The installed entry point, as a user runs it.
    exe = Path(sys.executable).with_name("cando")
    return subprocess.run([str(exe), *args], capture_output=True, text=True, timeout=300)


def test_cando_judge_json(release, data_dir):
    out = _cando("--data", str(data_dir), "judge", BOWL, "--place", "blue glass marble@glass bowl:0,0,0", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["objects"]["blue glass marble"]["location"] == "glass bowl"
    assert isinstance(data["physics_version"], int)
    bowl = data["locations"]["glass bowl"]
    assert set(bowl) >= {"center", "size", "support_z", "rim_z"} and bowl["rim_z"] > 0


@pytest.mark.parametrize(
    "place, words",
    [("blue marble@glass bowl:0,0,0", "did you mean 'blue glass marble'"),
     ("blue glass marble@glass bowel:0,0,0", "did you mean 'glass bowl'"),
     ("blue glass marble@glass bowl:0,0", "needs 3 comma-separated numbers")],
)  # fmt: skip
def test_cando_judge_bad_input_exits_2(place, words, data_dir):
    out = _cando("--data", str(data_dir), "judge", BOWL, "--place", place)
    assert out.returncode == 2
    assert words in out.stderr and "Traceback" not in out.stderr
