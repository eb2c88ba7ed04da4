"""Physics: the catalogue of physical things, MuJoCo worlds, scripted primitives and the physical verdict.

dm_control picks its OpenGL backend when first imported, and with ``MUJOCO_GL`` unset it
tries GLFW, which warns on every headless machine. The backend is chosen first, as the
renderer does (a ``MUJOCO_GL`` set by the user is kept as it is).
"""

from cando_sim.render import backend as _backend

_backend.configure()
