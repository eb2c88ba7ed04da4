"""Physics benchmarks: stepping speed with and without the primitives, and a whole-release physical sweep.

Prints, for the same model in the same run:
  * steps/s while one scene's A* plan runs as primitives, against bare ``mujoco.mj_step``
    over the same trajectory (a replay of the run's recorded controls from the same initial
    state: the same contacts, ``mj_step`` alone), and their ratio (target: at least 85%).
    The primitive figure is taken between the first and the last observer call of
    ``run_plan`` (physics steps in between / wall time in between), so it counts the
    primitives' control, checks and state reading but not compiling the world, the
    symbolic run or the first settling chunk; the whole ``run_plan`` call on a prebuilt
    world (compilation, symbolic run and final judging included) is printed beside it. The
    observer costs one Python call per 10 steps. The same ratio in this process's CPU time
    (``time.process_time``, from the first observer call to the end of ``run_plan``: the
    final judging counts against the primitives) is printed under it: wall time counts
    whatever else shares the cores, CPU time does not;
  * for context, bare ``mj_step`` on the same model with the robot idle at its home pose
    after the objects settle: it has far fewer contacts than a model being manipulated, so
    it steps faster than any run of a plan can, primitives or not;
  * simulated seconds per wall second, for both;
  * the same comparison for a scene whose liquid is particles (``--liquid-scene``, default
    ``builtin/frying_oil_disposal``: a pan's oil poured into a tin), and the simulated seconds
    per wall second of its primitives beside the liquid-free scene's;
  * the wall time of the longest engine plan over the release scenes (the most actions),
    the world build included;
  * the wall time of a physical sweep of every release scene's engine plan with worker
    processes (default 2; target: under 10 minutes for the 400 scenes), with the results:
    per-category success counts and failures by reason, one table per seed;
  * the peak resident memory of each worker (``ru_maxrss``; target: under 1.5 GB).

Engine plans come from the A* plan cache (``cando plan`` fills it); a scene whose plan is
not cached is planned first, which adds to the sweep's time. A scene that raises is
recorded with its error. Benchmarks print; they never assert.

``--scenes builtin|cando|all`` and ``--plans engine|reference|both`` choose what the sweep
runs (default: the release's engine plans; reference plans exist for the built-in scenes
and 58 release samples). ``--baseline REF`` first runs the benchmark of a git revision (its
own ``benchmarks/physics.py``, from a temporary worktree, with the same common options) and
then this one, and prints the two side by side: before and after a change, in one run.

Usage: python benchmarks/physics.py [--quick] [--data DIR] [--scene ID] [--liquid-scene ID] [--steps N]
       [--workers 2] [--seeds 0,1,2] [--scenes cando] [--plans engine] [--json PATH]
       [--skip-sweep] [--baseline REF]
"""

from __future__ import annotations

import argparse
import collections
import json
import multiprocessing
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
import traceback
import warnings

import mujoco
import numpy as np
from tqdm import tqdm

from cando_sim.catalog import load_scenes
from cando_sim.physics import liquids
from cando_sim.physics.catalog import CatalogWarning
from cando_sim.physics.profiles import DEFAULT_ROBOT, ROBOT_LIMIT_FAILURES
from cando_sim.physics.runner import START_SETTLE_S, run_plan
from cando_sim.physics.world import build_world
from cando_sim.symbolic.engine import solve

#: Targets printed beside the measured values.
TARGET_RATIO = 0.85
TARGET_SWEEP_S = 480.0
TARGET_RSS_MB = 1536.0
#: Release scenes in a full sweep; --quick takes every 20th of them.
QUICK_STRIDE = 20
#: Scenes each worker takes at a time (small: run times vary from 0.1 s to many seconds).
CHUNK = 1


# -- stepping speed -----------------------------------------------------------------------
def bare_steps_per_s(scene, steps: int) -> float:
    """``mj_step`` calls per wall second on the scene's model, the robot holding its home pose."""
    world = build_world(scene)
    physics = world.physics()
    model, data = physics.model.ptr, physics.data.ptr
    mujoco.mj_step(model, data, round(START_SETTLE_S / model.opt.timestep))  # let the objects settle first
    start = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(model, data)
    return steps / (time.perf_counter() - start)


