"""SIGINT and SIGTERM as an orderly stop: the invocation's runs end KILLED, exit code 130.

Python raises ``KeyboardInterrupt`` wherever the main thread happens to be when a signal
arrives. Inside a call into a numba-compiled kernel that can surface as
``SystemError: CPUDispatcher(...) returned a result with an exception set`` (the dispatcher
returns a result while the interrupt is pending), which the app would report as an internal
error and the tracking store as FAILED. So the handler installed by :func:`install` only
records the signal while a :func:`deferred` block runs (a simulation: the kernels and the
numpy work around them) and raises ``KeyboardInterrupt`` when the block ends, i.e. between
kernel calls; outside such blocks it raises at once, as Python's default handler does.
SIGTERM and SIGHUP (a closed terminal) are treated like SIGINT, so all end with the same
records and exit code. While the app ends its runs after an interrupt (:func:`ignored`), a
second signal is noted and ignored, so that the runs still end KILLED.
"""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
from collections.abc import Iterator

SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
_state = {"installed": False, "depth": 0, "pending": None, "noted": False, "ignoring": False}


def install() -> None:
    """Install the handler for SIGINT and SIGTERM (main thread only; idempotent). A signal
    the parent process set to be ignored stays ignored."""
    if _state["installed"] or threading.current_thread() is not threading.main_thread():
        return
    for signum in SIGNALS:
        if signal.getsignal(signum) == signal.SIG_IGN:
            continue
        signal.signal(signum, _handler)
    _state["installed"] = True


def _handler(signum: int, frame) -> None:
    if _state["ignoring"]:
        print("already stopping: ending the runs", file=sys.stderr, flush=True)
        return
    _state["pending"] = signum
    if _state["depth"] == 0:
        _state["pending"] = None
        raise KeyboardInterrupt
    if not _state["noted"]:
        _state["noted"] = True
        print(
            f"{signal.Signals(signum).name} received: stopping after the current simulation",
            file=sys.stderr,
            flush=True,
        )


def pending() -> int | None:
    """The signal recorded inside a deferred block and not yet raised, else None."""
    return _state["pending"]


def check() -> None:
    """Raise ``KeyboardInterrupt`` now if a signal is pending (a safe point)."""
    if _state["pending"] is not None:
        _state["pending"] = None
        raise KeyboardInterrupt


@contextlib.contextmanager
def deferred() -> Iterator[None]:
    """A block during which SIGINT/SIGTERM are recorded, then raised when it ends."""
    _state["depth"] += 1
    try:
        yield
    finally:
        _state["depth"] -= 1
    if _state["depth"] == 0:
        check()


@contextlib.contextmanager
def ignored() -> Iterator[None]:
    """A block (the app ending its runs and processes) that a further SIGINT, SIGTERM or
    SIGHUP does not interrupt; one line says so."""
    before = _state["ignoring"]
    _state["ignoring"] = True
    try:
        yield
    finally:
        _state["ignoring"] = before
