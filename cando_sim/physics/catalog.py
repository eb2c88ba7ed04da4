"""The catalogue of physical things: every object and location name maps to a :class:`Spec`.

A Can-Do scene names its things in free text (``cola can``, ``first left floor of
refrigerator``, ``wet blue jeans``). The world builder needs a shape, a size, a colour
and a material for each. ``catalog.yaml`` holds the explicit entries; the rules below
cover the many spellings the release and ``scenes/`` use without one entry per spelling.

:meth:`Catalog.lookup` tries, in order (``Spec.via`` records which rule answered, joined
with ``+`` when rules nest, e.g. ``plural+modifier``):

1. ``entry``: an entry key, after :func:`canonical_key` (case, spacing, hyphens,
   underscores, a leading article).
2. ``alias``: an entry's ``aliases``.
3. ``numbered``: ``<name> <n>``: the named spec with a palette colour for ``n`` blended
   in by the entry's ``numbered.tint``, and the entry's per-number ``variants`` (the
   release's numbered blocks differ in shape). A name with a colour word keeps it.
4. ``modifier``: a leading modifier word from the YAML's ``modifiers`` and ``colours``
   tables is applied to the rest of the name (``blue ceramic mug`` = ``mug``, then
   ceramic, then blue; ``large`` scales up, ``tall`` stretches z, ``hot`` sets a
   temperature, ``spilled`` makes a puddle).
5. ``plural``: :func:`normalise_name` singularises the head noun (``apples``,
   ``tomatoes``, ``bottles of beer``); the spec gets ``attributes["plural"] = True``.
6. ``shelf``: ``<ordinal> [left|right] <floor|shelf|level> of <fixture>``; level 1 is the
   top, as the release states.
7. ``region``: ``<fixture> <left side|right side|center|corner|...>``.
8. ``part``: ``<fixture or room> [top|bottom|...] <shelf|floor|drawer>``.
9. ``relation``: ``<a> of|with|next to|... <b>``: ``a``, with ``b`` recorded as
   ``contents`` or ``near``.
10. ``head``: drop the first word and try again (``kitchen counter`` -> ``counter``).
11. ``fallback``: a generic shape sized by kind (see the ``FALLBACK_*`` constants) with
    any leading modifiers applied, ``Spec.fallback = True``, and one
    :class:`CatalogWarning` per unknown name and catalogue.

Conventions: sizes are full extents in metres (box ``[x, y, z]``, sphere ``[diameter]``,
cylinder and capsule ``[diameter, height]``, ellipsoid ``[x, y, z]``, revolve
``[diameter, height]`` with a ``profile`` of ``[radius, height]`` points). Cylinders and
capsules stand along ``axis`` (``z`` unless the entry says ``x`` or ``y``, as for lying
bananas and pencils). Fixtures stand on the floor and their ``size`` is their bounding
box, so a surface's z is the height of its top; wall-mounted ones carry
``attributes["mount_height_m"]``, the height of their bottom above the floor, and those
that stand on a piece of furniture (a toaster on a counter) ``attributes["stands_on"]``,
the surface entry built under them at its own height. Fixtures
are static, so their density-based :meth:`Spec.mass_kg` is nominal.
"""

from __future__ import annotations

import dataclasses
import functools
import importlib.resources
import math
import re
import types
import warnings
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import yaml

from cando_sim.names import normalise
from cando_sim.physics.furniture import FORMS, WORKTOP_THICKNESS

__all__ = [
    "ARTICULATIONS",
    "KINDS",
    "ROLES",
    "SHAPES",
    "Catalog",
    "CatalogError",
    "CatalogWarning",
    "Coverage",
    "Material",
    "Shelf",
    "Spec",
    "canonical_key",
    "default_catalog",
    "lookup",
    "normalise_name",
]

KINDS = ("surface", "container", "prop", "appliance", "user", "room", "object")
SHAPES = ("box", "sphere", "cylinder", "capsule", "ellipsoid", "revolve")
ARTICULATIONS = ("door", "knob", "switch", "lid", "drawer", "lever")
ROLES = ("object", "location")
AXES = ("x", "y", "z")
#: Kinds that are part of the room rather than things a scene moves about.
FIXTURE_KINDS = frozenset({"surface", "container", "appliance", "room"})

#: Numbers each shape's ``size`` takes.
SIZE_ARITY = {"box": 3, "sphere": 1, "cylinder": 2, "capsule": 2, "ellipsoid": 3, "revolve": 2}

# Fallbacks: generic shapes by kind, metres. Big enough to see and to put things on,
# small enough not to swallow a scene.
FALLBACK_OBJECT_SIZE_M = (0.08, 0.08, 0.08)
FALLBACK_SURFACE_SIZE_M = (1.0, 0.6, 0.75)  # a table
FALLBACK_CONTAINER_SIZE_M = (0.6, 0.5, 0.9)  # a cabinet
FALLBACK_ROOM_SIZE_M = (4.0, 4.0, 0.01)  # a floor area
FALLBACK_USER_SIZE_M = (0.45, 1.7)  # a standing person as a capsule
FALLBACK_RGBA = (0.5, 0.5, 0.5, 1.0)
FALLBACK_MATERIALS = {"object": "plastic", "surface": "wood", "container": "wood", "room": "wood", "user": "living"}

#: Height of one fridge or cupboard compartment when the fixture does not say (``shelf_spacing_m``).
DEFAULT_SHELF_SPACING_M = 0.3
# A name that nests rules deeper than this is not a name; stop rather than recurse on.
_MAX_DEPTH = 12
# Two floats closer than this are the same extent when picking an object's longest axis.
_EXTENT_TIE_M = 1e-9
# A box whose footprint sides differ by less than this ratio turns round when called "round".
_ROUND_FOOTPRINT_RATIO = 1.25

# Head words that decide a fallback location's kind.
_SURFACE_WORDS = frozenset(
    {
        "bed", "bench", "board", "chair", "counter", "countertop", "couch", "desk", "floor",
        "ground", "ledge", "mat", "rug", "seat", "shelf", "sill", "sofa", "stand", "stool",
        "surface", "table", "top", "windowsill", "worktop",
    }
)  # fmt: skip
_CONTAINER_WORDS = frozenset(
    {
        "bag", "basket", "bin", "box", "cabinet", "case", "chest", "closet", "container",
        "crate", "cupboard", "dishwasher", "drawer", "dryer", "freezer", "fridge", "hamper",
        "locker", "machine", "microwave", "oven", "pantry", "refrigerator", "sink", "tank",
        "wardrobe", "washer",
    }
)  # fmt: skip
_ROOM_WORDS = frozenset(
    {
        "area", "backyard", "balcony", "bathroom", "bedroom", "corridor", "garage", "garden",
        "hall", "hallway", "kitchen", "lobby", "office", "patio", "porch", "room", "yard",
    }
)  # fmt: skip
_USER_WORDS = frozenset(
    {"user", "person", "human", "me", "owner", "guest", "grandma", "grandpa", "mom", "mum", "dad", "partner"}
)

