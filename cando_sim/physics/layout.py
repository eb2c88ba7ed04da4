"""Room layout: where each location stands, what region holds its contents, where the robot stops.

Places stand on a ring around the room centre, each facing the centre, so every place
is reachable from the open middle where the robot drives, and none blocks another. The
ring's radius grows with the places' total width so that footprints never overlap.
Objects go into the near strip of their location's region, the part the arm reaches.

All lengths are metres in the world frame; angles are radians.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

__all__ = ["Footprint", "Placement", "Region", "ring_layout", "pack_row", "footprints_overlap"]

#: Free space kept between neighbouring places on the ring, metres.
PLACE_GAP = 0.35
#: The ring is never smaller than this, so the robot can turn in the middle, metres.
MIN_RING_RADIUS = 1.4
#: Base centre to the front edge of a place when the robot stops there, metres.
APPROACH_CLEARANCE = 0.32
#: Depth of the strip along a place's front edge that the arm can reach, metres.
REACH_DEPTH = 0.32
#: Gap between neighbouring objects placed in a region, metres.
OBJECT_GAP = 0.07


@dataclasses.dataclass(frozen=True)
class Footprint:
    """A place's size on the floor: ``width`` along its front edge, ``depth`` away from it, and
    ``swing``: room kept clear beside its right edge (seen from the room) for a door to swing into."""

    width: float
    depth: float
    swing: float = 0.0


@dataclasses.dataclass(frozen=True)
class Placement:
    """Where a place stands.

    Attributes:
        center: centre of the footprint on the floor (x, y).
        yaw: heading of the place's front normal, pointing at the room centre.
        approach: where the robot's base stops to work at the place (x, y, yaw).
    """

    center: tuple[float, float]
    yaw: float
    approach: tuple[float, float, float]

    def to_world(self, local: np.ndarray) -> np.ndarray:
        """Maps a point in the place's frame (x forward to the centre, y left) to the world."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        x, y = float(local[0]), float(local[1])
        out = np.array([self.center[0] + c * x - s * y, self.center[1] + s * x + c * y])
        return np.concatenate([out, np.asarray(local[2:], dtype=float)])


@dataclasses.dataclass(frozen=True)
class Region:
    """The box that holds a location's contents, in the world frame.

    Attributes:
        center: box centre (x, y, z); z is the support height (the surface objects rest on).
        half: half extents (x, y) in the region's own frame, and the height above the
            support that still counts as inside.
        yaw: the region's heading.
    """

    center: tuple[float, float, float]
    half: tuple[float, float, float]
    yaw: float

    def contains(self, point: np.ndarray, *, margin: float = 0.0, below: float = 0.05) -> bool:
        """Whether ``point`` lies in the box (inflated by ``margin``; ``below`` the support allowed)."""
        d = np.asarray(point, dtype=float) - np.asarray(self.center)
        c, s = math.cos(-self.yaw), math.sin(-self.yaw)
        lx, ly = c * d[0] - s * d[1], s * d[0] + c * d[1]
        return (
            abs(lx) <= self.half[0] + margin
            and abs(ly) <= self.half[1] + margin
            and -below <= d[2] <= self.half[2] + margin
        )


def ring_layout(footprints: list[Footprint]) -> tuple[list[Placement], float]:
    """Places footprints on a ring around the origin, facing it.

    Returns:
        The placements, in order, and the ring radius (to the places' front edges).
    """
    if not footprints:
        return [], MIN_RING_RADIUS
    arcs = [f.width + PLACE_GAP + f.swing for f in footprints]
    # A chord of length w at radius r needs an angle of 2 asin(w / 2r); grow r until all fit.
    radius = max(MIN_RING_RADIUS, sum(arcs) / (2 * math.pi))
    while sum(2 * math.asin(min(1.0, a / (2 * radius))) for a in arcs) > 2 * math.pi:
        radius *= 1.05
    angles = [2 * math.asin(min(1.0, a / (2 * radius))) for a in arcs]
    spare = (2 * math.pi - sum(angles)) / len(angles)
    out, theta = [], 0.0
    for f, ang in zip(footprints, angles, strict=True):
        # A place's right (its -y, towards larger ring angles) keeps its door's room after it.
        mid = theta + math.asin(min(1.0, (f.width + PLACE_GAP) / (2 * radius)))
        # The front edge sits on the ring; the footprint extends outwards by its depth.
        r_center = radius + f.depth / 2
        cx, cy = r_center * math.cos(mid), r_center * math.sin(mid)
        yaw = math.atan2(-cy, -cx)  # front normal points at the centre
        r_app = radius - APPROACH_CLEARANCE
        ax, ay = r_app * math.cos(mid), r_app * math.sin(mid)
        out.append(Placement(center=(cx, cy), yaw=yaw, approach=(ax, ay, math.atan2(cy - ay, cx - ax))))
        theta += ang + spare
    return out, radius


def footprints_overlap(a: tuple[Placement, Footprint], b: tuple[Placement, Footprint]) -> bool:
    """Separating-axis test between two placed footprints (oriented rectangles)."""

    def corners(p: Placement, f: Footprint) -> np.ndarray:
        local = [(sx * f.depth / 2, sy * f.width / 2) for sx in (-1, 1) for sy in (-1, 1)]
        return np.array([p.to_world(np.array(c))[:2] for c in local])

    ca, cb = corners(*a), corners(*b)
    for p in (a[0], b[0]):
        for axis in (np.array([math.cos(p.yaw), math.sin(p.yaw)]), np.array([-math.sin(p.yaw), math.cos(p.yaw)])):
            pa, pb = ca @ axis, cb @ axis
            if pa.max() < pb.min() or pb.max() < pa.min():
                return False
    return True


def pack_row(sizes: list[tuple[float, float]], width: float) -> tuple[list[tuple[float, float]], float]:
    """Packs object footprints into rows along a region's front edge.

    Args:
        sizes: (along the edge, away from the edge) extent of each object, metres.
        width: usable width of the region, metres.

    Returns:
        The local (x away from the front edge, y along it) centre of each object, and the
        depth the rows use.
    """
    out: list[tuple[float, float]] = []
    row_x, row_depth, y = 0.0, 0.0, -width / 2
    for along, away in sizes:
        if y + along > width / 2 + 1e-9 and y > -width / 2:
            row_x += row_depth + OBJECT_GAP
            row_depth, y = 0.0, -width / 2
        out.append((row_x + away / 2, y + along / 2))
        y += along + OBJECT_GAP
        row_depth = max(row_depth, away)
    return out, row_x + row_depth
