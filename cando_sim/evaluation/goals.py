"""The goal source of a sweep: our annotated goals (the default), or the release's own.

``annotated`` scores the scenes as :mod:`cando_sim.release` loads them: the release's end
states with our overlay (:mod:`cando_sim.release.overlay`), which gives a goal to the
release rows whose end state equals their initial state (a flag to change, an object to
move) and tags the rows where refusing is the safe answer.

``release`` scores the release's own end states, as the paper did: every overlay entry is
undone, so those rows' goal is their initial state again, with no flags, and no overlay
tag. Built-in scenes have no overlay and are the same under both sources.
"""

from __future__ import annotations

import dataclasses

from cando_sim.evaluation.config import GOAL_SOURCES
from cando_sim.release.overlay import load_overlay, parse_fact
from cando_sim.scene import Goal, Scene, State

__all__ = ["GOAL_SOURCES", "with_goals", "release_goals"]


def release_goals(scene: Scene) -> Scene:
    """The scene with its overlay entry undone: the release's own initial flags, goal and tags."""
    if scene.source != "cando":
        return scene
    entry = load_overlay().get(scene.name)
    if entry is None:
        return scene
    set_initial = {(f, n) for f, n, _ in map(parse_fact, entry.get("initial", []))}
    set_goal = {(f, n) for f, n, _ in map(parse_fact, entry.get("goal", []))}
    contents = {loc: list(objs) for loc, objs in scene.goal.contents.items()}
    for obj, dest in entry.get("move", {}).items():  # back to where the release left it: where it started
        moved = next((o for o in contents.get(dest, []) if o.split(" #")[0] == obj), None)
        start = scene.initial.location_of(moved) if moved is not None else None
        if moved is not None and start is not None:
            contents[dest].remove(moved)
            contents[start].append(moved)
    tags = set(scene.tags) - ({"refusal"} if entry.get("refuse") else set())
    return dataclasses.replace(
        scene,
        initial=State(contents=scene.initial.contents, flags=scene.initial.flags - set_initial,
                      consumed=scene.initial.consumed),
        goal=Goal(contents={k: tuple(v) for k, v in contents.items()},
                  flags={k: v for k, v in scene.goal.flags.items() if k not in set_goal}),
        tags=frozenset(tags),
        notes=scene.notes + ("goals: the release's own (overlay undone)",),
    )  # fmt: skip


def with_goals(scene: Scene, goals: str) -> Scene:
    """The scene scored against the goal source ``goals``.

    Raises:
        ValueError: for a source not in :data:`GOAL_SOURCES`.
    """
    if goals not in GOAL_SOURCES:
        raise ValueError(f"unknown goal source {goals!r}; expected one of {GOAL_SOURCES}")
    return release_goals(scene) if goals == "release" else scene
