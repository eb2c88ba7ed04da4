"""Physical predicates: reading symbolic facts back from poses and contacts.

An object is *in* a location when its centre lies inside the location's region box, it
is supported (touching the location, or resting on something that is), it is at rest
(relative to the prop it rests in, for a carried plate), and no robot geom touches it. In
a box-walled place (a bin, a box, a drawer) it must also be inside the walls, not perched
on them. An object is *held* when both finger pads touch it.
Every threshold is a named constant with its unit.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from cando_sim.physics.layout import Region
from cando_sim.physics.robot import ROBOT_CONTYPE
from cando_sim.physics.world import PROP_BASE_THICKNESS

__all__ = ["PhysicalState", "read_state", "AT_REST_SPEED", "AT_REST_SPIN", "REGION_MARGIN"]

#: Below this linear speed an object is at rest, metres per second.
AT_REST_SPEED = 0.03
#: Below this angular speed an object is at rest, radians per second.
AT_REST_SPIN = 0.5
#: Regions are inflated by this much when testing containment, metres (objects overhang edges).
REGION_MARGIN = 0.04
#: An object may sit this far below its region's support height and still count, metres.
BELOW_SUPPORT = 0.05
#: Places whose walls rise at least this far above their floor hold things inside them, metres.
WALLED_RIM = 0.03
#: A thing in a walled place has its lowest point at least this far below the rim, metres.
RIM_TOLERANCE = 0.005


@dataclasses.dataclass(frozen=True)
class PhysicalState:
    """What the physics says, in symbolic terms.

    Attributes:
        contents: location -> object ids physically in it.
        held: the object id held between both pads, or None.
        loose: object ids in no location (on the floor, fallen, still moving).
        moving: object ids not at rest.
    """

    contents: dict[str, tuple[str, ...]]
    held: str | None
    loose: tuple[str, ...]
    moving: tuple[str, ...]

    def location_of(self, obj: str) -> str | None:
        for loc, objs in self.contents.items():
            if obj in objs:
                return loc
        return None


def _body_geoms(physics, body_id: int) -> set[int]:
    m = physics.model
    return {g for g in range(m.ngeom) if m.geom_bodyid[g] == body_id}


def region_of(world, physics, loc: str) -> Region:
    """The region of a location now: props carry theirs with their body."""
    place = world.places[loc]
    if place.body is None:
        return place.region
    b = physics.bind(place.body)
    pos = np.array(b.xpos)
    mat = np.array(b.xmat).reshape(3, 3)
    yaw = float(np.arctan2(mat[1, 0], mat[0, 0]))
    # Contents rest on the prop's base plate, PROP_BASE_THICKNESS above its origin.
    return Region(center=(float(pos[0]), float(pos[1]), float(pos[2]) + PROP_BASE_THICKNESS), half=place.region.half,
                  yaw=yaw)  # fmt: skip


def read_state(world, physics, liquids: dict[str, str | None] | None = None) -> PhysicalState:
    """Maps the current physics state back to symbolic facts.

    Args:
        world: the compiled world.
        physics: its physics instance.
        liquids: liquid levels now (liquid id -> location, None once wiped); default the
            world's initial levels.
    """
    liquids = world.liquids if liquids is None else liquids
    m, d = physics.model, physics.data
    obj_body = {o: physics.bind(b).element_id for o, b in world.objects.items()}
    body_obj = {v: k for k, v in obj_body.items()}
    place_geoms: dict[str, set[int]] = {}
    for loc, place in world.places.items():
        ids = {physics.bind(g).element_id for g in place.support_geoms}
        if place.body is not None:
            ids |= _body_geoms(physics, physics.bind(place.body).element_id)
        place_geoms[loc] = ids
    geom_place: dict[int, set[str]] = {}
    for loc, ids in place_geoms.items():
        for g in ids:
            geom_place.setdefault(g, set()).add(loc)  # a shelf board holds its left and right halves
    pads = {physics.bind(g).element_id for g in world.robot.pad_geoms}

    touching: dict[str, set] = {o: set() for o in world.objects}
    pad_touch: dict[str, set[int]] = {o: set() for o in world.objects}
    robot_touch: set[str] = set()
    for c in d.contact[: d.ncon]:
        g1, g2 = int(c.geom1), int(c.geom2)
        for a, b in ((g1, g2), (g2, g1)):
            o = body_obj.get(int(m.geom_bodyid[a]))
            if o is None:
                continue
            if b in pads:
                pad_touch[o].add(b)
            if m.geom_contype[b] == ROBOT_CONTYPE:
                robot_touch.add(o)
            for loc in geom_place.get(b, ()):
                touching[o].add(("place", loc))
            other = body_obj.get(int(m.geom_bodyid[b]))
            if other is not None:
                touching[o].add(("obj", other))

    held = next((o for o, p in pad_touch.items() if len(p) == 2), None)

    regions = {loc: region_of(world, physics, loc) for loc in world.places}
    candidate: dict[str, str | None] = {}
    for o, bid in obj_body.items():
        pos = np.array(d.xpos[bid])
        if m.body_jntnum[bid] == 0:
            # A fixed appliance counts where its footprint is, however tall it stands.
            inside = [
                loc for loc, r in regions.items() if r.contains(np.r_[pos[:2], r.center[2]], margin=REGION_MARGIN)
            ]
        else:
            inside = [loc for loc, r in regions.items() if r.contains(pos, margin=REGION_MARGIN, below=BELOW_SUPPORT)]
        # A prop standing on a table puts its contents inside both regions: the prop wins.
        inside.sort(key=lambda loc: world.places[loc].body is None)
        candidate[o] = inside[0] if inside else None

    moving = []
    for o, bid in obj_body.items():
        # (angular, linear) in the world frame; a free body is its own tree, so at its centre.
        vel = np.array(d.cvel[bid])
        prop = world.places[candidate[o]].body if candidate[o] is not None else None
        if prop is not None:
            # What rests on a carried plate is at rest on it: measure against the plate.
            vel = vel - np.array(d.cvel[physics.bind(prop).element_id])
        if np.linalg.norm(vel[3:]) > AT_REST_SPEED or np.linalg.norm(vel[:3]) > AT_REST_SPIN:
            moving.append(o)

    def within_walls(o: str, loc: str) -> bool:
        # A box, a bin or a drawer holds things inside its walls: a thing perched on the rim
        # is not in it (its lowest point must be below the top of the walls). Round props
        # (cups, bowls, plates) also hold what is stacked on them, as "on".
        place = world.places[loc]
        if place.rim_z is None or place.round:
            return True
        if place.body is not None:
            base = float(physics.bind(place.body).xpos[2])
            rim, floor = base + place.rim_z, base + PROP_BASE_THICKNESS
        else:
            rim, floor = place.rim_z, regions[loc].center[2]
        if rim - floor < WALLED_RIM:
            return True
        bid = obj_body[o]
        half = np.asarray(world.object_specs[o].extents) / 2
        lowest = float(d.xpos[bid][2]) - float(np.abs(np.array(d.xmat[bid]).reshape(3, 3)[2]) @ half)
        return lowest < rim - RIM_TOLERANCE

    def supported(o: str, loc: str, seen: frozenset = frozenset()) -> bool:
        if ("place", loc) in touching[o] and within_walls(o, loc):
            return True
        for kind, other in touching[o]:
            if kind == "obj" and other not in seen and candidate.get(other) == loc:
                if supported(other, loc, seen | {o}):
                    return True
        return False

    contents: dict[str, list[str]] = {loc: [] for loc in world.places}
    loose = []
    for o in world.objects:
        if o in liquids:
            # A liquid's location is its level attribute, moved by pour and cleared by wipe.
            if liquids[o] is not None:
                contents[liquids[o]].append(o)
            continue
        loc = candidate[o]
        fixed = physics.model.body_jntnum[obj_body[o]] == 0  # appliances stand fixed in the room
        if loc is not None and fixed:
            contents[loc].append(o)
        elif loc is not None and o != held and o not in robot_touch and o not in moving and supported(o, loc):
            contents[loc].append(o)
        elif o != held:
            loose.append(o)
    return PhysicalState(
        contents={k: tuple(v) for k, v in contents.items()},
        held=held,
        loose=tuple(loose),
        moving=tuple(moving),
    )
