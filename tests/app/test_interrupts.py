"""Interrupts and abandoned runs (issue 10): SIGINT/SIGTERM end the invocation's runs KILLED
with exit code 130, every time; a run left RUNNING by a process that died is closed KILLED by
the next invocation, which says so in one line."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from app_helpers import store_runs

TRIES = 10


def _start(root: Path, *args: str) -> subprocess.Popen:
    env = {**os.environ, "VBISIM_ROOT": str(root)}
    env.pop("HYDRA_FULL_ERROR", None)
    return subprocess.Popen(
        [sys.executable, "-m", "validate", *args],
        cwd=root,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _wait_for_line(proc: subprocess.Popen, needle: str, timeout: float = 120.0) -> list[str]:
    """Read stderr until a line contains ``needle``; return the lines read."""
    lines, t0 = [], time.monotonic()
    while time.monotonic() - t0 < timeout:
        line = proc.stderr.readline()
        if not line:
            break
        lines.append(line)
        if needle in line:
            return lines
    raise AssertionError(f"{needle!r} never appeared: {''.join(lines)}")


@pytest.mark.slow
def test_sigint_during_a_case_ends_killed_with_exit_130_every_time(tmp_path):
    """Ten interrupts at different moments of a case: in a simulation's compiled kernel,
    between simulations, while logging. Each ends exit 130, parent and every child KILLED or
    FINISHED (never RUNNING or FAILED), and no SystemError/internal error."""
    outcomes = []
    for i in range(TRIES):  # one store for all tries: its tables are created once
        seen = {r.info.run_id for r in store_runs(tmp_path)} if i else set()
        proc = _start(
            tmp_path,
            "+case=tno",
            "case.seeds=[1,2]",
            "case.resume=false",  # a new parent each time, not the last try's continued
            "scenario.approach_m=1500",  # about a second of kernel time per simulation
            f"hydra.run.dir={tmp_path / f'run{i}'}",
        )
        _wait_for_line(proc, "[1/")  # the parent run exists and a child has been logged
        time.sleep(0.15 * i)  # spread the moment over the next simulations
        sig = signal.SIGTERM if i % 5 == 4 else signal.SIGINT
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=120)
        # this try's runs (their pid tag is the tracking worker's, not the app's)
        runs = [r for r in store_runs(tmp_path) if r.info.run_id not in seen]
        statuses = sorted(r.info.status for r in runs)
        parent = [r for r in runs if "mlflow.parentRunId" not in r.data.tags]
        outcomes.append((proc.returncode, statuses))
        assert proc.returncode == 130, err
        assert "SystemError" not in err and "unexpected" not in err, err
        assert len(parent) == 1 and parent[0].info.status == "KILLED", statuses
        assert all(s in ("FINISHED", "KILLED") for s in statuses), statuses
    assert len(outcomes) == TRIES


def test_sigkilled_run_is_closed_by_the_next_invocation(tmp_path):
    """SIGKILL leaves the case's parent RUNNING (nothing can run in the killed process); the
    next tracked invocation marks it KILLED and says so in one line."""
    proc = _start(tmp_path, "+case=tno", "case.seeds=[1,2]", f"hydra.run.dir={tmp_path / 'run1'}")
    _wait_for_line(proc, "[1/")
    proc.kill()
    proc.communicate(timeout=60)
    before = {r.info.run_id: r.info.status for r in store_runs(tmp_path)}
    # Nothing runs in the killed process. The tracking worker (a separate process) sees the
    # app die and closes its parent FAILED; a run it could not close stays RUNNING until the
    # next invocation closes it (closed=KILLED below). Either way none may stay RUNNING.
    assert before and set(before.values()) <= {"RUNNING", "FAILED", "FINISHED"}

    second = _start(
        tmp_path,
        "vehicle=sprung_mass",
        "bridge=rigid",
        "road=smooth",
        "scenario.approach_m=0",
        "scenario.run_m=5",
        f"hydra.run.dir={tmp_path / 'run2'}",
    )
    _, err = second.communicate(timeout=180)
    assert second.returncode == 0, err
    notes = [ln for ln in err.splitlines() if "left RUNNING" in ln]
    if "RUNNING" in before.values():
        assert len(notes) == 1 and str(proc.pid) in notes[0], err
    after = {r.info.run_id: r.info.status for r in store_runs(tmp_path)}
    assert "RUNNING" not in after.values()
    for run_id, status in before.items():
        if status == "RUNNING":
            assert after[run_id] == "KILLED"
