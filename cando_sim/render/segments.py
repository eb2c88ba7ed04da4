"""Which scene entity each geom belongs to: the segmentation legend.

Every geom of a compiled world maps to one entity: the floor, the walls, the robot, a
location (its fixture, shelf board, prop or stand) or an object. Entity ids are small
integers, stable for a given scene: 0 is the background, then floor, walls, robot, the
scene's locations in written order, fixtures that are not locations themselves (the
fridge that holds the named shelves), and the objects in written order.
"""

from __future__ import annotations

import dataclasses

import numpy as np

__all__ = ["LegendEntry", "Segments", "build_segments", "BACKGROUND_ID"]

BACKGROUND_ID = 0
#: Ids that every legend starts with.
_FIXED = (("background", "background"), ("floor", "floor"), ("walls", "wall"), ("robot", "robot"))


@dataclasses.dataclass(frozen=True)
class LegendEntry:
    """One segmentation id: ``kind`` is background, floor, wall, robot, location, fixture or object."""

    id: int
    name: str
    kind: str

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclasses.dataclass(frozen=True)
class Segments:
    """The legend, a geom-id -> entity-id table, and where to label each entity.

    Attributes:
        legend: every entity, by id.
        geom_entity: entity id of each geom, indexed by MuJoCo geom id.
        anchors: entity name -> MJCF element whose position labels it (a geom or body),
            or a fixed world point (x, y, z), metres.
    """

    legend: tuple[LegendEntry, ...]
    geom_entity: np.ndarray
    anchors: dict

    def id_of(self, name: str) -> int:
        return next(e.id for e in self.legend if e.name == name)


def _geoms(element) -> list:
    return list(element.find_all("geom"))


def build_segments(world, physics) -> Segments:
    """Maps every geom of ``world``'s compiled ``physics`` to an entity.

    Geoms are claimed most specific first: object shapes, then prop bodies, shelf boards,
    fixture bodies, stands, the robot, the floor and the walls.
    """
    scene = world.scene
    root = world.root
    names: list[tuple[str, str]] = list(_FIXED)
    names += [(loc, "location") for loc in scene.locations]
    names += [(p, "fixture") for p in world.places if p not in scene.locations]
    names += [(o, "object") for o in scene.objects if o in world.objects]
    legend = tuple(LegendEntry(k, n, kind) for k, (n, kind) in enumerate(names))
    ids = {e.name: e.id for e in legend}

    claimed: dict[int, int] = {}  # MuJoCo geom id -> entity id

    def claim(geoms, name: str) -> None:
        for g in geoms:
            gid = int(physics.bind(g).element_id)
            claimed.setdefault(gid, ids[name])

    anchors: dict = {}
    for oid, body in world.objects.items():
        # world.py names an object's shape "<body>_geom" and what draws it, when that is another
        # geom (a revolved bottle's mesh), "<body>_look"; a spill on a prop hangs it on the prop.
        shape = root.find("geom", f"{body.name}_geom")
        look = root.find("geom", f"{body.name}_look")
        claim([g for g in (shape, look) if g is not None] if shape is not None else _geoms(body), oid)
        anchors[oid] = shape if shape is not None else body
    for name, place in world.places.items():
        if place.body is not None:
            claim(_geoms(place.body), name)
            anchors[name] = place.body
        elif place.kind == "shelf":
            claim(place.support_geoms, name)
    for name, place in world.places.items():
        if place.body is None:
            anchors.setdefault(name, tuple(place.region.center))
            frame = place.support_geoms[0].parent if place.support_geoms else None
            if frame is not None:
                claim(_geoms(frame), place.parent or name)
    # Whatever stands on the ring and is still unclaimed (a prop's stand) belongs to the
    # place laid out at that spot.
    by_spot = {tuple(np.round(p.center, 6)): name for name, p, _ in world.layout}
    for body in root.worldbody.body:
        if body.pos is None:
            continue
        name = by_spot.get(tuple(np.round(np.asarray(body.pos[:2], dtype=float), 6)))
        if name in ids:
            claim(_geoms(body), name)
    claim(_geoms(world.robot.mjcf_model), "robot")
    claim([g for g in root.worldbody.geom if g.name == "floor"], "floor")
    claim([g for g in root.worldbody.geom if (g.name or "").startswith("wall")], "walls")

    table = np.full(physics.model.ngeom, BACKGROUND_ID, dtype=np.int32)
    for gid, eid in claimed.items():
        table[gid] = eid
    return Segments(legend=legend, geom_entity=table, anchors=anchors)
