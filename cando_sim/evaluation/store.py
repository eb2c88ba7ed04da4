"""The results store: one SQLite file, one row per (scene, planner, seed).

Tables:

  * ``runs``: one :class:`RunRow` per (scene, planner, seed), ``UNIQUE(scene, planner, seed)``;
  * ``scenes``: what the report shows about each scene (instruction, release images,
    reference plan), written when a sweep starts, so the report never re-reads a source;
  * ``meta``: ``schema_version``, ``created_at``, ``planners`` (in the order they were
    asked for), ``data`` (the release folder the sweep read) and ``settings``, the
    sweep settings that change results (physics on or off, guidance, images, the
    planners' options). Resuming with other settings is refused, so one store never
    mixes them.

The store runs in WAL mode and every row is its own transaction: a sweep killed at any
moment leaves every finished row and no half row. Only the parent process writes;
workers compute rows and return them.
"""

from __future__ import annotations

import dataclasses
import json
import sqlite3
from collections.abc import Iterable, Mapping
from datetime import UTC, datetime
from pathlib import Path

from cando_sim.scene import Scene

__all__ = ["SCHEMA_VERSION", "STATUSES", "RunRow", "ResultStore", "StoreError", "utc_now"]

#: Bumped when the tables change; a store of another version is refused.
SCHEMA_VERSION = 1
#: ``ok``: the row has its verdicts; ``error``: the job raised; ``timeout``: it ran past the limit.
STATUSES = ("ok", "error", "timeout")

_RUNS = """
CREATE TABLE IF NOT EXISTS runs (
    id INTEGER PRIMARY KEY,
    scene TEXT NOT NULL,
    planner TEXT NOT NULL,
    seed INTEGER NOT NULL,
    status TEXT NOT NULL CHECK (status IN ('ok', 'error', 'timeout')),
    category TEXT NOT NULL,
    aspect TEXT NOT NULL,
    plan TEXT,
    plan_length INTEGER,
    raw_output TEXT,
    planner_error TEXT,
    engine_used INTEGER,
    planner_meta TEXT,
    symbolic_valid INTEGER,
    symbolic_failed_step INTEGER,
    symbolic_reason TEXT,
    physics INTEGER NOT NULL,
    physical_success INTEGER,
    physical_failure TEXT,
    physical_detail TEXT,
    divergence_step INTEGER,
    divergence_action TEXT,
    steps TEXT,
    sim_time_s REAL,
    plan_wall_s REAL,
    physics_wall_s REAL,
    wall_s REAL,
    error TEXT,
    traceback TEXT,
    video TEXT,
    versions TEXT,
    worker TEXT,
    backend TEXT,
    finished_at TEXT,
    UNIQUE (scene, planner, seed)
)"""
_SCENES = """
CREATE TABLE IF NOT EXISTS scenes (
    id TEXT PRIMARY KEY,
    category TEXT NOT NULL,
    aspect TEXT NOT NULL,
    instruction TEXT NOT NULL,
    images TEXT NOT NULL,
    reference_plan TEXT
)"""
_META = "CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)"
#: How long a connection waits for a lock held by a reader, seconds.
_BUSY_TIMEOUT_S = 30.0


class StoreError(RuntimeError):
    """A store that cannot be used as asked: another schema, or other settings."""


def utc_now() -> str:
    """The time now in UTC, ISO 8601 to the second."""
    return datetime.now(UTC).replace(microsecond=0).isoformat()


