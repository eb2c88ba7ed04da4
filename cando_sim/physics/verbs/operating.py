"""``on``/``off``/``open``/``close``: turn a knob with the wrist, pull or push a drawer by its
handle, or swing a door by its handle round its hinge.

A door is worked as a person works one: the jaws close on its handle bar, then the robot
walks round the hinge, the hand at a fixed arm's length in front of the handle and square to
the door, so the hand follows the handle's arc (:func:`_swing`). Nothing writes the joint:
the door moves because the hand pulls (or pushes) its handle, and it ends where contact left
it. The verdict reads the hinge's angle against :data:`~cando_sim.physics.controls.DOOR_OPEN_RAD`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from cando_sim.physics import limits
from cando_sim.physics.controls import (
    DOOR_HANDLE_INSET,
    DOOR_PASSING_M,
    DOOR_SWING_RAD,
    HANDLE_HALF_HEIGHT,
    HANDLE_RADIUS,
    KNOB_HALF_HEIGHT,
    KNOB_RADIUS,
    KNOB_TURN_RAD,
    control_value,
    worked_to,
)
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.motion import drawer_label
from cando_sim.physics.robot import (
    ARM_RANGE,
    FINGER_HALF_DEPTH,
    FINGER_LENGTH,
    LEVEL_PITCH,
    ROBOT_CONTYPE,
    lift_for,
)
from cando_sim.physics.verbs.lidding import lift_lid
from cando_sim.physics.verbs.sliding import DRAWER_SEAT_M, push_shut, shut_handle, stopped_by
from cando_sim.physics.workspace import HOVER, JAW_MARGIN, LEVEL_AHEAD, RIM_CLEARANCE
from cando_sim.scene import label_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["operate"]

#: The fingertips stop this far above a knob's bracket, metres.
KNOB_TIP_CLEARANCE = 0.004
#: The fingertips reach this far below a drawer handle's bottom, metres.
HANDLE_TIP_DEPTH = 0.005
#: The base walks round a door's hinge at this speed, metres per second (a person opens a
#: fridge door in about 2 s).
SWING_SPEED = 0.35
#: A pushed door has shut once it is within this of its frame, radians.
DOOR_SHUT_RAD = math.radians(2)
#: A full hand stops this far short of a door's face, then presses this far past it, metres.
PUSH_GAP, PUSH_PRESS = 0.03, 0.05
#: A full hand pushes a door this far inside its free edge, and this far above or below its
#: handle bar (so it passes the bar), and at least this far inside its top and bottom, metres.
PUSH_INSET, PUSH_OFF_HANDLE, PUSH_EDGE = 0.12, 0.15, 0.05
#: A level hand (the fingers pointing ahead) and its load pass a door's handle bar by this much, metres:
#: it pushes as close above or below the bar as its own height allows (a microwave's door is 0.3 m tall).
PUSH_PASS = 0.02
#: A door this far behind the hand's arc has stopped following it, radians.
SWING_LAG = math.radians(10)
#: The base stands this far in front of a door's handle while it swings the door, metres.
SWING_STANDOFF = 0.45
#: What each flag is worked by, for the precondition's message.
_WORKED_BY = {"on": "switch", "open": "door or drawer"}


def operate(ctrl: Controller, entity: str, flag: str, value: bool) -> None:
    """Turns a knob (``flag="on"``) or pulls/pushes a drawer (``"open"``) to ``value`` by contact.

    What the jaws hold is set down here first and taken up again after (one hand); where
    there is no room for it here, the hand is full and that is the failure. A door is shut
    with a full hand as a person shuts one: the hand, and what it holds, push its outer
    face round (:func:`_push_shut`).

    Raises:
        PrimitiveError: ``precondition`` when ``entity`` is not within reach or has no
            control for ``flag``; ``slip`` when the control ends on the wrong side of
            its threshold; a motion's reason when the hand cannot get there.
    """
    control = _check(ctrl, entity, flag)
    servo, space = ctrl.servo, ctrl.space
    if control.kind == "door" and not value and ctrl.holding is not None:
        _push_shut(ctrl, control, entity)
        return
    if control.kind == "lid":
        lift_lid(ctrl, control, entity, value)
        return
    if control.kind == "drawer" and control.solid and ctrl.holding is not None:
        # Set down "here", the held thing would go into the drawer itself: a full hand
        # pushes a drawer shut by its front, and cannot pull one open.
        if value:
            held = label_of(ctrl.holding)
            raise PrimitiveError("precondition", f"the hand is full (holding {held}): {drawer_label(entity)} "
                                 "is pulled open by its handle, with an empty hand")  # fmt: skip
        push_shut(ctrl, control, entity)
        return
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
    lift_at = lift_for(grip_z)
    if control.kind == "door":
        # The robot faces the handle square to the door, however far it is swung.
        out = _door_normal(ctrl, control)
        bx, by = target[:2] + SWING_STANDOFF * out
        heading = math.atan2(-out[1], -out[0])
    elif control.solid:
        # Where the robot stands to grasp the handle shut: the arm's travel covers the
        # drawer's, whichever way it goes and however far it is out now.
        bx, by, heading, _ = space.work_pose(shut_handle(ctrl, control))
    else:
        bx, by, heading, _ = space.work_pose(target[:2])
    hover = space.bounded(lift_at + HOVER)
    # Come down only once the base has backed off: the retracted hand may still be over
    # the fixture (just after a put into it).
    servo.move(lift=max(hover, servo.pose().lift))
    if control.kind == "door" and _behind(ctrl, control):
        # The handle is on the door's far side (a door swung open, seen from its mouth).
        _round_the_door(ctrl, control, then_out=SWING_STANDOFF)
    servo.move(yaw=space.face(heading))
    servo.move(x=bx, y=by)
    servo.move(lift=hover)
    _close_on(ctrl, target[:2], lift_at, width)
    if control.kind == "door" and servo.pose().grip < HANDLE_RADIUS / 2:
        # The jaws closed on nothing: the fingers knocked the free-swinging door as they reached
        # in. Open, draw back, and reach again for the handle where it is now, square to the door.
        servo.move(grip=width / 2 + JAW_MARGIN, blocked_ok=("grip",))
        servo.move(arm=ARM_RANGE[0], blocked_ok=("arm",))
        servo.move(lift=hover, blocked_ok=("lift",))
        target = np.array(geom.xpos)
        out = _door_normal(ctrl, control)
        stand = target[:2] + SWING_STANDOFF * out
        servo.move(yaw=space.face(math.atan2(-out[1], -out[0])))
        servo.move(x=float(stand[0]), y=float(stand[1]))
        _close_on(ctrl, target[:2], lift_at, width)
    q = float(np.ravel(joint.qpos)[0])
    stop = None  # what stopped a door's swing
    if control.kind == "knob":
        goal = KNOB_TURN_RAD if value else 0.0
        wrist = servo.pose().wrist + (goal - q)
        servo.move(wrist=wrist, blocked_ok=("wrist",))
    elif control.kind == "door":
        stop = _swing(ctrl, control, DOOR_SWING_RAD if value else 0.0)
    else:
        goal = worked_to(control) if value else 0.0
        # The drawer slides towards the robot: pulling it out is retracting the arm. A drawer
        # on slides is pulled (or pushed) DRAWER_SEAT_M past its stop, so it ends against it.
        seat = math.copysign(DRAWER_SEAT_M, goal - q) if control.solid else 0.0
        servo.move(arm=max(ARM_RANGE[0], servo.pose().arm - (goal - q) - seat), blocked_ok=("arm",))
        stop = stopped_by(ctrl, control) if control.solid else None
    servo.wait(0.2)
    current = servo.pose().grip
    servo.move(grip=min(ctrl.robot.finger_range[1], current + 2 * JAW_MARGIN), blocked_ok=("grip",))
    # Up until the fingertips clear the dial or handle, then back, then square the wrist.
    tall = 2 * (KNOB_HALF_HEIGHT if control.kind == "knob" else HANDLE_HALF_HEIGHT)
    if control.kind == "door":
        # Step back from the door before rising: its handle's arm is over the fingertips.
        servo.move(arm=max(ARM_RANGE[0], servo.pose().arm - 2 * HANDLE_RADIUS - 2 * JAW_MARGIN), blocked_ok=("arm",))
    rise = lift_at + tall + RIM_CLEARANCE
    # A door's handle and a dial on a cavity's top are outside it: no ceiling over them.
    under = control.kind == "drawer"
    servo.move(lift=space.bounded(space.below_ceiling(rise) if under else rise), blocked_ok=("lift",))
    servo.move(arm=ARM_RANGE[0])
    servo.move(wrist=0.0)
    if control_value(ctrl.physics, control) != value:
        q = float(np.ravel(joint.qpos)[0])
        reads = "on/open" if not value else "off/closed"
        if control.kind == "door":
            # A door stopped by something in its swing is blocked; one that did not follow
            # the hand was too stiff for the grip, and slipped from it.
            if stop is not None:
                raise PrimitiveError("blocked", f"the door of {label_of(entity)} stopped at "
                                     f"{math.degrees(q):.0f}° against {stop} and reads {reads}")  # fmt: skip
            raise PrimitiveError("slip", f"the door of {label_of(entity)} stopped at {math.degrees(q):.0f}° and "
                                 f"reads {reads}: too stiff for the grip, its handle slipped")  # fmt: skip
        if control.solid:
            # As a door: stopped by something, or too stiff for the grip.
            if stop is not None:
                raise PrimitiveError("blocked", f"{drawer_label(entity)} stopped {100 * q:.0f} cm out against "
                                     f"{stop} and reads {reads}")  # fmt: skip
            raise PrimitiveError("slip", f"{drawer_label(entity)} stopped {100 * q:.0f} cm out and reads "
                                 f"{reads}: too stiff for the grip, its handle slipped")  # fmt: skip
        raise PrimitiveError("slip", f"the {control.kind} of {entity} stopped at {q:.2f} and reads {reads}")
    if control.kind == "door" and value and _behind(ctrl, control, of_mouth=True):
        # Back round the free edge to the door's mouth side, and to where the robot works.
        _round_the_door(ctrl, control)
        placement = space.placement_now(ctrl.at)
        if placement is not None:
            ax, ay, ayaw = placement.approach
            servo.move(x=ax, y=ay)
            servo.move(yaw=space.face(ayaw))


def _door_normal(ctrl: Controller, control) -> np.ndarray:
    """The unit vector, in the floor's plane, out of a door's handle side as it is swung now."""
    rot = np.array(ctrl.physics.bind(control.grasp).xmat).reshape(3, 3)
    out = rot[:2, 0]  # the door body's +x: out of its front face
    return out / np.linalg.norm(out)


def _behind(ctrl: Controller, control, *, of_mouth: bool = False) -> bool:
    """Whether the hand is on the handle's side of the door (``of_mouth``) or on the other."""
    hand = np.array(ctrl.physics.bind(ctrl.robot.grip_site).xpos)[:2]
    handle = np.array(ctrl.physics.bind(control.grasp).xpos)[:2]
    side = float(np.dot(hand - handle, _door_normal(ctrl, control)))
    return side > 0 if of_mouth else side < 0


