"""Every scene compiles into a MuJoCo world that settles into its symbolic initial state."""

from __future__ import annotations

import itertools
import math
import warnings

import numpy as np
import pytest

from cando_sim.physics.judge import read_state
from cando_sim.physics.layout import footprints_overlap
from cando_sim.physics.robot import Robot, RobotPose
from cando_sim.physics.world import build_world

SETTLE_S = 1.0


@pytest.fixture(scope="module")
def all_scenes(release, builtin):
    return list(release.scenes) + list(builtin.scenes)


def settle(world, seed=None):
    physics = world.physics()
    world.run(physics, SETTLE_S)  # with the world's own fields (magnetic strips)
    return physics


def test_every_scene_settles_into_its_initial_state(all_scenes):
    mismatched, warned = {}, {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # catalogue fallbacks are counted elsewhere
        for scene in all_scenes:
            world = build_world(scene, seed=0)
            physics = settle(world)
            if any(w.number for w in physics.data.warning):
                warned[scene.id] = [int(w.number) for w in physics.data.warning]
            state = read_state(world, physics)
            for loc in scene.locations:
                if sorted(state.contents.get(loc, ())) != sorted(scene.initial.contents[loc]):
                    mismatched.setdefault(scene.id, {})[loc] = (state.contents.get(loc), scene.initial.contents[loc])
    assert warned == {}
    assert mismatched == {}, f"{len(mismatched)} scenes: {list(mismatched.items())[:3]}"


def test_places_never_overlap_and_face_the_centre(all_scenes):
    for scene in all_scenes:
        world = build_world(scene)
        for a, b in itertools.combinations(world.layout, 2):
            assert not footprints_overlap(a[1:], b[1:]), (scene.id, a[0], b[0])
        for _, placement, _ in world.layout:
            ax, ay, ayaw = placement.approach
            to_place = math.atan2(placement.center[1] - ay, placement.center[0] - ax)
            assert abs(math.remainder(to_place - ayaw, 2 * math.pi)) < 1e-6
            # The robot's stop is inside the ring, in the open middle.
            assert math.hypot(ax, ay) < world.ring_radius


def test_compiler_uses_radians_and_the_grasp_settings(release_by_id):
    world = build_world(release_by_id["cando/4"])
    assert world.root.compiler.angle == "radian"
    physics = world.physics()
    assert physics.model.opt.cone == 1  # elliptic
    assert physics.model.opt.impratio == 10


def test_same_seed_same_world_and_seeds_perturb(release_by_id):
    scene = release_by_id["cando/4"]
    a = settle(build_world(scene, seed=3)).data.qpos.copy()
    b = settle(build_world(scene, seed=3)).data.qpos.copy()
    c = settle(build_world(scene, seed=4)).data.qpos.copy()
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)


def test_unknown_names_fall_back_and_still_build(builtin):
    import dataclasses

    from cando_sim.scene import Goal, State

    base = next(s for s in builtin.scenes if s.id == "builtin/spill_cleanup")
    odd = dataclasses.replace(
        base,
        objects=base.objects + ("zorblax widget",),
        initial=State({**base.initial.contents, "user": ("zorblax widget",)}),
        goal=Goal({**base.goal.contents, "user": ("zorblax widget",)}),
    )
    with pytest.warns(UserWarning, match="zorblax widget"):
        world = build_world(odd)
    assert "zorblax widget" in world.fallbacks
    state = read_state(world, settle(world))
    assert state.contents["user"] == ("zorblax widget",)


@pytest.mark.parametrize("yaw", [0.0, 1.0, -2.5])
def test_analytic_kinematics_round_trip(yaw):
    target = np.array([1.2, -0.4, 0.8])
    pose = Robot.reach(target, yaw, standoff=0.5)
    assert isinstance(pose, RobotPose)
    np.testing.assert_allclose(Robot.forward(pose), target, atol=1e-9)


def test_revolved_things_are_drawn_as_their_profile_and_collide_as_a_cylinder(builtin):
    from cando_sim.physics.world import HIDDEN_GEOM_GROUP

    scene = next(s for s in builtin.scenes if s.id == "builtin/tallest_bottle")
    world = build_world(scene, seed=0)
    physics = world.physics()
    m = physics.model
    bottles = [o for o in world.objects if world.object_specs[o].shape == "revolve"]
    assert bottles
    for o in bottles:
        body = world.objects[o]
        shape = physics.bind(world.root.find("geom", f"{body.name}_geom"))
        look = physics.bind(world.root.find("geom", f"{body.name}_look"))
        # The cylinder collides and is hidden; the mesh is drawn and neither collides nor weighs.
        assert int(shape.group) == HIDDEN_GEOM_GROUP and int(shape.contype) != 0
        assert int(look.type) == 7 and int(look.group) <= 2  # mjGEOM_MESH
        assert int(look.contype) == 0 and int(look.conaffinity) == 0
        spec = world.object_specs[o]
        verts = m.mesh_vert[m.mesh_vertadr[look.dataid] : m.mesh_vertadr[look.dataid] + m.mesh_vertnum[look.dataid]]
        # The drawn solid is as tall as the spec, and narrower at the top than at its widest (a neck).
        assert np.ptp(verts[:, 2]) == pytest.approx(spec.extents[2], abs=1e-3)
        top = verts[verts[:, 2] > verts[:, 2].max() - 1e-6]
        assert np.hypot(top[:, 0], top[:, 1]).max() < np.hypot(verts[:, 0], verts[:, 1]).max()
    assert physics.bind(world.objects[bottles[0]]).mass > 0
