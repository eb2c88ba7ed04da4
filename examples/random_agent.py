"""A random agent in ``CanDo-v13`` (``cando_sim.envs.ENV_ID``): each step samples an action the mask allows now.

Usage::

    python examples/random_agent.py --scene builtin/turn_off_stove
    python examples/random_agent.py --scene cando/12 --seed 3 --episodes 2 --max-steps 10

Each step runs the chosen primitive in physics; the script prints the action, the reward
and what physics made of it, then the episode's dual verdict. Release scenes (``cando/N``)
need the Can-Do data (``--data`` or ``$CANDO_DATA``).
"""

from __future__ import annotations

import argparse

import gymnasium

import cando_sim  # noqa: F401 - registers ENV_ID
from cando_sim.envs import ENV_ID


def _physics(info: dict) -> str:
    if info["failure"]:
        return f"{info['failure']}: {info['failure_detail']}"
    return "goal holds" if info["physical_success"] else "agrees with the symbols"


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="builtin/turn_off_stove", help="scene id (default: %(default)s)")
    parser.add_argument("--data", help="the Can-Do release folder, for cando/N scenes")
    parser.add_argument("--seed", type=int, default=0, help="seeds the env (start poses) and the agent")
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--max-steps", type=int, default=40, help="truncate an episode after this many steps")
    args = parser.parse_args(argv)

    env = gymnasium.make(ENV_ID, scenes=[args.scene], data=args.data, max_episode_steps=args.max_steps)
    env.action_space.seed(args.seed)
    for episode in range(args.episodes):
        obs, info = env.reset(seed=args.seed + episode)
        print(f"episode {episode}: {info['scene']}, {len(info['actions'])} grounded actions, "
              f"start-pose seed {info['pose_seed']}")  # fmt: skip
        print(f"  instruction: {obs['instruction']}")
        total = 0.0
        while True:
            action = env.action_space.sample(mask=info["action_mask"])  # only what applies now
            obs, reward, terminated, truncated, info = env.step(action)
            total += reward
            print(f"  {info['step']:3d}  {info['action']:<32} reward {reward:.1f}  "
                  f"sim {info['sim_time_s']:6.1f} s  physics: {_physics(info)}")  # fmt: skip
            if terminated or truncated:
                break
        end = "terminated" if terminated else "truncated"
        print(f"  {end} after {info['step']} steps, return {total:.1f}")
        print(f"  symbolic: {'valid' if info['symbolic_valid'] else 'invalid'} ({info['symbolic_reason']})")
        print(f"  physical: {'success' if info['physical_success'] else 'failure'} ({_physics(info)})")
    env.close()


if __name__ == "__main__":
    main()
