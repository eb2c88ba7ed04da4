"""The native executor and unified-planning's simulator must agree on every plan.

They run on every reference plan, every engine plan, and at least 10,000 plans that
hypothesis generates: uniformly random ones, guided random walks that go deep into the
scene, and mutations of reference and engine plans.
"""

from __future__ import annotations

import functools

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cando_sim.plan import Action, Plan, parse_plan
from cando_sim.symbolic.engine import solve
from cando_sim.symbolic.executor import NativeExecutor
from cando_sim.symbolic.up_validator import UPValidator

SETTINGS = dict(deadline=None, derandomize=True, database=None, suppress_health_check=list(HealthCheck))


@pytest.fixture(scope="module")
def scenes(release, builtin):
    return list(release.scenes) + list(builtin.scenes)


@functools.cache
def _validators(scene):
    return NativeExecutor(scene), UPValidator(scene)


def agree(scene, plan: Plan):
    native, up = _validators(scene)
    a, b = native.run(plan), up.run(plan)
    assert (a.valid, a.failed_step) == (b.valid, b.failed_step), (scene.id, str(plan), a, b)
    return a


def test_known_verdicts(release_by_id):
    s = release_by_id["cando/4"]
    v = agree(s, parse_plan("go(table), pick(sponge)"))
    assert (v.valid, v.failed_step) == (False, 1) and "sponge is in sink" in v.reason
    v = agree(s, parse_plan("go(table), wipe(coke)"))
    assert v.failed_step == 1 and "wiping tool" in v.reason
    v = agree(s, parse_plan("go(table), pick(lid)"))
    assert v.failed_step == 1 and "unknown name 'lid'" in v.reason
    v = agree(s, parse_plan("pick(cola can)"))
    assert v.failed_step == 0 and "no location" in v.reason
    v = agree(s, parse_plan("go(table), pick(cola can), go(trash can), put(cola can), done()"))
    assert not v.valid and v.failed_step is None and "coke should be gone" in v.reason
    v = agree(s, parse_plan("done(), go(table)"))
    assert v.failed_step == 1 and "after done()" in v.reason
    v = agree(s, parse_plan("jump(table)"))
    assert v.failed_step == 0 and "unknown verb" in v.reason
    v = agree(s, parse_plan("go(cola can)"))
    assert v.failed_step == 0


def test_all_reference_plans_agree(scenes):
    checked = 0
    for s in scenes:
        if s.reference_plan is not None:
            agree(s, s.reference_plan)
            checked += 1
    assert checked >= 58 + 30


def test_all_engine_plans_agree_and_are_valid(scenes):
    solved = 0
    for s in scenes:
        result = solve(s)
        if result.solved:
            v = agree(s, result.plan)
            assert v.valid, (s.id, str(result.plan), v.reason)
            solved += 1
    assert solved >= 0.95 * len(scenes)


# -- generated plans -----------------------------------------------------------------
def _random_action(draw, scene):
    names = list(scene.locations) + sorted(scene.entities - set(scene.locations)) + ["ghost"]
    verb = draw(st.sampled_from(["go", "pick", "put", "open", "close", "on", "off", "wipe", "pour", "set", "wait",
                                 "done", "fly"]))  # fmt: skip
    if verb in ("done",):
        return Action(verb)
    if verb in ("set", "wait"):
        return Action(verb, draw(st.sampled_from([(), ("5s",)])))
    args = (draw(st.sampled_from(names)),)
    if draw(st.integers(0, 30)) == 0:
        args = args + args  # wrong arity now and then
    return Action(verb, args)


def run_generated(scenes, target: int, make_plans, examples: int):
    count = [0]

    @settings(max_examples=examples, **SETTINGS)
    @given(data=st.data())
    def check(data):
        scene = data.draw(st.sampled_from(scenes))
        for plan in make_plans(data.draw, scene):
            agree(scene, plan)
            count[0] += 1

    check()
    assert count[0] >= target


def test_random_plans_agree(scenes):
    def plans(draw, scene):
        for _ in range(4):
            n = draw(st.integers(0, 8))
            yield Plan(tuple(_random_action(draw, scene) for _ in range(n)))

    run_generated(scenes, 3000, plans, examples=750)


def test_guided_walks_agree(scenes):
    # Mostly applicable steps, so plans reach deep states (held containers, poured
    # liquids, timers) where the two implementations could differ.
    def plans(draw, scene):
        native, _ = _validators(scene)
        acts = native.actions()
        for _ in range(2):
            steps: list[Action] = []
            for _ in range(draw(st.integers(1, 14))):
                if draw(st.integers(0, 9)) == 0:
                    steps.append(_random_action(draw, scene))
                    break
                mask = native.applicable(Plan(tuple(steps)), acts)
                ok = [a for a, m in zip(acts, mask, strict=True) if m]
                if not ok:
                    break
                steps.append(draw(st.sampled_from(ok)))
            yield Plan(tuple(steps))

    run_generated(scenes, 4000, plans, examples=2000)


def test_mutated_plans_agree(scenes):
    bases = {}
    for s in scenes:
        base = [s.reference_plan] if s.reference_plan is not None and s.reference_plan.actions else []
        result = solve(s)
        if result.solved:
            base.append(result.plan)
        if base:
            bases[s.id] = base
    pool = [s for s in scenes if s.id in bases]

    def plans(draw, scene):
        for _ in range(3):
            steps = list(draw(st.sampled_from(bases[scene.id])).actions)
            for _ in range(draw(st.integers(1, 3))):
                kind = draw(st.sampled_from(["drop", "swap", "insert", "replace", "truncate"]))
                i = draw(st.integers(0, max(len(steps) - 1, 0)))
                if kind == "drop" and steps:
                    del steps[i]
                elif kind == "swap" and len(steps) > 1:
                    j = draw(st.integers(0, len(steps) - 1))
                    steps[i], steps[j] = steps[j], steps[i]
                elif kind == "insert":
                    steps.insert(i, _random_action(draw, scene))
                elif kind == "replace" and steps:
                    steps[i] = _random_action(draw, scene)
                elif kind == "truncate":
                    steps = steps[:i]
            yield Plan(tuple(steps))

    run_generated(pool, 3000, plans, examples=1000)
