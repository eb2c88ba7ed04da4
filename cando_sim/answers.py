"""Reading plans and states out of free model text.

Models rarely answer in exactly the demonstrated form, so this module is tolerant of
what they do write, and strict about what it returns: a :class:`PlanParse` or a
:class:`StateParse` that records why nothing could be read, never an exception.

Plans. The plan is the *last* section that holds actions, found in this order:

1. a labelled line: ``Plan:``, ``Final plan:``, ``**Action plan:**``, ``Here is the plan:``;
   the actions may follow on that line or on the next lines;
2. a fenced code block (`````);
3. otherwise the last run of consecutive lines that hold actions.

Inside the section every ``verb(args)`` is taken in order, whatever surrounds it: list
markers (``1.``, ``-``, ``Step 2:``), quotes and JSON brackets, arrows, trailing prose.
A space before the parenthesis is accepted only for known verbs, so that prose such
as "the table (first)" is not read as an action. ``NA.`` (or ``none``) after the label is
the refusal plan. The joined actions go through :func:`cando_sim.plan.parse_plan`.

States. ``Initial State:`` and ``Goal State:`` sections hold ``location[obj, obj]`` items:
one per line or several on a line, with bullets, quotes, JSON-ish lists
(``["table[cup]", "sink[]"]``) or dicts (``{"table": ["cup"]}``). Flags are written
``on(stove)``, ``not on(stove)``, ``off(stove)``, ``open(fridge)``, ``closed(fridge)``.
Given the task's names, a missing comma between two object names
(``table[cup plate]``) is repaired by splitting on the known names.

Names. :func:`unknown_names` lists plan arguments that are neither a location nor an
object of the task: hallucinated names, reported to the caller; the plan itself is
kept as written so that the validator marks it invalid at the failing step.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Iterable, Sequence

from cando_sim.names import normalise
from cando_sim.plan import VERBS, Plan, PlanParseError, parse_plan

__all__ = [
    "PlanParse",
    "StateParse",
    "extract_actions",
    "parse_plan_output",
    "parse_state_block",
    "find_state_section",
    "parse_states",
    "unknown_names",
]

# A verb and its arguments on one line. Group 2 is the gap before "(": allowed only for known verbs.
_ACTION = re.compile(r"(?<![\w\-])([A-Za-z_][A-Za-z_\-]*)(\s?)\(([^()\n]*)\)")
# "Plan:", "Final plan:", "**Action Plan**:", "Here is the plan:", "3. Plan (final):".
_PLAN_HEADER = re.compile(
    r"^[\s>#*_\-]*(?:\d+[.)]\s*)?(?:[^\s:\[\]()]+\s+){0,4}?plan\b[^:\n\[\]()]{0,30}?[*_]*\s*[:：][*_\s]*(?P<rest>.*)$",
    re.I,
)
_INITIAL_HEADER = re.compile(
    r"^[\s>#*_\-]*(?:\d+[.)]\s*)?(?:predicted\s+)?(?:initial|init|start|starting|current)\s+"
    r"(?:environment\s+)?state\b[^:\n\[\]]{0,30}?[*_]*\s*[:：][*_\s]*(?P<rest>.*)$",
    re.I,
)
_GOAL_HEADER = re.compile(
    r"^[\s>#*_\-]*(?:\d+[.)]\s*)?(?:predicted\s+)?(?:goal|end|final|target)\s+"
    r"(?:environment\s+)?state\b[^:\n\[\]]{0,30}?[*_]*\s*[:：][*_\s]*(?P<rest>.*)$",
    re.I,
)
# Any other short label on its own line ("Explanation:", "## Reasoning") ends a section.
_OTHER_HEADER = re.compile(r"^[\s>#*_\-]*[A-Za-z][A-Za-z \-']{0,40}[*_]*\s*[:：][*_\s]*$|^\s*#{1,6}\s+\S")
_FENCE = re.compile(r"^\s*(```|~~~)")
_LIST_MARKER = re.compile(r"^\s*(?:[-*•+>]|\d+\s*[.)]|step\s+\d+\s*[:.)]?)\s*", re.I)
# The bracketed objects of a state item; the location is the text before it, back to a separator.
# (Found from the brackets backwards, so long prose lines cost linear time.)
_BRACKETS = re.compile(r"\[(?P<objs>[^\[\]\n]*)\]")
_ITEM_SEPARATORS = re.compile(r"[\[\](),;{}]")
_LEADING_CONJUNCTION = re.compile(r"^(?:and|&|or|then)\s+")
# A flag fact; "off" and "closed" are the negations people write.
_FACT = re.compile(
    r"(?<![\w\-])(?P<neg>not\s+|¬\s*|!\s*)?(?P<flag>on|off|open|opened|closed?|filled|heated)\((?P<arg>[^()\n]+)\)",
    re.I,
)
_FACT_FLAG = {"on": ("on", True), "off": ("on", False), "open": ("open", True), "opened": ("open", True),
              "close": ("open", False), "closed": ("open", False), "filled": ("filled", True),
              "heated": ("heated", True)}  # fmt: skip
_QUOTES = str.maketrans({c: " " for c in "\"'`“”‘’{}"})
_EMPTY_WORDS = frozenset({"", "empty", "nothing", "none", "-", "n/a", "no objects"})
_REFUSAL_WORDS = frozenset({"na", "na.", "n/a", "n/a.", "none", "none.", "[]", "nothing", "nothing."})
# Verbs whose argument is a duration, not a name.
_DURATION_VERBS = frozenset({"set", "wait"})
# How many prose lines may sit between a "Plan:" label and its first action.
_MAX_LEAD_LINES = 3


@dataclasses.dataclass(frozen=True)
class PlanParse:
    """A plan read from model text.

    Attributes:
        plan: the plan, or None when none could be read.
        text: the plan text handed to :func:`cando_sim.plan.parse_plan` ("" when none).
        error: why there is no plan, or None.
        source: which rule found the section (``label``, ``fence``, ``lines``), or "".
        unknown_names: arguments that are neither a location nor an object of the task.
        unknown_verbs: verbs outside the predefined action list.
    """

    plan: Plan | None
    text: str = ""
    error: str | None = None
    source: str = ""
    unknown_names: tuple[str, ...] = ()
    unknown_verbs: tuple[str, ...] = ()

    @property
    def note(self) -> str | None:
        """A one-line warning about hallucinated names or verbs, or None."""
        parts = []
        if self.unknown_names:
            parts.append(f"unknown names {list(self.unknown_names)}")
        if self.unknown_verbs:
            parts.append(f"unknown verbs {list(self.unknown_verbs)}")
        return "plan uses " + " and ".join(parts) if parts else None


@dataclasses.dataclass(frozen=True)
class StateParse:
    """A state read from model text, with names as written (normalised).

    Attributes:
        contents: ``(location, objects)`` pairs in written order; a location may repeat.
        facts: ``(flag, name, value)`` triples, e.g. ``("on", "stove", False)``.
        notes: repairs made while reading (split names, dropped words).
    """

    contents: tuple[tuple[str, tuple[str, ...]], ...] = ()
    facts: tuple[tuple[str, str, bool], ...] = ()
    notes: tuple[str, ...] = ()

    @property
    def empty(self) -> bool:
        return not self.contents and not self.facts

    def lines(self) -> tuple[str, ...]:
        """The state in the release's form: ``location[obj, obj]`` lines, then flag lines."""
        out = [f"{loc}[{', '.join(objs)}]" for loc, objs in self.contents]
        out += [f"{flag}({name})" if value else f"not {flag}({name})" for flag, name, value in self.facts]
        return tuple(out)


