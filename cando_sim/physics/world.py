"""Compiling a scene into a MuJoCo world with dm_control.mjcf.

:func:`build_world` runs a builder, one stage at a time: it looks up the scene's specs,
sizes a footprint for every location, lays the footprints out on a ring (:mod:`.layout`),
builds each location from its catalogue spec (a table top, an open shelf, a bin, a drawer
on slides (:mod:`.drawers`), a tilted board, a shelf under a counter, an appliance with a
cavity, a plate on a stand, a person with a hand-over table, a floor patch for a room),
drops every object into its initial location, gives switchable things their knobs, drawer
fronts, doors and lids (:mod:`.controls`, :mod:`.lids`), and attaches
the robot (:mod:`.robot`). Every length it builds with is named once in
:mod:`.dimensions`. :class:`World` keeps handles to every element it built, so state is
read through ``physics.bind`` rather than names.

Objects are free bodies: they move only through contacts and friction.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import warnings

import numpy as np
import trimesh

from cando_sim.physics import catalog as cat
from cando_sim.physics import liquids as liq
from cando_sim.physics.controls import (
    DOOR_PASSING_M,
    DOOR_SWING_RAD,
    Control,
    add_door,
    add_drawer,
    add_knob,
    set_control,
    worked_to,
)
from cando_sim.physics.dimensions import (
    ARENA_MARGIN,
    BIN_FLOOR_HALF,
    BIN_HEADROOM,
    BIN_INSET,
    BIN_WALL,
    BRACKET_REACH,
    CAVITY_INSET,
    CAVITY_WALL,
    CEILING_SLAB,
    CONTROL_BELOW_BIN_FLOOR,
    CONTROL_BELOW_TOP,
    CONTROL_MAX_Z,
    CONTROL_MIN_Z,
    CONTROL_PANEL_MIN,
    CONTROL_SHELF_Z,
    DRAWER_STANDOFF,
    DROP_HEIGHT,
    FIXTURE_MARGIN,
    HANDOVER_DEPTH,
    HANDOVER_HEADROOM,
    HANDOVER_HEIGHT,
    HANDOVER_INSET,
    JAW_CLEARANCE,
    PATCH_DEPTH_RANGE,
    PATCH_HEADROOM,
    PATCH_HEIGHT,
    PATCH_INSET,
    PATCH_THICKNESS,
    PATCH_WIDTH_RANGE,
    PROP_BASE_THICKNESS,
    PROP_MAX_RIM,
    PROP_MAX_WIDTH,
    PROP_MIN_HEADROOM,
    PROP_MIN_RIM,
    PROP_REGION_SHRINK,
    PROP_ROOM,
    PROP_WALL,
    PUDDLE_RADIUS,
    SHELF_BOARD_HALF,
    SHELF_BOTTOM,
    SHELF_COLUMN_ROOM,
    SHELF_COLUMN_WIDTH,
    SHELF_FIXTURE_DEPTH,
    SHELF_FRAME_ROOM,
    SHELF_HEADROOM_GAP,
    SHELF_ITEM_ROOM,
    SHELF_MAX_SPACING,
    SHELF_MIN_LEVELS,
    SHELF_ROOF_ROOM,
    SHELF_SIDE_INSET,
    SHELF_SPACING,
    SHELF_WALL,
    STAND_HEIGHT,
    STAND_MARGIN_DEPTH,
    STAND_MARGIN_WIDTH,
    STAND_MIN_SIDE,
    STRIP_HALF,
    STRIP_MOUNT_Z,
    STRIP_PANEL_ABOVE,
    STRIP_PANEL_DEPTH,
    STRIP_PANEL_HALF,
    SURFACE_HEADROOM,
    SURFACE_INSET_ALONG,
    SURFACE_INSET_AWAY,
    TILT_BOARD_HALF,
    USER_ROOM,
    WALL_HALF_HEIGHT,
    WALL_THICKNESS,
    WALLED_RIM,
    open_bin_floor_z,
)
from cando_sim.physics.drawers import build_drawer, region_bounds, with_room
from cando_sim.physics.furniture import (
    BOARD_THICKNESS,
    SHELF_PITCH,
    Margins,
    build_piece,
    dress,
    margins,
    shelf_ceiling,
)
from cando_sim.physics.layout import (
    OBJECT_GAP,
    REACH_DEPTH,
    Footprint,
    Placement,
    Region,
    pack_row,
    ring_layout,
)
from cando_sim.physics.lids import add_lid
from cando_sim.physics.mj import mjcf
from cando_sim.physics.profiles import RobotProfile, load_profile
from cando_sim.physics.robot import Robot
from cando_sim.physics.spills import SPILL_CELL_M, Spill, add_spill
from cando_sim.physics.spills import reset as reset_spills
from cando_sim.scene import Scene, label_of

__all__ = ["World", "Place", "build_world", "TIMESTEP_S"]

#: Physics timestep, seconds.
TIMESTEP_S = 0.002
#: Start-pose noise applied with a seed: position (metres) and yaw (radians).
START_NOISE_POS, START_NOISE_YAW = 0.01, math.radians(10)
#: A wall cupboard's latch sits this far below its bottom, on the panel under it, metres.
CONTROL_BELOW_MOUNT = 0.1
#: A door's handle bar is this high, metres, where its door spans that height: a fridge's
#: handle is at 1.0–1.2 m, and operable parts of a kitchen stay below 1.22 m [ADA 308.2].
DOOR_HANDLE_Z = 1.0
#: ...and at least this far inside its door's bottom or top edge (a wall cupboard's handle is
#: near its bottom edge, a base cabinet's near its top), metres.
DOOR_HANDLE_EDGE = 0.08
#: Room kept clear beyond a door's swing, for the hand going round it, metres.
DOOR_ROOM_MARGIN = 0.1
#: A door's bottom edge stays this far above the floor, metres.
DOOR_FLOOR_GAP = 0.01
#: No object is lighter than this, kilograms: a numerical floor (a sheet of paper), never a cap.
MIN_MASS_KG = 0.02
#: An object heavier than this stands fixed where it is: a person would not move it, kilograms.
FIXED_ABOVE_KG = 30.0
#: Masses of a prop's base plate and of each of its walls where its catalogue entry gives no
#: mass, kilograms; with a catalogue mass, the walls carry PROP_WALL_SHARE of it.
PROP_BASE_MASS, PROP_WALL_MASS = 0.2, 0.03
PROP_WALL_SHARE = 0.3
#: An ellipsoid taller than this many times its width stands on a hidden cylinder.
TALL_ELLIPSOID = 1.1
#: Facets around a revolved shape's axis.
REVOLVE_SECTIONS = 24
#: Geoms that collide but are not drawn (MuJoCo draws groups 0-2 by default).
HIDDEN_GEOM_GROUP = 5
#: The world's fields (magnets) are updated every this many physics steps.
FIELD_CHUNK = 10
#: A magnetic object within MAGNET_RANGE (metres) of a strip's bar is pulled with
#: MAGNET_PULL times its weight.
MAGNET_RANGE, MAGNET_PULL, GRAVITY = 0.02, 5.0, 9.81
#: Noslip solver passes in worlds with a magnetic strip.
MAGNET_NOSLIP_ITERATIONS = 5
MAGNETIC_MATERIALS = frozenset({"steel", "iron", "cast iron"})
#: Rolling and torsional friction floors for round objects (metres): without them balls never stop.
MIN_ROLL_FRICTION, MIN_TORSION_FRICTION = 0.01, 0.03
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
        placement: where the place stands on the ring; a prop's where it was built (on its
            stand, or in the place it starts in) with that place's approach.
        body: the MJCF body of a prop location (a free body), else None.
        support_geoms: geoms that its contents rest on.
        parent: for a shelf, the fixture it belongs to.
        slide: for a drawer on slides, its control: the region and face built with it shut
            ride out with its slide (:func:`.regions.slid`).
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
    round: bool = False  # a round prop (plate, bowl), else its walls are a rectangle
    max_load_kg: float | None = None  # a flimsy support (a paper tray) buckles under more than this
    release_z: float | None = None  # where a put lets go, if not at the region's support height (a round bar)
    magnet: tuple | None = None  # (bar geom, length) of a magnetic strip
    start_inset: float = 0.0  # contents start this far inside the region (off a bin's walls), metres
    flare: float = 0.0  # a round prop's walls lean out this much per metre up (a frying pan's)
    # What the judge reads (see cando_sim.physics.judge): the rule this place is judged by,
    # and its whole support face (a surface's top, a container's inner wall footprint);
    # ``region`` stays the strip the arm works in.
    rule: str = "surface"  # "surface", "container" or "hanging"
    face: Region | None = None
    stand: object | None = None  # a prop's own stand (its geom), where it starts unless nested
    slide: Control | None = None  # a drawer's: its region and face ride out with the slide (.regions.slid)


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
    spills: dict[str, Spill] = dataclasses.field(default_factory=dict)  # liquid id -> its patch of pieces
    # Liquid id (a scene's in a prop, or a catalogue fill's) -> the liquid that pours (see :mod:`.liquids`).
    liquid_particles: dict[str, liq.Liquid] = dataclasses.field(default_factory=dict)
    controls: dict[tuple[str, str], Control] = dataclasses.field(default_factory=dict)  # (flag, entity) -> control

    def control(self, flag: str, entity: str) -> Control | None:
        """The knob (``flag="on"``) or drawer (``"open"``) of an entity; a shelf's is its fixture's."""
        found = self.controls.get((flag, entity))
        if found is None and entity in self.places and self.places[entity].parent is not None:
            found = self.controls.get((flag, self.places[entity].parent))
        return found

    def physics(self) -> mjcf.Physics:
        """A fresh :class:`dm_control.mjcf.Physics` for this world, the robot at its home pose."""
        physics = mjcf.Physics.from_mjcf_model(self.root)
        self.reset(physics)
        return physics

    def apply_fields(self, physics: mjcf.Physics) -> None:
        """Sets the world's own forces for the next steps: the pull of magnetic strips."""
        magnet_forces(self, physics)

    def run(self, physics: mjcf.Physics, seconds: float, chunk: int = FIELD_CHUNK) -> None:
        """Steps ``seconds`` of simulated time with the world's fields (no robot control)."""
        for _ in range(max(1, round(seconds / physics.model.opt.timestep / chunk))):
            self.apply_fields(physics)
            physics.step(chunk)
            if self.liquid_particles:
                liq.flow(self, physics, chunk * physics.model.opt.timestep)

    def reset(self, physics: mjcf.Physics) -> None:
        """Resets to the initial state (``mj_resetData``) with the robot at home, in the ring's middle."""
        physics.reset()
        self.robot.set_pose(physics, self.robot.home_pose())
        for (flag, entity), control in self.controls.items():
            set_control(physics, control, (flag, entity) in self.scene.initial.flags)
        reset_spills(self, physics)
        liq.reset(self, physics)
        physics.forward()


