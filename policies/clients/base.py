"""Machinery shared by the real model clients: images, API keys, retries, the response cache.

A provider client subclasses :class:`BaseClient` and implements its hooks: ``_call`` (one HTTP
request through the provider's SDK), ``_classify`` (is this failure worth retrying?) and
``_list_models`` (the provider's model list, for :meth:`BaseClient.preflight`).
:meth:`BaseClient.complete` wraps them as cache lookup → concurrency slot → retry loop →
cache store, so every provider retries, times out and caches the same way.
"""

from __future__ import annotations

import abc
import base64
import contextlib
import dataclasses
import hashlib
import importlib
import json
import os
import random
import sqlite3
import threading
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from types import ModuleType
from typing import Any

from policies.model import Completion, Message, ModelError

__all__ = [
    "BaseClient",
    "CallFailure",
    "Image",
    "PreparedMessage",
    "Reply",
    "ResponseCache",
    "RetryPolicy",
    "cache_key",
    "default_cache_path",
    "load_image",
    "require_sdk",
    "retry_after_seconds",
    "retryable_status",
]

CACHE_ENV = "CANDO_RESPONSE_CACHE"

# Magic bytes of the image formats every provider accepts inline.
_MAGIC: tuple[tuple[bytes, str], ...] = (
    (b"\xff\xd8\xff", "image/jpeg"),
    (b"\x89PNG\r\n\x1a\n", "image/png"),
    (b"GIF87a", "image/gif"),
    (b"GIF89a", "image/gif"),
)

# A busy SQLite file (another process writing) is waited on this long before giving up, seconds.
_SQLITE_BUSY_TIMEOUT = 30.0
#: The limit on the one request of a preflight check, seconds: a live server answers a model list at once.
PREFLIGHT_TIMEOUT_S = 15.0
#: HTTP statuses that mean the server has no model-list endpoint: the preflight asks one token instead.
_NO_MODEL_LIST = (404, 405, 501)


# --------------------------------------------------------------------------- images


@dataclasses.dataclass(frozen=True)
class Image:
    """An image file read into memory, ready to send inline."""

    path: str
    data: bytes
    mime_type: str

    @property
    def base64(self) -> str:
        """The bytes as standard base64 text (no data-URL prefix)."""
        return base64.b64encode(self.data).decode("ascii")

    @property
    def sha256(self) -> str:
        """Hex digest of the bytes: what the cache key uses, so a rewritten file misses."""
        return hashlib.sha256(self.data).hexdigest()


def detect_mime(data: bytes) -> str | None:
    """Returns the image mime type from magic bytes (jpeg, png, webp, gif), or None."""
    if data[:4] == b"RIFF" and data[8:12] == b"WEBP":
        return "image/webp"
    for magic, mime in _MAGIC:
        if data.startswith(magic):
            return mime
    return None


def load_image(path: str | os.PathLike[str]) -> Image:
    """Reads an image file and detects its type from its content, not its name.

    Raises:
        ModelError: the file is missing or is not a jpeg, png, webp or gif.
    """
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise ModelError(f"cannot read image {str(path)!r}: {exc}") from exc
    mime = detect_mime(data)
    if mime is None:
        raise ModelError(f"image {str(path)!r} is not a jpeg, png, webp or gif (first bytes {data[:8]!r})")
    return Image(path=str(path), data=data, mime_type=mime)


@dataclasses.dataclass(frozen=True)
class PreparedMessage:
    """A :class:`~policies.model.Message` whose images have been read."""

    role: str
    text: str
    images: tuple[Image, ...] = ()


def prepare_messages(messages: Sequence[Message]) -> tuple[PreparedMessage, ...]:
    """Reads every image once; the same bytes feed the cache key and the request.

    Raises:
        ModelError: there are no messages, a role is unknown, or images sit on a non-user turn.
    """
    if not messages:
        raise ModelError("no messages to send")
    prepared = []
    for message in messages:
        if message.role not in ("system", "user", "assistant"):
            raise ModelError(f"unknown message role {message.role!r}; expected system, user or assistant")
        # The providers only take images from the user side of the conversation.
        if message.images and message.role != "user":
            raise ModelError(f"images can only be sent on user messages, found some on a {message.role} message")
        images = tuple(load_image(path) for path in message.images)
        prepared.append(PreparedMessage(role=message.role, text=message.text, images=images))
    return tuple(prepared)


# --------------------------------------------------------------------------- cache


def default_cache_path() -> Path:
    """``$CANDO_RESPONSE_CACHE``, else ``~/.cache/cando-sim/responses.sqlite``."""
    env = os.environ.get(CACHE_ENV)
    if env:
        return Path(env).expanduser()
    return Path.home() / ".cache" / "cando-sim" / "responses.sqlite"


