"""``cando eval`` (a sweep into a results store) and ``cando report`` (tables, charts and a page from stores).

``cando eval`` runs :func:`cando_sim.evaluation.api.run_evaluation`, the path
:func:`cando_sim.evaluate` takes; planners come from ``--planner`` (an installed name or
``MODULE:NAME``) or from a file of written plans (``--plans FILE.jsonl``). Neither command
imports the physics until it runs.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from cando_sim.cli_planners import add_planner_options, build_planners, given_options, preflight
from cando_sim.cli_support import EXIT_INVALID, EXIT_OK, CliError, emit, format_table, parse_prices
from cando_sim.release.source import DataNotFoundError

__all__ = ["add_eval_parser", "cmd_eval", "add_report_parser", "cmd_report", "add_price", "add_sweep_checks"]

_EVAL_DESCRIPTION = ("Run planners over scenes, judged symbolically and in physics, into a SQLite store; a restarted "
                     "sweep skips the rows it has.")  # fmt: skip


def add_sweep_checks(s: argparse.ArgumentParser) -> None:
    """The goal source and the checks a sweep makes before its first run (``eval``, ``reproduce``)."""
    s.add_argument("--goals", choices=("annotated", "release"), default="annotated",
                   help="the goals scored: annotated (the release with our overlay; default) or release (the "
                   "release's own end states, as the paper)")  # fmt: skip
    s.add_argument("--preflight", action=argparse.BooleanOptionalAction, default=True,
                   help="check each model's key and server before any run (default)")  # fmt: skip
    s.add_argument("--allow-mixed", action="store_true",
                   help="resume a store written by other versions (each row keeps its own)")  # fmt: skip


def add_price(s: argparse.ArgumentParser) -> None:
    s.add_argument("--price", action="append", metavar="MODEL=IN,OUT",
                   help="dollars per million tokens in and out, e.g. openai:gpt-4o=2.5,10 (repeat)")  # fmt: skip


def add_eval_parser(subparsers, parents: Sequence[argparse.ArgumentParser] = ()) -> argparse.ArgumentParser:
    """Adds ``eval`` to a ``cando`` subparsers object and returns its parser."""
    s = subparsers.add_parser("eval", parents=list(parents), help="sweep planners over scenes into a results store",
                              description=_EVAL_DESCRIPTION)  # fmt: skip
    which = s.add_mutually_exclusive_group(required=True)
    which.add_argument("--planner", action="append", metavar="P",
                       help="a planner (repeat, or P,Q): reference, astar, random, direct, cot, rap, ..., or "
                       "MODULE:NAME, a planner class or function of your own")  # fmt: skip
    which.add_argument("--plans", metavar="FILE.jsonl",
                       help='score written plans: one {"scene": ID, "plan": TEXT} a line ("seed", "raw_output" '
                       "optional); the scenes default to the file's")  # fmt: skip
    s.add_argument("--scenes", action="append", metavar="SELECTOR",
                   help="builtin, cando, all; [SOURCE:]CATEGORY (cando:safety); [SOURCE:][CATEGORY/]ASPECT "
                   "(cando:hazards); scene ids (cando/134,builtin/turn_off_stove); @FILE; comma-separated")  # fmt: skip
    s.add_argument("--seeds", type=int, metavar="N",
                   help="seeds 0..N-1 per scene and planner (default 1; --plans: to the file's highest)")  # fmt: skip
    s.add_argument("--physics", action=argparse.BooleanOptionalAction, default=True,
                   help="run each plan in physics too (default); --no-physics: the symbolic verdict only")  # fmt: skip
    s.add_argument("--robot", metavar="NAME|FILE", default=None,
                   help="robot profile the physics runs with: stretch3 (the default, Hello Robot Stretch 3), "
                        "ideal (an upper bound), or a profile file (.yaml); results record it and reports split by "
                        "it")  # fmt: skip
    s.add_argument("--workers", type=int, metavar="N", help="worker processes, or local Ray CPUs (default: all CPUs)")
    s.add_argument("--backend", choices=("local", "ray"), default="local", help="local process pool (default) or Ray")
    s.add_argument("--address", metavar="ADDR", help="Ray cluster address (default: start a local Ray instance)")
    s.add_argument("--out", required=True, metavar="RESULTS.sqlite", help="the results store (created or resumed)")
    s.add_argument("--timeout", type=float, default=300.0, metavar="S",
                   help="wall-clock limit of one run, seconds; 0 for none (default 300)")  # fmt: skip
    s.add_argument("--retry-errors", action="store_true", help="run again the rows recorded as errors or timeouts")
    s.add_argument("--video", action="store_true",
                   help="record an H.264 MP4 of each physics run in RESULTS.videos/ (the report plays it)")  # fmt: skip
    add_closed_loop_options(s)
    add_planner_options(s, models=True)
    add_sweep_checks(s)
    s.set_defaults(func=cmd_eval)
    return s


def add_closed_loop_options(s: argparse.ArgumentParser) -> None:
    """``--closed-loop`` and its settings (see :mod:`cando_sim.closed_loop`)."""
    from cando_sim.closed_loop import DEFAULT_MAX_REPLANS, DEFAULT_MAX_STEPS
    from cando_sim.planning import FEEDBACK_MODES

    s.add_argument("--closed-loop", action="store_true",
                   help="run each plan step by step in physics; on a failed step, or done() with the goal unmet, "
                   "the planner replans from feedback (planners without replan run open-loop)")  # fmt: skip
    s.add_argument("--max-replans", type=int, default=DEFAULT_MAX_REPLANS, metavar="N",
                   help=f"with --closed-loop: the replan budget per run (default {DEFAULT_MAX_REPLANS})")  # fmt: skip
    s.add_argument("--feedback", choices=FEEDBACK_MODES, default="both",
                   help="with --closed-loop: the verdicts the planner is told at each step (default both)")  # fmt: skip
    s.add_argument("--max-steps", type=int, default=DEFAULT_MAX_STEPS, metavar="N",
                   help=f"with --closed-loop: physics steps per run over all its plans (default "
                   f"{DEFAULT_MAX_STEPS})")  # fmt: skip


def _loop_settings(args):
    """The closed loop's settings from ``--closed-loop`` and its options, or None."""
    from cando_sim.closed_loop import DEFAULT_MAX_REPLANS, DEFAULT_MAX_STEPS, LoopSettings

    if not args.closed_loop:
        defaults = {"max_replans": DEFAULT_MAX_REPLANS, "feedback": "both", "max_steps": DEFAULT_MAX_STEPS}
        changed = [f"--{n.replace('_', '-')}" for n, d in defaults.items() if getattr(args, n) != d]
        if changed:
            raise CliError(f"{', '.join(changed)} needs --closed-loop")
        return None
    if not args.physics:
        raise CliError("--closed-loop needs --physics: the plan runs in physics step by step")
    if args.max_replans < 0:
        raise CliError(f"--max-replans {args.max_replans}: expected 0 or more")
    if args.max_steps < 1:
        raise CliError(f"--max-steps {args.max_steps}: expected at least 1")
    return LoopSettings(max_replans=args.max_replans, feedback=args.feedback, max_steps=args.max_steps,
                        images=args.images != "none")  # fmt: skip


