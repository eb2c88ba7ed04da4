"""Where the release lives: ``--data DIR``, ``$CANDO_DATA``, or the fetch cache."""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path

from cando_sim.release.page import DATA_PAGE, read_page, resolve_src
from cando_sim.release.records import RowError, row_to_scene
from cando_sim.scene import Scene

__all__ = ["DEFAULT_SOURCE", "ENV_VAR", "ReleaseLoad", "default_cache_dir", "find_data_dir", "load_release"]

#: The release's public home. Only ``cando data fetch`` contacts it.
DEFAULT_SOURCE = "https://embodied-planning.github.io"
#: Environment variable naming a folder in the release's layout.
ENV_VAR = "CANDO_DATA"


class DataNotFoundError(FileNotFoundError):
    """No release folder could be found; the message says how to get one."""


def default_cache_dir() -> Path:
    """Where ``cando data fetch`` stores the release by default."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "cando-sim" / "release"


def find_data_dir(data: str | os.PathLike | None = None) -> Path:
    """Resolves the release folder: the argument, then ``$CANDO_DATA``, then the cache.

    Raises:
        DataNotFoundError: when the chosen folder has no ``data_samples/index.html``.
    """
    if data is not None:
        chosen, how = Path(data), "--data"
    elif os.environ.get(ENV_VAR):
        chosen, how = Path(os.environ[ENV_VAR]), f"${ENV_VAR}"
    else:
        chosen, how = default_cache_dir(), "the fetch cache"
    page = chosen / DATA_PAGE
    if not page.is_file():
        raise DataNotFoundError(
            f"no Can-Do release at {chosen} (from {how}): {page} is missing. "
            f"Run `cando data fetch` to download it, or point --data / ${ENV_VAR} "
            "at a folder in the release's layout."
        )
    return chosen.resolve()


@dataclasses.dataclass(frozen=True)
class ReleaseLoad:
    """The outcome of reading a release folder: the scenes that loaded and the rows that did not."""

    root: Path
    scenes: tuple[Scene, ...]
    errors: tuple[RowError, ...]


def load_release(data: str | os.PathLike | None = None, *, overlay: bool = True) -> ReleaseLoad:
    """Reads every row of the release; a bad row becomes a :class:`RowError`, not a crash.

    Args:
        data: the release folder (see :func:`find_data_dir`).
        overlay: apply our annotations (:mod:`cando_sim.release.overlay`) to the rows they were written for.
    """
    root = find_data_dir(data)
    text = (root / DATA_PAGE).read_text(encoding="utf-8")
    scenes, errors = [], []
    for raw in read_page(text):
        try:
            scenes.append(row_to_scene(raw, image_root=root, resolve=resolve_src, overlay=overlay))
        except RowError as err:
            errors.append(err)
    return ReleaseLoad(root=root, scenes=tuple(scenes), errors=tuple(errors))
