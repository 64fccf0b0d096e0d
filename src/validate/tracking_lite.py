"""A case's runs written into an existing SQLite store with the standard library alone.

MLflow's import and its ``SqlAlchemyStore`` cost about 120 MB of memory and 2-3 s of CPU in
the process that logs (``import mlflow`` pulls in some 1,400 modules: its GenAI and tracing
packages, FastAPI, OpenTelemetry; the store adds SQLAlchemy's ORM and alembic). A case into
the embedded store needs none of it once the database and the case's experiment exist:
:class:`validate.tracking_lite_runs.LiteTracker` writes the same rows MLflow's client would
(``runs``, ``tags``, ``params``, ``metrics``, ``latest_metrics``) with :mod:`sqlite3`, and
copies the artifacts where MLflow's local artifact repository puts them, in the app's own
process, children in batches of one transaction each. What MLflow reads back is the same as
for runs logged through its client: ``tests/validate/test_tracking_lite.py``
logs one case both ways and compares every field MLflow's client returns.

It is used only where it is known to fit (:func:`open_tracker`, which raises
:class:`NotLite` with the reason otherwise, and the caller then logs through MLflow as
before):

* a SQLite store whose database exists (its first creation, and any migration after an
  MLflow upgrade, are MLflow's: :func:`validate.tracking_store.ensure_store`);
* a schema revision of :data:`SCHEMA_REVISIONS` (the ``alembic_version`` MLflow writes) and,
  in each table written, exactly the columns of :data:`validate.tracking_sql.COLUMNS`;
* the experiment exists, is active, carries the tag :func:`validate.tracking_store.prepare`
  gives it, and keeps its artifacts in a local folder (else MLflow creates, restores or tags
  it, and writes elsewhere);
* ``VBISIM_TRACKING_LITE`` is not ``0`` (nor ``VBISIM_TRACKING_FAST``).

The connection is opened in the app before it forks the case's workers: they inherit its
file descriptor, never use the connection, and end with ``os._exit`` (multiprocessing's
forked processes do), so none of them closes it (SQLite's rule for a connection across a
fork: only the process that opened it uses it).

This module decides where the runs can be written so and opens the store, or prepares it
first in a short-lived process (:func:`prepare_in_background`).
"""

from __future__ import annotations

import os
import posixpath
import re
import sqlite3
import sys
import time
from pathlib import Path

from validate.tracking_children import FAST_ENV
from validate.tracking_sql import COLUMNS
from validate.tracking_store import (
    EXPERIMENT_KIND,
    EXPERIMENT_KIND_TAG,
    resolve_store,
    sqlite_pragmas,
)

#: Environment switch: "0" logs through MLflow even where this module could.
LITE_ENV = "VBISIM_TRACKING_LITE"
#: Schema revisions (``alembic_version.version_num``) the writer is used with: the head of
#: the MLflow release it was checked against (3.18). A newer schema goes through MLflow.
SCHEMA_REVISIONS = frozenset({"f4a9b2c7d1e6"})


class NotLite(RuntimeError):
    """The store or its experiment is not one this module writes into (the reason).
    ``preparable``: MLflow's :func:`validate.tracking_store.prepare` may make it one (create
    the database or the experiment, migrate the schema, restore or tag the experiment)."""

    def __init__(self, reason: str, preparable: bool = True):
        super().__init__(reason)
        self.preparable = preparable


def open_tracker(tracking_uri: str | None, experiment: str, root: Path | None = None):
    """A :class:`~validate.tracking_lite_runs.LiteTracker` for ``experiment`` in the store of
    ``tracking_uri``, or :class:`NotLite` naming why MLflow has to do it (module doc)."""
    if _off(LITE_ENV) or _off(FAST_ENV):
        raise NotLite(f"switched off ({LITE_ENV} or {FAST_ENV})", preparable=False)
    store = resolve_store(tracking_uri, root)
    path = store.sqlite_path
    if path is None:
        raise NotLite("not a SQLite store", preparable=False)
    if not path.is_file():
        raise NotLite("the database does not exist yet")
    conn = _connect(path)
    try:
        experiment_id, location = _check(conn, experiment)
    except BaseException:
        conn.close()
        raise
    from validate.tracking_lite_runs import LiteTracker  # it builds on this module's checks

    return LiteTracker(store, conn, experiment, experiment_id, location, root)


