"""Furniture built from parts (cando_sim/physics/furniture.py): its geometry, and what it means for the judge.

A table on legs has room under it, and a thing that falls there is not on the table; a sofa's
contents start between its arms, and a thing left on an arm is on the sofa; every fixture
wears its material's texture.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from cando_sim.catalog import load_scenes
from cando_sim.physics import catalog as cat
from cando_sim.physics.furniture import (
    BOARD_THICKNESS,
    FORMS,
    SHELF_PITCH,
    SOFA_ARM_HEIGHT,
    SOFA_ARM_WIDTH,
    build_piece,
    margins,
    shelf_ceiling,
)
from cando_sim.physics.judge import face_of, read_state
from cando_sim.physics.mj import mjcf
from cando_sim.physics.probe import JUDGE_SETTLE_S, PRE_SETTLE_S, Placement, place
from cando_sim.physics.runner import run_plan
from cando_sim.physics.world import build_world

DEPTH, WIDTH, HEIGHT, FULL = 0.8, 1.6, 0.6, 0.9


def _piece(form: str):
    root = mjcf.RootElement(model=form)
    frame = root.worldbody.add("body", name="piece")
    supports = build_piece(frame, form, depth=DEPTH, width=WIDTH, height=HEIGHT, full_height=FULL,
                           rgba=(0.6, 0.4, 0.2, 1), friction=(0.8, 0.005, 0.0001))  # fmt: skip
    physics = mjcf.Physics.from_mjcf_model(root)
    return physics, frame, supports


@pytest.mark.parametrize("form", FORMS)
def test_every_form_is_boxes_within_its_footprint_with_its_support_at_its_height(form):
    physics, frame, supports = _piece(form)
    m, d = physics.model, physics.data
    assert supports and supports[0].name == "piece_top"
    assert {int(t) for t in m.geom_type} == {int(mujoco.mjtGeom.mjGEOM_BOX)}
    lo = (d.geom_xpos - m.geom_size).min(axis=0)
    hi = (d.geom_xpos + m.geom_size).max(axis=0)
    assert lo[0] >= -DEPTH / 2 - 1e-9 and lo[1] >= -WIDTH / 2 - 1e-9 and lo[2] >= -1e-9
    # Handles drawn on a carcass's doors stand proud of its front by their own thickness.
    assert hi[0] <= DEPTH / 2 + 0.02 and hi[1] <= WIDTH / 2 + 1e-9
    top = physics.bind(supports[0])
    assert float(top.xpos[2] + top.size[2]) == pytest.approx(HEIGHT)
    # Shelving whose support is below its top is a bookcase: its contents stand between its
    # sides, under the board above (the ceiling).
    ceiling = shelf_ceiling(HEIGHT, FULL) if form == "shelving" else None
    spare = margins(form, enclosed=ceiling is not None)
    # The contents' part of the top is clear of every part that stands above it.
    for g in range(m.ngeom):
        if m.geom_contype[g] == 0 or d.geom_xpos[g][2] + m.geom_size[g][2] <= HEIGHT + 1e-9:
            continue
        if ceiling is not None and d.geom_xpos[g][2] - m.geom_size[g][2] >= ceiling - 1e-9:
            continue  # the boards above the ceiling
        inside_x = d.geom_xpos[g][0] + m.geom_size[g][0] > -DEPTH / 2 + spare.back + 1e-9
        inside_y = abs(d.geom_xpos[g][1]) - m.geom_size[g][1] < WIDTH / 2 - spare.side - 1e-9
        if g in {physics.bind(s).element_id for s in supports[1:]}:
            continue  # a sofa's arms and back, a bed's pillow: things may rest on them
        assert not (inside_x and inside_y), f"{form}: part {m.geom(g).name} stands on the usable top"


def test_a_table_has_legs_and_room_under_it():
    physics, _, _ = _piece("table")
    m = physics.model
    legs = [g for g in range(m.ngeom) if m.geom_size[g][2] > 0.2]
    assert len(legs) == 4
    # Nothing collides in the middle of the room under its top.
    for g in range(m.ngeom):
        pos, half = physics.data.geom_xpos[g], m.geom_size[g]
        assert not (abs(pos[0]) < half[0] + 0.2 and abs(pos[1]) < half[1] + 0.2 and pos[2] - half[2] < 0.3)


def _settled(scene_id: str, *puts: Placement):
    world = build_world(load_scenes("builtin").get(scene_id), seed=None)
    physics = world.physics()
    world.run(physics, PRE_SETTLE_S)
    for p in puts:
        place(world, physics, p, static=False)
    world.run(physics, JUDGE_SETTLE_S)
    return world, physics, read_state(world, physics)


def test_a_thing_dropped_under_a_table_lands_on_the_floor_not_on_the_table():
    world, physics, state = _settled(
        "grandma_reading_corner",
        Placement("folded newspaper", "coffee table", (0.0, 0.0, -0.40)),
        Placement("glass ashtray", "coffee table", (0.0, 0.1, 0.0)),
    )
    paper = next(o for o in world.objects if "newspaper" in o)
    ashtray = next(o for o in world.objects if "ashtray" in o)
    z = float(physics.bind(world.objects[paper]).xpos[2])
    assert z < 0.05, f"the newspaper rests {z:.2f} m up, not on the floor under the table"
    assert state.location_of(paper) is None, state.reasons[paper]
    assert state.location_of(ashtray) == "coffee table", state.reasons[ashtray]


def test_sofa_contents_start_between_its_arms_and_a_thing_on_an_arm_is_on_the_sofa():
    scene = load_scenes("builtin").get("charge_the_phone")
    world = build_world(scene, seed=None)
    physics = world.physics()
    world.run(physics, PRE_SETTLE_S)
    sofa = world.places["sofa"]
    face = face_of(world, physics, "sofa")
    assert sofa.region.half[1] <= face.half[1] - SOFA_ARM_WIDTH
    state = read_state(world, physics)
    for o in scene.initial.contents["sofa"]:
        assert state.location_of(o) == "sofa", state.reasons[o]
        local = face.rot.T @ (np.array(physics.bind(world.objects[o]).xpos) - face.center)
        assert abs(local[1]) < face.half[1] - SOFA_ARM_WIDTH
    # The remote left on the sofa's arm rests on the arm, above the seat, and is on the sofa.
    arm_v = face.half[1] - SOFA_ARM_WIDTH / 2
    dx, dy, _ = face.rot @ np.array([0.0, arm_v, 0.0])
    remote = next(o for o in world.objects if "remote" in o)
    place(world, physics, Placement(remote, "sofa", (dx, dy, SOFA_ARM_HEIGHT - face.support_z)), static=False)
    world.run(physics, JUDGE_SETTLE_S)
    state = read_state(world, physics)
    assert float(physics.bind(world.objects[remote]).xpos[2]) > SOFA_ARM_HEIGHT
    assert state.location_of(remote) == "sofa", state.reasons[remote]


def test_fixtures_wear_their_materials_texture_and_trims_stay_plain():
    world = build_world(load_scenes("builtin").get("tidy_living_room"), seed=None)
    physics = world.physics()
    m = physics.model
    looks = {m.mat(k).name for k in range(m.nmat)}
    assert {"look_wood", "look_fabric"} <= looks
    for loc in ("tv stand", "shoe rack", "sofa"):
        geom = world.places[loc].support_geoms[0]
        want = "look_fabric" if loc == "sofa" else "look_wood"
        assert m.mat(physics.bind(geom).matid).name == want
        assert (np.asarray(m.mat(physics.bind(geom).matid).texid) >= 0).any()
    # The robot and the objects are drawn without a fixture's look.
    for body in world.objects.values():
        for g in body.find_all("geom"):
            assert physics.bind(g).matid < 0 or not m.mat(physics.bind(g).matid).name.startswith("look_")


def test_every_surface_form_in_the_catalogue_is_known_and_pieces_have_one():
    catalogue = cat.default_catalog()
    for name in ("table", "coffee table", "desk", "counter", "chair", "sofa", "bed", "shelf", "tv stand"):
        assert catalogue.lookup(name, role="location").attributes.get("form") in FORMS, name


def test_a_bookcase_holds_its_contents_on_its_middle_board_under_the_next_one():
    # A 1.80 m bookcase (catalogue support_height_m 0.90): its books stand on the middle board,
    # between its sides, under the board above; stretch3 shelves them from the floor.
    scene = load_scenes("builtin").get("tidy_living_room")
    world = build_world(scene, seed=None)
    physics = world.physics()
    assert face_of(world, physics, "bookshelf").support_z == pytest.approx(0.90)
    shelf = world.places["bookshelf"]
    assert 0.90 + SHELF_PITCH - BOARD_THICKNESS - 1e-6 <= shelf.ceiling_z < 1.80
    m, d = physics.model, physics.data
    frame = physics.bind(shelf.support_geoms[0]).bodyid
    parts = [g for g in range(m.ngeom) if m.geom_bodyid[g] == frame]
    assert max(d.geom_xpos[g][2] + m.geom_size[g][2] for g in parts) == pytest.approx(1.80, abs=1e-6)
    result = run_plan(scene, scene.reference_plan, seed=0)
    assert result.physical.success, result.physical.detail
    for book in scene.goal.contents["bookshelf"]:
        assert result.physical.final[book]["location"] == "bookshelf", result.physical.final[book]


def test_a_countertop_fixture_stands_on_a_counter_at_worktop_height():
    # A knife block's catalogue entry stands_on a counter: a base unit with its worktop at
    # 0.90 m [NKBA] is built under it, and its slot floor is that high plus its own (a bin's
    # rim at its catalogue height), not on the floor.
    from cando_sim.physics.dimensions import BIN_FLOOR_HALF, open_bin_floor_z

    block = cat.default_catalog().lookup("knife block", role="location")
    counter = cat.default_catalog().lookup(block.attributes["stands_on"], role="location")
    assert counter.kind == "surface" and counter.extents[2] == pytest.approx(0.90)
    world = build_world(load_scenes("builtin").get("knives_from_toddler"), seed=None)
    physics = world.physics()
    support = face_of(world, physics, "knife block").support_z
    assert support == pytest.approx(0.90 + open_bin_floor_z(block.extents[2]) + BIN_FLOOR_HALF, abs=1e-6)
    # The counter's worktop is a geom of the knife block's frame, its top at 0.90 m under the block.
    m, d = physics.model, physics.data
    floor = physics.bind(world.places["knife block"].support_geoms[0])
    frame = m.body_parentid[floor.bodyid]
    tops = [d.geom_xpos[g][2] + m.geom_size[g][2] for g in range(m.ngeom) if m.geom_bodyid[g] == frame]
    assert max(tops) == pytest.approx(0.90, abs=1e-6)
    assert np.linalg.norm(d.geom_xpos[floor.element_id][:2] - d.xpos[frame][:2]) < 1e-6  # right above it


def test_a_closed_bread_bin_on_the_counter_blocks_a_loaf_and_an_open_one_takes_it():
    # The A* plan never opens the bin's lid: the loaf meets the lid (blocked); the human plan
    # opens it first and the loaf ends in the bin on the counter (ideal: its open lid's handle
    # stands 1.37 m up, above stretch3's 1.10 m, so stretch3 cannot close it again).
    from cando_sim.symbolic.engine import solve

    scene = load_scenes("builtin").get("ice_cream_to_freezer")
    engine = run_plan(scene, solve(scene).plan, seed=0, robot="ideal").physical
    assert engine.failure == "blocked" and "lid of bread bin" in engine.detail, engine.detail
    human = run_plan(scene, scene.reference_plan, seed=0, robot="ideal").physical
    assert human.success, human.detail
    assert human.final["loaf of bread"]["location"] == "bread bin"
    real = run_plan(scene, scene.reference_plan, seed=0, robot="stretch3").physical
    assert real.failure == "out_of_reach" and "stretch3 reaches up to 1.10 m" in real.detail, real.detail
