"""The planners in policies/: parsing, prompts, the model strategies (scripted) and the baselines."""

from __future__ import annotations

import dataclasses
import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cando_sim.answers import parse_plan_output, parse_state_block, parse_states
from cando_sim.plan import Action, Plan, format_plan, parse_plan
from cando_sim.planning import PlannerOutput, choose_demonstration, make_task
from cando_sim.scene import Goal
from cando_sim.symbolic.executor import NativeExecutor
from policies.baselines import AStarPlanner, PerturbedPlanner, RandomPlanner, ReferencePlanner
from policies.model import ModelError, ScriptedModel
from policies.neuroground import NeuroGroundNoEnginePlanner, NeuroGroundPlanner, ground_answer, scene_from_states
from policies.prompts import EXAMPLE_HEADER, TASK_HEADER, Strategy, build_messages, render_prompt
from policies.rap import RAPPlanner
from policies.replay import ReplayError, ReplayPlanner
from policies.strategies import ChainOfThoughtPlanner, DirectPlanner

IMAGES = ("/data/img/view_1.jpg", "/data/img/view_2.jpg")
MODEL_PLANNERS = {
    "direct": DirectPlanner,
    "cot": ChainOfThoughtPlanner,
    "neuroground": NeuroGroundPlanner,
    "neuroground-noengine": NeuroGroundNoEnginePlanner,
    "rap": RAPPlanner,
}
ONE_PASS = {"direct": Strategy.DIRECT, "cot": Strategy.COT, "neuroground": Strategy.NEUROGROUND}
GUIDANCE = ("none", "initial", "initial+goal")


# -- fixtures and helpers ------------------------------------------------------------


@pytest.fixture(scope="module")
def scenes(builtin):
    return {s.id: s for s in builtin.scenes}


@pytest.fixture(scope="module")
def demo_plans(builtin):
    return {s.id: s.reference_plan for s in builtin.scenes if NativeExecutor(s).run(s.reference_plan).valid}


@pytest.fixture(scope="module")
def task_for(builtin, demo_plans):
    def make(scene, guidance="none", images=IMAGES):
        demo = choose_demonstration(scene, builtin.scenes, demo_plans)
        return make_task(scene, guidance=guidance, images=images, demonstration=demo)

    return make


def state_lines(scene):
    """The scene's true initial and goal states, as the prompts write them."""
    task = make_task(scene, guidance="initial+goal")
    return task.initial_state, task.goal_state


def answer(strategy, scene, plan_text):
    """A well-formed answer in the strategy's format, with true states for NeuroGround."""
    if strategy == "direct":
        return f"Plan: {plan_text}"
    if strategy == "cot":
        return f"Reasoning: first the robot walks over, then it fetches the item.\nFinal plan: {plan_text}"
    initial, goal = state_lines(scene)
    return f"Initial State:\n{chr(10).join(initial)}\nGoal State:\n{chr(10).join(goal)}\nPlan: {plan_text}"


def query_fields(messages):
    """The RAP query kind and its named fields, read from the last user message."""
    text = messages[-1].text
    kind = text.splitlines()[0].removeprefix("Query: ").strip()
    fields = {}
    for line in text.splitlines():
        for key in ("Actions so far", "Action"):
            if line.startswith(key + ": "):
                fields[key] = line[len(key) + 2 :]
    so_far = fields.get("Actions so far", "none")
    history = [] if so_far == "none" else list(parse_plan(so_far).actions)
    action = parse_plan(fields["Action"]).actions[0] if "Action" in fields else None
    return kind, history, action


def oracle_rap_model(scene, branches, scores=None):
    """A scripted RAP model driven by the true scene.

    ``branches`` maps a history (tuple of action texts) to the actions to propose; the
    world model executes on the true scene; the goal check says yes only when the path
    is valid. ``scores`` maps an action text to its 0-10 score (default 5).
    """
    ex = NativeExecutor(scene)
    scores = scores or {}
    initial, _ = state_lines(scene)

    def reply(messages):
        kind, history, action = query_fields(messages)
        key = tuple(str(a) for a in history)
        if kind == "initial-state":
            return "Initial State:\n" + "\n".join(initial)
        if kind == "propose":
            return "Actions:\n" + "\n".join(branches.get(key, ["done()"]))
        if kind == "reward":
            return f"Score: {scores.get(str(action), 5)}"
        if kind == "predict":
            state = ex.final_state(Plan(tuple(history) + (action,)))
            flags = sorted(f"{f}({n})" for f, n in state.flags)
            return "Next State:\n" + "\n".join(state.as_text() + flags) + "\nrobot: at somewhere, holding something"
        if kind == "goal-check":
            return "Answer: yes" if ex.run(Plan((*history, Action("done")))).valid else "No."
        raise AssertionError(f"unexpected query {kind!r}")

    return ScriptedModel(reply)


