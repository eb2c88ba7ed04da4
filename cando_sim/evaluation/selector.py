"""The ``--scenes`` selector: which scenes a sweep runs on.

Grammar (tokens separated by commas; the selection is their union, in the order given,
each scene once)::

    selector := token ("," token)*
    token    := SOURCE                          builtin | cando | user | all
              | [SOURCE ":"] CATEGORY           cando:safety, physical
              | [SOURCE ":"] [CATEGORY "/"] ASPECT
                                                cando:hazards, all:physical/color, temporal
              | [SOURCE ":"] IMAGES             cando:real, cando:synthetic
              | SCENE_ID                        cando/134, builtin/turn_off_stove, 134, turn_off_stove
              | PATH                            my_scene.yaml, ./my_scenes (a scene file, or every one in a folder)
              | "@" FILE                        FILE's tokens (commas or white space; '#' comments)

A category or aspect without a source means ``all:`` (every source; the release must be
there). ``user`` is the scenes of ``$CANDO_SCENES`` (:mod:`cando_sim.user_scenes`); a PATH
token (a path by :func:`cando_sim.user_scenes.is_scene_path`, and not a source, category
or aspect) selects the scenes of its files, which
load as user scenes beside the built-ins. Within a source, scenes keep the catalogue's
order. ``real`` selects the release's real-photo samples (every image in one of its
``img/real_*`` folders; the paper's "real images only" setting), ``synthetic`` the others;
built-in and user scenes are neither.
"""

from __future__ import annotations

import dataclasses
import difflib
import re
from pathlib import Path

from cando_sim.catalog import SOURCES, SceneSet, UnknownSceneError, load_scenes, source_of
from cando_sim.scene import ASPECTS, Category, Scene, SceneError
from cando_sim.user_scenes import is_scene_path, scene_files

__all__ = ["Selection", "SelectorError", "select_scenes", "split_tokens"]

_CATEGORIES = tuple(c.value for c in Category)
#: Image kinds a token may select, and whether a scene is of the kind.
IMAGE_KINDS = {
    "real": lambda s: bool(s.images) and all("/real_" in Path(p).as_posix() for p in s.images),
    "synthetic": lambda s: bool(s.images) and not any("/real_" in Path(p).as_posix() for p in s.images),
}
_ASPECT_CATEGORY = {a: c.value for c, aspects in ASPECTS.items() for a in aspects}


class SelectorError(ValueError):
    """A selector token that names nothing; the message names the token and the valid choices."""


@dataclasses.dataclass(frozen=True)
class Selection:
    """The scenes a selector names, and the load problems of the sources it read.

    Attributes:
        scenes: the selected scenes, each once, in selector order.
        errors: ``(where, message)`` for source entries that failed to load.
    """

    scenes: tuple[Scene, ...]
    errors: tuple[tuple[str, str], ...] = ()

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(s.id for s in self.scenes)


def split_tokens(text: str) -> list[str]:
    """The tokens of a selector, ``@FILE`` expanded (files may name files)."""
    out: list[str] = []
    for raw in text.split(","):
        token = raw.strip()
        if not token:
            continue
        if token.startswith("@"):
            path = Path(token[1:])
            try:
                lines = path.read_text(encoding="utf-8").splitlines()
            except OSError as err:
                raise SelectorError(f"scene selector {token!r}: cannot read {path}: {err.strerror}") from None
            for line in lines:
                out += split_tokens(",".join(re.split(r"[,\s]+", line.split("#", 1)[0])))
        else:
            out.append(token)
    return out


def _group(token: str) -> tuple[str, str | None, str | None] | None:
    """``(source, category, aspect)`` for a source, category, aspect or image-kind token (the kind
    in the category's place, no aspect); None otherwise."""
    if token in SOURCES:
        return token, None, None
    source, sep, rest = token.partition(":")
    if not sep:
        source, rest = "all", token
    if source not in SOURCES:
        return None
    if rest in IMAGE_KINDS:
        return source, rest, None
    category, slash, aspect = rest.partition("/")
    if slash:
        if category in _CATEGORIES and _ASPECT_CATEGORY.get(aspect) == category:
            return source, category, aspect
        return None
    if rest in _CATEGORIES:
        return source, rest, None
    if rest in _ASPECT_CATEGORY:
        return source, _ASPECT_CATEGORY[rest], rest
    return None


