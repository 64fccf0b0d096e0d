"""MLflow logging in a second process, off the simulations' critical path (a case, and a
single run outside a multirun).

Importing MLflow takes 2-3 s and each child run costs a few SQLite transactions; a case logs
one child per simulation. :class:`BackgroundTracker` starts one worker process (``spawn``:
a fresh interpreter, nothing inherited from the numba/BLAS state of the app) as soon as the
case starts; the worker imports MLflow on the other core while the app imports numba and
runs the first simulation, and logs each child while the next simulation runs. The app only
queues messages (a ``multiprocessing`` queue, which never blocks the sender) and waits
once, at :meth:`BackgroundTracker.finish`, for the worker to end the parent run and report.

The order of work is unchanged: every run directory is complete before its child is queued,
so a tracking failure loses no result. A failure in the worker stops its logging, ends the
parent FAILED, and :meth:`~BackgroundTracker.finish` raises :class:`TrackingError` with the
worker's message after the case's files are written. The worker ignores SIGINT (the app
decides and sends KILLED) and ends the parent KILLED on SIGTERM; if the app dies without a
word, the worker notices that its parent process is gone and ends the parent run FAILED, so
no run of the case stays RUNNING.

Resuming: a parent started with a ``resume_key`` (a case's hash of its config and the code
version, :func:`validate.cases.runner.case_key`) carries it as the tag ``case_key``. When the
latest parent run with that key ended KILLED or FAILED (an interrupted invocation of the same
case), the next invocation reopens it instead of opening a new one: it is set RUNNING again
under the new process's tags, a child it already holds FINISHED is not logged again, and a
child left unfinished is completed (its missing params and metrics, its artifacts, FINISHED).
So an interrupted case started again ends with one parent whose children are every
simulation once, as an uninterrupted run's, and logs only what the interruption left out.

Where a worker cannot be started (e.g. inside a daemonic process), the same calls run in
this process, one after the other, as before.
"""

from __future__ import annotations

import atexit
import multiprocessing
import os
import queue
import signal
import sys
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from validate.keys import mlflow_key

#: Seconds :meth:`BackgroundTracker.finish` waits for the worker after the last message.
FINISH_TIMEOUT_S = 600.0
#: Tag of a case's parent run: the hash its interrupted invocation is found again by.
RESUME_TAG = "case_key"
#: Parent statuses a later invocation with the same key reopens (an interrupted run).
RESUMABLE = ("KILLED", "FAILED")
#: Tag :meth:`validate.tracking.Tracker.close_abandoned_runs` gives a run it ends KILLED.
KILLED_BY_TAG = "killed_by"
#: Seconds the worker gathers queued children before it logs them together (in a SQL store,
#: one transaction: a few ms of CPU per child instead of about 11 ms alone).
BATCH_WINDOW_S = 1.0
#: Environment switch: set, the worker prints its CPU time per child at the end.
STATS_ENV = "VBISIM_TRACKING_STATS"


class TrackingError(RuntimeError):
    """The tracking worker failed; the message is the worker's error."""


def _paths(paths: Sequence[Path] | None) -> list[str]:
    return [str(p) for p in paths or ()]


class _Session:
    """The logging itself: one parent run and its children (runs in the worker)."""

    def __init__(self, tracking_uri: str | None):
        from validate import tracking

        self.tracking = tracking
        self.tracker = tracking.Tracker(tracking.resolve_store(tracking_uri))
        self.parent_id: str | None = None
        self.error: str | None = None
        #: run name -> child run (``mlflow.entities.Run``) of a reopened parent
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
        from mlflow.entities import ViewType

        experiment_id = self.tracking.prepare(self.tracker.store, experiment)
        self.tracker.close_abandoned_runs()  # a SIGKILLed invocation's runs: RUNNING -> KILLED
        client = self.tracker.client
        found = client.search_runs(
            [experiment_id],
            filter_string=f"tags.{RESUME_TAG} = '{resume_key}'",
            run_view_type=ViewType.ACTIVE_ONLY,
            order_by=["attributes.start_time DESC"],
            max_results=20,
        )
        parents = [r for r in found if "mlflow.parentRunId" not in r.data.tags]
        if not parents or parents[0].info.status not in RESUMABLE:
            return None
        run_id = parents[0].info.run_id
        client.update_run(run_id, status="RUNNING")
        self.tracker.set_tags(run_id, {**tags, **self.tracking.process_tags()})
        if KILLED_BY_TAG in parents[0].data.tags:  # it is running again
            client.delete_tag(run_id, KILLED_BY_TAG)
        for child in self.tracker.children(run_id):
            if child.info.lifecycle_stage == "active":
                self.children.setdefault(child.info.run_name, child)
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
        if held.info.status == "FINISHED":
            return
        run_id = held.info.run_id  # an interrupted child: complete it
        have_params, have_metrics = held.data.params, held.data.metrics
        new_params = {
            k: v for k, v in self.tracking.flatten(params or {}).items() if k not in have_params
        }
        new_metrics = {
            k: v for k, v in (metrics or {}).items() if mlflow_key(k) not in have_metrics
        }
        self.tracker.set_tags(run_id, tags or {})
        if KILLED_BY_TAG in held.data.tags:
            self.tracker.client.delete_tag(run_id, KILLED_BY_TAG)
        self.tracker.log_params(run_id, new_params)
        self.tracker.log_metrics(run_id, new_metrics)
        self.tracker.log_artifacts(run_id, artifacts, base_dir=base_dir)
        self.tracker.client.set_terminated(run_id, "FINISHED")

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
            self.tracking.release_store(self.tracker.store)
        except Exception as exc:  # noqa: BLE001 - every run is committed already
            print(f"warning: could not close the tracking store: {exc}", file=sys.stderr)

    def close(self, status: str) -> None:
        """End the parent with ``status`` if it is still RUNNING (best effort)."""
        if self.parent_id is None:
            return
        try:
            if self.tracker.status(self.parent_id) == "RUNNING":
                self.tracker.client.set_terminated(self.parent_id, status)
        except Exception as exc:  # noqa: BLE001 - nothing better to do in a dying worker
            print(f"warning: could not end MLflow run {self.parent_id}: {exc}", file=sys.stderr)


