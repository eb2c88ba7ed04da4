"""Compiling a scene into a MuJoCo world with dm_control.mjcf.

:func:`build_world` lays the scene's locations out on a ring (:mod:`.layout`), builds each
location from its catalogue spec (a table top, an open shelf, a bin, a plate on a stand,
a person with a hand-over table, a floor patch for a room), drops every object into its
initial location, and attaches the robot (:mod:`.robot`). :class:`World` keeps handles
to every element it built, so state is read through ``physics.bind`` rather than names.

Objects are free bodies: they move only through contacts and friction.
"""

from __future__ import annotations

import dataclasses
import math
import warnings

import numpy as np
from dm_control import mjcf

from cando_sim.physics import catalog as cat
from cando_sim.physics.layout import (
    OBJECT_GAP,
    REACH_DEPTH,
    Footprint,
    Placement,
    Region,
    pack_row,
    ring_layout,
)
from cando_sim.physics.robot import Robot
from cando_sim.scene import Scene, label_of

__all__ = ["World", "Place", "build_world", "TIMESTEP_S"]

#: Physics timestep, seconds.
TIMESTEP_S = 0.002
#: Objects start this far above their support and settle onto it, metres.
DROP_HEIGHT = 0.003
#: Start-pose noise applied with a seed: position (metres) and yaw (radians).
START_NOISE_POS, START_NOISE_YAW = 0.01, math.radians(10)
#: Object masses are kept within what a 20 N grip can carry, kilograms.
MASS_RANGE = (0.02, 3.0)
#: Height of the stand a free-standing prop location (plate, bowl) sits on, metres.
STAND_HEIGHT = 0.55
#: Thickness of a prop's base plate, the surface its contents rest on, metres.
PROP_BASE_THICKNESS = 0.008
#: A surface thinner than this is a floor area (a rug, the ground), metres.
PATCH_HEIGHT = 0.05
#: Rolling and torsional friction floors for round objects (metres): without them balls never stop.
MIN_ROLL_FRICTION, MIN_TORSION_FRICTION = 0.01, 0.03
#: Shelf fixtures (a fridge): height of the lowest shelf and the spacing between shelves, metres.
SHELF_BOTTOM, SHELF_SPACING, SHELF_MAX_SPACING = 0.25, 0.24, 0.34
#: Room above the tallest shelved thing for the hand to reach over it, metres.
SHELF_HAND_ROOM = 0.12
#: Room the open jaws need beside an object in a bin, metres.
JAW_CLEARANCE = 0.06
#: Height of the hand-over table in front of the user, metres.
HANDOVER_HEIGHT = 0.7
#: Depth of that table, metres: deep enough for a tray or a loaf.
HANDOVER_DEPTH = 0.5
WALL_THICKNESS = 0.05
FLOOR_RGBA = (0.93, 0.92, 0.89, 1)
WALL_RGBA = (0.97, 0.97, 0.96, 1)
STAND_RGBA = (0.85, 0.86, 0.88, 1)


@dataclasses.dataclass
class Place:
    """One location as built: its region, where the robot stops, and its MJCF handles.

    Attributes:
        name: the location's name.
        kind: the catalogue kind (surface, container, prop, appliance, user, room).
        region: where its contents rest (fixed places); props compute theirs from their body.
        placement: where the place stands on the ring (None for props and shelves).
        body: the MJCF body of a prop location (a free body), else None.
        support_geoms: geoms that its contents rest on.
        parent: for a shelf, the fixture it belongs to.
    """

    name: str
    kind: str
    region: Region
    placement: Placement | None
    body: object | None = None
    support_geoms: list = dataclasses.field(default_factory=list)
    parent: str | None = None
    rim_z: float | None = None  # height of walls the hand must clear to reach in (world; props: body frame), metres
    ceiling_z: float | None = None  # world height of the shelf above, metres


