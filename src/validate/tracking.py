"""MLflow experiment tracking for the validation app (docs/tracking.md).

Store: by default an embedded SQLite database ``<project root>/mlruns/mlflow.db`` with the
artifacts under ``<project root>/mlruns/artifacts/<experiment>/``. ``tracking.uri`` names
another store (``sqlite:////abs/path/mlflow.db``, ``http://127.0.0.1:5000``); a bare
directory (MLflow's file store) is refused, because MLflow 3.x no longer accepts it.

Runs: one experiment per case; a parent run per case invocation or multirun sweep; a child
run per simulation, tagged ``mlflow.parentRunId``. :class:`Tracker` works through
``MlflowClient`` with explicit run ids and never through ``mlflow.start_run``'s process-global
active run, so parallel jobs and nested runs cannot collide. Every run it opens ends
FINISHED, FAILED (an exception) or KILLED (an interrupt): none is left RUNNING.

Order of work in the app: the run directory is written first and logged afterwards, so a
tracking failure loses no result. Metric values that are not finite (NaN, Inf) are not sent;
their keys and values are recorded in the run's ``skipped_nonfinite_metrics`` tag instead.

Processes: the database and the experiment are created by :func:`prepare` under an exclusive
file lock (``mlruns/.lock``), once, before parallel jobs start; concurrent first-time
migrations of one SQLite file corrupt it.
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import math
import os
import re
import subprocess
import time
import tomllib
import warnings
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from validate.keys import MAX_KEY_LENGTH, mlflow_key

#: MLflow's limits (``mlflow.utils.validation``): a param value, a tag value and a key.
MAX_PARAM_VALUE_LENGTH = 6000
MAX_TAG_VALUE_LENGTH = 8000
#: Entities per ``log_batch`` request (``MAX_PARAMS_TAGS_PER_BATCH``, ``MAX_METRICS_PER_BATCH``).
PARAMS_TAGS_PER_BATCH = 100
METRICS_PER_BATCH = 1000

#: Files the sweep callback leaves in a multirun's sweep directory.
PARENT_ID_FILE = ".mlflow_parent_run_id"

RUN_STATUSES = ("FINISHED", "FAILED", "KILLED")
#: Tags naming the process that opened a run, so that a later invocation can tell a run left
#: RUNNING by a process that died (SIGKILL, power loss) from one still in progress.
HOST_TAG, PID_TAG, PID_START_TAG = "host", "pid", "pid_start"
SKIPPED_METRICS_TAG = "skipped_nonfinite_metrics"
PROJECT_NAME = "vbisim"
ROOT_ENV = "VBISIM_ROOT"

_TRUNCATION_MARK = "...[truncated]"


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


def experiment_name(cfg: Mapping | Any) -> str:
    """The experiment of a config: ``tracking.experiment``, else ``case.name``, else "default"."""
    for key in ("tracking.experiment", "case.name"):
        value = _select(cfg, key)
        if value not in (None, ""):
            return str(value)
    return "default"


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


def _mlflow():
    """Import MLflow, silencing SQLAlchemy 2.1's deprecation warnings about MLflow's store."""
    import sqlalchemy.exc

    warnings.filterwarnings("ignore", category=sqlalchemy.exc.SADeprecationWarning)
    import mlflow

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
                    experiment, artifact_location=_experiment_artifact_location(store, experiment)
                )
            except MlflowException as exc:
                if exc.error_code != "RESOURCE_ALREADY_EXISTS":
                    raise
                found = client.get_experiment_by_name(experiment)
        if found.lifecycle_stage == mlflow.entities.LifecycleStage.DELETED:
            client.restore_experiment(found.experiment_id)
        return found.experiment_id


def _initialise_sqlite(store: Store) -> None:
    """Run MLflow's table creation for a SQLite store once (the caller holds the lock)."""
    from mlflow.store.tracking.sqlalchemy_store import SqlAlchemyStore

    created = SqlAlchemyStore(store.tracking_uri, str(store.artifact_root))
    created.engine.dispose()


# ----------------------------------------------------------------------------- flattening


