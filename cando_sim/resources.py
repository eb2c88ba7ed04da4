"""Where the files that ship with cando-sim live: ``scenes/`` and ``assets/``.

In a source checkout (and an editable install) they are the repository's own folders.
A wheel installs them as data files under ``<prefix>/share/cando-sim/``. (``CANDO_SCENES``
adds user scenes beside these: :mod:`cando_sim.user_scenes`.)
"""

from __future__ import annotations

import os
import sys
import sysconfig
from pathlib import Path

__all__ = ["scenes_dir", "assets_dir", "data_root"]

_SHARE = Path("share") / "cando-sim"


def data_root() -> Path:
    """The folder that holds ``scenes/`` and ``assets/``.

    Raises:
        FileNotFoundError: when neither a checkout nor an installed copy is found.
    """
    checkout = Path(__file__).resolve().parent.parent
    if (checkout / "scenes" / "schema.json").is_file():
        return checkout
    # <prefix>/lib/pythonX.Y/site-packages/cando_sim/resources.py -> <prefix>
    own_prefix = Path(__file__).resolve().parents[4]
    prefixes = [own_prefix, sysconfig.get_path("data"), sys.prefix, sys.base_prefix, os.path.expanduser("~/.local")]
    for prefix in prefixes:
        candidate = Path(prefix) / _SHARE
        if (candidate / "scenes" / "schema.json").is_file():
            return candidate
    raise FileNotFoundError(
        f"cannot find cando-sim's scenes/ and assets/: looked in {checkout} and in "
        f"{[str(Path(p) / _SHARE) for p in prefixes]}; reinstall the package"
    )


def scenes_dir() -> Path:
    """The folder of built-in scene files and of the scene schema."""
    return data_root() / "scenes"


def assets_dir() -> Path:
    """The folder of MJCF assets."""
    return data_root() / "assets"
