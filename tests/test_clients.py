"""Tests for policies.clients against local servers speaking each provider's wire format.

Nothing here leaves 127.0.0.1: an autouse fixture refuses any other connection or DNS lookup.
"""

from __future__ import annotations

import base64
import dataclasses
import http.server
import json
import random
import socket
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

import cv2
import numpy as np
import pytest

from policies.clients import (
    PROVIDERS,
    AnthropicClient,
    GeminiClient,
    OpenAIClient,
    ResponseCache,
    model_from_spec,
)
from policies.clients.base import RetryPolicy, cache_key, detect_mime, load_image, prepare_messages, retry_after_seconds
from policies.model import ChatModel, Message, ModelError

# The anthropic SDK warns on every call naming a retired model; the spec's example model is one.
pytestmark = pytest.mark.filterwarnings("ignore:The model .* is deprecated:DeprecationWarning")

# Retries in tests wait about a millisecond: the server fails on purpose, nothing recovers with time.
FAST = {"backoff": 0.001, "max_backoff": 0.005, "timeout": 5.0}

_LOOPBACK = {"127.0.0.1", "::1", "localhost"}
_ENV_TO_CLEAR = (
    "OPENAI_API_KEY",
    "OPENAI_BASE_URL",
    "OPENAI_ORG_ID",
    "OPENAI_PROJECT_ID",
    "ANTHROPIC_API_KEY",
    "ANTHROPIC_AUTH_TOKEN",
    "ANTHROPIC_BASE_URL",
    "ANTHROPIC_PROFILE",
    "ANTHROPIC_CUSTOM_HEADERS",
    "GEMINI_API_KEY",
    "GOOGLE_API_KEY",
    "GOOGLE_GENAI_API_VERSION",
    "GOOGLE_GENAI_USE_VERTEXAI",
    "GOOGLE_GENAI_HTTP_CLIENT",
)


@pytest.fixture(autouse=True)
def _sealed(monkeypatch, tmp_path):
    """Loopback only, no proxies, no real keys, and no cache outside tmp_path."""
    real_connect = socket.socket.connect
    real_getaddrinfo = socket.getaddrinfo

    def connect(sock, address):
        if sock.family in (socket.AF_INET, socket.AF_INET6) and address[0] not in _LOOPBACK:
            raise OSError(f"test tried to reach {address!r}")
        return real_connect(sock, address)

    def getaddrinfo(host, *args, **kwargs):
        if host not in _LOOPBACK:
            raise OSError(f"test tried to resolve {host!r}")
        return real_getaddrinfo(host, *args, **kwargs)

    monkeypatch.setattr(socket.socket, "connect", connect)
    monkeypatch.setattr(socket, "getaddrinfo", getaddrinfo)
    for var in _ENV_TO_CLEAR:
        monkeypatch.delenv(var, raising=False)
    for var in ("HTTP_PROXY", "HTTPS_PROXY", "ALL_PROXY"):
        monkeypatch.delenv(var, raising=False)
        monkeypatch.delenv(var.lower(), raising=False)
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")
    monkeypatch.setenv("CANDO_RESPONSE_CACHE", str(tmp_path / "default-cache.sqlite"))


# --- A fake provider API ---------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Recorded:
    """One request the fake API received. Header names are lower-cased."""

    path: str
    query: str
    headers: dict[str, str]
    body: dict[str, Any]


