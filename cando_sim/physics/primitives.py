"""Scripted primitives: each plan verb as a small state machine over the robot's actuators.

Targets are ramped at bounded speeds (a step target slams the fingers through small
objects) and every phase waits for the joints to converge or times out. Objects move only
through contacts: ``pick`` closes force-limited jaws on the object and lifts it; ``put``
lowers it onto a free spot and opens the jaws from where they are.

Each primitive returns a :class:`StepOutcome`; a physics fault or a timeout becomes a
failure reason, never an exception.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from cando_sim.physics.layout import Region
from cando_sim.physics.predicates import read_state, region_of
from cando_sim.physics.robot import (
    ARM_OFFSET,
    ARM_RANGE,
    BASE_HEIGHT,
    FINGER_LENGTH,
    FINGER_RANGE,
    LIFT_RANGE,
    MAST_X,
    Robot,
)

__all__ = ["Controller", "StepOutcome", "PrimitiveError"]

#: Speed limits of the ramped targets: metres (or radians) per second.
SPEED = {"x": 0.8, "y": 0.8, "yaw": 2.0, "lift": 0.5, "arm": 0.5, "wrist": 2.5, "grip": 0.1}
#: A joint has arrived when within this of its target (metres or radians).
ARRIVED = {"x": 0.008, "y": 0.008, "yaw": 0.005, "lift": 0.01, "arm": 0.01, "wrist": 0.03, "grip": 0.004}
#: Extra time allowed for a motion to converge after its ramp ends, seconds.
SETTLE_TIMEOUT_S = 2.0
#: Height of the arm while driving, metres above the floor.
TRAVEL_LIFT = 1.0
#: Horizontal distance from base centre to the object when working on it, metres.
WORK_STANDOFF = 0.55
#: Clearance above an object before descending onto it, metres.
HOVER = 0.04
#: Lowest point of the fingertips above a support while grasping, metres.
FINGERTIP_CLEARANCE = 0.003
#: The jaws open this much wider than the object on each side, metres.
JAW_MARGIN = 0.025
#: An object is released this high above its support, metres.
RELEASE_HEIGHT = 0.008
#: How far the robot lifts a grasped object off its support, metres.
LIFT_OFF = 0.12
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


class PrimitiveError(Exception):
    """A primitive that cannot be carried out; ``reason`` is one of the divergence reasons."""

    def __init__(self, reason: str, detail: str):
        super().__init__(f"{reason}: {detail}")
        self.reason = reason
        self.detail = detail


@dataclasses.dataclass(frozen=True)
class StepOutcome:
    """What one primitive did: ok, or the reason it failed (slip, drop, unreachable, ...)."""

    ok: bool
    reason: str | None = None
    detail: str = ""


class Controller:
    """Drives one world's robot in one physics instance."""

    def __init__(self, world, physics):
        self.world = world
        self.physics = physics
        self.robot: Robot = world.robot
        self.at: str | None = None  # the place the robot works at
        self.holding: str | None = None  # object id or portable location in the jaws
        self.sim_time = 0.0

    # -- low level ---------------------------------------------------------------------
    def _check(self) -> None:
        d = self.physics.data
        if not np.all(np.isfinite(d.qpos)) or any(w.number for w in d.warning):
            raise PrimitiveError("instability", "NaN state or MuJoCo warning")

    def _step(self, n: int) -> None:
        self.physics.step(n)
        self.sim_time += n * self.physics.model.opt.timestep
        self._check()

    def move(self, *, blocked_ok: tuple[str, ...] = (), **targets: float) -> None:
        """Ramps the named joint targets to their values, then waits until they arrive.

        Joints in ``blocked_ok`` may stop short (a descent that ends on contact).
        """
        pose = self.robot.pose(self.physics)
        start = {k: float(self.physics.bind(self.robot.actuators[k]).ctrl) for k in targets}
        duration = max(abs(v - start[k]) / SPEED[k] for k, v in targets.items()) if targets else 0.0
        dt = self.physics.model.opt.timestep
        steps = max(1, int(duration / dt))
        chunk = 10
        for i in range(0, steps, chunk):
            f = min(1.0, (i + chunk) / steps)
            for k, v in targets.items():
                self.physics.bind(self.robot.actuators[k]).ctrl = start[k] + f * (v - start[k])
            self._step(chunk)
        waited = 0.0
        while waited < SETTLE_TIMEOUT_S:
            pose = self.robot.pose(self.physics)
            if all(abs(getattr(pose, k) - v) <= ARRIVED[k] for k, v in targets.items() if k not in blocked_ok):
                return
            self._step(chunk)
            waited += chunk * dt
        if any(k != "grip" for k in targets):
            late = {
                k: round(getattr(pose, k) - v, 3) for k, v in targets.items() if abs(getattr(pose, k) - v) > ARRIVED[k]
            }
            raise PrimitiveError("timeout", f"joints did not reach their targets: {late}")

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

    def _work_pose(self, target_xy: np.ndarray) -> tuple[float, float, float, float]:
        """Base pose and arm extension that put the gripper above ``target_xy``.

        The robot faces the place square on (along its approach heading) and slides sideways
        to line up with the target, so the arm enters shelves and bins straight, not across
        their side walls.
        """
        place = self.world.places[self.at]
        heading = place.placement.approach[2] if place.placement is not None else 0.0
        facing = np.array([math.cos(heading), math.sin(heading)])
        base = np.asarray(target_xy) - WORK_STANDOFF * facing
        arm = WORK_STANDOFF - MAST_X - ARM_OFFSET
        return float(base[0]), float(base[1]), heading, arm

    def _aim(self, target_xy) -> tuple[float, float]:
        """Heading and arm extension that reach ``target_xy`` from where the base actually is.

        Aiming from the measured base pose removes the base's position error from the grasp.
        """
        pose = self.robot.pose(self.physics)
        d = np.asarray(target_xy) - np.array([pose.x, pose.y])
        arm = float(np.hypot(*d)) - MAST_X - ARM_OFFSET
        if not ARM_RANGE[0] <= arm <= ARM_RANGE[1]:
            raise PrimitiveError("unreachable", f"arm extension {arm:.2f} m out of range")
        return self._face(math.atan2(d[1], d[0])), arm

    def _face(self, yaw: float) -> float:
        """The yaw target nearest the current one (no full turns)."""
        now = self.robot.pose(self.physics).yaw
        return now + math.remainder(yaw - now, 2 * math.pi)

    # -- primitives --------------------------------------------------------------------------
    def go(self, loc: str) -> None:
        """Drives to a place's approach pose through the open middle of the room."""
        place = self.world.places[loc]
        placement = place.placement
        if placement is None:
            raise PrimitiveError("unreachable", f"{loc} has no approach pose")
        self.move(arm=ARM_RANGE[0], lift=TRAVEL_LIFT - BASE_HEIGHT)
        pose = self.robot.pose(self.physics)
        ax, ay, ayaw = placement.approach
        # Radial legs: in to the hub, round it, out to the place. Places face the centre, so
        # a straight radial line never crosses one.
        hub_here = np.array([pose.x, pose.y])
        if np.linalg.norm(hub_here) > HUB_RADIUS:
            hub_here = hub_here / np.linalg.norm(hub_here) * HUB_RADIUS
        hub_there = np.array([ax, ay]) / max(np.hypot(ax, ay), 1e-9) * HUB_RADIUS
        for wx, wy in (hub_here, hub_there):
            heading = math.atan2(wy - pose.y, wx - pose.x) if np.hypot(wx - pose.x, wy - pose.y) > 0.05 else pose.yaw
            self.move(yaw=self._face(heading))
            self.move(x=float(wx), y=float(wy))
            pose = self.robot.pose(self.physics)
        self.move(yaw=self._face(math.atan2(ay - pose.y, ax - pose.x)))
        self.move(x=ax, y=ay)
        self.move(yaw=self._face(ayaw))
        self.at = loc

    def pick(self, name: str) -> None:
        """Approaches, closes the jaws on ``name`` by contact, lifts, and confirms the grasp."""
        if self.at is None:
            raise PrimitiveError("unreachable", "the robot is at no place")
        body, spec = self._thing(name)
        pos, yaw = self._body_pose(body)
        if spec is not None:
            ex = spec.extents
        else:
            h = self.world.places[name].region.half
            ex = (2 * h[0] / 0.8, 2 * h[1] / 0.8, 0.03)
        bx, by, heading, arm = self._work_pose(pos[:2])
        # The jaws close along the wrist's y axis. Prefer closing across the approach, so the
        # open jaws straddle the object as the arm extends; else turn the wrist.
        across = heading + math.pi / 2
        options = [(yaw, ex[0]), (yaw + math.pi / 2, ex[1])]
        fitting = [(c, w) for c, w in options if w / 2 + JAW_MARGIN <= FINGER_RANGE[1]]
        if not fitting:
            raise PrimitiveError("unreachable", f"{name} is {min(ex[0], ex[1]):.2f} m wide; the jaws open to "
                                 f"{2 * FINGER_RANGE[1]:.2f} m")  # fmt: skip
        close_axis, width = min(fitting, key=lambda cw: abs(math.remainder(cw[0] - across, math.pi)))
        bottom = pos[2] - ex[2] / 2 if spec is not None else pos[2]
        # Grasp at mid-height, but high enough that the arm (level with the wrist) passes
        # over the object's top, and never so low that the fingertips hit the support.
        top_of = bottom + ex[2]
        grip_z = max(
            pos[2], top_of + ARM_CLEARANCE - FINGER_LENGTH / 2, bottom + FINGER_LENGTH / 2 + FINGERTIP_CLEARANCE
        )
        if spec is None:
            grip_z = bottom + FINGER_LENGTH / 2 + FINGERTIP_CLEARANCE
        wrist = math.remainder(close_axis - across, math.pi)
        lift_at = grip_z + FINGER_LENGTH / 2 - BASE_HEIGHT
        top = bottom + ex[2] if spec is not None else bottom + 0.03
        hover = self._hover(lift_at, clear_z=top)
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
        self.move(lift=lift_at + LIFT_OFF)
        self.wait(0.3)
        state = read_state(self.world, self.physics)
        held = state.held == name if spec is not None else self._prop_held(name)
        if not held:
            self.move(grip=FINGER_RANGE[1] / 2, blocked_ok=("grip",))
            self.move(lift=TRAVEL_LIFT - BASE_HEIGHT)
            raise PrimitiveError("slip", f"{name} is not between both jaws after the lift")
        self.holding = name
        self.move(arm=ARM_RANGE[0])

    def _hover(self, lift_at: float, clear_z: float | None = None) -> float:
        """Lift target for reaching in.

        From above where there is room: the fingertips clear ``clear_z`` (the tallest thing
        under the hand's path) and a bin's walls. Under a shelf there is no room above, so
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
            over = tips + RIM_CLEARANCE + FINGER_LENGTH - BASE_HEIGHT
            room = place.ceiling_z is None or over + BASE_HEIGHT + HAND_HEIGHT <= place.ceiling_z
            if room:
                hover = max(hover, over)
        if not LIFT_RANGE[0] - BASE_HEIGHT <= hover <= LIFT_RANGE[1] - BASE_HEIGHT:
            raise PrimitiveError("unreachable", f"the hand would need to be at {hover + BASE_HEIGHT:.2f} m")
        return hover

    def _descend(self, lift_at: float) -> None:
        """Lowers the hand to ``lift_at``; stopping on contact a little short is fine."""
        self.move(lift=lift_at, blocked_ok=("lift",))
        short = self.robot.pose(self.physics).lift - lift_at
        if short > DESCENT_SHORTFALL:
            raise PrimitiveError("collision", f"the hand stopped {short:.2f} m above its target")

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
        spot = self._free_spot(region, name)
        pos, _ = self._body_pose(body)
        grip_site = np.array(self.physics.bind(self.robot.grip_site).xpos)
        hang = grip_site[2] - pos[2]  # the object's centre below the grip centre
        bottom_offset = (spec.extents[2] / 2) if spec is not None else 0.0
        lift_at = region.center[2] + bottom_offset + RELEASE_HEIGHT + hang + FINGER_LENGTH / 2 - BASE_HEIGHT
        bx, by, heading, arm = self._work_pose(spot)
        tallest = max((z for z in self._tops(region, name)), default=region.center[2])
        carried_below = hang + bottom_offset  # how far the carried thing hangs below the grip centre
        clear = tallest + carried_below - (FINGER_LENGTH / 2)
        self.move(lift=max(self.robot.pose(self.physics).lift, self._hover(lift_at, clear_z=clear)))
        self.move(yaw=self._face(heading))
        self.move(x=bx, y=by)
        heading, arm = self._aim(spot)
        self.move(yaw=heading)
        self.move(arm=arm)
        self._descend(lift_at)
        self.wait(0.2)
        # Release from where the jaws are, not from a fixed opening.
        current = self.robot.pose(self.physics).grip
        self.move(grip=min(FINGER_RANGE[1], current + 2 * JAW_MARGIN), blocked_ok=("grip",))
        self.wait(0.3)
        self.move(lift=self._hover(lift_at, clear_z=tallest))
        self.move(arm=ARM_RANGE[0])
        self.holding = None

    def _tops(self, region: Region, name: str):
        """Top heights of the objects resting in a region, other than ``name``, metres."""
        for o, body in self.world.objects.items():
            if o == name or o in self.world.liquids:
                continue
            p, _ = self._body_pose(body)
            if region.contains(p, margin=0.05):
                yield p[2] + self.world.object_specs[o].extents[2] / 2

    def _free_spot(self, region: Region, name: str) -> np.ndarray:
        """A point of the region's reachable strip that no other object occupies."""
        others = []
        for o, body in self.world.objects.items():
            if o == name or o in self.world.liquids:
                continue
            p, _ = self._body_pose(body)
            if region.contains(p, margin=0.05):
                r = max(self.world.object_specs[o].extents[:2]) / 2
                others.append((p[:2], r))
        body, spec = self._thing(name)
        mine = max(spec.extents[:2]) / 2 if spec is not None else 0.12
        c, s = math.cos(region.yaw), math.sin(region.yaw)
        best = None
        for lx in np.linspace(region.half[0] * 0.6, -region.half[0] * 0.6, 4):
            for ly in sorted(np.linspace(-region.half[1] * 0.85, region.half[1] * 0.85, 9), key=abs):
                p = np.array([region.center[0] + c * lx - s * ly, region.center[1] + s * lx + c * ly])
                if all(np.linalg.norm(p - q) > r + mine + 0.02 for q, r in others):
                    return p
                best = p if best is None else best
        return best
