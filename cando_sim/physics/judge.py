"""The physical judge: reading symbolic facts back from poses, contacts and joints.

The judge never reads the Controller or the symbolic state. It reads the MuJoCo state
(poses, velocities, contacts, joint positions) and one explicit :class:`WorldFacts`
object for the facts that have no physical carrier yet. The runner settles the world
before every check (:data:`SETTLE_MAX_S`), per step and final.

Rules, with every threshold (the README's table is this one):

=================  ===========================================================================
place or fact      rule
=================  ===========================================================================
open surface       tables, counters, desks, shelves, seats, floor areas, mats, plates and
                   trays with a lip under :data:`WALLED_RIM`: the region is the whole top
                   face. A thing is *on* it when its centre of mass projects inside the face
                   and it rests on the face: a contact whose normal is within
                   :data:`FACE_NORMAL_MAX_DEG` of the face's upward normal (a contact on a
                   side face does not count), or it rests on things that are themselves on it
                   (contact normal within :data:`STACK_NORMAL_MAX_DEG` of vertical).
container          bins, boxes, baskets, bowls, cups, drawers, cavities, walled props (walls of
                   :data:`WALLED_RIM` or more): *in* it when its centre of mass projects inside
                   the inner wall footprint (a circle for round ones), its lowest point is at
                   least :data:`RIM_TOLERANCE` below the rim, and it rests on the container's
                   floor, on things that are themselves in it, or is wedged against the inside
                   of its walls (touching them, held there). Never the rim's top, never the
                   outside of a wall.
covering           a thing resting on a container's rim counts as *on* it only where the scene
                   says the container is meant to be stacked on (``Scene.on_top``: "stack the
                   plate on the espresso cup"); elsewhere "in" means inside.
hanging            magnetic strips: held by the fixture against gravity: touching its bar, its
                   centre within the strip's region, resting on no other place and not on the
                   floor.
person (``user``)  things given to the user rest on the hand-over table in front of them:
                   the open-surface rule on that table's top.
upright            things the catalogue marks ``keep_upright`` (bottles, glasses, vases,
                   candles, plants, ...), set down on an open surface, must end within
                   :data:`UPRIGHT_MAX_TILT_DEG` of upright, or they are ``toppled`` (inside a
                   container, a bin or a box, things may lie as they fit). A prop holding
                   things (a cup, a pot) must stand within the same tilt, or its contents are
                   not in it.
at rest            linear speed under :data:`AT_REST_SPEED`, angular under :data:`AT_REST_SPIN`
                   (relative to the prop it rests in, for a carried plate).
released           no robot geom touches it; between both finger pads it is *held*.
props as things    a prop (plate, tray) is judged by the same rules as an object, among the
                   places whose face is below its centre of mass (never one it holds up); on
                   its own stand it is in no location, as symbolically.
fixed objects      appliances named as objects (``kitchen[oven]``) stand fixed in the room:
                   in the place whose face their footprint centre projects into.
``on``             a knob past ``controls.KNOB_ON_RAD``, read from its hinge.
``open``           a drawer past ``controls.DRAWER_OPEN_M``, read from its slide; a door past
                   ``controls.DOOR_OPEN_RAD``, a lid past ``controls.LID_OPEN_RAD``, read from
                   their hinges.
``filled``,        carried by :class:`WorldFacts`: ``filled`` by a pour whose particles landed in
``heated``,        the target (:mod:`.liquids`), ``heated`` by a wait in a switched-on heater, a
liquids            liquid's location moved by a pour that landed, cleared by a wipe that took it up.
=================  ===========================================================================

Every failure names the object, the rule broken and the measured quantity, e.g.
"marble: in no location: resting on the outside of glass bowl's wall, 3.0 cm outside its
inner footprint".
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from cando_sim.physics.controls import control_value
from cando_sim.physics.facts import WorldFacts
from cando_sim.physics.layout import Region
from cando_sim.physics.regions import slid
from cando_sim.physics.robot import ROBOT_CONTYPE
from cando_sim.physics.world import PROP_BASE_THICKNESS, WALLED_RIM
from cando_sim.scene import label_of

__all__ = [
    "PhysicalState",
    "read_state",
    "face_of",
    "AT_REST_SPEED",
    "AT_REST_SPIN",
    "FACE_NORMAL_MAX_DEG",
    "STACK_NORMAL_MAX_DEG",
    "RIM_TOLERANCE",
    "UPRIGHT_MAX_TILT_DEG",
    "WALLED_RIM",
    "SETTLE_MAX_S",
    "SETTLE_QUIET_S",
]

#: Below this linear speed an object is at rest, metres per second.
AT_REST_SPEED = 0.03
#: Below this angular speed an object is at rest, radians per second.
AT_REST_SPIN = 0.5
#: A contact is on a support's top face when its normal is within this angle of the face's
#: upward normal, degrees (a tilted drawing board's face tilts with it).
FACE_NORMAL_MAX_DEG = 30.0
#: A thing rests on another when their contact normal is within this angle of vertical, degrees.
STACK_NORMAL_MAX_DEG = 45.0
#: A thing in a container has its lowest point at least this far below the rim, metres.
RIM_TOLERANCE = 0.005
#: Things that keep upright must end within this tilt of upright, degrees.
UPRIGHT_MAX_TILT_DEG = 20.0
#: Before every check the world settles until everything is at rest for SETTLE_QUIET_S,
#: for at most SETTLE_MAX_S, seconds (a knife still swinging on a strip comes to rest).
SETTLE_MAX_S, SETTLE_QUIET_S = 3.0, 0.2
#: Places within this distance of a thing are named when saying why it is in none, metres.
NEARBY = 0.15


@dataclasses.dataclass(frozen=True)
class PhysicalState:
    """What the physics says, in symbolic terms.

    Attributes:
        contents: location -> object ids physically in it.
        held: the object id (or prop) held between both pads, or None.
        loose: object ids and props in no location (on the floor, fallen, toppled, still moving).
        moving: object ids and props not at rest.
        reasons: object id or prop -> why it is where the judge puts it (or in no location).
        flags: the flags that hold: ``on``/``open`` read from joints, ``filled``/``heated``
            from the world facts.
        placed: prop -> the location it stands in, for props neither on their own stand,
            held, nor loose (as :attr:`cando_sim.scene.State.placed`).
    """

    contents: dict[str, tuple[str, ...]]
    held: str | None
    loose: tuple[str, ...]
    moving: tuple[str, ...]
    reasons: dict[str, str] = dataclasses.field(default_factory=dict)
    flags: frozenset = frozenset()
    placed: dict[str, str] = dataclasses.field(default_factory=dict)

    def location_of(self, obj: str) -> str | None:
        """The location holding an object id or a prop, or None."""
        if obj in self.placed:
            return self.placed[obj]
        for loc, objs in self.contents.items():
            if obj in objs:
                return loc
        return None


@dataclasses.dataclass(frozen=True)
class Face:
    """A place's support face now, in the world frame.

    Attributes:
        center: the face's centre at the support height.
        rot: the face's frame (columns: its x, y and upward normal).
        half: half extents (x, y) of the face; a round face uses ``half[0]`` as its radius.
        round: the face is a disc.
        rim: world height of the walls' top, or None where there are no walls.
        ceiling: world height of the board or roof above, or None.
        flare: a round face's walls lean out this much per metre above it (a frying pan's):
            a thing against them is inside by as much more.
    """

    center: np.ndarray
    rot: np.ndarray
    half: tuple[float, float]
    round: bool
    rim: float | None
    ceiling: float | None
    flare: float = 0.0

    def local(self, point) -> np.ndarray:
        return self.rot.T @ (np.asarray(point, dtype=float) - self.center)

    def outside_by(self, point) -> float:
        """How far ``point`` projects outside the face, metres (<= 0 inside)."""
        x, y, z = self.local(point)
        if self.round:
            return math.hypot(x, y) - self.half[0] - self.flare * max(0.0, float(z))
        return max(abs(x) - self.half[0], abs(y) - self.half[1])

    @property
    def support_z(self) -> float:
        return float(self.center[2])


def _yaw_rot(yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def face_of(world, physics, loc: str) -> Face:
    """The support face of a location now: props carry theirs with their body."""
    place = world.places[loc]
    face: Region = place.face or place.region
    if place.slide is not None:
        face = slid(face, physics, place.slide)  # a drawer's inside rides out with it
    if place.body is None:
        rim = place.rim_z if place.rule == "container" else None
        return Face(np.array(face.center, dtype=float), _yaw_rot(face.yaw), face.half[:2], False, rim, place.ceiling_z)
    b = physics.bind(place.body)
    rot = np.array(b.xmat).reshape(3, 3)
    center = np.array(b.xpos) + rot[:, 2] * PROP_BASE_THICKNESS
    rim = float(b.xpos[2]) + place.rim_z if place.rule == "container" and place.rim_z is not None else None
    return Face(center, rot, face.half[:2], place.round, rim, None, place.flare)


def _tilt_deg(xmat) -> float:
    """Angle between a body's z axis and the world's vertical, degrees."""
    return math.degrees(math.acos(float(np.clip(np.array(xmat).reshape(3, 3)[2, 2], -1.0, 1.0))))


class _Scan:
    """One pass over the MuJoCo state: bodies, contacts and the geometry the rules need."""

    def __init__(self, world, physics):
        m, d = physics.model, physics.data
        self.world, self.physics, self.m, self.d = world, physics, m, d
        self.obj_body = {o: int(physics.bind(b).element_id) for o, b in world.objects.items()}
        self.body_obj = {v: k for k, v in self.obj_body.items()}
        # Things the judge places: objects, and props (a plate, a tray) by their bodies.
        props = {loc: int(physics.bind(p.body).element_id) for loc, p in world.places.items() if p.body is not None}
        self.thing_body = {**self.obj_body, **props}
        body_thing = {v: k for k, v in self.thing_body.items()}
        self.stands = {int(physics.bind(p.stand).element_id): loc for loc, p in world.places.items()
                       if p.stand is not None}  # fmt: skip
        self.support: dict[int, set[str]] = {}  # geom -> the places whose face it is
        for loc, place in world.places.items():
            for g in place.support_geoms:
                self.support.setdefault(int(physics.bind(g).element_id), set()).add(loc)
        self.place_of_body: dict[int, str] = {}  # a prop's body, or a fixture's frame -> place names
        self.frame_places: dict[int, set[str]] = {}
        for loc, place in world.places.items():
            if place.body is not None:
                self.place_of_body[int(physics.bind(place.body).element_id)] = loc
            for g in place.support_geoms:
                self.frame_places.setdefault(int(m.geom_bodyid[physics.bind(g).element_id]), set()).add(loc)
        self.pads = {int(physics.bind(g).element_id) for g in world.robot.pad_geoms}
        self.floor = {g for g in range(m.ngeom) if m.geom_type[g] == 0}  # planes
        self._touched: dict[str, list[str]] = {}  # touched_places, per object
        # Per object: (other geom, normal pointing from the other geom to the object).
        self.contacts: dict[str, list[tuple[int, np.ndarray]]] = {o: [] for o in self.thing_body}
        for c in d.contact[: d.ncon]:
            g1, g2 = int(c.geom1), int(c.geom2)
            n = np.array(c.frame[:3])  # from geom1 towards geom2
            for a, b, sign in ((g1, g2, -1.0), (g2, g1, 1.0)):
                o = body_thing.get(int(m.geom_bodyid[a]))
                if o is not None:
                    self.contacts[o].append((b, sign * n))

    def geom_owner(self, g: int) -> tuple[str, str] | None:
        """("obj", id) or ("place", name) for a geom, or None (the floor, the robot, walls)."""
        body = int(self.m.geom_bodyid[g])
        if body in self.body_obj:
            return "obj", self.body_obj[body]
        if body in self.place_of_body:
            return "place", self.place_of_body[body]
        # A shelf board is its shelf's; other parts of a fixture frame are the fixture's.
        places = self.support.get(g) or self.frame_places.get(body)
        if places:
            return "place", sorted(places)[0]
        return None

    def robot_touches(self, o: str) -> bool:
        return any(self.m.geom_contype[g] == ROBOT_CONTYPE for g, _ in self.contacts[o])

    def lowest(self, o: str) -> float:
        """World height of the lowest point of a thing's collision geoms, metres."""
        m, d = self.m, self.d
        bid = self.thing_body[o]
        low = math.inf
        for g in range(m.body_geomadr[bid], m.body_geomadr[bid] + m.body_geomnum[bid]):
            if m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0:
                continue  # drawn only
            rz = np.array(d.geom_xmat[g]).reshape(3, 3)[2]
            size = m.geom_size[g]
            t = int(m.geom_type[g])
            if t == 2:  # sphere
                ext = size[0]
            elif t == 3:  # capsule: its half length along the axis, and round caps
                ext = abs(rz[2]) * size[1] + size[0]
            elif t == 5:  # cylinder: its half length along the axis, its radius across
                ext = abs(rz[2]) * size[1] + size[0] * math.sqrt(max(0.0, 1 - rz[2] ** 2))
            elif t == 4:  # ellipsoid
                ext = float(np.sqrt(np.sum((rz * size) ** 2)))
            else:  # box and anything else: its box
                ext = float(np.abs(rz) @ size[:3])
            low = min(low, float(d.geom_xpos[g][2]) - ext)
        return low

    def face_contact(self, o: str, loc: str) -> bool:
        """Whether an object rests on a place's face: a contact with one of its support geoms
        whose normal is within FACE_NORMAL_MAX_DEG of that geom's top-face normal (its +z
        axis: a tilted board's tilts with it)."""
        limit = math.cos(math.radians(FACE_NORMAL_MAX_DEG))
        for g, n in self.contacts[o]:
            if loc in self.support.get(g, ()):
                up = np.array(self.d.geom_xmat[g]).reshape(3, 3)[:, 2]
                if float(n @ up) >= limit:
                    return True
        return False

    def below(self, o: str) -> list[str]:
        """The objects an object rests on (their contact normal within STACK_NORMAL_MAX_DEG of vertical)."""
        limit = math.cos(math.radians(STACK_NORMAL_MAX_DEG))
        out = []
        for g, n in self.contacts[o]:
            other = self.body_obj.get(int(self.m.geom_bodyid[g]))
            if other is not None and other != o and float(n[2]) >= limit:
                out.append(other)
        return out

    def touched_places(self, o: str) -> list[str]:
        """The places an object touches: a board touches its shelves, a wall its fixture."""
        if o in self._touched:
            return self._touched[o]
        out = self._touched[o] = []
        for g, _ in self.contacts[o]:
            body = int(self.m.geom_bodyid[g])
            if body in self.body_obj:
                continue
            if body in self.place_of_body:
                places = {self.place_of_body[body]}
            else:
                places = self.support.get(g) or self.frame_places.get(body, set())
            out += sorted(p for p in places if p not in out)
        return out

    def on_floor(self, o: str) -> bool:
        return any(g in self.floor for g, _ in self.contacts[o])

    def on_stand(self, p: str) -> bool:
        """Whether a prop rests on its own stand."""
        return any(self.stands.get(g) == p for g, _ in self.contacts[p])


