"""Where a case's simulations run (``case.executor``), for :mod:`validate.cases.runner`.

- ``local`` (default): ``case.n_jobs`` worker processes on this machine (default: every core
  the process may use); ``n_jobs: 1`` runs in this process. The workers are forked from the
  app itself at the start of the case (:func:`start_fork_server`), once it has imported what
  they and MLflow's tracking worker share (:data:`SHARED`) and before it runs any thread, so
  those modules are in memory once for the whole process tree (copy-on-write pages, frozen
  out of the garbage collector's reach so that no collection copies them); where the app
  cannot fork safely (a thread runs), they come from a fork server that has imported the
  simulation code once. Workers ignore SIGINT (the parent handles Ctrl-C and ends them) and
  use one BLAS thread each.
- ``dask``: the tasks go to a Dask distributed scheduler at ``case.dask_address``
  (``tcp://host:8786``); the cache directory must be reachable by the workers under the same
  path (a shared file system).
"""

from __future__ import annotations

import atexit
import contextlib
import os
import signal
import time
from collections.abc import Callable, Mapping
from pathlib import Path

#: What the app imports before it forks its case workers and MLflow's tracking worker: the
#: simulation code (numpy, scipy, numba, the bridge builders), pandas and pyarrow (the case's
#: tables, the run directories' Parquet files and MLflow's own imports). The app needs every
#: one of them during a case anyway, and each worker would import them at its first
#: simulation.
SHARED = (
    "validate.run",
    "validate.cases.runner",
    "vbisim.bridge.build",
    "scipy.sparse.linalg",
    "pandas",
    "pyarrow",
    "pyarrow.parquet",
    "threadpoolctl",
)
#: Signals blocked while a child is forked from the app, until the child has set its own
#: handlers (:func:`forked_child_init`); a signal meant for the app waits the few ms.
SIGNALS = (signal.SIGINT, signal.SIGTERM)


def can_fork() -> bool:
    """True where this process may fork a child that runs Python on: a Linux-like system,
    no other thread running (a thread holding a lock at the fork would leave it held in the
    child for ever) and not a daemonic process (which may have no children)."""
    import multiprocessing as mp
    import threading

    return (
        "fork" in mp.get_all_start_methods()
        and threading.active_count() == 1
        and not mp.current_process().daemon
    )


def warm_up(modules=SHARED) -> None:
    """Import ``modules`` here and load the simulation kernels numba has compiled into its
    cache (:func:`load_cached_kernels`), then move every object that exists to the garbage
    collector's permanent generation (``gc.freeze``): neither this process nor a child forked
    from it then writes to those objects' pages when it collects, so they stay shared."""
    import gc
    import importlib

    for name in modules:
        importlib.import_module(name)
    if not _started.get("kernels"):
        _started["kernels"] = True
        with contextlib.suppress(Exception):
            load_cached_kernels()
    gc.freeze()


def load_cached_kernels(prefix: str = "vbisim.", suffix: str | None = None) -> int:
    """Load every compiled kernel that numba's on-disk cache holds for the current source of
    the imported modules under ``prefix`` (what a worker's first simulation would load, some
    20 MB of machine code and numba's own tables, then shared by every child forked from
    here). A kernel without a valid cache entry is left to compile where it is first called,
    as before. Returns the number of signatures loaded.

    Only the entry points are loaded: the compiled functions whose name ends in ``suffix``
    (default ``vbisim._jit.ENTRY_SUFFIX``, vbisim's convention for the kernels Python
    calls). Their helpers (``_contact_rows``, ``_solve_in_place`` ...) come compiled inside
    each kernel's cache entry. Loading a helper's own entry first would make the kernel
    loaded after it call that separately compiled copy, whose floating-point sums are ordered
    differently: the worker's wheel loads then differed from a fresh process's by about 1e-13
    of their size."""
    import sys

    from numba.core.registry import CPUDispatcher

    from vbisim._jit import ENTRY_SUFFIX

    suffix = ENTRY_SUFFIX if suffix is None else suffix

    seen: set[int] = set()
    loaded = 0
    for name, module in list(sys.modules.items()):
        if not name.startswith(prefix) or module is None:
            continue
        for value in list(vars(module).values()):
            if not isinstance(value, CPUDispatcher) or id(value) in seen:
                continue
            if not value.__name__.endswith(suffix):
                continue
            seen.add(id(value))
            cache = getattr(value, "_cache", None)
            index_file = getattr(cache, "_cache_file", None)
            if index_file is None:
                continue
            codegen = value.targetctx.codegen()
            for key in index_file._load_index():  # empty when the source file changed
                signature = key[0]
                # the entry numba would look up for this signature (this machine, this
                # bytecode): a hit, never a compilation
                if signature in value.overloads or cache._index_key(signature, codegen) != key:
                    continue
                value.compile(signature)
                loaded += 1
    return loaded


