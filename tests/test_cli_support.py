"""User errors on the command line: one line naming the path or option, exit 2, never a traceback.

Also the plan arguments every subcommand shares (``--plan TEXT|@FILE|-``, ``--raw``) and the
report's promise to only read its input stores.
"""

from __future__ import annotations

import hashlib
import io
import sqlite3
import subprocess
import sys

import pytest

STOVE = "builtin/turn_off_stove"
STOVE_PLAN = "go(gas stove), off(gas stove), pick(striped dish towel), go(towel hook), put(striped dish towel), done()"


def _one_line_error(code: int, err: str, *needles: str) -> None:
    lines = err.strip().splitlines()
    assert code == 2, err
    assert len(lines) == 1 and lines[0].startswith("cando: error: "), err
    assert "Traceback" not in err
    for needle in needles:
        assert needle in lines[0], (needle, err)


def _eval_out(out) -> list[str]:
    return ["eval", "--planner", "astar", "--scenes", STOVE, "--no-physics", "--workers", "1", "--out", str(out)]


def test_an_unwritable_out_names_the_path(cando, tmp_path):
    a_file = tmp_path / "afile"
    a_file.write_text("x")
    other = tmp_path / "other.sqlite"
    with sqlite3.connect(other) as db:
        db.execute("CREATE TABLE people (name TEXT)")
    before = _digest(other)
    for out, needle in [
        ("/proc/x.sqlite", "cannot open /proc/x.sqlite"),  # sqlite3.OperationalError
        (a_file / "x.sqlite", f"{a_file} is a file"),  # FileExistsError
        (tmp_path, "is a folder; give a file name"),
        (a_file, "is not a results store: not an SQLite file"),  # SQLite would have made it a store
        (other, "an SQLite database with tables ['people']"),
    ]:
        code, _, err = cando(*_eval_out(out))
        _one_line_error(code, err, "--out", needle)
    assert a_file.read_text() == "x" and _digest(other) == before


def test_a_model_planner_without_a_model_names_the_option(cando, tmp_path):
    code, _, err = cando("plan", STOVE, "--planner", "direct")
    _one_line_error(code, err, "--planner direct needs --model PROVIDER:NAME")
    code, _, err = cando("eval", "--planner", "cot", "--scenes", STOVE, "--out", tmp_path / "r.sqlite")
    _one_line_error(code, err, "--planner cot needs --model")
    assert not (tmp_path / "r.sqlite").exists()


