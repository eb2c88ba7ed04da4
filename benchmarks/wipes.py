"""Every wipe scene of the release and the built-ins, run whole, per seed: a probe for the wipe.

A wipe scene is one whose human plan or A* plan wipes a spill (found by reading the plans,
not listed). Each plan runs whole under the chosen robot for every seed, and the table
gives each run's verdict: ``ok``, or the reason it failed and at which step, marked
``(wipe)`` where the wipe itself failed. The fraction the wipe took up is printed for
every wipe that ran. It prints, it never asserts.

Usage: python benchmarks/wipes.py [--seeds 0,1,2] [--robot stretch3] [--workers 2] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import time
import warnings


def wipe_scenes() -> list[tuple[str, str]]:
    """(scene id, plan kind) for every plan of the release and the built-ins that wipes."""
    from cando_sim.catalog import load_scenes
    from cando_sim.symbolic.engine import solve

    jobs = []
    for source in ("cando", "builtin"):
        for scene in load_scenes(source).scenes:
            plans = {"human": scene.reference_plan, "astar": solve(scene).plan}
            for kind, plan in plans.items():
                if plan is not None and any(a.verb == "wipe" for a in plan.actions):
                    jobs.append((scene.id, kind))
    return jobs


def run_one(job) -> dict:
    warnings.simplefilter("ignore")
    from cando_sim.catalog import load_scenes
    from cando_sim.physics.runner import run_plan
    from cando_sim.symbolic.engine import solve

    sid, kind, seed, robot = job
    scene = load_scenes("cando" if sid.startswith("cando/") else "builtin").get(sid)
    plan = scene.reference_plan if kind == "human" else solve(scene).plan
    start = time.perf_counter()
    p = run_plan(scene, plan, seed=seed, robot=robot).physical
    wipes = [s for s in p.steps if s.action.startswith("wipe(")]
    at_wipe = p.failed_step is not None and p.steps[p.failed_step].action.startswith("wipe(")
    # A step record's liquids (physics 12 on); getattr keeps the probe runnable on older physics.
    wiped = [getattr(s, "liquids", None) for s in wipes]
    return {"scene": sid, "plan": kind, "seed": seed, "robot": robot, "success": p.success,
            "failure": p.failure, "failed_step": p.failed_step, "at_wipe": at_wipe, "detail": p.detail,
            "wiped": wiped, "wall_s": round(time.perf_counter() - start, 2)}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0,1,2")
    ap.add_argument("--robot", default="stretch3")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--json", help="write every run's record here")
    args = ap.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    start = time.perf_counter()
    plans = wipe_scenes()
    jobs = [(sid, kind, seed, args.robot) for sid, kind in plans for seed in seeds]
    with multiprocessing.Pool(args.workers) as pool:
        runs = pool.map(run_one, jobs)
    by_plan: dict[tuple, list] = {}
    for r in runs:
        by_plan.setdefault((r["scene"], r["plan"]), []).append(r)
    print(f"| scene | plan | {args.robot}: " + " / ".join(f"seed {s}" for s in seeds) + " |")
    print("|---|---|---|")
    for (sid, kind), rs in by_plan.items():
        cells = ["ok" if r["success"] else f"{r['failure']}@{r['failed_step']}" + (" (wipe)" if r["at_wipe"] else "")
                 for r in rs]  # fmt: skip
        print(f"| `{sid}` | {kind} | {' / '.join(cells)} |")
    for r in runs:
        if r["at_wipe"]:
            print(f"  wipe failed: {r['scene']} {r['plan']} seed {r['seed']}: {r['detail']}")
    ok = sum(r["success"] for r in runs)
    print(f"{ok} of {len(runs)} runs succeed; {sum(r['at_wipe'] for r in runs)} fail at the wipe; "
          f"{len(plans)} plans, {time.perf_counter() - start:.0f} s wall")  # fmt: skip
    if args.json:
        with open(args.json, "w") as f:
            json.dump(runs, f, indent=1)


if __name__ == "__main__":
    main()
