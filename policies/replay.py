"""Re-scoring recorded model answers: published runs replayed without calling any model.

A record file is JSON Lines, one object per line::

    {"scene": "cando/12", "planner": "neuroground", "output": "Initial State: ...", "seed": 0}

``scene`` and ``output`` are required (``output`` may be null for a call that failed,
with the reason in ``error``); ``planner`` and ``seed`` are optional. Blank lines and
lines starting with ``#`` are skipped (:func:`cando_sim.jsonl.read_jsonl`, the reader
``cando eval --plans`` uses for exact plan text).

Each answer is read with the parsing the live planner uses: NeuroGround answers go
through :func:`policies.neuroground.ground_answer` again (so the engine re-plans on the
recorded states), every other answer through :func:`cando_sim.answers.parse_plan_output`.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

from cando_sim.answers import parse_plan_output
from cando_sim.jsonl import JsonlError, read_jsonl
from cando_sim.planning import PlannerOutput, PlanningTask
from cando_sim.scene import Scene
from policies.neuroground import ground_answer
from policies.strategies import plan_output, task_names

__all__ = ["ReplayError", "Record", "read_records", "ReplayPlanner"]

#: Planner names whose answers are NeuroGround answers, and whether the engine re-plans.
_GROUNDED = {"neuroground": True, "neuroground-noengine": False}


class ReplayError(ValueError):
    """A record file that cannot be read; the message names ``file:line``."""


@dataclasses.dataclass(frozen=True)
class Record:
    """One recorded answer.

    Attributes:
        scene: the scene id.
        planner: the strategy that produced it (``direct``, ``neuroground``, ...), or None.
        output: the model's raw answer, or None when the call failed.
        seed: the sampling seed, if recorded.
        error: the recorded failure, if any.
        where: ``file:line``, for messages.
    """

    scene: str
    planner: str | None
    output: str | None
    seed: int | None = None
    error: str | None = None
    where: str = ""


def read_records(path: str | Path) -> list[Record]:
    """Reads a JSON Lines record file.

    Raises:
        FileNotFoundError: when the file does not exist.
        ReplayError: for a line that is not a JSON object with the required fields.
    """
    records = []
    try:
        for where, data in read_jsonl(path):
            if not isinstance(data.get("scene"), str):
                raise ReplayError(f"{where}: field 'scene' must be a string scene id such as 'cando/12'")
            if "output" not in data or not isinstance(data["output"], str | None):
                raise ReplayError(f"{where}: field 'output' must be the raw model text (or null)")
            for key, kind in (("planner", str), ("seed", int), ("error", str)):
                if data.get(key) is not None and not isinstance(data[key], kind):
                    raise ReplayError(f"{where}: field {key!r} must be {kind.__name__}, got {data[key]!r}")
            records.append(
                Record(data["scene"], data.get("planner"), data["output"], data.get("seed"), data.get("error"), where)
            )
    except JsonlError as err:
        raise ReplayError(str(err)) from None
    return records


class ReplayPlanner:
    """Answers with recorded model outputs, re-parsed as the live planner would.

    Args:
        path: the JSON Lines record file (read when the planner is built, so a malformed
            file fails early).
        strategy: keep only records of this planner (``"neuroground"``, ``"direct"``...).
        seed: keep only records with this seed.

    Raises:
        ValueError: when no path is given.
        ReplayError: for a malformed line (naming ``file:line``).
    """

    name = "replay"

    def __init__(self, *, path: str | Path | None = None, strategy: str | None = None, seed: int | None = None):
        if path is None:
            raise ValueError("the replay planner needs path=... (a JSON Lines file of recorded answers)")
        self.path = Path(path)
        self.strategy = strategy
        self.seed = seed
        self._by_scene: dict[str, dict[tuple[str | None, int | None], Record]] = {}
        for rec in read_records(self.path):
            if strategy is not None and rec.planner != strategy:
                continue
            if seed is not None and rec.seed != seed:
                continue
            # A later line for the same (planner, seed) supersedes an earlier one (a retried call).
            self._by_scene.setdefault(rec.scene, {})[(rec.planner, rec.seed)] = rec

    @property
    def scene_ids(self) -> tuple[str, ...]:
        """The scenes that have a record (after filtering)."""
        return tuple(self._by_scene)

    def plan(self, task: PlanningTask, scene: Scene | None = None) -> PlannerOutput:
        """Re-parses the recorded answer for ``task.scene_id``; ``scene`` is never read."""
        del scene  # a replayed answer must be judged as the model saw the task
        found = self._by_scene.get(task.scene_id)
        if not found:
            chosen = (("strategy", self.strategy), ("seed", self.seed))
            filters = ", ".join(f"{k}={v!r}" for k, v in chosen if v is not None)
            return PlannerOutput.failure(
                f"no recorded answer for {task.scene_id} in {self.path}" + (f" ({filters})" if filters else "")
            )
        if len(found) > 1:
            keys = sorted(found, key=str)
            return PlannerOutput.failure(
                f"{len(found)} recorded answers for {task.scene_id} in {self.path} (planner, seed: {keys}); "
                "pass strategy=... or seed=... to choose one"
            )
        rec = next(iter(found.values()))
        meta: dict[str, Any] = {"strategy": self.name, "record": rec.where, "replayed": rec.planner, "seed": rec.seed}
        if rec.output is None:
            meta["model_error"] = True  # the recorded call never answered: a run error, as it was when recorded
            return PlannerOutput.failure(f"recorded call failed: {rec.error or 'no output recorded'}", meta=meta)
        if rec.planner in _GROUNDED:
            return ground_answer(task, rec.output, use_engine=_GROUNDED[rec.planner], meta=meta)
        return plan_output(parse_plan_output(rec.output, names=task_names(task)), rec.output, meta)