@contextlib.contextmanager
def signals_blocked():
    """SIGINT and SIGTERM held back in this thread for the block (children forked inside it
    start with them blocked, and unblock them in :func:`forked_child_init`)."""
    signal.pthread_sigmask(signal.SIG_BLOCK, SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, SIGNALS)


def forked_child_init(sigint=signal.SIG_IGN, sigterm=signal.SIG_DFL) -> None:
    """A child forked from the app starts as a spawned one would: SIGINT and SIGTERM with the
    handlers given (not the app's, :mod:`validate.interrupts`), then unblocked; the standard
    streams without the app's echo into its log file (:func:`validate.console.echo_to_log`)
    and logging without the app's handlers (Python's last resort: warnings to stderr)."""
    import logging
    import sys

    signal.signal(signal.SIGINT, sigint)
    signal.signal(signal.SIGTERM, sigterm)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, SIGNALS)
    sys.stdout, sys.stderr = sys.__stdout__, sys.__stderr__
    root = logging.getLogger()
    for handler in list(root.handlers):
        root.removeHandler(handler)
    root.setLevel(logging.WARNING)


def _worker_init(parent_pid: int | None = None) -> None:
    """Workers leave Ctrl-C to the parent (which ends them), use one BLAS thread, and exit
    when the parent is gone (a SIGKILLed parent cannot end them: without this they would
    wait on the task queue for ever, holding its terminal and pipes)."""
    forked_child_init()
    with contextlib.suppress(Exception):
        from threadpoolctl import threadpool_limits

        threadpool_limits(1)
    if parent_pid:
        import threading

        def watch() -> None:
            while _alive(parent_pid):
                time.sleep(0.5)
            os._exit(1)

        threading.Thread(target=watch, name="vbisim-parent-watch", daemon=True).start()


def _alive(pid: int) -> bool:
    """True while process ``pid`` exists and is not a zombie (a killed parent stays a zombie
    until its own parent reaps it, which may wait for these workers' pipes to close)."""
    try:
        os.kill(pid, 0)
    except (ProcessLookupError, PermissionError):
        return False
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return True  # no /proc (not Linux): existence is all we can tell
    return stat.rsplit(")", 1)[-1].split()[0] != "Z"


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


#: What the fork server imports once, so that every worker forks from it warm.
PRELOAD = ["validate.run", "validate.cases.runner"]


def _forkserver_context():
    import multiprocessing as mp

    ctx = mp.get_context("forkserver")
    ctx.set_forkserver_preload(PRELOAD)
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    return ctx


#: The workers forked by :func:`start_fork_server`, until :func:`run_pool` takes them.
_started: dict = {}


