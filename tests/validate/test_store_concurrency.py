"""Many processes into one fresh tracking store (issue 10, "Store safety").

Twelve processes import MLflow, wait for a start signal and then, within about a millisecond of
each other, each open a parent run with one child through :class:`validate.tracking.Tracker`,
the same path every entry point of the app takes (single run, case, multirun callback). The
store is created by none of them beforehand. Every run must end FINISHED, none may be lost or
duplicated, and the store must stay usable (integrity check, one more run afterwards).
"""

from __future__ import annotations

import sqlite3
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

N_PROCESSES = 12

RACER = textwrap.dedent(
    """
    import sys, time
    from pathlib import Path
    import warnings
    warnings.filterwarnings("ignore", category=DeprecationWarning)
    from validate import tracking
    import mlflow.store.tracking.sqlalchemy_store  # imported before the start signal
    store = tracking.resolve_store(sys.argv[1])
    go = Path(sys.argv[2])
    name = sys.argv[3]
    print("READY", flush=True)
    while not go.exists():
        time.sleep(0.001)
    tracker = tracking.Tracker(store, root=Path(sys.argv[4]))
    parent = tracker.start_parent("race", name, tags={"case": "race"}, params={"who": name})
    child = tracker.log_child(parent, name + "-child", metrics={"x": 1.0})
    tracker.finish(parent, "FINISHED", metrics={"done": 1.0})
    print("RUNS", parent, child, flush=True)
    """
)


def _race(tmp_path: Path, n: int) -> tuple[str, list[tuple[str, str]]]:
    uri = f"sqlite:///{(tmp_path / 'shared' / 'mlflow.db').as_posix()}"
    script, go = tmp_path / "racer.py", tmp_path / "go"
    script.write_text(RACER)
    procs = [
        subprocess.Popen(
            [sys.executable, str(script), uri, str(go), f"job{i}", str(tmp_path)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for i in range(n)
    ]
    try:
        for proc in procs:
            line = proc.stdout.readline().strip()
            assert line == "READY", proc.stderr.read()[-2000:]
        go.touch()
        outputs = [p.communicate(timeout=300) for p in procs]
    finally:
        for proc in procs:
            if proc.poll() is None:
                proc.kill()
    for proc, (_, err) in zip(procs, outputs, strict=True):
        assert proc.returncode == 0, err[-3000:]
    return uri, outputs


def test_twelve_processes_into_one_fresh_store(tmp_path):
    uri, outputs = _race(tmp_path, N_PROCESSES)
    reported = [line.split()[1:] for out, _ in outputs for line in out.splitlines()]
    assert len(reported) == N_PROCESSES

    from mlflow import MlflowClient

    client = MlflowClient(uri)
    experiment = client.get_experiment_by_name("race")
    runs = client.search_runs([experiment.experiment_id], max_results=1000)
    parents = [r for r in runs if "mlflow.parentRunId" not in r.data.tags]
    children = [r for r in runs if "mlflow.parentRunId" in r.data.tags]
    # none lost, none duplicated, every one ended
    assert sorted(r.info.run_name for r in parents) == sorted(f"job{i}" for i in range(12))
    assert len(children) == N_PROCESSES
    assert {r.info.status for r in runs} == {"FINISHED"}
    assert {r.info.run_id for r in parents} == {p for p, _ in reported}
    assert {c.data.tags["mlflow.parentRunId"] for c in children} == {p for p, _ in reported}
    # one experiment of that name, one schema version, a sound database
    db = tmp_path / "shared" / "mlflow.db"
    with sqlite3.connect(db) as con:
        assert con.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        assert con.execute("SELECT count(*) FROM alembic_version").fetchone() == (1,)
        names = [n for (n,) in con.execute("SELECT name FROM experiments")]
    assert names.count("race") == 1
    # and the store is usable afterwards
    from validate import tracking

    tracker = tracking.Tracker(tracking.resolve_store(uri), root=tmp_path)
    run = tracker.start_parent("race", "after")
    tracker.finish(run, "FINISHED")
    assert tracker.status(run) == "FINISHED"


@pytest.mark.slow
def test_twelve_cli_runs_into_one_fresh_store(tmp_path):
    """The same guarantee end to end: twelve ``python -m validate`` started together."""
    import os

    db = tmp_path / "cli" / "mlflow.db"
    env = {**os.environ, "VBISIM_ROOT": str(tmp_path)}
    env.pop("HYDRA_FULL_ERROR", None)
    procs = [
        subprocess.Popen(
            [
                sys.executable,
                "-m",
                "validate",
                f"speed_kmh={40 + i}",
                f"tracking.uri=sqlite:///{db.as_posix()}",
                "output.plots=false",
                f"hydra.run.dir={tmp_path / f'run{i}'}",
            ],
            cwd=tmp_path,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for i in range(N_PROCESSES)
    ]
    outputs = [p.communicate(timeout=900) for p in procs]
    for proc, (_, err) in zip(procs, outputs, strict=True):
        assert proc.returncode == 0, err[-3000:]
    from mlflow import MlflowClient

    client = MlflowClient(f"sqlite:///{db.as_posix()}")
    runs = []
    for exp in client.search_experiments():
        runs += client.search_runs([exp.experiment_id], max_results=1000)
    assert len(runs) == N_PROCESSES
    assert {r.info.status for r in runs} == {"FINISHED"}
    assert sorted(float(r.data.params["speed_kmh"]) for r in runs) == [40.0 + i for i in range(12)]


CREATOR = textwrap.dedent(
    """
    import sys, warnings
    warnings.filterwarnings("ignore", category=DeprecationWarning)
    from validate import tracking
    tracking.prepare(tracking.resolve_store(sys.argv[1]), "first")
    print("CREATED", flush=True)
    """
)


def _scratch_databases_with_content(folder):
    """The scratch databases (not their journals, which SQLite creates and deletes around each
    transaction) that hold pages already. A file may vanish between listing and stat: the
    journal at a commit, the database at its rename."""
    found = []
    for path in folder.glob("mlflow.db.creating-*"):
        if path.name.endswith(("-journal", "-wal", "-shm")):
            continue
        try:
            if path.stat().st_size:
                found.append(path)
        except FileNotFoundError:
            pass
    return found


def test_a_store_killed_during_its_first_migration_is_not_left_half_made(tmp_path):
    """SIGKILL while MLflow's first migrations run (several seconds): the database is made
    beside its place and renamed in whole, so the next process finds no half-migrated
    database (which MLflow could never open again) and creates it anew."""
    import signal
    import time

    uri = f"sqlite:///{tmp_path / 'mlruns' / 'mlflow.db'}"
    proc = subprocess.Popen([sys.executable, "-c", CREATOR, uri], stdout=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    scratch = []
    while time.monotonic() < deadline and proc.poll() is None:
        scratch = _scratch_databases_with_content(tmp_path / "mlruns")
        if scratch:
            break
        time.sleep(0.005)
    assert scratch, "the migration never started in a scratch file"
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    assert not (tmp_path / "mlruns" / "mlflow.db").exists()  # nothing half-made in place

    again = subprocess.run(
        [sys.executable, "-c", CREATOR, uri], capture_output=True, text=True, timeout=300
    )
    assert again.returncode == 0, again.stderr[-3000:]
    assert "CREATED" in again.stdout
    with sqlite3.connect(tmp_path / "mlruns" / "mlflow.db") as db:
        assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        names = {r[0] for r in db.execute("SELECT name FROM experiments")}
    assert names == {"Default", "first"}
    assert not list((tmp_path / "mlruns").glob("mlflow.db.creating-*"))  # the killed one's too
