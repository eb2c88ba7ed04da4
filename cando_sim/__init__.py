"""cando-sim: a physics-grounded benchmark for embodied planning, built on Can-Do."""

import gymnasium as _gymnasium

__version__ = "0.1.0"

# The env, by entry point string: importing cando_sim does not import MuJoCo.
if "CanDo-v0" not in _gymnasium.registry:
    _gymnasium.register(id="CanDo-v0", entry_point="cando_sim.envs.cando_env:CanDoEnv", max_episode_steps=40)