def start_fork_server(case: Mapping | None = None) -> bool:
    """Start the case's workers now, if it will run its simulations on local worker
    processes: forked from this process after :func:`warm_up` where it :func:`can_fork`
    (they are ready at once and share its imports), else from the fork server (its imports,
    a second or two, then run beside the case's planning and input check instead of after
    them). True if they or the fork server were started (or already ran)."""
    case = case or {}
    n_jobs = resolve_n_jobs(case.get("n_jobs"))
    if str(case.get("executor") or "local") != "local" or n_jobs < 2:
        return False
    if "pool" in _started:
        return True
    if can_fork():
        try:
            warm_up()
            _started["pool"] = _forked_pool(n_jobs)
            atexit.register(release_started)  # in case no pool takes them
            return True
        except (ImportError, OSError, ValueError, RuntimeError):
            _started.pop("pool", None)  # the fork server below, or the pool says why not
    try:
        from multiprocessing import forkserver

        _forkserver_context()
        forkserver.ensure_running()
    except (OSError, ValueError, RuntimeError, AssertionError):
        return False  # the pool will start it, or say why it cannot
    return True


def release_started() -> None:
    """End the workers :func:`start_fork_server` forked if no pool took them (a case whose
    simulations all run here, or elsewhere): an idle pool left to the interpreter's exit
    would be collected after the modules it needs are gone."""
    started = _started.pop("pool", None)
    if started is not None:
        terminate_pool(started)


def _noop() -> None:
    """A task that makes a pool start its processes."""


def _forked_pool(n_workers: int):
    """``n_workers`` worker processes forked from this process now (no thread runs here:
    :func:`can_fork`); a fork pool starts all its processes at its first task, and no more
    later."""
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    executor = ProcessPoolExecutor(
        max_workers=n_workers,
        mp_context=mp.get_context("fork"),
        initializer=_worker_init,
        initargs=(os.getpid(),),
    )
    with signals_blocked():
        executor.submit(_noop)
    return executor


def _pool(n_workers: int):
    from concurrent.futures import ProcessPoolExecutor

    started = _started.pop("pool", None)
    if started is not None:
        return started
    ctx = _forkserver_context()
    return ProcessPoolExecutor(
        max_workers=n_workers,
        mp_context=ctx,
        initializer=_worker_init,
        initargs=(os.getpid(),),
    )


def terminate_pool(executor) -> None:
    """End a pool's workers now. ``ProcessPoolExecutor`` has no public way to stop running
    tasks before Python 3.14's ``terminate_workers``, so its process table is used."""
    processes = list((getattr(executor, "_processes", None) or {}).values())
    for proc in processes:
        with contextlib.suppress(Exception):
            proc.terminate()
    executor.shutdown(wait=False, cancel_futures=True)
    for proc in processes:
        with contextlib.suppress(Exception):
            proc.join(timeout=5)


def run_pool(task: Callable, tasks: Mapping[int, tuple], n_workers: int, collect) -> None:
    """``task(*tasks[i])`` for every ``i`` on ``n_workers`` local worker processes (in the
    order of ``tasks``); ``collect(i)`` in this process as each finishes. A worker's
    exception, or an interrupt here, ends every worker and propagates."""
    from concurrent.futures import FIRST_COMPLETED, wait

    executor = _pool(n_workers)
    try:
        pending = {executor.submit(task, *args): i for i, args in tasks.items()}
        while pending:
            done, _ = wait(pending, timeout=1.0, return_when=FIRST_COMPLETED)
            for future in done:
                i = pending.pop(future)
                future.result()  # a worker's exception surfaces here
                collect(i)
    except BaseException:
        terminate_pool(executor)
        raise
    executor.shutdown(wait=True)


def run_dask(
    task: Callable, tasks: Mapping[int, tuple], names: Mapping[int, str], address, collect
) -> None:
    """``task(*tasks[i])`` for every ``i`` on the Dask scheduler at ``address`` (task key
    ``names[i]``); ``collect(i)`` here as each finishes; on an error or an interrupt the
    remaining tasks are cancelled."""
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
                fut.result()
                collect(futures[fut])
        except BaseException:
            client.cancel(list(futures))
            raise
