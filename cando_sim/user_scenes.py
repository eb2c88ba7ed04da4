"""User scenes: scene files, and folders of them, from anywhere, beside the built-ins.

Wherever a scene id is accepted, a path is too: a reference that ends in ``.yaml``,
``.yml`` or ``.json``, starts with ``/``, ``./``, ``../`` or ``~``, or names an existing
file or folder, is a path (a folder means every scene file directly in it).
``$CANDO_SCENES`` lists more files and folders (separated by ``os.pathsep``), whose scenes
join the ``user`` and ``all`` sources.

A user scene's id is ``user/<file stem>``, or the ``id`` its file gives
(:mod:`cando_sim.builtin`); it never takes a built-in's or a release row's place. Two
files that give one id: the first given loads, the other is an error that names both.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Iterable
from pathlib import Path

from cando_sim.builtin import SUFFIXES, load_scene_file
from cando_sim.scene import Scene, SceneError

__all__ = ["ENV_VAR", "UserLoad", "env_paths", "is_scene_path", "scene_files", "load_user_scenes"]

#: Environment variable listing user scene files and folders.
ENV_VAR = "CANDO_SCENES"
#: How a reference that can only be a path starts.
_PATH_STARTS = ("/", "./", "../", "~")


@dataclasses.dataclass(frozen=True)
class UserLoad:
    """The user scenes that loaded, and the files (or paths) that did not."""

    scenes: tuple[Scene, ...]
    errors: tuple[SceneError, ...]


def is_scene_path(ref: str | os.PathLike) -> bool:
    """Whether a scene reference is a path rather than an id."""
    if isinstance(ref, os.PathLike):
        return True
    text = str(ref)
    # No scene id starts like a path, so a missing folder is "no such folder", not "unknown scene".
    return text.lower().endswith(SUFFIXES) or text.startswith(_PATH_STARTS) or Path(text).expanduser().exists()


def env_paths() -> list[str]:
    """The files and folders ``$CANDO_SCENES`` lists."""
    return [p for p in os.environ.get(ENV_VAR, "").split(os.pathsep) if p.strip()]


def scene_files(path: str | os.PathLike) -> list[Path]:
    """The scene files a path names, resolved: the file itself, or those directly in a folder.

    Raises:
        SceneError: for a path that does not exist, or a folder with no scene files.
    """
    p = Path(path).expanduser()
    if p.is_dir():
        files = sorted(f.resolve() for f in p.iterdir() if f.suffix in SUFFIXES and f.name != "schema.json")
        if not files:
            patterns = ", ".join("*" + s for s in SUFFIXES)
            raise SceneError(f"no scene files ({patterns}) in this folder", source=str(path))
        return files
    if not p.exists():
        raise SceneError("no such file or folder", source=str(path))
    return [p.resolve()]


def load_user_scenes(paths: Iterable[str | os.PathLike] = (), *, env: bool = True) -> UserLoad:
    """Loads the scenes of ``paths``, then of ``$CANDO_SCENES`` (with ``env``), each file once.

    A file that does not validate, or gives an id an earlier file took, is an error; the
    rest still load.
    """
    scenes: list[Scene] = []
    errors: list[SceneError] = []
    seen: set[Path] = set()
    by_id: dict[str, str] = {}
    given = [(p, None) for p in paths] + [(p, f"${ENV_VAR} entry") for p in (env_paths() if env else [])]
    for path, origin in given:
        try:
            files = scene_files(path)
        except SceneError as err:
            errors.append(SceneError(err.detail, source=f"{origin} {err.source}") if origin else err)
            continue
        for file in files:
            if file in seen:
                continue
            seen.add(file)
            try:
                scene = load_scene_file(file, user=True)
            except SceneError as err:
                errors.append(err)
                continue
            if scene.id in by_id:
                errors.append(SceneError(f"scene id {scene.id!r} is already loaded from {by_id[scene.id]}; give one "
                                         "of them an id: of its own", source=str(file), field="id"))  # fmt: skip
                continue
            by_id[scene.id] = str(file)
            scenes.append(scene)
    return UserLoad(tuple(scenes), tuple(errors))
