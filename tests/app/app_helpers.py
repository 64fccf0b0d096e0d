"""Helpers of the app tests: run ``python -m validate`` as a user would, read the store."""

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


def start_validate(root: Path, *args: str) -> subprocess.Popen:
    """``python -m validate *args`` started in ``root`` as :func:`run_validate` runs it, not
    waited for (stdout discarded, stderr piped)."""
    return subprocess.Popen(
        [sys.executable, "-m", "validate", *args],
        cwd=root,
        env=_user_env(root),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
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
