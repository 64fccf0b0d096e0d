"""The tracking store: where runs go, whether a ``tracking.uri`` can be used, and its safe
first creation (docs/tracking.md).

By default an embedded SQLite database ``<project root>/mlruns/mlflow.db`` with the artifacts
under ``<project root>/mlruns/artifacts/<experiment>/``. ``tracking.uri`` names another store
(``sqlite:////abs/path/mlflow.db``, ``http://127.0.0.1:5000``); a bare directory (MLflow's
file store) is refused, because MLflow 3.x no longer accepts it.

The database and the experiment are created by :func:`prepare` under an exclusive file lock
(``mlruns/.lock``), once, before parallel jobs start; concurrent first-time migrations of one
SQLite file corrupt it.
"""

from __future__ import annotations

import contextlib
import fcntl
import logging
import os
import re
import tomllib
import warnings
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

PROJECT_NAME = "vbisim"
ROOT_ENV = "VBISIM_ROOT"

# ------------------------------------------------------------------------------ the store


def project_root() -> Path:
    """The project root [directory]: where the default ``mlruns/`` store lives.

    ``$VBISIM_ROOT`` if set; else the nearest ancestor of the working directory holding a
    ``pyproject.toml`` whose ``[project] name`` is ``vbisim``; else the working directory.
    """
    env = os.environ.get(ROOT_ENV)
    if env:
        return Path(env).expanduser().resolve()
    cwd = Path.cwd().resolve()
    for folder in (cwd, *cwd.parents):
        pyproject = folder / "pyproject.toml"
        if pyproject.is_file() and _project_name(pyproject) == PROJECT_NAME:
            return folder
    return cwd


def _project_name(pyproject: Path) -> str | None:
    try:
        return tomllib.loads(pyproject.read_text()).get("project", {}).get("name")
    except (OSError, tomllib.TOMLDecodeError):
        return None


@dataclass(frozen=True)
class Store:
    """Where runs go.

    Attributes
    ----------
    tracking_uri : str
        MLflow tracking URI (``sqlite:////abs/path/mlflow.db`` or ``http(s)://host:port``).
    artifact_root : Path or None
        Directory under which each experiment's artifacts are written (one subdirectory per
        experiment), for a local SQLite store; None for a server, which chooses itself.
    """

    tracking_uri: str
    artifact_root: Path | None

    @property
    def sqlite_path(self) -> Path | None:
        """The database file of a SQLite store, else None."""
        if not self.tracking_uri.startswith("sqlite:///"):
            return None
        return Path(self.tracking_uri.removeprefix("sqlite:///").split("?", 1)[0])

    @property
    def lock_path(self) -> Path | None:
        """The file lock guarding first creation (beside the database), else None."""
        db = self.sqlite_path
        return None if db is None else db.parent / ".lock"


def resolve_store(uri: str | None, root: Path | None = None) -> Store:
    """The tracking store for ``tracking.uri``.

    Parameters
    ----------
    uri : str or None
        None or "" -> the embedded store ``<root>/mlruns/mlflow.db`` with artifacts in
        ``<root>/mlruns/artifacts``. ``sqlite:///...`` -> that database (a relative path is
        made absolute against the working directory, so every job agrees), artifacts in
        ``artifacts/`` beside it. Any other URI with a scheme (``http://127.0.0.1:5000``) is
        used as is. A file path or ``file:`` URI is refused (MLflow 3.x file store).
    root : Path, optional
        Project root [directory]; default :func:`project_root`.
    """
    if uri is None or str(uri).strip() == "":
        mlruns = (Path(root) if root is not None else project_root()).resolve() / "mlruns"
        return Store(f"sqlite:///{(mlruns / 'mlflow.db').as_posix()}", mlruns / "artifacts")
    uri = str(uri).strip()
    scheme = uri.split(":", 1)[0].lower() if ":" in uri else ""
    if (
        scheme in ("", "file")
        or len(scheme) == 1
        or not re.fullmatch(r"[a-z][a-z0-9+.\-]*", scheme)
    ):
        raise ValueError(
            f"tracking.uri={uri!r} is a file path; MLflow 3 no longer accepts a bare file "
            "store. Use sqlite:////abs/path/mlflow.db (artifacts go beside it in artifacts/), "
            "a tracking server such as http://127.0.0.1:5000, or leave tracking.uri unset "
            "for the embedded store under <project root>/mlruns/."
        )
    if scheme == "sqlite":
        bare = uri.split("?", 1)[0]
        if (
            not uri.startswith("sqlite:///")
            or bare == "sqlite:///"
            or bare.removeprefix("sqlite:///").strip() in (":memory:", "/:memory:")
            or "mode=memory" in uri
        ):
            raise ValueError(
                f"tracking.uri={uri!r}: an in-memory SQLite database cannot be shared between "
                "jobs; give a file, e.g. sqlite:////abs/path/mlflow.db"
            )
        rest = uri.removeprefix("sqlite:///")
        path, _, query = rest.partition("?")
        db = Path(path).expanduser().resolve()
        uri = f"sqlite:///{db.as_posix()}" + (f"?{query}" if query else "")
        return Store(uri, db.parent / "artifacts")
    return Store(uri, None)


