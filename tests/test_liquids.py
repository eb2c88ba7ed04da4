"""Liquids as particles: how many, where they end after a pour or a wipe, and what cannot pour.

Each world runs one short sequence of verbs in a module-scoped fixture (as
``test_primitives`` does), with the ``ideal`` robot: the can of ``water_the_fern`` stands
above Stretch 3's reach, and the verbs, not the robot's limits, are tested here.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cando_sim.builtin import load_builtin
from cando_sim.physics import liquids as liq
from cando_sim.physics.facts import WorldFacts
from cando_sim.physics.judge import read_state
from cando_sim.physics.primitives import Controller, PrimitiveError
from cando_sim.physics.verbs import pouring
from cando_sim.physics.verbs.pouring import POUR_MAX_SPILLED, POUR_MIN_IN_TARGET
from cando_sim.physics.world import build_world
from cando_sim.scene import Category, Goal, Scene, State


def _builtin(name: str) -> Scene:
    return next(s for s in load_builtin().scenes if s.id == f"builtin/{name}")


def _controller(scene: Scene) -> Controller:
    world = build_world(scene, seed=0, robot="ideal")
    ctrl = Controller(world, world.physics())
    ctrl.wait(1.0)
    return ctrl


def _scene(objs: tuple[str, ...]) -> Scene:
    return Scene(
        id="builtin/test_liquids",
        category=Category.COMMONSENSE,
        aspect="functionality",
        instruction="water the plant",
        locations=("table", "user"),
        objects=objs,
        initial=State({"table": objs, "user": ()}),
        goal=Goal({"table": objs, "user": ()}),
    )


def _sums_to_one(fractions: dict) -> bool:
    return all(math.isclose(sum(f.values()), 1.0, abs_tol=1e-3) for f in fractions.values())


# -- counts -----------------------------------------------------------------------------
def test_particle_count_follows_the_volume_and_the_cap_grows_the_particles():
    one = 4 / 3 * math.pi * liq.PARTICLE_RADIUS_M**3
    small = 20 * one / (liq.FILL_FRACTION * liq.PACKING_FRACTION)  # 20 spheres' worth
    assert liq.particle_count(small) == (20, liq.PARTICLE_RADIUS_M)
    n, r = liq.particle_count(100 * small)  # past the cap: as many litres in larger spheres
    assert n == liq.MAX_PARTICLES and r > liq.PARTICLE_RADIUS_M
    assert math.isclose(n * r**3, 2000 * liq.PARTICLE_RADIUS_M**3, rel_tol=1e-6)


def test_a_catalogue_filled_vessel_holds_its_volume_of_water_and_weighs_it_and_a_spill_is_a_patch():
    world = build_world(_builtin("water_the_fern"), seed=0, robot="ideal")
    (name,) = world.liquid_particles
    water = world.liquid_particles[name]
    spec = world.object_specs["green watering can"]
    inside = liq.vessel_inside(spec)
    n, r = liq.particle_count(inside.volume())
    assert water.start == "green watering can" and water.radius == r and water.count == n
    assert water.volume == pytest.approx(inside.volume() * liq.FILL_FRACTION)
    # In its source the water is a volume, not spheres: the can's body weighs it, and every
    # sphere waits parked, weightless and out of the scene, until the water runs over the rim.
    physics = world.physics()
    can = physics.bind(world.objects["green watering can"])
    assert float(can.mass) == pytest.approx(spec.mass_kg() + liq.LIQUID_DENSITY * water.volume, rel=1e-6)
    assert liq.emitted(world, physics, name) == 0 and len(liq.positions(world, physics, name)) == 0
    assert all(float(physics.bind(b).xpos[2]) > liq.PARK_Z - 0.01 for b in water.bodies)
    assert all(float(physics.bind(b).gravcomp) == 1.0 for b in water.bodies)
    assert water.rgba[:3] == pytest.approx((0.80, 0.90, 1.0))  # the catalogue's water
    spill_world = build_world(_builtin("spill_cleanup"), seed=0)
    spill = spill_world.spills["juice"]
    assert "juice" not in spill_world.liquid_particles  # a film on the counter, not spheres
    assert spill.start == "counter" and spill.count > 20
    fractions = liq.liquid_fractions(world, physics, WorldFacts.initial(world))
    assert fractions == {name: {"green watering can": 1.0}}


def test_a_vessel_knocked_on_its_side_spills_and_a_reset_fills_it_again():
    """No verb: the can is laid on its side by hand, and its water runs out over the rim."""
    world = build_world(_builtin("water_the_fern"), seed=0, robot="ideal")
    physics = world.physics()
    (name,) = world.liquid_particles
    can = physics.bind(world.objects["green watering can"])
    full = float(can.mass)
    joint = physics.bind(world.objects["green watering can"].find_all("joint")[0])
    q = np.array(physics.data.qpos[int(joint.qposadr) : int(joint.qposadr) + 7])
    q[3:] = (math.cos(math.radians(50)), math.sin(math.radians(50)), 0.0, 0.0)  # 100 degrees about x
    physics.data.qpos[int(joint.qposadr) : int(joint.qposadr) + 7] = q
    physics.forward()
    world.run(physics, 1.5)
    assert liq.emitted(world, physics, name) > 0
    fractions = liq.liquid_fractions(world, physics, WorldFacts.initial(world))
    assert fractions[name].get("green watering can", 0.0) < 1.0 and _sums_to_one(fractions)
    assert float(can.mass) < full  # the water that left no longer weighs on the can
    world.reset(physics)
    assert liq.emitted(world, physics, name) == 0 and float(can.mass) == pytest.approx(full)
    assert liq.liquid_fractions(world, physics, WorldFacts.initial(world))[name] == {"green watering can": 1.0}


# -- pour -------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def fern():
    """The watering can poured over the fern, as the verb aims it."""
    ctrl = _controller(_builtin("water_the_fern"))
    ctrl.go("back door shelf")
    ctrl.pick("green watering can")
    ctrl.go("windowsill")
    ctrl.pour("potted fern")
    return ctrl, liq.liquid_fractions(ctrl.world, ctrl.physics, ctrl.facts)


def test_a_pour_lands_the_water_in_the_target_and_fills_it(fern):
    ctrl, fractions = fern
    (water,) = fractions.values()
    poured = 1.0 - water.get("green watering can", 0.0)
    assert poured > 0.2
    assert water["potted fern"] >= POUR_MIN_IN_TARGET * poured
    spilled = sum(f for h, f in water.items() if h not in ("potted fern", "green watering can"))
    assert spilled <= POUR_MAX_SPILLED * poured
    assert ctrl.facts.filled == {"potted fern"}
    assert read_state(ctrl.world, ctrl.physics, ctrl.facts).held == "green watering can"
    assert _sums_to_one(fractions)


def test_a_pour_far_off_the_target_spills_and_says_how_much():
    ctrl = _controller(_builtin("water_the_fern"))
    ctrl.go("back door shelf")
    ctrl.pick("green watering can")
    ctrl.go("windowsill")
    with pytest.raises(PrimitiveError) as err:
        pouring.pour(ctrl, "potted fern", aim_offset=0.35)  # held too far off
    assert err.value.reason == "spilled" and "spilled" in err.value.detail and "%" in err.value.detail
    (water,) = liq.liquid_fractions(ctrl.world, ctrl.physics, ctrl.facts).values()
    assert water.get("potted fern", 0.0) < POUR_MIN_IN_TARGET
    assert "potted fern" not in ctrl.facts.filled


@pytest.mark.parametrize("tool", ["spray bottle", "sponge"])
def test_a_pour_with_a_thing_that_holds_no_liquid_fails_with_no_liquid(tool):
    ctrl = _controller(_scene((tool, "potted fern")))
    ctrl.go("table")
    ctrl.pick(tool)
    t = ctrl.sim_time
    with pytest.raises(PrimitiveError) as err:
        ctrl.pour("potted fern")
    assert err.value.reason == "no_liquid" and tool in err.value.detail
    assert ctrl.sim_time == t  # nothing moved
    assert "potted fern" not in ctrl.facts.filled