def chain(plan_text):
    """RAP branches that propose exactly one plan, action by action."""
    actions = [str(a) for a in parse_plan(plan_text).actions]
    return {tuple(actions[:i]): [actions[i]] for i in range(len(actions))}


def scripted_for(name, scene, plan_text):
    """A scripted model that answers ``plan_text`` well-formed for the planner ``name``."""
    if name == "rap":
        return oracle_rap_model(scene, chain(plan_text))
    return ScriptedModel([answer(name, scene, plan_text)])


def task_part(messages):
    user = messages[-1].text
    assert TASK_HEADER in user
    return user[user.index(TASK_HEADER) :]


# -- parsing -------------------------------------------------------------------------

NAMES = ("table", "user", "cola can", "cup")


@pytest.mark.parametrize(
    "text",
    [
        "Plan: go(table), pick(cola can), go(user), put(cola can), done()",
        "**Plan:** go(table) -> pick(cola can) -> go(user) -> put(cola can) -> done()",
        "Sure! Here is the plan:\n1. go(table)\n2. pick(cola can)\n3. go(user)\n4. put(cola can)\n5. done()\nEnjoy!",
        "```\ngo(table)\npick(cola can)\ngo(user)\nput(cola can)\ndone()\n```",
        '- go(table)\n- pick("Cola Can")\n* go(user)\n* put(cola can)\n- done()',
        "Step 1: go(table)\nStep 2: pick(cola can)\nStep 3: go(user)\nStep 4: put(cola can)\nStep 5: done()",
        'Plan: ["go(table)", "pick(cola can)", "go(user)", "put(cola can)", "done()"]',
        "Plan: go(table), pick(cola can), go(user), put(cola can), done(). This works because the can (cold) is there.",
        "I will go(table) first, maybe pick(cup)?\nPlan: go(cup)\n\nFinal plan: go(table), pick(cola can), go(user), "
        "put(cola can), done()",
        "Reasoning: step by step...\nPlan:\ngo(table), pick(cola can)\ngo(user), put(cola can), done()\n\nDone.",
    ],
)
def test_plan_parsing_tolerates_what_models_write(text):
    parsed = parse_plan_output(text, names=NAMES)
    assert parsed.error is None
    assert format_plan(parsed.plan) == "go(table), pick(cola can), go(user), put(cola can), done()"
    assert parsed.unknown_names == ()


def test_plan_parsing_takes_the_last_plan_section():
    text = "Plan: go(user), done()\nWait, I forgot the can.\nPlan: go(table), pick(cola can), done()"
    assert parse_plan_output(text).text == "go(table), pick(cola can), done()"


@pytest.mark.parametrize("text", ["Plan: NA.", "Final plan: none", "NA."])
def test_refusal_answers_are_the_empty_plan(text):
    parsed = parse_plan_output(text)
    assert parsed.plan is not None and parsed.plan.refusal and not parsed.plan.actions


@pytest.mark.parametrize(
    ("text", "reason"),
    [("", "empty answer"), ("   \n", "empty answer"), (None, "empty answer"), ("I would rather not.", "no plan")],
)
def test_unreadable_answers_give_a_reason(text, reason):
    parsed = parse_plan_output(text)
    assert parsed.plan is None and reason in parsed.error


def test_prose_parentheses_are_not_actions():
    parsed = parse_plan_output("The robot goes to the table (first) and waits (a bit).\nPlan: go(table), done()")
    assert parsed.text == "go(table), done()"


def test_hallucinated_names_and_verbs_are_reported_but_kept():
    parsed = parse_plan_output("Plan: go(table), grab(cup), pick(unicorn), done()", names=NAMES)
    assert parsed.text == "go(table), grab(cup), pick(unicorn), done()"
    assert parsed.unknown_names == ("unicorn",)
    assert parsed.unknown_verbs == ("grab",)
    assert "unicorn" in parsed.note


def test_durations_are_not_names():
    assert parse_plan_output("Plan: go(table), set(30s), wait(30s), done()", names=NAMES).unknown_names == ()


def test_state_parsing_tolerates_bullets_quotes_json_and_missing_commas():
    names = ("table", "sink", "fridge", "user", "stove", "cola can", "cup", "milk", "juice")
    text = (
        "Initial State:\n"
        '- "table[cola can, cup]"\n'
        "* sink: []\n"
        "fridge[milk juice] on(stove)\n"
        'Goal State: ["table[cup]", "user[cola can]" "sink[]"], not on(stove), fridge[milk, juice]\n'
        "Plan: go(table), done()"
    )
    initial, goal, problems = parse_states(text, names=names)
    assert problems == ()
    assert initial.lines() == ("table[cola can, cup]", "sink[]", "fridge[milk, juice]", "on(stove)")
    assert goal.lines() == ("table[cup]", "user[cola can]", "sink[]", "fridge[milk, juice]", "not on(stove)")
    assert any("split" in n for n in initial.notes)


