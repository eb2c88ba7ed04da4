"""``open``/``close`` of a bin's hinged lid (:mod:`..lids`): the jaws close on its handle bar
from above, and the hand follows the bar's arc round the hinge, lift and arm together.

The hand does not turn: the bar turns on its pin as the lid turns. Nothing writes the
hinge; the verdict reads it against :data:`~cando_sim.physics.controls.LID_OPEN_RAD`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from cando_sim.physics import limits
from cando_sim.physics.controls import HANDLE_RADIUS, LID_SWING_RAD, control_value
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.motion import lid_label
from cando_sim.physics.robot import ARM_RANGE, BASE_HEIGHT, FINGER_LENGTH, ROBOT_CONTYPE, TIPS_DROP, lift_for
from cando_sim.physics.workspace import HOVER, JAW_MARGIN, RIM_CLEARANCE
from cando_sim.scene import label_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["lift_lid"]

#: The fingertips reach this far below the handle bar, metres (as a drawer's handle).
BAR_TIP_DEPTH = 0.005
#: The arm's extension with the hand at the bar of the shut lid, metres: opening takes the
#: hand back over the bin by the lid's depth, within the arm's travel.
SHUT_ARM = 0.1
#: The hand follows the bar's arc at this speed, metres per second (a person lifts a bin's
#: lid in about a second).
ARC_SPEED = 0.3
#: A lid this far behind the hand's arc has stopped following it, radians.
ARC_LAG = math.radians(10)


def lift_lid(ctrl: Controller, control, entity: str, value: bool) -> None:
    """Lifts a lid open (``value``) or lowers it shut by its handle bar, in contact physics.

    Raises:
        PrimitiveError: ``precondition`` with the hand full; ``out_of_reach`` where the
            bar's arc rises past the hand's heights; ``blocked`` when something stops the
            lid; ``slip`` when it does not follow the hand.
    """
    if ctrl.holding is not None:
        # Set down "here", the held thing would go onto the lid or into the bin.
        raise PrimitiveError("precondition", f"the hand is full (holding {label_of(ctrl.holding)}): "
                             f"{lid_label(entity)} is lifted by its handle, with an empty hand")  # fmt: skip
    servo, space, physics = ctrl.servo, ctrl.space, ctrl.physics
    joint = physics.bind(control.joint)
    q0, goal = float(np.ravel(joint.qpos)[0]), LID_SWING_RAD if value else 0.0
    hinge = np.array(joint.xanchor)
    out = np.array(physics.bind(control.joint.parent.parent).xmat).reshape(3, 3)[:, 0]  # the bin's front
    bar = np.array(physics.bind(control.grasp).xpos)
    rel = bar - hinge
    u, w = float(np.dot(rel[:2], out[:2])), float(rel[2])
    radius, phi0 = math.hypot(u, w), math.atan2(w, u)

    def bar_at(f: float) -> np.ndarray:
        phi = phi0 + (goal - q0) * f
        return hinge + out * radius * math.cos(phi) + np.array([0.0, 0.0, radius * math.sin(phi)])

    # The arc's highest point: straight over the hinge where it passes upright, else an end.
    low, high = sorted((phi0, phi0 + goal - q0))
    top = hinge[2] + radius if low <= math.pi / 2 <= high else max(bar_at(0.0)[2], bar_at(1.0)[2])
    limits.check_control(ctrl, entity, float(top))
    facing = -out[:2] / np.linalg.norm(out[:2])
    _grasp(ctrl, control, bar, facing)
    stop = _follow(ctrl, control, bar_at, q0, goal, radius)
    servo.wait(0.2)
    servo.move(grip=min(ctrl.robot.finger_range[1], servo.pose().grip + 2 * JAW_MARGIN), blocked_ok=("grip",))
    # Up until the fingertips clear the bar however it turns on its pin, then back.
    bar_z = float(physics.bind(control.grasp).xpos[2])
    tips = bar_z + float(physics.bind(control.grasp).size[1]) + RIM_CLEARANCE
    servo.move(lift=space.bounded(max(servo.pose().lift, tips + TIPS_DROP - BASE_HEIGHT)), blocked_ok=("lift",))
    servo.move(arm=ARM_RANGE[0])
    if control_value(physics, control) != value:
        q = math.degrees(float(np.ravel(joint.qpos)[0]))
        reads = "on/open" if not value else "off/closed"
        if stop is not None:
            raise PrimitiveError("blocked", f"{lid_label(entity)} stopped at {q:.0f}° against {stop} and reads {reads}")
        raise PrimitiveError("slip", f"{lid_label(entity)} stopped at {q:.0f}° and reads {reads}: it did not "
                             "follow the hand, its handle slipped")  # fmt: skip


def _half_height(physics, control) -> float:
    """Half the handle bar's height as it is turned now, metres."""
    geom = physics.bind(control.grasp)
    axis = np.array(geom.xmat).reshape(3, 3)[:, 2]  # the bar's own axis
    half_len = float(geom.size[1])
    return half_len * abs(float(axis[2])) + HANDLE_RADIUS * math.sqrt(max(0.0, 1.0 - float(axis[2]) ** 2))