def _round_the_door(ctrl: Controller, control, *, then_out: float = 0.0) -> None:
    """Takes the base (the hand retracted over it) past the door's free edge, on its line;
    then ``then_out`` metres out from the door's handle side, square to it, so that what the
    hand holds clears the free edge on the way to the door's face."""
    # Along the door's own line, past its free edge: from there both its sides are open.
    end = _past_free_edge(ctrl, control)
    ctrl.servo.move(arm=ctrl.space.stowed_arm())  # what the hand holds kept clear of the mast
    if ctrl.space.is_level():
        # A level hand sticks out ahead of the base: led the way the base goes, it keeps to
        # the base's path, not sweeping into the door beside it.
        here = _back_off(ctrl)
        ctrl.servo.move(yaw=ctrl.space.face(math.atan2(end[1] - here[1], end[0] - here[0])))
    ctrl.servo.move(x=float(end[0]), y=float(end[1]))
    if then_out:
        out = end + _door_normal(ctrl, control) * then_out
        ctrl.servo.move(x=float(out[0]), y=float(out[1]))


def _close_on(ctrl: Controller, xy: np.ndarray, lift_at: float, width: float) -> None:
    """Reaches the open jaws over a knob or a handle bar ``width`` across at ``xy``, comes down
    to ``lift_at`` and closes them. Both are round: the jaws close across the approach, the
    fingers passing either side."""
    servo = ctrl.servo
    heading, arm = ctrl.space.aim(xy)
    servo.move(yaw=heading, wrist=0.0, pitch=0.0, grip=width / 2 + JAW_MARGIN)
    servo.move(arm=arm)
    servo.descend(lift_at)
    servo.move(grip=0.0, blocked_ok=("grip",))
    servo.wait(0.2)