def cache_key(
    provider: str,
    model: str,
    messages: Sequence[PreparedMessage],
    *,
    temperature: float,
    seed: int | None,
    max_tokens: int,
) -> str:
    """The sha256 naming one request. Images count by content hash, never by path."""
    payload = {
        "provider": provider,
        "model": model,
        "messages": [
            {"role": m.role, "text": m.text, "images": [image.sha256 for image in m.images]} for m in messages
        ],
        "temperature": float(temperature),
        "seed": seed,
        "max_tokens": max_tokens,
    }
    encoded = json.dumps(payload, sort_keys=True, ensure_ascii=False, separators=(",", ":"))
    return hashlib.sha256(encoded.encode("utf-8")).hexdigest()


@dataclasses.dataclass(frozen=True)
class CachedResponse:
    """One stored answer."""

    text: str
    usage: Mapping[str, Any]
    created: float  # seconds since the epoch


class ResponseCache:
    """Model answers in an SQLite file, keyed by :func:`cache_key`.

    Every operation opens its own connection, so one cache can be shared by threads and by
    processes; WAL mode lets readers proceed while another process writes.
    """

    def __init__(self, path: str | os.PathLike[str] | None = None):
        self.path = Path(path).expanduser() if path is not None else default_cache_path()
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with self._connect() as conn:
            conn.execute("PRAGMA journal_mode=WAL")
            conn.execute(
                "CREATE TABLE IF NOT EXISTS responses ("
                " key TEXT PRIMARY KEY, provider TEXT NOT NULL, model TEXT NOT NULL,"
                " text TEXT NOT NULL, usage TEXT NOT NULL, created REAL NOT NULL)"
            )

    @contextlib.contextmanager
    def _connect(self):
        conn = sqlite3.connect(self.path, timeout=_SQLITE_BUSY_TIMEOUT)
        try:
            with conn:  # commits, or rolls back on error
                yield conn
        finally:
            conn.close()

    def get(self, key: str) -> CachedResponse | None:
        """The stored answer for ``key``, or None."""
        with self._connect() as conn:
            row = conn.execute("SELECT text, usage, created FROM responses WHERE key = ?", (key,)).fetchone()
        if row is None:
            return None
        return CachedResponse(text=row[0], usage=json.loads(row[1]), created=row[2])

    def put(self, key: str, *, provider: str, model: str, text: str, usage: Mapping[str, Any]) -> None:
        """Stores (or replaces) the answer for ``key``."""
        with self._connect() as conn:
            conn.execute(
                "INSERT OR REPLACE INTO responses (key, provider, model, text, usage, created)"
                " VALUES (?, ?, ?, ?, ?, ?)",
                (key, provider, model, text, json.dumps(dict(usage), default=str), time.time()),
            )

    def __len__(self) -> int:
        with self._connect() as conn:
            return conn.execute("SELECT COUNT(*) FROM responses").fetchone()[0]


# --------------------------------------------------------------------------- retries


@dataclasses.dataclass(frozen=True)
class RetryPolicy:
    """Exponential backoff with jitter.

    Attributes:
        max_attempts: tries in all, the first included (1 means no retry).
        backoff: the delay before the first retry, seconds; it doubles with each retry.
        max_backoff: the cap on one delay, seconds (a server's Retry-After is capped too).
    """

    max_attempts: int = 4
    backoff: float = 1.0
    max_backoff: float = 30.0

    def __post_init__(self):
        if self.max_attempts < 1:
            raise ValueError(f"max_attempts must be at least 1, got {self.max_attempts}")
        if self.backoff < 0 or self.max_backoff < 0:
            raise ValueError(f"backoff and max_backoff must be non-negative, got {self.backoff}, {self.max_backoff}")

    def delay(self, retry: int, rng: random.Random, retry_after: float | None = None) -> float:
        """Seconds to wait before retry number ``retry`` (0 for the first).

        "Equal jitter": half the exponential step is fixed and half random, so clients that failed
        together spread out, yet none retries at once.
        """
        step = min(self.max_backoff, self.backoff * 2.0**retry)
        delay = step / 2 + rng.uniform(0, step / 2)
        if retry_after is not None:
            delay = max(delay, min(retry_after, self.max_backoff))
        return delay


@dataclasses.dataclass(frozen=True)
class CallFailure:
    """How :meth:`BaseClient.complete` treats one failed attempt."""

    retryable: bool
    status: int | None = None  # the HTTP status, when there was a response
    retry_after: float | None = None  # seconds the server asked us to wait


def retryable_status(status: int) -> bool:
    """Rate limits, request timeouts and server errors are retried; other 4xx are the caller's fault."""
    return status in (408, 429) or status >= 500


