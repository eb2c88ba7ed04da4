"""Facts that have no physical carrier yet, kept in one explicit place.

Most symbolic facts are read from the world: where a thing is from its pose and contacts,
``on`` from a knob's angle, ``open`` from a door's or a drawer's joint. A few have no
physical carrier in the simulation yet: heat, and what the liquids' particles
(:mod:`.liquids`) say at the end of a pour or a wipe: where a scene's liquid is, and what
a pour filled.
The primitives update those here, and the judge reads them here and nowhere else: it never
reads the Controller's attributes. The judge's rules table lists which facts are carried
this way.
"""

from __future__ import annotations

import dataclasses

__all__ = ["WorldFacts"]


@dataclasses.dataclass
class WorldFacts:
    """The facts the primitives record because physics cannot show them yet.

    Attributes:
        liquids: liquid id -> the location holding it (moved by ``pour``), None once wiped.
        filled: what a pour filled.
        heated: objects that sat in a switched-on heater through a ``wait``.
        timers: heaters switched on by ``set``; their timers switch them off after a wait.
    """

    liquids: dict[str, str | None] = dataclasses.field(default_factory=dict)
    filled: set[str] = dataclasses.field(default_factory=set)
    heated: set[str] = dataclasses.field(default_factory=set)
    timers: set[str] = dataclasses.field(default_factory=set)

    @classmethod
    def initial(cls, world) -> WorldFacts:
        """The facts at the start of a world: its liquids where the scene puts them."""
        return cls(liquids=dict(world.liquids))

    def flags(self) -> frozenset[tuple[str, str]]:
        """The flags these facts make true: ``filled`` and ``heated``."""
        return frozenset({("filled", t) for t in self.filled} | {("heated", o) for o in self.heated})
