"""Rendering a scene's world to image files, with a manifest and a content-keyed cache.

:class:`SceneRenderer` holds one compiled world and one ``mujoco.Renderer`` and renders
views as arrays. :func:`render_scene` writes them as files:

  * ``<view>_rgb.png``: colour (8-bit);
  * ``<view>_depth.png``: depth along the camera's viewing axis in millimetres (16-bit;
    0 where nothing was hit);
  * ``<view>_seg.png``: entity ids (16-bit; see ``legend.json``), and
    ``<view>_seg_preview.png``, the same in colours for people;
  * ``<view>_marks.png``: the colour image with every visible object and location named;
  * ``manifest.json`` (:class:`RenderManifest`) and ``legend.json``.

A render is keyed by the scene's content, the settings and the code version; asking again
for the same key finds the manifest and renders nothing.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
import shutil
import types
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path

from cando_sim.render import backend

# MuJoCo (imported by the modules below) reads MUJOCO_GL when it is first imported.
backend.configure()
try:
    import mujoco
    from dm_control import mjcf  # noqa: F401 - imported here so a bad backend fails with a clear error
except ModuleNotFoundError:
    raise
except (ImportError, AttributeError, RuntimeError) as _err:  # raised by a backend that cannot load
    raise backend.current().error(f"importing MuJoCo failed: {type(_err).__name__}: {_err}") from _err

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from cando_sim.physics.catalog import CatalogWarning  # noqa: E402
from cando_sim.physics.robot import ROBOT_GEOM_GROUP  # noqa: E402
from cando_sim.physics.world import World, build_world  # noqa: E402
from cando_sim.render.cameras import CameraPose, View, add_cameras, add_lights, resolve_views  # noqa: E402
from cando_sim.render.marks import draw_marks, palette  # noqa: E402
from cando_sim.render.segments import LegendEntry, Segments, build_segments  # noqa: E402
from cando_sim.render.settings import KINDS, MAX_DEPTH_M, RenderSettings  # noqa: E402
from cando_sim.scene import Scene  # noqa: E402

__all__ = [
    "KINDS",
    "RenderManifest",
    "RenderSettings",
    "SceneRenderer",
    "ViewRecord",
    "code_version",
    "render_key",
    "render_scene",
]

#: Bumped when the manifest's layout changes.
MANIFEST_VERSION = 1
#: Wall geoms are drawn from this geom group (physics.world puts them there).
WALL_GEOM_GROUP = 3


@dataclasses.dataclass(frozen=True)
class ViewRecord:
    """One rendered view in a manifest.

    Attributes:
        name: the view's file-safe name.
        kind: ``overview``, ``location`` or ``robot``.
        location: the location of a location view.
        files: image kind -> file path relative to the manifest's folder.
        camera: the camera's pose and intrinsics (:meth:`CameraPose.to_dict`).
    """

    name: str
    kind: str
    location: str | None
    files: Mapping[str, str]
    camera: Mapping[str, object]

    def __post_init__(self):
        object.__setattr__(self, "files", types.MappingProxyType(dict(self.files)))
        object.__setattr__(self, "camera", types.MappingProxyType(dict(self.camera)))

    def to_dict(self) -> dict:
        return {"name": self.name, "kind": self.kind, "location": self.location, "files": dict(self.files),
                "camera": dict(self.camera)}  # fmt: skip


@dataclasses.dataclass(frozen=True)
class RenderManifest:
    """What :func:`render_scene` wrote.

    Attributes:
        scene_id: the scene.
        key: the cache key (scene content, settings, code version).
        settings: the settings.
        out_dir: the folder holding the files and ``manifest.json``.
        views: the views, in order.
        legend: segmentation ids.
        backend: the ``MUJOCO_GL`` backend that rendered.
        fallbacks: names the physical catalogue drew as generic shapes.
        cached: True when nothing was rendered because the key was found.
    """

    scene_id: str
    key: str
    settings: RenderSettings
    out_dir: str
    views: tuple[ViewRecord, ...]
    legend: tuple[LegendEntry, ...]
    backend: str
    fallbacks: tuple[str, ...] = ()
    cached: bool = False

    def paths(self, kind: str = "rgb") -> tuple[str, ...]:
        """Absolute paths of one image kind, one per view that has it, in view order."""
        return tuple(str(Path(self.out_dir) / v.files[kind]) for v in self.views if kind in v.files)

    def view(self, name: str) -> ViewRecord:
        return next(v for v in self.views if v.name == name)

    def to_dict(self) -> dict:
        return {
            "version": MANIFEST_VERSION,
            "scene": self.scene_id,
            "key": self.key,
            "settings": self.settings.to_dict(),
            "backend": self.backend,
            "fallbacks": list(self.fallbacks),
            "views": [v.to_dict() for v in self.views],
            "legend": [e.to_dict() for e in self.legend],
        }

    @classmethod
    def from_dict(cls, data: Mapping, *, out_dir: str, cached: bool) -> RenderManifest:
        s = data["settings"]
        settings = RenderSettings(views=tuple(s["views"]), size=tuple(s["size"]), kinds=tuple(s["kinds"]),
                                  fast=s["fast"], seed=s["seed"])  # fmt: skip
        return cls(
            scene_id=data["scene"],
            key=data["key"],
            settings=settings,
            out_dir=str(out_dir),
            views=tuple(ViewRecord(**v) for v in data["views"]),
            legend=tuple(LegendEntry(**e) for e in data["legend"]),
            backend=data["backend"],
            fallbacks=tuple(data.get("fallbacks", ())),
            cached=cached,
        )


# -- the renderer -------------------------------------------------------------------------
class SceneRenderer:
    """One scene's world, compiled with the cameras of some views, and a renderer for them.

    Use as a context manager, or call :meth:`close`. Images are numpy arrays: RGB (H, W, 3)
    uint8, depth (H, W) float32 metres along the viewing axis, segmentation (H, W) int32
    entity ids (see :attr:`segments`).

    The world's MJCF model gains the views' cameras and the render lights, so give each
    renderer a freshly built world.
    """

    def __init__(self, world: World, settings: RenderSettings):
        self.world = world
        self.settings = settings
        width, height = settings.size
        root = world.root
        add_lights(world, fast=settings.fast)
        gl = getattr(root.visual, "global")  # `global` is a Python keyword
        gl.offwidth, gl.offheight = max(width, 640), max(height, 480)
        self.views: tuple[View, ...] = add_cameras(
            world, resolve_views(settings.views, world.scene.locations), settings.size
        )
        self.physics = world.physics()
        self.model, self.data = self.physics.model.ptr, self.physics.data.ptr
        self.segments: Segments = build_segments(world, self.physics)
        self._camera_ids = {v.name: self.physics.model.name2id(v.camera, "camera") for v in self.views}
        self._options = {v.name: self._option(v) for v in self.views}
        self.renderer = _make_renderer(self.model, height, width)
        self._mode = "rgb"

    @staticmethod
    def _option(view: View) -> mujoco.MjvOption:
        opt = mujoco.MjvOption()
        opt.geomgroup[WALL_GEOM_GROUP] = view.show_walls
        opt.geomgroup[ROBOT_GEOM_GROUP] = view.show_robot
        return opt

    def __enter__(self) -> SceneRenderer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        if self.renderer is not None:
            self.renderer.close()
            self.renderer = None

    def _set_mode(self, mode: str) -> None:
        if mode == self._mode:
            return
        r = self.renderer
        if mode == "depth":
            r.enable_depth_rendering()
        elif mode == "seg":
            r.enable_segmentation_rendering()
        else:
            r.disable_depth_rendering()
            r.disable_segmentation_rendering()
        self._mode = mode

    def _render(self, view: str, mode: str) -> np.ndarray:
        self._set_mode(mode)
        self.renderer.update_scene(self.data, camera=self._camera_ids[view], scene_option=self._options[view])
        return self.renderer.render()

    def rgb(self, view: str) -> np.ndarray:
        """Colour image of a view, (H, W, 3) uint8 RGB."""
        return self._render(view, "rgb")

    def depth(self, view: str) -> np.ndarray:
        """Depth along the viewing axis, (H, W) float32 metres; 0 where nothing was hit."""
        d = self._render(view, "depth")
        far = self.model.vis.map.zfar * self.model.stat.extent
        return np.where((d < 0.999 * far) & (d < MAX_DEPTH_M), d, 0.0).astype(np.float32)

    def segmentation(self, view: str) -> np.ndarray:
        """Entity id per pixel, (H, W) int32 (see :attr:`segments` for the legend)."""
        raw = self._render(view, "seg")
        geom = raw[..., 0]
        is_geom = (raw[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM)) & (geom >= 0)
        return np.where(is_geom, self.segments.geom_entity[np.clip(geom, 0, None)], 0).astype(np.int32)

    def camera(self, view: str) -> CameraPose:
        """The view's camera as compiled (position and axes after ``mj_forward``)."""
        cid = self._camera_ids[view]
        width, height = self.settings.size
        return CameraPose(
            pos=np.array(self.data.cam_xpos[cid]),
            rot=np.array(self.data.cam_xmat[cid]).reshape(3, 3),
            fovy_deg=float(self.model.cam_fovy[cid]),
            width=width,
            height=height,
        )

    def anchor(self, name: str) -> np.ndarray:
        """Where an entity is labelled: its shape's centre, or a location's support centre, metres."""
        a = self.segments.anchors[name]
        if isinstance(a, tuple):
            return np.asarray(a, dtype=float)
        return np.array(self.physics.bind(a).xpos)

    def marks(self, view: str, rgb: np.ndarray, seg: np.ndarray) -> np.ndarray:
        """The set-of-marks image: ``rgb`` with every visible object and location named."""
        pose = self.camera(view)
        items = []
        order = sorted(self.segments.legend, key=lambda e: e.kind != "object")  # objects claim places first
        for entry in order:
            if entry.kind not in ("object", "location", "fixture"):
                continue
            uv, depth = pose.project(self.anchor(entry.name))
            if depth[0] <= 0:
                continue
            items.append((entry.name, entry.kind, entry.id, (float(uv[0, 0]), float(uv[0, 1]))))
        return draw_marks(rgb, seg, items)


