"""The ``cando render`` command.

Usage::

    cando render SCENE --out DIR [--views overview,locations,robot] [--size 640x480]
                 [--kinds rgb,depth,seg,marks] [--fast] [--seed N] [--cache DIR] [--json]
    cando render --contact-sheet [N] --out DIR [--size 320x240] [--fast] [--jobs J]

``SCENE`` is an id such as ``cando/4`` or ``builtin/spill_cleanup``. A view is
``overview``, ``locations`` (one per location), ``robot`` or ``location:NAME``. The contact
sheet renders the overviews of N scenes (default 12) spread over all three categories and
writes ``DIR/contact_sheet.png``. Exit codes: 0 on success, 2 for a usage or input error
(the message names the bad token) or when no OpenGL backend works.

This module imports neither MuJoCo nor the renderer until a command runs, so building the
``cando`` parser stays cheap.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

# The shared CLI helpers; none of these imports MuJoCo, so parsing stays cheap.
from cando_sim.cli_support import CliError, emit, resolve_scene, scene_set
from cando_sim.render.cameras import VIEW_TOKENS, resolve_views
from cando_sim.render.settings import KINDS, parse_size

__all__ = ["add_render_parser", "cmd_render", "main"]

EXIT_OK, EXIT_USAGE = 0, 2
_DESCRIPTION = "Render a scene's views headlessly: RGB, depth, segmentation and set-of-marks images."
#: The contact sheet's default and smallest scene counts (one per category at least).
SHEET_DEFAULT_N, SHEET_MIN_N = 12, 3
SHEET_DEFAULT_SIZE = "320x240"


def add_render_parser(subparsers, parents: Sequence[argparse.ArgumentParser] = ()) -> argparse.ArgumentParser:
    """Adds ``render`` to a ``cando`` subparsers object and returns its parser.

    Args:
        subparsers: the result of ``parser.add_subparsers()``.
        parents: parent parsers (``cando``'s common ``--json`` and ``--data``).
    """
    s = subparsers.add_parser("render", parents=list(parents), help="render a scene's views headlessly",
                              description=_DESCRIPTION)  # fmt: skip
    s.add_argument("scene", nargs="?", help="scene id: cando/4, builtin/spill_cleanup (or use --contact-sheet)")
    s.add_argument("--views", help="comma-separated: overview, locations, robot, location:NAME (default overview)")
    s.add_argument("--size", help="WIDTHxHEIGHT in pixels (default 640x480; 320x240 for a contact sheet)")
    s.add_argument("--kinds", help="comma-separated: rgb, depth, seg, marks (default rgb)")
    s.add_argument("--out", required=True, metavar="DIR", help="output folder")
    s.add_argument("--fast", action="store_true", help="no shadows, no anti-aliasing")
    s.add_argument("--seed", type=int, help="start-pose noise of the world (default: none)")
    s.add_argument("--cache", metavar="DIR", help="keep renders by content key here and reuse them")
    s.add_argument("--contact-sheet", type=int, nargs="?", const=SHEET_DEFAULT_N, metavar="N",
                   help=f"grid of N scenes' overviews, all categories (default {SHEET_DEFAULT_N})")  # fmt: skip
    s.add_argument("--jobs", type=int, default=1, metavar="J", help="worker processes for --contact-sheet")
    s.set_defaults(func=cmd_render)
    return s


def _tokens(text: str | None, default: str) -> tuple[str, ...]:
    return tuple(t.strip() for t in (text or default).split(",") if t.strip())


def _check_size(text: str) -> tuple[int, int]:
    try:
        return parse_size(text)
    except ValueError as err:
        raise CliError(f"--size: {err}") from None


def _check_views(views: tuple[str, ...]) -> None:
    for v in views:
        if v not in VIEW_TOKENS and not (v.startswith("location:") and len(v) > len("location:")):
            raise CliError(f"--views: unknown view {v!r}; expected {', '.join(VIEW_TOKENS)} or location:NAME")


def _check_kinds(kinds: tuple[str, ...]) -> None:
    for k in kinds:
        if k not in KINDS:
            raise CliError(f"--kinds: unknown kind {k!r}; expected some of {', '.join(KINDS)}")


def _render_one(args) -> int:
    views = _tokens(args.views, "overview")
    kinds = _tokens(args.kinds, "rgb")
    _check_views(views)
    _check_kinds(kinds)
    size = _check_size(args.size or "640x480")
    scene = resolve_scene(args)
    try:
        resolve_views(views, scene.locations)
    except ValueError as err:
        raise CliError(f"--views: {err}") from None
    from cando_sim.render.render import render_scene

    m = render_scene(scene, views=views, size=size, kinds=kinds, out_dir=args.out, fast=args.fast, seed=args.seed,
                     cache_dir=args.cache)  # fmt: skip
    data = m.to_dict() | {"out_dir": m.out_dir, "cached": m.cached}
    lines = [f"{scene.id}: {len(m.views)} views -> {m.out_dir}" + (" (cached)" if m.cached else "")]
    lines += [f"  {v.name}: {', '.join(v.files[k] for k in v.files)}" for v in m.views]
    if m.fallbacks:
        lines.append(f"  generic shapes for: {', '.join(m.fallbacks)}")
    emit(args, data, "\n".join(lines))
    return EXIT_OK


def _render_sheet(args) -> int:
    n = args.contact_sheet
    if args.scene is not None:
        raise CliError("give either SCENE or --contact-sheet, not both")
    if n < SHEET_MIN_N:
        raise CliError(f"--contact-sheet {n}: needs at least {SHEET_MIN_N} scenes, one per category")
    for flag, value in (("--views", args.views), ("--kinds", args.kinds), ("--seed", args.seed)):
        if value is not None:
            raise CliError(f"{flag} does not apply to --contact-sheet (it renders overview RGB images)")
    if args.jobs < 1:
        raise CliError(f"--jobs {args.jobs}: must be at least 1")
    size = _check_size(args.size or SHEET_DEFAULT_SIZE)
    from pathlib import Path

    from cando_sim.render.sheet import contact_sheet, pick_scenes

    scenes = pick_scenes(scene_set(args, "all").scenes, n)
    path = contact_sheet(scenes, Path(args.out) / "contact_sheet.png", tile=size, fast=args.fast,
                         workers=args.jobs, data=getattr(args, "data", None))  # fmt: skip
    data = {"contact_sheet": str(path), "scenes": [s.id for s in scenes]}
    emit(args, data, f"{len(scenes)} scenes -> {path}")
    return EXIT_OK


def cmd_render(args) -> int:
    """Runs ``cando render``; returns the exit code (0, or 2 with a message on stderr)."""
    from cando_sim.render.backend import BackendError

    try:
        if args.contact_sheet is not None:
            return _render_sheet(args)
        if args.scene is None:
            raise CliError("give a SCENE id (e.g. cando/4) or --contact-sheet N")
        return _render_one(args)
    except (CliError, BackendError) as err:
        print(f"cando render: error: {err}", file=sys.stderr)
        return EXIT_USAGE


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m cando_sim.render.cli``: the render command on its own."""
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--json", action="store_true", help="print JSON instead of text")
    common.add_argument("--data", metavar="DIR", help="the Can-Do release folder")
    parser = argparse.ArgumentParser(prog="cando")
    add_render_parser(parser.add_subparsers(dest="command", required=True), [common])
    try:
        args = parser.parse_args(["render", *(argv if argv is not None else sys.argv[1:])])
    except SystemExit as exit_:
        return EXIT_USAGE if exit_.code not in (0, None) else EXIT_OK
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