class FakeAPI:
    """A threaded HTTP server that answers like one provider and records every request.

    ``failures`` are statuses answered, in order, before the first success; ``always`` is a status
    answered to everything; ``delay`` is how long each answer takes, seconds.
    """

    def __init__(self, case: Case):
        self.case = case
        self.requests: list[Recorded] = []
        self.failures: list[int] = []
        self.always: int | None = None
        self.delay = 0.0
        self.in_flight = 0
        self.max_in_flight = 0
        self._answers = 0
        self._lock = threading.Lock()
        api = self

        class Handler(http.server.BaseHTTPRequestHandler):
            def do_POST(self):
                api._handle(self)

            def log_message(self, *args):
                pass

        class Server(http.server.ThreadingHTTPServer):
            def handle_error(self, request, client_address):
                pass  # a client that timed out leaves a broken pipe behind: expected here

        self._server = Server(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self._server.server_port}"
        # A short poll interval: shutdown() waits up to one interval, once per test.
        self._thread = threading.Thread(target=self._server.serve_forever, args=(0.01,), daemon=True)
        self._thread.start()

    def close(self):
        self._server.shutdown()
        self._server.server_close()

    def _handle(self, handler: http.server.BaseHTTPRequestHandler):
        length = int(handler.headers.get("content-length") or 0)
        raw = handler.rfile.read(length)
        split = urlsplit(handler.path)
        headers = {k.lower(): v for k, v in handler.headers.items()}
        with self._lock:
            self.requests.append(Recorded(split.path, split.query, headers, json.loads(raw or b"{}")))
            self.in_flight += 1
            self.max_in_flight = max(self.max_in_flight, self.in_flight)
            status = self.always or (self.failures.pop(0) if self.failures else 200)
            if status == 200:
                self._answers += 1
                number = self._answers
        try:
            time.sleep(self.delay)
        finally:
            # Out of flight before the answer goes out: once the client has it, it may send the
            # next request at once, before this thread would run again (a race under load).
            with self._lock:
                self.in_flight -= 1
        body = self.case.reply(f"answer {number}") if status == 200 else self.case.error(status)
        data = json.dumps(body).encode()
        handler.send_response(status)
        handler.send_header("content-type", "application/json")
        handler.send_header("content-length", str(len(data)))
        handler.end_headers()
        handler.wfile.write(data)


def _openai_reply(text: str) -> dict:
    return {
        "id": "chatcmpl-1",
        "object": "chat.completion",
        "created": 1_700_000_000,
        "model": "gpt-4o-2024-08-06",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": text}, "finish_reason": "stop"}],
        "usage": {"prompt_tokens": 11, "completion_tokens": 3, "total_tokens": 14},
    }


def _anthropic_reply(text: str) -> dict:
    return {
        "id": "msg_01",
        "type": "message",
        "role": "assistant",
        "model": "claude-3-opus-20240229",
        "content": [{"type": "text", "text": text}],
        "stop_reason": "end_turn",
        "stop_sequence": None,
        "usage": {"input_tokens": 11, "output_tokens": 3},
    }


def _gemini_reply(text: str) -> dict:
    return {
        "candidates": [{"content": {"role": "model", "parts": [{"text": text}]}, "finishReason": "STOP", "index": 0}],
        "usageMetadata": {"promptTokenCount": 11, "candidatesTokenCount": 3, "totalTokenCount": 14},
        "modelVersion": "gemini-1.5-pro-002",
    }


@dataclasses.dataclass(frozen=True)
class Case:
    """One provider: how to build its client against a FakeAPI, and how its API answers."""

    provider: str
    key_env: str
    path: str  # the request path the SDK uses
    make: Callable[..., Any]  # (server url, **options) -> client
    reply: Callable[[str], dict]
    error: Callable[[int], dict]


CASES = {
    "openai": Case(
        provider="openai",
        key_env="OPENAI_API_KEY",
        path="/v1/chat/completions",
        make=lambda url, **o: OpenAIClient("gpt-4o", base_url=f"{url}/v1", **o),
        reply=_openai_reply,
        error=lambda s: {"error": {"message": f"status {s}", "type": "server_error", "code": None}},
    ),
    "anthropic": Case(
        provider="anthropic",
        key_env="ANTHROPIC_API_KEY",
        path="/v1/messages",
        make=lambda url, **o: AnthropicClient("claude-3-opus-20240229", base_url=url, **o),
        reply=_anthropic_reply,
        error=lambda s: {"type": "error", "error": {"type": "api_error", "message": f"status {s}"}},
    ),
    "gemini": Case(
        provider="gemini",
        key_env="GEMINI_API_KEY",
        # google-genai 3.x defaults to the v1 API, not v1beta.
        path="/v1/models/gemini-1.5-pro:generateContent",
        make=lambda url, **o: GeminiClient("gemini-1.5-pro", base_url=url, **o),
        reply=_gemini_reply,
        error=lambda s: {"error": {"code": s, "message": f"status {s}", "status": "INTERNAL"}},
    ),
}


