"""A case's parent run and its children as one logging session, resumable after an interrupt.

:class:`_Session` applies the messages of :class:`validate.tracking_worker.BackgroundTracker`
(``start_parent``, ``log_parent``, ``log_child``/``log_children``, ``finish``) through a
:class:`validate.tracking.Tracker`, in the worker process or, where none can be started, in
the app's. After a failure it logs nothing more, remembers the error for ``finish`` and ends
the parent FAILED.

Resuming: a parent started with a ``resume_key`` (a case's hash of its config and the code
version, :func:`validate.cases.runner.case_key`) carries it as the tag ``case_key``. When the
latest parent run with that key ended KILLED or FAILED (an interrupted invocation of the same
case), the next invocation reopens it instead of opening a new one: it is set RUNNING again
under the new process's tags, a child it already holds FINISHED is not logged again, and a
child left unfinished is completed (its missing params and metrics, its artifacts, FINISHED).
So an interrupted case started again ends with one parent whose children are every
simulation once, as an uninterrupted run's, and logs only what the interruption left out.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

from validate.keys import mlflow_key
from validate.tracking_abandoned import KILLED_BY_TAG  # the tag an abandoned run is ended with

#: Tag of a case's parent run: the hash its interrupted invocation is found again by.
RESUME_TAG = "case_key"
#: Parent statuses a later invocation with the same key reopens (an interrupted run).
RESUMABLE = ("KILLED", "FAILED")


class _Session:
    """The logging itself: one parent run and its children (runs in the worker)."""

    def __init__(self, tracking_uri: str | None, tracker=None):
        from validate import tracking

        self.tracking = tracking
        #: a :class:`validate.tracking.Tracker` (MLflow's client) or, given, a tracker with the
        #: same calls (:class:`validate.tracking_lite_runs.LiteTracker`)
        self.tracker = (
            tracker
            if tracker is not None
            else tracking.Tracker(tracking.resolve_store(tracking_uri))
        )
        self.parent_id: str | None = None
        self.error: str | None = None
        #: run name -> the child a reopened parent holds (``tracking_runs.ChildState``)
        self.children: dict[str, Any] = {}
        self.resumed = False
        self.logged = 0  # new children logged by this session
        self.child_cpu_s = 0.0  # CPU time spent logging them [s]

    def handle(self, op: str, kwargs: dict) -> None:
        if self.error is not None and op != "finish":
            return  # after a failure only the parent's closing is attempted
        try:
            if op == "start_parent":
                self.start_parent(**kwargs)
            elif op == "log_parent":
                self.tracker.log_metrics(self.parent_id, kwargs.get("metrics") or {})
                paths = [Path(p) for p in kwargs.get("artifacts", ())]
                base = kwargs.get("base_dir")
                self.tracker.log_artifacts(
                    self.parent_id, paths, base_dir=Path(base) if base else None
                )
            elif op == "log_child":
                kwargs["artifacts"] = [Path(p) for p in kwargs.get("artifacts", ())]
                self.log_children([kwargs])
            elif op == "log_children":
                children = kwargs["children"]
                for child in children:
                    child["artifacts"] = [Path(p) for p in child.get("artifacts", ())]
                self.log_children(children)
            elif op == "finish":
                self.finish(**kwargs)
            else:
                raise ValueError(f"unknown tracking operation {op!r}")
        except Exception as exc:  # noqa: BLE001 - reported to the app at finish
            if self.error is None:
                self.error = f"{type(exc).__name__}: {exc}"
            if op == "finish":
                self.close("FAILED")

    def start_parent(self, experiment, run_name, tags=None, params=None, resume_key=None):
        """A new parent run, or the interrupted one with the same ``resume_key``."""
        tags = dict(tags or {})
        if resume_key:
            tags[RESUME_TAG] = resume_key
            self.parent_id = self._reopen(experiment, resume_key, tags)
        if self.parent_id is None:
            self.parent_id = self.tracker.start_parent(experiment, run_name, tags, params)

    def _reopen(self, experiment: str, resume_key: str, tags: dict) -> str | None:
        """The latest parent tagged ``resume_key`` if it ended KILLED or FAILED, set RUNNING
        again with this process's tags; None when there is none (or it FINISHED)."""
        tracker = self.tracker
        experiment_id = tracker.experiment_id_of(experiment)
        tracker.close_abandoned_runs()  # a SIGKILLed invocation's runs: RUNNING -> KILLED
        found = tracker.latest_parent(experiment_id, RESUME_TAG, resume_key)
        if found is None or found[1] not in RESUMABLE:
            return None
        run_id, _, held_tags = found
        tracker.set_status(run_id, "RUNNING")
        tracker.set_tags(run_id, {**tags, **self.tracking.process_tags()})
        if KILLED_BY_TAG in held_tags:  # it is running again
            tracker.delete_tag(run_id, KILLED_BY_TAG)
        self.children.update(self.tracker.child_states(run_id))
        self.resumed = True
        return run_id

    def log_children(self, children: list[dict]) -> None:
        """Simulations as FINISHED children, in order: the new ones together
        (:meth:`validate.tracking.Tracker.log_children`: in a SQL store one transaction per
        batch); in a reopened parent, a child it holds already only as far as it is missing."""
        new: list[dict] = []
        for child in children:
            if child["run_name"] in self.children:
                if new:
                    self._log_new(new)
                    new = []
                self.log_child(**child)
            else:
                new.append(child)
        if new:
            self._log_new(new)

    def _log_new(self, children: list[dict]) -> None:
        cpu = time.process_time()
        try:
            self.tracker.log_children(self.parent_id, children)
        finally:
            self.child_cpu_s += time.process_time() - cpu
        self.logged += len(children)

    def log_child(
        self, run_name, params=None, metrics=None, artifacts=(), tags=None, base_dir=None
    ):
        """One simulation as a FINISHED child; in a reopened parent, only what is missing."""
        held = self.children.get(run_name)
        if held is None:
            self._log_new(
                [
                    dict(
                        run_name=run_name,
                        params=params,
                        metrics=metrics,
                        artifacts=artifacts,
                        tags=tags,
                        base_dir=base_dir,
                    )
                ]
            )
            return
        if held.status == "FINISHED":
            return
        run_id = held.run_id  # an interrupted child: complete it
        have_params, have_metrics, have_tags = self.tracker.run_contents(run_id, held.run)
        new_params = {
            k: v for k, v in self.tracking.flatten(params or {}).items() if k not in have_params
        }
        new_metrics = {
            k: v for k, v in (metrics or {}).items() if mlflow_key(k) not in have_metrics
        }
        self.tracker.set_tags(run_id, tags or {})
        if KILLED_BY_TAG in have_tags:
            self.tracker.delete_tag(run_id, KILLED_BY_TAG)
        self.tracker.log_params(run_id, new_params)
        self.tracker.log_metrics(run_id, new_metrics)
        self.tracker.log_artifacts(run_id, artifacts, base_dir=base_dir)
        self.tracker.set_terminated(run_id, "FINISHED")

    def finish(self, status: str, metrics=None, artifacts=(), tags=None, base_dir=None) -> None:
        if self.parent_id is None:
            return
        if self.error is not None:
            self.close("FAILED")
            return
        self.tracker.finish(
            self.parent_id,
            status,
            metrics=metrics,
            artifacts=[Path(p) for p in artifacts],
            tags=tags,
            base_dir=Path(base_dir) if base_dir else None,
        )

    def release(self) -> None:
        """Close the store's connections (best effort): the write-ahead log is folded into
        the database before the worker exits without MLflow's exit handlers."""
        try:
            self.tracker.release()
        except Exception as exc:  # noqa: BLE001 - every run is committed already
            print(f"warning: could not close the tracking store: {exc}", file=sys.stderr)

    def close(self, status: str) -> None:
        """End the parent with ``status`` if it is still RUNNING (best effort)."""
        if self.parent_id is None:
            return
        try:
            if self.tracker.status(self.parent_id) == "RUNNING":
                self.tracker.set_terminated(self.parent_id, status)
        except Exception as exc:  # noqa: BLE001 - nothing better to do in a dying worker
            print(f"warning: could not end MLflow run {self.parent_id}: {exc}", file=sys.stderr)
