"""Geometry of where the robot works: reach, work poses, and lift targets over rims and under shelves.

Every query reads the poses now (the bodies' and the robot's joints), never the symbolic
state. The verbs build their motions from these; the constants shared by several verbs
(how wide the jaws open past a thing, how high the hand passes over a rim) live here.
"""

from __future__ import annotations

import math

import numpy as np

from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.facts import WorldFacts
from cando_sim.physics.layout import Region
from cando_sim.physics.motion import DESCENT_SHORTFALL, Servo
from cando_sim.physics.regions import REACH_BELOW, REACH_MARGIN, region_of
from cando_sim.physics.robot import (
    ARM_OFFSET,
    ARM_RANGE,
    BASE_HEIGHT,
    FINGER_LENGTH,
    GRIP_DROP,
    LEVEL_PITCH,
    MAST_HALF,
    MAST_X,
    PALM_HALF,
    PALM_Z,
    TIPS_DROP,
    grip_offset,
)
from cando_sim.physics.world import PROP_REGION_SHRINK

__all__ = [
    "Workspace",
    "ARM_HALF",
    "FINGER_THICKNESS",
    "FLOOR_CLEARANCE",
    "HOVER",
    "JAW_MARGIN",
    "LEVEL_AHEAD",
    "LEVEL_BELOW",
    "LEVEL_DROP",
    "PALM_REACH",
    "RELEASE_HEIGHT",
    "RIM_CLEARANCE",
    "TRAVEL_LIFT",
    "WRIST_LIMIT",
]

#: Height of the beam while driving, metres above the floor: the hanging hand's fingertips
#: TIPS_DROP lower, at 0.82 m.
TRAVEL_LIFT = 1.14
#: Horizontal distance from base centre to the object when working on it, metres.
WORK_STANDOFF = 0.55
#: The base goes at most this far past a place's approach pose towards it, metres: the
#: mast behind it then stays clear of the place's front edge (APPROACH_CLEARANCE ahead).
MAX_BASE_AHEAD = 0.22
#: Half thickness of the arm beam, with a little room, metres.
ARM_HALF = 0.02
#: Turns of the approach tried to keep the arm off taller neighbours, radians (best first).
SWINGS = (0.0, 0.25, -0.25, 0.5, -0.5)
#: Clearance between the arm's line and a neighbour that is enough, metres.
SWING_ENOUGH = 0.06
#: Clearance above an object before descending onto it, metres.
HOVER = 0.04
#: The jaws open this much wider than the object on each side, metres.
JAW_MARGIN = 0.02
#: A finger's outer face lies this far beyond its pad, metres.
FINGER_THICKNESS = 0.015
#: Height of the robot above the beam's centre line where it reaches in under a shelf: the
#: beam's top, with a little room (the carriage stays at the mast, outside), metres.
HAND_HEIGHT = 0.02
#: The fingertips pass this far above a bin's walls, metres.
RIM_CLEARANCE = 0.03
#: The wrist turns at most this far either way, radians (inside its joint range).
WRIST_LIMIT = 2.9
#: The fingertips stay this far above the floor while the hand reaches in low, metres.
FLOOR_CLEARANCE = 0.01
#: The hand stays this far under the shelf above, metres.
CEILING_CLEARANCE = 0.015
#: The beam's underside keeps this far over a bin's walls while the hand works inside, metres.
BEAM_CLEARANCE = 0.02
#: What the jaws carry keeps this far from the mast, metres.
MAST_CLEARANCE = 0.03
#: The palm (at the fingers' root) stays this far above a grasped thing's top, metres.
ARM_CLEARANCE = 0.02
#: Lowest point of the fingertips above a support while grasping, metres.
FINGERTIP_CLEARANCE = 0.003
#: A put releases a thing this high above its support, metres.
RELEASE_HEIGHT = 0.008


