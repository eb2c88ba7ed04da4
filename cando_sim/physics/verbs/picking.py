"""``pick(o)``: close force-limited jaws on a thing by contact, lift it, and confirm the grasp."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from cando_sim.physics import limits
from cando_sim.physics.controls import KNOB_HALF_HEIGHT
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.judge import read_state
from cando_sim.physics.motion import FLAT_HEIGHT
from cando_sim.physics.regions import region_of
from cando_sim.physics.robot import (
    ARM_RANGE,
    BASE_HEIGHT,
    FINGER_HALF_DEPTH,
    FINGER_LENGTH,
    GRIP_DROP,
    LEVEL_PITCH,
    lift_for,
)
from cando_sim.physics.workspace import (
    ARM_HALF,
    FINGER_THICKNESS,
    FINGERTIP_CLEARANCE,
    JAW_MARGIN,
    LEVEL_AHEAD,
    LEVEL_BELOW,
    PALM_REACH,
    TRAVEL_LIFT,
    hanging_grip,
)
from cando_sim.physics.world import BIN_INSET, PROP_REGION_SHRINK
from cando_sim.scene import label_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["pick"]

#: Things thinner than FLAT_HEIGHT are pinched with the fingertips this far above the support, metres.
FLAT_TIP_CLEARANCE = 0.0015
#: A wiping tool is taken with this share of its height below the fingertips.
TOOL_FACE_SHARE = 0.5
#: Round things are tried from this many directions over half a turn.
JAW_ANGLES = 8
#: Neighbours farther than this from the grasped thing cannot meet the open fingers, metres.
OBSTACLE_RADIUS = 0.5
#: Clearance beyond which a jaw direction is as good as any other, metres.
JAW_ROOM = 0.03
#: How far the robot lifts a grasped object off its support, metres.
LIFT_OFF = 0.12
#: How far a level hand lifts a grasped thing off its support (under a roof: less), metres.
LEVEL_LIFT_OFF = 0.03
#: A level hand's pads must close on at least this much of a thing's height, metres: its palm
#: keeps them LEVEL_BELOW off the support, so a plate (2 cm) is too flat to pinch from the side.
LEVEL_PINCH_MIN = 0.01


def pick(ctrl: Controller, name: str, bound_for: str | None = None) -> None:
    """Approaches, closes the jaws on ``name`` (an object id or a prop) by contact, and lifts it.

    The hand hangs from above and closes on the thing from over it, unless the place it is
    taken from, or ``bound_for`` (where the plan puts it next), has no room for that hand
    (:meth:`.Workspace.needs_level`): then it turns level and closes on it from the front,
    as it must hold the thing to set it down there.

    Raises:
        PrimitiveError: ``precondition`` when the robot is at no place, the hand is full,
            or nothing of that name is within reach; ``unreachable`` for a liquid or for a
            thing the jaws or the hand cannot reach; ``slip`` when it is not between both
            jaws after the lift.
    """
    _check(ctrl, name)
    world, physics, servo, space = ctrl.world, ctrl.physics, ctrl.servo, ctrl.space
    body, spec = space.thing(name)
    pos, yaw = space.body_pose(body)
    if spec is not None:
        ex = spec.extents
    else:
        h = world.places[name].region.half
        ex = (2 * h[0] / PROP_REGION_SHRINK, 2 * h[1] / PROP_REGION_SHRINK, 0.03)
    bottom = pos[2] - ex[2] / 2 if spec is not None else pos[2]
    # The robot's limits are judged at the thing, before the approach: not at where this
    # robot's hand, coming in from above, has to be.
    limits.check_pick(ctrl, name, spec, float(bottom), float(bottom + ex[2]))
    if space.needs_level(space.at, name) or space.needs_level(bound_for, name):
        _pick_level(ctrl, name, body, spec, pos, yaw, ex, float(bottom))
        return
    # Grasp at mid-height, but high enough that the palm (at the fingers' root) passes over
    # the object's top, and never so low that the fingertips hit the support.
    top_of = bottom + ex[2]
    if any(c.joint.parent.parent is body for c in world.controls.values()):
        top_of += 2 * KNOB_HALF_HEIGHT  # a dial on top of it (a kettle's switch)
    # Flat things (a knife, a card) are pinched with the fingertips almost on the support.
    tips_up = FINGERTIP_CLEARANCE if ex[2] >= FLAT_HEIGHT else min(FLAT_TIP_CLEARANCE, 0.15 * ex[2])
    if name in world.scene.tools and spec is not None:
        # A tool that wipes (a sponge, a cloth) is taken by its upper part: its face stands
        # below the fingertips, so a wipe presses the tool on the surface, not the fingers.
        tips_up = max(tips_up, TOOL_FACE_SHARE * ex[2])
    grip_z = bottom + hanging_grip(ex[2], top_of - bottom, tips_up)
    if spec is None:
        grip_z = bottom + FINGER_LENGTH / 2 + FINGERTIP_CLEARANCE
    lift_at = lift_for(grip_z)
    # The beam runs out over the walls of what holds the thing, and the fingertips reach
    # TIPS_DROP below it: deeper down, a thing tall enough is held higher up, else out of reach.
    inside = read_state(world, physics, ctrl.facts).location_of(name)
    floor = space.beam_floor(inside)
    if floor is not None and lift_at < floor:
        top = bottom + ex[2]
        grip_z = floor + BASE_HEIGHT - GRIP_DROP
        if grip_z - FINGER_LENGTH / 2 > top - limits.GRASP_OVERLAP_M:
            rim = space.rim_top(inside)
            raise PrimitiveError("out_of_reach", f"{label_of(name)} lies in {label_of(inside)} with its top "
                                 f"{rim - top:.2f} m below its rim ({rim:.2f} m): with the beam over the rim, "
                                 f"the fingertips reach down to {grip_z - FINGER_LENGTH / 2:.2f} m")  # fmt: skip
        lift_at = floor
    # The beam descends GRIP_DROP over the grip: keep its line off anything taller than that.
    bx, by, heading, arm = space.work_pose(pos[:2], height=grip_z + GRIP_DROP - ARM_HALF, skip=name)
    close_axis, width = _jaw_axis(ctrl, name, pos, yaw, ex, spec, across=heading + math.pi / 2)
    top = bottom + ex[2] if spec is not None else bottom + 0.03
    region = region_of(world, physics, space.at)
    hover = space.below_ceiling(space.hover(lift_at, clear_z=max([top, *space.tops(region, name)])), need=lift_at)
    servo.move(lift=hover)
    servo.move(yaw=space.face(heading))
    servo.move(x=bx, y=by)
    heading, arm = space.aim(pos[:2])
    wrist = math.remainder(close_axis - heading - math.pi / 2, math.pi)
    servo.move(yaw=heading, wrist=wrist, grip=min(ctrl.robot.finger_range[1], width / 2 + JAW_MARGIN))
    servo.move(arm=arm)
    servo.descend(lift_at)
    servo.move(grip=0.0, blocked_ok=("grip",))
    servo.wait(0.3)
    # Lift clear of the walls and neighbours it will pass on the way out.
    below = max(0.0, grip_z - FINGER_LENGTH / 2 - bottom)
    tallest = max(space.tops(region, name), default=None)
    try:
        out = max(lift_at + LIFT_OFF, space.hover(lift_at, clear_z=tallest, below=below))
    except PrimitiveError:
        out = lift_at + LIFT_OFF
    servo.holding = name  # the lift carries it from here: its weight is fed forward, its ramps gentle
    servo.move(lift=space.below_ceiling(out))
    _confirm(ctrl, name, spec)


def _confirm(ctrl: Controller, name: str, spec) -> None:
    """After the lift: the thing between both jaws, drawn in for carrying, or a ``slip``."""
    servo, space = ctrl.servo, ctrl.space
    servo.wait(0.3)
    state = read_state(ctrl.world, ctrl.physics, ctrl.facts)
    held = state.held == name if spec is not None else _prop_held(ctrl, name)
    if not held:
        servo.holding = None
        servo.move(grip=ctrl.robot.finger_range[1] / 2, blocked_ok=("grip",))
        if space.is_level():
            servo.move(arm=ARM_RANGE[0])  # out of the cavity before rising
        servo.move(lift=TRAVEL_LIFT - BASE_HEIGHT)
        raise PrimitiveError("slip", f"{name} is not between both jaws after the lift")
    servo.holding = name
    servo.move(arm=space.stowed_arm())


def _pick_level(ctrl: Controller, name: str, body, spec, pos, yaw: float, ex, bottom: float) -> None:
    """A pick with the hand level: square on, the jaws across the approach, the fingers
    sliding in either side of the thing from the front, the palm stopping short of it.

    An object is held at mid-height, a prop by its walls just over its base; the hand lifts
    it LEVEL_LIFT_OFF (less under a low roof) and draws it out.
    """
    world, servo, space = ctrl.world, ctrl.servo, ctrl.space
    low = bottom + LEVEL_BELOW + FINGERTIP_CLEARANCE  # the palm, behind the thing, just over the support
    if spec is not None:
        grip_z = max(low, float(pos[2]))
    else:
        rim = world.places[name].rim_z
        grip_z = max(low, bottom + (rim or 0.0) / 2)
    top = bottom + (ex[2] if spec is not None else (world.places[name].rim_z or 0.0))
    if top - (grip_z - FINGER_HALF_DEPTH) < LEVEL_PINCH_MIN:
        raise PrimitiveError("unreachable", f"{label_of(name)} stands {top - bottom:.3f} m high: too flat for the "
                             f"level hand it takes to pinch from the side (its palm keeps its pads off the "
                             f"support; a pinch of the rim from above and below needs a wrist roll this hand "
                             f"lacks)")  # fmt: skip
    # The fingers come in level from the front: they pass over the walls of what holds the thing,
    # or cannot get to it.
    inside = read_state(world, ctrl.physics, ctrl.facts).location_of(name)
    # A cavity's walls reach its roof: it is entered from the front, not over them.
    walls = space.rim_top(inside) if inside is not None and world.places[inside].ceiling_z is None else None
    if walls is not None and walls > grip_z - FINGER_HALF_DEPTH:
        raise PrimitiveError("unreachable", f"{label_of(name)} is inside the walls of {inside} (up to {walls:.2f} m): "
                             f"the level hand it takes cannot reach in past them")  # fmt: skip
    lift_at = lift_for(grip_z, LEVEL_PITCH)
    bx, by, heading, _ = space.work_pose(pos[:2])
    servo.move(arm=ARM_RANGE[0])
    servo.move(yaw=space.face(heading))
    servo.move(x=bx, y=by)
    heading, arm = space.aim(pos[:2], ahead=LEVEL_AHEAD)
    round_ = _is_round(spec, ex)
    across, along = _extent(ex, yaw, heading + math.pi / 2, round_), _extent(ex, yaw, heading, round_)
    if across / 2 + JAW_MARGIN > ctrl.robot.finger_range[1]:
        raise PrimitiveError("unreachable", f"{name} is {across:.2f} m across the level jaws; they open to "
                             f"{2 * ctrl.robot.finger_range[1]:.2f} m")  # fmt: skip
    # The hand turns level over the base, clear of everything (its grip swings LEVEL_AHEAD
    # forward), then comes down (or up) to the thing's height, under the roof where there is one.
    servo.move(yaw=heading, wrist=0.0, pitch=LEVEL_PITCH, grip=across / 2 + JAW_MARGIN)
    servo.move(lift=space.below_ceiling(space.bounded(lift_at), need=lift_at))
    # The fingers pass either side; the palm stops short of the near side of a deep thing.
    servo.move(arm=max(ARM_RANGE[0], arm - max(0.0, along / 2 - (PALM_REACH - JAW_MARGIN))))
    servo.move(grip=0.0, blocked_ok=("grip",))
    servo.wait(0.3)
    servo.holding = name  # the lift carries it from here
    servo.move(lift=space.below_ceiling(lift_at + LEVEL_LIFT_OFF))
    _confirm(ctrl, name, spec)


def _extent(ex, yaw: float, axis: float, round_: bool) -> float:
    """Width of a thing ``ex`` big, turned ``yaw``, along a horizontal ``axis`` (both radians), metres."""
    if round_:
        return float(ex[0])
    a = axis - yaw
    return abs(ex[0] * math.cos(a)) + abs(ex[1] * math.sin(a))


def _is_round(spec, ex) -> bool:
    """Whether a thing is round seen from above (the jaws may take it from any side)."""
    return spec is not None and (
        spec.shape in ("sphere", "revolve") or (spec.shape in ("cylinder", "ellipsoid") and abs(ex[0] - ex[1]) < 0.005)
    )


def _check(ctrl: Controller, name: str) -> None:
    """The physical preconditions of a pick: a free hand, and the thing within reach."""
    at, label = ctrl.at, label_of(name)
    if at is None:
        raise PrimitiveError("precondition", f"nothing named {label!r} within reach: the robot is at no place")
    if ctrl.holding is not None:
        raise PrimitiveError("precondition", f"the hand already holds {label_of(ctrl.holding)}")
    if name in ctrl.facts.liquids:
        where = ctrl.facts.liquids[name] or "nowhere"
        raise PrimitiveError("unreachable", f"{label} is a liquid in {where}: the jaws cannot hold it")
    if name not in ctrl.world.objects and name not in ctrl.world.places:
        raise PrimitiveError("precondition", f"no {label} in this world")
    if name in ctrl.world.places and ctrl.world.places[name].body is None:
        raise PrimitiveError("precondition", f"{name} is a fixed place: the jaws cannot lift it")
    if not ctrl.space.within_reach(name):
        raise PrimitiveError("precondition", f"nothing named {label!r} within reach at {at}")


def _jaw_axis(ctrl: Controller, name, pos, yaw, ex, spec, *, across: float) -> tuple[float, float]:
    """The direction the jaws close along, and the width they close on.

    Round things can be taken from any side; boxes across one of their two sides. Of the
    ways that fit the jaws, the one whose open fingers land farthest from neighbours and
    walls wins; then, for a thing lying flat, the narrower side; then closing across the
    approach.
    """
    if _is_round(spec, ex):
        options = [(across + k * math.pi / JAW_ANGLES, ex[0]) for k in range(JAW_ANGLES)]
    else:
        options = [(yaw, ex[0]), (yaw + math.pi / 2, ex[1])]
    fitting = [(c, w) for c, w in options if w / 2 + JAW_MARGIN <= ctrl.robot.finger_range[1]]
    if ctrl.world.places[ctrl.at].ceiling_z is not None and fitting:
        # Under a shelf the hand comes in from the side: a leading finger would push the
        # object away, so the jaws straddle it across the approach.
        square = min(abs(math.remainder(c - across, math.pi)) for c, _ in fitting)
        fitting = [(c, w) for c, w in fitting if abs(math.remainder(c - across, math.pi)) <= square + 1e-6]
    if not fitting:
        raise PrimitiveError("unreachable", f"{name} is {min(ex[0], ex[1]):.2f} m wide; the jaws open to "
                             f"{2 * ctrl.robot.finger_range[1]:.2f} m")  # fmt: skip
    obstacles = _obstacles(ctrl, name, tips_z=pos[2] - ex[2] / 2)
    lying = ex[2] <= min(ex[0], ex[1])

    def score(option):
        axis, width = option
        d = np.array([math.cos(axis), math.sin(axis)])
        reach = min(ctrl.robot.finger_range[1], width / 2 + JAW_MARGIN) + FINGER_THICKNESS
        clear = min((f(pos[:2] + sign * reach * d) for f in obstacles for sign in (1, -1)), default=1.0)
        skew = abs(math.remainder(axis - across, math.pi))
        # Room first, then (for a thing lying flat) the narrow side: a pencil across, not
        # end to end; then square on.
        narrow = -round(width, 3) if lying else 0.0
        return (round(min(clear, JAW_ROOM), 3), narrow, -skew)

    return max(fitting, key=score)


def _obstacles(ctrl: Controller, name: str, tips_z: float):
    """Clearance functions (metres, negative inside) of what the open fingers must miss."""
    world, physics, space = ctrl.world, ctrl.physics, ctrl.space
    out = []
    here = space.body_pose(space.thing(name)[0])[0][:2]
    for o, body in world.objects.items():
        if o == name or o in ctrl.facts.liquids:
            continue
        p, _ = space.body_pose(body)
        ex = world.object_specs[o].extents
        if p[2] + ex[2] / 2 > tips_z and np.linalg.norm(p[:2] - here) < OBSTACLE_RADIUS:
            r = max(ex[:2]) / 2
            out.append(lambda q, p=p[:2], r=r: float(np.linalg.norm(q - p) - r))
    place = world.places[space.at]
    if place.body is not None and place.rim_z is not None and place.round:
        centre, _ = space.body_pose(place.body)
        radius = place.region.half[0] / PROP_REGION_SHRINK
        out.append(lambda q, c=centre[:2], r=radius: float(r - np.linalg.norm(q - c)))
    elif place.rim_z is not None:
        region = region_of(world, physics, space.at)
        # A bin's walls are BIN_INSET outside its region; a box prop's are at its edge.
        grow = BIN_INSET if place.body is None else None
        half = np.array(region.half[:2]) + grow if grow is not None else np.array(region.half[:2]) / PROP_REGION_SHRINK
        c, s = math.cos(-region.yaw), math.sin(-region.yaw)

        def inside(q, region=region, half=half, c=c, s=s):
            d = q - np.asarray(region.center[:2])
            local = np.array([c * d[0] - s * d[1], s * d[0] + c * d[1]])
            return float(np.min(half - np.abs(local)))

        out.append(inside)
    return out


def _prop_held(ctrl: Controller, name: str) -> bool:
    """Whether both finger pads touch a prop's body."""
    physics = ctrl.physics
    bid = physics.bind(ctrl.world.places[name].body).element_id
    pads = {physics.bind(g).element_id for g in ctrl.robot.pad_geoms}
    m, d = physics.model, physics.data
    touched = set()
    for c in d.contact[: d.ncon]:
        for a, b in ((c.geom1, c.geom2), (c.geom2, c.geom1)):
            if m.geom_bodyid[a] == bid and b in pads:
                touched.add(int(b))
    return len(touched) == 2
