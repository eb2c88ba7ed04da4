"""cando-sim: a physics-grounded benchmark for embodied planning, built on Can-Do."""

import gymnasium as _gymnasium

from cando_sim.envs import ENV_ID as _ENV_ID

__version__ = "0.1.0"
__all__ = ["evaluate", "__version__"]

# The env, by entry point string: importing cando_sim does not import MuJoCo. The entry point is a
# function, not the class, so gymnasium.make passes render_mode="human" on to be refused (see make_env).
# Only the newest version is registered: an older id raises gymnasium's DeprecatedEnv naming this one.
if _ENV_ID not in _gymnasium.registry:
    _gymnasium.register(id=_ENV_ID, entry_point="cando_sim.envs.cando_env:make_env", max_episode_steps=40)


def __getattr__(name: str):
    # cando_sim.evaluate loads the evaluation package on first use, so `import cando_sim` stays cheap.
    if name == "evaluate":
        from cando_sim.evaluation.api import evaluate

        return evaluate
    raise AttributeError(f"module 'cando_sim' has no attribute {name!r}")
