"""Scripted primitives: each plan verb as a small sequence of ramped motions of the robot's actuators.

Targets are ramped within speed and acceleration limits (a step target slams the fingers
through small objects and shakes a load loose) and every motion waits for the joints to
converge or fails. Objects move only through contacts: ``pick`` closes force-limited jaws
on the object and lifts it; ``put`` lowers it onto a free spot and opens the jaws from
where they are; switches, drawers, wiping and pouring are done with the jaws and wrist
(see the README's table of verbs).

A primitive that cannot be carried out raises :class:`PrimitiveError` with a reason
(slip, drop, collision, unreachable, timeout, instability); the runner turns it into a
verdict, never a crash.
"""

from __future__ import annotations

import math

import numpy as np
from cando_sim.physics.mj import PhysicsError

from cando_sim.physics.controls import (
    DRAWER_TRAVEL_M,
    HANDLE_HALF_HEIGHT,
    HANDLE_RADIUS,
    KNOB_HALF_HEIGHT,
    KNOB_RADIUS,
    KNOB_TURN_RAD,
    control_value,
    set_control,
)
from cando_sim.physics.layout import Region
from cando_sim.physics.predicates import read_state, region_of
from cando_sim.physics.robot import (
    ARM_OFFSET,
    ARM_RANGE,
    BASE_HEIGHT,
    FINGER_LENGTH,
    FINGER_RANGE,
    LIFT_RANGE,
    MAST_HALF,
    MAST_X,
    ROBOT_CONTYPE,
    Robot,
    RobotPose,
)
from cando_sim.physics.world import BIN_INSET, PROP_REGION_SHRINK, PUDDLE_RADIUS
from cando_sim.scene import label_of

__all__ = ["Controller", "PrimitiveError"]

#: Speed limits of the ramped targets: metres (or radians) per second.
SPEED = {"x": 0.8, "y": 0.8, "yaw": 2.0, "lift": 0.5, "arm": 0.5, "wrist": 2.5, "pitch": 1.5, "grip": 0.1}
#: Acceleration limits of the ramped targets: metres (or radians) per second squared.
ACCEL = {"x": 1.5, "y": 1.5, "yaw": 3.0, "lift": 1.5, "arm": 1.5, "wrist": 6.0, "pitch": 4.0, "grip": 1.0}
#: Acceleration scale for carrying things thinner than FLAT_HEIGHT.
FLAT_CARRY_SCALE = 0.2
#: Things up to this mass are carried at full acceleration; heavier ones proportionally gentler, kilograms.
CARRY_LIGHT_KG = 0.6
#: A joint has arrived when within this of its target (metres or radians).
ARRIVED = {"x": 0.008, "y": 0.008, "yaw": 0.005, "lift": 0.01, "arm": 0.01, "wrist": 0.03, "pitch": 0.05, "grip": 0.004}
#: Extra time allowed for a motion to converge after its ramp ends, seconds.
SETTLE_TIMEOUT_S = 2.0
#: Height of the arm while driving, metres above the floor.
TRAVEL_LIFT = 1.0
#: Horizontal distance from base centre to the object when working on it, metres.
WORK_STANDOFF = 0.55
#: The base goes at most this far past a place's approach pose towards it, metres: the
#: mast behind it then stays clear of the place's front edge (APPROACH_CLEARANCE ahead).
MAX_BASE_AHEAD = 0.22
#: Half thickness of the arm beam, metres: it runs level with the wrist.
ARM_HALF = 0.02
#: Turns of the approach tried to keep the arm off taller neighbours, radians (best first).
SWINGS = (0.0, 0.25, -0.25, 0.5, -0.5)
#: Clearance between the arm's line and a neighbour that is enough, metres.
SWING_ENOUGH = 0.06
#: Clearance above an object before descending onto it, metres.
HOVER = 0.04
#: Lowest point of the fingertips above a support while grasping, metres.
FINGERTIP_CLEARANCE = 0.003
#: Things thinner than this are pinched with the fingertips FLAT_TIP_CLEARANCE above the support, metres.
FLAT_HEIGHT, FLAT_TIP_CLEARANCE = 0.015, 0.0015
#: The jaws open this much wider than the object on each side, metres.
JAW_MARGIN = 0.02
#: A finger's outer face lies this far beyond its pad, metres.
FINGER_THICKNESS = 0.015
#: Round things are tried from this many directions over half a turn.
JAW_ANGLES = 8
#: Neighbours farther than this from the grasped thing cannot meet the open fingers, metres.
OBSTACLE_RADIUS = 0.5
#: Clearance beyond which a jaw direction is as good as any other, metres.
JAW_ROOM = 0.03
#: An object is released this high above its support, metres.
RELEASE_HEIGHT = 0.008
#: How far the robot lifts a grasped object off its support, metres.
LIFT_OFF = 0.12
#: A carried thing's bottom stays this far above the floor while driving, metres.
CARRY_FLOOR_CLEARANCE = 0.15
#: Radius of the open middle the robot drives through between places, metres.
HUB_RADIUS = 0.3
#: The wrist and arm stay this far above a grasped object's top, metres.
ARM_CLEARANCE = 0.02
#: Height of the hand above the wrist (palm and carriage), metres.
HAND_HEIGHT = 0.06
#: The fingertips pass this far above a bin's walls, metres.
RIM_CLEARANCE = 0.03
#: A descent that ends more than this above its target hit something, metres.
DESCENT_SHORTFALL = 0.03
#: A wrist this close to a quarter turn already holds the jaw axis along the arm, radians.
ALONG_ARM_TOLERANCE = math.radians(30)
#: A held thing turns only once its far corner clears the mast by this much, metres.
TURN_CLEARANCE = 0.05
#: A put whose hand stops on the target's own walls lets go from at most this high, metres.
DROP_INTO_MAX = 0.12
#: The fingertips stop this far above a knob's bracket, metres.
KNOB_TIP_CLEARANCE = 0.004
#: The fingertips reach this far below a drawer handle's bottom, metres.
HANDLE_TIP_DEPTH = 0.005
#: Pitch of the wrist that pours, radians (past a right angle), and the least tilt of the
#: poured container (its axis from vertical) that counts as pouring, radians.
POUR_PITCH, POUR_MIN_TILT = 1.75, math.radians(45)
#: The poured container's mouth passes this high over the target's top, metres.
POUR_CLEARANCE = 0.05
#: The mouth must end within the target's radius plus this, metres.
POUR_MARGIN = 0.05
#: How far a wipe sweeps to each side of the spill's centre, metres.
WIPE_SWEEP = 0.09
#: The tool is pressed this far below the surface it wipes (it stops on contact), metres.
WIPE_PRESS = 0.004
#: A tool wipes where its bottom is within this of the surface, metres.
WIPE_CONTACT = 0.015
#: The wrist turns at most this far either way, radians (inside its joint range).
WRIST_LIMIT = 2.9
#: The fingertips stay this far above the floor while the hand reaches in low, metres.
FLOOR_CLEARANCE = 0.01
#: The hand stays this far under the shelf above, metres.
CEILING_CLEARANCE = 0.015
#: A put on a magnetic strip lets go this far in front of its face, metres.
MAGNET_GAP = 0.002
#: A put leaves this much room between the placed thing and its neighbours, metres.
FREE_SPOT_GAP = 0.04
#: What the jaws carry keeps this far from the mast, metres.
MAST_CLEARANCE = 0.03
#: A flimsy support gives way under this many times its rated load.
BUCKLE_MARGIN = 1.2
#: How long wait() lets simulated time run, seconds.
WAIT_S = 1.0


