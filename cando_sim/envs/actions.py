"""Grounded actions of a scene: the discrete action index, the mask and text actions.

A scene's grounded actions are every verb with every name it can take, in the fixed order
of :meth:`cando_sim.symbolic.executor.NativeExecutor.actions` (verbs as in
:data:`cando_sim.plan.VERBS`, then locations, then object names). ``set`` and ``wait``
ground once, without their optional duration, which the domain does not read.

The env's action space is ``Discrete(MAX_ACTIONS)`` for every scene: index ``i`` is the
scene's ``i``-th grounded action and the indices past the scene's count are padding, always
masked out. One fixed space lets vector envs run different scenes side by side.

Nothing here imports MuJoCo.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Sequence

import numpy as np

from cando_sim.plan import VERBS, Action, Plan, PlanParseError, parse_plan
from cando_sim.scene import Scene
from cando_sim.symbolic.executor import NativeExecutor

__all__ = ["MAX_ACTIONS", "ActionSet", "ActionSpaceError", "TextActionError"]

#: Size of the env's ``Discrete`` action space, the same for every scene. The largest
#: scene of the release and ``scenes/`` (``cando/321``: 21 names) grounds 192 actions; a
#: power of two above that leaves room for larger built-in scenes.
MAX_ACTIONS = 256

#: What ``set`` and ``wait`` accept as their optional argument: a duration (``30s``, ``2 min``).
_DURATION = re.compile(r"^\d+(?:\.\d+)?\s*(?:s|sec|secs|second|seconds|m|min|mins|minute|minutes|h|hour|hours)?$")


class ActionSpaceError(ValueError):
    """A scene that grounds more actions than the env's fixed action space holds."""


class TextActionError(ValueError):
    """A text action that is not one of the scene's grounded actions.

    Attributes:
        token: the part of the text that is wrong (a verb, a name, or unreadable text).
    """

    def __init__(self, message: str, *, token: str):
        super().__init__(message)
        self.token = token


@dataclasses.dataclass(frozen=True)
class ActionSet:
    """One scene's grounded actions.

    Attributes:
        scene_id: the scene.
        actions: the grounded actions; index ``i`` is discrete action ``i``.
        texts: their text form (``pick(apple)``, ``done()``), in the same order.
        names: the names a text action may use (locations, then object names).
    """

    scene_id: str
    actions: tuple[Action, ...]
    texts: tuple[str, ...]
    names: tuple[str, ...]

    @classmethod
    def of(cls, scene: Scene, executor: NativeExecutor | None = None) -> ActionSet:
        """Grounds a scene's actions.

        Raises:
            ActionSpaceError: naming the scene, when it grounds more than :data:`MAX_ACTIONS`.
        """
        executor = executor or NativeExecutor(scene)
        actions = executor.actions()
        if len(actions) > MAX_ACTIONS:
            raise ActionSpaceError(
                f"scene {scene.id} grounds {len(actions)} actions, more than the env's MAX_ACTIONS = {MAX_ACTIONS}; "
                "raise cando_sim.envs.actions.MAX_ACTIONS (and the env's version, CanDo-v1)"
            )
        names = tuple(dict.fromkeys(a.arg for a in actions if a.arg is not None))
        return cls(scene.id, actions, tuple(str(a) for a in actions), names)

    def __len__(self) -> int:
        return len(self.actions)

    def mask(self, executor: NativeExecutor, prefix: Sequence[Action]) -> np.ndarray:
        """Which actions apply after ``prefix``: ``(MAX_ACTIONS,)`` int8, padding 0.

        All zeros when ``prefix`` itself fails (the episode is over then anyway).
        """
        out = np.zeros(MAX_ACTIONS, dtype=np.int8)
        out[: len(self.actions)] = executor.applicable(Plan(tuple(prefix)), self.actions)
        return out

    def describe(self, index: int) -> str:
        """The text of action ``index``, or ``<padding N>`` for an index past the scene's actions."""
        return self.texts[index] if 0 <= index < len(self.texts) else f"<padding {index}>"

    def index(self, text: str) -> int:
        """The discrete index of one text action, e.g. ``"pick(apple)"`` or ``"set(30s)"``.

        Case and spacing do not matter (names are normalised as plans are). A duration
        given to ``set`` or ``wait`` is accepted and dropped.

        Raises:
            TextActionError: for text that is not one action (naming the unreadable token),
                an unknown verb or name (naming it and listing the valid ones), or a wrong
                number of arguments.
        """
        try:
            plan = parse_plan(text)
        except PlanParseError as err:
            raise TextActionError(
                f"cannot read {text!r} as an action: {err}; expected one action such as pick(apple)", token=err.token
            ) from None
        if len(plan.actions) != 1:
            what = "no action" if not plan.actions else f"{len(plan.actions)} actions"
            raise TextActionError(f"{text!r} holds {what}; expected exactly one, such as pick(apple)", token=text)
        action = plan.actions[0]
        if action.verb not in VERBS:
            raise TextActionError(
                f"unknown verb {action.verb!r} in {text!r}; valid verbs: {', '.join(VERBS)}", token=action.verb
            )
        lo, hi = VERBS[action.verb]
        if not lo <= len(action.args) <= hi:
            want = str(lo) if lo == hi else f"{lo} to {hi}"
            raise TextActionError(
                f"{action.verb} takes {want} argument(s), got {len(action.args)} in {text!r}", token=text
            )
        if lo == 0:  # done(), or set/wait with an optional duration
            if action.args and not _DURATION.match(action.args[0]):
                raise TextActionError(
                    f"{action.verb} takes an optional duration such as {action.verb}(30s), got {action.args[0]!r}",
                    token=action.args[0],
                )
            action = Action(action.verb)
        elif action.arg not in self.names:
            raise TextActionError(
                f"unknown name {action.arg!r} in {text!r}; scene {self.scene_id} has: {', '.join(self.names)}",
                token=action.arg,
            )
        return self.actions.index(action)
