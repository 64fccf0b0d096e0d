"""The tracking worker is always ended: a SIGTERM it swallows (one landing inside the import
machinery while it imports MLflow is reported as "exception ignored" and lost) must not leave
the app waiting for it at exit."""

from __future__ import annotations

import multiprocessing
import signal
import time

from validate.tracking_worker import _stop


def _deaf(ready) -> None:  # pragma: no cover - runs in the child
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    ready.set()
    time.sleep(60)


def test_a_worker_that_ignores_sigterm_is_killed():
    ctx = multiprocessing.get_context("spawn")
    ready = ctx.Event()
    process = ctx.Process(target=_deaf, args=(ready,), daemon=False)
    process.start()
    assert ready.wait(60), "the child did not start"
    t0 = time.perf_counter()
    _stop(process, grace_s=1.0)
    assert not process.is_alive()
    assert process.exitcode == -signal.SIGKILL
    assert time.perf_counter() - t0 < 10
