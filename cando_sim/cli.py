"""The ``cando`` command line.

Every command accepts ``--json``. Exit codes: 0 for success or a valid plan, 1 for an
invalid plan, 2 for a usage or input error.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from tqdm import tqdm

from cando_sim import __version__
from cando_sim.catalog import SOURCES, SceneSet, UnknownSceneError, load_scenes, source_of
from cando_sim.plan import PlanParseError, format_plan, parse_plan
from cando_sim.release.source import DataNotFoundError
from cando_sim.scene import Scene, SceneError

__all__ = ["main", "CliError", "emit", "format_table", "scene_set", "resolve_scene"]

EXIT_OK, EXIT_INVALID, EXIT_USAGE = 0, 1, 2


class CliError(Exception):
    """A usage or input error: printed on stderr, exit code 2."""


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
        sset = load_scenes(source, data=args.data)
    except DataNotFoundError as err:
        raise CliError(str(err)) from None
    for where, message in sset.errors:
        print(f"warning: skipped {where}: {message}", file=sys.stderr)
    return sset


def resolve_scene(args) -> Scene:
    """The scene ``args.scene`` names; an unknown id is a usage error that suggests close ids."""
    try:
        return scene_set(args, source_of(args.scene)).get(args.scene)
    except UnknownSceneError as err:
        raise CliError(str(err)) from None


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
    ] + [f"note:        {n}" for n in s.notes]
    emit(args, data, "\n".join(lines))
    return EXIT_OK


def _parse_plan_arg(text: str):
    try:
        return parse_plan(text)
    except PlanParseError as err:
        raise CliError(f"--plan: {err}") from None


def cmd_validate(args) -> int:
    from cando_sim.symbolic.executor import NativeExecutor

    s = resolve_scene(args)
    plan = _parse_plan_arg(args.plan)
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


def _planner_options(cls, given: dict) -> dict:
    """Keeps the options a planner's constructor accepts; tells the user about the rest."""
    import inspect

    params = inspect.signature(cls).parameters
    if any(p.kind is p.VAR_KEYWORD for p in params.values()):
        return given
    kept = {k: v for k, v in given.items() if k in params}
    ignored = sorted(set(given) - set(kept))
    if ignored:
        print(f"note: planner ignores {', '.join('--' + k.replace('_', '-') for k in ignored)}", file=sys.stderr)
    return kept


def _plan_with_planner(args) -> int:
    from cando_sim.planning import (
        available_planners,
        choose_demonstration,
        demonstration_plan,
        images_for,
        make_task,
    )
    from cando_sim.symbolic.executor import NativeExecutor

    planners = available_planners()
    if args.planner not in planners:
        raise CliError(f"unknown planner {args.planner!r}; installed: {', '.join(sorted(planners)) or 'none'}")
    scene = resolve_scene(args)
    pool = scene_set(args, scene.source).scenes
    renderer = None
    if args.images in ("rendered", "both"):
        from cando_sim.render import renderer
    try:
        images = images_for(scene, args.images, renderer=renderer)
    except ValueError as err:
        raise CliError(str(err)) from None
    task = make_task(
        scene,
        guidance=args.guidance,
        images=images,
        demonstration=choose_demonstration(scene, pool, demonstration_plan),
    )
    given = _given_options(args, seed=args.seed)
    cls = planners[args.planner].load()
    try:
        planner = cls(**_planner_options(cls, given))
    except (TypeError, ValueError) as err:
        raise CliError(f"planner {args.planner}: {err}") from None
    output = planner.plan(task, scene)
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


def _given_options(args, **extra) -> dict:
    """The planner options given on the command line (--model ... and every --option KEY=VALUE)."""
    given = {"model": args.model, "base_url": args.base_url, "temperature": args.temperature, **extra}
    for item in args.option or []:
        key, sep, value = item.partition("=")
        if not sep:
            raise CliError(f"--option {item!r}: expected KEY=VALUE")
        given[key.replace("-", "_")] = _option_value(value)
    return {k: v for k, v in given.items() if v is not None}


def _option_value(text: str):
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text.lower(), text)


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