def _scalar_text(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def _value_text(value: Any) -> str:
    if isinstance(value, list | tuple):
        if not value:
            return "[]"
        if any(isinstance(v, Mapping | list | tuple) for v in value):
            return json.dumps(value, default=str, separators=(", ", ": "))
        return ", ".join(_scalar_text(v) for v in value)
    return _scalar_text(value)


def _truncate(text: str, limit: int) -> str:
    return text if len(text) <= limit else text[: limit - len(_TRUNCATION_MARK)] + _TRUNCATION_MARK


def _to_plain(cfg: Any) -> Any:
    try:
        from omegaconf import DictConfig, ListConfig, OmegaConf
    except ImportError:  # pragma: no cover - omegaconf ships with hydra, a dependency
        return cfg
    if isinstance(cfg, DictConfig | ListConfig):
        return OmegaConf.to_container(cfg, resolve=True, throw_on_missing=False)
    return cfg


def flatten(cfg: Mapping) -> dict[str, str]:
    """A (resolved) config as MLflow params: dotted keys to text values.

    Nested mappings give dotted keys (``vehicle.mass_kg.body``); a list of scalars is joined
    with ", " (``64.96, 75.68, 82.73``), a list holding mappings or lists becomes compact
    JSON, an empty list "[]", an empty mapping "{}"; None is "null", booleans "true"/"false".
    Keys are sanitised (:func:`mlflow_key`); values are cut to MLflow's 6000-character limit
    with a ``...[truncated]`` mark. A key ``hydra`` at the top level is left out. Already flat
    input passes through unchanged, so ``flatten(flatten(c)) == flatten(c)``.
    """
    out: dict[str, str] = {}

    def walk(node: Any, prefix: str) -> None:
        if isinstance(node, Mapping):
            if not node and prefix:
                put(prefix, "{}")
            for key, value in node.items():
                if not prefix and key == "hydra":
                    continue
                walk(value, f"{prefix}.{key}" if prefix else str(key))
            return
        put(prefix, _value_text(node))

    def put(key: str, text: str) -> None:
        key = mlflow_key(key)
        unique, n = key, 1
        while unique in out:
            n += 1
            unique = f"{key[: MAX_KEY_LENGTH - 8]}_{n}"
        out[unique] = _truncate(text, MAX_PARAM_VALUE_LENGTH)

    walk(_to_plain(cfg), "")
    return out


def _flat_numbers(metrics: Mapping | None) -> dict[str, Any]:
    out: dict[str, Any] = {}

    def walk(node: Mapping, prefix: str) -> None:
        for key, value in node.items():
            name = f"{prefix}.{key}" if prefix else str(key)
            if isinstance(value, Mapping):
                walk(value, name)
            else:
                out[mlflow_key(name)] = value

    walk(_to_plain(metrics) or {}, "")
    return out


# ------------------------------------------------------------------------------- the runs


@lru_cache(maxsize=8)
def git_commit(root: Path) -> str:
    """``git rev-parse HEAD`` in ``root``, or "unknown" without git or a repository."""
    try:
        done = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, timeout=10
        )
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    commit = done.stdout.strip()
    return commit if done.returncode == 0 and commit else "unknown"


def source_commit(root: Path) -> str:
    """The commit of the code that runs: the repository holding this package (an editable
    install), else the one at ``root`` (the project root), else "unknown"."""
    commit = git_commit(Path(__file__).resolve().parent)
    return commit if commit != "unknown" else git_commit(root)


def standard_tags(
    case: str | None = None, suite: str | None = None, gate: bool | str | None = None
) -> dict[str, str]:
    """The project's run tags: ``case``, ``suite`` and ``gate`` ("pass"/"fail"), when given."""
    tags: dict[str, str] = {}
    if case:
        tags["case"] = str(case)
    if suite:
        tags["suite"] = str(suite)
    if gate is not None:
        tags["gate"] = _gate_text(gate)
    return tags


def _gate_text(gate: bool | str) -> str:
    if isinstance(gate, bool):
        return "pass" if gate else "fail"
    text = str(gate).strip().lower()
    if text not in ("pass", "fail"):
        raise ValueError(f"gate must be pass/fail or a bool, got {gate!r}")
    return text


def _status_for(exc: BaseException) -> str:
    if isinstance(exc, KeyboardInterrupt):
        return "KILLED"
    if isinstance(exc, SystemExit) and exc.code in (0, None):
        return "FINISHED"
    return "FAILED"


