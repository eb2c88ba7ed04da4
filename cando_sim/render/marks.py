"""Set-of-marks images: every visible object and location named at its projected position.

Labels are drawn with OpenCV on a copy of the RGB image. Object labels are dark on white,
location labels white on dark blue, so the two read apart. A label that would cover an
earlier one is moved up or down until it is free.
"""

from __future__ import annotations

import colorsys

import cv2
import numpy as np

__all__ = ["draw_marks", "palette"]

#: An entity needs this many visible pixels to be labelled at its anchor.
MIN_VISIBLE_PX = 6
#: An entity whose anchor is hidden is labelled at the middle of what is visible only if that
#: is at least this fraction of the image (a shelf seen through a gap is not worth a label).
MIN_RELABEL_FRACTION = 0.002
_FONT = cv2.FONT_HERSHEY_SIMPLEX
_STYLE = {  # kind -> (text colour, box colour), RGB
    "object": ((20, 20, 20), (255, 255, 255)),
    "location": ((255, 255, 255), (30, 60, 140)),
    "fixture": ((255, 255, 255), (90, 90, 110)),
}


def palette(n: int) -> np.ndarray:
    """``n`` distinct RGB colours (uint8); colour 0 is black for the background."""
    out = np.zeros((max(n, 1), 3), dtype=np.uint8)
    for k in range(1, n):
        hue = (k * 0.618033988749895) % 1.0  # golden-ratio steps keep neighbours apart
        r, g, b = colorsys.hsv_to_rgb(hue, 0.65 + 0.35 * (k % 2), 0.95 - 0.25 * (k % 3 == 0))
        out[k] = (int(r * 255), int(g * 255), int(b * 255))
    return out


def _shows(seg: np.ndarray, eid: int, u: float, v: float, radius: int = 2) -> bool:
    """Whether the entity is visible at or right next to pixel (u, v)."""
    h, w = seg.shape
    if not (0 <= u < w and 0 <= v < h):
        return False
    x, y = int(u), int(v)
    return bool(np.any(seg[max(0, y - radius) : y + radius + 1, max(0, x - radius) : x + radius + 1] == eid))


def _overlaps(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def draw_marks(rgb: np.ndarray, seg: np.ndarray, marks: list[tuple[str, str, int, tuple[float, float]]]) -> np.ndarray:
    """Labels entities on a copy of ``rgb``.

    Args:
        rgb: (H, W, 3) uint8 RGB image.
        seg: (H, W) entity ids of the same view.
        marks: ``(name, kind, entity id, (u, v))`` per entity; objects first reads best,
            since later labels give way to earlier ones.

    Returns:
        The labelled RGB image.
    """
    out = np.ascontiguousarray(rgb.copy())
    h, w = seg.shape
    scale = max(0.33, min(w, h) / 960)
    thick = 1
    pad = max(2, round(3 * scale))
    counts = np.bincount(seg.ravel(), minlength=max((m[2] for m in marks), default=0) + 1)
    placed: list[tuple[int, int, int, int]] = []
    for name, kind, eid, (u, v) in marks:
        if eid >= len(counts) or counts[eid] < MIN_VISIBLE_PX:
            continue
        if not _shows(seg, eid, u, v):
            # The anchor is off-screen or hidden: label the visible part's middle, if it is big enough.
            if counts[eid] < MIN_RELABEL_FRACTION * h * w:
                continue
            ys, xs = np.nonzero(seg == eid)
            k = np.argmin((xs - xs.mean()) ** 2 + (ys - ys.mean()) ** 2)
            u, v = float(xs[k]) + 0.5, float(ys[k]) + 0.5
        fg, bg = _STYLE.get(kind, _STYLE["object"])
        (tw, th), base = cv2.getTextSize(name, _FONT, scale, thick)
        bw, bh = tw + 2 * pad, th + base + 2 * pad
        x0 = int(np.clip(u - bw / 2, 0, max(w - bw, 0)))
        y_pref = int(v - bh - 4)
        box = None
        for step in (0, -1, 1, -2, 2, -3, 3, 4):
            y0 = int(np.clip(y_pref + step * (bh + 1), 0, max(h - bh, 0)))
            cand = (x0, y0, x0 + bw, y0 + bh)
            if not any(_overlaps(cand, p) for p in placed):
                box = cand
                break
        box = box or (x0, int(np.clip(y_pref, 0, max(h - bh, 0))), x0 + bw, int(np.clip(y_pref, 0, h)) + bh)
        placed.append(box)
        cv2.circle(out, (int(u), int(v)), max(2, pad), bg, -1, cv2.LINE_AA)
        cv2.circle(out, (int(u), int(v)), max(2, pad), fg, 1, cv2.LINE_AA)
        cv2.rectangle(out, box[:2], (box[2] - 1, box[3] - 1), bg, -1)
        cv2.rectangle(out, box[:2], (box[2] - 1, box[3] - 1), fg, 1)
        cv2.putText(out, name, (box[0] + pad, box[3] - pad - base), _FONT, scale, fg, thick, cv2.LINE_AA)
    return out