class _Recorder:
    """An observer that notes each call's wall and simulated time and the controls of the steps before it."""

    def __init__(self):
        self.calls: list[tuple[float, float, np.ndarray]] = []  # (wall s, simulated s, ctrl)
        self.first_cpu: float | None = None  # this process's CPU seconds at the first call

    def __call__(self, physics, sim_time_s: float) -> None:
        if self.first_cpu is None:  # once: reading the CPU clock is a system call, slow in a sandbox
            self.first_cpu = time.process_time()
        # The controls in data now are the ones the steps since the last call ran with.
        self.calls.append((time.perf_counter(), sim_time_s, physics.data.ctrl.copy()))


def primitive_speed(scene, plan) -> dict:
    """Steps/s while ``plan`` runs as primitives, and of a bare replay of the same controls.

    The replay starts from the same initial state and applies each recorded control for
    the recorded number of steps with ``mj_step`` alone, and where the world has liquids their
    flow after each chunk (:func:`cando_sim.physics.liquids.flow`, as the servo runs it: the
    liquid's own physics, not the primitives'): the same trajectory and contacts without the
    primitives' Python. Both are timed from the first to the last observer
    call (see the module docstring).
    """
    world = build_world(scene)
    physics = world.physics()
    model, data = physics.model.ptr, physics.data.ptr
    dt = model.opt.timestep
    rec = _Recorder()
    start = time.perf_counter()
    result = run_plan(scene, plan, world=world, observer=rec)
    whole_wall = time.perf_counter() - start
    # CPU time from the first observer call to the end of the run: the final judging after
    # the last call counts against the primitives.
    cpu = time.process_time() - rec.first_cpu
    chunks, prev = [], 0.0
    for _, t, ctrl in rec.calls:
        chunks.append((round((t - prev) / dt), ctrl))
        prev = t
    poured = bool(world.liquid_particles)

    def chunk(n: int) -> None:
        if not poured:
            mujoco.mj_step(model, data, n)
            return
        # The liquids' own physics after every chunk, as the servo runs it: stepped as the servo
        # steps (dm_control's legacy step: the kinematics are the chunk's end when the flow reads
        # them; after a bare mj_step they are one step stale, and the replay drifted off the run).
        mujoco.mj_step2(model, data)
        if n > 1:
            mujoco.mj_step(model, data, n - 1)
        mujoco.mj_step1(model, data)
        liquids.flow(world, physics, n * dt)

    data.ctrl[:] = chunks[0][1]
    chunk(chunks[0][0])  # to the first call's state, untimed
    replay_start, replay_cpu = time.perf_counter(), time.process_time()
    for n, ctrl in chunks[1:]:
        data.ctrl[:] = ctrl
        chunk(n)
    replay_wall = time.perf_counter() - replay_start
    replay_cpu = time.process_time() - replay_cpu
    same = tuple(float(q) for q in data.qpos) == result.physical.final_qpos  # is it the run's trajectory?
    (w0, t0, _), (w1, t1, _) = rec.calls[0], rec.calls[-1]
    return {
        "result": result,
        "world": world,
        "dt": dt,
        "steps": round((t1 - t0) / dt),
        "wall_s": w1 - w0,
        "replay_wall_s": replay_wall,
        "cpu_s": cpu,
        "replay_cpu_s": replay_cpu,
        "replay_same": same,
        "whole_steps": round(result.physical.sim_time_s / dt),
        "whole_wall_s": whole_wall,
    }


# -- the sweep ----------------------------------------------------------------------------
_SCENES: dict = {}


def _init_worker(data, source: str = "cando") -> None:
    warnings.simplefilter("ignore", CatalogWarning)
    _SCENES.update({s.id: s for s in load_scenes(source, data=data).scenes})


def _maxrss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB on Linux


