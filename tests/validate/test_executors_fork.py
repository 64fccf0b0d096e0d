"""Case workers and the tracking worker forked from the app (validate.cases.executors)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading

import pytest

from validate.cases import executors


def _worker_state() -> tuple:
    blocked = signal.pthread_sigmask(signal.SIG_BLOCK, [])
    return (
        os.getppid(),
        signal.getsignal(signal.SIGINT),
        signal.getsignal(signal.SIGTERM),
        sorted(int(s) for s in blocked & set(executors.SIGNALS)),
    )


@pytest.fixture
def no_started_pool():
    executors._started.pop("pool", None)
    yield
    pool = executors._started.pop("pool", None)
    if pool is not None:
        pool.shutdown(wait=True)


def test_workers_are_forked_from_the_app_with_their_own_signal_handlers(no_started_pool):
    if not executors.can_fork():  # a thread of another test runs here: in a fresh process
        import subprocess
        import sys

        test = f"{__file__}::test_workers_are_forked_from_the_app_with_their_own_signal_handlers"
        out = subprocess.run(
            [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", test],
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert out.returncode == 0, out.stdout[-2000:]
        assert "1 passed" in out.stdout
        return
    before = signal.pthread_sigmask(signal.SIG_BLOCK, [])
    assert executors.start_fork_server({"n_jobs": 2})
    pool = executors._started["pool"]
    assert pool._mp_context.get_start_method() == "fork"
    assert signal.pthread_sigmask(signal.SIG_BLOCK, []) == before  # unblocked again here
    seen = {}
    executors.run_pool(_worker_state, {0: (), 1: ()}, 2, lambda i: seen.setdefault(i, True))
    assert sorted(seen) == [0, 1]
    assert "pool" not in executors._started  # taken by run_pool and shut down
    # the states themselves, from a pool of the same kind
    executors.start_fork_server({"n_jobs": 2})
    pool = executors._started.pop("pool")
    try:
        ppid, sigint, sigterm, blocked = pool.submit(_worker_state).result(timeout=60)
    finally:
        pool.shutdown(wait=True)
    assert ppid == os.getpid()
    assert sigint == signal.SIG_IGN
    assert sigterm == signal.SIG_DFL
    assert blocked == []


def test_no_fork_while_a_thread_runs():
    release = threading.Event()
    thread = threading.Thread(target=release.wait)
    thread.start()
    try:
        assert not executors.can_fork()
    finally:
        release.set()
        thread.join()


def test_one_job_starts_nothing(no_started_pool):
    assert not executors.start_fork_server({"n_jobs": 1})
    assert "pool" not in executors._started


def test_tracking_worker_forked_from_a_thread_free_app(tmp_path):
    """In a process with no other thread (the app at a case's start), MLflow's worker is
    forked from it and logs as a spawned one does."""
    import subprocess
    import sys
    import textwrap

    from mlflow import MlflowClient

    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    script = textwrap.dedent(
        f"""
        import sys
        from validate.tracking_worker import BackgroundTracker
        bt = BackgroundTracker({uri!r})
        print(type(bt._process).__name__)
        bt.start_parent("forked", "case", tags={{"case": "unit"}}, params={{"speed_kmh": 1.0}})
        bt.log_child("sim0", params={{"speed_kmh": 1.0}}, metrics={{"rms_kN.FL": 2.0}})
        print(bt.finish("FINISHED", metrics={{"score.total": 1.0}}))
        """
    )
    out = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=300, check=True
    )
    kind, parent_id = out.stdout.split()
    assert kind == "ForkProcess"
    client = MlflowClient(uri)
    exp = client.get_experiment_by_name("forked")
    runs = {r.info.run_name: r for r in client.search_runs([exp.experiment_id])}
    assert runs["case"].info.run_id == parent_id
    assert runs["case"].info.status == "FINISHED"
    assert runs["sim0"].data.tags["mlflow.parentRunId"] == parent_id
    assert runs["sim0"].data.metrics["rms_kN.FL"] == 2.0


def test_cached_kernels_loaded_without_compiling():
    """A second load finds every cached signature loaded already; nothing is compiled that
    the cache does not hold (a kernel's overloads all come from the cache index)."""
    import validate.run  # noqa: F401 - the simulation kernels

    executors.load_cached_kernels()
    assert executors.load_cached_kernels() == 0


_SAME_BITS = """
import hashlib, sys
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf
from validate import schema
from validate.build import build_models
from validate.cases import executors
from vbisim.solve import simulate

if sys.argv[1] == "warm":
    executors.warm_up()
schema.register()
overrides = ["vehicle=dump_8dof", "bridge=umeda_steel_40m", "speed_kmh=60", "tracking=off"]
with initialize_config_module("validate.conf", version_base="1.3"):
    cfg = OmegaConf.to_container(compose("config", overrides=overrides), resolve=True)
m = build_models(cfg)
r = simulate(m.vehicle, m.road, m.scenario, bridge=m.bridge)
print(hashlib.sha256(r.wheel_load_N.tobytes() + r.response_w_m.tobytes()).hexdigest())
"""


def test_warmed_up_worker_gives_a_fresh_process_bits():
    """A simulation in a process warmed up for forking (kernels loaded from numba's cache,
    :func:`executors.warm_up`) gives the same bits as in a fresh process. Loading the kernels'
    helpers on their own had made the girder-bridge kernel call separately compiled copies,
    whose wheel loads differed by about 1e-13 of their size."""

    def digest(mode):
        out = subprocess.run(
            [sys.executable, "-c", _SAME_BITS, mode],
            capture_output=True,
            text=True,
            timeout=300,
            check=True,
        )
        return out.stdout.split()[-1]

    fresh = digest("fresh")
    assert digest("warm") == fresh