def _worker(tracking_uri: str | None, inbox, outbox, app_pid: int) -> None:
    """Worker process: apply the app's messages in order until ``finish``."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _terminated)
    try:
        session = _Session(tracking_uri)
    except Exception as exc:  # noqa: BLE001 - reported to the app at finish
        outbox.put(("error", None, f"{type(exc).__name__}: {exc}"))
        return
    try:
        _serve(session, inbox, outbox, app_pid)
    except SystemExit:  # SIGTERM: end the parent KILLED rather than leave it RUNNING
        session.close("KILLED")
        raise


def _terminated(signum, frame) -> None:
    raise SystemExit(128 + signum)


def _serve(session: _Session, inbox, outbox, app_pid: int) -> None:
    """Apply the messages in order. Children are gathered for up to :data:`BATCH_WINDOW_S`
    (and :data:`validate.tracking_sql.MAX_BATCH` at most) and logged together, before any
    other message is applied."""
    from validate.tracking_sql import MAX_BATCH

    pending: list[dict] = []
    deadline = 0.0

    def flush() -> None:
        if pending:
            session.handle("log_children", {"children": list(pending)})
            pending.clear()

    while True:
        wait = 1.0 if not pending else max(0.0, deadline - time.monotonic())
        try:
            op, kwargs = inbox.get(timeout=wait)
        except queue.Empty:
            if pending:
                flush()
                continue
            if os.getppid() != app_pid:  # the app is gone: never leave the parent open
                session.close("FAILED")
                return
            continue
        if op == "log_child":
            if not pending:
                deadline = time.monotonic() + BATCH_WINDOW_S
            pending.append(kwargs)
            if len(pending) >= MAX_BATCH:
                flush()
            continue
        flush()
        session.handle(op, kwargs)
        if op == "finish":
            session.release()
            if os.environ.get(STATS_ENV):
                used, n = session.child_cpu_s, session.logged
                print(
                    f"tracking worker: {n} new children in {used:.2f} s CPU "
                    f"({1000 * used / max(n, 1):.1f} ms per child)",
                    file=sys.stderr,
                    flush=True,
                )
            outbox.put(("done", session.parent_id, session.error))
            outbox.close()
            outbox.join_thread()
            # Every run is ended and committed: skip MLflow's exit handlers (its telemetry
            # flush and thread joins take 1-2 s), which the app would otherwise wait for.
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(0)


class BackgroundTracker:
    """A case's parent run and child runs, logged by a worker process (see module doc).

    Parameters
    ----------
    tracking_uri : str or None
        ``tracking.uri`` of the config (None: the embedded store).
    background : bool
        False runs every call in this process, synchronously.
    """

    def __init__(self, tracking_uri: str | None, background: bool = True):
        self._uri = tracking_uri
        self._inline: _Session | None = None
        self._process = None
        self._started = False  # a parent run was queued
        self._finished = False
        self.parent_id: str | None = None
        if background:
            try:
                ctx = multiprocessing.get_context("spawn")
                self._inbox, self._outbox = ctx.Queue(), ctx.Queue()
                self._process = ctx.Process(
                    target=_worker,
                    args=(tracking_uri, self._inbox, self._outbox, os.getpid()),
                    name="vbisim-tracking",
                    daemon=False,
                )
                self._process.start()
                # Never exit with the worker waiting for messages (multiprocessing would join
                # it forever): an unfinished tracker ends its parent FAILED at exit.
                atexit.register(self._finish_at_exit)
            except (OSError, AssertionError, ValueError, RuntimeError):
                self._process = None  # e.g. a daemonic parent may not have children
        if self._process is None:
            self._inline = _Session(tracking_uri)

    def _send(self, op: str, **kwargs: Any) -> None:
        if self._inline is not None:
            self._inline.handle(op, kwargs)
            return
        try:
            self._inbox.put((op, kwargs))
        except (OSError, ValueError):
            pass  # the queue is closed; finish() reports it

    def start_parent(
        self,
        experiment: str,
        run_name: str,
        tags: Mapping[str, Any] | None = None,
        params: Mapping | None = None,
        resume_key: str | None = None,
    ) -> None:
        """Queue the parent run (a case invocation) in ``experiment``; with ``resume_key``,
        reopen the interrupted parent of the same key if there is one (module doc)."""
        self._started = True
        self._send(
            "start_parent",
            experiment=experiment,
            run_name=run_name,
            tags=dict(tags or {}),
            params=params,
            resume_key=resume_key,
        )

    def log_parent(
        self,
        metrics: Mapping | None = None,
        artifacts: Sequence[Path] = (),
        base_dir: Path | None = None,
    ) -> None:
        """Queue metrics and artifacts for the parent run itself (a single simulation)."""
        self._send(
            "log_parent",
            metrics=dict(metrics or {}),
            artifacts=_paths(artifacts),
            base_dir=str(base_dir) if base_dir is not None else None,
        )

    def log_child(
        self,
        run_name: str,
        params: Mapping | None = None,
        metrics: Mapping | None = None,
        artifacts: Sequence[Path] = (),
        tags: Mapping[str, Any] | None = None,
        base_dir: Path | None = None,
    ) -> None:
        """Queue one simulation as a complete child run of the parent."""
        self._send(
            "log_child",
            run_name=run_name,
            params=params,
            metrics=dict(metrics or {}),
            artifacts=_paths(artifacts),
            tags=dict(tags or {}),
            base_dir=str(base_dir) if base_dir is not None else None,
        )

    def finish(
        self,
        status: str = "FINISHED",
        metrics: Mapping | None = None,
        artifacts: Sequence[Path] = (),
        tags: Mapping[str, Any] | None = None,
        base_dir: Path | None = None,
    ) -> str | None:
        """End the parent with ``status`` after every queued call; wait for the worker.

        Returns the parent run id. Raises :class:`TrackingError` if any tracking call
        failed (the parent then ends FAILED). Without a queued parent (bad input stopped the
        case first) the worker is stopped at once. A second call does nothing.
        """
        if self._finished:
            return self.parent_id
        self._finished = True
        atexit.unregister(self._finish_at_exit)
        if not self._started:
            if self._process is not None:
                _stop(self._process)
            return None
        self._send(
            "finish",
            status=status,
            metrics=dict(metrics or {}),
            artifacts=_paths(artifacts),
            tags=dict(tags or {}),
            base_dir=str(base_dir) if base_dir is not None else None,
        )
        if self._inline is not None:
            self.parent_id, error = self._inline.parent_id, self._inline.error
        else:
            self.parent_id, error = self._wait()
        if error:
            raise TrackingError(f"MLflow tracking failed: {error}")
        return self.parent_id

    def _finish_at_exit(self) -> None:
        try:
            self.finish("FAILED")
        except Exception as exc:  # noqa: BLE001 - nothing can be raised at interpreter exit
            print(f"warning: {exc}", file=sys.stderr)

    def _wait(self) -> tuple[str | None, str | None]:
        reply: tuple = ("error", None, "the tracking worker ended without a reply")
        try:
            deadline = FINISH_TIMEOUT_S
            while deadline > 0:
                try:
                    reply = self._outbox.get(timeout=1.0)
                    break
                except queue.Empty:
                    deadline -= 1.0
                    if not self._process.is_alive() and self._outbox.empty():
                        code = self._process.exitcode
                        reply = ("error", None, f"the tracking worker died (exit code {code})")
                        break
            else:
                reply = (
                    "error",
                    None,
                    f"no reply from the tracking worker in {FINISH_TIMEOUT_S} s",
                )
        finally:
            self._process.join(timeout=30)
            if self._process.is_alive():
                _stop(self._process)
        _, parent_id, error = reply
        return parent_id, error


def _stop(process, grace_s: float = 10.0) -> None:
    """End the worker ``process``: SIGTERM, then SIGKILL if it is still alive after
    ``grace_s``. A SIGTERM that lands inside the import machinery (the worker imports MLflow
    at start) can be swallowed as an "exception ignored in" callback; the worker then lives
    on, and the app's exit, which joins its non-daemonic children, would wait for ever."""
    process.terminate()
    process.join(timeout=grace_s)
    if process.is_alive():
        process.kill()
        process.join(timeout=grace_s)
