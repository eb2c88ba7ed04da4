"""Liquids: a volume with a level surface in its vessel, spheres once it runs out, pieces when spilt.

Every liquid that can pour is one :class:`Liquid`:

* **In its source** (the vessel or prop that holds it at the start) it is a volume, not
  spheres. A vessel is hollow: a base and walls, open at the top (:func:`is_vessel`: a
  catalogue prop used as an object, a cup or a kettle, and anything the catalogue marks
  ``fill`` or ``vessel``), built by :func:`add_vessel`. Which vessels start filled, and with
  what, is catalogue data (``fill: water``; ``fill_level`` how full, of the maker's
  ``capacity_l`` where one is rated; ``spout_m`` a spout). A scene's liquid in a portable
  place (a pan of oil) is the same, on the prop's base inside its (flared) walls. The
  liquid's weight is compiled into the source's body (a geom that never collides or shows,
  shaped as the liquid lies), and taken off it as the liquid leaves.
* **Its level surface** is found again after every 20 ms control chunk (:func:`flow`, called
  by the servo): the source's inside is cut into cells (:meth:`Inside.samples`), and the
  liquid fills the lowest of them, as the source is turned now. What stands above the
  source's outlet (:func:`outlet`: the lowest point of its rim, or its spout's end where that
  is lower) runs out at the rate a sharp-crested weir passes over that width of rim
  (``Q = WEIR_CD * 2/3 * w * sqrt(2 g) * h^1.5``, ``h`` the head), or a spout's bore
  (``Q = SPOUT_CD * area * sqrt(2 g h)``). Tilting by a verb, a knock, a fall: any pose does it.
* **What runs out is spheres**, in contact physics from there on. A liquid has N of them
  (:func:`particle_count`: its volume over the volume one sphere of :data:`PARTICLE_RADIUS_M`
  stands for, :data:`PACKING_FRACTION`, at most :data:`MAX_PARTICLES`, past which the spheres
  grow and keep the litres), each carrying 1/N of it. They wait parked, weightless and
  asleep, :data:`PARK_Z` above the world (MuJoCo leaves a sleeping tree out of the step).
  Each time 1/N of the liquid has run out, the next one is launched from the outlet, over
  the rim at a weir's mean speed (2/3 sqrt(2 g h)) or along the spout at a jet's (sqrt(2 g h)),
  plus the source's own velocity there; it is woken and stays awake. It falls, lands and
  settles by contacts and gravity alone: a cup below catches it, a table or the floor does not.
* **A spill on a fixed surface** (``table[coke]``, a floor patch) is not spheres but a
  patch of thin pieces that never collide (:mod:`.spills`), wiped by the tool's *contact
  footprint* (:mod:`.verbs.wiping`).

Why a volume in the source and spheres outside it: spheres resting in a vessel cannot pour
as a liquid does. A layer of them cannot climb a vessel's wall as it tips (no contact between
them pushes up: a straight-walled pan held its oil to 91 degrees, then dumped it), and over
a round rim they leave across as wide a stretch as their size allows (the pan's oil left over
+-6.6 cm of rim and missed the tin). A liquid's surface stays level, and it leaves from the
rim's lowest point in a stream a few millimetres deep: that is what the level volume does.
Resting spheres also cost every step of the episode (cando/134 at rest: 104 against 23 us
a step), for liquids that only lie there until they are poured; parked and asleep, cando/11's
96 spheres step at 28 us against 15 without liquids (42 awake).

Contacts: the spheres have contact parameters of their own (:data:`PARTICLE_FRICTION`,
:data:`PARTICLE_CONDIM`, :data:`PARTICLE_SOLREF`, :data:`PARTICLE_SOLIMP`,
:data:`PARTICLE_DRAG_TIME_S`): low friction and soft, so they slide off a tilted surface,
flow over each other and settle, and a damping on their joints stands in for the liquid's
viscosity (a drop on a table stops instead of rolling forever). They collide with the world,
with objects and with each other (contype bit :data:`PARTICLE_CONTYPE`), not with the robot
(a hand does not push a liquid about).

Reading: :func:`liquid_fractions` says, for every liquid, which fraction of it is in or on
each object or location now: what is left in its source, and where each launched sphere is:
inside an upright vessel's walls (in its own frame), else in or on a place by the judge's
faces (:func:`cando_sim.physics.judge.face_of`), else on the top of a solid object; wiped
pieces belong to the tool that took them up. The names used beside places and objects are
:data:`FLOOR` (on the floor, off every place) and :data:`NOWHERE` (in the air).
"""

from __future__ import annotations

import dataclasses
import math
import weakref

import numpy as np

from cando_sim.physics.dimensions import PROP_BASE_THICKNESS
from cando_sim.physics.mj import mujoco

__all__ = [
    "Liquid",
    "liquid_fractions",
    "particle_count",
    "is_vessel",
    "vessel_inside",
    "add_vessel",
    "add_prop_liquid",
    "add_fills",
    "held_particles",
    "in_source",
    "source_of",
    "emitted",
    "positions",
    "state",
    "flow",
    "reset",
    "LIQUID_DENSITY",
    "PARK_Z",
    "GRAVITY",
    "stream",
    "outlet",
    "Outlet",
    "FLOOR",
    "NOWHERE",
    "PARTICLE_RADIUS_M",
    "FILL_FRACTION",
    "MAX_PARTICLES",
]

