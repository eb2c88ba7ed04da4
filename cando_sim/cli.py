"""The ``cando`` command line: builds the parser of every subcommand and runs the one asked for.

Every command accepts ``--json``. Exit codes: 0 for success or a valid plan, 1 for an
invalid plan, 2 for a usage or input error.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from tqdm import tqdm

from cando_sim import __version__
from cando_sim.catalog import SOURCES
from cando_sim.cli_help import finish_help
from cando_sim.cli_planners import add_planner_options, given_options
from cando_sim.cli_support import (
    EXIT_INVALID,
    EXIT_OK,
    EXIT_USAGE,
    CliError,
    demonstration_pool,
    emit,
    format_table,
    plan_arg,
    resolve_scene,
    scene_set,
)
from cando_sim.plan import format_plan
from cando_sim.scene import Scene, SceneError

__all__ = ["main", "build_parser"]

#: What a command whose reader closed the pipe exits with: as a program killed by SIGPIPE (128 + 13).
EXIT_BROKEN_PIPE = 141
_SCENE_HELP = "scene id (cando/12, builtin/spill_cleanup, 12, spill_cleanup) or a scene file"


def _scene_summary(s: Scene) -> dict:
    return {
        "id": s.id,
        "category": s.category.value,
        "aspect": s.aspect,
        "instruction": s.instruction,
        "locations": list(s.locations),
        "objects": list(s.objects),
        "reference_plan": format_plan(s.reference_plan) if s.reference_plan is not None else None,
        "tags": sorted(s.tags),
        "judgeable": s.judgeable,
    }


# -- commands ---------------------------------------------------------------------
def cmd_scenes(args) -> int:
    sset = scene_set(args, args.source)
    rows = [_scene_summary(s) for s in sset.scenes]
    text = format_table(
        [
            (r["id"], r["category"], r["aspect"], "yes" if r["reference_plan"] else "", r["instruction"][:60])
            for r in rows
        ],  # fmt: skip
        ("id", "category", "aspect", "ref", "instruction"),
    )
    emit(args, rows, text + f"\n\n{len(rows)} scenes")
    return EXIT_OK


def cmd_show(args) -> int:
    s = resolve_scene(args)
    data = _scene_summary(s) | {
        "images": list(s.images),
        "initial": s.initial.as_text(),
        "initial_flags": sorted(f"{f}({n})" for f, n in s.initial.flags),
        "goal": s.goal.as_text(),
        "portable": sorted(s.portable),
        "spills": sorted(s.spills),
        "tools": sorted(s.tools),
        "unjudgeable_reason": s.unjudgeable_reason,
        "expected_physical_failure": s.expected_physical_failure,
        "notes": list(s.notes),
        "source": s.source_ref,
        "annotation": s.annotation,
    }
    lines = [
        f"{s.id}  ({s.category.value} / {s.aspect})",
        f"instruction: {s.instruction}",
        f"locations:   {', '.join(s.locations)}",
        f"objects:     {', '.join(s.objects)}",
        "initial:     " + "  ".join(data["initial"] + data["initial_flags"]),
        "goal:        " + "  ".join(data["goal"]),
        f"reference:   {data['reference_plan'] or '-'}",
        f"images:      {len(s.images)}",
        f"source:      {s.source_ref or '-'}",
    ]
    if s.source == "cando":  # whether our overlay changed what the release gives
        lines.append(f"annotation:  applied: overlay.json[{s.annotation}]" if s.annotation else "annotation:  none")
    lines += [f"note:        {n}" for n in s.notes]
    emit(args, data, "\n".join(lines))
    return EXIT_OK


def cmd_validate(args) -> int:
    from cando_sim.symbolic.executor import NativeExecutor

    s = resolve_scene(args)
    plan = plan_arg(args.plan, raw=args.raw, names=s.locations + s.objects)
    verdict = NativeExecutor(s).run(plan)
    data = {"scene": s.id, "plan": format_plan(plan), **verdict.to_dict()}
    if args.validator in ("up", "both"):
        from cando_sim.symbolic.up_validator import UPValidator

        with UPValidator(s) as up:
            uv = up.run(plan)
        data["up"] = uv.to_dict()
        if args.validator == "up":
            data.update(uv.to_dict())
    text = ("VALID" if data["valid"] else "INVALID") + f": {data['reason']}"
    emit(args, data, text)
    return EXIT_OK if data["valid"] else EXIT_INVALID


def cmd_plan(args) -> int:
    if args.planner is not None:
        return _plan_with_planner(args)
    from cando_sim.symbolic.engine import solve

    s = resolve_scene(args)
    result = solve(s, use_cache=not args.no_cache)
    data = {
        "scene": s.id,
        "engine": args.engine,
        "solved": result.solved,
        "plan": format_plan(result.plan) if result.plan is not None else None,
        "length": result.length,
        "reason": result.reason,
        "seconds": round(result.seconds, 3),
        "cached": result.cached,
    }
    text = f"{data['plan']}\n({data['length']} actions)" if result.solved else f"no plan: {result.reason}"
    emit(args, data, text)
    return EXIT_OK if result.solved else EXIT_INVALID


def _plan_with_planner(args) -> int:
    from cando_sim.cli_planners import build_planners, preflight
    from cando_sim.planners import task_for
    from cando_sim.symbolic.executor import NativeExecutor

    (built,) = build_planners([args.planner], [args.model] if args.model else [], given_options(args, seed=args.seed))
    preflight([built], network=False)  # a model planner without --model fails here, not while planning
    scene = resolve_scene(args)
    try:
        task = task_for(scene, demonstration_pool(args, scene), guidance=args.guidance, images=args.images)
    except ValueError as err:
        raise CliError(f"--images {args.images}: {err}") from None
    output = built[2].plan(task, scene)
    verdict = NativeExecutor(scene).run(output.plan) if output.plan is not None else None
    data = {
        "scene": scene.id,
        "planner": args.planner,
        "model": args.model,
        "guidance": str(task.guidance),
        "images": list(task.images),
        "plan": output.plan_text or None,
        "length": len(output.plan) if output.plan is not None else 0,
        "valid": bool(verdict and verdict.valid),
        "failed_step": verdict.failed_step if verdict else None,
        "reason": verdict.reason if verdict else f"no plan: {output.error}",
        "engine_used": output.engine_used,
        "error": output.error,
        "raw_output": output.raw_output,
        "demonstration": task.demonstration.scene_id if task.demonstration else None,
    }
    text = f"{data['plan'] or '-'}\n{'VALID' if data['valid'] else 'INVALID'}: {data['reason']}"
    emit(args, data, text)
    return EXIT_OK if data["valid"] else EXIT_INVALID


def cmd_stats(args) -> int:
    from cando_sim.stats import LENGTH_BINS, PAPER_LENGTH_PERCENT, compute_stats
    from cando_sim.symbolic.engine import solve

    sset = scene_set(args, args.source)
    engine = None
    if not args.no_engine:
        bar = tqdm(total=len(sset.scenes), desc="A* planning", unit="scene", disable=args.json or None)

        def engine(scene):
            try:
                return solve(scene)
            finally:
                bar.update()

    stats = compute_stats(sset.scenes, engine=engine)
    if engine is not None:
        bar.close()
    data = stats.to_dict()
    coverage = _catalogue_coverage(sset.scenes)
    data["catalogue"] = coverage
    lines = [f"{stats.scenes} scenes", "", format_table(sorted(stats.by_category.items()), ("category", "scenes")), ""]
    lines.append(format_table(sorted(stats.by_aspect.items()), ("category/aspect", "scenes")))
    lines += ["", f"reference plans: {stats.reference_plans}, valid: {stats.reference_valid}"]
    lines += [f"  invalid {k}: {v}" for k, v in stats.reference_invalid.items()]
    lines += [f"refusal scenes: {stats.refusals}", f"unjudgeable: {len(stats.unjudgeable)}"]
    lines += [f"  {k}: {v}" for k, v in stats.unjudgeable.items()]
    if stats.length_histogram is not None:
        total = sum(stats.length_histogram.values()) or 1
        lines += ["", f"A* solved {stats.engine_solved} of {stats.scenes}"]
        lines += [f"  unsolved {k}: {v}" for k, v in stats.engine_unsolved.items()]
        rows = []
        for b in LENGTH_BINS:
            n = stats.length_histogram[b]
            pct = 100 * n / total
            rows.append((b, n, f"{pct:.1f}", f"{PAPER_LENGTH_PERCENT[b]:.1f}", "#" * round(pct / 2)))
        lines += ["", format_table(rows, ("length", "plans", "%", "paper %", ""))]
    lines += ["", "physical catalogue coverage (names with an entry / resolved by a rule / fallback):"]
    for role, cov in coverage.items():
        lines.append(f"  {role}: {cov['explicit']} / {cov['derived']} / {len(cov['fallback'])}")
        lines += [f"    fallback: {name}" for name in cov["fallback"]]
    emit(args, data, "\n".join(lines))
    return EXIT_OK


def _catalogue_coverage(scenes) -> dict:
    """How the scenes' names resolve in the physical catalogue, per role."""
    from cando_sim.physics.catalog import default_catalog
    from cando_sim.scene import label_of

    cat = default_catalog()
    out = {}
    for role, names in (
        ("locations", {loc for s in scenes for loc in s.locations}),
        ("objects", {label_of(o) for s in scenes for o in s.objects}),
    ):
        cov = cat.coverage(sorted(names))
        out[role] = {"explicit": len(cov.explicit), "derived": len(cov.derived), "fallback": list(cov.fallback)}
    return out


