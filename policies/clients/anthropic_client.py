"""Anthropic Messages API through the official ``anthropic`` SDK."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from policies.clients.base import (
    PREFLIGHT_TIMEOUT_S,
    BaseClient,
    CallFailure,
    PreparedMessage,
    Reply,
    require_sdk,
    retry_after_seconds,
    retryable_status,
)
from policies.model import ModelError

__all__ = ["AnthropicClient", "ANTHROPIC_BASE_URL"]

ANTHROPIC_BASE_URL = "https://api.anthropic.com"


class AnthropicClient(BaseClient):
    """Claude through ``messages.create``.

    System messages are joined into the top-level ``system`` field; images go inline as base64
    ``image`` blocks. The API has no seed: ``seed`` still keys the cache but is never sent.

    Args:
        model: the model id, e.g. ``"claude-3-opus-20240229"``.
        send_temperature: send ``temperature`` in the request body. The installed SDK (2.x) has
            dropped the parameter from ``messages.create``, so it travels in ``extra_body``; turn
            this off for models that reject it.
        **options: the :class:`~policies.clients.base.BaseClient` options.
    """

    provider = "anthropic"
    key_env = ("ANTHROPIC_API_KEY",)
    default_base_url = ANTHROPIC_BASE_URL

    def __init__(self, model: str, *, send_temperature: bool = True, **options: Any):
        self.send_temperature = send_temperature
        self._anthropic = require_sdk("anthropic", "anthropic")
        super().__init__(model, **options)

    def _make_sdk_client(self, api_key: str | None) -> Any:
        # An explicit api_key and base_url keep the SDK from consulting profiles and
        # ANTHROPIC_BASE_URL; max_retries=0 because BaseClient retries.
        return self._anthropic.Anthropic(
            api_key=api_key,
            base_url=self.base_url or ANTHROPIC_BASE_URL,
            timeout=self.timeout,
            max_retries=0,
        )

    def _call(
        self,
        sdk: Any,
        messages: Sequence[PreparedMessage],
        *,
        temperature: float,
        seed: int | None,
        max_tokens: int,
    ) -> Reply:
        del seed  # no such parameter in the Messages API
        system, turns = to_anthropic_messages(messages)
        params: dict[str, Any] = {}
        if system:
            params["system"] = system
        if self.send_temperature:
            params["extra_body"] = {"temperature": temperature}
        response = sdk.messages.create(model=self.model, max_tokens=max_tokens, messages=turns, **params)
        texts = [block.text for block in response.content if getattr(block, "type", None) == "text"]
        if not texts:
            raise ModelError(f"{self.name} returned no text (stop_reason={response.stop_reason})")
        usage: dict[str, Any] = {"served_model": response.model}
        if response.usage is not None:
            usage.update(
                input_tokens=response.usage.input_tokens,
                output_tokens=response.usage.output_tokens,
                total_tokens=response.usage.input_tokens + response.usage.output_tokens,
            )
        return Reply(text="".join(texts), usage=usage)

    def _list_models(self, sdk: Any) -> list[str]:
        page = sdk.with_options(timeout=PREFLIGHT_TIMEOUT_S, max_retries=0).models.list(limit=1000)
        return [m.id for m in page.data]

    def _classify(self, exc: Exception) -> CallFailure:
        anthropic = self._anthropic
        if isinstance(exc, anthropic.APIConnectionError):  # APITimeoutError included
            return CallFailure(retryable=True)
        if isinstance(exc, anthropic.APIStatusError):
            return CallFailure(
                retryable=retryable_status(exc.status_code),
                status=exc.status_code,
                retry_after=retry_after_seconds(exc.response.headers),
            )
        return super()._classify(exc)


def to_anthropic_messages(messages: Sequence[PreparedMessage]) -> tuple[str, list[dict[str, Any]]]:
    """Splits off the system prompt and converts the turns to Messages API content blocks.

    Raises:
        ModelError: there is no user or assistant turn.
    """
    system = "\n\n".join(m.text for m in messages if m.role == "system")
    turns: list[dict[str, Any]] = []
    for message in messages:
        if message.role == "system":
            continue
        if not message.images:
            turns.append({"role": message.role, "content": message.text})
            continue
        # Images first, then the text that refers to them: the order Anthropic's docs recommend.
        blocks: list[dict[str, Any]] = [
            {"type": "image", "source": {"type": "base64", "media_type": image.mime_type, "data": image.base64}}
            for image in message.images
        ]
        if message.text:
            blocks.append({"type": "text", "text": message.text})
        turns.append({"role": message.role, "content": blocks})
    if not turns:
        raise ModelError("the Anthropic API needs at least one user message besides the system prompt")
    return system, turns
