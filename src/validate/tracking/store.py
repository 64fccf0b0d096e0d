"""The tracking store: where runs go, whether a ``tracking.uri`` can be used, and the store's
and experiment's creation through MLflow (docs/tracking.md, "The store").

Default: SQLite ``<project root>/mlruns/mlflow.db``, artifacts in ``mlruns/artifacts/``. A new
SQLite database is made once, under a file lock, by MLflow's own client on a scratch file
renamed into place when complete: an interrupt during the migration leaves no half-made store.
"""

from __future__ import annotations

import logging
import os
import re
import shlex
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from validate.config_tools import project_root
from validate.errors import ConfigError

#: Seconds a tracking server or database gets to answer the check before anything runs.
CHECK_TIMEOUT_S = 5.0
#: Seconds a process waits for another to finish creating a store.
LOCK_TIMEOUT_S = 120.0
#: URI schemes accepted: SQLite files, tracking servers and MLflow's SQL back ends.
SUPPORTED_SCHEMES = ("sqlite", "http", "https", "postgresql", "mysql", "mssql")
_DB_DRIVERS = {
    "postgresql": ("psycopg2", "psycopg"),
    "mysql": ("pymysql", "MySQLdb"),
    "mssql": ("pyodbc", "pymssql"),
}
_DB_PORTS = {"postgresql": 5432, "mysql": 3306, "mssql": 1433}
#: The experiment of single runs and sweeps outside a case.
DEFAULT_EXPERIMENT = "vbisim"
#: Experiment tag telling MLflow 3's UI that the experiment holds runs, not GenAI traces.
EXPERIMENT_KIND_TAG, EXPERIMENT_KIND = "mlflow.experimentKind", "custom_model_development"
#: MLflow's HTTP settings for a tracking server, unless the user set them: a server that
#: stops answering fails a request within some 9 s (MLflow's defaults retry for minutes).
HTTP_DEFAULTS = {
    "MLFLOW_HTTP_REQUEST_TIMEOUT": "4",
    "MLFLOW_HTTP_REQUEST_MAX_RETRIES": "1",
    "MLFLOW_HTTP_REQUEST_BACKOFF_FACTOR": "1",
}
#: Loggers whose INFO lines (MLflow's table creation, alembic's migration steps) are kept out
#: of the console; their warnings still show.
QUIET_LOGGERS = ("mlflow", "alembic", "sqlalchemy")


@dataclass(frozen=True)
class Store:
    """Where runs go: ``tracking_uri`` (MLflow's) and, for a SQLite store, ``artifact_root``
    [directory] under which each experiment's artifacts get a folder (None: the server or
    database's default)."""

    tracking_uri: str
    artifact_root: Path | None

    @property
    def sqlite_path(self) -> Path | None:
        """The database file of a SQLite store, else None."""
        if not self.tracking_uri.startswith("sqlite:///"):
            return None
        return Path(self.tracking_uri.removeprefix("sqlite:///").split("?", 1)[0])