@pytest.fixture(params=list(CASES), ids=list(CASES))
def case(request) -> Case:
    return CASES[request.param]


@pytest.fixture
def api(case):
    server = FakeAPI(case)
    yield server
    server.close()


@pytest.fixture
def make_client(api, case, monkeypatch, tmp_path):
    """Builds the case's client with a key in its environment variable and a cache in tmp_path."""
    monkeypatch.setenv(case.key_env, "test-key-123")

    def make(**options):
        options = {**FAST, "cache_path": tmp_path / "cache.sqlite", **options}
        return case.make(api.url, **options)

    return make


# --- Images ----------------------------------------------------------------------------------------


def _write_png(path: Path, value: int = 0) -> bytes:
    pixels = np.full((4, 4, 3), value, dtype=np.uint8)
    ok, encoded = cv2.imencode(".png", pixels)
    assert ok
    path.write_bytes(encoded.tobytes())
    return path.read_bytes()


def _write_jpeg(path: Path) -> bytes:
    pixels = np.random.default_rng(0).integers(0, 255, (8, 8, 3), dtype=np.uint8)
    ok, encoded = cv2.imencode(".jpg", pixels)
    assert ok
    path.write_bytes(encoded.tobytes())
    return path.read_bytes()


@pytest.fixture
def images(tmp_path) -> tuple[Path, bytes, Path, bytes]:
    png, jpg = tmp_path / "scene.png", tmp_path / "scene.jpg"
    return png, _write_png(png), jpg, _write_jpeg(jpg)


def _conversation(png: Path, jpg: Path) -> list[Message]:
    return [
        Message("system", "You are a household robot planner."),
        Message("user", "Plan for the scene.", images=(str(png), str(jpg))),
        Message("assistant", "Which object?"),
        Message("user", "The cup."),
    ]


def test_image_loading_detects_mime_from_content(tmp_path, images):
    png, png_bytes, jpg, jpg_bytes = images
    disguised = tmp_path / "actually_png.jpg"  # the name lies; the bytes decide
    disguised.write_bytes(png_bytes)
    assert load_image(png).mime_type == "image/png"
    assert load_image(jpg).mime_type == "image/jpeg"
    assert load_image(disguised).mime_type == "image/png"
    assert base64.b64decode(load_image(jpg).base64) == jpg_bytes
    assert detect_mime(b"RIFF\x00\x00\x00\x00WEBPVP8 ") == "image/webp"
    assert detect_mime(b"GIF89a...") == "image/gif"
    (tmp_path / "notes.txt").write_text("not an image")
    with pytest.raises(ModelError, match="not a jpeg, png, webp or gif"):
        load_image(tmp_path / "notes.txt")
    with pytest.raises(ModelError, match="cannot read image"):
        load_image(tmp_path / "missing.png")
    with pytest.raises(ModelError, match="only be sent on user messages"):
        prepare_messages([Message("assistant", "x", images=(str(png),))])


# --- Request shapes, one test per provider -------------------------------------------------------


def _data_url_bytes(url: str, mime: str) -> bytes:
    prefix = f"data:{mime};base64,"
    assert url.startswith(prefix), url[:40]
    return base64.b64decode(url[len(prefix) :])