def _back_off(ctrl: Controller) -> np.ndarray:
    """Backs the base straight off by as far as a level hand and its load stick out ahead of it,
    so it can turn without sweeping them into what they were at; returns where the base is then."""
    servo = ctrl.servo
    pose = servo.pose()
    back = LEVEL_AHEAD + max(FINGER_LENGTH / 2, ctrl.space.held_half())
    to = np.array([pose.x, pose.y]) - back * np.array([math.cos(pose.yaw), math.sin(pose.yaw)])
    servo.move(x=float(to[0]), y=float(to[1]))
    return to


def _past_free_edge(ctrl: Controller, control) -> np.ndarray:
    """The point on a door's line DOOR_PASSING_M beyond its free edge, as it is swung now."""
    physics = ctrl.physics
    hinge = np.array(physics.bind(control.joint).xanchor)[:2]
    handle = np.array(physics.bind(control.grasp).xpos)[:2]
    along = np.array(physics.bind(control.joint.parent).xmat).reshape(3, 3)[:2, 1]  # hinge -> free edge
    along /= np.linalg.norm(along)
    width = float(np.dot(handle - hinge, along)) + DOOR_HANDLE_INSET
    return hinge + along * (width + DOOR_PASSING_M)


def _door_stopped_by(ctrl: Controller, control) -> str | None:
    """What a door presses against, other than the robot and its own fixture; None if nothing."""
    physics = ctrl.physics
    m, d = physics.model, physics.data
    door = physics.bind(control.joint.parent).element_id
    owners = ctrl.servo.owners()
    for c in d.contact[: d.ncon]:
        for a, b in ((c.geom1, c.geom2), (c.geom2, c.geom1)):
            if m.geom_bodyid[a] == door and m.geom_contype[b] != ROBOT_CONTYPE:
                return owners.get(int(m.geom_bodyid[b])) or physics.model.id2name(int(b), "geom") or "something"
    return None


