"""An ``mlflow server`` for the tests that read a store through MLflow's REST API or its UI:
a free port on 127.0.0.1, the server on a store, its readiness, and small JSON helpers."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Iterator
from pathlib import Path

import pytest

SERVER_START_TIMEOUT_S = 90.0  # start-up takes a few seconds; generous for a loaded CI box


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def get_json(base: str, endpoint: str, **query) -> dict:
    url = f"{base}{endpoint}?{urllib.parse.urlencode(query)}" if query else f"{base}{endpoint}"
    with urllib.request.urlopen(url, timeout=10) as response:
        return json.loads(response.read())


def post_json(base: str, path: str, body: dict) -> dict:
    request = urllib.request.Request(
        f"{base}{path}",
        data=json.dumps(body).encode(),
        headers={"Content-Type": "application/json"},
        method="POST",
    )
    with urllib.request.urlopen(request, timeout=10) as response:
        return json.loads(response.read())


def wait_until_ready(
    base: str, proc: subprocess.Popen, log: Path, timeout: float = SERVER_START_TIMEOUT_S
) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            pytest.fail(f"mlflow server exited with {proc.returncode}: {log.read_text()[-3000:]}")
        try:
            with urllib.request.urlopen(f"{base}/health", timeout=2) as response:
                if response.status == 200:
                    return
        except (urllib.error.URLError, ConnectionError, TimeoutError):
            pass
        time.sleep(0.25)
    pytest.fail(f"mlflow server not ready after {timeout} s: {log.read_text()[-3000:]}")


def metrics_of(run: dict) -> dict[str, float]:
    return {m["key"]: m["value"] for m in run["data"].get("metrics", [])}


def tags_of(run: dict) -> dict[str, str]:
    return {t["key"]: t["value"] for t in run["data"].get("tags", [])}


@contextlib.contextmanager
def serve(
    backend_store_uri: str,
    artifact_root: Path,
    log: Path,
    env=None,
    timeout: float = SERVER_START_TIMEOUT_S,
) -> Iterator[str]:
    """``mlflow server`` on 127.0.0.1 (a free port) on the given store, until the block ends;
    yields its base URL once it answers ``/health``. Its output goes to ``log``."""
    port = free_port()
    base = f"http://127.0.0.1:{port}"
    environment = os.environ if env is None else env
    with open(log, "w") as log_handle:
        server = subprocess.Popen(
            [
                sys.executable, "-m", "mlflow", "server",
                "--host", "127.0.0.1", "--port", str(port), "--workers", "1",
                "--backend-store-uri", backend_store_uri,
                "--default-artifact-root", str(artifact_root),
            ],
            stdout=log_handle,
            stderr=subprocess.STDOUT,
            # The server's background job runner (two more processes) is not needed to read
            # runs and roughly doubles the start-up time on two cores.
            env={**environment, "MLFLOW_SERVER_ENABLE_JOB_EXECUTION": "false"},
            start_new_session=True,  # its own process group, so its workers stop with it
        )  # fmt: skip
    try:
        started = time.monotonic()
        wait_until_ready(base, server, log, timeout)
        print(f"mlflow server ready after {time.monotonic() - started:.1f} s")
        yield base
    finally:
        os.killpg(server.pid, signal.SIGTERM)
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(server.pid, signal.SIGKILL)
            server.wait(timeout=10)