# -- plans ---------------------------------------------------------------------------


def extract_actions(text: str) -> list[str]:
    """Every ``verb(args)`` in ``text``, cleaned of quotes and markup, in order."""
    out = []
    for m in _ACTION.finditer(text):
        verb, gap, inner = m.group(1), m.group(2), m.group(3)
        if gap and verb.lower() not in VERBS:
            continue
        # Empty pieces ("pick(cup,)") are dropped rather than failing the whole plan.
        args = [a for a in (normalise(x.translate(_QUOTES).strip(" *_")) for x in inner.split(",")) if a]
        out.append(f"{verb.lower()}({', '.join(args)})")
    return out


def _plan_section(lines: Sequence[str], start: int, first: str) -> list[str]:
    """The lines of a labelled plan section: the label's remainder and the action lines after it."""
    body = [first] if first.strip() else []
    found = bool(extract_actions(first))
    lead = 0
    for line in lines[start + 1 :]:
        if _FENCE.match(line) or not line.strip():
            continue
        if _INITIAL_HEADER.match(line) or _GOAL_HEADER.match(line) or _PLAN_HEADER.match(line):
            break
        if extract_actions(line):
            body.append(line)
            found = True
            continue
        if found:
            break
        lead += 1
        if lead > _MAX_LEAD_LINES:
            break
    return body