def _grasp(ctrl: Controller, control, bar: np.ndarray, facing: np.ndarray) -> None:
    """Closes the jaws on the bar from above, across the approach, the base square to the bin
    where the arm is :data:`SHUT_ARM` out with the lid shut (so it has the lid's depth to go)."""
    servo, space, physics = ctrl.servo, ctrl.space, ctrl.physics
    grip_z = bar[2] - _half_height(physics, control) - BAR_TIP_DEPTH + FINGER_LENGTH / 2
    lift_at = lift_for(grip_z)
    base = _shut_bar(physics, control) - facing * SHUT_ARM
    # Over the lid's top edge: a lid lifted past upright has its bar on its far side.
    over = _lid_top(physics, control) + RIM_CLEARANCE + TIPS_DROP - BASE_HEIGHT
    hover = space.bounded(max(lift_at + HOVER, over))
    servo.move(lift=max(hover, servo.pose().lift))
    servo.move(yaw=space.face(math.atan2(facing[1], facing[0])))
    servo.move(x=float(base[0]), y=float(base[1]))
    servo.move(lift=hover)
    heading, arm = space.aim(bar[:2])
    servo.move(yaw=heading, wrist=0.0, pitch=0.0, grip=HANDLE_RADIUS + JAW_MARGIN)
    servo.move(arm=arm)
    servo.descend(lift_at)
    servo.move(grip=0.0, blocked_ok=("grip",))
    servo.wait(0.2)


def _lid_top(physics, control) -> float:
    """The height of the lid's highest corner now, metres."""
    panel = physics.bind(control.joint.parent.geom[0])  # the lid's panel, its body's first geom
    rot, half = np.array(panel.xmat).reshape(3, 3), np.array(panel.size)
    return float(panel.xpos[2] + np.abs(rot[2]) @ half)


def _shut_bar(physics, control) -> np.ndarray:
    """Where the handle bar is, in the floor's plane, with the lid shut."""
    lid = control.joint.parent
    frame = np.array(physics.bind(lid.parent).xpos)[:2]
    rot = np.array(physics.bind(lid.parent).xmat).reshape(3, 3)
    local = np.array(lid.pos[:2], dtype=float) + np.array(control.grasp.parent.pos[:2], dtype=float)
    return frame + rot[:2, :2] @ local


def _follow(ctrl: Controller, control, bar_at, q0: float, goal: float, radius: float) -> str | None:
    """Drives the hand along the bar's arc (lift and arm), the base and wrist fixed.

    Returns:
        What the lid pressed against when it fell :data:`ARC_LAG` behind (None if nothing).
    """
    servo, physics = ctrl.servo, ctrl.physics
    joint = physics.bind(control.joint)
    pose = servo.pose()
    start = bar_at(0.0)
    facing = np.array([math.cos(pose.yaw), math.sin(pose.yaw)])

    def at(f: float) -> dict:
        d = bar_at(f) - start
        return {"arm": pose.arm + float(np.dot(d[:2], facing)), "lift": pose.lift + float(d[2])}

    pressed: list[str] = []

    def lagging() -> bool:
        against = _stopped_by(ctrl, control)
        if against is not None:
            pressed[:] = [against]
        # How far the hand has gone along its arc, read from where the arm and the lift are.
        done = (float(np.ravel(joint.qpos)[0]) - q0) / (goal - q0) if goal != q0 else 1.0
        now = servo.pose()
        hand = _progress(at, now.arm, now.lift)
        return (hand - done) * abs(goal - q0) > ARC_LAG

    duration = max(1.0, abs(goal - q0) * radius / ARC_SPEED)
    if not servo.follow(at, duration, until=lagging):
        return _stopped_by(ctrl, control) or next(iter(pressed), None)
    servo.move(**at(1.0), blocked_ok=("arm", "lift"))
    return None


def _progress(at, arm: float, lift: float, samples: int = 20) -> float:
    """The fraction along the path ``at`` nearest the arm and lift now."""

    def miss(k: int) -> float:
        target = at(k / samples)
        return (target["arm"] - arm) ** 2 + (target["lift"] - lift) ** 2

    return min(range(samples + 1), key=miss) / samples


def _stopped_by(ctrl: Controller, control) -> str | None:
    """What the lid presses against, other than the robot and its own bin; None if nothing."""
    physics = ctrl.physics
    m, d = physics.model, physics.data
    parts = {physics.bind(control.joint.parent).element_id, physics.bind(control.grasp.parent).element_id}
    own = parts | {physics.bind(control.joint.parent.parent).element_id}  # and the bin whose rim it rests on
    owners = ctrl.servo.owners()
    for c in d.contact[: d.ncon]:
        for a, b in ((c.geom1, c.geom2), (c.geom2, c.geom1)):
            if m.geom_bodyid[a] in parts and m.geom_contype[b] != ROBOT_CONTYPE and m.geom_bodyid[b] not in own:
                return owners.get(int(m.geom_bodyid[b])) or m.id2name(int(b), "geom") or "something"
    return None
