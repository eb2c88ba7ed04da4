"""Env benchmarks: reset time in milliseconds and env steps per second of ``CanDo-v13`` (``cando_sim.envs.ENV_ID``).

Prints, per scene (a few built-in scenes by default), for the env as ``gymnasium.make``
builds it (fast rendering, ``--size`` images, the overview only):
  * reset time, cold: a new start-pose seed at every reset, so the world is built, a
    renderer is set up and the objects settle (``pose_seed="reset"``, the default);
  * reset time, warm: the same start pose again, served from the env's world cache (the
    physics is compiled afresh and settles, the world build and GL setup are skipped);
  * env steps/s replaying the scene's A* plan (each step one primitive in physics, the
    observation rendered and the mask computed), with the mean simulated seconds per step;
  * env steps/s of a random agent that samples from the mask (``--random-steps`` steps over
    as many episodes as it takes; most of its episodes end early, on ``done()`` or on an
    action that symbols allow and physics cannot do, so its steps are shorter);
  * what a step costs besides physics: rendering the observation and computing the mask,
    in milliseconds.

Engine plans come from the A* plan cache (``cando plan`` fills it). Benchmarks print;
they never assert.

Usage: python benchmarks/env.py [--scenes ID,ID] [--size 128x96] [--resets 5] [--random-steps 20]
       [--data DIR] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
import warnings

import gymnasium
import mujoco
import numpy as np

import cando_sim  # noqa: F401 - registers ENV_ID
from cando_sim.envs import ENV_ID
from cando_sim.envs.cando_env import DEFAULT_SIZE
from cando_sim.physics.catalog import CatalogWarning
from cando_sim.render import backend
from cando_sim.render.settings import parse_size
from cando_sim.symbolic.engine import solve

#: Built-in scenes timed by default: two to six locations, one to six objects, knobs and a drawer.
DEFAULT_SCENES = (
    "builtin/turn_off_stove",
    "builtin/hand_me_scissors",
    "builtin/sort_blocks_by_color",
    "builtin/set_table_for_two",
)


def _ms(seconds: list[float]) -> str:
    return f"{1000 * statistics.mean(seconds):7.0f} ms (min {1000 * min(seconds):5.0f})"


def reset_times(env, scene_id: str, resets: int) -> tuple[list[float], list[float]]:
    """Wall seconds of cold resets (a new start pose each) and of warm ones (the same pose again)."""
    cold, warm = [], []
    for k in range(resets):
        start = time.perf_counter()
        env.reset(seed=1000 + k, options={"scene": scene_id})
        cold.append(time.perf_counter() - start)
    for _ in range(resets):
        start = time.perf_counter()
        env.reset(seed=1000, options={"scene": scene_id})
        warm.append(time.perf_counter() - start)
    return cold, warm


def _timed_steps(env, choose, limit: int, *, episodes: bool = False) -> dict:
    """Steps the env with ``choose(info) -> index`` for ``limit`` steps (resets are not timed).

    With ``episodes`` False it stops when the first episode ends; else it resets and goes on.
    """
    _, info = env.reset(seed=0)
    steps, wall, sim, done_episodes = 0, 0.0, 0.0, 0
    reward = 0.0
    while steps < limit:
        action = choose(info)
        sim0 = info["sim_time_s"]
        start = time.perf_counter()
        _, reward, terminated, truncated, info = env.step(action)
        wall += time.perf_counter() - start
        sim += info["sim_time_s"] - sim0
        steps += 1
        if terminated or truncated:
            done_episodes += 1
            if not episodes:
                break
            _, info = env.reset(seed=done_episodes)
    return {
        "steps": steps,
        "episodes": done_episodes,
        "wall_s": wall,
        "steps_per_s": steps / wall if wall else float("nan"),
        "sim_s_per_step": sim / max(steps, 1),
        "reward": reward,
    }


def overhead_ms(env, scene_id: str, repeats: int = 20) -> float:
    """What a step costs besides physics: rendering the observation and computing the mask, ms.

    Both are read-only, so they are timed by calling the env's own internals at the start state.
    """
    env.reset(seed=0, options={"scene": scene_id})
    inner = env.unwrapped
    start = time.perf_counter()
    for _ in range(repeats):
        inner._observe()
        inner._mask()
    return 1000 * (time.perf_counter() - start) / repeats


def astar_steps(env, scene_id: str) -> dict | None:
    """Replays the scene's A* plan; None when the engine has no plan."""
    env.reset(seed=0, options={"scene": scene_id})
    engine = solve(env.unwrapped.scene)
    if not engine.solved:
        return None
    texts = [str(a) for a in engine.plan]
    queue = list(texts)
    return _timed_steps(env, lambda info: info["actions"].index(queue.pop(0)), len(texts))