def _run_one(job: tuple[str, int | None, str, str | None]) -> dict:
    """One scene's engine or reference plan in physics, as a row; never raises."""
    scene_id, seed, plans, robot = job
    scene = _SCENES[scene_id]
    row = {"scene": scene_id, "seed": seed, "plans": plans, "robot": robot or DEFAULT_ROBOT,
           "category": scene.category.value, "aspect": scene.aspect,
           "tagged": "physics-divergence" in scene.tags, "plan": None, "failed_step": None,
           "symbolic_valid": None, "success": False, "failure": None, "detail": "", "divergence_step": None,
           "sim_time_s": None, "wall_time_s": None, "skipped": None, "error": None}  # fmt: skip
    start = time.perf_counter()
    try:
        if plans == "reference":
            plan, why = scene.reference_plan, "no reference plan"
        else:
            engine = solve(scene)
            plan, why = (engine.plan if engine.solved else None), f"no engine plan: {engine.reason}"
        if plan is None:
            row["skipped"] = why
        else:
            row["plan"] = str(plan)
            result = run_plan(scene, plan, seed=seed, robot=robot)
            p = result.physical
            row.update(symbolic_valid=result.symbolic.valid, success=p.success, failure=p.failure, detail=p.detail,
                       divergence_step=p.divergence_step, sim_time_s=round(p.sim_time_s, 3),
                       failed_step=getattr(p, "failed_step", None))  # fmt: skip
    except Exception as err:  # a scene that raises is a result, not the end of the sweep
        row.update(failure="error", error=f"{type(err).__name__}: {err}", detail=traceback.format_exc(limit=-3))
    row["wall_time_s"] = round(time.perf_counter() - start, 3)
    row["worker"] = os.getpid()
    row["maxrss_mb"] = round(_maxrss_mb(), 1)
    return row


def sweep(pool, scene_ids: list[str], seed: int | None, plans: str = "engine",
          robot: str | None = None) -> tuple[list[dict], float]:  # fmt: skip
    """Every scene's engine (or reference) plan in physics on the pool; rows in scene order and the wall time."""
    order = {sid: k for k, sid in enumerate(scene_ids)}
    rows = []
    start = time.perf_counter()
    jobs = [(sid, seed, plans, robot) for sid in scene_ids]
    with tqdm(total=len(jobs), desc=f"physics sweep, {plans} plans, seed {seed}", unit="scene") as bar:
        for row in pool.imap_unordered(_run_one, jobs, chunksize=CHUNK):
            rows.append(row)
            bar.update()
    wall = time.perf_counter() - start
    return sorted(rows, key=lambda r: order[r["scene"]]), wall


def _table(rows: list[tuple], header: tuple[str, ...]) -> str:
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows, strict=True)]
    return "\n".join("  ".join(str(x).rjust(w) if k else str(x).ljust(w) for k, (x, w) in
                               enumerate(zip(r, widths, strict=True))) for r in [header, *rows])  # fmt: skip


