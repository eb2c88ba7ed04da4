"""The results store: one SQLite file, one row per (scene, configuration, seed).

Tables:

  * ``runs``: one :class:`RunRow` per scene, configuration (model, planner, guidance,
    images, goal source, robot profile; see :class:`~.config.Configuration`) and seed,
    unique on those eight columns. Every row records the versions that produced it;
  * ``scenes``: what the report shows about each scene (instruction, release images,
    reference plan), written when a sweep starts, so the report never re-reads a source;
  * ``meta``: ``schema_version``, ``created_at``, ``planners`` and ``configurations`` (in
    the order they were asked for), ``data`` (the release folder the sweep read),
    ``settings`` (the sweep settings that change results and are not part of a
    configuration: physics on or off, the planners' options) and ``versions`` (see
    :func:`~.config.run_versions`). Resuming with other settings is refused, and with
    other versions too unless mixing is allowed, so a number is never silently judged by
    two codes.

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

from cando_sim.evaluation.config import FIELDS, ROBOT_PROFILE, Configuration
from cando_sim.scene import Scene

__all__ = ["SCHEMA_VERSION", "STATUSES", "KEY_FIELDS", "RunRow", "ResultStore", "StoreError", "utc_now"]

#: Bumped when the tables change. A store of schema 2 (no ``closed_loop`` column) gains the
#: column when opened for writing, and reads as is; any other version is refused.
SCHEMA_VERSION = 3
#: Schemas this code still opens, and the columns each lacks (they read as None).
_OLDER_SCHEMAS = {"2": ("closed_loop",)}
#: The columns that name one run: the scene, the configuration's fields and the seed.
KEY_FIELDS = ("scene", *FIELDS, "seed")
#: ``ok``: the row has its verdicts; ``error``: the job raised; ``timeout``: it ran past the limit.
STATUSES = ("ok", "error", "timeout")

_RUNS = """
CREATE TABLE IF NOT EXISTS runs (
    id INTEGER PRIMARY KEY,
    scene TEXT NOT NULL,
    planner TEXT NOT NULL,
    model TEXT NOT NULL,
    guidance TEXT NOT NULL,
    images TEXT NOT NULL,
    goals TEXT NOT NULL,
    robot TEXT NOT NULL,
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
    failure_kind TEXT,
    failure_detail TEXT,
    goal_progress_symbolic REAL,
    goal_progress_physical REAL,
    state_prediction TEXT,
    model_calls INTEGER,
    cached_calls INTEGER,
    tokens_in INTEGER,
    tokens_out INTEGER,
    cando_version TEXT,
    git_commit TEXT,
    physics_version INTEGER,
    domain_version INTEGER,
    versions TEXT,
    worker TEXT,
    backend TEXT,
    finished_at TEXT,
    closed_loop TEXT,
    UNIQUE (scene, planner, model, guidance, images, goals, robot, seed)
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
    """One evaluated (scene, configuration, seed): the plan, both verdicts, diagnostics, timings and versions.

    Attributes:
        scene, planner, seed: the key, with the configuration's other fields:
        model: ``provider:name``, or empty for a planner without a model.
        guidance, images, goals, robot: the rest of the configuration.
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
        failure_kind, failure_detail: the error taxonomy of an invalid plan (see
            :mod:`~.diagnostics`): ``unparseable``, ``unknown name``, ``wrong arity``,
            ``inapplicable action``, ``goal not reached``, ``acted in a refusal scene``.
        goal_progress_symbolic, goal_progress_physical: partial credit, the fraction of the
            goal's facts that the plan must change and that hold at the end (symbolically;
            physically, object locations only); None where the goal changes nothing.
        state_prediction: for planners that write states (NeuroGround), precision, recall,
            F1 and exact match of the predicted initial and goal facts (JSON text).
        model_calls, cached_calls, tokens_in, tokens_out: what the model calls cost.
        cando_version, git_commit, physics_version, domain_version: the versions that
            judged the run (:func:`~.config.run_versions`).
        versions: software versions (JSON text).
        worker: ``host:pid`` of the process that ran the job.
        backend: ``local`` or ``ray``.
        finished_at: UTC time the job ended.
        closed_loop: for a closed-loop run (``cando eval --closed-loop``), its record (JSON
            text of :meth:`cando_sim.closed_loop.ClosedLoopResult.to_dict`): settings, replans,
            why it stopped, each plan with its verdict, calls and tokens, and ``success_at``,
            physical success within 0, 1, ... replans. The row's verdicts are the final ones.
    """

    scene: str
    planner: str
    seed: int
    status: str
    category: str
    aspect: str
    model: str = ""
    guidance: str = "none"
    images: str = "original"
    goals: str = "annotated"
    robot: str = ROBOT_PROFILE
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
    failure_kind: str | None = None
    failure_detail: str | None = None
    goal_progress_symbolic: float | None = None
    goal_progress_physical: float | None = None
    state_prediction: str | None = None
    model_calls: int | None = None
    cached_calls: int | None = None
    tokens_in: int | None = None
    tokens_out: int | None = None
    cando_version: str | None = None
    git_commit: str | None = None
    physics_version: int | None = None
    domain_version: int | None = None
    versions: str | None = None
    worker: str | None = None
    backend: str | None = None
    finished_at: str | None = None
    closed_loop: str | None = None

    def __post_init__(self):
        if self.status not in STATUSES:
            raise ValueError(f"status must be one of {STATUSES}, got {self.status!r}")

    @property
    def key(self) -> tuple:
        """``(scene, model, planner, guidance, images, goals, robot, seed)``: unique in a store."""
        return tuple(getattr(self, k) for k in KEY_FIELDS)

    @property
    def configuration(self) -> Configuration:
        return Configuration(**{f: getattr(self, f) for f in FIELDS})

    def version_dict(self) -> dict:
        """The versions that judged the run (the keys of :func:`~.config.run_versions`)."""
        return {"cando_sim": self.cando_version, "commit": self.git_commit, "physics_version": self.physics_version,
                "domain_version": self.domain_version, "robot": self.robot}  # fmt: skip

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


_FIELDS = tuple(f.name for f in dataclasses.fields(RunRow))
_INSERT = f"INSERT INTO runs ({', '.join(_FIELDS)}) VALUES ({', '.join('?' * len(_FIELDS))})"
_BOOLS = frozenset(f.name for f in dataclasses.fields(RunRow) if "bool" in str(f.type))


#: The first bytes of every SQLite database file.
_SQLITE_HEADER = b"SQLite format 3\x00"


def _is_sqlite(path: Path) -> bool:
    """Whether an existing file is empty (a store is created in it) or an SQLite database."""
    with path.open("rb") as fh:
        head = fh.read(len(_SQLITE_HEADER))
    return not head or head == _SQLITE_HEADER


def _from_sql(row: sqlite3.Row) -> RunRow:
    have = row.keys()
    values = {k: row[k] if k in have else None for k in _FIELDS}  # a column an older schema lacks reads None
    for k in _BOOLS:
        if values[k] is not None:
            values[k] = bool(values[k])
    return RunRow(**values)


class ResultStore:
    """A results store, opened (and created) at ``path``. Use it as a context manager.

    Args:
        path: the SQLite file; its folder is created.
        create: create the file when it is missing (else :class:`StoreError`).
        readonly: open an existing store for reading only; nothing is created or written.

    Raises:
        StoreError: for a file that is not a store or of another schema version, a missing
            file with ``create=False`` or ``readonly``, or a path that cannot be written.
    """

    def __init__(self, path, *, create: bool = True, readonly: bool = False):
        self.path = Path(path)
        if readonly:
            self._open_readonly()
            return
        if not self.path.is_file():
            if not create:
                raise StoreError(f"no results store at {self.path}")
            if self.path.is_dir():
                raise StoreError(f"{self.path} is a folder; give a file name, e.g. {self.path / 'results.sqlite'}")
            try:
                self.path.parent.mkdir(parents=True, exist_ok=True)
            except FileExistsError:
                above = next((p for p in self.path.parents if p.is_file()), self.path.parent)
                raise StoreError(f"cannot create the folder of {self.path}: {above} is a file") from None
            except OSError as err:  # no permission, a read-only file system
                raise StoreError(f"cannot create the folder of {self.path}: {err.strerror or err}") from None
        elif not _is_sqlite(self.path):  # SQLite would take a small text file for an empty database
            raise StoreError(f"{self.path} is not a results store: not an SQLite file")
        try:
            self._db = sqlite3.connect(self.path, timeout=_BUSY_TIMEOUT_S, isolation_level=None)
        except sqlite3.Error as err:
            raise StoreError(f"cannot open {self.path}: {err}") from None
        self._db.row_factory = sqlite3.Row
        try:
            tables = {r[0] for r in self._db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
            if tables and "meta" not in tables:  # someone else's database: never add our tables to it
                self._db.close()
                raise StoreError(f"{self.path} is not a results store: an SQLite database with tables {sorted(tables)}")
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")  # in WAL mode a crashed process loses nothing
            with self._db:
                self._db.execute("BEGIN IMMEDIATE")
                for ddl in (_META, _RUNS, _SCENES):
                    self._db.execute(ddl)
                self._db.execute("INSERT OR IGNORE INTO meta VALUES ('schema_version', ?)", (str(SCHEMA_VERSION),))
                self._db.execute("INSERT OR IGNORE INTO meta VALUES ('created_at', ?)", (utc_now(),))
        except sqlite3.OperationalError as err:  # e.g. a read-only file or folder
            self._db.close()
            raise StoreError(f"cannot write {self.path}: {err}") from None
        except sqlite3.DatabaseError as err:
            self._db.close()
            raise StoreError(f"{self.path} is not a results store: {err}") from None
        self._check_schema(migrate=True)

    def _open_readonly(self) -> None:
        """Opens an existing store for reading only: nothing is created or written (``cando report``)."""
        if not self.path.is_file():
            raise StoreError(f"no results store at {self.path}")
        # With no write-ahead log beside it, no writer is live and every row is in the file: open it
        # immutable, so SQLite creates no -wal or -shm file next to it. With a log, read through it.
        live = self.path.with_name(self.path.name + "-wal").exists()
        uri = f"{self.path.resolve().as_uri()}?{'mode=ro' if live else 'immutable=1'}"
        try:
            self._db = sqlite3.connect(uri, uri=True, timeout=_BUSY_TIMEOUT_S)
        except sqlite3.Error as err:
            raise StoreError(f"cannot open {self.path}: {err}") from None
        self._db.row_factory = sqlite3.Row
        try:
            tables = {r[0] for r in self._db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        except sqlite3.DatabaseError as err:
            self._db.close()
            raise StoreError(f"{self.path} is not a results store: {err}") from None
        if not {"meta", "runs", "scenes"} <= tables:
            self._db.close()
            what = f"an SQLite database with tables {sorted(tables)}" if tables else "an empty file"
            raise StoreError(f"{self.path} is not a results store: {what}")
        self._check_schema()

    def _check_schema(self, *, migrate: bool = False) -> None:
        version = self.meta("schema_version")
        if version in _OLDER_SCHEMAS and migrate:
            with self._db:
                self._db.execute("BEGIN IMMEDIATE")
                columns = {r[1] for r in self._db.execute("PRAGMA table_info(runs)")}
                for column in _OLDER_SCHEMAS[version]:
                    if column not in columns:
                        self._db.execute(f"ALTER TABLE runs ADD COLUMN {column} TEXT")
                self._db.execute("UPDATE meta SET value = ? WHERE key = 'schema_version'", (str(SCHEMA_VERSION),))
            return
        if version in _OLDER_SCHEMAS:  # read-only: read it as it is
            return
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

    def versions(self) -> dict | None:
        """The versions the store was first written with, or None for a new store."""
        text = self.meta("versions")
        return json.loads(text) if text is not None else None

    def claim_versions(self, versions: Mapping, *, allow_mixed: bool = False) -> list[str]:
        """Records ``versions`` in a new store, or checks them against the stored ones.

        Args:
            versions: :func:`~.config.run_versions` of this code.
            allow_mixed: accept other versions (each row keeps its own).

        Returns:
            The differences, ``key: stored X, now Y`` (empty when the versions match).

        Raises:
            StoreError: naming each difference, unless ``allow_mixed``.
        """
        given = json.loads(json.dumps(versions, sort_keys=True))
        with self._db:
            self._db.execute("BEGIN IMMEDIATE")
            stored = self.versions()
            if stored is None:
                self._db.execute("INSERT INTO meta VALUES ('versions', ?)", (json.dumps(given, sort_keys=True),))
                return []
        diff = [f"{k}: stored {stored.get(k)!r}, now {given.get(k)!r}" for k in sorted(set(stored) | set(given))
                if stored.get(k) != given.get(k)]  # fmt: skip
        if diff and not allow_mixed:
            raise StoreError(
                f"{self.path} was written by other versions ({'; '.join(diff)}); its rows would not compare with "
                "new ones. Write to another --out, or pass --allow-mixed to add rows judged by this code"
            )
        return diff

    def configurations(self) -> list[Configuration]:
        """The configurations swept into the store, in the order they were first asked for."""
        return [Configuration(**c) for c in json.loads(self.meta("configurations") or "[]")]

    def add_configurations(self, configs: Iterable[Configuration]) -> None:
        """Appends configurations not yet recorded to the store's order."""
        with self._db:
            self._db.execute("BEGIN IMMEDIATE")
            known = self.configurations()
            known += [c for c in dict.fromkeys(configs) if c not in known]
            value = json.dumps([dataclasses.asdict(c) for c in known])
            self._db.execute("INSERT OR REPLACE INTO meta VALUES ('configurations', ?)", (value,))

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

    def done_keys(self) -> set[tuple]:
        """The keys (:attr:`RunRow.key`) of every row in the store."""
        return {tuple(r) for r in self._db.execute(f"SELECT {', '.join(KEY_FIELDS)} FROM runs")}

    def delete_failed(self, keys: Iterable[tuple] | None = None) -> int:
        """Deletes the ``error`` and ``timeout`` rows (so a sweep runs them again); returns how many.

        Args:
            keys: only rows with these keys (:attr:`RunRow.key`); None for every failed row.
        """
        where = " AND ".join(f"{k} = ?" for k in KEY_FIELDS)
        with self._db:
            if keys is None:
                return self._db.execute("DELETE FROM runs WHERE status != 'ok'").rowcount
            return sum(self._db.execute(f"DELETE FROM runs WHERE status != 'ok' AND {where}", k).rowcount
                       for k in keys)  # fmt: skip

    def rows(self) -> list[RunRow]:
        """Every row, ordered by scene, planner and seed."""
        return [_from_sql(r) for r in self._db.execute(f"SELECT * FROM runs ORDER BY {', '.join(KEY_FIELDS)}")]

    def __len__(self) -> int:
        return self._db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