def _on_face(place: Place, origin, yaw: float):
    """For a spill's pieces on a body at ``origin`` turned by ``yaw``: whether a piece centred at
    (x, y) in the body's frame lies on the place's top face, half a piece inside its edge. A
    prop's patch is laid within its floor already (None)."""
    if place.body is not None:
        return None
    face = place.face or place.region
    inset = SPILL_CELL_M / 2
    c, s = math.cos(yaw), math.sin(yaw)

    def on(x: float, y: float) -> bool:
        dx, dy = origin[0] + c * x - s * y - face.center[0], origin[1] + s * x + c * y - face.center[1]
        cf, sf = math.cos(face.yaw), math.sin(face.yaw)
        lx, ly = cf * dx + sf * dy, -sf * dx + cf * dy  # in the face's frame
        if place.round:
            return math.hypot(lx, ly) <= face.half[0] - inset
        return abs(lx) <= face.half[0] - inset and abs(ly) <= face.half[1] - inset

    return on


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
    if shape != "revolve" or not spec.profile:
        return body.add("geom", name=name, type="cylinder", size=(d / 2, h / 2), euler=euler, **common)
    # A revolved profile (a bottle, a vase) collides as its bounding cylinder, hidden, and is
    # drawn as the solid of revolution: a wine bottle must look like one in the renders.
    geom = body.add("geom", name=name, type="cylinder", size=(d / 2, h / 2), group=HIDDEN_GEOM_GROUP,
                    **common)  # fmt: skip
    _add_look(body, spec, name=name, z=z, rgba=common["rgba"])
    return geom


def _add_look(body, spec, *, name: str, z: float, rgba) -> None:
    """Draws a revolved profile (a bottle, a kettle) as its solid of revolution: a mesh that never collides."""
    h = spec.size[1]
    outline = [(0.0, 0.0), *((float(r), float(z)) for r, z in spec.profile), (0.0, float(spec.profile[-1][1]))]
    mesh = trimesh.creation.revolve(np.array(outline), sections=REVOLVE_SECTIONS)
    mesh.apply_translation((0.0, 0.0, z - h / 2))
    look = name[: -len("_geom")] + "_look" if name.endswith("_geom") else name + "_look"
    asset = body.root.asset.add("mesh", name=f"{look}_mesh", vertex=mesh.vertices.ravel(), face=mesh.faces.ravel())
    # MuJoCo moves a mesh's frame to its centre of volume: put the geom there.
    body.add("geom", name=look, type="mesh", mesh=asset, pos=tuple(mesh.center_mass), rgba=rgba,
             contype=0, conaffinity=0, density=0.0)  # fmt: skip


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


def build_world(
    scene: Scene,
    *,
    seed: int | None = None,
    catalog: cat.Catalog | None = None,
    robot: RobotProfile | str | None = None,
) -> World:
    """Builds the MuJoCo world of a scene.

    Args:
        scene: the scene.
        seed: perturbs object start poses by up to ±1 cm and ±10°; None for none.
        catalog: the catalogue of physical specs (default: the shipped one).
        robot: the robot profile, or its name or file (default: ``stretch3``).
    """
    world = _WorldBuilder(scene, seed=seed, catalog=catalog, robot=robot).build()
    if world.fallbacks:
        # One warning per world, naming every name that got a generic shape.
        warnings.warn(
            cat.CatalogWarning(f"{scene.id}: no catalogue entry for {sorted(world.fallbacks)}; using generic shapes"),
            stacklevel=2,
        )
    return world


