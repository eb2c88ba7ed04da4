"""JSON Lines files of records: one JSON object a line, read with errors that name ``file:line``.

Blank lines and lines starting with ``#`` are skipped. Both record files of the benchmark
read through here: plans to score (``cando eval --plans``, :mod:`cando_sim.evaluation.plan_file`)
and recorded model answers to re-parse (the ``replay`` planner).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

__all__ = ["JsonlError", "read_jsonl"]


class JsonlError(ValueError):
    """A line that is not a JSON object; the message starts with ``file:line``."""


def read_jsonl(path: str | Path) -> Iterator[tuple[str, dict]]:
    """Yields ``(where, record)`` for each record line, ``where`` being ``file:line``.

    Raises:
        FileNotFoundError: when the file does not exist.
        JsonlError: for a line that is not JSON, or not an object, or not UTF-8.
    """
    import json

    path = Path(path)
    with path.open(encoding="utf-8") as fh:
        lineno = 0
        try:
            for lineno, line in enumerate(fh, 1):  # noqa: B007 (read in the except clause)
                where = f"{path}:{lineno}"
                if not line.strip() or line.lstrip().startswith("#"):
                    continue
                try:
                    data = json.loads(line)
                except json.JSONDecodeError as err:
                    raise JsonlError(f"{where}: not JSON: {err.msg} (column {err.colno})") from None
                if not isinstance(data, dict):
                    raise JsonlError(f"{where}: expected a JSON object, got {type(data).__name__}")
                yield where, data
        except UnicodeDecodeError:
            raise JsonlError(f"{path}:{lineno + 1}: not UTF-8 text") from None