def resolve_store(uri: str | None, root: Path | None = None) -> Store:
    """The :class:`Store` of ``tracking.uri``: None or "" is the embedded store of ``root``
    (default :func:`project_root`); a relative SQLite path is made absolute (every job then
    agrees); a file path or ``file:`` URI raises ValueError."""
    if uri is None or str(uri).strip() == "":
        mlruns = (Path(root) if root is not None else project_root()).resolve() / "mlruns"
        return Store(f"sqlite:///{(mlruns / 'mlflow.db').as_posix()}", mlruns / "artifacts")
    uri = str(uri).strip()
    scheme = uri.split(":", 1)[0].lower() if ":" in uri else ""
    if len(scheme) <= 1 or scheme == "file" or not re.fullmatch(r"[a-z][a-z0-9+.\-]*", scheme):
        raise ValueError(
            f"tracking.uri={uri!r} is a file path; MLflow 3 no longer accepts a bare file "
            "store. Use sqlite:////abs/path/mlflow.db (artifacts go beside it in artifacts/), "
            "a tracking server such as http://127.0.0.1:5000, or leave tracking.uri unset "
            "for the embedded store under <project root>/mlruns/."
        )
    if scheme != "sqlite":
        return Store(uri, None)
    path, _, query = uri.removeprefix("sqlite:///").partition("?")
    if (
        not uri.startswith("sqlite:///")
        or path.strip() in ("", ":memory:", "/:memory:")
        or "mode=memory" in query
    ):
        raise ValueError(
            f"tracking.uri={uri!r}: an in-memory SQLite database cannot be shared between "
            "jobs; give a file, e.g. sqlite:////abs/path/mlflow.db"
        )
    db = Path(path).expanduser().resolve()
    tracking_uri = f"sqlite:///{db.as_posix()}" + (f"?{query}" if query else "")
    return Store(tracking_uri, db.parent / "artifacts")


class TrackingURIError(ValueError):
    """``tracking.uri`` names a store this app cannot use (checked before anything runs)."""


def check_uri(uri: str | None, timeout_s: float = CHECK_TIMEOUT_S) -> Store:
    """The :class:`Store` of ``uri`` if it can be used, else :class:`TrackingURIError` (one
    line). Refused: a file path, in-memory SQLite, another scheme than
    :data:`SUPPORTED_SCHEMES`; a SQLite file that is not a database or whose folder cannot be
    written; a database whose driver is missing or whose host does not accept a connection
    within ``timeout_s``, a server whose ``/health`` does not answer [s]. Nothing is created.
    """
    try:
        store = resolve_store(uri)
    except ValueError as exc:
        raise TrackingURIError(str(exc)) from None
    scheme = store.tracking_uri.split(":", 1)[0].lower()
    base = scheme.split("+", 1)[0]
    if base not in SUPPORTED_SCHEMES:
        raise TrackingURIError(
            f"tracking.uri={uri!r}: scheme {scheme!r} is not supported; use sqlite:////abs/path/"
            f"mlflow.db, http(s)://host:port of an MLflow server, or {', '.join(_DB_PORTS)}://"
        )
    if base == "sqlite":
        _check_sqlite(uri, store.sqlite_path)
    elif base in ("http", "https"):
        _check_server(uri, store.tracking_uri, timeout_s)
    else:
        _check_database(uri, store.tracking_uri, base, timeout_s)
    return store