#: Seconds the app waits for :func:`prepare_in_background` at most.
PREPARE_TIMEOUT_S = 120.0
_PREPARE = (
    "import sys\n"
    "from validate.tracking_store import prepare, resolve_store\n"
    "prepare(resolve_store(sys.argv[1]), sys.argv[2])\n"
)


def prepare_in_background(tracking_uri: str | None, experiment: str):
    """Start a short-lived process that creates (or migrates) the store and the experiment
    with MLflow (:func:`validate.tracking_store.prepare`, under the store's lock) and exits:
    its import of MLflow runs beside the app's own imports, and its memory is returned before
    the simulations start. Its own session: a Ctrl-C of the app does not interrupt it mid-way.
    Returns the process; :func:`finish_preparing` waits for it."""
    import subprocess
    import tempfile

    import validate

    store = resolve_store(tracking_uri)
    package_root = str(Path(validate.__file__).resolve().parents[1])
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (package_root, env.get("PYTHONPATH")) if p)
    log = tempfile.TemporaryFile()
    proc = subprocess.Popen(
        [sys.executable, "-c", _PREPARE, store.tracking_uri, experiment],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=log,
        env=env,
        start_new_session=True,
    )
    proc.log = log
    return proc


def finish_preparing(proc, timeout_s: float = PREPARE_TIMEOUT_S) -> str | None:
    """Wait for :func:`prepare_in_background`'s process; None if it succeeded, else its
    error (the last line it printed)."""
    import subprocess

    try:
        code = proc.wait(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        return f"no answer in {timeout_s:.0f} s"
    proc.log.seek(0)
    text = proc.log.read().decode(errors="replace").strip()
    proc.log.close()
    if code == 0:
        return None
    lines = [line for line in text.splitlines() if line.strip()]
    return lines[-1] if lines else f"exit code {code}"


def _connect(path: Path) -> sqlite3.Connection:
    """The database opened as the app's MLflow engine opens it
    (:func:`validate.tracking_store.sqlite_pragmas`)."""
    conn = sqlite3.connect(f"file:{path}?mode=rw", uri=True, isolation_level=None)
    sqlite_pragmas(conn)
    return conn


def schema_revisions(conn: sqlite3.Connection) -> set[str]:
    """The store's schema revisions (``alembic_version``, as MLflow writes it)."""
    return {r[0] for r in conn.execute("SELECT version_num FROM alembic_version")}


def experiment_kind(conn: sqlite3.Connection, experiment_id) -> str | None:
    """The experiment's ``mlflow.experimentKind`` tag (None: untagged)."""
    row = conn.execute(
        "SELECT value FROM experiment_tags WHERE experiment_id = ? AND key = ?",
        (experiment_id, EXPERIMENT_KIND_TAG),
    ).fetchone()
    return None if row is None else row[0]


def _check(conn: sqlite3.Connection, experiment: str) -> tuple[int, str]:
    """The experiment's id and local artifact folder, after the schema checks."""
    try:
        revisions = schema_revisions(conn)
    except sqlite3.DatabaseError as exc:
        raise NotLite(f"no schema revision to read ({exc})") from None
    if not revisions or not revisions <= SCHEMA_REVISIONS:
        raise NotLite(f"schema revision {sorted(revisions)} is not {sorted(SCHEMA_REVISIONS)}")
    for table, columns in COLUMNS.items():
        live = {row[1] for row in conn.execute(f"PRAGMA table_info({table})")}
        if live != set(columns):
            raise NotLite(f"table {table} has columns {sorted(live)}, not {sorted(columns)}")
    rows = conn.execute(
        "SELECT experiment_id, artifact_location, lifecycle_stage FROM experiments WHERE name = ?",
        (experiment,),
    ).fetchall()
    if len(rows) != 1:
        raise NotLite(f"experiment {experiment!r} is not in the store once ({len(rows)})")
    experiment_id, location, stage = rows[0]
    if stage != "active":
        raise NotLite(f"experiment {experiment!r} is {stage}")
    if experiment_kind(conn, experiment_id) != EXPERIMENT_KIND:
        raise NotLite(f"experiment {experiment!r} lacks the tag {EXPERIMENT_KIND_TAG}")
    local = _local_folder(location)
    if local is None:
        raise NotLite(
            f"the experiment's artifacts are not in a local folder ({location})",
            preparable=False,
        )
    return int(experiment_id), location


#: MLflow's limits (``mlflow.utils.validation``).
MAX_KEY_LENGTH = 250
MAX_PARAM_VALUE_LENGTH = 6000
MAX_TAG_VALUE_LENGTH = 8000
RUN_NAME_TAG, PARENT_TAG, USER_TAG = "mlflow.runName", "mlflow.parentRunId", "mlflow.user"
_KEY = re.compile(r"^[/\w.\- :]*$")


class LiteError(ValueError):
    """What MLflow's client would have refused (a key, a changed param, an ended run)."""


def _off(name: str) -> bool:
    return os.environ.get(name, "1").strip().lower() in ("0", "false", "no", "off")


def _local_folder(location: str | None) -> str | None:
    """The folder of a local artifact location (an absolute path or a ``file://`` URI)."""
    if not location:
        return None
    if location.startswith("file://"):
        rest = location.removeprefix("file://")
        if not rest.startswith("/"):  # file://host/...: not this machine's folder
            return None
        return rest
    return location if location.startswith("/") and "://" not in location else None


def _now_ms() -> int:
    return int(time.time() * 1000)


def _checked_key(key: str, what: str) -> str:
    """MLflow's checks of a param, tag or metric key (characters, path, length)."""
    if key is None:
        raise LiteError(f"{what} key is missing")
    if not _KEY.fullmatch(key):
        raise LiteError(
            f"Invalid value {key!r} for {what} key: Names may only contain alphanumerics, "
            "underscores (_), dashes (-), periods (.), spaces ( ), colon(:) and slashes (/)."
        )
    norm = posixpath.normpath(key)
    if norm != key or norm == "." or norm.startswith("..") or norm.startswith("/"):
        raise LiteError(f"Invalid value {key!r} for {what} key: it would resolve to {norm!r}")
    if len(key) > MAX_KEY_LENGTH:
        raise LiteError(f"{what} key {key[:40]!r}... exceeds {MAX_KEY_LENGTH} characters")
    return key


def _checked_value(value: str, limit: int, what: str) -> str:
    """A value within MLflow's length limit: truncated as MLflow truncates it (unless
    ``MLFLOW_TRUNCATE_LONG_VALUES`` is false, where MLflow refuses it)."""
    if value is None or len(value) <= limit:
        return value
    if _off("MLFLOW_TRUNCATE_LONG_VALUES"):
        raise LiteError(f"{what} value exceeds the maximum length of {limit} characters")
    return value[:limit]


class _Transaction:
    """``with`` one immediate (write-locked) transaction: committed at the end, rolled back on
    any exception, an interrupt included."""

    def __init__(self, conn: sqlite3.Connection):
        self.conn = conn

    def __enter__(self) -> sqlite3.Cursor:
        self.conn.execute("BEGIN IMMEDIATE")
        return self.conn.cursor()

    def __exit__(self, kind, value, tb) -> bool:
        if kind is None:
            self.conn.execute("COMMIT")
        else:
            try:
                self.conn.execute("ROLLBACK")
            except sqlite3.Error:
                pass
        return False
