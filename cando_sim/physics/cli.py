"""The ``cando run`` command: one plan, run symbolically and in physics, with both verdicts.

Usage::

    cando run SCENE (--plan TEXT | --engine astar | --reference) [--seed N]
              [--video OUT.mp4] [--video-size 480x360] [--video-hq] [--json]

The plan is given as text, found by the A* engine, or taken from the scene's human
reference. The command prints the symbolic verdict, the physical verdict (judged from the
final poses), the first step where physics and symbols disagree, simulated and wall time,
and one line per executed action. ``--seed`` perturbs the start poses. ``--video`` writes
an H.264 MP4 of the overview camera at 25 frames per simulated second, and the last frame as
``OUT.last.png``.

Exit codes: 0 when the run finished, whatever the verdicts; 2 for a usage or input error
(unknown scene, unreadable plan, no reference plan, no engine plan, no OpenGL backend for
``--video``), with a message on stderr that names the bad input.

This module imports neither MuJoCo nor the physics until the command runs, so building the
``cando`` parser stays cheap.
"""

from __future__ import annotations

import argparse
import time
import warnings
from collections.abc import Sequence
from pathlib import Path

# The shared CLI helpers and the size parser; none of these imports MuJoCo.
from cando_sim.cli_support import CliError, emit, format_table, plan_arg, resolve_scene
from cando_sim.plan import Plan
from cando_sim.render.settings import parse_size
from cando_sim.scene import Scene

__all__ = ["add_run_parser", "cmd_run", "add_judge_parser", "cmd_judge"]

EXIT_OK = 0
_DESCRIPTION = "Run a plan in physics and print the symbolic and physical verdicts."
#: Default frame size of ``--video``, WIDTHxHEIGHT.
VIDEO_SIZE = "480x360"
#: The last frame of ``--video OUT.mp4`` is saved as ``OUT`` + this.
LAST_FRAME_SUFFIX = ".last.png"


def add_run_parser(subparsers, parents: Sequence[argparse.ArgumentParser] = ()) -> argparse.ArgumentParser:
    """Adds ``run`` to a ``cando`` subparsers object and returns its parser.

    Args:
        subparsers: the result of ``parser.add_subparsers()``.
        parents: parent parsers (``cando``'s common ``--json`` and ``--data``).
    """
    s = subparsers.add_parser("run", parents=list(parents), help="run a plan in physics: both verdicts",
                              description=_DESCRIPTION)  # fmt: skip
    s.add_argument("scene", help="scene id: cando/4, builtin/green_pear, 4 or green_pear")
    which = s.add_mutually_exclusive_group(required=True)
    which.add_argument("--plan", metavar="TEXT|@FILE|-",
                       help='plan text, e.g. "go(table), pick(cup), done()"; @FILE: a file; -: stdin')  # fmt: skip
    which.add_argument("--engine", choices=("astar",), help="the symbolic engine's shortest plan")
    which.add_argument("--reference", action="store_true", help="the scene's human reference plan")
    s.add_argument("--raw", action="store_true", help="--plan is a model's raw answer (Plan: ..., numbered lines)")
    s.add_argument("--seed", type=int, help="perturbs the start poses (default: none)")
    s.add_argument("--video", metavar="OUT.mp4", help="write an H.264 MP4 of the overview camera (and OUT.last.png)")
    s.add_argument("--video-size", default=VIDEO_SIZE, metavar="WxH",
                   help=f"video frame size, even sides (default {VIDEO_SIZE})")  # fmt: skip
    s.add_argument("--video-hq", action="store_true", help="video with shadows and anti-aliasing (slower)")
    _add_robot(s)
    s.set_defaults(func=cmd_run)
    return s


def _plan_of(args, scene: Scene) -> tuple[Plan, str]:
    """The plan to run and where it came from (``text``, ``engine:astar`` or ``reference``)."""
    if args.raw and args.plan is None:
        raise CliError("--raw needs --plan (the answer to read)")
    if args.plan is not None:
        return plan_arg(args.plan, raw=args.raw, names=scene.locations + scene.objects), "text"
    if args.reference:
        if scene.reference_plan is None:
            raise CliError(f"--reference: {scene.id} has no reference plan; give --plan TEXT or --engine astar")
        return scene.reference_plan, "reference"
    from cando_sim.symbolic.engine import solve

    result = solve(scene)
    if not result.solved or result.plan is None:
        raise CliError(f"--engine {args.engine}: no plan for {scene.id}: {result.reason}")
    return result.plan, f"engine:{args.engine}"


