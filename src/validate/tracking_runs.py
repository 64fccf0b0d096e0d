"""Run lifecycle: :class:`Tracker` opens, logs into and ends runs through ``MlflowClient``.

Runs: one experiment per case; a parent run per case invocation or multirun sweep; a child
run per simulation, tagged ``mlflow.parentRunId``. :class:`Tracker` works through
``MlflowClient`` with explicit run ids and never through ``mlflow.start_run``'s process-global
active run, so parallel jobs and nested runs cannot collide. Every run it opens ends
FINISHED, FAILED (an exception) or KILLED (an interrupt): none is left RUNNING.

Metric values that are not finite (NaN, Inf) are not sent; their keys and values are recorded
in the run's ``skipped_nonfinite_metrics`` tag instead.

Complete child runs (:meth:`Tracker.log_child`, :meth:`Tracker.log_children`, from
:class:`validate.tracking_children.ChildRuns`) are written straight into a SQL store's tables,
several per transaction, by :mod:`validate.tracking_sql` where it fits; they look the same to
MLflow as children logged through the client API (:meth:`Tracker._log_child_api`), which logs
them everywhere else.
"""

from __future__ import annotations

import contextlib
import subprocess
import time
import warnings
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from validate.keys import mlflow_key
from validate.tracking_abandoned import close_abandoned_runs, process_tags
from validate.tracking_children import (
    SKIPPED_METRICS_TAG,
    ChildRuns,
    _artifact_targets,
    _skipped_text,
    _split_metrics,
)
from validate.tracking_flatten import (
    MAX_TAG_VALUE_LENGTH,
    _gate_text,
    _scalar_text,
    _truncate,
    flatten,
)
from validate.tracking_store import (
    Store,
    _client,
    ensure_store,
    prepare,
    project_root,
    resolve_store,
)

#: Entities per ``log_batch`` request (``MAX_PARAMS_TAGS_PER_BATCH``, ``MAX_METRICS_PER_BATCH``).
PARAMS_TAGS_PER_BATCH = 100
METRICS_PER_BATCH = 1000

RUN_STATUSES = ("FINISHED", "FAILED", "KILLED")


@dataclass(frozen=True)
class ChildState:
    """A child run a reopened parent holds: its id and status, and the whole run where it
    was loaded anyway (else fetched when needed: only an unfinished child needs more)."""

    run_id: str
    status: str
    run: Any = None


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


