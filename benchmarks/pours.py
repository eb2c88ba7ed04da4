"""Eight pours of the release and the built-ins, one line each: where the liquid landed.

Each pour is set up by the verbs before it (go, pick, and go to the target where the plan
does), under the ``ideal`` robot, and the pour verb's own verdict is printed with the wall
time of the pour. A probe for tuning the pour primitive: it prints, it never asserts.

Usage: python benchmarks/pours.py [--seeds 3]
"""

from __future__ import annotations

import multiprocessing
import time
import warnings

#: (scene, seed, verbs before the pour, the pour's target)
POURS = (
    ("builtin/water_the_fern", 0, (("go", "back door shelf"), ("pick", "green watering can"), ("go", "windowsill")),
     "potted fern"),
    ("builtin/water_the_fern", 1, (("go", "back door shelf"), ("pick", "green watering can"), ("go", "windowsill")),
     "potted fern"),
    ("cando/11", 0, (("go", "table"), ("pick", "tea canister")), "cup"),
    ("cando/11", 1, (("go", "table"), ("pick", "thermos")), "cup"),
    ("cando/19", 0, (("go", "table"), ("pick", "coffee jar")), "cup"),
    ("cando/134", 0, (("go", "coffee table"), ("pick", "kettle")), "teacup"),
    ("builtin/frying_oil_disposal", 0, (("go", "frying pan"), ("pick", "frying pan"), ("go", "empty steel tin")),
     "empty steel tin"),
    ("builtin/frying_oil_disposal", 1, (("go", "frying pan"), ("pick", "frying pan"), ("go", "empty steel tin")),
     "empty steel tin"),
)  # fmt: skip


def pour_once(job) -> str:
    warnings.simplefilter("ignore")
    from cando_sim.catalog import load_scenes
    from cando_sim.physics.liquids import liquid_fractions
    from cando_sim.physics.primitives import Controller, PrimitiveError
    from cando_sim.physics.world import build_world

    sid, seed, before, target = job
    scene = load_scenes("cando" if sid.startswith("cando/") else "builtin").get(sid)
    world = build_world(scene, seed=seed, robot="ideal")
    ctrl = Controller(world, world.physics())
    ctrl.wait(1.0)
    for verb, arg in before:
        getattr(ctrl, verb)(arg)
    start = time.perf_counter()
    try:
        ctrl.pour(target)
        verdict = "poured"
    except PrimitiveError as e:
        verdict = f"{e.reason}: {e.detail}"
    wall = time.perf_counter() - start
    fractions = liquid_fractions(world, ctrl.physics, ctrl.facts)
    where = {name: f for name, f in fractions.items() if name in world.liquid_particles}
    return f"{sid} seed {seed} -> {target}: {verdict} {where} [{wall:.1f} s]"


def main() -> None:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=0, help="run every set-up for seeds 0..N-1 instead")
    args = parser.parse_args()
    jobs = POURS
    if args.seeds:
        setups = dict.fromkeys((sid, before, target) for sid, _, before, target in POURS)
        jobs = [(sid, seed, before, target) for sid, before, target in setups for seed in range(args.seeds)]
    start = time.perf_counter()
    with multiprocessing.Pool(2) as pool:
        for line in pool.map(pour_once, jobs):
            print(line)
    print(f"{len(jobs)} pours in {time.perf_counter() - start:.0f} s")


if __name__ == "__main__":
    main()
