"""``go(l)``: drive to a place's approach pose through the open middle of the room."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.robot import BASE_HEIGHT, lift_for
from cando_sim.physics.workspace import TRAVEL_LIFT
from cando_sim.scene import label_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["go"]

#: Radius of the open middle the robot drives through between places, metres.
HUB_RADIUS = 0.3
#: A carried thing's bottom stays this far above the floor while driving, metres.
CARRY_FLOOR_CLEARANCE = 0.15


def go(ctrl: Controller, loc: str) -> None:
    """Drives to a place's approach pose through the open middle of the room.

    Raises:
        PrimitiveError: ``precondition`` when ``loc`` is no place of this world or is the
            prop in the jaws; ``unreachable`` when it has no approach pose.
    """
    if loc not in ctrl.world.places:
        raise PrimitiveError("precondition", f"no place named {loc!r} in this world")
    if loc == ctrl.holding:
        raise PrimitiveError("precondition", f"cannot go to {label_of(loc)}: the robot is carrying it")
    servo, space = ctrl.servo, ctrl.space
    placement = space.placement_now(loc)
    if placement is None:
        raise PrimitiveError("unreachable", f"{loc} has no approach pose")
    servo.move(arm=space.stowed_arm())
    pose = servo.pose()
    ax, ay, ayaw = placement.approach
    # The base is holonomic: it backs straight out to the open middle (hub) without
    # turning, turns there only (a carried broom sweeps a wide circle), then drives
    # radially out to the place. Places face the centre, so radial legs never cross one.
    hub_here = np.array([pose.x, pose.y])
    if np.linalg.norm(hub_here) > HUB_RADIUS:
        hub_here = hub_here / np.linalg.norm(hub_here) * HUB_RADIUS
    hub_there = np.array([ax, ay]) / max(np.hypot(ax, ay), 1e-9) * HUB_RADIUS
    servo.move(x=float(hub_here[0]), y=float(hub_here[1]))
    # Travel at a middle height, or higher where a load would hang too low.
    servo.move(lift=_travel_lift(ctrl))
    servo.move(yaw=space.face(ayaw))
    servo.move(x=float(hub_there[0]), y=float(hub_there[1]))
    servo.move(x=ax, y=ay)
    servo.move(yaw=space.face(ayaw))
    space.at = loc


def _travel_lift(ctrl: Controller) -> float:
    """Lift target for driving: TRAVEL_LIFT, or high enough that a load clears the floor."""
    lift = TRAVEL_LIFT - BASE_HEIGHT
    if ctrl.holding is not None:
        body, spec = ctrl.space.thing(ctrl.holding)
        pos, _ = ctrl.space.body_pose(body)
        half = spec.extents[2] / 2 if spec is not None else 0.03
        grip_z = float(ctrl.physics.bind(ctrl.robot.grip_site).xpos[2])
        tips_above = grip_z - (pos[2] - half)  # grip to bottom
        lift = max(lift, lift_for(CARRY_FLOOR_CLEARANCE + tips_above, ctrl.servo.pose().pitch))
        # A load is never lowered on the way: going down only shakes a pinched thing loose.
        lift = max(lift, ctrl.servo.pose().lift)
    return float(min(lift, ctrl.robot.lift_range[1] - BASE_HEIGHT))