def summarise(rows: list[dict]) -> str:
    """The per-category table and the failures by reason of one sweep."""
    by_cat: dict[str, list[dict]] = collections.defaultdict(list)
    for r in rows:
        by_cat[r["category"]].append(r)
    table = []
    for cat, rs in [*sorted(by_cat.items()), ("all", rows)]:
        ran = [r for r in rs if r["skipped"] is None and r["error"] is None]
        sym = sum(bool(r["symbolic_valid"]) for r in ran)
        ok = sum(r["success"] for r in ran)
        pct = f"{100 * ok / len(ran):.1f}" if ran else "-"
        limited = sum(r["failure"] in ROBOT_LIMIT_FAILURES for r in ran)
        aside = f"{100 * ok / (len(ran) - limited):.1f}" if len(ran) > limited else "-"
        table.append((cat, len(rs), len(ran), sym, ok, pct, limited, aside))
    lines = [_table(table, ("category", "scenes", "ran", "symbolic valid", "physical success", "success %",
                            "robot limits", "success % (robot limits aside)"))]  # fmt: skip
    reasons = collections.Counter(r["failure"] for r in rows if r["skipped"] is None and not r["success"])
    lines.append("failures by reason: " + (", ".join(f"{k} {v}" for k, v in reasons.most_common()) or "none"))
    tagged = [r for r in rows if r.get("tagged") and r["skipped"] is None and r["error"] is None]
    if tagged:
        failed = sum(not r["success"] for r in tagged)
        untagged = [r for r in rows if not r.get("tagged") and r["skipped"] is None and r["error"] is None]
        ok = sum(r["success"] for r in untagged)
        lines.append(f"tagged divergence scenes: {len(tagged)}, {failed} failed physically; untagged: {ok}/"
                     f"{len(untagged)} physical successes")  # fmt: skip
    skipped = [r["scene"] for r in rows if r["skipped"] is not None]
    if skipped and len(skipped) <= 12:
        lines.append(f"skipped ({len(skipped)}): {', '.join(skipped)}")
    elif skipped:
        lines.append(f"skipped ({len(skipped)}): no plan of that kind")
    for r in rows:
        if r["error"] is not None:
            lines.append(f"error in {r['scene']}: {r['error']}")
    return "\n".join(lines)


def _seeds(text: str) -> list[int | None]:
    return [None if t.strip().lower() == "none" else int(t) for t in text.split(",") if t.strip()]


