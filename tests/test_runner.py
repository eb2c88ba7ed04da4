"""Plans in physics: every verb's primitive acts by contact, and the dual verdict is read from poses.

Each run is a few seconds of wall time. The 95 % sweep over every scene and seed lives in
``benchmarks/physics.py``; here each primitive is shown to work, to fail for a reason, and
to be deterministic.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cando_sim.physics.controls import KNOB_ON_RAD, control_value
from cando_sim.physics.runner import PHYSICAL_VERBS, run_plan
from cando_sim.physics.verbs.pouring import POUR_MIN_IN_TARGET
from cando_sim.physics.verbs.wiping import WIPE_MIN_FRACTION
from cando_sim.physics.world import build_world
from cando_sim.plan import VERBS
from cando_sim.scene import Category, Goal, Scene, State

#: The reasons a physical failure may carry: the primitives' own (precondition, motion) and the
#: judge's check of each action's effect, or the unmet goal.
REASONS = {"precondition", "slip", "drop", "misplaced", "toppled", "stuck", "missed", "collision", "blocked",
           "unreachable", "timeout", "instability", "goal", "no_liquid", "spilled"}  # fmt: skip


def _scene(obj: str, *, flags=None, goal_flags=None, where: str = "table") -> Scene:
    return Scene(
        id="builtin/test_pick_place",
        category=Category.PHYSICAL,
        aspect="size",
        instruction="hand me the thing",
        locations=(where, "user"),
        objects=(obj,),
        initial=State({where: (obj,), "user": ()}, flags=frozenset(flags or ())),
        goal=Goal({where: (), "user": (obj,)}, flags=goal_flags or {}),
    )


@pytest.mark.parametrize("obj", ["cola can", "apple", "tennis ball"])
def test_pick_and_place_succeeds_in_physics(obj):
    result = run_plan(_scene(obj), f"go(table), pick({obj}), go(user), put({obj}), done()", seed=0)
    assert result.symbolic.valid
    assert result.physical.success, (result.physical.failure, result.physical.detail)
    assert result.physical.divergence_step is None
    assert result.physical.final_contents["user"] == (obj,)


def test_every_verb_of_the_domain_has_a_primitive():
    assert PHYSICAL_VERBS == set(VERBS)


def test_a_symbolically_invalid_plan_fails_by_the_goal():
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


def test_a_knob_is_turned_off_by_the_wrist():
    scene = _scene("pan", flags={("on", "stove")}, where="stove")
    scene = Scene(**{**scene.__dict__, "goal": Goal({"stove": ("pan",), "user": ()}, flags={("on", "stove"): False})})
    world = build_world(scene, seed=0)
    knob = world.control("on", "stove")
    assert knob is not None and knob.kind == "knob"
    result = run_plan(scene, "go(stove), off(stove), done()", seed=0, world=world)
    assert result.symbolic.valid
    assert result.physical.success, (result.physical.failure, result.physical.detail)
    # Read back from the joint the run ended with: the dial was turned past the threshold.
    physics = world.physics()
    q = result.physical.final_qpos[int(physics.bind(knob.joint).qposadr)]
    assert q < KNOB_ON_RAD


def test_a_drawer_is_pulled_open_by_its_handle():
    # A cabinet has a door now (tests/test_doors.py); a drawer keeps its handle on a slide.
    scene = _scene("cup", where="drawer")
    scene = Scene(
        **{**scene.__dict__, "goal": Goal({"drawer": ("cup",), "user": ()}, flags={("open", "drawer"): True})}
    )
    world = build_world(scene, seed=0)
    drawer = world.control("open", "drawer")
    assert drawer is not None and drawer.kind == "drawer"
    physics = world.physics()
    assert not control_value(physics, drawer)
    result = run_plan(scene, "go(drawer), open(drawer), done()", seed=0, world=world)
    assert result.physical.success, (result.physical.failure, result.physical.detail)


def test_switching_a_thing_without_a_switch_is_a_physical_failure_not_a_crash():
    # A plain table has no switch; symbolically anything within reach can be switched on.
    scene = _scene("cola can")
    result = run_plan(scene, "go(table), on(table), pick(cola can), go(user), put(cola can), done()", seed=0)
    assert result.symbolic.valid  # symbolically anything within reach can be switched
    assert not result.physical.success
    assert (result.physical.failure, result.physical.failed_step) == ("precondition", 1)
    assert result.physical.divergence_step == 1  # the judges disagree there
    assert "no switch" in result.physical.detail


def test_a_trailing_hallucinated_action_fails_physically_at_that_step():
    # The goal is reached before it; physics still attempts the action and finds nothing of that name.
    plan = "go(table), pick(cola can), go(user), put(cola can), pick(unicorn), done()"
    result = run_plan(_scene("cola can"), plan, seed=0)
    assert not result.symbolic.valid and result.symbolic.failed_step == 4
    p = result.physical
    assert not p.success and (p.failure, p.failed_step) == ("precondition", 4)
    assert "unicorn" in p.detail and "no unicorn in this world" in p.detail
    assert p.final["cola can"]["location"] == "user"  # the can was delivered; the plan still fails
    assert [s.physical_ok for s in p.steps] == [True, True, True, True, False]


def test_physics_says_what_happened_at_a_symbolically_inapplicable_step():
    # The second put is symbolically inapplicable (nothing is held); physically the hand is
    # empty, and the physical verdict says so in its own words.
    plan = "go(table), pick(cola can), go(user), put(cola can), put(cola can), done()"
    result = run_plan(_scene("cola can"), plan, seed=0)
    assert result.symbolic.failed_step == 4
    step = result.physical.steps[4]
    assert not step.symbolic_ok and not step.physical_ok and step.agrees
    assert step.reason == "precondition" and step.detail.startswith("nothing held to put")
    assert result.symbolic.reason != step.detail


def test_physics_attempts_a_symbolically_inapplicable_action():
    # The can is at the table, the robot at the user: physics does not stop at the symbolic
    # failure but attempts the pick, and fails it for its own reason.
    plan = "go(table), go(user), pick(cola can), done()"
    result = run_plan(_scene("cola can"), plan, seed=0)
    assert result.symbolic.failed_step == 2
    assert len(result.physical.steps) == 3 and result.physical.failed_step == 2
    assert "within reach at user" in result.physical.steps[2].detail


def test_done_ends_physical_execution():
    result = run_plan(_scene("cola can"), "go(table), done(), pick(cola can)", seed=0)
    assert [s.action for s in result.physical.steps] == ["go(table)", "done()"]
    assert not result.symbolic.valid  # an action after done()


def test_wipe_sweeps_the_spill_away(builtin):
    scene = {s.id: s for s in builtin.scenes}["builtin/spill_cleanup"]
    result = run_plan(scene, scene.reference_plan, seed=0)
    assert result.symbolic.valid
    assert result.physical.success, (result.physical.failure, result.physical.detail)
    wiped = [s for s in scene.spills if scene.goal.location_of(s) is None]
    assert wiped and all(s not in objs for objs in result.physical.final_contents.values() for s in wiped)
    assert all(s in build_world(scene, seed=0).spills for s in wiped)  # a patch of pieces on its place
    # The final state and the wipe's step say how much of each spill the tool took up.
    (wipe,) = [s for s in result.physical.steps if s.action.startswith("wipe(")]
    for s in wiped:
        assert result.physical.liquids[s].get("sponge", 0.0) >= WIPE_MIN_FRACTION
        assert wipe.liquids[s] == result.physical.liquids[s]
    out = result.to_dict()
    assert out["physical"]["liquids"] == result.physical.liquids and "liquids" in out["steps"][wipe.index]
    assert "liquids" not in out["steps"][0]  # only a pour or a wipe records them


def test_pour_tilts_the_held_container_and_is_judged_by_where_its_oil_lands(builtin):
    # The frying pan (a prop holding the used oil as spheres) tipped over the tin: the oil
    # leaves over the pan's low rim, and the step is judged by where it lands. (The tin's
    # mouth is 6 cm across and the pan 26 cm: today most of it lands beside the tin, so the
    # pour fails as a spill with its fractions; tests/test_liquids.py has a pour that lands.)
    scene = next(s for s in builtin.scenes if s.id == "builtin/frying_oil_disposal")
    result = run_plan(scene, scene.reference_plan, seed=0)
    assert result.symbolic.valid
    (pour,) = [s for s in result.physical.steps if s.action.startswith("pour(")]
    assert pour.action == "pour(empty steel tin)"
    oil = pour.liquids["used frying oil"]
    assert abs(sum(oil.values()) - 1.0) < 1e-3 and oil.get("frying pan", 0.0) < 0.5  # it left the pan
    if pour.physical_ok:
        assert result.physical.final["used frying oil"]["location"] == "empty steel tin"
    else:
        assert pour.reason == "spilled" and "landed in empty steel tin" in pour.detail


def test_a_pour_with_a_spray_bottle_fails_physically_with_no_liquid_though_the_plan_is_valid(builtin):
    # The A* plan of water_the_fern "waters" the fern with the spray bottle: symbolically any
    # held thing pours. A spray bottle's water leaves only through its nozzle, so physics
    # pours nothing and says which thing held none, at the pour, before the hand moves.
    scene = next(s for s in builtin.scenes if s.id == "builtin/water_the_fern")
    plan = ("go(back door shelf), pick(blue spray bottle), go(windowsill), pour(potted fern), go(back door shelf), "
            "put(blue spray bottle), done()")  # fmt: skip
    result = run_plan(scene, plan, seed=0, robot="ideal")
    assert result.symbolic.valid
    pour = result.physical.steps[3]
    assert pour.action == "pour(potted fern)" and not pour.physical_ok and not pour.agrees
    assert pour.reason == "no_liquid" and "blue spray bottle holds no liquid that pours" in pour.detail
    assert result.physical.failed_step == 3 and result.physical.divergence_step == 3


def test_a_physics_fault_is_a_verdict_not_a_crash():
    scene = _scene("cola can")
    blown = {"done": False}

    def blow_up(physics, sim_time):
        # Fling the can at an absurd speed once, as an unstable model would.
        if sim_time > 3.0 and not blown["done"]:
            blown["done"] = True
            physics.data.qvel[:] = 1e12

    result = run_plan(scene, "go(table), pick(cola can), go(user), put(cola can), done()", seed=0, observer=blow_up)
    assert not result.physical.success
    assert result.physical.failure == "instability"
    assert result.physical.failed_step is not None


def test_tagged_divergence_scenes_are_valid_symbolically_and_fail_physically(builtin):
    tagged = [s for s in builtin.scenes if s.expected_physical_failure]
    assert len(tagged) >= 6
    for scene in tagged:
        # What each should show is the world's doing, not a robot's limit: judged with the ideal robot.
        result = run_plan(scene, scene.reference_plan, seed=0, robot="ideal")
        assert result.symbolic.valid, scene.id
        assert not result.physical.success, scene.id
        assert result.physical.failure in REASONS, (scene.id, result.physical.failure)
        assert result.physical.failed_step is not None and result.physical.detail, scene.id
        assert result.physical.divergence_step is not None, scene.id


def test_start_noise_moves_objects_within_the_documented_bounds():
    scene = _scene("cola can")
    a, b = build_world(scene, seed=None), build_world(scene, seed=3)
    pa = np.array(a.objects["cola can"].pos, dtype=float)
    pb = np.array(b.objects["cola can"].pos, dtype=float)
    assert 0 < np.abs(pa - pb)[:2].max() <= 0.01 + 1e-9
    ya, yb = float(a.objects["cola can"].euler[2]), float(b.objects["cola can"].euler[2])
    assert abs(math.remainder(ya - yb, 2 * math.pi)) <= math.radians(10) + 1e-9


def _run_reference(job: tuple[str, str]) -> tuple[str, bool, str | None, str]:
    # Scenes hold read-only mappings that do not pickle: a worker loads its scene by id.
    from cando_sim.builtin import load_builtin

    scene_id, robot = job
    scene = next(s for s in load_builtin().scenes if s.id == scene_id)
    r = run_plan(scene, scene.reference_plan, seed=0, robot=robot)
    return scene.id, r.physical.success, r.physical.failure, r.physical.detail


@pytest.mark.slow
def test_reference_plans_of_the_builtin_scenes_succeed_in_physics(builtin):
    # The primitives' bar: with the ideal robot, at least 95 % of the symbolically valid plans
    # succeed physically. With Stretch 3 (the default) every other failure is one of its limits.
    # The tagged divergence scenes are meant to fail (see the test above), so they are left out.
    import concurrent.futures

    from cando_sim.physics.profiles import ROBOT_LIMIT_FAILURES

    scenes = [s for s in builtin.scenes if not s.expected_physical_failure and s.reference_plan is not None]
    assert len(scenes) >= 40
    jobs = [(s.id, robot) for robot in ("ideal", "stretch3") for s in scenes]
    with concurrent.futures.ProcessPoolExecutor(2) as pool:
        results = list(pool.map(_run_reference, jobs))
    ideal, real = results[: len(scenes)], results[len(scenes) :]
    failed = [(sid, reason, detail) for sid, ok, reason, detail in ideal if not ok]
    assert len(failed) <= 0.05 * len(scenes), failed
    ideal_ok = {sid for sid, ok, _, _ in ideal if ok}
    beyond = [(sid, reason, detail) for sid, ok, reason, detail in real
              if not ok and reason not in ROBOT_LIMIT_FAILURES and sid in ideal_ok]  # fmt: skip
    assert not beyond, beyond
    assert any(reason in ROBOT_LIMIT_FAILURES for _, _, reason, _ in real)


def test_pour_into_a_fixed_place_is_a_verdict_not_a_crash(builtin):
    # Found by the env's random agent: pour's target may be a fixed place with no body.
    scene = next(s for s in builtin.scenes if s.id == "builtin/hand_me_scissors")
    result = run_plan(scene, "go(desk drawer), open(desk drawer), pick(pink eraser), pour(desk drawer)", seed=0)
    assert len(result.physical.steps) == 4
    assert result.physical.steps[3].action == "pour(desk drawer)"
    assert result.physical.failure in REASONS


def test_a_thing_that_falls_out_of_the_jaws_on_the_way_is_a_drop_at_that_step():
    from cando_sim.physics.robot import FINGER_RANGE
    from cando_sim.physics.runner import Episode
    from cando_sim.plan import parse_plan

    episode = Episode(_scene("cola can"), seed=0)
    for action in parse_plan("go(table), pick(cola can)").actions:
        assert episode.step(action).physical_ok
    # The jaws spring open behind the script's back: it still believes it carries the can.
    episode.ctrl.servo.move(grip=FINGER_RANGE[1], blocked_ok=("grip",))
    record = episode.step(parse_plan("go(user)").actions[0])
    assert not record.physical_ok and record.reason == "drop"
    assert "cola can fell out of the jaws during go(user)" in record.detail
    assert episode.failed_step == 2


def test_a_prop_poured_from_moves_its_water_only_as_far_as_its_particles_go(release_by_id):
    # The kettle of cando/288 is a portable place holding the scene's water: poured into the
    # glass cup, the water is where what left the kettle landed, and the judge agrees.
    scene = release_by_id["cando/288"]
    plan = "go(kettle), pick(kettle), go(glass cup), pour(glass cup), done()"
    result = run_plan(scene, plan, seed=0)
    pour = result.physical.steps[3]
    assert pour.action == "pour(glass cup)"
    water = pour.liquids["water"]
    where = result.physical.final["water"]["location"]
    poured = 1.0 - water.get("kettle", 0.0)
    if pour.physical_ok:
        assert poured > 0.0 and where == "glass cup" and water.get("glass cup", 0.0) >= POUR_MIN_IN_TARGET * poured
    else:
        assert pour.reason in ("missed", "spilled", "slip") and where == "kettle"
