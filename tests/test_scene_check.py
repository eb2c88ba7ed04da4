"""``cando scene check``: every problem of every file, with its file, line and field."""

from __future__ import annotations

import json

from scene_texts import BALL_SCENE

from cando_sim.scene_check import check_file

GOOD = BALL_SCENE


def _write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_every_schema_error_has_its_line_and_field(tmp_path):
    text = GOOD.format(name="bad").replace("category: physical", "category: physics")
    text = text.replace("instruction:", "instructions:") + "flags:\n  goal: ['warm(table)']\n"
    problems = check_file(_write(tmp_path, "bad.yaml", text))
    found = {(p.line, p.field) for p in problems}
    assert found == {(1, "(top level)"), (3, "category"), (5, "instructions"), (14, "flags/goal/0")}
    assert [p.line for p in problems] == sorted(p.line for p in problems)
    assert all(p.file == str(tmp_path / "bad.yaml") for p in problems)


def test_a_schema_valid_file_gets_every_check_the_loader_makes(tmp_path):
    text = GOOD.format(name="not_the_stem").replace("user: [small red ball]", "user: [green ball]")
    text += "portable: [sofa]\n"
    problems = check_file(_write(tmp_path, "mine.yaml", text))
    assert [(p.line, p.field) for p in problems] == [(2, "name"), (9, "goal"), (13, "portable")]
    assert "'green ball'" in problems[1].message and "['sofa']" in problems[2].message


def test_json_files_get_lines_too(tmp_path):
    data = {"format": "cando-scene/1", "name": "j", "category": "physical", "aspect": "size",
            "instruction": "Hand it over.", "initial": {"table": ["cup"]}, "goal": {"table": [7]},
            "plan": "done()"}  # fmt: skip
    text = json.dumps(data, indent=2)
    (problem,) = check_file(_write(tmp_path, "j.json", text))
    assert (problem.field, problem.line) == ("goal/table/0", text.splitlines().index("      7") + 1)


def test_the_command_lists_every_file_and_exits_2_on_any_problem(cando, tmp_path):
    good = _write(tmp_path, "fine.yaml", GOOD.format(name="fine"))
    broken = _write(tmp_path, "broken.yaml", "format: [unclosed\nname: x\n")
    code, out, err = cando("scene", "check", good, broken, tmp_path / "gone.yaml")
    assert code == 2 and err == ""
    lines = out.splitlines()
    assert lines[0].startswith(f"{broken}:2: (file): not valid YAML")
    assert lines[1] == f"{tmp_path / 'gone.yaml'}: (file): no such file or folder"
    assert lines[-1] == "3 files checked: 1 fine, 2 with 2 problems"
    code, out, _ = cando("scene", "check", good, "--json")
    assert code == 0 and json.loads(out) == [{"file": str(good), "ok": True, "problems": []}]


def test_our_scene_files_all_pass(cando):
    from cando_sim.resources import scenes_dir

    code, out, _ = cando("scene", "check", scenes_dir())
    assert code == 0 and out.splitlines()[-1].endswith("0 with 0 problems")