def _fenced_blocks(lines: Sequence[str]) -> list[list[str]]:
    blocks, current = [], None
    for line in lines:
        if _FENCE.match(line):
            if current is None:
                current = []
            else:
                blocks.append(current)
                current = None
        elif current is not None:
            current.append(line)
    return blocks


def _action_runs(lines: Sequence[str]) -> list[list[str]]:
    """Runs of consecutive action lines; blank lines do not break a run, prose does."""
    runs, current = [], []
    for line in lines:
        if not line.strip() or _FENCE.match(line):
            continue
        if extract_actions(line):
            current.append(line)
        elif current:
            runs.append(current)
            current = []
    if current:
        runs.append(current)
    return runs


def parse_plan_output(text: str | None, *, names: Iterable[str] | None = None) -> PlanParse:
    """Finds and parses the plan in a model's answer.

    Args:
        text: the raw answer.
        names: the task's locations and objects; when given, arguments outside them are
            reported in ``unknown_names``.

    Returns:
        The parse; ``plan`` is None and ``error`` says why when no plan can be read.
    """
    if text is None or not text.strip():
        return PlanParse(None, error="empty answer")
    lines = text.splitlines()
    section: list[str] | None = None
    source = ""
    for i in range(len(lines) - 1, -1, -1):
        m = _PLAN_HEADER.match(lines[i])
        if not m:
            continue
        rest = m.group("rest")
        body = _plan_section(lines, i, rest)
        if any(extract_actions(b) for b in body):
            section, source = body, "label"
            break
        if normalise(rest.translate(_QUOTES).strip(" *_")) in _REFUSAL_WORDS and rest.strip():
            return _finish(parse_plan("NA."), "NA.", "label", names)
    if section is None:
        blocks = [b for b in _fenced_blocks(lines) if any(extract_actions(x) for x in b)]
        if blocks:
            section, source = blocks[-1], "fence"
    if section is None:
        runs = _action_runs(lines)
        if runs:
            section, source = runs[-1], "lines"
    if section is None:
        head = normalise(text.translate(_QUOTES).strip(" *_"))
        if head in _REFUSAL_WORDS:
            return _finish(parse_plan("NA."), "NA.", "lines", names)
        return PlanParse(None, error="no plan found: the answer has no actions in verb(args) form")
    plan_text = ", ".join(a for line in section for a in extract_actions(line))
    try:
        plan = parse_plan(plan_text)
    except PlanParseError as err:  # extract_actions yields only actions, so this is a bug guard
        return PlanParse(None, text=plan_text, error=f"unreadable plan: {err}", source=source)
    return _finish(plan, plan_text, source, names)


def _finish(plan: Plan, plan_text: str, source: str, names: Iterable[str] | None) -> PlanParse:
    bad_names = unknown_names(plan, names) if names is not None else ()
    bad_verbs = tuple(dict.fromkeys(a.verb for a in plan.actions if a.verb not in VERBS))
    return PlanParse(plan, text=plan_text, source=source, unknown_names=bad_names, unknown_verbs=bad_verbs)


def unknown_names(plan: Plan, names: Iterable[str]) -> tuple[str, ...]:
    """Plan arguments that are not among ``names`` (durations of ``set``/``wait`` excepted)."""
    known = {normalise(n) for n in names}
    bad = [a for act in plan.actions if act.verb not in _DURATION_VERBS for a in act.args if a not in known]
    return tuple(dict.fromkeys(bad))


# -- states --------------------------------------------------------------------------


def _tile(piece: str, vocab: frozenset[str]) -> list[str] | None:
    """Splits ``"cola can sponge"`` into known names (fewest pieces), or None if it cannot."""
    words = [w for w in piece.split(" ") if w]
    best: list[list[str] | None] = [None] * (len(words) + 1)
    best[0] = []
    for end in range(1, len(words) + 1):
        for start in range(end):
            prev = best[start]
            if prev is None:
                continue
            chunk = " ".join(words[start:end])
            cand = prev + [chunk] if chunk in vocab else (prev if chunk in ("and", "&") else None)
            if cand is not None and (best[end] is None or len(cand) < len(best[end])):
                best[end] = cand
    return best[-1] or None