def _check_sqlite(uri, db: Path) -> None:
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
        raise TrackingURIError(
            f"tracking.uri={uri!r}: no MLflow server answers there within {timeout_s:g} s "
            f"({getattr(exc, 'reason', exc)}); start one (mlflow server --host 127.0.0.1 "
            "--port 5000) or use the embedded store (leave tracking.uri unset)"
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
    if not parts.hostname:
        return  # a local socket: the database itself will answer or fail
    port = parts.port or _DB_PORTS[base]
    try:
        socket.create_connection((parts.hostname, port), timeout=timeout_s).close()
    except OSError as exc:
        raise TrackingURIError(
            f"tracking.uri={uri!r}: no database answers at {parts.hostname}:{port} within "
            f"{timeout_s:g} s ({exc.strerror or exc})"
        ) from None


def experiment_name(cfg: Mapping) -> str:
    """``tracking.experiment``, else ``case.name``, else :data:`DEFAULT_EXPERIMENT`."""
    for group, key in (("tracking", "experiment"), ("case", "name")):
        value = (cfg.get(group) or {}).get(key)
        if value not in (None, ""):
            return str(value)
    return DEFAULT_EXPERIMENT


def client(store: Store):
    """``MlflowClient`` of the store, with MLflow's and alembic's INFO chatter (the table
    creation) kept off the console (:data:`QUIET_LOGGERS`)."""
    warnings.filterwarnings("ignore", category=DeprecationWarning, module="sqlalchemy")
    for var, value in HTTP_DEFAULTS.items():
        os.environ.setdefault(var, value)
    from mlflow import MlflowClient

    for name in QUIET_LOGGERS:
        logging.getLogger(name).setLevel(max(logging.WARNING, logging.getLogger(name).level))
    return MlflowClient(tracking_uri=store.tracking_uri)


def open_experiment(store: Store, name: str) -> tuple[Any, str]:
    """``(client, experiment id)`` of experiment ``name``, creating the store and the
    experiment if missing (idempotent; safe when several processes call it at once).

    A deleted experiment of that name is refused (:class:`validate.errors.ConfigError` on
    ``tracking.experiment``, with the command that restores it), never restored silently.
    """
    from mlflow.exceptions import MlflowException

    if store.sqlite_path is not None:
        _create_sqlite(store)
    mlflow_client = client(store)
    found = mlflow_client.get_experiment_by_name(name)
    if found is None:
        location = None
        if store.artifact_root is not None:
            folder = re.sub(r"[^\w.\-]+", "_", name).strip("._") or "experiment"
            location = str(store.artifact_root / folder)
        try:
            made = mlflow_client.create_experiment(
                name, artifact_location=location, tags={EXPERIMENT_KIND_TAG: EXPERIMENT_KIND}
            )
            return mlflow_client, made
        except MlflowException as exc:
            if exc.error_code != "RESOURCE_ALREADY_EXISTS":
                raise
            found = mlflow_client.get_experiment_by_name(name)
    location, root = found.artifact_location.removeprefix("file://"), store.artifact_root
    outside = root is not None and "://" not in location and not Path(location).is_relative_to(root)
    if outside and EXPERIMENT_KIND_TAG not in (found.tags or {}):  # MLflow's "Default", say
        raise ConfigError(
            "tracking.experiment",
            name,
            f"an experiment whose artifacts are in the store ({root}), or a new name",
            f"its artifacts would go to {location}",
        )
    if found.lifecycle_stage == "deleted":
        command = (
            f"MLFLOW_TRACKING_URI={shlex.quote(store.tracking_uri)} "
            f"mlflow experiments restore --experiment-id {shlex.quote(found.experiment_id)}"
        )
        raise ConfigError(
            "tracking.experiment",
            name,
            "an experiment that is not deleted (another name, or restore it)",
            f"it was deleted in {store.tracking_uri}; restore it with: {command}",
        )
    return mlflow_client, found.experiment_id


def _create_sqlite(store: Store) -> None:
    """Create a missing SQLite database with MLflow's own client, under the store's lock, on
    a scratch file renamed into place when MLflow's migrations have all run."""
    from filelock import FileLock, Timeout

    db = store.sqlite_path
    if db.is_file() and db.stat().st_size > 0:
        return
    db.parent.mkdir(parents=True, exist_ok=True)
    lock = FileLock(db.parent / ".lock", timeout=LOCK_TIMEOUT_S)
    try:
        lock.acquire()
    except Timeout:
        raise RuntimeError(
            f"tracking store {store.tracking_uri}: another process has held {lock.lock_file} "
            f"for {LOCK_TIMEOUT_S:g} s while creating it"
        ) from None
    try:
        if db.is_file() and db.stat().st_size > 0:
            return  # another process made it while this one waited
        for stale in db.parent.glob(f"{db.name}.creating-*"):
            stale.unlink(missing_ok=True)  # a creator killed before it renamed its scratch
        scratch = db.with_name(f"{db.name}.creating-{os.getpid()}")
        try:
            client(Store(f"sqlite:///{scratch.as_posix()}", None)).search_experiments(max_results=1)
            os.replace(scratch, db)
        finally:
            for leftover in (scratch, *(Path(f"{scratch}{x}") for x in ("-journal", "-wal"))):
                leftover.unlink(missing_ok=True)
    finally:
        lock.release()