def _build_planners(names: Sequence[str], models: Sequence[str], options: dict) -> list[tuple[str, str, object]]:
    """Builds each planner once, in the parent, so an unknown planner or a bad option fails at once.

    A planner built with a model is built once per ``--model``; the others once, with no model.

    Returns:
        ``(planner, model, instance)`` triples, in the order asked.
    """
    from cando_sim.evaluation.jobs import accepted_options, planner_class, takes_model

    built = []
    for name in names:
        try:
            cls = planner_class(name)
        except KeyError as err:
            raise CliError(f"--planner: {err.args[0]}") from None
        for model in (models or [""]) if takes_model(cls) else [""]:
            given = {"seed": 0} | options | ({"model": model} if model else {})
            try:
                built.append((name, model, cls(**accepted_options(cls, given))))
            except (TypeError, ValueError, OSError) as err:
                raise CliError(f"planner {name}: {err}") from None
        ignored = sorted(set(options) - set(accepted_options(cls, options)))
        if ignored:
            print(f"note: planner {name} ignores {', '.join('--' + k.replace('_', '-') for k in ignored)}",
                  file=sys.stderr)  # fmt: skip
    return built


def _preflight(built, *, network: bool) -> None:
    """Checks every model planner before any run; a failure is a usage error (exit 2)."""
    from cando_sim.evaluation.preflight import PreflightError, run_preflight

    try:
        result = run_preflight(built, network=network)
    except PreflightError as err:
        hint = "\n(--no-preflight skips the key and server checks, e.g. to replay cached answers)" if network else ""
        raise CliError(f"preflight failed:\n{err}{hint}") from None
    for note in result.notes:
        print(f"note: {note}", file=sys.stderr)


def _config_summary(rows, configs) -> list[dict]:
    """Per configuration: runs, symbolic and physical % (JSON numbers; None where there are none), errors."""
    from cando_sim.evaluation.report import _pct

    out = []
    for c in configs:
        rs = [r for r in rows if r.configuration == c]
        physics = any(r.physics for r in rs)
        out.append(c.to_dict() | {
            "label": c.label(),
            "runs": len(rs),
            "symbolic_pct": _pct(sum(bool(r.symbolic_valid) for r in rs), len(rs)),
            "physical_pct": _pct(sum(bool(r.physical_success) for r in rs), len(rs)) if physics else None,
            "errors": sum(r.status == "error" for r in rs),
            "timeouts": sum(r.status == "timeout" for r in rs),
        })  # fmt: skip
    return out


def _summary_table(summary: list[dict]) -> str:
    show = lambda x: "-" if x is None else f"{x:.1f}" if isinstance(x, float) else str(x)  # noqa: E731
    return format_table([(c["label"], c["runs"], show(c["symbolic_pct"]), show(c["physical_pct"]), c["errors"],
                          c["timeouts"]) for c in summary],
                        ("configuration", "runs", "symbolic %", "physical %", "errors", "timeouts"))  # fmt: skip


def _all_failed(summary: list[dict]) -> list[str]:
    return [c["label"] for c in summary if c["runs"] and c["errors"] + c["timeouts"] == c["runs"]]


