"""Finding scenes by id across the sources: the Can-Do release, ``scenes/`` and the user's scene files.

``user`` is the scenes of the paths given and of ``$CANDO_SCENES`` (:mod:`cando_sim.user_scenes`),
always beside the built-ins; ``all`` is the three together.
"""

from __future__ import annotations

import dataclasses
import difflib
import os
from collections.abc import Sequence

from cando_sim.builtin import load_builtin
from cando_sim.release import load_release
from cando_sim.scene import Scene
from cando_sim.user_scenes import load_user_scenes

__all__ = ["SceneSet", "load_scenes", "source_of", "demonstration_sources", "SOURCES", "UnknownSceneError"]

SOURCES = ("cando", "builtin", "user", "all")
#: Where a bare name is looked up, in order.
_PREFIXES = ("cando", "builtin", "user")


class UnknownSceneError(KeyError):
    """A scene id that no source has; the message suggests close ids."""

    def __str__(self) -> str:
        return self.args[0]


@dataclasses.dataclass(frozen=True)
class SceneSet:
    """Scenes from one or both sources, and what failed to load (``(where, message)``)."""

    scenes: tuple[Scene, ...]
    errors: tuple[tuple[str, str], ...]

    def get(self, ref: str) -> Scene:
        """Finds a scene by id: ``cando/12``, ``builtin/spill_cleanup``, ``user/mine``, ``12`` or ``spill_cleanup``.

        Raises:
            UnknownSceneError: naming the id and suggesting close matches.
        """
        by_id = {s.id: s for s in self.scenes}
        for candidate in (ref, *(f"{p}/{ref}" for p in _PREFIXES)):
            if candidate in by_id:
                return by_id[candidate]
        close = difflib.get_close_matches(ref, list(by_id), n=3, cutoff=0.5)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise UnknownSceneError(f"unknown scene {ref!r}{hint} (`cando scenes` lists them)")


def source_of(ref: str) -> str:
    """Which source a scene id needs loading: ``cando/12`` or ``12`` the release, ``lab/x`` the user's, and so on."""
    if ref.startswith("builtin/"):
        return "builtin"
    if ref.startswith("cando/") or ref.isdigit():
        return "cando"
    return "user" if "/" in ref else "all"


def demonstration_sources(scene: Scene) -> tuple[str, ...]:
    """The sources a planner's demonstration for ``scene`` is drawn from: its own, and ours for a user scene."""
    source = source_of(scene.id)
    return ("builtin", "user") if source == "user" else (source,)


def load_scenes(source: str = "all", *, data=None, user: Sequence[str | os.PathLike] = ()) -> SceneSet:
    """Loads the scenes of ``source`` (``cando``, ``builtin``, ``user`` or ``all``).

    Args:
        source: which scenes.
        data: the release folder (see :func:`cando_sim.release.find_data_dir`).
        user: user scene files and folders, before those of ``$CANDO_SCENES``.

    Raises:
        ValueError: for an unknown source.
        cando_sim.release.source.DataNotFoundError: when the release is needed and missing.
    """
    if source not in SOURCES:
        raise ValueError(f"unknown source {source!r}; expected one of {SOURCES}")
    scenes: list[Scene] = []
    errors: list[tuple[str, str]] = []
    if source in ("cando", "all"):
        rel = load_release(data)
        scenes += rel.scenes
        errors += [(f"release row {e.index}", str(e)) for e in rel.errors]
    if source in ("builtin", "all"):
        b = load_builtin()
        scenes += b.scenes
        errors += [(e.source, str(e)) for e in b.errors]
    if source in ("user", "all"):
        u = load_user_scenes(user)
        scenes += u.scenes
        errors += [(e.source, str(e)) for e in u.errors]
    return SceneSet(tuple(scenes), tuple(errors))