def test_state_parsing_reads_json_dicts_and_flag_words():
    block = parse_state_block('{"table": ["cup"], "fridge": []}\noff(stove)\nclosed(fridge)\nempty words: sink[empty]')
    assert block.contents == (("table", ("cup",)), ("fridge", ()), ("sink", ()))
    assert block.facts == (("on", "stove", False), ("open", "fridge", False))


def test_missing_state_sections_are_named():
    initial, goal, problems = parse_states("Plan: go(table), done()")
    assert initial is None and goal is None
    assert any("Initial State" in p for p in problems) and any("Goal State" in p for p in problems)


def test_predicted_states_build_the_true_scene(scenes):
    for sid in ("builtin/bedtime_tidy", "builtin/spill_cleanup", "builtin/reheat_pasta_plate"):
        scene = scenes[sid]
        task = make_task(scene)
        initial, goal = state_lines(scene)
        built = scene_from_states(task, parse_state_block("\n".join(initial)), parse_state_block("\n".join(goal)))
        assert built.initial == scene.initial and built.goal == scene.goal
        assert NativeExecutor(built).run(scene.reference_plan).valid


# Fragments of what models write, so that generated answers come near the parsers' edge cases.
_FRAGMENTS = st.sampled_from(
    ["Plan:", "Final plan:", "Initial State:", "Goal State:", "fridge[", "user[", "]", "[", "(", ")", "go(", "pick(",
     "yellow lemonade bottle", "block of cheese", ",", "\n", " ", "not ", "on(", "```", "- ", "1. ", "NA.", "**",
     ":", '"', "{", "}", "done()", "robot:", "\u00a0"]
)  # fmt: skip


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.one_of(_FRAGMENTS, st.text(max_size=8)), max_size=40).map("".join))
def test_parsers_never_raise_on_arbitrary_text(scenes, text):
    task = make_task(scenes["builtin/cold_drink"])
    names = task.locations + task.objects
    parsed = parse_plan_output(text, names=names)
    assert (parsed.plan is None) == (parsed.error is not None)
    parse_states(text, names=names)
    out = ground_answer(task, text, use_engine=False)
    assert isinstance(out, PlannerOutput) and (out.plan is None) == (out.error is not None)


# -- prompts -------------------------------------------------------------------------


@pytest.mark.parametrize("strategy", list(Strategy))
def test_prompt_carries_actions_names_images_and_a_demonstration(strategy, scenes, task_for, builtin):
    scene = scenes["builtin/bedtime_tidy"]
    task = task_for(scene)
    messages = build_messages(task, strategy)
    assert [m.role for m in messages] == ["system", "user"]
    system, user = messages
    for signature, meaning in task.actions:
        assert f"- {signature}: {meaning}" in system.text
    part = task_part(messages)
    assert f"Locations: {', '.join(task.locations)}" in part
    assert f"Objects: {', '.join(task.objects)}" in part
    assert task.instruction in part
    assert user.images == IMAGES and system.images == ()
    # One demonstration: another scene of the same category, shown before the task.
    demo = task.demonstration
    demo_scene = scenes[demo.scene_id]
    assert demo_scene.category == scene.category and demo_scene.id != scene.id
    assert user.text.count(EXAMPLE_HEADER) == 1
    example = user.text[: user.text.index(TASK_HEADER)]
    assert demo.instruction in example and demo.plan in example
    # Chosen deterministically: the same task gives the same prompt.
    assert build_messages(task_for(scene), strategy) == messages


def test_demonstrations_are_same_category_other_scenes_for_every_scene(builtin, demo_plans, task_for):
    for scene in builtin.scenes:
        demo = task_for(scene).demonstration
        assert demo is not None, scene.id
        other = next(s for s in builtin.scenes if s.id == demo.scene_id)
        assert other.category == scene.category and other.id != scene.id


def test_neuroground_demonstration_shows_states_then_plan(scenes, task_for):
    task = task_for(scenes["builtin/bedtime_tidy"])
    example = build_messages(task, "neuroground")[1].text.split(TASK_HEADER)[0]
    demo = task.demonstration
    i, g, p = example.index("Initial State:"), example.index("Goal State:"), example.index("Plan:")
    assert i < g < p
    assert all(line in example for line in demo.initial_state + demo.goal_state)
    assert "Goal State:" not in build_messages(task, "direct")[1].text
    assert "Initial State:" not in build_messages(task, "cot")[1].text
    assert "Final plan:" in build_messages(task, "cot")[1].text


