"""The SQL writer of complete child runs (validate.tracking_sql): a child it writes looks to
MLflow exactly like one logged through the client API; it is used only with the MLflow
releases and schema it fits, and anything it cannot do goes through the API before anything
is committed; a child is all or nothing, also under SIGKILL; the tracking worker hands it the
children queued together."""

from __future__ import annotations

import os
import queue
import sqlite3
import textwrap
import time
from pathlib import Path

import pytest
from tracking_helpers import artifacts as _artifacts
from tracking_helpers import assert_intact, killed_inside
from tracking_helpers import child as _child
from tracking_helpers import run_dir as _run_dir

from validate import tracking, tracking_sql, tracking_worker


def _store(root: Path) -> tracking.Store:
    store = tracking.resolve_store(None, root)
    tracking.prepare(store, "sql")
    return store


@pytest.fixture(scope="module")
def store(tmp_path_factory) -> tracking.Store:
    return _store(tmp_path_factory.mktemp("project"))


@pytest.fixture
def tracker(store) -> tracking.Tracker:
    return tracking.Tracker(store, root=store.artifact_root.parent)


def _row(uri: str, run_id: str) -> dict:
    """The ``runs`` row of ``run_id`` and its count of latest-metric rows, from the database."""
    import sqlalchemy
    from mlflow.store.tracking.sqlalchemy_store import SqlAlchemyStore

    engine = SqlAlchemyStore._get_or_create_engine(uri)
    with engine.connect() as conn:
        args = {"id": run_id}
        row = dict(
            conn.execute(sqlalchemy.text("SELECT * FROM runs WHERE run_uuid = :id"), args)
            .mappings()
            .one()
        )
        row["n_latest"] = conn.execute(
            sqlalchemy.text("SELECT count(*) FROM latest_metrics WHERE run_uuid = :id"), args
        ).scalar()
    return row


def test_a_child_written_in_sql_looks_like_one_logged_through_the_api(
    tracker, tmp_path, monkeypatch
):
    same_child_both_ways(tracker, tmp_path, monkeypatch, "sql")


def same_child_both_ways(tracker, tmp_path, monkeypatch, experiment: str) -> None:
    """Everything MLflow's client returns for the two children is the same, but for ids and
    times: info, tags, params, metrics, metric history, artifacts, search_runs, the runs row."""
    run_dir = _run_dir(tmp_path)
    parent = tracker.start_parent(experiment, "parent", tags={"case": "parametric"})
    calls = []
    real_api = tracker._log_child_api
    monkeypatch.setattr(
        tracker, "_log_child_api", lambda *a, **k: calls.append(a) or real_api(*a, **k)
    )
    t0 = int(time.time() * 1000)
    fast = tracker.log_child(parent, **_child(run_dir, "sim"))
    assert isinstance(tracker._writer, tracking_sql.SqlChildWriter) and calls == []
    monkeypatch.setattr(tracker, "_writer", False)  # the plain client API
    api = tracker.log_child(parent, **_child(run_dir, "sim"))
    assert len(calls) == 1
    t1 = int(time.time() * 1000)
    tracker.finish(parent)

    client = tracker.client
    a, b = client.get_run(fast), client.get_run(api)
    info = {}
    for run in (a, b):
        d = dict(run.info)
        assert t0 <= d.pop("start_time") <= d.pop("end_time") <= t1
        d["artifact_uri"] = d["artifact_uri"].replace(d["run_id"], "<id>")
        d.pop("run_id"), d.pop("run_uuid", None)
        info[run is a] = d
    assert info[True] == info[False]
    assert info[True]["status"] == "FINISHED" and info[True]["lifecycle_stage"] == "active"
    assert info[True]["run_name"] == "sim" and info[True]["user_id"] == "unknown"
    assert a.data.tags == b.data.tags
    assert a.data.tags["mlflow.parentRunId"] == parent and a.data.tags["mlflow.runName"] == "sim"
    assert a.data.tags[tracking.SKIPPED_METRICS_TAG] == "bad=nan"
    assert a.data.params == b.data.params and len(a.data.params) == 127
    assert a.data.params["long"].endswith("...[truncated]")
    assert a.data.metrics == b.data.metrics == {"rms_kN.FL": 1.25, "rms_kN.FR": 2.0, "dif.G1": 1.1}
    for key in a.data.metrics:
        ha, hb = client.get_metric_history(fast, key), client.get_metric_history(api, key)
        assert [(m.key, m.value, m.step) for m in ha] == [(m.key, m.value, m.step) for m in hb]
        assert len(ha) == 1 and a.info.start_time <= ha[0].timestamp <= a.info.end_time
    assert _artifacts(client, fast) == _artifacts(client, api)
    assert {p for p, _, _ in _artifacts(client, fast)} == {
        "summary.json",
        "psd.npz",
        "plots",
        "plots/a.png",
        "plots/deep",
        "plots/deep/b.csv",
        "extra",
        "extra/note.txt",
    }
    local = Path(client.download_artifacts(fast, "psd.npz", str(tmp_path)))
    assert local.read_bytes() == (run_dir / "psd.npz").read_bytes()
    # search_runs, as the UI and the resume logic query
    exp = a.info.experiment_id
    for where in (
        f"tags.`mlflow.parentRunId` = '{parent}'",
        "params.speed_kmh = '75.68' and metrics.`rms_kN.FL` > 1",
        "attributes.status = 'FINISHED' and attributes.run_name = 'sim'",
    ):
        found = {r.info.run_id for r in client.search_runs([exp], where)}
        assert {fast, api} <= found, where
    assert {c.info.run_id for c in tracker.children(parent)} >= {fast, api}
    uri = tracker.store.tracking_uri
    ra, rb = _row(uri, fast), _row(uri, api)
    for row in (ra, rb):
        for key in ("run_uuid", "start_time", "end_time", "artifact_uri"):
            row.pop(key)
    assert ra == rb and ra["source_type"] == "UNKNOWN" and ra["n_latest"] == 3