def _swing(ctrl: Controller, control, goal: float) -> str | None:
    """Walks the held handle round the door's hinge to the angle ``goal``, radians.

    The base circles the hinge, the arm's length and the wrist fixed, so the hand stays
    where the handle was grasped, and the door goes where the hand takes it. Where the door
    falls :data:`SWING_LAG` behind the hand, the swing stops there.

    Returns:
        What the door pressed against when it fell behind (None if nothing, or if it did not).
    """
    servo, physics = ctrl.servo, ctrl.physics
    joint = physics.bind(control.joint)
    hinge = np.array(joint.xanchor)[:2]
    q0 = float(np.ravel(joint.qpos)[0])
    pose = servo.pose()
    rel = np.array([pose.x, pose.y]) - hinge
    radius = float(np.linalg.norm(rel))

    def turn(f: float) -> float:
        # The hinge's axis points down: opening turns the door clockwise seen from above.
        return -(goal - q0) * f

    def at(f: float) -> dict:
        c, s = math.cos(turn(f)), math.sin(turn(f))
        return {"x": hinge[0] + c * rel[0] - s * rel[1], "y": hinge[1] + s * rel[0] + c * rel[1],
                "yaw": pose.yaw + turn(f)}  # fmt: skip

    pressed: list[str] = []  # what the door last pressed against on its way

    def lagging() -> bool:
        # How far the hand has gone, read from the base's angle round the hinge.
        now = servo.pose()
        here = np.array([now.x, now.y]) - hinge
        hand = -math.atan2(rel[0] * here[1] - rel[1] * here[0], float(np.dot(rel, here)))
        against = _door_stopped_by(ctrl, control)
        if against is not None:
            pressed[:] = [against]
        # Behind the hand in the direction it swings (a pushed door may run ahead of it).
        return (float(np.ravel(joint.qpos)[0]) - (q0 + hand)) * math.copysign(1.0, goal - q0) < -SWING_LAG

    duration = max(1.0, radius * abs(goal - q0) / SWING_SPEED)
    if not servo.follow(at, duration, until=lagging):
        # The grip may have slipped off the handle as the door stopped: what it pressed on last.
        return _door_stopped_by(ctrl, control) or next(iter(pressed), None)
    end = at(1.0)
    servo.move(**{k: float(v) for k, v in end.items()}, blocked_ok=("x", "y", "yaw"))
    return None


