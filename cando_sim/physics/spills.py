"""Spills as patches of pieces: what a wipe takes up, piece by piece, and where each piece is.

A scene's liquid at a level of a place (``table[coke]``, ``frying pan[used frying oil]``)
is a disc of :data:`~cando_sim.physics.dimensions.PUDDLE_RADIUS` tiled with thin square
pieces :data:`SPILL_CELL_M` wide, drawn in the liquid's colour, on the surface that holds
it (a fixed surface, or a portable place's base, which carries them as it moves). The
pieces never collide: they add no contacts and no solver rows, and a world with a spill
steps as fast as one without.

A wipe (:mod:`.verbs.wiping`) takes up every piece that lies under the held tool's
*contact footprint*, read from the tool's contacts with the surface while it sweeps; a
taken piece belongs to the tool and is no longer drawn. :func:`spill_fractions` says, for
every spill, which fraction of its pieces each tool took up and which lies where it
started. A pour is still bookkeeping (:mod:`.verbs.pouring`): a portable place poured out
hides its liquid's pieces, and the pieces count where the pour put the liquid.

What was taken up lives with each physics instance (a weak map keyed by it, so one world
can run several episodes side by side): :func:`reset` draws every piece again and forgets
what was taken.
"""

from __future__ import annotations

import dataclasses
import math
import weakref

import numpy as np

from cando_sim.physics.dimensions import PUDDLE_RADIUS

__all__ = ["Spill", "add_spill", "geom_ids", "reset", "taken", "take", "hide", "spill_fractions", "SPILL_CELL_M"]

#: A spill's pieces are squares this wide, metres (a sponge's 7 cm face covers a dozen).
SPILL_CELL_M = 0.02
#: A piece is this thick, metres: a film on its surface, under a wipe's contact plane.
SPILL_THICKNESS = 0.001


@dataclasses.dataclass
class Spill:
    """One liquid as a patch of pieces.

    Attributes:
        name: the scene's object id of the liquid.
        start: the place holding it at the start.
        rgba: its colour (its catalogue spec's).
        geoms: the pieces' MJCF geoms (on the spill's own static body, or a prop's).
    """

    name: str
    start: str
    rgba: tuple
    geoms: list = dataclasses.field(default_factory=list)

    @property
    def count(self) -> int:
        return len(self.geoms)


def add_spill(
    body, name: str, rgba, start: str, surface_z: float, radius: float = PUDDLE_RADIUS, on_surface=None
) -> Spill:
    """A disc of thin, drawn, non-colliding pieces on ``body``, its surface at ``surface_z``
    in the body's frame, at most ``radius`` from its middle (metres; a small bowl's floor
    holds a smaller patch). ``on_surface(x, y)``, given a piece's centre in the body's frame,
    says whether the surface is under it: a spill laid near a table's edge stops at the edge
    (a piece in the air could never be wiped). At least one piece, however small the floor."""
    spill = Spill(name, start, tuple(float(c) for c in rgba))
    half = SPILL_CELL_M / 2
    ticks = np.arange(-radius + half, radius, SPILL_CELL_M)
    ticks = ticks - ticks.mean() if len(ticks) else np.array([0.0])
    for i, x in enumerate(ticks):
        for j, y in enumerate(ticks):
            if math.hypot(x, y) > max(radius, half) or (on_surface is not None and not on_surface(x, y)):
                continue
            centre = (float(x), float(y), surface_z + SPILL_THICKNESS / 2)
            # Drawn 2 % short of touching, so the patch reads as one film with fine seams.
            geom = body.add("geom", name=f"{body.name}_spill{i}_{j}", type="box",
                            size=(half * 0.98, half * 0.98, SPILL_THICKNESS / 2), pos=centre, rgba=spill.rgba,
                            contype=0, conaffinity=0, group=2, mass=0.0)  # fmt: skip
            spill.geoms.append(geom)
    if not spill.geoms:
        raise ValueError(f"spill {name!r}: no piece of its patch lies on {start}")
    return spill


class _Pieces:
    """The spills of one physics instance: their pieces' geom ids and what was taken up."""

    def __init__(self, world, physics):
        self.geoms = {n: np.array([physics.bind(g).element_id for g in s.geoms], dtype=int)
                      for n, s in world.spills.items()}  # fmt: skip
        self.taken: dict[str, dict[int, str]] = {}  # spill -> {piece index: the tool that took it}


_PIECES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _pieces(world, physics) -> _Pieces:
    found = _PIECES.get(physics)
    if found is None:
        found = _PIECES[physics] = _Pieces(world, physics)
    return found


def geom_ids(world, physics, spill: str) -> np.ndarray:
    """The MuJoCo geom ids of a spill's pieces."""
    return _pieces(world, physics).geoms[spill]


def taken(world, physics, spill: str) -> dict[int, str]:
    """The pieces of ``spill`` taken up so far: piece index -> the tool that took it."""
    return _pieces(world, physics).taken.setdefault(spill, {})


def take(world, physics, spill: str, pieces, tool: str) -> None:
    """``tool`` takes up the pieces ``pieces`` (indices) of ``spill``: they are no longer drawn."""
    got, ids = taken(world, physics, spill), geom_ids(world, physics, spill)
    for k in pieces:
        if int(k) not in got:
            got[int(k)] = tool
            physics.model.geom_rgba[ids[int(k)], 3] = 0.0


def hide(world, physics, spill: str) -> None:
    """No piece of ``spill`` is drawn (a portable place poured out)."""
    physics.model.geom_rgba[geom_ids(world, physics, spill), 3] = 0.0


def reset(world, physics) -> None:
    """Back to the start: every piece drawn again, none taken up."""
    state = _pieces(world, physics)
    for name, spill in world.spills.items():
        physics.model.geom_rgba[state.geoms[name], 3] = spill.rgba[3]
    state.taken.clear()


def spill_fractions(world, physics, facts) -> dict[str, dict[str, float]]:
    """``{spill: {holder: fraction}}``: the fraction of each spill's pieces each tool took up,
    and the rest where the liquid is now (its start, or where a pour moved it; ``facts`` is
    the :class:`~cando_sim.physics.facts.WorldFacts` of the run). The fractions of a spill sum to 1."""
    out = {}
    for name, spill in world.spills.items():
        got = taken(world, physics, name)
        counts: dict[str, int] = {}
        for tool in got.values():
            counts[tool] = counts.get(tool, 0) + 1
        rest = spill.count - len(got)
        if rest:
            where = facts.liquids.get(name, spill.start) or spill.start
            counts[where] = counts.get(where, 0) + rest
        out[name] = {h: round(c / spill.count, 4) for h, c in sorted(counts.items(), key=lambda kv: -kv[1])}
    return out
