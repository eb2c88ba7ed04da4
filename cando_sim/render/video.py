"""Recording a plan's run as an MP4: an observer for :func:`cando_sim.physics.runner.run_plan`.

The recorder owns a :class:`~cando_sim.render.render.SceneRenderer` on the run's world. The
run steps its own physics; each time the observer is called, the recorder copies the
state that rendering reads (joint positions and velocities, mocap poses and geom colours,
which change when a spill is hidden) into the renderer's physics and renders the view.
Frames are spaced evenly in simulated time: when one call jumps over several frame times
(a long ``wait``), the frame is repeated, so the video's duration is the simulated time.

Usage::

    world = build_world(scene, seed=seed)
    with VideoRecorder(world, "run.mp4") as video:  # before run_plan compiles the world
        result = run_plan(scene, plan, seed=seed, world=world, observer=video)
"""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import mujoco
import numpy as np

from cando_sim.physics.world import World
from cando_sim.render.render import RenderSettings, SceneRenderer

__all__ = ["VideoRecorder", "DEFAULT_FPS", "DEFAULT_SIZE", "FOURCC"]

#: Frames per second of simulated time.
DEFAULT_FPS = 25
#: (width, height) of a video frame, pixels.
DEFAULT_SIZE = (480, 360)
#: The MP4 codec OpenCV's bundled FFmpeg writes without extra libraries.
FOURCC = "mp4v"
#: Simulated times accumulate rounding error (18.62 s arrives as 18.6199...); a frame time
#: this close is counted as reached, seconds.
_TIME_EPS_S = 1e-6


class VideoRecorder:
    """Writes one view of a world's run to an MP4, at ``fps`` frames per simulated second.

    Create it on a freshly built world *before* the run compiles that world (the view's
    camera and the lights are added to the world's MJCF), pass it as ``observer`` and
    close it afterwards (or use it as a context manager). The first frame shows the start
    state, before the run moves anything.

    Attributes:
        path: the MP4 file.
        last_frame_path: where the last frame is saved as PNG on :meth:`close`, or None.
        frames: frames written so far.
    """

    def __init__(
        self,
        world: World,
        path,
        *,
        size: tuple[int, int] = DEFAULT_SIZE,
        fps: int = DEFAULT_FPS,
        view: str = "overview",
        fast: bool = True,
        last_frame_path=None,
    ):
        """Opens the renderer and the file.

        Args:
            world: a freshly built world (the one the run will use).
            path: the MP4 to write; its folder is created.
            size: (width, height) of a frame, pixels.
            fps: frames per second of simulated time.
            view: a view token (``overview``, ``robot``, ``location:NAME``).
            fast: no shadows or anti-aliasing (several times faster on a software GL).
            last_frame_path: also save the last frame here as PNG, or None.

        Raises:
            cando_sim.render.backend.BackendError: when no OpenGL backend can render.
            OSError: when the file cannot be opened for writing.
        """
        self.path = Path(path)
        self.last_frame_path = Path(last_frame_path) if last_frame_path is not None else None
        self.fps = int(fps)
        self.frames = 0
        self._renderer = SceneRenderer(world, RenderSettings(views=(view,), size=size, fast=fast))
        self._view = self._renderer.views[0].name
        self._last: np.ndarray | None = None
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._writer = cv2.VideoWriter(str(self.path), cv2.VideoWriter_fourcc(*FOURCC), float(self.fps), tuple(size))
        if not self._writer.isOpened():
            self._renderer.close()
            raise OSError(f"could not open {self.path} for writing an MP4 ({FOURCC})")
        self._emit(self._render(), 1)  # the start state (the renderer's physics is at reset)

    def __enter__(self) -> VideoRecorder:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def duration_s(self) -> float:
        """Length of the video written so far, seconds."""
        return self.frames / self.fps

    def __call__(self, physics, sim_time_s: float) -> None:
        """The observer: writes the frames due by ``sim_time_s`` (simulated seconds since the start)."""
        due = math.floor(sim_time_s * self.fps + _TIME_EPS_S) + 1 - self.frames
        if due <= 0 or self._writer is None:
            return
        self._sync(physics)
        self._emit(self._render(), due)

    def _sync(self, physics) -> None:
        """Copies what rendering reads from the run's physics into the renderer's, then recomputes poses."""
        src_m, src_d = physics.model.ptr, physics.data.ptr
        dst_m, dst_d = self._renderer.model, self._renderer.data
        if (src_m.nq, src_m.ngeom, src_m.nmocap) != (dst_m.nq, dst_m.ngeom, dst_m.nmocap):
            raise ValueError(
                f"the observed physics (nq={src_m.nq}, ngeom={src_m.ngeom}) is not this recorder's world "
                f"(nq={dst_m.nq}, ngeom={dst_m.ngeom}); pass run_plan the world the recorder was made with"
            )
        np.copyto(dst_d.qpos, src_d.qpos)
        np.copyto(dst_d.qvel, src_d.qvel)
        if src_m.nmocap:
            np.copyto(dst_d.mocap_pos, src_d.mocap_pos)
            np.copyto(dst_d.mocap_quat, src_d.mocap_quat)
        np.copyto(dst_m.geom_rgba, src_m.geom_rgba)
        dst_d.time = src_d.time
        mujoco.mj_forward(dst_m, dst_d)

    def _render(self) -> np.ndarray:
        return self._renderer.rgb(self._view)

    def _emit(self, rgb: np.ndarray, count: int) -> None:
        bgr = np.ascontiguousarray(rgb[..., ::-1])  # OpenCV writes BGR
        for _ in range(count):
            self._writer.write(bgr)
        self.frames += count
        self._last = bgr

    def close(self) -> None:
        """Finishes the file, saves the last frame (if asked) and frees the renderer; safe to call twice."""
        if self._writer is not None:
            self._writer.release()
            self._writer = None
            if self.last_frame_path is not None and self._last is not None:
                if not cv2.imwrite(str(self.last_frame_path), self._last):
                    raise OSError(f"could not write {self.last_frame_path}")
        self._renderer.close()