#: URI schemes the app accepts: SQLite files, tracking servers, and the database back ends
#: MLflow's SQLAlchemy store supports (``postgresql+psycopg2://`` etc. by their base name).
SUPPORTED_SCHEMES = ("sqlite", "http", "https", "postgresql", "mysql", "mssql")
_DB_DRIVERS = {
    "postgresql": ("psycopg2", "psycopg"),
    "mysql": ("pymysql", "MySQLdb"),
    "mssql": ("pyodbc", "pymssql"),
}
_DB_PORTS = {"postgresql": 5432, "mysql": 3306, "mssql": 1433}
#: Seconds a tracking server or database gets to answer the check before anything runs.
CHECK_TIMEOUT_S = 5.0


class TrackingURIError(ValueError):
    """``tracking.uri`` names a store this app cannot use (checked before anything runs)."""


def check_uri(uri: str | None, timeout_s: float = CHECK_TIMEOUT_S) -> Store:
    """The :class:`Store` of ``uri`` if it can be used, else :class:`TrackingURIError` (one line).

    Refused: a file path or ``file:`` URI, an in-memory SQLite database, a scheme outside
    :data:`SUPPORTED_SCHEMES`; a SQLite file that is not a database or whose directory cannot
    be created or written; a database URI whose driver is not installed or whose host does
    not accept a connection within ``timeout_s``; a server that does not answer MLflow's
    ``/health`` within ``timeout_s`` [s]. Nothing is created.
    """
    try:
        store = resolve_store(uri)
    except ValueError as exc:
        raise TrackingURIError(str(exc)) from None
    text = store.tracking_uri
    scheme = text.split(":", 1)[0].lower()
    base = scheme.split("+", 1)[0]
    if base not in SUPPORTED_SCHEMES:
        raise TrackingURIError(
            f"tracking.uri={uri!r}: scheme {scheme!r} is not supported; use sqlite:////abs/path/"
            f"mlflow.db, http(s)://host:port of an MLflow server, or {', '.join(_DB_PORTS)}://"
        )
    if base == "sqlite":
        _check_sqlite(uri, store)
    elif base in ("http", "https"):
        _check_server(uri, text, timeout_s)
    else:
        _check_database(uri, text, base, timeout_s)
    return store


def _check_sqlite(uri, store: Store) -> None:
    db = store.sqlite_path
    assert db is not None
    if db.exists():
        if not db.is_file():
            raise TrackingURIError(f"tracking.uri={uri!r}: {db} is not a file")
        with open(db, "rb") as handle:
            head = handle.read(16)
        if head and head != b"SQLite format 3\x00":
            raise TrackingURIError(f"tracking.uri={uri!r}: {db} is not a SQLite database")
        return
    folder = db.parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir() or not os.access(folder, os.W_OK | os.X_OK):
        raise TrackingURIError(
            f"tracking.uri={uri!r}: cannot create {db} ({folder} is not a writable directory)"
        )


