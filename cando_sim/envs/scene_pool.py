"""The scenes an env is made with: a source, or a list of scene ids, scene files, folders and ``Scene`` objects.

Nothing here imports MuJoCo.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

from cando_sim.catalog import SOURCES, SceneSet, UnknownSceneError, load_scenes, source_of
from cando_sim.scene import Scene
from cando_sim.user_scenes import env_paths, is_scene_path, load_user_scenes

__all__ = ["SceneRef", "env_scenes"]

#: One item of ``scenes``: an id (``builtin/turn_off_stove``), a scene file or folder, or a scene.
SceneRef = str | os.PathLike | Scene

_SCENE_SETS: dict[tuple, SceneSet] = {}


def _load(source: str, data) -> SceneSet:
    """``load_scenes``, once per process for each source, data folder and ``$CANDO_SCENES`` (envs are made often)."""
    key = (source, None if data is None else str(data), tuple(env_paths()))
    if key not in _SCENE_SETS:
        _SCENE_SETS[key] = load_scenes(source, data=data)
    return _SCENE_SETS[key]


def _at(path) -> tuple[Scene, ...]:
    loaded = load_user_scenes([path], env=False)
    if loaded.errors:  # a scene the caller named that cannot load is an error, not a warning
        raise ValueError(f"scenes: {loaded.errors[0]}")
    return loaded.scenes


def env_scenes(scenes: str | SceneRef | Sequence[SceneRef], data=None) -> SceneSet:
    """The scenes ``scenes`` names, each once, in order.

    Args:
        scenes: a source (``builtin``, ``cando``, ``user``, ``all``), or one or a list of
            scene ids, scene files or folders (:mod:`cando_sim.user_scenes`) and ``Scene`` objects.
        data: the release folder for ``cando`` scenes.

    Raises:
        ValueError: naming the item that names no scene, a file that does not load, a scene
            that does not validate, or two different scenes of one id.
    """
    if isinstance(scenes, str) and scenes in SOURCES:
        found = _load(scenes, data)
        if not found.scenes:
            raise ValueError(f"scenes {scenes!r}: no scenes loaded")
        return SceneSet(found.scenes, found.errors)
    if isinstance(scenes, str) and not is_scene_path(scenes):
        raise ValueError(f"scenes {scenes!r}: expected one of {SOURCES}, a scene file or folder, or a list of scene "
                         "ids, paths and Scene objects")  # fmt: skip
    items = [scenes] if isinstance(scenes, str | os.PathLike | Scene) else list(scenes)
    if not items:
        raise ValueError("scenes: the list is empty; give scene ids, scene files or folders, or Scene objects")
    chosen: dict[str, Scene] = {}
    for item in items:
        if isinstance(item, Scene):
            item.validate()
            found = (item,)
        elif isinstance(item, str | os.PathLike) and is_scene_path(item):
            found = _at(item)
        elif isinstance(item, str):
            try:
                found = (_load(source_of(item), data).get(item),)
            except UnknownSceneError as err:
                raise ValueError(f"scenes: {err}") from None
        else:
            raise ValueError(f"scenes: {item!r} is a {type(item).__name__}; expected a scene id, a path or a Scene")
        for scene in found:
            kept = chosen.setdefault(scene.id, scene)
            same_file = bool(kept.source_ref) and kept.source_ref == scene.source_ref  # a file named twice is once
            if kept is not scene and not same_file:
                raise ValueError(f"scenes: two different scenes have the id {scene.id!r}; give one file an id: of "
                                 "its own")  # fmt: skip
    return SceneSet(tuple(chosen.values()), ())
