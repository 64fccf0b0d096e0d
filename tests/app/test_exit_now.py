"""``python -m validate`` leaves without the interpreter's teardown (validate/__main__.py,
``exit_now``), and still does what a normal exit does for others."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

_SCRIPT = """
import atexit, logging, sys, threading, time
from validate.__main__ import exit_now

log = logging.getLogger("t")
log.addHandler(logging.FileHandler(sys.argv[2]))
log.setLevel(logging.INFO)
log.info("logged before the exit")
atexit.register(lambda: print("atexit ran", flush=True))
worker = threading.Thread(target=lambda: (time.sleep(0.2), print("thread joined", flush=True)))
worker.start()
sys.stdout.write("buffered, not flushed")
code = sys.argv[1]
exit_now(None if code == "none" else int(code) if code.lstrip("-").isdigit() else code)
"""


@pytest.mark.parametrize(
    ("code", "status"), [("none", 0), ("0", 0), ("3", 3), ("130", 130), ("256", 0), ("-1", 255)]
)
def test_exit_status_and_what_a_normal_exit_does(tmp_path, code, status):
    logfile = tmp_path / "app.log"
    out = subprocess.run(
        [sys.executable, "-c", _SCRIPT, code, str(logfile)],
        capture_output=True,
        text=True,
        timeout=60,
        env={k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"},
    )
    assert out.returncode == status
    assert "thread joined" in out.stdout  # non-daemon threads joined first
    assert "atexit ran" in out.stdout
    assert "buffered, not flushed" in out.stdout  # the streams flushed
    assert logfile.read_text() == "logged before the exit\n"  # logging's handlers closed


def test_a_message_is_printed_with_status_1(tmp_path):
    out = subprocess.run(
        [sys.executable, "-c", _SCRIPT, "bad input", str(tmp_path / "log")],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 1
    assert "bad input" in out.stderr
