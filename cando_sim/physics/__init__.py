"""Physics: the catalogue of physical things, MuJoCo worlds, scripted primitives and the physical verdict.

Importing this package is cheap: it imports neither MuJoCo nor dm_control, so the CLI can
build its parser (and ``cando scenes`` can run) without probing OpenGL. The modules that
need MuJoCo import it through :mod:`cando_sim.physics.mj`, which chooses the backend first.
"""

from cando_sim.physics.version import PHYSICS_VERSION

__all__ = ["PHYSICS_VERSION"]