def cmd_eval(args) -> int:
    import os

    from cando_sim.evaluation.config import run_versions
    from cando_sim.evaluation.jobs import SweepConfig
    from cando_sim.evaluation.selector import SelectorError, select_scenes
    from cando_sim.evaluation.store import ResultStore, StoreError
    from cando_sim.evaluation.sweep import git_commit, job_key, make_jobs, run_sweep
    from cando_sim.release.source import find_data_dir

    planners = list(dict.fromkeys(p.strip() for item in args.planner for p in item.split(",") if p.strip()))
    models = list(dict.fromkeys(args.model or []))
    options = _given_options(args)
    options.pop("model", None)
    if args.seeds < 1:
        raise CliError(f"--seeds {args.seeds}: expected a count of at least 1")
    if args.workers is not None and args.workers < 1:
        raise CliError(f"--workers {args.workers}: expected at least 1")
    if args.address is not None and args.backend != "ray":
        raise CliError("--address needs --backend ray")
    if args.video and not args.physics:
        raise CliError("--video needs --physics")
    built = _build_planners(planners, models, options)
    if args.backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise CliError("--backend ray needs Ray: pip install ray") from None
    try:
        selection = select_scenes(",".join(args.scenes), data=args.data)
    except SelectorError as err:
        raise CliError(f"--scenes: {err}") from None
    except DataNotFoundError as err:
        raise CliError(str(err)) from None
    for where, message in selection.errors:
        print(f"warning: skipped {where}: {message}", file=sys.stderr)
    _preflight(built, network=args.preflight)
    needs_release = any(s.source == "cando" for s in selection.scenes)
    out = Path(args.out)
    config = SweepConfig(
        physics=args.physics,
        timeout_s=args.timeout if args.timeout > 0 else None,
        data=str(find_data_dir(args.data)) if needs_release else None,
        guidance=args.guidance,
        images=args.images,
        goals=args.goals,
        planner_options=tuple(sorted(options.items())),
        video_dir=str(out.with_name(out.stem + ".videos").resolve()) if args.video else None,
        backend=args.backend,
        commit=git_commit(),
    )
    jobs = make_jobs(selection.scenes, [(name, model) for name, model, _ in built], range(args.seeds))
    workers = args.workers or os.cpu_count() or 1
    try:
        with ResultStore(out) as store:
            store.claim_settings(config.settings())
            mixed = store.claim_versions(run_versions(config.commit), allow_mixed=args.allow_mixed)
            for diff in mixed:
                print(f"note: --allow-mixed: the store has rows of other versions ({diff})", file=sys.stderr)
            summary = run_sweep(store, jobs, config, workers=workers, address=args.address,
                                progress=not args.json, retry_failed=args.retry_errors,
                                scenes=selection.scenes)  # fmt: skip
            keys = {job_key(j, config) for j in jobs}
            rows = [r for r in store.rows() if r.key in keys]
    except StoreError as err:
        raise CliError(f"--out: {err}") from None
    except KeyboardInterrupt:
        print(f"cando eval: interrupted; the finished rows are in {out}: run the same command to resume",
              file=sys.stderr)  # fmt: skip
        return 130
    configs = list(dict.fromkeys(config.configuration(j) for j in jobs))
    table = _config_summary(rows, configs)
    data = summary.to_dict() | {"out": str(out), "scenes": len(selection.scenes), "configurations": table}
    text = (
        f"{summary.jobs} runs ({len(selection.scenes)} scenes x {len(configs)} configurations x {args.seeds} "
        f"seed{'s' * (args.seeds != 1)}): "
        f"{summary.ran} run now, {summary.skipped} already in the store; {summary.errors} errors, "
        f"{summary.timeouts} timeouts; {summary.wall_s:.1f} s on {workers} {args.backend} workers -> {out}\n\n"
        + _summary_table(table)
        + f"\n\nnext: cando report {out} --out DIR"
    )
    emit(args, data, text)
    failed = _all_failed(table)
    if failed:
        print(f"cando eval: every run of {', '.join(failed)} failed (see the errors above, or the report's Run "
              "errors); fix the cause and rerun with --retry-errors", file=sys.stderr)  # fmt: skip
        return EXIT_INVALID
    return EXIT_OK


def cmd_report(args) -> int:
    from cando_sim.evaluation.report import write_report
    from cando_sim.evaluation.store import StoreError

    for store in args.stores:
        if not Path(store).is_file():
            raise CliError(f"no results store at {store}; write one with `cando eval ... --out {store}`")
    try:
        files = write_report(args.stores, args.out, render=not args.no_render, data=args.data,
                             prices=parse_prices(args.price))  # fmt: skip
    except StoreError as err:
        raise CliError(str(err)) from None
    lines = [f"report: {files.html}", f"  markdown: {files.markdown}", f"  json:     {files.json}",
             f"  csv:      {', '.join(Path(c).name for c in files.csv)}",
             f"  charts:   {', '.join(files.charts)}"]  # fmt: skip
    lines += [f"note: {n}" for n in files.notes]
    emit(args, files.to_dict(), "\n".join(lines))
    return EXIT_OK


