"""Nested places: a name that is both a thing in a place and a place (a tray on the counter).

Symbolically its placement is a fact of its own (``State.placed``, ``Goal.placed``); in
physics the tray is built on the counter and the judge reads where it ends, as it reads
an object. The release's plates (portable places on a stand of their own) are unchanged.
"""

import json

import pytest

from cando_sim.builtin import load_scene_file, scene_problems
from cando_sim.release import RowError, load_release, read_page, row_to_scene
from cando_sim.release.page import DATA_PAGE
from cando_sim.scene import SceneError, nest_places
from cando_sim.symbolic.engine import solve
from cando_sim.symbolic.executor import validate
from cando_sim.symbolic.up_validator import UPValidator
from tests.scene_texts import BALL_SCENE

#: The issue's example, as a release row: "put the teacup on the tray and bring me the tray".
TRAY_ROW = {
    "image": ["tray_1.jpg"],
    "question": ["Human: Put the teacup on the tray and bring me the tray.", "Plan: "],
    "initial": ["counter[tray, teacup]"],
    "end": ["tray[teacup]", "user[tray]"],
    "aspect": ["Common_functionality"],
}

GOOD = "go(counter), pick(teacup), go(tray), put(teacup), pick(tray), go(user), put(tray), done()"
TRAY_FIRST = "go(counter), pick(tray), go(user), put(tray), go(counter), pick(teacup), go(tray), put(teacup), done()"
TRAY_LEFT = "go(counter), pick(teacup), go(tray), put(teacup), done()"
CUP_ON_COUNTER = "go(counter), pick(tray), go(user), put(tray), done()"


def _page(rows: list[dict]) -> str:
    cells = []
    for i, row in enumerate(rows, start=1):
        labels = json.dumps([{k: v} for k, v in row.items()], indent=4)
        imgs = "".join(f'<img src="../img/mine/{n}" alt="Image">' for n in row["image"])
        cells.append(f"<tr><td>{i}</td><td><pre>{labels}</pre></td><td>{imgs}</td></tr>")
    return f"<table><tr><th>Index</th><th>Labels</th><th>Images</th></tr>{''.join(cells)}</table>"


@pytest.fixture(scope="module")
def tray_dir(tmp_path_factory):
    root = tmp_path_factory.mktemp("tray_release")
    (root / "data_samples").mkdir()
    (root / DATA_PAGE).write_text(_page([TRAY_ROW]), encoding="utf-8")
    return root


@pytest.fixture(scope="module")
def tray(tray_dir):
    load = load_release(tray_dir)
    assert load.errors == ()
    (scene,) = load.scenes
    return scene


def test_release_row_naming_a_thing_both_ways_imports_as_a_nested_place(tray):
    assert tray.locations == ("counter", "tray", "user")
    assert tray.objects == ("teacup",)
    assert dict(tray.initial.placed) == {"tray": "counter"} and dict(tray.goal.placed) == {"tray": "user"}
    assert "tray" in tray.portable
    assert tray.initial.as_text() == ["counter[teacup, tray]", "tray[]", "user[]"]
    assert sorted(tray.goal.as_text()) == ["counter[]", "tray[teacup]", "user[tray]"]
    assert tray.initial.location_of("tray") == "counter" and tray.goal.location_of("tray") == "user"
    assert any("'tray' is both a place and listed in a place" in n for n in tray.notes)


@pytest.mark.parametrize(
    "initial, end, field, detail",
    [
        (["counter[tray]", "table[tray]", "tray[]"], ["user[tray]"], "initial", "listed in both 'counter' and 'table'"),
        (["counter[tray, tray]", "tray[]"], ["user[tray]"], "initial", "listed twice"),
        (["tray[tray]"], ["user[tray]"], "initial", "inside itself"),
        (["counter[tray]", "tray[box]", "box[]"], ["tray[box]", "box[tray]"], "end", "stand in each other"),
    ],
)
def test_impossible_nestings_name_the_row_and_field(initial, end, field, detail):
    (raw,) = read_page(_page([TRAY_ROW | {"initial": initial, "end": end}]))
    with pytest.raises(RowError) as err:
        row_to_scene(raw)
    assert (err.value.index, err.value.field) == ("1", field)
    assert detail in str(err.value)


def test_nest_places_keeps_objects_in_order():
    contents, placed = nest_places({"counter": ["cup", "tray", "spoon"], "tray": []}, ["counter", "tray"])
    assert contents == {"counter": ["cup", "spoon"], "tray": []} and placed == {"tray": "counter"}


@pytest.mark.parametrize("plan, valid, unmet", [
    (GOOD, True, ""),
    (TRAY_FIRST, True, ""),
    (TRAY_LEFT, False, "tray should be in user but is in counter"),
    (CUP_ON_COUNTER, False, "teacup should be in tray but is in counter"),
    ("go(counter), pick(tray), go(user), done()", False, "tray should be in user but is held"),
])  # fmt: skip
def test_both_validators_judge_the_trays_own_place(tray, plan, valid, unmet):
    native = validate(tray, plan)
    assert native.valid is valid and unmet in native.reason
    with UPValidator(tray) as up:
        assert up.run(plan).valid is valid


