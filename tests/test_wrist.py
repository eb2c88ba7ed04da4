"""The real wrist: the hand hangs from a pitch axis below the beam, as Stretch 3's dex wrist
does, so it reaches as far below the beam as a Stretch's, and an open bin has its real floor."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cando_sim.catalog import load_scenes
from cando_sim.physics.dimensions import BIN_FLOOR_HALF
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.judge import read_state
from cando_sim.physics.primitives import Controller
from cando_sim.physics.robot import (
    FINGER_LENGTH,
    GRIP_DROP,
    HAND_REACH,
    LEVEL_PITCH,
    TIPS_DROP,
    WRIST_DROP,
    Robot,
    RobotPose,
    grip_offset,
)
from cando_sim.physics.runner import run_plan
from cando_sim.physics.workspace import BEAM_CLEARANCE, TOP_DOWN_ROOM, hanging_room
from cando_sim.physics.world import build_world
from cando_sim.scene import Category, Goal, Scene, State


def _scene(where: str, start: str, obj: str = "cola can") -> Scene:
    locations = (where, "kitchen counter")
    initial = {loc: ((obj,) if loc == start else ()) for loc in locations}
    return Scene(
        id="builtin/test_wrist",
        category=Category.COMMONSENSE,
        aspect="test",
        instruction=f"put the {obj} in the {where}",
        locations=locations,
        objects=(obj,),
        initial=State(initial),
        goal=Goal({where: (obj,), "kitchen counter": ()}),
    )


HAMPER = "darks hamper"  # an open bin 0.60 m high, no lid


def test_the_compiled_hand_hangs_and_turns_level_as_the_kinematics_say():
    # Stretch 3's dex wrist and SG3 gripper: the grip 0.226 m below the beam hanging, the
    # fingertips 0.316 m below it; level, the grip 0.165 m ahead of the beam's end.
    assert GRIP_DROP == pytest.approx(0.226) and TIPS_DROP == pytest.approx(0.316)
    assert grip_offset(LEVEL_PITCH) == pytest.approx((HAND_REACH, WRIST_DROP))
    world = build_world(_scene(HAMPER, "kitchen counter"), seed=0)
    physics = world.physics()
    robot = world.robot
    arm_geom = robot.mjcf_model.find("geom", "arm")
    for pitch, wrist in ((0.0, 0.0), (LEVEL_PITCH, 0.0), (1.0, 0.7), (LEVEL_PITCH, -0.4)):
        pose = RobotPose(0.3, -0.2, 0.5, 0.9, 0.25, wrist, 0.05, pitch)
        robot.set_pose(physics, pose)
        physics.forward()
        grip = np.array(physics.bind(robot.grip_site).xpos)
        np.testing.assert_allclose(Robot.forward(pose), grip, atol=1e-6)
        beam = np.array(physics.bind(arm_geom).xpos)
        ahead, drop = grip_offset(pitch)
        assert beam[2] - grip[2] == pytest.approx(drop, abs=1e-6)
    # Hanging, the pads run down to TIPS_DROP below the beam.
    robot.set_pose(physics, RobotPose(0.0, 0.0, 0.0, 0.9, 0.2, 0.0, 0.05, 0.0))
    physics.forward()
    pad = physics.bind(robot.pad_geoms[0])
    tips = float(pad.xpos[2] - pad.size[2])
    assert float(physics.bind(arm_geom).xpos[2]) - tips == pytest.approx(TIPS_DROP, abs=1e-6)


@pytest.mark.parametrize("pitch", [0.0, LEVEL_PITCH, 0.8])
def test_reach_inverts_forward_at_any_pitch(pitch):
    target = np.array([0.4, 0.7, 0.85])
    pose = Robot.reach(target, 0.6, standoff=0.6, pitch=pitch)
    np.testing.assert_allclose(Robot.forward(pose), target, atol=1e-9)


def test_a_hanging_hand_needs_the_room_of_its_whole_length():
    assert TOP_DOWN_ROOM > TIPS_DROP > FINGER_LENGTH


def test_an_open_bin_has_its_floor_at_its_bottom_and_a_sink_its_bowl():
    world = build_world(_scene(HAMPER, "kitchen counter"), seed=0)
    hamper = world.places[HAMPER]
    assert hamper.rim_z == pytest.approx(0.60)
    assert hamper.region.center[2] == pytest.approx(2 * BIN_FLOOR_HALF)  # on the floor slab, not 12 cm below the rim
    sink = build_world(_scene("sink", "kitchen counter"), seed=0).places["sink"]
    assert sink.rim_z == pytest.approx(0.90)
    assert sink.rim_z - sink.region.center[2] == pytest.approx(0.20 - BIN_FLOOR_HALF)


def test_a_put_into_a_deep_bin_lets_go_over_it_and_the_thing_falls_in():
    scene = _scene(HAMPER, "kitchen counter")
    result = run_plan(scene, f"go(kitchen counter), pick(cola can), go({HAMPER}), put(cola can), done()", seed=0)
    assert result.physical.success, result.physical.detail
    assert result.physical.final["cola can"]["location"] == HAMPER
    world = build_world(scene, seed=0)
    ctrl = Controller(world, world.physics())
    for step in (lambda: ctrl.go("kitchen counter"), lambda: ctrl.pick("cola can"), lambda: ctrl.go(HAMPER)):
        step()
    ctrl.put("cola can")
    ctrl.servo.wait(1.0)
    can = ctrl.physics.bind(world.objects["cola can"])
    # Let go with the beam over the rim, the can fell to the floor of the bin.
    assert float(can.xpos[2]) < 0.15
    assert read_state(world, ctrl.physics, ctrl.facts).location_of("cola can") == HAMPER


def test_what_lies_deeper_in_a_bin_than_the_hand_reaches_is_out_of_reach():
    scene = _scene(HAMPER, HAMPER)
    world = build_world(scene, seed=0)
    ctrl = Controller(world, world.physics())
    ctrl.go(HAMPER)
    before = np.array(ctrl.physics.data.qpos).copy()
    with pytest.raises(PrimitiveError) as err:
        ctrl.pick("cola can")
    assert err.value.reason == "out_of_reach"
    assert "below its rim (0.60 m)" in err.value.detail and "fingertips reach down to" in err.value.detail
    # Refused before the hand moved in: the robot is where the go left it.
    np.testing.assert_allclose(ctrl.physics.data.qpos, before, atol=1e-9)


def test_the_hand_takes_a_sponge_off_the_floor_of_a_sink():
    scene = _scene("sink", "sink", obj="sponge")
    world = build_world(scene, seed=0)
    ctrl = Controller(world, world.physics())
    ctrl.go("sink")
    # The beam stays over the rim: the sink's bowl is within the hand's reach below it.
    rim = world.places["sink"].rim_z
    assert rim - TIPS_DROP + BEAM_CLEARANCE + 0.02 < world.places["sink"].region.center[2]
    ctrl.pick("sponge")
    assert ctrl.holding == "sponge"


def test_a_pour_tips_the_container_in_place():
    scene = _scene(HAMPER, "kitchen counter")
    world = build_world(scene, seed=0)
    ctrl = Controller(world, world.physics())
    ctrl.go("kitchen counter")
    ctrl.pick("cola can")
    before = np.array(ctrl.physics.bind(world.robot.grip_site).xpos)
    ctrl.space.pitch_in_place(1.2)
    after = np.array(ctrl.physics.bind(world.robot.grip_site).xpos)
    # The hand swings HAND_REACH about the pitch axis; the base and the lift make it up.
    assert np.linalg.norm(after - before) < 0.02
    assert math.isclose(ctrl.servo.pose().pitch, 1.2, abs_tol=0.05)


def test_a_bookcase_set_for_its_tallest_book_leaves_the_hanging_hand_room_over_it():
    # Adjustable boards are set for the tallest thing on them and the hand over it: this hand's.
    scene = load_scenes("builtin").get("tidy_living_room")
    world = build_world(scene, seed=0)
    ctrl = Controller(world, world.physics())
    shelf = world.places["bookshelf"]
    room = shelf.ceiling_z - shelf.region.center[2]
    books = [o for o in scene.goal.contents["bookshelf"]]
    tallest = max(world.object_specs[b].extents[2] for b in books)
    assert room >= hanging_room(tallest) - 1e-6 and room >= TOP_DOWN_ROOM - 1e-6
    assert not any(ctrl.space.needs_level("bookshelf", b) for b in books)
    # Under a shelf lower than the hand needs over a thing, that thing is worked level.
    assert hanging_room(0.28) > hanging_room(0.0) == TOP_DOWN_ROOM
