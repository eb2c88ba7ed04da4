"""Our own scenes: one YAML file per scene in ``scenes/``, checked against ``scenes/schema.json``.

The format (``cando-scene/1``) is documented in the README and by the schema itself.
A file that does not validate raises :class:`~cando_sim.scene.SceneError` naming the
file and the field; :func:`load_builtin` collects those errors and loads the rest.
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
from cando_sim.scene import Category, Goal, Scene, SceneError, State, assign_goal, index_instances, label_of

__all__ = ["BuiltinLoad", "load_builtin", "load_scene_file", "schema"]

_SUFFIXES = (".yaml", ".yml", ".json")
#: Keys whose names are locations (the rest name objects).
_PLACE_KEYS = ("portable", "heaters", "on_top")


@functools.cache
def schema() -> dict:
    """The published JSON Schema of the scene format."""
    return json.loads((scenes_dir() / "schema.json").read_text(encoding="utf-8"))


@dataclasses.dataclass(frozen=True)
class BuiltinLoad:
    """The scenes that loaded from a folder and the files that did not."""

    root: Path
    scenes: tuple[Scene, ...]
    errors: tuple[SceneError, ...]


def _field(err: jsonschema.ValidationError) -> str:
    return "/".join(str(p) for p in err.absolute_path) or "(top level)"


def load_scene_file(path: str | Path) -> Scene:
    """Reads and validates one scene file.

    Raises:
        SceneError: naming the file and the field at fault.
    """
    path = Path(path)
    src = str(path)
    try:
        text = path.read_text(encoding="utf-8")
        data = json.loads(text) if path.suffix == ".json" else yaml.safe_load(text)
    except (OSError, UnicodeDecodeError) as err:
        raise SceneError(f"cannot read: {err}", source=src) from None
    except (yaml.YAMLError, json.JSONDecodeError) as err:
        raise SceneError(f"not valid {'JSON' if path.suffix == '.json' else 'YAML'}: {err}", source=src) from None
    validator = jsonschema.Draft202012Validator(schema())
    errors = sorted(validator.iter_errors(data), key=lambda e: list(e.absolute_path))
    if errors:
        first = errors[0]
        more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
        raise SceneError(first.message + more, source=src, field=_field(first))
    if data["name"] != path.stem:
        raise SceneError(f"name {data['name']!r} differs from the file name {path.stem!r}", source=src, field="name")

    initial = {names.normalise(k): [names.normalise(o) for o in v] for k, v in data["initial"].items()}
    goal = {names.normalise(k): [names.normalise(o) for o in v] for k, v in data["goal"].items()}
    if set(goal) != set(initial):
        raise SceneError(
            f"goal locations {sorted(goal)} differ from initial locations {sorted(initial)}", source=src, field="goal"
        )
    ids = dict(zip(initial, index_instances(initial.values()), strict=True))
    try:
        goal_ids = assign_goal(ids, goal)
    except ValueError as err:
        raise SceneError(str(err), source=src, field="goal") from None
    objects = tuple(o for group in ids.values() for o in group)
    labels = {label_of(o) for o in objects}

    def facts(key):
        out = []
        for i, text in enumerate(data.get("flags", {}).get(key, [])):
            try:
                out.append(parse_fact(text))
            except ValueError as err:
                raise SceneError(str(err), source=src, field=f"flags/{key}/{i}") from None
        return out

    def resolve_names(key, pool, default):
        given = data.get(key)
        if given is None:
            return frozenset(default)
        given = [names.normalise(n) for n in given]
        bad = sorted(set(given) - set(pool) - labels if key not in _PLACE_KEYS else set(given) - set(pool))
        if bad:
            raise SceneError(f"unknown names {bad}", source=src, field=key)
        return frozenset(o for o in pool if o in given or label_of(o) in given)

    try:
        plan = parse_plan(data["plan"])
    except PlanParseError as err:
        raise SceneError(str(err), source=src, field="plan") from None

    tags = set(data.get("tags", []))
    if data.get("physics"):
        tags.add("physics-divergence")
    if data.get("refusal"):
        tags.add("refusal")
    scene = Scene(
        id=f"builtin/{data['name']}",
        category=Category(data["category"]),
        aspect=data["aspect"],
        instruction=data["instruction"].strip(),
        locations=tuple(initial),
        objects=objects,
        initial=State(
            contents={k: tuple(v) for k, v in ids.items()},
            flags=frozenset((f, n) for f, n, v in facts("initial") if v),
        ),
        goal=Goal(contents={k: tuple(v) for k, v in goal_ids.items()}, flags={(f, n): v for f, n, v in facts("goal")}),
        portable=resolve_names("portable", initial, [loc for loc in initial if names.is_portable_location(loc)]),
        spills=resolve_names("spills", objects, [o for o in objects if names.is_spill(label_of(o))]),
        tools=resolve_names("tools", objects, [o for o in objects if names.is_wiping_tool(label_of(o))]),
        heaters=resolve_names("heaters", initial, [loc for loc in initial if names.is_heater(loc)]),
        on_top=resolve_names("on_top", initial, []),
        reference_plan=plan,
        tags=frozenset(tags),
        expected_physical_failure=(data.get("physics") or {}).get("why"),
        raw_aspect=f"{data['category']}/{data['aspect']}",
        source_ref=src,
    )
    scene.validate()
    return scene


def load_builtin(directory: str | Path | None = None) -> BuiltinLoad:
    """Loads every scene file of a folder (default: the shipped ``scenes/``)."""
    root = Path(directory) if directory is not None else scenes_dir()
    scenes, errors = [], []
    for path in sorted(p for p in root.iterdir() if p.suffix in _SUFFIXES and p.name != "schema.json"):
        try:
            scenes.append(load_scene_file(path))
        except SceneError as err:
            errors.append(err)
    return BuiltinLoad(root=root, scenes=tuple(scenes), errors=tuple(errors))
