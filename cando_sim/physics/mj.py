"""MuJoCo and dm_control, imported only after the OpenGL backend is chosen.

Both fix their OpenGL backend when first imported (see :mod:`cando_sim.render.backend`),
so every physics module imports them from here rather than directly.
"""

from cando_sim.render import backend as _backend

_backend.configure()

import mujoco  # noqa: E402
from dm_control import mjcf  # noqa: E402
from dm_control.rl.control import PhysicsError  # noqa: E402

__all__ = ["mujoco", "mjcf", "PhysicsError"]
