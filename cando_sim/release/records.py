"""Turning one release row into a :class:`~cando_sim.scene.Scene`.

The rows are hand-written and carry quirks that are repaired here, each repair recorded
in ``Scene.notes``:

* trailing commas in the JSON, image lists split across items or joined with commas;
* empty strings in state lists, and case or spacing variants of one name;
* a location that appears only in the end state (it starts empty);
* spilled liquids that vanish from the end state once wiped (they must be consumed);
* two objects written alike in different places (the second becomes ``name #2``);
* plan separators that are missing or inconsistent, and ``NA.`` as the human plan.

A row that cannot be read raises :class:`RowError` with its index and the field.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable
from pathlib import Path

from cando_sim import names
from cando_sim.plan import PlanParseError, parse_plan
from cando_sim.release.overlay import apply_overlay
from cando_sim.release.page import RawRow
from cando_sim.scene import (
    Category,
    Goal,
    Scene,
    SceneError,
    State,
    assign_goal,
    index_instances,
    label_of,
    nest_places,
)

__all__ = ["RowError", "row_to_scene", "parse_state_list", "split_aspect"]

_TRAILING_COMMA = re.compile(r",(\s*[\]}])")
_STATE_ITEM = re.compile(r"^\s*(?P<loc>[^\[\]]*?)\s*\[(?P<objs>[^\[\]]*)\]\s*[,.]?\s*$")
_PREFIXES = {"phy": Category.PHYSICAL, "common": Category.COMMONSENSE, "safety": Category.SAFETY}
# The release spells some aspects short; we publish the full word.
_ASPECT_NAMES = {"spatia": "spatial"}


class RowError(ValueError):
    """A release row that cannot become a scene.

    Attributes:
        index: the row's 1-based index as printed on the data page (or its position).
        field: the JSON field at fault (``initial``, ``aspect``, ...).
    """

    def __init__(self, index: str, field: str, message: str):
        super().__init__(f"release row {index}: field {field!r}: {message}")
        self.index = index
        self.field = field
        self.detail = message


def split_aspect(raw: str) -> tuple[Category, str]:
    """``"Phy_color"`` -> ``(Category.PHYSICAL, "color")``.

    Raises:
        ValueError: for an unknown category prefix.
    """
    prefix, _, aspect = raw.strip().partition("_")
    category = _PREFIXES.get(prefix.lower())
    if category is None or not aspect:
        raise ValueError(f"unknown aspect {raw!r}; expected Phy_*, Common_* or Safety_*")
    aspect = names.normalise(aspect)
    return category, _ASPECT_NAMES.get(aspect, aspect)


def parse_state_list(items: list, *, notes: list[str], field: str) -> dict[str, list[str]]:
    """Parses ``["table[coke, cola can]", ...]`` into location -> written object names.

    Raises:
        ValueError: naming the item that is not ``location[obj, ...]``.
    """
    out: dict[str, list[str]] = {}
    for i, item in enumerate(items):
        if not isinstance(item, str):
            raise ValueError(f"item {i} is {type(item).__name__}, expected 'location[obj, ...]'")
        if not item.strip():
            notes.append(f"{field}: dropped empty item {i}")
            continue
        m = _STATE_ITEM.match(item)
        if not m or not m.group("loc").strip():
            raise ValueError(f"item {i} {item!r} is not 'location[obj, ...]'")
        loc = names.normalise(m.group("loc"))
        objs = [names.normalise(o) for o in m.group("objs").split(",")]
        if any(not o for o in objs) and m.group("objs").strip():
            notes.append(f"{field}: dropped empty names in {loc}")
        objs = [o for o in objs if o]
        if loc in out:
            notes.append(f"{field}: merged repeated location {loc!r}")
        out.setdefault(loc, []).extend(objs)
    return out


def _labels(raw: RawRow) -> dict[str, list]:
    text = raw.labels_text.strip()
    try:
        data = json.loads(text)
    except json.JSONDecodeError:
        try:
            data = json.loads(_TRAILING_COMMA.sub(r"\1", text))
        except json.JSONDecodeError as err:
            raise RowError(raw.index_text, "labels", f"not JSON: {err}") from None
    if isinstance(data, dict):
        data = [data]
    if not isinstance(data, list):
        raise RowError(raw.index_text, "labels", "expected a JSON list of one-key objects")
    fields: dict[str, list] = {}
    for entry in data:
        if not isinstance(entry, dict):
            raise RowError(raw.index_text, "labels", f"entry {entry!r} is not an object")
        for key, value in entry.items():
            value = value if isinstance(value, list) else [value]
            fields.setdefault(key.strip().lower(), []).extend(value)
    return fields


def row_to_scene(raw: RawRow, *, image_root: Path | None = None, resolve: Callable[[str], str] | None = None,
                 overlay: bool = True) -> Scene:  # fmt: skip
    """Builds the scene for one release row.

    Args:
        raw: the row as read from the data page.
        image_root: the release folder; image paths are made absolute under it.
        resolve: maps an ``<img src>`` to a path relative to the release root.
        overlay: apply our annotation written for the row's content, if there is one.

    Raises:
        RowError: naming the row index and the field that cannot be read.
    """
    index = raw.index_text or str(raw.position + 1)
    fields = _labels(raw)
    notes: list[str] = []
    for required in ("question", "initial", "end", "aspect"):
        if required not in fields:
            raise RowError(index, required, "missing")

    try:
        category, aspect = split_aspect(str(fields["aspect"][0]))
    except (ValueError, IndexError) as err:
        raise RowError(index, "aspect", str(err)) from None

    question = [str(q) for q in fields["question"] if str(q).strip()]
    if not question:
        raise RowError(index, "question", "empty")
    instruction = re.sub(r"^\s*human\s*:\s*", "", question[0], flags=re.I).strip()

    image_names = [n.strip() for item in fields.get("image", []) for n in str(item).split(",") if n.strip()]
    if len(fields.get("image", [])) > 1 or any("," in str(i) for i in fields.get("image", [])):
        notes.append("image: list re-split on commas")
    srcs = [resolve(s) if resolve else s for s in raw.image_srcs]
    if [Path(s).name for s in srcs] != image_names:
        notes.append(f"image: field names {image_names} differ from the page's links; using the links")
    images = tuple(str(image_root / s) if image_root else s for s in srcs)

    try:
        init_names = parse_state_list(fields["initial"], notes=notes, field="initial")
    except ValueError as err:
        raise RowError(index, "initial", str(err)) from None
    try:
        goal_names = parse_state_list(fields["end"], notes=notes, field="end")
    except ValueError as err:
        raise RowError(index, "end", str(err)) from None
    for loc in goal_names:
        if loc not in init_names:
            notes.append(f"end: location {loc!r} appears only in the end state; it starts empty")
            init_names[loc] = []
    for loc in init_names:
        goal_names.setdefault(loc, [])
    locations = list(init_names)
    # A place listed in another (counter[tray, teacup] beside tray[...]) is a nested place.
    try:
        init_names, init_placed = nest_places(init_names, locations)
    except ValueError as err:
        raise RowError(index, "initial", str(err)) from None
    try:
        goal_names, goal_placed = nest_places(goal_names, locations)
    except ValueError as err:
        raise RowError(index, "end", str(err)) from None
    for p in sorted(set(init_placed) | set(goal_placed)):
        notes.append(f"labels: {p!r} is both a place and listed in a place: a portable place standing in "
                     f"{init_placed.get(p, 'its own place')} at the start" +
                     (f", in {goal_placed[p]} at the end" if p in goal_placed else ""))  # fmt: skip

    ids = index_instances(init_names.values())
    initial_ids = dict(zip(init_names, ids, strict=True))
    objects = [o for group in ids for o in group]
    if len(set(objects)) != len({label_of(o) for o in objects}):
        notes.append("initial: names written more than once became separate objects (#2, #3)")
    try:
        goal_ids = assign_goal(initial_ids, goal_names)
    except ValueError as err:
        raise RowError(index, "end", str(err)) from None
    spills = frozenset(o for o in objects if names.is_spill(label_of(o)))
    in_goal = {o for v in goal_ids.values() for o in v}
    for o in objects:
        if o not in in_goal:
            kind = "a spill that must be wiped" if o in spills else "not a spill, so the goal is unreachable"
            notes.append(f"end: {o!r} is missing from the end state: {kind}")

    plan = None
    if fields.get("plan_human"):
        plan_text = ", ".join(str(p) for p in fields["plan_human"])
        try:
            plan = parse_plan(plan_text)
        except PlanParseError as err:
            notes.append(f"plan_human: unreadable, dropped ({err})")

    scene = Scene(
        id=f"cando/{index}",
        category=category,
        aspect=aspect,
        instruction=instruction,
        locations=tuple(locations),
        objects=tuple(objects),
        initial=State(contents={k: tuple(v) for k, v in initial_ids.items()}, placed=init_placed),
        goal=Goal(contents={k: tuple(v) for k, v in goal_ids.items()}, placed=goal_placed),
        portable=frozenset(
            loc for loc in locations if names.is_portable_location(loc) or loc in init_placed or loc in goal_placed
        ),
        spills=spills,
        tools=frozenset(o for o in objects if names.is_wiping_tool(label_of(o))),
        heaters=frozenset(loc for loc in locations if names.is_heater(loc)),
        images=images,
        reference_plan=plan,
        notes=tuple(notes),
        raw_aspect=str(fields["aspect"][0]).strip(),
        source_ref=f"release row {index}",
    )
    try:
        if overlay:
            scene = apply_overlay(scene)
        scene.validate()
    except SceneError as err:
        raise RowError(index, err.field or "labels", err.detail) from None
    return scene