@dataclasses.dataclass(frozen=True)
class RunRow:
    """One evaluated (scene, planner, seed): the plan, both verdicts, timings and versions.

    Attributes:
        scene, planner, seed: the key.
        status: one of :data:`STATUSES`.
        category, aspect: the scene's.
        plan: the plan as text; None when the planner gave none.
        plan_length: actions in the plan, ``done()`` included.
        raw_output: the model's raw output, when a model was involved.
        planner_error: why the planner gave no plan (an invalid plan, not a run error).
        engine_used: NeuroGround's flag: the engine's plan (True) or the model's (False).
        planner_meta: what the planner recorded (JSON text).
        symbolic_valid, symbolic_failed_step, symbolic_reason: the symbolic verdict.
        physics: whether physics was asked for.
        physical_success, physical_failure, physical_detail: the physical verdict
            (judged from the final poses); None without physics.
        divergence_step, divergence_action: the first step where physics and symbols
            disagree, and its action.
        steps: the executed steps (JSON text of :class:`~cando_sim.physics.runner.StepRecord`).
        sim_time_s: simulated seconds.
        plan_wall_s, physics_wall_s, wall_s: wall time of planning, of physics, of the job.
        error, traceback: for ``error`` and ``timeout`` rows, what went wrong, and the
            traceback's tail.
        video: the MP4 of the run, when one was recorded.
        versions: software versions (JSON text).
        worker: ``host:pid`` of the process that ran the job.
        backend: ``local`` or ``ray``.
        finished_at: UTC time the job ended.
    """

    scene: str
    planner: str
    seed: int
    status: str
    category: str
    aspect: str
    plan: str | None = None
    plan_length: int | None = None
    raw_output: str | None = None
    planner_error: str | None = None
    engine_used: bool | None = None
    planner_meta: str | None = None
    symbolic_valid: bool | None = None
    symbolic_failed_step: int | None = None
    symbolic_reason: str | None = None
    physics: bool = True
    physical_success: bool | None = None
    physical_failure: str | None = None
    physical_detail: str | None = None
    divergence_step: int | None = None
    divergence_action: str | None = None
    steps: str | None = None
    sim_time_s: float | None = None
    plan_wall_s: float | None = None
    physics_wall_s: float | None = None
    wall_s: float | None = None
    error: str | None = None
    traceback: str | None = None
    video: str | None = None
    versions: str | None = None
    worker: str | None = None
    backend: str | None = None
    finished_at: str | None = None

    def __post_init__(self):
        if self.status not in STATUSES:
            raise ValueError(f"status must be one of {STATUSES}, got {self.status!r}")

    @property
    def key(self) -> tuple[str, str, int]:
        return (self.scene, self.planner, self.seed)

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


_FIELDS = tuple(f.name for f in dataclasses.fields(RunRow))
_INSERT = f"INSERT INTO runs ({', '.join(_FIELDS)}) VALUES ({', '.join('?' * len(_FIELDS))})"
_BOOLS = frozenset(f.name for f in dataclasses.fields(RunRow) if "bool" in str(f.type))


def _from_sql(row: sqlite3.Row) -> RunRow:
    values = {k: row[k] for k in _FIELDS}
    for k in _BOOLS:
        if values[k] is not None:
            values[k] = bool(values[k])
    return RunRow(**values)


