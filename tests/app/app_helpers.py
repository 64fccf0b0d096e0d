"""Helpers of the app tests: run ``python -m validate`` as a user would, read the store."""

import json
import os
import subprocess
import sys
from pathlib import Path


def _user_env(root: Path) -> dict:
    env = {**os.environ, "VBISIM_ROOT": str(root), "HYDRA_FULL_ERROR": ""}
    env.pop("HYDRA_FULL_ERROR")
    return env


def run_validate(root: Path, *args: str, timeout: float = 300.0) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "validate", *args],
        cwd=root,
        env=_user_env(root),
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def start_validate(root: Path, *args: str, new_session: bool = False, **env) -> subprocess.Popen:
    """``python -m validate *args`` started in ``root`` as :func:`run_validate` runs it, not
    waited for (stdout discarded, stderr piped); ``new_session``: in a process group of its
    own; ``env``: variables to set (``HYDRA_FULL_ERROR="1"`` ...)."""
    return subprocess.Popen(
        [sys.executable, "-m", "validate", *args],
        cwd=root,
        env={**_user_env(root), **env},
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=new_session,
    )


def store_runs(root: Path):
    """All runs of every experiment in the embedded store under ``root`` ([] if none)."""
    db = root / "mlruns" / "mlflow.db"
    if not db.exists():
        return []
    from mlflow import MlflowClient

    client = MlflowClient(f"sqlite:///{db}")
    runs = []
    for exp in client.search_experiments():
        runs += client.search_runs([exp.experiment_id])
    return runs


_PROBE = """
import atexit, json, sys
{setup}
def _report():
    sys.__stdout__.write("\\n{tag} " + json.dumps({report}) + "\\n")
    sys.__stdout__.flush()
atexit.register(_report)
sys.argv = ["validate", *json.loads(sys.argv[1])]
import runpy
runpy.run_module("validate", run_name="__main__", alter_sys=True)
"""


def probe_validate(root: Path, args, report: str, setup: str = "", timeout: float = 120.0):
    """``python -m validate *args`` in ``root`` as :func:`run_validate` runs it, in an
    interpreter that first runs ``setup`` and, at exit, prints the JSON of the expression
    ``report``. Returns the completed process and that value."""
    tag = "PROBE-REPORT"
    proc = subprocess.run(
        [sys.executable, "-c", _PROBE.format(setup=setup, tag=tag, report=report),
         json.dumps(list(args))],
        cwd=root,
        env=_user_env(root),
        capture_output=True,
        text=True,
        timeout=timeout,
    )  # fmt: skip
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith(tag + " ")]
    assert lines, f"no probe report; stdout={proc.stdout[-500:]!r} stderr={proc.stderr[-500:]!r}"
    return proc, json.loads(lines[-1].removeprefix(tag + " "))
