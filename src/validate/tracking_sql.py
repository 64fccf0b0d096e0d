"""Complete child runs written straight into a SQL tracking store, several per transaction.

Logging a child through ``MlflowClient`` costs four or more requests (``create_run``,
``log_batch`` per 100 params, an upload per artifact, ``set_terminated``); against MLflow's
``SqlAlchemyStore`` each is an ORM session of its own that reads the run back, checks it and
flushes one object per param, metric and latest-metric row: about 55 ms of CPU per child of
the parametric case, nine commits. :class:`SqlChildWriter` writes the same rows with
SQLAlchemy Core ``INSERT``s into MLflow's own tables (``runs``, ``tags``, ``params``,
``metrics``, ``latest_metrics``, through the ORM models' table definitions in
``mlflow.store.tracking.dbmodels.models`` and the store's own session, engine and pragmas), a
batch of children in one transaction, and copies their artifacts into the runs' artifact
folders beforehand. What MLflow's client reads back is the same as for a child logged
through the API: run name, tags (``mlflow.parentRunId``, ``mlflow.runName``, the app's tags),
user ``unknown`` and source type ``UNKNOWN`` as ``create_run`` gives, params, metrics with
their latest values and one-point history, artifacts, status FINISHED with start and end
times, lifecycle ``active`` (``tests/validate/test_tracking_sql.py`` compares the two field by
field).

All or nothing: a child is written FINISHED in a single transaction with every row, after its
artifacts are in place, so a SIGKILL leaves either the complete child or no row at all (at
worst an artifact folder that no run names); never a FINISHED child with missing rows.

Used only where it is known to fit (:func:`open_writer`): an MLflow release in
:data:`SUPPORTED_MLFLOW`, MLflow's ``SqlAlchemyStore`` itself (not a subclass) on a dialect of
:data:`DIALECTS`, and tables whose columns are what the writer fills (the database's columns
are read once and compared). Anything else, and any exception before a transaction commits,
sends the children through the client API instead (:class:`validate.tracking_runs.Tracker`
does that), so the fast path can make logging cheaper but never different.
"""

from __future__ import annotations

import os
import shutil
import time
import uuid
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from validate.tracking_children import copy_artifacts

#: MLflow releases the writer is used with: [first, last) as (major, minor); 3.x is the
#: schema it was written against (checked with 3.18), and the columns are checked as well.
SUPPORTED_MLFLOW = ((3, 0), (4, 0))
#: SQLAlchemy dialects the writer is used with (the ones its tests run on).
DIALECTS = ("sqlite", "postgresql")
#: Children per transaction at most: keeps each write lock short when several processes log
#: into one SQLite store (about 2 ms of inserts per child of the parametric case).
MAX_BATCH = 32

#: Columns the writer fills, per table (the rest must be nullable or have a default).
COLUMNS = {
    "runs": (
        "run_uuid",
        "name",
        "source_type",
        "source_name",
        "entry_point_name",
        "user_id",
        "status",
        "start_time",
        "end_time",
        "deleted_time",
        "source_version",
        "lifecycle_stage",
        "artifact_uri",
        "experiment_id",
    ),
    "tags": ("key", "value", "run_uuid"),
    "params": ("key", "value", "run_uuid"),
    "metrics": ("key", "value", "timestamp", "step", "is_nan", "run_uuid"),
    "latest_metrics": ("key", "value", "timestamp", "step", "is_nan", "run_uuid"),
}


class Unsupported(RuntimeError):
    """The store, the MLflow release or the schema is not one the writer is used with."""


class WriteFailed(RuntimeError):
    """A batch could not be written; ``written`` names its runs that are in the store all
    the same (a commit that raised after it reached the database), ``cause`` the error."""

    def __init__(self, cause: BaseException, written: list[str]):
        super().__init__(f"{type(cause).__name__}: {cause}")
        self.cause, self.written = cause, written