class _WorldBuilder:
    """Builds the world of one scene, one stage per method; :meth:`build` runs them once, in order.

    Each stage reads what the stages before it left on the builder:

    1. :meth:`_resolve_specs`: the specs of objects and locations, what each location
       holds, and which shelves make up which fixture.
    2. :meth:`_size_footprints`: a footprint for each fixture, shelf fixture and prop stand.
    3. :meth:`_lay_out_ring`: their placements on the ring, and the room around it.
    4. :meth:`_build_places`: every place in its frame, as a :class:`Place`.
    5. :meth:`_place_objects`: the objects, in a row in their initial places.
    6. :meth:`_build_controls`: knobs and drawers for switchable things.
    7. :meth:`_dress_places`: every fixture's look, from its material.
    """

    def __init__(
        self, scene: Scene, *, seed: int | None, catalog: cat.Catalog | None, robot: RobotProfile | str | None = None
    ) -> None:
        self.scene = scene
        self.profile = robot if isinstance(robot, RobotProfile) else load_profile(robot)
        self.catalog = catalog or cat.default_catalog()
        self.rng = np.random.default_rng(seed) if seed is not None else None
        self.fallbacks: list[str] = []  # names that got a generic spec, in lookup order
        self.root = mjcf.RootElement(model=f"cando_{scene.id.replace('/', '_')}")

    def build(self) -> World:
        """Runs every stage, attaches the robot, and returns the world."""
        self._set_options()
        self._resolve_specs()
        self._size_footprints()
        self._lay_out_ring()
        self._build_places()
        self._place_objects()
        # Vessels the catalogue marks filled (a kettle of water) hold their liquid (see :mod:`.liquids`).
        self.liquid_particles.update(liq.add_fills(self.root, self.catalog, self.bodies, self.obj_specs,
                                                   {*self.bodies, *self.liquid_particles}))  # fmt: skip
        self._build_controls()
        self._dress_places()
        robot = Robot(self.profile)
        self.root.attach(robot.mjcf_model)
        # The base's navigation is not simulated: it glides through furniture, as the ring
        # layout keeps its paths clear. A door swung open stands out into the room, so the
        # mast and the telescoping beam pass it as the base passes furniture; the hand, and
        # whatever it carries, are stopped by it. So does a drawer pulled out into the room.
        for control in self.controls.values():
            if control.solid:
                for part in dict.fromkeys((control.joint.parent, control.grasp.parent)):
                    for body in robot.navigating_bodies():
                        self.root.contact.add("exclude", body1=part, body2=body)
        if any(p.magnet is not None for p in self.places.values()):
            # Soft contacts let a thing held only by friction creep down a vertical face; the
            # noslip pass removes that creep (it costs, so only where a magnet holds things).
            self.root.option.noslip_iterations = MAGNET_NOSLIP_ITERATIONS
        return World(
            scene=self.scene,
            root=self.root,
            places=self.places,
            objects=self.bodies,
            object_specs=self.obj_specs,
            robot=robot,
            ring_radius=self.radius,
            fallbacks=tuple(dict.fromkeys(self.fallbacks)),
            liquids=self.liquids,
            layout=self.layout,
            spills=self.spills,
            liquid_particles=self.liquid_particles,
            controls=self.controls,
        )

    def _set_options(self) -> None:
        """The compiler, solver and light options, and the contact defaults of world geoms."""
        root = self.root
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

    # -- 1. specs ---------------------------------------------------------------------

    def _spec_of(self, name: str, role: str) -> cat.Spec:
        """The catalogue spec of a name; a generic one (a fallback) is noted in ``fallbacks``."""
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            spec = self.catalog.lookup(name, role=role)
        if getattr(spec, "fallback", False) or caught:
            self.fallbacks.append(name)
        return spec

    def _resolve_specs(self) -> None:
        """Looks up every object and location, and groups the shelves into their fixtures."""
        scene = self.scene
        self.contents = {loc: list(objs) for loc, objs in scene.initial.contents.items()}
        self.goal_contents = {loc: list(scene.goal.contents.get(loc, ())) for loc in scene.locations}
        self.obj_specs = {o: self._spec_of(label_of(o), "object") for o in scene.objects}
        self.obj_half = {o: _half(s) for o, s in self.obj_specs.items()}
        specs = {loc: self._spec_of(loc, "location") for loc in scene.locations}
        self.loc_specs = {loc: s if loc in scene.portable else _front_opening(s) for loc, s in specs.items()}
        # A rod (an umbrella, a broom) that starts in an open bin narrower than it is long and
        # at least half as deep stands on its end there, leaning on nothing, as in a home.
        for loc, objs in self.contents.items():
            if loc in scene.portable or not _is_open_bin(self.loc_specs[loc]):
                continue
            bin_half = _half(self.loc_specs[loc])
            for o in objs:
                spec = self.obj_specs[o]
                length = 2 * max(self.obj_half[o])
                if spec.shape in ("cylinder", "capsule") and spec.axis != "z" and length > 2 * min(bin_half[:2]) \
                        and 2 * bin_half[2] >= length / 2:  # fmt: skip
                    self.obj_specs[o] = dataclasses.replace(spec, axis="z")
                    self.obj_half[o] = _half(self.obj_specs[o])
        # Long things lie with their long side along the front edge, inside the reachable strip.
        self.turned = {o: h[0] > h[1] for o, h in self.obj_half.items()}
        self.footprint_of = {o: ((h[0], h[1]) if self.turned[o] else (h[1], h[0])) for o, h in self.obj_half.items()}

        # A nested place (a tray on the counter) stands in its holder's row, as an object
        # would, and no stand of its own; a place the goal puts somewhere takes room there.
        self.nested = dict(scene.initial.placed)
        for p, at in scene.initial.placed.items():
            self.contents[at].append(p)
        for p, at in scene.goal.placed.items():
            self.goal_contents[at].append(p)
        for p in sorted(scene.portable):
            if p not in self.obj_half:
                self._size_prop(p)
        # Shelves ("second left floor of refrigerator") belong to one fixture per parent.
        # Other parts ("desk drawer", "desk left side") stand as fixtures of their own.
        self.shelves: dict[str, list[str]] = {}
        for loc in scene.locations:
            spec = self.loc_specs[loc]
            if spec.part_of and spec.shelf is not None and loc not in scene.portable:
                self.shelves.setdefault(spec.part_of, []).append(loc)
        # A fixture that only its shelves name is not a location of the scene.
        self.fixture_specs = {p: self._spec_of(p, "location") for p in self.shelves if p not in self.loc_specs}

    def _location_spec(self, loc: str) -> cat.Spec:
        """The spec of a location, or of a fixture that only its shelves name."""
        return self.loc_specs.get(loc) or self.fixture_specs[loc]

    # -- 2. footprints ----------------------------------------------------------------

    def _size_footprints(self) -> None:
        """Sizes a footprint for everything on the ring: fixtures, shelf fixtures, then prop stands."""
        scene = self.scene
        in_shelves = {loc for locs in self.shelves.values() for loc in locs}
        fixtures = [
            loc for loc in scene.locations if not (loc in scene.portable or loc in in_shelves or loc in self.shelves)
        ]
        # Props stand on stands of their own, unless they start in another place.
        self.stands = [loc for loc in scene.locations if loc in scene.portable and loc not in self.nested]
        self.ring_places = fixtures + list(self.shelves) + self.stands
        self.footprints = (
            [self._with_door_room(loc, self._fixture_footprint(loc)) for loc in fixtures]
            + [self._with_door_room(parent, self._shelf_footprint(parent)) for parent in self.shelves]
            + [self._stand_footprint(loc) for loc in self.stands]
        )

    def _sized_for(self, loc: str) -> list[list[str]]:
        """The sets of objects a location must hold side by side.

        Surfaces, rooms and the user are sized for what they hold at the start or at the goal;
        containers and props keep their catalogue size, so a thing too big for a box does not fit.
        """
        grows = self.loc_specs[loc].kind in ("surface", "room", "user")
        return [self.contents[loc], self.goal_contents[loc]] if grows else [self.contents[loc]]

    def _needed_width(self, loc: str) -> float:
        return max(sum(2 * self.footprint_of[o][0] + OBJECT_GAP for o in objs) for objs in self._sized_for(loc))

    def _needed_depth(self, loc: str) -> float:
        return max((2 * self.footprint_of[o][1] for objs in self._sized_for(loc) for o in objs), default=0.0)

    def _row_sizes(self, objs: list[str]) -> list[tuple[float, float]]:
        """The (along, away) sizes of objects standing in a row, metres."""
        return [(2 * self.footprint_of[o][0], 2 * self.footprint_of[o][1]) for o in objs]

    def _fixture_footprint(self, loc: str) -> Footprint:
        """A fixture's footprint: its catalogue size, or larger for what it holds."""
        spec = self.loc_specs[loc]
        half = _half(spec)
        # A bin keeps room for its walls and the open jaws beside its contents (see _build_fixture).
        pad = 2 * (BIN_WALL + JAW_CLEARANCE) if spec.kind == "container" else 0.0
        # A piece's backrest and arms take room from its top (:func:`.furniture.margins`).
        spare = margins(_form(spec), enclosed=_enclosed(spec)) if spec.kind == "surface" else Margins()
        width = max(2 * half[1], self._needed_width(loc) + FIXTURE_MARGIN + pad + 2 * spare.side)
        depth = max(2 * half[0], self._needed_depth(loc) + FIXTURE_MARGIN + pad + spare.back)
        if spec.kind == "user":
            depth = max(depth, HANDOVER_DEPTH + USER_ROOM)  # the person stands behind the hand-over table
        if spec.kind == "room" or 2 * half[2] < PATCH_HEIGHT:
            width, depth = _clamp(width, PATCH_WIDTH_RANGE), _clamp(depth, PATCH_DEPTH_RANGE)
        if spec.attributes.get("magnetic"):
            # A wall strip: its length runs along the front, on a shallow wall panel.
            width, depth = max(2 * half[0], self._needed_width(loc) + FIXTURE_MARGIN), STRIP_PANEL_DEPTH
        return Footprint(width=width, depth=depth)

    def _with_door_room(self, loc: str, fp: Footprint) -> Footprint:
        """``fp`` with room beside it for its door's swing, where it has one (:func:`.add_door`):
        a door swung to DOOR_SWING_RAD leans out past its hinge, and the hand goes round its
        free edge DOOR_PASSING_M beyond it. A drawer's footprint has room in front for its travel."""
        spec = self._location_spec(loc)
        if _is_drawer(spec):
            # A drawer (:mod:`.drawers`) pulls out within its footprint, in front of its carcass.
            return dataclasses.replace(fp, depth=with_room(fp.depth))
        if spec.articulation != "door" or not (spec.attributes.get("cavity_m") or loc in self.shelves):
            return fp
        lean = max(0.0, -math.cos(DOOR_SWING_RAD))
        return dataclasses.replace(fp, swing=(fp.width + DOOR_PASSING_M) * lean + DOOR_ROOM_MARGIN)

    def _shelf_footprint(self, parent: str) -> Footprint:
        """A shelf fixture's footprint: a column (or two, left and right) as wide as its widest shelf."""
        locs = self.shelves[parent]
        columns = 2 if any(self.loc_specs[loc].shelf.side in ("left", "right") for loc in locs) else 1
        col_w = max([SHELF_COLUMN_WIDTH] + [self._needed_width(loc) + SHELF_COLUMN_ROOM for loc in locs])
        width = max(_half(self._location_spec(parent))[1] * 2, columns * col_w + SHELF_FRAME_ROOM)
        return Footprint(width=width, depth=SHELF_FIXTURE_DEPTH)

    def _stand_footprint(self, loc: str) -> Footprint:
        """A prop's stand, sized for the prop (grown for what it starts with by :meth:`_grow_prop`)."""
        half = _half(self.loc_specs[loc])
        return Footprint(
            width=max(STAND_MIN_SIDE, 2 * half[1] + STAND_MARGIN_WIDTH),
            depth=max(STAND_MIN_SIDE, 2 * half[0] + STAND_MARGIN_DEPTH),
        )

    def _size_prop(self, p: str) -> None:
        """Grows a prop for what it holds, and sizes it as a thing that can stand in a row."""
        self._grow_prop(p)
        half = _half(self.loc_specs[p])
        self.obj_half[p] = half
        self.turned[p] = half[0] > half[1]
        self.footprint_of[p] = (half[0], half[1]) if self.turned[p] else (half[1], half[0])

    def _grow_prop(self, loc: str) -> None:
        """Grows a prop (its spec is replaced) to hold what it starts with, nested places first."""
        # A prop grows to hold what it starts with (a laundry basket full of clothes): wider
        # along the robot's side first, deeper only by extra rows, so it all stays in reach.
        for inner in self.contents[loc]:
            if inner in self.scene.portable and inner not in self.obj_half:
                self._size_prop(inner)
        # A liquid in it (a pan of oil) lies under the row: it takes no room in it.
        sizes = self._row_sizes([o for o in self.contents[loc] if not _is_level(self.scene, o, loc)])
        half = _half(self.loc_specs[loc])
        if sizes:
            usable = min(max(2 * half[1] * PROP_REGION_SHRINK, sum(a + OBJECT_GAP for a, _ in sizes)), PROP_MAX_WIDTH)
            _, used = pack_row(sizes, usable)
            fx = max(1.0, (used + PROP_ROOM) / (2 * half[0] * PROP_REGION_SHRINK))
            fy = max(1.0, (usable + PROP_ROOM) / (2 * half[1] * PROP_REGION_SHRINK))
            if fx > 1.0 or fy > 1.0:
                spec = self.loc_specs[loc]
                if abs(fx - fy) > 1e-6 and spec.shape != "box":
                    # Stretched unevenly, a round basket becomes a rectangular one.
                    spec = dataclasses.replace(spec, shape="box", size=tuple(spec.extents), profile=None)
                # A grown prop keeps its catalogue mass: the growth only makes room.
                self.loc_specs[loc] = dataclasses.replace(spec.scaled(fx, fy, 1.0), mass=spec.mass)

    # -- 3. the ring and the room -----------------------------------------------------

    def _lay_out_ring(self) -> None:
        """Places the footprints on a ring, and builds the room around it: floor, walls and light."""
        placements, self.radius = ring_layout(self.footprints)
        self.layout = tuple(zip(self.ring_places, placements, self.footprints, strict=True))
        root, wb = self.root, self.root.worldbody
        span = self.radius + max((f.depth for f in self.footprints), default=1.0) + ARENA_MARGIN
        floor_mat = root.asset.add("material", name="floor", rgba=FLOOR_RGBA)
        wb.add("geom", name="floor", type="plane", size=(span, span, 0.1), material=floor_mat)
        walls = ((span, 0, WALL_THICKNESS, span), (-span, 0, WALL_THICKNESS, span),
                 (0, span, span, WALL_THICKNESS), (0, -span, span, WALL_THICKNESS))  # fmt: skip
        for k, (x, y, sx, sy) in enumerate(walls):
            wb.add("geom", name=f"wall_{k}", type="box", size=(sx, sy, WALL_HALF_HEIGHT), pos=(x, y, WALL_HALF_HEIGHT),
                   rgba=WALL_RGBA, contype=0, conaffinity=0, group=3)  # fmt: skip
        wb.add("light", name="sun", pos=(0, 0, 4), dir=(0, 0, -1), diffuse=(0.6, 0.6, 0.6), castshadow=False)

    # -- 4. places --------------------------------------------------------------------

    def _build_places(self) -> None:
        """Builds every place on the ring in a frame of its own: props on stands, shelf fixtures, fixtures."""
        wb = self.root.worldbody
        self.places: dict[str, Place] = {}
        self.frames: dict[str, tuple] = {}  # ring place -> (frame body, footprint, height of its controls)
        self.fronts: dict[str, tuple[float, float]] = {}  # a fixture open at its front -> its face's (bottom, top)
        for loc, placement, fp in self.layout:
            spec = self._location_spec(loc)
            frame = wb.add("body", name=f"place_{len(self.places)}", pos=(*placement.center, 0),
                           euler=(0, 0, placement.yaw))  # fmt: skip
            if loc in self.stands:
                stand = frame.add("geom", name=f"stand_{len(self.places)}", type="box", size=(fp.depth / 2,
                                  fp.width / 2, STAND_HEIGHT / 2), pos=(0, 0, STAND_HEIGHT / 2),
                                  rgba=STAND_RGBA)  # fmt: skip
                self.places[loc] = _build_prop(self.root, loc, spec, placement, STAND_HEIGHT)
                self.places[loc].stand = stand
            elif loc in self.shelves:
                locs = self.shelves[loc]
                held = [o for x in locs for o in self.contents[x] + self.goal_contents[x]]
                tallest = max((2 * self.obj_half[o][2] for o in held), default=0.0)
                specs = {x: self.loc_specs[x] for x in locs}
                shelves, height = _build_shelves(frame, loc, spec, locs, specs, placement, fp, tallest)
                self.places.update(shelves)
                self.frames[loc] = (frame, fp, CONTROL_SHELF_Z)
                self.fronts[loc] = (0.0, height)
            else:
                held = self.contents.get(loc, []) + self.goal_contents.get(loc, [])
                tallest = max((2 * self.obj_half[o][2] for o in held if o in self.obj_half), default=0.0)
                frame, raise_z = self._build_stand(frame, spec, fp)
                place = _build_fixture(frame, loc, spec, spec.kind, placement, fp, tallest)
                self.places[loc] = _raised(place, raise_z)
                self.frames[loc] = (frame, fp, _control_height(spec, spec.kind))
                if spec.attributes.get("cavity_m"):
                    self.fronts[loc] = (_mount_base(spec), _support_height(spec))

    def _build_stand(self, frame, spec, fp: Footprint):
        """The piece a fixture stands on (its catalogue ``stands_on``: a toaster's counter), and
        the frame to build the fixture in on top of it; ``(frame, 0.0)`` for one on the floor.

        The piece is the named surface entry built at its own height over the fixture's
        footprint (:func:`.furniture.build_piece`); the fixture's frame is raised to its top. The
        catalogue checked on loading that it names a surface entry.
        """
        under = spec.attributes.get("stands_on")
        if under is None:
            return frame, 0.0
        base = self.catalog.resolve(str(under))
        height = _support_height(base)
        build_piece(frame, _form(base), depth=fp.depth, width=fp.width, height=height, full_height=height,
                    rgba=_rgba(base), friction=base.material.friction)  # fmt: skip
        dress(frame, base.material.name, _rgba(base))
        return frame.add("body", name=f"{frame.name}_on", pos=(0, 0, height)), height

    # -- 5. objects -------------------------------------------------------------------

    def _place_objects(self) -> None:
        """Drops every object into its initial place, in a row (fixtures: along the front edge)."""
        self.bodies: dict[str, object] = {}
        self.fixed_objects: dict[str, tuple] = {}  # object id -> (body, its yaw, the yaw its place faces)
        self.liquids: dict[str, str] = {}
        self.spills: dict[str, Spill] = {}
        self.liquid_particles: dict[str, liq.Liquid] = {}
        # Vessels are hollow only where something in the world can pour: a thing the catalogue
        # fills, or a liquid in a portable place. Elsewhere nothing can ever land in a cup, and a
        # solid one steps 10 % cheaper (cando/218's five cups: 76 against 67 us a step).
        self.pours = any(self.obj_specs[o].attributes.get("fill") for o in self.scene.objects) or any(
            _is_level(self.scene, o, loc) and loc in self.scene.portable
            for loc, objs in self.contents.items()
            for o in objs
        )
        # Holders first: a nested place is built while its holder's row is laid, then filled.
        for loc in sorted(self.contents, key=self._nesting_depth):
            objs = self.contents[loc]
            place = self.places.get(loc)
            if place is None:
                continue
            region = self._start_region(loc, place)
            usable = 2 * (region.half[1] - place.start_inset)
            local, used = pack_row(self._row_sizes(objs), usable)
            for o, (ax, ay) in zip(objs, local, strict=True):
                # Region frame: x towards the room centre (the front edge is at +half[0]), y along it.
                # Props hold their contents in the middle; fixtures along their front edge.
                front = region.half[0] - place.start_inset if place.body is None else used / 2
                lx, ly = front - ax, ay
                if self.rng is not None:
                    lx += self.rng.uniform(-START_NOISE_POS, START_NOISE_POS)
                    ly += self.rng.uniform(-START_NOISE_POS, START_NOISE_POS)
                c, s = math.cos(region.yaw), math.sin(region.yaw)
                x = region.center[0] + c * lx - s * ly
                y = region.center[1] + s * lx + c * ly
                base = place.release_z if place.release_z is not None else region.center[2]
                z = base + self.obj_half[o][2] + DROP_HEIGHT
                yaw = region.yaw + (math.pi / 2 if self.turned[o] else 0.0)
                if self.rng is not None:
                    yaw += self.rng.uniform(-START_NOISE_YAW, START_NOISE_YAW)
                if o in self.nested:
                    # The prop's frame faces the room as its holder does; the robot works it from there.
                    at = Placement(center=(x, y), yaw=yaw, approach=place.placement.approach)
                    self.places[o] = _build_prop(self.root, o, self.loc_specs[o], at, base)
                    continue
                self.bodies[o] = self._add_object(o, loc, place, (x, y, z), yaw)

    def _start_region(self, loc: str, place: Place) -> Region:
        """Where a place's contents start: its region, out with its drawer where that starts open."""
        if place.slide is None or ("open", loc) not in self.scene.initial.flags:
            return place.region
        (x, y, z), c, s = place.region.center, math.cos(place.region.yaw), math.sin(place.region.yaw)
        q = worked_to(place.slide)
        return dataclasses.replace(place.region, center=(x + c * q, y + s * q, z))

    def _nesting_depth(self, loc: str) -> int:
        depth = 0
        while loc in self.nested:
            loc, depth = self.nested[loc], depth + 1
        return depth

    def _add_object(self, o: str, loc: str, place: Place, pos: tuple, yaw: float):
        """An object's body at its start pose: a drawn level, a fixed thing, or a free body."""
        spec = self.obj_specs[o]
        name = f"obj_{len(self.bodies)}"
        body = self.root.worldbody.add("body", name=name, pos=pos, euler=(0, 0, yaw))
        if _is_level(self.scene, o, loc):
            # Liquids are a level attribute of their location (see World.liquids). A liquid in a
            # prop (a pan of oil) is a volume in it that pours out as spheres (see :mod:`.liquids`);
            # a spill on a fixed surface a patch of thin pieces that never collide, on the surface
            # under the spill's own static body, which a wipe takes up (see :mod:`.spills`).
            if place.body is not None:
                self.liquid_particles[o] = liq.add_prop_liquid(
                    self.root, o, spec, place.body, place, self.loc_specs[loc]
                )
            else:
                surface = -self.obj_half[o][2] - DROP_HEIGHT  # the surface, in the body's frame
                self.spills[o] = add_spill(body, o, _rgba(spec), loc, surface, PUDDLE_RADIUS,
                                           on_surface=_on_face(place, pos, float(body.euler[2])))  # fmt: skip
            self.liquids[o] = loc
        elif spec.kind in ("appliance", "container", "surface") or spec.mass_kg() > FIXED_ABOVE_KG:
            # Appliances named as objects (kitchen[oven]) stand fixed in the room.
            _add_shape(body, spec, name=f"{name}_geom", z=0.0, **_material_kw(spec))
            self.fixed_objects[o] = (body, yaw, place.region.yaw)
        elif liq.is_vessel(spec) and self.pours:
            # A cup, a kettle, a watering can: hollow, open at the top, so a liquid rests in it
            # and pours over its rim (see :mod:`.liquids`). A revolved one is drawn as its profile.
            body.add("freejoint", name=f"{name}_free")
            mass = max(float(spec.mass_kg()), MIN_MASS_KG)
            revolve = spec.shape == "revolve" and bool(spec.profile)
            liq.add_vessel(body, spec, name=f"{name}_geom", mass=mass, friction=spec.material.friction,
                           hidden_group=HIDDEN_GEOM_GROUP, drawn=not revolve)  # fmt: skip
            if revolve:
                _add_look(body, spec, name=f"{name}_geom", z=0.0, rgba=_rgba(spec))
        else:
            body.add("freejoint", name=f"{name}_free")
            mass = max(float(spec.mass_kg()), MIN_MASS_KG)
            if spec.shape == "ellipsoid" and spec.size[2] > TALL_ELLIPSOID * min(spec.size[:2]):
                # A tall ellipsoid (a pineapple) would roll off its pointed end at a touch: it is
                # drawn as an ellipsoid but stands on a flat-ended cylinder inside it.
                _add_shape(body, spec, name=f"{name}_look", z=0.0, contype=0, conaffinity=0, mass=0.0)
                body.add("geom", name=f"{name}_geom", type="cylinder", group=HIDDEN_GEOM_GROUP,
                         size=(0.42 * min(spec.size[:2]), spec.size[2] / 2 - 0.005), mass=mass,
                         **_contact_kw(spec))  # fmt: skip
            else:
                _add_shape(body, spec, name=f"{name}_geom", z=0.0, mass=mass, **_contact_kw(spec))
        return body

    # -- 6. controls ------------------------------------------------------------------

    def _build_controls(self) -> None:
        """Knobs and drawers for every switchable thing (see :mod:`.controls`), named in order."""
        self.controls: dict[tuple[str, str], Control] = {}
        names = (f"ctl_{k}" for k in itertools.count())
        for loc, (frame, fp, z) in self.frames.items():
            self._add_fixture_controls(loc, frame, fp, z, names)
        for o, body in self.bodies.items():
            if o not in self.liquids:
                self._add_object_controls(o, body, names)

    def _dress_places(self) -> None:
        """Gives every fixture, its door included, the look of its material (:func:`.furniture.dress`)."""
        for loc, (frame, _, _) in self.frames.items():
            spec = self._location_spec(loc)
            dress(frame, spec.material.name, _rgba(spec))

    def _add_fixture_controls(self, loc: str, frame, fp: Footprint, z: float | None, names) -> None:
        """A fixture's controls, on its front face ``z`` high (a cavity's: on top); none where ``z`` is None."""
        # A fixture that only its shelves name is looked up in the shipped catalogue.
        spec = self.loc_specs.get(loc) or cat.default_catalog().lookup(loc, role="location")
        flags = _needed_controls(self.scene, loc, spec)
        for shelf, place in self.places.items():  # a fridge's floors share their fixture's controls
            if place.parent == loc and shelf != loc:
                flags += [f for f in _needed_controls(self.scene, shelf, self.loc_specs[shelf]) if f not in flags]
        if z is None or not flags:
            return
        place = self.places.get(loc)
        panel = _control_panel(spec, fp.width)
        if "open" in flags and place is not None and place.slide is not None:
            # A drawer on slides is its own control, built with its carcass (:mod:`.drawers`).
            self.controls[("open", loc)] = place.slide
            flags = [f for f in flags if f != "open"]
        if "open" in flags and spec.articulation == "lid" and _is_bin(place):
            # A bin with a lid: a lid on its rim, hinged along the back (:mod:`.lids`). The frame's
            # coordinates are the world's less its height (a bin on a counter is built raised).
            self.controls[("open", loc)] = add_lid(frame, name=next(names), depth=fp.depth + 2 * BIN_WALL,
                                                   width=fp.width + 2 * BIN_WALL,
                                                   rim_z=place.rim_z - float(frame.pos[2]), entity=loc,
                                                   rgba=_rgba(spec))  # fmt: skip
            flags = [f for f in flags if f != "open"]
        if "open" in flags and spec.articulation == "door" and loc in self.fronts:
            # A fixture open at its front closes it with a door over the whole face.
            z0, z1 = self.fronts[loc]
            z0 = max(z0, DOOR_FLOOR_GAP)  # a door clears the floor it swings over
            # The frame's heights are the world's less its own (a microwave on a counter is built raised).
            handle_z = float(np.clip(DOOR_HANDLE_Z - float(frame.pos[2]), z0 + DOOR_HANDLE_EDGE, z1 - DOOR_HANDLE_EDGE))
            # Beside a control panel the door covers the rest of the face, from the hinge side.
            width = fp.width - panel
            self.controls[("open", loc)] = add_door(frame, name=next(names), front_x=fp.depth / 2, width=width,
                                                    z_range=(z0, z1), handle_z=handle_z, entity=loc,
                                                    rgba=_rgba(spec), hinge_y=-fp.width / 2,
                                                    base_z=float(frame.pos[2]))  # fmt: skip
            flags = [f for f in flags if f != "open"]
        if panel:
            # The dial on the control panel beside the door, CONTROL_BELOW_TOP under its top as on
            # any front ("open" is the door, so "on" is the only flag left to a dial).
            for flag in flags:
                pos = (fp.depth / 2 + BRACKET_REACH, fp.width / 2 - panel / 2, z - CONTROL_BELOW_TOP)
                self.controls[(flag, loc)] = add_knob(frame, name=next(names), pos=pos, bracket=True, entity=loc,
                                                      flag=flag)  # fmt: skip
            return
        if spec.attributes.get("cavity_m") and not spec.attributes.get("mounted"):
            # The front is the cavity's mouth: dials on top instead, a latch for the door.
            for i, flag in enumerate(flags):
                self.controls[(flag, loc)] = add_knob(frame, name=next(names), pos=(fp.depth / 2 - 0.05,
                                                      (i - 0.5) * fp.width / 3, z), bracket=False, entity=loc,
                                                      flag=flag)  # fmt: skip
            return
        for flag in flags:
            y = fp.width / 4 if flag == "open" else -fp.width / 4
            if flag == "open":
                self.controls[(flag, loc)] = add_drawer(frame, name=next(names), front=(fp.depth / 2 + DRAWER_STANDOFF,
                                                        y, z), yaw=0.0, entity=loc, rgba=_rgba(spec))  # fmt: skip
            else:
                self.controls[(flag, loc)] = add_knob(frame, name=next(names), pos=(fp.depth / 2 + BRACKET_REACH, y,
                                                      z), bracket=True, entity=loc)  # fmt: skip

    def _add_object_controls(self, o: str, body, names) -> None:
        """An object's controls: on its room-facing side if it stands fixed, else a dial on top."""
        # Objects get controls only where the scene names their flags: a dial on a kettle or a
        # bracket on a desk lamp gets in the way of the hand. Fixtures carry theirs on their front.
        scene = self.scene
        named = {f for f, e in scene.initial.flags | set(scene.goal.flags) if e == o}
        flags = [f for f in _needed_controls(scene, o, self.obj_specs[o]) if f in named]
        if not flags:
            return
        half = self.obj_half[o]
        if o not in self.fixed_objects:
            # A free object carries a dial on top: a power knob, or a twist cap for "open".
            for i, flag in enumerate(flags):
                self.controls[(flag, o)] = add_knob(body, name=next(names), pos=(0.0, 0.05 * i, half[2]),
                                                    bracket=False, entity=o, flag=flag, free=True)  # fmt: skip
            return
        _, yaw, facing = self.fixed_objects[o]
        a = facing - yaw  # the room-facing direction in the object's frame
        ca, sa = math.cos(a), math.sin(a)
        reach = abs(ca) * half[0] + abs(sa) * half[1]
        z = float(np.clip(half[2] - CONTROL_BELOW_TOP, -half[2] + CONTROL_MIN_Z, half[2] - 0.05))
        # A tall thing (a floor lamp) has its switch within reach, not at its top.
        z = max(-half[2] + CONTROL_MIN_Z, min(z, CONTROL_MAX_Z - float(body.pos[2])))
        for flag in flags:
            side = 0.25 * (abs(sa) * half[0] + abs(ca) * half[1]) * (1 if flag == "open" else -1)
            px, py = ca * reach - sa * side, sa * reach + ca * side
            if flag == "open":
                self.controls[(flag, o)] = add_drawer(body, name=next(names), front=(px + DRAWER_STANDOFF * ca,
                                                      py + DRAWER_STANDOFF * sa, z), yaw=a, entity=o,
                                                      rgba=_rgba(self.obj_specs[o]))  # fmt: skip
            else:
                self.controls[(flag, o)] = add_knob(body, name=next(names), pos=(px + BRACKET_REACH * ca,
                                                    py + BRACKET_REACH * sa, z), bracket=True, entity=o)  # fmt: skip