_SEPARATORS = re.compile(r"[-_]+")
_ARTICLE = re.compile(r"^(?:the|a|an|some)\s+")
_ORDINALS = {
    "first": 1, "second": 2, "third": 3, "fourth": 4, "forth": 4, "fifth": 5, "sixth": 6,
    "seventh": 7, "eighth": 8, "ninth": 9, "tenth": 10,
}  # fmt: skip
_POSITIONS = ("top", "bottom", "middle", "upper", "lower")
_SHELF = re.compile(
    r"^(?P<ord>" + "|".join([*_ORDINALS, *_POSITIONS]) + r"|\d+(?:st|nd|rd|th)?) "
    r"(?:(?P<side>left|right) )?(?P<part>floor|shelf|level|tier|rack|compartment) of (?:the )?(?P<parent>.+)$"
)
_REGIONS = ("left side", "right side", "left end", "right end", "center", "centre", "middle", "corner", "edge")
_REGION = re.compile(r"^(?P<parent>.+?) (?P<region>" + "|".join(_REGIONS) + r")$")
_PART = re.compile(r"^(?P<parent>.+?) (?:(?P<pos>" + "|".join(_POSITIONS) + r") )?(?P<part>shelf|floor|drawer)$")
_NUMBERED = re.compile(r"^(?P<base>.+?) #?(?P<n>\d+)$")
_RELATION = re.compile(
    r"^(?P<a>.+?) (?P<rel>of|with|next to|near|beside|behind|under|below|above|by|for|from) (?P<b>.+)$"
)

# Plural handling. Words that only look plural, and plurals the suffix rules get wrong.
_INVARIANT = frozenset(
    {
        "asparagus", "axis", "billiards", "binoculars", "chassis", "iris", "chips", "chopsticks", "clothes", "cactus",
        "couscous", "dress", "fries", "gas", "glass", "glasses", "grass", "hummus", "jeans",
        "leggings", "lens", "molasses", "news", "octopus", "pants", "pliers", "scissors",
        "series", "shorts", "species", "tennis", "tights", "tongs", "trousers", "tweezers",
    }
)  # fmt: skip
_IRREGULAR = {
    "calves": "calf", "canoes": "canoe", "children": "child", "cookies": "cookie",
    "feet": "foot", "geese": "goose", "halves": "half", "knives": "knife", "leaves": "leaf",
    "lives": "life", "loaves": "loaf", "men": "man", "mice": "mouse", "movies": "movie",
    "people": "person", "pies": "pie", "scarves": "scarf", "shelves": "shelf", "shoes": "shoe",
    "teeth": "tooth", "ties": "tie", "toes": "toe", "wives": "wife", "wolves": "wolf",
    "women": "woman",
}  # fmt: skip

_ENTRY_FIELDS = frozenset(
    {
        "kind", "shape", "size", "rgba", "material", "attributes", "aliases", "articulation",
        "profile", "axis", "mass", "part_of", "shelf", "numbered", "note",
    }
)  # fmt: skip
_VARIANT_FIELDS = frozenset({"shape", "size", "rgba", "material", "attributes", "profile", "axis", "mass"})
_MODIFIER_FIELDS = frozenset(
    {"rgb", "alpha", "shade", "material", "scale", "scale_z", "scale_long", "scale_short", "outline", "shape",
     "size", "attributes"}
)  # fmt: skip
_OUTLINES_THAT_RESHAPE = frozenset({"round", "square", "cube", "cylinder"})
# libyaml's safe loader where PyYAML was built with it: ten times faster on this file.
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_TOP_LEVEL = frozenset({"version", "colours", "palette", "materials", "profiles", "modifiers", "entries"})


class CatalogWarning(UserWarning):
    """Names the catalogue does not know; they got a generic fallback shape."""


class CatalogError(ValueError):
    """A malformed ``catalog.yaml``.

    Attributes:
        entry: the entry (or material, modifier, ...) that is wrong.
        field: the field that is wrong.
    """

    def __init__(self, source: str, section: str, entry: str, field: str, message: str):
        self.source = source
        self.section = section
        self.entry = entry
        self.field = field
        super().__init__(f"{source}: {section} {entry!r}, field {field!r}: {message}")


@dataclasses.dataclass(frozen=True)
class Material:
    """A material's contact and mass properties.

    Attributes:
        name: the material's name in the catalogue.
        friction: MuJoCo's (sliding, torsional, rolling) friction coefficients.
        density: kg/m^3, for things whose spec gives no ``mass``.
        rgba: the colour a thing takes when a name calls it by this material (``glass
            bowl``), or None when the material says nothing about colour (plastic).
        deformable: a thing of it gives under the fingers (cloth, a plush toy, foam), so a
            hand pinches a fold of it whatever its size.
    """

    name: str
    friction: tuple[float, float, float]
    density: float
    rgba: tuple[float, float, float, float] | None = None
    deformable: bool = False


@dataclasses.dataclass(frozen=True)
class Shelf:
    """Which compartment of a fixture a location is.

    Attributes:
        side: ``left``, ``right`` or None (the whole width).
        level: 1-based level counted from the top (the release's "first floor" is the
            top one), or None.
        position: ``top``, ``bottom``, ``middle``, ``upper`` or ``lower`` where the name
            says so instead of a number.
    """

    side: str | None = None
    level: int | None = None
    position: str | None = None


