"""The one error every primitive raises: a verb that cannot be carried out, with its reason."""

from __future__ import annotations

__all__ = ["PrimitiveError"]


class PrimitiveError(Exception):
    """A primitive that cannot be carried out; the runner turns it into a verdict, never a crash.

    Attributes:
        reason: ``"precondition"`` (the world does not allow the verb: nothing held to put,
            nothing of that name within reach) or a divergence reason of a motion that
            failed (slip, drop, collision, unreachable, timeout, instability; ``blocked``
            where what stopped it is a closed door, or a door was stopped in its swing).
            ``no_liquid``: a pour with a thing that holds no liquid (a sponge, a spray bottle,
            an empty cup); ``spilled``: a pour whose liquid landed too little in its target or
            too much elsewhere (:mod:`.verbs.pouring`); ``missed``: a wipe that took up too little.
        detail: what happened, in words.
    """

    def __init__(self, reason: str, detail: str):
        super().__init__(f"{reason}: {detail}")
        self.reason = reason
        self.detail = detail
