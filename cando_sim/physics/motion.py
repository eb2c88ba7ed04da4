"""The servo layer: ramped joint motions, stepping, settling, and what a stalled motion ran into.

Targets are ramped within speed and acceleration limits (a step target slams the fingers
through small objects and shakes a load loose), and every motion waits for the joints to
converge or fails with a reason: a *collision* when the robot, or what it carries, presses
against something (*blocked* when that is a closed door), else a *timeout*. Every chunk of
steps is checked for *instability* and for flimsy supports giving way under their load.
"""

from __future__ import annotations

import math

import numpy as np

from cando_sim.physics import liquids
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.judge import AT_REST_SPEED, AT_REST_SPIN
from cando_sim.physics.mj import PhysicsError, mujoco
from cando_sim.physics.regions import region_of
from cando_sim.physics.robot import LIFT_KP, ROBOT_CONTYPE, Robot, RobotPose
from cando_sim.scene import label_of

__all__ = ["Servo", "DESCENT_SHORTFALL", "FLAT_HEIGHT", "door_label", "drawer_label", "lid_label"]

#: Speed limits of the ramped targets: metres (or radians) per second.
SPEED = {"x": 0.8, "y": 0.8, "yaw": 2.0, "lift": 0.5, "arm": 0.5, "wrist": 2.5, "pitch": 1.5, "roll": 1.5, "grip": 0.1}
#: Acceleration limits of the ramped targets: metres (or radians) per second squared.
ACCEL = {"x": 1.5, "y": 1.5, "yaw": 3.0, "lift": 1.5, "arm": 1.5, "wrist": 6.0, "pitch": 4.0, "roll": 4.0, "grip": 1.0}
#: Things thinner than this are pinched by millimetres (see the pick), so carried gently, metres.
FLAT_HEIGHT = 0.015
#: Acceleration scale for carrying things thinner than FLAT_HEIGHT.
FLAT_CARRY_SCALE = 0.2
#: Things up to this mass are carried at full acceleration; heavier ones proportionally gentler, kilograms.
CARRY_LIGHT_KG = 0.6
#: A joint has arrived when within this of its target (metres or radians).
ARRIVED = {"x": 0.008, "y": 0.008, "yaw": 0.005, "lift": 0.01, "arm": 0.01, "wrist": 0.03, "pitch": 0.05, "roll": 0.05,
           "grip": 0.004}  # fmt: skip
#: A contact holds a carried thing up when its normal's upward part is at least this (45°).
SUPPORT_NORMAL_Z = 0.7
#: Extra time allowed for a motion to converge after its ramp ends, seconds.
SETTLE_TIMEOUT_S = 2.0
#: Physics steps between control updates and checks (20 ms at the 2 ms timestep): smooth
#: enough for the ramps, and the Python around each chunk stays cheap.
STEP_CHUNK = 10
#: A descent that ends more than this above its target hit something, metres.
DESCENT_SHORTFALL = 0.03
#: A put whose hand stops on the target's own walls lets go from at most this high, metres.
DROP_INTO_MAX = 0.12
#: A flimsy support gives way under this many times its rated load.
BUCKLE_MARGIN = 1.2


def door_label(entity: str) -> str:
    """How a door is named in what the robot ran into: ``the door of fridge``."""
    return f"the door of {label_of(entity)}"


def drawer_label(entity: str) -> str:
    """How a drawer's carcass and front are named in what the robot ran into: ``the drawer of desk drawer``."""
    return f"the drawer of {label_of(entity)}"


def lid_label(entity: str) -> str:
    """How a lid is named in what the robot ran into: ``the lid of trash can``."""
    return f"the lid of {label_of(entity)}"


def _blocking_parts(control) -> dict:
    """The bodies of a solid control that block a motion (MJCF body -> its label): a door's
    panel, a lid; a drawer's front, and the carcass it slides in (its inside is its place's own)."""
    if control.kind == "door":
        return {control.joint.parent: door_label(control.entity)}
    if control.kind == "lid":
        return {control.joint.parent: lid_label(control.entity), control.grasp.parent: lid_label(control.entity)}
    label = drawer_label(control.entity)
    return {control.grasp.parent: label, control.joint.parent.parent: label}