def stepping(scene, steps: int) -> dict:
    """Prints the stepping-speed comparison of one scene's plan (A*, else its reference plan); returns its figures."""
    engine = solve(scene)
    plan = engine.plan if engine.solved else scene.reference_plan
    if plan is None:
        raise SystemExit(f"{scene.id}: neither an engine plan ({engine.reason}) nor a reference plan")
    bare = bare_steps_per_s(scene, steps)
    prim = primitive_speed(scene, plan)
    dt = prim["dt"]
    p_rate = prim["steps"] / prim["wall_s"]
    w_rate = prim["whole_steps"] / prim["whole_wall_s"]
    r_rate = prim["steps"] / prim["replay_wall_s"]
    res = prim["result"]
    print(f"\nstepping speed, {scene.id} (timestep {dt * 1000:g} ms), plan of {len(plan)} actions: "
          f"physical {'success' if res.physical.success else 'failure ' + str(res.physical.failure)}")  # fmt: skip
    # The ratio that measures the primitives' cost compares like with like: bare mj_step over
    # the same trajectory (the replay), with its contacts. The idle model has far fewer contacts.
    print(
        f"  bare mj_step, same trajectory  {r_rate:9.0f} steps/s  {r_rate * dt:6.1f} sim s / wall s  "
        f"({prim['steps']} steps; replay ends at the run's final poses: {'yes' if prim['replay_same'] else 'no'})"
    )
    print(f"  primitives (observer to obs.)  {p_rate:9.0f} steps/s  {p_rate * dt:6.1f} sim s / wall s  "
          f"({prim['steps']} steps)  ratio {p_rate / r_rate:6.1%}  (target >= {TARGET_RATIO:.0%})")  # fmt: skip
    cpu_ratio = prim["replay_cpu_s"] / prim["cpu_s"]
    print(f"  the same two in CPU time       {prim['steps'] / prim['replay_cpu_s']:9.0f} and "
          f"{prim['steps'] / prim['cpu_s']:.0f} steps per CPU s  ratio {cpu_ratio:6.1%}  (this process only: "
          f"steady where other processes share the cores)")  # fmt: skip
    print(f"  bare mj_step, robot idle       {bare:9.0f} steps/s  {bare * dt:6.1f} sim s / wall s  ({steps} steps)"
          f"  primitives / idle {p_rate / bare:6.1%} (fewer contacts: context, not the target)")  # fmt: skip
    print(f"  whole run_plan call            {w_rate:9.0f} steps/s  {w_rate * dt:6.1f} sim s / wall s  "
          f"({prim['whole_steps']} steps)  ratio {w_rate / r_rate:6.1%}")  # fmt: skip

    liquids = getattr(prim["world"], "liquid_particles", {})  # none before liquids were particles
    particles = sum(x.count for x in liquids.values())
    return {"p_rate": p_rate, "r_rate": r_rate, "bare": bare, "cpu_ratio": cpu_ratio, "dt": dt, "particles": particles}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", help="Can-Do release folder (default: $CANDO_DATA)")
    ap.add_argument("--quick", action="store_true", help=f"sweep every {QUICK_STRIDE}th release scene (20 of 400)")
    ap.add_argument("--scene", default="builtin/sort_blocks_by_color", help="scene for the stepping-speed comparison")
    ap.add_argument("--liquid-scene", default="builtin/frying_oil_disposal",
                    help="a scene with liquid particles stepped beside --scene ('none': skip)")  # fmt: skip
    ap.add_argument("--steps", type=int, help="bare mj_step calls (default 20000; 5000 with --quick)")
    ap.add_argument("--workers", type=int, default=2, help="worker processes of the sweep")
    ap.add_argument("--seeds", default="0", help="start-pose seeds of the sweep, comma-separated ('none': no noise)")
    ap.add_argument("--json", metavar="PATH", help="write every per-scene result here")
    ap.add_argument("--skip-sweep", action="store_true", help="stepping speed only: no longest plan, no sweep")
    ap.add_argument("--scenes", choices=("cando", "builtin", "all"), default="cando", help="what the sweep runs")
    ap.add_argument("--plans", choices=("engine", "reference", "both"), default="engine",
                    help="the plans the sweep runs: A* engine plans, human reference plans, or both")  # fmt: skip
    ap.add_argument("--baseline", metavar="REF", help="first run this benchmark at git revision REF, then compare")
    ap.add_argument("--sweep-only", action="store_true", help="the sweep alone: no stepping speed, no longest plan")
    ap.add_argument("--robot", help="robot profile of the sweep: stretch3 (the default), ideal, or a profile file")
    args = ap.parse_args()
    if args.baseline:
        baseline = run_baseline(args)
    warnings.simplefilter("ignore", CatalogWarning)
    seeds = _seeds(args.seeds)
    steps = args.steps or (5000 if args.quick else 20000)

    sset = load_scenes("all", data=args.data)
    scene = sset.get(args.scene)
    print(f"mujoco {mujoco.__version__}  cpus={len(os.sched_getaffinity(0))}")

    if args.sweep_only:
        run_sweep(args, sset, seeds)
        return
    # Stepping speed, one model; then a scene with liquid particles beside it, in the same run.
    speed = stepping(scene, steps)
    p_rate, r_rate, bare, cpu_ratio = speed["p_rate"], speed["r_rate"], speed["bare"], speed["cpu_ratio"]
    if args.liquid_scene and args.liquid_scene not in ("none", scene.id):
        wet = stepping(sset.get(args.liquid_scene), steps)
        print(f"\nsimulated s per wall s, primitives: {scene.id} {speed['p_rate'] * speed['dt']:.1f}, "
              f"{args.liquid_scene} ({wet['particles']} liquid spheres) {wet['p_rate'] * wet['dt']:.1f}")  # fmt: skip

    release = [s for s in sset.scenes if s.source == "cando"]
    current = {"ratio": p_rate / r_rate, "primitive_steps_per_s": p_rate, "replay_steps_per_s": r_rate,
               "cpu_ratio": cpu_ratio}  # fmt: skip
    if args.skip_sweep:
        if args.baseline:
            compare(baseline, current)
        return
    if not release:
        print("\nno release scenes (set CANDO_DATA or --data): skipping the longest plan and the sweep")
        return

    # The longest engine plan.
    plans = {s.id: solve(s) for s in tqdm(release, desc="engine plans (cached)", unit="scene")}
    longest = max((s for s in release if plans[s.id].solved), key=lambda s: len(plans[s.id].plan))
    start = time.perf_counter()
    r = run_plan(longest, plans[longest.id].plan, seed=seeds[0])
    longest_wall = time.perf_counter() - start
    args.speed = {
        "scene": scene.id,
        "bare_steps_per_s": round(bare, 1),
        "primitive_steps_per_s": round(p_rate, 1),
        "replay_steps_per_s": round(r_rate, 1),
        "ratio": round(p_rate / r_rate, 4),
        "cpu_ratio": round(cpu_ratio, 4),
        "ratio_to_idle": round(p_rate / bare, 4),
        "longest_plan": {
            "scene": longest.id,
            "actions": len(plans[longest.id].plan),
            "wall_time_s": round(longest_wall, 3),
        },
    }
    print(f"\nlongest engine plan: {longest.id}, {len(plans[longest.id].plan)} actions: {longest_wall:.2f} s wall "
          f"(world build included), {r.physical.sim_time_s:.1f} s simulated, physical "
          f"{'success' if r.physical.success else 'failure ' + str(r.physical.failure)}")  # fmt: skip

    walls, all_rows = run_sweep(args, sset, seeds)
    if args.baseline:
        current["sweep_wall_s"] = {k: round(v, 1) for k, v in walls.items()}
        current["results"] = all_rows
        compare(baseline, current)