def add_report_parser(subparsers, parents: Sequence[argparse.ArgumentParser] = ()) -> argparse.ArgumentParser:
    """Adds ``report`` to a ``cando`` subparsers object and returns its parser."""
    s = subparsers.add_parser("report", parents=list(parents), help="tables, charts and an HTML page from results "
                              "stores", description="Merge one or more results stores into one report, keyed by "
                              "configuration (model, planner, guidance, images, goals, robot). The stores are "
                              "only read.")  # fmt: skip
    s.add_argument("stores", nargs="+", metavar="RESULTS.sqlite",
                   help="results stores written by cando eval; a run an earlier store has is dropped")  # fmt: skip
    s.add_argument("--out", required=True, metavar="DIR", help="the report folder (created)")
    s.add_argument("--no-render", action="store_true", help="skip rendering each scene's overview")
    add_price(s)
    s.set_defaults(func=cmd_report)
    return s


def _plans_source(args) -> tuple[list[str], dict, str, int | None]:
    """For ``--plans``: the planner, its options, the default selector and the highest seed in the file."""
    from cando_sim.evaluation.plan_file import PlanFileError, read_plan_file

    path = Path(args.plans)
    try:
        records = read_plan_file(path)
    except FileNotFoundError:
        raise CliError(f"--plans {path}: no such file") from None
    except IsADirectoryError:
        raise CliError(f"--plans {path}: is a folder, not a JSONL file") from None
    except PlanFileError as err:
        raise CliError(f"--plans: {err}") from None
    if not records:
        raise CliError(f"--plans {path}: no plans in the file")
    seeds = [r.seed for r in records if r.seed is not None]
    selector = ",".join(dict.fromkeys(r.scene for r in records))
    return ["plans"], {"path": str(path.resolve())}, selector, max(seeds) if seeds else None