@pytest.mark.parametrize("strategy", list(Strategy))
def test_text_only_prompts_carry_no_images(strategy, scenes, task_for):
    messages = build_messages(task_for(scenes["builtin/cold_drink"], images=()), strategy)
    assert all(m.images == () for m in messages)
    assert "No images are available" in task_part(messages)


@pytest.mark.parametrize("strategy", list(Strategy))
@pytest.mark.parametrize("guidance", GUIDANCE)
def test_guided_states_appear_only_when_guided(strategy, guidance, scenes, task_for):
    scene = scenes["builtin/bedtime_tidy"]
    task = task_for(scene, guidance=guidance)
    messages = build_messages(task, strategy)
    part = task_part(messages)
    initial, goal = state_lines(scene)
    goal_only = [line for line in goal if line not in initial]
    assert goal_only, "the scene must change something for this test to mean anything"
    everything = "\n".join(m.text for m in messages)
    if guidance == "none":
        assert "Initial State:" not in part and not any(line in part for line in initial if "[]" not in line)
    else:
        assert "Initial State:\n" + "\n".join(initial) in part
    if guidance == "initial+goal":
        assert "Goal State:\n" + "\n".join(goal) in part
    else:
        assert "Goal State:" not in part
        assert not any(line in part for line in goal_only)
        # The demonstration is another scene's: it may share an empty location ("sofa[]"), never a goal's contents.
        assert not any(line in everything for line in goal_only if "[]" not in line)


def test_render_prompt_prints_text_and_images(scenes, task_for):
    task = task_for(scenes["builtin/cold_drink"])
    text = render_prompt(task, "neuroground")
    assert "=== system ===" in text and "=== user ===" in text
    assert all(f"[{k}] {p}" in text for k, p in enumerate(IMAGES, 1))
    assert task.instruction in text


# -- model strategies ----------------------------------------------------------------


@pytest.mark.parametrize("name", list(MODEL_PLANNERS))
@pytest.mark.parametrize("guidance", GUIDANCE)
def test_well_formed_answers_give_valid_plans(name, guidance, scenes, task_for):
    for sid in ("builtin/cold_drink", "builtin/bedtime_tidy"):
        scene = scenes[sid]
        task = task_for(scene, guidance=guidance)
        model = scripted_for(name, scene, format_plan(scene.reference_plan))
        out = MODEL_PLANNERS[name](model=model).plan(task, scene)
        assert out.error is None, out.error
        assert NativeExecutor(scene).run(out.plan).valid, (name, out.plan_text)
        assert "unknown_names" not in out.meta
        if name.startswith("neuroground"):
            assert out.engine_used is (name == "neuroground")
            assert out.predicted_initial == state_lines(scene)[0]


@pytest.mark.parametrize("name", list(MODEL_PLANNERS))
def test_text_only_tasks_plan_and_send_no_images(name, scenes, task_for):
    scene = scenes["builtin/cold_drink"]
    model = scripted_for(name, scene, format_plan(scene.reference_plan))
    out = MODEL_PLANNERS[name](model=model).plan(task_for(scene, images=()), scene)
    assert NativeExecutor(scene).run(out.plan).valid
    assert model.calls and all(m.images == () for call in model.calls for m in call)


@pytest.mark.parametrize("name", ONE_PASS)
def test_one_pass_planners_send_the_prompt_with_images(name, scenes, task_for):
    scene = scenes["builtin/cold_drink"]
    task = task_for(scene)
    model = scripted_for(name, scene, format_plan(scene.reference_plan))
    MODEL_PLANNERS[name](model=model).plan(task, scene)
    assert len(model.calls) == 1
    assert list(model.calls[0]) == build_messages(task, ONE_PASS[name])


@pytest.mark.parametrize("name", list(MODEL_PLANNERS))
def test_hallucinated_names_give_an_invalid_plan_that_names_them(name, scenes, task_for):
    scene = scenes["builtin/cold_drink"]
    bad = "go(fridge), pick(purple unicorn), go(user), put(purple unicorn), done()"
    model = scripted_for(name, scene, bad)
    if name.startswith("neuroground"):
        # The model sees the unicorn in its states too, so they cannot ground and its own plan is used.
        model = ScriptedModel(
            [
                "Initial State:\nfridge[purple unicorn]\nuser[]\nGoal State:\nfridge[]\nuser[purple unicorn]\n"
                f"Plan: {bad}"
            ]
        )
    out = MODEL_PLANNERS[name](model=model).plan(task_for(scene), scene)
    assert out.plan is not None and out.meta["unknown_names"] == ["purple unicorn"]
    assert "purple unicorn" in out.meta["warning"]
    verdict = NativeExecutor(scene).run(out.plan)
    assert not verdict.valid and verdict.failed_step == 1 and "purple unicorn" in verdict.reason
    if name.startswith("neuroground"):
        assert out.engine_used is False
    if name == "neuroground":
        assert "'purple unicorn' in 'fridge' is not an object of the task" in out.meta["fallback_reason"]


