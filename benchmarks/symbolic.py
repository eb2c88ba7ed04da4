"""Symbolic benchmarks: validator throughput and A* planning time.

Prints, for the same plans in the same run:
  * native validator plans/s, unified-planning validator plans/s, and their ratio;
  * whether the two verdicts were identical on every plan;
  * A* planning time (uncached): median and maximum over all scenes.

Usage: python benchmarks/symbolic.py [--data DIR] [--plans N] [--skip-engine]
"""

from __future__ import annotations

import argparse
import random
import statistics
import time

from tqdm import tqdm

from cando_sim.catalog import load_scenes
from cando_sim.plan import Plan
from cando_sim.symbolic.engine import solve
from cando_sim.symbolic.executor import NativeExecutor
from cando_sim.symbolic.up_validator import UPValidator


def mutate(plan: Plan, actions, rng: random.Random) -> Plan:
    steps = list(plan.actions)
    for _ in range(rng.randint(1, 3)):
        kind = rng.choice(["drop", "swap", "insert", "truncate"])
        i = rng.randrange(max(len(steps), 1))
        if kind == "drop" and steps:
            del steps[i]
        elif kind == "swap" and len(steps) > 1:
            j = rng.randrange(len(steps))
            steps[i], steps[j] = steps[j], steps[i]
        elif kind == "insert":
            steps.insert(i, rng.choice(actions))
        else:
            steps = steps[:i]
    return Plan(tuple(steps))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", help="Can-Do release folder (default: $CANDO_DATA)")
    ap.add_argument("--plans", type=int, default=3000, help="plans in the validator comparison")
    ap.add_argument("--skip-engine", action="store_true", help="skip the uncached A* timing")
    args = ap.parse_args()

    scenes = load_scenes("all", data=args.data).scenes
    rng = random.Random(0)

    # The workload: every scene's engine plan (cached) and reference plan, plus mutations.
    work: list[tuple[int, Plan]] = []
    bases: dict[int, list[Plan]] = {}
    for k, s in enumerate(tqdm(scenes, desc="engine plans (cached)", unit="scene")):
        r = solve(s)
        bases[k] = [p for p in (r.plan, s.reference_plan) if p is not None and p.actions]
    natives = {k: NativeExecutor(s) for k, s in enumerate(scenes)}
    keys = [k for k in bases if bases[k]]
    while len(work) < args.plans:
        k = rng.choice(keys)
        base = rng.choice(bases[k])
        work.append((k, base if rng.random() < 0.3 else mutate(base, natives[k].actions(), rng)))

    ups = {}
    t0 = time.perf_counter()
    for k in {k for k, _ in work}:
        ups[k] = UPValidator(scenes[k])
    up_setup = time.perf_counter() - t0

    t0 = time.perf_counter()
    up_verdicts = [ups[k].run(p) for k, p in tqdm(work, desc="unified-planning", unit="plan")]
    up_s = time.perf_counter() - t0

    reps, native_s = 0, 0.0
    while native_s < 1.0:
        t0 = time.perf_counter()
        native_verdicts = [natives[k].run(p) for k, p in work]
        native_s += time.perf_counter() - t0
        reps += 1
    same = sum(
        (a.valid, a.failed_step) == (b.valid, b.failed_step) for a, b in zip(native_verdicts, up_verdicts, strict=True)
    )
    valid = sum(v.valid for v in native_verdicts)

    native_rate = reps * len(work) / native_s
    up_rate = len(work) / up_s
    print(f"\nplans: {len(work)} over {len(set(k for k, _ in work))} scenes ({valid} valid)")
    print(f"native validator:           {native_rate:12,.0f} plans/s")
    print(f"unified-planning validator: {up_rate:12,.1f} plans/s   (+ {up_setup:.1f} s to build simulators)")
    print(f"ratio native / UP:          {native_rate / up_rate:12,.0f} x")
    print(f"identical verdicts:         {same} / {len(work)}")

    if args.skip_engine:
        return
    times = []
    unsolved = []
    for s in tqdm(scenes, desc="A* (uncached)", unit="scene"):
        r = solve(s, use_cache=False)
        times.append((r.seconds, s.id))
        if not r.solved:
            unsolved.append((s.id, r.reason))
    secs = [t for t, _ in times]
    worst = max(times)
    print(f"\nA* over {len(scenes)} scenes: median {statistics.median(secs):.3f} s, max {worst[0]:.3f} s ({worst[1]}),"
          f" total {sum(secs):.1f} s")  # fmt: skip
    for sid, why in unsolved:
        print(f"  unsolved {sid}: {why}")


if __name__ == "__main__":
    main()
