"""A local fake of an OpenAI-compatible model server, for sweeps that must not leave 127.0.0.1.

One server answers for several models: each request's ``model`` picks an answer function,
which reads the task part of the prompt (after :data:`policies.prompts.TASK_HEADER`). The
server lists its models at ``GET /v1/models``, can demand a key (``key=``: any other
``Authorization`` is answered 401), and records every request.
"""

from __future__ import annotations

import http.server
import json
import threading
from collections.abc import Callable

from policies.prompts import TASK_HEADER

__all__ = ["FakeModelServer", "task_text"]


def task_text(body: dict) -> str:
    """The task part of a chat request's last user message (the demonstration cut off)."""
    user = [m for m in body.get("messages", []) if m.get("role") == "user"][-1]
    content = user["content"]
    text = content if isinstance(content, str) else "".join(p.get("text", "") for p in content)
    return text.split(TASK_HEADER)[-1]


class FakeModelServer:
    """A threaded HTTP server speaking the chat-completions API on 127.0.0.1.

    Args:
        answers: model id -> ``f(task_text) -> answer``.
        key: the API key the server accepts; None accepts any (or none).
        lists: serve ``GET /models`` (False: 404, like a server without a model list).
    """

    def __init__(self, answers: dict[str, Callable[[str], str]], *, key: str | None = None, lists: bool = True):
        self.answers = answers
        self.key = key
        self.lists = lists
        self.requests: list[tuple[str, str, dict]] = []  # (method, path, body)
        self._lock = threading.Lock()
        fake = self

        class Handler(http.server.BaseHTTPRequestHandler):
            def do_GET(self):
                fake._handle(self, "GET")

            def do_POST(self):
                fake._handle(self, "POST")

            def log_message(self, *args):
                pass

        self._server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self._server.server_port}/v1"
        self._thread = threading.Thread(target=self._server.serve_forever, args=(0.01,), daemon=True)
        self._thread.start()

    def close(self) -> None:
        self._server.shutdown()
        self._server.server_close()

    def __enter__(self) -> FakeModelServer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def calls(self, method: str = "POST") -> int:
        with self._lock:
            return sum(m == method for m, _, _ in self.requests)

    def _send(self, handler, status: int, body: dict) -> None:
        data = json.dumps(body).encode()
        handler.send_response(status)
        handler.send_header("content-type", "application/json")
        handler.send_header("content-length", str(len(data)))
        handler.end_headers()
        handler.wfile.write(data)

    def _handle(self, handler, method: str) -> None:
        length = int(handler.headers.get("content-length") or 0)
        body = json.loads(handler.rfile.read(length) or b"{}")
        with self._lock:
            self.requests.append((method, handler.path, body))
        if self.key is not None and handler.headers.get("authorization") != f"Bearer {self.key}":
            error = {"message": "Incorrect API key provided", "type": "invalid_request_error", "code": "bad_key"}
            self._send(handler, 401, {"error": error})
            return
        if method == "GET" and handler.path.endswith("/models") and self.lists:
            listed = [{"id": m, "object": "model", "created": 0, "owned_by": "fake"} for m in self.answers]
            self._send(handler, 200, {"object": "list", "data": listed})
            return
        if method != "POST" or not handler.path.endswith("/chat/completions") or body.get("model") not in self.answers:
            self._send(handler, 404, {"error": {"message": f"no route {handler.path} for {body.get('model')!r}"}})
            return
        text = self.answers[body["model"]](task_text(body))
        self._send(handler, 200, {
            "id": "chatcmpl-1", "object": "chat.completion", "created": 0, "model": body["model"],
            "choices": [{"index": 0, "message": {"role": "assistant", "content": text}, "finish_reason": "stop"}],
            "usage": {"prompt_tokens": len(json.dumps(body)) // 4, "completion_tokens": len(text) // 4,
                      "total_tokens": len(json.dumps(body)) // 4 + len(text) // 4},
        })  # fmt: skip
