"""What every ``cando`` subcommand shares: the usage error, output, scene lookup and plan arguments.

``cando_sim.cli`` and the subcommands in other packages (``cando_sim.physics.cli``,
``cando_sim.render.cli``, ``cando_sim.evaluation.cli``) import this module and never each
other, so ``python -m cando_sim.cli`` raises and catches one :class:`CliError` class. Nothing
here imports MuJoCo.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Sequence
from pathlib import Path

from cando_sim.catalog import SceneSet, UnknownSceneError, demonstration_sources, load_scenes, source_of
from cando_sim.plan import Plan, PlanParseError, parse_plan
from cando_sim.release.source import DataNotFoundError
from cando_sim.scene import Scene
from cando_sim.user_scenes import is_scene_path, load_user_scenes

__all__ = [
    "EXIT_OK",
    "EXIT_INVALID",
    "EXIT_USAGE",
    "CliError",
    "emit",
    "format_table",
    "scene_set",
    "resolve_scene",
    "demonstration_pool",
    "read_text_arg",
    "plan_arg",
    "parse_prices",
]

EXIT_OK, EXIT_INVALID, EXIT_USAGE = 0, 1, 2


class CliError(Exception):
    """A usage or input error: printed on stderr as one line, exit code 2."""


def emit(args, data, text: str) -> None:
    """Prints ``data`` as JSON with ``--json``, else ``text``."""
    if args.json:
        json.dump(data, sys.stdout, indent=2, ensure_ascii=False, default=str)
        sys.stdout.write("\n")
    else:
        print(text)


def format_table(rows: list[Sequence], header: Sequence[str]) -> str:
    """Rows as left-aligned text columns under a header and a rule."""
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows, strict=True)]
    line = lambda r: "  ".join(str(x).ljust(w) for x, w in zip(r, widths, strict=True)).rstrip()  # noqa: E731
    return "\n".join([line(header), line(["-" * w for w in widths])] + [line(r) for r in rows])


def scene_set(args, source: str) -> SceneSet:
    """Loads a source's scenes, warning about the ones that failed; a missing release is a usage error."""
    try:
        sset = load_scenes(source, data=getattr(args, "data", None))
    except DataNotFoundError as err:
        raise CliError(str(err)) from None
    for where, message in sset.errors:
        print(f"warning: skipped {where}: {message}", file=sys.stderr)
    return sset


def resolve_scene(args) -> Scene:
    """The scene ``args.scene`` names: an id, a scene file, or a folder holding one scene file.

    Raises:
        CliError: for an unknown id (suggesting close ids), a file that does not load (naming
            its field), or a folder of several scenes.
    """
    if is_scene_path(args.scene):
        return _scene_at(args.scene)
    try:
        return scene_set(args, source_of(args.scene)).get(args.scene)
    except UnknownSceneError as err:
        raise CliError(str(err)) from None


def _scene_at(path: str) -> Scene:
    loaded = load_user_scenes([path], env=False)
    if not loaded.scenes:
        raise CliError(str(loaded.errors[0]))
    for err in loaded.errors:
        print(f"warning: skipped {err}", file=sys.stderr)
    if len(loaded.scenes) > 1:
        ids = ", ".join(s.id for s in loaded.scenes)
        raise CliError(f"{path}: the folder holds {len(loaded.scenes)} scenes ({ids}); name one file")
    return loaded.scenes[0]


def demonstration_pool(args, scene: Scene) -> list[Scene]:
    """The scenes a planner's demonstration for ``scene`` may come from (:func:`~.catalog.demonstration_sources`)."""
    return [s for source in demonstration_sources(scene) for s in scene_set(args, source).scenes]


def read_text_arg(value: str, option: str) -> str:
    """An option's text: ``@FILE`` reads the file, ``-`` reads stdin, anything else is the text itself.

    Raises:
        CliError: naming the option and the file that cannot be read.
    """
    if value == "-":
        return sys.stdin.read()
    if not value.startswith("@"):
        return value
    path = Path(value[1:])
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise CliError(f"{option} @{path}: no such file") from None
    except (OSError, UnicodeDecodeError) as err:
        raise CliError(f"{option} @{path}: cannot read it: {getattr(err, 'strerror', None) or err}") from None


def plan_arg(value: str, *, raw: bool = False, names: Sequence[str] | None = None, option: str = "--plan") -> Plan:
    """The plan an option gives: plan text, ``@FILE`` or ``-``; with ``raw``, a model's raw answer.

    A raw answer ("Plan: ...", numbered lines, a fenced block) is read by the parser the
    planners use (:func:`cando_sim.answers.parse_plan_output`).

    Raises:
        CliError: for text that does not parse (naming the token and its position), or an
            answer with no plan in it.
    """
    text = read_text_arg(value, option)
    if raw:
        from cando_sim.answers import parse_plan_output

        parse = parse_plan_output(text, names=names)
        if parse.plan is None:
            raise CliError(f"{option} --raw: {parse.error}")
        return parse.plan
    try:
        return parse_plan(text)
    except PlanParseError as err:
        raise CliError(f"{option}: {err}") from None


def parse_prices(items: Sequence[str] | None) -> dict[str, tuple[float, float]]:
    """``--price MODEL=IN,OUT`` items as ``{model: (in, out)}``, dollars per million tokens."""
    prices = {}
    for item in items or []:
        model, sep, pair = item.rpartition("=")
        parts = pair.split(",")
        try:
            if not sep or not model or len(parts) != 2:
                raise ValueError
            prices[model] = (float(parts[0]), float(parts[1]))
        except ValueError:
            raise CliError(f"--price {item!r}: expected MODEL=IN,OUT, e.g. openai:gpt-4o=2.5,10") from None
    return prices
