"""The docs site builds with ``mkdocs build --strict`` (a broken link, a missing page or a bad reference fails),
and the README stays a short front page."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
#: The README is a front page: what cando-sim is, the two commands, a quick start, links into docs/.
README_MAX_BYTES = 12 * 1024


def test_mkdocs_build_strict(tmp_path):
    site = tmp_path / "site"
    env = dict(os.environ, NO_MKDOCS_2_WARNING="1")  # Material's end-of-life banner, printed on every build
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(site)],
                          cwd=REPO, env=env, capture_output=True, text=True, timeout=600)  # fmt: skip
    assert done.returncode == 0, done.stderr[-4000:]
    assert "WARNING" not in done.stderr, done.stderr[-4000:]
    cli = (site / "reference" / "cli" / "index.html").read_text(encoding="utf-8")
    for command in ("cando scenes", "cando eval", "cando report", "cando data fetch"):  # generated from argparse
        assert f"<code>{command}</code>" in cli, command
    assert "examples:" in cli
    api = (site / "reference" / "python" / "index.html").read_text(encoding="utf-8")
    assert "cando_sim.evaluation.api.evaluate" in api and "ENV_ID" in api  # from the docstrings
    assert "PHYSICS_VERSION 4" in (site / "changelog" / "index.html").read_text(encoding="utf-8")
    assert (site / "figures" / "builtin_scenes.png").is_file()


def test_readme_is_short_and_links_into_the_docs():
    text = (REPO / "README.md").read_text(encoding="utf-8")
    assert len(text.encode()) <= README_MAX_BYTES
    assert "bash scripts/main.sh" in text and "bash scripts/test.sh" in text
    for target in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", text):
        if not target.startswith("http"):
            assert (REPO / target).exists(), target
