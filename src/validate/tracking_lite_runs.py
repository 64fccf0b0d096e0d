"""The runs of :mod:`validate.tracking_lite`: :class:`LiteTracker` writes them into an
existing SQLite store with :mod:`sqlite3` alone.

It makes the :class:`validate.tracking_runs.Tracker` calls a case's logging session makes
(:mod:`validate.tracking_session`), and borrows the Tracker's own logic where that does not
touch the store (tag texts, the creation tags, the non-finite metrics, ``finish``). Every
check MLflow's store applies to what the app logs is applied here too, with MLflow's limits:
key characters and length, value truncation (``MLFLOW_TRUNCATE_LONG_VALUES``), a param whose
value may not change, an active run and experiment. Each write is one transaction: a batch
of children is in the store complete and FINISHED, or not at all.
"""

from __future__ import annotations

import contextlib
import math
import os
import posixpath
import shutil
import sqlite3
import uuid
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from validate.tracking_abandoned import (
    _REAPED,
    ABANDONED,
    HOST_TAG,
    KILLED_BY_TAG,
    PID_START_TAG,
    PID_TAG,
    process_alive,
    report_closed,
    socket_hostname,
)
from validate.tracking_children import ChildRuns, _artifact_targets, copy_artifacts
from validate.tracking_flatten import flatten
from validate.tracking_lite import (
    MAX_PARAM_VALUE_LENGTH,
    MAX_TAG_VALUE_LENGTH,
    PARENT_TAG,
    RUN_NAME_TAG,
    USER_TAG,
    LiteError,
    _checked_key,
    _checked_value,
    _local_folder,
    _now_ms,
    _Transaction,
)
from validate.tracking_runs import ChildState, Tracker
from validate.tracking_sql import COLUMNS, MAX_BATCH
from validate.tracking_store import Store, project_root