#: Radius of one sphere of liquid, metres (a large drop).
PARTICLE_RADIUS_M = 0.008
#: A vessel starts filled to this fraction of its inside, unless its catalogue entry gives
#: a ``fill_level`` of its own (a frying pan holds a shallow layer of oil).
FILL_FRACTION = 0.4
#: Equal spheres pack to about this fraction of the volume they fill (random close packing).
PACKING_FRACTION = 0.6
#: At most this many spheres per liquid: the cost of a liquid grows with its free spheres.
MAX_PARTICLES = 48
#: At least this many, so that a fraction of a small vessel's liquid is still measurable.
MIN_PARTICLES = 6
#: A prop's inside counts walls at least this high, metres (a plate holds a film).
MIN_WALL = 0.01
#: Density of the liquids, kg/m^3 (water; oil and juice are within 10 %).
LIQUID_DENSITY = 1000.0
#: Sliding, torsional and rolling friction: low, a liquid slides over what it wets (read only
#: where PARTICLE_CONDIM gives the contacts friction).
PARTICLE_FRICTION = (0.05, 0.001, 0.0001)
#: Contact dimension: 1, frictionless, as a drop on a wetted surface; the viscous drag
#: (PARTICLE_DRAG_TIME_S) stops a drop instead. 3 (sliding friction) costs the pour 2.3 times
#: as much (benchmarks/liquids.py: 13.9 against 32.7 simulated s per wall s) for the same
#: landing; 4 and 6 (torsion, rolling) would only add rows without a liquid's analogue.
PARTICLE_CONDIM = 1
#: Soft, overdamped contacts (time constant 10 ms, damping ratio 2): the spheres sink a
#: little into each other and land without bouncing off a rim (a liquid does not bounce).
PARTICLE_SOLREF = (0.01, 2.0)
PARTICLE_SOLIMP = (0.9, 0.95, 0.001, 0.5, 2.0)
#: Time constant of each sphere's viscous drag (its slides' damping is its mass over this),
#: seconds: a drop spilled on a table or the floor slides about its speed times this far
#: (under a metre) and stops, whatever the sphere's size; falling a pour's 0.3 m it is
#: slowed by about 10 %. A fixed damping would let a sphere grown to 80 g slide on for a minute.
PARTICLE_DRAG_TIME_S = 1.0
#: Contact priority of the spheres: above every other geom's (0), so that their own friction
#: and softness govern their contacts. Without it MuJoCo takes the larger friction of the
#: two geoms, and oil sticks to a steel pan tipped past 100 degrees.
PARTICLE_PRIORITY = 1
#: Contact bits: spheres collide with the world (bit 1) and each other (this bit), not the robot.
PARTICLE_CONTYPE = 8
PARTICLE_CONAFFINITY = 1 | PARTICLE_CONTYPE
#: A vessel's walls and base are this thick, metres (a ceramic cup's 4-6 mm; steel is thinner).
VESSEL_WALL = 0.005
#: A round vessel's wall is this many flat staves.
VESSEL_STAVES = 10
#: A vessel keeps this share of its catalogue mass in its walls, the rest in its base.
VESSEL_WALL_SHARE = 0.6
#: A sphere on a solid object's top, within its footprint and at most this far above it, is
#: on that object (water on a pot plant's soil), metres.
ON_TOP_HEIGHT = 0.04
#: A sphere rests on a surface when its centre is at most this far above the surface, metres
#: (a few spheres high).
ON_SURFACE_HEIGHT = 0.06
#: A source's inside is cut into SAMPLE_LAYERS layers of SAMPLE_SIDE x SAMPLE_SIDE cells (a
#: round one keeps the cells in its circle), and its rim into RIM_POINTS points: where its
#: liquid's level stands, and where it runs over, are read from them (1,808 cells in a round one).
SAMPLE_LAYERS, SAMPLE_SIDE, RIM_POINTS = 16, 12, 48
#: Discharge coefficients: a sharp-crested weir's (over a rim: Q = CD * 2/3 * w * sqrt(2g) * h^1.5)
#: and a short tube's (a spout: Q = CD * area * sqrt(2 g h)), from any hydraulics text (0.6-0.62).
WEIR_CD, SPOUT_CD = 0.62, 0.6
#: The force that wakes a launched sphere's tree for one chunk, newtons (a billionth of a drop's weight).
WAKE_FORCE = 1e-12
#: A spout rises at this angle from its source's base plane, degrees (a kettle's, a watering can's).
SPOUT_RISE_DEG = 45.0
#: A source upright within this of vertical (cos of the angle) holds its liquid unread.
UPRIGHT_COS = math.cos(math.radians(2.0))
#: The spheres wait this high above the world, this far apart, until they leave their source:
#: out of every camera's view and apart, so they touch nothing (metres).
PARK_Z, PARK_SPACING = 20.0, 0.05
#: Gravity's pull, m/s^2 (MuJoCo's default, which every world keeps).
GRAVITY = 9.81
#: Geom group of a liquid's weight in its source (drawn by no camera: the renders show groups 0-2).
BALLAST_GROUP = 5
#: Names of where spheres can be besides places and objects.
FLOOR, NOWHERE = "floor", "nowhere"
#: A sphere this close to the floor plane (and on no place) lies on the floor, metres.
FLOOR_HEIGHT = 0.03