def _clamp(value: float, bounds: tuple[float, float]) -> float:
    """``value`` kept within ``bounds`` (min, max)."""
    lo, hi = bounds
    return min(max(value, lo), hi)


def _needed_controls(scene: Scene, entity: str, spec) -> list[str]:
    """The flags an entity needs a control for: those its states name, and its articulation."""
    named = {f for f, e in scene.initial.flags if e == entity} | {f for f, e in scene.goal.flags if e == entity}
    flags = []
    if "open" in named or spec.articulation in ("door", "drawer", "lid"):
        flags.append("open")
    if "on" in named or spec.articulation in ("knob", "switch", "lever") or spec.attributes.get("heater"):
        flags.append("on")
    return flags


def _is_open_bin(spec) -> bool:
    """Whether a location's spec is built as an open-topped bin (no cavity, no drawer)."""
    return spec.kind == "container" and not _is_drawer(spec) and not spec.attributes.get("cavity_m")


def _hand_room(tallest: float) -> float:
    """Room a hand hanging from above needs over a shelf whose tallest thing is ``tallest``, metres."""
    from cando_sim.physics.workspace import hanging_room  # the workspace imports this module

    return hanging_room(tallest)


def _support_height(spec) -> float:
    """Height of a fixture's support face, metres: its ``support_height_m`` (a seat's), else its top
    (a wall-mounted one's above its ``mount_height_m``). Never lowered: a place too high for the
    robot is its ``out_of_reach`` (:mod:`.limits`)."""
    top = float(spec.attributes.get("support_height_m", 2 * _half(spec)[2]))
    return top + _mount_base(spec)