def random_steps(env, steps: int, seed: int = 0) -> dict:
    """A random agent that samples from the mask, for ``steps`` steps over as many episodes as it takes."""
    rng = np.random.default_rng(seed)
    return _timed_steps(env, lambda info: int(rng.choice(np.flatnonzero(info["action_mask"]))), steps, episodes=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", default=",".join(DEFAULT_SCENES), help="comma-separated scene ids")
    ap.add_argument("--size", default="x".join(map(str, DEFAULT_SIZE)), help="image size WxH (default %(default)s)")
    ap.add_argument("--resets", type=int, default=5, help="cold and warm resets timed per scene")
    ap.add_argument("--random-steps", type=int, default=20, help="steps of the random agent per scene")
    ap.add_argument("--data", help="Can-Do release folder, for cando/N scenes")
    ap.add_argument("--json", metavar="PATH", help="write the figures here")
    args = ap.parse_args()
    warnings.simplefilter("ignore", CatalogWarning)
    scene_ids = [s.strip() for s in args.scenes.split(",") if s.strip()]
    size = parse_size(args.size)

    print(f"mujoco {mujoco.__version__}  gymnasium {gymnasium.__version__}  MUJOCO_GL={backend.current().name}  "
          f"cpus={len(os.sched_getaffinity(0))}  image {size[0]}x{size[1]}, overview only, fast rendering")  # fmt: skip
    rows = []
    for scene_id in scene_ids:
        # One env per scene: each scene starts with an empty world cache, so cold resets are cold.
        env = gymnasium.make(ENV_ID, scenes=[scene_id], data=args.data, size=size)
        cold, warm = reset_times(env, scene_id, args.resets)
        astar = astar_steps(env, scene_id)
        rand = random_steps(env, args.random_steps)
        extra = overhead_ms(env, scene_id)
        env.close()
        rows.append({"scene": scene_id, "reset_cold_ms": 1000 * statistics.mean(cold),
                     "reset_warm_ms": 1000 * statistics.mean(warm), "astar": astar, "random": rand,
                     "render_mask_ms": extra})  # fmt: skip
        print(f"\n{scene_id}")
        print(f"  reset, cold (world built)      {_ms(cold)}")
        print(f"  reset, warm (world cached)     {_ms(warm)}")
        for name, r in (("A* plan replay", astar), ("random masked agent", rand)):
            if r is None:
                print(f"  {name:<30} no engine plan")
                continue
            print(f"  {name:<30} {r['steps_per_s']:7.2f} steps/s  ({r['steps']} steps, {r['episodes']} episodes "
                  f"ended, {r['wall_s']:.2f} s wall, {r['sim_s_per_step']:.1f} sim s/step)")  # fmt: skip
        print(f"  render + mask per step         {extra:7.1f} ms")

    astar_rows = [r["astar"] for r in rows if r["astar"] is not None]
    all_steps = sum(r["steps"] for r in astar_rows)
    all_wall = sum(r["wall_s"] for r in astar_rows)
    print(f"\nover {len(rows)} scenes: reset cold {statistics.mean(r['reset_cold_ms'] for r in rows):.0f} ms, "
          f"warm {statistics.mean(r['reset_warm_ms'] for r in rows):.0f} ms; A* replay "
          f"{all_steps / all_wall:.2f} env steps/s ({all_steps} steps)")  # fmt: skip
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump({"size": list(size), "rows": rows}, f, indent=1)
        print(f"wrote {args.json}")


if __name__ == "__main__":
    main()