#: Public name of the status an exception ends a run with (FAILED, KILLED, FINISHED).
status_for = _status_for


def _chunks(items: list, size: int) -> Iterator[list]:
    for start in range(0, len(items), size):
        yield items[start : start + size]


class Tracker:
    """Runs in one tracking store, through ``MlflowClient`` and explicit run ids.

    Parameters
    ----------
    store : Store, optional
        Default :func:`resolve_store` (None): the embedded store of the project root.
    root : Path, optional
        Project root for the ``git_commit`` tag [directory]; default :func:`project_root`.
    """

    def __init__(self, store: Store | None = None, root: Path | None = None):
        self.store = store if store is not None else resolve_store(None, root)
        self.root = Path(root) if root is not None else project_root()
        ensure_store(self.store)  # before the client: its first request would migrate
        self.client = _client(self.store)
        self._skipped: dict[str, dict[str, str]] = {}
        self._experiments: dict[str, str] = {}

    # -- starting runs

    def start_parent(
        self,
        experiment: str,
        run_name: str,
        tags: Mapping[str, Any] | None = None,
        params: Mapping | None = None,
    ) -> str:
        """Open a parent run (a case invocation or a sweep) in ``experiment``; return its id.

        Creates the store and the experiment if needed (:func:`prepare`). The caller must end
        it with :meth:`finish`; :meth:`parent_run` does that automatically.
        """
        experiment_id = prepare(self.store, experiment)
        self.close_abandoned_runs()
        return self._with_params(self._create(experiment_id, run_name, tags), params)

    def start_child(
        self,
        parent_id: str,
        run_name: str,
        params: Mapping | None = None,
        tags: Mapping[str, Any] | None = None,
    ) -> str:
        """Open a child run of ``parent_id`` (tag ``mlflow.parentRunId``) with its params;
        return its id. The caller ends it with :meth:`finish`."""
        return self._with_params(self._create_child(parent_id, run_name, tags), params)

    def log_child(
        self,
        parent_id: str,
        run_name: str,
        params: Mapping | None = None,
        metrics: Mapping | None = None,
        artifacts: Sequence[Path] = (),
        tags: Mapping[str, Any] | None = None,
        base_dir: Path | None = None,
    ) -> str:
        """One simulation as a complete child run of ``parent_id``; return its id.

        Creates the run (tag ``mlflow.parentRunId``) in the parent's experiment, logs
        ``params`` (flattened, :func:`flatten`) and ``metrics`` together in as few
        ``log_batch`` requests as MLflow's limits allow (one for up to 100 params), uploads
        ``artifacts`` (see :meth:`log_artifacts`) and ends the run FINISHED. If anything raises
        the run ends FAILED (KILLED for KeyboardInterrupt) and the exception propagates.
        """
        run_id = self._create_child(parent_id, run_name, tags)
        try:
            self._log_params_and_metrics(run_id, params or {}, metrics or {})
            self.log_artifacts(run_id, artifacts, base_dir=base_dir)
        except BaseException as exc:
            self._terminate_quietly(run_id, _status_for(exc))
            raise
        self.client.set_terminated(run_id, "FINISHED")
        return run_id

    @contextlib.contextmanager
    def parent_run(
        self,
        experiment: str,
        run_name: str,
        tags: Mapping[str, Any] | None = None,
        params: Mapping | None = None,
    ) -> Iterator[str]:
        """``with tracker.parent_run(...) as parent_id:`` a parent run for the block.

        Ends FINISHED when the block completes, FAILED when it raises, KILLED on
        KeyboardInterrupt (the exception propagates), unless the block already ended it with
        :meth:`finish`.
        """
        run_id = self.start_parent(experiment, run_name, tags, params)
        try:
            yield run_id
        except BaseException as exc:
            self._terminate_quietly(run_id, _status_for(exc), only_if_running=True)
            raise
        self._terminate(run_id, "FINISHED", only_if_running=True)

    # -- logging into an open run

    def log_params(self, run_id: str, params: Mapping) -> None:
        """Log ``params`` (flattened with :func:`flatten`) in batches of 100."""
        from mlflow.entities import Param

        items = [Param(k, v) for k, v in flatten(params).items()]
        for batch in _chunks(items, PARAMS_TAGS_PER_BATCH):
            self.client.log_batch(run_id, params=batch)

    def log_metrics(self, run_id: str, metrics: Mapping, step: int = 0) -> None:
        """Log finite ``metrics`` (nested mappings give dotted keys) in batches of 1000.

        Non-finite values are not sent; the run's ``skipped_nonfinite_metrics`` tag lists
        them (``key=value`` pairs, accumulated over calls). A non-numeric value raises
        TypeError.
        """
        for batch in _chunks(self._metric_entities(run_id, metrics, step), METRICS_PER_BATCH):
            self.client.log_batch(run_id, metrics=batch)

    def _metric_entities(self, run_id: str, metrics: Mapping, step: int = 0) -> list:
        """The finite metrics as MLflow entities; the non-finite ones are recorded in the
        run's ``skipped_nonfinite_metrics`` tag (sent here)."""
        from mlflow.entities import Metric

        stamp = int(time.time() * 1000)
        finite, skipped = [], {}
        for key, value in _flat_numbers(metrics).items():
            try:
                number = float(value)
            except (TypeError, ValueError):
                raise TypeError(f"metric {key!r} is not a number: {value!r}") from None
            if math.isfinite(number):
                finite.append(Metric(key, number, stamp, step))
            else:
                skipped[key] = str(number)
        if skipped:
            seen = self._skipped.setdefault(run_id, {})
            seen.update(skipped)
            listing = ", ".join(f"{k}={v}" for k, v in sorted(seen.items()))
            self.set_tags(run_id, {SKIPPED_METRICS_TAG: listing})
        return finite

    def _log_params_and_metrics(self, run_id: str, params: Mapping, metrics: Mapping) -> None:
        """Params and metrics in the fewest ``log_batch`` requests MLflow accepts (each holds
        at most 100 params and 1000 entities in all)."""
        from mlflow.entities import Param

        param_items = [Param(k, v) for k, v in flatten(params).items()]
        metric_items = self._metric_entities(run_id, metrics)
        param_batches = list(_chunks(param_items, PARAMS_TAGS_PER_BATCH)) or [[]]
        for batch in param_batches:
            room = METRICS_PER_BATCH - len(batch)
            take, metric_items = metric_items[:room], metric_items[room:]
            if batch or take:
                self.client.log_batch(run_id, params=batch, metrics=take)
        for batch in _chunks(metric_items, METRICS_PER_BATCH):
            self.client.log_batch(run_id, metrics=batch)

    def set_tags(self, run_id: str, tags: Mapping[str, Any]) -> None:
        """Set tags (values as text, ``gate`` normalised to pass/fail, None dropped)."""
        from mlflow.entities import RunTag

        items = [RunTag(k, v) for k, v in self._tag_texts(tags).items()]
        for batch in _chunks(items, PARAMS_TAGS_PER_BATCH):
            self.client.log_batch(run_id, tags=batch)

    def log_artifacts(
        self, run_id: str, paths: Sequence[Path], base_dir: Path | None = None
    ) -> None:
        """Upload files and directories to the run's artifact store.

        Without ``base_dir`` a file lands at the artifact root under its name and a directory
        as a folder of its name. With ``base_dir`` a path inside it keeps its relative
        location (``<base_dir>/plots/a.png`` -> ``plots/a.png``). A missing path raises
        FileNotFoundError.
        """
        base = Path(base_dir).resolve() if base_dir is not None else None
        for raw in paths:
            path = Path(raw).resolve()
            if not path.exists():
                raise FileNotFoundError(f"artifact {path} does not exist")
            if base is not None and path != base and path.is_relative_to(base):
                relative = path.relative_to(base)
                if path.is_dir():
                    target = relative.as_posix()
                else:
                    target = None if relative.parent == Path(".") else relative.parent.as_posix()
            else:
                target = path.name if path.is_dir() else None
            if path.is_dir():
                self.client.log_artifacts(run_id, str(path), artifact_path=target)
            else:
                self.client.log_artifact(run_id, str(path), artifact_path=target)

    def finish(
        self,
        run_id: str,
        status: str = "FINISHED",
        metrics: Mapping | None = None,
        artifacts: Sequence[Path] = (),
        tags: Mapping[str, Any] | None = None,
        base_dir: Path | None = None,
    ) -> None:
        """Log final ``metrics``, ``artifacts`` and ``tags`` and end the run with ``status``.

        ``status`` is FINISHED, FAILED or KILLED. If the final logging raises, the run ends
        FAILED (KILLED for KeyboardInterrupt) and the exception propagates.
        """
        status = status.upper()
        if status not in RUN_STATUSES:
            raise ValueError(f"status must be one of {RUN_STATUSES}, got {status!r}")
        try:
            self.log_metrics(run_id, metrics or {})
            self.set_tags(run_id, tags or {})
            self.log_artifacts(run_id, artifacts, base_dir=base_dir)
        except BaseException as exc:
            self._terminate_quietly(run_id, _status_for(exc))
            raise
        self._terminate(run_id, status)

    def status(self, run_id: str) -> str:
        """The run's status: RUNNING, FINISHED, FAILED, KILLED or SCHEDULED."""
        return self.client.get_run(run_id).info.status

    def children(self, parent_id: str) -> list:
        """All child runs of ``parent_id`` (``mlflow.entities.Run``), oldest first."""
        from mlflow.entities import ViewType

        experiment_id = self.client.get_run(parent_id).info.experiment_id
        runs, token = [], None
        while True:
            page = self.client.search_runs(
                [experiment_id],
                filter_string=f"tags.`mlflow.parentRunId` = '{parent_id}'",
                run_view_type=ViewType.ALL,
                max_results=1000,
                order_by=["attributes.start_time ASC"],
                page_token=token,
            )
            runs.extend(page)
            token = page.token
            if not token:
                return runs

    def close_abandoned_runs(self, announce: bool = True) -> int:
        """Mark KILLED every RUNNING run that a process of this host opened and that process
        no longer exists (tags :data:`HOST_TAG`, :data:`PID_TAG`, :data:`PID_START_TAG`);
        return how many. Runs of other hosts, and runs without these tags, are left alone.
        Prints one line to stderr when it closes any. Done once per process and store.
        """
        key = (self.store.tracking_uri, os.getpid())
        if key in _REAPED:
            return 0
        _REAPED.add(key)
        from mlflow.entities import ViewType

        host = socket_hostname()
        experiments = [e.experiment_id for e in self.client.search_experiments()]
        closed: dict[str, int] = {}
        for chunk in _chunks(experiments, 100):
            token = None
            while True:
                page = self.client.search_runs(
                    chunk,
                    filter_string=f"attributes.status = 'RUNNING' and tags.{HOST_TAG} = '{host}'",
                    run_view_type=ViewType.ALL,
                    max_results=1000,
                    page_token=token,
                )
                for run in page:
                    tags = run.data.tags
                    if process_alive(tags.get(PID_TAG), tags.get(PID_START_TAG)):
                        continue
                    self.client.set_terminated(run.info.run_id, "KILLED")
                    self.client.set_tag(
                        run.info.run_id, "killed_by", "abandoned: its process no longer exists"
                    )
                    closed[tags.get(PID_TAG, "?")] = closed.get(tags.get(PID_TAG, "?"), 0) + 1
                token = page.token
                if not token:
                    break
        if closed and announce:
            import sys

            n = sum(closed.values())
            pids = ", ".join(sorted(closed))
            print(
                f"note: marked {n} run(s) KILLED that were left RUNNING by process(es) {pids} "
                f"on {host}, which no longer exist",
                file=sys.stderr,
                flush=True,
            )
        return sum(closed.values())

    # -- internals

    def _tag_texts(self, tags: Mapping[str, Any] | None) -> dict[str, str]:
        out = {}
        for key, value in (tags or {}).items():
            if value is None:
                continue
            text = _gate_text(value) if key == "gate" else _scalar_text(value)
            out[key if key.startswith("mlflow.") else mlflow_key(key)] = _truncate(
                text, MAX_TAG_VALUE_LENGTH
            )
        return out

    def _with_params(self, run_id: str, params: Mapping | None) -> str:
        """Log ``params`` into the new run ``run_id``; end it (FAILED/KILLED) if that raises."""
        try:
            self.log_params(run_id, params or {})
        except BaseException as exc:
            self._terminate_quietly(run_id, _status_for(exc))
            raise
        return run_id

    def _create_child(self, parent_id: str, run_name: str, tags: Mapping[str, Any] | None) -> str:
        """A new child run of ``parent_id`` (tag ``mlflow.parentRunId``), in its experiment."""
        if not parent_id:
            raise ValueError(
                "a child run needs the parent run id (Tracker.start_parent, Tracker.parent_run "
                "or, in a multirun, multirun_parent_id())"
            )
        experiment_id = self._experiment_of(parent_id)
        return self._create(
            experiment_id, run_name, {**(tags or {}), "mlflow.parentRunId": parent_id}
        )

    def _experiment_of(self, run_id: str) -> str:
        """The experiment id of a run (cached: a parent's children all ask for it)."""
        cached = self._experiments.get(run_id)
        if cached is None:
            cached = self._experiments[run_id] = self.client.get_run(run_id).info.experiment_id
        return cached

    def _create(self, experiment_id: str, run_name: str, tags: Mapping[str, Any] | None) -> str:
        texts = {"git_commit": source_commit(self.root), **process_tags(), **self._tag_texts(tags)}
        texts.pop("mlflow.runName", None)
        run = self.client.create_run(experiment_id, tags=texts, run_name=run_name)
        return run.info.run_id

    def _terminate(self, run_id: str, status: str, only_if_running: bool = False) -> None:
        if only_if_running and self.status(run_id) != "RUNNING":
            return
        self.client.set_terminated(run_id, status)

    def _terminate_quietly(self, run_id: str, status: str, only_if_running: bool = False) -> None:
        """End a run on an error path without masking the original exception."""
        try:
            self._terminate(run_id, status, only_if_running)
        except Exception as exc:  # noqa: BLE001 - the original exception matters more
            warnings.warn(f"could not mark MLflow run {run_id} {status}: {exc}", stacklevel=3)