@dataclasses.dataclass
class Liquid:
    """One liquid as built.

    Attributes:
        name: its id: the scene's object id, or for a catalogue fill ``"<liquid> (<vessel>)"``.
        rgba: its colour (its catalogue spec's).
        start: the place or object holding it at the start (its source).
        radius: the spheres' radius, metres.
        bodies: the spheres' MJCF bodies, parked until they leave the source.
        geoms: the spheres' MJCF geoms.
        scene_object: the scene's object id it is (None for a catalogue fill).
        source: the MJCF body of the vessel or prop that holds it at the start.
        inside: the source's inside, in that body's frame.
        volume: the liquid's volume, cubic metres.
        spout: (reach, height, bore) of the source's spout, metres (None: it pours over its rim).
    """

    name: str
    rgba: tuple
    start: str
    radius: float
    bodies: list = dataclasses.field(default_factory=list)
    geoms: list = dataclasses.field(default_factory=list)
    scene_object: str | None = None
    source: object = None
    inside: Inside | None = None
    volume: float = 0.0
    spout: tuple[float, float, float] | None = None

    @property
    def count(self) -> int:
        return len(self.geoms)

    @property
    def each(self) -> float:
        """The volume one sphere carries out of the source, cubic metres."""
        return self.volume / max(1, self.count)


@dataclasses.dataclass(frozen=True)
class Inside:
    """A vessel's inside in its body frame: ``half`` (x, y) of its inner footprint at its floor
    (a round one's radius twice), the ``floor`` its contents rest on and the ``rim`` height,
    metres; a round inside's wall leans out ``flare`` metres per metre up (a frying pan's)."""

    half: tuple[float, float]
    floor: float
    rim: float
    round: bool
    flare: float = 0.0

    def half_at(self, z: float) -> tuple[float, float]:
        """The inner half widths at height ``z`` (body frame)."""
        grow = self.flare * max(0.0, z - self.floor)
        return (self.half[0] + grow, self.half[1] + grow)

    def volume(self) -> float:
        depth = max(self.rim - self.floor, MIN_WALL)
        a, b = self.half_at(self.floor + depth / 2)  # a frustum's mean section, to first order
        return (math.pi * a * b if self.round else 4 * a * b) * depth

    def capacity(self, radius: float) -> int:
        """How many spheres of ``radius`` the inside holds up to its rim, laid on a square grid
        (a round inside takes pi/4 of its square's): at least one layer, however shallow."""
        a, b = self.half
        d = 2 * radius
        per_layer = max(1, math.floor(2 * a / d)) * max(1, math.floor(2 * b / d))
        if self.round:
            per_layer = max(1, math.floor(per_layer * math.pi / 4))
        return per_layer * max(1, math.floor((self.rim - self.floor) / d))

    def contains(self, local, radius: float) -> bool:
        """Whether a sphere centred at ``local`` (body frame) is inside the walls, below the rim.

        Its centre may lie up to its radius past the inner face: the walls are flat staves, and a
        sphere in the corner between two reaches past the circle they are drawn round (a sphere
        outside a wall is a wall's thickness further out).
        """
        x, y, z = (float(v) for v in local)
        a, b = self.half_at(z)
        a, b = a + radius, b + radius
        if self.round:
            if math.hypot(x / a, y / b) > 1.0:
                return False
        elif abs(x) > a or abs(y) > b:
            return False
        return self.floor - radius <= z <= self.rim + radius

    def samples(self) -> tuple[np.ndarray, np.ndarray]:
        """(points (P, 3), their volumes (P,)): the inside cut into small cells, body frame."""
        depth = max(self.rim - self.floor, MIN_WALL)
        zs = self.floor + (np.arange(SAMPLE_LAYERS) + 0.5) * depth / SAMPLE_LAYERS
        u = (np.arange(SAMPLE_SIDE) + 0.5) / SAMPLE_SIDE * 2 - 1  # cell centres on [-1, 1]
        gx, gy = np.meshgrid(u, u)
        keep = np.hypot(gx, gy) <= 1.0 if self.round else np.ones_like(gx, dtype=bool)
        gx, gy = gx[keep], gy[keep]
        pts, vols = [], []
        for z in zs:
            a, b = self.half_at(float(z))
            cell = 4 * a * b / SAMPLE_SIDE**2 * depth / SAMPLE_LAYERS
            pts.append(np.stack([gx * a, gy * b, np.full(gx.shape, z)], axis=1))
            vols.append(np.full(gx.shape, cell))
        return np.concatenate(pts), np.concatenate(vols)

    def rim_points(self) -> np.ndarray:
        """Points round the inner edge of the rim, body frame, (RIM_POINTS, 3)."""
        a, b = self.half_at(self.rim)
        t = np.linspace(0, 2 * np.pi, RIM_POINTS, endpoint=False)
        if self.round:
            x, y = a * np.cos(t), b * np.sin(t)
        else:  # the rectangle's edge, by the same angles (its corners included)
            c, s = np.cos(t), np.sin(t)
            k = 1.0 / np.maximum(np.abs(c) / a, np.abs(s) / b)
            x, y = k * c, k * s
        return np.stack([x, y, np.full(t.shape, self.rim)], axis=1)


# -- which things hold liquid ----------------------------------------------------------
def is_vessel(spec) -> bool:
    """Whether a thing is built hollow, open at the top, to hold liquid: a catalogue prop
    (a cup, a kettle, a tin) used as an object, or a thing the catalogue marks ``fill`` (it
    starts filled) or ``vessel`` (a pot plant's pot)."""
    attrs = spec.attributes
    return spec.kind == "prop" or bool(attrs.get("fill")) or bool(attrs.get("vessel"))


def vessel_inside(spec) -> Inside:
    """The inside of a vessel built by :func:`add_vessel`, in its body frame (origin at its centre)."""
    ex, ey, ez = (float(v) for v in spec.extents)
    round_ = spec.shape != "box"
    half = (ex / 2 - VESSEL_WALL, ey / 2 - VESSEL_WALL)
    rim = ez / 2
    depth = spec.attributes.get("vessel_depth_m")  # a pot plant's soil lies just under its rim
    floor = -ez / 2 + VESSEL_WALL if depth is None else rim - float(depth)
    return Inside(half=(max(half[0], 0.005), max(half[1], 0.005)), floor=floor, rim=rim, round=round_)