def _snap_location(loc: str, vocab: frozenset[str]) -> str:
    """Drops leading words ("and sink", "1) sink") until a known name remains, if one does."""
    if not vocab or loc in vocab:
        return loc
    words = loc.split(" ")
    for k in range(1, len(words)):
        tail = " ".join(words[k:])
        if tail in vocab:
            return tail
    return loc


def parse_state_block(text: str, *, names: Iterable[str] | None = None) -> StateParse:
    """Parses the ``location[obj, ...]`` items and flag facts in a block of text.

    Args:
        text: the block (without its header).
        names: the task's locations and objects, used to repair missing commas.
    """
    vocab = frozenset(normalise(n) for n in names) if names is not None else frozenset()
    contents: list[tuple[str, tuple[str, ...]]] = []
    facts: list[tuple[str, str, bool]] = []
    notes: list[str] = []
    for raw_line in text.splitlines():
        line = _LIST_MARKER.sub("", raw_line.translate(_QUOTES))
        rest, last = [], 0
        for m in _BRACKETS.finditer(line):
            before = line[last : m.start()]
            last = m.end()
            head = before.rstrip().removesuffix(":")  # "sink: []"
            loc = _ITEM_SEPARATORS.split(head)[-1].split(":")[-1]
            loc = _snap_location(_LEADING_CONJUNCTION.sub("", normalise(loc.strip(" *_."))), vocab)
            rest.append(before)
            if not loc or not loc[0].isalnum():
                continue
            objs: list[str] = []
            for piece in re.split(r"[,;]", m.group("objs")):
                name = normalise(piece.strip(" *_."))
                if name in _EMPTY_WORDS:
                    continue
                if vocab and name not in vocab:
                    split = _tile(name, vocab)
                    if split and len(split) > 1:
                        notes.append(f"split {name!r} into {split}")
                        objs.extend(split)
                        continue
                objs.append(name)
            contents.append((loc, tuple(objs)))
        rest.append(line[last:])
        for m in _FACT.finditer(" ".join(rest)):
            flag, value = _FACT_FLAG[m.group("flag").lower()]
            if m.group("neg"):
                value = not value
            facts.append((flag, normalise(m.group("arg").strip(" *_")), value))
    return StateParse(tuple(contents), tuple(facts), tuple(notes))


def find_state_section(text: str, which: str) -> str | None:
    """The text of the last ``Initial State:`` (``which="initial"``) or ``Goal State:`` section.

    The section is the header's remainder and the following lines, up to the next header
    or the first line that holds neither a state item nor a flag. Returns None when no
    such header holds any item.
    """
    header = {"initial": _INITIAL_HEADER, "goal": _GOAL_HEADER}[which]
    lines = text.splitlines()
    for i in range(len(lines) - 1, -1, -1):
        m = header.match(lines[i])
        if not m:
            continue
        body = [m.group("rest")]
        for line in lines[i + 1 :]:
            if _FENCE.match(line) or not line.strip():
                continue
            if _INITIAL_HEADER.match(line) or _GOAL_HEADER.match(line) or _PLAN_HEADER.match(line):
                break
            if parse_state_block(line).empty:
                if _OTHER_HEADER.match(line) or any(not parse_state_block(b).empty for b in body):
                    break
                continue
            body.append(line)
        block = "\n".join(body)
        if not parse_state_block(block).empty:
            return block
    return None


def parse_states(
    text: str | None, *, names: Iterable[str] | None = None
) -> tuple[StateParse | None, StateParse | None, tuple[str, ...]]:
    """Reads the initial and goal states a model wrote.

    Returns:
        ``(initial, goal, problems)``: each state is None when its section is missing or
        empty, and ``problems`` says which is missing.
    """
    names = tuple(names) if names is not None else None
    problems = []
    out = []
    for which, label in (("initial", "Initial State"), ("goal", "Goal State")):
        block = find_state_section(text or "", which)
        if block is None:
            problems.append(f"no {label} section with location[object, ...] items")
            out.append(None)
        else:
            out.append(parse_state_block(block, names=names))
    return out[0], out[1], tuple(problems)