_REAPED: set[tuple[str, int]] = set()


def socket_hostname() -> str:
    import socket

    return socket.gethostname()


def _process_start(pid: int) -> str | None:
    """Start time of process ``pid`` in clock ticks since boot (Linux), else None."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    # the command name (field 2) may hold spaces and parentheses: split after its last ")"
    fields = stat.rsplit(")", 1)[-1].split()
    return fields[19] if len(fields) > 19 else None


def process_tags() -> dict[str, str]:
    """``host``, ``pid`` and (on Linux) ``pid_start`` of this process, as run tags."""
    tags = {HOST_TAG: socket_hostname(), PID_TAG: str(os.getpid())}
    start = _process_start(os.getpid())
    if start is not None:
        tags[PID_START_TAG] = start
    return tags


def process_alive(pid: str | None, start: str | None = None) -> bool:
    """Whether process ``pid`` of this host still runs (and, if ``start`` is given and
    known here, is the same process, not a later one that reused the id). Unknown -> True."""
    try:
        number = int(str(pid))
    except (TypeError, ValueError):
        return True  # no usable pid tag: leave the run alone
    if number <= 0:
        return True
    try:
        os.kill(number, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass  # exists, owned by someone else
    if start:
        now = _process_start(number)
        if now is not None and now != str(start):
            return False
    return True


# ------------------------------------------------------------------------ multirun glue


def current_parent_id(sweep_dir: Path) -> str | None:
    """The parent run id the sweep callback wrote for this multirun, or None.

    ``sweep_dir`` is ``HydraConfig.get().sweep.dir`` (relative paths are taken against the
    working directory, which Hydra 1.3 jobs do not change).
    """
    path = Path(sweep_dir).resolve() / PARENT_ID_FILE
    try:
        text = path.read_text().strip()
    except OSError:
        return None
    return text or None


def multirun_parent_id() -> str | None:
    """The sweep's parent run id when called inside a Hydra multirun job, else None."""
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode

    if not HydraConfig.initialized():
        return None
    hydra_cfg = HydraConfig.get()
    if hydra_cfg.mode != RunMode.MULTIRUN:
        return None
    return current_parent_id(Path(str(hydra_cfg.sweep.dir)))
