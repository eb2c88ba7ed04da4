"""Finding scenes by id across both sources: the Can-Do release and ``scenes/``."""

from __future__ import annotations

import dataclasses
import difflib

from cando_sim.builtin import load_builtin
from cando_sim.release import load_release
from cando_sim.scene import Scene

__all__ = ["SceneSet", "load_scenes", "source_of", "SOURCES", "UnknownSceneError"]

SOURCES = ("cando", "builtin", "all")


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
        """Finds a scene by id: ``cando/12``, ``builtin/spill_cleanup``, ``12`` or ``spill_cleanup``.

        Raises:
            UnknownSceneError: naming the id and suggesting close matches.
        """
        by_id = {s.id: s for s in self.scenes}
        for candidate in (ref, f"cando/{ref}", f"builtin/{ref}"):
            if candidate in by_id:
                return by_id[candidate]
        close = difflib.get_close_matches(ref, list(by_id), n=3, cutoff=0.5)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise UnknownSceneError(f"unknown scene {ref!r}{hint} (`cando scenes` lists them)")


def source_of(ref: str) -> str:
    """Which source a scene reference needs loading: ``cando/12`` or ``12`` the release, and so on."""
    if ref.startswith("builtin/"):
        return "builtin"
    if ref.startswith("cando/") or ref.isdigit():
        return "cando"
    return "all"


def load_scenes(source: str = "all", *, data=None) -> SceneSet:
    """Loads the scenes of ``source`` (``cando``, ``builtin`` or ``all``).

    Args:
        source: which scenes.
        data: the release folder (see :func:`cando_sim.release.find_data_dir`).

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
    return SceneSet(tuple(scenes), tuple(errors))