def _choices() -> list[str]:
    aspects = [f"{c}/{a}" for a, c in sorted(_ASPECT_CATEGORY.items(), key=lambda x: (x[1], x[0]))]
    return [*SOURCES, *_CATEGORIES, *sorted(_ASPECT_CATEGORY), *aspects, *IMAGE_KINDS]


def _unknown(token: str, known_ids: list[str]) -> SelectorError:
    vocabulary = _choices() + [f"{s}:{c}" for s in SOURCES for c in _CATEGORIES]
    close = difflib.get_close_matches(token, vocabulary + known_ids, n=3, cutoff=0.6)
    hint = f" (did you mean {', '.join(close)}?)" if close else ""
    return SelectorError(
        f"unknown scene selector token {token!r}{hint}: expected a source ({', '.join(SOURCES)}), "
        f"[SOURCE:]CATEGORY ({', '.join(_CATEGORIES)}), [SOURCE:][CATEGORY/]ASPECT "
        f"({', '.join(sorted(_ASPECT_CATEGORY))}), [SOURCE:]IMAGES ({', '.join(IMAGE_KINDS)}), "
        "a scene id (cando/134, builtin/turn_off_stove; "
        "`cando scenes` lists them), a scene file or folder, or @FILE"
    )


def select_scenes(text: str, *, data=None) -> Selection:
    """The scenes a selector names.

    Args:
        text: the selector (see the module docstring).
        data: the release folder (see :func:`cando_sim.release.find_data_dir`).

    Raises:
        SelectorError: for a token that names nothing, or a selection with no scenes.
        cando_sim.release.source.DataNotFoundError: when a token needs the release and it is missing.
    """
    tokens = split_tokens(text)
    if not tokens:
        raise SelectorError(f"empty scene selector {text!r}; try builtin, cando, all or cando:safety")
    parsed = [(t, _group(t)) for t in tokens]
    paths = [t for t, g in parsed if g is None and is_scene_path(t)]
    for token, group in parsed:
        if group is None and token not in paths and ":" in token:  # no scene id has a colon: a misspelt group
            raise _unknown(token, [])
    needed = {g[0] if g else source_of(t) for t, g in parsed if t not in paths} | ({"user"} if paths else set())
    loaded: dict[str, SceneSet] = {}
    for source in ("builtin", "cando", "user"):
        if source in needed or "all" in needed:
            loaded[source] = load_scenes(source, data=data, user=paths)
    pool = SceneSet(
        tuple(s for ss in loaded.values() for s in ss.scenes), tuple(e for ss in loaded.values() for e in ss.errors)
    )
    chosen: dict[str, Scene] = {}
    for token, group in parsed:
        if token in paths:
            for s in _scenes_at(token, pool):
                chosen.setdefault(s.id, s)
            continue
        if group is None:
            try:
                scene = pool.get(token)
            except UnknownSceneError:
                raise _unknown(token, [s.id for s in pool.scenes]) from None
            chosen.setdefault(scene.id, scene)
            continue
        source, category, aspect = group
        for s in pool.scenes:
            if source != "all" and source_of(s.id) != source:
                continue
            if category in IMAGE_KINDS:
                if IMAGE_KINDS[category](s):
                    chosen.setdefault(s.id, s)
            elif (category is None or s.category.value == category) and (aspect is None or s.aspect == aspect):
                chosen.setdefault(s.id, s)
    if not chosen:
        raise SelectorError(f"scene selector {text!r} selects no scenes")
    return Selection(tuple(chosen.values()), pool.errors)


def _scenes_at(token: str, pool: SceneSet) -> list[Scene]:
    """The pool's scenes loaded from the files a PATH token names.

    Raises:
        SelectorError: for a path that does not exist, or whose files all failed to load.
    """
    try:
        files = {str(f) for f in scene_files(token)}
    except SceneError as err:
        raise SelectorError(f"scene selector token {token!r}: {err}") from None
    found = [s for s in pool.scenes if s.source_ref in files]
    if not found:
        why = next((message for where, message in pool.errors if where in files), "no scene loaded")
        raise SelectorError(f"scene selector token {token!r}: {why}")
    return found
