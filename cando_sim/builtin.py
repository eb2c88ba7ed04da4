"""Scene files (format ``cando-scene/1``): ours in ``scenes/``, and the user's anywhere.

Every file is checked against the schema that ships with the package (``scenes/schema.json``),
never one beside the file. A file in ``scenes/`` becomes ``builtin/<name>``; any other
file is a user scene (:mod:`cando_sim.user_scenes`): ``user/<file stem>``, or the ``id``
the file gives. A file that does not validate raises :class:`~cando_sim.scene.SceneError`
naming the file and the field; :func:`load_builtin` collects those errors and loads the
rest, and :func:`scene_problems` lists every problem of one file (``cando scene check``).
"""

from __future__ import annotations

import dataclasses
import functools
import json
from pathlib import Path

import jsonschema
import yaml

from cando_sim import names
from cando_sim.plan import PlanParseError, parse_plan
from cando_sim.release.overlay import parse_fact
from cando_sim.resources import scenes_dir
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

__all__ = [
    "SUFFIXES",
    "RESERVED_SOURCES",
    "BuiltinLoad",
    "load_builtin",
    "load_scene_file",
    "read_scene_data",
    "scene_problems",
    "schema",
]

#: What a scene file's name ends with.
SUFFIXES = (".yaml", ".yml", ".json")
#: Id prefixes a user scene may not take: its scenes stand beside these, never in their place.
RESERVED_SOURCES = ("builtin", "cando")
#: Keys whose names are locations (the rest name objects).
_PLACE_KEYS = ("portable", "heaters", "on_top")


@functools.cache
def schema() -> dict:
    """The published JSON Schema of the scene format (the package's own)."""
    return json.loads((scenes_dir() / "schema.json").read_text(encoding="utf-8"))


@dataclasses.dataclass(frozen=True)
class BuiltinLoad:
    """The scenes that loaded from a folder and the files that did not."""

    root: Path
    scenes: tuple[Scene, ...]
    errors: tuple[SceneError, ...]


def _field(err: jsonschema.ValidationError) -> str:
    return "/".join(str(p) for p in err.absolute_path) or "(top level)"


