"""``wipe(s)``: sweep the held tool across a spill, pressed on its surface; the spill is what it leaves.

A spill is a patch of thin pieces on its surface (:mod:`cando_sim.physics.spills`). The
wipe sweeps the tool back and forth along the arm in :data:`WIPE_LANES` lanes side by
side, pressed :data:`WIPE_PRESS` into the surface, and after every control chunk (20 ms)
it reads the tool's *contacts* with the surface under the spill (its place's support
geoms, within :data:`WIPE_FOOTPRINT_Z` of the spill's height): their points, in the tool's
frame, span its contact footprint now (a flat sponge touches at its face's corners, a
tilted one along an edge), and every piece that footprint overlaps is taken up by the tool
and no longer drawn. Each stroke is shortened to keep the tool on the surface. The spill
is wiped when the tool has taken up at least :data:`WIPE_MIN_FRACTION` of it.

Why the footprint rather than spheres pushed about: a spill is a film, not a pile. As
spheres it would add resting contacts to every step of the episode, for a patch that only
lies there until the wipe, and spheres pushed by a sponge roll ahead of it off the table
instead of being soaked up. The pieces never collide (no solver rows, nothing to step);
the footprint is read from the contacts the tool makes anyway, during the wipe only. A
tool held a few millimetres above the surface makes no contact and wipes nothing: the
contacts, not sampled distances, decide.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from cando_sim.physics import spills
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.judge import face_of, read_state
from cando_sim.physics.regions import region_of
from cando_sim.physics.robot import ARM_RANGE, lift_for
from cando_sim.scene import label_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["wipe", "WIPE_MIN_FRACTION"]

#: How far a wipe sweeps to each side of the spill's centre along the arm, metres: past the
#: patch's 7 cm radius by half a sponge.
WIPE_SWEEP = 0.12
#: The tool is pressed this far below the surface, metres, before every stroke, from where it
#: hangs in the jaws then: with the lift's stiffness a few newtons, under what the pads hold.
WIPE_PRESS = 0.002
#: A stroke is shortened in steps of this, metres, to keep the tool on the surface.
WIPE_STROKE_STEP = 0.005
#: Lanes swept side by side, this far apart across the arm, metres (three lanes of a 7 cm
#: sponge overlap across the patch's 14 cm).
WIPE_LANES, WIPE_LANE_STEP = 3, 0.045
#: Between lanes the tool is lifted this far off the surface, metres.
WIPE_LANE_LIFT = 0.02
#: A contact is with the spill's surface, and a piece under the footprint, within this of
#: the spill's height, metres.
WIPE_FOOTPRINT_Z = 0.006
#: A spill is wiped when the tool has taken up at least this fraction of its pieces.
WIPE_MIN_FRACTION = 0.8


def wipe(ctrl: Controller, spill: str, *, aim_offset: float = 0.0, extra_height: float = 0.0) -> None:
    """Sweeps the held tool across ``spill``, pressed on its surface; it is wiped if enough was taken up.

    Args:
        ctrl: the controller.
        spill: a scene liquid lying within reach.
        aim_offset: wipe this far beside the spill's middle, across the arm, metres (a wipe
            off the spill; probes and tests).
        extra_height: hold the tool this much higher than the verb would, metres (a wipe
            that does not press; probes and tests).

    Raises:
        PrimitiveError: ``precondition`` when nothing (or a prop) is held, or ``spill`` is
            no spill within reach; ``drop`` when the tool leaves the jaws; ``unreachable``
            when the tool never touched the surface under the spill; ``missed`` when it
            took up less than WIPE_MIN_FRACTION of it.
    """
    _check(ctrl, spill)
    world, physics, servo, space = ctrl.world, ctrl.physics, ctrl.servo, ctrl.space
    tool = ctrl.holding
    body, spec = space.thing(tool)
    centre = _centre(ctrl, spill)
    region = region_of(world, physics, space.at)
    surface = float(centre[2])
    lift_at = _pressed(ctrl, body, spec, surface) + extra_height
    tallest = max((z for z in space.tops(region, tool)), default=region.center[2])
    bx, by, heading, _ = space.work_pose(centre[:2])
    servo.move(lift=space.below_ceiling(space.hover(lift_at, clear_z=tallest)))
    servo.move(yaw=space.face(heading))
    servo.move(x=bx, y=by)
    heading, arm = space.aim(centre[:2])
    servo.move(yaw=heading)
    face = face_of(world, physics, ctrl.facts.liquids[spill])
    toward = np.array([math.cos(heading), math.sin(heading)])
    across = np.array([-toward[1], toward[0]])
    reach = _half_along(ctrl, body, spec, toward)
    # WIPE_LANES lanes side by side across the arm, centred on the spill (the middle one first).
    offsets = sorted(
        ((k - (WIPE_LANES - 1) / 2) * WIPE_LANE_STEP for k in range(WIPE_LANES)), key=lambda o: (abs(o), -o)
    )
    lanes = []
    for k, offset in enumerate(offsets):
        mid = centre[:2] + (aim_offset + offset) * across
        stroke = _stroke(face, mid, toward, reach, surface)
        if stroke is not None:
            lanes.append((mid, *stroke))
        elif k == 0:  # even the middle lane would hang the tool off the edge: pressed there only
            lanes.append((mid, 0.0, 0.0))
    mid, back, _ = lanes[0]
    heading, arm = space.aim(mid)
    servo.move(yaw=heading)
    servo.move(arm=float(np.clip(arm + back, *ARM_RANGE)))
    servo.descend(lift_at)
    footprint = _Footprint(ctrl, tool, spill, surface)
    with footprint:
        for k, (mid, back, ahead) in enumerate(lanes):
            h, a = space.aim(mid)
            if k:
                # Lifted off for the lane change, as a person lifts a cloth to start a new
                # stroke: turned while pressed, the surface drags a light sponge out of the jaws.
                servo.move(lift=lift_at + WIPE_LANE_LIFT, blocked_ok=("lift",))
                servo.move(yaw=h, arm=float(np.clip(a + back, *ARM_RANGE)), blocked_ok=("yaw", "arm"))
            # The strokes stay on the surface, as a person's do: a sponge swept past a table's
            # edge and pressed down there catches the edge on the way back and is knocked out
            # of the jaws (seed 2 of 16 release wipe plans put the spill near the front edge).
            for end in (a + ahead, a + back):
                if read_state(world, physics, ctrl.facts).held != tool:
                    raise PrimitiveError("drop", f"the {label_of(tool)} fell out of the jaws while wiping the "
                                                 f"{label_of(spill)}")  # fmt: skip
                # Pressed again from where the tool hangs now: the surface's push slides a sponge
                # up in the pads, and a tool held where it was would lift off after a stroke.
                servo.move(lift=_pressed(ctrl, body, spec, surface) + extra_height, blocked_ok=("lift",))
                servo.move(arm=float(np.clip(end, *ARM_RANGE)), blocked_ok=("arm",))
        servo.move(yaw=heading, blocked_ok=("yaw",))
    servo.move(lift=space.hover(lift_at, clear_z=tallest))
    servo.move(arm=space.stowed_arm())
    label = label_of(spill)
    if not footprint.touched:
        raise PrimitiveError("unreachable", f"the {label_of(tool)} never touched the surface under the {label}")
    taken = footprint.fraction()
    if taken < WIPE_MIN_FRACTION:
        raise PrimitiveError("missed", f"the {label_of(tool)} took up {taken:.0%} of the {label} (needs "
                                       f"{WIPE_MIN_FRACTION:.0%})")  # fmt: skip
    ctrl.facts.liquids[spill] = None


def _pressed(ctrl: Controller, body, spec, surface: float) -> float:
    """The lift target that presses the held tool WIPE_PRESS into the surface at ``surface``,
    from where it hangs in the jaws now, metres."""
    pos, _ = ctrl.space.body_pose(body)
    hang = float(ctrl.physics.bind(ctrl.robot.grip_site).xpos[2]) - pos[2]
    return lift_for(surface + spec.extents[2] / 2 - WIPE_PRESS + hang)


def _half_along(ctrl: Controller, body, spec, way: np.ndarray) -> float:
    """How far the held tool reaches from its centre along the horizontal ``way`` as it hangs now, metres."""
    rot = np.array(ctrl.physics.bind(body).xmat).reshape(3, 3)
    half = np.asarray(spec.extents, dtype=float) / 2
    return float(np.abs(np.array([*way, 0.0]) @ rot) @ half)


def _stroke(face, mid, toward, reach: float, surface: float) -> tuple[float, float] | None:
    """The stroke through ``mid`` along ``toward`` that keeps the tool (reaching ``reach`` from its
    centre) on ``face``: (back, ahead), offsets along ``toward`` within WIPE_SWEEP either way,
    metres; None when the tool at ``mid`` itself would reach past the face's edge."""

    def on(s: float) -> bool:
        x, y = np.asarray(mid) + s * np.asarray(toward)
        return face.outside_by(np.array([x, y, surface])) <= -reach

    if not on(0.0):
        return None
    ends = []
    for sign in (-1.0, 1.0):
        s = 0.0
        while abs(s) < WIPE_SWEEP and on(s + sign * WIPE_STROKE_STEP):
            s += sign * WIPE_STROKE_STEP
        ends.append(float(np.clip(s, -WIPE_SWEEP, WIPE_SWEEP)))
    return ends[0], ends[1]