def add_vessel(body, spec, *, name: str, mass: float, friction, hidden_group: int, drawn: bool) -> list:
    """A vessel's collision geometry on ``body``: a base and walls, open at the top.

    Returns the geoms. ``drawn``: the walls are what is seen (else a look of their own is).
    """
    inside = vessel_inside(spec)
    ex, ey, ez = (float(v) for v in spec.extents)
    walls = 4 if not inside.round else VESSEL_STAVES
    wall_mass = mass * VESSEL_WALL_SHARE / walls
    kw = dict(friction=tuple(friction), condim=4, rgba=tuple(float(c) for c in spec.rgba))
    if not drawn:
        kw["group"] = hidden_group
    base_h = inside.floor + ez / 2  # the base reaches up to the inside's floor
    # The walls stand on the base, from its top to the rim: only the base meets a flat support.
    # Walls down to the support would add each stave's corners to the contacts of every step
    # (44 contacts for a cup on a table instead of 4).
    wall_h, wall_z = ez - base_h, base_h / 2
    geoms = []
    if inside.round:
        geoms.append(body.add("geom", name=f"{name}_base", type="cylinder", size=(ex / 2, base_h / 2),
                              pos=(0, 0, -ez / 2 + base_h / 2), mass=mass * (1 - VESSEL_WALL_SHARE), **kw))  # fmt: skip
        r = ex / 2 - VESSEL_WALL / 2
        for k in range(walls):
            a = 2 * math.pi * k / walls
            geoms.append(body.add("geom", name=f"{name}_wall{k}", type="box",
                                  size=(VESSEL_WALL / 2, r * math.tan(math.pi / walls) + 0.001, wall_h / 2),
                                  pos=(r * math.cos(a), r * math.sin(a), wall_z), euler=(0, 0, a), mass=wall_mass,
                                  **kw))  # fmt: skip
    else:
        geoms.append(body.add("geom", name=f"{name}_base", type="box", size=(ex / 2, ey / 2, base_h / 2),
                              pos=(0, 0, -ez / 2 + base_h / 2), mass=mass * (1 - VESSEL_WALL_SHARE), **kw))  # fmt: skip
        t = VESSEL_WALL / 2
        for k, (px, py, sx, sy) in enumerate(
            (
                (ex / 2 - t, 0, t, ey / 2),
                (-ex / 2 + t, 0, t, ey / 2),
                (0, ey / 2 - t, ex / 2, t),
                (0, -ey / 2 + t, ex / 2, t),
            )
        ):
            geoms.append(body.add("geom", name=f"{name}_wall{k}", type="box", size=(sx, sy, wall_h / 2),
                                  pos=(px, py, wall_z), mass=wall_mass, **kw))  # fmt: skip
    return geoms


# -- sizes ----------------------------------------------------------------------------
def particle_count(volume_m3: float, fill: float = FILL_FRACTION) -> tuple[int, float]:
    """(N, radius) for a vessel of ``volume_m3`` filled to ``fill`` (see the module docstring)."""
    liquid = volume_m3 * fill * PACKING_FRACTION  # the spheres' own volume
    one = 4 / 3 * math.pi * PARTICLE_RADIUS_M**3
    n = max(MIN_PARTICLES, math.ceil(liquid / one))
    if n <= MAX_PARTICLES:
        return n, PARTICLE_RADIUS_M
    # The cap binds: as many litres in larger spheres.
    return MAX_PARTICLES, (liquid / (MAX_PARTICLES * 4 / 3 * math.pi)) ** (1 / 3)


# -- building -------------------------------------------------------------------------
def _sphere(root, name: str, k: int, radius: float, mass: float, rgba, pos):
    # Parked, weightless (gravcomp 1), until the liquid runs out of its source (see flow).
    body = root.worldbody.add("body", name=f"{name}_p{k}", pos=tuple(float(v) for v in pos), gravcomp=1)
    # A drop translates and never turns (a liquid has no spin to keep): three slides, not a
    # free joint, so each sphere costs the solver three degrees of freedom, not six. Their
    # damping is the drop's viscous drag (PARTICLE_DRAG_TIME_S).
    damping = mass / PARTICLE_DRAG_TIME_S
    for axis, a in zip("xyz", ((1, 0, 0), (0, 1, 0), (0, 0, 1)), strict=True):
        body.add("joint", name=f"{name}_p{k}_{axis}", type="slide", axis=a, damping=damping)
    geom = body.add(
        "geom", name=f"{name}_p{k}_geom", type="sphere", size=(radius,), rgba=rgba, mass=mass,
        friction=PARTICLE_FRICTION, condim=PARTICLE_CONDIM, solref=PARTICLE_SOLREF, solimp=PARTICLE_SOLIMP,
        contype=PARTICLE_CONTYPE, conaffinity=PARTICLE_CONAFFINITY, priority=PARTICLE_PRIORITY,
    )  # fmt: skip
    return body, geom