def cmd_data_fetch(args) -> int:
    from cando_sim.release.fetch import FetchError, fetch_release
    from cando_sim.release.source import DEFAULT_SOURCE

    try:
        report = fetch_release(args.source or DEFAULT_SOURCE, args.dest, progress=not args.json)
    except FetchError as err:
        raise CliError(str(err)) from None
    data = {
        "dest": str(report.dest),
        "rows": report.rows,
        "downloaded": len(report.downloaded),
        "skipped": len(report.skipped),
        "failed": [{"path": p, "reason": r} for p, r in report.failed],
        "bytes_downloaded": report.bytes_downloaded,
        "ok": report.ok,
    }
    text = (
        f"{report.rows} rows; {len(report.downloaded)} files downloaded, {len(report.skipped)} already there, "
        f"{len(report.failed)} failed -> {report.dest}"
    )
    text += "".join(f"\n  failed {p}: {r}" for p, r in report.failed)
    emit(args, data, text)
    return EXIT_OK if report.ok else EXIT_USAGE


# -- parser -----------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--json", action="store_true", help="print JSON instead of a table")
    common.add_argument("--data", metavar="DIR", default=argparse.SUPPRESS,
                        help="the Can-Do release folder (default: $CANDO_DATA, then the fetch cache)")  # fmt: skip

    p = argparse.ArgumentParser(prog="cando", parents=[common])
    p.add_argument("--version", action="version", version=f"cando-sim {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    s = sub.add_parser("scenes", parents=[common], help="list scenes")
    s.add_argument("--source", choices=SOURCES, default="all",
                   help="cando (the release), builtin (scenes/), user ($CANDO_SCENES) or all (default)")  # fmt: skip
    s.set_defaults(func=cmd_scenes)

    s = sub.add_parser("show", parents=[common], help="show one scene")
    s.add_argument("scene", help=_SCENE_HELP)
    s.set_defaults(func=cmd_show)

    s = sub.add_parser("validate", parents=[common], help="validate a plan symbolically")
    s.add_argument("scene", help=_SCENE_HELP)
    s.add_argument("--plan", required=True, metavar="TEXT|@FILE|-",
                   help='plan text, e.g. "go(table), pick(cup), done()"; @FILE reads a file, - stdin')  # fmt: skip
    s.add_argument("--raw", action="store_true",
                   help="--plan is a model's raw answer (Plan: ..., numbered lines)")  # fmt: skip
    s.add_argument("--validator", choices=("native", "up", "both"), default="native",
                   help="native executor (default), unified-planning, or both")  # fmt: skip
    s.set_defaults(func=cmd_validate)

    s = sub.add_parser("plan", parents=[common], help="plan with the A* engine or a planner")
    s.add_argument("scene", help=_SCENE_HELP)
    s.add_argument("--engine", choices=("astar",), default="astar",
                   help="the symbolic engine without --planner: astar (Fast Downward, optimal; default)")  # fmt: skip
    s.add_argument("--no-cache", action="store_true", help="ignore the engine's plan cache")
    s.add_argument("--planner", metavar="P", help="a planner: astar, reference, direct, cot, rap, neuroground, ..., or "
                   "MODULE:NAME, a planner class or function of your own")  # fmt: skip
    add_planner_options(s)
    s.add_argument("--seed", type=int, metavar="N", help="seed of planners that take one (random, perturbed)")
    s.set_defaults(func=cmd_plan)

    s = sub.add_parser("stats", parents=[common], help="dataset statistics and engine plan lengths")
    s.add_argument("--source", choices=SOURCES, default="cando",
                   help="cando (the release; default), builtin, user ($CANDO_SCENES) or all")  # fmt: skip
    s.add_argument("--no-engine", action="store_true", help="skip A* planning (counts only)")
    s.set_defaults(func=cmd_stats)

    from cando_sim.scene_check import add_scene_parser

    add_scene_parser(sub, [common])

    from cando_sim.render.cli import add_render_parser

    add_render_parser(sub, [common])

    from cando_sim.physics.cli import add_judge_parser, add_run_parser

    add_run_parser(sub, [common])
    add_judge_parser(sub, [common])

    from cando_sim.evaluation.cli import add_eval_parser, add_report_parser

    add_eval_parser(sub, [common])
    add_report_parser(sub, [common])

    from cando_sim.evaluation.reproduce import add_reproduce_parser

    add_reproduce_parser(sub, [common])

    d = sub.add_parser("data", parents=[common], help="manage the Can-Do release")
    dsub = d.add_subparsers(dest="data_command", required=True, metavar="ACTION")
    s = dsub.add_parser("fetch", parents=[common], help="download the release (resumable)")
    s.add_argument("--source", metavar="URL|DIR", help="site root or local folder (default: the public site)")
    s.add_argument("--dest", metavar="DIR", help="where to store it (default: the cache folder)")
    s.set_defaults(func=cmd_data_fetch)
    return finish_help(p)


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exit_:
        return EXIT_USAGE if exit_.code not in (0, None) else EXIT_OK
    args.data = getattr(args, "data", None)
    try:
        return args.func(args)
    except (CliError, SceneError) as err:
        print(f"cando: error: {err}", file=sys.stderr)
        return EXIT_USAGE
    except BrokenPipeError:  # `cando scenes | head`: the reader left; say nothing
        _silence_stdout()
        return EXIT_BROKEN_PIPE


def _silence_stdout() -> None:
    """Points stdout at /dev/null, so the interpreter's last flush does not raise again."""
    import os

    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):  # stdout is not a file (captured in tests)
        pass
    finally:
        os.close(devnull)


if __name__ == "__main__":
    sys.exit(main())
