"""MLflow logging in a second process, off the simulations' critical path (a case, and a
single run outside a multirun).

Importing MLflow takes 2-3 s and each child run costs a few SQLite transactions; a case logs
one child per simulation. :class:`BackgroundTracker` starts one worker process as soon as
the case starts: forked from the app once it has imported what the two share
(:func:`validate.cases.executors.warm_up`: numpy, scipy, pandas, pyarrow ...), so that they
hold those modules' memory once, where the app may fork (no thread runs in it); else
spawned (a fresh interpreter). The worker imports MLflow on the other core while the app
plans the case and runs the first simulation, and logs each child while the next simulation
runs. The app only queues messages (a ``multiprocessing`` queue, which never blocks the
sender) and waits once, at :meth:`BackgroundTracker.finish`, for the worker to end the
parent run and report.

The order of work is unchanged: every run directory is complete before its child is queued,
so a tracking failure loses no result. A failure in the worker stops its logging, ends the
parent FAILED, and :meth:`~BackgroundTracker.finish` raises :class:`TrackingError` with the
worker's message after the case's files are written. The worker ignores SIGINT (the app
decides and sends KILLED) and ends the parent KILLED on SIGTERM; if the app dies without a
word, the worker notices that its parent process is gone and ends the parent run FAILED, so
no run of the case stays RUNNING.

Resuming a parent interrupted before (a ``resume_key``): :mod:`validate.tracking_session`.

Where a worker cannot be started (e.g. inside a daemonic process), the same calls run in
this process, one after the other, as before.
"""

from __future__ import annotations

import atexit
import contextlib
import multiprocessing
import os
import queue
import signal
import sys
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from validate.tracking_session import _Session

#: Seconds :meth:`BackgroundTracker.finish` waits for the worker after the last message.
FINISH_TIMEOUT_S = 600.0
#: Seconds the worker gathers queued children before it logs them together (in a SQL store,
#: one transaction: a few ms of CPU per child instead of about 11 ms alone).
BATCH_WINDOW_S = 1.0
#: Environment switch: set, the worker prints its CPU time per child at the end.
STATS_ENV = "VBISIM_TRACKING_STATS"


class TrackingError(RuntimeError):
    """The tracking worker failed; the message is the worker's error."""


def _paths(paths: Sequence[Path] | None) -> list[str]:
    return [str(p) for p in paths or ()]


