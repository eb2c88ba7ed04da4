"""``cando_sim.render.video``'s H.264 helpers: an older ``mp4v`` recording is re-encoded so browsers play it."""

from __future__ import annotations

import cv2
import numpy as np

from cando_sim.render.video import copy_as_h264, is_h264


def _mp4v(path, frames: int = 12, size=(64, 48)) -> None:
    """A small MPEG-4 Part 2 file, as the recorder wrote before it wrote H.264."""
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), 25.0, size)
    for k in range(frames):
        writer.write(np.full((size[1], size[0], 3), 20 * k, np.uint8))
    writer.release()


def test_an_mp4v_video_is_copied_as_h264_with_every_frame(tmp_path):
    src, dst = tmp_path / "old.mp4", tmp_path / "report" / "media" / "old.mp4"
    _mp4v(src)
    assert not is_h264(src)
    copy_as_h264(src, dst)
    assert is_h264(dst)
    capture = cv2.VideoCapture(str(dst))
    frames = 0
    while capture.read()[0]:
        frames += 1
    capture.release()
    assert frames == 12


def test_an_h264_video_is_copied_as_it_is(tmp_path):
    src, mid, dst = tmp_path / "a.mp4", tmp_path / "b.mp4", tmp_path / "c.mp4"
    _mp4v(src)
    copy_as_h264(src, mid)
    copy_as_h264(mid, dst)
    assert dst.read_bytes() == mid.read_bytes()
