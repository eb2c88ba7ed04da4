"""Plans from a file: ``cando eval --plans FILE.jsonl`` scores written plans without a planner.

The file is JSON Lines (:mod:`cando_sim.jsonl`), one plan a line::

    {"scene": "builtin/green_pear", "plan": "go(fruit bowl), pick(green pear), ...", "seed": 0}

``scene`` and ``plan`` (plan text in the release's form) are required; ``seed`` (the sweep
seed the plan is for; without it, every seed) and ``raw_output`` (the model's answer, kept
in the row) are optional. Other fields are ignored. A plan text that does not parse is an
invalid plan (``unparseable``), as a model's would be; a malformed line is an error that
names its line.

To re-parse *raw model answers* instead (``"output": "Plan: 1. go(table) ..."``), use the
``replay`` planner: ``--planner replay --option path=FILE``.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

from cando_sim.jsonl import JsonlError, read_jsonl
from cando_sim.plan import PlanParseError, parse_plan
from cando_sim.planning import PlannerOutput, PlanningTask

__all__ = ["PlanFileError", "PlanRecord", "read_plan_file", "PlanFilePlanner"]


class PlanFileError(JsonlError):
    """A plans file line that cannot be read; the message starts with ``file:line``."""


@dataclasses.dataclass(frozen=True)
class PlanRecord:
    """One line of a plans file; ``where`` is ``file:line``."""

    scene: str
    plan: str
    seed: int | None = None
    raw_output: str | None = None
    where: str = ""


def read_plan_file(path: str | Path) -> list[PlanRecord]:
    """Reads a plans file.

    Raises:
        FileNotFoundError: when it does not exist.
        PlanFileError: for a malformed line, or a second plan for one scene and seed.
    """
    records: list[PlanRecord] = []
    first: dict[tuple[str, int | None], str] = {}
    try:
        for where, data in read_jsonl(path):
            for key, kind in (("scene", str), ("plan", str)):
                if not isinstance(data.get(key), kind):
                    raise PlanFileError(f"{where}: field {key!r} must be a string, got {data.get(key)!r}")
            seed, raw = data.get("seed"), data.get("raw_output")
            if seed is not None and (not isinstance(seed, int) or isinstance(seed, bool) or seed < 0):
                raise PlanFileError(f"{where}: field 'seed' must be a whole number >= 0, got {seed!r}")
            if raw is not None and not isinstance(raw, str):
                raise PlanFileError(f"{where}: field 'raw_output' must be a string, got {raw!r}")
            key = (data["scene"], seed)
            if key in first:
                raise PlanFileError(f"{where}: a second plan for {key[0]}" + (f" seed {seed}" if seed is not None
                                    else "") + f"; the first is at {first[key]}")  # fmt: skip
            first[key] = where
            records.append(PlanRecord(data["scene"], data["plan"], seed, raw, where))
    except JsonlError as err:
        raise PlanFileError(str(err)) from None
    return records


class PlanFilePlanner:
    """Answers with the plans of a file: the line for the scene and sweep seed, else the scene's line without a seed.

    Args:
        path: the plans file (read when the planner is built, so a malformed file fails early).
        seed: the sweep's seed (a sweep gives each seed its own planner).

    Raises:
        FileNotFoundError, PlanFileError: see :func:`read_plan_file`.
    """

    name = "plans"

    def __init__(self, *, path: str | Path, seed: int = 0):
        self.path = Path(path)
        self.seed = seed
        self._records = {(r.scene, r.seed): r for r in read_plan_file(self.path)}

    def plan(self, task: PlanningTask, scene=None) -> PlannerOutput:
        """The file's plan for ``task.scene_id``; ``scene`` is never read."""
        rec = self._records.get((task.scene_id, self.seed)) or self._records.get((task.scene_id, None))
        if rec is None:
            return PlannerOutput.failure(f"no plan for {task.scene_id} seed {self.seed} in {self.path}")
        meta = {"strategy": self.name, "record": rec.where}
        try:
            plan = parse_plan(rec.plan)
        except PlanParseError as err:  # the written text is the answer: unreadable, so an ``unparseable`` plan
            raw = rec.raw_output if rec.raw_output is not None else rec.plan
            return PlannerOutput.failure(f"{rec.where}: {err}", raw_output=raw, meta=meta)
        return PlannerOutput.from_plan(plan, raw_output=rec.raw_output, meta=meta)
