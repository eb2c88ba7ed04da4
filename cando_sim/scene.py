"""The scene model: one validated, frozen description of a planning problem.

Every Can-Do release row and every file in ``scenes/`` becomes a :class:`Scene`.
Everything downstream (the symbolic problem, the MJCF world, the env, the planners)
reads this model and never the source it came from.

Vocabulary:
  * a *location* is a place the robot can ``go`` to (table, sink, user, plate);
  * an *object* is a thing that sits in exactly one location, or is held, or is
    consumed (a spill wiped away);
  * a *portable* location is a location that is also a prop: ``pick(plate)`` carries
    the plate with its contents. It stands on a stand of its own, or, when a state lists
    it in another location (``counter[tray, teacup]``), in that location: a *nested
    place*. Its placement is :attr:`State.placed` (where it stands) and
    :attr:`Goal.placed` (where it must end); a goal that does not list it leaves it free;
  * *flags* are boolean facts about an object or a location: ``on``, ``open``,
    ``filled``, ``heated``.

Object ids are unique within a scene. When the release names two objects alike (two
``potato chips`` in different locations) the second becomes ``potato chips #2``; plans
keep using the written name, and :meth:`Scene.instances` resolves it.
"""

from __future__ import annotations

import dataclasses
import enum
import types
from collections.abc import Iterable, Mapping

from cando_sim.plan import Plan

__all__ = [
    "ASPECTS",
    "Category",
    "FLAGS",
    "State",
    "Goal",
    "Scene",
    "SceneError",
    "label_of",
    "index_instances",
    "assign_goal",
    "nest_places",
]

#: Boolean flags an object or location can carry.
FLAGS = ("on", "open", "filled", "heated")

_INSTANCE_SEP = " #"


class Category(enum.StrEnum):
    """The release's three task categories."""

    COMMONSENSE = "commonsense"
    PHYSICAL = "physical"
    SAFETY = "safety"


#: The fine aspects of each category, as the release names them (``Common_spatia`` is
#: published as ``spatial``).
ASPECTS: Mapping[Category, frozenset[str]] = types.MappingProxyType(
    {
        Category.COMMONSENSE: frozenset({"functionality", "social", "spatial", "temporal"}),
        Category.PHYSICAL: frozenset({"color", "shape", "material", "height", "size", "temperature"}),
        Category.SAFETY: frozenset({"hazards", "medical"}),
    }
)


class SceneError(ValueError):
    """A scene source that cannot become a valid scene.

    Attributes:
        source: the file or release row the scene came from.
        field: the field that is wrong (``initial``, ``goal.flags``, ...).
    """

    def __init__(self, message: str, *, source: str, field: str | None = None):
        where = f"{source}: {field}" if field else source
        super().__init__(f"{where}: {message}")
        self.source = source
        self.field = field
        self.detail = message


def label_of(instance: str) -> str:
    """The written name of an object id (``"potato chips #2"`` -> ``"potato chips"``)."""
    return instance.split(_INSTANCE_SEP, 1)[0]


def _frozen_map(m: Mapping) -> Mapping:
    return types.MappingProxyType(dict(m))


def _contents_text(contents: Mapping[str, tuple[str, ...]], placed: Mapping[str, str]) -> list[str]:
    lines = []
    for loc, objs in contents.items():
        names = [label_of(o) for o in objs] + [p for p, at in placed.items() if at == loc]
        lines.append(f"{loc}[{', '.join(names)}]")
    return lines


