"""One job of a sweep: a (scene, planner, model, seed) planned, judged symbolically and in physics, as a row.

:func:`evaluate` runs in a worker process (a local pool's or a Ray worker's) and never
raises for a job's own failure: a planner, validator or physics exception becomes an
``error`` row with the exception and the tail of its traceback, and a job that runs past
the time limit becomes a ``timeout`` row. A model call that failed for good (no key, a
dead server, a 401, retries used up) is an ``error`` row too, never a finished "no plan":
"no plan" means only that a model answered without one. Workers only compute rows; the
parent writes them.

Each row carries its configuration (the model and planner of the job, the sweep's
guidance, images, goal source and robot profile), the versions that judged it, and its
diagnostics (:mod:`~.diagnostics`).

The seed perturbs the physics start poses (:func:`cando_sim.physics.runner.run_plan`) and
seeds the random baselines (see :func:`cando_sim.planners.takes_sweep_seed`).
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import importlib.metadata
import json
import os
import platform
import re
import signal
import socket
import threading
import time
import traceback
import warnings
from contextlib import contextmanager
from pathlib import Path

from cando_sim.closed_loop import LoopSettings
from cando_sim.evaluation.config import ROBOT_PROFILE, Configuration, run_versions
from cando_sim.evaluation.store import RunRow, utc_now
from cando_sim.scene import Scene

__all__ = [
    "DEFAULT_TIMEOUT_S",
    "Job",
    "ModelCallError",
    "SweepConfig",
    "JobTimeout",
    "evaluate",
    "error_row",
    "init_worker",
    "software_versions",
    "video_name",
]

#: Default wall-clock limit of one job, seconds: the slowest release scene runs in about 10 s.
DEFAULT_TIMEOUT_S = 300.0
#: A traceback is kept to this many characters (its tail: the innermost frames).
TRACEBACK_CHARS = 4000
#: Distributions whose versions every row records.
_VERSIONED = ("cando-sim", "mujoco", "dm-control", "numpy", "unified-planning", "up-fast-downward")


@dataclasses.dataclass(frozen=True, order=True)
class Job:
    """One unit of a sweep: with the sweep's guidance, images, goals and robot, the store's key.

    ``model`` is the ``provider:name`` the planner is built with; empty for a planner that takes none.
    """

    scene: str
    planner: str
    seed: int
    model: str = ""


class ModelCallError(RuntimeError):
    """A model call that failed for good inside a planner: the job is an ``error`` row, not a "no plan"."""


@dataclasses.dataclass(frozen=True)
class SweepConfig:
    """What every job of a sweep shares; picklable, so it travels to workers.

    Attributes:
        physics: run plans in physics (else the symbolic verdict only).
        timeout_s: wall-clock limit of one job, seconds; None for none.
        data: the release folder (resolved), or None when no release scene is swept.
        guidance: ground-truth states given to planners (``none``, ``initial``, ``initial+goal``).
        images: images planners see (``original``, ``rendered``, ``both``, ``none``).
        goals: the goal source, ``annotated`` (our overlay) or ``release`` (see :mod:`~.goals`).
        user_scenes: the files of the sweep's user scenes (resolved), which workers load too.
        robot: the robot profile.
        planner_options: constructor options given to every planner that accepts them,
            as sorted ``(name, value)`` pairs; the model is the job's, not an option.
        video_dir: record an MP4 of each physics run into this folder; None for none.
        backend: ``local`` or ``ray``, recorded in each row.
        commit: the code's git commit, recorded with the versions.
        closed_loop: run each plan closed-loop (:mod:`cando_sim.closed_loop`): the planner
            replans from feedback within these settings; None for open-loop (needs physics).
    """

    physics: bool = True
    timeout_s: float | None = DEFAULT_TIMEOUT_S
    data: str | None = None
    guidance: str = "none"
    images: str = "original"
    goals: str = "annotated"
    user_scenes: tuple[str, ...] = ()
    robot: str = ROBOT_PROFILE
    planner_options: tuple[tuple[str, object], ...] = ()
    video_dir: str | None = None
    backend: str = "local"
    commit: str | None = None
    closed_loop: LoopSettings | None = None

    def settings(self) -> dict:
        """The settings that change results and are not part of a configuration: a store accepts one set only.

        An open-loop sweep's settings are what they were before closed loops existed, so its old stores resume.
        """
        out = {"physics": self.physics, "planner_options": {k: v for k, v in self.planner_options}}
        if self.closed_loop is not None:
            out["closed_loop"] = self.closed_loop.to_dict()
        return out

    @property
    def renders(self) -> bool:
        """Whether jobs render (videos, or the current views of closed-loop replans): OpenGL is chosen first."""
        return self.physics and (self.video_dir is not None or (self.closed_loop is not None and
                                                                self.closed_loop.images))  # fmt: skip

    def configuration(self, job: Job) -> Configuration:
        """The configuration of one of the sweep's jobs."""
        return Configuration(model=job.model, planner=job.planner, guidance=self.guidance, images=self.images,
                             goals=self.goals, robot=self.robot)  # fmt: skip