def test_carrying_the_tray_carries_its_contents(tray):
    # Put the cup on the tray where it stands on the counter; the cup then travels with the tray.
    verdict = validate(tray, GOOD)
    assert verdict.valid
    # And the cup cannot be picked from the counter once it is on the tray.
    bad = validate(tray, "go(counter), pick(teacup), go(tray), put(teacup), go(counter), pick(teacup), done()")
    assert bad.failed_step == 5 and "teacup is in tray" in bad.reason


def test_the_engine_plans_the_tray_to_the_user(tray):
    plan = solve(tray).plan
    assert plan is not None
    assert validate(tray, plan).valid
    with UPValidator(tray) as up:
        assert up.run(plan).valid
    assert str(plan).index("put(teacup)") < str(plan).index("put(tray)")


def test_builtin_tray_scene_states_the_trays_goal():
    scene = load_scene_file("scenes/tea_tray_to_user.yaml")
    assert dict(scene.initial.placed) == {"tray": "kitchen counter"}
    assert dict(scene.goal.placed) == {"tray": "user"}
    assert validate(scene, scene.reference_plan).valid


def test_scene_file_nested_place_must_be_portable(tmp_path):
    import yaml

    data = yaml.safe_load(BALL_SCENE.format(name="ball_on_tray"))
    data["initial"] = {"table": ["tray", "ball"], "tray": [], "user": []}
    data["goal"] = {"table": [], "tray": ["ball"], "user": ["tray"]}
    data["plan"] = "done()"
    data["portable"] = []
    path = tmp_path / f"{data['name']}.yaml"
    scene, problems = scene_problems(data, path, user=True)
    assert scene is None
    assert [(p.field, "must be portable" in p.detail) for p in problems] == [("portable", True)]
    del data["portable"]
    scene, problems = scene_problems(data, path, user=True)
    assert problems == [] and dict(scene.goal.placed) == {"tray": "user"}


def test_scene_model_rejects_placing_a_fixed_location(tray):
    import dataclasses

    broken = dataclasses.replace(tray, portable=frozenset())
    with pytest.raises(SceneError, match="not a portable location"):
        broken.validate()


def test_neuroground_states_may_nest_places(tray):
    from cando_sim.answers import parse_states
    from cando_sim.planning import make_task
    from policies.neuroground import scene_from_states

    task = make_task(tray)
    text = "Initial State: counter[tray, teacup]\nGoal State: tray[teacup], user[tray]"
    initial, goal, problems = parse_states(text)
    assert problems == ()
    scene = scene_from_states(task, initial, goal)
    assert dict(scene.initial.placed) == {"tray": "counter"} and dict(scene.goal.placed) == {"tray": "user"}


@pytest.mark.slow
def test_tray_record_planned_and_run_in_physics(tray_dir, cando):
    code, out, err = cando("plan", "cando/1", "--planner", "astar", "--data", tray_dir, "--json")
    assert code == 0, err
    plan = json.loads(out)["plan"]
    code, out, err = cando("run", "cando/1", "--plan", plan, "--seed", "0", "--data", tray_dir, "--json")
    assert code == 0, err
    result = json.loads(out)
    assert result["symbolic"]["valid"] is True
    assert result["physical"]["success"] is True, result["physical"]["detail"]
    assert result["physical"]["final"]["tray"]["location"] == "user"
    assert result["physical"]["final"]["teacup"]["location"] == "tray"


@pytest.mark.slow
def test_tray_left_on_the_counter_fails_in_physics_naming_the_tray(tray_dir, cando):
    code, out, err = cando("run", "cando/1", "--plan", TRAY_LEFT, "--seed", "0", "--data", tray_dir, "--json")
    assert code == 0, err  # a verdict, not an error
    result = json.loads(out)
    assert result["symbolic"]["valid"] is False
    physical = result["physical"]
    assert physical["success"] is False and physical["failure"] == "goal"
    assert "tray in counter" in physical["detail"] and "goal user" in physical["detail"]
    assert physical["final"]["tray"]["location"] == "counter"


@pytest.fixture(scope="module")
def tray_world():
    from cando_sim.physics.world import build_world

    return build_world(load_scene_file("scenes/tea_tray_to_user.yaml"))


@pytest.mark.parametrize("spec, static, location, reason", [
    # The hand-over table's top is 0.5 m along x: past 0.25 m the tray's centre is off it.
    ("tray@user:0,0,0", False, "user", "resting on user's top face"),
    ("tray@user:0.2,0,0", False, "user", "resting on user's top face"),
    ("tray@user:0.32,0,0", False, None, "lying on the floor"),
    ("tray@user:0,0,0.3", True, None, "not supported: 29.9 cm above user's top face"),
])  # fmt: skip
def test_the_judge_places_a_prop_as_it_places_an_object(tray_world, spec, static, location, reason):
    from cando_sim.physics.probe import judge_placed, parse_placement

    data = judge_placed(tray_world, [parse_placement(spec)], static=static)
    assert data["props"]["tray"] == {"location": location, "reason": reason}


def test_a_prop_on_its_own_stand_is_in_no_location(builtin):
    from cando_sim.physics.probe import judge_placed
    from cando_sim.physics.world import build_world

    scene = next(s for s in builtin.scenes if s.id == "builtin/reheat_pasta_plate")
    data = judge_placed(build_world(scene), [])
    assert data["props"]["white dinner plate"] == {"location": None, "reason": "on its own stand"}
    assert data["objects"]["leftover pasta"]["location"] == "white dinner plate"