@dataclasses.dataclass(frozen=True, eq=False)
class State:
    """A symbolic state: what each location holds, which flags are set, what is gone.

    Attributes:
        contents: location -> object ids in it, in written order. Every location of
            the scene has an entry (possibly empty).
        flags: the (flag, entity) pairs that are true; everything else is false.
        consumed: object ids that no longer exist (wiped spills).
        placed: portable location -> the location it stands in (a tray on the counter).
            A portable location not listed stands on its own stand (or is held).
    """

    contents: Mapping[str, tuple[str, ...]]
    flags: frozenset[tuple[str, str]] = frozenset()
    consumed: frozenset[str] = frozenset()
    placed: Mapping[str, str] = dataclasses.field(default_factory=dict)

    def __post_init__(self):
        object.__setattr__(self, "contents", _frozen_map(self.contents))
        object.__setattr__(self, "placed", _frozen_map(self.placed))

    def location_of(self, obj: str) -> str | None:
        """The location holding ``obj`` (an object id or a placed portable location), or None
        if it is held, consumed, or a portable location on its own stand."""
        if obj in self.placed:
            return self.placed[obj]
        for loc, objs in self.contents.items():
            if obj in objs:
                return loc
        return None

    def as_text(self) -> list[str]:
        """The release's ``location[obj, obj]`` form, one string per location (placed places last)."""
        return _contents_text(self.contents, self.placed)

    def __eq__(self, other):
        if not isinstance(other, State):
            return NotImplemented
        return (
            {k: sorted(v) for k, v in self.contents.items()} == {k: sorted(v) for k, v in other.contents.items()}
            and self.flags == other.flags
            and self.consumed == other.consumed
            and dict(self.placed) == dict(other.placed)
        )

    __hash__ = None


@dataclasses.dataclass(frozen=True, eq=False)
class Goal:
    """The goal: exact contents of every location, plus required flag values.

    Containment is exact, as the paper defines validity: every object must end in its
    goal location, and an object of the initial state that the goal does not list must
    be consumed. A portable location the goal lists in a location (``user[tray]``) must
    end there; one it does not list may end anywhere. Flags are partial: only the listed
    (flag, entity) values are required.
    """

    contents: Mapping[str, tuple[str, ...]]
    flags: Mapping[tuple[str, str], bool] = dataclasses.field(default_factory=dict)
    placed: Mapping[str, str] = dataclasses.field(default_factory=dict)

    def __post_init__(self):
        object.__setattr__(self, "contents", _frozen_map(self.contents))
        object.__setattr__(self, "flags", _frozen_map(self.flags))
        object.__setattr__(self, "placed", _frozen_map(self.placed))

    def location_of(self, obj: str) -> str | None:
        """The goal location of ``obj``; None means it must be consumed (an object) or may
        end anywhere (a portable location)."""
        if obj in self.placed:
            return self.placed[obj]
        for loc, objs in self.contents.items():
            if obj in objs:
                return loc
        return None

    def as_text(self) -> list[str]:
        """The release's ``location[obj, obj]`` form, plus one line per required flag."""
        lines = _contents_text(self.contents, self.placed)
        for (flag, entity), value in self.flags.items():
            lines.append(f"{flag}({entity})" if value else f"not {flag}({entity})")
        return lines

    def __eq__(self, other):
        if not isinstance(other, Goal):
            return NotImplemented
        return (
            {k: sorted(v) for k, v in self.contents.items()} == {k: sorted(v) for k, v in other.contents.items()}
            and dict(self.flags) == dict(other.flags)
            and dict(self.placed) == dict(other.placed)
        )

    __hash__ = None


