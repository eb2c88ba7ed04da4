"""Outlines of things on a support: what a put must keep clear of, as circles and oriented rectangles.

A round thing (a sphere, a revolved vessel, an upright cylinder) covers a circle; anything
else covers its bounding box turned by its heading. A 1 m television then covers the thin
panel it is, not a 1 m disc.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["Outline", "outline_of", "rect_gap"]

#: Shapes whose footprint is a circle when they stand on their base.
_ROUND = ("sphere", "revolve")


@dataclass(frozen=True)
class Outline:
    """The floor plan a thing covers: a circle (``half`` None) or an oriented rectangle.

    Attributes:
        center: (x, y) in metres, world frame.
        radius: the circle's radius, metres (0 for a rectangle).
        half: the rectangle's half extents along its own axes, metres; None for a circle.
        yaw: the rectangle's heading, radians.
    """

    center: np.ndarray
    radius: float = 0.0
    half: tuple[float, float] | None = None
    yaw: float = 0.0


def _corners(center, half, yaw: float) -> np.ndarray:
    """A rectangle's four corners, world frame."""
    hx, hy = half
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    return np.asarray(center, float) + local @ np.array([[c, s], [-s, c]])


def outline_of(spec, center, heading: float) -> Outline:
    """The footprint of a catalogue thing standing at ``center`` with ``heading`` (radians)."""
    ex = spec.extents
    if spec.shape in _ROUND or (spec.shape in ("cylinder", "capsule") and spec.axis == "z"):
        return Outline(np.asarray(center[:2], float), ex[0] / 2)
    return Outline(np.asarray(center[:2], float), half=(ex[0] / 2, ex[1] / 2), yaw=heading)


def _point_to_rect(points: np.ndarray, center, half, yaw: float) -> np.ndarray:
    """Distance from each point to a rectangle (negative inside: minus the depth), metres."""
    c, s = math.cos(yaw), math.sin(yaw)
    d = np.atleast_2d(points) - np.asarray(center)
    local = np.abs(np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)) - np.asarray(half)
    outside = np.linalg.norm(np.maximum(local, 0.0), axis=1)
    return np.where((local <= 0).all(axis=1), local.max(axis=1), outside)


def rect_gap(center, half, yaw: float, other: Outline) -> float:
    """Gap between the rectangle (``center``, ``half``, ``yaw``) and ``other``, metres.

    Negative where they overlap: the depth of the overlap along the axis that separates
    them soonest (the separating-axis test), so "overlaps by 6 cm" can be said.
    """
    if other.half is None:  # a circle: its centre against the rectangle, less the radius
        return float(_point_to_rect(other.center, center, half, yaw)[0]) - other.radius
    a, b = _corners(center, half, yaw), _corners(other.center, other.half, other.yaw)
    axes = [np.array([math.cos(t), math.sin(t)]) for t in (yaw, yaw + math.pi / 2, other.yaw, other.yaw + math.pi / 2)]
    overlap = np.inf
    for axis in axes:
        pa, pb = a @ axis, b @ axis
        depth = min(pa.max() - pb.min(), pb.max() - pa.min())
        if depth <= 0:  # a separating axis: the gap is the nearest corner to the other's sides
            near = min(_point_to_rect(a, other.center, other.half, other.yaw).min(),
                       _point_to_rect(b, center, half, yaw).min())  # fmt: skip
            return float(near)
        overlap = min(overlap, depth)
    return -float(overlap)
