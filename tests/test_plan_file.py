"""``cando eval --plans FILE.jsonl``: written plans scored like a planner's (cando_sim.evaluation.plan_file)."""

from __future__ import annotations

import json

import pytest

from cando_sim.evaluation.plan_file import PlanFileError, read_plan_file
from cando_sim.evaluation.store import ResultStore
from policies.replay import ReplayError, read_records

STOVE, PEAR = "builtin/turn_off_stove", "builtin/green_pear"
STOVE_PLAN = "go(gas stove), off(gas stove), pick(striped dish towel), go(towel hook), put(striped dish towel), done()"


def _write(path, *lines) -> str:
    path.write_text("\n".join(x if isinstance(x, str) else json.dumps(x) for x in lines) + "\n")
    return str(path)


@pytest.mark.parametrize(
    ("bad", "must_say"),
    [
        ("{not json", "not JSON"),
        ("[1, 2]", "expected a JSON object, got list"),
        ({"plan": "done()"}, "field 'scene' must be a string"),
        ({"scene": STOVE, "plan": ["go(x)"]}, "field 'plan' must be a string"),
        ({"scene": STOVE, "plan": "done()", "seed": -1}, "field 'seed' must be a whole number"),
        ({"scene": STOVE, "plan": "done()", "raw_output": 3}, "field 'raw_output' must be a string"),
        ({"scene": PEAR, "plan": "done()"}, "a second plan for builtin/green_pear; the first is at"),
    ],
)
def test_a_malformed_line_names_its_number(tmp_path, bad, must_say):
    path = _write(tmp_path / "plans.jsonl", "# a comment", {"scene": PEAR, "plan": "done()"}, "", bad)
    with pytest.raises(PlanFileError, match=must_say) as caught:
        read_plan_file(path)
    assert str(caught.value).startswith(f"{path}:4: ")


def test_the_replay_planner_reads_through_the_same_lines(tmp_path):
    path = _write(tmp_path / "answers.jsonl", {"scene": PEAR, "output": "Plan: done()"}, "{not json")
    with pytest.raises(ReplayError, match=f"^{path}:2: not JSON"):
        read_records(path)


def test_cando_eval_scores_the_files_plans(cando, tmp_path):
    plans = _write(
        tmp_path / "plans.jsonl",
        {"scene": STOVE, "plan": STOVE_PLAN, "seed": 1, "raw_output": "Plan: " + STOVE_PLAN},
        {"scene": STOVE, "plan": "go(gas stove), done()"},  # every other seed
        {"scene": PEAR, "plan": "go(fruit bowl), grab it"},
    )
    out = tmp_path / "r.sqlite"
    code, text, err = cando("eval", "--plans", plans, "--no-physics", "--workers", "1", "--out", out, "--json")
    assert code == 0, err
    assert json.loads(text)["jobs"] == 4  # 2 scenes (the file's) x seeds 0..1 (the file's highest is 1)
    with ResultStore(out, readonly=True) as store:
        rows = {(r.scene, r.seed): r for r in store.rows()}
    assert {r.planner for r in rows.values()} == {"plans"}
    assert rows[STOVE, 1].symbolic_valid and rows[STOVE, 1].raw_output == "Plan: " + STOVE_PLAN
    assert rows[STOVE, 0].plan == "go(gas stove), done()" and not rows[STOVE, 0].symbolic_valid
    pear = rows[PEAR, 0]
    assert pear.plan is None and pear.failure_kind == "unparseable"
    assert "plans.jsonl:3: not an action" in pear.planner_error


def test_cando_eval_refuses_a_malformed_file_before_any_run(cando, tmp_path):
    plans = _write(tmp_path / "plans.jsonl", {"scene": PEAR, "plan": "done()"}, {"scene": 3, "plan": "done()"})
    code, _, err = cando("eval", "--plans", plans, "--out", tmp_path / "r.sqlite")
    assert code == 2 and err.strip() == f"cando: error: --plans: {plans}:2: field 'scene' must be a string, got 3"
    code, _, err = cando("eval", "--plans", tmp_path / "none.jsonl", "--out", tmp_path / "r.sqlite")
    assert code == 2 and "--plans" in err and "none.jsonl: no such file" in err
    assert not (tmp_path / "r.sqlite").exists()
