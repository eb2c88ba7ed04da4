"""Articulated controls: the knobs and drawers that ``on``/``off`` and ``open``/``close`` move.

Every switchable thing in a scene gets a control the robot operates by contact:

* a **knob** (``on``/``off``): a dial on a vertical hinge. The jaws close on it and the
  wrist turns it a quarter turn. It reads *on* past :data:`KNOB_ON_RAD`.
* a **drawer** (``open``/``close``): a door modelled as a drawer front on a slide joint,
  with an upright handle bar. The jaws close on the bar and the arm pulls it out or
  pushes it in. It reads *open* past :data:`DRAWER_OPEN_M`.

Fixed things (fixtures and appliances standing in the room) carry their controls on a
bracket in front of their front face, where the robot faces them. Free objects (a kettle,
a thermos) carry a knob on top: a power dial, or a twist cap for ``open``.

The moving parts touch only the robot (contact bits :data:`ROBOT_ONLY`): a drawer front
never shoves the things beside it, and a dial never snags a passing object.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

__all__ = [
    "Control",
    "add_knob",
    "add_drawer",
    "control_value",
    "set_control",
    "KNOB_ON_RAD",
    "DRAWER_OPEN_M",
    "KNOB_TURN_RAD",
]

#: A knob reads on past this angle, radians; the robot turns it to :data:`KNOB_TURN_RAD`.
KNOB_ON_RAD = math.pi / 4
KNOB_TURN_RAD = math.pi / 2
#: A drawer reads open when pulled out further than this, metres; it opens to :data:`DRAWER_TRAVEL_M`.
DRAWER_OPEN_M = 0.06
DRAWER_TRAVEL_M = 0.12
#: Knob dial: radius and half height, metres.
KNOB_RADIUS, KNOB_HALF_HEIGHT = 0.02, 0.02
#: Drawer handle bar: radius and half height, metres; it stands this far in front of the drawer.
HANDLE_RADIUS, HANDLE_HALF_HEIGHT, HANDLE_STANDOFF = 0.011, 0.035, 0.05
#: Bracket under a front-mounted knob: half extents, metres.
BRACKET_HALF = (0.04, 0.04, 0.008)
#: Friction loss of the control joints (newton or newton metre): they stay where they are put.
KNOB_FRICTIONLOSS, DRAWER_FRICTIONLOSS, FREE_KNOB_FRICTIONLOSS = 0.05, 2.0, 0.004
KNOB_RGBA = (0.85, 0.15, 0.12, 1)
#: contype/conaffinity of moving control parts: they collide with robot geoms (contype 2) only.
ROBOT_ONLY = {"contype": 0, "conaffinity": 2}
HANDLE_RGBA = (0.20, 0.20, 0.22, 1)


@dataclasses.dataclass
class Control:
    """One control as built.

    Attributes:
        flag: ``"on"`` or ``"open"``: the symbolic flag it sets.
        entity: the location name or object id it switches.
        joint: the MJCF hinge (knob) or slide (drawer) joint.
        grasp: the geom the jaws close on (the dial, or the handle bar).
        kind: ``"knob"`` (turned) or ``"drawer"`` (pulled).
    """

    flag: str
    entity: str
    joint: object
    grasp: object
    kind: str = "knob"  # "knob" or "drawer"


def add_knob(parent, *, name: str, pos, bracket: bool, entity: str, flag: str = "on", free: bool = False) -> Control:
    """A dial on a vertical hinge at ``pos`` (the parent's frame), on a bracket if asked.

    A dial on a ``free`` object (a kettle's switch) turns more easily, so turning it does
    not spin the kettle on the table instead.
    """
    x, y, z = pos
    loss = FREE_KNOB_FRICTIONLOSS if free else KNOB_FRICTIONLOSS
    if bracket:
        parent.add("geom", name=f"{name}_bracket", type="box", size=BRACKET_HALF, pos=(x, y, z - BRACKET_HALF[2]),
                   rgba=HANDLE_RGBA)  # fmt: skip
    dial = parent.add("body", name=name, pos=(x, y, z + KNOB_HALF_HEIGHT))
    joint = dial.add("joint", name=f"{name}_hinge", type="hinge", axis=(0, 0, 1), range=(-0.3, 2.0), limited=True,
                     damping=0.002 if free else 0.05, frictionloss=loss, armature=0.002)  # fmt: skip
    grasp = dial.add("geom", name=f"{name}_dial", type="cylinder", size=(KNOB_RADIUS, KNOB_HALF_HEIGHT),
                     rgba=KNOB_RGBA, mass=0.02, friction=(1.0, 0.05, 0.001), condim=4, **ROBOT_ONLY)  # fmt: skip
    # A pointer shows which way the dial faces: along the front when off, turned when on.
    dial.add("geom", name=f"{name}_pointer", type="box", size=(0.018, 0.004, 0.003),
             pos=(0.008, 0, KNOB_HALF_HEIGHT), rgba=(0.98, 0.98, 0.98, 1), contype=0, conaffinity=0,
             mass=0.001)  # fmt: skip
    return Control(flag, entity, joint, grasp, kind="knob")


def add_drawer(parent, *, name: str, front, yaw: float, entity: str, rgba) -> Control:
    """A drawer whose front face sits at ``front`` (the parent's frame) facing along ``yaw``.

    It slides out along its facing direction, up to :data:`DRAWER_TRAVEL_M`.
    """
    depth, half_w, half_h = 0.12, 0.08, 0.04
    c, s = math.cos(yaw), math.sin(yaw)
    fx, fy, fz = front
    centre = (fx - c * depth / 2, fy - s * depth / 2, fz)
    drawer = parent.add("body", name=name, pos=centre, euler=(0, 0, yaw))
    joint = drawer.add("joint", name=f"{name}_slide", type="slide", axis=(1, 0, 0), range=(0.0, DRAWER_TRAVEL_M + 0.02),
                       limited=True, damping=5.0, frictionloss=DRAWER_FRICTIONLOSS, armature=0.05)  # fmt: skip
    shade = tuple(float(v) * 0.8 for v in rgba[:3]) + (1.0,)
    drawer.add("geom", name=f"{name}_box", type="box", size=(depth / 2, half_w, half_h), rgba=shade, mass=0.4,
               **ROBOT_ONLY)  # fmt: skip
    # An arm from the front face out to an upright bar the jaws close on.
    drawer.add("geom", name=f"{name}_arm", type="box", size=(HANDLE_STANDOFF / 2, 0.008, 0.008),
               pos=(depth / 2 + HANDLE_STANDOFF / 2, 0, HANDLE_HALF_HEIGHT - 0.008), rgba=HANDLE_RGBA,
               mass=0.02, **ROBOT_ONLY)  # fmt: skip
    grasp = drawer.add("geom", name=f"{name}_handle", type="cylinder", size=(HANDLE_RADIUS, HANDLE_HALF_HEIGHT),
                       pos=(depth / 2 + HANDLE_STANDOFF, 0, 0), rgba=HANDLE_RGBA, mass=0.03,
                       friction=(1.0, 0.05, 0.001), condim=4, **ROBOT_ONLY)  # fmt: skip
    return Control("open", entity, joint, grasp, kind="drawer")


def control_value(physics, control: Control) -> bool:
    """Whether a control reads on or open now (a knob turned, a drawer pulled out)."""
    q = float(np.ravel(physics.bind(control.joint).qpos)[0])
    return q > (KNOB_ON_RAD if control.kind == "knob" else DRAWER_OPEN_M)


def set_control(physics, control: Control, value: bool) -> None:
    """Puts a control at its on/open or off/closed position (the initial state only)."""
    if control.kind == "knob":
        q = KNOB_TURN_RAD if value else 0.0
    else:
        q = DRAWER_TRAVEL_M if value else 0.0
    physics.bind(control.joint).qpos = q