def run_sweep(args, sset, seeds) -> tuple[dict, list[dict]]:
    """The physical sweep of the chosen scenes and plans, per seed; prints its tables, writes --json."""
    pool_scenes = [s for s in sset.scenes if args.scenes == "all" or s.source == args.scenes]
    chosen = pool_scenes[::QUICK_STRIDE] if args.quick else pool_scenes
    ids = [s.id for s in chosen]
    kinds = ("engine", "reference") if args.plans == "both" else (args.plans,)
    all_rows, walls, rss = [], {}, {}
    ctx = multiprocessing.get_context("spawn")  # fresh workers: their ru_maxrss is their own
    with ctx.Pool(args.workers, initializer=_init_worker, initargs=(args.data, args.scenes)) as pool:
        for kind in kinds:
            for seed in seeds:
                rows, wall = sweep(pool, ids, seed, kind, args.robot)
                walls[f"{kind} {seed}"] = wall
                all_rows += rows
                for row in rows:
                    rss[row["worker"]] = max(rss.get(row["worker"], 0.0), row["maxrss_mb"])
                n = len(pool_scenes)
                per_all = f", {wall * n / len(ids):.0f} s for {n} at this rate" if args.quick else ""
                print(f"\nsweep, {kind} plans, seed {seed}, robot {args.robot or DEFAULT_ROBOT}: {len(ids)} scenes, "
                      f"{args.workers} workers: {wall:.1f} s "
                      f"wall{per_all} (target < {TARGET_SWEEP_S:.0f} s for the 400 release scenes)")  # fmt: skip
                print(summarise(rows))
    print("\npeak memory per worker: " + ", ".join(f"{mb:.0f} MB" for mb in sorted(rss.values()))
          + f"  (target < {TARGET_RSS_MB:.0f} MB)")  # fmt: skip

    if args.json:
        out = {
            **getattr(args, "speed", {}),
            "sweep_wall_s": {str(k): round(v, 1) for k, v in walls.items()},
            "workers": args.workers,
            "robot": args.robot or DEFAULT_ROBOT,
            "peak_rss_mb": sorted(rss.values()),
            "results": all_rows,
        }
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(out, f, indent=1, ensure_ascii=False)
        print(f"wrote {len(all_rows)} results to {args.json}")
    return walls, all_rows