def hanging_grip(height: float, top: float | None = None, tips_up: float = FINGERTIP_CLEARANCE) -> float:
    """How far above a thing's bottom a hand hanging from above grips it, metres: at the middle
    of its ``height``, but high enough that the palm clears its ``top`` (its highest point, a
    dial on it included; else its height), and never so low that the fingertips come nearer
    the support than ``tips_up``."""
    top = height if top is None else top
    return max(height / 2, top + ARM_CLEARANCE - FINGER_LENGTH / 2, FINGER_LENGTH / 2 + tips_up)


def hanging_room(height: float = 0.0) -> float:
    """Room a hand hanging from above needs between a support and the roof over it to take up
    or set down a thing ``height`` tall there, metres: the grip as a pick makes it
    (:func:`hanging_grip`), RELEASE_HEIGHT more to set it down, the wrist up to the beam, what
    stands over the beam and a clearance."""
    return hanging_grip(height) + RELEASE_HEIGHT + GRIP_DROP + HAND_HEIGHT + CEILING_CLEARANCE


#: A hand hanging from above needs this much room between a support and the roof over it to
#: work there at all, metres (:func:`hanging_room` of a flat thing). Where there is less (a
#: microwave's 21 cm, a fridge shelf's 30 cm) the hand works level: see :meth:`Workspace.needs_level`.
TOP_DOWN_ROOM = hanging_room(0.0)
#: A level hand's grip centre below the beam's centre line, metres.
LEVEL_DROP = grip_offset(LEVEL_PITCH)[1]
#: A level hand's grip centre ahead of the beam's end, metres.
LEVEL_AHEAD = grip_offset(LEVEL_PITCH)[0]
#: A level hand's lowest point below its grip centre (the palm, turned upright), metres.
LEVEL_BELOW = PALM_HALF[0]
#: The front face of a level hand's palm behind its grip centre, metres: a grasp reaches no
#: deeper over a thing than this.
PALM_REACH = FINGER_LENGTH / 2 + PALM_Z - PALM_HALF[2]
#: A prop without walls (a plate) is taken as this thick, metres.
PROP_FLAT_HEIGHT = 0.03
#: The wrist reads as level within this of LEVEL_PITCH, radians.
LEVEL_TOLERANCE = 0.2


