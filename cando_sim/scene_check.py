"""``cando scene check``: every problem of scene files, each with its file, line and field.

Loading a scene stops at its first problem; a checker that did so would make an author fix
one line per run. This lists every schema error; in a file that passes the schema, every
problem the loader's checks find (:func:`cando_sim.builtin.scene_problems`). Lines come
from the YAML node of the field (JSON is read as YAML for this); a field the file does not
have (a required key) points at its parent.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import re
from collections.abc import Sequence
from pathlib import Path

import jsonschema
import yaml

from cando_sim.builtin import scene_problems, schema
from cando_sim.resources import scenes_dir
from cando_sim.scene import SceneError
from cando_sim.user_scenes import scene_files

__all__ = ["Problem", "check_file", "add_scene_parser"]

#: Fields the scene model names differently from the file.
_FILE_FIELDS = {"initial.flags": "flags/initial", "goal.flags": "flags/goal", "locations": "initial",
                "objects": "initial"}  # fmt: skip


@dataclasses.dataclass(frozen=True)
class Problem:
    """One problem of a scene file: ``line`` is 1-based, 0 where the file has no lines (unreadable)."""

    file: str
    line: int
    field: str
    message: str

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}" if self.line else self.file
        return f"{where}: {self.field}: {self.message}"


def _line(root: yaml.Node | None, field: str) -> int:
    """The 1-based line of a field (``goal/user/0``) in a composed YAML tree: its deepest node found."""
    if root is None:
        return 1
    node, line = root, root.start_mark.line + 1
    for part in _FILE_FIELDS.get(field, field).split("/"):
        if isinstance(node, yaml.MappingNode):
            pair = next(((k, v) for k, v in node.value if k.value == part), None)
            if pair is None:
                break
            line, node = pair[0].start_mark.line + 1, pair[1]
        elif isinstance(node, yaml.SequenceNode) and part.isdigit() and int(part) < len(node.value):
            node = node.value[int(part)]
            line = node.start_mark.line + 1
        else:
            break
    return line


def _schema_problems(data, file: str, root) -> list[Problem]:
    problems = []
    validator = jsonschema.Draft202012Validator(schema())
    for err in sorted(validator.iter_errors(data), key=lambda e: (list(map(str, e.absolute_path)), e.message)):
        path = [str(p) for p in err.absolute_path]
        if err.validator == "additionalProperties" and isinstance(err.instance, dict):
            allowed = set(err.schema.get("properties", {}))
            path.append(next(k for k in err.instance if k not in allowed))  # point at the stray key
        field = "/".join(path) or "(top level)"
        problems.append(Problem(file, _line(root, field), field, err.message))
    return problems


def check_file(path: str | Path) -> list[Problem]:
    """Every problem of one scene file (empty when it loads); a file in ``scenes/`` is checked as ours."""
    path = Path(path)
    file = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        return [Problem(file, 0, "(file)", f"cannot read: {getattr(err, 'strerror', None) or err}")]
    try:
        data = json.loads(text) if path.suffix == ".json" else yaml.safe_load(text)
    except json.JSONDecodeError as err:
        return [Problem(file, err.lineno, "(file)", f"not valid JSON: {err.msg}")]
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        message = re.sub(r"\s+", " ", str(getattr(err, "problem", None) or err)).strip()
        return [Problem(file, mark.line + 1 if mark else 1, "(file)", f"not valid YAML: {message}")]
    try:
        root = yaml.compose(text)
    except yaml.YAMLError:  # JSON that YAML does not read: no lines beyond the first
        root = None
    problems = _schema_problems(data, file, root)
    if not problems:
        ours = path.resolve().parent == scenes_dir().resolve()
        _, errors = scene_problems(data, path, user=not ours)
        problems = [Problem(file, _line(root, e.field or ""), e.field or "(top level)", e.detail) for e in errors]
    return sorted(problems, key=lambda p: p.line)


# -- the command ---------------------------------------------------------------------------
def add_scene_parser(subparsers, parents: Sequence[argparse.ArgumentParser] = ()) -> argparse.ArgumentParser:
    """Adds ``scene`` (with ``check``) to a ``cando`` subparsers object and returns its parser."""
    s = subparsers.add_parser("scene", parents=list(parents), help="work with scene files")
    sub = s.add_subparsers(dest="scene_command", required=True, metavar="ACTION")
    c = sub.add_parser("check", parents=list(parents), help="check scene files against the schema, every error",
                       description="Check scene files (or every scene file in a folder) and print every problem "
                       "as FILE:LINE: FIELD: MESSAGE. Exit 0 when all are fine, 2 otherwise.")  # fmt: skip
    c.add_argument("files", nargs="+", metavar="FILE", help="scene files (.yaml, .yml, .json) or folders of them")
    c.set_defaults(func=cmd_scene_check)
    return s


def cmd_scene_check(args) -> int:
    from cando_sim.cli_support import EXIT_OK, EXIT_USAGE, emit

    results: dict[str, list[Problem]] = {}
    for given in args.files:
        try:
            files = scene_files(given)
        except SceneError as err:
            results[given] = [Problem(given, 0, "(file)", err.detail)]
            continue
        for f in files:
            shown = str(f) if Path(given).is_dir() else given
            results[shown] = check_file(f)
    bad = sum(bool(p) for p in results.values())
    count = sum(len(p) for p in results.values())
    lines = [str(p) for problems in results.values() for p in problems]
    plural = lambda n, word: f"{n} {word}{'' if n == 1 else 's'}"  # noqa: E731
    lines.append(f"{plural(len(results), 'file')} checked: {len(results) - bad} fine, {bad} with "
                 f"{plural(count, 'problem')}")  # fmt: skip
    data = [{"file": f, "ok": not p, "problems": [dataclasses.asdict(x) for x in p]} for f, p in results.items()]
    emit(args, data, "\n".join(lines))
    return EXIT_USAGE if bad else EXIT_OK
