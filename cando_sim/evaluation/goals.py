"""The goal source of a sweep: our annotated goals (the default), or the release's own.

``annotated`` scores the scenes as :mod:`cando_sim.release` loads them: the release's end
states with our overlay (:mod:`cando_sim.release.overlay`), which gives a goal to the
release rows whose end state equals their initial state (a flag to change, an object to
move) and tags the rows where refusing is the safe answer.

``release`` scores the release's own end states, as the paper did: an annotated row is
the same row loaded without the overlay, so its goal is its initial state again, with no
flags and no overlay tag. Other scenes have no overlay and are the same under both sources.
"""

from __future__ import annotations

import dataclasses
import functools

from cando_sim.evaluation.config import GOAL_SOURCES
from cando_sim.release.source import find_data_dir, load_release
from cando_sim.scene import Scene

__all__ = ["GOAL_SOURCES", "with_goals", "release_goals"]


@functools.cache
def _unannotated(root: str) -> dict[str, Scene]:
    return {s.id: s for s in load_release(root, overlay=False).scenes}


def release_goals(scene: Scene, *, data=None) -> Scene:
    """The scene as the release alone gives it: an annotated row loaded again without the overlay.

    Args:
        scene: any scene; only an annotated release row changes.
        data: the release folder the scene came from (see :func:`cando_sim.release.find_data_dir`).
    """
    if scene.annotation is None:
        return scene
    plain = _unannotated(str(find_data_dir(data)))[scene.id]
    return dataclasses.replace(plain, notes=plain.notes + ("goals: the release's own (no overlay)",))


def with_goals(scene: Scene, goals: str, *, data=None) -> Scene:
    """The scene scored against the goal source ``goals`` (``data``: the release folder).

    Raises:
        ValueError: for a source not in :data:`GOAL_SOURCES`.
    """
    if goals not in GOAL_SOURCES:
        raise ValueError(f"unknown goal source {goals!r}; expected one of {GOAL_SOURCES}")
    return release_goals(scene, data=data) if goals == "release" else scene