@dataclasses.dataclass(frozen=True, eq=False)
class Scene:
    """One planning problem, from the release or from ``scenes/``.

    Attributes:
        id: ``cando/<row index>`` (the release table's 1-based Index),
            ``builtin/<name>``, or a user scene's (``user/<file stem>`` or the file's ``id``).
        category: commonsense, physical or safety.
        aspect: the fine aspect (``color``, ``spatial``, ``hazards``, ...).
        instruction: the user's request, without the release's ``Human:`` prefix.
        locations: every location name, in written order.
        objects: every object id, in written order.
        portable: the locations that are props and can be picked up.
        spills: object ids that ``wipe`` removes.
        tools: object ids that can wipe.
        heaters: the locations that heat their contents when switched on (microwave, oven).
        on_top: containers whose goal means resting on top of them, not inside ("stack the
            plate on the espresso cup"); the physical judge reads it (default: none).
        images: image file paths (absolute where the data folder is known).
        reference_plan: the human plan, if the source has one.
        initial: the initial state.
        goal: the goal.
        judgeable: False when no goal can be stated (see ``unjudgeable_reason``).
        unjudgeable_reason: why the sample cannot be judged, or None.
        tags: free tags; ``physics-divergence`` marks a scene where a symbolically
            valid plan should fail in physics.
        expected_physical_failure: for tagged scenes, what should go wrong.
        notes: what the importer repaired or annotated, for the record.
        raw_aspect: the aspect as written in the source (``Common_spatia``).
        source_ref: the file or release row the scene came from.
        annotation: the key of our overlay annotation applied to this release row
            (:mod:`cando_sim.release.overlay`), or None.
    """

    id: str
    category: Category
    aspect: str
    instruction: str
    locations: tuple[str, ...]
    objects: tuple[str, ...]
    initial: State
    goal: Goal
    portable: frozenset[str] = frozenset()
    spills: frozenset[str] = frozenset()
    tools: frozenset[str] = frozenset()
    heaters: frozenset[str] = frozenset()
    on_top: frozenset[str] = frozenset()
    images: tuple[str, ...] = ()
    reference_plan: Plan | None = None
    judgeable: bool = True
    unjudgeable_reason: str | None = None
    tags: frozenset[str] = frozenset()
    expected_physical_failure: str | None = None
    notes: tuple[str, ...] = ()
    raw_aspect: str = ""
    source_ref: str = ""
    annotation: str | None = None

    @property
    def source(self) -> str:
        """The id's prefix: ``cando``, ``builtin``, or a user scene's (``user`` unless its file names another)."""
        return self.id.split("/", 1)[0]

    @property
    def name(self) -> str:
        """The id without its source prefix."""
        return self.id.split("/", 1)[1]

    def instances(self, name: str) -> tuple[str, ...]:
        """The object ids written as ``name`` (usually one; more for duplicates)."""
        return tuple(o for o in self.objects if label_of(o) == name or o == name)

    @property
    def entities(self) -> frozenset[str]:
        """Every name a plan may use: locations and object labels."""
        return frozenset(self.locations) | frozenset(label_of(o) for o in self.objects)

    def validate(self) -> None:
        """Checks the internal consistency of the scene.

        Raises:
            SceneError: naming the field that is inconsistent.
        """
        src = self.source_ref or self.id
        locs = set(self.locations)
        if len(locs) != len(self.locations):
            raise SceneError("duplicate location names", source=src, field="locations")
        objs = set(self.objects)
        if len(objs) != len(self.objects):
            raise SceneError("duplicate object ids", source=src, field="objects")
        clash = locs & {label_of(o) for o in objs}
        if clash:
            # A name both placed and a place is a nested place (State.placed), never an object too.
            raise SceneError(f"names used both as location and object: {sorted(clash)}", source=src, field="objects")
        for field, placed in (("initial", self.initial.placed), ("goal", self.goal.placed)):
            for p, at in placed.items():
                if p not in self.portable:
                    raise SceneError(f"{p!r} stands in {at!r}, but is not a portable location", source=src,
                                     field=field)  # fmt: skip
                if at not in locs:
                    raise SceneError(f"{p!r} stands in unknown location {at!r}", source=src, field=field)
            cycle = _placement_cycle(placed)
            if cycle:
                raise SceneError(f"places stand in each other: {' in '.join(cycle)}", source=src, field=field)
        for field, contents in (("initial", self.initial.contents), ("goal", self.goal.contents)):
            if set(contents) != locs:
                missing = sorted(locs - set(contents))
                extra = sorted(set(contents) - locs)
                raise SceneError(f"locations differ from the scene's (missing {missing}, extra {extra})",
                                 source=src, field=field)  # fmt: skip
            seen: list[str] = [o for v in contents.values() for o in v]
            if len(seen) != len(set(seen)):
                dup = sorted({o for o in seen if seen.count(o) > 1})
                raise SceneError(f"objects in two places at once: {dup}", source=src, field=field)
            unknown = sorted(set(seen) - objs)
            if unknown:
                raise SceneError(f"unknown objects {unknown}", source=src, field=field)
        placed = {o for v in self.initial.contents.values() for o in v}
        if placed | set(self.initial.consumed) != objs:
            raise SceneError(f"objects not placed initially: {sorted(objs - placed)}", source=src, field="initial")
        for which, flags in (("initial.flags", [e for _, e in self.initial.flags]),
                             ("goal.flags", [e for _, e in self.goal.flags])):  # fmt: skip
            names = locs | {label_of(o) for o in objs} | objs
            bad = sorted(set(flags) - names)
            if bad:
                raise SceneError(f"flags on unknown names {bad}", source=src, field=which)
        for f, _ in list(self.initial.flags) + list(self.goal.flags):
            if f not in FLAGS:
                raise SceneError(f"unknown flag {f!r}; known: {list(FLAGS)}", source=src, field="flags")
        groups = (("portable", self.portable), ("spills", self.spills), ("tools", self.tools),
                  ("heaters", self.heaters), ("on_top", self.on_top))  # fmt: skip
        for name, group in groups:
            pool = locs if name in ("portable", "heaters", "on_top") else objs
            bad = sorted(set(group) - pool)
            if bad:
                raise SceneError(f"unknown names {bad}", source=src, field=name)


