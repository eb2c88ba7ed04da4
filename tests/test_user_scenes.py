"""User scenes: files and folders anywhere, loaded as user/<stem> (or their id) beside the built-ins."""

from __future__ import annotations

import pytest
from scene_texts import BALL_SCENE

from cando_sim.catalog import load_scenes
from cando_sim.scene import SceneError
from cando_sim.symbolic.executor import NativeExecutor
from cando_sim.user_scenes import ENV_VAR, is_scene_path, load_user_scenes

SCENE = BALL_SCENE


def write(folder, name, extra="", stem=None):
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{stem or name}.yaml"
    path.write_text(SCENE.format(name=name) + extra, encoding="utf-8")
    return path


@pytest.fixture(autouse=True)
def _no_user_scenes(monkeypatch):
    monkeypatch.delenv(ENV_VAR, raising=False)


def test_a_folder_loads_as_user_scenes_with_the_packaged_schema(tmp_path):
    # No schema.json in the folder: the package's schema applies.
    write(tmp_path, "small_ball")
    write(tmp_path, "lab_ball", "id: lab/ball_01\n")
    loaded = load_user_scenes([tmp_path], env=False)
    assert loaded.errors == ()
    assert [s.id for s in loaded.scenes] == ["lab/ball_01", "user/small_ball"]
    s = loaded.scenes[1]
    assert s.source_ref == str((tmp_path / "small_ball.yaml").resolve())
    assert NativeExecutor(s).run(s.reference_plan).valid


def test_cando_scenes_adds_user_scenes_beside_the_builtins(tmp_path, monkeypatch, builtin):
    write(tmp_path / "a", "spill_cleanup")  # a built-in's name: it stands beside it, as user/spill_cleanup
    write(tmp_path / "b", "small_ball")
    monkeypatch.setenv(ENV_VAR, f"{tmp_path / 'a'}:{tmp_path / 'b' / 'small_ball.yaml'}")
    assert [s.id for s in load_scenes("builtin").scenes] == [s.id for s in builtin.scenes]
    users = load_scenes("user")
    assert users.errors == () and [s.id for s in users.scenes] == ["user/spill_cleanup", "user/small_ball"]
    assert users.get("small_ball").id == "user/small_ball"
    assert users.get("user/spill_cleanup").instruction == "Hand me the smaller ball."


def test_a_missing_cando_scenes_entry_is_named_and_the_rest_load(tmp_path, monkeypatch):
    write(tmp_path, "small_ball")
    monkeypatch.setenv(ENV_VAR, f"{tmp_path / 'gone'}:{tmp_path}")
    users = load_scenes("user")
    assert [s.id for s in users.scenes] == ["user/small_ball"]
    ((where, message),) = users.errors
    assert where == f"${ENV_VAR} entry {tmp_path / 'gone'}" and "no such file or folder" in message


def test_two_files_of_one_id_load_the_first_and_name_both(tmp_path):
    first = write(tmp_path / "a", "small_ball")
    second = write(tmp_path / "b", "small_ball")
    loaded = load_user_scenes([tmp_path / "a", tmp_path / "b", first], env=False)  # the same file twice is once
    assert [s.source_ref for s in loaded.scenes] == [str(first.resolve())]
    (err,) = loaded.errors
    assert err.field == "id" and str(second.resolve()) in str(err) and str(first.resolve()) in str(err)


@pytest.mark.parametrize("given", ["builtin/spill_cleanup", "cando/12"])
def test_a_user_scene_never_takes_a_reserved_id(tmp_path, given):
    write(tmp_path, "small_ball", f"id: {given}\n")
    (err,) = load_user_scenes([tmp_path], env=False).errors
    assert err.field == "id" and "reserved" in str(err)


def test_our_scene_files_may_not_set_an_id(tmp_path):
    from cando_sim.builtin import load_builtin

    write(tmp_path, "small_ball", "id: lab/x\n")
    (err,) = load_builtin(tmp_path).errors
    assert err.field == "id"


def test_what_counts_as_a_path(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "mine").mkdir()
    assert is_scene_path("mine") and is_scene_path("missing.yaml") and is_scene_path(tmp_path)
    assert is_scene_path("./gone") and is_scene_path("/no/such/folder")
    assert not is_scene_path("builtin/spill_cleanup") and not is_scene_path("12")


# -- the command line --------------------------------------------------------------------------
def test_cando_show_and_validate_take_a_scene_file(cando, tmp_path):
    path = write(tmp_path, "my_scene")
    code, out, err = cando("show", path)
    assert code == 0, err
    assert out.startswith("user/my_scene  (physical / size)") and f"source:      {path.resolve()}" in out
    code, out, _ = cando("validate", path, "--plan", "go(table), pick(small red ball), go(user), put(small red ball)")
    assert code == 0 and out.startswith("VALID")
    code, _, _ = cando("validate", tmp_path, "--plan", "done()")  # a folder of one scene is that scene
    assert code == 1


@pytest.mark.parametrize(
    ("setup", "must_say"),
    [
        (lambda d: d / "nope.yaml", ["nope.yaml", "no such file or folder"]),
        (lambda d: d / "no_folder", ["no_folder", "no such file or folder"]),
        (lambda d: (write(d, "a"), write(d, "b"), d)[-1], ["holds 2 scenes", "user/a, user/b", "name one file"]),
        (lambda d: write(d, "other_name", stem="mine"), ["mine.yaml: name:", "differs from the file name"]),
    ],
)
def test_a_scene_path_that_names_no_one_scene_is_a_usage_error(cando, tmp_path, setup, must_say):
    code, out, err = cando("show", setup(tmp_path))
    assert code == 2 and out == "" and "Traceback" not in err
    for text in must_say:
        assert text in err


def test_load_scene_file_counts_the_problems_it_does_not_show(tmp_path):
    from cando_sim.builtin import load_scene_file

    path = write(tmp_path, "other", "portable: [sofa]\n", stem="mine")
    with pytest.raises(SceneError) as info:
        load_scene_file(path, user=True)
    assert info.value.field == "name" and "(and 1 more; `cando scene check` lists them)" in str(info.value)