@dataclasses.dataclass
class World:
    """A compiled scene: the MJCF model, its places, its object bodies and the robot."""

    scene: Scene
    root: mjcf.RootElement
    places: dict[str, Place]
    objects: dict[str, object]  # object id -> MJCF body
    object_specs: dict[str, cat.Spec]
    robot: Robot
    ring_radius: float
    fallbacks: tuple[str, ...]
    liquids: dict[str, str] = dataclasses.field(default_factory=dict)  # liquid id -> location holding it
    layout: tuple = ()  # (place name, Placement, Footprint) for everything on the ring

    def physics(self) -> mjcf.Physics:
        """A fresh :class:`dm_control.mjcf.Physics` for this world, the robot at its home pose."""
        physics = mjcf.Physics.from_mjcf_model(self.root)
        self.reset(physics)
        return physics

    def reset(self, physics: mjcf.Physics) -> None:
        """Resets to the initial state (``mj_resetData``) with the robot at home, in the ring's middle."""
        physics.reset()
        self.robot.set_pose(physics, self.robot.home_pose())
        physics.forward()


def _rgba(spec) -> tuple[float, float, float, float]:
    return tuple(float(c) for c in spec.rgba)


def _half(spec) -> tuple[float, float, float]:
    """Half extents (x, y, z) of a spec's bounding box in its own frame, metres."""
    ex = spec.extents
    return (ex[0] / 2, ex[1] / 2, ex[2] / 2)


_AXIS_EULER = {"x": (0.0, math.pi / 2, 0.0), "y": (math.pi / 2, 0.0, 0.0), "z": (0.0, 0.0, 0.0)}


def _add_shape(body, spec, *, name: str, z: float, **kw):
    """Adds a spec's collision geometry, centred ``z`` above the body origin.

    Cylinders and capsules lie along their spec's axis (a banana along x).
    """
    shape = spec.shape
    size = spec.size
    common = dict(rgba=_rgba(spec), pos=(0, 0, z), **kw)
    if shape == "sphere":
        return body.add("geom", name=name, type="sphere", size=(size[0] / 2,), **common)
    if shape in ("ellipsoid", "box"):
        return body.add("geom", name=name, type=shape, size=tuple(v / 2 for v in size), **common)
    d, h = size
    euler = _AXIS_EULER[getattr(spec, "axis", "z")] if shape != "revolve" else _AXIS_EULER["z"]
    if shape == "capsule":
        return body.add("geom", name=name, type="capsule", size=(d / 2, max(h - d, 1e-3) / 2), euler=euler, **common)
    # Revolved profiles (bottles, cups, vases) collide as their bounding cylinder.
    return body.add("geom", name=name, type="cylinder", size=(d / 2, h / 2), euler=euler, **common)


def _material_kw(spec) -> dict:
    return {"friction": tuple(spec.material.friction)}


def _contact_kw(spec) -> dict:
    """Friction and contact dimension of a free object.

    Round things get condim 6 and at least :data:`MIN_ROLL_FRICTION`, or they roll forever.
    """
    slide, torsion, roll = spec.material.friction
    lying = spec.shape in ("capsule", "cylinder") and spec.axis != "z"
    if spec.shape in ("sphere", "ellipsoid") or lying:
        return {"friction": (slide, max(torsion, MIN_TORSION_FRICTION), max(roll, MIN_ROLL_FRICTION)), "condim": 6}
    return {"friction": (slide, torsion, roll), "condim": 4}


