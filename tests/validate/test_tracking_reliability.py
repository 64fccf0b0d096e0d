"""Tracking that fails honestly: ``tracking.uri`` checked before anything runs, runs left
RUNNING by processes that died (SIGKILL) ended KILLED by the next invocation, which continues
the case it interrupted, and a store that fails while it is created or written ends the
session within seconds with ``TrackingFailed`` naming it, never a hang."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import threading
import time

import psutil
import pytest
from filelock import FileLock
from tracking_helpers import (
    copied_store,
    dead_pid,
    fill_disk,
    killed_at,
    memory_folder,
    memory_tmp_fixture,
    migrated_db,
    runs_of,
    small_tmpfs,
)

import validate.tracking.session as session_module
import validate.tracking.store as store_module
from validate import tracking
from validate.errors import TrackingFailed

memory_tmp = memory_tmp_fixture()

#: Seconds within which a failing store must end a session: issue 25 allows 10 s from the
#: cause to the exit; the failures here are local and answer at once.
FAIL_WITHIN_S = 10.0


@pytest.fixture
def store(memory_tmp, tmp_path_factory) -> tracking.Store:
    """A store of its own for each test: healing acts on every experiment of a store."""
    return copied_store(migrated_db(tmp_path_factory), memory_tmp)


# -------------------------------------------------------------- tracking.uri checked first


@pytest.mark.parametrize(
    "uri, match",
    [
        ("sqlite:///:memory:", "in-memory"),
        ("sqlite://", "in-memory"),
        ("sqlite:///file:x?mode=memory&uri=true", "in-memory"),
        ("file:///tmp/mlruns", "file path"),
        ("./mlruns", "file path"),
        ("ftp://example.org/store", "not supported"),
        ("s3://bucket/store", "not supported"),
        ("http://127.0.0.1:9", "no MLflow server"),
    ],
)
def test_unusable_uris_are_refused(uri, match):
    with pytest.raises(tracking.TrackingURIError, match=match):
        tracking.check_uri(uri)


def test_sqlite_checks_create_nothing(tmp_path):
    db = tmp_path / "new" / "deeper" / "mlflow.db"
    store = tracking.check_uri(f"sqlite:///{db}")
    assert store.sqlite_path == db and not (tmp_path / "new").exists()
    not_db = tmp_path / "notes.db"
    not_db.write_text("not a database\n")
    with pytest.raises(tracking.TrackingURIError, match="not a SQLite database"):
        tracking.check_uri(f"sqlite:///{not_db}")
    with pytest.raises(tracking.TrackingURIError, match="not a writable directory"):
        tracking.check_uri(f"sqlite:///{not_db}/mlflow.db")
    with pytest.raises(tracking.TrackingURIError, match="is not a file"):
        tracking.check_uri(f"sqlite:///{tmp_path}")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.db"]


def test_server_that_does_not_answer_fails_within_the_timeout():
    with socket.socket() as listener:  # accepts connections, never answers HTTP
        listener.bind(("127.0.0.1", 0))
        listener.listen(1)
        port = listener.getsockname()[1]
        t0 = time.monotonic()
        with pytest.raises(tracking.TrackingURIError, match="within 1 s"):
            tracking.check_uri(f"http://127.0.0.1:{port}", timeout_s=1.0)
        assert time.monotonic() - t0 < 5.0


def test_database_uri_needs_its_driver_and_a_listening_host():
    with pytest.raises(tracking.TrackingURIError, match="driver|no database answers"):
        tracking.check_uri("postgresql://u@127.0.0.1:9/mlflow", timeout_s=1.0)


# ---------------------------------------------------------- runs of processes that died


def test_process_tags_and_liveness():
    tags = tracking.process_tags()
    assert tags["pid"] == str(os.getpid()) and tags["host"] == socket.gethostname()
    assert tracking.process_alive(tags["pid"], tags["pid_start"])
    assert not tracking.process_alive(dead_pid())
    # the same pid with another start time: a later process that got the id, not ours
    assert not tracking.process_alive(tags["pid"], repr(float(tags["pid_start"]) + 1.0))
    zombie = subprocess.Popen([sys.executable, "-c", "pass"])
    while psutil.Process(zombie.pid).status() != psutil.STATUS_ZOMBIE:
        time.sleep(0.01)  # ended, not yet reaped
    try:
        assert not tracking.process_alive(str(zombie.pid))
    finally:
        zombie.wait()
    assert tracking.process_alive(None) and tracking.process_alive("garbage")  # unknown: kept


KILLED_CASE = """
    from validate import tracking
    store = tracking.resolve_store(sys.argv[1])
    other = tracking.Tracker(*tracking.open_experiment(store, "another experiment"))
    elsewhere = other.start_run("elsewhere")
    session = tracking.Session(store, "killed case")
    session.ready()
    session.start_parent("killed case (5 simulations)", {"case": "killed"}, params={"a": 1},
                         case_key="KEY")
    for k in range(3):
        session.log_child(f"sim{k}", f"hash{k}", {"speed_kmh": k}, {"rms_kN.FL": k}, {})
    while session.logged < 3:
        time.sleep(0.01)
    half = session.tracker.start_run("sim3", parent_id=session.parent_id,
                                     tags={"sim_hash": "hash3"})  # SIGKILL inside this child
    kill_me(session.parent_id, half, elsewhere)