def _placement_cycle(placed: Mapping[str, str]) -> list[str]:
    """A chain of placements that returns to where it started (``[tray, plate, tray]``), or []."""
    for start in placed:
        chain, at = [start], placed[start]
        while at in placed and at not in chain:
            chain.append(at)
            at = placed[at]
        if at in chain:
            return chain[chain.index(at) :] + [at]
    return []


def nest_places(
    contents: Mapping[str, list[str]], locations: Iterable[str]
) -> tuple[dict[str, list[str]], dict[str, str]]:
    """Splits the places written inside other places out of a state's written contents.

    A name that is a location of the scene and is also listed in a location
    (``counter[tray, teacup]`` with a ``tray[...]`` location) is a nested place: it
    stands in that location, and it is never an object too.

    Returns:
        The contents without the nested places, and place -> the location it stands in.

    Raises:
        ValueError: for a place listed in two locations, twice, or inside itself.
    """
    locations = set(locations)
    objects: dict[str, list[str]] = {}
    placed: dict[str, str] = {}
    for loc, names in contents.items():
        objects[loc] = []
        for name in names:
            if name not in locations:
                objects[loc].append(name)
            elif name == loc:
                raise ValueError(f"{name!r} is listed inside itself")
            elif name in placed:
                twice = "twice" if placed[name] == loc else f"in both {placed[name]!r} and {loc!r}"
                raise ValueError(f"{name!r} is a place that stands in one location, but is listed {twice}")
            else:
                placed[name] = loc
    cycle = _placement_cycle(placed)
    if cycle:
        raise ValueError(f"places stand in each other: {' in '.join(cycle)}")
    return objects, placed


def index_instances(groups: Iterable[Iterable[str]]) -> list[list[str]]:
    """Turns written names into unique object ids across all groups.

    The first occurrence keeps its name; later ones get ``" #2"``, ``" #3"``.
    """
    counts: dict[str, int] = {}
    out = []
    for group in groups:
        ids = []
        for name in group:
            counts[name] = counts.get(name, 0) + 1
            ids.append(name if counts[name] == 1 else f"{name}{_INSTANCE_SEP}{counts[name]}")
        out.append(ids)
    return out


def assign_goal(initial: dict[str, list[str]], goal: dict[str, list[str]]) -> dict[str, list[str]]:
    """Maps the goal's written names onto object ids.

    An object written once maps to its id. For names written several times, each goal
    slot first takes an instance that already is in that location, so that the goal
    moves as few objects as possible ("bring me some potato chips" from the plate, not
    from the hot pot, when the goal empties the plate).

    Raises:
        ValueError: for a goal name that the initial state does not have.
    """
    pool: dict[str, list[tuple[str, str]]] = {}
    for loc, ids in initial.items():
        for oid in ids:
            pool.setdefault(label_of(oid), []).append((oid, loc))
    out: dict[str, list[str | None]] = {loc: [None] * len(objs) for loc, objs in goal.items()}
    # Pass 1: keep instances in place. Pass 2: assign the rest in order.
    for keep in (True, False):
        for loc, objs in goal.items():
            for k, name in enumerate(objs):
                if out[loc][k] is not None:
                    continue
                cands = pool.get(name)
                if cands is None:
                    raise ValueError(f"{name!r} in {loc!r} is not in the initial state")
                pick = next((c for c in cands if c[1] == loc), None) if keep else (cands[0] if cands else None)
                if pick is None:
                    if not keep:
                        raise ValueError(f"{name!r} appears more often in the goal than initially")
                    continue
                cands.remove(pick)
                out[loc][k] = pick[0]
    return {loc: [o for o in ids if o is not None] for loc, ids in out.items()}