def build_world(scene: Scene, *, seed: int | None = None, catalog: cat.Catalog | None = None) -> World:
    """Builds the MuJoCo world of a scene.

    Args:
        scene: the scene.
        seed: perturbs object start poses by up to ±1 cm and ±10°; None for none.
        catalog: the catalogue of physical specs (default: the shipped one).
    """
    catalog = catalog or cat.default_catalog()
    rng = np.random.default_rng(seed) if seed is not None else None
    root = mjcf.RootElement(model=f"cando_{scene.id.replace('/', '_')}")
    root.compiler.angle = "radian"
    # Elliptic cones and a high impratio keep grasped spheres and cylinders from slipping.
    root.option.timestep = TIMESTEP_S
    root.option.cone = "elliptic"
    root.option.impratio = 10
    root.visual.headlight.ambient = (0.45, 0.45, 0.45)
    root.visual.headlight.diffuse = (0.5, 0.5, 0.5)
    root.default.geom.condim = 4
    root.default.geom.contype = 1
    root.default.geom.conaffinity = 3  # world geoms touch both the world and the robot

    fallbacks: list[str] = []

    def spec_of(name: str, role: str):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            spec = catalog.lookup(name, role=role)
        if getattr(spec, "fallback", False) or caught:
            fallbacks.append(name)
        return spec

    # -- what each location holds, and how big its region must be --------------------
    contents = {loc: list(objs) for loc, objs in scene.initial.contents.items()}
    obj_specs = {o: spec_of(label_of(o), "object") for o in scene.objects}
    obj_half = {o: _half(s) for o, s in obj_specs.items()}
    # Long things lie with their long side along the front edge, inside the reachable strip.
    turned = {o: h[0] > h[1] for o, h in obj_half.items()}
    footprint_of = {o: ((h[0], h[1]) if turned[o] else (h[1], h[0])) for o, h in obj_half.items()}  # (along, away)
    loc_specs = {loc: spec_of(loc, "location") for loc in scene.locations}

    def needed_width(loc: str) -> float:
        return sum(2 * footprint_of[o][0] + OBJECT_GAP for o in contents[loc])

    def needed_depth(loc: str) -> float:
        return max((2 * footprint_of[o][1] for o in contents[loc]), default=0.0)

    # Shelves ("second left floor of refrigerator") belong to one fixture per parent.
    # Other parts ("desk drawer", "desk left side") stand as fixtures of their own.
    shelves: dict[str, list[str]] = {}
    for loc in scene.locations:
        spec = loc_specs[loc]
        if spec.part_of and spec.shelf is not None and loc not in scene.portable:
            shelves.setdefault(spec.part_of, []).append(loc)
    in_shelves = {loc for locs in shelves.values() for loc in locs}

    ring_places, footprints = [], []
    for loc in scene.locations:
        spec = loc_specs[loc]
        if loc in scene.portable or loc in in_shelves or loc in shelves:
            continue
        half = _half(spec)
        # Bins keep their contents clear of the walls (see _build_fixture), so they need more room.
        pad = 2 * (0.02 + JAW_CLEARANCE) if spec.kind == "container" else 0.0
        width = max(2 * half[1], needed_width(loc) + 0.1 + pad)
        depth = max(2 * half[0], needed_depth(loc) + 0.1 + pad)
        if spec.kind == "user":
            depth = max(depth, HANDOVER_DEPTH + 0.4)  # the person stands behind the hand-over table
        if spec.kind == "room" or 2 * half[2] < PATCH_HEIGHT:
            width, depth = min(max(width, 1.2), 3.0), min(max(depth, 1.0), 1.6)
        ring_places.append(loc)
        footprints.append(Footprint(width=width, depth=depth))
    for parent, locs in shelves.items():
        spec = loc_specs.get(parent) or spec_of(parent, "location")
        columns = 2 if any(loc_specs[loc].shelf.side in ("left", "right") for loc in locs) else 1
        col_w = max([0.35] + [needed_width(loc) + 0.06 for loc in locs])
        ring_places.append(parent)
        footprints.append(Footprint(width=max(_half(spec)[1] * 2, columns * col_w + 0.04), depth=0.55))
    # Props stand on stands of their own.
    stands = [loc for loc in scene.locations if loc in scene.portable]
    for loc in stands:
        # A prop grows to hold what it starts with (a laundry basket full of clothes).
        area = sum((2 * footprint_of[o][0] + OBJECT_GAP) * (2 * footprint_of[o][1] + OBJECT_GAP) for o in contents[loc])
        half = _half(loc_specs[loc])
        grow = max(1.0, 1.7 * math.sqrt(area) / (2 * min(half[0], half[1])))
        if grow > 1.0:
            loc_specs[loc] = loc_specs[loc].scaled(grow, grow, 1.0)
            half = _half(loc_specs[loc])
        footprints.append(Footprint(width=max(0.45, 2 * half[1] + 0.15), depth=max(0.45, 2 * half[0] + 0.1)))
    placements, radius = ring_layout(footprints)

    wb = root.worldbody
    span = radius + max((f.depth for f in footprints), default=1.0) + 0.8
    floor_mat = root.asset.add("material", name="floor", rgba=FLOOR_RGBA)
    wb.add("geom", name="floor", type="plane", size=(span, span, 0.1), material=floor_mat)
    walls = ((span, 0, WALL_THICKNESS, span), (-span, 0, WALL_THICKNESS, span),
             (0, span, span, WALL_THICKNESS), (0, -span, span, WALL_THICKNESS))  # fmt: skip
    for k, (x, y, sx, sy) in enumerate(walls):
        wb.add("geom", name=f"wall_{k}", type="box", size=(sx, sy, 1.2), pos=(x, y, 1.2), rgba=WALL_RGBA,
               contype=0, conaffinity=0, group=3)  # fmt: skip
    wb.add("light", name="sun", pos=(0, 0, 4), dir=(0, 0, -1), diffuse=(0.6, 0.6, 0.6), castshadow=False)

    places: dict[str, Place] = {}
    for loc, placement, fp in zip(ring_places + stands, placements, footprints, strict=True):
        spec = loc_specs.get(loc) or spec_of(loc, "location")
        frame = wb.add("body", name=f"place_{len(places)}", pos=(*placement.center, 0), euler=(0, 0, placement.yaw))
        if loc in stands:
            frame.add("geom", name=f"stand_{len(places)}", type="box", size=(fp.depth / 2, fp.width / 2,
                      STAND_HEIGHT / 2), pos=(0, 0, STAND_HEIGHT / 2), rgba=STAND_RGBA)  # fmt: skip
            places[loc] = _build_prop(root, loc, spec, placement, fp, STAND_HEIGHT)
        elif loc in shelves:
            built = _build_shelves(
                frame, loc, spec, shelves[loc], {x: loc_specs[x] for x in shelves[loc]}, placement, fp
            )
            places.update(built)
        else:
            places[loc] = _build_fixture(frame, loc, spec, spec.kind, placement, fp)

    # -- objects --------------------------------------------------------------------
    bodies: dict[str, object] = {}
    liquids: dict[str, str] = {}
    for loc, objs in contents.items():
        place = places.get(loc)
        if place is None:
            continue
        sizes = [(2 * footprint_of[o][0], 2 * footprint_of[o][1]) for o in objs]
        usable = 2 * place.region.half[1]
        local, used = pack_row(sizes, usable)
        for o, (ax, ay) in zip(objs, local, strict=True):
            # Region frame: x towards the room centre (the front edge is at +half[0]), y along it.
            # Props hold their contents in the middle; fixtures along their front edge.
            front = place.region.half[0] if place.body is None else used / 2
            lx, ly = front - ax, ay
            if rng is not None:
                lx += rng.uniform(-START_NOISE_POS, START_NOISE_POS)
                ly += rng.uniform(-START_NOISE_POS, START_NOISE_POS)
            c, s = math.cos(place.region.yaw), math.sin(place.region.yaw)
            x = place.region.center[0] + c * lx - s * ly
            y = place.region.center[1] + s * lx + c * ly
            z = place.region.center[2] + obj_half[o][2] + DROP_HEIGHT
            yaw = place.region.yaw + (math.pi / 2 if turned[o] else 0.0)
            if rng is not None:
                yaw += rng.uniform(-START_NOISE_YAW, START_NOISE_YAW)
            spec = obj_specs[o]
            body = wb.add("body", name=f"obj_{len(bodies)}", pos=(x, y, z), euler=(0, 0, yaw))
            if o in scene.spills:
                # Liquids are a level attribute of their location (see World.liquids), drawn as a
                # puddle that never collides; props carry theirs with them.
                holder = place.body if place.body is not None else body
                offset = (0, 0, 0.012) if place.body is not None else (0, 0, -obj_half[o][2] + 0.002)
                holder.add("geom", name=f"obj_{len(bodies)}_geom", type="cylinder", size=(0.07, 0.002),
                           pos=offset, rgba=_rgba(spec), contype=0, conaffinity=0, group=2)  # fmt: skip
                liquids[o] = loc
            elif spec.kind in ("appliance", "container", "surface") or spec.mass_kg() > MASS_RANGE[1] * 10:
                # Appliances named as objects (kitchen[oven]) stand fixed in the room.
                _add_shape(body, spec, name=f"obj_{len(bodies)}_geom", z=0.0, **_material_kw(spec))
            else:
                body.add("freejoint", name=f"obj_{len(bodies)}_free")
                mass = float(np.clip(spec.mass_kg(), *MASS_RANGE))
                _add_shape(body, spec, name=f"obj_{len(bodies)}_geom", z=0.0, mass=mass, **_contact_kw(spec))
            bodies[o] = body

    if fallbacks:
        # One warning per world, naming every name that got a generic shape.
        warnings.warn(
            cat.CatalogWarning(f"{scene.id}: no catalogue entry for {sorted(set(fallbacks))}; using generic shapes"),
            stacklevel=2,
        )
    robot = Robot()
    root.attach(robot.mjcf_model)
    return World(
        scene=scene,
        root=root,
        places=places,
        objects=bodies,
        object_specs=obj_specs,
        robot=robot,
        ring_radius=radius,
        fallbacks=tuple(dict.fromkeys(fallbacks)),
        liquids=liquids,
        layout=tuple(zip(ring_places + stands, placements, footprints, strict=True)),
    )


