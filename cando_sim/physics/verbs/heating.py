"""``set(d)`` and ``wait()``: switch a heater on on a timer; let time run, heating what is inside."""

from __future__ import annotations

from typing import TYPE_CHECKING

from cando_sim.physics.controls import control_value, set_control
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.judge import read_state
from cando_sim.physics.regions import region_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["heat", "set_timer", "WAIT_S"]

#: How long wait() lets simulated time run, seconds.
WAIT_S = 1.0
#: A prop counts as standing in a heater when its body is this far outside the heater's region at most, metres.
IN_HEATER_MARGIN = 0.05


def set_timer(ctrl: Controller) -> None:
    """Switches on the heater the robot stands at, on a timer that switches it off after a wait.

    Raises:
        PrimitiveError: ``precondition`` when the robot stands at no heater with a switch,
            or at one whose door is open; a motion's reason when its knob cannot be turned.
    """
    at = ctrl.at
    if at is None:
        raise PrimitiveError("precondition", "set needs a heater with a switch: the robot is at no place")
    if at not in ctrl.world.scene.heaters or ctrl.world.control("on", at) is None:
        raise PrimitiveError("precondition", f"set needs a heater with a switch; {at} is not one")
    door = ctrl.world.control("open", at)
    if door is not None and door.kind == "door" and control_value(ctrl.physics, door):
        # A microwave's or an oven's door switch keeps it off while its door is open.
        raise PrimitiveError("precondition", f"{at} does not run with its door open")
    ctrl.operate(at, "on", True)
    ctrl.facts.timers.add(at)


def heat(ctrl: Controller, seconds: float) -> None:
    """Lets time run; what sits in a switched-on heater is heated, then timers switch heaters off."""
    world, physics, facts = ctrl.world, ctrl.physics, ctrl.facts
    ctrl.servo.wait(seconds)
    state = read_state(world, physics, facts)
    hot = [
        loc for loc in world.scene.heaters if (c := world.control("on", loc)) is not None and control_value(physics, c)
    ]
    for loc in hot:
        inside = set(state.contents.get(loc, ()))
        # Props standing in the heater (a plate in the microwave) heat what they hold.
        region = region_of(world, physics, loc)
        for prop, place in world.places.items():
            if place.body is not None and region.contains(ctrl.space.body_pose(place.body)[0], margin=IN_HEATER_MARGIN):
                inside |= set(state.contents.get(prop, ()))
        facts.heated |= inside
    for loc in list(facts.timers):
        # The appliance's own timer turns its dial back: the one joint not moved by the robot.
        control = world.control("on", loc)
        if control is not None:
            set_control(physics, control, False)
        facts.timers.discard(loc)