def _fill(root, name: str, rgba, inside: Inside, source, level: float, scene_object, start, spout=None) -> Liquid:
    volume = inside.volume() * level
    n, radius = particle_count(inside.volume(), level)
    radius = min(radius, 0.9 * min(inside.half))  # a sphere fits the vessel's mouth
    liquid = Liquid(name, rgba, start, radius, scene_object=scene_object, source=source,
                    inside=inside, volume=volume, spout=spout)  # fmt: skip
    mass = LIQUID_DENSITY * volume / n
    # The liquid's weight, in the source's body from the start: a geom that never collides or
    # shows, shaped as the liquid lies (its centre of mass low in the vessel). Compiled in, the
    # solver's constraint scaling is the full vessel's (a mass only added at run time left a
    # full watering can chattering on its shelf); the body is lightened as the liquid leaves.
    depth = max((inside.rim - inside.floor) * level, 1e-3)
    a, b = inside.half
    shape = (
        dict(type="cylinder", size=(min(a, b), depth / 2)) if inside.round else dict(type="box", size=(a, b, depth / 2))
    )
    source.add("geom", name=f"{_safe(name)}_ballast", pos=(0.0, 0.0, inside.floor + depth / 2),
               mass=LIQUID_DENSITY * volume, contype=0, conaffinity=0, group=BALLAST_GROUP, rgba=(0, 0, 0, 0),
               **shape)  # fmt: skip
    # One row of parked spheres per liquid, beside those built before it.
    row = sum(1 for b in root.worldbody.body if b.name and b.name.startswith("liq_") and b.name.endswith("_p0"))
    for k in range(n):
        pos = (PARK_SPACING * k, PARK_SPACING * 4 * row, PARK_Z)
        b, g = _sphere(root, _safe(name), k, radius, mass, rgba, pos)
        liquid.bodies.append(b)
        liquid.geoms.append(g)
    return liquid


def add_prop_liquid(root, name: str, spec, prop_body, place, prop_spec) -> Liquid:
    """A scene's liquid resting in a portable place (a pan of oil), on its base inside its walls."""
    wall_h = max(float(place.rim_z or 0.0) - PROP_BASE_THICKNESS, MIN_WALL)
    inside = Inside(half=tuple(place.face.half[:2]), floor=PROP_BASE_THICKNESS, rim=PROP_BASE_THICKNESS + wall_h,
                    round=place.round, flare=place.flare)  # fmt: skip
    return _fill(
        root, name, _rgba(spec), inside, prop_body, _level(prop_spec, inside), name, place.name, _spout(prop_spec)
    )


def _spout(spec) -> tuple[float, float, float] | None:
    """A vessel's catalogue ``spout_m``: (reach from its axis, height over its inside's floor, bore), metres."""
    spout = spec.attributes.get("spout_m")
    return None if spout is None else tuple(float(v) for v in spout)


def _level(spec, inside: Inside) -> float:
    """How full a vessel starts, as a share of its walls' inside: its catalogue ``fill_level``
    (else FILL_FRACTION) of the maker's rated ``capacity_l`` where one is given, not of the
    box the collision walls enclose (a kettle's walls stand round its widest girth)."""
    level = float(spec.attributes.get("fill_level", FILL_FRACTION))
    capacity = spec.attributes.get("capacity_l")
    if capacity is not None:
        level = min(1.0, level * float(capacity) / 1000.0 / inside.volume())
    return level


def add_fills(root, catalog, objects: dict, specs: dict, taken) -> dict[str, Liquid]:
    """The liquids of vessels the catalogue marks ``fill: <liquid>`` (a kettle of water), inside them.

    Returns liquid name -> Liquid; ``taken`` are the names already used (objects, other liquids).
    """
    out: dict[str, Liquid] = {}
    for o in sorted(objects):
        spec = specs[o]
        what = spec.attributes.get("fill")
        if not what or not is_vessel(spec):
            continue
        name = f"{what} ({o})"
        while name in taken or name in out:
            name += "'"
        rgba = spec.attributes.get("fill_rgba")
        rgba = _rgba(catalog.lookup(str(what), role="object")) if rgba is None else tuple(float(v) for v in rgba)
        inside = vessel_inside(spec)
        level = _level(spec, inside)
        out[name] = _fill(root, name, rgba, inside, objects[o], level, None, o, _spout(spec))
    return out


def _rgba(spec) -> tuple:
    r = tuple(float(c) for c in spec.rgba)
    # Drawn as liquid: a clear liquid (water) is kept visible against the table.
    return (*r[:3], max(r[3] if len(r) > 3 else 1.0, 0.6))


def _safe(name: str) -> str:
    return "liq_" + "".join(ch if ch.isalnum() else "_" for ch in name)