def _worker(tracking_uri: str | None, inbox, outbox, app_pid: int) -> None:
    """Worker process: apply the app's messages in order until ``finish``."""
    from validate.cases.executors import forked_child_init

    forked_child_init(sigint=signal.SIG_IGN, sigterm=_terminated)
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

    def __init__(
        self, tracking_uri: str | None, background: bool = True, experiment: str | None = None
    ):
        self._uri = tracking_uri
        self._inline: _Session | None = None
        self._process = None
        self._started = False  # a parent run was queued
        self._finished = False
        self.parent_id: str | None = None
        #: why the runs go through MLflow rather than :mod:`validate.tracking_lite` (None: lite)
        self.lite_unavailable: str | None = "no experiment given"
        self._experiment = experiment
        self._preparing = None  # the process preparing the store for tracking_lite
        if experiment is not None:
            from validate import tracking_lite

            try:
                self._use_lite(tracking_lite.open_tracker(tracking_uri, experiment))
            except tracking_lite.NotLite as exc:
                self.lite_unavailable = str(exc)
                made = self._created_lite(tracking_uri, experiment) if exc.preparable else None
                if made is not None:
                    self._use_lite(made)
                    return
                if background and exc.preparable:
                    try:
                        self._preparing = tracking_lite.prepare_in_background(
                            tracking_uri, experiment
                        )
                    except OSError as start_exc:
                        self.lite_unavailable = f"{exc}; could not prepare it: {start_exc}"
            else:
                return
        if self._preparing is None:
            self._start(background)

    def _created_lite(self, tracking_uri: str | None, experiment: str):
        """The store or the experiment created with sqlite3 where it can be
        (:mod:`validate.tracking_create`), then opened for :mod:`validate.tracking_lite`; None
        (the reason in :attr:`lite_unavailable`) where MLflow has to prepare it."""
        import sqlite3

        from validate import tracking_create, tracking_lite

        try:
            reason = tracking_create.create(tracking_uri, experiment)
            if reason is None:
                return tracking_lite.open_tracker(tracking_uri, experiment)
        except (tracking_lite.NotLite, sqlite3.Error, OSError) as exc:
            reason = str(exc)
        self.lite_unavailable = f"{self.lite_unavailable}; not created here: {reason}"
        return None

    def _queue_child(self, child: dict) -> None:
        """Children written with sqlite3 in this process go in batches, as the worker's do:
        a child's rows share index pages with the next one's, so 32 children in one
        transaction cost a third of the CPU of 32 transactions. A child that comes
        :data:`BATCH_WINDOW_S` or more after the last write is written at once (slow
        simulations gain nothing from waiting); else it waits for the window or
        :data:`validate.tracking_sql.MAX_BATCH` children, or for the next other call."""
        from validate.tracking_sql import MAX_BATCH

        now = time.monotonic()
        if not self._pending and now - self._last_write >= BATCH_WINDOW_S:
            self._inline.handle("log_children", {"children": [child]})
            self._last_write = time.monotonic()
            return
        if not self._pending:
            self._first_pending = now
        self._pending.append(child)
        if len(self._pending) >= MAX_BATCH or now - self._first_pending >= BATCH_WINDOW_S:
            self._flush()

    def _flush(self) -> None:
        if self._pending:
            children, self._pending = self._pending, []
            self._inline.handle("log_children", {"children": children})
            self._last_write = time.monotonic()

    @property
    def preparing(self) -> bool:
        """Whether a process is preparing the store (:meth:`wait_prepared` waits for it)."""
        return self._preparing is not None

    def _use_lite(self, tracker) -> None:
        self.lite_unavailable = None
        self._inline = _Session(self._uri, tracker=tracker)
        self._pending: list[dict] = []  # children not written yet (_queue_child)
        self._first_pending = self._last_write = 0.0

    def wait_prepared(self) -> None:
        """Wait for the store's preparation, if one was started, then log with sqlite3 alone
        (:mod:`validate.tracking_lite`) or, where that still does not fit, start MLflow's
        worker. Called before the case forks its workers (the preparing process's memory is
        gone by then), and by the first message otherwise."""
        proc, self._preparing = self._preparing, None
        if proc is None:
            return
        from validate import tracking_lite

        error = tracking_lite.finish_preparing(proc)
        if error is None:
            try:
                self._use_lite(tracking_lite.open_tracker(self._uri, self._experiment))
                return
            except tracking_lite.NotLite as exc:
                self.lite_unavailable = str(exc)
        else:
            self.lite_unavailable = f"preparing the store failed: {error}"
        self._start(True)

    def _start(self, background: bool) -> None:
        """MLflow's worker process (``background``), else a session in this process."""
        tracking_uri = self._uri
        if background:
            try:
                from validate.cases import executors

                fork = executors.can_fork()
                if fork:
                    with contextlib.suppress(ImportError):  # sharing only: MLflow's worker
                        executors.warm_up()  # imports what it needs itself
                ctx = multiprocessing.get_context("fork" if fork else "spawn")
                self._inbox, self._outbox = ctx.Queue(), ctx.Queue()
                self._process = ctx.Process(
                    target=_worker,
                    args=(tracking_uri, self._inbox, self._outbox, os.getpid()),
                    name="vbisim-tracking",
                    daemon=False,
                )
                # a forked worker starts with the app's handlers: signals wait until it has
                # its own (a spawned one starts with Python's)
                with executors.signals_blocked() if fork else contextlib.nullcontext():
                    self._process.start()
                # Never exit with the worker waiting for messages (multiprocessing would join
                # it forever): an unfinished tracker ends its parent FAILED at exit.
                atexit.register(self._finish_at_exit)
            except (OSError, AssertionError, ValueError, RuntimeError):
                self._process = None  # e.g. a daemonic parent may not have children
        if self._process is None and self._inline is None:
            self._inline = _Session(tracking_uri)

    def _send(self, op: str, **kwargs: Any) -> None:
        if self._preparing is not None:
            self.wait_prepared()
        if self._inline is not None:
            if self.lite_unavailable is None:
                if op == "log_child":
                    self._queue_child(kwargs)
                    return
                self._flush()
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
            if self._preparing is not None:  # let it end: it may be creating the database
                proc, self._preparing = self._preparing, None
                from validate import tracking_lite

                tracking_lite.finish_preparing(proc)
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
            if self.lite_unavailable is None:
                self._inline.release()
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