def _mount_base(spec) -> float:
    """Height of a wall-mounted cupboard's bottom above the floor (0 for what stands on it), metres."""
    return float(spec.attributes.get("mount_height_m", 0.0)) if spec.attributes.get("mounted") else 0.0


def _front_opening(spec):
    """A fixture that opens at its front, built as a cavity (:func:`_build_cavity`).

    A wall-mounted cupboard (a container with ``mount_height_m``) is a cavity whose top is its
    mount height plus its height. A container whose catalogue articulation is a ``door`` (a
    fridge, a cupboard, a pantry) opens at its front as a real one does, not at its top: a
    cavity as big as its inside, behind a door (:func:`.add_door`). So does an appliance with
    a door whose catalogue gives its ``cavity_m`` (a microwave, a toaster oven, a washing machine). Others
    are as the catalogue builds them.
    """
    attrs = spec.attributes
    # A drawer's mount height lifts its carcass (a desk's drawer under its top), not a cupboard's.
    mounted = spec.kind == "container" and attrs.get("mount_height_m") is not None and not _is_drawer(spec)
    # An appliance opens at its front only where the catalogue sizes its cavity (a microwave,
    # a toaster oven, a washing machine; not an oven, whose door drops down).
    door = spec.articulation == "door" and (
        spec.kind == "container" or (spec.kind == "appliance" and attrs.get("cavity_m") is not None)
    )
    if not (mounted or door) or (attrs.get("cavity_m") and not door):
        return spec
    ex = spec.extents
    inner = [max(ex[0] - 2 * CAVITY_WALL, 0.05), max(ex[1] - 2 * CAVITY_WALL, 0.05), max(ex[2] - 2 * CAVITY_WALL, 0.05)]
    # A cavity the catalogue does not size (or lets grow) fills its fixture, however wide the
    # contents make it.
    whole = not attrs.get("cavity_m") or bool(attrs.get("cavity_grows"))
    more = {"cavity_m": attrs.get("cavity_m") or inner, "mounted": mounted, "whole": whole}
    return dataclasses.replace(spec, attributes={**attrs, **more})


def _enclosed(spec) -> bool:
    """Whether a shelving piece's support is below its top, between its sides (a bookcase's middle board)."""
    return _form(spec) == "shelving" and shelf_ceiling(_support_height(spec), 2 * _half(spec)[2]) is not None


