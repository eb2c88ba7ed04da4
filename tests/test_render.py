"""Headless rendering: backend choice, images that show the scene, the cache, prompt images, the CLI.

Renders are small (160x120) so the file runs in well under a minute on two CPU cores with
Mesa's software EGL.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from cando_sim.catalog import load_scenes
from cando_sim.render import backend
from cando_sim.render.cli import main as render_main

REPO = Path(__file__).resolve().parents[1]
SIZE = (160, 120)
SCENE_ID = "builtin/sort_blocks_by_color"  # red, blue and green blocks, two baskets (props), a user
#: A saturated colour: its strongest channel leads the others by this much (0..1).
SATURATED = 0.3
#: Smallest visible area used for a colour or projection check, pixels.
MIN_PIXELS = 12
#: Median depth of an object's pixels lies this close to its centre's depth, metres
#: (the visible surface is nearer than the centre by at most about half the object).
DEPTH_TOLERANCE_M = 0.3
#: A projected centre lies in its object's mask's bounding box grown by this, pixels.
PROJECTION_SLACK_PX = 3


def _run(code: str, **env) -> subprocess.CompletedProcess:
    full = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "CANDO_SIM_MUJOCO_GL")}
    full.update({k: v for k, v in env.items() if v is not None}, PYTHONPATH=str(REPO))
    return subprocess.run([sys.executable, "-c", code], env=full, capture_output=True, text=True, timeout=120)


def _read(path) -> np.ndarray:
    return cv2.imread(str(path), cv2.IMREAD_UNCHANGED)


@pytest.fixture(scope="session")
def scene():
    return load_scenes("builtin").get(SCENE_ID)


@pytest.fixture(scope="session")
def rendered(scene, tmp_path_factory):
    from cando_sim.render import render_scene

    out = tmp_path_factory.mktemp("render")
    m = render_scene(scene, views=("overview", "locations", "robot"), size=SIZE,
                     kinds=("rgb", "depth", "seg", "marks"), out_dir=out)  # fmt: skip
    return m


# -- backend ----------------------------------------------------------------------------
@pytest.fixture
def clean_backend(monkeypatch):
    """No backend chosen, MUJOCO_GL unset, mujoco not imported; all restored afterwards."""
    monkeypatch.setattr(backend, "_current", None)
    for var in ("MUJOCO_GL", backend._CHOSEN_VAR):
        monkeypatch.setenv(var, "placeholder")  # records the original value for the undo
        monkeypatch.delenv(var)
    monkeypatch.delitem(sys.modules, "mujoco", raising=False)
    return monkeypatch


def test_a_user_backend_is_never_probed_or_changed(clean_backend):
    clean_backend.setenv("MUJOCO_GL", "osmesa")

    def probe(name):
        raise AssertionError("a user's MUJOCO_GL must not be probed")

    chosen = backend.configure(refresh=True, probe=probe)
    assert (chosen.name, chosen.source) == ("osmesa", "user")
    assert os.environ["MUJOCO_GL"] == "osmesa"


def test_candidates_are_tried_in_order_and_the_first_that_works_is_exported(clean_backend):
    tried = []

    def probe(name):
        tried.append(name)
        return "no EGL here" if name == "egl" else None

    chosen = backend.configure(refresh=True, probe=probe)
    assert tried == ["egl", "osmesa"]
    assert (chosen.name, chosen.source, chosen.failures) == ("osmesa", "probed", (("egl", "no EGL here"),))
    assert os.environ["MUJOCO_GL"] == "osmesa"


def test_nothing_works_says_what_to_install(clean_backend):
    backend.configure(refresh=True, probe=lambda name: f"{name} is broken")
    assert "MUJOCO_GL" not in os.environ
    with pytest.raises(backend.BackendError) as err:
        backend.require()
    text = str(err.value)
    assert "egl is broken" in text and "osmesa is broken" in text
    assert "apt-get install libegl1 libgl1-mesa-dri" in text and "apt-get install libosmesa6" in text


def test_user_backend_in_a_fresh_process_is_kept():
    done = _run("from cando_sim.render import backend; import os; b = backend.configure(); "
                "print(b.name, b.source, os.environ['MUJOCO_GL'])", MUJOCO_GL="egl")  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["egl", "user", "egl"]


def test_a_failing_user_backend_is_named():
    # An EGL device that does not exist fails on every machine that has EGL at all.
    code = f"from cando_sim.render.cli import main; raise SystemExit(main(['{SCENE_ID}', '--out', 'unused']))"
    done = _run(code, MUJOCO_GL="egl", MUJOCO_EGL_DEVICE_ID="99")
    assert done.returncode == 2
    assert "MUJOCO_GL='egl' (set in your environment)" in done.stderr


def test_no_working_backend_fails_clearly_in_a_real_process(tmp_path):
    # PyOpenGL refuses every MuJoCo backend when its platform is set to nonsense.
    code = f"from cando_sim.render.cli import main; raise SystemExit(main(['{SCENE_ID}', '--out', r'{tmp_path}']))"
    done = _run(code, PYOPENGL_PLATFORM="no-such-platform")
    assert done.returncode == 2
    assert "no headless OpenGL backend works" in done.stderr and "libosmesa6" in done.stderr
    assert not (tmp_path / "manifest.json").exists()


# -- what the images show ---------------------------------------------------------------
def _views(m, kind):
    return {v.name: _read(Path(m.out_dir) / v.files[kind]) for v in m.views}


def test_files_and_manifest(rendered):
    out = Path(rendered.out_dir)
    data = json.loads((out / "manifest.json").read_text())
    assert data["scene"] == SCENE_ID and data["key"] == rendered.key
    assert [v["name"] for v in data["views"]] == ["overview", *[f"loc-{n}" for n in (
        "play-mat", "red-basket", "blue-basket", "user")], "robot"]  # fmt: skip
    for v in rendered.views:
        for f in v.files.values():
            assert (out / f).is_file()
    assert json.loads((out / "legend.json").read_text()) == data["legend"]


def test_rgb_is_not_blank(rendered):
    for name, bgr in _views(rendered, "rgb").items():
        assert bgr.shape == (SIZE[1], SIZE[0], 3), name
        colours = len(np.unique(bgr.reshape(-1, 3), axis=0))
        assert colours > 50 and bgr.std() > 10, f"{name}: {colours} colours"


def test_saturated_objects_show_their_colour_where_segmentation_puts_them(rendered, scene):
    from cando_sim.physics.catalog import default_catalog
    from cando_sim.scene import label_of

    ids = {e.name: e.id for e in rendered.legend}
    rgbs, segs = _views(rendered, "rgb"), _views(rendered, "seg")
    checked = set()
    for obj in scene.objects:
        rgba = np.asarray(default_catalog().lookup(label_of(obj), role="object").rgba[:3], dtype=float)
        if rgba.max() - np.sort(rgba)[-2] < SATURATED:
            continue
        for name, seg in segs.items():
            mask = seg == ids[obj]
            if mask.sum() < MIN_PIXELS:
                continue
            mean = rgbs[name][mask][:, ::-1].mean(axis=0)  # BGR -> RGB
            assert np.argmax(mean) == np.argmax(rgba), f"{obj} in {name}: mean colour {mean}, spec {rgba}"
            outside = rgbs[name][~mask][:, ::-1].mean(axis=0)
            k = int(np.argmax(rgba))
            assert _lead(mean, k) > _lead(outside, k) + 40, f"{obj} in {name} does not stand out"
            checked.add(obj)
    assert {"red cube block", "blue cube block", "green cube block"} <= checked


def test_depth_is_in_metres_and_agrees_with_the_projection(rendered):
    ids = {e.id: e.name for e in rendered.legend}
    segs = _views(rendered, "seg")
    for v in rendered.views:
        depth = _read(Path(rendered.out_dir) / v.files["depth"])
        assert depth.dtype == np.uint16
        metres = depth.astype(float) / 1000
        hit = metres > 0
        assert hit.mean() > 0.9, v.name  # floor and walls fill the frame
        assert 0.05 < metres[hit].min() and metres[hit].max() < 30, v.name
        pose = _pose(v.camera)
        seg = segs[v.name]
        for eid in np.unique(seg):
            name = ids[int(eid)]
            if eid == 0 or (seg == eid).sum() < MIN_PIXELS or not _is_object(rendered, name):
                continue
            _, centre_depth = pose.project(_anchor(rendered, name))
            assert abs(np.median(metres[seg == eid]) - centre_depth[0]) < DEPTH_TOLERANCE_M, (v.name, name)


def test_segmentation_ids_match_the_legend_and_show_every_object(rendered, scene):
    ids = {e.id for e in rendered.legend}
    names = {e.name: e.id for e in rendered.legend}
    assert {e.kind for e in rendered.legend} >= {"background", "floor", "wall", "robot", "location", "object"}
    segs = _views(rendered, "seg")
    for name, seg in segs.items():
        assert seg.dtype == np.uint16
        assert set(np.unique(seg).tolist()) <= ids, name
    assert names["robot"] in segs["overview"] and names["robot"] not in segs["loc-play-mat"]
    for loc in scene.locations:
        assert names[loc] in segs["overview"] or names[loc] in segs[_loc_view(loc)], loc
    for obj in scene.objects:
        where = scene.initial.location_of(obj)
        seen = [v for v in ("overview", _loc_view(where)) if (segs[v] == names[obj]).sum() > 0]
        assert seen, f"{obj} is in no segmentation"


def test_projection_lands_on_the_objects(rendered):
    segs = _views(rendered, "seg")
    names = {e.name: e.id for e in rendered.legend}
    checked = 0
    for v in rendered.views:
        if v.kind != "location":
            continue
        pose = _pose(v.camera)
        for name, eid in names.items():
            ys, xs = np.nonzero(segs[v.name] == eid)
            if len(xs) < MIN_PIXELS or not _is_object(rendered, name):
                continue
            ((u, w),) = pose.project(_anchor(rendered, name))[0]
            s = PROJECTION_SLACK_PX
            assert xs.min() - s <= u <= xs.max() + 1 + s and ys.min() - s <= w <= ys.max() + 1 + s, (v.name, name)
            checked += 1
    assert checked >= 5


def test_marks_label_the_rgb_image(rendered):
    rgbs, marks = _views(rendered, "rgb"), _views(rendered, "marks")
    for name in rgbs:
        changed = np.any(rgbs[name] != marks[name], axis=2).mean()
        assert changed > 0.005, f"{name}: marks change {changed:.1%} of the image"


# -- cache ------------------------------------------------------------------------------
def test_same_inputs_render_nothing(rendered, scene, monkeypatch):
    from cando_sim.render import render as render_mod

    out = Path(rendered.out_dir)
    before = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}

    def refuse(*a, **k):
        raise AssertionError("a cache hit must not render")

    monkeypatch.setattr(render_mod, "SceneRenderer", refuse)
    again = render_mod.render_scene(scene, views=("overview", "locations", "robot"), size=SIZE,
                                    kinds=("rgb", "depth", "seg", "marks"), out_dir=out)  # fmt: skip
    assert again.cached and again.key == rendered.key and again.paths("rgb") == rendered.paths("rgb")
    assert {p.name: p.stat().st_mtime_ns for p in out.iterdir()} == before


def test_cache_dir_serves_other_out_dirs_and_settings_change_the_key(scene, tmp_path):
    from cando_sim.render import render_scene

    first = render_scene(scene, size=(48, 36), fast=True, out_dir=tmp_path / "a", cache_dir=tmp_path / "cache")
    second = render_scene(scene, size=(48, 36), fast=True, out_dir=tmp_path / "b", cache_dir=tmp_path / "cache")
    assert not first.cached and second.cached and first.key == second.key
    assert Path(second.paths()[0]).is_file() and Path(second.paths()[0]).parent == tmp_path / "b"
    third = render_scene(scene, size=(48, 36), fast=False, out_dir=tmp_path / "a", cache_dir=tmp_path / "cache")
    assert not third.cached and third.key != first.key


# -- prompt images ----------------------------------------------------------------------
def test_scene_images_for_each_source(data_dir, tmp_path, monkeypatch):
    from cando_sim.planning import images_for
    from cando_sim.render import images, scene_images

    monkeypatch.setattr(images, "PROMPT_SIZE", SIZE)
    s = load_scenes("cando", data=data_dir).get("cando/4")
    original = scene_images(s, "original")
    assert original == s.images and original
    rendered = scene_images(s, "rendered", out_dir=tmp_path)
    occupied = [loc for loc in s.locations if s.initial.contents[loc]]
    assert len(rendered) == 1 + len(occupied) and all(Path(p).is_file() for p in rendered)
    assert Path(rendered[0]).name == "overview_rgb.png"
    assert scene_images(s, "both", out_dir=tmp_path) == original + rendered
    assert images_for(s, "rendered", renderer=lambda sc: images.renderer(sc, out_dir=tmp_path)) == rendered
    with pytest.raises(ValueError):
        scene_images(s, "sketches")


# -- command line -----------------------------------------------------------------------
@pytest.mark.parametrize(
    ("argv", "token"),
    [
        ([SCENE_ID, "--views", "overview,birdseye"], "'birdseye'"),
        ([SCENE_ID, "--kinds", "rgb,xray"], "'xray'"),
        ([SCENE_ID, "--size", "640by480"], "'640by480'"),
        ([SCENE_ID, "--size", "8x8"], "'8x8'"),
        ([SCENE_ID, "--views", "location:attic"], "'attic'"),
        (["builtin/no_such_scene"], "'builtin/no_such_scene'"),
        ([], "SCENE"),
        (["--contact-sheet", "2"], "--contact-sheet 2"),
        ([SCENE_ID, "--contact-sheet", "12"], "not both"),
    ],
)
def test_cli_usage_errors_name_the_token(argv, token, tmp_path, capsys):
    assert render_main([*argv, "--out", str(tmp_path)]) == 2
    assert token in capsys.readouterr().err
    assert not any(tmp_path.iterdir())


def test_cli_renders_and_reports_json(tmp_path, capsys):
    argv = [SCENE_ID, "--out", str(tmp_path), "--size", "32x24", "--kinds", "rgb,seg", "--fast", "--json"]
    assert render_main(argv) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["scene"] == SCENE_ID and not data["cached"]
    assert set(data["views"][0]["files"]) == {"rgb", "seg", "seg_preview"}
    assert render_main(argv) == 0 and json.loads(capsys.readouterr().out)["cached"]


def test_contact_sheet_spreads_over_categories(data_dir, tmp_path, capsys):
    from cando_sim.render.sheet import pick_scenes

    pool = load_scenes("builtin").scenes
    picked = pick_scenes(pool, 12)
    assert picked == pick_scenes(pool, 12) and len({s.id for s in picked}) == 12
    assert {s.category.value for s in picked} == {"commonsense", "physical", "safety"}
    argv = ["--contact-sheet", "3", "--size", "64x48", "--fast", "--data", str(data_dir), "--out", str(tmp_path)]
    assert render_main(argv) == 0
    sheet = _read(tmp_path / "contact_sheet.png")
    assert sheet.shape[0] > 48 and sheet.shape[1] == 4 * 64


# -- helpers ----------------------------------------------------------------------------
def _lead(rgb: np.ndarray, k: int) -> float:
    """How far channel k leads the other two."""
    return float(rgb[k] - np.delete(rgb, k).max())


def _loc_view(loc: str) -> str:
    import re

    return "loc-" + re.sub(r"[^a-z0-9]+", "-", loc.lower()).strip("-")


def _pose(camera):
    from cando_sim.render.cameras import CameraPose

    return CameraPose(np.array(camera["pos"]), np.array(camera["xmat"]).reshape(3, 3), camera["fovy_deg"], *SIZE)


def _is_object(m, name: str) -> bool:
    return any(e.name == name and e.kind == "object" for e in m.legend)


_ANCHORS: dict[str, np.ndarray] = {}


def _anchor(m, name: str) -> np.ndarray:
    """An object's centre at the start, metres (objects start where build_world puts them)."""
    if not _ANCHORS:
        from cando_sim.physics.world import build_world

        world = build_world(load_scenes("builtin").get(m.scene_id))
        physics = world.physics()
        for oid, body in world.objects.items():
            _ANCHORS[oid] = np.array(physics.bind(body).xpos)
    return _ANCHORS[name]
