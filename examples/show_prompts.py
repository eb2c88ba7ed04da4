"""Prints the full NeuroGround prompt (text and image list) for one scene per category.

Usage::

    python examples/show_prompts.py                      # built-in scenes (text only)
    python examples/show_prompts.py --strategy cot       # another strategy's prompt
    python examples/show_prompts.py --data ../shared/cando-data   # release scenes, with images
    python examples/show_prompts.py --guidance initial   # the guided settings

The demonstration is chosen as an evaluation would: another scene of the same category,
picked deterministically, showing its reference plan (or, where that is invalid, the
engine's plan).
"""

from __future__ import annotations

import argparse

from cando_sim.builtin import load_builtin
from cando_sim.planning import Guidance, choose_demonstration, make_task
from cando_sim.release import load_release
from cando_sim.scene import Category
from cando_sim.symbolic import engine
from cando_sim.symbolic.executor import NativeExecutor
from policies.prompts import Strategy, render_prompt


def _demo_plans(scenes):
    """Scene id -> the plan a demonstration shows: the valid reference plan, else the engine's."""
    plans = {}
    for s in scenes:
        if s.reference_plan is not None and NativeExecutor(s).run(s.reference_plan).valid:
            plans[s.id] = s.reference_plan
    return plans


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", help="a Can-Do release folder; default: the built-in scenes")
    parser.add_argument("--strategy", default=Strategy.NEUROGROUND.value, choices=[s.value for s in Strategy])
    parser.add_argument("--guidance", default=Guidance.NONE.value, choices=[g.value for g in Guidance])
    args = parser.parse_args(argv)

    scenes = load_release(args.data).scenes if args.data else load_builtin().scenes
    plans = _demo_plans(scenes)
    for category in Category:
        pool = sorted((s for s in scenes if s.category == category), key=lambda s: s.id)
        if not pool:
            continue
        scene = pool[0]
        demo = choose_demonstration(scene, scenes, plans)
        if demo is None:
            # No valid reference plan in the category: fall back to the engine's plans.
            plans |= {s.id: r.plan for s in pool if s.id != scene.id and (r := engine.solve(s)).solved}
            demo = choose_demonstration(scene, scenes, plans)
        task = make_task(scene, guidance=args.guidance, demonstration=demo)
        print(f"{'#' * 100}\n# {category.value}: {scene.id} (demonstration: {demo.scene_id if demo else 'none'})")
        print(f"{'#' * 100}\n")
        print(render_prompt(task, args.strategy))


if __name__ == "__main__":
    main()
