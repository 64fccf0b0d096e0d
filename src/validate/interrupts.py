"""SIGINT, SIGTERM and SIGHUP as an orderly stop: the invocation's runs end KILLED, exit 130.

A ``KeyboardInterrupt`` inside a numba-compiled kernel can surface as a ``SystemError`` (an
internal error, a FAILED run), so inside a :func:`deferred` block (a simulation) the handler
records the signal and raises when the block ends; outside, at once. While the app ends its runs
(:func:`ignored`) a further signal is noted and ignored, so that the runs still end KILLED.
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
    """Install the handler (main thread only; idempotent); a signal the parent process set
    to be ignored stays ignored."""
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
    if _state["depth"] == 0:
        raise KeyboardInterrupt
    _state["pending"] = signum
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


@contextlib.contextmanager
def deferred() -> Iterator[None]:
    """A block during which SIGINT/SIGTERM are recorded, then raised when it ends."""
    _state["depth"] += 1
    try:
        yield
    finally:
        _state["depth"] -= 1
    if _state["depth"] == 0 and _state["pending"] is not None:
        _state["pending"] = None
        raise KeyboardInterrupt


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
