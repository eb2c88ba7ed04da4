"""The report's images and videos, gathered under ``<report>/media/`` so the folder stands alone.

For each scene: the release's original images (copied), and our rendered overview
(rendered here, fast mode, cached in the report folder by the renderer's content key). For
each run with a video: the MP4, copied as H.264 (an older ``mp4v`` recording is re-encoded, so
every video plays in a browser's ``<video>`` element), and its first frame as the element's
poster. Anything that cannot be had (no OpenGL backend,
no release folder, a missing file) becomes a note, never an error.
"""

from __future__ import annotations

import dataclasses
import re
import shutil
import sys
import warnings
from collections.abc import Sequence
from pathlib import Path

from tqdm import tqdm

from cando_sim.evaluation.report import Report

__all__ = ["OVERVIEW_SIZE", "Media", "SceneMedia", "collect", "safe_name"]

#: Size of the rendered overview in the report, pixels (width, height).
OVERVIEW_SIZE = (480, 360)


def safe_name(text: str) -> str:
    """A file-safe form of a scene id or key: ``cando/134`` -> ``cando_134``."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text)


@dataclasses.dataclass(frozen=True)
class SceneMedia:
    """A scene's images, as paths relative to the report folder."""

    originals: tuple[str, ...] = ()
    rendered: str | None = None


@dataclasses.dataclass(frozen=True)
class Media:
    """Every scene's images, every run's video (by key), relative to the report folder; and notes."""

    scenes: dict[str, SceneMedia]
    videos: dict[tuple, str]
    notes: tuple[str, ...] = ()
    #: Each video's first frame as PNG (the ``<video>`` poster), by run key, relative to the report folder.
    posters: dict[tuple, str] = dataclasses.field(default_factory=dict)


def _copy(src: Path, dst: Path) -> None:
    if dst.is_file() and dst.stat().st_size == src.stat().st_size:
        return
    dst.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy2(src, dst)


def _copy_video(src: Path, dst: Path, poster: Path) -> None:
    """Copies a run's video into the report as H.264 (re-encoding older ``mp4v`` recordings so they
    play) and saves its first frame as ``poster``, which the page shows before the video loads."""
    if dst.is_file() and poster.is_file() and dst.stat().st_mtime >= src.stat().st_mtime:
        return
    from cando_sim.render.video import copy_as_h264, save_first_frame

    copy_as_h264(src, dst)
    save_first_frame(dst, poster)


def collect(report: Report, out: Path, *, render: bool = True, data=None, user: Sequence[str] = (),
            progress: bool = True) -> Media:  # fmt: skip
    """Copies the originals and videos into ``out/media`` and renders the overviews.

    Args:
        report: the report (its scene records and rows).
        out: the report folder.
        render: render overviews (needs an OpenGL backend).
        data: the release folder, for loading release scenes to render.
        user: the user scene files of the sweeps, for loading user scenes to render.
        progress: show a progress bar while rendering.
    """
    media = out / "media"
    notes: list[str] = []
    scene_ids = sorted({r.scene for r in report.rows})
    originals: dict[str, tuple[str, ...]] = {}
    missing = 0
    for sid in scene_ids:
        paths = []
        for k, image in enumerate(report.scenes.get(sid, {}).get("images", [])):
            src = Path(image)
            if not src.is_file():
                missing += 1
                continue
            dst = media / safe_name(sid) / f"original_{k}{src.suffix.lower()}"
            _copy(src, dst)
            paths.append(dst.relative_to(out).as_posix())
        originals[sid] = tuple(paths)
    if missing:
        notes.append(f"{missing} original images were not found (the release folder moved?)")
    rendered = _render(scene_ids, media, out, data, user, notes, progress) if render else {}
    videos, posters = {}, {}
    for r in report.rows:
        if r.video and Path(r.video).is_file():
            dst = media / "videos" / (Path(r.video).stem + ".mp4")
            poster = dst.with_suffix(".first.png")
            try:
                _copy_video(Path(r.video), dst, poster)
            except Exception as err:  # a damaged file: a note, and the run shows no video
                notes.append(f"{r.video}: cannot be copied as H.264: {type(err).__name__}: {err}")
                continue
            videos[r.key] = dst.relative_to(out).as_posix()
            posters[r.key] = poster.relative_to(out).as_posix()
    scenes = {sid: SceneMedia(originals.get(sid, ()), rendered.get(sid)) for sid in scene_ids}
    return Media(scenes, videos, tuple(notes), posters)


def _render(scene_ids, media: Path, out: Path, data, user, notes: list[str], progress: bool) -> dict[str, str]:
    from cando_sim.catalog import load_scenes, source_of
    from cando_sim.release.source import DataNotFoundError
    from cando_sim.render import backend

    backend.configure()
    try:
        backend.require()
    except backend.BackendError as err:
        notes.append(f"no rendered overviews: {err}")
        return {}
    from cando_sim.physics.catalog import CatalogWarning
    from cando_sim.render.render import render_scene

    scenes = {}
    for source in sorted({source_of(sid) for sid in scene_ids}):
        try:
            scenes.update({s.id: s for s in load_scenes(source, data=data, user=user).scenes})
        except DataNotFoundError as err:
            notes.append(f"no rendered overviews of {source} scenes: {err}")
    out_paths = {}
    todo = [sid for sid in scene_ids if sid in scenes]
    for sid in tqdm(todo, desc="rendering overviews", unit="scene", disable=not progress or not todo, file=sys.stderr):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", CatalogWarning)
                manifest = render_scene(scenes[sid], views=("overview",), size=OVERVIEW_SIZE, kinds=("rgb",),
                                        out_dir=media / safe_name(sid) / "render", fast=True)  # fmt: skip
        except Exception as err:  # one scene that cannot render does not stop the report
            notes.append(f"{sid}: rendering failed: {type(err).__name__}: {err}")
            continue
        path = Path(manifest.out_dir) / manifest.views[0].files["rgb"]
        out_paths[sid] = path.relative_to(out).as_posix()
    return out_paths
