"""Real chat-model clients behind the :class:`~policies.model.ChatModel` interface.

Build one from a spec with :func:`model_from_spec`::

    model = model_from_spec("openai:gpt-4o", max_concurrency=8)
    model = model_from_spec("ollama:llama3.2-vision:11b")  # local; no key needed

The SDKs are optional extras (``pip install 'cando-sim[models]'``) and load only when a client
of theirs is built.
"""

from __future__ import annotations

from typing import Any

from policies.clients.anthropic_client import AnthropicClient
from policies.clients.base import BaseClient, ResponseCache, RetryPolicy, default_cache_path, load_image
from policies.clients.gemini_client import GeminiClient
from policies.clients.openai_compat import LOCAL_BASE_URLS, OpenAIClient
from policies.model import ChatModel

__all__ = [
    "AnthropicClient",
    "BaseClient",
    "GeminiClient",
    "LOCAL_BASE_URLS",
    "OpenAIClient",
    "PROVIDERS",
    "ResponseCache",
    "RetryPolicy",
    "default_cache_path",
    "load_image",
    "model_from_spec",
]

#: Every provider a spec may name.
PROVIDERS: tuple[str, ...] = ("openai", "anthropic", "gemini", *LOCAL_BASE_URLS)


def model_from_spec(spec: str, *, base_url: str | None = None, **options: Any) -> ChatModel:
    """Builds a client from ``"provider:model"``.

    Only the first colon splits, so Ollama tags survive: ``"ollama:llava:13b"`` is model
    ``llava:13b``. ``vllm``, ``ollama`` and ``llamacpp`` are OpenAI-compatible local servers;
    without ``base_url`` they use their usual port on 127.0.0.1 (see :data:`LOCAL_BASE_URLS`).

    Args:
        spec: ``provider:model``, e.g. ``"anthropic:claude-3-opus-20240229"``.
        base_url: the API root, overriding the provider's default.
        **options: client options (``timeout``, ``max_attempts``, ``max_concurrency``, ``cache``,
            ``cache_path``, ``api_key``, ...); see :class:`~policies.clients.base.BaseClient`.

    Raises:
        ValueError: the spec is malformed or names an unknown provider.
        ModelError: the provider's SDK is not installed.
    """
    provider, sep, model = spec.partition(":")
    provider = provider.strip().lower()
    model = model.strip()
    if not sep or not provider or not model:
        raise ValueError(f"model spec {spec!r} is not 'provider:model'; providers: {', '.join(PROVIDERS)}")
    if provider == "anthropic":
        return AnthropicClient(model, base_url=base_url, **options)
    if provider == "gemini":
        return GeminiClient(model, base_url=base_url, **options)
    if provider == "openai" or provider in LOCAL_BASE_URLS:
        return OpenAIClient(model, provider=provider, base_url=base_url, **options)
    raise ValueError(f"unknown model provider {provider!r} in {spec!r}; known providers: {', '.join(PROVIDERS)}")