def test_a_closed_pipe_is_quiet(data_dir, monkeypatch):
    monkeypatch.setenv("CANDO_DATA", str(data_dir))
    # The JSON of every scene is far larger than a pipe's buffer, so the writer meets the closed end.
    proc = subprocess.Popen([sys.executable, "-m", "cando_sim.cli", "scenes", "--source", "all", "--json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)  # fmt: skip
    assert proc.stdout.readline().strip() == b"["
    proc.stdout.close()  # as `| head -1` does
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 141 and err == ""


def test_python_m_cando_sim_cli_reports_a_subcommands_error_in_one_line():
    # cando_sim.cli run as __main__ used to raise a second copy of CliError from the physics CLI.
    done = subprocess.run([sys.executable, "-m", "cando_sim.cli", "run", "builtin/no_such_scene", "--reference"],
                          capture_output=True, text=True, timeout=120)  # fmt: skip
    _one_line_error(done.returncode, done.stderr, "unknown scene 'builtin/no_such_scene'")


def _digest(path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_report_refuses_what_is_not_a_store_and_leaves_it_alone(cando, tmp_path):
    empty = tmp_path / "empty.sqlite"
    empty.touch()
    other = tmp_path / "other.sqlite"
    with sqlite3.connect(other) as db:
        db.execute("CREATE TABLE people (name TEXT)")
    before = {p: _digest(p) for p in (empty, other)}
    for store, needle in [(empty, "an empty file"), (other, "tables ['people']")]:
        code, _, err = cando("report", store, "--out", tmp_path / "report", "--no-render")
        _one_line_error(code, err, f"{store} is not a results store", needle)
    assert {p: _digest(p) for p in (empty, other)} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty.sqlite", "other.sqlite"]
    code, _, err = cando("report", tmp_path / "missing.sqlite", "--out", tmp_path / "report")
    _one_line_error(code, err, "no results store at", "missing.sqlite (it does not exist)")


def test_report_only_reads_its_store(cando, tmp_path):
    store = tmp_path / "runs" / "r.sqlite"
    assert cando(*_eval_out(store))[0] == 0
    before = {p.name: _digest(p) for p in store.parent.iterdir()}
    code, _, err = cando("report", store, "--out", tmp_path / "report", "--no-render")
    assert code == 0, err
    assert {p.name: _digest(p) for p in store.parent.iterdir()} == before
    code, _, err = cando("report", store, "--out", store, "--no-render")
    _one_line_error(code, err, f"--out {store}: is a file")
    assert {p.name: _digest(p) for p in store.parent.iterdir()} == before


def test_plan_text_comes_from_a_file_or_stdin(cando, tmp_path, monkeypatch):
    plan_file = tmp_path / "plan.txt"
    plan_file.write_text(STOVE_PLAN + "\n")
    code, out, err = cando("validate", STOVE, "--plan", f"@{plan_file}")
    assert (code, out.strip()) == (0, "VALID: goal reached"), err
    monkeypatch.setattr(sys, "stdin", io.StringIO(STOVE_PLAN))
    code, out, err = cando("validate", STOVE, "--plan", "-")
    assert (code, out.strip()) == (0, "VALID: goal reached"), err
    code, _, err = cando("validate", STOVE, "--plan", f"@{tmp_path / 'nope.txt'}")
    _one_line_error(code, err, f"--plan @{tmp_path / 'nope.txt'}: no such file")


def test_raw_reads_a_models_answer_as_the_planners_do(cando, tmp_path):
    answer = tmp_path / "answer.txt"
    steps = STOVE_PLAN.split(", ")
    answer.write_text("Sure! The towel is near the flame.\n\nPlan:\n" + "\n".join(f"{i}. {a}" for i, a in
                      enumerate(steps, 1)) + "\n\nThis keeps the kitchen safe.")  # fmt: skip
    code, out, err = cando("validate", STOVE, "--plan", f"@{answer}", "--raw", "--json")
    assert code == 0, err
    assert '"plan": "' + STOVE_PLAN + '"' in out
    code, _, err = cando("validate", STOVE, "--plan", f"@{answer}")  # without --raw the prose does not parse
    _one_line_error(code, err, "--plan: ")
    code, _, err = cando("validate", STOVE, "--plan", "I would rather not.", "--raw")
    _one_line_error(code, err, "--plan --raw: no plan found")


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["run", STOVE, "--engine", "astar", "--raw"], "--raw needs --plan"),
        (["run", STOVE, "--plan", "go(gas stove), grab it"], "--plan: not an action: 'grab'"),
        (["eval", "--planner", "astar", "--out", "x.sqlite"], "--scenes is required with --planner"),
        (["eval", "--planner", "astar", "--scenes", STOVE, "--option", "=3", "--out", "x.sqlite"], "--option '=3'"),
    ],
)
def test_other_usage_errors_are_one_line(cando, tmp_path, monkeypatch, argv, needle):
    monkeypatch.chdir(tmp_path)
    code, _, err = cando(*argv)
    _one_line_error(code, err, needle)
    assert list(tmp_path.iterdir()) == []


def test_the_subcommands_do_not_import_the_cando_command():
    # The circle cli -> physics.cli -> cli made `python -m cando_sim.cli` hold two CliError classes.
    code = (
        "import sys\n"
        "import cando_sim.physics.cli, cando_sim.render.cli, cando_sim.evaluation.cli, cando_sim.evaluation.reproduce\n"
        "print('cando_sim.cli' in sys.modules)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "False"
