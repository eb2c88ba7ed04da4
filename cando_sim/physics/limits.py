"""The robot profile's limits, checked at the thing a primitive acts on.

A profile (:mod:`cando_sim.physics.profiles`) says what a real robot can lift, grasp and
reach. The simulated mechanism is cando-sim's own (a hand that comes in from above and
clamps a plate across), so each limit is measured at the thing, as the real robot would
meet it, never at this hand's approach:

* ``too_heavy``: the load a pick would lift (the thing, and what rests in a prop) exceeds
  ``payload_kg``: "fire hose reel 15.0 kg > stretch3 payload 2.0 kg";
* ``too_wide``: a thing's narrowest extent exceeds ``gripper_aperture_m``: "storage box
  0.30 m > stretch3 gripper aperture 0.13 m". Its narrowest extent, because a real hand
  with a turning wrist takes a thing by its thinnest side (a plate by its rim, a book by
  its spine), or by its handle where the catalogue gives it one (:data:`HANDLE_GRIP_M`: a
  watering can); a thing of a deformable material (cloth, plush, foam) is pinched by a
  fold whatever its size, and a vessel (a catalogue ``prop``: a bowl, a kettle, a pot, a
  basket, whether a scene makes it a place or an object) is taken by its rim or handle, so
  none of those is ever too wide;
* ``out_of_reach``: the thing, where it is grasped or set down, reaches into ``hand_height_m``
  by less than :data:`GRASP_OVERLAP_M` from above (a hand holds a bottle anywhere along its
  height, so its lowest part must be within reach), or lies wholly below it:
  "grasping pill bottle at medicine cabinet: its lowest part is at 1.42 m; stretch3
  reaches up to 1.10 m".

A pick checks all three before the approach (:func:`check_pick`), and names the first
broken in that order with the others in its detail; a put checks the reach where it sets
the thing down (:func:`check_put`), and ``open``/``on`` the height of the knob or handle
(:func:`check_control`). The world is left as it was.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from cando_sim.physics import liquids
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.judge import read_state
from cando_sim.scene import label_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["GRASP_OVERLAP_M", "HANDLE_GRIP_M", "check_pick", "check_put", "check_control"]

#: A thing is within reach where this much of its height lies within the hand's heights, metres.
GRASP_OVERLAP_M = 0.02
#: A handle's thickness across the jaws, metres: what a hand closes on where a thing has one
#: (the catalogue's ``handle``, or a ``handle_length_m`` above 0).
HANDLE_GRIP_M = 0.03


def _rounded(z: float) -> float:
    """A height to the millimetre: a limit is not broken by a rounding error."""
    return round(float(z), 3)


def _m(z: float, limit: float) -> str:
    """A height in metres for a message: to the centimetre, or the millimetre where the limit looks the same."""
    return f"{z:.2f} m" if f"{z:.2f}" != f"{limit:.2f}" else f"{z:.3f} m"


def _mass(physics, body) -> float:
    return float(physics.bind(body).mass)


def _load(ctrl: Controller, name: str) -> float:
    """What a pick of ``name`` lifts, kilograms: the thing, the objects resting in a prop, and the
    liquid in either (a full watering can weighs its water)."""
    world, physics = ctrl.world, ctrl.physics
    # A source's body already weighs the liquid left in it (liquids.state); spheres that
    # landed in it weigh their own.
    st = liquids.state(world, physics) if world.liquid_particles else None
    wet = sum(float(physics.model.body_mass[st.bodies[liquid][ks]].sum())
              for liquid, ks in liquids.held_particles(world, physics, name).items())  # fmt: skip
    if name in world.objects:
        return _mass(physics, world.objects[name]) + wet
    state = read_state(world, physics, ctrl.facts)
    inside = sum(_mass(physics, world.objects[o]) for o in state.contents.get(name, ()) if o in world.objects)
    return _mass(physics, world.places[name].body) + inside + wet


def _height(ctrl: Controller, bottom: float, top: float, what: str) -> str | None:
    lo, hi = ctrl.robot.profile.hand_height_m
    name = ctrl.robot.profile.name
    bottom, top = _rounded(bottom), _rounded(top)
    if bottom + GRASP_OVERLAP_M > hi + 1e-9:
        grip = f", and a hand holds a thing by {GRASP_OVERLAP_M * 100:.0f} cm of it at least" if bottom <= hi else ""
        return f"{what} at {ctrl.at}: its lowest part is at {bottom:.2f} m; {name} reaches up to {hi:.2f} m{grip}"
    if top < lo - 1e-9:
        return f"{what} at {ctrl.at}: its top is at {top:.2f} m; {name} reaches down to {lo:.2f} m"
    return None


def _fail(found: list[tuple[str, str]]) -> None:
    """Raises the first limit found, its detail naming the others too."""
    if found:
        reason, detail = found[0]
        also = "; ".join(d for _, d in found[1:])
        raise PrimitiveError(reason, detail + (f" (also {also})" if also else ""))


def check_pick(ctrl: Controller, name: str, spec, bottom: float, top: float) -> None:
    """Refuses a pick the profile cannot do: too heavy, too wide, or out of reach (in that order).

    Args:
        ctrl: the controller.
        name: the object id or prop.
        spec: the object's catalogue spec (None for a prop, taken by its rim).
        bottom, top: the thing's lowest and highest world heights, metres.

    Raises:
        PrimitiveError: ``too_heavy``, ``too_wide`` or ``out_of_reach``, the first that
            applies, its detail naming every limit broken.
    """
    profile = ctrl.robot.profile
    found = []
    if profile.payload_kg is not None and (load := _load(ctrl, name)) > profile.payload_kg:
        found.append(("too_heavy", f"{label_of(name)} {load:.1f} kg > {profile.name} payload "
                                   f"{profile.payload_kg:.1f} kg"))  # fmt: skip
    # A vessel (a catalogue prop: a bowl, a kettle, a basket) is taken by its rim or handle,
    # whether the scene makes it a place or an object; cloth is pinched by a fold.
    if spec is not None and not spec.material.deformable and spec.kind != "prop":
        handle = spec.attributes.get("handle") or float(spec.attributes.get("handle_length_m", 0.0)) > 0
        width = HANDLE_GRIP_M if handle else float(min(spec.extents))
        if width > profile.gripper_aperture_m + 1e-9:
            found.append(("too_wide", f"{label_of(name)} {width:.2f} m > {profile.name} gripper aperture "
                                      f"{profile.gripper_aperture_m:.2f} m"))  # fmt: skip
    if (far := _height(ctrl, bottom, top, f"grasping {label_of(name)}")) is not None:
        found.append(("out_of_reach", far))
    _fail(found)


def check_put(ctrl: Controller, name: str, bottom: float, top: float) -> None:
    """Refuses to set a thing down where it would span ``bottom`` to ``top`` out of the hand's reach.

    Raises:
        PrimitiveError: ``out_of_reach``.
    """
    if (far := _height(ctrl, bottom, top, f"setting {label_of(name)} down")) is not None:
        _fail([("out_of_reach", far)])


def check_control(ctrl: Controller, entity: str, z: float) -> None:
    """Refuses to work a knob or handle at world height ``z`` outside the hand's heights.

    Raises:
        PrimitiveError: ``out_of_reach``.
    """
    lo, hi = ctrl.robot.profile.hand_height_m
    z = _rounded(z)
    if not lo - 1e-9 <= z <= hi + 1e-9:
        side = f"up to {hi:.2f} m" if z > hi else f"down to {lo:.2f} m"
        _fail([("out_of_reach", f"the control of {label_of(entity)} at {ctrl.at} is at {_m(z, hi if z > hi else lo)}; "
                                f"{ctrl.robot.profile.name} reaches {side}")])  # fmt: skip
