"""The A* engine: solves the release, reports what it cannot solve, and finds shortest plans."""

import pytest

from cando_sim.stats import LENGTH_BINS, length_bin
from cando_sim.symbolic.engine import SEARCH, solve
from cando_sim.symbolic.executor import NativeExecutor


def test_engine_uses_an_optimal_search():
    assert SEARCH.startswith("astar(")


def test_solves_at_least_95_percent_of_the_release(release):
    results = {s.id: solve(s) for s in release.scenes}
    solved = [k for k, r in results.items() if r.solved]
    assert len(solved) >= 380
    for sid, r in results.items():
        if not r.solved:
            assert r.reason.startswith("unsolvable:"), (sid, r.reason)


def test_unsolvable_scene_names_the_cause(release_by_id):
    # Row 271 drops a laptop from its end state; a laptop cannot be wiped away.
    r = solve(release_by_id["cando/271"])
    assert not r.solved and "'laptop'" in r.reason and "not a spill" in r.reason


def test_engine_plans_are_never_longer_than_valid_reference_plans(release, builtin):
    compared = 0
    for s in list(release.scenes) + list(builtin.scenes):
        if s.reference_plan is None or not NativeExecutor(s).run(s.reference_plan).valid:
            continue
        r = solve(s)
        assert r.solved, s.id
        ref_len = len(s.reference_plan) + (0 if s.reference_plan.actions[-1:] and
                                           s.reference_plan.actions[-1].verb == "done" else 1)  # fmt: skip
        assert r.length <= max(ref_len, 1), (s.id, str(r.plan), str(s.reference_plan))
        compared += 1
    assert compared >= 80


def test_engine_finds_the_optimum_on_a_small_case(builtin):
    s = next(x for x in builtin.scenes if x.id == "builtin/spill_cleanup")
    r = solve(s, use_cache=False)
    # go, pick carton, go bin, put, go sink, pick sponge, go counter, wipe,
    # go sink, put sponge (the goal wants it back), done.
    assert r.length == 11
    assert str(r.plan).endswith("done()")


def test_refusal_plan_is_just_done(release_by_id):
    r = solve(release_by_id["cando/20"])
    assert r.solved and str(r.plan) == "done()"


def test_cache_returns_the_same_plan(release_by_id, tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    s = release_by_id["cando/4"]
    first = solve(s)
    second = solve(s)
    assert not first.cached and second.cached
    assert str(first.plan) == str(second.plan)


@pytest.mark.parametrize("n, b", [(1, "1-4"), (4, "1-4"), (5, "5-7"), (10, "8-10"), (13, "11-13"), (14, "14+")])
def test_length_bins(n, b):
    assert length_bin(n) == b and b in LENGTH_BINS