@dataclass
class ChildPayload:
    """One complete child run, as the client API would log it.

    ``tags`` are the final tag texts (``mlflow.parentRunId``, ``mlflow.runName`` included),
    ``params`` the flattened params, ``metrics`` the finite metric values, ``artifacts``
    ``(path, artifact_path, is_dir)`` as ``log_artifact``/``log_artifacts`` take them.
    """

    run_name: str
    tags: dict[str, str]
    params: dict[str, str]
    metrics: dict[str, float]
    artifacts: list[tuple[Path, str | None, bool]] = field(default_factory=list)


@dataclass
class _Experiment:
    experiment_id: str
    artifact_location: str
    local_dir: str | None  # the location as a local folder, if it is one


def mlflow_version() -> tuple[int, int]:
    import mlflow

    parts = mlflow.__version__.split(".")
    return int(parts[0]), int("".join(ch for ch in parts[1] if ch.isdigit()) or 0)


def open_writer(client) -> SqlChildWriter:
    """The writer for ``client``'s store; :class:`Unsupported` (with the reason) if the store
    is not one it is used with. Reads the database's columns once."""
    low, high = SUPPORTED_MLFLOW
    version = mlflow_version()
    if not low <= version < high:
        raise Unsupported(f"MLflow {version[0]}.{version[1]} is outside {low}..{high}")
    from mlflow.store.tracking.sqlalchemy_store import SqlAlchemyStore

    store = getattr(getattr(client, "_tracking_client", None), "store", None)
    if type(store) is not SqlAlchemyStore:
        raise Unsupported(f"the store is {type(store).__name__}, not MLflow's SqlAlchemyStore")
    dialect = store.engine.dialect.name
    if dialect not in DIALECTS:
        raise Unsupported(f"dialect {dialect} is not one of {DIALECTS}")
    return SqlChildWriter(store)


def _check_tables(store) -> dict:
    """The ORM models' tables, checked against :data:`COLUMNS` and the live database."""
    import sqlalchemy
    from mlflow.store.tracking.dbmodels import models

    tables = {
        "runs": models.SqlRun.__table__,
        "tags": models.SqlTag.__table__,
        "params": models.SqlParam.__table__,
        "metrics": models.SqlMetric.__table__,
        "latest_metrics": models.SqlLatestMetric.__table__,
    }
    inspector = sqlalchemy.inspect(store.engine)
    for name, table in tables.items():
        if table.name != name:
            raise Unsupported(f"the ORM model of {name} maps table {table.name}")
        filled = set(COLUMNS[name])
        model = {c.name: c for c in table.columns}
        if not filled <= set(model):
            raise Unsupported(f"table {name} lacks {sorted(filled - set(model))} in the models")
        live = {c["name"]: c for c in inspector.get_columns(name)}
        if set(live) != set(model):
            raise Unsupported(
                f"table {name}: the database's columns {sorted(live)} differ from MLflow's "
                f"models {sorted(model)}"
            )
        for column in set(live) - filled:
            if not live[column].get("nullable", False) and live[column].get("default") is None:
                raise Unsupported(f"table {name} has a required column {column} left unfilled")
    return tables