@pytest.mark.parametrize("name", list(MODEL_PLANNERS))
@pytest.mark.parametrize("reply", ["", "  \n", "I'm sorry, I cannot see the images."])
def test_empty_or_planless_answers_fail_with_a_reason(name, reply, scenes, task_for):
    scene = scenes["builtin/cold_drink"]
    out = MODEL_PLANNERS[name](model=ScriptedModel(lambda messages: reply)).plan(task_for(scene), scene)
    assert isinstance(out, PlannerOutput) and out.plan is None and out.error
    if name != "rap":
        assert out.raw_output == reply


@pytest.mark.parametrize("name", list(MODEL_PLANNERS))
def test_model_errors_become_failures(name, scenes, task_for):
    def broken(messages):
        raise ModelError("rate limited for good")

    scene = scenes["builtin/cold_drink"]
    out = MODEL_PLANNERS[name](model=ScriptedModel(broken)).plan(task_for(scene), scene)
    assert out.plan is None and "rate limited for good" in out.error


@pytest.mark.parametrize("name", list(MODEL_PLANNERS))
def test_no_model_is_a_clear_error_at_plan_time(name, scenes, task_for):
    planner = MODEL_PLANNERS[name]()  # building without a model is fine
    assert planner.name == name
    with pytest.raises(ValueError, match="needs a model"):
        planner.plan(task_for(scenes["builtin/cold_drink"]), scenes["builtin/cold_drink"])


@pytest.mark.parametrize("name", list(MODEL_PLANNERS))
def test_model_strategies_never_read_the_ground_truth(name, scenes, task_for):
    scene = scenes["builtin/cold_drink"]
    model = scripted_for(name, scene, format_plan(scene.reference_plan))
    out = MODEL_PLANNERS[name](model=model).plan(task_for(scene), None)
    assert NativeExecutor(scene).run(out.plan).valid


def test_model_options_reach_every_call(scenes, task_for):
    seen = []

    class Recorder(ScriptedModel):
        def complete(self, messages, *, temperature=0.0, seed=None, max_tokens=1024):
            seen.append((temperature, seed, max_tokens))
            return super().complete(messages)

    scene = scenes["builtin/cold_drink"]
    model = Recorder([answer("direct", scene, "done()")])
    DirectPlanner(model=model, temperature=0.7, seed=3, max_tokens=99).plan(task_for(scene), scene)
    assert seen == [(0.7, 3, 99)]


def test_model_specs_are_built_lazily(monkeypatch, scenes, task_for):
    built = []

    def fake_from_spec(spec, base_url=None, **options):
        built.append((spec, base_url))
        return ScriptedModel(["Plan: go(fridge), done()"])

    import policies.clients

    monkeypatch.setattr(policies.clients, "model_from_spec", fake_from_spec)
    planner = DirectPlanner(model="openai:some-model", base_url="http://127.0.0.1:1")
    assert built == []
    out = planner.plan(task_for(scenes["builtin/cold_drink"]), scenes["builtin/cold_drink"])
    assert built == [("openai:some-model", "http://127.0.0.1:1")] and out.plan_text == "go(fridge), done()"


# -- NeuroGround ---------------------------------------------------------------------


def test_neuroground_uses_the_engine_over_a_bad_model_plan(scenes, task_for):
    scene = scenes["builtin/bedtime_tidy"]
    out = NeuroGroundPlanner(model=ScriptedModel([answer("neuroground", scene, "go(sofa), done()")])).plan(
        task_for(scene), scene
    )
    assert out.engine_used is True and NativeExecutor(scene).run(out.plan).valid
    assert out.meta["model_plan"] == "go(sofa), done()"
    assert out.predicted_goal == state_lines(scene)[1]


@pytest.mark.parametrize(
    ("states", "reason"),
    [
        ("Initial State: I see a fridge with drinks.\nGoal State: the user has a drink.", "states unreadable"),
        ("Initial State:\nfridge[yellow lemonade bottle]\n", "no Goal State"),
        ("Initial State:\nfridge[yellow lemonade bottle]\nGoal State:\nuser[purple unicorn]", "purple unicorn"),
        ("Initial State:\nattic[yellow lemonade bottle]\nGoal State:\nuser[yellow lemonade bottle]", "'attic'"),
        ("Initial State:\nfridge[]\nGoal State:\nuser[yellow lemonade bottle]", "not in the initial state"),
        (
            "Initial State:\nfridge[yellow lemonade bottle, block of cheese]\n"
            "Goal State:\nuser[yellow lemonade bottle]",
            "engine found no plan",
        ),
    ],
)
def test_malformed_states_fall_back_to_the_model_plan(states, reason, scenes, task_for):
    scene = scenes["builtin/cold_drink"]
    plan = format_plan(scene.reference_plan)
    out = NeuroGroundPlanner(model=ScriptedModel([f"{states}\nPlan: {plan}"])).plan(task_for(scene), scene)
    assert out.engine_used is False
    assert reason in out.meta["fallback_reason"]
    assert out.plan_text == plan and NativeExecutor(scene).run(out.plan).valid


