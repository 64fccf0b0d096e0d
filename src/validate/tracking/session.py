"""One invocation's runs, logged by one thread off the critical path.

:class:`Session` opens the store in its thread at once (MLflow's import, the store and the
experiment created if missing, runs of dead processes ended KILLED) while the app checks its
input and simulates; later calls are queued on that thread in order, and the app waits for
MLflow only in :meth:`Session.finish`.

A case's runs are a projection of its simulation cache: the parent carries the case's key
(``case_key``), each child its simulation's content key (``sim_hash``). A case whose latest
parent with that key ended KILLED or FAILED continues it: its FINISHED children are kept, the
others deleted, and only the missing children are logged. A failing store stops the logging
(the case still writes its files) and :meth:`Session.finish` raises ``TrackingFailed``.
"""

from __future__ import annotations

import queue
import sys
import threading
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from validate.errors import ConfigError, TrackingFailed
from validate.tracking.notes import ERROR_TAG
from validate.tracking.runs import KILLED_BY_TAG, PARENT_TAG, Tracker, process_tags
from validate.tracking.store import Store, open_experiment

CASE_KEY_TAG, SIM_TAG = "case_key", "sim_hash"
#: Seconds an interrupted or failed invocation waits for the thread to end its runs.
ABORT_TIMEOUT_S = 8.0


