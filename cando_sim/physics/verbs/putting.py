"""``put(o)``: lower the held thing onto a free spot of the current place and open the jaws."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from cando_sim.physics import limits
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.layout import Region
from cando_sim.physics.motion import DROP_INTO_MAX
from cando_sim.physics.outlines import outline_of, rect_gap
from cando_sim.physics.regions import region_of
from cando_sim.physics.robot import ARM_OFFSET, ARM_RANGE, BASE_HEIGHT, FINGER_LENGTH, LEVEL_PITCH, TIPS_DROP, lift_for
from cando_sim.physics.workspace import (
    ARM_HALF,
    FINGER_THICKNESS,
    FLOOR_CLEARANCE,
    JAW_MARGIN,
    LEVEL_AHEAD,
    LEVEL_DROP,
    RELEASE_HEIGHT,
    RIM_CLEARANCE,
    WRIST_LIMIT,
)
from cando_sim.physics.world import BIN_INSET, PROP_REGION_SHRINK, PROP_WALL
from cando_sim.scene import label_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["put"]

#: A held thing turns only once its far corner clears the mast by this much, metres.
TURN_CLEARANCE = 0.05
#: A put on a magnetic strip lets go this far in front of its face, metres.
MAGNET_GAP = 0.002
#: A put leaves this much room between the placed thing and its neighbours, metres.
FREE_SPOT_GAP = 0.04
#: Letting go, each finger opens this much further from where it grips, metres.
RELEASE_OPENING = 2 * JAW_MARGIN


def put(ctrl: Controller, name: str) -> None:
    """Lowers the held ``name`` (an id, or its written name) onto a free spot here and lets go.

    Raises:
        PrimitiveError: ``precondition`` when nothing is held, the held thing is not
            ``name``, the robot is at no place (or at the prop it holds), or every spot
            on an open surface here would overlap the outline of a neighbour standing
            more than ``DROP_INTO_MAX`` above it; ``unreachable``
            or ``collision`` when the hand cannot get there.
    """
    _check(ctrl, name)
    world, physics, servo, space = ctrl.world, ctrl.physics, ctrl.servo, ctrl.space
    name = ctrl.holding  # the instance in the jaws, whichever way it was written
    if space.needs_level(space.at, name) and not space.is_level():
        raise PrimitiveError("unreachable", f"no room for a hand from above in {space.at}: it holds {label_of(name)} "
                             f"from above, and only a level grasp, chosen at the pick when the plan says where the "
                             f"thing goes next, gets in")  # fmt: skip
    region = region_of(world, physics, space.at)
    body, spec = space.thing(name)
    turn, half_xy = _lay_along(ctrl, body, spec, region)
    # The fingers open past the thing along the jaw axis to let go: keep that room too.
    pose = servo.pose()
    jaw = pose.yaw + pose.wrist + turn + math.pi / 2 - region.yaw  # the jaw axis in the region's frame
    reach = RELEASE_OPENING + FINGER_THICKNESS
    fingers = (half_xy[0] + reach * abs(math.cos(jaw)), half_xy[1] + reach * abs(math.sin(jaw)))
    place = world.places[space.at]
    level = space.is_level()
    square = place.ceiling_z is not None or place.magnet is not None or level
    if square and spec is not None:
        # Under a shelf, against a strip or with a level hand the jaws end square on (the
        # fingers slide out backwards or sideways): the thing keeps the turn its grasp gives it.
        turn = 0.0
        narrow_grasp = 2 * pose.grip <= (min(spec.extents[:2]) + max(spec.extents[:2])) / 2
        major, minor = max(spec.extents[:2]) / 2, min(spec.extents[:2]) / 2
        half_xy = (major, minor) if narrow_grasp else (minor, major)
        fingers = (half_xy[0], half_xy[1] + reach)
    if level:
        # A level hand's fingertips reach FINGER_LENGTH / 2 ahead of the grip, over the thing.
        fingers = (max(fingers[0], FINGER_LENGTH / 2), fingers[1])
    spot = _free_spot(ctrl, region, name, half_xy, fingers)
    if place.magnet is not None:
        # Let go with its back just off the strip's face, where the magnet reaches it.
        bar = physics.bind(place.magnet[0])
        normal = np.array(bar.xmat).reshape(3, 3)[:2, 0]
        face = np.array(bar.xpos[:2]) + normal * float(bar.size[0])
        off = float(np.dot(spot - face, normal))
        spot = spot + normal * (half_xy[0] + MAGNET_GAP - off)
    pos, _ = space.body_pose(body)
    grip_site = np.array(physics.bind(ctrl.robot.grip_site).xpos)
    hang = grip_site[2] - pos[2]  # the object's centre below the grip centre
    bottom_offset = (spec.extents[2] / 2) if spec is not None else 0.0
    support = place.release_z if place.release_z is not None else region.center[2]
    # The robot's reach is judged where the thing is set down, not where this robot's hand,
    # coming in from above, has to be.
    height = spec.extents[2] if spec is not None else 0.03
    limits.check_put(ctrl, name, support, support + height)
    lift_at = lift_for(support + bottom_offset + RELEASE_HEIGHT + hang, LEVEL_PITCH if level else 0.0)
    walls = _walls(ctrl, region)
    wide = max(fingers) > walls[0] if place.round else fingers[0] > walls[0] or fingers[1] > walls[1]
    if place.rim_z is not None and wide and place.ceiling_z is None:
        # The open jaws do not fit inside the walls (a portion of rice in a bowl): let go
        # with the fingertips just over the rim rather than wedge them in. (A cavity's
        # walls reach its roof: there is no rim over them to let go from.)
        tips = LEVEL_DROP + space.reach_about_grip()[0] if level else TIPS_DROP
        lift_at = max(lift_at, space.rim_top(space.at) + RIM_CLEARANCE + tips - BASE_HEIGHT)
    floor = None if level else space.beam_floor(space.at)
    if floor is not None and lift_at < floor:
        # A deep bin's floor is further down than the hand reaches with the beam over its
        # walls: it lets go as low as it gets, and the thing falls the rest of the way.
        lift_at = floor
    beam_z = lift_at + BASE_HEIGHT
    bx, by, heading, arm = space.work_pose(spot, height=beam_z - ARM_HALF, skip=name)
    tallest = max((z for z in space.tops(region, name)), default=region.center[2])
    carried_below = hang + bottom_offset  # how far the carried thing hangs below the grip centre
    below = max(0.0, carried_below - FINGER_LENGTH / 2)
    servo.move(lift=space.below_ceiling(space.hover(lift_at, clear_z=tallest, below=below), need=lift_at))
    servo.move(yaw=space.face(heading))
    servo.move(x=bx, y=by)
    heading, arm = space.aim(spot, ahead=LEVEL_AHEAD if level else 0.0)
    # The base turns by (heading - now) on the way; the wrist makes up the rest of ``turn``.
    wrist = servo.pose().wrist + turn - (heading - servo.pose().yaw)
    wrist = 0.0 if square else float(np.clip(wrist, -WRIST_LIMIT, WRIST_LIMIT))
    if square:
        # Square before reaching in under the shelf, where there is no room to turn.
        servo.move(yaw=heading, wrist=wrist, blocked_ok=("wrist",))
        servo.move(arm=arm)
    else:
        # A wide thing turned close in would sweep into the mast: reach out until it
        # clears, turn, then reach the rest of the way (a small thing turns at once).
        servo.move(yaw=heading)
        extent = math.hypot(*spec.extents[:2]) / 2 if spec is not None else math.hypot(*half_xy)
        clear = extent + TURN_CLEARANCE - ARM_OFFSET
        if clear > servo.pose().arm:
            servo.move(arm=float(min(arm, clear)))
        servo.move(wrist=wrist, blocked_ok=("wrist",))
        servo.move(arm=arm)
    servo.descend(lift_at, into=space.at)
    servo.wait(0.2)
    # Release from where the jaws are, not from a fixed opening.
    current = servo.pose().grip
    servo.move(grip=min(ctrl.robot.finger_range[1], current + RELEASE_OPENING), blocked_ok=("grip",))
    servo.wait(0.3)
    if level:
        # A level hand draws straight back out of the cavity (there is no room to rise in it),
        # then turns to hang again over the base, clear of everything.
        servo.holding = None
        servo.move(arm=ARM_RANGE[0])
        servo.move(lift=max(servo.pose().lift, TIPS_DROP + FLOOR_CLEARANCE - BASE_HEIGHT))
        servo.move(pitch=0.0)
        return
    # The fingertips rise past the top of what they let go before the arm draws back.
    placed_top = space.body_pose(body)[0][2] + (spec.extents[2] / 2 if spec is not None else 0.03)
    servo.move(lift=space.below_ceiling(space.hover(lift_at, clear_z=max(tallest, placed_top))))
    servo.move(arm=ARM_RANGE[0])
    servo.holding = None


def _check(ctrl: Controller, name: str) -> None:
    """The physical preconditions of a put: ``name`` in the jaws, and a place to put it."""
    if ctrl.holding is None:
        raise PrimitiveError("precondition", f"nothing held to put (asked to put {label_of(name)})")
    if label_of(ctrl.holding) != label_of(name):
        raise PrimitiveError("precondition", f"holding {label_of(ctrl.holding)}, not {label_of(name)}")
    if ctrl.at is None:
        raise PrimitiveError("precondition", f"nowhere to put {label_of(name)}: the robot is at no place")
    if ctrl.at == ctrl.holding:
        raise PrimitiveError("precondition", f"cannot put {name} onto itself: go to another place first")


def _lay_along(ctrl: Controller, body, spec, region: Region) -> tuple[float, tuple[float, float]]:
    """How far to turn a held thing so its long side lies along the region's long side.

    Returns the turn (radians, within a quarter turn) and the thing's half extents in
    the region's frame once turned.
    """
    if spec is None:  # a prop: keep it as it is
        h = ctrl.world.places[ctrl.holding].region.half
        return 0.0, (h[0] / PROP_REGION_SHRINK, h[1] / PROP_REGION_SHRINK)
    mat = np.array(ctrl.physics.bind(body).xmat).reshape(3, 3)
    long_axis = mat[:, 0] if spec.extents[0] >= spec.extents[1] else mat[:, 1]
    now = math.atan2(long_axis[1], long_axis[0])
    along_y = region.half[1] >= region.half[0]
    want = region.yaw + (math.pi / 2 if along_y else 0.0)
    turn = math.remainder(want - now, math.pi)
    major, minor = max(spec.extents[:2]) / 2, min(spec.extents[:2]) / 2
    return turn, ((minor, major) if along_y else (major, minor))


def _free_spot(ctrl: Controller, region: Region, name: str, half_xy, fingers) -> np.ndarray:
    """A point of the region where ``name`` fits, and the open fingers around it.

    ``half_xy`` are the thing's half extents in the region's frame and ``fingers`` the
    half extents it takes with the open jaws around it. Front spots come first (nearest
    the robot), then further back. The thing stays inside the region, the fingers inside
    the walls (a bin's or a box's), and both clear of everything resting there.
    """
    world, space = ctrl.world, ctrl.space
    others = []
    for o, body in world.objects.items():
        if o == name or o in ctrl.facts.liquids:
            continue
        p, heading = space.body_pose(body)
        spec = world.object_specs[o]
        # By its lowest point: a floor lamp's centre is far above the place it stands in.
        if region.contains(p - [0.0, 0.0, spec.extents[2] / 2], margin=0.05):
            tall = p[2] + spec.extents[2] / 2 - region.center[2] > DROP_INTO_MAX
            others.append((o, outline_of(spec, p, heading), tall))
    c, s = math.cos(region.yaw), math.sin(region.yaw)
    walls = _walls(ctrl, region)
    round_walls = world.places[ctrl.at].round and np.isfinite(walls[0])
    room_x = max(0.0, min(region.half[0] - half_xy[0], walls[0] - fingers[0]))
    room_y = max(0.0, min(region.half[1] - half_xy[1], walls[1] - fingers[1]))

    def clearance(p: np.ndarray, half, *, tall_only: bool = False) -> float:
        return min((rect_gap(p, half, region.yaw, fp) for _, fp, tall in others if tall or not tall_only), default=1.0)

    spots = []
    for lx in np.linspace(room_x, -room_x, 5):
        for ly in sorted(np.linspace(-room_y, room_y, 9), key=abs):
            if round_walls and math.hypot(abs(lx) + fingers[0], abs(ly) + fingers[1]) > walls[0] and (lx or ly):
                continue  # the open fingers would reach past a round wall
            p = np.array([region.center[0] + c * lx - s * ly, region.center[1] + s * lx + c * ly])
            clear = clearance(p, fingers)
            if clear > FREE_SPOT_GAP:
                return p
            spots.append((clear, clearance(p, half_xy, tall_only=True), p))
    # No spot keeps the fingers clear: the roomiest will do where the thing itself fits.
    # Inside walls things may settle onto each other (marbles in a bowl). On an open
    # surface a thing may come down partly on a low neighbour (the hand lets go where it
    # stops, up to DROP_INTO_MAX short), but one that overlaps a taller neighbour's
    # outline (a television, a floor lamp) would be driven into it: there is no room.
    walled = world.places[ctrl.at].rim_z is not None
    fitting = [spot for spot in spots if walled or spot[1] >= 0.0]
    if not fitting:
        _, gap, best = max(spots, key=lambda spot: spot[1])
        worst = min((of for of in others if of[2]), key=lambda of: rect_gap(best, half_xy, region.yaw, of[1]))[0]
        raise PrimitiveError("precondition", f"no room for {label_of(name)} at {ctrl.at}: at its best spot "
                             f"it would overlap {label_of(worst)} by {-100 * gap:.1f} cm")  # fmt: skip
    best = max(fitting, key=lambda spot: spot[0])[2]
    return best


def _walls(ctrl: Controller, region: Region) -> tuple[float, float]:
    """Half extents of the walls around the current place's region (none: infinite), metres."""
    place = ctrl.world.places[ctrl.at]
    if place.kind == "shelf":  # side panels (or the next column) just past the region's sides
        return (np.inf, region.half[1] + BIN_INSET)
    if place.rim_z is None:
        return (np.inf, np.inf)
    if place.body is not None:  # a prop: the inner faces of the walls at its edge
        wall = PROP_WALL if place.round else 2 * PROP_WALL
        return (region.half[0] / PROP_REGION_SHRINK - wall, region.half[1] / PROP_REGION_SHRINK - wall)
    return (region.half[0] + BIN_INSET, region.half[1] + BIN_INSET)
