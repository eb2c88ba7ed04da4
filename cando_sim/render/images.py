"""The images a planner's prompt carries: the release's originals, rendered views, or both.

:func:`renderer` has the signature :func:`cando_sim.planning.images_for` expects, so::

    images_for(scene, "rendered", renderer=cando_sim.render.renderer)

Rendered prompt images are the overview and the view of every location that holds
something at the start, at :data:`PROMPT_SIZE`, cached under the user's cache folder.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from cando_sim.planning import images_for
from cando_sim.scene import Scene

__all__ = ["PROMPT_SIZE", "default_out_dir", "renderer", "scene_images"]

#: Size of rendered prompt images, pixels (width, height).
PROMPT_SIZE = (640, 480)


def default_out_dir(scene: Scene) -> Path:
    """Where a scene's prompt renders are kept: ``$XDG_CACHE_HOME/cando-sim/renders/<scene>``."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "cando-sim" / "renders" / re.sub(r"[^A-Za-z0-9_.-]+", "_", scene.id)


def renderer(scene: Scene, *, out_dir=None) -> list[str]:
    """Renders (or finds cached) prompt views of ``scene`` and returns their paths.

    Args:
        scene: the scene.
        out_dir: where the files go (default: :func:`default_out_dir`).
    """
    from cando_sim.render.render import render_scene  # imports MuJoCo, so only when rendering

    manifest = render_scene(
        scene, views=("overview", "locations"), size=PROMPT_SIZE, kinds=("rgb",),
        out_dir=out_dir if out_dir is not None else default_out_dir(scene),
    )  # fmt: skip
    occupied = {loc for loc, objs in scene.initial.contents.items() if objs}
    keep = [v for v in manifest.views if v.kind == "overview" or v.location in occupied]
    return [str(Path(manifest.out_dir) / v.files["rgb"]) for v in keep]


def scene_images(scene: Scene, source: str = "original", *, out_dir=None) -> tuple[str, ...]:
    """The image paths of a scene for a prompt.

    Args:
        scene: the scene.
        source: ``original`` (the release's), ``rendered``, ``both`` or ``none``.
        out_dir: where rendered views go (default: :func:`default_out_dir`).

    Raises:
        ValueError: for an unknown source.
    """
    return images_for(scene, source, renderer=lambda s: renderer(s, out_dir=out_dir))
