"""``cando eval`` checks each model planner before its first run, and a model that fails mid-sweep is an error row.

Every model here is a local fake server on 127.0.0.1 (``tests/fake_models.py``); an
autouse fixture refuses any other connection from this process, clears the real keys and
keeps the response cache in tmp_path.
"""

from __future__ import annotations

import json
import socket

import pytest
from fake_models import FakeModelServer

from cando_sim.evaluation.store import ResultStore
from policies.clients import OpenAIClient
from policies.model import ModelError

PEAR = "builtin/green_pear"
_LOOPBACK = {"127.0.0.1", "::1", "localhost"}


@pytest.fixture(autouse=True)
def _sealed(monkeypatch, tmp_path):
    """Loopback only from this process, no real keys or proxies, and no response cache outside tmp_path."""
    real_connect = socket.socket.connect

    def connect(sock, address):
        if sock.family in (socket.AF_INET, socket.AF_INET6) and address[0] not in _LOOPBACK:
            raise OSError(f"test tried to reach {address!r}")
        return real_connect(sock, address)

    monkeypatch.setattr(socket.socket, "connect", connect)
    for var in ("OPENAI_API_KEY", "OPENAI_BASE_URL", "ANTHROPIC_API_KEY", "GEMINI_API_KEY", "GOOGLE_API_KEY",
                "HTTP_PROXY", "HTTPS_PROXY", "ALL_PROXY", "http_proxy", "https_proxy", "all_proxy"):  # fmt: skip
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")
    monkeypatch.setenv("CANDO_RESPONSE_CACHE", str(tmp_path / "responses.sqlite"))


@pytest.fixture
def server():
    with FakeModelServer({"good": lambda task: "Plan: done()"}, key="right-key") as s:
        yield s


def _dead_url() -> str:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    return f"http://127.0.0.1:{port}/v1"  # nothing listens there now


def _eval(out, *extra):
    return ("eval", "--planner", "direct", "--scenes", PEAR, "--no-physics", "--workers", 1, "--out", out, *extra)


def test_a_missing_key_exits_2_naming_the_variable_before_any_run(cando, server, tmp_path):
    code, _, err = cando(*_eval(tmp_path / "r.sqlite", "--model", "openai:good", "--base-url", server.url))
    assert code == 2
    assert "preflight failed" in err and "OPENAI_API_KEY" in err and "planner direct with --model openai:good" in err
    assert server.requests == [] and not (tmp_path / "r.sqlite").exists()


def test_a_dead_url_exits_2_naming_the_url(cando, tmp_path):
    url = _dead_url()
    code, _, err = cando(*_eval(tmp_path / "r.sqlite", "--model", "vllm:good", "--base-url", url))
    assert code == 2 and f"cannot reach {url}" in err and not (tmp_path / "r.sqlite").exists()


def test_a_refused_key_exits_2_naming_the_variable_and_the_status(cando, server, tmp_path, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "wrong-key")
    code, _, err = cando(*_eval(tmp_path / "r.sqlite", "--model", "openai:good", "--base-url", server.url))
    assert code == 2 and "refused the API key from OPENAI_API_KEY (HTTP 401)" in err and server.url in err
    assert server.calls("GET") == 1 and server.calls("POST") == 0  # one model list, no completion
    assert not (tmp_path / "r.sqlite").exists()


@pytest.mark.parametrize(
    ("model", "must_say"),
    [
        (["--model", "gpt-4o"], "is not 'provider:model'"),
        (["--model", "nosuch:gpt-4o"], "unknown model provider 'nosuch'"),
        ([], "needs a model"),
    ],
)
def test_a_missing_or_malformed_model_exits_2_even_without_the_network_check(cando, tmp_path, model, must_say):
    code, _, err = cando(*_eval(tmp_path / "r.sqlite", *model, "--no-preflight"))
    assert code == 2 and must_say in err and not (tmp_path / "r.sqlite").exists()


def test_a_passing_check_asks_the_model_list_once_and_the_sweep_runs(cando, server, tmp_path, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "right-key")
    args = ("eval", "--planner", "direct,cot", "--scenes", f"{PEAR},builtin/dog_ibuprofen_refusal", "--no-physics",
            "--workers", 1, "--model", "openai:good", "--base-url", server.url, "--json", "--out",
            tmp_path / "r.sqlite")  # fmt: skip
    code, out, err = cando(*args)
    assert code == 0, err
    assert server.calls("GET") == 1  # two planners share one model: one check
    data = json.loads(out)
    assert data["errors"] == 0 and {c["model"] for c in data["configurations"]} == {"openai:good"}
    refusal = {(c["planner"]): c["symbolic_pct"] for c in data["configurations"]}
    assert refusal == {"direct": 50.0, "cot": 50.0}  # "done()" is right for the refusal only
    assert all(isinstance(c["symbolic_pct"], float) and c["physical_pct"] is None for c in data["configurations"])


def test_without_the_check_a_failing_model_makes_error_rows_exit_1_and_retry_errors_reruns_them(
    cando, server, tmp_path, monkeypatch
):
    out = tmp_path / "r.sqlite"
    args = _eval(out, "--model", "openai:good", "--base-url", server.url, "--json")
    code, text, err = cando(*args, "--no-preflight")
    assert code == 1 and "every run of direct openai:good failed" in err
    assert json.loads(text)["errors"] == 1
    with ResultStore(out, create=False) as store:
        (row,) = store.rows()
    assert row.status == "error" and row.plan is None and "OPENAI_API_KEY" in row.error
    assert row.error.startswith("ModelCallError while planning: model error:")
    code, text, _ = cando(*args, "--no-preflight")  # a plain resume keeps the error row
    assert code == 1 and json.loads(text)["skipped"] == 1
    monkeypatch.setenv("OPENAI_API_KEY", "right-key")
    code, text, err = cando(*args, "--retry-errors")
    assert code == 0, err
    assert (json.loads(text)["ran"], json.loads(text)["errors"]) == (1, 0)
    with ResultStore(out, create=False) as store:
        (row,) = store.rows()
    assert row.status == "ok" and row.plan == "done()" and row.model_calls == 1 and row.tokens_in > 0


def test_the_client_check_notes_an_unlisted_model_and_falls_back_to_one_token(tmp_path):
    with FakeModelServer({"good": lambda task: "OK"}) as s:
        client = OpenAIClient("other", provider="vllm", base_url=s.url, cache=False)
        (note,) = client.preflight()
        assert "does not list model 'other'" in note and "good" in note
        assert OpenAIClient("good", provider="vllm", base_url=s.url, cache=False).preflight() == []
        assert s.calls("POST") == 0
    with FakeModelServer({"good": lambda task: "OK"}, lists=False) as s:  # no model list: one token is asked
        assert OpenAIClient("good", provider="vllm", base_url=s.url, cache=False).preflight() == []
        assert s.calls("GET") == 1 and s.calls("POST") == 1 and s.requests[-1][2]["max_tokens"] == 1
        with pytest.raises(ModelError, match="HTTP 404"):
            OpenAIClient("other", provider="vllm", base_url=s.url, cache=False).preflight()
