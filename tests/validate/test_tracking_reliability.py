"""Tracking URIs checked before anything runs, and runs abandoned by dead processes closed
(issue 10, problems 4 and 5)."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time

import pytest

from validate import tracking

EXPERIMENT = "reliability"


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


def test_process_tags_and_liveness():
    tags = tracking.process_tags()
    assert tags["pid"] == str(os.getpid()) and tags["host"] == socket.gethostname()
    assert tracking.process_alive(tags["pid"], tags.get("pid_start"))
    done = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert not tracking.process_alive(done.stdout.strip())
    if "pid_start" in tags:  # same pid, another start time: a reused pid, not our process
        assert not tracking.process_alive(tags["pid"], str(int(tags["pid_start"]) + 1))
    assert tracking.process_alive(None) and tracking.process_alive("garbage")


def test_abandoned_runs_are_closed_once_and_only_those(tmp_path, capsys):
    store = tracking.resolve_store(None, tmp_path)
    tracker = tracking.Tracker(store, root=tmp_path)
    experiment_id = tracking.prepare(store, EXPERIMENT)
    done = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"],
        capture_output=True,
        text=True,
        check=True,
    )
    dead_pid = done.stdout.strip()
    host = socket.gethostname()
    client = tracker.client

    def open_run(name, tags):
        return client.create_run(experiment_id, run_name=name, tags=tags).info.run_id

    dead = open_run("dead", {"host": host, "pid": dead_pid})
    alive = open_run("alive", tracking.process_tags())
    elsewhere = open_run("elsewhere", {"host": host + "-other", "pid": dead_pid})
    untagged = open_run("untagged", {})
    tracking._REAPED.discard((store.tracking_uri, os.getpid()))
    capsys.readouterr()
    assert tracker.close_abandoned_runs() == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and dead_pid in err[0] and "KILLED" in err[0]
    status = {r: client.get_run(r).info.status for r in (dead, alive, elsewhere, untagged)}
    assert status == {dead: "KILLED", alive: "RUNNING", elsewhere: "RUNNING", untagged: "RUNNING"}
    assert client.get_run(dead).data.tags["killed_by"].startswith("abandoned")
    assert tracker.close_abandoned_runs() == 0  # once per process and store
    # a run the tracker opens carries the tags that make this possible
    run_id = tracker.start_parent(EXPERIMENT, "mine")
    assert client.get_run(run_id).data.tags["pid"] == str(os.getpid())
    tracker.finish(run_id)
    for r in (alive, elsewhere, untagged):
        client.set_terminated(r, "FINISHED")
