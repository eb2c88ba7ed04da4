"""A plain (non-editable) install must still find scenes/ and assets/."""

import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def test_wheel_install_finds_scenes_and_assets(tmp_path):
    wheels = tmp_path / "wheels"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "-w", str(wheels), str(REPO)],
        check=True,
        cwd=tmp_path,
    )
    (wheel,) = wheels.glob("cando_sim-*.whl")
    prefix = tmp_path / "prefix"
    subprocess.run(
        # --ignore-installed: never uninstall the editable install of the running environment.
        [
            sys.executable,
            "-m",
            "pip",
            "install",
            "--quiet",
            "--no-deps",
            "--ignore-installed",
            "--prefix",
            str(prefix),
            str(wheel),
        ],  # fmt: skip
        check=True,
    )
    (site,) = prefix.glob("lib/python*/site-packages")
    env = dict(os.environ, PYTHONPATH=str(site))
    env.pop("CANDO_SCENES", None)
    probe = (
        "import cando_sim, cando_sim.resources as r, cando_sim.builtin as b;"
        "print(cando_sim.__file__); print(r.scenes_dir()); print(r.assets_dir());"
        "print(len(b.load_builtin().scenes));"
        "import cando_sim.physics.catalog as c; print(c.default_catalog().lookup('cola can').fallback)"
    )
    out = subprocess.run(
        [sys.executable, "-c", probe], env=env, cwd=tmp_path, check=True, capture_output=True, text=True
    ).stdout.split("\n")
    assert out[0].startswith(str(prefix)), out  # the installed copy, not the checkout
    assert Path(out[1]) == prefix / "share" / "cando-sim" / "scenes"
    assert (Path(out[2]) / "README.md").is_file()
    assert int(out[3]) >= 30
    assert out[4] == "False"  # the physical catalogue ships in the wheel
    # The console script works from the install too.
    cli = subprocess.run(
        [str(prefix / "bin" / "cando"), "scenes", "--source", "builtin", "--json"],
        env=env, cwd=tmp_path, capture_output=True, text=True,
    )  # fmt: skip
    assert cli.returncode == 0, cli.stderr
    assert '"builtin/spill_cleanup"' in cli.stdout
