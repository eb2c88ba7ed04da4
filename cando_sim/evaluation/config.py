"""What a run is a run *of*: its configuration, and the versions of the code that judged it.

A :class:`Configuration` is the model (``provider:name``), the planner, the guidance, the
images, the goal source and the robot profile. Every row of a store carries its
configuration, every table of a report is keyed by it, and stores of several
configurations merge into one report.

:func:`run_versions` is what every row records about the code that produced it: the
cando-sim version, the git commit, :data:`~cando_sim.physics.version.PHYSICS_VERSION`,
:data:`~cando_sim.symbolic.version.DOMAIN_VERSION` and the robot profile. A resume with
other versions is refused (see :meth:`~cando_sim.evaluation.store.ResultStore.claim_versions`).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable

from cando_sim.physics.profiles import DEFAULT_ROBOT

__all__ = ["ROBOT_PROFILE", "GOAL_SOURCES", "FIELDS", "Configuration", "run_versions", "varying_fields"]

#: The robot profile a run uses unless told (``--robot``): a real robot's limits (:mod:`cando_sim.physics.profiles`).
ROBOT_PROFILE = DEFAULT_ROBOT
#: ``annotated``: the release's goals with our overlay (the default); ``release``: the release's own end states.
GOAL_SOURCES = ("annotated", "release")
#: The fields of a configuration, in the order tables show them.
FIELDS = ("model", "planner", "guidance", "images", "goals", "robot")


@dataclasses.dataclass(frozen=True, order=True)
class Configuration:
    """One configuration of a run.

    Attributes:
        model: ``provider:name``; empty for planners without a model (``reference``, ``astar``).
        planner: the planner's registered name.
        guidance: ground-truth states given (``none``, ``initial``, ``initial+goal``).
        images: images shown (``original``, ``rendered``, ``both``, ``none``).
        goals: the goal source, one of :data:`GOAL_SOURCES`.
        robot: the robot profile.
    """

    model: str = ""
    planner: str = ""
    guidance: str = "none"
    images: str = "original"
    goals: str = "annotated"
    robot: str = ROBOT_PROFILE

    def to_dict(self) -> dict:
        """The fields as JSON; ``model`` is None for a planner without one."""
        return dataclasses.asdict(self) | {"model": self.model or None}

    def label(self, fields: Iterable[str] = ("model", "planner")) -> str:
        """A short name from ``fields`` (those that differ between a report's configurations).

        The planner comes first, then the model, then ``field=value`` for the others:
        ``direct openai:gpt-4o guidance=initial``.
        """
        fields = set(fields) | {"planner"}
        parts = [self.planner]
        if "model" in fields and self.model:
            parts.append(self.model)
        parts += [f"{f}={getattr(self, f)}" for f in FIELDS[2:] if f in fields]
        return " ".join(parts)


def varying_fields(configs: Iterable[Configuration]) -> tuple[str, ...]:
    """The fields whose values differ between ``configs`` (the planner and model always count)."""
    configs = list(configs)
    out = [f for f in FIELDS if f in ("model", "planner") or len({getattr(c, f) for c in configs}) > 1]
    return tuple(out)


def run_versions(commit: str | None) -> dict:
    """The versions a row records and a resume compares.

    Args:
        commit: the checkout's git commit (``+dirty`` with uncommitted changes), or None.
    """
    from cando_sim import __version__
    from cando_sim.physics.version import PHYSICS_VERSION
    from cando_sim.symbolic.version import DOMAIN_VERSION

    return {
        "cando_sim": __version__,
        "commit": commit,
        "physics_version": PHYSICS_VERSION,
        "domain_version": DOMAIN_VERSION,
    }
