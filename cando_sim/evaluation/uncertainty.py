"""Confidence intervals and paired tests for the report's percentages.

* :func:`bootstrap_ci`: a 95 % percentile bootstrap over scenes, and over the seeds of each
  scene where there are several (a two-stage bootstrap: resample scenes, then each drawn
  scene's seeds). The statistic is the mean over scenes of each scene's mean outcome,
  which is the pooled rate when every scene has the same number of seeds.
* :func:`stratified_mean_ci`: the same for the paper's average, the mean of the category
  rates: scenes are resampled within each category.
* :func:`mcnemar`: the exact McNemar test on paired binary outcomes (two configurations
  on the same scenes and seeds).

Resampling uses a generator seeded with :data:`SEED`, so a report is reproducible.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

__all__ = ["RESAMPLES", "SEED", "LEVEL", "bootstrap_ci", "stratified_mean_ci", "mcnemar"]

#: Bootstrap resamples per interval: enough for the second decimal of a 95 % percentile interval to settle.
RESAMPLES = 2000
#: Seed of the resampling generator (reports are reproducible).
SEED = 0
#: The coverage of every interval.
LEVEL = 0.95


def _draws(per_scene: Sequence[Sequence[float]], rng: np.random.Generator) -> np.ndarray:
    """Resampled scene means, shape (RESAMPLES, scenes): scenes drawn with replacement, then their seeds."""
    n = len(per_scene)
    k = np.array([len(v) for v in per_scene])
    values = np.full((n, k.max()), np.nan)
    for i, v in enumerate(per_scene):
        values[i, : len(v)] = v
    scenes = rng.integers(0, n, size=(RESAMPLES, n))
    if (k == 1).all():
        return values[scenes, 0]
    kk = k[scenes][..., None]
    seeds = np.floor(rng.random((RESAMPLES, n, k.max())) * kk).astype(int)
    drawn = values[scenes[..., None], seeds]
    mask = np.arange(k.max())[None, None, :] < kk
    return np.where(mask, drawn, 0.0).sum(-1) / kk[..., 0]


def _interval(stats: np.ndarray) -> tuple[float, float]:
    lo, hi = np.quantile(stats, [(1 - LEVEL) / 2, 1 - (1 - LEVEL) / 2])
    return round(100 * float(lo), 1), round(100 * float(hi), 1)


def bootstrap_ci(per_scene: Sequence[Sequence[float]]) -> tuple[float, float] | None:
    """The 95 % interval of a rate, in percent.

    Args:
        per_scene: each scene's outcomes (1 success, 0 failure; or a fraction), one per seed.

    Returns:
        ``(low, high)`` in percent; None without scenes.
    """
    per_scene = [v for v in per_scene if len(v)]
    if not per_scene:
        return None
    rng = np.random.default_rng(SEED)
    return _interval(_draws(per_scene, rng).mean(axis=1))


def stratified_mean_ci(strata: Sequence[Sequence[Sequence[float]]]) -> tuple[float, float] | None:
    """The 95 % interval of the mean of several rates (the paper's average of the categories), in percent.

    Args:
        strata: per category, each scene's outcomes (see :func:`bootstrap_ci`).
    """
    strata = [[v for v in s if len(v)] for s in strata]
    strata = [s for s in strata if s]
    if not strata:
        return None
    rng = np.random.default_rng(SEED)
    return _interval(np.mean([_draws(s, rng).mean(axis=1) for s in strata], axis=0))


def mcnemar(only_a: int, only_b: int) -> float:
    """The two-sided exact McNemar p-value from the discordant pairs.

    Args:
        only_a: pairs where the first configuration succeeded and the second did not.
        only_b: pairs where the second succeeded and the first did not.
    """
    n = only_a + only_b
    if n == 0:
        return 1.0
    k = min(only_a, only_b)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2**n
    return min(1.0, 2 * tail)
