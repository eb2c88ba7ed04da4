"""``cando run``: both verdicts through the command line, its JSON, its errors, the video, determinism.

Runs are short: a five-action pick-and-place (about 1 s of wall time) or a single ``go``,
so the file takes well under a minute on two CPU cores.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import av
import cv2
import pytest

from cando_sim.cli import main
from cando_sim.physics import PHYSICS_VERSION

REPO = Path(__file__).resolve().parents[1]
SCENE = "builtin/green_pear"  # green pear from the fruit bowl to the user: five actions
ONE_ACTION = "go(user)"  # one action: about 4 s simulated, well under a second of wall time
#: Symbolically invalid at step 1: the pear is in the fruit bowl, not at the user.
INVALID_PLAN = "go(user), pick(green pear), done()"
#: A release scene without a human reference plan, and one the engine cannot solve.
NO_REFERENCE, UNSOLVABLE = "cando/1", "cando/271"
#: Frames per simulated second of ``--video``.
VIDEO_FPS = 25


@pytest.fixture
def cando(capsys):
    def run(*argv):
        code = main(list(argv))
        out, err = capsys.readouterr()
        return code, out, err

    return run


@pytest.fixture
def release_env(data_dir, monkeypatch):
    monkeypatch.setenv("CANDO_DATA", str(data_dir))


def test_json_of_an_engine_plan(cando):
    code, out, _ = cando("run", SCENE, "--engine", "astar", "--json")
    data = json.loads(out)
    assert code == 0
    assert data["scene"] == SCENE and data["plan_source"] == "engine:astar"
    assert isinstance(data["symbolic"], dict) and data["symbolic"]["valid"] is True
    phys = data["physical"]
    assert isinstance(phys["success"], bool)
    assert phys["failure"] is None if phys["success"] else isinstance(phys["failure"], str)
    assert data["divergence_step"] is None or isinstance(data["divergence_step"], int)
    assert isinstance(data["sim_time_s"], float) and data["sim_time_s"] > 0
    assert isinstance(data["wall_time_s"], float) and data["wall_time_s"] > 0
    assert data["seed"] is None and data["video"] is None
    assert [s["index"] for s in data["steps"]] == list(range(len(data["steps"])))
    assert 1 <= len(data["steps"]) <= len(data["plan"].split("), "))


def test_a_symbolically_invalid_plan(cando):
    code, out, _ = cando("run", SCENE, "--plan", INVALID_PLAN, "--seed", "0", "--json")
    data = json.loads(out)
    assert code == 0  # the run finished; the verdicts say how it went
    assert data["symbolic"]["valid"] is False and data["symbolic"]["failed_step"] == 1
    assert data["physical"]["success"] is False and data["seed"] == 0
    # Physics attempts the pick too (it is independent of the symbolic check), and fails it
    # for its own reason: the pear is not within reach at the user.
    assert [s["action"] for s in data["steps"]] == ["go(user)", "pick(green pear)"]
    assert data["physical"]["failure"] == "precondition" and data["physical"]["failed_step"] == 1
    assert [s["symbolic_ok"] for s in data["steps"]] == [True, False]
    assert data["physics_version"] == PHYSICS_VERSION


def test_text_output_has_both_verdicts_and_a_step_table(cando):
    code, out, _ = cando("run", SCENE, "--plan", ONE_ACTION)
    assert code == 0
    lines = out.splitlines()
    assert lines[0].startswith(SCENE) and ONE_ACTION in lines[0]
    assert "symbolic:   INVALID" in out and "physical:   FAILURE goal" in out
    assert "divergence: none" in out and "s simulated in" in out
    header = next(line for line in lines if line.startswith("#"))
    assert header.split() == ["#", "action", "symbolic", "physics", "agree", "sim", "s", "detail"]
    assert lines[-1].split()[:5] == ["0", ONE_ACTION, "ok", "ok", "yes"]


@pytest.mark.parametrize(
    ("argv", "named"),
    [
        ((SCENE, "--plan", "go(user), pick(green pear"), "pick(green"),  # unclosed parenthesis
        ((SCENE, "--plan", "go user"), "'go'"),
        (("builtin/no_such_scene", "--engine", "astar"), "no_such_scene"),
        ((SCENE, "--plan", ONE_ACTION, "--video", "run.avi"), "run.avi"),
        ((SCENE, "--plan", ONE_ACTION, "--video", "run.mp4", "--video-size", "big"), "big"),
        ((SCENE, "--plan", ONE_ACTION, "--video", "run.mp4", "--video-size", "481x360"), "481x360"),  # H.264: even
    ],
)
def test_input_errors_name_the_bad_token(cando, argv, named):
    code, out, err = cando("run", *argv)
    assert code == 2 and out == ""
    assert err.startswith("cando: error: ") and named in err


def test_a_plan_source_is_required_and_exclusive(cando):
    assert cando("run", SCENE)[0] == 2
    code, _, err = cando("run", SCENE, "--reference", "--engine", "astar")
    assert code == 2 and "not allowed with" in err


def test_reference_without_a_reference_plan(cando, release_env):
    code, _, err = cando("run", NO_REFERENCE, "--reference")
    assert code == 2 and NO_REFERENCE in err and "no reference plan" in err


def test_engine_without_a_plan(cando, release_env):
    code, _, err = cando("run", UNSOLVABLE, "--engine", "astar")
    assert code == 2 and UNSOLVABLE in err and "no plan" in err


@pytest.fixture
def gl():
    from cando_sim.render import backend

    if backend.configure().name is None:
        pytest.skip("no OpenGL backend for rendering here")


def test_video_is_a_readable_mp4_with_a_frame_per_40_ms(cando, gl, tmp_path):
    path = tmp_path / "clips" / "run.mp4"  # the folder is created
    code, out, err = cando("run", SCENE, "--plan", ONE_ACTION, "--video", str(path), "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["video"] == str(path) and data["last_frame"] == str(tmp_path / "clips" / "run.last.png")
    cap = cv2.VideoCapture(str(path))
    assert cap.isOpened()
    frames, shape = 0, None
    while True:
        ok, frame = cap.read()
        if not ok:
            break
        frames, shape = frames + 1, frame.shape
    cap.release()
    assert frames == data["video_frames"] == math.floor(data["sim_time_s"] * VIDEO_FPS + 1e-6) + 1
    assert shape == (360, 480, 3)  # the default size
    with av.open(str(path)) as container:  # H.264 in 4:2:0, what browsers play from a <video> element
        stream = container.streams.video[0]
        assert (stream.codec_context.name, stream.pix_fmt, stream.average_rate) == ("h264", "yuv420p", VIDEO_FPS)
    assert path.read_bytes()[:4096].find(b"moov") > 0  # +faststart: the index before the frames
    last = cv2.imread(data["last_frame"])
    assert last is not None and last.shape == (360, 480, 3) and last.std() > 0


_RUN_IN_A_FRESH_PROCESS = """
import json, sys
from cando_sim.catalog import load_scenes
from cando_sim.physics.runner import run_plan
scene = load_scenes("builtin").get(sys.argv[1])
result = run_plan(scene, sys.argv[2], seed=int(sys.argv[3]))
print(json.dumps([float.hex(q) for q in result.physical.final_qpos]))
"""


def test_same_scene_plan_and_seed_give_bit_identical_poses_across_processes():
    plan = "go(fruit bowl), pick(green pear), go(user), put(green pear), done()"
    argv = [sys.executable, "-c", _RUN_IN_A_FRESH_PROCESS, SCENE, plan, "3"]
    procs = [subprocess.Popen(argv, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]  # fmt: skip
    outs = []
    for p in procs:
        out, err = p.communicate(timeout=300)  # generous: a busy 2-core runner
        assert p.returncode == 0, err
        outs.append(json.loads(out.splitlines()[-1]))
    assert outs[0] and outs[0] == outs[1]