# -- runtime --------------------------------------------------------------------------
class _State:
    """One physics instance's liquids: what is left in each source, and which spheres have left it.

    A liquid in its source is a volume with a level surface (the vessel is cut into cells,
    :meth:`Inside.samples`): as the source tilts, the level is found again each control chunk,
    and what stands above the lowest point of its rim (or its spout's tip) runs out at the
    rate a weir (a spout) passes, as spheres launched from there. The source's body carries
    the liquid's mass while it holds it.
    """

    def __init__(self, world, physics):
        m = physics.model
        self.names = list(world.liquid_particles)
        self.bodies, self.dofs, self.geoms = {}, {}, {}
        self.source, self.samples, self.rims = {}, {}, {}
        # Each source's compiled mass and inertia (its liquids' ballast in), and its mass dry.
        self.full_mass, self.full_inertia, self.dry_mass = {}, {}, {}
        for name, liquid in world.liquid_particles.items():
            bodies = np.array([physics.bind(b).element_id for b in liquid.bodies], dtype=int)
            self.bodies[name] = bodies
            self.dofs[name] = np.array([m.jnt_dofadr[m.body_jntadr[b]] for b in bodies], dtype=int)
            self.geoms[name] = np.array([physics.bind(g).element_id for g in liquid.geoms], dtype=int)
            src = int(physics.bind(liquid.source).element_id)
            self.source[name] = src
            self.samples[name] = liquid.inside.samples()
            self.rims[name] = liquid.inside.rim_points()
            self.full_mass.setdefault(src, float(m.body_mass[src]))
            self.full_inertia.setdefault(src, np.array(m.body_inertia[src]))
            self.dry_mass[src] = self.dry_mass.get(src, float(m.body_mass[src])) - LIQUID_DENSITY * liquid.volume
        self.volume = {name: liquid.volume for name, liquid in world.liquid_particles.items()}
        self.trees = np.array([m.body_treeid[b] for bs in self.bodies.values() for b in bs], dtype=int)
        self.nudged: list[int] = []  # dofs given a vanishing force to wake their sphere
        self.vessels = {
            o: vessel_inside(world.object_specs[o]) for o in world.objects if is_vessel(world.object_specs[o])
        }
        self.reset(world, physics)

    def reset(self, world, physics) -> None:
        m = physics.model
        self.left = {name: liquid.volume for name, liquid in world.liquid_particles.items()}
        self.pending = dict.fromkeys(self.names, 0.0)
        self.emitted = dict.fromkeys(self.names, 0)
        self.jets: dict[str, np.ndarray] = {}  # liquid -> the flow's velocity while it flows
        for bodies in self.bodies.values():
            m.body_gravcomp[bodies] = 1.0
        # The parked spheres sleep (MuJoCo leaves a sleeping tree out of the step: cando/11
        # stepped 42 us with its 96 parked spheres awake, 28 asleep, 15 without liquids);
        # nothing else ever does, so every other body steps as it would with sleep off.
        m.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_SLEEP
        m.tree_sleep_policy[:] = mujoco.mjtSleepPolicy.mjSLEEP_NEVER
        m.tree_sleep_policy[self.trees] = mujoco.mjtSleepPolicy.mjSLEEP_ALLOWED
        physics.data.qfrc_applied[self.nudged] = 0.0
        self.nudged = []
        self._weigh(world, physics)

    def _weigh(self, world, physics) -> None:
        """Each source's body weighs itself and the liquid left in it (its inertia scaled alike;
        its centre of mass stays where the full vessel's is)."""
        m = physics.model
        wet = dict.fromkeys(self.dry_mass, 0.0)
        for name in self.names:
            wet[self.source[name]] += LIQUID_DENSITY * (self.left[name] + self.pending[name])
        for src, dry in self.dry_mass.items():
            m.body_mass[src] = dry + wet[src]
            m.body_inertia[src] = self.full_inertia[src] * (dry + wet[src]) / self.full_mass[src]

    def in_source(self, name: str) -> float:
        """The fraction of a liquid still in its source."""
        return (self.left[name] + self.pending[name]) / self.volume[name]

    def _each(self, name: str) -> float:
        return self.volume[name] / len(self.bodies[name])

    def flow(self, world, physics, dt: float) -> None:
        """Lets each source's liquid run out for ``dt`` seconds as it stands now."""
        d = physics.data
        moved = False
        if self.nudged:  # the spheres launched in the last chunk are awake now
            d.qfrc_applied[self.nudged] = 0.0
            self.nudged = []
        for name in self.names:
            if self.left[name] <= 0.0 or self.emitted[name] >= len(self.bodies[name]):
                continue
            src = self.source[name]
            rot = d.xmat[src].reshape(3, 3)
            if rot[2, 2] > UPRIGHT_COS:
                self.jets.pop(name, None)
                continue
            liquid = world.liquid_particles[name]
            out = self._outlet(liquid, name, np.array(d.xpos[src]), rot)
            if out is None:
                self.jets.pop(name, None)
                continue
            head, rate, where, excess = out
            self.jets[name] = where.way * _speed(where, head)
            volume = min(rate * dt, excess)
            self.left[name] -= volume
            self.pending[name] += volume
            each, j = self._each(name), 0
            while self.pending[name] >= each and self.emitted[name] < len(self.bodies[name]):
                self._launch(physics, name, src, where, head, j)
                self.pending[name] -= each
                j += 1
            moved = True
        if moved:
            self._weigh(world, physics)

    def _outlet(self, liquid: Liquid, name: str, pos: np.ndarray, rot: np.ndarray):
        """(head, rate m^3/s, outlet, volume above the outlet's height) where the liquid runs
        out now, or None where none stands above its outlet."""
        pts, vols = self.samples[name]
        z = pos[2] + pts @ rot[2]
        out = outlet(liquid, pos, rot, self.rims[name])
        # What the source holds below its outlet now: if all of the liquid fits, none runs out
        # (and the level need not be found: most chunks end here).
        excess = self.left[name] - float(vols[z < out.point[2]].sum())
        if excess <= 0.0:
            return None
        order = np.argsort(z)
        k = int(np.searchsorted(np.cumsum(vols[order]), self.left[name]))
        level = float(z[order[min(k, len(order) - 1)]])  # the free surface's height
        head = level - float(out.point[2])
        if head <= 0.0:
            return None
        if out.bore is not None:
            rate = SPOUT_CD * math.pi * (out.bore / 2) ** 2 * math.sqrt(2 * GRAVITY * head)
        else:
            # The width of rim the level stands over, across the way it tips.
            rim = pos + self.rims[name] @ rot.T
            across = np.cross([0.0, 0.0, 1.0], out.way)
            wet = rim[rim[:, 2] < level] @ across
            width = max(float(wet.max() - wet.min()), 2 * math.pi * max(liquid.inside.half) / RIM_POINTS)
            rate = WEIR_CD * 2 / 3 * width * math.sqrt(2 * GRAVITY) * head**1.5
        return head, rate, out, excess

    def _launch(self, physics, name: str, src: int, where: Outlet, head: float, j: int) -> None:
        """Sends the next parked sphere of ``name`` out of the outlet: over the rim at a weir's
        mean speed (2/3 sqrt(2 g h)), or along the spout at a jet's (sqrt(2 g h)); plus the
        source's own velocity there. The ``j``-th sphere launched in one chunk starts j
        diameters further along the stream, not inside the one before it."""
        m, d = physics.model, physics.data
        k = self.emitted[name]
        self.emitted[name] = k + 1
        b = int(self.bodies[name][k])
        r = float(m.geom_size[self.geoms[name][k], 0])
        up = np.array(d.xmat[src]).reshape(3, 3)[:, 2]
        if where.bore is None:  # over the middle of the wall's top, just clear of it: the crest of the flow
            centre = where.point + where.way * (VESSEL_WALL / 2) + up * (r + 0.002)
        else:  # just past the spout's end
            centre = where.point + where.way * (r + 0.002)
        centre = centre + where.way * (2 * r + 0.001) * j
        speed = _speed(where, head)
        vel6 = np.zeros(6)
        mujoco.mj_objectVelocity(m.ptr, d.ptr, mujoco.mjtObj.mjOBJ_BODY, src, vel6, 0)
        own = vel6[3:] + np.cross(vel6[:3], centre - np.array(d.xpos[src]))
        adr = int(m.jnt_qposadr[m.body_jntadr[b]])
        dof = int(self.dofs[name][k])
        d.qpos[adr : adr + 3] = centre - np.array(m.body_pos[b])
        d.qvel[dof : dof + 3] = own + speed * where.way
        m.body_gravcomp[b] = 0.0
        # Awake from now on, and for good: a sphere asleep in a carried cup would float where
        # the cup was. A vanishing applied force wakes its tree (MuJoCo wakes a tree pushed by
        # the user); it is cleared at the next chunk.
        m.tree_sleep_policy[m.body_treeid[b]] = mujoco.mjtSleepPolicy.mjSLEEP_NEVER
        d.qfrc_applied[dof + 2] = WAKE_FORCE
        self.nudged.append(dof + 2)


