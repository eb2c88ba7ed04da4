"""Replays the A* engine's plan through ``CanDo-v13`` (``cando_sim.envs.ENV_ID``), one text action per step.

Usage::

    python examples/astar_agent.py --scene builtin/turn_off_stove
    python examples/astar_agent.py --scene cando/134 --seed 2

The engine's shortest plan (Fast Downward through unified-planning; cached on disk after
the first run) is stepped through the env with the :class:`~cando_sim.envs.TextActions`
wrapper. The episode terminates as soon as the goal holds, which is usually before the
plan's final ``done()``. The script prints each step and the dual verdict, and exits with
status 1 when the reward is not 1.0.
"""

from __future__ import annotations

import argparse
import sys

import gymnasium

import cando_sim  # noqa: F401 - registers ENV_ID
from cando_sim.envs import ENV_ID, TextActions
from cando_sim.symbolic.engine import solve


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="builtin/turn_off_stove", help="scene id (default: %(default)s)")
    parser.add_argument("--data", help="the Can-Do release folder, for cando/N scenes")
    parser.add_argument("--seed", type=int, default=0, help="seeds the env (start poses)")
    args = parser.parse_args(argv)

    env = TextActions(gymnasium.make(ENV_ID, scenes=[args.scene], data=args.data))
    obs, info = env.reset(seed=args.seed)
    engine = solve(env.unwrapped.scene)
    if not engine.solved:
        print(f"{info['scene']}: no A* plan ({engine.reason})")
        return 1
    print(f"{info['scene']}: {obs['instruction']}")
    print(f"A* plan ({len(engine.plan)} actions): {engine.plan}")
    reward, terminated, truncated = 0.0, False, False
    for action in engine.plan:
        obs, reward, terminated, truncated, info = env.step(str(action))
        physics = f"{info['failure']}: {info['failure_detail']}" if info["failure"] else "agrees"
        print(f"  {info['step']:3d}  {info['action']:<32} reward {reward:.1f}  sim {info['sim_time_s']:6.1f} s  "
              f"physics {physics}")  # fmt: skip
        if terminated or truncated:
            break
    print(f"{'terminated' if terminated else 'truncated' if truncated else 'plan ended'} after {info['step']} steps")
    print(f"symbolic: {'valid' if info['symbolic_valid'] else 'invalid'} ({info['symbolic_reason']})")
    physical = "success" if info["physical_success"] else f"failure {info['failure']}: {info['failure_detail']}"
    divergence = f", diverged at step {info['divergence_step']}" if info["divergence_step"] >= 0 else ""
    print(f"physical: {physical}{divergence}")
    print(f"reward: {reward:.1f}")
    env.close()
    return 0 if reward == 1.0 else 1


if __name__ == "__main__":
    sys.exit(main())