class ResultStore:
    """A results store, opened (and created) at ``path``. Use it as a context manager.

    Args:
        path: the SQLite file; its folder is created.
        create: create the file when it is missing (else :class:`StoreError`).

    Raises:
        StoreError: for a file of another schema version, or a missing file with ``create=False``.
    """

    def __init__(self, path, *, create: bool = True):
        self.path = Path(path)
        if not self.path.is_file():
            if not create:
                raise StoreError(f"no results store at {self.path}")
            self.path.parent.mkdir(parents=True, exist_ok=True)
        self._db = sqlite3.connect(self.path, timeout=_BUSY_TIMEOUT_S, isolation_level=None)
        self._db.row_factory = sqlite3.Row
        try:
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")  # in WAL mode a crashed process loses nothing
            with self._db:
                self._db.execute("BEGIN IMMEDIATE")
                for ddl in (_META, _RUNS, _SCENES):
                    self._db.execute(ddl)
                self._db.execute("INSERT OR IGNORE INTO meta VALUES ('schema_version', ?)", (str(SCHEMA_VERSION),))
                self._db.execute("INSERT OR IGNORE INTO meta VALUES ('created_at', ?)", (utc_now(),))
        except sqlite3.DatabaseError as err:
            self._db.close()
            raise StoreError(f"{self.path} is not a results store: {err}") from None
        version = self.meta("schema_version")
        if version != str(SCHEMA_VERSION):
            self._db.close()
            raise StoreError(f"{self.path} has store schema {version}; this cando-sim reads schema {SCHEMA_VERSION}")

    def __enter__(self) -> ResultStore:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        self._db.close()

    # -- meta -----------------------------------------------------------------------------
    def meta(self, key: str) -> str | None:
        row = self._db.execute("SELECT value FROM meta WHERE key = ?", (key,)).fetchone()
        return row[0] if row else None

    def set_meta(self, key: str, value: str) -> None:
        with self._db:
            self._db.execute("INSERT OR REPLACE INTO meta VALUES (?, ?)", (key, value))

    def settings(self) -> dict | None:
        """The settings the store was written with, or None for a new store."""
        text = self.meta("settings")
        return json.loads(text) if text is not None else None

    def claim_settings(self, settings: Mapping) -> None:
        """Records ``settings`` in a new store, or checks that they match the stored ones.

        Raises:
            StoreError: naming each setting that differs.
        """
        given = json.loads(json.dumps(settings, sort_keys=True))
        with self._db:
            self._db.execute("BEGIN IMMEDIATE")
            stored = self.settings()
            if stored is None:
                self._db.execute("INSERT INTO meta VALUES ('settings', ?)", (json.dumps(given, sort_keys=True),))
                return
        if stored != given:
            diff = [
                f"{k}: stored {stored.get(k)!r}, asked {given.get(k)!r}"
                for k in sorted(set(stored) | set(given))
                if stored.get(k) != given.get(k)
            ]
            raise StoreError(
                f"{self.path} was written with other settings ({'; '.join(diff)}); "
                "resume with the same settings, or write to another --out"
            )

    def planners(self) -> list[str]:
        """The planners swept into the store, in the order they were first asked for."""
        return json.loads(self.meta("planners") or "[]")

    def add_planners(self, names: Iterable[str]) -> None:
        """Appends planners not yet recorded to the store's planner order."""
        with self._db:
            self._db.execute("BEGIN IMMEDIATE")
            known = self.planners()
            known += [n for n in dict.fromkeys(names) if n not in known]
            self._db.execute("INSERT OR REPLACE INTO meta VALUES ('planners', ?)", (json.dumps(known),))

    # -- scenes ---------------------------------------------------------------------------
    def add_scenes(self, scenes: Iterable[Scene]) -> None:
        """Records what the report shows about each scene (replacing older records)."""
        rows = [
            (s.id, s.category.value, s.aspect, s.instruction, json.dumps(list(s.images)),
             str(s.reference_plan) if s.reference_plan is not None else None)
            for s in scenes
        ]  # fmt: skip
        with self._db:
            self._db.execute("BEGIN IMMEDIATE")
            self._db.executemany("INSERT OR REPLACE INTO scenes VALUES (?, ?, ?, ?, ?, ?)", rows)

    def scenes(self) -> dict[str, dict]:
        """Scene records by id: ``category``, ``aspect``, ``instruction``, ``images``, ``reference_plan``."""
        out = {}
        for r in self._db.execute("SELECT * FROM scenes ORDER BY id"):
            out[r["id"]] = dict(r) | {"images": json.loads(r["images"])}
        return out

    # -- runs -----------------------------------------------------------------------------
    def add(self, row: RunRow) -> None:
        """Commits one row.

        Raises:
            sqlite3.IntegrityError: when the store already has a row with the same key.
        """
        values = [row.to_dict()[k] for k in _FIELDS]
        with self._db:
            self._db.execute(_INSERT, values)

    def done_keys(self) -> set[tuple[str, str, int]]:
        """The keys of every row in the store."""
        return {tuple(r) for r in self._db.execute("SELECT scene, planner, seed FROM runs")}

    def delete_failed(self) -> int:
        """Deletes the ``error`` and ``timeout`` rows (so a sweep runs them again); returns how many."""
        with self._db:
            return self._db.execute("DELETE FROM runs WHERE status != 'ok'").rowcount

    def rows(self) -> list[RunRow]:
        """Every row, ordered by scene, planner and seed."""
        return [_from_sql(r) for r in self._db.execute("SELECT * FROM runs ORDER BY scene, planner, seed")]

    def __len__(self) -> int:
        return self._db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