def cmd_eval(args) -> int:
    from cando_sim.evaluation.api import run_evaluation, sweep_config
    from cando_sim.evaluation.selector import SelectorError, select_scenes
    from cando_sim.evaluation.store import StoreError

    options = given_options(args)
    options.pop("model", None)
    models = list(dict.fromkeys(args.model or []))
    if args.plans is not None:
        planners, file_options, file_scenes, top_seed = _plans_source(args)
        options |= file_options
        selector = ",".join(args.scenes) if args.scenes else file_scenes
        seeds = args.seeds if args.seeds is not None else (top_seed + 1 if top_seed is not None else 1)
    else:
        planners = list(dict.fromkeys(p.strip() for item in args.planner for p in item.split(",") if p.strip()))
        if not args.scenes:
            raise CliError("--scenes is required with --planner (e.g. --scenes builtin)")
        selector, seeds = ",".join(args.scenes), args.seeds if args.seeds is not None else 1
    if seeds < 1:
        raise CliError(f"--seeds {seeds}: expected a count of at least 1")
    if args.workers is not None and args.workers < 1:
        raise CliError(f"--workers {args.workers}: expected at least 1")
    if args.address is not None and args.backend != "ray":
        raise CliError("--address needs --backend ray")
    if args.video and not args.physics:
        raise CliError("--video needs --physics")
    loop = _loop_settings(args)
    robot = _robot_name(args.robot)
    built = build_planners(planners, models, options)
    if args.backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise CliError("--backend ray needs Ray: pip install ray") from None
    try:
        selection = select_scenes(selector, data=args.data)
    except SelectorError as err:
        raise CliError(f"--scenes: {err}") from None
    except DataNotFoundError as err:
        raise CliError(str(err)) from None
    for where, message in selection.errors:
        print(f"warning: skipped {where}: {message}", file=sys.stderr)
    preflight(built, network=args.preflight)
    out = Path(args.out)
    config = sweep_config(selection.scenes, out=out, data=args.data, physics=args.physics,
                          timeout_s=args.timeout if args.timeout > 0 else None, guidance=args.guidance,
                          images=args.images, goals=args.goals, options=options, video=args.video,
                          backend=args.backend, closed_loop=loop, robot=robot)  # fmt: skip
    workers = args.workers or os.cpu_count() or 1
    try:
        result = run_evaluation(out, selection.scenes, [(name, model) for name, model, _ in built], range(seeds),
                                config, workers=workers, address=args.address, progress=not args.json,
                                retry_failed=args.retry_errors, allow_mixed=args.allow_mixed)  # fmt: skip
    except StoreError as err:
        raise CliError(f"--out: {err}") from None
    except KeyboardInterrupt:
        print(f"cando eval: interrupted; the finished rows are in {out}: run the same command to resume",
              file=sys.stderr)  # fmt: skip
        return 130
    for note in result.notes:
        print(f"note: --allow-mixed: {note}", file=sys.stderr)
    summary = result.summary
    table = _config_summary(result.rows, result.configurations, loop)
    data = summary.to_dict() | {"out": str(out), "scenes": len(selection.scenes), "configurations": table}
    text = (
        f"{summary.jobs} runs ({len(selection.scenes)} scenes x {len(result.configurations)} configurations x "
        f"{seeds} seed{'s' * (seeds != 1)}): "
        f"{summary.ran} run now, {summary.skipped} already in the store; {summary.errors} errors, "
        f"{summary.timeouts} timeouts; {summary.wall_s:.1f} s on {workers} {args.backend} workers -> {out}\n\n"
        + _summary_table(table)
        + f"\n\nnext: cando report {out} --out DIR"
    )
    emit(args, data, text)
    failed = [c["label"] for c in table if c["runs"] and c["errors"] + c["timeouts"] == c["runs"]]
    if failed:
        print(f"cando eval: every run of {', '.join(failed)} failed (see the errors above, or the report's Run "
              "errors); fix the cause and rerun with --retry-errors", file=sys.stderr)  # fmt: skip
        return EXIT_INVALID
    return EXIT_OK