@dataclasses.dataclass(frozen=True)
class Spec:
    """What a named thing physically is.

    Attributes:
        name: the name looked up, after :func:`canonical_key`.
        entry: the catalogue entry it was built from ("" for a fallback).
        kind: one of :data:`KINDS`.
        shape: one of :data:`SHAPES`.
        size: full extents in metres; its length depends on ``shape`` (see the module
            docstring).
        rgba: colour, each channel in [0, 1].
        material: contact and density.
        attributes: free physical facts: ``temperature_c``, ``liquid``, ``fragile``,
            ``sharp``, ``alive``, ``heavy``, ``mount_height_m``, ``contents``, ...
        articulation: how an appliance or fixture is operated (:data:`ARTICULATIONS`).
        profile: for ``revolve``, (radius, height) points in metres from the base up.
        axis: the long axis of a cylinder or capsule (``x``, ``y`` or ``z``).
        mass: kg, where the thing is hollow or denser than its material suggests; None
            means density times volume (see :meth:`mass_kg`).
        part_of: the fixture this location belongs to (``refrigerator`` for a fridge
            shelf), or None.
        shelf: which compartment of ``part_of``, or None.
        region: which area of ``part_of`` (``left side``, ``center``), or None.
        via: the rules that resolved the name (see the module docstring).
        fallback: True when the catalogue did not know the name.
    """

    name: str
    entry: str
    kind: str
    shape: str
    size: tuple[float, ...]
    rgba: tuple[float, float, float, float]
    material: Material
    attributes: Mapping[str, Any] = dataclasses.field(default_factory=lambda: types.MappingProxyType({}))
    articulation: str | None = None
    profile: tuple[tuple[float, float], ...] = ()
    axis: str = "z"
    mass: float | None = None
    part_of: str | None = None
    shelf: Shelf | None = None
    region: str | None = None
    via: str = "entry"
    fallback: bool = False

    @property
    def is_fixture(self) -> bool:
        """Whether the thing is part of the room (surface, container, appliance, room)."""
        return self.kind in FIXTURE_KINDS

    @property
    def keep_upright(self) -> bool:
        """Whether the thing must stand upright to count as put away (the judge's upright rule).

        ``attributes.keep_upright`` decides where it is given (candles). Otherwise vessels
        drawn as solids of revolution (bottles, glasses, vases, watering cans) and plants
        keep upright: lying down, they spill or break, and no one would call them put away.
        (A prop that holds things, a cup or a pot with contents, is held to the same rule by
        the judge, while it holds them.)
        """
        if "keep_upright" in self.attributes:
            return bool(self.attributes["keep_upright"])
        return self.shape == "revolve" or bool(self.attributes.get("plant"))

    @property
    def temperature_c(self) -> float | None:
        """The thing's temperature in degrees Celsius where the catalogue states one."""
        return self.attributes.get("temperature_c")

    @property
    def extents(self) -> tuple[float, float, float]:
        """Full axis-aligned bounding box (x, y, z) in metres, in the thing's own frame."""
        if self.shape in ("box", "ellipsoid"):
            return tuple(self.size)  # type: ignore[return-value]
        if self.shape == "sphere":
            return (self.size[0],) * 3
        d, h = self.size
        if self.shape == "capsule":
            h = max(h, d)  # the caps never make a capsule shorter than it is wide
        if self.shape == "revolve" or self.axis == "z":
            return (d, d, h)
        return (h, d, d) if self.axis == "x" else (d, h, d)

    def volume(self) -> float:
        """Solid volume in m^3."""
        if self.shape == "box":
            return math.prod(self.size)
        if self.shape == "sphere":
            return math.pi * self.size[0] ** 3 / 6
        if self.shape == "ellipsoid":
            return math.pi * math.prod(self.size) / 6
        if self.shape == "revolve":
            # Frustums between consecutive profile points.
            return sum(
                math.pi * (h1 - h0) * (r0 * r0 + r0 * r1 + r1 * r1) / 3
                for (r0, h0), (r1, h1) in zip(self.profile, self.profile[1:], strict=False)
            )
        d, h = self.size
        r = d / 2
        if self.shape == "capsule":
            body = max(h - d, 0.0)
            return math.pi * r * r * body + 4 * math.pi * r**3 / 3
        return math.pi * r * r * h

    def mass_kg(self) -> float:
        """Mass in kg: ``mass`` where given, else density times volume."""
        return self.mass if self.mass is not None else self.material.density * self.volume()

    def scaled(self, fx: float, fy: float, fz: float) -> Spec:
        """The spec stretched by (fx, fy, fz) along its own x, y, z axes; mass follows volume."""
        f = {"x": fx, "y": fy, "z": fz}
        shape, profile = self.shape, self.profile
        if shape in ("box", "ellipsoid"):
            size = (self.size[0] * fx, self.size[1] * fy, self.size[2] * fz)
        elif shape == "sphere":
            if fx == fy == fz:
                size = (self.size[0] * fx,)
            else:
                shape, size = "ellipsoid", tuple(self.size[0] * k for k in (fx, fy, fz))
        elif shape == "revolve":
            fr = max(fx, fy)
            profile = tuple((r * fr, h * fz) for r, h in self.profile)
            size = (self.size[0] * fr, self.size[1] * fz)
        else:
            axial = self.axis
            radial = max(f[a] for a in AXES if a != axial)
            size = (self.size[0] * radial, self.size[1] * f[axial])
        mass = None if self.mass is None else self.mass * fx * fy * fz
        return dataclasses.replace(self, shape=shape, size=size, profile=profile, mass=mass)


@dataclasses.dataclass(frozen=True)
class Coverage:
    """How a set of names resolves.

    Attributes:
        explicit: names that are entries or aliases.
        fallback: names the catalogue does not know.
        derived: names resolved by a rule (plural, modifier, shelf, numbered, ...).
    """

    explicit: tuple[str, ...]
    fallback: tuple[str, ...]
    derived: tuple[str, ...] = ()

    @property
    def resolved(self) -> tuple[str, ...]:
        """Every name that did not fall back."""
        return self.explicit + self.derived


@dataclasses.dataclass(frozen=True)
class _Modifier:
    """One modifier word's effect (see ``modifiers`` in ``catalog.yaml``)."""

    word: str
    rgb: tuple[float, float, float] | None = None
    alpha: float | None = None
    shade: float | None = None
    material: str | None = None
    scale: tuple[float, float, float] | None = None
    scale_long: float | None = None
    scale_short: float | None = None
    outline: str | None = None
    shape: str | None = None
    size: tuple[float, ...] | None = None
    attributes: Mapping[str, Any] = dataclasses.field(default_factory=dict)


@dataclasses.dataclass(frozen=True)
class _Numbered:
    """An entry's rule for ``<name> <n>``: palette tint strength and per-number overrides."""

    tint: float = 1.0
    variants: Mapping[int, Mapping[str, Any]] = dataclasses.field(default_factory=dict)


def canonical_key(name: str) -> str:
    """Lower case, single spaces, hyphens and underscores as spaces, no leading article.

    Example: ``"The Coke-Cola"`` becomes ``"coke cola"``.
    """
    s = normalise(name.replace("\u2019", "'"))
    s = normalise(_SEPARATORS.sub(" ", s))
    return _ARTICLE.sub("", s)


def _singular_word(word: str) -> str:
    if word in _INVARIANT or len(word) <= 3:
        return word
    if word in _IRREGULAR:
        return _IRREGULAR[word]
    if word.endswith("ies"):
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "xes", "sses", "zzes", "oes")):
        return word[:-2]
    if word.endswith(("ss", "us", "sis")):
        return word
    if word.endswith("s"):
        return word[:-1]
    return word


