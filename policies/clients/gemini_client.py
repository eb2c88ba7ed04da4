"""Google Gemini through the ``google-genai`` SDK (the Gemini Developer API, not Vertex AI)."""

from __future__ import annotations

import importlib
import itertools
from collections.abc import Sequence
from typing import Any

from policies.clients.base import (
    BaseClient,
    CallFailure,
    PreparedMessage,
    Reply,
    require_sdk,
    retry_after_seconds,
    retryable_status,
)
from policies.model import ModelError

__all__ = ["GeminiClient", "GEMINI_BASE_URL"]

GEMINI_BASE_URL = "https://generativelanguage.googleapis.com/"


class GeminiClient(BaseClient):
    """Gemini through ``models.generate_content``.

    System messages become ``system_instruction``; assistant turns are sent with the role
    ``model``; images go inline via ``Part.from_bytes``.

    Args:
        model: the model id, e.g. ``"gemini-1.5-pro"``.
        api_version: the path segment before ``/models``. None keeps the SDK's default, which for
            google-genai 3.x is ``v1`` (``$GOOGLE_GENAI_API_VERSION`` overrides it); pass
            ``"v1beta"`` for preview models.
        **options: the :class:`~policies.clients.base.BaseClient` options.
    """

    provider = "gemini"
    key_env = ("GEMINI_API_KEY", "GOOGLE_API_KEY")
    default_base_url = GEMINI_BASE_URL

    def __init__(self, model: str, *, api_version: str | None = None, **options: Any):
        self.api_version = api_version
        require_sdk("google.genai", "gemini")
        from google import genai  # the namespace package itself; import only after the check above
        from google.genai import errors, types

        self._genai, self._types, self._errors = genai, types, errors
        self._transport_errors = _transport_errors()
        super().__init__(model, **options)

    def _make_sdk_client(self, api_key: str | None) -> Any:
        types = self._types
        http_options = types.HttpOptions(
            base_url=self.base_url or GEMINI_BASE_URL,
            api_version=self.api_version,
            timeout=max(1, round(self.timeout * 1000)),  # the SDK wants milliseconds
            # One attempt: BaseClient retries. (The SDK's sync path does not retry without
            # retry_options today; saying so explicitly keeps it that way.)
            retry_options=types.HttpRetryOptions(attempts=1),
        )
        return self._genai.Client(api_key=api_key, enterprise=False, http_options=http_options)

    def _call(
        self,
        sdk: Any,
        messages: Sequence[PreparedMessage],
        *,
        temperature: float,
        seed: int | None,
        max_tokens: int,
    ) -> Reply:
        types = self._types
        system = "\n\n".join(m.text for m in messages if m.role == "system")
        contents = []
        for message in messages:
            if message.role == "system":
                continue
            parts = [types.Part.from_text(text=message.text)] if message.text else []
            parts += [types.Part.from_bytes(data=image.data, mime_type=image.mime_type) for image in message.images]
            role = "model" if message.role == "assistant" else "user"
            contents.append(types.Content(role=role, parts=parts))
        if not contents:
            raise ModelError("the Gemini API needs at least one user message besides the system prompt")
        config = types.GenerateContentConfig(
            temperature=temperature,
            seed=seed,
            max_output_tokens=max_tokens,
            system_instruction=system or None,
        )
        response = sdk.models.generate_content(model=self.model, contents=contents, config=config)
        text = _response_text(response)
        if text is None:
            raise ModelError(f"{self.name} returned no text ({_block_reason(response)})")
        usage: dict[str, Any] = {"served_model": getattr(response, "model_version", None) or self.model}
        meta = response.usage_metadata
        if meta is not None:
            usage.update(
                input_tokens=meta.prompt_token_count,
                output_tokens=meta.candidates_token_count,
                total_tokens=meta.total_token_count,
            )
        return Reply(text=text, usage=usage)

    def _list_models(self, sdk: Any) -> list[str]:
        pager = sdk.models.list(config={"page_size": 1000})
        return [m.name for m in itertools.islice(pager, 1000) if m.name]

    def _classify(self, exc: Exception) -> CallFailure:
        if isinstance(exc, self._errors.APIError):
            status = exc.code if isinstance(exc.code, int) else None
            headers = getattr(exc.response, "headers", None)
            return CallFailure(
                retryable=status is not None and retryable_status(status),
                status=status,
                retry_after=retry_after_seconds(headers),
            )
        if isinstance(exc, self._transport_errors):
            return CallFailure(retryable=True)
        return super()._classify(exc)


def _transport_errors() -> tuple[type[Exception], ...]:
    """Timeouts and network errors of whichever httpx flavour google-genai was given."""
    found: list[type[Exception]] = []
    for name in ("httpx2", "httpx"):
        try:
            module = importlib.import_module(name)
        except ImportError:
            continue
        found.append(module.TransportError)  # timeouts, connect/read errors, dropped connections
    return tuple(found)


def _response_text(response: Any) -> str | None:
    """The concatenated text parts of the first candidate, or None if it has none."""
    for candidate in response.candidates or ():
        parts = candidate.content.parts if candidate.content is not None else None
        texts = [part.text for part in parts or () if part.text is not None and not part.thought]
        if texts:
            return "".join(texts)
        break  # only the first candidate is ours
    return None


def _block_reason(response: Any) -> str:
    feedback = getattr(response, "prompt_feedback", None)
    if feedback is not None and feedback.block_reason is not None:
        return f"prompt blocked: {feedback.block_reason}"
    if response.candidates:
        return f"finish_reason={response.candidates[0].finish_reason}"
    return "no candidates"
