"""Choosing MuJoCo's OpenGL backend for headless rendering.

MuJoCo reads ``MUJOCO_GL`` once, when ``mujoco`` is first imported: ``mujoco/__init__``
imports ``mujoco.rendering.classic.gl_context``, which picks and imports the backend
module (``mujoco.egl``, ``mujoco.osmesa`` or ``mujoco.glfw``) from the environment at that
moment, and that module fixes PyOpenGL's platform for the rest of the process.
``dm_control._render`` does the same when ``dm_control.mjcf`` is imported. So the choice
has to be made before anything imports ``mujoco`` or ``dm_control``, and it cannot be
undone in the same process. :func:`configure` runs before the renderer's modules import
MuJoCo, for that reason.

The rules:
  * a ``MUJOCO_GL`` the user set is never changed; if it cannot render, the error names it;
  * otherwise ``egl``, then ``osmesa`` is tried, each in a short subprocess that creates a
    real context (a failed backend cannot be unloaded from this process), and the first
    that works is put in ``os.environ``, where MuJoCo and child processes find it;
  * if ``mujoco`` was already imported with ``MUJOCO_GL`` unset (it then chose GLFW, which
    needs a display), :func:`activate` points MuJoCo's renderer at the probed backend's
    context class instead; this works as long as PyOpenGL has not been loaded for another
    platform (MuJoCo's GLFW path does not load it);
  * if none works, rendering fails with an error that says what to install.

Nothing here raises at import time: processes that never render are not affected.
"""

from __future__ import annotations

import dataclasses
import importlib
import os
import subprocess
import sys
from collections.abc import Callable, Sequence

__all__ = ["Backend", "BackendError", "CANDIDATES", "activate", "configure", "current", "probe", "require"]

#: Headless backends tried in order when the user has not set ``MUJOCO_GL``.
CANDIDATES = ("egl", "osmesa")
#: What provides each backend on Debian and Ubuntu.
INSTALL_HINTS = {
    "egl": "apt-get install libegl1 libgl1-mesa-dri",
    "osmesa": "apt-get install libosmesa6",
}
#: A probe that takes longer than this is counted as failed, seconds (a cold start with
#: Mesa's software rasteriser takes about one second).
PROBE_TIMEOUT_S = 60.0

# Creating the GL context alone is not enough: MjrContext loads the GL functions too.
_PROBE_CODE = """
import mujoco
ctx = mujoco.GLContext(16, 16)
ctx.make_current()
mujoco.MjrContext(mujoco.MjModel.from_xml_string("<mujoco/>"), mujoco.mjtFontScale.mjFONTSCALE_100)
ctx.free()
"""


class BackendError(RuntimeError):
    """No OpenGL backend can render; the message says which were tried and what to do."""


@dataclasses.dataclass(frozen=True)
class Backend:
    """The OpenGL backend in effect for this process.

    Attributes:
        name: the ``MUJOCO_GL`` value MuJoCo uses (``egl``, ``osmesa``, ...), ``""`` for
            MuJoCo's own default (GLFW), or None when no backend works.
        source: ``user`` (set in the environment), ``probed`` (chosen here before MuJoCo
            was imported), ``late`` (chosen here after MuJoCo was imported with
            ``MUJOCO_GL`` unset; see :func:`activate`) or ``none`` (nothing works).
        failures: ``(backend, why)`` for each candidate that did not work.
    """

    name: str | None
    source: str
    failures: tuple[tuple[str, str], ...] = ()

    def error(self, detail: str | None = None) -> BackendError:
        """The error to raise when this backend cannot render (``detail``: what failed)."""
        what = f": {detail.rstrip('.')}" if detail else ""
        if self.source == "user":
            hint = INSTALL_HINTS.get(self.name or "", "")
            return BackendError(
                f"MUJOCO_GL={self.name!r} (set in your environment) cannot render{what}. "
                + (f"Install it ({hint}), or unset" if hint else "Set a working backend, or unset")
                + f" MUJOCO_GL to let cando-sim choose between {', '.join(CANDIDATES)}"
            )
        if self.name is not None:
            late = " (MuJoCo was imported first with MUJOCO_GL unset)" if self.source == "late" else ""
            return BackendError(
                f"MUJOCO_GL={self.name!r}, chosen by cando-sim after a successful probe{late}, failed here{what}. "
                "Set MUJOCO_GL yourself before starting Python, or import cando_sim.render before mujoco"
            )
        tried = "; ".join(f"{name}: {why}" for name, why in self.failures) or "nothing to try"
        installs = " or ".join(f"`{INSTALL_HINTS[c]}`" for c in CANDIDATES if c in INSTALL_HINTS)
        return BackendError(
            f"no headless OpenGL backend works ({tried}){what}. "
            f"Install one: {installs}; or set MUJOCO_GL to a backend that works here"
        )