def normalise_name(name: str) -> str:
    """:func:`canonical_key` with the head noun made singular.

    The head noun is the word before the first ``of``/``with`` (``bottles of beer`` ->
    ``bottle of beer``), else the last word (``small tomatoes`` -> ``small tomato``).
    Words that only look plural stay (``glasses``, ``chips``, ``jeans``).
    """
    key = canonical_key(name)
    m = re.search(r" (?:of|with) ", key)
    head, tail = (key[: m.start()], key[m.start() :]) if m else (key, "")
    words = head.split(" ")
    words[-1] = _singular_word(words[-1])
    return " ".join(words) + tail


def _frozen(m: Mapping) -> Mapping:
    return types.MappingProxyType(dict(m))


def _merge(attrs: Mapping, extra: Mapping) -> Mapping:
    return _frozen({**attrs, **extra}) if extra else attrs


class _Loader:
    """Validates the raw YAML and builds the catalogue's tables. Errors name entry and field."""

    def __init__(self, raw: Any, source: str):
        self.source = source
        if not isinstance(raw, Mapping):
            raise CatalogError(source, "file", source, "(top level)", "expected a mapping")
        for key in raw:
            if key not in _TOP_LEVEL:
                raise CatalogError(source, "file", source, str(key), f"unknown section; expected {sorted(_TOP_LEVEL)}")
        self.raw = raw
        self.colours = self._colours(raw.get("colours") or {})
        self.palette = self._palette(raw.get("palette") or [])
        self.materials = self._materials(raw.get("materials") or {})
        self.profiles = self._profiles(raw.get("profiles") or {})
        self.modifiers = self._modifiers(raw.get("modifiers") or {})
        self.entries, self.aliases, self.numbered = self._entries(raw.get("entries") or {})

    def fail(self, section: str, entry: str, field: str, message: str) -> CatalogError:
        return CatalogError(self.source, section, entry, field, message)

    def numbers(self, value: Any, section: str, entry: str, field: str, *, n: int | None = None) -> tuple[float, ...]:
        if not isinstance(value, list | tuple) or not all(
            isinstance(v, int | float) and not isinstance(v, bool) for v in value
        ):
            raise self.fail(section, entry, field, f"expected a list of numbers, got {value!r}")
        if n is not None and len(value) != n:
            raise self.fail(section, entry, field, f"expected {n} numbers, got {len(value)}")
        return tuple(float(v) for v in value)

    def _colours(self, raw: Any) -> dict[str, tuple[float, float, float]]:
        out = {}
        for name, value in raw.items():
            rgb = self.numbers(value, "colour", name, "rgb", n=3)
            if not all(0.0 <= c <= 1.0 for c in rgb):
                raise self.fail("colour", name, "rgb", f"channels must lie in [0, 1], got {list(rgb)}")
            out[canonical_key(name)] = rgb
        return out

    def _palette(self, raw: Any) -> tuple[tuple[float, float, float], ...]:
        out = []
        for i, name in enumerate(raw):
            if name not in self.colours:
                raise self.fail("palette", f"#{i + 1}", "colour", f"unknown colour {name!r}")
            out.append(self.colours[name])
        return tuple(out)

    def rgba(self, value: Any, section: str, entry: str, field: str = "rgba") -> tuple[float, float, float, float]:
        if isinstance(value, str):
            if canonical_key(value) not in self.colours:
                raise self.fail(section, entry, field, f"unknown colour name {value!r}")
            return (*self.colours[canonical_key(value)], 1.0)
        rgba = self.numbers(value, section, entry, field)
        if len(rgba) not in (3, 4):
            raise self.fail(section, entry, field, f"expected 3 or 4 numbers, got {len(rgba)}")
        if not all(0.0 <= c <= 1.0 for c in rgba):
            raise self.fail(section, entry, field, f"channels must lie in [0, 1], got {list(rgba)}")
        return rgba if len(rgba) == 4 else (*rgba, 1.0)  # type: ignore[return-value]

    def _materials(self, raw: Any) -> dict[str, Material]:
        out = {}
        for name, spec in raw.items():
            if not isinstance(spec, Mapping):
                raise self.fail("material", name, "(value)", "expected a mapping")
            for field in spec:
                if field not in ("friction", "density", "rgba", "deformable"):
                    raise self.fail("material", name, field,
                                    "unknown field; expected friction, density, rgba, deformable")  # fmt: skip
            friction = self.numbers(spec.get("friction"), "material", name, "friction", n=3)
            if any(f < 0 for f in friction):
                raise self.fail("material", name, "friction", f"must not be negative, got {list(friction)}")
            density = spec.get("density")
            if not isinstance(density, int | float) or isinstance(density, bool) or density <= 0:
                raise self.fail("material", name, "density", f"expected a positive number (kg/m^3), got {density!r}")
            rgba = self.rgba(spec["rgba"], "material", name) if "rgba" in spec else None
            deformable = spec.get("deformable", False)
            if not isinstance(deformable, bool):
                raise self.fail("material", name, "deformable", f"expected true or false, got {deformable!r}")
            key = canonical_key(name)
            out[key] = Material(key, friction, float(density), rgba, deformable)  # type: ignore[arg-type]
        for kind, name in FALLBACK_MATERIALS.items():
            if name not in out:
                raise self.fail("material", name, "(missing)", f"the {kind} fallback needs this material")
        return out

    def profile(self, value: Any, section: str, entry: str) -> tuple[tuple[float, float], ...]:
        if isinstance(value, str):
            if value not in self.profiles:
                raise self.fail(section, entry, "profile", f"unknown profile {value!r}")
            return self.profiles[value]
        if not isinstance(value, list) or len(value) < 2:
            raise self.fail(section, entry, "profile", "expected a profile name or at least 2 [radius, height] points")
        points = tuple(self.numbers(p, section, entry, "profile", n=2) for p in value)
        if any(r < 0 or h < 0 for r, h in points) or any(b[1] < a[1] for a, b in zip(points, points[1:], strict=False)):
            raise self.fail(section, entry, "profile", "radii must be >= 0 and heights >= 0 and non-decreasing")
        if max(r for r, _ in points) <= 0 or points[-1][1] <= 0:
            raise self.fail(section, entry, "profile", "the profile has no width or no height")
        return points  # type: ignore[return-value]

    def _profiles(self, raw: Any) -> dict[str, tuple[tuple[float, float], ...]]:
        self.profiles = {}
        return {name: self.profile(points, "profile", name) for name, points in raw.items()}

    def _modifiers(self, raw: Any) -> dict[str, _Modifier]:
        out = {name: _Modifier(name, rgb=rgb) for name, rgb in self.colours.items()}
        for word, spec in raw.items():
            word = canonical_key(word)
            if not isinstance(spec, Mapping):
                raise self.fail("modifier", word, "(value)", "expected a mapping")
            kw: dict[str, Any] = {}
            for field, value in spec.items():
                if field not in _MODIFIER_FIELDS:
                    raise self.fail(
                        "modifier", word, field, f"unknown field; expected one of {sorted(_MODIFIER_FIELDS)}"
                    )
                if field == "rgb":
                    kw["rgb"] = self.rgba(value, "modifier", word, "rgb")[:3]
                elif field in ("alpha", "shade", "scale_z", "scale_long", "scale_short"):
                    if not isinstance(value, int | float) or value <= 0 or (field == "alpha" and value > 1):
                        raise self.fail("modifier", word, field, f"expected a positive number, got {value!r}")
                    if field == "scale_z":
                        kw["scale"] = (1.0, 1.0, float(value))
                    else:
                        kw[field] = float(value)
                elif field == "scale":
                    if isinstance(value, int | float):
                        kw["scale"] = (float(value),) * 3
                    else:
                        kw["scale"] = self.numbers(value, "modifier", word, "scale", n=3)
                    if any(f <= 0 for f in kw["scale"]):
                        raise self.fail("modifier", word, "scale", "factors must be positive")
                elif field == "material":
                    if canonical_key(value) not in self.materials:
                        raise self.fail("modifier", word, "material", f"unknown material {value!r}")
                    kw["material"] = canonical_key(value)
                elif field == "attributes":
                    if not isinstance(value, Mapping):
                        raise self.fail("modifier", word, "attributes", "expected a mapping")
                    kw["attributes"] = _frozen(value)
                else:
                    kw[field] = value
            if ("shape" in kw) != ("size" in kw):
                raise self.fail("modifier", word, "shape", "a modifier that sets shape must set size too")
            if "shape" in kw:
                self.check_shape(kw["shape"], kw["size"], "modifier", word)
                kw["size"] = tuple(float(v) for v in kw["size"])
            out[word] = _Modifier(word, **kw)
        return out

    def check_shape(self, shape: Any, size: Any, section: str, entry: str) -> tuple[float, ...]:
        if shape not in SHAPES:
            raise self.fail(section, entry, "shape", f"unknown shape {shape!r}; expected one of {SHAPES}")
        values = self.numbers(size, section, entry, "size")
        if len(values) != SIZE_ARITY[shape]:
            raise self.fail(
                section, entry, "size", f"a {shape} takes {SIZE_ARITY[shape]} numbers (metres), got {len(values)}"
            )
        if any(v <= 0 for v in values):
            raise self.fail(section, entry, "size", f"sizes must be positive metres, got {list(values)}")
        return values

    def geometry(self, spec: Mapping, section: str, name: str) -> dict[str, Any]:
        """shape, size, profile and axis of an entry or variant, validated and resolved."""
        shape = spec.get("shape")
        out: dict[str, Any] = {"shape": shape}
        if shape == "revolve":
            if "profile" not in spec:
                raise self.fail(section, name, "profile", "a revolve needs a profile")
            points = self.profile(spec["profile"], section, name)
            if "size" in spec:
                d, h = self.check_shape(shape, spec["size"], section, name)
                rmax, hmax = max(r for r, _ in points), points[-1][1]
                points = tuple((r * d / 2 / rmax, z * h / hmax) for r, z in points)
            out["profile"] = points
            out["size"] = (2 * max(r for r, _ in points), points[-1][1])
        else:
            if "profile" in spec:
                raise self.fail(section, name, "profile", f"only a revolve takes a profile, not a {shape}")
            out["size"] = self.check_shape(shape, spec.get("size"), section, name)
        axis = spec.get("axis", "z")
        if axis not in AXES:
            raise self.fail(section, name, "axis", f"expected one of {AXES}, got {axis!r}")
        if axis != "z" and shape not in ("cylinder", "capsule"):
            raise self.fail(section, name, "axis", f"only cylinders and capsules take an axis, not a {shape}")
        out["axis"] = axis
        return out

    def attributes(self, value: Any, section: str, name: str) -> Mapping:
        if value is None:
            return _frozen({})
        if not isinstance(value, Mapping):
            raise self.fail(section, name, "attributes", "expected a mapping")
        form = value.get("form")
        if form is not None and form not in FORMS:
            raise self.fail(section, name, "attributes.form", f"unknown form {form!r}; expected one of {list(FORMS)}")
        return _frozen(value)

    def mass(self, value: Any, section: str, name: str) -> float | None:
        if value is None:
            return None
        if not isinstance(value, int | float) or isinstance(value, bool) or value <= 0:
            raise self.fail(section, name, "mass", f"expected a positive number (kg), got {value!r}")
        return float(value)

    def material(self, value: Any, section: str, name: str) -> Material:
        if not isinstance(value, str) or canonical_key(value) not in self.materials:
            raise self.fail(
                section, name, "material", f"unknown material {value!r}; expected one of {sorted(self.materials)}"
            )
        return self.materials[canonical_key(value)]

    def _entries(self, raw: Any) -> tuple[dict[str, Spec], dict[str, str], dict[str, _Numbered]]:
        entries: dict[str, Spec] = {}
        aliases: dict[str, str] = {}
        numbered: dict[str, _Numbered] = {}
        if not isinstance(raw, Mapping):
            raise self.fail("file", self.source, "entries", "expected a mapping of names to entries")
        for written, spec in raw.items():
            name = canonical_key(str(written))
            if name in entries or name in aliases:
                raise self.fail("entry", name, "(name)", "defined twice (as an entry or an alias)")
            if not isinstance(spec, Mapping):
                raise self.fail("entry", name, "(value)", "expected a mapping")
            for field in spec:
                if field not in _ENTRY_FIELDS:
                    raise self.fail("entry", name, field, f"unknown field; expected one of {sorted(_ENTRY_FIELDS)}")
            for field in ("kind", "shape", "rgba", "material"):
                if field not in spec:
                    raise self.fail("entry", name, field, "missing")
            if spec["kind"] not in KINDS:
                raise self.fail("entry", name, "kind", f"unknown kind {spec['kind']!r}; expected one of {KINDS}")
            geometry = self.geometry(spec, "entry", name)
            articulation = spec.get("articulation")
            if articulation is not None and articulation not in ARTICULATIONS:
                raise self.fail("entry", name, "articulation", f"expected one of {ARTICULATIONS}, got {articulation!r}")
            shelf = None
            if "shelf" in spec:
                s = spec["shelf"]
                if not isinstance(s, Mapping) or not set(s) <= {"side", "level", "position"}:
                    raise self.fail("entry", name, "shelf", "expected a mapping of side, level, position")
                shelf = Shelf(s.get("side"), s.get("level"), s.get("position"))
            entries[name] = Spec(
                name=name,
                entry=name,
                kind=spec["kind"],
                rgba=self.rgba(spec["rgba"], "entry", name),
                material=self.material(spec["material"], "entry", name),
                attributes=self.attributes(spec.get("attributes"), "entry", name),
                articulation=articulation,
                mass=self.mass(spec.get("mass"), "entry", name),
                part_of=canonical_key(spec["part_of"]) if spec.get("part_of") else None,
                shelf=shelf,
                **geometry,
            )
            if "numbered" in spec:
                numbered[name] = self._numbered(spec["numbered"], name, entries[name])
            for alias in spec.get("aliases") or ():
                key = canonical_key(str(alias))
                if key in aliases or key in entries:
                    raise self.fail("entry", name, "aliases", f"alias {key!r} is already an entry or another alias")
                aliases[key] = name
        clash = sorted(set(aliases) & set(entries))
        if clash:
            raise self.fail("entry", aliases[clash[0]], "aliases", f"alias {clash[0]!r} is also an entry")
        for key, spec in entries.items():
            # A fixture that stands on a piece of furniture (a toaster on a counter) names a surface.
            under = spec.attributes.get("stands_on")
            if under is None:
                continue
            base = entries.get(aliases.get(canonical_key(str(under)), canonical_key(str(under))))
            if base is None or base.kind != "surface":
                raise self.fail("entry", key, "attributes.stands_on", f"expected a surface entry, got {under!r}")
            if spec.articulation == "drawer" or "mount_height_m" in spec.attributes:
                # A drawer sits in its own carcass, a wall-mounted thing at its own height.
                raise self.fail("entry", key, "attributes.stands_on", "a drawer or a wall-mounted entry "
                                "(mount_height_m) has its own height; it cannot also stand on a surface")  # fmt: skip
        return entries, aliases, numbered

    def _numbered(self, raw: Any, name: str, base: Spec) -> _Numbered:
        if not isinstance(raw, Mapping) or not set(raw) <= {"tint", "variants"}:
            raise self.fail("entry", name, "numbered", "expected a mapping of tint, variants")
        tint = raw.get("tint", 1.0)
        if not isinstance(tint, int | float) or not 0.0 <= tint <= 1.0:
            raise self.fail("entry", name, "numbered.tint", f"expected a number in [0, 1], got {tint!r}")
        variants = {}
        for n, v in (raw.get("variants") or {}).items():
            where = f"numbered.variants.{n}"
            if not isinstance(n, int) or n < 1:
                raise self.fail("entry", name, where, "variant keys are numbers from 1")
            if not isinstance(v, Mapping):
                raise self.fail("entry", name, where, "expected a mapping")
            for field in v:
                if field not in _VARIANT_FIELDS:
                    raise self.fail("entry", name, f"{where}.{field}", "unknown field")
            out: dict[str, Any] = {}
            if "shape" in v or "size" in v or "profile" in v:
                merged = {"shape": base.shape, **{k: v[k] for k in ("shape", "size", "profile", "axis") if k in v}}
                if "size" not in v:
                    raise self.fail("entry", name, f"{where}.size", "a variant that changes geometry must give size")
                if merged["shape"] == "revolve" and "profile" not in merged:
                    merged["profile"] = [list(p) for p in base.profile]
                out.update(self.geometry(merged, "entry", f"{name} {n}"))
            if "material" in v:
                out["material"] = self.material(v["material"], "entry", f"{name} {n}")
            if "rgba" in v:
                out["rgba"] = self.rgba(v["rgba"], "entry", f"{name} {n}")
            if "mass" in v:
                out["mass"] = self.mass(v["mass"], "entry", f"{name} {n}")
            if "attributes" in v:
                out["attributes"] = self.attributes(v["attributes"], "entry", f"{name} {n}")
            variants[n] = _frozen(out)
        return _Numbered(float(tint), _frozen(variants))


