"""``wipe(s)``: sweep the held tool over a spill; the spill is gone once the tool has passed over it."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.regions import region_of
from cando_sim.physics.robot import ARM_RANGE, lift_for
from cando_sim.physics.world import PUDDLE_RADIUS
from cando_sim.scene import label_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["wipe"]

#: How far a wipe sweeps to each side of the spill's centre, metres.
WIPE_SWEEP = 0.09
#: The tool is pressed this far below the surface it wipes (it stops on contact), metres.
WIPE_PRESS = 0.004
#: A tool wipes where its bottom is within this of the surface, metres.
WIPE_CONTACT = 0.015


def wipe(ctrl: Controller, spill: str) -> None:
    """Sweeps the held tool back and forth over ``spill``; it is wiped if the tool touched it.

    Raises:
        PrimitiveError: ``precondition`` when nothing (or a prop) is held, or ``spill`` is
            no spill within reach; ``unreachable`` when the tool never touched it.
    """
    _check(ctrl, spill)
    world, physics, servo, space = ctrl.world, ctrl.physics, ctrl.servo, ctrl.space
    tool = ctrl.holding
    body, spec = space.thing(tool)
    puddle = np.array(physics.bind(world.puddles[spill]).xpos)
    region = region_of(world, physics, space.at)
    surface = float(puddle[2])
    pos, _ = space.body_pose(body)
    hang = float(physics.bind(ctrl.robot.grip_site).xpos[2]) - pos[2]
    lift_at = lift_for(surface + spec.extents[2] / 2 - WIPE_PRESS + hang)
    tallest = max((z for z in space.tops(region, tool)), default=region.center[2])
    bx, by, heading, _ = space.work_pose(puddle[:2])
    servo.move(lift=space.below_ceiling(space.hover(lift_at, clear_z=tallest)))
    servo.move(yaw=space.face(heading))
    servo.move(x=bx, y=by)
    heading, arm = space.aim(puddle[:2])
    servo.move(yaw=heading)
    start = float(np.clip(arm - WIPE_SWEEP, *ARM_RANGE))
    servo.move(arm=start)
    servo.descend(lift_at)
    swept = False
    for end in (arm + WIPE_SWEEP, arm - WIPE_SWEEP, arm):
        end = float(np.clip(end, *ARM_RANGE))
        now = servo.pose().arm
        for f in np.linspace(0.25, 1.0, 4):
            servo.move(arm=now + f * (end - now), blocked_ok=("arm",))
            p, _ = space.body_pose(body)
            low = p[2] - spec.extents[2] / 2 <= surface + WIPE_CONTACT
            over = np.linalg.norm(p[:2] - puddle[:2]) <= PUDDLE_RADIUS + max(spec.extents[:2]) / 2
            swept = swept or (low and over)
    servo.move(lift=space.hover(lift_at, clear_z=tallest))
    servo.move(arm=space.stowed_arm())
    if not swept:
        raise PrimitiveError("unreachable", f"the {label_of(tool)} never touched the {label_of(spill)}")
    ctrl.facts.liquids[spill] = None
    rgba = physics.bind(world.puddles[spill]).rgba
    rgba[3] = 0.0  # wiped: the puddle is no longer drawn


def _check(ctrl: Controller, spill: str) -> None:
    """The physical preconditions of a wipe: a thing in the jaws, and a spill within reach."""
    label = label_of(spill)
    if ctrl.holding is None:
        raise PrimitiveError("precondition", f"nothing held to wipe the {label} with")
    if ctrl.holding not in ctrl.world.objects:
        raise PrimitiveError("precondition", f"the held {ctrl.holding} is a place, not a thing to wipe with")
    if spill not in ctrl.facts.liquids:
        raise PrimitiveError("precondition", f"{label} is not a spill")
    where = ctrl.facts.liquids[spill]
    if where is None:
        raise PrimitiveError("precondition", f"the {label} is wiped already")
    if not ctrl.space.within_reach(spill):
        raise PrimitiveError("precondition", f"the {label} is in {where}, not within reach at {ctrl.at or 'no place'}")