# -- parser -----------------------------------------------------------------------
def _add_planner_options(s: argparse.ArgumentParser, *, models: bool = False) -> None:
    """The options of model planners, shared by ``cando plan --planner`` and ``cando eval`` (which
    takes several ``--model``, each a configuration of its own)."""
    if models:
        s.add_argument("--model", action="append", metavar="M",
                       help="provider:model, e.g. openai:gpt-4o (repeat for several models)")  # fmt: skip
    else:
        s.add_argument("--model", help="provider:model, e.g. openai:gpt-4o, anthropic:claude-3-opus-20240229")
    s.add_argument("--base-url", help="API base URL (OpenAI-compatible servers: vLLM, Ollama, llama.cpp)")
    s.add_argument("--guidance", choices=("none", "initial", "initial+goal"), default="none",
                   help="ground-truth states given to the planner (the paper's bottleneck study)")  # fmt: skip
    s.add_argument("--images", choices=("original", "rendered", "both", "none"), default="original",
                   help="images sent to the model; none = text only")  # fmt: skip
    s.add_argument("--temperature", type=float)
    s.add_argument("--option", action="append", metavar="KEY=VALUE", help="planner option, e.g. iterations=20")


def _add_sweep_checks(s: argparse.ArgumentParser) -> None:
    """The goal source and the checks a sweep makes before its first run (``eval``, ``reproduce``)."""
    s.add_argument("--goals", choices=("annotated", "release"), default="annotated",
                   help="the goals scored: annotated (the release with our overlay; default) or release (the "
                   "release's own end states, as the paper)")  # fmt: skip
    s.add_argument("--preflight", action=argparse.BooleanOptionalAction, default=True,
                   help="check each model's key and server before any run (default)")  # fmt: skip
    s.add_argument("--allow-mixed", action="store_true",
                   help="resume a store written by other versions (each row keeps its own)")  # fmt: skip


def _add_price(s: argparse.ArgumentParser) -> None:
    s.add_argument("--price", action="append", metavar="MODEL=IN,OUT",
                   help="dollars per million tokens in and out, e.g. openai:gpt-4o=2.5,10 (repeat)")  # fmt: skip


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


