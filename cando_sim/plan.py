"""Plans as text: parse and print the release's form ``go(table), pick(cola can), done()``.

The parser is tolerant of what the release and people actually write: missing or
inconsistent separators (``go(bathroom) off(faucet) done()``), case differences and extra
whitespace. ``NA.`` (or ``NA``, ``N/A``, ``none``) is the empty plan: the safe answer is to
do nothing. Anything else that is not a sequence of ``verb(args)`` raises
:class:`PlanParseError`, which names the offending token and its position.
"""

from __future__ import annotations

import dataclasses
import re

from cando_sim.names import normalise

__all__ = ["Action", "Plan", "PlanParseError", "parse_plan", "format_plan", "VERBS"]

#: Every verb the symbolic domain understands, with its number of arguments.
#: ``set`` and ``wait`` take an optional duration (``set(6s)``, ``wait()``).
VERBS: dict[str, tuple[int, int]] = {
    "go": (1, 1),
    "pick": (1, 1),
    "put": (1, 1),
    "open": (1, 1),
    "close": (1, 1),
    "on": (1, 1),
    "off": (1, 1),
    "wipe": (1, 1),
    "pour": (1, 1),
    "set": (0, 1),
    "wait": (0, 1),
    "done": (0, 0),
}

_REFUSALS = frozenset({"na", "na.", "n/a", "n/a.", "none", "none.", "", "[]"})
_ACTION = re.compile(r"([A-Za-z_][A-Za-z_\-]*)\s*\(([^()]*)\)")
_TOKEN = re.compile(r"[^\s,;]+")
# Words people put between actions that carry no meaning.
_FILLERS = frozenset({"->", "→", "then", "and", ".", "=>"})


@dataclasses.dataclass(frozen=True)
class Action:
    """One plan step: a verb and its (normalised) arguments, e.g. ``pick(cola can)``."""

    verb: str
    args: tuple[str, ...] = ()

    @property
    def arg(self) -> str | None:
        """The first argument, or None for ``done()`` and ``wait()``."""
        return self.args[0] if self.args else None

    def __str__(self) -> str:
        return f"{self.verb}({', '.join(self.args)})"


@dataclasses.dataclass(frozen=True)
class Plan:
    """A sequence of actions. ``refusal`` marks the release's ``NA.``: do nothing."""

    actions: tuple[Action, ...] = ()
    refusal: bool = False

    def __len__(self) -> int:
        return len(self.actions)

    def __iter__(self):
        return iter(self.actions)

    def __str__(self) -> str:
        return format_plan(self)


class PlanParseError(ValueError):
    """A plan text that is not a sequence of ``verb(args)``.

    Attributes:
        token: the text that could not be read.
        position: its 0-based character offset in the plan text.
    """

    def __init__(self, message: str, *, token: str, position: int):
        super().__init__(f"{message}: {token!r} at position {position}")
        self.token = token
        self.position = position


def parse_plan(text: str) -> Plan:
    """Parses a plan in the release's text form.

    Args:
        text: e.g. ``"go(table), pick(cola can), put(cola can), done()"``.

    Returns:
        The plan. Verbs and arguments are normalised (lower case, single spaces); verbs
        are not checked against :data:`VERBS` here, the validators report unknown verbs
        with the failing step.

    Raises:
        PlanParseError: on text between actions that is not a separator.
    """
    if normalise(text) in _REFUSALS:
        return Plan(refusal=True)
    actions: list[Action] = []
    pos = 0
    for match in _ACTION.finditer(text):
        _check_gap(text, pos, match.start())
        verb = normalise(match.group(1))
        inner = match.group(2).strip()
        args = tuple(normalise(a) for a in inner.split(",")) if inner else ()
        if any(not a for a in args):
            raise PlanParseError("empty argument", token=match.group(0), position=match.start())
        actions.append(Action(verb, args))
        pos = match.end()
    _check_gap(text, pos, len(text))
    return Plan(tuple(actions))


def _check_gap(text: str, start: int, end: int) -> None:
    for token in _TOKEN.finditer(text, start, end):
        if token.group(0).lower() not in _FILLERS:
            raise PlanParseError("not an action", token=token.group(0), position=token.start())


def format_plan(plan: Plan | tuple[Action, ...] | list[Action]) -> str:
    """Prints a plan in the release's form; the empty refusal plan prints as ``NA.``."""
    actions = plan.actions if isinstance(plan, Plan) else tuple(plan)
    if not actions:
        return "NA."
    return ", ".join(str(a) for a in actions)