class JobTimeout(BaseException):
    """Raised in a job that runs past its time limit (a BaseException, so no ``except Exception`` swallows it)."""


# -- per-process caches ----------------------------------------------------------------------
@functools.cache
def _scene_pool(source: str, data: str | None, goals: str = "annotated",
                user: tuple[str, ...] = ()) -> dict[str, Scene]:  # fmt: skip
    from cando_sim.catalog import load_scenes
    from cando_sim.evaluation.goals import with_goals

    return {s.id: with_goals(s, goals, data=data) for s in load_scenes(source, data=data, user=user).scenes}


def _pool(source: str, config: SweepConfig) -> dict[str, Scene]:
    return _scene_pool(source, config.data, config.goals, config.user_scenes if source == "user" else ())


def _scene(scene_id: str, config: SweepConfig) -> Scene:
    from cando_sim.catalog import source_of

    pool = _pool(source_of(scene_id), config)
    if scene_id not in pool:
        raise KeyError(f"scene {scene_id!r} did not load in this worker")
    return pool[scene_id]


@functools.cache
def _planner(name: str, seed: int, options: tuple[tuple[str, object], ...], model: str = ""):
    from cando_sim.planners import build_planner

    return build_planner(name, dict(options), model=model, sweep_seed=seed)


@functools.cache
def software_versions(commit: str | None = None) -> str:
    """The versions a row records, as JSON text: Python, the key distributions, the git commit."""
    versions = {"python": platform.python_version()}
    for dist in _VERSIONED:
        try:
            versions[dist] = importlib.metadata.version(dist)
        except importlib.metadata.PackageNotFoundError:
            versions[dist] = None
    versions["commit"] = commit
    return json.dumps(versions, sort_keys=True)


@functools.cache
def init_worker(video: bool = False, physics: bool = True) -> None:
    """Prepares a worker process, once: for videos, chooses the OpenGL backend before MuJoCo
    is imported; imports the engine and the physics (so a job's time limit does not pay for
    imports); quiets the catalogue's fallback warnings (each world records its fallbacks)."""
    if video:
        from cando_sim.render import backend

        backend.configure()
    import cando_sim.symbolic.engine  # noqa: F401
    from cando_sim.physics.catalog import CatalogWarning

    if physics:
        import cando_sim.physics.runner  # noqa: F401
    warnings.simplefilter("ignore", CatalogWarning)


@contextmanager
def _deadline(seconds: float | None):
    """Raises :class:`JobTimeout` in this thread after ``seconds`` (SIGALRM; main thread only)."""
    if seconds is None or threading.current_thread() is not threading.main_thread():
        yield
        return

    def expire(signum, frame):
        raise JobTimeout

    old = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def video_name(job: Job, config: SweepConfig | None = None) -> str:
    """The file name of a job's video, file-safe: ``<scene>__<planner>[__<model>][__<setting>...]__s<seed>.mp4``.

    The guidance, images and goals appear where they are not the defaults.
    """
    parts = [job.scene, job.planner] + ([job.model] if job.model else [])
    if config is not None:
        parts += [v for v, default in ((config.guidance, "none"), (config.images, "original"),
                                       (config.goals, "annotated")) if v != default]  # fmt: skip
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", "__".join(parts) + f"__s{job.seed}") + ".mp4"


def _worker_id() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def _tail(text: str) -> str:
    return text if len(text) <= TRACEBACK_CHARS else "..." + text[-TRACEBACK_CHARS:]


def _identity(job: Job, config: SweepConfig) -> dict:
    """The row fields every row of a job has: its configuration and the versions that judged it."""
    c = config.configuration(job)
    v = run_versions(config.commit)
    return {"model": c.model, "guidance": c.guidance, "images": c.images, "goals": c.goals, "robot": c.robot,
            "physics": config.physics, "cando_version": v["cando_sim"], "git_commit": v["commit"],
            "physics_version": v["physics_version"], "domain_version": v["domain_version"],
            "versions": software_versions(config.commit), "backend": config.backend}  # fmt: skip