def _check_server(uri, text: str, timeout_s: float) -> None:
    import urllib.error
    import urllib.request

    url = text.rstrip("/") + "/health"
    try:
        with urllib.request.urlopen(url, timeout=timeout_s) as response:  # noqa: S310
            ok = response.status == 200
    except urllib.error.HTTPError as exc:
        raise TrackingURIError(
            f"tracking.uri={uri!r}: {url} answered HTTP {exc.code}; is it an MLflow server?"
        ) from None
    except (urllib.error.URLError, OSError, ValueError) as exc:
        reason = getattr(exc, "reason", exc)
        raise TrackingURIError(
            f"tracking.uri={uri!r}: no MLflow server answers there within {timeout_s:g} s "
            f"({reason}); start one (mlflow server --host 127.0.0.1 --port 5000) or use the "
            "embedded store (leave tracking.uri unset)"
        ) from None
    if not ok:
        raise TrackingURIError(f"tracking.uri={uri!r}: {url} did not answer OK")


def _check_database(uri, text: str, base: str, timeout_s: float) -> None:
    import importlib.util
    import socket
    from urllib.parse import urlsplit

    if not any(importlib.util.find_spec(m) for m in _DB_DRIVERS[base]):
        raise TrackingURIError(
            f"tracking.uri={uri!r}: the {base} driver is not installed "
            f"(pip install {_DB_DRIVERS[base][0]})"
        )
    parts = urlsplit(text)
    host, port = parts.hostname, parts.port or _DB_PORTS[base]
    if not host:
        return  # a local socket: the database itself will answer or fail
    try:
        socket.create_connection((host, port), timeout=timeout_s).close()
    except OSError as exc:
        raise TrackingURIError(
            f"tracking.uri={uri!r}: no database answers at {host}:{port} within "
            f"{timeout_s:g} s ({exc.strerror or exc})"
        ) from None


#: The experiment of single runs and sweeps outside a case: MLflow's own, which every store
#: has (id 0 in a store MLflow created), so the UI shows no second, look-alike experiment.
DEFAULT_EXPERIMENT = "Default"
#: Experiment tag telling MLflow 3's UI that the experiment holds runs, not GenAI traces. It
#: does not by itself change the landing page of a fresh browser profile (issue 12), so the
#: console and README link the runs page (``#/experiments/<id>/runs``) directly.
EXPERIMENT_KIND_TAG, EXPERIMENT_KIND = "mlflow.experimentKind", "custom_model_development"


def experiment_name(cfg: Mapping | Any) -> str:
    """The experiment of a config: ``tracking.experiment``, else ``case.name``, else
    :data:`DEFAULT_EXPERIMENT` (MLflow's "Default")."""
    for key in ("tracking.experiment", "case.name"):
        value = _select(cfg, key)
        if value not in (None, ""):
            return str(value)
    return DEFAULT_EXPERIMENT


def _select(cfg: Any, dotted: str) -> Any:
    node = cfg
    for part in dotted.split("."):
        try:
            node = node.get(part) if isinstance(node, Mapping) else getattr(node, part, None)
        except Exception:  # noqa: BLE001 - OmegaConf raises its own errors for missing nodes
            return None
        if node is None:
            return None
    return node


#: Loggers whose INFO lines ("Creating initial MLflow database tables...", alembic's
#: migration steps) are kept out of the user's console; their warnings still show.
QUIET_LOGGERS = ("mlflow", "alembic", "sqlalchemy")


def _mlflow():
    """Import MLflow, silencing SQLAlchemy 2.1's deprecation warnings about MLflow's store
    and the INFO chatter of MLflow and alembic (:data:`QUIET_LOGGERS`).

    MLflow configures its logger at import (level INFO, its own stderr handler), so the level
    is set after the import; this also covers the tracking worker, a fresh interpreter that
    never sees the app's logging configuration.
    """
    import sqlalchemy.exc

    warnings.filterwarnings("ignore", category=sqlalchemy.exc.SADeprecationWarning)
    import mlflow

    for name in QUIET_LOGGERS:
        logger = logging.getLogger(name)
        if logger.getEffectiveLevel() < logging.WARNING:
            logger.setLevel(logging.WARNING)
    return mlflow