class Tracker(ChildRuns):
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
        #: run id -> artifact repository of a run this tracker created and has not ended
        self._artifact_repos: dict[str, Any] = {}
        #: the SQL writer of complete children (None: not opened yet; False: not used)
        self._writer: Any = None
        #: why the SQL writer is not used (None while it is, or before it is tried)
        self.fast_unavailable: str | None = None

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

    def _log_child_api(
        self,
        parent_id: str,
        run_name: str,
        params: Mapping | None = None,
        metrics: Mapping | None = None,
        artifacts: Sequence[Path] = (),
        tags: Mapping[str, Any] | None = None,
        base_dir: Path | None = None,
    ) -> str:
        """One child through the client API: ``create_run`` with its tags, ``log_batch``
        of params and metrics (one request for up to 100 params), the artifact uploads,
        ``set_terminated``. If anything raises, the run ends FAILED (KILLED for
        KeyboardInterrupt) and the exception propagates."""
        run_id = self._create_child(parent_id, run_name, tags)
        try:
            self._log_params_and_metrics(run_id, params or {}, metrics or {})
            self.log_artifacts(run_id, artifacts, base_dir=base_dir)
        except BaseException as exc:
            self._terminate_quietly(run_id, _status_for(exc))
            raise
        self._terminate(run_id, "FINISHED")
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
        finite = self._finite_metrics(run_id, metrics)
        return [Metric(key, number, stamp, step) for key, number in finite.items()]

    def _finite_metrics(self, run_id: str, metrics: Mapping) -> dict[str, float]:
        """The finite metrics by flat key; the non-finite ones are added to the run's
        ``skipped_nonfinite_metrics`` tag (sent here, accumulated over calls)."""
        finite, skipped = _split_metrics(metrics)
        if skipped:
            seen = self._skipped.setdefault(run_id, {})
            seen.update(skipped)
            self.set_tags(run_id, {SKIPPED_METRICS_TAG: _skipped_text(seen)})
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
        for path, target, is_dir in _artifact_targets(paths, base_dir):
            repo = self._artifact_repos.get(run_id)
            if repo is None:  # a run this tracker did not open: the client looks it up
                if is_dir:
                    self.client.log_artifacts(run_id, str(path), artifact_path=target)
                else:
                    self.client.log_artifact(run_id, str(path), artifact_path=target)
            elif is_dir:
                repo.log_artifacts(str(path), target)
            else:
                repo.log_artifact(str(path), target)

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

    def child_states(self, parent_id: str) -> dict[str, ChildState]:
        """The active children of ``parent_id`` by run name (the oldest of a name):
        :class:`ChildState`, read straight from a SQL store's tables where the child writer
        can (:meth:`validate.tracking_sql.SqlChildWriter.children_of`), else through
        :meth:`children`."""
        writer = self._fast_writer()
        states: dict[str, ChildState] = {}
        if writer is not None:
            try:
                rows = writer.children_of(parent_id)
            except Exception:  # noqa: BLE001 - the client API answers as it always did
                rows = None
            if rows is not None:
                for run_id, name, status, stage in rows:
                    if stage == "active":
                        states.setdefault(name, ChildState(run_id, status))
                return states
        for child in self.children(parent_id):
            if child.info.lifecycle_stage == "active":
                states.setdefault(
                    child.info.run_name, ChildState(child.info.run_id, child.info.status, child)
                )
        return states

    # -- what a case's logging session asks (validate.tracking_session; the same calls are
    # made of validate.tracking_lite_runs.LiteTracker)

    def experiment_id_of(self, experiment: str) -> str:
        """The experiment's id, the store and the experiment created if missing."""
        return prepare(self.store, experiment)

    def latest_parent(self, experiment_id: str, key: str, value: str):
        """``(run_id, status, tags)`` of the latest active parent run (no
        ``mlflow.parentRunId``) of the experiment tagged ``key = value``, or None."""
        from mlflow.entities import ViewType

        found = self.client.search_runs(
            [experiment_id],
            filter_string=f"tags.{key} = '{value}'",
            run_view_type=ViewType.ACTIVE_ONLY,
            order_by=["attributes.start_time DESC"],
            max_results=20,
        )
        parents = [r for r in found if "mlflow.parentRunId" not in r.data.tags]
        if not parents:
            return None
        return parents[0].info.run_id, parents[0].info.status, dict(parents[0].data.tags)

    def set_status(self, run_id: str, status: str) -> None:
        """The status alone (a reopened run's end time stays)."""
        self.client.update_run(run_id, status=status)

    def set_terminated(self, run_id: str, status: str) -> None:
        self.client.set_terminated(run_id, status)

    def delete_tag(self, run_id: str, key: str) -> None:
        self.client.delete_tag(run_id, key)

    def run_contents(self, run_id: str, run=None) -> tuple[dict, dict, dict]:
        """``(params, metrics, tags)`` of a run (of ``run``, an ``mlflow.entities.Run``,
        where it is loaded already)."""
        run = run if run is not None else self.client.get_run(run_id)
        return dict(run.data.params), dict(run.data.metrics), dict(run.data.tags)

    def release(self) -> None:
        """Close the store's connections (:func:`validate.tracking_store.release_store`)."""
        from validate.tracking_store import release_store

        release_store(self.store)

    def close_abandoned_runs(self, announce: bool = True) -> int:
        """Mark KILLED the RUNNING runs of this host whose process no longer exists
        (:func:`validate.tracking_abandoned.close_abandoned_runs`); return how many."""
        return close_abandoned_runs(self.client, self.store.tracking_uri, announce)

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

    def _creation_tags(self, tags: Mapping[str, Any] | None) -> dict[str, str]:
        """The tags a new run is created with: ``git_commit``, the process tags, ``tags``
        (``mlflow.runName`` left to the run name)."""
        texts = {"git_commit": source_commit(self.root), **process_tags(), **self._tag_texts(tags)}
        texts.pop("mlflow.runName", None)
        return texts

    def _create(self, experiment_id: str, run_name: str, tags: Mapping[str, Any] | None) -> str:
        texts = self._creation_tags(tags)
        run = self.client.create_run(experiment_id, tags=texts, run_name=run_name)
        self._remember_artifact_repo(run.info.run_id, run.info.artifact_uri)
        return run.info.run_id

    def _remember_artifact_repo(self, run_id: str, artifact_uri: str) -> None:
        """The artifact repository of a new run, from ``create_run``'s answer: what
        ``MlflowClient.log_artifact`` would resolve with a ``get_run`` request per run."""
        from mlflow.store.artifact.artifact_repository_registry import get_artifact_repository
        from mlflow.utils.uri import (
            add_databricks_profile_info_to_artifact_uri,
        )

        uri = add_databricks_profile_info_to_artifact_uri(artifact_uri, self.store.tracking_uri)
        self._artifact_repos[run_id] = get_artifact_repository(
            uri, tracking_uri=self.store.tracking_uri
        )

    def _terminate(self, run_id: str, status: str, only_if_running: bool = False) -> None:
        if only_if_running and self.status(run_id) != "RUNNING":
            return
        self._artifact_repos.pop(run_id, None)
        self.client.set_terminated(run_id, status)

    def _terminate_quietly(self, run_id: str, status: str, only_if_running: bool = False) -> None:
        """End a run on an error path without masking the original exception."""
        try:
            self._terminate(run_id, status, only_if_running)
        except Exception as exc:  # noqa: BLE001 - the original exception matters more
            warnings.warn(f"could not mark MLflow run {run_id} {status}: {exc}", stacklevel=3)