def _speed(where, head: float) -> float:
    """The flow's speed at the outlet: over a rim a weir's mean, 2/3 sqrt(2 g h); out of a
    spout a jet's, sqrt(2 g h) (Torricelli)."""
    return (2 / 3 if where.bore is None else 1.0) * math.sqrt(2 * GRAVITY * head)


@dataclasses.dataclass(frozen=True)
class Outlet:
    """Where a tilted source's liquid leaves it: the ``point`` (world frame), the unit ``way``
    it leaves in, and the spout's ``bore`` (None: over the rim)."""

    point: np.ndarray
    way: np.ndarray
    bore: float | None


def outlet(liquid: Liquid, pos, rot, rim_points: np.ndarray | None = None) -> Outlet:
    """Where ``liquid`` leaves its source at the pose (``pos``, ``rot``): the lowest point of
    its rim, leaving outward and level; or, lower still, its spout's end (the spout is where
    the source tips, as a person turns a kettle's spout to the cup), leaving along the spout,
    which rises at SPOUT_RISE_DEG from the source's base plane."""
    pos, rot = np.asarray(pos, dtype=float), np.asarray(rot, dtype=float)
    rims = liquid.inside.rim_points() if rim_points is None else rim_points
    rim = pos + rims @ rot.T
    low = int(np.argmin(rim[:, 2]))
    # The horizontal way the source tips, from its axis at the rim to the rim's lowest point.
    way = rim[low] - (pos + rot @ np.array([0.0, 0.0, liquid.inside.rim]))
    way[2] = 0.0
    norm = float(np.linalg.norm(way))
    way = way / norm if norm > 1e-9 else np.array([1.0, 0.0, 0.0])
    best = Outlet(rim[low], way, None)
    if liquid.spout is not None:
        reach, height, bore = liquid.spout
        down = rot.T @ np.array([0.0, 0.0, -1.0])  # world down in the body frame
        flat = np.array([down[0], down[1], 0.0])
        flat = flat / max(float(np.linalg.norm(flat)), 1e-9)
        tip = pos + rot @ (flat * reach + np.array([0.0, 0.0, liquid.inside.floor + height]))
        if tip[2] < best.point[2]:
            rise = math.radians(SPOUT_RISE_DEG)
            along = rot @ (flat * math.cos(rise) + np.array([0.0, 0.0, math.sin(rise)]))
            best = Outlet(tip, along / np.linalg.norm(along), bore)
    return best


_STATES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def state(world, physics) -> _State:
    """The liquids' state of a physics instance (built once per instance)."""
    found = _STATES.get(physics)
    if found is None:
        found = _STATES[physics] = _State(world, physics)
    return found


def stream(world, physics, name: str) -> np.ndarray | None:
    """The velocity a drop of ``name`` leaves its source with now (its outlet's way at the
    flow's speed, relative to the source), or None while none flows."""
    return state(world, physics).jets.get(name)


def reset(world, physics) -> None:
    """Puts every liquid back in its source, every sphere back in its park (World.reset)."""
    if world.liquid_particles:
        st = _STATES.get(physics)
        if st is None:
            state(world, physics)
        else:
            st.reset(world, physics)


def flow(world, physics, dt: float) -> None:
    """Lets the liquids run out of tilted sources for ``dt`` seconds (the servo calls it every chunk)."""
    state(world, physics).flow(world, physics, dt)