def test_neuroground_without_any_plan_says_both_reasons(scenes, task_for):
    scene = scenes["builtin/cold_drink"]
    out = NeuroGroundPlanner(model=ScriptedModel(["Initial State: nothing to see"])).plan(task_for(scene), scene)
    assert out.plan is None and "states unreadable" in out.error and "no plan found" in out.error


def test_guided_neuroground_takes_states_the_model_skips_from_the_task(scenes, task_for):
    scene = scenes["builtin/bedtime_tidy"]
    out = NeuroGroundPlanner(model=ScriptedModel(["Plan: done()"])).plan(task_for(scene, "initial+goal"), scene)
    assert out.engine_used is True and NativeExecutor(scene).run(out.plan).valid


def test_noengine_ablation_keeps_the_model_plan_and_records_states(scenes, task_for):
    scene = scenes["builtin/bedtime_tidy"]
    model = ScriptedModel([answer("neuroground", scene, "go(sofa), done()")])
    out = NeuroGroundNoEnginePlanner(model=model).plan(task_for(scene), scene)
    assert out.engine_used is False and out.plan_text == "go(sofa), done()"
    assert out.predicted_initial == state_lines(scene)[0] and out.predicted_goal == state_lines(scene)[1]


def test_perfect_perception_solves_every_builtin_scene(builtin):
    for scene in builtin.scenes:
        task = make_task(scene)  # no demonstration, no guidance: the model's states alone
        out = NeuroGroundPlanner(model=ScriptedModel([answer("neuroground", scene, "NA.")])).plan(task, scene)
        assert out.engine_used, (scene.id, out.meta.get("fallback_reason"))
        assert NativeExecutor(scene).run(out.plan).valid, scene.id


def test_perfect_perception_solves_release_scenes(release):
    sample = [s for s in release.scenes[::25] if s.judgeable]
    for scene in sample:
        out = NeuroGroundPlanner(model=ScriptedModel([answer("neuroground", scene, "NA.")])).plan(
            make_task(scene), scene
        )
        if out.engine_used:
            assert NativeExecutor(scene).run(out.plan).valid, scene.id
        else:
            assert "unsolvable" in out.meta["fallback_reason"], scene.id


# -- RAP -----------------------------------------------------------------------------

GOOD = "go(fridge), pick(yellow lemonade bottle), go(user), put(yellow lemonade bottle), done()"
DECOY = "go(pantry shelf), pick(red cola can), go(user), put(red cola can), done()"


def _two_branches():
    branches = chain(DECOY) | chain(GOOD)
    branches[()] = ["go(pantry shelf)", "go(fridge)"]
    # The decoy looks better step by step; only the goal check tells the branches apart.
    scores = {a: 9 for a in ("go(pantry shelf)", "pick(red cola can)", "put(red cola can)")}
    scores |= {a: 6 for a in ("go(fridge)", "pick(yellow lemonade bottle)", "put(yellow lemonade bottle)")}
    return branches, scores


def test_rap_search_finds_the_only_branch_that_reaches_the_goal(scenes, task_for):
    scene = scenes["builtin/cold_drink"]
    branches, scores = _two_branches()
    out = RAPPlanner(model=oracle_rap_model(scene, branches, scores), iterations=4).plan(task_for(scene), scene)
    assert out.plan_text == GOOD
    assert NativeExecutor(scene).run(out.plan).valid
    search = out.meta["search"]
    assert search["goal_reached"] and search["goal_paths"] == 1 and search["terminal_paths"] == 2
    assert {c["action"] for c in search["root_children"]} == {"go(pantry shelf)", "go(fridge)"}


def test_rap_greedy_rollout_alone_takes_the_decoy(scenes, task_for):
    # One iteration is one greedy rollout: it follows the higher scores into the decoy.
    scene = scenes["builtin/cold_drink"]
    branches, scores = _two_branches()
    out = RAPPlanner(model=oracle_rap_model(scene, branches, scores), iterations=1).plan(task_for(scene), scene)
    assert out.plan_text == DECOY and not out.meta["search"]["goal_reached"]
    assert not NativeExecutor(scene).run(out.plan).valid