@pytest.mark.parametrize("case", ["openai"], indirect=True)
def test_openai_request_shape(make_client, api, images):
    png, png_bytes, jpg, jpg_bytes = images
    completion = make_client().complete(_conversation(png, jpg), temperature=0.3, seed=7, max_tokens=55)
    assert completion.text == "answer 1" and not completion.cached
    assert completion.model == "openai:gpt-4o"
    assert completion.usage["input_tokens"] == 11 and completion.usage["output_tokens"] == 3
    assert completion.usage["served_model"] == "gpt-4o-2024-08-06"
    [request] = api.requests
    assert request.path == "/v1/chat/completions"
    assert request.headers["authorization"] == "Bearer test-key-123"
    body = request.body
    assert body["model"] == "gpt-4o"
    assert (body["temperature"], body["seed"], body["max_tokens"]) == (0.3, 7, 55)
    system, user, assistant, follow_up = body["messages"]
    assert system == {"role": "system", "content": "You are a household robot planner."}
    assert user["role"] == "user"
    text, png_part, jpg_part = user["content"]
    assert text == {"type": "text", "text": "Plan for the scene."}
    assert png_part["type"] == jpg_part["type"] == "image_url"
    assert _data_url_bytes(png_part["image_url"]["url"], "image/png") == png_bytes
    assert _data_url_bytes(jpg_part["image_url"]["url"], "image/jpeg") == jpg_bytes
    assert assistant == {"role": "assistant", "content": "Which object?"}
    assert follow_up == {"role": "user", "content": "The cup."}


@pytest.mark.parametrize("case", ["openai"], indirect=True)
def test_openai_max_completion_tokens_option(make_client, api):
    make_client(max_tokens_field="max_completion_tokens").complete([Message("user", "hi")], max_tokens=9)
    body = api.requests[0].body
    assert body["max_completion_tokens"] == 9 and "max_tokens" not in body
    assert "seed" not in body  # seed=None is not sent


@pytest.mark.parametrize("case", ["anthropic"], indirect=True)
def test_anthropic_request_shape(make_client, api, images):
    png, png_bytes, jpg, jpg_bytes = images
    completion = make_client().complete(_conversation(png, jpg), temperature=0.3, seed=7, max_tokens=55)
    assert completion.text == "answer 1"
    assert completion.model == "anthropic:claude-3-opus-20240229"
    assert completion.usage["total_tokens"] == 14
    [request] = api.requests
    assert request.path == "/v1/messages"
    # anthropic 2.x sends the API key as a bearer token, not as x-api-key.
    assert request.headers["authorization"] == "Bearer test-key-123"
    assert "anthropic-version" in request.headers
    body = request.body
    assert body["model"] == "claude-3-opus-20240229"
    assert body["system"] == "You are a household robot planner."
    assert body["max_tokens"] == 55 and body["temperature"] == 0.3
    assert "seed" not in body  # the Messages API has no seed
    user, assistant, follow_up = body["messages"]
    png_block, jpg_block, text = user["content"]
    assert user["role"] == "user"
    assert png_block["type"] == "image" and png_block["source"]["type"] == "base64"
    assert png_block["source"]["media_type"] == "image/png"
    assert base64.b64decode(png_block["source"]["data"]) == png_bytes
    assert jpg_block["source"]["media_type"] == "image/jpeg"
    assert base64.b64decode(jpg_block["source"]["data"]) == jpg_bytes
    assert text == {"type": "text", "text": "Plan for the scene."}
    assert assistant == {"role": "assistant", "content": "Which object?"}
    assert follow_up == {"role": "user", "content": "The cup."}


@pytest.mark.parametrize("case", ["anthropic"], indirect=True)
def test_anthropic_temperature_can_be_left_out(make_client, api):
    make_client(send_temperature=False).complete([Message("user", "hi")], temperature=0.5)
    assert "temperature" not in api.requests[0].body


@pytest.mark.parametrize("case", ["gemini"], indirect=True)
def test_gemini_request_shape(make_client, api, images):
    png, png_bytes, jpg, jpg_bytes = images
    completion = make_client().complete(_conversation(png, jpg), temperature=0.3, seed=7, max_tokens=55)
    assert completion.text == "answer 1"
    assert completion.model == "gemini:gemini-1.5-pro"
    assert completion.usage["served_model"] == "gemini-1.5-pro-002"
    assert completion.usage["total_tokens"] == 14
    [request] = api.requests
    assert request.path == "/v1/models/gemini-1.5-pro:generateContent"
    assert request.headers["x-goog-api-key"] == "test-key-123"
    body = request.body
    assert body["systemInstruction"]["parts"] == [{"text": "You are a household robot planner."}]
    config = body["generationConfig"]
    assert (config["temperature"], config["seed"], config["maxOutputTokens"]) == (0.3, 7, 55)
    user, model_turn, follow_up = body["contents"]
    assert user["role"] == "user"
    text, png_part, jpg_part = user["parts"]
    assert text == {"text": "Plan for the scene."}
    for part, mime, data in ((png_part, "image/png", png_bytes), (jpg_part, "image/jpeg", jpg_bytes)):
        inline = part["inlineData"]
        # The SDK writes mime_type in snake case inside camel-case inlineData, and URL-safe base64;
        # the API's proto-JSON parser takes both spellings and both alphabets.
        assert inline.get("mimeType", inline.get("mime_type")) == mime
        assert base64.urlsafe_b64decode(inline["data"]) == data
    assert model_turn == {"role": "model", "parts": [{"text": "Which object?"}]}
    assert follow_up == {"role": "user", "parts": [{"text": "The cup."}]}