class Servo:
    """Moves one world's robot by ramping its actuator targets, and steps the physics.

    Attributes:
        world: the compiled world.
        physics: its physics instance.
        robot: the world's robot.
        observer: called as ``observer(physics, sim_time)`` after every chunk of steps.
        holding: the object id or portable location in the jaws (set by pick and put):
            carried gently, and blamed first when a motion stalls.
        buckled: flimsy supports that gave way.
        sim_time: simulated seconds stepped so far.
    """

    def __init__(self, world, physics, observer=None):
        self.world = world
        self.physics = physics
        self.robot: Robot = world.robot
        self.observer = observer
        self.holding: str | None = None
        self._lift_ff = 0.0  # the feed-forward on the lift command now, metres (see _feed_forward)
        self.buckled: set[str] = set()
        self.sim_time = 0.0
        self._owner_cache: dict[int, str] | None = None
        self._body_cache: dict[str, tuple[int, float]] = {}  # held thing -> (body id, mass)
        # Joint and actuator indices, looked up once: the control loop reads them every chunk.
        self._qadr = {k: int(physics.bind(j).qposadr) for k, j in self.robot.joints().items()}
        self._act = {k: int(physics.bind(a).element_id) for k, a in self.robot.actuators.items()}
        self._flimsy = [p for p in world.places.values() if p.max_load_kg is not None]
        self._magnets = any(p.magnet is not None for p in world.places.values())
        self._liquids = bool(world.liquid_particles)
        self._object_bodies = {physics.bind(b).element_id for b in world.objects.values()}
        # What settle() waits for: every body that moves freely (objects and props, not fixtures).
        bodies = [*world.objects.values(), *(p.body for p in world.places.values() if p.body is not None)]
        ids = (physics.bind(b).element_id for b in bodies)
        self._free_bodies = np.array([i for i in ids if physics.model.body_jntnum[i] > 0], dtype=int)
        # The raw MuJoCo model and data, and views into them, for the stepping loop: it runs
        # every 20 ms of simulated time, and dm_control's wrappers cost more than the checks.
        self._m, self._d = physics.model.ptr, physics.data.ptr
        self._legacy = physics.legacy_step and physics.model.opt.integrator != mujoco.mjtIntegrator.mjINT_RK4.value
        self._qpos, self._cvel = self._d.qpos, self._d.cvel
        self._warnings = physics.data.warning.number
        self._dt = float(self._m.opt.timestep)
        # Geoms that are not the robot's: a buckled support's geoms stop colliding, never turn robot.
        self._world_geoms = self._m.geom_contype != ROBOT_CONTYPE
        self._geom_body = np.array(self._m.geom_bodyid)  # a copy: each read of the model's array costs microseconds

    # -- stepping ----------------------------------------------------------------------
    def step(self, n: int) -> None:
        """Steps ``n`` physics steps with the world's fields, then checks for faults and buckling."""
        if self._magnets:
            self.world.apply_fields(self.physics)
        if self._legacy:
            # Exactly dm_control's legacy step (finish the step begun by the last mj_step1,
            # step on, and update the position and velocity fields), without its wrapper:
            # the same numbers. Instability is caught by _check below.
            m, d = self._m, self._d
            mujoco.mj_step2(m, d)
            if n > 1:
                mujoco.mj_step(m, d, n - 1)
            mujoco.mj_step1(m, d)
        else:
            try:
                self.physics.step(n)
            except PhysicsError as err:  # dm_control raises on MuJoCo's instability warnings
                raise PrimitiveError("instability", str(err)) from None
        self.sim_time += n * self._dt
        self._check()
        if self._liquids:  # a tilted vessel's liquid runs out over its rim (see liquids.flow)
            liquids.flow(self.world, self.physics, n * self._dt)
        if self._flimsy:
            self._buckle()
        if self.observer is not None:
            self.observer(self.physics, self.sim_time)

    def wait(self, seconds: float) -> None:
        """Lets ``seconds`` of simulated time run, the robot holding its targets."""
        self.step(max(1, round(seconds / self.physics.model.opt.timestep)))

    def settle(self, max_s: float, *, quiet_s: float) -> float:
        """Steps, the robot holding its pose, until every free body has been at rest for ``quiet_s``.

        At rest is below AT_REST_SPEED and AT_REST_SPIN, as the judge reads it; it is
        sampled every STEP_CHUNK steps. Gives up after ``max_s``.

        Returns:
            The simulated seconds spent (0 when everything is already at rest and
            ``quiet_s`` is 0).
        """
        dt = self.physics.model.opt.timestep
        need, limit = round(quiet_s / dt), round(max_s / dt)
        quiet = 0 if self._at_rest() else None  # steps at rest so far, None while something moves
        spent = 0
        while (quiet is None or quiet < need) and spent < limit:
            n = min(STEP_CHUNK, limit - spent)
            self.step(n)
            spent += n
            quiet = (0 if quiet is None else quiet + n) if self._at_rest() else None
        return spent * dt

    def _at_rest(self) -> bool:
        vel = self._cvel[self._free_bodies]  # (angular, linear) of each free body, world frame
        spin, speed = (vel[:, :3] ** 2).sum(axis=1), (vel[:, 3:] ** 2).sum(axis=1)
        return bool((speed <= AT_REST_SPEED**2).all() and (spin <= AT_REST_SPIN**2).all())

    def _check(self) -> None:
        if not np.isfinite(self._qpos).all() or np.count_nonzero(self._warnings):
            raise PrimitiveError("instability", "NaN state or MuJoCo warning")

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

    # -- motions -----------------------------------------------------------------------
    def pose(self) -> RobotPose:
        """The robot's joint positions now (as Robot.pose, from cached indices)."""
        q = self.physics.data.qpos
        return RobotPose(**{k: float(q[a]) for k, a in self._qadr.items()})

    def move(self, *, blocked_ok: tuple[str, ...] = (), **targets: float) -> None:
        """Ramps the named joint targets to their values, then waits until they arrive.

        Joints in ``blocked_ok`` may stop short (a descent that ends on contact).

        Raises:
            PrimitiveError: ``collision`` when a joint other than the grip stalls against
                something, ``timeout`` when it stalls otherwise.
        """
        ctrl = self.physics.data.ctrl
        start = self._ramp_start(targets)
        # A smooth (cosine) ramp, within SPEED and ACCEL: it starts and stops without a jerk
        # that would shake a grasped object loose.
        duration = self._duration(start, targets)
        dt = self.physics.model.opt.timestep
        steps = max(1, int(duration / dt))
        chunk = STEP_CHUNK
        for i in range(0, steps, chunk):
            f = 0.5 - 0.5 * math.cos(math.pi * min(1.0, (i + chunk) / steps))
            for k, v in targets.items():
                ctrl[self._act[k]] = start[k] + f * (v - start[k])
            if "lift" in targets:
                self._lift_ff = 0.0  # the line above wrote the bare target
            self._feed_forward()
            self.step(chunk)
        waited = 0.0
        q = self._qpos
        checked = [(self._qadr[k], v, ARRIVED[k]) for k, v in targets.items() if k not in blocked_ok]
        while waited < SETTLE_TIMEOUT_S:
            before = q.copy()  # the pose the check below reads (and a timeout reports)
            if all(abs(float(before[a]) - v) <= tol for a, v, tol in checked):
                return
            self._feed_forward()
            self.step(chunk)
            waited += chunk * dt
        if any(k != "grip" for k in targets):
            pose = RobotPose(**{k: float(before[a]) for k, a in self._qadr.items()})
            late = {
                k: round(float(getattr(pose, k) - v), 3)
                for k, v in targets.items()
                if abs(getattr(pose, k) - v) > ARRIVED[k]
            }
            hit = self.blocker()
            if hit is not None:
                raise PrimitiveError(self._stopped_by(hit), f"{hit[0]} ran into {hit[1]}; joints short of their "
                                     f"targets: {late}")  # fmt: skip
            raise PrimitiveError("timeout", f"joints did not reach their targets: {late}")

    def ramp_duration(self, **targets: float) -> float:
        """How long :meth:`move` takes to ramp the named joints from their commands to ``targets``, seconds."""
        return self._duration(self._ramp_start(targets), targets)

    def _ramp_start(self, targets) -> dict[str, float]:
        """Where a ramp of the named joints starts: their commands now, the lift's without its feed-forward."""
        ctrl = self.physics.data.ctrl
        start = {k: float(ctrl[self._act[k]]) for k in targets}
        if "lift" in start:
            start["lift"] -= self._lift_ff  # the ramp runs on the target; the feed-forward rides on it
        return start

    def _duration(self, start: dict[str, float], targets: dict[str, float]) -> float:
        gentle = self._carry_scale()
        return max((self._ramp_time(k, abs(v - start[k]), gentle) for k, v in targets.items()), default=0.0)

    def follow(self, path, duration: float, *, until=None) -> bool:
        """Drives joint targets along ``path`` over ``duration`` seconds, eased in and out.

        ``path(f)`` gives the targets (as :meth:`move` takes them) a fraction ``f`` of the way
        along: a curve, where :meth:`move` ramps each joint straight. ``until()`` is asked
        after every chunk of steps; the motion stops there when it answers true.

        Returns:
            False when ``until`` stopped it, else True.
        """
        ctrl = self.physics.data.ctrl
        dt = self.physics.model.opt.timestep
        steps = max(1, int(duration / dt))
        for i in range(0, steps, STEP_CHUNK):
            f = 0.5 - 0.5 * math.cos(math.pi * min(1.0, (i + STEP_CHUNK) / steps))
            targets = path(f)
            for k, v in targets.items():
                ctrl[self._act[k]] = v
            if "lift" in targets:
                self._lift_ff = 0.0  # the line above wrote the bare target
            self._feed_forward()
            self.step(STEP_CHUNK)
            if until is not None and until():
                return False
        return True

    @staticmethod
    def _ramp_time(joint: str, distance: float, gentle: float) -> float:
        """Duration of a cosine ramp over ``distance`` within the joint's speed and acceleration."""
        # A cosine ramp of duration T over d peaks at speed (pi/2) d/T and acceleration (pi^2/2) d/T^2.
        by_speed = math.pi / 2 * distance / SPEED[joint]
        by_accel = math.pi * math.sqrt(distance / (2 * ACCEL[joint] * gentle))
        return max(by_speed, by_accel)

    def _feed_forward(self) -> None:
        """The lift's controller carries the weight hanging in the jaws (gravity feed-forward,
        as a real lift's load-sensing controller does): a position servo alone sags by
        m g / kp under a heavy thing. A load resting on something else weighs nothing."""
        ff = 0.0
        held = self.holding
        if held is not None:
            body_id, mass = self._held_body(held)
            if not self._supported(body_id):
                ff = mass * -float(self._m.opt.gravity[2]) / LIFT_KP
        if ff != self._lift_ff:  # else the command keeps its value
            self._d.ctrl[self._act["lift"]] += ff - self._lift_ff
            self._lift_ff = ff

    def _held_body(self, held: str) -> tuple[int, float]:
        """The body id and mass of an object or prop, looked up once: the feed-forward reads them every chunk."""
        found = self._body_cache.get(held)
        if found is None:
            body = self.world.objects[held] if held in self.world.objects else self.world.places[held].body
            b = self.physics.bind(body)
            found = self._body_cache[held] = (int(b.element_id), float(b.mass))
        return found

    def _supported(self, body_id: int) -> bool:
        """Whether a body rests on something that is not the robot: a contact from below (its
        normal within 45° of up). A wall it rubs against carries none of its weight."""
        d = self._d
        if d.ncon == 0:
            return False
        con = d.contact  # every contact's fields as arrays, one pass in numpy
        g1, g2 = con.geom1, con.geom2
        mine1, mine2 = self._geom_body[g1] == body_id, self._geom_body[g2] == body_id
        if not (mine1.any() or mine2.any()):
            return False
        up, world = con.frame[:, 2], self._world_geoms  # the normal's z, from geom1 towards geom2
        return bool((mine1 & world[g2] & (-up >= SUPPORT_NORMAL_Z)).any() or
                    (mine2 & world[g1] & (up >= SUPPORT_NORMAL_Z)).any())  # fmt: skip

    def _carry_scale(self) -> float:
        """Acceleration scale while carrying: heavy things are moved gently (1 when light or empty)."""
        if self.holding is None or self.holding not in self.world.objects:
            return 1.0
        mass = float(self.physics.bind(self.world.objects[self.holding]).mass)
        scale = min(1.0, CARRY_LIGHT_KG / mass)
        if self.world.object_specs[self.holding].extents[2] < FLAT_HEIGHT:
            scale = min(scale, FLAT_CARRY_SCALE)  # a thin thing is pinched by millimetres: gently
        return scale

    def descend(self, lift_at: float, into: str | None = None) -> None:
        """Lowers the hand to ``lift_at``; stopping on contact a little short is fine.

        With ``into`` (a put), a hand that stops on the walls of that very place or on what
        already rests in it, up to DROP_INTO_MAX above its target, lets go there: the thing
        drops the rest of the way, and the verdict still reads where it comes to rest.

        Raises:
            PrimitiveError: ``collision`` when the hand stops higher than that.
        """
        self.move(lift=lift_at, blocked_ok=("lift",))
        short = self.pose().lift - lift_at
        if short <= DESCENT_SHORTFALL:
            return
        hit = self.blocker()
        if into is not None and hit is not None and short <= DROP_INTO_MAX:
            place = self.world.places[into]
            region = region_of(self.world, self.physics, into)
            resting = {
                label_of(o)
                for o, body in self.world.objects.items()
                if o != self.holding and region.contains(np.array(self.physics.bind(body).xpos), margin=0.05)
            }
            if hit[1] in (into, place.parent) or hit[1] in resting:
                return
        where = "" if hit is None else f": {hit[0]} ran into {hit[1]}"
        reason = "collision" if hit is None else self._stopped_by(hit)
        raise PrimitiveError(reason, f"the hand stopped {short:.2f} m above its target{where}")

    # -- what the robot touches ----------------------------------------------------------
    def _stopped_by(self, hit: tuple[str, str]) -> str:
        """The failure of a motion stopped by ``hit``: ``blocked`` by a door or a drawer, else ``collision``."""
        return "blocked" if hit[1] in self._door_labels() else "collision"

    def _door_labels(self) -> set[str]:
        return {label for c in self.world.controls.values() if c.solid for label in _blocking_parts(c).values()}

    def blocker(self) -> tuple[str, str] | None:
        """(the hand or the carried thing, what it presses against), the carried thing's first."""
        m, d = self.physics.model, self.physics.data
        held = self.world.objects.get(self.holding) if self.holding is not None else None
        if held is None and self.holding in self.world.places:
            held = self.world.places[self.holding].body
        held_id = self.physics.bind(held).element_id if held is not None else None
        owners = self.owners()
        doors = self._door_labels()
        found = []
        for c in d.contact[: d.ncon]:
            for a, b in ((c.geom1, c.geom2), (c.geom2, c.geom1)):
                carried = held_id is not None and m.geom_bodyid[a] == held_id
                if m.geom_contype[a] != ROBOT_CONTYPE and not carried:
                    continue
                other = owners.get(int(m.geom_bodyid[b]))
                if m.geom_contype[b] != ROBOT_CONTYPE and other not in (None, label_of(self.holding or "")):
                    # A closed door pressed on stops a motion, whatever else is touched on the way;
                    # then what the carried thing hits tells more than what the hand touches.
                    mover = f"the carried {label_of(self.holding)}" if carried else "the hand"
                    found.append((other not in doors, not carried, mover, other))
        if not found:
            return None
        *_, mover, other = min(found)
        return mover, other

    def owners(self) -> dict[int, str]:
        """Body id -> the object or place it belongs to."""
        if self._owner_cache is None:
            out = {self.physics.bind(b).element_id: label_of(o) for o, b in self.world.objects.items()}
            for name, place in self.world.places.items():
                for g in place.support_geoms:
                    out.setdefault(int(self.physics.model.geom_bodyid[self.physics.bind(g).element_id]),
                                   place.parent or name)  # fmt: skip
                if place.body is not None:
                    out[self.physics.bind(place.body).element_id] = name
            for c in self.world.controls.values():
                if c.solid:
                    for body, label in _blocking_parts(c).items():
                        out[self.physics.bind(body).element_id] = label
            self._owner_cache = out
        return self._owner_cache