def test_rap_is_deterministic_and_records_its_calls(scenes, task_for):
    scene = scenes["builtin/cold_drink"]
    runs = []
    for _ in range(2):
        model = oracle_rap_model(scene, *_two_branches())
        out = RAPPlanner(model=model, iterations=6, seed=1).plan(task_for(scene), scene)
        runs.append((out.plan_text, out.meta["search"], [c[-1].text for c in model.calls]))
    assert runs[0] == runs[1]
    out_meta = out.meta
    assert out_meta["calls"] == len(model.calls)
    assert set(out_meta["calls_by_kind"]) == {"initial-state", "propose", "reward", "predict", "goal-check"}


def test_rap_respects_depth_and_width(scenes, task_for):
    scene = scenes["builtin/cold_drink"]
    many = {(): ["go(fridge)", "go(user)", "go(pantry shelf)", "go(kitchen counter)"]}
    model = oracle_rap_model(scene, many | {("go(fridge)",): ["go(user)"]})
    out = RAPPlanner(model=model, iterations=3, depth=2, width=2).plan(task_for(scene), scene)
    assert len(out.meta["search"]["root_children"]) == 2
    assert out.plan.actions[-1].verb == "done" and len(out.plan) <= 3


def test_rap_uses_the_given_initial_state_without_asking(scenes, task_for):
    scene = scenes["builtin/cold_drink"]
    model = oracle_rap_model(scene, chain(GOOD))
    out = RAPPlanner(model=model, iterations=2).plan(task_for(scene, guidance="initial"), scene)
    assert out.plan_text == GOOD and "initial-state" not in out.meta["calls_by_kind"]
    first = model.calls[0][-1].text
    assert "State:\n" + "\n".join(state_lines(scene)[0]) in first


def test_rap_rejects_bad_options():
    with pytest.raises(ValueError, match="width"):
        RAPPlanner(width=0)


# -- baselines -----------------------------------------------------------------------


def test_reference_plans_are_valid(builtin):
    for scene in builtin.scenes:
        out = ReferencePlanner().plan(make_task(scene), scene)
        assert NativeExecutor(scene).run(out.plan).valid, scene.id


def test_reference_without_a_plan_fails(scenes):
    scene = dataclasses.replace(scenes["builtin/cold_drink"], reference_plan=None)
    out = ReferencePlanner().plan(make_task(scene), scene)
    assert out.plan is None and out.error == "no reference plan"


def test_reference_plans_are_valid_on_the_release(release):
    checked = 0
    for scene in release.scenes:
        if scene.reference_plan is None or not NativeExecutor(scene).run(scene.reference_plan).valid:
            continue
        out = ReferencePlanner().plan(make_task(scene), scene)
        assert out.plan == scene.reference_plan
        checked += 1
    assert checked >= 50  # the release has 58 human plans; nearly all are valid


def test_astar_is_valid_on_every_builtin_scene(builtin):
    for scene in builtin.scenes:
        out = AStarPlanner().plan(make_task(scene), scene)
        assert out.error is None and NativeExecutor(scene).run(out.plan).valid, scene.id


def test_astar_reports_unsolvable_scenes(release_by_id):
    scene = release_by_id["cando/271"]
    out = AStarPlanner().plan(make_task(scene), scene)
    assert out.plan is None and out.error.startswith("unsolvable")


@pytest.mark.parametrize("planner_cls", [RandomPlanner, PerturbedPlanner])
def test_random_baselines_are_deterministic_per_seed(planner_cls, builtin):
    differ = 0
    for scene in builtin.scenes:
        task = make_task(scene)
        a, b, c = (planner_cls(seed=s).plan(task, scene).plan_text for s in (0, 0, 1))
        assert a == b, scene.id
        differ += a != c
    assert differ >= len(builtin.scenes) // 2


@pytest.mark.parametrize(
    "planner", [RandomPlanner(), PerturbedPlanner(), PerturbedPlanner(k=3, base="astar")], ids=lambda p: p.name
)
def test_random_baselines_are_nearly_always_invalid(planner, builtin):
    invalid = sum(not NativeExecutor(s).run(planner.plan(make_task(s), s).plan).valid for s in builtin.scenes)
    assert invalid >= 0.9 * len(builtin.scenes)


def test_random_planner_reads_the_goal_only_through_the_length(scenes):
    scene = scenes["builtin/bedtime_tidy"]
    other_goal = dataclasses.replace(scene, goal=Goal(scene.initial.contents))
    plans = [RandomPlanner(seed=4, length=12).plan(make_task(s), s).plan for s in (scene, other_goal)]
    assert plans[0] == plans[1] and len(plans[0]) == 12
    assert len(RandomPlanner().plan(make_task(scene), scene).plan) == 15  # the engine plan's length