@pytest.mark.parametrize("case", ["gemini"], indirect=True)
def test_gemini_api_version_and_google_api_key(make_client, api, monkeypatch):
    monkeypatch.delenv("GEMINI_API_KEY")
    monkeypatch.setenv("GOOGLE_API_KEY", "google-key")
    make_client(api_version="v1beta").complete([Message("user", "hi")])
    request = api.requests[0]
    assert request.path == "/v1beta/models/gemini-1.5-pro:generateContent"
    assert request.headers["x-goog-api-key"] == "google-key"
    assert "seed" not in request.body["generationConfig"]


# --- Behaviour shared by every provider ------------------------------------------------------------


def test_is_a_chat_model(make_client, case):
    client = make_client()
    assert isinstance(client, ChatModel)
    assert client.name.startswith(f"{case.provider}:")


def test_explicit_api_key_beats_environment(make_client, api, case, monkeypatch):
    monkeypatch.delenv(case.key_env)
    make_client(api_key="explicit-key").complete([Message("user", "hi")])
    headers = api.requests[0].headers
    assert "explicit-key" in (headers.get("authorization", "") + headers.get("x-goog-api-key", ""))


def test_missing_key_names_the_variable(make_client, api, case, monkeypatch):
    monkeypatch.delenv(case.key_env)
    client = make_client()
    with pytest.raises(ModelError, match=case.key_env):
        client.complete([Message("user", "hi")])
    assert api.requests == []


def test_cached_answer_replays_without_a_key(make_client, api, case, monkeypatch):
    make_client().complete([Message("user", "hi")])
    monkeypatch.delenv(case.key_env)
    replay = make_client().complete([Message("user", "hi")])
    assert replay.cached and replay.text == "answer 1"
    assert len(api.requests) == 1


@pytest.mark.parametrize("failures", [[500, 500], [429], [503, 429, 502]])
def test_transient_errors_are_retried(make_client, api, failures):
    api.failures = list(failures)
    completion = make_client(max_attempts=4).complete([Message("user", "hi")])
    assert completion.text == "answer 1"
    assert len(api.requests) == len(failures) + 1
    assert len({json.dumps(r.body, sort_keys=True) for r in api.requests}) == 1  # same request each time


@pytest.mark.parametrize("status", [400, 401, 403, 404])
def test_client_errors_are_not_retried(make_client, api, status):
    api.always = status
    with pytest.raises(ModelError, match=f"HTTP {status}"):
        make_client(max_attempts=4).complete([Message("user", "hi")])
    assert len(api.requests) == 1


def test_persistent_server_error_gives_up_after_max_attempts(make_client, api):
    api.always = 500
    with pytest.raises(ModelError, match="after 3 attempt") as info:
        make_client(max_attempts=3).complete([Message("user", "hi")])
    assert info.value.__cause__ is not None  # the SDK's error is kept as the cause
    assert len(api.requests) == 3


def test_failures_are_not_cached(make_client, api):
    api.failures = [400]
    client = make_client()
    with pytest.raises(ModelError):
        client.complete([Message("user", "hi")])
    assert client.complete([Message("user", "hi")]).text == "answer 1"
    assert len(api.requests) == 2