def _region_from_local(placement: Placement, local_center, half, yaw_offset: float = 0.0) -> Region:
    world = placement.to_world(np.array(local_center, dtype=float))
    return Region(center=tuple(float(v) for v in world), half=half, yaw=placement.yaw + yaw_offset)


def _build_fixture(frame, loc: str, spec, kind: str, placement: Placement, fp: Footprint) -> Place:
    """A fixed location: a surface, an open container, a floor patch, or the user."""
    rgba = _rgba(spec)
    depth, width = fp.depth, fp.width
    if kind == "room" or 2 * _half(spec)[2] < PATCH_HEIGHT:
        g = frame.add("geom", name=f"{frame.name}_patch", type="box", size=(depth / 2, width / 2, 0.004),
                      pos=(0, 0, 0.004), rgba=rgba)  # fmt: skip
        top = 0.008
        strip = depth - 0.05
        region = _region_from_local(placement, (depth / 2 - strip / 2, 0, top), (strip / 2, width / 2 - 0.05, 2.0))
        return Place(loc, kind, region, placement, support_geoms=[g])
    if kind == "user":
        # A person standing behind a small hand-over table; things "given" rest on it.
        frame.add("geom", name=f"{frame.name}_torso", type="capsule", size=(0.17, 0.45), pos=(-depth / 2 + 0.2, 0, 0.9),
                  rgba=rgba, contype=0, conaffinity=0)  # fmt: skip
        frame.add("geom", name=f"{frame.name}_head", type="sphere", size=(0.11,), pos=(-depth / 2 + 0.2, 0, 1.62),
                  rgba=(0.93, 0.78, 0.66, 1), contype=0, conaffinity=0)  # fmt: skip
        h = HANDOVER_DEPTH / 2
        g = frame.add("geom", name=f"{frame.name}_handover", type="box",
                      size=(h, width / 2, HANDOVER_HEIGHT / 2), pos=(depth / 2 - h, 0, HANDOVER_HEIGHT / 2),
                      rgba=(0.80, 0.82, 0.86, 1))  # fmt: skip
        region = _region_from_local(placement, (depth / 2 - h, 0, HANDOVER_HEIGHT), (h - 0.04, width / 2 - 0.04, 0.5))
        return Place(loc, kind, region, placement, support_geoms=[g])
    height = float(_half(spec)[2] * 2)
    if kind == "container":
        # An open-topped bin: a floor and four low walls, contents rest inside on its floor.
        wall = 0.02
        floor_z = min(0.45, height * 0.5)
        frame.add("geom", name=f"{frame.name}_body", type="box", size=(depth / 2, width / 2, floor_z / 2),
                  pos=(0, 0, floor_z / 2), rgba=rgba)  # fmt: skip
        g = frame.add("geom", name=f"{frame.name}_floor", type="box", size=(depth / 2, width / 2, 0.01),
                      pos=(0, 0, floor_z), rgba=rgba)  # fmt: skip
        rim = 0.12
        sides = ((depth / 2, 0, wall, width / 2), (-depth / 2, 0, wall, width / 2),
                 (0, width / 2, depth / 2, wall), (0, -width / 2, depth / 2, wall))  # fmt: skip
        for k, (x, y, sx, sy) in enumerate(sides):
            frame.add("geom", name=f"{frame.name}_wall{k}", type="box", size=(sx, sy, rim / 2),
                      pos=(x, y, floor_z + rim / 2), rgba=rgba)  # fmt: skip
        top = floor_z + 0.01
        # Contents keep clear of the walls by what the open jaws need beside them.
        inset = wall + JAW_CLEARANCE
        reach = max(REACH_DEPTH, 2 * inset + 0.1)
        region = _region_from_local(placement, (depth / 2 - reach / 2, 0, top),
                                    (reach / 2 - inset, width / 2 - inset, 0.5))  # fmt: skip
        return Place(loc, kind, region, placement, support_geoms=[g], rim_z=floor_z + rim)
    # Surfaces and appliances: a solid block whose top holds the contents.
    height = min(height, 1.1)
    g = frame.add("geom", name=f"{frame.name}_top", type="box", size=(depth / 2, width / 2, height / 2),
                  pos=(0, 0, height / 2), rgba=rgba)  # fmt: skip
    reach = min(REACH_DEPTH, depth)
    region = _region_from_local(
        placement, (depth / 2 - reach / 2, 0, height), (reach / 2 - 0.02, width / 2 - 0.03, 0.6)
    )
    return Place(loc, kind, region, placement, support_geoms=[g])


