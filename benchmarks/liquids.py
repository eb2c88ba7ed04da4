"""The cost of liquids: scenes with liquids beside liquid-free ones, and where a pour's cost goes.

Prints, in one run on one machine:
  * simulated seconds per wall second of bare ``mujoco.mj_step`` on a resting world (the
    robot idle at home, after the objects settle) for scenes whose liquid is in a vessel, its
    spheres parked and asleep until it pours (``builtin/frying_oil_disposal``: oil in a pan;
    ``builtin/water_the_fern``: water in a can), one whose liquid is a spill of pieces (``builtin/spill_cleanup``) and a
    liquid-free one (``builtin/sort_blocks_by_color``);
  * where a pour's cost goes: the pour verb alone, the pan's oil tipped into the tin (the
    spheres running out, falling, landing, piling in the tin), simulated seconds per wall
    second and MuJoCo's own timers per stage (collision, constraint solve, ...), as built and
    with one change at a time: no contacts between spheres, sliding friction on the spheres
    (condim 3), more solver iterations, pyramidal cones; and where the oil went each time;
  * whole reference plans run as primitives (``run_plan``: simulated time of the run over its
    wall time, world build included), liquid scenes beside liquid-free ones;
  * for the pour scene, the primitives' steps/s against bare ``mj_step`` replaying the same
    controls and the liquids' flow (:func:`benchmarks.physics.primitive_speed`; target at least 85 %).

Before and after (the bookkeeping liquids this replaced) in one run: ``python
benchmarks/physics.py --skip-sweep --scene builtin/frying_oil_disposal --baseline REV``.
Benchmarks print; they never assert.

Usage: python benchmarks/liquids.py [--steps N] [--skip-plans]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
import warnings

import mujoco

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from cando_sim.builtin import load_builtin  # noqa: E402
from cando_sim.physics import liquids as liq  # noqa: E402
from cando_sim.physics.catalog import CatalogWarning  # noqa: E402
from cando_sim.physics.primitives import Controller, PrimitiveError  # noqa: E402
from cando_sim.physics.runner import START_SETTLE_S, run_plan  # noqa: E402
from cando_sim.physics.world import build_world  # noqa: E402

#: The scenes compared: spheres in a pan, spheres in a can, a spill of pieces, no liquid.
POUR_SCENE, CAN_SCENE, SPILL_SCENE, DRY_SCENE = (
    "builtin/frying_oil_disposal",
    "builtin/water_the_fern",
    "builtin/spill_cleanup",
    "builtin/sort_blocks_by_color",
)
#: Reference plans run whole, with the robot profile each needs (the fern's full can is
#: over Stretch 3's 2 kg payload).
PLAN_SCENES = (
    (POUR_SCENE, None),
    (CAN_SCENE, "ideal"),
    (SPILL_SCENE, None),
    (DRY_SCENE, None),
    ("builtin/hand_me_scissors", None),
)


def _stages(data) -> dict[str, float]:
    """Milliseconds per step by MuJoCo stage since the timers were last cleared."""
    out = {}
    for name in ("COL_BROAD", "COL_NARROW", "POS_MAKE", "CONSTRAINT", "STEP"):
        timer = data.timer[getattr(mujoco.mjtTimer, f"mjTIMER_{name}").value]
        out[name.lower()] = 1e3 * timer.duration / max(1, timer.number)
    return out


def _clear(data) -> None:
    for t in data.timer:
        t.duration, t.number = 0.0, 0


def _resting(world, steps: int) -> float:
    """Simulated s per wall s of bare mj_step with the robot idle, after the objects settle."""
    physics = world.physics()
    model, data = physics.model.ptr, physics.data.ptr
    mujoco.mj_step(model, data, round(START_SETTLE_S / model.opt.timestep))
    start = time.perf_counter()
    mujoco.mj_step(model, data, steps)
    return steps * model.opt.timestep / (time.perf_counter() - start)


def _spheres(world, physics) -> list[int]:
    return [int(physics.bind(g).element_id) for x in world.liquid_particles.values() for g in x.geoms]


def _no_pairs(world, physics):
    for g in _spheres(world, physics):
        physics.model.geom_conaffinity[g] = 1  # the world only, not each other


def _condim3(world, physics):
    for g in _spheres(world, physics):
        physics.model.geom_condim[g] = 3


def _iterations(world, physics):
    physics.model.opt.iterations = 4 * physics.model.opt.iterations


def _pyramidal(world, physics):
    physics.model.opt.cone = mujoco.mjtCone.mjCONE_PYRAMIDAL.value


VARIANTS = (
    ("as built", None),
    ("no sphere-sphere contacts", _no_pairs),
    ("condim 3 (sliding friction)", _condim3),
    ("4x solver iterations", _iterations),
    ("pyramidal cones", _pyramidal),
)


def _pour_cost(scene, change) -> tuple[float, dict, str]:
    """(sim s per wall s, ms per step by MuJoCo stage, where the oil went) of the pour verb alone:
    the pan picked up and carried to the tin first, then ``change``, then ``pour``."""
    world = build_world(scene, seed=0)
    ctrl = Controller(world, world.physics())
    ctrl.wait(1.0)
    ctrl.go("frying pan")
    ctrl.pick("frying pan")
    ctrl.go("empty steel tin")
    if change is not None:
        change(world, ctrl.physics)
    data = ctrl.physics.data.ptr
    _clear(data)
    t0, start = ctrl.sim_time, time.perf_counter()
    try:
        ctrl.pour("empty steel tin")
        outcome = "poured"
    except PrimitiveError as e:
        outcome = e.reason
    wall = time.perf_counter() - start
    oil = liq.liquid_fractions(world, ctrl.physics, ctrl.facts)["used frying oil"]
    return (ctrl.sim_time - t0) / wall, _stages(data), f"{outcome}: tin {oil.get('empty steel tin', 0.0):.0%}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=2000, help="bare mj_step calls per measurement")
    ap.add_argument("--skip-plans", action="store_true", help="no whole plans, no primitives ratio")
    args = ap.parse_args()
    warnings.simplefilter("ignore", CatalogWarning)
    scenes = {s.id: s for s in load_builtin().scenes}

    print("Resting worlds (robot idle at home), bare mj_step:")
    print(f"  {'scene':34s} {'spheres':>7s} {'pieces':>6s} {'sim s/wall s':>12s}")
    for sid in (POUR_SCENE, CAN_SCENE, SPILL_SCENE, DRY_SCENE):
        world = build_world(scenes[sid], seed=0)
        spheres = sum(x.count for x in world.liquid_particles.values())
        pieces = sum(x.count for x in world.spills.values())
        print(f"  {sid:34s} {spheres:7d} {pieces:6d} {_resting(world, args.steps):12.1f}")

    print(f"\nWhere a pour's cost goes ({POUR_SCENE}: the pour verb alone, the pan's oil into the tin; "
          "ms per step by MuJoCo stage):")  # fmt: skip
    print(f"  {'variant':28s} {'sim s/wall s':>12s} " + " ".join(f"{k:>10s}" for k in
          ("col_broad", "col_narrow", "pos_make", "constraint", "step")) + "  outcome")  # fmt: skip
    for label, change in VARIANTS:
        speed, stages, outcome = _pour_cost(scenes[POUR_SCENE], change)
        print(f"  {label:28s} {speed:12.1f} " + " ".join(f"{v:10.4f}" for v in stages.values()) + f"  {outcome}")

    if args.skip_plans:
        return
    print("\nReference plans run as primitives (run_plan, world build included):")
    print(f"  {'scene':34s} {'robot':>8s} {'ok':>4s} {'sim s':>7s} {'wall s':>7s} {'sim s/wall s':>12s}")
    for sid, robot in PLAN_SCENES:
        scene = scenes[sid]
        start = time.perf_counter()
        result = run_plan(scene, scene.reference_plan, seed=0, robot=robot)
        wall = time.perf_counter() - start
        p = result.physical
        print(f"  {sid:34s} {robot or 'stretch3':>8s} {'yes' if p.success else 'no':>4s} {p.sim_time_s:7.1f} "
              f"{wall:7.1f} {p.sim_time_s / wall:12.1f}")  # fmt: skip

    from physics import primitive_speed

    scene = scenes[POUR_SCENE]
    out = primitive_speed(scene, scene.reference_plan)
    prim = out["steps"] / out["wall_s"]
    bare = out["steps"] / out["replay_wall_s"]
    print(f"\nPrimitives vs bare mj_step on {POUR_SCENE}'s own trajectory: {prim:.0f} vs {bare:.0f} steps/s, "
          f"ratio {prim / bare:.0%} (target 85%); replay reproduced the run: {out['replay_same']}")  # fmt: skip
    print(f"  where the liquid ended: {out['result'].physical.liquids}")


if __name__ == "__main__":
    main()