def test_children_of_one_call_share_a_transaction_and_keep_their_order(tracker, tmp_path):
    run_dir = _run_dir(tmp_path)
    parent = tracker.start_parent("sql", "batch")
    from mlflow.store.tracking.sqlalchemy_store import SqlAlchemyStore
    from sqlalchemy import event

    tracker.log_child(parent, "first", metrics={"x": 1.0})  # the experiment is looked up once
    commits = []
    engine = SqlAlchemyStore._get_or_create_engine(tracker.store.tracking_uri)
    listener = lambda conn: commits.append(1)  # noqa: E731
    event.listen(engine, "commit", listener)
    try:
        ids = tracker.log_children(parent, [_child(run_dir, f"sim{k}") for k in range(5)])
    finally:
        event.remove(engine, "commit", listener)
    assert len(commits) == 1
    runs = {r.info.run_id: r for r in tracker.children(parent)}
    assert [runs[i].info.run_name for i in ids] == [f"sim{k}" for k in range(5)]
    assert len(runs) == 6
    assert {r.info.status for r in runs.values()} == {"FINISHED"}
    tracker.finish(parent)


def test_an_unsupported_mlflow_release_goes_through_the_api(store, tmp_path, monkeypatch):
    monkeypatch.setattr(tracking_sql, "mlflow_version", lambda: (4, 1))
    tracker = tracking.Tracker(store, root=store.artifact_root.parent)
    parent = tracker.start_parent("sql", "old")
    child = tracker.log_child(parent, **_child(_run_dir(tmp_path), "sim"))
    assert tracker._writer is False and "MLflow 4.1" in tracker.fast_unavailable
    run = tracker.client.get_run(child)
    assert run.info.status == "FINISHED" and len(run.data.params) == 127
    assert tracker.client.get_run(child).data.tags["mlflow.parentRunId"] == parent