def _client(store: Store):
    from mlflow.tracking import MlflowClient

    _mlflow()
    return MlflowClient(tracking_uri=store.tracking_uri)


@contextlib.contextmanager
def exclusive_lock(path: Path | None) -> Iterator[None]:
    """An exclusive ``fcntl`` lock on ``path`` held for the block (no lock for None)."""
    if path is None:
        yield
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a+") as handle:
        fcntl.flock(handle.fileno(), fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle.fileno(), fcntl.LOCK_UN)


def _experiment_artifact_location(store: Store, experiment: str) -> str | None:
    if store.artifact_root is None:
        return None
    folder = re.sub(r"[^\w.\-]+", "_", experiment).strip("._") or "experiment"
    return str(store.artifact_root / folder)


_READY_STORES: set[str] = set()


def ensure_store(store: Store) -> None:
    """Create or migrate a SQLite store's database once, under the store's file lock.

    Every entry point calls this before any MLflow client touches the store (a client's first
    request runs MLflow's migrations, and concurrent first-time migrations of one SQLite file
    corrupt it for good). Idempotent: later calls in the same process return at once; in
    another process the lock serialises them and the migration finds the tables in place. A
    server store needs nothing (the server serialises).
    """
    if store.sqlite_path is None or store.tracking_uri in _READY_STORES:
        return
    with exclusive_lock(store.lock_path):
        store.sqlite_path.parent.mkdir(parents=True, exist_ok=True)
        assert store.artifact_root is not None
        store.artifact_root.mkdir(parents=True, exist_ok=True)
        _initialise_sqlite(store)
    _READY_STORES.add(store.tracking_uri)


def prepare(store: Store, experiment: str) -> str:
    """Create the store's database and the experiment if missing; return the experiment id.

    Idempotent and safe when several processes call it at once: for a SQLite store the
    creation runs under an exclusive lock on ``.lock`` beside the database, and the
    database's tables (MLflow's migrations) are created with the store's artifact root as the
    default, so nothing lands in the working directory. A deleted experiment of that name is
    restored. For a server the server serialises; a creation race is resolved by name.
    """
    if not experiment:
        raise ValueError("experiment name must not be empty")
    mlflow = _mlflow()
    from mlflow.exceptions import MlflowException

    ensure_store(store)
    with exclusive_lock(store.lock_path):
        client = _client(store)
        found = client.get_experiment_by_name(experiment)
        if found is None:
            try:
                return client.create_experiment(
                    experiment,
                    artifact_location=_experiment_artifact_location(store, experiment),
                    tags={EXPERIMENT_KIND_TAG: EXPERIMENT_KIND},
                )
            except MlflowException as exc:
                if exc.error_code != "RESOURCE_ALREADY_EXISTS":
                    raise
                found = client.get_experiment_by_name(experiment)
        if found.lifecycle_stage == mlflow.entities.LifecycleStage.DELETED:
            client.restore_experiment(found.experiment_id)
        if EXPERIMENT_KIND_TAG not in (found.tags or {}):  # e.g. MLflow's own "Default"
            client.set_experiment_tag(found.experiment_id, EXPERIMENT_KIND_TAG, EXPERIMENT_KIND)
        return found.experiment_id


def _initialise_sqlite(store: Store) -> None:
    """Run MLflow's table creation for a SQLite store once (the caller holds the lock), and
    set up this process's engine for it (:func:`_tune_sqlite`).

    A new database is made whole beside its place (``mlflow.db.creating-<pid>``) and renamed
    into place only when every migration ran: an interrupt (Ctrl-C, a kill) during the several
    seconds of a first migration leaves no half-migrated database, which MLflow could never
    open again ("table ... already exists"), only a scratch file that is removed."""
    _mlflow()  # its loggers quiet before the migration logs its INFO lines
    from mlflow.store.tracking.sqlalchemy_store import SqlAlchemyStore

    db = store.sqlite_path
    assert db is not None
    if not db.exists() or db.stat().st_size == 0:
        with scratch_database(db) as scratch:
            made = SqlAlchemyStore(f"sqlite:///{scratch.as_posix()}", str(store.artifact_root))
            made.engine.dispose()  # every connection closed: no journal left beside it
            SqlAlchemyStore._engine_map.pop(f"sqlite:///{scratch.as_posix()}", None)
    created = SqlAlchemyStore(store.tracking_uri, str(store.artifact_root))
    _tune_sqlite(created.engine)
    created.engine.dispose()  # later connections are opened with the pragmas


