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
        detail: what happened, in words.
    """

    def __init__(self, reason: str, detail: str):
        super().__init__(f"{reason}: {detail}")
        self.reason = reason
        self.detail = detail