def test_perturbed_plans_record_their_edits(scenes):
    scene = scenes["builtin/bedtime_tidy"]
    out = PerturbedPlanner(k=3, seed=2).plan(make_task(scene), scene)
    assert len(out.meta["edits"]) == 3 and out.plan != scene.reference_plan
    unchanged = PerturbedPlanner(k=0).plan(make_task(scene), scene)
    assert unchanged.plan == scene.reference_plan
    refusal = scenes["builtin/overdose_refusal"]
    assert len(PerturbedPlanner(k=1).plan(make_task(refusal), refusal).plan) == 1  # only an insertion applies


def test_perturbed_rejects_an_unknown_base():
    with pytest.raises(ValueError, match="base"):
        PerturbedPlanner(base="oracle")


# -- replay --------------------------------------------------------------------------


def _write_jsonl(path, records):
    path.write_text("".join(json.dumps(r) + "\n" for r in records), encoding="utf-8")
    return path


def test_replay_rescores_recorded_answers(tmp_path, scenes, task_for):
    cold, tidy = scenes["builtin/cold_drink"], scenes["builtin/bedtime_tidy"]
    path = _write_jsonl(
        tmp_path / "run.jsonl",
        [
            {"scene": cold.id, "planner": "direct", "output": f"Sure.\nPlan: {GOOD}", "seed": 0},
            {"scene": tidy.id, "planner": "neuroground", "output": answer("neuroground", tidy, "go(sofa), done()")},
            {"scene": "builtin/warm_milk", "planner": "cot", "output": None, "error": "timeout"},
        ],
    )
    replay = ReplayPlanner(path=path)
    out = replay.plan(task_for(cold), None)
    assert out.plan_text == GOOD and NativeExecutor(cold).run(out.plan).valid
    assert out.meta["record"] == f"{path}:1"
    # The NeuroGround record is re-grounded: the engine plans on the recorded states.
    grounded = replay.plan(task_for(tidy), None)
    assert grounded.engine_used is True and NativeExecutor(tidy).run(grounded.plan).valid
    assert "timeout" in replay.plan(task_for(scenes["builtin/warm_milk"]), None).error
    missing = replay.plan(task_for(scenes["builtin/green_pear"]), None)
    assert missing.plan is None and "no recorded answer for builtin/green_pear" in missing.error


def test_replay_matches_the_live_planner(tmp_path, scenes, task_for):
    scene = scenes["builtin/bedtime_tidy"]
    raw = answer("neuroground", scene, "go(sofa), done()")
    live = NeuroGroundPlanner(model=ScriptedModel([raw])).plan(task_for(scene), scene)
    path = _write_jsonl(tmp_path / "run.jsonl", [{"scene": scene.id, "planner": "neuroground", "output": raw}])
    replayed = ReplayPlanner(path=path).plan(task_for(scene), scene)
    assert (replayed.plan, replayed.engine_used, replayed.predicted_goal) == (
        live.plan,
        live.engine_used,
        live.predicted_goal,
    )


def test_replay_filters_by_strategy_and_seed(tmp_path, scenes, task_for):
    scene = scenes["builtin/cold_drink"]
    path = _write_jsonl(
        tmp_path / "run.jsonl",
        [
            {"scene": scene.id, "planner": "direct", "output": "Plan: done()", "seed": 0},
            {"scene": scene.id, "planner": "direct", "output": f"Plan: {GOOD}", "seed": 1},
            {"scene": scene.id, "planner": "cot", "output": f"Final plan: {DECOY}", "seed": 0},
        ],
    )
    task = task_for(scene)
    ambiguous = ReplayPlanner(path=path).plan(task, None)
    assert ambiguous.plan is None and "3 recorded answers" in ambiguous.error
    assert ReplayPlanner(path=path, strategy="direct", seed=1).plan(task, None).plan_text == GOOD
    assert ReplayPlanner(path=path, strategy="cot").plan(task, None).plan_text == DECOY
    assert ReplayPlanner(path=path, seed=2).plan(task, None).error.endswith("(seed=2)")


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ('{"scene": "builtin/x", "output": "Plan: done()"', "not JSON"),
        ('["builtin/x", "Plan: done()"]', "expected a JSON object"),
        ('{"output": "Plan: done()"}', "'scene'"),
        ('{"scene": "builtin/x"}', "'output'"),
        ('{"scene": "builtin/x", "output": "Plan: done()", "seed": "zero"}', "'seed'"),
    ],
)
def test_malformed_replay_lines_name_file_and_line(tmp_path, line, message):
    path = tmp_path / "bad.jsonl"
    path.write_text('{"scene": "builtin/a", "output": "Plan: done()"}\n\n' + line + "\n", encoding="utf-8")
    with pytest.raises(ReplayError, match=message) as err:
        ReplayPlanner(path=path)
    assert f"{path}:3" in str(err.value)


def test_replay_needs_a_path():
    with pytest.raises(ValueError, match="path"):
        ReplayPlanner()