# -- before and after ---------------------------------------------------------------------
def run_baseline(args) -> dict:
    """Runs ``benchmarks/physics.py`` of git revision ``args.baseline`` in a temporary worktree.

    Only the options every revision knows are passed on (the sweep is the release's engine
    plans). Returns its ``--json`` figures.
    """
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    with tempfile.TemporaryDirectory(prefix="cando-baseline-") as tmp:
        tree = os.path.join(tmp, "tree")
        subprocess.run(["git", "-C", repo, "worktree", "add", "--detach", tree, args.baseline], check=True,
                       capture_output=True)  # fmt: skip
        try:
            out = os.path.join(tmp, "baseline.json")
            cmd = [sys.executable, os.path.join(tree, "benchmarks", "physics.py"), "--scene", args.scene,
                   "--workers", str(args.workers), "--seeds", args.seeds.split(",")[0], "--json", out]  # fmt: skip
            cmd += ["--quick"] * args.quick + ["--skip-sweep"] * args.skip_sweep
            cmd += ["--data", args.data] if args.data else []
            cmd += ["--steps", str(args.steps)] if args.steps else []
            env = {**os.environ, "PYTHONPATH": tree, "CANDO_CACHE": os.environ.get("CANDO_CACHE", "1")}
            print(f"== baseline: {args.baseline} ({' '.join(cmd[1:])})", flush=True)
            proc = subprocess.run(cmd, check=True, env=env, cwd=tree, stdout=subprocess.PIPE, text=True)
            print(proc.stdout, end="", flush=True)
            data = _speed_from_text(proc.stdout)  # a revision may write no JSON without its sweep
            if os.path.exists(out):
                with open(out, encoding="utf-8") as f:
                    data |= json.load(f)
                if args.json:  # kept beside this tree's, for a per-scene comparison
                    shutil.copyfile(out, args.json.removesuffix(".json") + ".baseline.json")
        finally:
            subprocess.run(["git", "-C", repo, "worktree", "remove", "--force", tree], capture_output=True)
    print(f"== this tree ({args.baseline} is the baseline)", flush=True)
    return data


def _speed_from_text(text: str) -> dict:
    """The stepping figures of a benchmark's printed output."""
    out = {}
    for line in text.splitlines():
        words = line.split()
        if line.strip().startswith("bare mj_step, same trajectory"):
            out["replay_steps_per_s"] = float(words[4])
        elif line.strip().startswith("primitives (observer to obs.)"):
            out["primitive_steps_per_s"] = float(words[4])
            out["ratio"] = float(words[words.index("ratio") + 1].rstrip("%")) / 100
        elif line.strip().startswith("the same two in CPU time"):
            out["cpu_ratio"] = float(words[words.index("ratio") + 1].rstrip("%")) / 100
    return out


def _pct(x: float | None) -> str:
    return "-" if x is None else f"{x:.1%}"


def compare(before: dict, after: dict) -> None:
    """Prints the baseline's figures beside this tree's."""

    def sweep_of(d: dict) -> tuple[str, str]:
        walls = d.get("sweep_wall_s") or {}
        rows = [r for r in d.get("results", []) if r.get("plans", "engine") == "engine"]
        first = next(iter(walls.values()), None)
        ran = [r for r in rows if r.get("skipped") is None and r.get("error") is None]
        seed = rows[0]["seed"] if rows else None
        ran = [r for r in ran if r["seed"] == seed]
        ok = sum(r["success"] for r in ran)
        return ("-" if first is None else f"{first:.1f} s"), (f"{ok}/{len(ran)}" if ran else "-")

    b_wall, b_ok = sweep_of(before)
    a_wall, a_ok = sweep_of(after)
    rows = [
        ("primitives / bare mj_step, same trajectory", f"{before['ratio']:.1%}", f"{after['ratio']:.1%}",
         f">= {TARGET_RATIO:.0%}"),
        ("the same ratio in CPU time", _pct(before.get("cpu_ratio")), _pct(after.get("cpu_ratio")), ""),
        ("primitive steps/s", f"{before['primitive_steps_per_s']:.0f}", f"{after['primitive_steps_per_s']:.0f}", ""),
        ("bare replay steps/s", f"{before['replay_steps_per_s']:.0f}", f"{after['replay_steps_per_s']:.0f}", ""),
        ("sweep wall, engine plans, first seed", b_wall, a_wall, f"< {TARGET_SWEEP_S:.0f} s"),
        ("physical successes, engine plans, first seed", b_ok, a_ok, ""),
    ]  # fmt: skip
    print("\nbefore and after")
    print(_table(rows, ("figure", "baseline", "this tree", "target")))


if __name__ == "__main__":
    main()
