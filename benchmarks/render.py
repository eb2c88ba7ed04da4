"""Rendering benchmarks: our render path against a bare ``mujoco.Renderer``, and whole-release wall time.

Prints, for the same model, camera, size and run:
  * frames/s of :meth:`SceneRenderer.rgb` (our path) and of a bare ``mujoco.Renderer``
    (``update_scene`` + ``render``) on the same compiled model and camera, and their ratio
    (target: at least 90%), in the default (shadows, 4x multisampling) and fast modes;
  * wall time to render the overview of every scene (the 400 release scenes and the
    built-in ones) with a pool of worker processes, in both modes, from an empty folder.

Usage: python benchmarks/render.py [--data DIR] [--scene ID] [--sizes 320x240,640x480]
       [--frames N] [--batch-size 640x480] [--workers 2] [--skip-batch]
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
import warnings

from cando_sim.render import backend

backend.configure()  # before anything imports MuJoCo (see cando_sim.render.backend)

import mujoco  # noqa: E402

from cando_sim.catalog import load_scenes  # noqa: E402
from cando_sim.physics.catalog import CatalogWarning  # noqa: E402
from cando_sim.physics.world import build_world  # noqa: E402
from cando_sim.render.render import RenderSettings, SceneRenderer  # noqa: E402
from cando_sim.render.settings import parse_size  # noqa: E402
from cando_sim.render.sheet import render_overviews  # noqa: E402

#: Frames are timed in alternating blocks of this many, so drift hits both paths alike.
BLOCK = 10


def fps_pair(scene, size: tuple[int, int], *, fast: bool, frames: int) -> tuple[float, float]:
    """Frames/s of our path and of a bare renderer, same model, camera and size."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CatalogWarning)
        world = build_world(scene)
    with SceneRenderer(world, RenderSettings(size=size, fast=fast)) as sr:
        bare = mujoco.Renderer(sr.model, height=size[1], width=size[0])
        cam = sr._camera_ids["overview"]
        opt = sr._options["overview"]

        def ours():
            sr.rgb("overview")

        def plain():
            bare.update_scene(sr.data, camera=cam, scene_option=opt)
            bare.render()

        for f in (ours, plain):  # warm up both contexts
            f()
        spent = {ours: 0.0, plain: 0.0}
        for _ in range(max(1, frames // BLOCK)):
            for f in (ours, plain):
                t = time.perf_counter()
                for _ in range(BLOCK):
                    f()
                spent[f] += time.perf_counter() - t
        bare.close()
    n = max(1, frames // BLOCK) * BLOCK
    return n / spent[ours], n / spent[plain]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", help="Can-Do release folder (default: $CANDO_DATA)")
    ap.add_argument("--scene", default="builtin/spill_cleanup", help="scene for the frame-rate comparison")
    ap.add_argument("--sizes", default="320x240,640x480", help="image sizes for the frame-rate comparison")
    ap.add_argument("--frames", type=int, default=100, help="frames per path, mode and size")
    ap.add_argument("--batch-size", default="640x480", help="image size of the whole-release run")
    ap.add_argument("--workers", type=int, default=2, help="processes for the whole-release run")
    ap.add_argument("--skip-batch", action="store_true", help="skip the whole-release run")
    args = ap.parse_args()

    sset = load_scenes("all", data=args.data)
    scene = sset.get(args.scene)
    chosen = backend.current()
    print(
        f"MUJOCO_GL={chosen.name} ({chosen.source})  mujoco {mujoco.__version__}  cpus={len(os.sched_getaffinity(0))}"
    )
    print(f"\nframe rate, overview of {scene.id}, {args.frames} frames per path")
    print(f"{'size':>9}  {'mode':7}  {'ours fps':>9}  {'bare fps':>9}  {'ratio':>6}")
    for text in args.sizes.split(","):
        size = parse_size(text)
        for fast in (False, True):
            ours, bare = fps_pair(scene, size, fast=fast, frames=args.frames)
            mode = "fast" if fast else "default"
            print(f"{text:>9}  {mode:7}  {ours:9.1f}  {bare:9.1f}  {ours / bare:6.1%}")

    if args.skip_batch:
        return
    size = parse_size(args.batch_size)
    scenes = sset.scenes
    print(f"\noverviews of all {len(scenes)} scenes at {args.batch_size}, {args.workers} workers, empty cache")
    for fast in (False, True):
        with tempfile.TemporaryDirectory() as tmp:
            t = time.perf_counter()
            manifests = render_overviews(scenes, tmp, size=size, fast=fast, workers=args.workers, data=args.data)
            wall = time.perf_counter() - t
        assert len(manifests) == len(scenes) and not any(m.cached for m in manifests)
        mode = "fast" if fast else "default"
        per_scene_ms = wall / len(scenes) * 1000
        print(f"  {mode:7}  {wall:7.1f} s wall  {len(scenes) / wall:5.2f} scenes/s  {per_scene_ms:6.0f} ms/scene")


if __name__ == "__main__":
    main()
