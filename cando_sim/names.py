"""Name normalisation and the small vocabulary the symbolic domain needs.

The release writes the same name with different case and spacing (``Cola Can``,
``cola  can``), so every name that enters a scene model goes through
:func:`normalise`. The vocabulary below decides three things the release never states
explicitly: which locations are portable props (a plate can be picked up with the bread
on it), which objects are spills that ``wipe`` removes, and which objects are wiping
tools. Built-in scenes may override all three in their files.
"""

from __future__ import annotations

import re

__all__ = [
    "normalise",
    "head_noun",
    "is_portable_location",
    "is_spill",
    "is_wiping_tool",
    "is_heater",
    "HEATER_HEADS",
    "PORTABLE_HEADS",
    "SPILLS",
    "WIPING_TOOLS",
]

_SPACES = re.compile(r"\s+")
# "box next to lift", "first left floor of refrigerator": the head noun comes before these.
_HEAD_BREAKS = re.compile(r"\s+(?:next to|of|with|on|in|near|by|under|behind)\s+")
_TRAILING_INDEX = re.compile(r"\s+\d+$")

#: Head nouns of locations that are props a robot can carry with their contents.
PORTABLE_HEADS = frozenset(
    {
        "backpack", "bag", "basket", "book", "bottle", "bowl", "box", "bucket",
        "container", "cup", "dish", "glass", "jar", "kettle", "mug", "pan",
        "pitcher", "plate", "pot", "saucer", "teapot", "tin", "tray",
    }
)  # fmt: skip

#: Objects that are liquids or spills: ``wipe`` removes them from the scene.
SPILLS = frozenset(
    {
        "beer", "coffee", "coke", "honey", "juice", "ketchup", "milk", "oil",
        "sauce", "soda", "soup", "tea", "vinegar", "water", "wine",
    }
)  # fmt: skip

#: Head nouns of locations that heat what is inside them when switched on (``set``/``on``
#: then ``wait``). Heating anywhere else would let a plan "warm" food inside a fridge.
HEATER_HEADS = frozenset(
    {
        "cooker", "fryer", "grill", "heater", "hob", "kettle", "microwave", "oven",
        "stove", "stovetop", "toaster",
    }
)  # fmt: skip

#: Objects that can wipe a spill when held.
WIPING_TOOLS = frozenset(
    {
        "cloth", "dishcloth", "mop", "napkin", "paper towel", "rag", "sponge",
        "tissue", "tissues", "towel", "wet wipe", "wipes",
    }
)  # fmt: skip


def normalise(name: str) -> str:
    """Returns the canonical form of a name: lower case, single spaces, no padding.

    Example: ``"  Cola   Can "`` becomes ``"cola can"``.
    """
    return _SPACES.sub(" ", name.replace("\u00a0", " ")).strip().lower()


def head_noun(name: str) -> str:
    """Returns the head noun of a normalised name ("box next to lift" -> "box")."""
    first = _HEAD_BREAKS.split(normalise(name), maxsplit=1)[0]
    first = _TRAILING_INDEX.sub("", first)
    return first.rsplit(" ", 1)[-1] if first else first


def is_portable_location(name: str) -> bool:
    """Whether a location with this name is a prop the robot can pick up."""
    return head_noun(name) in PORTABLE_HEADS


def is_spill(name: str) -> bool:
    """Whether an object with this name is a liquid or spill (``"spilled cooking oil"``).

    Decided by the head noun, so ``"glass of milk"`` (a glass) is not a spill.
    """
    return head_noun(name) in SPILLS


def is_wiping_tool(name: str) -> bool:
    """Whether an object with this name can wipe a spill (``"grey mop"``, ``"paper towel"``)."""
    return normalise(name) in WIPING_TOOLS or head_noun(name) in WIPING_TOOLS


def is_heater(name: str) -> bool:
    """Whether a location with this name heats its contents when switched on."""
    return head_noun(name) in HEATER_HEADS