def _form(spec) -> str:
    """A surface's furniture form (:data:`.furniture.FORMS`): its catalogue ``form``, else a block."""
    return str(spec.attributes.get("form", "block"))


def _control_height(spec, kind: str) -> float | None:
    """Height of the controls on a fixture's front face, metres; None where there is no face."""
    if kind in ("room", "user") or 2 * _half(spec)[2] < PATCH_HEIGHT:
        return None
    height = _support_height(spec)
    if spec.attributes.get("mounted"):
        # A wall cupboard's mouth fills its front: its latch is on the panel just below it.
        return max(CONTROL_MIN_Z, float(spec.attributes["mount_height_m"]) - CONTROL_BELOW_MOUNT)
    if spec.attributes.get("cavity_m"):
        return height  # on top
    if kind == "container":
        return max(CONTROL_MIN_Z, open_bin_floor_z(height, spec.attributes.get("basin_m")) - CONTROL_BELOW_BIN_FLOOR)
    return max(CONTROL_MIN_Z, height - CONTROL_BELOW_TOP)


def _is_level(scene: Scene, obj: str, loc: str) -> bool:
    """Whether a liquid is modelled as a level attribute rather than as a solid body.

    A spill to wipe (the goal drops it) and a liquid inside a portable container (water in
    a kettle, poured out) are levels. A liquid the goal moves elsewhere (milk handed to the
    user) is a carton or bottle: a solid object the robot picks up.
    """
    return obj in scene.spills and (scene.goal.location_of(obj) is None or loc in scene.portable)


def _region_from_local(placement: Placement, local_center, half, yaw_offset: float = 0.0) -> Region:
    world = placement.to_world(np.array(local_center, dtype=float))
    return Region(center=tuple(float(v) for v in world), half=half, yaw=placement.yaw + yaw_offset)


def _build_fixture(
    frame, loc: str, spec, kind: str, placement: Placement, fp: Footprint, tallest: float = 0.0
) -> Place:
    """A fixed location: a surface, an open container, a floor patch, or the user.

    ``tallest``: the height of the tallest thing it holds at the start or the goal, metres.
    """
    rgba = _rgba(spec)
    depth, width = fp.depth, fp.width
    if spec.attributes.get("magnetic"):
        return _build_magnetic_strip(frame, loc, spec, kind, placement, fp)
    if kind == "surface" and spec.attributes.get("mount_height_m") is not None:
        return _build_wall_ledge(frame, loc, spec, kind, placement, fp)
    if kind == "room" or 2 * _half(spec)[2] < PATCH_HEIGHT:
        g = frame.add("geom", name=f"{frame.name}_patch", type="box", size=(depth / 2, width / 2,
                      PATCH_THICKNESS / 2), pos=(0, 0, PATCH_THICKNESS / 2), rgba=rgba)  # fmt: skip
        top = PATCH_THICKNESS
        strip = depth - PATCH_INSET
        region = _region_from_local(placement, (depth / 2 - strip / 2, 0, top),
                                    (strip / 2, width / 2 - PATCH_INSET, PATCH_HEADROOM))  # fmt: skip
        face = _region_from_local(placement, (0, 0, top), (depth / 2, width / 2, PATCH_HEADROOM))
        return Place(loc, kind, region, placement, support_geoms=[g], face=face)
    if kind == "user":
        # A person standing behind a small hand-over table; things "given" rest on it.
        person_x = -depth / 2 + USER_ROOM / 2
        frame.add("geom", name=f"{frame.name}_torso", type="capsule", size=(0.17, 0.45), pos=(person_x, 0, 0.9),
                  rgba=rgba, contype=0, conaffinity=0)  # fmt: skip
        frame.add("geom", name=f"{frame.name}_head", type="sphere", size=(0.11,), pos=(person_x, 0, 1.62),
                  rgba=(0.93, 0.78, 0.66, 1), contype=0, conaffinity=0)  # fmt: skip
        h = HANDOVER_DEPTH / 2
        g = frame.add("geom", name=f"{frame.name}_handover", type="box",
                      size=(h, width / 2, HANDOVER_HEIGHT / 2), pos=(depth / 2 - h, 0, HANDOVER_HEIGHT / 2),
                      rgba=(0.80, 0.82, 0.86, 1))  # fmt: skip
        region = _region_from_local(placement, (depth / 2 - h, 0, HANDOVER_HEIGHT),
                                    (h - HANDOVER_INSET, width / 2 - HANDOVER_INSET, HANDOVER_HEADROOM))  # fmt: skip
        face = _region_from_local(placement, (depth / 2 - h, 0, HANDOVER_HEIGHT), (h, width / 2, HANDOVER_HEADROOM))
        return Place(loc, kind, region, placement, support_geoms=[g], face=face)
    if kind == "container" and _is_drawer(spec):
        return _build_drawer(frame, loc, spec, kind, placement, fp)
    if kind == "container" and not spec.attributes.get("cavity_m"):
        # An open-topped bin: a floor and four low walls, contents rest inside on its floor.
        height = float(_half(spec)[2] * 2)
        floor_z = open_bin_floor_z(height, spec.attributes.get("basin_m"))
        wall, rim = BIN_WALL, max(height - floor_z, 2 * BIN_FLOOR_HALF)  # the walls rise from the floor to the rim
        frame.add("geom", name=f"{frame.name}_body", type="box", size=(depth / 2, width / 2, floor_z / 2),
                  pos=(0, 0, floor_z / 2), rgba=rgba)  # fmt: skip
        g = frame.add("geom", name=f"{frame.name}_floor", type="box", size=(depth / 2, width / 2, BIN_FLOOR_HALF),
                      pos=(0, 0, floor_z), rgba=rgba)  # fmt: skip
        sides = ((depth / 2, 0, wall, width / 2), (-depth / 2, 0, wall, width / 2),
                 (0, width / 2, depth / 2, wall), (0, -width / 2, depth / 2, wall))  # fmt: skip
        for k, (x, y, sx, sy) in enumerate(sides):
            frame.add("geom", name=f"{frame.name}_wall{k}", type="box", size=(sx, sy, rim / 2),
                      pos=(x, y, floor_z + rim / 2), rgba=rgba)  # fmt: skip
        top = floor_z + BIN_FLOOR_HALF
        # The region is the whole inside: a thing too big for the bin does not fit, and the
        # put chooses where the open jaws still clear the walls (or lets go above them).
        inset = wall + BIN_INSET
        region = _region_from_local(placement, (0, 0, top), (depth / 2 - inset, width / 2 - inset, BIN_HEADROOM))
        # The judge's face is the inside of the walls, from the floor's top to the rim.
        face = _region_from_local(placement, (0, 0, top), (depth / 2 - wall, width / 2 - wall, rim - BIN_FLOOR_HALF))
        # Contents start where the open jaws fit beside them.
        return Place(loc, kind, region, placement, support_geoms=[g], rim_z=floor_z + rim,
                     start_inset=JAW_CLEARANCE - BIN_INSET, rule="container", face=face)  # fmt: skip
    # Surfaces and appliances: a solid block whose top holds the contents (a sofa's or a
    # chair's at its seat height).
    height = _support_height(spec)
    attrs = spec.attributes
    if attrs.get("cavity_m"):
        return _build_cavity(frame, loc, spec, kind, placement, fp, height)
    # A tilted board and a shelf under a counter stand on a block; other pieces are built from
    # their parts (:mod:`.furniture`), and their contents keep off a backrest and arms.
    form = "block" if attrs.get("tilt_deg") or attrs.get("clearance_m") else _form(spec)
    full = 2 * _half(spec)[2]
    # A bookcase's board above its contents is set for the tallest of them and the hand over it,
    # as adjustable shelves are (at least its cited pitch). A fridge's shelves are spaced for
    # their contents and a hand's room over them (SHELF_ITEM_ROOM), not for this robot's hand.
    headroom = max(SHELF_PITCH, _hand_room(tallest) + BOARD_THICKNESS)
    supports = build_piece(frame, form, depth=depth, width=width, height=height, full_height=full, rgba=rgba,
                           friction=spec.material.friction, headroom=headroom)  # fmt: skip
    ceiling = shelf_ceiling(height, full, headroom) if form == "shelving" else None
    g, spare = supports[0], margins(form, enclosed=ceiling is not None)
    reach = min(REACH_DEPTH, depth - spare.back)
    top = height
    face_z = height  # the support face's height at its centre
    if attrs.get("tilt_deg"):
        # A tilted board on the block, rising away from the robot: round things roll off it.
        tilt = math.radians(float(attrs["tilt_deg"]))
        g = frame.add("geom", name=f"{frame.name}_board", type="box", size=(depth / 2 / math.cos(tilt), width / 2,
                      TILT_BOARD_HALF), pos=(0, 0, height + depth / 2 * math.tan(tilt)), euler=(0, tilt, 0),
                      rgba=rgba, friction=tuple(spec.material.friction))  # fmt: skip
        supports = [g]
        # The support height where the region's middle lies on the board.
        top = height + (depth / 2 - (depth / 2 - reach / 2)) * math.tan(tilt) + TILT_BOARD_HALF / math.cos(tilt)
        face_z = height + depth / 2 * math.tan(tilt) + TILT_BOARD_HALF / math.cos(tilt)
    if attrs.get("clearance_m"):
        # A shelf under a counter: the counter top is a ceiling CLEARANCE above the shelf.
        clearance = float(attrs["clearance_m"])
        frame.add("geom", name=f"{frame.name}_over", type="box", size=(depth / 2, width / 2, CEILING_SLAB / 2),
                  pos=(0, 0, height + clearance + CEILING_SLAB / 2), rgba=rgba)  # fmt: skip
        ceiling = height + clearance
    room = SURFACE_HEADROOM if ceiling is None else ceiling - top
    region = _region_from_local(placement, (depth / 2 - reach / 2, 0, top),
                                (reach / 2 - SURFACE_INSET_AWAY, width / 2 - SURFACE_INSET_ALONG - spare.side,
                                 room))  # fmt: skip
    # The judge's face is the whole piece: a thing left on a sofa's arm is on the sofa.
    face = _region_from_local(placement, (0, 0, face_z), (depth / 2, width / 2, room))
    return Place(loc, kind, region, placement, support_geoms=supports, ceiling_z=ceiling, face=face)