class LiteTracker(ChildRuns):
    """The :class:`validate.tracking_runs.Tracker` calls a case makes, through :mod:`sqlite3`
    (module doc). Made by :func:`open_tracker`."""

    # the Tracker's own logic where it does not touch the store
    _tag_texts = Tracker._tag_texts
    _creation_tags = Tracker._creation_tags
    _finite_metrics = Tracker._finite_metrics
    finish = Tracker.finish
    _terminate_quietly = Tracker._terminate_quietly

    def __init__(
        self,
        store: Store,
        conn: sqlite3.Connection,
        experiment: str,
        experiment_id: int,
        location: str,
        root: Path | None = None,
    ):
        self.store = store
        self.root = Path(root) if root is not None else project_root()
        self.conn = conn
        self.experiment = experiment
        self.experiment_id = experiment_id
        self.location = location
        self.local_dir = _local_folder(location)
        self._skipped: dict[str, dict[str, str]] = {}
        self._artifact_dirs: dict[str, str] = {}  # run id -> its local artifact folder
        self._writer = False  # ChildRuns: this class writes the children itself
        self.fast_unavailable = None

    # -- what _Session asks of a tracker

    def experiment_id_of(self, experiment: str) -> str:
        if experiment != self.experiment:
            raise LiteError(f"this store was opened for experiment {self.experiment!r}")
        return str(self.experiment_id)

    def start_parent(
        self,
        experiment: str,
        run_name: str,
        tags: Mapping[str, Any] | None = None,
        params: Mapping | None = None,
    ) -> str:
        """A new RUNNING run with its creation tags and ``params``; returns its id."""
        self.experiment_id_of(experiment)
        self.close_abandoned_runs()
        run_id = uuid.uuid4().hex
        texts = self._creation_tags(tags)
        texts[RUN_NAME_TAG] = run_name
        rows = self._empty_rows()
        self._run_row(rows, run_id, run_name, texts, "RUNNING", _now_ms(), None)
        self._text_rows(rows, "params", run_id, flatten(params or {}), MAX_PARAM_VALUE_LENGTH)
        with self._transaction() as cur:
            self._check_experiment(cur)
            self._insert(cur, rows)
        return run_id

    def log_params(self, run_id: str, params: Mapping) -> None:
        """Params of an open run; a param logged before keeps its value (MLflow refuses a
        change)."""
        items = flatten(params or {})
        if not items:
            return
        rows = self._empty_rows()
        self._text_rows(rows, "params", run_id, items, MAX_PARAM_VALUE_LENGTH)
        with self._transaction(run_id) as cur:
            have = self._params_of(cur, run_id)
            new = []
            for row in rows["params"]:
                old = have.get(row[0])
                if old is None:
                    new.append(row)
                elif old != row[1]:
                    raise LiteError(
                        f"Changing param values is not allowed. Param with key={row[0]!r} was "
                        f"already logged with value={old!r} for run ID={run_id!r}. "
                        f"Attempted logging new value {row[1]!r}."
                    )
            cur.executemany("INSERT INTO params (key, value, run_uuid) VALUES (?, ?, ?)", new)

    def log_metrics(self, run_id: str, metrics: Mapping, step: int = 0) -> None:
        """Finite metrics at ``step``; the non-finite ones in ``skipped_nonfinite_metrics``."""
        finite = self._finite_metrics(run_id, metrics or {})
        if not finite:
            return
        stamp = _now_ms()
        rows = [(_checked_key(k, "metric"), v, stamp, step) for k, v in finite.items()]
        with self._transaction(run_id) as cur:
            self._metric_rows(cur, run_id, rows)

    def set_tags(self, run_id: str, tags: Mapping[str, Any]) -> None:
        """Tags as text (an existing tag is overwritten; ``mlflow.runName`` renames the run)."""
        texts = self._tag_texts(tags)
        if not texts:
            return
        rows = self._empty_rows()
        self._text_rows(rows, "tags", run_id, texts, MAX_TAG_VALUE_LENGTH)
        with self._transaction(run_id) as cur:
            self._upsert_tags(cur, rows["tags"])

    def delete_tag(self, run_id: str, key: str) -> None:
        with self._transaction(run_id) as cur:
            cur.execute("DELETE FROM tags WHERE run_uuid = ? AND key = ?", (run_id, key))

    def log_artifacts(
        self, run_id: str, paths: Sequence[Path], base_dir: Path | None = None
    ) -> None:
        """Copy files and folders where MLflow's local artifact repository puts them
        (:meth:`validate.tracking_runs.Tracker.log_artifacts` for the layout)."""
        targets = _artifact_targets(paths, base_dir)
        if targets:
            copy_artifacts(self._artifact_dir(run_id), targets)

    def status(self, run_id: str) -> str:
        row = self.conn.execute("SELECT status FROM runs WHERE run_uuid = ?", (run_id,)).fetchone()
        if row is None:
            raise LiteError(f"Run with id={run_id} not found")
        return row[0]

    def set_status(self, run_id: str, status: str) -> None:
        """The status alone (``update_run``: a reopened run's end time stays)."""
        with self._transaction(run_id) as cur:
            cur.execute("UPDATE runs SET status = ? WHERE run_uuid = ?", (status, run_id))

    def set_terminated(self, run_id: str, status: str) -> None:
        with self._transaction(run_id) as cur:
            cur.execute(
                "UPDATE runs SET status = ?, end_time = ? WHERE run_uuid = ?",
                (status, _now_ms(), run_id),
            )
        self._artifact_dirs.pop(run_id, None)

    def _terminate(self, run_id: str, status: str, only_if_running: bool = False) -> None:
        """:meth:`set_terminated` (``Tracker.finish`` ends a run through this)."""
        if only_if_running and self.status(run_id) != "RUNNING":
            return
        self.set_terminated(run_id, status)

    def latest_parent(self, experiment_id: str, key: str, value: str):
        """``(run_id, status, tags)`` of the latest active parent run (no
        ``mlflow.parentRunId``) of the experiment tagged ``key = value``, or None."""
        row = self.conn.execute(
            "SELECT r.run_uuid, r.status FROM runs r JOIN tags t ON t.run_uuid = r.run_uuid "
            "WHERE r.experiment_id = ? AND r.lifecycle_stage = 'active' AND t.key = ? "
            "AND t.value = ? AND NOT EXISTS (SELECT 1 FROM tags p WHERE p.run_uuid = "
            "r.run_uuid AND p.key = ?) ORDER BY r.start_time DESC, r.run_uuid LIMIT 1",
            (int(experiment_id), key, value, PARENT_TAG),
        ).fetchone()
        if row is None:
            return None
        return row[0], row[1], self._tags_of(self.conn, row[0])

    def run_contents(self, run_id: str, run=None) -> tuple[dict, dict, dict]:
        """``(params, metrics, tags)`` of a run, as MLflow's ``get_run`` gives them."""
        cur = self.conn
        metrics = dict(
            cur.execute("SELECT key, value FROM latest_metrics WHERE run_uuid = ?", (run_id,))
        )
        return self._params_of(cur, run_id), metrics, self._tags_of(cur, run_id)

    def child_states(self, parent_id: str) -> dict[str, ChildState]:
        """The active children of ``parent_id`` by run name (the oldest of a name)."""
        rows = self.conn.execute(
            "SELECT r.run_uuid, r.name, r.status, r.lifecycle_stage FROM runs r JOIN tags t "
            "ON t.run_uuid = r.run_uuid WHERE t.key = ? AND t.value = ? "
            "ORDER BY r.start_time, r.run_uuid",
            (PARENT_TAG, parent_id),
        ).fetchall()
        states: dict[str, ChildState] = {}
        for run_id, name, status, stage in rows:
            if stage == "active":
                states.setdefault(name, ChildState(run_id, status))
        return states

    def close_abandoned_runs(self, announce: bool = True) -> int:
        """As :func:`validate.tracking_abandoned.close_abandoned_runs`: RUNNING runs of this
        host whose process is gone end KILLED. Once per process and store."""
        key = (self.store.tracking_uri, os.getpid())
        if key in _REAPED:
            return 0
        _REAPED.add(key)
        host = socket_hostname()
        running = self.conn.execute(
            "SELECT r.run_uuid FROM runs r JOIN tags t ON t.run_uuid = r.run_uuid "
            "WHERE r.status = 'RUNNING' AND t.key = ? AND t.value = ?",
            (HOST_TAG, host),
        ).fetchall()
        closed: dict[str, int] = {}
        for (run_id,) in running:
            tags = self._tags_of(self.conn, run_id)
            if process_alive(tags.get(PID_TAG), tags.get(PID_START_TAG)):
                continue
            with self._transaction() as cur:
                # read again now that its process is known dead: it may have ended the run
                status = cur.execute(
                    "SELECT status, lifecycle_stage FROM runs WHERE run_uuid = ?", (run_id,)
                ).fetchone()
                if status is None or status[0] != "RUNNING" or status[1] != "active":
                    continue
                cur.execute(
                    "UPDATE runs SET status = 'KILLED', end_time = ? WHERE run_uuid = ?",
                    (_now_ms(), run_id),
                )
                self._upsert_tags(cur, [(KILLED_BY_TAG, ABANDONED, run_id)])
            pid = tags.get(PID_TAG, "?")
            closed[pid] = closed.get(pid, 0) + 1
        return report_closed(closed, host, announce)

    def release(self) -> None:
        """Close the connection (the last one folds the write-ahead log into the file)."""
        self.conn.close()

    # -- complete children

    def log_children(self, parent_id: str, children: Sequence[Mapping[str, Any]]) -> list[str]:
        """Complete FINISHED child runs of ``parent_id``; returns their ids, in order.

        Up to :data:`validate.tracking_sql.MAX_BATCH` children share a transaction, written
        after their artifacts are copied: all of them or none (a failure removes the copies
        of the children it stopped). A child MLflow would refuse (a missing artifact, a bad
        key) raises after the children before it are written."""
        if not parent_id:
            raise ValueError("a child run needs the parent run id")
        ids: list[str] = []
        batch: list[tuple] = []
        try:
            for child in children:
                batch.append(self._child_rows(parent_id, child))
                if len(batch) >= MAX_BATCH:
                    ids.extend(self._write_batch(batch))
                    batch = []
        finally:
            if batch:  # also those before a child that raised
                ids.extend(self._write_batch(batch))
        return ids

    def _child_rows(self, parent_id: str, child: Mapping[str, Any]) -> tuple:
        """``(run_id, rows, metric rows, artifacts)`` of one child, every check made."""
        payload = self._payload(parent_id, **child)
        run_id = uuid.uuid4().hex
        start = _now_ms()
        rows = self._empty_rows()
        self._text_rows(rows, "params", run_id, payload.params, MAX_PARAM_VALUE_LENGTH)
        if len({k for k, _, _ in rows["params"]}) != len(rows["params"]):
            raise LiteError("Duplicate parameter keys have been submitted")
        metrics = [
            (_checked_key(k, "metric"), v, start, 0, run_id) for k, v in payload.metrics.items()
        ]
        self._run_row(rows, run_id, payload.run_name, payload.tags, "FINISHED", start, start)
        return run_id, rows, metrics, payload.artifacts

    def _write_batch(self, batch: list[tuple]) -> list[str]:
        folders = []
        try:
            for run_id, _rows, _, artifacts in batch:
                if artifacts:
                    folder = os.path.join(self.local_dir, run_id)
                    folders.append((run_id, folder))
                    copy_artifacts(os.path.join(folder, "artifacts"), artifacts)
            end = _now_ms()
            merged = self._empty_rows()
            metrics: list[tuple] = []
            for _, rows, child_metrics, _ in batch:
                row = list(rows["runs"][0])
                row[8] = max(end, row[7])  # end_time: once the files are in place
                merged["runs"].append(tuple(row))
                merged["tags"].extend(rows["tags"])
                merged["params"].extend(rows["params"])
                metrics.extend(child_metrics)
            for _, value, *_ in metrics:
                if not math.isfinite(value):
                    raise LiteError("a metric is not finite")
            with self._transaction() as cur:
                self._check_experiment(cur)
                self._insert(cur, merged)
                for table in ("metrics", "latest_metrics"):
                    cur.executemany(
                        f"INSERT INTO {table} (key, value, timestamp, step, is_nan, run_uuid) "
                        "VALUES (?, ?, ?, ?, 0, ?)",
                        metrics,
                    )
        except BaseException:
            for run_id, folder in folders:
                if not self._exists(run_id):
                    shutil.rmtree(folder, ignore_errors=True)
            raise
        return [run_id for run_id, *_ in batch]

    def _exists(self, run_id: str) -> bool:
        try:
            return (
                self.conn.execute("SELECT 1 FROM runs WHERE run_uuid = ?", (run_id,)).fetchone()
                is not None
            )
        except sqlite3.Error:
            return True  # unknown: keep the files

    # -- rows

    @staticmethod
    def _empty_rows() -> dict[str, list[tuple]]:
        return {"runs": [], "tags": [], "params": []}

    def _run_row(self, rows, run_id, run_name, tags, status, start, end) -> None:
        if not run_name:
            raise ValueError("a run needs a name")
        self._text_rows(rows, "tags", run_id, tags, MAX_TAG_VALUE_LENGTH)
        artifact_uri = posixpath.join(self.location, run_id, "artifacts")
        self._artifact_dirs[run_id] = os.path.join(self.local_dir, run_id, "artifacts")
        rows["runs"].append(
            (
                run_id,
                run_name,
                "UNKNOWN",
                "",
                "",
                tags.get(USER_TAG, "unknown"),
                status,
                start,
                end,
                None,
                "",
                "active",
                artifact_uri,
                self.experiment_id,
            )
        )

    @staticmethod
    def _text_rows(rows, table: str, run_id: str, items: Mapping[str, str], limit: int) -> None:
        what = "param" if table == "params" else "tag"
        for key, value in items.items():
            rows[table].append(
                (_checked_key(key, what), _checked_value(str(value), limit, what), run_id)
            )

    @staticmethod
    def _insert(cur, rows) -> None:
        cur.executemany(
            f"INSERT INTO runs ({', '.join(COLUMNS['runs'])}) VALUES ({', '.join('?' * 14)})",
            rows["runs"],
        )
        cur.executemany("INSERT INTO tags (key, value, run_uuid) VALUES (?, ?, ?)", rows["tags"])
        cur.executemany(
            "INSERT INTO params (key, value, run_uuid) VALUES (?, ?, ?)", rows["params"]
        )

    @staticmethod
    def _upsert_tags(cur, tags: list[tuple]) -> None:
        for key, value, run_id in tags:
            cur.execute(
                "INSERT INTO tags (key, value, run_uuid) VALUES (?, ?, ?) "
                "ON CONFLICT (key, run_uuid) DO UPDATE SET value = excluded.value",
                (key, value, run_id),
            )
            if key == RUN_NAME_TAG:
                cur.execute("UPDATE runs SET name = ? WHERE run_uuid = ?", (value, run_id))

    @staticmethod
    def _metric_rows(cur, run_id: str, rows: list[tuple]) -> None:
        """History rows and latest values (MLflow's rule: the greatest (step, timestamp,
        value) is the latest). A finite value is stored as it is, ``is_nan`` 0."""
        for key, value, stamp, step in rows:
            if not math.isfinite(value):
                raise LiteError(f"metric {key!r} is not finite")
            cur.execute(
                "INSERT OR IGNORE INTO metrics (key, value, timestamp, step, is_nan, run_uuid) "
                "VALUES (?, ?, ?, ?, 0, ?)",
                (key, value, stamp, step, run_id),
            )
            cur.execute(
                "INSERT INTO latest_metrics (key, value, timestamp, step, is_nan, run_uuid) "
                "VALUES (?, ?, ?, ?, 0, ?) ON CONFLICT (key, run_uuid) DO UPDATE SET "
                "value = excluded.value, timestamp = excluded.timestamp, step = excluded.step, "
                "is_nan = 0 WHERE (excluded.step, excluded.timestamp, excluded.value) > "
                "(latest_metrics.step, latest_metrics.timestamp, latest_metrics.value)",
                (key, value, stamp, step, run_id),
            )

    @staticmethod
    def _params_of(cur, run_id: str) -> dict[str, str]:
        return dict(cur.execute("SELECT key, value FROM params WHERE run_uuid = ?", (run_id,)))

    @staticmethod
    def _tags_of(cur, run_id: str) -> dict[str, str]:
        return dict(cur.execute("SELECT key, value FROM tags WHERE run_uuid = ?", (run_id,)))

    # -- checks MLflow's store makes

    def _check_experiment(self, cur) -> None:
        row = cur.execute(
            "SELECT lifecycle_stage FROM experiments WHERE experiment_id = ?",
            (self.experiment_id,),
        ).fetchone()
        if row is None or row[0] != "active":
            raise LiteError(
                f"The experiment {self.experiment_id} must be in the 'active' state. "
                f"Current state is {row[0] if row else 'missing'}."
            )

    @staticmethod
    def _check_active(cur, run_id: str) -> None:
        row = cur.execute(
            "SELECT lifecycle_stage FROM runs WHERE run_uuid = ?", (run_id,)
        ).fetchone()
        if row is None:
            raise LiteError(f"Run with id={run_id} not found")
        if row[0] != "active":
            raise LiteError(f"The run {run_id} must be in the 'active' state.")

    # -- transactions and files

    @contextlib.contextmanager
    def _transaction(self, active_run: str | None = None):
        """One write transaction (:class:`_Transaction`); with ``active_run``, that run must
        exist and be active first, as MLflow's store checks before every change to a run."""
        with _Transaction(self.conn) as cur:
            if active_run is not None:
                self._check_active(cur, active_run)
            yield cur

    def _artifact_dir(self, run_id: str) -> str:
        folder = self._artifact_dirs.get(run_id)
        if folder is None:
            row = self.conn.execute(
                "SELECT artifact_uri FROM runs WHERE run_uuid = ?", (run_id,)
            ).fetchone()
            if row is None:
                raise LiteError(f"Run with id={run_id} not found")
            folder = _local_folder(row[0])
            if folder is None:
                raise LiteError(f"run {run_id} keeps its artifacts at {row[0]}, not locally")
            self._artifact_dirs[run_id] = folder
        return folder
