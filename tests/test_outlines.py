"""The outlines a put keeps clear of: gaps and overlaps between rectangles and circles."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cando_sim.physics.catalog import lookup
from cando_sim.physics.outlines import Outline, outline_of, rect_gap


def _rect(x, y, hx, hy, yaw=0.0) -> Outline:
    return Outline(np.array([x, y]), half=(hx, hy), yaw=yaw)


@pytest.mark.parametrize(
    ("center", "half", "yaw", "other", "gap"),
    [
        ((0, 0), (0.1, 0.1), 0.0, _rect(0.5, 0, 0.1, 0.1), 0.3),  # side by side along x
        ((0, 0), (0.1, 0.1), 0.0, _rect(0.3, 0.3, 0.1, 0.1), math.hypot(0.1, 0.1)),  # corner to corner
        ((0, 0), (0.1, 0.1), 0.0, _rect(0.15, 0, 0.1, 0.1), -0.05),  # 5 cm into each other
        ((0, 0), (0.1, 0.1), 0.0, _rect(0, 0, 0.02, 0.02), -0.12),  # one inside the other
        ((0, 0), (0.1, 0.1), 0.0, Outline(np.array([0.3, 0.0]), 0.05), 0.15),  # a circle beside it
        ((0, 0), (0.1, 0.1), 0.0, Outline(np.array([0.15, 0.0]), 0.1), -0.05),  # a circle overlapping
        ((0, 0), (0.1, 0.1), math.pi / 4, _rect(0.4, 0, 0.1, 0.1), 0.3 - 0.1 * math.sqrt(2)),  # turned: a corner leads
    ],
)
def test_the_gap_between_outlines_is_the_distance_between_their_edges(center, half, yaw, other, gap):
    assert rect_gap(center, half, yaw, other) == pytest.approx(gap, abs=1e-9)


def test_a_thin_panel_covers_its_rectangle_not_a_disc_of_its_width():
    tv = lookup("flat screen tv")  # 1.0 m wide, 8 cm deep
    panel = outline_of(tv, np.array([0.0, 0.0, 0.5]), 0.0)
    assert panel.half == pytest.approx((0.5, 0.04))
    # 20 cm in front of the panel there is room; a disc of its width would say 30 cm of overlap.
    assert rect_gap((0.0, 0.2), (0.05, 0.05), 0.0, panel) == pytest.approx(0.11)


def test_round_things_cover_a_circle():
    lamp = outline_of(lookup("floor lamp"), np.array([1.0, 2.0, 0.75]), 0.7)
    assert lamp.half is None and lamp.radius == pytest.approx(0.175)
