"""The Gymnasium env ``CanDo-v13`` (:data:`ENV_ID`, registered by ``import cando_sim``).

The public names load lazily (PEP 562): ``cando_sim.envs.actions`` and this package import
without MuJoCo; :class:`CanDoEnv` and :class:`TextActions` import it when first used.

Example::

    import gymnasium
    import cando_sim
    from cando_sim.envs import ENV_ID  # "CanDo-v13"

    env = gymnasium.make(ENV_ID, scenes="builtin", render_mode="rgb_array")
    obs, info = env.reset(seed=0, options={"scene": "builtin/turn_off_stove"})
    obs, reward, terminated, truncated, info = env.step(info["actions"].index("go(gas stove)"))

Versioning follows Gymnasium's practice: the version in the id moves whenever an episode's
dynamics or its judging change, that is on every bump of ``PHYSICS_VERSION`` or of the
symbolic ``DOMAIN_VERSION`` (``CHANGELOG.md``). Only the newest id is registered, so
``gymnasium.make("CanDo-v0")`` raises Gymnasium's ``DeprecatedEnv``, naming the newest id.
"""

from __future__ import annotations

import importlib

__all__ = ["ENV_ID", "ENV_NAME", "ENV_VERSIONS", "CanDoEnv", "TextActions", "MAX_ACTIONS", "ActionSet",
           "TextActionError"]  # fmt: skip

#: The env's family name; an id is ``f"{ENV_NAME}-v{N}"``.
ENV_NAME = "CanDo"
#: Every env version and the ``(PHYSICS_VERSION, DOMAIN_VERSION)`` whose episodes it names. One
#: version per change of dynamics or judging; v1 to v3 were physics 1 to 3, published as
#: ``CanDo-v0`` before the id moved (``CHANGELOG.md``). A test holds the newest to the code's.
ENV_VERSIONS: dict[int, tuple[int, int]] = {
    4: (4, 1),
    5: (5, 1),
    6: (6, 1),
    7: (7, 1),
    8: (8, 1),
    9: (9, 1),
    10: (10, 1),
    11: (11, 1),
    12: (12, 1),
    13: (13, 1),
}
#: The id to make: ``gymnasium.make(ENV_ID)``. Nothing else spells the id.
ENV_ID = f"{ENV_NAME}-v{max(ENV_VERSIONS)}"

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