_current: Backend | None = None
#: Set beside MUJOCO_GL when cando-sim chose it, so that child processes know it was probed.
_CHOSEN_VAR = "CANDO_SIM_MUJOCO_GL"


def probe(name: str, *, timeout_s: float = PROBE_TIMEOUT_S) -> str | None:
    """Tries a backend in a fresh interpreter.

    Returns:
        None if it rendered, else a one-line reason.
    """
    env = dict(os.environ, MUJOCO_GL=name)
    try:
        done = subprocess.run(
            [sys.executable, "-c", _PROBE_CODE], env=env, capture_output=True, text=True, timeout=timeout_s
        )
    except subprocess.TimeoutExpired:
        return f"timed out after {timeout_s:.0f} s"
    if done.returncode == 0:
        return None
    lines = [line.strip() for line in done.stderr.splitlines() if line.strip()]
    return lines[-1] if lines else f"exit code {done.returncode}"


def configure(
    *,
    candidates: Sequence[str] = CANDIDATES,
    probe: Callable[[str], str | None] = probe,
    refresh: bool = False,
) -> Backend:
    """Chooses the backend once per process (see the module docstring) and returns it.

    Args:
        candidates: backends to try when ``MUJOCO_GL`` is unset, in order.
        probe: ``f(name) -> None or why it failed``; tests pass a fake.
        refresh: decide again (tests only: MuJoCo keeps the first choice it imported with).
    """
    global _current
    if _current is not None and not refresh:
        return _current
    user = os.environ.get("MUJOCO_GL")
    if user is not None and os.environ.get(_CHOSEN_VAR) != user:
        _current = Backend(name=user.strip().lower(), source="user")
        return _current
    if user is not None:
        # A parent process chose it (and probed it) for us.
        _current = Backend(name=user, source="probed" if "mujoco" not in sys.modules else "late")
        return _current
    source = "late" if "mujoco" in sys.modules else "probed"
    failures = []
    for name in candidates:
        why = probe(name)
        if why is None:
            os.environ["MUJOCO_GL"] = os.environ[_CHOSEN_VAR] = name
            _current = Backend(name=name, source=source, failures=tuple(failures))
            return _current
        failures.append((name, why))
    _current = Backend(name=None, source="none", failures=tuple(failures))
    return _current


def current() -> Backend:
    """The backend chosen by :func:`configure` (configuring now if it has not run)."""
    return _current if _current is not None else configure()


def require() -> Backend:
    """The backend in effect.

    Raises:
        BackendError: when no candidate works, saying what to install.
    """
    backend = current()
    if backend.name is None:
        raise backend.error()
    return backend


def activate() -> Backend:
    """Makes sure MuJoCo's renderer will use the chosen backend; call before creating one.

    Raises:
        BackendError: when no backend works, or a late choice cannot be put in place.
    """
    backend = require()
    if backend.source != "late":
        return backend
    from mujoco.rendering.classic import gl_context

    module_name = f"mujoco.{backend.name}"
    if getattr(gl_context, "GLContext", None).__module__ == module_name:
        return backend
    try:
        module = importlib.import_module(module_name)  # sets PYOPENGL_PLATFORM if it is still free
    except (ImportError, AttributeError, RuntimeError) as err:
        raise backend.error(f"{type(err).__name__}: {err}") from err
    # MuJoCo's Renderer looks this class up each time it creates a context.
    gl_context.GLContext = module.GLContext
    return backend
