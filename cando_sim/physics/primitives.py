"""Scripted primitives: each plan verb as a small sequence of ramped motions of the robot's actuators.

Objects move only through contacts: ``pick`` closes force-limited jaws on the object and
lifts it; ``put`` lowers it onto a free spot and opens the jaws from where they are;
switches, drawers, wiping and pouring are done with the jaws and wrist (see the README's
table of verbs). The :class:`Controller` assembles three layers:

* :mod:`.motion`: the servo (ramped motions, stepping, settling, what a stall ran into);
* :mod:`.workspace`: the geometry of where the robot works (reach, work poses, lifts);
* :mod:`.verbs`: one module per verb, each checking its physical preconditions first.

A primitive that cannot be carried out raises :class:`PrimitiveError` with a reason
(precondition, slip, drop, collision, blocked, unreachable, timeout, instability); the runner
turns it into a verdict, never a crash.
"""

from __future__ import annotations

from cando_sim.physics import liquids
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.facts import WorldFacts
from cando_sim.physics.motion import Servo
from cando_sim.physics.robot import Robot
from cando_sim.physics.verbs import going, heating, operating, picking, pouring, putting, wiping
from cando_sim.physics.verbs.heating import WAIT_S
from cando_sim.physics.workspace import Workspace

__all__ = ["Controller", "PrimitiveError", "WAIT_S"]


class Controller:
    """Drives one world's robot in one physics instance, one plan verb at a time.

    Attributes:
        world: the compiled world.
        physics: its physics instance.
        robot: the world's robot.
        servo: the motion layer (:class:`~cando_sim.physics.motion.Servo`).
        space: where the robot works (:class:`~cando_sim.physics.workspace.Workspace`).
        facts: what the verbs record because physics cannot show it (liquids, fills,
            heat, timers).

    Args:
        world: the compiled world.
        physics: a physics instance of it.
        observer: called as ``observer(physics, sim_time)`` after every chunk of steps.
    """

    def __init__(self, world, physics, observer=None):
        self.world = world
        self.physics = physics
        self.robot: Robot = world.robot
        self.facts = WorldFacts.initial(world)
        if world.liquid_particles:  # the liquids in their sources, their weight on the sources
            liquids.state(world, physics)
        self.servo = Servo(world, physics, observer=observer)
        self.space = Workspace(world, physics, self.servo, self.facts)

    # -- state ---------------------------------------------------------------------------
    @property
    def at(self) -> str | None:
        """The place the robot works at, or None before the first go."""
        return self.space.at

    @property
    def holding(self) -> str | None:
        """The object id or portable location in the jaws, or None."""
        return self.servo.holding

    @property
    def sim_time(self) -> float:
        """Simulated seconds stepped so far."""
        return self.servo.sim_time

    @property
    def buckled(self) -> set[str]:
        """Flimsy supports that gave way under their load."""
        return self.servo.buckled

    # -- time ------------------------------------------------------------------------------
    def wait(self, seconds: float) -> None:
        """Lets ``seconds`` of simulated time run, the robot holding its pose."""
        self.servo.wait(seconds)

    def settle(self, max_s: float, *, quiet_s: float) -> float:
        """Steps until every free body has been at rest for ``quiet_s``, or ``max_s`` has passed.

        Returns:
            The simulated seconds spent.
        """
        return self.servo.settle(max_s, quiet_s=quiet_s)

    # -- the verbs -------------------------------------------------------------------------
    def go(self, loc: str) -> None:
        """``go(loc)``: drives to the place's approach pose (:mod:`.verbs.going`)."""
        going.go(self, loc)

    def pick(self, name: str, bound_for: str | None = None) -> None:
        """``pick(name)``: grasps an object id or a prop within reach (:mod:`.verbs.picking`).

        ``bound_for`` is where the plan puts it next, when known: the grasp is chosen to set it
        down there (a level one for a microwave)."""
        picking.pick(self, name, bound_for)

    def put(self, name: str) -> None:
        """``put(name)``: sets the held thing (its id or written name) down here (:mod:`.verbs.putting`)."""
        putting.put(self, name)

    def operate(self, entity: str, flag: str, value: bool) -> None:
        """``on``/``off`` (``flag="on"``) or ``open``/``close`` (``"open"``) of ``entity`` (:mod:`.verbs.operating`)."""
        operating.operate(self, entity, flag, value)

    def wipe(self, spill: str) -> None:
        """``wipe(spill)``: sweeps the held tool over a spill within reach (:mod:`.verbs.wiping`)."""
        wiping.wipe(self, spill)

    def pour(self, target: str) -> None:
        """``pour(target)``: tilts the held container over a target within reach (:mod:`.verbs.pouring`)."""
        pouring.pour(self, target)

    def set_timer(self) -> None:
        """``set(d)``: switches on the heater here, on a timer (:mod:`.verbs.heating`)."""
        heating.set_timer(self)

    def heat(self, seconds: float) -> None:
        """``wait()``: lets time run, heats what is in switched-on heaters, runs out timers."""
        heating.heat(self, seconds)