def _build_prop(root, loc: str, spec, placement: Placement, fp: Footprint, stand_height: float) -> Place:
    """A portable location (plate, bowl, basket): a free body on its stand."""
    half = _half(spec)
    wb = root.worldbody
    x, y = placement.center
    body = wb.add("body", name=f"prop_{loc.replace(' ', '_')}", pos=(x, y, stand_height + DROP_HEIGHT),
                  euler=(0, 0, placement.yaw))  # fmt: skip
    body.add("freejoint")
    rgba = _rgba(spec)
    base_t = PROP_BASE_THICKNESS
    base = body.add("geom", name=f"{body.name}_base", type="box" if spec.shape == "box" else "cylinder",
                    size=(half[0], half[1], base_t / 2) if spec.shape == "box" else (half[0], base_t / 2),
                    pos=(0, 0, base_t / 2), rgba=rgba, mass=0.2)  # fmt: skip
    rim_h = max(0.0, 2 * half[2] - base_t)
    if rim_h > 0.01:
        # Low walls around the base make bowls, baskets and boxes hold their contents.
        n = 8
        r = half[0]
        for k in range(n):
            a = 2 * math.pi * k / n
            body.add("geom", name=f"{body.name}_rim{k}", type="box",
                     size=(0.006, r * math.sin(math.pi / n) + 0.004, rim_h / 2),
                     pos=(r * math.cos(a), r * math.sin(a), base_t + rim_h / 2), euler=(0, 0, a), rgba=rgba,
                     mass=0.03)  # fmt: skip
    region = Region(center=(x, y, stand_height + base_t), half=(half[0] * 0.8, half[1] * 0.8, max(0.3, 2 * half[2])),
                    yaw=placement.yaw)  # fmt: skip
    # For a prop, rim_z is relative to its body origin: the prop moves.
    return Place(loc, "prop", region, placement, body=body, support_geoms=[base], rim_z=base_t + max(rim_h, 0.0))