def error_row(job: Job, config: SweepConfig, error: str, *, status: str = "error", trace: str | None = None,
              category: str = "?", aspect: str = "?") -> RunRow:  # fmt: skip
    """A row for a job that produced nothing (its worker died, or the backend lost it)."""
    return RunRow(
        scene=job.scene, planner=job.planner, seed=job.seed, status=status, category=category, aspect=aspect,
        error=error, traceback=_tail(trace) if trace else None, finished_at=utc_now(), **_identity(job, config),
    )  # fmt: skip


def evaluate(job: Job, config: SweepConfig) -> RunRow:
    """Plans, validates and (with ``config.physics``) runs one job; always returns a row."""
    start = time.perf_counter()
    fields: dict = _identity(job, config) | {"worker": _worker_id()}
    stage = "loading the scene"
    try:
        # Once per process and outside the time limit: imports, the scenes, the planner.
        init_worker(config.renders, config.physics)
        scene = _scene(job.scene, config)
        fields.update(category=scene.category.value, aspect=scene.aspect)
        stage = "building the planner"
        planner = _planner(job.planner, job.seed, config.planner_options, job.model)
        with _deadline(config.timeout_s):
            stage = "planning"
            output, task = _plan(planner, scene, config, fields)
            if config.closed_loop is not None and config.physics and output.plan is not None:
                stage = "running the closed loop"
                _closed_loop(job, scene, planner, task, output, config, fields)
            else:
                stage = "validating"
                plan = _symbolic(scene, output.plan, fields)
                if config.physics:
                    stage = "running physics"
                    _physics(job, scene, plan, config, fields)
                if config.closed_loop is not None:  # no first plan: nothing to replan from
                    loop = config.closed_loop
                    fields["closed_loop"] = json.dumps({"settings": loop.to_dict(), "replans": 0, "stop": "no plan",
                                                        "error": None, "plan": None, "attempts": [],
                                                        "success_at": [False] * (loop.max_replans + 1)})  # fmt: skip
        status = "ok"
    except JobTimeout:
        status = "timeout"
        fields["error"] = f"timed out after {config.timeout_s:g} s while {stage}"
    except Exception as err:  # a job that raises is a row, not the end of the sweep
        status = "error"
        fields["error"] = f"{type(err).__name__} while {stage}: {err}"
        fields["traceback"] = _tail(traceback.format_exc())
    fields.setdefault("category", "?")
    fields.setdefault("aspect", "?")
    return RunRow(scene=job.scene, planner=job.planner, seed=job.seed, status=status,
                  wall_s=round(time.perf_counter() - start, 3), finished_at=utc_now(), **fields)  # fmt: skip


def _plan(planner, scene: Scene, config: SweepConfig, fields: dict):
    """Runs the planner on the task :func:`cando_sim.planners.task_for` builds, as ``cando plan
    --planner`` does; records its output in ``fields`` and returns it with the task."""
    from cando_sim.catalog import demonstration_sources
    from cando_sim.planners import task_for

    pool = [s for source in demonstration_sources(scene) for s in _pool(source, config).values()]
    task = task_for(scene, pool, guidance=config.guidance, images=config.images)
    from cando_sim.evaluation.diagnostics import model_cost, state_prediction

    t0 = time.perf_counter()
    output = planner.plan(task, scene)
    prediction = state_prediction(scene, output.predicted_initial, output.predicted_goal)
    fields.update(
        plan=output.plan_text if output.plan is not None else None,
        plan_length=len(output.plan) if output.plan is not None else None,
        raw_output=output.raw_output,
        planner_error=output.error,
        engine_used=output.engine_used,
        planner_meta=json.dumps(dict(output.meta), default=str, sort_keys=True),
        plan_wall_s=round(time.perf_counter() - t0, 3),
        state_prediction=json.dumps(prediction) if prediction is not None else None,
        **model_cost(output.meta),
    )
    if output.meta.get("model_error"):  # the model never answered: a run error, not an invalid plan
        raise ModelCallError(output.error)
    return output, task


def _symbolic(scene: Scene, plan, fields: dict):
    from cando_sim.evaluation.diagnostics import diagnose
    from cando_sim.symbolic.executor import NativeExecutor

    answered = fields.get("raw_output") is not None
    if plan is None:
        fields.update(symbolic_valid=False, symbolic_reason=f"no plan: {fields['planner_error']}")
        fields.update(diagnose(scene, None, None, answered=answered, reason=fields["planner_error"]))
        return None
    verdict = NativeExecutor(scene).run(plan)
    fields.update(symbolic_valid=verdict.valid, symbolic_failed_step=verdict.failed_step,
                  symbolic_reason=verdict.reason)  # fmt: skip
    fields.update(diagnose(scene, plan, verdict, answered=answered, reason=None))
    return plan


