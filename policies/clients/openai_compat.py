"""OpenAI chat completions, and the local servers that speak the same API (vLLM, Ollama, llama.cpp)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Literal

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

__all__ = ["OpenAIClient", "LOCAL_BASE_URLS", "OPENAI_BASE_URL"]

OPENAI_BASE_URL = "https://api.openai.com/v1"

# OpenAI-compatible local servers and where each listens by default.
LOCAL_BASE_URLS = {
    "vllm": "http://127.0.0.1:8000/v1",
    "ollama": "http://127.0.0.1:11434/v1",
    "llamacpp": "http://127.0.0.1:8080/v1",
}

# Local servers ignore the key, but the SDK refuses to build a client without one.
_DUMMY_KEY = "not-needed"


class OpenAIClient(BaseClient):
    """Chat completions through the official ``openai`` SDK.

    Images go inline as ``data:`` URLs in ``image_url`` content parts. ``provider`` names a local
    OpenAI-compatible server instead of OpenAI itself: it then needs no key and defaults
    ``base_url`` to :data:`LOCAL_BASE_URLS`.

    Args:
        model: the model id, e.g. ``"gpt-4o"`` or a vLLM-served checkpoint name.
        provider: ``"openai"`` or one of :data:`LOCAL_BASE_URLS`.
        max_tokens_field: the request field the token limit goes in. ``"max_tokens"`` (default) is
            what gpt-4o and every local server accept; OpenAI's o-series reasoning models reject it
            and need ``"max_completion_tokens"``, which the SDK now documents as the preferred name.
        **options: the :class:`~policies.clients.base.BaseClient` options.
    """

    key_env = ("OPENAI_API_KEY",)
    default_base_url = OPENAI_BASE_URL

    def __init__(
        self,
        model: str,
        *,
        provider: str = "openai",
        max_tokens_field: Literal["max_tokens", "max_completion_tokens"] = "max_tokens",
        **options: Any,
    ):
        if provider != "openai" and provider not in LOCAL_BASE_URLS:
            known = ", ".join(["openai", *LOCAL_BASE_URLS])
            raise ValueError(f"unknown OpenAI-compatible provider {provider!r}; known: {known}")
        if max_tokens_field not in ("max_tokens", "max_completion_tokens"):
            raise ValueError(f"max_tokens_field must be max_tokens or max_completion_tokens, got {max_tokens_field!r}")
        self.provider = provider
        if provider != "openai":
            self.key_env = ()
            options["base_url"] = options.get("base_url") or LOCAL_BASE_URLS[provider]
        self.max_tokens_field = max_tokens_field
        self._openai = require_sdk("openai", "openai")
        super().__init__(model, **options)

    def _make_sdk_client(self, api_key: str | None) -> Any:
        # max_retries=0: BaseClient retries, so every provider backs off the same way.
        return self._openai.OpenAI(
            api_key=api_key or _DUMMY_KEY,
            base_url=self.base_url or OPENAI_BASE_URL,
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
        params: dict[str, Any] = {self.max_tokens_field: max_tokens, "temperature": temperature}
        if seed is not None:
            params["seed"] = seed
        response = sdk.chat.completions.create(model=self.model, messages=to_openai_messages(messages), **params)
        if not response.choices:
            raise ModelError(f"{self.name} returned no choices")
        choice = response.choices[0]
        text = choice.message.content
        if text is None:
            refusal = getattr(choice.message, "refusal", None)
            raise ModelError(f"{self.name} returned no text (finish_reason={choice.finish_reason}, refusal={refusal})")
        usage: dict[str, Any] = {"served_model": response.model}
        if response.usage is not None:
            usage.update(
                input_tokens=response.usage.prompt_tokens,
                output_tokens=response.usage.completion_tokens,
                total_tokens=response.usage.total_tokens,
            )
        return Reply(text=text, usage=usage)

    def _list_models(self, sdk: Any) -> list[str]:
        page = sdk.with_options(timeout=PREFLIGHT_TIMEOUT_S, max_retries=0).models.list()
        return [m.id for m in page.data]

    def _classify(self, exc: Exception) -> CallFailure:
        openai = self._openai
        if isinstance(exc, openai.APIConnectionError):  # APITimeoutError included
            return CallFailure(retryable=True)
        if isinstance(exc, openai.APIStatusError):
            return CallFailure(
                retryable=retryable_status(exc.status_code),
                status=exc.status_code,
                retry_after=retry_after_seconds(exc.response.headers),
            )
        return super()._classify(exc)


def to_openai_messages(messages: Sequence[PreparedMessage]) -> list[dict[str, Any]]:
    """Chat-completions messages; a turn with images becomes a list of text and image parts."""
    out: list[dict[str, Any]] = []
    for message in messages:
        if not message.images:
            out.append({"role": message.role, "content": message.text})
            continue
        parts: list[dict[str, Any]] = []
        if message.text:
            parts.append({"type": "text", "text": message.text})
        for image in message.images:
            url = f"data:{image.mime_type};base64,{image.base64}"
            parts.append({"type": "image_url", "image_url": {"url": url}})
        out.append({"role": message.role, "content": parts})
    return out