def _robot_name(robot: str | None) -> str:
    """The ``--robot`` profile, checked before the first run: its shipped name, or the file as given."""
    from cando_sim.physics.profiles import DEFAULT_ROBOT, ProfileError, load_profile

    try:
        load_profile(robot)
    except ProfileError as err:
        raise CliError(f"--robot: {err}") from None
    return robot or DEFAULT_ROBOT


def _config_summary(rows, configs, loop=None) -> list[dict]:
    """Per configuration: runs, symbolic and physical % (JSON numbers; None where there are none), errors;
    the robot-limit failures and the physical % with them set aside; closed-loop, ``success_at_replans``:
    physical success % within 0, 1, ... replans."""
    from cando_sim.evaluation.loop_report import success_at_replans
    from cando_sim.evaluation.report import _pct
    from cando_sim.physics.profiles import ROBOT_LIMIT_FAILURES

    out = []
    for c in configs:
        rs = [r for r in rows if r.configuration == c]
        physics = any(r.physics for r in rs)
        limited = sum(r.physical_failure in ROBOT_LIMIT_FAILURES for r in rs)
        successes = sum(bool(r.physical_success) for r in rs)
        out.append(c.to_dict() | {
            "label": c.label(),
            "runs": len(rs),
            "symbolic_pct": _pct(sum(bool(r.symbolic_valid) for r in rs), len(rs)),
            "physical_pct": _pct(successes, len(rs)) if physics else None,
            "robot_limited": limited if physics else None,
            "physical_pct_robot_aside": _pct(successes, len(rs) - limited) if physics else None,
            "errors": sum(r.status == "error" for r in rs),
            "timeouts": sum(r.status == "timeout" for r in rs),
        } | ({"success_at_replans": success_at_replans(rs, loop.max_replans)} if loop is not None else {}))  # fmt: skip
    return out


def _summary_table(summary: list[dict]) -> str:
    show = lambda x: "-" if x is None else f"{x:.1f}" if isinstance(x, float) else str(x)  # noqa: E731
    if summary and "success_at_replans" in summary[0]:
        n = len(summary[0]["success_at_replans"])
        return format_table([(c["label"], c["runs"], *(show(x) for x in c["success_at_replans"]), c["errors"],
                              c["timeouts"]) for c in summary],
                            ("configuration", "runs", *(f"physical % at {k} replans" for k in range(n)), "errors",
                             "timeouts"))  # fmt: skip
    return format_table([(c["label"], c["robot"], c["runs"], show(c["symbolic_pct"]), show(c["physical_pct"]),
                          show(c["robot_limited"]), show(c["physical_pct_robot_aside"]), c["errors"], c["timeouts"])
                         for c in summary],
                        ("configuration", "robot", "runs", "symbolic %", "physical %", "robot limits",
                         "physical % (robot limits aside)", "errors", "timeouts"))  # fmt: skip


def cmd_report(args) -> int:
    from cando_sim.evaluation.report import write_report
    from cando_sim.evaluation.store import StoreError

    out = Path(args.out)
    for store in args.stores:
        path = Path(store)
        if not path.is_file():
            why = "is a folder" if path.is_dir() else "does not exist"
            raise CliError(f"no results store at {store} (it {why}); write one with `cando eval ... --out {store}`")
    if out.exists() and not out.is_dir():  # the input itself, or any other file: never written over
        raise CliError(f"--out {out}: is a file; give a folder for the report")
    try:
        files = write_report(args.stores, out, render=not args.no_render, data=args.data,
                             prices=parse_prices(args.price))  # fmt: skip
    except StoreError as err:
        raise CliError(str(err)) from None
    except OSError as err:
        raise CliError(f"--out {out}: cannot write the report: {err.strerror or err}") from None
    lines = [f"report: {files.html}", f"  markdown: {files.markdown}", f"  json:     {files.json}",
             f"  csv:      {', '.join(Path(c).name for c in files.csv)}",
             f"  charts:   {', '.join(files.charts)}"]  # fmt: skip
    lines += [f"note: {n}" for n in files.notes]
    emit(args, files.to_dict(), "\n".join(lines))
    return EXIT_OK