def test_timeout_is_retried_then_fails(make_client, api):
    api.delay = 0.6  # well past the client's 0.2 s
    client = make_client(timeout=0.2, max_attempts=2)
    start = time.monotonic()
    with pytest.raises(ModelError, match="after 2 attempt"):
        client.complete([Message("user", "hi")])
    assert time.monotonic() - start < 2 * 0.6  # the client gave up before the server answered
    assert len(api.requests) == 2


def test_cache_hits_and_misses(make_client, api, tmp_path):
    png = tmp_path / "view.png"
    _write_png(png, value=10)
    client = make_client()

    def ask(text="Plan.", temperature=0.0):
        return client.complete([Message("user", text, images=(str(png),))], temperature=temperature)

    first = ask()
    again = ask()
    assert (first.text, first.cached) == ("answer 1", False)
    assert (again.text, again.cached) == ("answer 1", True)
    assert again.usage == first.usage
    assert len(api.requests) == 1
    assert ask(temperature=0.7).text == "answer 2"
    assert ask(text="Plan again.").text == "answer 3"
    _write_png(png, value=200)  # same path, new bytes
    assert ask().text == "answer 4"
    assert len(api.requests) == 4
    # A new client on the same file sees every stored answer.
    fresh = make_client()
    replay = fresh.complete([Message("user", "Plan.", images=(str(png),))])
    assert (replay.text, replay.cached) == ("answer 4", True)
    assert len(api.requests) == 4
    assert len(ResponseCache(tmp_path / "cache.sqlite")) == 4


def test_seed_and_max_tokens_key_the_cache(make_client, api):
    client = make_client()
    client.complete([Message("user", "hi")], seed=1)
    client.complete([Message("user", "hi")], seed=2)
    client.complete([Message("user", "hi")], seed=2, max_tokens=10)
    assert client.complete([Message("user", "hi")], seed=2).cached
    assert len(api.requests) == 3


def test_cache_can_be_disabled(make_client, api):
    client = make_client(cache=False)
    assert client.cache is None
    assert not client.complete([Message("user", "hi")]).cached
    assert not client.complete([Message("user", "hi")]).cached
    assert len(api.requests) == 2


def test_concurrency_limit(make_client, api):
    api.delay = 0.2
    client = make_client(max_concurrency=2, cache=False)
    with ThreadPoolExecutor(max_workers=6) as pool:
        texts = list(pool.map(lambda i: client.complete([Message("user", f"q{i}")]).text, range(6)))
    assert sorted(texts) == sorted(f"answer {i}" for i in range(1, 7))
    assert len(api.requests) == 6
    assert 1 < api.max_in_flight <= 2


# --- Cache, retry policy and spec parsing, without a server ---------------------------------------


def test_cache_key_uses_image_content_not_path(tmp_path, images):
    png, png_bytes, _, _ = images
    copy = tmp_path / "copy.png"
    copy.write_bytes(png_bytes)

    def key(path, **params):
        params = {"temperature": 0.0, "seed": None, "max_tokens": 100, **params}
        return cache_key("openai", "gpt-4o", prepare_messages([Message("user", "x", images=(str(path),))]), **params)

    assert key(png) == key(copy)
    assert key(png) != key(png, temperature=0.5)
    assert key(png) != key(png, seed=0)
    assert cache_key("openai", "gpt-4o", (), temperature=0, seed=None, max_tokens=1) != cache_key(
        "vllm", "gpt-4o", (), temperature=0, seed=None, max_tokens=1
    )


def test_cache_is_shared_across_threads(tmp_path):
    cache = ResponseCache(tmp_path / "shared.sqlite")

    def write(i):
        cache.put(f"k{i}", provider="p", model="m", text=f"t{i}", usage={"i": i})
        return ResponseCache(tmp_path / "shared.sqlite").get(f"k{i}")

    with ThreadPoolExecutor(max_workers=8) as pool:
        results = list(pool.map(write, range(40)))
    assert [r.text for r in results] == [f"t{i}" for i in range(40)]
    assert results[3].usage == {"i": 3}
    assert len(cache) == 40
    assert cache.get("absent") is None


