"""Closed-loop planning: a sweep of the built-in scenes with a fake model, and what one replan costs.

Usage::

    python benchmarks/closed_loop.py                         # every built-in scene, 3 replans, 2 workers
    python benchmarks/closed_loop.py --scenes builtin/green_pear,builtin/turn_off_stove --timing 2
    python benchmarks/closed_loop.py --images none --feedback physical

The model is a fake on 127.0.0.1 (``tests/repair_model.py``; nothing leaves the machine):
its first plan is each scene's A* engine plan with 1 to 3 deliberate flaws (a dropped
``go`` before a ``pick``, or a wrong name), and each replan repairs the next flaw only
when the feedback names the failed step. The ``astar`` planner (open-loop, the engine's
plan unspoiled) runs beside it as the ceiling. It prints:

1. success within 0..N replans per configuration, and per flaw count;
2. the wall time of a replan, measured in-process on ``--timing`` scenes: the model call
   (prompt, HTTP round trip to the fake, parsing), rendering the current views (and, once
   a run, building their world and renderer), and the verdict read where the plan stopped
   (a settle of the world), per replan; and the whole
   closed-loop run against the open-loop run of its first plan.

Timings depend on the machine and its load; tests never time anything.
"""

from __future__ import annotations

import argparse
import collections
import os
import statistics
import sys
import tempfile
import time
import warnings
from pathlib import Path

TESTS = Path(__file__).resolve().parents[1] / "tests"


def _sweep(args, scenes, url, out) -> None:
    from repair_model import engine_plans, flawed

    import cando_sim
    from cando_sim.closed_loop import LoopSettings
    from cando_sim.evaluation.loop_report import loop_record, success_at_replans

    settings = LoopSettings(max_replans=args.max_replans, feedback=args.feedback, images=args.images != "none")
    t0 = time.perf_counter()
    result = cando_sim.evaluate(["direct", "astar"], scenes=",".join(s.id for s in scenes), models=["openai:repair"],
                                options={"base_url": url}, out=out, workers=args.workers, images=args.images,
                                closed_loop=settings, progress=True)  # fmt: skip
    wall = time.perf_counter() - t0
    print(f"\nsweep: {len(result.rows)} runs in {wall:.1f} s on {args.workers} workers -> {out}\n")
    budgets = range(args.max_replans + 1)
    print("| configuration | runs | errors | " + " | ".join(f"{k} replans %" for k in budgets) + " |")
    print("|---|---:|---:|" + "---:|" * len(budgets))
    for c in result.configurations:
        rows = [r for r in result.rows if r.configuration == c]
        pct = success_at_replans(rows, args.max_replans)
        errors = sum(r.status != "ok" for r in rows)
        print(f"| {c.label()} | {len(rows)} | {errors} | " + " | ".join(f"{p:.1f}" for p in pct) + " |")
    plans = {sid: plan for sid, plan in engine_plans(scenes).values()}
    by_flaws = collections.defaultdict(list)
    for r in result.rows:
        if r.planner == "direct" and r.scene in plans:
            by_flaws[len(flawed(plans[r.scene], r.scene))].append(r)
    print("\ndirect, by the fake's flaw count:\n")
    print("| flaws | runs | " + " | ".join(f"{k} replans %" for k in budgets) + " | replans used (mean) |")
    print("|---:|---:|" + "---:|" * len(budgets) + "---:|")
    for k in sorted(by_flaws):
        rows = by_flaws[k]
        pct = success_at_replans(rows, args.max_replans)
        used = statistics.mean(loop_record(r)["replans"] for r in rows)
        print(f"| {k} | {len(rows)} | " + " | ".join(f"{p:.1f}" for p in pct) + f" | {used:.2f} |")
    stops = collections.Counter(loop_record(r)["stop"] for r in result.rows if r.planner == "direct")
    print("\ndirect, why the loops stopped: " + ", ".join(f"{k} {n}" for k, n in stops.most_common()))