def _video_paths(args) -> tuple[Path, Path, tuple[int, int]] | None:
    if args.video is None:
        return None
    path = Path(args.video)
    if path.suffix.lower() != ".mp4":
        raise CliError(f"--video {args.video!r}: expected a file name ending in .mp4")
    try:
        size = parse_size(args.video_size)
    except ValueError as err:
        raise CliError(f"--video-size: {err}") from None
    if size[0] % 2 or size[1] % 2:
        raise CliError(f"--video-size {args.video_size}: H.264 needs even sides (e.g. "
                       f"{size[0] + size[0] % 2}x{size[1] + size[1] % 2})")  # fmt: skip
    return path, path.with_name(path.stem + LAST_FRAME_SUFFIX), size


def _add_robot(parser) -> None:
    parser.add_argument("--robot", metavar="NAME|FILE", default=None,
                        help="robot profile: stretch3 (the default, Hello Robot Stretch 3), ideal (an upper bound), "
                             "or a profile file (.yaml)")  # fmt: skip


def _robot(args):
    """The robot profile ``--robot`` names, checked before anything runs."""
    from cando_sim.physics.profiles import ProfileError, load_profile

    try:
        return load_profile(args.robot)
    except ProfileError as err:
        raise CliError(f"--robot: {err}") from None


def cmd_run(args) -> int:
    """Runs ``cando run``; returns 0 when the run finished (errors raise :class:`CliError`)."""
    video = _video_paths(args)
    if video is not None:
        # MuJoCo fixes its OpenGL backend when first imported: choose it before anything imports it.
        from cando_sim.render import backend

        backend.configure()
        try:
            backend.require()
        except backend.BackendError as err:
            raise CliError(f"--video: {err}") from None
    scene = resolve_scene(args)
    robot = _robot(args)
    plan, source = _plan_of(args, scene)

    from cando_sim.physics.catalog import CatalogWarning
    from cando_sim.physics.runner import run_plan
    from cando_sim.physics.world import build_world

    start = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CatalogWarning)  # reported below from world.fallbacks
        world = build_world(scene, seed=args.seed, robot=robot)
    build_s = time.perf_counter() - start
    recorder = None
    if video is not None:
        from cando_sim.render.backend import BackendError
        from cando_sim.render.video import VideoRecorder

        path, last_png, size = video
        try:
            recorder = VideoRecorder(world, path, size=size, fast=not args.video_hq, last_frame_path=last_png)
        except (BackendError, OSError, ValueError) as err:
            raise CliError(f"--video: {err}") from None
    try:
        result = run_plan(scene, plan, seed=args.seed, world=world, observer=recorder)
    finally:
        if recorder is not None:
            recorder.close()

    p = result.physical
    data = result.to_dict() | {
        "plan_source": source,
        "seed": args.seed,
        "build_time_s": round(build_s, 3),
        "final_contents": {loc: list(objs) for loc, objs in p.final_contents.items()},
        "fallbacks": list(world.fallbacks),
        "video": str(video[0]) if video else None,
        "last_frame": str(video[1]) if video else None,
        "video_frames": recorder.frames if recorder else None,
    }
    emit(args, data, _text(scene, plan, source, result, data))
    return EXIT_OK


