"""Headless rendering of scenes: RGB, depth, segmentation and set-of-marks images.

The public names load lazily (PEP 562), so that ``import cando_sim.render.cli`` (which the
``cando`` parser needs) neither imports MuJoCo nor probes OpenGL backends. The modules that
import MuJoCo choose the backend first; see :mod:`cando_sim.render.backend`.

Example::

    from cando_sim.render import render_scene
    manifest = render_scene(scene, views=("overview", "locations"), kinds=("rgb", "seg"), out_dir="out")
"""

from __future__ import annotations

import importlib

__all__ = [
    "BackendError",
    "RenderManifest",
    "RenderSettings",
    "SceneRenderer",
    "contact_sheet",
    "render_scene",
    "renderer",
    "scene_images",
]

_HOME = {
    "BackendError": "cando_sim.render.backend",
    "RenderManifest": "cando_sim.render.render",
    "RenderSettings": "cando_sim.render.render",
    "SceneRenderer": "cando_sim.render.render",
    "render_scene": "cando_sim.render.render",
    "contact_sheet": "cando_sim.render.sheet",
    "renderer": "cando_sim.render.images",
    "scene_images": "cando_sim.render.images",
}


def __getattr__(name: str):
    if name in _HOME:
        return getattr(importlib.import_module(_HOME[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
