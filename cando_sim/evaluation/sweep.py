"""Running a sweep's jobs on a backend and streaming the rows into the store.

Two backends run :func:`cando_sim.evaluation.jobs.evaluate`, and nothing else differs:

  * ``local``: a :class:`concurrent.futures.ProcessPoolExecutor` of ``workers`` processes
    (``spawn``), with as many jobs in flight as workers. A worker process that dies (a
    crash in native code) breaks the pool: the jobs it held run again in a new pool, each
    alone, and a job that breaks a pool again is recorded as an error;
  * ``ray``: one Ray task per job (``ray.remote``), on the cluster at ``address`` or on a
    local Ray instance started for the sweep (``workers`` CPUs); ``ray.wait`` hands back
    each row as its task finishes. A task Ray cannot finish is recorded as an error.

Either way the parent is the store's one writer: it commits each row as it arrives, so
a sweep that is killed loses at most the jobs in flight, and a restart skips every key
the store already has.
"""

from __future__ import annotations

import collections
import concurrent.futures as cf
import dataclasses
import functools
import json
import logging
import multiprocessing
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path

from tqdm import tqdm

from cando_sim.evaluation.jobs import Job, SweepConfig, error_row, evaluate, init_worker
from cando_sim.evaluation.store import KEY_FIELDS, ResultStore, RunRow
from cando_sim.scene import Scene

__all__ = ["BACKENDS", "SweepSummary", "make_jobs", "job_key", "run_sweep", "git_commit", "RAY_OBJECT_STORE_BYTES"]

BACKENDS = ("local", "ray")
#: A job that breaks the local pool this many times is recorded as an error, not retried.
MAX_POOL_BREAKS = 2
#: Object store of a local Ray instance, bytes: rows are small, and the default (30% of RAM) is not.
RAY_OBJECT_STORE_BYTES = 256 * 1024**2
#: PR_SET_PDEATHSIG, from <linux/prctl.h>: the signal a process gets when its parent dies.
_PR_SET_PDEATHSIG = 1


@dataclasses.dataclass(frozen=True)
class SweepSummary:
    """What a sweep did.

    Attributes:
        jobs: the (scene, planner, seed) keys asked for.
        skipped: keys the store already had (finished by an earlier run).
        ran: jobs run now (``ran + skipped == jobs`` unless interrupted).
        errors: rows recorded as ``error``; ``timeouts``: as ``timeout``.
        wall_s: wall time of this run, seconds.
        backend: the backend, ``workers``: its worker count.
    """

    jobs: int
    skipped: int
    ran: int
    errors: int
    timeouts: int
    wall_s: float
    backend: str
    workers: int

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


def make_jobs(scenes: Sequence[Scene], planners: Sequence[str | tuple[str, str]], seeds: Iterable[int]) -> list[Job]:
    """Every (scene, planner, seed), scene-major in the scenes' order.

    Args:
        scenes: the scenes.
        planners: planner names, or ``(planner, model)`` pairs for planners built with a model.
        seeds: the seeds.
    """
    seeds = list(seeds)
    pairs = [(p, "") if isinstance(p, str) else tuple(p) for p in planners]
    return [Job(s.id, p, k, m) for s in scenes for p, m in pairs for k in seeds]


def job_key(job: Job, config: SweepConfig) -> tuple:
    """A job's key in the store (:attr:`~cando_sim.evaluation.store.RunRow.key`)."""
    values = dataclasses.asdict(config.configuration(job)) | {"scene": job.scene, "seed": job.seed}
    return tuple(values[k] for k in KEY_FIELDS)


@functools.cache
def git_commit() -> str | None:
    """The checkout's commit (``+dirty`` with uncommitted changes), or None outside a git checkout."""
    root = Path(__file__).resolve().parents[2]
    if not (root / ".git").exists():
        return None
    try:
        head = subprocess.run(["git", "-C", str(root), "rev-parse", "--short=12", "HEAD"], capture_output=True,
                              text=True, timeout=10, check=True).stdout.strip()  # fmt: skip
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10, check=True).stdout.strip()  # fmt: skip
    except (OSError, subprocess.SubprocessError):
        return None
    return head + ("+dirty" if dirty else "")