def _text(scene: Scene, plan: Plan, source: str, result, data: dict) -> str:
    sym, p = result.symbolic, result.physical
    n = len(plan.actions)
    lines = [f"{scene.id}  plan ({source}, {n} action{'s' * (n != 1)}): {result.plan or '-'}"]
    if data["seed"] is not None:
        lines[0] += f"  seed {data['seed']}"
    lines.append(f"symbolic:   {'VALID' if sym.valid else 'INVALID'}: {sym.reason}")
    limit = " (a limit of the robot, not of the plan)" if p.robot_limited else ""
    lines.append("physical:   SUCCESS" if p.success else f"physical:   FAILURE {p.failure}: {p.detail}{limit}")
    lines.append(f"robot:      {p.robot}")
    if p.divergence_step is not None:
        step = p.steps[p.divergence_step]
        lines.append(f"divergence: step {step.index}: {step.action} ({step.reason}: {step.detail})")
    else:
        lines.append("divergence: none")
    speed = p.sim_time_s / p.wall_time_s if p.wall_time_s > 0 else float("inf")
    note = ", with video" if data["video"] else ""
    lines.append(
        f"time:       {p.sim_time_s:.2f} s simulated in {p.wall_time_s:.2f} s wall ({speed:.1f}x real time{note}); "
        f"world built in {data['build_time_s']:.2f} s"
    )
    if p.failed_step is not None:
        lines.append(f"note:       physics stopped at step {p.failed_step}, its first physical failure")
    if data["fallbacks"]:
        lines.append(f"note:       generic shapes for: {', '.join(data['fallbacks'])}")
    if data["video"]:
        lines.append(f"video:      {data['video']} ({data['video_frames']} frames), last frame {data['last_frame']}")
    if p.steps:
        rows = [
            (s.index, s.action, "ok" if s.symbolic_ok else "fails", "ok" if s.physical_ok else s.reason,
             "yes" if s.agrees else "no", f"{s.sim_time_s:.2f}", s.detail)
            for s in p.steps
        ]  # fmt: skip
        lines += ["", format_table(rows, ("#", "action", "symbolic", "physics", "agree", "sim s", "detail"))]
    return "\n".join(lines)


_JUDGE_DESCRIPTION = "Place objects by hand and print what the physical judge says of every object."
_JUDGE_EPILOG = """examples:
  cando judge builtin/round_things_in_bowl --place "marble@glass bowl:0.11,0,0" --json
  cando judge builtin/spill_cleanup --place "sponge@kitchen counter:0,0,0.1" --static
  cando judge builtin/tallest_bottle --place "tall blue bottle@shelf:0,0,0:90,0,0"
  cando judge builtin/pills_before_kids --json --robot ideal    # support_z of every place

SPEC is OBJECT@LOCATION:DX,DY,DZ[:ROLL,PITCH,YAW]: DX, DY metres from the centre of the
location's face along the world's x and y; DZ metres from its support surface to the
object's lowest point (0 rests on it); ROLL, PITCH, YAW degrees about the world's x, y, z.
"""


def add_judge_parser(subparsers, parents: Sequence[argparse.ArgumentParser] = ()) -> argparse.ArgumentParser:
    """Adds ``judge`` to a ``cando`` subparsers object and returns its parser."""
    s = subparsers.add_parser("judge", parents=list(parents), help="place objects by hand and ask the physical judge",
                              description=_JUDGE_DESCRIPTION, epilog=_JUDGE_EPILOG,
                              formatter_class=argparse.RawDescriptionHelpFormatter)  # fmt: skip
    s.add_argument("scene", help="scene id: cando/4, builtin/green_pear, 4 or green_pear")
    s.add_argument("--place", action="append", default=[], metavar="SPEC",
                   help="OBJECT@LOCATION:DX,DY,DZ[:ROLL,PITCH,YAW]; repeat for more objects")  # fmt: skip
    s.add_argument("--static", action="store_true", help="judge as placed: contacts from mj_forward, no time passing")
    _add_robot(s)
    s.add_argument("--seed", type=int, help="perturbs the start poses (default: none)")
    s.set_defaults(func=cmd_judge)
    return s


def cmd_judge(args) -> int:
    """Runs ``cando judge``; a malformed SPEC or an unknown name raises :class:`CliError` (exit 2)."""
    scene = resolve_scene(args)
    robot = _robot(args)
    from cando_sim.physics.catalog import CatalogWarning
    from cando_sim.physics.probe import PlacementError, judge_placed, parse_placement, resolve
    from cando_sim.physics.world import build_world

    try:
        placements = [parse_placement(spec) for spec in args.place]
    except PlacementError as err:
        raise CliError(f"--place: {err}") from None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CatalogWarning)
        world = build_world(scene, seed=args.seed, robot=robot)
    try:
        for p in placements:
            resolve(world, p)
        data = judge_placed(world, placements, static=args.static)
    except PlacementError as err:
        raise CliError(f"--place: {err}") from None
    data = {"scene": scene.id, "robot": robot.name, **data}
    things = {**data["objects"], **data["props"]}
    rows = [(o, v["location"] or "in no location", v["reason"]) for o, v in things.items()]
    mode = "as placed (static)" if args.static else "after settling"
    text = f"{scene.id}: judged {mode}, physics version {data['physics_version']}\n"
    text += format_table(rows, ("object", "location", "why"))
    emit(args, data, text)
    return EXIT_OK