def read_scene_data(path: str | Path) -> tuple[str, object]:
    """A scene file's text and parsed content, not yet checked.

    Raises:
        SceneError: for a file that cannot be read or is not YAML (JSON for ``.json``).
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
        return text, json.loads(text) if path.suffix == ".json" else yaml.safe_load(text)
    except (OSError, UnicodeDecodeError) as err:
        raise SceneError(f"cannot read: {getattr(err, 'strerror', None) or err}", source=str(path)) from None
    except (yaml.YAMLError, json.JSONDecodeError) as err:
        kind = "JSON" if path.suffix == ".json" else "YAML"
        raise SceneError(f"not valid {kind}: {err}", source=str(path)) from None


def scene_problems(data: object, path: str | Path, *, user: bool) -> tuple[Scene | None, list[SceneError]]:
    """Every problem of a scene file's content: all schema errors, else every check that can run.

    Returns:
        The scene (None when any problem was found) and the problems, each naming its field.
    """
    path = Path(path)
    src = str(path.resolve()) if user else str(path)
    validator = jsonschema.Draft202012Validator(schema())
    errors = sorted(validator.iter_errors(data), key=lambda e: list(e.absolute_path))
    if errors:
        return None, [SceneError(e.message, source=src, field=_field(e)) for e in errors]
    problems: list[SceneError] = []

    def problem(message, field):
        problems.append(SceneError(message, source=src, field=field))

    if data["name"] != path.stem:
        problem(f"name {data['name']!r} differs from the file name {path.stem!r}", "name")
    scene_id = _scene_id(data, path, user=user, problem=problem)

    initial = {names.normalise(k): [names.normalise(o) for o in v] for k, v in data["initial"].items()}
    goal = {names.normalise(k): [names.normalise(o) for o in v] for k, v in data["goal"].items()}
    # A location listed in another location is a nested place (a tray on the counter).
    placed: dict[str, dict[str, str]] = {"initial": {}, "goal": {}}
    for key, contents in (("initial", initial), ("goal", goal)):
        try:
            stripped, placed[key] = nest_places(contents, initial)
            contents.update(stripped)
        except ValueError as err:
            problem(str(err), key)
    nested = set(placed["initial"]) | set(placed["goal"])
    ids = dict(zip(initial, index_instances(initial.values()), strict=True))
    goal_ids = None
    if set(goal) != set(initial):
        problem(f"goal locations {sorted(goal)} differ from initial locations {sorted(initial)}", "goal")
    else:
        try:
            goal_ids = assign_goal(ids, goal)
        except ValueError as err:
            problem(str(err), "goal")
    objects = tuple(o for group in ids.values() for o in group)
    labels = {label_of(o) for o in objects}

    def facts(key):
        out = []
        for i, text in enumerate(data.get("flags", {}).get(key, [])):
            try:
                out.append(parse_fact(text))
            except ValueError as err:
                problem(str(err), f"flags/{key}/{i}")
        return out

    def resolve_names(key, pool, default):
        given = data.get(key)
        if given is None:
            return frozenset(default)
        given = [names.normalise(n) for n in given]
        bad = sorted(set(given) - set(pool) - labels if key not in _PLACE_KEYS else set(given) - set(pool))
        if bad:
            problem(f"unknown names {bad}", key)
        return frozenset(o for o in pool if o in given or label_of(o) in given)

    plan = None
    try:
        plan = parse_plan(data["plan"])
    except PlanParseError as err:
        problem(str(err), "plan")
    initial_facts, goal_facts = facts("initial"), facts("goal")
    overrides = {
        "portable": resolve_names(
            "portable", initial, [n for n in initial if names.is_portable_location(n) or n in nested]
        ),
        "spills": resolve_names("spills", objects, [o for o in objects if names.is_spill(label_of(o))]),
        "tools": resolve_names("tools", objects, [o for o in objects if names.is_wiping_tool(label_of(o))]),
        "heaters": resolve_names("heaters", initial, [loc for loc in initial if names.is_heater(loc)]),
        "on_top": resolve_names("on_top", initial, []),
    }
    unlisted = sorted(nested - overrides["portable"])
    if unlisted:
        problem(f"{unlisted} stand in other locations, so they must be portable too", "portable")
    if problems:
        return None, problems

    tags = set(data.get("tags", []))
    if data.get("physics"):
        tags.add("physics-divergence")
    if data.get("refusal"):
        tags.add("refusal")
    scene = Scene(
        id=scene_id,
        category=Category(data["category"]),
        aspect=data["aspect"],
        instruction=data["instruction"].strip(),
        locations=tuple(initial),
        objects=objects,
        initial=State(
            contents={k: tuple(v) for k, v in ids.items()},
            flags=frozenset((f, n) for f, n, v in initial_facts if v),
            placed=placed["initial"],
        ),
        goal=Goal(
            contents={k: tuple(v) for k, v in goal_ids.items()},
            flags={(f, n): v for f, n, v in goal_facts},
            placed=placed["goal"],
        ),  # fmt: skip
        **overrides,
        reference_plan=plan,
        tags=frozenset(tags),
        expected_physical_failure=(data.get("physics") or {}).get("why"),
        raw_aspect=f"{data['category']}/{data['aspect']}",
        source_ref=src,
    )
    try:
        scene.validate()
    except SceneError as err:
        return None, [err]
    return scene, []


def _scene_id(data: dict, path: Path, *, user: bool, problem) -> str:
    """``builtin/<name>`` for ours; a user scene's ``id``, else ``user/<file stem>``."""
    given = data.get("id")
    if not user:
        if given is not None:
            problem("only a scene file outside scenes/ may set id; ours are builtin/<name>", "id")
        return f"builtin/{data['name']}"
    if given is None:
        return f"user/{path.stem}"
    if given.split("/", 1)[0] in RESERVED_SOURCES:
        problem(f"id {given!r} takes a reserved prefix ({', '.join(RESERVED_SOURCES)}); "
                "user scenes stand beside those, e.g. user/" + given.split("/", 1)[1], "id")  # fmt: skip
    return given


def load_scene_file(path: str | Path, *, user: bool = False) -> Scene:
    """Reads and validates one scene file: ours (``user=False``) or a user's.

    Raises:
        SceneError: naming the file and the field of the first problem (and how many more there are).
    """
    _, data = read_scene_data(path)
    scene, problems = scene_problems(data, path, user=user)
    if problems:
        first = problems[0]
        more = f" (and {len(problems) - 1} more; `cando scene check` lists them)" if len(problems) > 1 else ""
        raise SceneError(first.detail + more, source=first.source, field=first.field)
    return scene


def load_builtin(directory: str | Path | None = None) -> BuiltinLoad:
    """Loads every scene file of a folder (default: the shipped ``scenes/``) as built-in scenes."""
    root = Path(directory) if directory is not None else scenes_dir()
    scenes, errors = [], []
    for path in sorted(p for p in root.iterdir() if p.suffix in SUFFIXES and p.name != "schema.json"):
        try:
            scenes.append(load_scene_file(path))
        except SceneError as err:
            errors.append(err)
    return BuiltinLoad(root=root, scenes=tuple(scenes), errors=tuple(errors))