"""


@pytest.fixture(scope="module")
def killed_case(tmp_path_factory):
    """A store in which a case was SIGKILLed while it logged its fourth of five simulations
    (its parent and that child left RUNNING, three children FINISHED), beside a RUNNING run of
    the same process in another experiment: ``(database, [parent, half child, elsewhere])``.
    Made once; each test takes a copy of the database."""
    with memory_folder(tmp_path_factory.mktemp("killed")) as folder:
        store = copied_store(migrated_db(tmp_path_factory), folder)
        ids = killed_at(folder / "killed_case.py", KILLED_CASE, store.tracking_uri)
        yield store.sqlite_path, ids


@pytest.fixture
def after_kill(killed_case, memory_tmp):
    db, ids = killed_case
    return copied_store(db, memory_tmp), ids


def test_runs_of_a_killed_process_are_ended_killed_once_and_only_those(after_kill, capsys):
    """Every run the killed process left RUNNING, in any experiment, is ended KILLED; this
    process's own, another host's and untagged runs are left alone."""
    store, dead = after_kill
    client, experiment_id = tracking.open_experiment(store, "killed case")
    tracker = tracking.Tracker(client, experiment_id)
    assert {client.get_run(r).info.status for r in dead} == {"RUNNING"}
    dead_process = client.get_run(dead[0]).data.tags["pid"]
    mine = tracker.start_run("mine")
    elsewhere = client.create_run(experiment_id, tags={"host": "another", "pid": dead_process})
    untagged = client.create_run(experiment_id, tags={})
    others = [mine, elsewhere.info.run_id, untagged.info.run_id]
    capsys.readouterr()

    assert tracker.close_abandoned_runs() == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and dead_process in err[0] and "3 run(s) KILLED" in err[0], err
    for run_id in dead:
        run = client.get_run(run_id)
        assert run.info.status == "KILLED" and run.info.end_time is not None
        assert run.data.tags["killed_by"].startswith("abandoned")
    assert {client.get_run(r).info.status for r in others} == {"RUNNING"}
    assert tracker.close_abandoned_runs() == 0  # nothing left to heal
    assert capsys.readouterr().err == ""


def test_a_case_killed_by_sigkill_is_healed_and_continued_by_the_next_invocation(
    after_kill, capsys
):
    store, (parent_id, half, _) = after_kill
    capsys.readouterr()
    session = tracking.Session(store, "killed case")
    session.ready()
    err = capsys.readouterr().err
    assert "marked 3 run(s) KILLED" in err, err
    session.start_parent("killed case (5 simulations)", {"case": "killed"}, case_key="KEY")
    for k in range(5):
        session.log_child(f"sim{k}", f"hash{k}", {"speed_kmh": k}, {"rms_kN.FL": k}, {})
    assert session.finish("FINISHED") == parent_id
    assert session.resumed and session.logged == 2
    client = session.tracker.client
    parents, children = runs_of(client, "killed case")
    assert [(p.info.run_id, p.info.status) for p in parents] == [(parent_id, "FINISHED")]
    assert parents[0].data.tags["pid"] == str(os.getpid())  # now this process's run
    assert sorted(c.data.tags["sim_hash"] for c in children) == [f"hash{k}" for k in range(5)]
    assert {c.info.status for c in children} == {"FINISHED"}
    assert client.get_run(half).info.lifecycle_stage == "deleted"


def test_a_continued_parent_that_finishes_no_longer_says_it_was_abandoned(store):
    client, experiment_id = tracking.open_experiment(store, "healed")
    tags = {"host": socket.gethostname(), "pid": dead_pid(), "case_key": "KEY"}
    parent = client.create_run(experiment_id, run_name="case", tags=tags).info.run_id
    session = tracking.Session(store, "healed")
    session.ready()  # heals the run: KILLED, killed_by=abandoned...
    assert client.get_run(parent).data.tags["killed_by"].startswith("abandoned")
    session.start_parent("case", {}, case_key="KEY")
    assert session.finish("FINISHED") == parent
    assert "killed_by" not in client.get_run(parent).data.tags


# ------------------------------------------------------------- a store that fails


def test_a_disk_that_fills_while_logging_ends_the_session_with_trackingfailed(
    tmp_path_factory, tmp_path
):
    with small_tmpfs(tmp_path / "disk", "4m") as disk:
        store = copied_store(migrated_db(tmp_path_factory), disk)
        session = tracking.Session(store, "full disk")
        session.ready()
        session.start_parent("case", {"case": "full"}, params={"a": 1}, case_key="KEY")
        session.log_child("sim0", "hash0", {"speed_kmh": 1}, {"rms_kN.FL": 1.0}, {})
        deadline = time.monotonic() + 30
        while session.logged < 1 and time.monotonic() < deadline:
            time.sleep(0.01)
        fill_disk(disk)
        for k in (1, 2):
            session.log_child(f"sim{k}", f"hash{k}", {"speed_kmh": k}, {"rms_kN.FL": k}, {})
        started = time.monotonic()
        with pytest.raises(TrackingFailed) as caught:
            session.finish("FINISHED", metrics={"score.total": 1.0})
        assert time.monotonic() - started < FAIL_WITHIN_S
        assert caught.value.store_uri == store.tracking_uri
        assert "full" in str(caught.value)  # SQLite's "database or disk is full"
        assert session.logged == 1  # nothing more was attempted after the failure
        (disk / "filler").unlink()
        parents, children = runs_of(session.tracker.client, "full disk")
        assert [c.info.run_name for c in children] == ["sim0"]


def test_an_unwritable_artifact_folder_ends_the_session_with_trackingfailed(store, tmp_path):
    summary = tmp_path / "summary.json"
    summary.write_text("{}")
    session = tracking.Session(store, "no artifacts")
    session.ready()
    folder = store.artifact_root / "no_artifacts"
    assert not folder.exists()  # made by the first upload
    folder.parent.mkdir(parents=True, exist_ok=True)
    folder.write_text("a file where the experiment's artifact folder should be")
    session.start_parent("case", {"case": "x"}, case_key="KEY")
    session.log_child("sim0", "hash0", {"speed_kmh": 1}, {}, {}, files=[summary])
    session.log_child("sim1", "hash1", {"speed_kmh": 2}, {}, {}, files=[summary])
    started = time.monotonic()
    with pytest.raises(TrackingFailed, match="no_artifacts") as caught:
        session.finish("FINISHED")
    assert time.monotonic() - started < FAIL_WITHIN_S
    assert store.tracking_uri in str(caught.value)
    parents, children = runs_of(session.tracker.client, "no artifacts")
    assert [p.info.status for p in parents] == ["FAILED"]
    assert [(c.info.run_name, c.info.status) for c in children] == [("sim0", "FAILED")]


def test_a_full_disk_at_store_creation_ends_the_session_and_leaves_no_scratch(tmp_path):
    with small_tmpfs(tmp_path / "disk", "256k") as disk:
        store = tracking.resolve_store(None, disk)
        started = time.monotonic()
        session = tracking.Session(store, "tno")
        session.ready()  # the failure is kept for finish(): the case goes on without MLflow
        session.start_parent("case", {}, case_key="KEY")
        session.log_child("sim0", "hash0", {}, {}, {})
        with pytest.raises(TrackingFailed, match="full") as caught:
            session.finish("FINISHED")
        assert time.monotonic() - started < FAIL_WITHIN_S + 10  # includes MLflow's migrations
        assert caught.value.store_uri == store.tracking_uri
        assert not store.sqlite_path.exists()  # no half-made database in place
        assert not list(store.sqlite_path.parent.glob("mlflow.db.creating-*"))


def test_store_creation_waits_for_another_creator_only_until_its_timeout(memory_tmp, monkeypatch):
    store = tracking.resolve_store(None, memory_tmp)
    store.sqlite_path.parent.mkdir(parents=True)
    monkeypatch.setattr(store_module, "LOCK_TIMEOUT_S", 0.5)
    holder = FileLock(store.sqlite_path.parent / ".lock")
    with holder:  # another creator, stuck
        started = time.monotonic()
        with pytest.raises(RuntimeError, match=r"another process has held .*\.lock"):
            tracking.open_experiment(store, "tno")
        assert time.monotonic() - started < 5.0
    assert not store.sqlite_path.exists()


def test_abort_waits_for_a_hanging_store_only_until_its_timeout(store, monkeypatch, capsys):
    monkeypatch.setattr(session_module, "ABORT_TIMEOUT_S", 0.5)
    session = tracking.Session(store, "hanging")
    session.ready()
    release, entered = threading.Event(), threading.Event()
    real = session.tracker.client.create_run

    def hang(*args, **kwargs):
        if kwargs.get("run_name") == "sim0":
            entered.set()
            release.wait(60)
        return real(*args, **kwargs)

    monkeypatch.setattr(session.tracker.client, "create_run", hang)
    session.start_parent("case", {}, case_key="KEY")
    session.log_child("sim0", "hash0", {}, {}, {})
    assert entered.wait(30)
    started = time.monotonic()
    session.abort("KILLED")
    assert time.monotonic() - started < 3.0
    err = capsys.readouterr().err
    assert "did not answer within 0.5 s" in err and session.parent_id in err
    release.set()  # the store answers again: the thread ends the parent as asked
    deadline = time.monotonic() + 30
    while session.tracker.client.get_run(session.parent_id).info.status == "RUNNING":
        assert time.monotonic() < deadline
        time.sleep(0.05)
    assert session.tracker.client.get_run(session.parent_id).info.status == "KILLED"
