"""Many processes into one fresh tracking store, and a store killed while it is first made.

Twelve processes import MLflow, wait for a start signal and then, within about a millisecond
of each other, each log a parent run with one child through :class:`validate.tracking.Session`,
the path single runs and cases take (the sweep callback opens the store with the same
:func:`validate.tracking.open_experiment`). None of them finds the store made: they race to
create it, which corrupts a SQLite database unless one process creates it under the lock.
Every run must land FINISHED, none lost or duplicated, and the database must stay sound.
"""

from __future__ import annotations

import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from tracking_helpers import memory_tmp_fixture, runs_of

from validate import tracking

memory_tmp = memory_tmp_fixture()

N_PROCESSES = 12

RACER = textwrap.dedent(
    """
    import sys, time, warnings
    from pathlib import Path
    warnings.filterwarnings("ignore", category=DeprecationWarning)
    from validate import tracking
    import mlflow.store.tracking.sqlalchemy_store  # imported before the start signal
    store = tracking.resolve_store(sys.argv[1])
    go, name = Path(sys.argv[2]), sys.argv[3]
    print("READY", flush=True)
    while not go.exists():
        time.sleep(0.001)
    session = tracking.Session(store, "race")
    session.ready()
    session.start_parent(name, {"case": "race"}, params={"who": name}, case_key=name)
    session.log_child(name + "-child", "hash-" + name, {"who": name}, {"x": 1.0}, {})
    print("RUNS", session.finish("FINISHED", metrics={"done": 1.0}), flush=True)
    """
)


def race(folder: Path, n: int) -> tuple[tracking.Store, list[str]]:
    """``n`` racers into the fresh store ``folder/shared/mlflow.db``: the store and the parent
    run id each reported."""
    store = tracking.resolve_store(f"sqlite:///{(folder / 'shared' / 'mlflow.db').as_posix()}")
    script, go = folder / "racer.py", folder / "go"
    script.write_text(RACER)
    procs = [
        subprocess.Popen(
            [sys.executable, str(script), store.tracking_uri, str(go), f"job{i}"],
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
        assert not store.sqlite_path.exists()
        go.touch()
        outputs = [p.communicate(timeout=300) for p in procs]
    finally:
        for proc in procs:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    for proc, (_, err) in zip(procs, outputs, strict=True):
        assert proc.returncode == 0, err[-3000:]
    reported = [line.split()[1] for out, _ in outputs for line in out.splitlines()]
    return store, reported


def assert_sound(db: Path) -> None:
    """SQLite's integrity check passes, one schema version, one experiment ``race``, and no
    scratch database of a creator left beside it."""
    with sqlite3.connect(db) as con:
        assert con.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        assert con.execute("SELECT count(*) FROM alembic_version").fetchone() == (1,)
        names = [n for (n,) in con.execute("SELECT name FROM experiments")]
    assert names.count("race") == 1
    assert not list(db.parent.glob(f"{db.name}.creating-*"))


@pytest.mark.slow  # twelve interpreters importing MLflow on two cores: 15-30 s
def test_twelve_processes_into_one_fresh_store(memory_tmp):
    check_race(memory_tmp, N_PROCESSES)


def test_three_processes_into_one_fresh_store(memory_tmp):
    """The same race with fewer processes, in the default suite: without the lock three
    creators already collide in MLflow's migrations (a process then finds no experiment or
    a half-migrated schema)."""
    check_race(memory_tmp, 3)


def check_race(folder: Path, n: int) -> None:
    store, reported = race(folder, n)
    assert len(reported) == n
    client = tracking.open_experiment(store, "race")[0]
    parents, children = runs_of(client, "race")
    # none lost, none duplicated, every one ended
    assert sorted(r.info.run_name for r in parents) == sorted(f"job{i}" for i in range(n))
    assert {r.info.run_id for r in parents} == set(reported)
    assert len(children) == n
    assert {c.data.tags["mlflow.parentRunId"] for c in children} == set(reported)
    assert {r.info.status for r in parents + children} == {"FINISHED"}
    for parent in parents:
        assert parent.data.params == {"who": parent.info.run_name}
        assert parent.data.metrics == {"done": 1.0}
    assert_sound(store.sqlite_path)
    # and the store is usable afterwards
    session = tracking.Session(store, "race")
    session.ready()
    session.start_parent("after", {})
    after = session.finish("FINISHED")
    assert client.get_run(after).info.status == "FINISHED"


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
    assert {r.info.experiment_id for r in runs} == {
        client.get_experiment_by_name(tracking.DEFAULT_EXPERIMENT).experiment_id
    }


CREATOR = textwrap.dedent(
    """
    import sys, warnings
    warnings.filterwarnings("ignore", category=DeprecationWarning)
    from validate import tracking
    tracking.open_experiment(tracking.resolve_store(sys.argv[1]), "first")
    print("CREATED", flush=True)
    """
)


def _scratch_databases_with_content(folder: Path) -> list[Path]:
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


def test_a_store_killed_during_its_first_migration_is_not_left_half_made(memory_tmp):
    """SIGKILL while MLflow's first migrations run: the database is made beside its place and
    renamed in whole, so the next process finds no half-migrated database (which MLflow could
    never open again) and creates it anew, removing the killed creator's scratch file."""
    store = tracking.resolve_store(None, memory_tmp)
    folder = store.sqlite_path.parent
    proc = subprocess.Popen(
        [sys.executable, "-c", CREATOR, store.tracking_uri], stdout=subprocess.PIPE, text=True
    )
    try:
        deadline = time.monotonic() + 120
        scratch = []
        while time.monotonic() < deadline and proc.poll() is None:
            scratch = _scratch_databases_with_content(folder)
            if scratch:
                break
            time.sleep(0.002)
        assert scratch, "the migration never started in a scratch file"
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == -signal.SIGKILL  # killed before it had finished
    assert not store.sqlite_path.exists()  # nothing half-made in place
    assert any(folder.glob("mlflow.db.creating-*"))  # the killed one's scratch is still there

    client, experiment_id = tracking.open_experiment(store, "first")  # the next process
    assert client.get_experiment(experiment_id).name == "first"
    with sqlite3.connect(store.sqlite_path) as db:
        assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        names = {r[0] for r in db.execute("SELECT name FROM experiments")}
    assert names == {"Default", "first"}
    assert not list(folder.glob("mlflow.db.creating-*"))  # the killed one's too
