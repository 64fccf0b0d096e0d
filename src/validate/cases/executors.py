"""Where a case's simulations run (``case.executor``), for :mod:`validate.cases.runner`.

- ``local`` (default): ``case.n_jobs`` worker processes of a
  ``concurrent.futures.ProcessPoolExecutor`` (default: every core this process may use;
  ``n_jobs: 1`` runs here). Workers come from multiprocessing's fork server, which imports the
  simulation code once (:data:`PRELOAD`); each ignores SIGINT (the app decides), uses one BLAS
  thread and ends itself when the app's process is gone (SIGKILL cannot be handled, so the
  workers watch for it).
- ``dask``: the tasks go to a Dask distributed scheduler at ``case.dask_address``
  (``tcp://host:8786``); the cache folder must be reachable by the workers under the same
  path (a shared file system).

On an error or an interrupt every process the app started is ended (:func:`end_children`).
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time
import warnings
from collections.abc import Callable, Mapping

#: What the fork server imports once, so that every worker starts warm.
PRELOAD = ["validate.run", "validate.cases.cache"]
#: How much lower a worker's scheduling priority is than the app's: the app's logging thread
#: then keeps up with the simulations instead of leaving a backlog for their end.
WORKER_NICENESS = 5
#: Seconds between a worker's checks that the app still runs.
WATCH_S = 0.5


def available_cores() -> int:
    """Cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def resolve_n_jobs(n_jobs) -> int:
    """``case.n_jobs``: None / 0 / "all" = every available core; a negative n = all but |n|-1."""
    cores = available_cores()
    if n_jobs in (None, 0, "all"):
        return cores
    n = int(n_jobs)
    return max(1, cores + 1 + n) if n < 0 else n


def start_fork_server() -> None:
    """Start multiprocessing's fork server now, so its imports run beside the case's
    planning (a pool started later uses it)."""
    import multiprocessing as mp
    from multiprocessing import forkserver, resource_tracker

    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")  # read when the fork server imports numpy
    mp.set_forkserver_preload(PRELOAD)
    # started with SIGHUP ignored, which they keep: a closed terminal's SIGHUP is the app's
    # to act on (resource_tracker's own start blocks SIGINT and SIGTERM the same way)
    hangup = signal.signal(signal.SIGHUP, signal.SIG_IGN)
    try:
        resource_tracker.ensure_running()
        forkserver.ensure_running()
    finally:
        signal.signal(signal.SIGHUP, hangup)


def worker_init(app_pid: int, app_started: float) -> None:
    """A worker leaves Ctrl-C and a closed terminal to the app, uses one BLAS thread and ends
    itself once the app is gone."""
    import psutil
    from threadpoolctl import threadpool_limits

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGHUP, signal.SIG_IGN)
    os.nice(WORKER_NICENESS)
    threadpool_limits(1)
    warnings.showwarning = _one_line_warning

    def watch() -> None:
        while True:
            time.sleep(WATCH_S)
            try:
                app = psutil.Process(app_pid)
                if app.create_time() == app_started and app.status() != psutil.STATUS_ZOMBIE:
                    continue
            except psutil.NoSuchProcess:
                pass
            os._exit(1)

    threading.Thread(target=watch, name="vbisim-app-watch", daemon=True).start()


def _one_line_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """A worker's warnings as one line each, as the app prints its own."""
    print(f"warning: {category.__name__}: {message}", file=file or sys.stderr, flush=True)


def app_identity() -> tuple[int, float]:
    """This process's id and creation time: what :func:`worker_init` watches."""
    import psutil

    return os.getpid(), psutil.Process().create_time()


def end_children(timeout_s: float = 3.0) -> None:
    """End every process this one started (workers, the fork server, figure processes; not
    multiprocessing's resource tracker): SIGTERM, then SIGKILL for those still alive after
    ``timeout_s``."""
    import psutil

    children = [c for c in psutil.Process().children(recursive=True) if not _tracker(c)]
    for child in children:
        try:
            child.terminate()
        except psutil.Error:
            pass
    _, alive = psutil.wait_procs(children, timeout=timeout_s)
    for child in alive:
        try:
            child.kill()
        except psutil.Error:
            pass


def _tracker(process) -> bool:
    """Whether ``process`` is multiprocessing's resource tracker, which ends by itself once
    this process is gone (ended early, it reports the names it was still to release)."""
    import psutil

    try:
        return any("resource_tracker" in part for part in process.cmdline())
    except psutil.Error:
        return False


def run_pool(task: Callable, tasks: Mapping[int, tuple], n_workers: int, collect) -> None:
    """``task(*tasks[i])`` for every ``i`` on ``n_workers`` local worker processes (in the
    order of ``tasks``); ``collect(i, value)`` here as each finishes. A worker's exception, or
    an interrupt here, ends every worker and propagates."""
    import multiprocessing as mp
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    start_fork_server()
    pool = ProcessPoolExecutor(
        max_workers=n_workers,
        mp_context=mp.get_context("forkserver"),
        initializer=worker_init,
        initargs=app_identity(),
    )
    try:
        pending = {pool.submit(task, *args): i for i, args in tasks.items()}
        while pending:
            done, _ = wait(pending, timeout=1.0, return_when=FIRST_COMPLETED)
            for future in done:
                collect(pending.pop(future), future.result())
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)
        end_children()
        raise
    pool.shutdown(wait=True)


def run_dask(
    task: Callable, tasks: Mapping[int, tuple], names: Mapping[int, str], address, collect
) -> None:
    """``task(*tasks[i])`` for every ``i`` on the Dask scheduler at ``address`` (task key
    ``names[i]``); ``collect(i, value)`` here as each finishes; on an error or an interrupt
    the remaining tasks are cancelled."""
    try:
        from distributed import Client, as_completed
    except ImportError as exc:  # pragma: no cover - depends on the install
        raise RuntimeError(
            "case.executor=dask needs the distributed package: pip install 'vbisim[cluster]'"
        ) from exc
    if not address:
        raise ValueError("case.executor=dask needs case.dask_address (tcp://host:port)")
    with Client(address, timeout=10) as client:
        futures = {}
        for i, args in tasks.items():
            futures[client.submit(task, *args, pure=False, key=names[i])] = i
        try:
            for fut in as_completed(list(futures)):
                collect(futures[fut], fut.result())
        except BaseException:
            client.cancel(list(futures))
            raise