@contextlib.contextmanager
def scratch_database(db: Path) -> Iterator[Path]:
    """``with`` a scratch path beside ``db`` (``<db>.creating-<pid>``) for a new database to
    be made in whole; renamed to ``db`` when the block ends normally, removed (with its
    journal) in any case. A killed creator's scratch files are removed first: the caller holds
    the store's lock, so no other creator is at work."""
    for stale in db.parent.glob(f"{db.name}.creating-*"):
        with contextlib.suppress(FileNotFoundError):
            stale.unlink()
    scratch = db.with_name(f"{db.name}.creating-{os.getpid()}")
    try:
        yield scratch
        os.replace(scratch, db)
    finally:
        for leftover in (scratch, *(scratch.with_name(scratch.name + x) for x in SUFFIXES)):
            with contextlib.suppress(FileNotFoundError):
                leftover.unlink()


def sqlite_pragmas(cursor) -> None:
    """MLflow's busy timeout, the write-ahead log and, with it, ``synchronous=NORMAL`` on a
    new SQLite connection (a DB-API cursor, or a ``sqlite3`` connection): every connection
    the app opens to a store (:func:`_tune_sqlite`, :mod:`validate.tracking_lite`)."""
    import sqlite3

    cursor.execute(f"PRAGMA busy_timeout={SQLITE_BUSY_TIMEOUT_MS}")
    try:
        mode = cursor.execute("PRAGMA journal_mode=WAL").fetchone()[0]
    except sqlite3.OperationalError:  # locked by a process that does not use WAL
        mode = None
    if str(mode).lower() == "wal":  # NORMAL is safe only with WAL
        cursor.execute("PRAGMA synchronous=NORMAL")


#: Files SQLite may keep beside a database (its journals).
SUFFIXES = ("-journal", "-wal", "-shm")


#: Milliseconds a connection to a SQLite store waits for another's lock (MLflow's value).
SQLITE_BUSY_TIMEOUT_MS = 20000


def release_store(store: Store) -> None:
    """Close this process's pooled connections to a SQLite store, so that SQLite folds the
    write-ahead log back into the database file (the last connection does). For a process
    that ends with ``os._exit``; MLflow reconnects if the store is used again."""
    if store.sqlite_path is None:
        return
    from mlflow.store.tracking.sqlalchemy_store import SqlAlchemyStore

    engine = SqlAlchemyStore._engine_map.get(store.tracking_uri)
    if engine is not None:
        engine.dispose()


def _tune_sqlite(engine) -> None:
    """Open the engine's SQLite connections in WAL journal mode with ``synchronous=NORMAL``.

    A commit then appends to ``mlflow.db-wal`` without waiting for a disk flush (the rollback
    journal's default flushes several times per commit, and MLflow commits up to 10 times per
    run). Readers and the one writer no longer block each other; writers of several processes
    still take turns (MLflow's ``busy_timeout``). A committed transaction survives a crash of
    the process (and SIGKILL); only an OS crash or power loss may lose the last ones, never
    corrupt the file. WAL needs a local file system (the store's documented place). WAL mode
    is recorded in the database file, so every process opens it so; ``synchronous`` is set per
    connection by the listener, which MLflow's engine (cached per URI in this process) keeps.
    Should the switch to WAL fail (a process holding the database in its old journal mode),
    the connection keeps the default journal and full synchronous flushes.
    """
    from sqlalchemy import event

    if getattr(engine, "_vbisim_tuned", False):
        return

    @event.listens_for(engine, "connect")
    def _pragmas(dbapi_conn, connection_record):
        cursor = dbapi_conn.cursor()
        try:
            sqlite_pragmas(cursor)
        finally:
            cursor.close()

    engine._vbisim_tuned = True
