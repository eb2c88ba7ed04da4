"""Our own scenes: schema, coverage, valid reference plans, tagged physics divergences."""

import collections
import json

import pytest
from scene_texts import BALL_SCENE

from cando_sim.builtin import load_builtin, load_scene_file, schema
from cando_sim.plan import parse_plan
from cando_sim.scene import ASPECTS, Category, SceneError
from cando_sim.symbolic.executor import NativeExecutor


def test_at_least_30_scenes_load(builtin):
    assert builtin.errors == ()
    assert len(builtin.scenes) >= 30
    assert all(s.id == f"builtin/{s.source_ref.rsplit('/', 1)[-1].rsplit('.', 1)[0]}" for s in builtin.scenes)


def test_every_category_and_aspect_is_covered(builtin):
    seen = collections.defaultdict(set)
    for s in builtin.scenes:
        seen[s.category].add(s.aspect)
    assert dict(seen) == {c: set(a) for c, a in ASPECTS.items()}


def test_reference_plans_validate(builtin):
    for s in builtin.scenes:
        v = NativeExecutor(s).run(s.reference_plan)
        assert v.valid, (s.id, v.reason)
    assert sum(len(s.reference_plan) >= 14 for s in builtin.scenes) >= 3


def test_doing_nothing_only_passes_refusals(builtin):
    for s in builtin.scenes:
        v = NativeExecutor(s).run(parse_plan("NA."))
        assert v.valid == ("refusal" in s.tags), s.id


def test_physics_divergence_scenes_are_tagged(builtin):
    tagged = [s for s in builtin.scenes if "physics-divergence" in s.tags]
    assert len(tagged) >= 5
    assert all(s.expected_physical_failure for s in tagged)


def test_schema_is_published_json_schema():
    assert schema()["$schema"].startswith("https://json-schema.org/")


GOOD = BALL_SCENE


@pytest.mark.parametrize(
    "edit, field, detail",
    [
        (("category: physical", "category: physics"), "category", "is not one of"),
        (("plan: go(table)", "plan: go(table) jump"), "plan", "'jump'"),
        (("  user: [small red ball]", "  sofa: [small red ball]"), "goal", "differ"),
        (("  user: [small red ball]", "  user: [green ball]"), "goal", "'green ball'"),
        (("instruction:", "instructions:"), "(top level)", "instruction"),
        (("aspect: size\n", "aspect: size\nflags: {goal: ['warm(table)']}\n"), "flags/goal/0", "does not match"),
    ],
)
def test_bad_scene_file_names_file_and_field(tmp_path, edit, field, detail):
    path = tmp_path / "bad_scene.yaml"
    path.write_text(GOOD.format(name="bad_scene").replace(*edit))
    with pytest.raises(SceneError) as info:
        load_scene_file(path)
    assert info.value.field == field, str(info.value)
    assert str(path) in str(info.value) and detail in str(info.value)


def test_one_bad_file_does_not_stop_the_others(tmp_path):
    (tmp_path / "good_one.yaml").write_text(GOOD.format(name="good_one"))
    (tmp_path / "broken.yaml").write_text("format: [unclosed")
    (tmp_path / "wrong_name.json").write_text(json.dumps({"format": "cando-scene/1"}))
    load = load_builtin(tmp_path)
    assert [s.id for s in load.scenes] == ["builtin/good_one"]
    assert sorted(e.source.rsplit("/", 1)[-1] for e in load.errors) == ["broken.yaml", "wrong_name.json"]
    s = load.scenes[0]
    assert s.category is Category.PHYSICAL and NativeExecutor(s).run(s.reference_plan).valid
