"""``cando plan --planner``: planners from policies/ through the CLI, models over a local server."""

from __future__ import annotations

import http.server
import json
import threading

import pytest

from cando_sim.builtin import load_builtin
from cando_sim.cli import main

SCENE = "builtin/spill_cleanup"


def _answer() -> str:
    s = next(x for x in load_builtin().scenes if x.id == SCENE)
    return (
        "Initial State:\n"
        + "\n".join(s.initial.as_text())
        + "\nGoal State:\n"
        + "\n".join(s.goal.as_text())
        # A deliberately broken model plan: the engine's plan must be used instead.
        + "\nPlan: go(counter), wipe(juice), done()"
    )


@pytest.fixture
def openai_server(monkeypatch, tmp_path):
    """A local server speaking OpenAI chat completions; records request bodies."""
    seen: list[dict] = []

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_POST(self):  # noqa: N802
            body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
            seen.append({"path": self.path, "body": body, "auth": self.headers.get("Authorization")})
            reply = {
                "id": "chatcmpl-1",
                "object": "chat.completion",
                "created": 0,
                "model": body["model"],
                "choices": [
                    {"index": 0, "message": {"role": "assistant", "content": _answer()}, "finish_reason": "stop"}
                ],
                "usage": {"prompt_tokens": 10, "completion_tokens": 10, "total_tokens": 20},
            }
            data = json.dumps(reply).encode()
            self.send_response(200)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(data)))
            self.end_headers()
            self.wfile.write(data)

        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test")
    monkeypatch.setenv("CANDO_RESPONSE_CACHE", str(tmp_path / "responses.sqlite"))
    yield f"http://127.0.0.1:{server.server_address[1]}/v1", seen
    server.shutdown()


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_neuroground_with_a_model_over_http(capsys, openai_server):
    url, seen = openai_server
    code, out, err = run(capsys, "plan", SCENE, "--planner", "neuroground", "--model", "openai:gpt-4o",
                         "--base-url", url, "--json")  # fmt: skip
    data = json.loads(out)
    assert code == 0, err
    assert data["valid"] is True and data["engine_used"] is True
    assert data["plan"].endswith("done()") and "Goal State" in data["raw_output"]
    assert data["demonstration"].startswith("builtin/") and data["demonstration"] != SCENE
    (request,) = seen
    assert request["path"] == "/v1/chat/completions" and request["auth"] == "Bearer sk-test"
    assert request["body"]["model"] == "gpt-4o"
    # The second run is served from the response cache: no new request.
    code, out, _ = run(capsys, "plan", SCENE, "--planner", "neuroground", "--model", "openai:gpt-4o",
                       "--base-url", url, "--json")  # fmt: skip
    assert code == 0 and len(seen) == 1


def test_noengine_ablation_keeps_the_models_broken_plan(capsys, openai_server):
    url, _ = openai_server
    code, out, _ = run(capsys, "plan", SCENE, "--planner", "neuroground-noengine", "--model", "openai:gpt-4o",
                       "--base-url", url, "--json")  # fmt: skip
    data = json.loads(out)
    assert code == 1 and data["valid"] is False and data["failed_step"] == 1


def test_astar_planner_needs_no_model(capsys):
    code, out, err = run(capsys, "plan", SCENE, "--planner", "astar", "--model", "openai:gpt-4o", "--json")
    data = json.loads(out)
    assert code == 0 and data["valid"] is True and data["length"] == 11
    assert "ignores --model" in err


def test_unknown_planner_is_a_usage_error(capsys):
    code, _, err = run(capsys, "plan", SCENE, "--planner", "oracle")
    assert code == 2 and "unknown planner 'oracle'" in err and "neuroground" in err


def test_rendered_views_are_sent_inline(capsys, openai_server, monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    url, seen = openai_server
    code, out, err = run(capsys, "plan", SCENE, "--planner", "neuroground", "--model", "openai:gpt-4o",
                         "--base-url", url, "--images", "rendered", "--json")  # fmt: skip
    data = json.loads(out)
    assert code == 0, err
    assert data["images"] and all(p.endswith(".png") for p in data["images"])
    parts = [p for m in seen[0]["body"]["messages"] if isinstance(m["content"], list) for p in m["content"]]
    images = [p for p in parts if p["type"] == "image_url"]
    assert len(images) == len(data["images"])
    assert all(p["image_url"]["url"].startswith("data:image/png;base64,") for p in images)