def _build_shelves(
    frame, parent: str, spec, locs: list[str], specs: dict, placement: Placement, fp: Footprint, tallest: float = 0.0
):
    """A shelf fixture (a fridge with its floors as locations): open at the front, shelves inside.

    Level 1 is the top shelf, as the release counts; ``left``/``right`` split it into columns.
    Shelves are spaced for the tallest thing on them plus the hand that reaches over it.
    """
    rgba = _rgba(spec)
    depth, width = fp.depth, fp.width
    levels = max([3] + [specs[x].shelf.level for x in locs if specs[x].shelf.level is not None])

    def level_of(loc: str) -> int:
        shelf = specs[loc].shelf
        if shelf.level is not None:
            return shelf.level
        return levels if shelf.position == "bottom" else 1 if shelf.position == "top" else (levels + 1) // 2

    spacing = float(np.clip(tallest + SHELF_HAND_ROOM, SHELF_SPACING, SHELF_MAX_SPACING))
    height = SHELF_BOTTOM + spacing * levels + 0.1
    wall = 0.02
    for k, (x, y, sx, sy, sz, z) in enumerate((
        (-depth / 2 + wall, 0, wall, width / 2, height / 2, height / 2),  # back
        (0, width / 2 - wall, depth / 2, wall, height / 2, height / 2),  # sides
        (0, -width / 2 + wall, depth / 2, wall, height / 2, height / 2),
        (0, 0, depth / 2, width / 2, wall, height - wall),  # roof
    )):  # fmt: skip
        frame.add("geom", name=f"{frame.name}_panel{k}", type="box", size=(sx, sy, sz), pos=(x, y, z), rgba=rgba)
    out: dict[str, Place] = {}
    boards = {}
    for lvl in range(1, levels + 1):
        z = SHELF_BOTTOM + spacing * (levels - lvl)
        boards[lvl] = frame.add("geom", name=f"{frame.name}_shelf{lvl}", type="box",
                                size=(depth / 2 - wall, width / 2 - 2 * wall, 0.01), pos=(0, 0, z),
                                rgba=(0.92, 0.95, 0.97, 1))  # fmt: skip
    inner = width / 2 - 2 * wall
    for loc in locs:
        lvl = level_of(loc)
        side = specs[loc].shelf.side
        # Seen from the robot (facing the fixture), "left" is the place's +y side.
        if side in ("left", "right"):
            cy, half_w = (inner / 2 if side == "left" else -inner / 2), inner / 2 - 0.01
        else:
            cy, half_w = 0.0, inner - 0.01
        z = SHELF_BOTTOM + spacing * (levels - lvl) + 0.01
        # The strip stops short of the board's front edge, so nothing starts on the brink.
        reach = min(REACH_DEPTH, depth - 4 * wall)
        region = _region_from_local(placement, (depth / 2 - 2 * wall - reach / 2, cy, z),
                                    (reach / 2, half_w, spacing - 0.03))  # fmt: skip
        ceiling = z - 0.01 + spacing - 0.01 if lvl > 1 else height - 2 * wall
        out[loc] = Place(loc, "shelf", region, placement, support_geoms=[boards[lvl]], parent=parent,
                         ceiling_z=ceiling)  # fmt: skip
    if parent not in out:
        # The fixture itself, as a location, holds what stands on its bottom shelf.
        bottom = out[locs[0]].region
        out[parent] = Place(parent, "container", bottom, placement, support_geoms=[boards[levels]])
    return out