class SqlChildWriter:
    """Writes complete child runs through a ``SqlAlchemyStore``'s session (module doc)."""

    def __init__(self, store):
        from mlflow.store.artifact.local_artifact_repo import LocalArtifactRepository
        from mlflow.utils import validation
        from mlflow.utils.uri import append_to_uri_path

        self.store = store
        self.tables = _check_tables(store)
        self._local_repo = LocalArtifactRepository
        self._append = append_to_uri_path
        self._validation = validation
        self._max_param = validation.MAX_PARAM_VAL_LENGTH
        self._max_tag = validation.MAX_TAG_VAL_LENGTH
        #: keys MLflow's validation accepted already: a key's checks depend on it alone
        self._keys: dict[str, set[str]] = {"param": set(), "tag": set(), "metric": set()}
        self._experiments: dict[str, _Experiment] = {}

    # -- the experiment of a batch

    def experiment(self, experiment_id: str) -> _Experiment:
        cached = self._experiments.get(experiment_id)
        if cached is None:
            from mlflow.store.artifact.artifact_repository_registry import (
                get_artifact_repository,
            )

            location = self.store.get_experiment(experiment_id).artifact_location
            repo = get_artifact_repository(location)
            local = repo.artifact_dir if isinstance(repo, self._local_repo) else None
            cached = self._experiments[experiment_id] = _Experiment(experiment_id, location, local)
        return cached

    # -- writing

    def write(self, experiment_id: str, children: Sequence[ChildPayload]) -> list[str]:
        """Write ``children`` as FINISHED runs of ``experiment_id`` in one transaction; return
        their run ids.

        Raises :class:`WriteFailed` (naming the runs that are in the store nonetheless, none
        unless the commit itself failed after writing) if anything fails; the artifact
        folders copied for the runs that were not written are removed again.
        """
        rows: dict[str, list[dict]] = {name: [] for name in COLUMNS}
        run_ids: list[str] = []
        folders: list[str | None] = []
        committing = False
        try:
            experiment = self.experiment(experiment_id)
            for child in children:
                run_id = uuid.uuid4().hex
                run_ids.append(run_id)
                local = experiment.local_dir
                # known before the first file is copied, so that a failure removes it all
                folders.append(os.path.join(local, run_id) if local and child.artifacts else None)
                self._rows(experiment, run_id, child, rows)
            committing = True
            self._commit(experiment_id, rows)
        except Exception as exc:
            written: set[str] = set()
            if committing:
                try:
                    written = self.existing(run_ids)
                except Exception:  # noqa: BLE001 - unknown: keep every file, report the cause
                    raise exc from None
            self._remove([f for r, f in zip(run_ids, folders, strict=True) if r not in written])
            raise WriteFailed(exc, [r for r in run_ids if r in written]) from exc
        except BaseException:  # an interrupt: the transaction is rolled back
            if not committing:
                self._remove(folders)
            raise
        return run_ids

    def _checked(self, child: ChildPayload, stamp: int) -> tuple[list, list]:
        """The child's params and tags as ``(key, value)`` after MLflow's own checks and
        truncation (``mlflow.utils.validation``, as ``log_batch`` applies them), and its
        metrics checked. A key that passed once is not checked again (its checks depend on
        the key alone); a value is checked for its length, as MLflow does."""
        v = self._validation
        seen = self._keys
        params = self._checked_texts(
            child.params, seen["param"], self._max_param, v._validate_param
        )
        tags = self._checked_texts(child.tags, seen["tag"], self._max_tag, v._validate_tag)
        for key, value in child.metrics.items():
            if type(value) is not float:  # noqa: E721 - exactly what the check was for
                raise TypeError(f"metric {key!r} is not a float: {value!r}")
            if key not in seen["metric"]:
                v._validate_metric(key, value, stamp, 0)
                seen["metric"].add(key)
        if len({k for k, _ in params}) != len(params):
            v._validate_param_keys_unique([v.Param(k, x) for k, x in params])
        return params, tags

    @staticmethod
    def _checked_texts(items: Mapping, seen: set, max_len: int, validate) -> list:
        """``(key, value)`` of params or tags through MLflow's ``validate`` (key and value
        checks, value truncation), skipped for a key already passed with a value short
        enough."""
        out = []
        for key, value in items.items():
            if key not in seen or len(value) > max_len:
                checked = validate(key, value)
                key, value = checked.key, checked.value
                seen.add(key)
            out.append((key, value))
        return out

    @staticmethod
    def _remove(folders) -> None:
        for folder in folders:
            if folder is not None:
                shutil.rmtree(folder, ignore_errors=True)

    def _rows(self, experiment: _Experiment, run_id: str, child: ChildPayload, rows: dict) -> None:
        """Copy the child's artifacts and add its rows to ``rows``."""
        start = int(time.time() * 1000)
        params, tags = self._checked(child, start)
        if not child.run_name:
            raise ValueError("a child run needs a name")
        artifact_uri = self._append(experiment.artifact_location, run_id, "artifacts")
        self._copy_artifacts(experiment, run_id, artifact_uri, child)
        end = max(int(time.time() * 1000), start)
        rows["runs"].append(
            {
                "run_uuid": run_id,
                "name": child.run_name,
                "source_type": "UNKNOWN",
                "source_name": "",
                "entry_point_name": "",
                "user_id": child.tags.get("mlflow.user", "unknown"),
                "status": "FINISHED",
                "start_time": start,
                "end_time": end,
                "deleted_time": None,
                "source_version": "",
                "lifecycle_stage": "active",
                "artifact_uri": artifact_uri,
                "experiment_id": int(experiment.experiment_id),
            }
        )
        rows["tags"].extend({"key": k, "value": v, "run_uuid": run_id} for k, v in tags)
        rows["params"].extend({"key": k, "value": v, "run_uuid": run_id} for k, v in params)
        sanitize = self.store.sanitize_metric_value
        for key, number in child.metrics.items():
            is_nan, value = sanitize(number)
            row = {
                "key": key,
                "value": value,
                "timestamp": start,
                "step": 0,
                "is_nan": is_nan,
                "run_uuid": run_id,
            }
            rows["metrics"].append(row)
            rows["latest_metrics"].append(row)

    def _commit(self, experiment_id: str, rows: dict[str, list[dict]]) -> None:
        import sqlalchemy
        from mlflow.exceptions import MlflowException

        with self.store.ManagedSessionMaker(read_only=False) as session:
            stage = session.execute(
                sqlalchemy.text(
                    "SELECT lifecycle_stage FROM experiments WHERE experiment_id = :id"
                ),
                {"id": int(experiment_id)},
            ).scalar()
            if stage != "active":
                raise MlflowException(
                    f"The experiment {experiment_id} must be in the 'active' state. "
                    f"Current state is {stage}."
                )
            for name in COLUMNS:  # runs first: the other tables refer to them
                if rows[name]:
                    session.execute(sqlalchemy.insert(self.tables[name]), rows[name])

    def children_of(self, parent_id: str) -> list[tuple[str, str, str, str]]:
        """``(run_id, run name, status, lifecycle stage)`` of every child run of
        ``parent_id``, oldest first: what a resumed case needs to know of the children it
        holds, read from two columns instead of loading every run with its params,
        metrics and tags (5 s of CPU for 500 children through ``search_runs``)."""
        import sqlalchemy

        runs, tags = self.tables["runs"], self.tables["tags"]
        query = (
            sqlalchemy.select(runs.c.run_uuid, runs.c.name, runs.c.status, runs.c.lifecycle_stage)
            .join(tags, tags.c.run_uuid == runs.c.run_uuid)
            .where(tags.c.key == "mlflow.parentRunId", tags.c.value == parent_id)
            .order_by(runs.c.start_time, runs.c.run_uuid)
        )
        with self.store.ManagedSessionMaker() as session:
            return [tuple(row) for row in session.execute(query)]

    def existing(self, run_ids: Sequence[str]) -> set[str]:
        """Which of ``run_ids`` are in the store (after a commit that raised)."""
        import sqlalchemy

        table = self.tables["runs"]
        with self.store.ManagedSessionMaker() as session:
            found = session.execute(
                sqlalchemy.select(table.c.run_uuid).where(table.c.run_uuid.in_(list(run_ids)))
            )
            return {r[0] for r in found}

    def _copy_artifacts(
        self, experiment: _Experiment, run_id: str, artifact_uri: str, child: ChildPayload
    ) -> None:
        """Copy the child's artifacts where ``log_artifact(s)`` would put them (the run's
        folder ``<experiment location>/<run id>/artifacts``)."""
        if not child.artifacts:
            return
        if experiment.local_dir is None:  # e.g. an object store: MLflow's repository does it
            from mlflow.store.artifact.artifact_repository_registry import (
                get_artifact_repository,
            )

            repo = get_artifact_repository(artifact_uri)
            for path, target, is_dir in child.artifacts:
                if is_dir:
                    repo.log_artifacts(str(path), target)
                else:
                    repo.log_artifact(str(path), target)
            return
        copy_artifacts(os.path.join(experiment.local_dir, run_id, "artifacts"), child.artifacts)