def emitted(world, physics, name: str) -> int:
    """How many of a liquid's spheres have left its source."""
    return state(world, physics).emitted[name]


def positions(world, physics, name: str) -> np.ndarray:
    """The centres of a liquid's spheres that have left its source, (N, 3)."""
    st = state(world, physics)
    return np.array(physics.data.xpos[st.bodies[name][: st.emitted[name]]])


# -- reading --------------------------------------------------------------------------
def _frames(world, physics) -> list[tuple[str, np.ndarray, np.ndarray, Inside]]:
    """(vessel, position, rotation, inside) of every vessel object now."""
    out = []
    for o, inside in state(world, physics).vessels.items():
        b = physics.bind(world.objects[o])
        out.append((o, np.array(b.xpos), np.array(b.xmat).reshape(3, 3), inside))
    return out


def _solid_tops(world, physics) -> list[tuple[str, np.ndarray, float, float]]:
    """(object, centre, footprint radius, top height) of every object that is not a vessel."""
    vessels = state(world, physics).vessels
    out = []
    for o, body in world.objects.items():
        if o in vessels or o in world.liquid_particles:
            continue
        spec = world.object_specs[o]
        b = physics.bind(body)
        rot = np.array(b.xmat).reshape(3, 3)
        half = np.asarray(spec.extents, dtype=float) / 2
        top = float(b.xpos[2]) + float(np.abs(rot[2]) @ half)
        out.append((o, np.array(b.xpos), float(max(half[:2])), top))
    return out


def locate(world, physics, point, radius: float, faces, frames, tops) -> str:
    """The vessel, place or object a free sphere at ``point`` is in or on (or FLOOR, NOWHERE)."""
    for o, pos, rot, inside in frames:
        # A vessel tipped past level holds nothing: its mouth faces down (a teacup hooked
        # on a finger and carried off on its side counted the spheres caught in its frame).
        if rot[2, 2] > 0.0 and inside.contains((np.asarray(point) - pos) @ rot, radius):
            return o
    for loc, face in faces:
        if face.outside_by(point) > radius:  # in a corner of a prop's staved wall (see Inside.contains)
            continue
        h = float(face.local(point)[2])
        top = (face.rim - face.support_z + radius) if face.rim is not None else ON_SURFACE_HEIGHT
        if face.ceiling is not None:
            top = min(top, face.ceiling - face.support_z)
        if -2 * radius <= h <= top:
            return loc
    for o, c, r, z in tops:
        if math.hypot(point[0] - c[0], point[1] - c[1]) <= r and z - radius <= point[2] <= z + radius + ON_TOP_HEIGHT:
            return o
    return FLOOR if point[2] < FLOOR_HEIGHT + radius else NOWHERE


def holders(world, physics) -> dict[str, list[str]]:
    """For every liquid, where each of its spheres that left its source is now."""
    from cando_sim.physics.judge import face_of

    order = sorted(world.places, key=lambda loc: world.places[loc].body is None)
    faces = [(loc, face_of(world, physics, loc)) for loc in order]
    frames, tops = _frames(world, physics), _solid_tops(world, physics)
    out: dict[str, list[str]] = {}
    for name, liquid in world.liquid_particles.items():
        out[name] = [
            locate(world, physics, p, liquid.radius, faces, frames, tops) for p in positions(world, physics, name)
        ]
    return out


def liquid_fractions(world, physics, facts) -> dict[str, dict[str, float]]:
    """``{liquid: {holder: fraction}}``: the fraction of each liquid in or on each object or
    location now (what is still in its source, and where its spheres that left it are), and
    of each spill's pieces taken up by a tool or left where it lies
    (:func:`cando_sim.physics.spills.spill_fractions`; ``facts`` is the run's WorldFacts).
    The fractions of a liquid sum to 1."""
    from cando_sim.physics.spills import spill_fractions

    out = spill_fractions(world, physics, facts)
    st = state(world, physics) if world.liquid_particles else None
    for name, where in holders(world, physics).items():
        liquid = world.liquid_particles[name]
        kept = st.in_source(name)
        counts: dict[str, float] = {liquid.start: kept} if kept > 0 else {}
        share = (1.0 - kept) / len(where) if where else 0.0
        for h in where:
            counts[h] = counts.get(h, 0.0) + share
        # A residue under a ten-thousandth (the last of a pour's volume, below one sphere) is dropped.
        out[name] = {h: round(c, 4) for h, c in sorted(counts.items(), key=lambda kv: -kv[1]) if round(c, 4) > 0}
    return out


def held_particles(world, physics, thing: str) -> dict[str, list[int]]:
    """The spheres that left their source and lie in the thing ``thing`` now: liquid -> indices."""
    out: dict[str, list[int]] = {}
    for name, where in holders(world, physics).items():
        ks = [k for k, h in enumerate(where) if h == thing]
        if ks:
            out[name] = ks
    return out


def source_of(world, thing: str) -> Liquid | None:
    """The liquid whose source ``thing`` is (its vessel or prop at the start), or None."""
    return next((liquid for liquid in world.liquid_particles.values() if liquid.start == thing), None)


def in_source(world, physics, thing: str) -> dict[str, float]:
    """The liquids whose source is ``thing`` and that are still in it: liquid -> volume left, m^3."""
    if not world.liquid_particles:
        return {}
    st = state(world, physics)
    return {
        name: st.left[name] + st.pending[name]
        for name, liquid in world.liquid_particles.items()
        if liquid.start == thing and st.left[name] + st.pending[name] > 1e-9
    }
