"""``on``/``off``/``open``/``close``: turn a knob with the wrist, or pull or push a drawer by its handle."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from cando_sim.physics import limits
from cando_sim.physics.controls import (
    DRAWER_TRAVEL_M,
    HANDLE_HALF_HEIGHT,
    HANDLE_RADIUS,
    KNOB_HALF_HEIGHT,
    KNOB_RADIUS,
    KNOB_TURN_RAD,
    control_value,
)
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.robot import ARM_RANGE, BASE_HEIGHT, FINGER_LENGTH
from cando_sim.physics.workspace import HOVER, JAW_MARGIN, RIM_CLEARANCE
from cando_sim.scene import label_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["operate"]

#: The fingertips stop this far above a knob's bracket, metres.
KNOB_TIP_CLEARANCE = 0.004
#: The fingertips reach this far below a drawer handle's bottom, metres.
HANDLE_TIP_DEPTH = 0.005
#: What each flag is worked by, for the precondition's message.
_WORKED_BY = {"on": "switch", "open": "door or drawer"}


def operate(ctrl: Controller, entity: str, flag: str, value: bool) -> None:
    """Turns a knob (``flag="on"``) or pulls/pushes a drawer (``"open"``) to ``value`` by contact.

    What the jaws hold is set down here first and taken up again after (one hand); where
    there is no room for it here, the hand is full and that is the failure.

    Raises:
        PrimitiveError: ``precondition`` when ``entity`` is not within reach or has no
            control for ``flag``; ``slip`` when the control ends on the wrong side of
            its threshold; a motion's reason when the hand cannot get there.
    """
    control = _check(ctrl, entity, flag)
    servo, space = ctrl.servo, ctrl.space
    if ctrl.holding is not None:
        held = ctrl.holding
        try:
            ctrl.put(held)
        except PrimitiveError as e:
            if e.reason != "precondition":
                raise
            detail = f"the hand is full: {e.detail}, to free it for {label_of(entity)}"
            raise PrimitiveError("precondition", detail) from e
        ctrl.operate(entity, flag, value)
        ctrl.pick(held)
        return
    geom = ctrl.physics.bind(control.grasp)
    target = np.array(geom.xpos)
    limits.check_control(ctrl, entity, float(target[2]))
    joint = ctrl.physics.bind(control.joint)
    if control.kind == "knob":
        support = target[2] - KNOB_HALF_HEIGHT  # the fingertips stop just above what the dial stands on
        grip_z = support + KNOB_TIP_CLEARANCE + FINGER_LENGTH / 2
        width = 2 * KNOB_RADIUS
    else:
        grip_z = target[2] - HANDLE_HALF_HEIGHT - HANDLE_TIP_DEPTH + FINGER_LENGTH / 2
        width = 2 * HANDLE_RADIUS
    lift_at = grip_z + FINGER_LENGTH / 2 - BASE_HEIGHT
    bx, by, heading, _ = space.work_pose(target[:2])
    hover = space.bounded(lift_at + HOVER)
    # Come down only once the base has backed off: the retracted hand may still be over
    # the fixture (just after a put into it).
    servo.move(lift=max(hover, servo.pose().lift))
    servo.move(yaw=space.face(heading))
    servo.move(x=bx, y=by)
    servo.move(lift=hover)
    heading, arm = space.aim(target[:2])
    # Knobs and handle bars are round: close across the approach, the fingers pass either side.
    servo.move(yaw=heading, wrist=0.0, pitch=0.0, grip=width / 2 + JAW_MARGIN)
    servo.move(arm=arm)
    servo.descend(lift_at)
    servo.move(grip=0.0, blocked_ok=("grip",))
    servo.wait(0.2)
    q = float(np.ravel(joint.qpos)[0])
    if control.kind == "knob":
        goal = KNOB_TURN_RAD if value else 0.0
        wrist = servo.pose().wrist + (goal - q)
        servo.move(wrist=wrist, blocked_ok=("wrist",))
    else:
        goal = DRAWER_TRAVEL_M if value else 0.0
        # The drawer slides towards the robot: pulling it out is retracting the arm.
        servo.move(arm=servo.pose().arm - (goal - q), blocked_ok=("arm",))
    servo.wait(0.2)
    current = servo.pose().grip
    servo.move(grip=min(ctrl.robot.finger_range[1], current + 2 * JAW_MARGIN), blocked_ok=("grip",))
    # Up until the fingertips clear the dial or handle, then back, then square the wrist.
    tall = 2 * (KNOB_HALF_HEIGHT if control.kind == "knob" else HANDLE_HALF_HEIGHT)
    servo.move(lift=space.bounded(space.below_ceiling(lift_at + tall + RIM_CLEARANCE)), blocked_ok=("lift",))
    servo.move(arm=ARM_RANGE[0])
    servo.move(wrist=0.0)
    if control_value(ctrl.physics, control) != value:
        q = float(np.ravel(joint.qpos)[0])
        raise PrimitiveError("slip", f"the {control.kind} of {entity} stopped at {q:.2f} and reads "
                             f"{'on/open' if not value else 'off/closed'}")  # fmt: skip


def _check(ctrl: Controller, entity: str, flag: str):
    """The physical preconditions of operating: ``entity`` within reach, with a control for ``flag``."""
    label = label_of(entity)
    if ctrl.at is None:
        raise PrimitiveError("precondition", f"{label} is not within reach: the robot is at no place")
    if not ctrl.space.within_reach(entity):
        raise PrimitiveError("precondition", f"{label} is not within reach at {ctrl.at}")
    control = ctrl.world.control(flag, entity)
    if control is None:
        raise PrimitiveError("precondition", f"{label} has no {_WORKED_BY[flag]}")
    return control