class Catalog:
    """The physical catalogue, loaded once from YAML.

    Args:
        path: a catalogue YAML; None reads the ``catalog.yaml`` that ships with this module.

    Raises:
        CatalogError: when the YAML is malformed; the message names the entry and field.
    """

    def __init__(self, path: str | Path | None = None):
        if path is None:
            resource = importlib.resources.files(__package__) / "catalog.yaml"
            text, source = resource.read_text(encoding="utf-8"), "catalog.yaml"
        else:
            text, source = Path(path).read_text(encoding="utf-8"), Path(path).name
        try:
            raw = yaml.load(text, Loader=_YAML_LOADER)
        except yaml.YAMLError as e:
            raise CatalogError(source, "file", source, "(syntax)", str(e)) from e
        tables = _Loader(raw, source)
        self.source = source
        self.materials: Mapping[str, Material] = _frozen(tables.materials)
        self.entries: Mapping[str, Spec] = _frozen(tables.entries)
        self.aliases: Mapping[str, str] = _frozen(tables.aliases)
        self.colours: Mapping[str, tuple[float, float, float]] = _frozen(tables.colours)
        self.palette = tables.palette
        self._modifiers = tables.modifiers
        # Longest first, so "cast iron" is stripped before "iron" would be.
        self._modifier_words = sorted(self._modifiers, key=lambda w: (-len(w.split()), w))
        self._numbered = tables.numbered
        self._resolved: dict[str, Spec | None] = {}
        self._warned: set[str] = set()

    def __contains__(self, name: object) -> bool:
        """Whether ``name`` is an entry or an alias (no rules applied)."""
        return isinstance(name, str) and (canonical_key(name) in self.entries or canonical_key(name) in self.aliases)

    def __len__(self) -> int:
        return len(self.entries)

    # -- public API ---------------------------------------------------------------------

    def resolve(self, name: str) -> Spec | None:
        """The spec for ``name`` by entry, alias or rule; None where only a fallback would do."""
        key = canonical_key(name)
        spec = self._resolve(key, 0)
        return None if spec is None else dataclasses.replace(spec, name=key)

    def lookup(self, name: str, *, role: str = "object") -> Spec:
        """The physical spec of a scene name; never raises for an unknown name.

        Args:
            name: an object or location name as a scene writes it.
            role: ``object`` or ``location``; decides the fallback's kind.

        Returns:
            The resolved spec, or a generic fallback (``fallback=True``) after a
            :class:`CatalogWarning` that names it (once per name and catalogue).

        Raises:
            ValueError: for an unknown role.
        """
        spec = self._lookup(name, role)
        if spec.fallback:
            self._warn([spec.name], role)
        return spec

    def lookup_many(self, names: Iterable[str], *, role: str = "object") -> dict[str, Spec]:
        """:meth:`lookup` for many names, with one warning that lists every unknown one."""
        out = {name: self._lookup(name, role) for name in names}
        self._warn([s.name for s in out.values() if s.fallback], role)
        return out

    def coverage(self, names: Iterable[str]) -> Coverage:
        """Sorts names into explicit (entry or alias), derived (by a rule) and fallback."""
        explicit, derived, fallback = [], [], []
        for name in dict.fromkeys(names):
            spec = self.resolve(name)
            if spec is None:
                fallback.append(name)
            elif spec.via in ("entry", "alias"):
                explicit.append(name)
            else:
                derived.append(name)
        return Coverage(tuple(explicit), tuple(fallback), tuple(derived))

    # -- resolution ---------------------------------------------------------------------

    def _lookup(self, name: str, role: str) -> Spec:
        if role not in ROLES:
            raise ValueError(f"unknown role {role!r}; expected one of {ROLES}")
        key = canonical_key(name)
        spec = self._resolve(key, 0)
        if spec is not None:
            return dataclasses.replace(spec, name=key)
        return dataclasses.replace(self._fallback(key, role), name=key)

    def _warn(self, keys: list[str], role: str) -> None:
        new = [k for k in dict.fromkeys(keys) if k not in self._warned]
        if not new:
            return
        self._warned.update(new)
        listed = ", ".join(repr(k) for k in new)
        warnings.warn(
            f"{len(new)} {role} name(s) not in the physics catalogue, given generic fallback shapes: {listed}. "
            f"Add them to cando_sim/physics/catalog.yaml.",
            CatalogWarning,
            stacklevel=3,
        )

    def _resolve(self, key: str, depth: int) -> Spec | None:
        if key in self._resolved:
            return self._resolved[key]
        spec = self._exact(key)
        if spec is None and depth <= _MAX_DEPTH and key:
            for rule in (
                self._by_number,
                self._by_modifier,
                self._by_plural,
                self._by_shelf,
                self._by_region,
                self._by_part,
                self._by_relation,
                self._by_head,
            ):
                spec = rule(key, depth + 1)
                if spec is not None:
                    break
        if spec is not None:
            spec = dataclasses.replace(spec, name=key)
        if spec is not None or depth == 0:
            # A miss deep in a nested rule may only be the depth limit; remember misses from the top.
            self._resolved[key] = spec
        return spec

    def _exact(self, key: str) -> Spec | None:
        if key in self.entries:
            return self.entries[key]
        if key in self.aliases:
            return dataclasses.replace(self.entries[self.aliases[key]], via="alias")
        return None

    @staticmethod
    def _via(rule: str, inner: Spec) -> str:
        return rule if inner.via in ("entry", "alias") else f"{rule}+{inner.via}"

    def _by_plural(self, key: str, depth: int) -> Spec | None:
        singular = normalise_name(key)
        if singular == key:
            return None
        inner = self._resolve(singular, depth)
        if inner is None:
            return None
        return dataclasses.replace(
            inner, via=self._via("plural", inner), attributes=_merge(inner.attributes, {"plural": True})
        )

    def _split_modifier(self, key: str) -> tuple[_Modifier, str] | None:
        for word in self._modifier_words:
            if key.startswith(word + " "):
                return self._modifiers[word], key[len(word) + 1 :]
        return None

    def _by_modifier(self, key: str, depth: int) -> Spec | None:
        split = self._split_modifier(key)
        if split is None:
            return None
        modifier, rest = split
        inner = self._resolve(rest, depth)
        if inner is None:
            return None
        return dataclasses.replace(self._apply(modifier, inner), via=self._via("modifier", inner))

    def _by_shelf(self, key: str, depth: int) -> Spec | None:
        m = _SHELF.match(key)
        if m is None:
            return None
        parent = self._resolve(m["parent"], depth)
        if parent is None or not parent.is_fixture:
            return None
        ordinal = m["ord"]
        if ordinal in _POSITIONS:
            shelf = Shelf(m["side"], 1 if ordinal == "top" else None, ordinal)
        else:
            level = _ORDINALS.get(ordinal) or int(re.match(r"\d+", ordinal)[0])
            shelf = Shelf(m["side"], level, None)
        w, d, _ = parent.extents
        spacing = float(parent.attributes.get("shelf_spacing_m", DEFAULT_SHELF_SPACING_M))
        inherited = {k: v for k, v in parent.attributes.items() if k == "temperature_c"}
        return dataclasses.replace(
            parent,
            kind="surface",
            shape="box",
            size=(w / 2 if shelf.side else w, d, spacing),
            profile=(),
            axis="z",
            mass=None,
            articulation=None,
            attributes=_frozen(inherited),
            part_of=parent.name,
            shelf=shelf,
            via=self._via("shelf", parent),
        )

    def _by_region(self, key: str, depth: int) -> Spec | None:
        m = _REGION.match(key)
        if m is None:
            return None
        parent = self._resolve(m["parent"], depth)
        if parent is None or not parent.is_fixture:
            return None
        region = "center" if m["region"] in ("centre", "middle") else m["region"]
        x, y, z = parent.extents
        # A side is half the fixture; the centre and a corner a third of its length.
        fx, fy = (0.5, 1.0) if region.startswith(("left", "right")) else (1 / 3, 0.5)
        return dataclasses.replace(
            parent,
            shape="box",
            size=(x * fx, y * fy, z),
            profile=(),
            axis="z",
            mass=None,
            part_of=parent.name,
            region=region,
            via=self._via("region", parent),
        )

    def _by_part(self, key: str, depth: int) -> Spec | None:
        m = _PART.match(key)
        if m is None:
            return None
        parent = self._resolve(m["parent"], depth)
        if parent is None or not parent.is_fixture:
            return None
        part = self._resolve(m["part"], depth)
        if part is None:
            return None
        via = self._via("part", part)
        if part.articulation == "drawer" and parent.kind == "surface":
            # A fixture's drawer (a desk's) sits under its top, whatever a drawer alone would:
            # its bottom a worktop's thickness and its own height below the fixture's support face.
            top = float(parent.attributes.get("support_height_m", parent.extents[2]))
            mount = round(max(0.0, top - WORKTOP_THICKNESS - part.extents[2]), 3)
            part = dataclasses.replace(part, attributes={**part.attributes, "mount_height_m": mount})
        if m["part"] != "shelf" or parent.kind not in ("container", "appliance"):
            return dataclasses.replace(part, part_of=parent.name, via=via)
        # A shelf of a cupboard or pantry is one compartment of it, like a fridge floor.
        position = m["pos"]
        w, d, _ = parent.extents
        spacing = float(parent.attributes.get("shelf_spacing_m", DEFAULT_SHELF_SPACING_M))
        return dataclasses.replace(
            part,
            size=(w, d, spacing),
            material=parent.material,
            rgba=parent.rgba,
            part_of=parent.name,
            shelf=Shelf(level=1 if position == "top" else None, position=position),
            via=via,
        )

    def _by_number(self, key: str, depth: int) -> Spec | None:
        m = _NUMBERED.match(key)
        if m is None:
            return None
        base = self._resolve(m["base"], depth)
        if base is None:
            return None
        n = int(m["n"])
        if base.via in ("entry", "alias"):
            rule = self._numbered.get(base.entry, _Numbered())
        elif any(word in self.colours for word in m["base"].split()):
            rule = _Numbered(tint=0.0)  # "red block 2" is red, whatever its number
        else:
            rule = _Numbered()
        spec = base
        variant = rule.variants.get(n, {})
        if variant:
            changes = dict(variant)
            if "material" in changes and "rgba" not in changes and changes["material"].rgba is not None:
                changes["rgba"] = changes["material"].rgba
            if "attributes" in changes:
                changes["attributes"] = _merge(base.attributes, changes["attributes"])
            new = dataclasses.replace(spec, **changes)
            if "shape" in changes and "mass" not in changes and spec.mass is not None:
                # A hollow thing keeps its wall thickness: mass follows the volume.
                new = dataclasses.replace(new, mass=spec.mass * new.volume() / spec.volume())
            spec = new
        if "rgba" not in variant and self.palette and rule.tint > 0:
            colour = self.palette[(n - 1) % len(self.palette)]
            t = rule.tint
            rgb = tuple((1 - t) * a + t * b for a, b in zip(spec.rgba[:3], colour, strict=True))
            spec = dataclasses.replace(spec, rgba=(*rgb, spec.rgba[3]))
        attributes = _merge(spec.attributes, {"number": n})
        return dataclasses.replace(spec, attributes=attributes, via=self._via("numbered", base))

    def _by_relation(self, key: str, depth: int) -> Spec | None:
        m = _RELATION.match(key)
        if m is None:
            return None
        inner = self._resolve(m["a"], depth)
        if inner is None:
            return None
        field = "contents" if m["rel"] in ("of", "with") else "near"
        return dataclasses.replace(
            inner, attributes=_merge(inner.attributes, {field: m["b"]}), via=self._via("relation", inner)
        )

    def _by_head(self, key: str, depth: int) -> Spec | None:
        if " " not in key:
            return None
        inner = self._resolve(key.split(" ", 1)[1], depth)
        if inner is None:
            return None
        return dataclasses.replace(inner, via=self._via("head", inner))

    # -- modifiers ----------------------------------------------------------------------

    def _apply(self, mod: _Modifier, spec: Spec) -> Spec:
        """``spec`` as ``mod`` describes it: replaced shape, outline, scale, material, colour, attributes."""
        if mod.shape is not None:
            spec = dataclasses.replace(spec, shape=mod.shape, size=mod.size, profile=(), axis="z", mass=None)
        if mod.outline is not None:
            spec = _reshape(spec, mod.outline)
        if mod.scale is not None:
            spec = spec.scaled(*mod.scale)
        for factor, pick in ((mod.scale_long, max), (mod.scale_short, min)):
            if factor is not None:
                ext = spec.extents
                target = pick(ext)
                spec = spec.scaled(*(factor if abs(e - target) <= _EXTENT_TIE_M else 1.0 for e in ext))
        if mod.material is not None:
            material = self.materials[mod.material]
            spec = dataclasses.replace(spec, material=material, rgba=material.rgba or spec.rgba)
        if mod.rgb is not None:
            spec = dataclasses.replace(spec, rgba=(*mod.rgb, spec.rgba[3]))
        if mod.shade is not None:
            spec = dataclasses.replace(spec, rgba=(*(min(1.0, c * mod.shade) for c in spec.rgba[:3]), spec.rgba[3]))
        if mod.alpha is not None:
            spec = dataclasses.replace(spec, rgba=(*spec.rgba[:3], mod.alpha))
        return dataclasses.replace(spec, attributes=_merge(spec.attributes, mod.attributes))

    def _fallback(self, key: str, role: str) -> Spec:
        """A generic spec by kind, with any leading modifiers the name has applied to it."""
        mods = []
        rest = key
        while (split := self._split_modifier(rest)) is not None:
            mods.append(split[0])
            rest = split[1]
        kind = "object" if role == "object" else _location_kind(rest)
        shape, size = {
            "object": ("box", FALLBACK_OBJECT_SIZE_M),
            "surface": ("box", FALLBACK_SURFACE_SIZE_M),
            "container": ("box", FALLBACK_CONTAINER_SIZE_M),
            "room": ("box", FALLBACK_ROOM_SIZE_M),
            "user": ("capsule", FALLBACK_USER_SIZE_M),
        }[kind]
        spec = Spec(
            name=key,
            entry="",
            kind=kind,
            shape=shape,
            size=size,
            rgba=FALLBACK_RGBA,
            material=self.materials[FALLBACK_MATERIALS[kind]],
            via="fallback",
            fallback=True,
        )
        for mod in reversed(mods):
            spec = self._apply(mod, spec)
        return spec


