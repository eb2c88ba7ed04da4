"""Every planner registered under ``cando_sim.planners`` loads by name and plans a built-in scene."""

from __future__ import annotations

import json

import pytest

from cando_sim.planning import Planner, PlannerOutput, available_planners, load_planner, make_task
from policies.model import ScriptedModel

#: The names pyproject.toml registers, with the class each must load.
REGISTERED = {
    "reference": "policies.baselines:ReferencePlanner",
    "astar": "policies.baselines:AStarPlanner",
    "random": "policies.baselines:RandomPlanner",
    "perturbed": "policies.baselines:PerturbedPlanner",
    "replay": "policies.replay:ReplayPlanner",
    "direct": "policies.strategies:DirectPlanner",
    "cot": "policies.strategies:ChainOfThoughtPlanner",
    "rap": "policies.rap:RAPPlanner",
    "neuroground": "policies.neuroground:NeuroGroundPlanner",
    "neuroground-noengine": "policies.neuroground:NeuroGroundNoEnginePlanner",
}
MODEL_PLANNERS = ("direct", "cot", "rap", "neuroground", "neuroground-noengine")


@pytest.fixture(scope="module")
def scene(builtin):
    return next(s for s in builtin.scenes if s.id == "builtin/cold_drink")


def _options(name, tmp_path, scene):
    if name == "replay":
        path = tmp_path / "run.jsonl"
        path.write_text(json.dumps({"scene": scene.id, "planner": "direct", "output": "Plan: done()"}) + "\n")
        return {"path": path}
    if name in MODEL_PLANNERS:
        return {"model": ScriptedModel(lambda messages: "Plan: done()")}
    return {}


def test_the_registered_names_are_installed():
    eps = available_planners()
    missing = sorted(set(REGISTERED) - set(eps))
    assert not missing, f"not installed: {missing}; run `pip install -e .` to register the entry points"
    assert {name: eps[name].value for name in REGISTERED} == REGISTERED


@pytest.mark.parametrize("name", sorted(REGISTERED))
def test_every_planner_loads_by_name_and_plans(name, tmp_path, scene):
    if name not in available_planners():
        pytest.skip("entry points not installed; run `pip install -e .`")
    planner = load_planner(name, **_options(name, tmp_path, scene))
    assert isinstance(planner, Planner)
    assert planner.name == name
    out = planner.plan(make_task(scene, images=()), scene)
    assert isinstance(out, PlannerOutput)
    assert out.plan is not None, out.error


def test_unknown_planner_lists_the_installed_ones():
    with pytest.raises(KeyError, match="installed:"):
        load_planner("no-such-planner")