def _timing(args, scenes, pool, url) -> None:
    import cando_sim.closed_loop as closed_loop
    from cando_sim.physics.runner import Episode, run_plan
    from cando_sim.planners import task_for
    from policies.strategies import DirectPlanner

    spans: dict[str, list[float]] = collections.defaultdict(list)

    def timed(name, fn):
        def wrapper(*a, **k):
            t = time.perf_counter()
            try:
                return fn(*a, **k)
            finally:
                spans[name].append(time.perf_counter() - t)

        return wrapper

    closed_loop.CurrentViews.capture = timed("render views", closed_loop.CurrentViews.capture)
    closed_loop.CurrentViews.__init__ = timed("views setup (once a run)", closed_loop.CurrentViews.__init__)
    Episode.verdict = timed("verdict", Episode.verdict)
    loop_wall, open_wall, replans = [], [], 0
    settings = closed_loop.LoopSettings(max_replans=args.max_replans, feedback=args.feedback,
                                        images=args.images != "none")  # fmt: skip
    for scene in scenes[: args.timing]:
        planner = DirectPlanner(model="openai:repair", base_url=url)
        planner.replan = timed("model call", planner.replan)
        task = task_for(scene, pool, images=args.images if args.images != "rendered" else "none")
        first = planner.plan(task, None)
        if first.plan is None:
            continue
        t = time.perf_counter()
        run_plan(scene, first.plan, seed=0)
        open_wall.append(time.perf_counter() - t)
        spans["verdict"].pop()  # the open-loop run's own verdict
        verdicts = len(spans["verdict"])
        t = time.perf_counter()
        loop = closed_loop.run_closed_loop(scene, planner, task, first, seed=0, settings=settings)
        loop_wall.append(time.perf_counter() - t)
        replans += loop.replans
        print(f"  {scene.id}: {loop.replans} replans, stop {loop.stop}, {len(loop.steps)} steps, "
              f"{loop_wall[-1]:.2f} s closed-loop vs {open_wall[-1]:.2f} s open-loop "
              f"({len(spans['verdict']) - verdicts - 1} verdicts besides the last)")  # fmt: skip
    print(f"\nwall time per replan, {replans} replans on {len(loop_wall)} scenes ({os.cpu_count()} CPUs):\n")
    print("| part | calls | mean s | total s |\n|---|---:|---:|---:|")
    for name in ("model call", "render views", "views setup (once a run)", "verdict"):
        xs = spans.get(name, [])
        if xs:
            print(f"| {name} | {len(xs)} | {statistics.mean(xs):.3f} | {sum(xs):.2f} |")
    if replans:
        extra = sum(loop_wall) - sum(open_wall)
        print(f"\nclosed-loop runs took {sum(loop_wall):.1f} s against {sum(open_wall):.1f} s open-loop: "
              f"{extra / replans:.2f} s more per replan (the replan's own steps in physics included)")  # fmt: skip


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", default="builtin", help="a cando eval selector (default: builtin)")
    parser.add_argument("--max-replans", type=int, default=3)
    parser.add_argument("--feedback", choices=("symbolic", "physical", "both"), default="both")
    parser.add_argument("--images", choices=("original", "rendered", "none"), default="original",
                        help="original: current views in replans (built-in scenes have no release images)")  # fmt: skip
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--timing", type=int, default=4, metavar="N", help="scenes timed in-process (0: none)")
    parser.add_argument("--skip-sweep", action="store_true")
    parser.add_argument("--out", help="the results store (default: a temporary one)")
    args = parser.parse_args(argv)

    sys.path.insert(0, str(TESTS))
    warnings.simplefilter("ignore")
    tmp = tempfile.mkdtemp(prefix="cando-loop-bench-")
    os.environ.setdefault("OPENAI_API_KEY", "fake")  # the fake server takes any key
    os.environ["CANDO_RESPONSE_CACHE"] = str(Path(tmp) / "responses.sqlite")  # every call reaches the fake
    from fake_models import FakeModelServer
    from repair_model import RepairingModel, engine_plans

    from cando_sim.evaluation.selector import select_scenes

    scenes = select_scenes(args.scenes).scenes
    with FakeModelServer({"repair": RepairingModel(engine_plans(scenes))}) as server:
        if not args.skip_sweep:
            _sweep(args, scenes, server.url, args.out or str(Path(tmp) / "loop.sqlite"))
        if args.timing:
            os.environ["CANDO_RESPONSE_CACHE"] = str(Path(tmp) / "timing.sqlite")  # no answer cached by the sweep
            print(f"\ntiming {args.timing} scenes in-process:")
            _timing(args, scenes, scenes, server.url)
    return 0


if __name__ == "__main__":
    sys.exit(main())