def _raised(place: Place, dz: float) -> Place:
    """``place`` as built in a frame ``dz`` above its placement (a fixture on its stand):
    its region, face and the heights it keeps in world coordinates, raised by ``dz``."""
    if not dz:
        return place

    def up(region: Region | None) -> Region | None:
        if region is None:
            return None
        return dataclasses.replace(region, center=(*region.center[:2], region.center[2] + dz))

    def plus(z: float | None) -> float | None:
        return None if z is None else z + dz

    return dataclasses.replace(place, region=up(place.region), face=up(place.face), rim_z=plus(place.rim_z),
                               ceiling_z=plus(place.ceiling_z), release_z=plus(place.release_z))  # fmt: skip


def _is_bin(place: Place | None) -> bool:
    """Whether a place is an open-topped bin as built (walls round a floor, not a prop or a drawer)."""
    return place is not None and place.kind == "container" and place.rim_z is not None and place.body is None \
        and place.slide is None and place.ceiling_z is None  # fmt: skip


def _is_drawer(spec) -> bool:
    """Whether a location is a drawer on slides (:mod:`.drawers`): a container whose
    catalogue articulation is a drawer (not an appliance's cavity)."""
    return spec.kind == "container" and spec.articulation == "drawer" and not spec.attributes.get("cavity_m")


def _build_drawer(frame, loc: str, spec, kind: str, placement: Placement, fp: Footprint) -> Place:
    """A drawer on slides in its carcass (:mod:`.drawers`); its contents start in it, along its front."""
    build = build_drawer(frame, entity=loc, depth=fp.depth, width=fp.width, height=2 * _half(spec)[2],
                         rgba=_rgba(spec), mount=float(spec.attributes.get("mount_height_m", 0.0)))  # fmt: skip
    cx, half_x, half_y = region_bounds(build)
    top = build.support_z
    region = _region_from_local(placement, (cx, 0, top), (half_x, half_y, BIN_HEADROOM))
    x_back, x_front, inner_y = build.inner
    face = _region_from_local(placement, ((x_back + x_front) / 2, 0, top),
                              ((x_front - x_back) / 2, inner_y, build.rim_z - top))  # fmt: skip
    return Place(loc, kind, region, placement, support_geoms=[build.floor], rim_z=build.rim_z,
                 start_inset=JAW_CLEARANCE - BIN_INSET, rule="container", face=face, slide=build.control)  # fmt: skip


def _build_wall_ledge(frame, loc: str, spec, kind: str, placement: Placement, fp: Footprint) -> Place:
    """A wall-mounted surface (a towel hook, a wall shelf): its piece at ``mount_height_m`` on a wall panel.

    The piece's bottom is at the mount height and its top, the support face, its own height
    above that: a towel hook's is at 1.66 m, never lowered (a robot that cannot reach it
    fails there as ``out_of_reach``). The panel behind it stands on the floor, as a wall would.
    """
    mount, height = float(spec.attributes["mount_height_m"]), 2 * _half(spec)[2]
    depth, width = fp.depth, fp.width
    top = mount + height
    panel_half_z = (top + STRIP_PANEL_ABOVE) / 2
    back = -depth / 2
    frame.add("geom", name=f"{frame.name}_panel", type="box", size=(STRIP_PANEL_HALF, width / 2, panel_half_z),
              pos=(back - STRIP_PANEL_HALF, 0, panel_half_z), rgba=WALL_RGBA)  # fmt: skip
    g = frame.add("geom", name=f"{frame.name}_ledge", type="box", size=(depth / 2, width / 2, height / 2),
                  pos=(0, 0, mount + height / 2), rgba=_rgba(spec), friction=tuple(spec.material.friction))  # fmt: skip
    reach = min(REACH_DEPTH, depth)
    region = _region_from_local(placement, (depth / 2 - reach / 2, 0, top),
                                (max(reach / 2 - SURFACE_INSET_AWAY, 0.0), max(width / 2 - SURFACE_INSET_ALONG, 0.0),
                                 SURFACE_HEADROOM))  # fmt: skip
    face = _region_from_local(placement, (0, 0, top), (depth / 2, width / 2, SURFACE_HEADROOM))
    return Place(loc, kind, region, placement, support_geoms=[g], face=face)


def _build_magnetic_strip(frame, loc: str, spec, kind: str, placement: Placement, fp: Footprint) -> Place:
    """A magnetic strip: a steel bar on a wall panel at ``mount_height_m``.

    The bar is too thin to put things on. A put lets go just in front of its face: iron and
    steel things are pulled against the face (:func:`magnet_forces`) and hang there by
    friction; anything else drops.
    """
    mount = float(spec.attributes.get("mount_height_m", STRIP_MOUNT_Z))
    length = min(float(spec.size[0]), fp.width - 0.06)
    back = -fp.depth / 2
    panel_half_z = (mount + STRIP_PANEL_ABOVE) / 2
    frame.add("geom", name=f"{frame.name}_panel", type="box", size=(STRIP_PANEL_HALF, fp.width / 2, panel_half_z),
              pos=(back + STRIP_PANEL_HALF, 0, panel_half_z), rgba=WALL_RGBA)  # fmt: skip
    bar_x = back + 2 * STRIP_PANEL_HALF + STRIP_HALF[0]  # on the panel's front face
    bar = frame.add("geom", name=f"{frame.name}_bar", type="box", size=(STRIP_HALF[0], length / 2, STRIP_HALF[2]),
                    pos=(bar_x, 0, mount), rgba=_rgba(spec), friction=tuple(spec.material.friction))  # fmt: skip
    face = bar_x + STRIP_HALF[0]
    # Things hang against the face, their centres within a few centimetres of it.
    region = _region_from_local(placement, (face + 0.02, 0, mount - 0.15), (0.03, length / 2, 0.25))
    # Its face is reported at the bar's bottom, where things hang from.
    face = dataclasses.replace(region, center=(*region.center[:2], mount - STRIP_HALF[2]))
    return Place(loc, kind, region, placement, support_geoms=[bar], release_z=mount - STRIP_HALF[2],
                 magnet=(bar, length), rule="hanging", face=face)  # fmt: skip


def magnet_forces(world, physics) -> None:
    """Sets the pull of every magnetic strip on the magnetic objects near it (``xfrc_applied``).

    A magnetic object (its ``magnetic`` attribute, or iron or steel by default) in front of
    a strip's bar, its surface within :data:`MAGNET_RANGE` of the face and level with the
    bar, is pulled flat against the face with :data:`MAGNET_PULL` times its weight.
    """
    d = physics.data
    for place in world.places.values():
        if place.magnet is None:
            continue
        bar, length = place.magnet
        b = physics.bind(bar)
        rot = np.array(b.xmat).reshape(3, 3)
        centre, normal = np.array(b.xpos), rot[:, 0]  # the face looks along the bar's +x
        for o, body in world.objects.items():
            spec = world.object_specs[o]
            if not spec.attributes.get("magnetic", spec.material.name in MAGNETIC_MATERIALS):
                continue
            ob = physics.bind(body)
            if ob.jntnum == 0:
                continue
            local = rot.T @ (np.array(ob.xpos) - centre)
            reach = max(spec.extents) / 2
            # How far the thing extends towards the face, as it is turned now.
            depth = float(np.abs(np.array(ob.xmat).reshape(3, 3).T @ normal) @ (np.asarray(spec.extents) / 2))
            gap = local[0] - STRIP_HALF[0] - depth
            near = -STRIP_HALF[0] < local[0] and gap < MAGNET_RANGE
            level = abs(local[2]) < STRIP_HALF[2] + reach and abs(local[1]) < length / 2 + reach
            pull = -normal * MAGNET_PULL * float(ob.mass) * GRAVITY if near and level else np.zeros(3)
            d.xfrc_applied[ob.element_id, :3] = pull


def _build_cavity(frame, loc: str, spec, kind: str, placement: Placement, fp: Footprint, height: float) -> Place:
    """A cavity open at the front: an appliance's (a toaster oven) or a wall-mounted cupboard's."""
    rgba = _rgba(spec)
    depth, width = fp.depth, fp.width
    cx, cy, cz = (float(v) for v in spec.attributes["cavity_m"])
    if spec.attributes.get("whole"):
        cx, cy = depth, width  # a cupboard is all cavity inside its shell, as wide as what it holds
    cx, cy = min(cx, depth - 2 * CAVITY_WALL), min(cy, width - 2 * CAVITY_WALL)
    # The mouth keeps to the hinge side (-y) where the face has room for a control panel beside it.
    panel = _control_panel(spec, width)
    y_lo = -width / 2 + CAVITY_WALL if panel else -cy / 2
    y_hi, mid = y_lo + cy, y_lo + cy / 2
    # The side walls fill the face left and right of the mouth (beside a panel, the panel too).
    right, right_half = (y_hi + width / 2) / 2, (width / 2 - y_hi) / 2
    left, left_half = (y_lo - width / 2) / 2, (y_lo + width / 2) / 2
    floor = max(CAVITY_WALL, height - cz - CAVITY_WALL)
    front = depth / 2  # the cavity opens on the front face, at local +x
    # A wall-mounted cupboard's shell starts at its mount height, a wall panel behind and below it.
    base = _mount_base(spec)
    if base > 0:
        frame.add("geom", name=f"{frame.name}_wall", type="box", size=(CAVITY_WALL / 2, width / 2, height / 2),
                  pos=(-depth / 2 - CAVITY_WALL / 2, 0, height / 2), rgba=WALL_RGBA)  # fmt: skip
    parts = (
        (0, 0, depth / 2, width / 2, (floor - base) / 2, base + (floor - base) / 2),  # below the cavity
        (0, 0, depth / 2, width / 2, CAVITY_WALL / 2, floor + cz + CAVITY_WALL / 2),  # roof
        (-depth / 2 + (depth - cx) / 2, 0, (depth - cx) / 2, width / 2, cz / 2, floor + cz / 2),  # back
        (front - cx / 2, right, cx / 2, right_half, cz / 2, floor + cz / 2),  # sides
        (front - cx / 2, left, cx / 2, left_half, cz / 2, floor + cz / 2),
    )
    geoms = [frame.add("geom", name=f"{frame.name}_shell{k}", type="box", size=(sx, sy, sz), pos=(x, y, z), rgba=rgba)
             for k, (x, y, sx, sy, sz, z) in enumerate(parts)]  # fmt: skip
    region = _region_from_local(
        placement, (front - cx / 2, mid, floor), (cx / 2 - CAVITY_INSET, cy / 2 - CAVITY_INSET, cz)
    )
    # A cavity is a container whose walls reach its roof: what is in it is under the roof.
    face = _region_from_local(placement, (front - cx / 2, mid, floor), (cx / 2, cy / 2, cz))
    # Contents start a jaw's width off the side walls, as in a bin: the hand reaches in between them.
    return Place(loc, kind, region, placement, support_geoms=[geoms[0]], ceiling_z=floor + cz, rim_z=floor + cz,
                 start_inset=JAW_CLEARANCE - CAVITY_INSET, rule="container", face=face)  # fmt: skip


