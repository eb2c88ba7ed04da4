"""The chat-model interface the model-based planners talk to, and a scripted model for tests.

Real clients (OpenAI-compatible, Anthropic, Gemini) live in :mod:`policies.clients`;
:func:`policies.clients.model_from_spec` builds one from ``"provider:model"``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping, Sequence
from typing import Any, Literal, Protocol, runtime_checkable

__all__ = ["Message", "Completion", "ChatModel", "ScriptedModel", "ModelError"]


class ModelError(RuntimeError):
    """A model call that failed for good (after retries): the planner records it as the reason."""


@dataclasses.dataclass(frozen=True)
class Message:
    """One chat message. ``images`` are file paths sent inline with the text (user turns)."""

    role: Literal["system", "user", "assistant"]
    text: str
    images: tuple[str, ...] = ()


@dataclasses.dataclass(frozen=True)
class Completion:
    """A model answer."""

    text: str
    model: str
    cached: bool = False
    usage: Mapping[str, Any] = dataclasses.field(default_factory=dict)


@runtime_checkable
class ChatModel(Protocol):
    """Anything that answers a list of messages. ``name`` is ``provider:model``."""

    name: str

    def complete(
        self,
        messages: Sequence[Message],
        *,
        temperature: float = 0.0,
        seed: int | None = None,
        max_tokens: int = 1024,
    ) -> Completion: ...


class ScriptedModel:
    """A model whose answers are scripted: a list consumed in order, or a function.

    Every call is recorded in ``calls`` (the messages it received), so tests can check
    what a prompt carried.
    """

    name = "scripted:test"

    def __init__(self, answers: Sequence[str] | Callable[[Sequence[Message]], str]):
        self._answers = answers if callable(answers) else list(answers)
        self.calls: list[tuple[Message, ...]] = []

    def complete(self, messages, *, temperature=0.0, seed=None, max_tokens=1024) -> Completion:
        self.calls.append(tuple(messages))
        if callable(self._answers):
            text = self._answers(messages)
        else:
            if not self._answers:
                raise ModelError("scripted model has no answers left")
            text = self._answers.pop(0)
        return Completion(text=text, model=self.name)