class PrimitiveError(Exception):
    """A primitive that cannot be carried out; ``reason`` is one of the divergence reasons."""

    def __init__(self, reason: str, detail: str):
        super().__init__(f"{reason}: {detail}")
        self.reason = reason
        self.detail = detail


class Controller:
    """Drives one world's robot in one physics instance."""

    def __init__(self, world, physics, observer=None):
        self.world = world
        self.physics = physics
        self.robot: Robot = world.robot
        self.observer = observer  # called as observer(physics, sim_time) after every chunk of steps
        self._owner_cache: dict[int, str] | None = None
        # Joint and actuator indices, looked up once: the control loop reads them every chunk.
        self._qadr = {k: int(physics.bind(j).qposadr) for k, j in self.robot.joints().items()}
        self._act = {k: int(physics.bind(a).element_id) for k, a in self.robot.actuators.items()}
        self._flimsy = [p for p in world.places.values() if p.max_load_kg is not None]
        self._magnets = any(p.magnet is not None for p in world.places.values())
        self._object_bodies = {physics.bind(b).element_id for b in world.objects.values()}
        self.buckled: set[str] = set()  # flimsy supports that gave way
        self.at: str | None = None  # the place the robot works at
        self.holding: str | None = None  # object id or portable location in the jaws
        self.liquids = dict(world.liquids)  # liquid id -> location: levels moved by pour, cleared by wipe
        self.filled: set[str] = set()  # what a pour filled
        self.heated: set[str] = set()  # objects that sat in a switched-on heater through a wait
        self.timers: set[str] = set()  # heaters switched on by set(): their timers switch them off after a wait
        self.sim_time = 0.0

    # -- low level ---------------------------------------------------------------------
    def _check(self) -> None:
        d = self.physics.data
        if not np.all(np.isfinite(d.qpos)) or np.any(d.warning.number):
            raise PrimitiveError("instability", "NaN state or MuJoCo warning")

    def _step(self, n: int) -> None:
        if self._magnets:
            self.world.apply_fields(self.physics)
        try:
            self.physics.step(n)
        except PhysicsError as err:  # dm_control raises on MuJoCo's instability warnings
            raise PrimitiveError("instability", str(err)) from None
        self.sim_time += n * self.physics.model.opt.timestep
        self._check()
        if self._flimsy:
            self._buckle()
        if self.observer is not None:
            self.observer(self.physics, self.sim_time)

    def move(self, *, blocked_ok: tuple[str, ...] = (), **targets: float) -> None:
        """Ramps the named joint targets to their values, then waits until they arrive.

        Joints in ``blocked_ok`` may stop short (a descent that ends on contact).
        """
        pose = self._pose()
        ctrl = self.physics.data.ctrl
        start = {k: float(ctrl[self._act[k]]) for k in targets}
        # A smooth (cosine) ramp, within SPEED and ACCEL: it starts and stops without a jerk
        # that would shake a grasped object loose.
        gentle = self._carry_scale()
        duration = max((self._ramp_time(k, abs(v - start[k]), gentle) for k, v in targets.items()), default=0.0)
        dt = self.physics.model.opt.timestep
        steps = max(1, int(duration / dt))
        chunk = 10
        for i in range(0, steps, chunk):
            f = 0.5 - 0.5 * math.cos(math.pi * min(1.0, (i + chunk) / steps))
            for k, v in targets.items():
                ctrl[self._act[k]] = start[k] + f * (v - start[k])
            self._step(chunk)
        waited = 0.0
        while waited < SETTLE_TIMEOUT_S:
            pose = self._pose()
            if all(abs(getattr(pose, k) - v) <= ARRIVED[k] for k, v in targets.items() if k not in blocked_ok):
                return
            self._step(chunk)
            waited += chunk * dt
        if any(k != "grip" for k in targets):
            late = {
                k: round(float(getattr(pose, k) - v), 3)
                for k, v in targets.items()
                if abs(getattr(pose, k) - v) > ARRIVED[k]
            }
            hit = self._blocked_by()
            if hit is not None:
                raise PrimitiveError("collision", f"{hit}; joints short of their targets: {late}")
            raise PrimitiveError("timeout", f"joints did not reach their targets: {late}")

    def _pose(self) -> RobotPose:
        """The robot's joint positions now (as Robot.pose, from cached indices)."""
        q = self.physics.data.qpos
        return RobotPose(**{k: float(q[a]) for k, a in self._qadr.items()})

    @staticmethod
    def _ramp_time(joint: str, distance: float, gentle: float) -> float:
        """Duration of a cosine ramp over ``distance`` within the joint's speed and acceleration."""
        # A cosine ramp of duration T over d peaks at speed (pi/2) d/T and acceleration (pi^2/2) d/T^2.
        by_speed = math.pi / 2 * distance / SPEED[joint]
        by_accel = math.pi * math.sqrt(distance / (2 * ACCEL[joint] * gentle))
        return max(by_speed, by_accel)

    def _carry_scale(self) -> float:
        """Acceleration scale while carrying: heavy things are moved gently (1 when light or empty)."""
        if self.holding is None or self.holding not in self.world.objects:
            return 1.0
        mass = float(self.physics.bind(self.world.objects[self.holding]).mass)
        scale = min(1.0, CARRY_LIGHT_KG / mass)
        if self.world.object_specs[self.holding].extents[2] < FLAT_HEIGHT:
            scale = min(scale, FLAT_CARRY_SCALE)  # a thin thing is pinched by millimetres: gently
        return scale

    def _buckle(self) -> None:
        """A flimsy support (a paper tray) gives way under more than its rated load.

        The load is the mass of the objects resting on its base (not the impact of a drop):
        past the limit the base stops supporting anything, and what it held falls through.
        """
        m, d = self.physics.model, self.physics.data
        for place in self._flimsy:
            if place.name in self.buckled:
                continue
            base = {self.physics.bind(g).element_id for g in place.support_geoms}
            on_it = {
                int(m.geom_bodyid[b])
                for c in d.contact[: d.ncon]
                for a, b in ((c.geom1, c.geom2), (c.geom2, c.geom1))
                if a in base and int(m.geom_bodyid[b]) in self._object_bodies
            }
            if sum(float(m.body_mass[b]) for b in on_it) > place.max_load_kg * BUCKLE_MARGIN:
                for g in base:
                    m.geom_contype[g] = m.geom_conaffinity[g] = 0
                self.buckled.add(place.name)

    def _blocked_by(self) -> str | None:
        """What the robot, or what it carries, is pressing against now (for a stalled motion)."""
        hit = self._blocker()
        return None if hit is None else f"{hit[0]} ran into {hit[1]}"

    def _blocker(self) -> tuple[str, str] | None:
        """(the hand or the carried thing, what it presses against), the carried thing's first."""
        m, d = self.physics.model, self.physics.data
        held = self.world.objects.get(self.holding) if self.holding is not None else None
        if held is None and self.holding in self.world.places:
            held = self.world.places[self.holding].body
        held_id = self.physics.bind(held).element_id if held is not None else None
        owners = self._owners()
        found = []
        for c in d.contact[: d.ncon]:
            for a, b in ((c.geom1, c.geom2), (c.geom2, c.geom1)):
                carried = held_id is not None and m.geom_bodyid[a] == held_id
                if m.geom_contype[a] != ROBOT_CONTYPE and not carried:
                    continue
                other = owners.get(int(m.geom_bodyid[b]))
                if m.geom_contype[b] != ROBOT_CONTYPE and other not in (None, label_of(self.holding or "")):
                    # What the carried thing hits tells more than what the hand touches.
                    found.append(
                        (not carried, f"the carried {label_of(self.holding)}" if carried else "the hand", other)
                    )
        if not found:
            return None
        _, mover, other = min(found)
        return mover, other

    def _owners(self) -> dict[int, str]:
        """Body id -> the object or place it belongs to."""
        if self._owner_cache is None:
            out = {self.physics.bind(b).element_id: label_of(o) for o, b in self.world.objects.items()}
            for name, place in self.world.places.items():
                for g in place.support_geoms:
                    out.setdefault(int(self.physics.model.geom_bodyid[self.physics.bind(g).element_id]),
                                   place.parent or name)  # fmt: skip
                if place.body is not None:
                    out[self.physics.bind(place.body).element_id] = name
            self._owner_cache = out
        return self._owner_cache

    def wait(self, seconds: float) -> None:
        self._step(max(1, round(seconds / self.physics.model.opt.timestep)))

    # -- geometry ------------------------------------------------------------------------
    def _body_pose(self, body) -> tuple[np.ndarray, float]:
        b = self.physics.bind(body)
        mat = np.array(b.xmat).reshape(3, 3)
        return np.array(b.xpos), float(math.atan2(mat[1, 0], mat[0, 0]))

    def _thing(self, name: str):
        """The body and spec of an object id or of a portable location."""
        if name in self.world.objects:
            return self.world.objects[name], self.world.object_specs[name]
        place = self.world.places[name]
        return place.body, None

    def _work_pose(self, target_xy: np.ndarray, *, height: float | None = None, skip: str | None = None):
        """Base pose and arm extension that put the gripper above ``target_xy``.

        The robot faces the place square on (along its approach heading) and slides sideways
        to line up with the target, so the arm enters shelves and bins straight, not across
        their side walls. Where the arm would pass over something taller than ``height``
        (it descends with the hand), the approach turns by one of :data:`SWINGS` to pass
        beside it; shelves are always entered square.
        """
        place = self.world.places[self.at]
        heading = place.placement.approach[2] if place.placement is not None else 0.0
        if height is not None and place.ceiling_z is None:
            tall = self._taller_than(height, skip, target_xy)
            if tall:
                heading = max(SWINGS, key=lambda a: (min(self._arm_clearance(target_xy, heading + a, tall),
                                                         SWING_ENOUGH), -abs(a))) + heading  # fmt: skip
        facing = np.array([math.cos(heading), math.sin(heading)])
        base = np.asarray(target_xy) - WORK_STANDOFF * facing
        if place.placement is not None:
            # Deep in a big place, the base stops short of its front edge (the mast would hit
            # it) and the arm reaches further instead.
            ax, ay, ayaw = place.placement.approach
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
            if o in (skip, self.holding) or o in self.liquids:
                continue
            p, _ = self._body_pose(body)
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

    def _aim(self, target_xy) -> tuple[float, float]:
        """Heading and arm extension that reach ``target_xy`` from where the base actually is.

        Aiming from the measured base pose removes the base's position error from the grasp.
        """
        pose = self._pose()
        d = np.asarray(target_xy) - np.array([pose.x, pose.y])
        arm = float(np.hypot(*d)) - MAST_X - ARM_OFFSET
        if not ARM_RANGE[0] <= arm <= ARM_RANGE[1]:
            raise PrimitiveError("unreachable", f"arm extension {arm:.2f} m out of range")
        return self._face(math.atan2(d[1], d[0])), arm

    def _face(self, yaw: float) -> float:
        """The yaw target nearest the current one (no full turns)."""
        now = self._pose().yaw
        return now + math.remainder(yaw - now, 2 * math.pi)

    # -- primitives --------------------------------------------------------------------------
    def go(self, loc: str) -> None:
        """Drives to a place's approach pose through the open middle of the room."""
        place = self.world.places[loc]
        placement = place.placement
        if placement is None:
            raise PrimitiveError("unreachable", f"{loc} has no approach pose")
        self.move(arm=self._stowed_arm())
        pose = self._pose()
        ax, ay, ayaw = placement.approach
        # The base is holonomic: it backs straight out to the open middle (hub) without
        # turning, turns there only (a carried broom sweeps a wide circle), then drives
        # radially out to the place. Places face the centre, so radial legs never cross one.
        hub_here = np.array([pose.x, pose.y])
        if np.linalg.norm(hub_here) > HUB_RADIUS:
            hub_here = hub_here / np.linalg.norm(hub_here) * HUB_RADIUS
        hub_there = np.array([ax, ay]) / max(np.hypot(ax, ay), 1e-9) * HUB_RADIUS
        self.move(x=float(hub_here[0]), y=float(hub_here[1]))
        # Travel at a middle height, or higher where a load would hang too low.
        self.move(lift=self._travel_lift())
        self.move(yaw=self._face(ayaw))
        self.move(x=float(hub_there[0]), y=float(hub_there[1]))
        self.move(x=ax, y=ay)
        self.move(yaw=self._face(ayaw))
        self.at = loc

    def pick(self, name: str) -> None:
        """Approaches, closes the jaws on ``name`` by contact, lifts, and confirms the grasp."""
        if self.at is None:
            raise PrimitiveError("unreachable", "the robot is at no place")
        if name in self.liquids:
            where = self.liquids[name] or "nowhere"
            raise PrimitiveError("unreachable", f"{label_of(name)} is a liquid in {where}: the jaws cannot hold it")
        body, spec = self._thing(name)
        pos, yaw = self._body_pose(body)
        if spec is not None:
            ex = spec.extents
        else:
            h = self.world.places[name].region.half
            ex = (2 * h[0] / PROP_REGION_SHRINK, 2 * h[1] / PROP_REGION_SHRINK, 0.03)
        bottom = pos[2] - ex[2] / 2 if spec is not None else pos[2]
        # Grasp at mid-height, but high enough that the arm (level with the wrist) passes
        # over the object's top, and never so low that the fingertips hit the support.
        top_of = bottom + ex[2]
        if any(c.joint.parent.parent is body for c in self.world.controls.values()):
            top_of += 2 * KNOB_HALF_HEIGHT  # a dial on top of it (a kettle's switch)
        # Flat things (a knife, a card) are pinched with the fingertips almost on the support.
        tips_up = FINGERTIP_CLEARANCE if ex[2] >= FLAT_HEIGHT else min(FLAT_TIP_CLEARANCE, 0.15 * ex[2])
        grip_z = max(pos[2], top_of + ARM_CLEARANCE - FINGER_LENGTH / 2, bottom + FINGER_LENGTH / 2 + tips_up)
        if spec is None:
            grip_z = bottom + FINGER_LENGTH / 2 + FINGERTIP_CLEARANCE
        lift_at = grip_z + FINGER_LENGTH / 2 - BASE_HEIGHT
        # The arm descends level with the wrist: keep its line off anything taller than that.
        bx, by, heading, arm = self._work_pose(pos[:2], height=grip_z + FINGER_LENGTH / 2 - ARM_HALF, skip=name)
        close_axis, width = self._jaw_axis(name, pos, yaw, ex, spec, across=heading + math.pi / 2)
        top = bottom + ex[2] if spec is not None else bottom + 0.03
        region = region_of(self.world, self.physics, self.at)
        hover = self._below_ceiling(self._hover(lift_at, clear_z=max([top, *self._tops(region, name)])), need=lift_at)
        self.move(lift=hover)
        self.move(yaw=self._face(heading))
        self.move(x=bx, y=by)
        heading, arm = self._aim(pos[:2])
        wrist = math.remainder(close_axis - heading - math.pi / 2, math.pi)
        self.move(yaw=heading, wrist=wrist, grip=min(FINGER_RANGE[1], width / 2 + JAW_MARGIN))
        self.move(arm=arm)
        self._descend(lift_at)
        self.move(grip=0.0, blocked_ok=("grip",))
        self.wait(0.3)
        # Lift clear of the walls and neighbours it will pass on the way out.
        below = max(0.0, grip_z - FINGER_LENGTH / 2 - bottom)
        tallest = max(self._tops(region, name), default=None)
        try:
            out = max(lift_at + LIFT_OFF, self._hover(lift_at, clear_z=tallest, below=below))
        except PrimitiveError:
            out = lift_at + LIFT_OFF
        self.move(lift=self._below_ceiling(out))
        self.wait(0.3)
        state = read_state(self.world, self.physics, self.liquids)
        held = state.held == name if spec is not None else self._prop_held(name)
        if not held:
            self.move(grip=FINGER_RANGE[1] / 2, blocked_ok=("grip",))
            self.move(lift=TRAVEL_LIFT - BASE_HEIGHT)
            raise PrimitiveError("slip", f"{name} is not between both jaws after the lift")
        self.holding = name
        self.move(arm=self._stowed_arm())

    def _jaw_axis(self, name, pos, yaw, ex, spec, *, across: float) -> tuple[float, float]:
        """The direction the jaws close along, and the width they close on.

        Round things can be taken from any side; boxes across one of their two sides. Of the
        ways that fit the jaws, the one whose open fingers land farthest from neighbours and
        walls wins; then, for a thing lying flat, the narrower side; then closing across the
        approach.
        """
        round_ = (
            spec is not None
            and spec.shape in ("sphere", "revolve")
            or (spec is not None and spec.shape in ("cylinder", "ellipsoid") and abs(ex[0] - ex[1]) < 0.005)
        )
        if round_:
            options = [(across + k * math.pi / JAW_ANGLES, ex[0]) for k in range(JAW_ANGLES)]
        else:
            options = [(yaw, ex[0]), (yaw + math.pi / 2, ex[1])]
        fitting = [(c, w) for c, w in options if w / 2 + JAW_MARGIN <= FINGER_RANGE[1]]
        if self.world.places[self.at].ceiling_z is not None and fitting:
            # Under a shelf the hand comes in from the side: a leading finger would push the
            # object away, so the jaws straddle it across the approach.
            square = min(abs(math.remainder(c - across, math.pi)) for c, _ in fitting)
            fitting = [(c, w) for c, w in fitting if abs(math.remainder(c - across, math.pi)) <= square + 1e-6]
        if not fitting:
            raise PrimitiveError("unreachable", f"{name} is {min(ex[0], ex[1]):.2f} m wide; the jaws open to "
                                 f"{2 * FINGER_RANGE[1]:.2f} m")  # fmt: skip
        obstacles = self._obstacles(name, tips_z=pos[2] - ex[2] / 2)
        lying = ex[2] <= min(ex[0], ex[1])

        def score(option):
            axis, width = option
            d = np.array([math.cos(axis), math.sin(axis)])
            reach = min(FINGER_RANGE[1], width / 2 + JAW_MARGIN) + FINGER_THICKNESS
            clear = min((f(pos[:2] + sign * reach * d) for f in obstacles for sign in (1, -1)), default=1.0)
            skew = abs(math.remainder(axis - across, math.pi))
            # Room first, then (for a thing lying flat) the narrow side: a pencil across, not
            # end to end; then square on.
            narrow = -round(width, 3) if lying else 0.0
            return (round(min(clear, JAW_ROOM), 3), narrow, -skew)

        return max(fitting, key=score)

    def _obstacles(self, name: str, tips_z: float):
        """Clearance functions (metres, negative inside) of what the open fingers must miss."""
        out = []
        here = self._body_pose(self._thing(name)[0])[0][:2]
        for o, body in self.world.objects.items():
            if o == name or o in self.liquids:
                continue
            p, _ = self._body_pose(body)
            ex = self.world.object_specs[o].extents
            if p[2] + ex[2] / 2 > tips_z and np.linalg.norm(p[:2] - here) < OBSTACLE_RADIUS:
                r = max(ex[:2]) / 2
                out.append(lambda q, p=p[:2], r=r: float(np.linalg.norm(q - p) - r))
        place = self.world.places[self.at]
        if place.body is not None and place.rim_z is not None and place.round:
            centre, _ = self._body_pose(place.body)
            radius = place.region.half[0] / PROP_REGION_SHRINK
            out.append(lambda q, c=centre[:2], r=radius: float(r - np.linalg.norm(q - c)))
        elif place.rim_z is not None:
            region = region_of(self.world, self.physics, self.at)
            # A bin's walls are BIN_INSET outside its region; a box prop's are at its edge.
            grow = BIN_INSET if place.body is None else None
            half = (
                np.array(region.half[:2]) + grow if grow is not None else np.array(region.half[:2]) / PROP_REGION_SHRINK
            )
            c, s = math.cos(-region.yaw), math.sin(-region.yaw)

            def inside(q, region=region, half=half, c=c, s=s):
                d = q - np.asarray(region.center[:2])
                local = np.array([c * d[0] - s * d[1], s * d[0] + c * d[1]])
                return float(np.min(half - np.abs(local)))

            out.append(inside)
        return out

    def _hover(self, lift_at: float, clear_z: float | None = None, below: float = 0.0) -> float:
        """Lift target for reaching in.

        From above where there is room: the fingertips clear ``clear_z`` (the tallest thing
        under the hand's path) and a bin's walls, and a carried thing that hangs ``below``
        the fingertips clears them too. Under a shelf there is no room above, so
        the hand comes in from the side, just above its grasp height.
        """
        place = self.world.places[self.at]
        hover = lift_at + HOVER
        rim = place.rim_z
        if place.body is not None:
            # A prop's walls move with it: clear them where the prop stands now.
            rim = float(self.physics.bind(place.body).xpos[2]) + (place.rim_z or 0.0)
        tips = max(z for z in (clear_z, rim) if z is not None) if (clear_z or rim) else None
        if tips is not None:
            over = tips + below + RIM_CLEARANCE + FINGER_LENGTH - BASE_HEIGHT
            room = place.ceiling_z is None or over + BASE_HEIGHT + HAND_HEIGHT <= place.ceiling_z
            if room:
                hover = max(hover, over)
        if not LIFT_RANGE[0] - BASE_HEIGHT <= hover <= LIFT_RANGE[1] - BASE_HEIGHT:
            raise PrimitiveError("unreachable", f"the hand would need to be at {hover + BASE_HEIGHT:.2f} m")
        return hover

    def _descend(self, lift_at: float, into: str | None = None) -> None:
        """Lowers the hand to ``lift_at``; stopping on contact a little short is fine.

        With ``into`` (a put), a hand that stops on the walls of that very place or on what
        already rests in it, up to DROP_INTO_MAX above its target, lets go there: the thing
        drops the rest of the way, and the verdict still reads where it comes to rest.
        """
        self.move(lift=lift_at, blocked_ok=("lift",))
        short = self._pose().lift - lift_at
        if short <= DESCENT_SHORTFALL:
            return
        hit = self._blocker()
        if into is not None and hit is not None and short <= DROP_INTO_MAX:
            place = self.world.places[into]
            region = region_of(self.world, self.physics, into)
            resting = {
                label_of(o)
                for o, body in self.world.objects.items()
                if o != self.holding and region.contains(self._body_pose(body)[0], margin=0.05)
            }
            if hit[1] in (into, place.parent) or hit[1] in resting:
                return
        where = "" if hit is None else f": {hit[0]} ran into {hit[1]}"
        raise PrimitiveError("collision", f"the hand stopped {short:.2f} m above its target{where}")

    def _prop_held(self, name: str) -> bool:
        body = self.world.places[name].body
        bid = self.physics.bind(body).element_id
        pads = {self.physics.bind(g).element_id for g in self.robot.pad_geoms}
        m, d = self.physics.model, self.physics.data
        touched = set()
        for c in d.contact[: d.ncon]:
            for a, b in ((c.geom1, c.geom2), (c.geom2, c.geom1)):
                if m.geom_bodyid[a] == bid and b in pads:
                    touched.add(int(b))
        return len(touched) == 2

    def put(self, name: str) -> None:
        """Lowers the held ``name`` onto a free spot of the current place and lets go."""
        if self.holding != name:
            raise PrimitiveError("drop", f"the jaws do not hold {name}")
        region = region_of(self.world, self.physics, self.at)
        body, spec = self._thing(name)
        turn, half_xy = self._lay_along(body, spec, region)
        # The open fingers reach past the thing along the jaw axis: keep that room too.
        pose = self._pose()
        jaw = pose.yaw + pose.wrist + turn + math.pi / 2 - region.yaw  # the jaw axis in the region's frame
        reach = JAW_MARGIN + FINGER_THICKNESS
        fingers = (half_xy[0] + reach * abs(math.cos(jaw)), half_xy[1] + reach * abs(math.sin(jaw)))
        place = self.world.places[self.at]
        square = place.ceiling_z is not None or place.magnet is not None
        if square and spec is not None:
            # Under a shelf or against a strip the jaws end square on (the fingers slide out
            # sideways): the thing keeps the turn its grasp gives it.
            turn = 0.0
            narrow_grasp = 2 * pose.grip <= (min(spec.extents[:2]) + max(spec.extents[:2])) / 2
            major, minor = max(spec.extents[:2]) / 2, min(spec.extents[:2]) / 2
            half_xy = (major, minor) if narrow_grasp else (minor, major)
            fingers = (half_xy[0], half_xy[1] + reach)
        spot = self._free_spot(region, name, half_xy, fingers)
        if place.magnet is not None:
            # Let go with its back just off the strip's face, where the magnet reaches it.
            bar = self.physics.bind(place.magnet[0])
            normal = np.array(bar.xmat).reshape(3, 3)[:2, 0]
            face = np.array(bar.xpos[:2]) + normal * float(bar.size[0])
            off = float(np.dot(spot - face, normal))
            spot = spot + normal * (half_xy[0] + MAGNET_GAP - off)
        pos, _ = self._body_pose(body)
        grip_site = np.array(self.physics.bind(self.robot.grip_site).xpos)
        hang = grip_site[2] - pos[2]  # the object's centre below the grip centre
        bottom_offset = (spec.extents[2] / 2) if spec is not None else 0.0
        support = place.release_z if place.release_z is not None else region.center[2]
        lift_at = support + bottom_offset + RELEASE_HEIGHT + hang + FINGER_LENGTH / 2 - BASE_HEIGHT
        walls = self._walls(region)
        wide = max(fingers) > walls[0] if place.round else fingers[0] > walls[0] or fingers[1] > walls[1]
        if place.rim_z is not None and wide:
            # The open jaws do not fit inside the walls (a portion of rice in a bowl): let go
            # with the fingertips just over the rim rather than wedge them in.
            rim = place.rim_z if place.body is None else float(self.physics.bind(place.body).xpos[2]) + place.rim_z
            lift_at = max(lift_at, rim + RIM_CLEARANCE + FINGER_LENGTH - BASE_HEIGHT)
        wrist_z = lift_at + BASE_HEIGHT
        bx, by, heading, arm = self._work_pose(spot, height=wrist_z - ARM_HALF, skip=name)
        tallest = max((z for z in self._tops(region, name)), default=region.center[2])
        carried_below = hang + bottom_offset  # how far the carried thing hangs below the grip centre
        below = max(0.0, carried_below - FINGER_LENGTH / 2)
        self.move(lift=self._below_ceiling(self._hover(lift_at, clear_z=tallest, below=below), need=lift_at))
        self.move(yaw=self._face(heading))
        self.move(x=bx, y=by)
        heading, arm = self._aim(spot)
        # The base turns by (heading - now) on the way; the wrist makes up the rest of ``turn``.
        wrist = self._pose().wrist + turn - (heading - self._pose().yaw)
        wrist = 0.0 if square else float(np.clip(wrist, -WRIST_LIMIT, WRIST_LIMIT))
        if square:
            # Square before reaching in under the shelf, where there is no room to turn.
            self.move(yaw=heading, wrist=wrist, blocked_ok=("wrist",))
            self.move(arm=arm)
        else:
            # A wide thing turned close in would sweep into the mast: reach out until it
            # clears, turn, then reach the rest of the way (a small thing turns at once).
            self.move(yaw=heading)
            extent = math.hypot(*spec.extents[:2]) / 2 if spec is not None else math.hypot(*half_xy)
            clear = extent + TURN_CLEARANCE - ARM_OFFSET
            if clear > self._pose().arm:
                self.move(arm=float(min(arm, clear)))
            self.move(wrist=wrist, blocked_ok=("wrist",))
            self.move(arm=arm)
        self._descend(lift_at, into=self.at)
        self.wait(0.2)
        # Release from where the jaws are, not from a fixed opening.
        current = self._pose().grip
        self.move(grip=min(FINGER_RANGE[1], current + 2 * JAW_MARGIN), blocked_ok=("grip",))
        self.wait(0.3)
        # The fingertips rise past the top of what they let go before the arm draws back.
        placed_top = self._body_pose(body)[0][2] + (spec.extents[2] / 2 if spec is not None else 0.03)
        self.move(lift=self._hover(lift_at, clear_z=max(tallest, placed_top)))
        self.move(arm=ARM_RANGE[0])
        self.holding = None

    # -- switches, doors, spills and liquids ---------------------------------------------
    def operate(self, entity: str, flag: str, value: bool) -> None:
        """Turns a knob (``flag="on"``) or pulls/pushes a drawer (``"open"``) to ``value`` by contact."""
        control = self.world.control(flag, entity)
        if control is None:
            raise PrimitiveError("unreachable", f"{entity} has no {'switch' if flag == 'on' else 'door'} to operate")
        if self.at is None:
            raise PrimitiveError("unreachable", "the robot is at no place")
        if self.holding is not None:
            # One hand: what it holds is set down here, and taken up again after.
            held = self.holding
            self.put(held)
            self.operate(entity, flag, value)
            self.pick(held)
            return
        geom = self.physics.bind(control.grasp)
        target = np.array(geom.xpos)
        joint = self.physics.bind(control.joint)
        if control.kind == "knob":
            support = target[2] - KNOB_HALF_HEIGHT  # the fingertips stop just above what the dial stands on
            grip_z = support + KNOB_TIP_CLEARANCE + FINGER_LENGTH / 2
            width = 2 * KNOB_RADIUS
        else:
            grip_z = target[2] - HANDLE_HALF_HEIGHT - HANDLE_TIP_DEPTH + FINGER_LENGTH / 2
            width = 2 * HANDLE_RADIUS
        lift_at = grip_z + FINGER_LENGTH / 2 - BASE_HEIGHT
        bx, by, heading, _ = self._work_pose(target[:2])
        hover = self._bounded(lift_at + HOVER)
        # Come down only once the base has backed off: the retracted hand may still be over
        # the fixture (just after a put into it).
        self.move(lift=max(hover, self._pose().lift))
        self.move(yaw=self._face(heading))
        self.move(x=bx, y=by)
        self.move(lift=hover)
        heading, arm = self._aim(target[:2])
        # Knobs and handle bars are round: close across the approach, the fingers pass either side.
        self.move(yaw=heading, wrist=0.0, pitch=0.0, grip=width / 2 + JAW_MARGIN)
        self.move(arm=arm)
        self._descend(lift_at)
        self.move(grip=0.0, blocked_ok=("grip",))
        self.wait(0.2)
        q = float(np.ravel(joint.qpos)[0])
        if control.kind == "knob":
            goal = KNOB_TURN_RAD if value else 0.0
            wrist = self._pose().wrist + (goal - q)
            self.move(wrist=wrist, blocked_ok=("wrist",))
        else:
            goal = DRAWER_TRAVEL_M if value else 0.0
            # The drawer slides towards the robot: pulling it out is retracting the arm.
            self.move(arm=self._pose().arm - (goal - q), blocked_ok=("arm",))
        self.wait(0.2)
        current = self._pose().grip
        self.move(grip=min(FINGER_RANGE[1], current + 2 * JAW_MARGIN), blocked_ok=("grip",))
        # Up until the fingertips clear the dial or handle, then back, then square the wrist.
        tall = 2 * (KNOB_HALF_HEIGHT if control.kind == "knob" else HANDLE_HALF_HEIGHT)
        self.move(lift=self._bounded(self._below_ceiling(lift_at + tall + RIM_CLEARANCE)), blocked_ok=("lift",))
        self.move(arm=ARM_RANGE[0])
        self.move(wrist=0.0)
        if control_value(self.physics, control) != value:
            q = float(np.ravel(joint.qpos)[0])
            raise PrimitiveError("slip", f"the {control.kind} of {entity} stopped at {q:.2f} and reads "
                                 f"{'on/open' if not value else 'off/closed'}")  # fmt: skip

    def wipe(self, spill: str) -> None:
        """Sweeps the held tool over a spill; the spill is gone once the tool has passed over it."""
        if self.holding is None or self.holding not in self.world.objects:
            raise PrimitiveError("drop", "wipe needs a tool in the jaws")
        if self.liquids.get(spill) is None:
            raise PrimitiveError("unreachable", f"{spill} is not here to wipe")
        tool = self.holding
        body, spec = self._thing(tool)
        puddle = np.array(self.physics.bind(self.world.puddles[spill]).xpos)
        region = region_of(self.world, self.physics, self.at)
        surface = float(puddle[2])
        pos, _ = self._body_pose(body)
        hang = float(self.physics.bind(self.robot.grip_site).xpos[2]) - pos[2]
        lift_at = surface + spec.extents[2] / 2 - WIPE_PRESS + hang + FINGER_LENGTH / 2 - BASE_HEIGHT
        tallest = max((z for z in self._tops(region, tool)), default=region.center[2])
        bx, by, heading, _ = self._work_pose(puddle[:2])
        self.move(lift=self._below_ceiling(self._hover(lift_at, clear_z=tallest)))
        self.move(yaw=self._face(heading))
        self.move(x=bx, y=by)
        heading, arm = self._aim(puddle[:2])
        self.move(yaw=heading)
        start = float(np.clip(arm - WIPE_SWEEP, *ARM_RANGE))
        self.move(arm=start)
        self._descend(lift_at)
        swept = False
        for end in (arm + WIPE_SWEEP, arm - WIPE_SWEEP, arm):
            end = float(np.clip(end, *ARM_RANGE))
            now = self._pose().arm
            for f in np.linspace(0.25, 1.0, 4):
                self.move(arm=now + f * (end - now), blocked_ok=("arm",))
                p, _ = self._body_pose(body)
                low = p[2] - spec.extents[2] / 2 <= surface + WIPE_CONTACT
                over = np.linalg.norm(p[:2] - puddle[:2]) <= PUDDLE_RADIUS + max(spec.extents[:2]) / 2
                swept = swept or (low and over)
        self.move(lift=self._hover(lift_at, clear_z=tallest))
        self.move(arm=self._stowed_arm())
        if not swept:
            raise PrimitiveError("unreachable", f"the {label_of(tool)} never touched the {label_of(spill)}")
        self.liquids[spill] = None
        rgba = self.physics.bind(self.world.puddles[spill]).rgba
        rgba[3] = 0.0  # wiped: the puddle is no longer drawn

    def pour(self, target: str) -> None:
        """Tilts the held container over ``target``; the target is filled if the mouth was over it."""
        if self.holding is None:
            raise PrimitiveError("drop", "pour needs a container in the jaws")
        held = self.holding
        body, spec = self._thing(held)
        tbody, tspec = self._thing(target)
        if tbody is None:
            # A fixed place (a sink, a bin): pour over the middle of its region, above its walls.
            place = self.world.places[target]
            tpos = np.array(place.region.center)
            t_top = place.rim_z if place.rim_z is not None else tpos[2]
            t_radius = min(place.region.half[:2])
        elif tspec is not None:
            tpos, _ = self._body_pose(tbody)
            t_top, t_radius = tpos[2] + tspec.extents[2] / 2, max(tspec.extents[:2]) / 2
        else:
            tpos, _ = self._body_pose(tbody)
            place = self.world.places[target]
            t_top, t_radius = tpos[2] + (place.rim_z or 0.0), place.region.half[0] / PROP_REGION_SHRINK
        height = spec.extents[2] if spec is not None else 2 * (self.world.places[held].rim_z or 0.03)
        pos, _ = self._body_pose(body)
        hang = float(self.physics.bind(self.robot.grip_site).xpos[2]) - pos[2]
        mouth = height / 2 - hang  # from the grip centre up to the mouth, metres
        # High enough that no part of the container, turning about the grip, reaches the target.
        width = max(spec.extents[:2]) if spec is not None else 2 * self.world.places[held].region.half[0]
        swing = math.hypot(width / 2, max(hang + height / 2, mouth))
        grip_z = t_top + POUR_CLEARANCE + swing
        lift_at = grip_z + FINGER_LENGTH / 2 - BASE_HEIGHT
        self.move(lift=max(self._pose().lift, self._bounded(lift_at)))
        # Tip sideways, across the arm: tipped along it, the container's back would rise into
        # the arm's beam behind the wrist. So the jaw (pitch) axis goes along the arm, a wrist
        # quarter turn from square; a pan grasped that way already needs no turn.
        now = self._pose().wrist
        if abs(abs(now) - math.pi / 2) < ALONG_ARM_TOLERANCE:
            wrist = now
        else:
            wrist = now + math.pi / 2 if now + math.pi / 2 <= WRIST_LIMIT else now - math.pi / 2
        spot = np.array(tpos[:2])
        for _ in range(2):  # the mouth swings forward as the hand pitches: stand back by as much
            bx, by, heading, _ = self._work_pose(spot)
            ahead = heading + wrist  # the hand's forward axis
            spot = tpos[:2] - mouth * math.sin(POUR_PITCH) * np.array([math.cos(ahead), math.sin(ahead)])
        self.move(yaw=self._face(heading))
        self.move(x=bx, y=by)
        heading, arm = self._aim(spot)
        self.move(yaw=heading)
        self.move(arm=arm)
        # Turn once reached out: a wide pan turned close in would sweep into the mast.
        self.move(wrist=wrist, blocked_ok=("wrist",))
        self.move(lift=self._bounded(lift_at), blocked_ok=("lift",))
        self.move(pitch=POUR_PITCH, blocked_ok=("pitch",))
        self.wait(0.5)
        mat = np.array(self.physics.bind(body).xmat).reshape(3, 3)
        tilt = math.acos(float(np.clip(mat[2, 2], -1.0, 1.0)))
        lip = np.array(self.physics.bind(body).xpos) + mat[:, 2] * (height / 2 if spec is not None else 0.0)
        over = np.linalg.norm(lip[:2] - tpos[:2]) <= t_radius + POUR_MARGIN and lip[2] > t_top - 0.02
        self.move(pitch=0.0, blocked_ok=("pitch",))
        self.move(wrist=now, blocked_ok=("wrist",))
        self.wait(0.3)
        self.move(arm=self._stowed_arm())
        if tilt < POUR_MIN_TILT:
            raise PrimitiveError("slip", f"{label_of(held)} tilted only {math.degrees(tilt):.0f} degrees")
        if not over:
            raise PrimitiveError("unreachable", f"the mouth of {label_of(held)} missed {label_of(target)}")
        self.filled.add(target)
        if held in self.world.places and target in self.world.places:
            for liquid, at in self.liquids.items():
                if at == held:
                    self.liquids[liquid] = target
                    # Poured out: the held pan's puddle is no longer drawn (the level moved).
                    self.physics.bind(self.world.puddles[liquid]).rgba[3] = 0.0

    def heat(self, seconds: float) -> None:
        """Lets time run; what sits in a switched-on heater is heated, then timers switch heaters off."""
        self.wait(seconds)
        state = read_state(self.world, self.physics, self.liquids)
        hot = [
            loc
            for loc in self.world.scene.heaters
            if (c := self.world.control("on", loc)) is not None and control_value(self.physics, c)
        ]
        for loc in hot:
            inside = set(state.contents.get(loc, ()))
            # Props standing in the heater (a plate in the microwave) heat what they hold.
            region = region_of(self.world, self.physics, loc)
            for prop, place in self.world.places.items():
                if place.body is not None and region.contains(self._body_pose(place.body)[0], margin=0.05):
                    inside |= set(state.contents.get(prop, ()))
            self.heated |= inside
        for loc in list(self.timers):
            # The appliance's own timer turns its dial back: the one joint not moved by the robot.
            control = self.world.control("on", loc)
            if control is not None:
                set_control(self.physics, control, False)
            self.timers.discard(loc)

    def flags(self) -> frozenset[tuple[str, str]]:
        """The flags that hold physically now: controls read from their joints, fills and heat."""
        out = {(f, e) for (f, e), c in self.world.controls.items() if control_value(self.physics, c)}
        out |= {("filled", t) for t in self.filled} | {("heated", o) for o in self.heated}
        return frozenset(out)

    def _travel_lift(self) -> float:
        """Lift target for driving: TRAVEL_LIFT, or high enough that a load clears the floor."""
        lift = TRAVEL_LIFT - BASE_HEIGHT
        if self.holding is not None:
            body, spec = self._thing(self.holding)
            pos, _ = self._body_pose(body)
            half = spec.extents[2] / 2 if spec is not None else 0.03
            tips_above = float(self.physics.bind(self.robot.grip_site).xpos[2]) - (pos[2] - half)  # grip to bottom
            lift = max(lift, CARRY_FLOOR_CLEARANCE + tips_above + FINGER_LENGTH / 2 - BASE_HEIGHT)
            # A load is never lowered on the way: going down only shakes a pinched thing loose.
            lift = max(lift, self._pose().lift)
        return float(min(lift, LIFT_RANGE[1] - BASE_HEIGHT))

    def _stowed_arm(self) -> float:
        """Arm extension for carrying: as short as keeps what the jaws hold clear of the mast."""
        if self.holding is None:
            return ARM_RANGE[0]
        body, spec = self._thing(self.holding)
        grip = np.array(self.physics.bind(self.robot.grip_site).xpos)[:2]
        centre, _ = self._body_pose(body)
        if spec is not None:
            half = max(spec.extents[:2]) / 2
        else:
            half = self.world.places[self.holding].region.half[0] / PROP_REGION_SHRINK
        reach = float(np.linalg.norm(centre[:2] - grip)) + half  # how far the held thing extends from the grip
        # The grip is MAST_X + ARM_OFFSET + arm ahead of the base centre; the mast's face at MAST_X + MAST_HALF.
        return float(np.clip(reach + MAST_HALF + MAST_CLEARANCE - ARM_OFFSET, *ARM_RANGE))

    def _below_ceiling(self, lift: float, need: float | None = None) -> float:
        """A lift target capped so the hand stays under the shelf above (if any).

        ``need`` is the lowest lift the motion needs (the grasp or release height): where the
        hand cannot get that low under the shelf, or would touch the floor on the way in,
        the place is out of reach.
        """
        ceiling = self.world.places[self.at].ceiling_z
        if ceiling is None:
            return lift
        cap = ceiling - HAND_HEIGHT - CEILING_CLEARANCE - BASE_HEIGHT
        if need is not None and cap < need - DESCENT_SHORTFALL:
            raise PrimitiveError("unreachable", f"no room for the hand under {self.at}: it would have to go "
                                 f"{need - cap:.2f} m higher than the space allows")  # fmt: skip
        if cap + BASE_HEIGHT - FINGER_LENGTH < FLOOR_CLEARANCE:
            raise PrimitiveError(
                "unreachable", f"{self.at} is too low: the fingers would drag on the floor to reach in"
            )
        return min(lift, cap)

    def _bounded(self, lift: float) -> float:
        if not LIFT_RANGE[0] - BASE_HEIGHT <= lift <= LIFT_RANGE[1] - BASE_HEIGHT:
            raise PrimitiveError("unreachable", f"the hand would need to be at {lift + BASE_HEIGHT:.2f} m")
        return lift

    def _lay_along(self, body, spec, region: Region) -> tuple[float, tuple[float, float]]:
        """How far to turn a held thing so its long side lies along the region's long side.

        Returns the turn (radians, within a quarter turn) and the thing's half extents in
        the region's frame once turned.
        """
        if spec is None:  # a prop: keep it as it is
            h = self.world.places[self.holding].region.half
            return 0.0, (h[0] / PROP_REGION_SHRINK, h[1] / PROP_REGION_SHRINK)
        mat = np.array(self.physics.bind(body).xmat).reshape(3, 3)
        long_axis = mat[:, 0] if spec.extents[0] >= spec.extents[1] else mat[:, 1]
        now = math.atan2(long_axis[1], long_axis[0])
        along_y = region.half[1] >= region.half[0]
        want = region.yaw + (math.pi / 2 if along_y else 0.0)
        turn = math.remainder(want - now, math.pi)
        major, minor = max(spec.extents[:2]) / 2, min(spec.extents[:2]) / 2
        return turn, ((minor, major) if along_y else (major, minor))

    def _tops(self, region: Region, name: str):
        """Top heights of the objects resting in a region, other than ``name``, metres."""
        for o, body in self.world.objects.items():
            if o == name or o in self.liquids:
                continue
            p, _ = self._body_pose(body)
            if region.contains(p, margin=0.05):
                yield p[2] + self.world.object_specs[o].extents[2] / 2

    def _free_spot(self, region: Region, name: str, half_xy, fingers) -> np.ndarray:
        """A point of the region where ``name`` fits, and the open fingers around it.

        ``half_xy`` are the thing's half extents in the region's frame and ``fingers`` the
        half extents it takes with the open jaws around it. Front spots come first (nearest
        the robot), then further back. The thing stays inside the region, the fingers inside
        the walls (a bin's or a box's), and both clear of everything resting there.
        """
        others = []
        for o, body in self.world.objects.items():
            if o == name or o in self.liquids:
                continue
            p, _ = self._body_pose(body)
            if region.contains(p, margin=0.05):
                others.append((p[:2], max(self.world.object_specs[o].extents[:2]) / 2))
        c, s = math.cos(region.yaw), math.sin(region.yaw)
        walls = self._walls(region)
        room_x = max(0.0, min(region.half[0] - half_xy[0], walls[0] - fingers[0]))
        room_y = max(0.0, min(region.half[1] - half_xy[1], walls[1] - fingers[1]))

        def clearance(p: np.ndarray) -> float:
            out = 1.0
            for q, r in others:
                d = q - p
                local = np.abs([c * d[0] + s * d[1], -s * d[0] + c * d[1]]) - np.asarray(fingers)
                out = min(out, float(np.linalg.norm(np.maximum(local, 0.0))) - r)
            return out

        best, best_clear = None, -np.inf
        for lx in np.linspace(room_x, -room_x, 5):
            for ly in sorted(np.linspace(-room_y, room_y, 9), key=abs):
                p = np.array([region.center[0] + c * lx - s * ly, region.center[1] + s * lx + c * ly])
                clear = clearance(p)
                if clear > FREE_SPOT_GAP:
                    return p
                if clear > best_clear:
                    best, best_clear = p, clear
        return best

    def _walls(self, region: Region) -> tuple[float, float]:
        """Half extents of the walls around the current place's region (none: infinite), metres."""
        place = self.world.places[self.at]
        if place.kind == "shelf":  # side panels (or the next column) just past the region's sides
            return (np.inf, region.half[1] + BIN_INSET)
        if place.rim_z is None:
            return (np.inf, np.inf)
        if place.body is not None:  # a prop: its walls are at its edge
            return (region.half[0] / PROP_REGION_SHRINK, region.half[1] / PROP_REGION_SHRINK)
        return (region.half[0] + BIN_INSET, region.half[1] + BIN_INSET)