def run_sweep(
    store: ResultStore,
    jobs: Sequence[Job],
    config: SweepConfig,
    *,
    workers: int = 1,
    address: str | None = None,
    progress: bool = True,
    retry_failed: bool = False,
    scenes: Sequence[Scene] = (),
) -> SweepSummary:
    """Runs the jobs the store does not have yet and commits each row as it arrives.

    Args:
        store: the results store (its settings already claimed).
        jobs: the sweep's keys.
        config: what every job shares; ``config.backend`` picks the backend.
        workers: worker processes (local), or CPUs of a local Ray instance.
        address: a Ray cluster's address (``ray`` only); None starts a local instance.
        progress: show a progress bar with an ETA on stderr.
        retry_failed: first delete the store's ``error`` and ``timeout`` rows, so they run again.
        scenes: the sweep's scenes, recorded in the store for the report.

    Raises:
        ValueError: for an unknown backend or fewer than one worker.
        KeyboardInterrupt: passed on after the rows so far are committed.
    """
    if config.backend not in BACKENDS:
        raise ValueError(f"unknown backend {config.backend!r}; expected one of {BACKENDS}")
    if workers < 1:
        raise ValueError(f"workers must be >= 1, got {workers}")
    start = time.perf_counter()
    store.add_scenes(scenes)
    store.add_planners(j.planner for j in jobs)
    store.add_configurations(config.configuration(j) for j in jobs)
    if config.data is not None:
        store.set_meta("data", config.data)
    if config.user_scenes:  # where the report finds the user scenes to render
        earlier = json.loads(store.meta("user_scenes") or "[]")
        store.set_meta("user_scenes", json.dumps(list(dict.fromkeys([*earlier, *config.user_scenes]))))
    if retry_failed:
        store.delete_failed(job_key(j, config) for j in jobs)
    done = store.done_keys()
    todo = [j for j in jobs if job_key(j, config) not in done]
    labels = {s.id: (s.category.value, s.aspect) for s in scenes}
    counts = collections.Counter()
    bar = tqdm(total=len(jobs), initial=len(jobs) - len(todo), unit="run", desc="cando eval", disable=not progress,
               dynamic_ncols=True, mininterval=1.0, file=sys.stderr)  # fmt: skip
    rows = _local(todo, config, workers) if config.backend == "local" else _ray(todo, config, workers, address)
    try:
        for row in rows:
            if row.category == "?" and row.scene in labels:  # a job that died before it read its scene
                row = dataclasses.replace(row, category=labels[row.scene][0], aspect=labels[row.scene][1])
            store.add(row)
            counts[row.status] += 1
            if row.status != "ok":
                who = f"{row.planner} {row.model}".strip()
                bar.write(f"{row.status}: {row.scene} {who} seed {row.seed}: {row.error}", file=sys.stderr)
                bar.set_postfix(errors=counts["error"] + counts["timeout"], refresh=False)
            bar.update()
    finally:
        rows.close()
        bar.close()
    return SweepSummary(
        jobs=len(jobs), skipped=len(jobs) - len(todo), ran=sum(counts.values()), errors=counts["error"],
        timeouts=counts["timeout"], wall_s=round(time.perf_counter() - start, 3), backend=config.backend,
        workers=workers,
    )  # fmt: skip


# -- local: a process pool ----------------------------------------------------------------
def _init_local_worker(parent: int, video: bool, physics: bool) -> None:
    """Ends the worker with its parent (a killed sweep leaves no orphans) and prepares it."""
    if sys.platform.startswith("linux"):
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
        if os.getppid() != parent:  # the parent died before prctl took effect
            os._exit(1)
    init_worker(video, physics)


def _local(todo: Sequence[Job], config: SweepConfig, workers: int, *, job_fn=evaluate) -> Iterator[RunRow]:
    """Rows of ``job_fn(job, config)`` for each job, from a pool of ``workers`` processes, as they finish."""
    queue = collections.deque(todo)
    breaks: collections.Counter[Job] = collections.Counter()
    context = multiprocessing.get_context("spawn")
    video = config.renders
    while queue:
        pool = cf.ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=_init_local_worker,
                                      initargs=(os.getpid(), video, config.physics))  # fmt: skip
        running: dict[cf.Future, Job] = {}
        broken: list[Job] = []
        try:
            while (queue or running) and not broken:
                while _may_submit(queue, running, breaks, workers):
                    job = queue.popleft()
                    running[pool.submit(job_fn, job, config)] = job
                finished, _ = cf.wait(running, return_when=cf.FIRST_COMPLETED)
                for future in finished:
                    job = running.pop(future)
                    try:
                        yield future.result()
                    except cf.process.BrokenProcessPool:
                        broken.append(job)
                    except Exception as err:  # e.g. a row that could not be pickled
                        why = f"the worker could not return the row: {type(err).__name__}: {err}"
                        yield error_row(job, config, why)
            broken += running.values()  # a broken pool fails every job it holds
        finally:
            pool.shutdown(wait=False, cancel_futures=True)
        for job in reversed(broken):  # each is a suspect now: it runs again, alone
            breaks[job] += 1
            if breaks[job] >= MAX_POOL_BREAKS:
                yield error_row(job, config, f"the worker process died {breaks[job]} times running this job")
            else:
                queue.appendleft(job)


def _may_submit(queue, running: dict, breaks: collections.Counter, workers: int) -> bool:
    """Whether the next job may start: a free worker, and no suspect (a job that was in a
    broken pool) running beside another job, so a second break names the job that broke it."""
    if not queue or len(running) >= workers:
        return False
    if any(job in breaks for job in running.values()):
        return False
    return queue[0] not in breaks or not running


# -- ray: one task per job ----------------------------------------------------------------
def _ray(todo: Sequence[Job], config: SweepConfig, workers: int, address: str | None) -> Iterator[RunRow]:
    import ray

    own = not ray.is_initialized()
    if own:
        if address is not None:
            ray.init(address=address, logging_level=logging.WARNING)
        else:
            ray.init(num_cpus=workers, include_dashboard=False, object_store_memory=RAY_OBJECT_STORE_BYTES,
                     logging_level=logging.WARNING)  # fmt: skip
    pending: dict = {}
    try:
        task = ray.remote(num_cpus=1, max_retries=1)(evaluate)
        pending = {task.remote(job, config): job for job in todo}
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            for ref in ready:
                job = pending.pop(ref)
                try:
                    yield ray.get(ref)
                except Exception as err:  # RayTaskError, WorkerCrashedError, ...: Ray could not finish it
                    yield error_row(job, config, f"Ray could not finish the task: {type(err).__name__}: {err}")
    finally:
        for ref in pending:
            ray.cancel(ref, force=True)
        if own:
            ray.shutdown()