def _make_renderer(model, height: int, width: int) -> mujoco.Renderer:
    chosen = backend.activate()
    try:
        return mujoco.Renderer(model, height=height, width=width)
    except Exception as err:  # the backend's own errors vary: ImportError, RuntimeError, GLError
        raise chosen.error(f"{type(err).__name__}: {err}") from err


# -- cache keys ---------------------------------------------------------------------------
@functools.cache
def code_version() -> str:
    """Hash of the code that decides what a render looks like: this package and the physics world."""
    pkg = Path(__file__).resolve().parent
    files = sorted(pkg.glob("*.py")) + sorted((pkg.parent / "physics").glob("*.py"))
    files += sorted((pkg.parent / "physics").glob("*.yaml"))
    h = hashlib.sha256(mujoco.__version__.encode())
    for f in files:
        h.update(f.name.encode())
        h.update(f.read_bytes())
    return h.hexdigest()[:16]


def _scene_content(scene: Scene) -> dict:
    """What of a scene its world is built from."""
    return {
        "id": scene.id,
        "locations": list(scene.locations),
        "objects": list(scene.objects),
        "initial": {k: list(v) for k, v in scene.initial.contents.items()},
        # Places are sized for the goal's contents too, and nested places stand in their holders.
        "goal": {k: list(v) for k, v in scene.goal.contents.items()},
        "placed": [sorted(scene.initial.placed.items()), sorted(scene.goal.placed.items())],
        "flags": sorted(scene.initial.flags),
        "consumed": sorted(scene.initial.consumed),
        "portable": sorted(scene.portable),
        "spills": sorted(scene.spills),
    }


