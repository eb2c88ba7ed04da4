"""Recording a plan's run as an H.264 MP4: an observer for :func:`cando_sim.physics.runner.run_plan`.

The recorder owns a :class:`~cando_sim.render.render.SceneRenderer` on the run's world. The
run steps its own physics; each time the observer is called, the recorder copies the
state that rendering reads (joint positions and velocities, mocap poses and geom colours,
which change when a spill is hidden) into the renderer's physics and renders the view.
Frames are spaced evenly in simulated time: when one call jumps over several frame times
(a long ``wait``), the frame is repeated, so the video's duration is the simulated time.
The file is H.264 (``yuv420p``, ``+faststart``) written by PyAV's bundled FFmpeg, which is
what browsers play from a ``<video>`` element.

Usage::

    world = build_world(scene, seed=seed)
    with VideoRecorder(world, "run.mp4") as video:  # before run_plan compiles the world
        result = run_plan(scene, plan, seed=seed, world=world, observer=video)
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import av
import cv2
import mujoco
import numpy as np

from cando_sim.physics.world import World
from cando_sim.render.render import RenderSettings, SceneRenderer

__all__ = [
    "VideoRecorder",
    "DEFAULT_FPS",
    "DEFAULT_SIZE",
    "CODEC",
    "PIXEL_FORMAT",
    "is_h264",
    "copy_as_h264",
    "save_first_frame",
]

#: Frames per second of simulated time.
DEFAULT_FPS = 25
#: (width, height) of a video frame, pixels.
DEFAULT_SIZE = (480, 360)
#: The encoder: H.264 (x264, bundled in PyAV's wheels), the codec every browser plays in MP4.
CODEC = "libx264"
#: 4:2:0 chroma, the only H.264 profile browsers decode (it needs even frame sides).
PIXEL_FORMAT = "yuv420p"
#: x264 settings: constant quality 23 (its default; renders compress well) and a fast preset,
#: so encoding stays a small part of rendering.
_X264_OPTIONS = {"crf": "23", "preset": "veryfast"}
#: The moov atom first, so a browser starts playing before the whole file has loaded.
_CONTAINER_OPTIONS = {"movflags": "+faststart"}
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
            size: (width, height) of a frame, pixels; both even (H.264's 4:2:0 chroma).
            fps: frames per second of simulated time.
            view: a view token (``overview``, ``robot``, ``location:NAME``).
            fast: no shadows or anti-aliasing (several times faster on a software GL).
            last_frame_path: also save the last frame here as PNG, or None.

        Raises:
            cando_sim.render.backend.BackendError: when no OpenGL backend can render.
            ValueError: when a side of ``size`` is odd.
            OSError: when the file cannot be opened for writing.
        """
        width, height = (int(x) for x in size)
        if width % 2 or height % 2:
            raise ValueError(f"video size {width}x{height}: H.264 needs even sides (e.g. {width + width % 2}x"
                             f"{height + height % 2})")  # fmt: skip
        self.path = Path(path)
        self.last_frame_path = Path(last_frame_path) if last_frame_path is not None else None
        self.fps = int(fps)
        self.frames = 0
        self._renderer = SceneRenderer(world, RenderSettings(views=(view,), size=size, fast=fast))
        self._view = self._renderer.views[0].name
        self._last: np.ndarray | None = None
        self.path.parent.mkdir(parents=True, exist_ok=True)
        try:
            self._writer = av.open(str(self.path), mode="w", format="mp4", options=_CONTAINER_OPTIONS)
        except OSError as err:  # av.error.FileNotFoundError, PermissionError, ... are OSErrors
            self._renderer.close()
            raise OSError(f"could not open {self.path} for writing an MP4: {err}") from None
        self._stream = self._writer.add_stream(CODEC, rate=self.fps, options=_X264_OPTIONS)
        self._stream.width, self._stream.height, self._stream.pix_fmt = width, height, PIXEL_FORMAT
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
        frame = av.VideoFrame.from_ndarray(np.ascontiguousarray(rgb), format="rgb24")
        for _ in range(count):
            frame.pts = self.frames  # one tick of the stream's 1/fps time base per frame
            self._writer.mux(self._stream.encode(frame))
            self.frames += 1
        self._last = rgb

    def close(self) -> None:
        """Finishes the file, saves the last frame (if asked) and frees the renderer; safe to call twice."""
        if self._writer is not None:
            self._writer.mux(self._stream.encode(None))  # flush the encoder's delayed frames
            self._writer.close()
            self._writer = None
            if self.last_frame_path is not None and self._last is not None:
                if not cv2.imwrite(str(self.last_frame_path), np.ascontiguousarray(self._last[..., ::-1])):
                    raise OSError(f"could not write {self.last_frame_path}")
        self._renderer.close()


def is_h264(path) -> bool:
    """Whether the first video stream of ``path`` is H.264 (what browsers play)."""
    with av.open(str(path)) as container:
        return bool(container.streams.video) and container.streams.video[0].codec_context.name == "h264"


def copy_as_h264(src, dst) -> None:
    """Copies the video ``src`` to ``dst`` as an H.264 MP4, re-encoding it when it is another codec.

    A video recorded before the recorder wrote H.264 (MPEG-4 Part 2, ``mp4v``) plays in no
    browser; the report copies videos through here so every one it links plays.

    Args:
        src: an existing video file, any codec FFmpeg decodes.
        dst: the MP4 to write; its folder is created.
    """
    src, dst = Path(src), Path(dst)
    dst.parent.mkdir(parents=True, exist_ok=True)
    if is_h264(src):
        shutil.copy2(src, dst)
        return
    with av.open(str(src)) as source, av.open(str(dst), mode="w", format="mp4", options=_CONTAINER_OPTIONS) as sink:
        video = source.streams.video[0]
        rate = video.average_rate or DEFAULT_FPS
        stream = sink.add_stream(CODEC, rate=rate, options=_X264_OPTIONS)
        stream.width, stream.height = video.width - video.width % 2, video.height - video.height % 2
        stream.pix_fmt = PIXEL_FORMAT
        for k, frame in enumerate(source.decode(video)):
            out = frame.reformat(width=stream.width, height=stream.height, format=PIXEL_FORMAT)
            out.pts = k
            sink.mux(stream.encode(out))
        sink.mux(stream.encode(None))


def save_first_frame(src, dst) -> None:
    """Saves the first frame of the video ``src`` as the PNG ``dst`` (a ``<video>`` element's poster).

    Raises:
        OSError: when ``dst`` cannot be written.
    """
    with av.open(str(src)) as container:
        frame = next(container.decode(video=0)).to_ndarray(format="bgr24")
    if not cv2.imwrite(str(dst), frame):
        raise OSError(f"could not write {dst}")