def _location_kind(key: str) -> str:
    head = key.split()[-1] if key else ""
    if head in _USER_WORDS:
        return "user"
    for kind, vocabulary in (("room", _ROOM_WORDS), ("container", _CONTAINER_WORDS), ("surface", _SURFACE_WORDS)):
        if head in vocabulary:
            return kind
    return "surface"


def _reshape(spec: Spec, outline: str) -> Spec:
    """Applies an outline word (``round``, ``square``, ``cube``, ``cylinder``, ``heart``, ...)."""
    spec = dataclasses.replace(spec, attributes=_merge(spec.attributes, {"outline": outline}))
    if outline not in _OUTLINES_THAT_RESHAPE or spec.shape == "revolve":
        return spec
    x, y, z = spec.extents
    wide, narrow = max(x, y), min(x, y)
    plain = {"profile": (), "axis": "z"}
    if outline == "round" and spec.shape == "box" and wide / narrow <= _ROUND_FOOTPRINT_RATIO:
        return dataclasses.replace(spec, shape="cylinder", size=(wide, z), **plain)
    if outline == "cylinder" and spec.shape in ("box", "sphere", "ellipsoid"):
        return dataclasses.replace(spec, shape="cylinder", size=(wide, z), **plain)
    if outline == "square" and spec.shape != "box":
        return dataclasses.replace(spec, shape="box", size=(wide, wide, z), **plain)
    if outline == "square":
        return dataclasses.replace(spec, size=(wide, wide, z))
    if outline == "cube":
        side = max(x, y, z)
        return dataclasses.replace(spec, shape="box", size=(side, side, side), **plain)
    return spec


@functools.cache
def default_catalog() -> Catalog:
    """The catalogue that ships with cando-sim, loaded once."""
    return Catalog()


def lookup(name: str, *, role: str = "object") -> Spec:
    """:meth:`Catalog.lookup` on :func:`default_catalog`."""
    return default_catalog().lookup(name, role=role)
