"""The Gymnasium env ``CanDo-v0`` (registered by ``import cando_sim``).

The public names load lazily (PEP 562): ``cando_sim.envs.actions`` and this package import
without MuJoCo; :class:`CanDoEnv` and :class:`TextActions` import it when first used.

Example::

    import gymnasium
    import cando_sim  # registers CanDo-v0

    env = gymnasium.make("CanDo-v0", scenes="builtin", render_mode="rgb_array")
    obs, info = env.reset(seed=0, options={"scene": "builtin/turn_off_stove"})
    obs, reward, terminated, truncated, info = env.step(info["actions"].index("go(gas stove)"))
"""

from __future__ import annotations

import importlib

__all__ = ["CanDoEnv", "TextActions", "MAX_ACTIONS", "ActionSet", "TextActionError"]

_HOME = {
    "CanDoEnv": "cando_sim.envs.cando_env",
    "TextActions": "cando_sim.envs.cando_env",
    "MAX_ACTIONS": "cando_sim.envs.actions",
    "ActionSet": "cando_sim.envs.actions",
    "TextActionError": "cando_sim.envs.actions",
}


def __getattr__(name: str):
    if name in _HOME:
        return getattr(importlib.import_module(_HOME[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