def test_a_schema_that_differs_goes_through_the_api(tmp_path):
    """A column the writer does not know (a later migration, another release's schema):
    nothing is written through SQL, the child is logged through the API."""
    store = _store(tmp_path / "project")
    with sqlite3.connect(store.sqlite_path) as con:
        con.execute("ALTER TABLE params ADD COLUMN origin VARCHAR(20)")
    tracker = tracking.Tracker(store, root=tmp_path)
    parent = tracker.start_parent("sql", "schema")
    child = tracker.log_child(parent, "sim", params={"a": 1}, metrics={"x": 1.0})
    assert tracker._writer is False and "differ" in tracker.fast_unavailable
    run = tracker.client.get_run(child)
    assert (run.info.status, run.data.params, run.data.metrics) == (
        "FINISHED",
        {"a": "1"},
        {"x": 1.0},
    )


def test_a_failing_transaction_writes_nothing_and_the_api_logs_the_children(tmp_path):
    """The inserts reach the database, the last one fails: the transaction is rolled back
    (no run, no row, no artifact folder of the batch), the API logs the batch once, and the
    writer is not used again."""
    import sqlalchemy

    store = _store(tmp_path / "project")
    tracker = tracking.Tracker(store, root=tmp_path)
    parent = tracker.start_parent("sql", "rollback")
    writer = tracker._fast_writer()
    real = writer.tables["latest_metrics"]
    writer.tables["latest_metrics"] = sqlalchemy.Table(
        "no_such_table", sqlalchemy.MetaData(), *[c.copy() for c in real.columns]
    )
    run_dir = _run_dir(tmp_path)
    with pytest.warns(UserWarning, match="client API from now on"):
        ids = tracker.log_children(parent, [_child(run_dir, "sim0"), _child(run_dir, "sim1")])
    assert tracker._writer is False
    children = tracker.children(parent)
    assert sorted(c.info.run_name for c in children) == ["sim0", "sim1"]
    assert {c.info.run_id for c in children} == set(ids)
    assert {c.info.status for c in children} == {"FINISHED"}
    with sqlite3.connect(store.sqlite_path) as con:
        runs = {r for (r,) in con.execute("SELECT run_uuid FROM runs")}
        for table in ("tags", "params", "metrics", "latest_metrics"):
            orphans = con.execute(
                f"SELECT count(*) FROM {table} WHERE run_uuid NOT IN (SELECT run_uuid FROM runs)"
            ).fetchone()[0]
            assert orphans == 0, table
    folders = {p.name for p in (store.artifact_root / "sql").iterdir()}
    assert folders == set(ids)  # the rolled-back runs' folders are gone
    assert runs >= set(ids) | {parent}


def test_an_interrupt_in_a_batch_writes_none_of_it(tracker, tmp_path, monkeypatch):
    parent = tracker.start_parent("sql", "interrupt")
    writer = tracker._fast_writer()
    real = writer._copy_artifacts
    seen = []

    def copy(*args):
        seen.append(1)
        if len(seen) == 2:
            raise KeyboardInterrupt
        return real(*args)

    monkeypatch.setattr(writer, "_copy_artifacts", copy)
    run_dir = _run_dir(tmp_path)
    location = tracker.store.artifact_root / "sql"
    before = set(location.iterdir()) if location.exists() else set()
    with pytest.raises(KeyboardInterrupt):
        tracker.log_children(parent, [_child(run_dir, "sim0"), _child(run_dir, "sim1")])
    assert len(seen) == 2  # the first child's files were copied, then removed again
    assert tracker.children(parent) == []
    assert (set(location.iterdir()) if location.exists() else set()) == before
    tracker.finish(parent, "KILLED")


KILLED_WRITER = textwrap.dedent(
    """
    import sys, time
    from pathlib import Path
    import sqlalchemy.orm
    from validate import tracking
    store = tracking.resolve_store(sys.argv[1])
    tracker = tracking.Tracker(store, root=Path(sys.argv[2]))
    parent = tracker.start_parent("sql", "killed")
    print("PARENT", parent, flush=True)
    real = sqlalchemy.orm.Session.execute
    def execute(self, statement, *args, **kwargs):
        out = real(self, statement, *args, **kwargs)
        if getattr(getattr(statement, "table", None), "name", "") == "metrics":
            print("INSIDE", flush=True)  # runs, tags, params and metrics rows are in
            time.sleep(600)
        return out
    sqlalchemy.orm.Session.execute = execute
    tracker.log_children(parent, [
        dict(run_name=f"sim{k}", params={"a": k}, metrics={"x": float(k)}) for k in range(3)
    ])
    """
)


