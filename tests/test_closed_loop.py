"""Closed-loop planning (cando_sim.closed_loop): replans from feedback, budgets, step limits, model errors,
the prompts, the store, ``cando eval --closed-loop`` and the env example, all against scripted or fake models.

The fake (tests/repair_model.py) answers with the engine's plan spoiled on purpose and repairs it only when
the feedback names the failure.
"""

from __future__ import annotations

import json
import os
import sqlite3
import subprocess
import sys
import warnings
from pathlib import Path

import pytest
from fake_models import FakeModelServer
from repair_model import RepairingModel, engine_plans

from cando_sim.closed_loop import LoopSettings, run_closed_loop
from cando_sim.evaluation.jobs import Job, SweepConfig, evaluate
from cando_sim.evaluation.store import SCHEMA_VERSION, ResultStore, RunRow
from cando_sim.physics.runner import run_plan
from cando_sim.planners import task_for
from cando_sim.planning import ReplanHistory, StepFeedback, is_closed_loop
from policies.model import ModelError, ScriptedModel
from policies.neuroground import NeuroGroundPlanner
from policies.prompts import FEEDBACK_HEADER, TASK_HEADER, build_replan_messages
from policies.strategies import DirectPlanner

SCENE = "builtin/green_pear"
EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
TEXT_ONLY = LoopSettings(max_replans=2, images=False)


@pytest.fixture(scope="module")
def scene(builtin):
    return next(s for s in builtin.scenes if s.id == SCENE)


@pytest.fixture(scope="module")
def task(scene, builtin):
    return task_for(scene, builtin.scenes, images="none")


def _planner(scene, answers=None, *, flaws=1):
    fake = RepairingModel(engine_plans([scene]), flaws=flaws)
    return DirectPlanner(model=ScriptedModel(answers or fake.from_messages))


def _loop(scene, task, planner, settings=TEXT_ONLY):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return run_closed_loop(scene, planner, task, planner.plan(task, None), seed=0, settings=settings)


def test_closed_loop_succeeds_where_the_open_loop_plan_fails(scene, task):
    planner = _planner(scene)
    first = planner.plan(task, None)
    loop = _loop(scene, task, planner)
    open_loop = run_plan(scene, first.plan, seed=0)
    assert not open_loop.physical.success
    # budget 0 is the open-loop result: the same verdicts on the same plan
    assert loop.success_at == (False, True, True) and loop.stop == "success" and loop.replans == 1
    first_attempt = loop.attempts[0]
    assert first_attempt.plan == str(first.plan) and first_attempt.physical_failure == open_loop.physical.failure
    assert first_attempt.symbolic_valid == open_loop.symbolic.valid
    assert loop.result.physical.success and loop.result.symbolic.valid  # the stitched plan is valid too
    assert [s.attempt for s in loop.steps].count(1) == len(loop.steps) - loop.attempts[0].steps


def test_the_replan_budget_is_respected(scene, task):
    fake = RepairingModel(engine_plans([scene]), flaws=1)
    model = ScriptedModel(lambda ms: fake(ms[-1].text.split(TASK_HEADER)[-1].split(FEEDBACK_HEADER)[0]))  # no feedback
    loop = _loop(scene, task, DirectPlanner(model=model), LoopSettings(max_replans=2, images=False))
    assert loop.stop == "budget" and loop.replans == 2 and len(model.calls) == 3
    assert loop.success_at == (False, False, False) and not loop.success


def test_the_step_limit_is_respected(scene, task):
    loop = _loop(scene, task, _planner(scene, flaws=2), LoopSettings(max_replans=3, max_steps=3, images=False))
    assert loop.stop == "step limit" and len(loop.steps) == 3 and not loop.success


def test_an_open_loop_planner_plans_once(scene, task):
    class OneShot:
        name = "one-shot"

        def plan(self, task, scene=None):
            return _planner(scene_, flaws=1).plan(task)

    scene_ = scene
    assert not is_closed_loop(OneShot()) and is_closed_loop(_planner(scene))
    loop = _loop(scene, task, OneShot())
    assert loop.replans == 0 and loop.stop == "open loop" and loop.success_at == (False, False, False)


