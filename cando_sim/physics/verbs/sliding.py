"""Drawers on slides (:mod:`..drawers`), as :mod:`.operating` works them: where the robot
stands to grasp the handle, what stops a drawer, and a full hand pushing one shut.

A full hand shuts a drawer as a person's does: the fingers, or what they hold, press its
front beside the handle bar and the arm reaches in until the drawer is home. Nothing writes
the slide: the verdict reads it against :data:`~cando_sim.physics.controls.DRAWER_OPEN_M`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from cando_sim.physics import limits
from cando_sim.physics.controls import HANDLE_RADIUS, control_value
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.motion import drawer_label
from cando_sim.physics.robot import BASE_HEIGHT, FINGER_HALF_DEPTH, ROBOT_CONTYPE, TIPS_DROP
from cando_sim.physics.workspace import RIM_CLEARANCE
from cando_sim.scene import label_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["DRAWER_SEAT_M", "push_shut", "shut_handle", "stopped_by"]

#: A drawer on slides is pulled (pushed) this far past its travel (its closed stop), so it
#: ends seated against the stop rather than just short of it, metres.
DRAWER_SEAT_M = 0.01
#: A full hand stops this far short of a drawer's front, then presses this far past where
#: the front is shut, metres (as a door's push, :mod:`.operating`).
PUSH_GAP, PUSH_PRESS = 0.03, 0.05
#: A full hand pushes this far clear of the handle bar beside it, metres.
PUSH_BESIDE = 0.02
#: The fingertips press this far up the front from its bottom edge, as a share of its height:
#: the fingers (or the load between them) cover its upper part.
PUSH_TIPS_UP = 0.25


def shut_handle(ctrl: Controller, control) -> np.ndarray:
    """Where a drawer's handle is, in the floor's plane, with the drawer shut."""
    physics = ctrl.physics
    q = float(np.ravel(physics.bind(control.joint).qpos)[0])
    out = np.array(physics.bind(control.joint.parent).xmat).reshape(3, 3)[:2, 0]  # the slide's axis
    return np.array(physics.bind(control.grasp).xpos)[:2] - q * out


def stopped_by(ctrl: Controller, control) -> str | None:
    """What stops a drawer on slides, None if nothing: a thing pressing on its front, or one
    in it caught against its carcass (the umbrella that sticks out of the drawer)."""
    physics = ctrl.physics
    m, d = physics.model, physics.data
    box = physics.bind(control.joint.parent).element_id
    front = physics.bind(control.grasp.parent).element_id
    carcass = physics.bind(control.joint.parent.parent).element_id
    touching: dict[int, set[int]] = {}  # a non-robot body -> the drawer's parts it touches
    for c in d.contact[: d.ncon]:
        for a, b in ((c.geom1, c.geom2), (c.geom2, c.geom1)):
            part, other = int(m.geom_bodyid[a]), int(m.geom_bodyid[b])
            drawer = (box, front, carcass)
            if part in drawer and m.geom_contype[b] != ROBOT_CONTYPE and other not in drawer:
                touching.setdefault(other, set()).add(part)
    owners = ctrl.servo.owners()
    for body, parts in touching.items():
        if front in parts or {box, carcass} <= parts:
            return owners.get(body) or m.id2name(body, "body") or "something"
    return None


def push_shut(ctrl: Controller, control, entity: str) -> None:
    """Shuts a drawer with the hand full: the fingers, and what they hold, press its front
    beside the handle bar, and the arm reaches in until the drawer is home.

    Raises:
        PrimitiveError: ``precondition`` when the hand and its load are too wide to press
            the front beside its handle; ``blocked`` when something stops the drawer;
            ``slip`` when it does not go in.
    """
    servo, space, physics = ctrl.servo, ctrl.space, ctrl.physics
    joint = physics.bind(control.joint)
    q = float(np.ravel(joint.qpos)[0])
    if not control_value(physics, control):
        return  # already shut
    front = physics.bind(control.grasp.parent)
    rot = np.array(front.xmat).reshape(3, 3)
    out, along = rot[:2, 0], rot[:2, 1]  # out of the front, and across it
    panel = physics.bind(control.grasp.parent.geom[0])  # the front panel, the body's first geom
    half_w, half_t, half_h = (float(v) for v in (panel.size[1], panel.size[0], panel.size[2]))
    z0, z1 = float(panel.xpos[2]) - half_h, float(panel.xpos[2]) + half_h
    body, spec = space.thing(ctrl.holding)
    grip = np.array(physics.bind(ctrl.robot.grip_site).xpos)
    centre, _ = space.body_pose(body)
    load = max(spec.extents[:2]) / 2 if spec is not None else 0.05
    # Across the front, the hand's half width is its load's (or the open fingers'); along the
    # push, whichever sticks out further from the grip leads: a finger or the load.
    wide = max(load, servo.pose().grip + FINGER_HALF_DEPTH)
    ahead = max(FINGER_HALF_DEPTH, float(np.linalg.norm(centre[:2] - grip[:2])) + load)
    side = HANDLE_RADIUS + PUSH_BESIDE + wide
    if side + wide > half_w:
        raise PrimitiveError("precondition", f"the hand is full (holding {label_of(ctrl.holding)}), and "
                             f"{drawer_label(entity)} is too narrow to push shut beside its handle")  # fmt: skip
    tips = z0 + PUSH_TIPS_UP * (z1 - z0)
    limits.check_control(ctrl, entity, float(tips))
    face = np.array(front.xpos)[:2] + out * 2 * half_t + along * side  # the front's face, beside the handle
    lift = space.bounded(tips + TIPS_DROP - BASE_HEIGHT)
    shut_face = face - out * q
    bx, by, heading, _ = space.work_pose(shut_face + out * ahead)
    # Raised over the drawer's carcass first, then out in front of the drawer and down.
    over = z1 + RIM_CLEARANCE + TIPS_DROP - BASE_HEIGHT  # the front's top is the carcass's
    servo.move(lift=space.bounded(max(servo.pose().lift, over)), blocked_ok=("lift",))
    servo.move(arm=space.stowed_arm())
    servo.move(yaw=space.face(heading))
    servo.move(x=bx, y=by)
    heading, arm = space.aim(face + out * (ahead + PUSH_GAP))
    servo.move(yaw=heading, lift=lift, blocked_ok=("lift",))
    servo.move(arm=arm)
    # Press in, past where the front is shut: the arm stops on it where the drawer stops.
    servo.move(arm=arm + PUSH_GAP + q + PUSH_PRESS, blocked_ok=("arm",))
    stop = stopped_by(ctrl, control)
    servo.move(arm=space.stowed_arm(), blocked_ok=("arm",))
    if control_value(physics, control):
        q = float(np.ravel(joint.qpos)[0])
        what = f" against {stop}" if stop is not None else ""
        raise PrimitiveError("blocked" if stop else "slip", f"{drawer_label(entity)} stopped {100 * q:.0f} cm out"
                             f"{what} as the full hand pushed it, and reads on/open")  # fmt: skip
