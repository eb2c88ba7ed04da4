"""Every pour and wipe scene of the release and the built-ins, run whole, per seed: a probe for the liquid verbs.

A pour (wipe) scene is one whose human plan or A* plan pours (wipes) (found by reading the
plans, not listed). Each plan runs whole under the chosen robot for every seed, and the
table gives each run's verdict: ``ok``, or the reason it failed and at which step, marked
``(pour)`` or ``(wipe)`` where that verb itself failed. Every pour's and wipe's failure is
printed with its detail, and ``--json`` keeps each run's record with the liquids after each
pour and wipe. It prints, it never asserts.

Usage: python benchmarks/liquid_plans.py [--verbs pour,wipe] [--seeds 0,1,2] [--robot stretch3] [--workers 2]
       [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import time
import warnings


def liquid_scenes(verbs: tuple[str, ...]) -> list[tuple[str, str]]:
    """(scene id, plan kind) for every plan of the release and the built-ins that uses one of ``verbs``."""
    from cando_sim.catalog import load_scenes
    from cando_sim.symbolic.engine import solve

    jobs = []
    for source in ("cando", "builtin"):
        for scene in load_scenes(source).scenes:
            plans = {"human": scene.reference_plan, "astar": solve(scene).plan}
            for kind, plan in plans.items():
                if plan is not None and any(a.verb in verbs for a in plan.actions):
                    jobs.append((scene.id, kind))
    return jobs


def run_one(job) -> dict:
    warnings.simplefilter("ignore")
    from cando_sim.catalog import load_scenes
    from cando_sim.physics.runner import run_plan
    from cando_sim.symbolic.engine import solve

    sid, kind, seed, robot, verbs = job
    scene = load_scenes("cando" if sid.startswith("cando/") else "builtin").get(sid)
    plan = scene.reference_plan if kind == "human" else solve(scene).plan
    start = time.perf_counter()
    p = run_plan(scene, plan, seed=seed, robot=robot).physical
    steps = [s for s in p.steps if s.action.split("(")[0] in verbs]
    failed = p.steps[p.failed_step].action.split("(")[0] if p.failed_step is not None else None
    # A step record's liquids (physics 12 on); getattr keeps the probe runnable on older physics.
    liquids = [{"step": s.index, "action": s.action, "liquids": getattr(s, "liquids", None)} for s in steps]
    return {"scene": sid, "plan": kind, "seed": seed, "robot": robot, "success": p.success,
            "failure": p.failure, "failed_step": p.failed_step, "at_verb": failed if failed in verbs else None,
            "detail": p.detail, "liquids": liquids, "wall_s": round(time.perf_counter() - start, 2)}  # fmt: skip


def _cell(r: dict) -> str:
    """A run's verdict: ok, or reason@step, with the verb where that verb itself failed."""
    if r["success"]:
        return "ok"
    return f"{r['failure']}@{r['failed_step']}" + (f" ({r['at_verb']})" if r["at_verb"] else "")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--verbs", default="pour,wipe", help="the verbs whose plans run, comma-separated")
    ap.add_argument("--seeds", default="0,1,2")
    ap.add_argument("--robot", default="stretch3")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--json", help="write every run's record here")
    args = ap.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    start = time.perf_counter()
    verbs = tuple(v.strip() for v in args.verbs.split(","))
    plans = liquid_scenes(verbs)
    jobs = [(sid, kind, seed, args.robot, verbs) for sid, kind in plans for seed in seeds]
    with multiprocessing.Pool(args.workers) as pool:
        runs = pool.map(run_one, jobs)
    by_plan: dict[tuple, list] = {}
    for r in runs:
        by_plan.setdefault((r["scene"], r["plan"]), []).append(r)
    print(f"| scene | plan | {args.robot}: " + " / ".join(f"seed {s}" for s in seeds) + " |")
    print("|---|---|---|")
    for (sid, kind), rs in by_plan.items():
        cells = [_cell(r) for r in rs]
        print(f"| `{sid}` | {kind} | {' / '.join(cells)} |")
    for r in runs:
        if r["at_verb"]:
            print(f"  {r['at_verb']} failed: {r['scene']} {r['plan']} seed {r['seed']}: {r['detail']}")
    ok = sum(r["success"] for r in runs)
    at = {v: sum(r["at_verb"] == v for r in runs) for v in verbs}
    print(f"{ok} of {len(runs)} runs succeed; " + "; ".join(f"{n} fail at a {v}" for v, n in at.items())
          + f"; {len(plans)} plans, {time.perf_counter() - start:.0f} s wall")  # fmt: skip
    if args.json:
        with open(args.json, "w") as f:
            json.dump(runs, f, indent=1)


if __name__ == "__main__":
    main()
