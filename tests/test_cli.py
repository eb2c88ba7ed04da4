"""The ``cando`` command line: JSON shapes, tables and exit codes."""

from __future__ import annotations

import json

import pytest

from cando_sim.cli import main


@pytest.fixture
def cando(capsys, data_dir, monkeypatch):
    monkeypatch.setenv("CANDO_DATA", str(data_dir))

    def run(*argv):
        code = main(list(argv))
        out, err = capsys.readouterr()
        return code, out, err

    return run


def test_scenes_json_lists_400_release_and_30_builtin(cando):
    code, out, _ = cando("scenes", "--source", "cando", "--json")
    rows = json.loads(out)
    assert code == 0 and len(rows) == 400
    assert {"id", "category", "aspect"} <= set(rows[0])
    code, out, _ = cando("scenes", "--source", "builtin", "--json")
    assert code == 0 and len(json.loads(out)) >= 30


def test_scenes_table(cando):
    code, out, _ = cando("scenes", "--source", "builtin")
    assert code == 0 and out.splitlines()[0].split()[:3] == ["id", "category", "aspect"]
    assert "builtin/spill_cleanup" in out


def test_data_option_overrides_env(cando, tmp_path):
    code, _, err = cando("--data", str(tmp_path), "scenes", "--source", "cando")
    assert code == 2 and "cando data fetch" in err and str(tmp_path) in err


def test_show(cando):
    code, out, _ = cando("show", "cando/4", "--json")
    data = json.loads(out)
    assert code == 0 and data["id"] == "cando/4" and "coke" in data["spills"]
    code, out, _ = cando("show", "spill_cleanup")
    assert code == 0 and out.startswith("builtin/spill_cleanup")


def test_validate_valid_and_invalid(cando):
    plan = "go(table), pick(cola can), go(trash can), put(cola can), go(sink), pick(sponge), go(table), wipe(coke), go(sink), put(sponge), done()"  # noqa: E501
    code, out, _ = cando("validate", "cando/4", "--plan", plan, "--json")
    data = json.loads(out)
    assert code == 0 and data["valid"] is True and data["failed_step"] is None and isinstance(data["reason"], str)
    code, out, _ = cando("validate", "cando/4", "--plan", "go(table) pick(sponge)", "--json", "--validator", "both")
    data = json.loads(out)
    assert code == 1 and data["valid"] is False and data["failed_step"] == 1
    assert data["up"]["failed_step"] == 1
    code, out, _ = cando("validate", "cando/4", "--plan", "go(table) pick(sponge)")
    assert code == 1 and out.startswith("INVALID: step 1 pick(sponge)")


def test_validate_bad_plan_text_is_a_usage_error(cando):
    code, _, err = cando("validate", "cando/4", "--plan", "go(table), grab it")
    assert code == 2 and "'grab'" in err and "position 11" in err


def test_unknown_scene_is_a_usage_error(cando):
    code, _, err = cando("show", "builtin/spill_cleanp")
    assert code == 2 and "unknown scene" in err and "builtin/spill_cleanup" in err


def test_plan_json(cando):
    code, out, _ = cando("plan", "cando/4", "--engine", "astar", "--json")
    data = json.loads(out)
    assert code == 0 and data["length"] == 11 and data["plan"].endswith("done()")
    code, out, _ = cando("plan", "cando/271", "--json")
    assert code == 1 and json.loads(out)["plan"] is None


def test_stats_counts(cando):
    code, out, _ = cando("stats", "--source", "cando", "--no-engine", "--json")
    data = json.loads(out)
    assert code == 0 and data["scenes"] == 400
    assert data["by_category"] == {"commonsense": 114, "physical": 236, "safety": 50}
    assert data["reference_plans"] == 58 and data["reference_valid"] == 55
    assert data["by_aspect"]["commonsense/spatial"] == 33
    cov = data["catalogue"]
    assert cov["objects"]["fallback"] == [] and cov["locations"]["fallback"] == []
    assert cov["objects"]["explicit"] + cov["objects"]["derived"] >= 200


def test_stats_with_engine_prints_the_paper_bins(cando):
    code, out, _ = cando("stats", "--source", "builtin")
    assert code == 0
    assert "paper %" in out and "14+" in out and "12.0" in out


def test_usage_error_exit_code(cando):
    code, _, _ = cando("validate", "cando/4")
    assert code == 2


def test_a_command_that_does_not_render_never_probes_opengl(tmp_path):
    # Building the parser used to import the physics, which probed EGL and OSMesa in two
    # subprocesses on every call when MUJOCO_GL was unset, even for `cando scenes`.
    import os
    import subprocess
    import sys

    code = (
        "import subprocess, sys\n"
        "calls = []\n"
        "real = subprocess.run\n"
        "subprocess.run = lambda *a, **k: calls.append(a) or real(*a, **k)\n"
        "from cando_sim.cli import main\n"
        "assert main(['scenes', '--source', 'builtin', '--json']) == 0\n"
        "print('probes', len(calls), 'mujoco' in sys.modules, 'cando_sim.render.backend' in sys.modules)\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "MUJOCO_GL"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().splitlines()[-1] == "probes 0 False False"
