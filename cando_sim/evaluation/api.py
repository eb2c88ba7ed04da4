"""``cando_sim.evaluate``: a sweep from Python, into the same results store as ``cando eval``.

Example::

    import cando_sim

    result = cando_sim.evaluate("my_planner:MyPlanner", scenes="builtin", seeds=1, physics=True,
                                workers=2, out="results/mine.sqlite")
    print(sum(r.physical_success for r in result.rows), "of", len(result.rows))

``cando eval`` runs :func:`run_evaluation` too, so a store written either way resumes the other.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path

from cando_sim.closed_loop import LoopSettings
from cando_sim.evaluation.config import Configuration
from cando_sim.evaluation.jobs import DEFAULT_TIMEOUT_S, SweepConfig
from cando_sim.evaluation.store import RunRow
from cando_sim.evaluation.sweep import SweepSummary
from cando_sim.scene import Scene

__all__ = ["Evaluation", "evaluate", "run_evaluation", "sweep_config"]


@dataclasses.dataclass(frozen=True)
class Evaluation:
    """What a sweep left in its store.

    Attributes:
        out: the results store.
        rows: the rows of the sweep's jobs (run now or found in the store), by key.
        configurations: the sweep's configurations, in the order asked.
        summary: what this run did (ran, skipped, errors, timeouts, wall time).
        notes: things worth telling the user (rows of other versions in the store).
    """

    out: Path
    rows: tuple[RunRow, ...]
    configurations: tuple[Configuration, ...]
    summary: SweepSummary
    notes: tuple[str, ...] = ()


def sweep_config(scenes: Sequence[Scene], *, out: str | Path, data=None, physics: bool = True,
                 timeout_s: float | None = DEFAULT_TIMEOUT_S, guidance: str = "none", images: str = "original",
                 goals: str = "annotated", options: Mapping | None = None, video: bool = False,
                 backend: str = "local", closed_loop: LoopSettings | None = None,
                 robot: str | None = None) -> SweepConfig:  # fmt: skip
    """The :class:`SweepConfig` of a sweep over ``scenes`` into ``out`` (videos go beside it).

    ``closed_loop`` runs every plan closed-loop; with ``images="none"`` its replans carry no images.
    ``robot`` is the robot profile's name or file (default ``stretch3``), checked here.

    Raises:
        ValueError: for a closed loop without physics, or a robot profile that cannot be read.
    """
    from cando_sim.physics.profiles import DEFAULT_ROBOT, ProfileError, load_profile

    try:
        load_profile(robot)
    except ProfileError as err:
        raise ValueError(f"robot: {err}") from None
    if closed_loop is not None and not physics:
        raise ValueError("a closed loop runs the plan in physics: it needs physics=True")
    if closed_loop is not None and images == "none" and closed_loop.images:
        closed_loop = dataclasses.replace(closed_loop, images=False)
    from cando_sim.catalog import source_of
    from cando_sim.evaluation.sweep import git_commit
    from cando_sim.release.source import find_data_dir

    out = Path(out)
    needs_release = any(s.source == "cando" for s in scenes)
    return SweepConfig(
        physics=physics,
        timeout_s=timeout_s,
        data=str(find_data_dir(data)) if needs_release else None,
        guidance=guidance,
        images=images,
        goals=goals,
        user_scenes=tuple(dict.fromkeys(s.source_ref for s in scenes if source_of(s.id) == "user")),
        planner_options=tuple(sorted((options or {}).items())),
        video_dir=str(out.with_name(out.stem + ".videos").resolve()) if video and physics else None,
        backend=backend,
        commit=git_commit(),
        closed_loop=closed_loop,
        robot=robot or DEFAULT_ROBOT,
    )


def run_evaluation(out: str | Path, scenes: Sequence[Scene], planners: Sequence[tuple[str, str]], seeds: Iterable[int],
                   config: SweepConfig, *, workers: int, address: str | None = None, progress: bool = False,
                   retry_failed: bool = False, allow_mixed: bool = False) -> Evaluation:  # fmt: skip
    """Runs the sweep's missing jobs into the store at ``out`` and reads back its rows.

    Args:
        out: the results store (created or resumed).
        scenes: the scenes.
        planners: ``(spec, model)`` pairs; the model is empty for a planner without one.
        seeds: the seeds of every scene and planner.
        config: what every job shares (:func:`sweep_config`).
        workers, address, progress, retry_failed: see :func:`~.sweep.run_sweep`.
        allow_mixed: resume a store written by other versions.

    Raises:
        cando_sim.evaluation.store.StoreError: for a path that is not a store, cannot be
            written, or holds other settings or versions.
        KeyboardInterrupt: passed on after the finished rows are committed.
    """
    from cando_sim.evaluation.config import run_versions
    from cando_sim.evaluation.store import ResultStore
    from cando_sim.evaluation.sweep import job_key, make_jobs, run_sweep

    out = Path(out)
    jobs = make_jobs(scenes, planners, seeds)
    with ResultStore(out) as store:
        store.claim_settings(config.settings())
        mixed = store.claim_versions(run_versions(config.commit), allow_mixed=allow_mixed)
        summary = run_sweep(store, jobs, config, workers=workers, address=address, progress=progress,
                            retry_failed=retry_failed, scenes=scenes)  # fmt: skip
        keys = {job_key(j, config) for j in jobs}
        rows = tuple(r for r in store.rows() if r.key in keys)
    notes = tuple(f"the store has rows of other versions ({diff})" for diff in mixed)
    configs = tuple(dict.fromkeys(config.configuration(j) for j in jobs))
    return Evaluation(out=out, rows=rows, configurations=configs, summary=summary, notes=notes)


def evaluate(
    planner: str | Callable | Sequence[str | Callable],
    *,
    scenes: str | Sequence[str] = "builtin",
    seeds: int | Iterable[int] = 1,
    physics: bool = True,
    workers: int | None = None,
    out: str | Path,
    options: Mapping | None = None,
    models: Sequence[str] = (),
    guidance: str = "none",
    images: str = "original",
    goals: str = "annotated",
    timeout_s: float | None = DEFAULT_TIMEOUT_S,
    data=None,
    preflight: bool = True,
    progress: bool = False,
    retry_errors: bool = False,
    allow_mixed: bool = False,
    closed_loop: LoopSettings | None = None,
    robot: str | None = None,
) -> Evaluation:
    """Evaluates planners over scenes, judged symbolically and (with ``physics``) in MuJoCo, into ``out``.

    Args:
        planner: a spec (an installed name such as ``"astar"``, or ``"MODULE:NAME"``), a
            module-level planner class or function returning a planner, or a list of them.
            Workers build their own planner from it, so an instance cannot be passed.
        scenes: a ``cando eval --scenes`` selector (``"builtin"``, ``"cando:safety"``,
            ``"builtin/green_pear,cando/4"``), or a list of them.
        seeds: a count N (seeds 0..N-1), or the seeds themselves.
        physics: run every plan in physics too.
        workers: worker processes (default: every CPU).
        out: the results store (created or resumed, as ``cando eval --out``).
        options: constructor options, given to every planner that takes them.
        models: ``provider:name`` models; a planner built with a model runs once per model.
        guidance, images, goals, timeout_s, data: as ``cando eval``'s options.
        preflight: check each model's key and server before the first run.
        progress: show a progress bar on stderr.
        retry_errors, allow_mixed: as ``cando eval --retry-errors`` / ``--allow-mixed``.
        closed_loop: run each plan closed-loop within these settings (``cando eval --closed-loop``):
            the budget, the feedback mode and the step limit (:class:`cando_sim.closed_loop.LoopSettings`).
        robot: the robot profile (``cando eval --robot``): ``stretch3`` (the default), ``ideal``,
            or a profile file; results record it and reports split by it.

    Returns:
        The rows of the sweep's jobs and what the run did.

    Raises:
        cando_sim.planners.PlannerLookupError: a planner that cannot be found.
        TypeError: an instance where a spec or class belongs, or a bad planner option.
        cando_sim.evaluation.selector.SelectorError: a selector that names nothing.
        cando_sim.evaluation.preflight.PreflightError: a model planner that fails its check.
        cando_sim.evaluation.store.StoreError: see :func:`run_evaluation`.
    """
    from cando_sim.evaluation.preflight import run_preflight
    from cando_sim.evaluation.selector import select_scenes
    from cando_sim.planners import build_planner, planner_factory, spec_of, takes_model

    one = isinstance(planner, str) or callable(planner) or hasattr(planner, "plan")
    items = [planner] if one else list(planner)
    specs = []
    for item in items:
        if isinstance(item, str):
            specs.append(item)
        elif isinstance(item, type) or callable(item) and not hasattr(item, "plan"):
            specs.append(spec_of(item))
        else:
            raise TypeError(f"planner {item!r}: pass its class, a function returning it, or 'MODULE:NAME'; "
                            "each worker builds its own planner")  # fmt: skip
    options = dict(options or {})
    built = []  # built once here, so a bad planner or option fails before any run
    for spec in specs:
        factory = planner_factory(spec)
        for model in (list(models) or [""]) if takes_model(factory) else [""]:
            built.append((spec, model, build_planner(spec, options, model=model, sweep_seed=0)))
    selector = scenes if isinstance(scenes, str) else ",".join(scenes)
    selected = select_scenes(selector, data=data).scenes
    run_preflight(built, network=preflight)
    config = sweep_config(selected, out=out, data=data, physics=physics, timeout_s=timeout_s, guidance=guidance,
                          images=images, goals=goals, options=options, closed_loop=closed_loop,
                          robot=robot)  # fmt: skip
    seed_list = range(seeds) if isinstance(seeds, int) else list(seeds)
    return run_evaluation(out, selected, [(s, m) for s, m, _ in built], seed_list, config,
                          workers=workers or os.cpu_count() or 1, progress=progress, retry_failed=retry_errors,
                          allow_mixed=allow_mixed)  # fmt: skip