def _centre(ctrl: Controller, spill: str) -> np.ndarray:
    """The spill's centre on its surface now (a prop's patch moves with it)."""
    return np.array(ctrl.physics.data.geom_xpos[spills.geom_ids(ctrl.world, ctrl.physics, spill)]).mean(axis=0)


class _Footprint:
    """While installed as the servo's observer: after each chunk, the tool's contacts with the
    surface under the spill (its place's support geoms, within WIPE_FOOTPRINT_Z of
    ``surface``) span its footprint, and the spill's pieces under it are taken up."""

    def __init__(self, ctrl: Controller, tool: str, spill: str, surface: float):
        self.ctrl, self.tool, self.spill, self.surface = ctrl, tool, spill, surface
        self.world, self.physics = ctrl.world, ctrl.physics
        self.body = int(ctrl.physics.bind(ctrl.world.objects[tool]).element_id)
        # The surface the spill lies on: its place's support geoms (a table's top, a pan's base).
        place = ctrl.world.places[ctrl.facts.liquids[spill]]
        self.support = np.array([int(ctrl.physics.bind(g).element_id) for g in place.support_geoms], dtype=int)
        self.pieces = spills.geom_ids(ctrl.world, ctrl.physics, spill)
        self.touched = False
        self.previous = None

    def __enter__(self):
        self.previous = self.ctrl.servo.observer
        self.ctrl.servo.observer = self
        return self

    def __exit__(self, *exc):
        self.ctrl.servo.observer = self.previous
        return False

    def fraction(self) -> float:
        return len(spills.taken(self.world, self.physics, self.spill)) / len(self.pieces)

    def __call__(self, physics, sim_time: float) -> None:
        c, body_of = physics.data.contact, physics.model.geom_bodyid
        # A touch (not a contact within a margin) of the tool with the surface under the spill:
        # not a neighbour it brushes (a carton's side), not the robot.
        tool_surface = ((body_of[c.geom1] == self.body) & np.isin(c.geom2, self.support)) | (
            (body_of[c.geom2] == self.body) & np.isin(c.geom1, self.support)
        )
        points = c.pos[tool_surface & (c.dist <= 0) & (np.abs(c.pos[:, 2] - self.surface) <= WIPE_FOOTPRINT_Z)]
        if len(points):
            self.touched = True
            self._take(physics, np.array(points))
        if self.previous is not None:
            self.previous(physics, sim_time)

    def _take(self, physics, points: np.ndarray) -> None:
        d = physics.data
        pos = np.array(d.xpos[self.body])
        rot = np.array(d.xmat[self.body]).reshape(3, 3)
        local = (points - pos) @ rot  # in the tool's frame
        # The footprint's span in the tool's frame, widened by half a piece: a piece it overlaps
        # at all is taken up. A rigid tool tilted a degree in the jaws touches along one edge
        # (1 or 2 contacts in most chunks of a sponge's wipe, a line with no width), where a
        # real foam sponge pressed with a few newtons flattens over its face.
        pad = spills.SPILL_CELL_M / 2
        lo, hi = local.min(axis=0) - pad, local.max(axis=0) + pad
        cells = np.array(d.geom_xpos[self.pieces])
        cl = (cells - pos) @ rot
        # Under the footprint: inside the span across the tool's face, and at the surface's
        # height (the tool's axis nearest the world's up is judged by height).
        up = rot.T @ np.array([0.0, 0.0, 1.0])
        inside = np.abs(cells[:, 2] - float(np.mean(points[:, 2]))) <= WIPE_FOOTPRINT_Z
        for axis in range(3):
            if abs(up[axis]) > 0.7:
                continue
            inside &= (cl[:, axis] >= lo[axis]) & (cl[:, axis] <= hi[axis])
        spills.take(self.world, physics, self.spill, np.flatnonzero(inside), self.tool)


def _check(ctrl: Controller, spill: str) -> None:
    """The physical preconditions of a wipe: a thing in the jaws, and a spill within reach."""
    label = label_of(spill)
    if ctrl.holding is None:
        raise PrimitiveError("precondition", f"nothing held to wipe the {label} with")
    if ctrl.holding not in ctrl.world.objects:
        raise PrimitiveError("precondition", f"the held {ctrl.holding} is a place, not a thing to wipe with")
    if spill not in ctrl.facts.liquids:
        raise PrimitiveError("precondition", f"{label} is not a spill")
    if spill not in ctrl.world.spills:
        raise PrimitiveError("precondition", f"the {label} is in a vessel, not spilled on a surface: it pours")
    where = ctrl.facts.liquids[spill]
    if where is None:
        raise PrimitiveError("precondition", f"the {label} is wiped already")
    if not ctrl.space.within_reach(spill):
        raise PrimitiveError("precondition", f"the {label} is in {where}, not within reach at {ctrl.at or 'no place'}")
