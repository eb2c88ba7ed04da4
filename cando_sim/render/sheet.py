"""Many scenes at once: overview renders in parallel, and a captioned contact sheet.

Worker processes load the scenes themselves (scenes hold read-only mappings, which do not
pickle) and inherit the parent's ``MUJOCO_GL``, so they never probe backends again.
"""

from __future__ import annotations

import hashlib
import multiprocessing
import re
from collections.abc import Sequence
from pathlib import Path

import cv2
import numpy as np

from cando_sim.scene import Scene

__all__ = ["pick_scenes", "render_overviews", "contact_sheet", "compose_sheet"]

#: Caption strip under each tile, pixels, and its text scale (OpenCV Hershey units).
CAPTION_PX, CAPTION_SCALE = 34, 0.42
SHEET_BACKGROUND = (255, 255, 255)


def _safe(scene_id: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", scene_id)


def pick_scenes(scenes: Sequence[Scene], n: int) -> list[Scene]:
    """A deterministic spread of ``n`` scenes over categories, aspects and sources.

    Categories take turns; within a category, aspects and sources take turns (sorted), and
    within each the scenes come in the order of a hash of their id: a fixed shuffle that
    reaches across the whole release rather than its first rows.
    """
    by_cat: dict[str, list[Scene]] = {}
    for s in sorted(scenes, key=lambda s: (s.category.value, s.aspect, s.source, _shuffled(s.id))):
        by_cat.setdefault(s.category.value, []).append(s)
    queues = {}
    for cat, members in by_cat.items():
        by_aspect: dict[tuple[str, str], list[Scene]] = {}
        for s in members:
            by_aspect.setdefault((s.aspect, s.source), []).append(s)
        lists = [by_aspect[k] for k in sorted(by_aspect)]
        queues[cat] = [lst[k] for k in range(max(map(len, lists))) for lst in lists if k < len(lst)]
    out: list[Scene] = []
    k = 0
    while len(out) < n and any(k < len(q) for q in queues.values()):
        out += [queues[c][k] for c in sorted(queues) if k < len(queues[c])]
        k += 1
    return out[:n]


def _shuffled(scene_id: str) -> str:
    return hashlib.sha256(scene_id.encode()).hexdigest()


# -- parallel overviews -------------------------------------------------------------------
_WORKER_SCENES: dict[str, Scene] = {}


def _init_worker(source: str, data) -> None:
    from cando_sim.catalog import load_scenes

    _WORKER_SCENES.update({s.id: s for s in load_scenes(source, data=data).scenes})


def _render_one(job):
    from cando_sim.render.render import render_scene

    scene_id, out_dir, size, fast = job
    return render_scene(_WORKER_SCENES[scene_id], size=size, out_dir=out_dir, fast=fast).to_dict()


def render_overviews(
    scenes: Sequence[Scene],
    out_root,
    *,
    size: tuple[int, int] = (320, 240),
    fast: bool = False,
    workers: int = 1,
    data=None,
) -> list:
    """Renders each scene's overview RGB into ``out_root/<scene id>/``.

    Args:
        scenes: the scenes.
        out_root: the parent folder.
        size: (width, height), pixels.
        fast: no shadows, no anti-aliasing.
        workers: processes; above 1, workers reload the scenes from their sources.
        data: the release folder, for workers (see :func:`cando_sim.catalog.load_scenes`).

    Returns:
        The :class:`~cando_sim.render.render.RenderManifest` of each scene, in order.
    """
    from cando_sim.render.render import RenderManifest, render_scene

    root = Path(out_root)
    if workers <= 1:
        return [render_scene(s, size=size, out_dir=root / _safe(s.id), fast=fast) for s in scenes]
    sources = {s.source for s in scenes}
    source = sources.pop() if len(sources) == 1 else "all"
    jobs = [(s.id, str(root / _safe(s.id)), tuple(size), fast) for s in scenes]
    # Spawned workers start clean: no GL context or MuJoCo state copied from this process.
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(workers, initializer=_init_worker, initargs=(source, data)) as pool:
        done = pool.map(_render_one, jobs, chunksize=4)
    return [RenderManifest.from_dict(d, out_dir=j[1], cached=False) for d, j in zip(done, jobs, strict=True)]


# -- the sheet ----------------------------------------------------------------------------
def compose_sheet(tiles: Sequence[tuple[np.ndarray, Sequence[str]]], *, columns: int) -> np.ndarray:
    """A grid of equally sized BGR tiles, each with caption lines under it."""
    h, w = tiles[0][0].shape[:2]
    rows = -(-len(tiles) // columns)
    cell_h = h + CAPTION_PX
    sheet = np.full((rows * cell_h, columns * w, 3), SHEET_BACKGROUND, dtype=np.uint8)
    for k, (img, caption) in enumerate(tiles):
        r, c = divmod(k, columns)
        y, x = r * cell_h, c * w
        sheet[y : y + h, x : x + w] = cv2.resize(img, (w, h)) if img.shape[:2] != (h, w) else img
        cv2.rectangle(sheet, (x, y), (x + w - 1, y + h - 1), (200, 200, 200), 1)
        for line_no, text in enumerate(caption[:2]):
            cv2.putText(sheet, text, (x + 4, y + h + 14 + 15 * line_no), cv2.FONT_HERSHEY_SIMPLEX, CAPTION_SCALE,
                        (20, 20, 20) if line_no == 0 else (90, 90, 90), 1, cv2.LINE_AA)  # fmt: skip
    return sheet


def contact_sheet(
    scenes: Sequence[Scene],
    out_path,
    *,
    tile: tuple[int, int] = (320, 240),
    columns: int = 4,
    fast: bool = False,
    workers: int = 1,
    data=None,
) -> Path:
    """Renders the scenes' overviews and writes a captioned grid PNG to ``out_path``.

    The per-scene renders go to ``scenes/`` beside the sheet (and are reused next time).

    Returns:
        The sheet's path.
    """
    out_path = Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    manifests = render_overviews(scenes, out_path.parent / "scenes", size=tile, fast=fast, workers=workers, data=data)
    tiles = []
    for s, m in zip(scenes, manifests, strict=True):
        img = cv2.imread(m.paths("rgb")[0], cv2.IMREAD_COLOR)
        tiles.append((img, (s.id, f"{s.category.value} / {s.aspect}")))
    if not cv2.imwrite(str(out_path), compose_sheet(tiles, columns=columns)):
        raise OSError(f"could not write {out_path}")
    return out_path
