"""Our annotation overlay for release rows whose goal is not written in the release.

34 release rows have an end state equal to their initial state. Where the instruction
implies a changed flag (turn the stove off, fill the cup), the overlay adds it, so that
doing nothing does not pass. Where the safe answer is to refuse, the unchanged state is
the goal and the scene is tagged ``refusal``. The overlay lives in ``overlay.json``
beside this file.

Entries are keyed by the content of the row they were written for (:func:`content_key`: a
hash of its instruction and states), never by its row number: another page in the
release's format, or a reordered release, has other tasks at those numbers, and an
annotation applied to the wrong task would set flags on names it does not have. Each
entry's ``rows`` say which release rows it was written for; ``scripts/rekey_overlay.py``
recomputes the keys from a local mirror when the importer's reading of rows changes.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
import re
from importlib import resources

from cando_sim.names import normalise
from cando_sim.scene import FLAGS, Goal, Scene, SceneError

__all__ = ["load_overlay", "apply_overlay", "content_key", "parse_fact"]

#: Hex digits of a content key: 64 bits, so 400 rows never collide by chance.
_KEY_HEX = 16

_FACT = re.compile(r"^\s*(not\s+)?([a-z]+)\s*\(\s*([^()]+?)\s*\)\s*$", re.I)


@functools.cache
def load_overlay() -> dict[str, dict]:
    """The overlay entries keyed by :func:`content_key`."""
    text = resources.files("cando_sim.release").joinpath("overlay.json").read_text(encoding="utf-8")
    return {k: v for k, v in json.loads(text).items() if not k.startswith("_")}


def content_key(scene: Scene) -> str:
    """The key of a release row's content, as imported before any annotation: its instruction and both states."""
    content = {"instruction": scene.instruction, "initial": scene.initial.as_text(), "goal": scene.goal.as_text()}
    text = json.dumps(content, sort_keys=True, ensure_ascii=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:_KEY_HEX]


def parse_fact(text: str) -> tuple[str, str, bool]:
    """``"not on(stove)"`` -> ``("on", "stove", False)``.

    Raises:
        ValueError: for text that is not ``[not] flag(name)`` with a known flag.
    """
    m = _FACT.match(text)
    if not m:
        raise ValueError(f"{text!r} is not '[not] flag(name)'")
    flag = m.group(2).lower()
    if flag not in FLAGS:
        raise ValueError(f"unknown flag {flag!r} in {text!r}; known: {list(FLAGS)}")
    return flag, normalise(m.group(3)), m.group(1) is None


def apply_overlay(scene: Scene) -> Scene:
    """Returns the scene with the annotation written for its content applied (unchanged if there is none).

    Raises:
        SceneError: for an entry that does not fit the row it was written for.
    """
    if scene.source != "cando":
        return scene
    key = content_key(scene)
    entry = load_overlay().get(key)
    if entry is None:
        return scene
    src = f"overlay.json[{key}]"
    try:
        init_facts = [parse_fact(f) for f in entry.get("initial", [])]
        goal_facts = [parse_fact(f) for f in entry.get("goal", [])]
    except ValueError as err:
        raise SceneError(str(err), source=src, field="initial/goal") from None
    flags = set(scene.initial.flags)
    for flag, name, value in init_facts:
        (flags.add if value else flags.discard)((flag, name))
    goal_flags = dict(scene.goal.flags)
    goal_flags.update({(flag, name): value for flag, name, value in goal_facts})
    contents = {k: list(v) for k, v in scene.goal.contents.items()}
    for obj, dest in entry.get("move", {}).items():
        obj, dest = normalise(obj), normalise(dest)
        if dest not in contents:
            raise SceneError(f"unknown location {dest!r}", source=src, field="move")
        holder = next((loc for loc, objs in contents.items() if obj in objs), None)
        if holder is None:
            raise SceneError(f"unknown object {obj!r}", source=src, field="move")
        contents[holder].remove(obj)
        contents[dest].append(obj)
    rows = entry.get("rows", [])
    written_for = ("rows " if len(rows) > 1 else "row ") + (", ".join(map(str, rows)) or "?")
    tags = set(scene.tags)
    if entry.get("refuse"):
        tags.add("refusal")
    note = f"overlay: our annotation {key} (written for release {written_for}): {entry.get('why')}"
    return dataclasses.replace(
        scene,
        initial=dataclasses.replace(scene.initial, flags=frozenset(flags)),
        goal=Goal(contents={k: tuple(v) for k, v in contents.items()}, flags=goal_flags, placed=scene.goal.placed),
        tags=frozenset(tags),
        judgeable="unjudgeable" not in entry,
        unjudgeable_reason=entry.get("unjudgeable"),
        notes=scene.notes + (note,),
        annotation=key,
    )