def retry_after_seconds(headers: Mapping[str, str] | None) -> float | None:
    """Reads ``retry-after-ms`` or ``retry-after`` (seconds) from response headers, if present."""
    if not headers:
        return None
    for name, scale in (("retry-after-ms", 1e-3), ("retry-after", 1.0)):
        value = headers.get(name)
        if value is None:
            continue
        try:
            seconds = float(value) * scale
        except ValueError:
            continue  # an HTTP date: rare enough to fall back on our own backoff
        if seconds >= 0:
            return seconds
    return None


# --------------------------------------------------------------------------- clients


def require_sdk(module: str, extra: str) -> ModuleType:
    """Imports a provider SDK, or says which extra installs it.

    Raises:
        ModelError: the SDK is not installed.
    """
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        raise ModelError(f"the {extra} client needs the {module!r} package: pip install 'cando-sim[{extra}]'") from exc


@dataclasses.dataclass(frozen=True)
class Reply:
    """What a provider call returns: the text and normalised token usage."""

    text: str
    usage: Mapping[str, Any] = dataclasses.field(default_factory=dict)


class BaseClient(abc.ABC):
    """A :class:`~policies.model.ChatModel` backed by a remote API.

    Args:
        model: the provider's model id, e.g. ``"gpt-4o"``.
        api_key: the key; when None it is read from the provider's environment variable at the
            first request that misses the cache (so cached runs replay without a key).
        base_url: the API root; None means the provider's public endpoint.
        timeout: the limit on one HTTP attempt, seconds.
        max_attempts: tries per completion, the first included.
        backoff: the first retry delay, seconds; doubles each retry, with jitter.
        max_backoff: the cap on one retry delay, seconds.
        max_concurrency: requests this client has in flight at once, across threads.
        cache: True for the SQLite response cache, False for none, or a :class:`ResponseCache`.
        cache_path: the cache file when ``cache`` is True; default :func:`default_cache_path`.
    """

    #: The provider part of ``name`` ("openai", "anthropic", ...).
    provider: str = ""
    #: Environment variables searched for the key, in order; empty means no key is needed.
    key_env: tuple[str, ...] = ()
    #: The public API root, when ``base_url`` is None.
    default_base_url: str = ""

    def __init__(
        self,
        model: str,
        *,
        api_key: str | None = None,
        base_url: str | None = None,
        timeout: float = 60.0,
        max_attempts: int = 4,
        backoff: float = 1.0,
        max_backoff: float = 30.0,
        max_concurrency: int = 4,
        cache: bool | ResponseCache = True,
        cache_path: str | os.PathLike[str] | None = None,
    ):
        if not model:
            raise ValueError("a model id is required")
        if timeout <= 0:
            raise ValueError(f"timeout must be positive, got {timeout}")
        if max_concurrency < 1:
            raise ValueError(f"max_concurrency must be at least 1, got {max_concurrency}")
        self.model = model
        self.name = f"{self.provider}:{model}"
        self.base_url = base_url
        self.timeout = float(timeout)
        self.retry = RetryPolicy(max_attempts=max_attempts, backoff=backoff, max_backoff=max_backoff)
        self.max_concurrency = max_concurrency
        if isinstance(cache, ResponseCache):
            self.cache: ResponseCache | None = cache
        else:
            self.cache = ResponseCache(cache_path) if cache else None
        self._api_key = api_key
        self._slots = threading.BoundedSemaphore(max_concurrency)
        self._rng = random.Random()  # jitter only; never affects what is asked or answered
        self._sdk_client: Any = None
        self._sdk_lock = threading.Lock()

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.model!r}, base_url={self.base_url!r})"

    # -- hooks for providers

    @abc.abstractmethod
    def _make_sdk_client(self, api_key: str | None) -> Any:
        """Builds the SDK client (once, on the first uncached request), with SDK retries off."""

    @abc.abstractmethod
    def _call(
        self,
        sdk: Any,
        messages: Sequence[PreparedMessage],
        *,
        temperature: float,
        seed: int | None,
        max_tokens: int,
    ) -> Reply:
        """One request. Raises the SDK's exception on failure, or ModelError for a bad answer."""

    def _classify(self, exc: Exception) -> CallFailure:
        """Decides whether a failure is transient. Providers extend this for their SDK's errors."""
        return CallFailure(retryable=isinstance(exc, TimeoutError | ConnectionError))

    def _list_models(self, sdk: Any) -> list[str]:
        """The model ids the server lists (one request). Raises the SDK's exception on failure."""
        raise NotImplementedError

    # -- preflight

    @property
    def endpoint(self) -> str:
        """The API root requests go to."""
        return self.base_url or self.default_base_url

    def _key_source(self) -> str:
        if self._api_key:
            return "api_key="
        return next((v for v in self.key_env if os.environ.get(v, "").strip()), " or ".join(self.key_env))

    def preflight(self) -> list[str]:
        """Checks, before any run, that this client can work: the key is set and the server answers.

        One cheap request: the provider's model list (no tokens), or, on a server without one,
        a one-token completion. The response cache is not consulted. Nothing is retried.

        Returns:
            Notes: the model is not in the server's list (it may still be served).

        Raises:
            ModelError: naming the missing key's variable, the URL that cannot be reached, or
                the variable whose key the server refused (HTTP 401 or 403).
        """
        key = self.resolve_api_key()
        sdk = self._make_sdk_client(key)
        try:
            listed = [m.removeprefix("models/") for m in self._list_models(sdk)]
        except Exception as exc:  # the SDKs raise many types; _classify sorts them
            failure = self._classify(exc)
            if failure.status not in _NO_MODEL_LIST:
                raise self._preflight_error(exc, failure) from exc
            listed = None
        if listed is None:
            try:
                self._call(sdk, prepare_messages([Message("user", "Reply with OK.")]), temperature=0.0, seed=None,
                           max_tokens=1)  # fmt: skip
            except ModelError:
                pass  # the server answered, without text in one token: it is there and takes the key
            except Exception as exc:
                raise self._preflight_error(exc, self._classify(exc)) from exc
            return []
        if listed and self.model not in listed:
            shown = ", ".join(sorted(listed)[:8]) + (", ..." if len(listed) > 8 else "")
            return [f"{self.name}: {self.endpoint} does not list model {self.model!r} (it lists {shown})"]
        return []

    def _preflight_error(self, exc: Exception, failure: CallFailure) -> ModelError:
        url, status = self.endpoint, failure.status
        if status in (401, 403):
            return ModelError(f"{self.name}: {url} refused the API key from {self._key_source()} (HTTP {status}): "
                              f"{exc}")  # fmt: skip
        if status is None:
            return ModelError(f"{self.name}: cannot reach {url} ({type(exc).__name__}: {exc}); is the server up, "
                              "and is --base-url right?")  # fmt: skip
        return ModelError(f"{self.name}: {url} answered HTTP {status}: {exc}")

    # -- the ChatModel interface

    def resolve_api_key(self) -> str | None:
        """The explicit key, else the first set environment variable in ``key_env``.

        Raises:
            ModelError: the provider needs a key and none is set.
        """
        if self._api_key:
            return self._api_key
        if not self.key_env:
            return None
        for var in self.key_env:
            value = os.environ.get(var, "").strip()
            if value:
                return value
        raise ModelError(f"{self.name} needs an API key: set {' or '.join(self.key_env)} (or pass api_key=)")

    def _sdk(self) -> Any:
        with self._sdk_lock:
            if self._sdk_client is None:
                self._sdk_client = self._make_sdk_client(self.resolve_api_key())
            return self._sdk_client

    def complete(
        self,
        messages: Sequence[Message],
        *,
        temperature: float = 0.0,
        seed: int | None = None,
        max_tokens: int = 1024,
    ) -> Completion:
        """Answers ``messages``, from the cache when this exact request was answered before.

        Raises:
            ModelError: bad input, a missing key, a non-retryable API error, or retries used up.
        """
        if max_tokens < 1:
            raise ModelError(f"max_tokens must be at least 1, got {max_tokens}")
        prepared = prepare_messages(messages)
        key = cache_key(self.provider, self.model, prepared, temperature=temperature, seed=seed, max_tokens=max_tokens)
        if self.cache is not None:
            hit = self.cache.get(key)
            if hit is not None:
                return Completion(text=hit.text, model=self.name, cached=True, usage=hit.usage)
        sdk = self._sdk()
        with self._slots:
            reply = self._call_with_retries(sdk, prepared, temperature=temperature, seed=seed, max_tokens=max_tokens)
        if self.cache is not None:
            self.cache.put(key, provider=self.provider, model=self.model, text=reply.text, usage=reply.usage)
        return Completion(text=reply.text, model=self.name, cached=False, usage=dict(reply.usage))

    def _call_with_retries(self, sdk: Any, prepared: Sequence[PreparedMessage], **params: Any) -> Reply:
        attempts = self.retry.max_attempts
        for attempt in range(attempts):
            try:
                return self._call(sdk, prepared, **params)
            except ModelError:
                raise  # our own verdict on the answer (empty, blocked): asking again won't help
            except Exception as exc:  # the SDKs raise many types; _classify sorts them
                failure = self._classify(exc)
                status = f"HTTP {failure.status}: " if failure.status is not None else ""
                if not failure.retryable:
                    raise ModelError(f"{self.name} request failed ({status}{type(exc).__name__}): {exc}") from exc
                if attempt + 1 == attempts:
                    raise ModelError(
                        f"{self.name} failed after {attempts} attempt(s) ({status}{type(exc).__name__}): {exc}"
                    ) from exc
                time.sleep(self.retry.delay(attempt, self._rng, failure.retry_after))
        raise AssertionError("unreachable")  # the loop returns or raises