def _control_panel(spec, width: float) -> float:
    """Width of the control panel beside a cavity's mouth on a face ``width`` wide (its dials and
    the door's latch side, as on a microwave), metres; 0 where the dials go on top instead.

    An appliance has one where its face leaves CONTROL_PANEL_MIN beside the catalogue's cavity;
    a cupboard, and a cavity that fills its fixture (``whole``), do not.
    """
    attrs = spec.attributes
    if spec.kind != "appliance" or not attrs.get("cavity_m") or attrs.get("whole") or attrs.get("mounted"):
        return 0.0
    panel = width - float(attrs["cavity_m"][1]) - 2 * CAVITY_WALL
    return panel if panel >= CONTROL_PANEL_MIN - 1e-9 else 0.0  # 1e-9: the catalogue's centimetres in binary


def _build_prop(root, loc: str, spec, placement: Placement, stand_height: float) -> Place:
    """A portable location (plate, bowl, basket): a free body on its stand."""
    half = _half(spec)
    wb = root.worldbody
    x, y = placement.center
    body = wb.add("body", name=f"prop_{loc.replace(' ', '_')}", pos=(x, y, stand_height + DROP_HEIGHT),
                  euler=(0, 0, placement.yaw))  # fmt: skip
    body.add("freejoint")
    rgba = _rgba(spec)
    base_t = PROP_BASE_THICKNESS
    # Walls stop short of the fingers' length, so the hand reaches the bottom past them.
    rim_h = min(max(0.0, 2 * half[2] - base_t), PROP_MAX_RIM)
    walls = 0 if rim_h <= PROP_MIN_RIM else 4 if spec.shape == "box" else 8
    # The catalogue's mass where it gives one (a cast-iron pan is heavy), spread over base and walls.
    # A round prop whose catalogue entry gives a base smaller than its top (a frying pan) has
    # walls that lean out: the top is its rated size, the floor the base's.
    base_r = half[0]
    flare = 0.0
    if spec.shape != "box" and spec.attributes.get("base_diameter_m") and rim_h > PROP_MIN_RIM:
        base_r = min(half[0], float(spec.attributes["base_diameter_m"]) / 2)
        flare = (half[0] - base_r) / rim_h
    base_mass, wall_mass = PROP_BASE_MASS, PROP_WALL_MASS
    if spec.mass is not None:
        share = PROP_WALL_SHARE if walls else 0.0
        base_mass = max(float(spec.mass) * (1 - share), MIN_MASS_KG)
        wall_mass = float(spec.mass) * share / walls if walls else 0.0
    base = body.add("geom", name=f"{body.name}_base", type="box" if spec.shape == "box" else "cylinder",
                    size=(half[0], half[1], base_t / 2) if spec.shape == "box" else (base_r, base_t / 2),
                    pos=(0, 0, base_t / 2), rgba=rgba, mass=base_mass)  # fmt: skip
    if rim_h > PROP_MIN_RIM and spec.shape == "box":
        # A box, tray or crate: four straight walls.
        t = PROP_WALL
        for k, (px, py, sx, sy) in enumerate(
            (
                (half[0] - t, 0, t, half[1]),
                (-half[0] + t, 0, t, half[1]),
                (0, half[1] - t, half[0], t),
                (0, -half[1] + t, half[0], t),
            )
        ):
            body.add("geom", name=f"{body.name}_rim{k}", type="box", size=(sx, sy, rim_h / 2),
                     pos=(px, py, base_t + rim_h / 2), rgba=rgba, mass=wall_mass)  # fmt: skip
    elif rim_h > PROP_MIN_RIM:
        # Low walls around the base make bowls and baskets hold their contents. A pan's lean out
        # from a smaller base (catalogue base_diameter_m) to its rated top: each stave is tilted
        # about its own tangent by the flare, its middle midway out.
        n = walls
        lean = math.atan(flare) if flare else 0.0
        r = base_r + flare * rim_h / 2
        for k in range(n):
            a = 2 * math.pi * k / n
            body.add("geom", name=f"{body.name}_rim{k}", type="box",
                     size=(PROP_WALL, r * math.sin(math.pi / n) + 0.004, rim_h / 2 / math.cos(lean)),
                     pos=(r * math.cos(a), r * math.sin(a), base_t + rim_h / 2),
                     quat=_yaw_then_pitch(a, lean), rgba=rgba, mass=wall_mass)  # fmt: skip
    shrink = PROP_REGION_SHRINK
    headroom = max(PROP_MIN_HEADROOM, 2 * half[2])
    region = Region(center=(x, y, stand_height + base_t), half=(half[0] * shrink, half[1] * shrink, headroom),
                    yaw=placement.yaw)  # fmt: skip
    # The judge's floor: a flared pan's is its base; its face widens with height (Face.flare).
    floor = (base_r, base_r) if flare else (half[0], half[1])
    # The judge's face is the inside of the walls (the whole base of a plate); it moves with the prop.
    wall = 2 * PROP_WALL if spec.shape == "box" else PROP_WALL
    walled = rim_h >= WALLED_RIM
    inner = (floor[0] - wall, floor[1] - wall) if rim_h > PROP_MIN_RIM else (half[0], half[1])
    face = Region(center=region.center, half=(*inner, headroom), yaw=placement.yaw)
    # For a prop, rim_z is relative to its body origin: the prop moves.
    load = spec.attributes.get("max_load_kg")
    return Place(loc, "prop", region, placement, body=body, support_geoms=[base], rim_z=base_t + max(rim_h, 0.0),
                 round=spec.shape != "box", max_load_kg=None if load is None else float(load),
                 rule="container" if walled else "surface", face=face, flare=flare)  # fmt: skip


def _yaw_then_pitch(yaw: float, pitch: float) -> tuple[float, float, float, float]:
    """The quaternion (w, x, y, z) of a turn by ``yaw`` about z, then by ``pitch`` about the new y."""
    cy, sy, cp, sp = math.cos(yaw / 2), math.sin(yaw / 2), math.cos(pitch / 2), math.sin(pitch / 2)
    return (cy * cp, -sy * sp, cy * sp, sy * cp)


def _build_shelves(
    frame, parent: str, spec, locs: list[str], specs: dict, placement: Placement, fp: Footprint, tallest: float = 0.0
):
    """A shelf fixture (a fridge with its floors as locations): open at the front, shelves inside.

    Returns its places (each shelf's, and the fixture's own) and its height, metres.

    Level 1 is the top shelf, as the release counts; ``left``/``right`` split it into columns.
    Shelves are spaced for the tallest thing on them plus the hand that reaches over it.
    """
    rgba = _rgba(spec)
    depth, width = fp.depth, fp.width
    levels = max([SHELF_MIN_LEVELS] + [specs[x].shelf.level for x in locs if specs[x].shelf.level is not None])

    def level_of(loc: str) -> int:
        shelf = specs[loc].shelf
        if shelf.level is not None:
            return shelf.level
        return levels if shelf.position == "bottom" else 1 if shelf.position == "top" else (levels + 1) // 2

    spacing = float(np.clip(tallest + SHELF_ITEM_ROOM, SHELF_SPACING, SHELF_MAX_SPACING))
    height = SHELF_BOTTOM + spacing * levels + SHELF_ROOF_ROOM
    wall, board = SHELF_WALL, SHELF_BOARD_HALF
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
                                size=(depth / 2 - wall, width / 2 - 2 * wall, board), pos=(0, 0, z),
                                rgba=(0.92, 0.95, 0.97, 1))  # fmt: skip
    inner = width / 2 - 2 * wall
    for loc in locs:
        lvl = level_of(loc)
        side = specs[loc].shelf.side
        # Seen from the robot (facing the fixture), "left" is the place's +y side.
        if side in ("left", "right"):
            cy, half_w = (inner / 2 if side == "left" else -inner / 2), inner / 2 - SHELF_SIDE_INSET
        else:
            cy, half_w = 0.0, inner - SHELF_SIDE_INSET
        z = SHELF_BOTTOM + spacing * (levels - lvl) + board  # the board's top
        # The strip stops short of the board's front edge, so nothing starts on the brink.
        reach = min(REACH_DEPTH, depth - 4 * wall)
        region = _region_from_local(placement, (depth / 2 - 2 * wall - reach / 2, cy, z),
                                    (reach / 2, half_w, spacing - SHELF_HEADROOM_GAP))  # fmt: skip
        # Under the board above, or under the roof.
        ceiling = z - board + spacing - board if lvl > 1 else height - 2 * wall
        face = _region_from_local(placement, (0, cy, z), (depth / 2 - wall, half_w, spacing - SHELF_HEADROOM_GAP))
        out[loc] = Place(loc, "shelf", region, placement, support_geoms=[boards[lvl]], parent=parent,
                         ceiling_z=ceiling, face=face)  # fmt: skip
    if parent not in out:
        # The fixture itself, as a location, holds what stands on its bottom shelf.
        bottom = out[locs[0]].region
        out[parent] = Place(parent, "container", bottom, placement, support_geoms=[boards[levels]],
                            face=_region_from_local(placement, (0, 0, SHELF_BOTTOM + board),
                                                    (depth / 2 - wall, inner - SHELF_SIDE_INSET,
                                                     spacing - SHELF_HEADROOM_GAP)))  # fmt: skip
    return out, height