def read_state(world, physics, facts: WorldFacts | None = None) -> PhysicalState:
    """Judges the current physics state in symbolic terms, by the rules in the module docstring.

    Args:
        world: the compiled world.
        physics: its physics instance.
        facts: the facts with no physical carrier (default: the world's initial facts).
    """
    facts = facts if facts is not None else WorldFacts.initial(world)
    scan = _Scan(world, physics)
    m, d = scan.m, scan.d
    faces = {loc: face_of(world, physics, loc) for loc in world.places}
    on_top = frozenset(getattr(world.scene, "on_top", ()))

    pad_touch = {o: {g for g, _ in scan.contacts[o] if g in scan.pads} for o in scan.thing_body}
    held = next((o for o, p in pad_touch.items() if len(p) == 2), None)  # objects first, then props

    # Props first: a plate on a table puts its contents inside both faces, and the plate wins.
    order = sorted(world.places, key=lambda loc: world.places[loc].body is None)

    def com(o: str) -> np.ndarray:
        return np.array(d.xipos[scan.thing_body[o]])

    def speed(o: str) -> tuple[float, float]:
        bid = scan.thing_body[o]
        vel = np.array(d.cvel[bid])  # (angular, linear)
        for g, _ in scan.contacts[o]:
            owner = scan.geom_owner(g)
            if owner is not None and owner[0] == "place" and owner[1] != o and world.places[owner[1]].body is not None:
                # What rests on a carried plate is at rest on it: measure against the plate.
                vel = vel - np.array(d.cvel[physics.bind(world.places[owner[1]].body).element_id])
                break
        return float(np.linalg.norm(vel[3:])), float(np.linalg.norm(vel[:3]))

    moving = []
    for o, bid in scan.thing_body.items():
        if m.body_jntnum[bid] == 0 or o in facts.liquids:
            continue
        lin, ang = speed(o)
        if lin > AT_REST_SPEED or ang > AT_REST_SPIN:
            moving.append(o)

    def prop_tilted(loc: str) -> float | None:
        place = world.places[loc]
        if place.body is None:
            return None
        tilt = _tilt_deg(physics.bind(place.body).xmat)
        return tilt if tilt > UPRIGHT_MAX_TILT_DEG else None

    memo: dict[tuple[str, str], tuple[bool, str]] = {}

    def check(o: str, loc: str, seen: frozenset = frozenset()) -> tuple[bool, str]:
        """Whether ``o`` is in or on ``loc`` by that place's rule, and why (not)."""
        key = (o, loc)
        if key in memo:
            return memo[key]
        place, face = world.places[loc], faces[loc]
        c = com(o)
        out = face.outside_by(c)
        touching = loc in scan.touched_places(o)

        def stacked() -> str | None:
            for other in scan.below(o):
                if other not in seen and check(other, loc, seen | {o})[0]:
                    return other
            return None

        rule = place.rule
        if rule == "container" and loc in on_top and face.rim is not None and scan.lowest(o) >= face.rim - 0.01:
            rule = "covering"
        if rule == "hanging":
            on_bar = any(loc in scan.support.get(g, ()) for g, _ in scan.contacts[o])
            if scan.on_floor(o):
                verdict = (False, f"lying on the floor under {loc}, not held by it")
            elif not on_bar:
                verdict = (False, f"not touching {loc}'s bar")
            elif any(p != loc for p in scan.touched_places(o) if scan.face_contact(o, p)):
                rest = next(p for p in scan.touched_places(o) if p != loc and scan.face_contact(o, p))
                verdict = (False, f"resting on {rest}, not hanging on {loc}")
            elif not place.region.contains(c, below=place.region.half[2]):
                verdict = (False, f"touching {loc} but not hanging in front of it")
            else:
                verdict = (True, f"hanging on {loc}")
        elif rule == "covering":
            if out > 0 or not touching:
                verdict = (False, f"{out * 100:.1f} cm off {loc}'s opening")
            else:
                verdict = (True, f"resting on top of {loc}")
        elif rule == "container" and touching and face.rim is not None and scan.lowest(o) > face.rim - RIM_TOLERANCE:
            over = scan.lowest(o) - face.rim
            side = "outside" if out > 0 else "inside"
            if abs(over) < 0.001:
                height = "at"
            else:
                height = f"{over * 100:.1f} cm above" if over > 0 else f"only {-over * 100:.1f} cm below"
            verdict = (False, f"perched on the rim of {loc}: its lowest point is {height} the rim (it must be "
                              f"{RIM_TOLERANCE * 100:.1f} cm below it), its centre {abs(out) * 100:.1f} cm {side} the "
                              f"inner footprint")  # fmt: skip
        elif out > 0:
            if rule == "container" and touching:
                verdict = (False, f"resting on the outside of {loc}'s wall, {out * 100:.1f} cm outside its inner "
                                  f"footprint")  # fmt: skip
            elif rule == "container":
                verdict = (False, f"{out * 100:.1f} cm outside {loc}'s inner footprint")
            elif touching and not scan.face_contact(o, loc):
                verdict = (False, f"beside {loc}, touching its side, {out * 100:.1f} cm outside its top face")
            else:
                verdict = (False, f"its centre of mass is {out * 100:.1f} cm outside {loc}'s top face")
        elif rule == "container" and face.rim is not None and scan.lowest(o) > face.rim - RIM_TOLERANCE:
            verdict = (False, f"sticking out of {loc}: its lowest point is {(scan.lowest(o) - face.rim) * 100:.1f} cm "
                              f"above the rim")  # fmt: skip
        elif face.ceiling is not None and c[2] > face.ceiling:
            verdict = (False, f"above {loc}'s ceiling")
        elif scan.face_contact(o, loc):
            verdict = (True, f"resting on {loc}'s {'floor' if rule == 'container' else 'top face'}")
        elif (under := stacked()) is not None:
            verdict = (True, f"resting on {label_of(under)}, which is in {loc}")
        elif touching and rule == "container":
            # Inside the footprint and below the rim, held by the inner face of a wall (a
            # ball wedged beside a marble, a block across a cup): the container holds it.
            verdict = (True, f"wedged against the inside of {loc}'s walls")
        elif touching:
            verdict = (False, f"touching {loc} but not resting on its top")
        else:
            height = scan.lowest(o) - face.support_z
            part = "floor" if rule == "container" else "top face"
            verdict = (False, f"not supported: {height * 100:.1f} cm above {loc}'s {part}")
        if verdict[0] and (tilt := prop_tilted(loc)) is not None:
            verdict = (False, f"{loc} is tilted {tilt:.0f}° from upright (limit {UPRIGHT_MAX_TILT_DEG:.0f}°)")
        memo[key] = verdict
        return verdict

    contents: dict[str, list[str]] = {loc: [] for loc in world.places}
    reasons: dict[str, str] = {}
    loose = []

    def locate(o: str, places: list[str]) -> str | None:
        """The first of ``places`` that holds ``o`` by its rule; else None, with the reason recorded."""
        c = com(o)
        why = []
        for loc in places:
            if not (loc in scan.touched_places(o) or faces[loc].outside_by(c) <= NEARBY):
                continue
            ok, reason = check(o, loc)
            if ok:
                reasons[o] = reason
                return loc
            why.append((loc not in scan.touched_places(o), faces[loc].outside_by(c), reason))
        if scan.on_floor(o):
            near = min(why, key=lambda w: (w[0], w[1]))[2] if why else ""
            reasons[o] = "lying on the floor" + (f" ({near})" if near else "")
        elif why:
            reasons[o] = min(why, key=lambda w: (w[0], w[1]))[2]
        elif not scan.contacts[o]:
            reasons[o] = f"not supported: mid-air, {scan.lowest(o) * 100:.1f} cm above the floor"
        else:
            reasons[o] = "resting on nothing that is a place"
        return None

    for o in world.objects:
        if o in facts.liquids:
            # A liquid's location is a world fact, moved by pour and cleared by wipe.
            where = facts.liquids[o]
            if where is not None:
                contents[where].append(o)
                reasons[o] = f"a liquid in {where} (world facts)"
            else:
                reasons[o] = "wiped up (world facts)"
            continue
        bid = scan.obj_body[o]
        c = com(o)
        if m.body_jntnum[bid] == 0:
            # A fixed appliance counts where its footprint is, however tall it stands.
            inside = [loc for loc in order if world.places[loc].body is None and faces[loc].outside_by(c) <= 0]
            if inside:
                contents[inside[0]].append(o)
                reasons[o] = f"stands fixed in {inside[0]}"
            else:
                loose.append(o)
                reasons[o] = "stands fixed outside every place"
            continue
        if o == held:
            reasons[o] = "held between both finger pads"
            continue
        if scan.robot_touches(o):
            loose.append(o)
            reasons[o] = "touching the robot, not released"
            continue
        if o in moving:
            loose.append(o)
            lin, ang = speed(o)
            reasons[o] = f"still moving ({lin:.2f} m/s, {ang:.2f} rad/s)"
            continue
        found = locate(o, order)
        spec = world.object_specs[o]
        # Set down on an open surface, an upright thing must stand; inside a container
        # (a bin, a box) things may lie as they fit.
        if found is not None and spec.keep_upright and world.places[found].rule != "container":
            tilt = _tilt_deg(d.xmat[bid])
            if tilt > UPRIGHT_MAX_TILT_DEG:
                reasons[o] = f"toppled: tilted {tilt:.0f}° from upright (limit {UPRIGHT_MAX_TILT_DEG:.0f}°) on {found}"
                found = None
        if found is not None:
            contents[found].append(o)
        else:
            loose.append(o)

    # Props (a plate, a tray) by the same rules: on their own stand, held, or in a place.
    placed: dict[str, str] = {}
    for p, place in world.places.items():
        if place.body is None:
            continue
        if p == held:
            reasons[p] = "held between both finger pads"
        elif scan.robot_touches(p):
            loose.append(p)
            reasons[p] = "touching the robot, not released"
        elif p in moving:
            loose.append(p)
            lin, ang = speed(p)
            reasons[p] = f"still moving ({lin:.2f} m/s, {ang:.2f} rad/s)"
        elif scan.on_stand(p):
            reasons[p] = "on its own stand"
        else:
            # A place it holds up (a bowl standing on the tray) is above it, never around it.
            below = [loc for loc in order if loc != p and faces[loc].support_z < com(p)[2]]
            found = locate(p, below)
            if found is not None:
                placed[p] = found
            else:
                loose.append(p)

    flags = set(facts.flags())
    for (flag, entity), control in world.controls.items():
        if control_value(physics, control):
            flags.add((flag, entity))
    return PhysicalState(
        contents={k: tuple(v) for k, v in contents.items()},
        placed=placed,
        held=held,
        loose=tuple(loose),
        moving=tuple(moving),
        reasons=reasons,
        flags=frozenset(flags),
    )