@contextlib.contextmanager
def _world(job: Job, scene: Scene, config: SweepConfig, fields: dict):
    """The job's world (its seed and robot) and, with ``--video``, the recorder filming it (closed on exit)."""
    from cando_sim.physics.world import build_world

    world = build_world(scene, seed=job.seed, robot=config.configuration(job).robot)
    recorder = None
    if config.video_dir is not None:
        from cando_sim.render.video import VideoRecorder

        path = Path(config.video_dir) / video_name(job, config)
        recorder = VideoRecorder(world, path)
        fields["video"] = str(path)
    try:
        yield world, recorder
    finally:
        if recorder is not None:
            recorder.close()


def _physics(job: Job, scene: Scene, plan, config: SweepConfig, fields: dict) -> None:
    from cando_sim.evaluation.diagnostics import physical_progress
    from cando_sim.physics.runner import run_plan

    if plan is None:
        fields.update(physical_success=False, physical_failure="no plan", physical_detail=fields["symbolic_reason"])
        fields["goal_progress_physical"] = physical_progress(scene, None, None)
        return
    t0 = time.perf_counter()
    with _world(job, scene, config, fields) as (world, recorder):
        result = run_plan(scene, plan, seed=job.seed, world=world, observer=recorder)
    p = result.physical
    step = p.steps[p.divergence_step] if p.divergence_step is not None else None
    fields["goal_progress_physical"] = physical_progress(scene, plan, getattr(p, "final_contents", None))
    fields.update(
        physical_success=p.success,
        physical_failure=p.failure,
        physical_detail=p.detail,
        divergence_step=p.divergence_step,
        divergence_action=step.action if step is not None else None,
        steps=json.dumps([dataclasses.asdict(s) for s in p.steps]),
        sim_time_s=round(p.sim_time_s, 3),
        physics_wall_s=round(time.perf_counter() - t0, 3),
    )


def _closed_loop(job: Job, scene: Scene, planner, task, output, config: SweepConfig, fields: dict) -> None:
    """Runs the first plan closed-loop (:func:`cando_sim.closed_loop.run_closed_loop`) and records the final
    verdicts, the executed trajectory, the calls and tokens of every plan, and the loop's record.

    Raises:
        ModelCallError: when a replan's model call failed for good; the row keeps what the loop reached.
    """
    from cando_sim.closed_loop import run_closed_loop
    from cando_sim.evaluation.diagnostics import diagnose, model_cost, physical_progress

    t0 = time.perf_counter()
    with _world(job, scene, config, fields) as (world, recorder):
        loop = run_closed_loop(scene, planner, task, output, seed=job.seed, settings=config.closed_loop, world=world,
                               observer=recorder)  # fmt: skip
    record = loop.to_dict()
    fields["closed_loop"] = json.dumps(record, default=str, sort_keys=True)
    costs = [model_cost(a.meta) for a in loop.attempts]
    for key in ("model_calls", "cached_calls", "tokens_in", "tokens_out"):
        values = [c[key] for c in costs if c[key] is not None]
        fields[key] = sum(values) if values else None
    fields["raw_output"] = "\n\n".join(f"[plan {a.attempt}]\n{a.raw_output}" for a in loop.attempts
                                        if a.raw_output is not None) or None  # fmt: skip
    result = loop.result
    plan = loop.plan
    sym, p = result.symbolic, result.physical
    divergence = next((s for s in loop.steps if not s.agrees), None)
    fields.update(
        plan=str(plan), plan_length=len(plan), symbolic_valid=sym.valid, symbolic_failed_step=sym.failed_step,
        symbolic_reason=sym.reason, physical_success=p.success, physical_failure=p.failure, physical_detail=p.detail,
        divergence_step=divergence.index if divergence is not None else None,
        divergence_action=divergence.action if divergence is not None else None,
        steps=json.dumps([dataclasses.asdict(s) for s in loop.steps]), sim_time_s=round(p.sim_time_s, 3),
        physics_wall_s=round(time.perf_counter() - t0, 3),
    )  # fmt: skip
    fields.update(diagnose(scene, plan, sym, answered=fields.get("raw_output") is not None, reason=None))
    fields["goal_progress_physical"] = physical_progress(scene, plan, p.final_contents)
    if loop.stop in ("model error", "planner error"):
        raise ModelCallError(f"{loop.error} (replan {loop.replans} of the closed loop)")