def _push_shut(ctrl: Controller, control, entity: str) -> None:
    """Shuts a door with the hand full: the hand, and what it holds, push the door's outer
    face near its free edge, and walk it round the hinge to its frame.

    A door swung past square turns its outer face away from the room, so the hand comes at
    it from beyond the free edge, along the door's line, above or below the handle bar.

    Raises:
        PrimitiveError: as :func:`operate`; ``blocked`` when something stops the door.
    """
    servo, space, physics = ctrl.servo, ctrl.space, ctrl.physics
    joint = physics.bind(control.joint)
    handle = np.array(physics.bind(control.grasp).xpos)
    if float(np.ravel(joint.qpos)[0]) <= DOOR_SHUT_RAD:
        return  # already shut
    span = control.span  # the door's bottom and top edges
    below, above = handle[2] - PUSH_OFF_HANDLE, handle[2] + PUSH_OFF_HANDLE
    if space.is_level():
        down, up = space.reach_about_grip()
        below = handle[2] - HANDLE_HALF_HEIGHT - up - PUSH_PASS
        above = handle[2] + HANDLE_HALF_HEIGHT + down + PUSH_PASS
    push_z = below if below >= span[0] + PUSH_EDGE else above
    if push_z > span[1] - PUSH_EDGE:
        raise PrimitiveError("precondition", f"the hand is full, and the door of {label_of(entity)} is too small "
                             "to push shut beside its handle")  # fmt: skip
    limits.check_control(ctrl, entity, float(push_z))
    body, spec = space.thing(ctrl.holding)
    grip = np.array(physics.bind(ctrl.robot.grip_site).xpos)
    centre, _ = space.body_pose(body)
    half = max(spec.extents[:2]) / 2 if spec is not None else 0.05
    # The hand pushes with whichever sticks out further from the grip: a finger or the load.
    ahead = max(FINGER_HALF_DEPTH, float(np.linalg.norm(centre[:2] - grip[:2])) + half)
    out = _door_normal(ctrl, control)
    clear = out * (ahead + PUSH_GAP)  # the grip's offset from the face, the load just clear of it
    edge = _past_free_edge(ctrl, control)
    stand = edge + clear
    along = edge - np.array(joint.xanchor)[:2]  # hinge -> free edge
    level = space.is_level()
    lift = space.bounded(lift_for(float(push_z), LEVEL_PITCH if level else 0.0))
    # Raised first, so the load clears what stands low on the way round.
    servo.move(lift=max(lift, servo.pose().lift), blocked_ok=("lift",))
    behind = _behind(ctrl, control)
    if behind:
        _round_the_door(ctrl, control)
    servo.move(arm=space.stowed_arm())
    if level:
        # A level hand and its load stick out ahead of the base: turned away from the door (backed
        # off first unless it just came round it), the base's move does not sweep them into it, and
        # the last turn, on this side of the door's line, swings them round on this side.
        if not behind:
            _back_off(ctrl)
        servo.move(yaw=space.face(math.atan2(out[1], out[0])))
    servo.move(x=float(stand[0]), y=float(stand[1]))
    servo.move(yaw=space.face(math.atan2(-along[1], -along[0])), lift=lift, blocked_ok=("lift",))
    # Reach back along the face to near the free edge, then lean in until the load touches it.
    servo.move(
        arm=max(ARM_RANGE[0], DOOR_PASSING_M + PUSH_INSET - (LEVEL_AHEAD if level else 0.0)), blocked_ok=("arm",)
    )
    lean = stand - out * (PUSH_GAP + PUSH_PRESS)
    servo.move(x=float(lean[0]), y=float(lean[1]), blocked_ok=("x", "y"))
    stop = _swing(ctrl, control, 0.0)
    servo.move(arm=space.stowed_arm(), blocked_ok=("arm",))
    if control_value(physics, control):
        q = math.degrees(float(np.ravel(joint.qpos)[0]))
        what = f" against {stop}" if stop is not None else ""
        raise PrimitiveError("blocked" if stop else "slip", f"the door of {label_of(entity)} stopped at {q:.0f}°"
                             f"{what} as the full hand pushed it, and reads on/open")  # fmt: skip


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
