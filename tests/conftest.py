"""Shared fixtures. Release tests read the mirror in ../shared/cando-data (never committed)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from cando_sim.builtin import load_builtin
from cando_sim.release import load_release

REPO = Path(__file__).resolve().parents[1]
DATA = Path(os.environ.get("CANDO_DATA") or REPO.parent / "shared" / "cando-data")


@pytest.fixture(scope="session")
def data_dir() -> Path:
    if not (DATA / "data_samples" / "index.html").is_file():
        pytest.skip(f"the Can-Do mirror is not at {DATA}; set CANDO_DATA")
    return DATA


@pytest.fixture(scope="session")
def release(data_dir):
    return load_release(data_dir)


@pytest.fixture(scope="session")
def release_by_id(release):
    return {s.id: s for s in release.scenes}


@pytest.fixture(scope="session")
def builtin():
    return load_builtin()


@pytest.fixture
def cando(capsys):
    """Runs ``cando`` in-process: ``cando(*argv) -> (exit code, stdout, stderr)``."""
    from cando_sim.cli import main

    def run(*argv):
        code = main([str(a) for a in argv])
        out, err = capsys.readouterr()
        return code, out, err

    return run