class Workspace:
    """Where the robot works, and the geometric queries the verbs build their motions from.

    Attributes:
        world: the compiled world.
        physics: its physics instance.
        servo: the motion layer, for the joint positions and what the jaws hold.
        facts: the recorded facts, for where the liquids' levels are.
        at: the place the robot works at (set by go), or None before the first go.
    """

    def __init__(self, world, physics, servo: Servo, facts: WorldFacts):
        self.world = world
        self.physics = physics
        self.servo = servo
        self.facts = facts
        self.at: str | None = None

    # -- bodies and reach ----------------------------------------------------------------
    def body_pose(self, body) -> tuple[np.ndarray, float]:
        """A body's position (metres, world frame) and heading (radians)."""
        b = self.physics.bind(body)
        mat = np.array(b.xmat).reshape(3, 3)
        return np.array(b.xpos), float(math.atan2(mat[1, 0], mat[0, 0]))

    def thing(self, name: str):
        """The body and spec of an object id, or the body (spec None) of a portable location."""
        if name in self.world.objects:
            return self.world.objects[name], self.world.object_specs[name]
        place = self.world.places[name]
        return place.body, None

    def places_here(self) -> set[str]:
        """The places within reach where the robot works (empty before the first go).

        They are the place itself and the others of its fixture (a fridge and its shelves:
        the robot stops at one spot in front of them all), and the props standing in any
        of those (a plate put on the table), where their bodies are now.
        """
        if self.at is None:
            return set()
        fixture = self.world.places[self.at].parent or self.at
        here = {n for n, p in self.world.places.items() if fixture in (n, p.parent)}
        regions = [region_of(self.world, self.physics, n) for n in here]
        for name, place in self.world.places.items():
            if place.body is None or name in here or name == self.servo.holding:
                continue
            pos = np.array(self.physics.bind(place.body).xpos)
            if any(r.contains(pos, margin=REACH_MARGIN, below=REACH_BELOW) for r in regions):
                here.add(name)
        return here

    def within_reach(self, name: str) -> bool:
        """Whether an object id or a place is within reach, read from the poses now.

        Within reach are what the jaws hold, :meth:`places_here`, and the objects whose
        centre lies in one of those places' regions (REACH_MARGIN and REACH_BELOW; a
        fixed appliance by its footprint). A liquid is where its level was last left.
        """
        if self.at is None:
            return False
        if name == self.servo.holding:
            return True
        here = self.places_here()
        if name in self.facts.liquids:
            return self.facts.liquids[name] in here
        if name in self.world.places:
            return name in here
        if name not in self.world.objects:
            return False
        bid = self.physics.bind(self.world.objects[name]).element_id
        pos = np.array(self.physics.data.xpos[bid])
        fixed = self.physics.model.body_jntnum[bid] == 0
        for loc in here:
            region = region_of(self.world, self.physics, loc)
            point = np.r_[pos[:2], region.center[2]] if fixed else pos
            if region.contains(point, margin=REACH_MARGIN, below=REACH_BELOW):
                return True
        return False

    def tops(self, region: Region, name: str):
        """Top heights of the objects resting in a region, other than ``name``, metres."""
        for o, body in self.world.objects.items():
            if o == name or o in self.facts.liquids:
                continue
            p, _ = self.body_pose(body)
            if region.contains(p, margin=0.05):
                yield p[2] + self.world.object_specs[o].extents[2] / 2

    def placement_now(self, loc: str):
        """Where the robot works at a place: a fixture's own placement; a prop's is that of the
        fixed place it stands in now (read from its pose: a plate carried to the table is
        worked from the table), else the one it was built with (its stand)."""
        place = self.world.places[loc]
        if place.body is None:
            return place.placement
        pos, _ = self.body_pose(place.body)
        for other in self.world.places.values():
            if other.body is None and (other.face or other.region).contains(pos, margin=REACH_MARGIN,
                                                                            below=REACH_BELOW):  # fmt: skip
                return other.placement
        return place.placement

    # -- base and arm ----------------------------------------------------------------------
    def work_pose(self, target_xy: np.ndarray, *, height: float | None = None, skip: str | None = None):
        """Base pose and arm extension that put the gripper above ``target_xy``.

        The robot faces the place square on (along its approach heading) and slides sideways
        to line up with the target, so the arm enters shelves and bins straight, not across
        their side walls. Where the arm would pass over something taller than ``height``
        (it descends with the hand), the approach turns by one of :data:`SWINGS` to pass
        beside it; shelves are always entered square.

        Returns:
            The base's x and y (metres, world frame), its heading (radians) and the arm
            extension (metres).
        """
        place = self.world.places[self.at]
        placement = self.placement_now(self.at)
        heading = placement.approach[2] if placement is not None else 0.0
        if height is not None and place.ceiling_z is None:
            tall = self._taller_than(height, skip, target_xy)
            if tall:
                heading = max(SWINGS, key=lambda a: (min(self._arm_clearance(target_xy, heading + a, tall),
                                                         SWING_ENOUGH), -abs(a))) + heading  # fmt: skip
        facing = np.array([math.cos(heading), math.sin(heading)])
        base = np.asarray(target_xy) - WORK_STANDOFF * facing
        if placement is not None:
            # Deep in a big place, the base stops short of its front edge (the mast would hit
            # it) and the arm reaches further instead.
            ax, ay, ayaw = placement.approach
            square = np.array([math.cos(ayaw), math.sin(ayaw)])
            ahead = float(np.dot(base - np.array([ax, ay]), square)) - MAX_BASE_AHEAD
            if ahead > 0:
                base = base - ahead / max(float(np.dot(facing, square)), 0.5) * facing
        arm = float(np.linalg.norm(np.asarray(target_xy) - base)) - MAST_X - ARM_OFFSET
        return float(base[0]), float(base[1]), heading, arm

    def _taller_than(self, height: float, skip: str | None, near) -> list[tuple[np.ndarray, float]]:
        """(centre, radius) of the objects near ``near`` whose tops are above ``height``."""
        out = []
        for o, body in self.world.objects.items():
            if o in (skip, self.servo.holding) or o in self.facts.liquids:
                continue
            p, _ = self.body_pose(body)
            ex = self.world.object_specs[o].extents
            if p[2] + ex[2] / 2 > height and np.linalg.norm(p[:2] - np.asarray(near)) < WORK_STANDOFF + 0.3:
                out.append((p[:2], max(ex[:2]) / 2))
        return out

    @staticmethod
    def _arm_clearance(target_xy, heading: float, obstacles) -> float:
        """Least distance from the arm's line (mast to target) to the obstacles' edges, metres."""
        facing = np.array([math.cos(heading), math.sin(heading)])
        a = np.asarray(target_xy) - (WORK_STANDOFF - MAST_X) * facing
        b = np.asarray(target_xy)
        out = np.inf
        for q, r in obstacles:
            t = float(np.clip(np.dot(q - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0))
            out = min(out, float(np.linalg.norm(q - (a + t * (b - a)))) - r)
        return out

    def aim(self, target_xy, ahead: float = 0.0) -> tuple[float, float]:
        """Heading and arm extension that reach ``target_xy`` from where the base actually is,
        with the grip ``ahead`` of the beam's end (a level hand's LEVEL_AHEAD).

        Aiming from the measured base pose removes the base's position error from the grasp.

        Raises:
            PrimitiveError: ``unreachable`` when the arm cannot extend that far.
        """
        pose = self.servo.pose()
        d = np.asarray(target_xy) - np.array([pose.x, pose.y])
        arm = float(np.hypot(*d)) - MAST_X - ARM_OFFSET - ahead
        if not ARM_RANGE[0] <= arm <= ARM_RANGE[1]:
            raise PrimitiveError("unreachable", f"arm extension {arm:.2f} m out of range")
        return self.face(math.atan2(d[1], d[0])), arm

    def face(self, yaw: float) -> float:
        """The yaw target nearest the current one (no full turns)."""
        now = self.servo.pose().yaw
        return now + math.remainder(yaw - now, 2 * math.pi)

    def stowed_arm(self) -> float:
        """Arm extension for carrying: as short as keeps what the jaws hold clear of the mast."""
        holding = self.servo.holding
        if holding is None:
            return ARM_RANGE[0]
        body, _ = self.thing(holding)
        grip = np.array(self.physics.bind(self.world.robot.grip_site).xpos)[:2]
        centre, _ = self.body_pose(body)
        reach = float(np.linalg.norm(centre[:2] - grip)) + self.held_half()  # how far the held thing extends
        # The grip is MAST_X + ARM_OFFSET + arm ahead of the base centre (and a level hand's
        # LEVEL_AHEAD further); the mast's face at MAST_X + MAST_HALF.
        ahead = LEVEL_AHEAD if self.is_level() else 0.0
        return float(np.clip(reach + MAST_HALF + MAST_CLEARANCE - ARM_OFFSET - ahead, *ARM_RANGE))

    def held_half(self) -> float:
        """Half the longest horizontal side of what the jaws hold, metres (0 for nothing)."""
        if self.servo.holding is None:
            return 0.0
        _, spec = self.thing(self.servo.holding)
        if spec is not None:
            return max(spec.extents[:2]) / 2
        return self.world.places[self.servo.holding].region.half[0] / PROP_REGION_SHRINK

    # -- lift targets ------------------------------------------------------------------------
    def hover(self, lift_at: float, clear_z: float | None = None, below: float = 0.0) -> float:
        """Lift target for reaching in.

        From above where there is room: the fingertips clear ``clear_z`` (the tallest thing
        under the hand's path) and a bin's walls, and a carried thing that hangs ``below``
        the fingertips clears them too. Under a shelf or a cavity's roof, only as high as
        the room there allows: the hand comes in from the front.

        Raises:
            PrimitiveError: ``unreachable`` when the lift cannot go that high.
        """
        place = self.world.places[self.at]
        hover = lift_at + HOVER
        rim = place.rim_z
        if place.body is not None:
            # A prop's walls move with it: clear them where the prop stands now.
            rim = float(self.physics.bind(place.body).xpos[2]) + (place.rim_z or 0.0)
        if place.ceiling_z is not None:
            rim = None  # a cavity's walls reach its roof: it is entered from the front, not over them
        tips = max(z for z in (clear_z, rim) if z is not None) if (clear_z or rim) else None
        if tips is not None:
            # How far the hand, or what it carries, hangs below the beam.
            if self.is_level():
                hang = LEVEL_DROP + self.reach_about_grip()[0]
            else:
                hang = TIPS_DROP + below
            over = tips + RIM_CLEARANCE + hang - BASE_HEIGHT
            if place.ceiling_z is not None:
                over = min(over, self._under_ceiling(place.ceiling_z))  # as high as the room there allows
            hover = max(hover, over)
        return self.bounded(hover)

    def below_ceiling(self, lift: float, need: float | None = None) -> float:
        """A lift target capped so the hand stays under the shelf above (if any).

        ``need`` is the lowest lift the motion needs (the grasp or release height): where the
        hand cannot get that low under the shelf, or would touch the floor on the way in,
        the place is out of reach.

        Raises:
            PrimitiveError: ``unreachable`` when the hand has no room there.
        """
        ceiling = self.world.places[self.at].ceiling_z
        if ceiling is None:
            return lift
        cap = self._under_ceiling(ceiling)
        if need is not None and cap < need - DESCENT_SHORTFALL:
            raise PrimitiveError("unreachable", f"no room for the hand under {self.at}: it would have to go "
                                 f"{need - cap:.2f} m higher than the space allows")  # fmt: skip
        tips = LEVEL_DROP + LEVEL_BELOW if self.is_level() else TIPS_DROP
        if cap + BASE_HEIGHT - tips < FLOOR_CLEARANCE:
            raise PrimitiveError(
                "unreachable", f"{self.at} is too low: the fingers would drag on the floor to reach in"
            )
        return min(lift, cap)

    def _under_ceiling(self, ceiling_z: float) -> float:
        """The highest lift target that keeps the hand, and what it carries, under a ceiling
        ``ceiling_z`` high, metres. A hanging hand's top is HAND_HEIGHT over the beam; a level
        hand's is the beam, LEVEL_DROP over the grip, or a load held taller."""
        if not self.is_level():
            return ceiling_z - HAND_HEIGHT - CEILING_CLEARANCE - BASE_HEIGHT
        above = self.reach_about_grip()[1] - LEVEL_DROP  # over the beam's centre line: its top, or a taller load
        return ceiling_z - above - CEILING_CLEARANCE - BASE_HEIGHT

    def pitch_in_place(self, pitch: float, blocked_ok: tuple[str, ...] = (), rise: float = 0.0) -> None:
        """Turns the wrist to ``pitch`` with the grip centre kept where it is, or raised by
        ``rise`` metres along the way: the hand swings about the pitch axis
        (:func:`.robot.grip_offset`), so the base and the lift make up the swing as the wrist
        turns (a pour tips the container in place)."""
        pose = self.servo.pose()
        p0 = pose.pitch
        a0, d0 = grip_offset(p0)
        hand = pose.yaw + pose.wrist  # the hand's forward axis

        def at(f: float) -> dict[str, float]:
            p = p0 + f * (pitch - p0)
            a, d = grip_offset(p)
            return {"pitch": p, "x": pose.x - (a - a0) * math.cos(hand), "y": pose.y - (a - a0) * math.sin(hand),
                    "lift": pose.lift + d - d0 + f * rise}  # fmt: skip

        self.servo.follow(at, self.servo.ramp_duration(**at(1.0)))
        self.servo.move(**at(1.0), blocked_ok=blocked_ok)

    # -- the level hand ------------------------------------------------------------------
    def needs_level(self, loc: str | None, name: str | None = None) -> bool:
        """Whether the hand works at ``loc`` level (the wrist pitched LEVEL_PITCH): where the
        room between its support and the roof over it is less than a hand hanging from above
        needs (:func:`hanging_room`: TOP_DOWN_ROOM, or more to hold ``name``, a thing that
        tall, there), it cannot get its fingertips down to the support (a microwave), or
        cannot get over the thing's top (a vase under a shelf)."""
        place = self.world.places.get(loc) if loc is not None else None
        if place is None or place.ceiling_z is None or place.body is not None:
            return False
        support = place.release_z if place.release_z is not None else place.region.center[2]
        need = hanging_room(self.height_of(name) if name is not None else 0.0)
        return place.ceiling_z - support < need - 1e-6  # a shelf set for the hand has exactly that

    def height_of(self, name: str) -> float:
        """How tall an object or a prop is, metres (a prop without walls: PROP_FLAT_HEIGHT)."""
        if name in self.world.objects:
            return float(self.world.object_specs[name].extents[2])
        return float(self.world.places[name].rim_z or PROP_FLAT_HEIGHT)

    def is_level(self) -> bool:
        """Whether the wrist is pitched level now (LEVEL_PITCH, within LEVEL_TOLERANCE)."""
        return abs(self.servo.pose().pitch - LEVEL_PITCH) <= LEVEL_TOLERANCE

    def _load_extent(self) -> tuple[float, float]:
        """How far what the jaws hold reaches (below, above) the grip centre, metres; (0, 0) for nothing."""
        if self.servo.holding is None:
            return 0.0, 0.0
        body, spec = self.thing(self.servo.holding)
        pos, _ = self.body_pose(body)
        grip = float(self.physics.bind(self.world.robot.grip_site).xpos[2])
        if spec is None:  # a prop: its body is at its base
            return grip - float(pos[2]), float(pos[2]) + self.height_of(self.servo.holding) - grip
        half = spec.extents[2] / 2
        return grip - (float(pos[2]) - half), float(pos[2]) + half - grip

    def reach_about_grip(self) -> tuple[float, float]:
        """How far the hand and what it holds reach below and above the grip centre now, metres."""
        below, above = self._load_extent()
        if self.is_level():
            return max(LEVEL_BELOW, below), max(LEVEL_DROP + ARM_HALF, above)
        return max(FINGER_LENGTH / 2, below), max(GRIP_DROP + HAND_HEIGHT, above)

    def beam_floor(self, loc: str | None) -> float | None:
        """The lowest lift target at which the beam, running out over the walls of ``loc``,
        clears them by BEAM_CLEARANCE, metres; None where no walls stand in its way (no
        walls, or a cavity's, entered from the front under its roof). The hand reaches
        TIPS_DROP below the beam, so it reaches no deeper into a bin than that."""
        if loc is None or self.world.places[loc].ceiling_z is not None:
            return None
        rim = self.rim_top(loc)
        return None if rim is None else rim + BEAM_CLEARANCE + ARM_HALF - BASE_HEIGHT

    def rim_top(self, loc: str) -> float | None:
        """Height of the top of a place's walls now, metres (a prop's move with it); None without walls."""
        place = self.world.places[loc]
        if place.rim_z is None:
            return None
        if place.body is None:
            return float(place.rim_z)
        return float(self.physics.bind(place.body).xpos[2]) + float(place.rim_z)

    def bounded(self, lift: float) -> float:
        """``lift`` itself, where the lift's range allows it.

        Raises:
            PrimitiveError: ``unreachable`` when it does not.
        """
        lo, hi = self.world.robot.lift_range
        if not lo - BASE_HEIGHT <= lift <= hi - BASE_HEIGHT:
            raise PrimitiveError("unreachable", f"the hand would need to be at {lift + BASE_HEIGHT:.2f} m")
        return lift