def test_a_sigkill_inside_the_transaction_leaves_no_child(tmp_path):
    store = _store(tmp_path / "project")
    parent = killed_inside(tmp_path / "killed.py", KILLED_WRITER, store.tracking_uri, tmp_path)
    tracker = tracking.Tracker(store, root=tmp_path)
    assert tracker.children(parent) == []  # not one of the three, not even RUNNING
    assert_intact(store.sqlite_path, ("tags", "params", "metrics"))
    child = tracker.log_child(parent, "after", metrics={"x": 1.0})  # the store is usable
    assert tracker.client.get_run(child).info.status == "FINISHED"


class _Recorder:
    """A stand-in session for the worker loop: records what it is asked to do."""

    def __init__(self):
        self.calls = []
        self.parent_id, self.error = "p", None

    def handle(self, op, kwargs):
        self.calls.append((op, [c["run_name"] for c in kwargs.get("children", [])]))

    def release(self):
        raise StopIteration  # leave _serve before it ends the process


def test_the_worker_logs_queued_children_together_and_in_order(monkeypatch):
    inbox = queue.Queue()
    for k in range(40):
        inbox.put(("log_child", {"run_name": f"sim{k}"}))
    inbox.put(("log_parent", {"metrics": {}}))
    inbox.put(("log_child", {"run_name": "late"}))
    inbox.put(("finish", {"status": "FINISHED"}))
    session = _Recorder()
    with pytest.raises(StopIteration):
        tracking_worker._serve(session, inbox, queue.Queue(), app_pid=os.getppid())
    assert session.calls == [
        ("log_children", [f"sim{k}" for k in range(32)]),  # MAX_BATCH
        ("log_children", [f"sim{k}" for k in range(32, 40)]),
        ("log_parent", []),
        ("log_children", ["late"]),
        ("finish", []),
    ]


def test_the_worker_logs_a_lone_child_within_the_window(monkeypatch):
    monkeypatch.setattr(tracking_worker, "BATCH_WINDOW_S", 0.2)
    inbox = queue.Queue()
    session = _Recorder()
    inbox.put(("log_child", {"run_name": "sim0"}))

    snapshot = []

    def later():
        time.sleep(1.0)
        snapshot.extend(session.calls)
        inbox.put(("finish", {"status": "FINISHED"}))

    import threading

    thread = threading.Thread(target=later)
    thread.start()
    with pytest.raises(StopIteration):
        tracking_worker._serve(session, inbox, queue.Queue(), app_pid=os.getppid())
    thread.join()
    assert snapshot == [("log_children", ["sim0"])]  # written before finish came
    assert session.calls == [("log_children", ["sim0"]), ("finish", [])]


def test_a_reopened_parents_children_are_read_from_two_columns_as_the_api_reads_them(
    tracker, store, tmp_path
):
    """``child_states`` (what a resumed case knows of the children it holds) from the SQL
    tables equals what the client API's search returns: the oldest active child of each
    name, with its id and status; a deleted child is not held."""
    run_dir = _run_dir(tmp_path)
    parent = tracker.start_parent("sql", "states")
    ids = tracker.log_children(parent, [_child(run_dir, f"sim{k}") for k in range(3)])
    again = tracker.log_child(parent, "sim0", metrics={"x": 2.0})  # a second "sim0"
    unfinished = tracker.client.create_run(
        tracker.client.get_run(parent).info.experiment_id,
        run_name="sim3",
        tags={"mlflow.parentRunId": parent},
    ).info.run_id
    tracker.client.delete_run(ids[2])
    fast = tracker.child_states(parent)
    assert tracker._fast_writer() is not None
    api_only = tracking.Tracker(store, root=store.artifact_root.parent)
    api_only._writer = False
    slow = api_only.child_states(parent)
    assert {k: (v.run_id, v.status) for k, v in fast.items()} == {
        k: (v.run_id, v.status) for k, v in slow.items()
    }
    assert fast["sim0"].run_id == ids[0] != again and "sim2" not in fast
    assert fast["sim3"].run_id == unfinished and fast["sim3"].status == "RUNNING"