def test_default_cache_path_follows_environment(tmp_path, monkeypatch, case):
    monkeypatch.setenv(case.key_env, "k")
    client = case.make("http://127.0.0.1:9")
    assert client.cache.path == tmp_path / "default-cache.sqlite"


def test_retry_policy_delays_grow_and_are_capped():
    policy = RetryPolicy(max_attempts=5, backoff=1.0, max_backoff=4.0)
    rng = random.Random(0)
    for retry, step in enumerate([1.0, 2.0, 4.0, 4.0]):
        assert step / 2 <= policy.delay(retry, rng) <= step
    assert policy.delay(0, rng, retry_after=3.0) == 3.0
    assert policy.delay(0, rng, retry_after=100.0) == 4.0  # a server's wish is capped too
    assert retry_after_seconds({"retry-after": "2"}) == 2.0
    assert retry_after_seconds({"retry-after-ms": "250"}) == 0.25
    assert retry_after_seconds({"retry-after": "Wed, 21 Oct 2026 07:28:00 GMT"}) is None
    with pytest.raises(ValueError):
        RetryPolicy(max_attempts=0)


def test_model_from_spec(monkeypatch, tmp_path):
    opts = {"cache": False}
    openai = model_from_spec("openai:gpt-4o", **opts)
    assert isinstance(openai, OpenAIClient) and openai.name == "openai:gpt-4o"
    claude = model_from_spec("anthropic:claude-3-opus-20240229", **opts)
    assert isinstance(claude, AnthropicClient) and claude.model == "claude-3-opus-20240229"
    gemini = model_from_spec("gemini:gemini-1.5-pro", timeout=3.0, **opts)
    assert isinstance(gemini, GeminiClient) and gemini.timeout == 3.0
    ollama = model_from_spec("ollama:llava:13b", **opts)
    assert (ollama.name, ollama.model, ollama.base_url) == ("ollama:llava:13b", "llava:13b", LOCAL["ollama"])
    assert model_from_spec("llamacpp:any", **opts).base_url == LOCAL["llamacpp"]
    assert model_from_spec("vllm:qwen", **opts).base_url == LOCAL["vllm"]
    assert model_from_spec("vllm:qwen", base_url="http://127.0.0.1:9999/v1", **opts).base_url.endswith(":9999/v1")
    with pytest.raises(ValueError, match="known providers: openai, anthropic, gemini, vllm, ollama, llamacpp"):
        model_from_spec("mistral:large")
    for bad in ("gpt-4o", "openai:", ":gpt-4o"):
        with pytest.raises(ValueError, match="provider:model"):
            model_from_spec(bad)
    assert set(PROVIDERS) == {"openai", "anthropic", "gemini", "vllm", "ollama", "llamacpp"}


LOCAL = {
    "vllm": "http://127.0.0.1:8000/v1",
    "ollama": "http://127.0.0.1:11434/v1",
    "llamacpp": "http://127.0.0.1:8080/v1",
}


@pytest.mark.parametrize("case", ["openai"], indirect=True)
def test_local_server_alias_needs_no_key(api, tmp_path):
    client = model_from_spec("vllm:llava-1.5", base_url=f"{api.url}/v1", cache_path=tmp_path / "c.sqlite", **FAST)
    completion = client.complete([Message("user", "hi")])
    assert completion.model == "vllm:llava-1.5" and completion.text == "answer 1"
    assert api.requests[0].body["model"] == "llava-1.5"
    assert api.requests[0].headers["authorization"] == "Bearer not-needed"


@pytest.mark.parametrize(
    ("module", "extra", "spec"), [("openai", "openai", "vllm:x"), ("google.genai", "gemini", "gemini:g")]
)
def test_missing_sdk_says_what_to_install(monkeypatch, module, extra, spec):
    import importlib

    real = importlib.import_module

    def fake_import(name, *args, **kwargs):
        if name == module:
            raise ImportError(f"No module named {name!r}")
        return real(name, *args, **kwargs)

    monkeypatch.setattr(importlib, "import_module", fake_import)
    with pytest.raises(ModelError, match=rf"pip install 'cando-sim\[{extra}\]'"):
        model_from_spec(spec, cache=False)