def render_key(scene: Scene, settings: RenderSettings) -> str:
    """The cache key of a render: scene content, settings and code version."""
    text = json.dumps([MANIFEST_VERSION, code_version(), _scene_content(scene), settings.to_dict()], sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def _load_cached(folder: Path, key: str) -> dict | None:
    try:
        data = json.loads((folder / "manifest.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if data.get("key") != key or data.get("version") != MANIFEST_VERSION:
        return None
    files = [f for v in data["views"] for f in v["files"].values()]
    return data if all((folder / f).is_file() for f in files) else None


def _copy_render(src: Path, dst: Path, data: dict) -> None:
    dst.mkdir(parents=True, exist_ok=True)
    for f in [f for v in data["views"] for f in v["files"].values()] + ["legend.json", "manifest.json"]:
        if (src / f).is_file():
            shutil.copy2(src / f, dst / f)


# -- writing ------------------------------------------------------------------------------
def _write_png(path: Path, image: np.ndarray) -> None:
    if not cv2.imwrite(str(path), image):
        raise OSError(f"could not write {path}")


def _render_views(sr: SceneRenderer, out: Path) -> list[ViewRecord]:
    kinds = sr.settings.kinds
    colours = palette(len(sr.segments.legend))
    records = []
    for view in sr.views:
        files: dict[str, str] = {}
        rgb = sr.rgb(view.name) if ("rgb" in kinds or "marks" in kinds) else None
        if "rgb" in kinds:
            files["rgb"] = f"{view.name}_rgb.png"
            _write_png(out / files["rgb"], rgb[..., ::-1])  # OpenCV writes BGR
        if "depth" in kinds:
            files["depth"] = f"{view.name}_depth.png"
            mm = np.round(sr.depth(view.name) * 1000.0)
            _write_png(out / files["depth"], mm.astype(np.uint16))
        seg = sr.segmentation(view.name) if ("seg" in kinds or "marks" in kinds) else None
        if "seg" in kinds:
            files["seg"] = f"{view.name}_seg.png"
            files["seg_preview"] = f"{view.name}_seg_preview.png"
            _write_png(out / files["seg"], seg.astype(np.uint16))
            _write_png(out / files["seg_preview"], colours[seg][..., ::-1])
        if "marks" in kinds:
            files["marks"] = f"{view.name}_marks.png"
            _write_png(out / files["marks"], sr.marks(view.name, rgb, seg)[..., ::-1])
        records.append(ViewRecord(view.name, view.kind, view.location, files, sr.camera(view.name).to_dict()))
    return records


def render_scene(
    scene: Scene,
    *,
    views: Sequence[str] = ("overview",),
    size: tuple[int, int] = (640, 480),
    kinds: Sequence[str] = ("rgb",),
    out_dir,
    fast: bool = False,
    seed: int | None = None,
    cache_dir=None,
) -> RenderManifest:
    """Renders a scene's views to files in ``out_dir`` and writes ``manifest.json``.

    Args:
        scene: the scene (its initial state, the robot at home).
        views: view tokens: ``overview``, ``locations`` (one per location), ``robot``, or
            ``location:NAME``.
        size: (width, height), pixels.
        kinds: some of ``rgb``, ``depth``, ``seg``, ``marks``.
        out_dir: the folder to write to (created if needed).
        fast: skip shadows and anti-aliasing.
        seed: start-pose noise of the world (None: none).
        cache_dir: a folder of earlier renders by key; a hit is copied to ``out_dir``. With
            None, ``out_dir`` itself is the cache: a manifest there with the same key is a hit.

    Returns:
        The manifest; ``cached`` says whether anything was rendered.

    Raises:
        ValueError: for unknown views, kinds or a bad size.
        cando_sim.render.backend.BackendError: when no OpenGL backend can render.
    """
    settings = RenderSettings(views=tuple(views), size=tuple(size), kinds=tuple(kinds), fast=fast, seed=seed)
    resolve_views(settings.views, scene.locations)  # fail on a bad view before any work
    key = render_key(scene, settings)
    out = Path(out_dir)
    hit = _load_cached(out, key)
    if hit is None and cache_dir is not None:
        stored = Path(cache_dir) / key
        hit = _load_cached(stored, key)
        if hit is not None:
            _copy_render(stored, out, hit)
    if hit is not None:
        return RenderManifest.from_dict(hit, out_dir=str(out), cached=True)

    out.mkdir(parents=True, exist_ok=True)
    (out / "manifest.json").unlink(missing_ok=True)  # a half-written render is never a hit
    with warnings.catch_warnings():
        # Catalogue fallbacks are recorded in the manifest instead.
        warnings.simplefilter("ignore", CatalogWarning)
        world = build_world(scene, seed=seed)
    with SceneRenderer(world, settings) as sr:
        records = _render_views(sr, out)
        legend = sr.segments.legend
    manifest = RenderManifest(
        scene_id=scene.id,
        key=key,
        settings=settings,
        out_dir=str(out),
        views=tuple(records),
        legend=legend,
        backend=backend.current().name or "",
        fallbacks=world.fallbacks,
    )
    (out / "legend.json").write_text(json.dumps([e.to_dict() for e in legend], indent=1) + "\n", encoding="utf-8")
    tmp = out / "manifest.json.tmp"
    tmp.write_text(json.dumps(manifest.to_dict(), indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    tmp.replace(out / "manifest.json")
    if cache_dir is not None:
        _copy_render(out, Path(cache_dir) / key, manifest.to_dict())
    return manifest
