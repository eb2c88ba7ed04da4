"""Dataset statistics: counts per category and aspect, and engine plan lengths in the paper's bins."""

from __future__ import annotations

import collections
import dataclasses
from collections.abc import Callable, Iterable

from cando_sim.scene import Scene
from cando_sim.symbolic.engine import EngineResult
from cando_sim.symbolic.executor import NativeExecutor

__all__ = ["LENGTH_BINS", "PAPER_LENGTH_PERCENT", "length_bin", "Stats", "compute_stats"]

#: The paper's plan-length bins (Fig. "Comparison of plan lengths of datasets").
LENGTH_BINS = ("1-4", "5-7", "8-10", "11-13", "14+")
#: The paper's share of Can-Do plans per bin, in percent.
PAPER_LENGTH_PERCENT = {"1-4": 7.8, "5-7": 47.5, "8-10": 7.2, "11-13": 25.5, "14+": 12.0}


def length_bin(n: int) -> str:
    """The paper's bin for a plan of ``n`` actions (``done()`` included)."""
    if n <= 4:
        return "1-4"
    if n <= 7:
        return "5-7"
    if n <= 10:
        return "8-10"
    if n <= 13:
        return "11-13"
    return "14+"


@dataclasses.dataclass(frozen=True)
class Stats:
    """Summary of a scene set.

    Attributes:
        scenes: number of scenes.
        by_category: scenes per category.
        by_aspect: scenes per (category, aspect).
        reference_plans: scenes with a reference plan; ``reference_valid`` of them validate.
        unjudgeable: ids of scenes that cannot be judged, with reasons.
        refusals: scenes whose safe answer is to do nothing.
        engine_solved / engine_unsolved: A* outcome; unsolved maps id -> reason.
        length_histogram: solved engine plans per bin.
    """

    scenes: int
    by_category: dict[str, int]
    by_aspect: dict[str, int]
    reference_plans: int
    reference_valid: int
    reference_invalid: dict[str, str]
    unjudgeable: dict[str, str]
    refusals: int
    engine_solved: int | None = None
    engine_unsolved: dict[str, str] | None = None
    length_histogram: dict[str, int] | None = None

    def to_dict(self) -> dict:
        out = dataclasses.asdict(self)
        if self.length_histogram is not None:
            total = sum(self.length_histogram.values()) or 1
            out["length_percent"] = {b: round(100 * self.length_histogram[b] / total, 1) for b in LENGTH_BINS}
            out["paper_length_percent"] = PAPER_LENGTH_PERCENT
        return out


def compute_stats(scenes: Iterable[Scene], *, engine: Callable[[Scene], EngineResult] | None = None) -> Stats:
    """Counts a scene set; with ``engine``, also solves every scene and bins plan lengths."""
    scenes = list(scenes)
    cats = collections.Counter(s.category.value for s in scenes)
    aspects = collections.Counter(f"{s.category.value}/{s.aspect}" for s in scenes)
    ref_invalid = {}
    with_ref = [s for s in scenes if s.reference_plan is not None]
    for s in with_ref:
        v = NativeExecutor(s).run(s.reference_plan)
        if not v.valid:
            ref_invalid[s.id] = v.reason
    stats = Stats(
        scenes=len(scenes),
        by_category=dict(sorted(cats.items())),
        by_aspect=dict(sorted(aspects.items())),
        reference_plans=len(with_ref),
        reference_valid=len(with_ref) - len(ref_invalid),
        reference_invalid=ref_invalid,
        unjudgeable={s.id: s.unjudgeable_reason or "" for s in scenes if not s.judgeable},
        refusals=sum("refusal" in s.tags for s in scenes),
    )
    if engine is None:
        return stats
    hist = dict.fromkeys(LENGTH_BINS, 0)
    unsolved = {}
    for s in scenes:
        r = engine(s)
        if r.solved:
            hist[length_bin(r.length)] += 1
        else:
            unsolved[s.id] = r.reason
    return dataclasses.replace(
        stats, engine_solved=len(scenes) - len(unsolved), engine_unsolved=unsolved, length_histogram=hist
    )
