"""Render settings and their limits, importable without MuJoCo (the CLI checks arguments with them)."""

from __future__ import annotations

import dataclasses

__all__ = ["KINDS", "MAX_DEPTH_M", "MAX_SIZE", "MIN_SIZE", "RenderSettings", "parse_size"]

#: Image kinds a render can write.
KINDS = ("rgb", "depth", "seg", "marks")
#: Depth beyond this is no hit (the far plane), metres; 16-bit millimetres reach 65.535 m.
MAX_DEPTH_M = 65.0
#: Smallest and largest image side, pixels (MuJoCo's offscreen buffer grows to fit).
MIN_SIZE, MAX_SIZE = 16, 4096


def parse_size(text: str) -> tuple[int, int]:
    """``"640x480"`` -> ``(640, 480)``.

    Raises:
        ValueError: naming the text, for anything but two sides within the limits.
    """
    parts = text.lower().split("x")
    if len(parts) != 2 or not all(p.isdigit() for p in parts):
        raise ValueError(f"size {text!r}: expected WIDTHxHEIGHT, e.g. 640x480")
    size = (int(parts[0]), int(parts[1]))
    if not all(MIN_SIZE <= v <= MAX_SIZE for v in size):
        raise ValueError(f"size {text!r}: each side must be {MIN_SIZE} to {MAX_SIZE} pixels")
    return size


@dataclasses.dataclass(frozen=True)
class RenderSettings:
    """What to render.

    Attributes:
        views: view tokens (``overview``, ``locations``, ``robot``, ``location:NAME``).
        size: (width, height), pixels.
        kinds: image kinds (see :data:`KINDS`).
        fast: no shadows, no anti-aliasing.
        seed: the world's start-pose noise seed (see ``build_world``); None for none.
    """

    views: tuple[str, ...] = ("overview",)
    size: tuple[int, int] = (640, 480)
    kinds: tuple[str, ...] = ("rgb",)
    fast: bool = False
    seed: int | None = None

    def __post_init__(self):
        object.__setattr__(self, "views", tuple(self.views))
        object.__setattr__(self, "kinds", tuple(self.kinds))
        object.__setattr__(self, "size", tuple(int(v) for v in self.size))
        bad = [k for k in self.kinds if k not in KINDS]
        if bad:
            raise ValueError(f"unknown image kind {bad[0]!r}; expected some of {', '.join(KINDS)}")
        if not self.kinds:
            raise ValueError("no image kinds to render")
        if not self.views:
            raise ValueError("no views to render")
        if len(self.size) != 2 or not all(MIN_SIZE <= v <= MAX_SIZE for v in self.size):
            raise ValueError(f"image size {self.size} must be two sides of {MIN_SIZE} to {MAX_SIZE} pixels")

    def to_dict(self) -> dict:
        return {"views": list(self.views), "size": list(self.size), "kinds": list(self.kinds), "fast": self.fast,
                "seed": self.seed}  # fmt: skip