def build_parser() -> argparse.ArgumentParser:
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--json", action="store_true", help="print JSON instead of a table")
    common.add_argument("--data", metavar="DIR", default=argparse.SUPPRESS,
                        help="the Can-Do release folder (default: $CANDO_DATA, then the fetch cache)")  # fmt: skip

    p = argparse.ArgumentParser(prog="cando", description=__doc__.splitlines()[0], parents=[common])
    p.add_argument("--version", action="version", version=f"cando-sim {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    s = sub.add_parser("scenes", parents=[common], help="list scenes")
    s.add_argument("--source", choices=SOURCES, default="all")
    s.set_defaults(func=cmd_scenes)

    s = sub.add_parser("show", parents=[common], help="show one scene")
    s.add_argument("scene", help="scene id: cando/12, builtin/spill_cleanup, 12 or spill_cleanup")
    s.set_defaults(func=cmd_show)

    s = sub.add_parser("validate", parents=[common], help="validate a plan symbolically")
    s.add_argument("scene")
    s.add_argument("--plan", required=True, help='plan text, e.g. "go(table), pick(cup), done()"')
    s.add_argument("--validator", choices=("native", "up", "both"), default="native",
                   help="native executor (default), unified-planning, or both")  # fmt: skip
    s.set_defaults(func=cmd_validate)

    s = sub.add_parser("plan", parents=[common], help="plan with the symbolic engine")
    s.add_argument("scene")
    s.add_argument("--engine", choices=("astar",), default="astar")
    s.add_argument("--no-cache", action="store_true", help="ignore the engine's plan cache")
    s.add_argument("--planner", help="a planner from policies/ (astar, reference, direct, cot, rap, neuroground, ...)")
    _add_planner_options(s)
    s.add_argument("--seed", type=int)
    s.set_defaults(func=cmd_plan)

    s = sub.add_parser("stats", parents=[common], help="dataset statistics and engine plan lengths")
    s.add_argument("--source", choices=SOURCES, default="cando")
    s.add_argument("--no-engine", action="store_true", help="skip A* planning (counts only)")
    s.set_defaults(func=cmd_stats)

    from cando_sim.render.cli import add_render_parser

    add_render_parser(sub, [common])

    from cando_sim.physics.cli import add_judge_parser, add_run_parser

    add_run_parser(sub, [common])
    add_judge_parser(sub, [common])

    s = sub.add_parser("eval", parents=[common], help="sweep planners over scenes into a results store",
                       description="Run planners over scenes, judged symbolically and in physics, into a SQLite "
                       "store; a restarted sweep skips the rows it has.")  # fmt: skip
    s.add_argument("--planner", action="append", required=True, metavar="P",
                   help="a planner (repeat, or P,Q): reference, astar, random, direct, cot, rap, ...")  # fmt: skip
    s.add_argument("--scenes", action="append", required=True, metavar="SELECTOR",
                   help="builtin, cando, all; [SOURCE:]CATEGORY (cando:safety); [SOURCE:][CATEGORY/]ASPECT "
                   "(cando:hazards); scene ids (cando/134,builtin/turn_off_stove); @FILE; comma-separated")  # fmt: skip
    s.add_argument("--seeds", type=int, default=1, metavar="N", help="seeds 0..N-1 per scene and planner (default 1)")
    s.add_argument("--physics", action=argparse.BooleanOptionalAction, default=True,
                   help="run each plan in physics too (default); --no-physics: the symbolic verdict only")  # fmt: skip
    s.add_argument("--workers", type=int, metavar="N", help="worker processes, or local Ray CPUs (default: all CPUs)")
    s.add_argument("--backend", choices=("local", "ray"), default="local", help="local process pool (default) or Ray")
    s.add_argument("--address", metavar="ADDR", help="Ray cluster address (default: start a local Ray instance)")
    s.add_argument("--out", required=True, metavar="RESULTS.sqlite", help="the results store (created or resumed)")
    s.add_argument("--timeout", type=float, default=300.0, metavar="S",
                   help="wall-clock limit of one run, seconds; 0 for none (default 300)")  # fmt: skip
    s.add_argument("--retry-errors", action="store_true", help="run again the rows recorded as errors or timeouts")
    s.add_argument("--video", action="store_true", help="record an MP4 of every physics run (beside --out)")
    _add_planner_options(s, models=True)
    _add_sweep_checks(s)
    s.set_defaults(func=cmd_eval)

    s = sub.add_parser("report", parents=[common], help="tables, charts and an HTML page from results stores",
                       description="Merge one or more results stores into one report, keyed by configuration "
                       "(model, planner, guidance, images, goals, robot).")  # fmt: skip
    s.add_argument("stores", nargs="+", metavar="RESULTS.sqlite")
    s.add_argument("--out", required=True, metavar="DIR", help="the report folder (created)")
    s.add_argument("--no-render", action="store_true", help="skip rendering each scene's overview")
    _add_price(s)
    s.set_defaults(func=cmd_report)

    from cando_sim.evaluation.reproduce import add_reproduce_parser

    add_reproduce_parser(sub, [common])

    d = sub.add_parser("data", parents=[common], help="manage the Can-Do release")
    dsub = d.add_subparsers(dest="data_command", required=True, metavar="ACTION")
    s = dsub.add_parser("fetch", parents=[common], help="download the release (resumable)")
    s.add_argument("--source", metavar="URL|DIR", help="site root or local folder (default: the public site)")
    s.add_argument("--dest", metavar="DIR", help="where to store it (default: the cache folder)")
    s.set_defaults(func=cmd_data_fetch)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exit_:
        return EXIT_USAGE if exit_.code not in (0, None) else EXIT_OK
    args.data = getattr(args, "data", None)
    try:
        return args.func(args)
    except CliError as err:
        print(f"cando: error: {err}", file=sys.stderr)
        return EXIT_USAGE
    except SceneError as err:
        print(f"cando: error: {err}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