class Session:
    """The runs of one invocation in ``experiment`` of ``store``."""

    def __init__(self, store: Store, experiment: str):
        self.store, self.experiment = store, experiment
        self.tracker: Tracker | None = None
        self.parent_id: str | None = None
        self.error: BaseException | None = None
        self.resumed = False
        self.logged = 0  # children logged by this invocation
        self._known: set[tuple[str, str]] = set()
        self._stopping = False
        self._failed_at: float | None = None
        self._opened = threading.Event()
        self._queue: queue.Queue = queue.Queue()
        self._thread = threading.Thread(target=self._serve, name="vbisim-tracking", daemon=True)
        self._thread.start()
        self._queue.put((self._open, ()))

    @property
    def experiment_id(self) -> str | None:
        return self.tracker.experiment_id if self.tracker is not None else None

    # -- the app's calls (queued)

    def ready(self) -> None:
        """Wait for the store and experiment; a refusal (a deleted experiment) raises here."""
        self._opened.wait()
        if isinstance(self.error, ConfigError):
            raise self.error

    def start_parent(
        self, name: str, tags: Mapping, params: Mapping | None = None, case_key: str | None = None
    ) -> None:
        self._queue.put((self._start_parent, (name, dict(tags), params, case_key)))

    def log_child(
        self,
        name: str,
        sim_hash: str,
        params: Mapping,
        metrics: Mapping,
        tags: Mapping,
        files: Sequence[Path] = (),
        base_dir: Path | None = None,
    ) -> None:
        self._queue.put((self._log_child, (name, sim_hash, params, metrics, tags, files, base_dir)))

    def finish(
        self,
        status: str = "FINISHED",
        metrics: Mapping | None = None,
        tags: Mapping | None = None,
        files: Sequence[Path] = (),
        base_dir: Path | None = None,
        table=None,
    ) -> str | None:
        """End the parent run with ``status`` after every queued call, logging its final
        metrics, tags, files and ``table`` (a DataFrame, as ``simulations.json``); its id.
        Raises :class:`TrackingFailed` if the store failed at any point."""
        self._queue.put((self._end_parent, (status, metrics, tags, files, base_dir, table)))
        self._queue.put(None)
        while self._thread.is_alive():  # the backlog of children, however long; after a
            self._thread.join(0.2)  # failure of the store, ABORT_TIMEOUT_S at most
            if self._failed_at is not None and time.monotonic() - self._failed_at > ABORT_TIMEOUT_S:
                break
        if self.error is not None:
            raise TrackingFailed(self.store.tracking_uri, self.error)
        return self.parent_id

    def abort(self, status: str, tags: Mapping | None = None) -> None:
        """An interrupt or a failure: skip the children not yet logged, end the parent with
        ``status`` (KILLED, FAILED), waiting at most :data:`ABORT_TIMEOUT_S`."""
        self._stopping = True
        self._queue.put((self._end_parent, (status, None, tags, (), None, None)))
        self._queue.put(None)
        self._thread.join(ABORT_TIMEOUT_S)
        if self._thread.is_alive() and self.parent_id is not None:
            print(
                f"warning: tracking store {self.store.tracking_uri} did not answer within "
                f"{ABORT_TIMEOUT_S:g} s; the next invocation ends run {self.parent_id} KILLED",
                file=sys.stderr,
            )

    # -- the thread

    def _serve(self) -> None:
        while (item := self._queue.get()) is not None:
            fn, args = item
            if self.error is not None and fn != self._end_parent:
                continue
            if self._stopping and fn == self._log_child:
                continue
            try:
                fn(*args)
            except BaseException as exc:  # noqa: BLE001 - reported by finish()
                if self.error is None:
                    self.error, self._failed_at = exc, time.monotonic()
            finally:
                if fn == self._open:
                    self._opened.set()

    def _open(self) -> None:
        client, experiment_id = open_experiment(self.store, self.experiment)
        self.tracker = Tracker(client, experiment_id)
        self.tracker.close_abandoned_runs()

    def _start_parent(self, name: str, tags: dict, params, case_key: str | None) -> None:
        tracker = self.tracker
        if case_key is not None:
            tags[CASE_KEY_TAG] = case_key
            parents = [
                r
                for r in tracker.search(f"tags.{CASE_KEY_TAG} = '{case_key}'")
                if PARENT_TAG not in r.data.tags
            ]
            if parents and parents[-1].info.status in ("KILLED", "FAILED"):
                self._continue(parents[-1].info.run_id, tags)
                return
        self.parent_id = tracker.start_run(name, tags=tags, params=params)

    def _continue(self, run_id: str, tags: dict) -> None:
        """Reopen an interrupted parent: keep its FINISHED children, delete the others."""
        tracker = self.tracker
        tracker.client.update_run(run_id, status="RUNNING")
        tracker.log(run_id, tags={**tags, **process_tags()})
        for stale in (ERROR_TAG, KILLED_BY_TAG):  # the interruption's traces
            if stale in tracker.client.get_run(run_id).data.tags:
                tracker.client.delete_tag(run_id, stale)
        for child in tracker.children(run_id):
            sim_hash = child.data.tags.get(SIM_TAG)
            if child.info.status == "FINISHED" and sim_hash:
                self._known.add((child.info.run_name, sim_hash))
            else:
                tracker.client.delete_run(child.info.run_id)
        self.parent_id, self.resumed = run_id, True
        print(
            f"continuing the interrupted MLflow run {run_id} ({len(self._known)} simulations "
            "logged before)",
            file=sys.stderr,
            flush=True,
        )

    def _log_child(self, name, sim_hash, params, metrics, tags, files, base_dir) -> None:
        if self.parent_id is None or (name, sim_hash) in self._known:
            return
        tracker = self.tracker
        run_id = tracker.start_run(name, parent_id=self.parent_id, tags={**tags, SIM_TAG: sim_hash})
        try:
            tracker.log(run_id, metrics=metrics, params=params)
            tracker.log_files(run_id, files, base_dir)
        except BaseException:
            _quietly(tracker.end, run_id, "FAILED")
            raise
        tracker.end(run_id)
        self._known.add((name, sim_hash))
        self.logged += 1

    def _end_parent(self, status, metrics, tags, files, base_dir, table) -> None:
        if self.parent_id is None:
            return
        if self.error is not None:
            status = "FAILED"
        else:
            try:
                self.tracker.log(self.parent_id, metrics=metrics, tags=tags)
                self.tracker.log_files(self.parent_id, files, base_dir)
                if table is not None:
                    self.tracker.client.log_table(self.parent_id, table, "simulations.json")
            except BaseException:
                _quietly(self.tracker.end, self.parent_id, "FAILED")
                raise
        self.tracker.end(self.parent_id, status)


def _quietly(fn, *args: Any) -> None:
    try:
        fn(*args)
    except Exception as exc:  # noqa: BLE001 - the first error is the one reported
        print(f"warning: {exc}", file=sys.stderr)
