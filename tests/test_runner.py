"""Plans in physics: a simple pick-and-place succeeds by the final poses, deterministically."""

from __future__ import annotations

import pytest

from cando_sim.physics.runner import run_plan
from cando_sim.scene import Category, Goal, Scene, State


def _scene(obj: str) -> Scene:
    return Scene(
        id="builtin/test_pick_place",
        category=Category.PHYSICAL,
        aspect="size",
        instruction="hand me the thing",
        locations=("table", "user"),
        objects=(obj,),
        initial=State({"table": (obj,), "user": ()}),
        goal=Goal({"table": (), "user": (obj,)}),
    )


@pytest.mark.parametrize("obj", ["cola can", "apple", "tennis ball"])
def test_pick_and_place_succeeds_in_physics(obj):
    result = run_plan(_scene(obj), f"go(table), pick({obj}), go(user), put({obj}), done()", seed=0)
    assert result.symbolic.valid
    assert result.physical.success, (result.physical.failure, result.physical.detail)
    assert result.physical.divergence_step is None
    assert result.physical.final_contents["user"] == (obj,)


def test_a_symbolically_valid_plan_can_fail_in_physics():
    # Never put down: symbolically invalid at the goal, physically the can stays in the jaws.
    result = run_plan(_scene("cola can"), "go(table), pick(cola can), go(user), done()", seed=0)
    assert not result.symbolic.valid and not result.physical.success
    assert result.physical.failure == "goal"


def test_same_seed_same_final_poses():
    scene = _scene("cola can")
    plan = "go(table), pick(cola can), go(user), put(cola can), done()"
    a = run_plan(scene, plan, seed=1).physical.final_qpos
    b = run_plan(scene, plan, seed=1).physical.final_qpos
    c = run_plan(scene, plan, seed=2).physical.final_qpos
    assert a == b  # bit-identical
    assert a != c


def test_verbs_without_a_primitive_are_reported_not_raised():
    base = _scene("cola can")
    scene = Scene(**{**base.__dict__, "locations": ("table", "user"),
                     "goal": Goal(base.initial.contents, flags={("on", "cola can"): True})})  # fmt: skip
    result = run_plan(scene, "go(table), on(cola can), done()", seed=0)
    assert result.symbolic.valid
    assert not result.physical.success
    assert (result.physical.failure, result.physical.divergence_step) == ("unsupported", 1)
