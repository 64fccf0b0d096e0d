"""Failures end honestly (issue 25): after SIGINT (twice), SIGTERM, SIGHUP or SIGKILL of a
running case no process of its tree outlives it by more than 10 s, and the invocation's runs
end KILLED (after SIGKILL, nothing can run in the killed process: the next invocation ends
them); a tracking store that fails while it is created ends the case with exit 3 and one
line naming the store, after its files are written; ``HYDRA_FULL_ERROR`` adds a traceback
and changes no exit code."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import time
from pathlib import Path

import psutil
import pytest
from app_helpers import start_validate, store_runs

from disks import small_tmpfs

#: A case whose simulations take about a second each (a long approach), on two workers.
SLOW_CASE = ("+case=tno", "case.seeds=[1,2,3]", "scenario.approach_m=4000", "case.n_jobs=2")


def _start(root: Path, *args: str, **env) -> subprocess.Popen:
    return start_validate(root, *args, new_session=True, **env)  # a job of its own, as in a shell


def _until_a_simulation_runs(proc: subprocess.Popen, timeout: float = 120.0) -> list[int]:
    """Wait until the case has finished its first simulation; the pids of its tree."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        line = proc.stderr.readline()
        if not line:
            break
        if line.startswith("[1/"):
            return [p.pid for p in psutil.Process(proc.pid).children(recursive=True)]
    raise AssertionError("the case never finished a simulation")


def _alive(pids: list[int]) -> list[int]:
    alive = []
    for pid in pids:
        try:
            if psutil.Process(pid).status() != psutil.STATUS_ZOMBIE:
                alive.append(pid)
        except psutil.NoSuchProcess:
            pass
    return alive


@pytest.mark.parametrize(
    ("signals", "code", "status"),
    [
        pytest.param(  # a second Ctrl-C while it stops
            (signal.SIGINT, signal.SIGINT), 130, "KILLED", marks=pytest.mark.slow
        ),
        ((signal.SIGHUP,), 130, "KILLED"),  # the terminal closed
        ((signal.SIGKILL,), -signal.SIGKILL, "RUNNING"),  # nothing runs in a killed process
    ],
    ids=["sigint-twice", "sighup", "sigkill"],
)
def test_no_process_of_a_case_outlives_it(tmp_path, signals, code, status):
    proc = _start(tmp_path, *SLOW_CASE)
    tree = _until_a_simulation_runs(proc)
    assert len(tree) >= 2, tree  # the workers (and the fork server) are running
    for n, sig in enumerate(signals):
        if n:
            time.sleep(0.3)
        if sig == signal.SIGKILL:
            os.kill(proc.pid, sig)  # the app only: its workers must notice by themselves
        else:
            os.killpg(proc.pid, sig)  # the whole job, as a terminal sends it
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == code, err
    deadline = time.monotonic() + 10
    while _alive(tree) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert _alive(tree) == [], err
    parents = [r for r in store_runs(tmp_path) if "mlflow.parentRunId" not in r.data.tags]
    assert [r.info.status for r in parents] == [status], err
    assert "Traceback" not in err


@pytest.fixture
def small_disk(tmp_path):
    """A 256 kB tmpfs, where this process may mount one (root on Linux); else skipped."""
    with small_tmpfs(tmp_path / "small", "256k") as mount:
        yield mount


@pytest.mark.parametrize("full_error", ["", "1"])
def test_a_full_disk_while_the_store_is_created_ends_with_exit_3(tmp_path, small_disk, full_error):
    """The store cannot be created (its disk is full): the case still writes every file, then
    exits 3 within seconds with one line naming the store; no scratch file is left beside it;
    with HYDRA_FULL_ERROR=1 the same code, after a traceback."""
    store = small_disk / "store" / "mlflow.db"
    t0 = time.monotonic()
    proc = _start(
        tmp_path,
        "+case=tno",
        "case.seeds=[1]",
        f"tracking.uri=sqlite:///{store}",
        f"hydra.run.dir={tmp_path / 'out'}",
        HYDRA_FULL_ERROR=full_error,
    )
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 3, err
    assert time.monotonic() - t0 < 60
    last = err.strip().splitlines()[-1]
    assert last.startswith("error: tracking store sqlite:///") and str(store) in last, err
    assert ("Traceback" in err) == (full_error == "1"), err
    assert (tmp_path / "out" / "scorecard.csv").is_file()  # every file of the case written
    leftovers = [p.name for p in store.parent.iterdir() if "creating" in p.name]
    assert leftovers == []
    shutil.rmtree(store.parent, ignore_errors=True)


@pytest.mark.slow
def test_a_full_disk_under_the_output_folder_names_it_and_leaves_no_scratch(tmp_path, small_disk):
    """The case's own files cannot be written (its output folder's disk is full): exit 3
    with one line naming the folder, no temporary file left beside the files written."""
    out = small_disk / "out"
    proc = _start(tmp_path, "+case=tno", "case.seeds=[1]", "tracking=off", f"hydra.run.dir={out}")
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 3, err
    assert err.strip().splitlines()[-1] == f"error: cannot write {out}: No space left on device"
    assert "Error executing job" not in err
    assert [p for p in out.rglob("*") if "tmp" in p.name] == []
