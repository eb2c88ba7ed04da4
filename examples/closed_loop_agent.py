"""Closed-loop planning through the gym env: a model plans, the env executes, the model replans from feedback.

Usage::

    python examples/closed_loop_agent.py --scene builtin/green_pear --planner direct --model openai:gpt-4o
    python examples/closed_loop_agent.py --scene builtin/green_pear --model openai:my-vlm \\
        --base-url http://127.0.0.1:8000/v1 --max-replans 3 --feedback physical --images none

The planner (``direct``, ``cot`` or ``neuroground``, or any ``MODULE:NAME`` with ``replan``)
writes a plan; each action is stepped through ``gymnasium.make(ENV_ID)`` with the
:class:`~cando_sim.envs.TextActions` wrapper. When a step fails (symbolically, physically,
or as an action the scene does not have), or the episode ends with the goal unmet, the
planner's ``replan(task, history)`` gets the steps with their verdicts (as ``--feedback``
says), the unmet goal facts and the current overview (unless ``--images none``), and
returns the rest of the plan.

The env ends an episode at a failed step (nothing the agent does can succeed physically
after that), so the agent resets it with the same seed and replays the actions that took
effect before it goes on: the same world and the same state, since the env is
deterministic, when the failed step moved nothing (an unknown name, a thing out of reach).
``cando eval --closed-loop`` does the same without the replay, in one episode
(:mod:`cando_sim.closed_loop`). Exits 0 on success, 1 otherwise, 3 when the model cannot
be reached.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import cv2
import gymnasium

import cando_sim  # noqa: F401 - registers the env
from cando_sim.catalog import load_scenes, source_of
from cando_sim.envs import ENV_ID, TextActionError, TextActions
from cando_sim.planners import build_planner, task_for
from cando_sim.planning import ReplanHistory, StepFeedback, is_closed_loop

#: The size of the current views the model sees, pixels.
SIZE = (320, 240)


def _feedback(index, action, attempt, info, mode, error=None) -> StepFeedback:
    """One step as the planner sees it, from the env's info (or a text action the env refused)."""
    sym, phys = mode in ("symbolic", "both"), mode in ("physical", "both")
    if error is not None:  # not an action of this scene: nothing was stepped
        sym_ok, sym_reason, phys_ok, failure, detail = False, str(error), False, "precondition", str(error)
    else:
        sym_ok = info["failed_step"] != index
        sym_reason = None if sym_ok else info["symbolic_reason"]
        failure = info["failure"] if info["failure"] not in ("", "goal") else None
        phys_ok, detail = failure is None, info["failure_detail"] if failure else ""
    return StepFeedback(index=index, action=action, attempt=attempt, symbolic_ok=sym_ok if sym else None,
                        symbolic_reason=sym_reason if sym else None, physical_ok=phys_ok if phys else None,
                        physical_failure=failure if phys else None,
                        physical_detail=detail if phys else None)  # fmt: skip


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="builtin/green_pear", help="scene id (default: %(default)s)")
    parser.add_argument("--planner", default="direct", help="a planner with replan (default: %(default)s)")
    parser.add_argument("--model", required=True, help="provider:name, e.g. openai:gpt-4o")
    parser.add_argument("--base-url", help="an OpenAI-compatible server")
    parser.add_argument("--max-replans", type=int, default=3, help="the replan budget (default: %(default)s)")
    parser.add_argument("--feedback", choices=("symbolic", "physical", "both"), default="both")
    parser.add_argument("--images", choices=("rendered", "none"), default="rendered", help="current views or none")
    parser.add_argument("--seed", type=int, default=0, help="seeds the env (start poses)")
    parser.add_argument("--data", help="the Can-Do release folder, for cando/N scenes")
    args = parser.parse_args(argv)

    planner = build_planner(args.planner, {"base_url": args.base_url}, model=args.model)
    if not is_closed_loop(planner):
        print(f"planner {args.planner} has no replan(task, history): it is open-loop", file=sys.stderr)
    env = TextActions(gymnasium.make(ENV_ID, scenes=[args.scene], data=args.data, size=SIZE))
    views = Path(tempfile.mkdtemp(prefix="cando-agent-"))
    obs, info = env.reset(seed=args.seed)
    scene = env.unwrapped.scene
    pool = load_scenes(source_of(scene.id), data=args.data).scenes
    task = task_for(scene, pool, images="none")
    print(f"{scene.id}: {obs['instruction']}")
    output = planner.plan(task, None)  # the ground truth stays with the env
    steps: list[StepFeedback] = []
    kept: list[str] = []
    plans: list[str] = []
    for attempt in range(args.max_replans + 1):
        if output.meta.get("model_error"):
            print(f"model error: {output.error}", file=sys.stderr)
            return 3
        if output.plan is None:
            print(f"plan {attempt}: no plan ({output.error})")
            return 1
        plans.append(output.plan_text)
        print(f"plan {attempt}: {output.plan_text}")
        taken, trigger, reward, ended = [], "goal not met", 0.0, False
        for action in output.plan.actions:
            text, index = str(action), len(kept) + len(taken)
            try:
                obs, reward, terminated, truncated, info = env.step(text)
            except TextActionError as err:  # not an action of this scene: the episode goes on
                steps.append(_feedback(index, text, attempt, info, args.feedback, err))
                print(f"  {index:2d}  {text:28s}  refused: {err}")
                trigger = "failed step"
                break
            taken.append(text)
            steps.append(_feedback(index, text, attempt, info, args.feedback))
            print(f"  {index:2d}  {text:28s}  reward {reward:.0f}  {info['failure'] or 'ok'} {info['failure_detail']}")
            if terminated or truncated:
                ended = True
                failed = info["failed_step"] == index or info["failure"] not in ("", "goal")
                trigger = "failed step" if failed else "goal not met"
                break
        if reward == 1.0:
            print(f"success after {attempt} replan{'s' * (attempt != 1)}")
            return 0
        if attempt == args.max_replans or not is_closed_loop(planner):
            break
        last_failed = trigger == "failed step" and taken and steps[-1].action == taken[-1]
        kept += [a for a in (taken[:-1] if last_failed else taken) if a != "done()"]
        image = views / f"replan{attempt + 1}.png"
        cv2.imwrite(str(image), obs["image"][..., ::-1])
        unmet = info["failure_detail"].split("; ") if info["failure"] == "goal" else []
        history = ReplanHistory(
            steps=tuple(steps), trigger=trigger, kept=tuple(kept), plans=tuple(plans), replan=attempt + 1,
            max_replans=args.max_replans, feedback=args.feedback,
            unmet_symbolic=(info["symbolic_reason"],) if args.feedback != "physical" else None,
            unmet_physical=tuple(unmet) if args.feedback != "symbolic" else None,
            images=(str(image),) if args.images == "rendered" else (),
        )  # fmt: skip
        output = planner.replan(task, history)
        if output.plan is not None and ended:  # the env ended the episode: replay what took effect
            obs, info = env.reset(seed=args.seed)
            for text in kept:
                obs, reward, terminated, truncated, info = env.step(text)
    print(f"no success within {args.max_replans} replans")
    return 1


if __name__ == "__main__":
    sys.exit(main())