def test_a_model_error_mid_loop_is_an_error_row_not_an_answer(scene, task, monkeypatch):
    fake = RepairingModel(engine_plans([scene]), flaws=1)

    def answers(messages):
        if FEEDBACK_HEADER in messages[-1].text:
            raise ModelError("503 Service Unavailable, retries used up")
        return fake.from_messages(messages)

    import cando_sim.evaluation.jobs as jobs

    monkeypatch.setattr(jobs, "_planner", lambda *a, **k: DirectPlanner(model=ScriptedModel(answers)))
    config = SweepConfig(physics=True, timeout_s=None, images="none", closed_loop=TEXT_ONLY)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        row = evaluate(Job(SCENE, "direct", 0, "scripted:test"), config)
    assert row.status == "error" and "503" in row.error and "replan 1 of the closed loop" in row.error
    assert row.planner_error is None  # the first answer had a plan; the error is the run's
    record = json.loads(row.closed_loop)
    assert record["stop"] == "model error" and record["success_at"] == [False, None, None]
    assert [a["outcome"] for a in record["attempts"]] == ["failed step", "model error"]
    assert row.physical_success is False and row.model_calls == 1  # the failed call is not an answer


def test_the_prompt_carries_the_feedback_the_mode_shows(task):
    symbolic = StepFeedback(0, "pick(green pear)", 0, symbolic_ok=False, symbolic_reason="at no location yet")
    physical = StepFeedback(0, "pick(green pear)", 0, physical_ok=False, physical_failure="precondition",
                            physical_detail="nothing within reach")  # fmt: skip
    for mode, step, shows, hides in (("symbolic", symbolic, "symbolic: FAILED", "physical:"),
                                     ("physical", physical, "physical: FAILED, precond", "symbolic:")):  # fmt: skip
        history = ReplanHistory(steps=(step,), trigger="failed step", kept=(), plans=("pick(green pear), done()",),
                                replan=1, max_replans=3, feedback=mode, images=("now.png",))  # fmt: skip
        for planner in (DirectPlanner(model="openai:x"), NeuroGroundPlanner(model="openai:x")):
            system, user = build_replan_messages(task, planner.strategy, history)
            assert shows in user.text and hides not in user.text.split(FEEDBACK_HEADER)[1]
            assert "Execution stopped at step 0, pick(green pear): it failed." in user.text
            assert user.images == ("now.png",) and "rest of the plan" in system.text


def test_a_schema_2_store_reads_and_migrates(tmp_path):
    path = tmp_path / "old.sqlite"
    with ResultStore(path) as store:
        store.add(RunRow(scene="s", planner="p", seed=0, status="ok", category="c", aspect="a"))
    db = sqlite3.connect(path)
    db.execute("ALTER TABLE runs DROP COLUMN closed_loop")
    db.execute("UPDATE meta SET value = '2' WHERE key = 'schema_version'")
    db.commit()
    db.close()
    with ResultStore(path, readonly=True) as store:
        assert [r.closed_loop for r in store.rows()] == [None] and store.meta("schema_version") == "2"
    with ResultStore(path) as store:
        assert store.meta("schema_version") == str(SCHEMA_VERSION) and store.rows()[0].closed_loop is None


def test_cando_eval_closed_loop_against_a_fake_server(scene, cando, tmp_path, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "fake")
    monkeypatch.setenv("CANDO_RESPONSE_CACHE", str(tmp_path / "responses.sqlite"))
    out = tmp_path / "loop.sqlite"
    with FakeModelServer({"repair": RepairingModel(engine_plans([scene]), flaws=1)}) as server:
        code, text, err = cando("eval", "--planner", "direct", "--model", "openai:repair", "--base-url", server.url,
                                "--scenes", SCENE, "--closed-loop", "--max-replans", "2", "--feedback", "physical",
                                "--workers", "1", "--out", out, "--json")  # fmt: skip
    assert code == 0, err
    summary = json.loads(text)["configurations"][0]
    assert summary["success_at_replans"] == [0.0, 100.0, 100.0]
    code, _, err = cando("report", out, "--out", tmp_path / "report", "--no-render")
    assert code == 0, err
    assert (tmp_path / "report" / "charts" / "success_by_replans.png").is_file()
    md = (tmp_path / "report" / "report.md").read_text()
    assert "Closed loop: physical success against the replan budget" in md and "cost per success" in md
    code, _, err = cando("eval", "--planner", "astar", "--scenes", SCENE, "--max-replans", "2", "--out", out)
    assert code == 2 and "--max-replans needs --closed-loop" in err


def test_the_env_example_replans_with_a_fake_model(scene, tmp_path):
    with FakeModelServer({"repair": RepairingModel(engine_plans([scene]), flaws=1)}) as server:
        env = os.environ | {"OPENAI_API_KEY": "fake", "CANDO_RESPONSE_CACHE": str(tmp_path / "responses.sqlite")}
        done = subprocess.run([sys.executable, str(EXAMPLES / "closed_loop_agent.py"), "--scene", SCENE, "--model",
                               "openai:repair", "--base-url", server.url, "--max-replans", "2"], capture_output=True,
                              text=True, env=env, timeout=600)  # fmt: skip
        assert server.calls() == 2
    assert done.returncode == 0, done.stderr
    assert "success after 1 replan" in done.stdout
