"""``pour(t)``: tilt the held container over a target; the target is filled if the mouth was over it.

Only a thing that holds a liquid pours (:func:`holds_liquid`). Liquids are still bookkeeping
here (:class:`~cando_sim.physics.facts.WorldFacts`), not particles (issue 14).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from cando_sim.physics import spills
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.robot import LEVEL_PITCH, lift_for
from cando_sim.physics.workspace import WRIST_LIMIT
from cando_sim.physics.world import PROP_REGION_SHRINK
from cando_sim.scene import label_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["pour", "holds_liquid"]

#: Pitch of the wrist that pours, radians (past a right angle), and the least tilt of the
#: poured container (its axis from vertical) that counts as pouring, radians.
POUR_PITCH, POUR_MIN_TILT = 1.75, math.radians(45)
#: The poured container's mouth passes this high over the target's top, metres.
POUR_CLEARANCE = 0.05
#: The mouth must end within the target's radius plus this, metres.
POUR_MARGIN = 0.05
#: A wrist this close to a quarter turn already holds the jaw axis along the arm, radians.
ALONG_ARM_TOLERANCE = math.radians(30)


def pour(ctrl: Controller, target: str) -> None:
    """Tilts the held container over ``target`` (an object id or a place) and marks it filled.

    A held prop's liquids move into a target place.

    Raises:
        PrimitiveError: ``precondition`` when nothing is held or ``target`` is the held
            thing or not within reach; ``no_liquid``, before the hand moves, when the
            held thing holds no liquid that pours (:func:`holds_liquid`); ``slip`` when the
            container did not tilt far enough; ``unreachable`` when its mouth missed the
            target.
    """
    _check(ctrl, target)
    world, physics, servo, space = ctrl.world, ctrl.physics, ctrl.servo, ctrl.space
    held = ctrl.holding
    if holds_liquid(ctrl, held) is None:
        raise PrimitiveError("no_liquid", f"{label_of(held)} holds no liquid that pours, so nothing reaches "
                                          f"{label_of(target)}")  # fmt: skip
    body, spec = space.thing(held)
    tbody, tspec = space.thing(target)
    if tbody is None:
        # A fixed place (a sink, a bin): pour over the middle of its region, above its walls.
        place = world.places[target]
        tpos = np.array(place.region.center)
        t_top = place.rim_z if place.rim_z is not None else tpos[2]
        t_radius = min(place.region.half[:2])
    elif tspec is not None:
        tpos, _ = space.body_pose(tbody)
        t_top, t_radius = tpos[2] + tspec.extents[2] / 2, max(tspec.extents[:2]) / 2
    else:
        tpos, _ = space.body_pose(tbody)
        place = world.places[target]
        t_top, t_radius = tpos[2] + (place.rim_z or 0.0), place.region.half[0] / PROP_REGION_SHRINK
    height = spec.extents[2] if spec is not None else 2 * (world.places[held].rim_z or 0.03)
    pos, _ = space.body_pose(body)
    hang = float(physics.bind(ctrl.robot.grip_site).xpos[2]) - pos[2]
    mouth = height / 2 - hang  # from the grip centre up to the mouth, metres
    # High enough that no part of the container, turning about the grip, reaches the target.
    width = max(spec.extents[:2]) if spec is not None else 2 * world.places[held].region.half[0]
    swing = math.hypot(width / 2, max(hang + height / 2, mouth))
    grip_z = t_top + POUR_CLEARANCE + swing
    lift_at = lift_for(grip_z, LEVEL_PITCH if space.is_level() else 0.0)
    servo.move(lift=max(servo.pose().lift, space.bounded(lift_at)))
    # Tip sideways, across the arm: tipped along it, the container's back would rise into
    # the arm's beam behind the wrist. So the jaw (pitch) axis goes along the arm, a wrist
    # quarter turn from square; a pan grasped that way already needs no turn.
    now = servo.pose().wrist
    if abs(abs(now) - math.pi / 2) < ALONG_ARM_TOLERANCE:
        wrist = now
    else:
        wrist = now + math.pi / 2 if now + math.pi / 2 <= WRIST_LIMIT else now - math.pi / 2
    spot = np.array(tpos[:2])
    for _ in range(2):  # the mouth swings forward as the hand pitches: stand back by as much
        bx, by, heading, _ = space.work_pose(spot)
        ahead = heading + wrist  # the hand's forward axis
        spot = tpos[:2] - mouth * math.sin(POUR_PITCH) * np.array([math.cos(ahead), math.sin(ahead)])
    servo.move(yaw=space.face(heading))
    servo.move(x=bx, y=by)
    heading, arm = space.aim(spot)
    servo.move(yaw=heading)
    servo.move(arm=arm)
    # Turn once reached out: a wide pan turned close in would sweep into the mast.
    servo.move(wrist=wrist, blocked_ok=("wrist",))
    servo.move(lift=space.bounded(lift_at), blocked_ok=("lift",))
    # Tipped by POUR_PITCH from how the hand holds it (hanging, or level out of a microwave):
    # the container stands upright in either grasp.
    held_pitch = LEVEL_PITCH if space.is_level() else 0.0
    space.pitch_in_place(held_pitch + POUR_PITCH, blocked_ok=("pitch",))
    servo.wait(0.5)
    mat = np.array(physics.bind(body).xmat).reshape(3, 3)
    tilt = math.acos(float(np.clip(mat[2, 2], -1.0, 1.0)))
    # The mouth is height / 2 up the container's axis: from an object's centre, or from a
    # prop's origin at its base (where its height is twice its walls).
    lip = np.array(physics.bind(body).xpos) + mat[:, 2] * (height / 2)
    over = np.linalg.norm(lip[:2] - tpos[:2]) <= t_radius + POUR_MARGIN and lip[2] > t_top - 0.02
    space.pitch_in_place(held_pitch, blocked_ok=("pitch",))
    servo.move(wrist=now, blocked_ok=("wrist",))
    servo.wait(0.3)
    servo.move(arm=space.stowed_arm())
    if tilt < POUR_MIN_TILT:
        raise PrimitiveError("slip", f"{label_of(held)} tilted only {math.degrees(tilt):.0f} degrees")
    if not over:
        raise PrimitiveError("unreachable", f"the mouth of {label_of(held)} missed {label_of(target)}")
    facts = ctrl.facts
    facts.filled.add(target)
    if held in world.places and target in world.places:
        for liquid, at in facts.liquids.items():
            if at == held:
                facts.liquids[liquid] = target
                # Poured out: the held pan's patch is no longer drawn (the level moved).
                spills.hide(world, physics, liquid)


def holds_liquid(ctrl: Controller, held: str) -> str | None:
    """The liquid the held thing can pour, or None: a portable place holds what the scene put
    in it (a pan of oil) or a pour filled it with; an object holds its catalogue fill (a
    kettle's water, ``attributes.fill``), or what a pour filled it with. A thing without
    one (a sponge, a spoon, an empty cup, a spray bottle, whose water leaves only through
    its nozzle) pours nothing."""
    facts = ctrl.facts
    for liquid, at in facts.liquids.items():
        if at == held:
            return liquid
    if held in facts.filled:
        return "what was poured into it"  # a pour records that it filled, not with what
    spec = ctrl.world.object_specs.get(held)
    fill = spec.attributes.get("fill") if spec is not None else None
    return str(fill) if fill else None


def _check(ctrl: Controller, target: str) -> None:
    """The physical preconditions of a pour: something held, and another thing within reach."""
    label = label_of(target)
    if ctrl.holding is None:
        raise PrimitiveError("precondition", f"nothing held to pour into {label}")
    if target == ctrl.holding:
        raise PrimitiveError("precondition", f"cannot pour {label} into itself")
    if target not in ctrl.world.objects and target not in ctrl.world.places:
        raise PrimitiveError("precondition", f"no {label} in this world")
    if not ctrl.space.within_reach(target):
        raise PrimitiveError("precondition", f"{label} is not within reach at {ctrl.at or 'no place'}")
