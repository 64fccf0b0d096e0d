"""Runs written with sqlite3 alone (validate.tracking_lite): a case's parent and children
look to MLflow's client exactly as when MLflow writes them, resuming and abandoned runs
work the same, what MLflow would refuse is refused, and anything the module does not know
(no database yet, another schema, a server, a missing or deleted experiment) goes through
MLflow."""

from __future__ import annotations

import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest
from tracking_helpers import artifacts as _artifacts
from tracking_helpers import assert_intact, killed_inside
from tracking_helpers import child as _child
from tracking_helpers import run_dir as _run_dir

from validate import tracking, tracking_create, tracking_lite, tracking_worker
from validate.tracking_session import KILLED_BY_TAG, RESUME_TAG, _Session


def _store(root: Path, experiment: str = "lite") -> tracking.Store:
    store = tracking.resolve_store(None, root)
    tracking.prepare(store, experiment)
    return store


@pytest.fixture
def store(tmp_path) -> tracking.Store:
    return _store(tmp_path / "project")


def _case(session: _Session, run_dir: Path, experiment: str = "lite", resume_key=None) -> str:
    """What a case sends its session: the parent, children, the parent's own metrics and
    files, the end."""
    session.handle(
        "start_parent",
        dict(
            experiment=experiment,
            run_name="lite (2 simulations)",
            tags={"case": "parametric", "mlflow.note.content": "a note", "suite": "s"},
            params={"case": {"name": "parametric", "speeds": [1, 2]}, "dt": 0.001},
            resume_key=resume_key,
        ),
    )
    session.handle("log_children", {"children": [_child(run_dir, "sim1")]})
    session.handle("log_child", _child(run_dir, "sim2"))
    session.handle(
        "log_parent",
        dict(metrics={"total": 0.5, "odd": float("inf")}, artifacts=[str(run_dir / "plots")]),
    )
    session.handle(
        "finish",
        dict(
            status="FINISHED",
            metrics={"total": 0.75, "score": {"a": 1.0}},
            artifacts=[str(run_dir / "summary.json")],
            tags={"gate": True, "case": "parametric2"},
            base_dir=str(run_dir),
        ),
    )
    assert session.error is None, session.error
    return session.parent_id


def _view(client, run_id: str, t0: int, t1: int) -> dict:
    """Everything MLflow's client returns for a run, ids and times checked and taken out."""
    run = client.get_run(run_id)
    info = dict(run.info)
    assert t0 <= info.pop("start_time") <= info.pop("end_time") <= t1
    info["artifact_uri"] = info["artifact_uri"].replace(info.pop("run_id"), "<id>")
    info.pop("run_uuid", None)
    tags = dict(run.data.tags)
    if "mlflow.parentRunId" in tags:
        tags["mlflow.parentRunId"] = "<parent>"
    tags.pop(RESUME_TAG, None)
    history = {
        key: [(m.key, m.value, m.step) for m in client.get_metric_history(run_id, key)]
        for key in run.data.metrics
    }
    return dict(
        info=info,
        tags=tags,
        params=dict(run.data.params),
        metrics=dict(run.data.metrics),
        history=history,
        artifacts=_artifacts(client, run_id),
    )


def _children(client, parent_id: str) -> list[str]:
    exp = client.get_run(parent_id).info.experiment_id
    found = client.search_runs(
        [exp], f"tags.`mlflow.parentRunId` = '{parent_id}'", order_by=["attributes.start_time"]
    )
    return [r.info.run_id for r in found]


def test_a_case_written_with_sqlite3_looks_to_mlflow_as_one_written_by_mlflow(store, tmp_path):
    run_dir = _run_dir(tmp_path)
    t0 = int(time.time() * 1000)
    by_mlflow = _case(_Session(store.tracking_uri), run_dir)
    lite = tracking_lite.open_tracker(store.tracking_uri, "lite")
    by_lite = _case(_Session(store.tracking_uri, tracker=lite), run_dir)
    t1 = int(time.time() * 1000)

    client = tracking.Tracker(store).client
    a, b = _view(client, by_mlflow, t0, t1), _view(client, by_lite, t0, t1)
    for key in a:
        assert a[key] == b[key], key
    assert a["info"]["status"] == "FINISHED" and a["tags"]["gate"] == "pass"
    assert a["tags"]["case"] == "parametric2"  # a tag set again is overwritten
    assert a["tags"][tracking.SKIPPED_METRICS_TAG] == "odd=inf"
    assert a["metrics"] == {"total": 0.75, "score.a": 1.0}
    assert a["history"]["total"] == [("total", 0.5, 0), ("total", 0.75, 0)]
    kids_a, kids_b = _children(client, by_mlflow), _children(client, by_lite)
    assert len(kids_a) == len(kids_b) == 2
    for ka, kb in zip(kids_a, kids_b, strict=True):
        va, vb = _view(client, ka, t0, t1), _view(client, kb, t0, t1)
        for key in va:
            assert va[key] == vb[key], key
        assert len(va["params"]) == 127 and va["params"]["long"].endswith("...[truncated]")
        assert va["tags"][tracking.SKIPPED_METRICS_TAG] == "bad=nan"
        assert {p for p, _, _ in va["artifacts"]} == {
            "summary.json",
            "psd.npz",
            "plots",
            "plots/a.png",
            "plots/deep",
            "plots/deep/b.csv",
            "extra",
            "extra/note.txt",
        }
    local = Path(client.download_artifacts(kids_b[0], "psd.npz", str(tmp_path)))
    assert local.read_bytes() == (run_dir / "psd.npz").read_bytes()
    # the queries of the UI and of the resume logic find the runs written with sqlite3
    exp = client.get_run(by_lite).info.experiment_id
    for where in (
        "params.speed_kmh = '75.68' and metrics.`rms_kN.FL` > 1",
        "attributes.status = 'FINISHED' and attributes.run_name = 'sim2'",
    ):
        found = {r.info.run_id for r in client.search_runs([exp], where)}
        assert {kids_a[1], kids_b[1]} <= found or {kids_a[0], kids_b[0]} <= found, where
    with sqlite3.connect(store.sqlite_path) as con:
        assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        assert con.execute("PRAGMA foreign_key_check").fetchall() == []


def _interrupted(store: tracking.Store, run_dir: Path, key: str) -> tuple[str, str]:
    """A parent left KILLED with one FINISHED child and one RUNNING child (its process was
    interrupted mid-child), written by MLflow."""
    session = _Session(store.tracking_uri)
    session.handle(
        "start_parent", dict(experiment="lite", run_name="p", tags={}, params={}, resume_key=key)
    )
    session.handle("log_child", _child(run_dir, "sim1"))
    half = session.tracker.start_child(session.parent_id, "sim2", params={"speed_kmh": 75.68})
    session.tracker.set_tags(half, {KILLED_BY_TAG: "x"})
    session.tracker.client.set_terminated(half, "KILLED")
    session.tracker.set_tags(session.parent_id, {KILLED_BY_TAG: "x"})
    session.handle("finish", dict(status="KILLED"))
    return session.parent_id, half


@pytest.mark.parametrize("lite", [False, True])
def test_an_interrupted_case_is_resumed_the_same_way(store, tmp_path, lite):
    run_dir = _run_dir(tmp_path)
    parent, half = _interrupted(store, run_dir, "k1")
    tracker = tracking_lite.open_tracker(store.tracking_uri, "lite") if lite else None
    session = _Session(store.tracking_uri, tracker=tracker)
    again = _case(session, run_dir, resume_key="k1")
    assert again == parent and session.resumed
    client = tracking.Tracker(store).client
    run = client.get_run(parent)
    assert run.info.status == "FINISHED" and KILLED_BY_TAG not in run.data.tags
    kids = [client.get_run(k) for k in _children(client, parent)]
    assert [k.info.run_name for k in kids] == ["sim1", "sim2"]  # nothing logged twice
    assert all(k.info.status == "FINISHED" for k in kids)
    completed = client.get_run(half)
    assert KILLED_BY_TAG not in completed.data.tags
    assert len(completed.data.params) == 127  # the params it lacked, added
    assert completed.data.metrics["dif.G1"] == 1.1
    assert {p for p, _, _ in _artifacts(client, half)} >= {"summary.json", "plots/a.png"}
    # a FINISHED parent is not reopened: the next invocation opens a new one
    third = _case(_Session(store.tracking_uri, tracker=tracker), run_dir, resume_key="k1")
    assert third != parent


@pytest.mark.parametrize("lite", [False, True])
def test_a_run_left_running_by_a_dead_process_ends_killed(store, lite):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], text=True,
                          capture_output=True, check=True).stdout.strip()  # fmt: skip
    tracker = tracking.Tracker(store)
    run = tracker.start_parent("lite", "orphan")
    tracker.set_tags(run, {tracking.PID_TAG: dead, tracking.PID_START_TAG: "1"})
    alive = tracker.start_parent("lite", "alive")  # this process's own tags
    tracking._REAPED.clear()
    if lite:
        closed = tracking_lite.open_tracker(store.tracking_uri, "lite").close_abandoned_runs()
    else:
        closed = tracker.close_abandoned_runs()
    assert closed == 1
    orphan = tracker.client.get_run(run)
    assert orphan.info.status == "KILLED" and orphan.info.end_time is not None
    assert orphan.data.tags[KILLED_BY_TAG].startswith("abandoned")
    assert tracker.client.get_run(alive).info.status == "RUNNING"
    tracker.finish(alive)


def test_what_mlflow_refuses_is_refused(store, tmp_path):
    lite = tracking_lite.open_tracker(store.tracking_uri, "lite")
    run = lite.start_parent("lite", "p", params={"a": 1})
    lite.log_params(run, {"a": 1})  # the same value again: accepted, as by MLflow
    with pytest.raises(tracking_lite.LiteError, match="Changing param values"):
        lite.log_params(run, {"a": 2})
    with pytest.raises(tracking_lite.LiteError, match="Names may only contain"):
        lite._metric_rows(
            lite.conn, run, [(tracking_lite._checked_key("a;b", "metric"), 1.0, 0, 0)]
        )
    with pytest.raises(FileNotFoundError):
        lite.log_children(run, [dict(run_name="c", artifacts=[tmp_path / "missing.txt"])])
    lite.finish(run)
    client = tracking.Tracker(store).client
    assert client.get_run(run).info.status == "FINISHED"
    assert client.get_run(run).data.params == {"a": "1"}
    assert _children(client, run) == []  # the refused child left no run


@pytest.mark.parametrize(
    "key", ["ok.key", "a b:c/d-e_f", "a;b", "a/../b", "/abs", "./a", "..", "a//b", "k" * 251, ""]
)
def test_a_key_is_refused_where_mlflow_refuses_it(key):
    from mlflow.exceptions import MlflowException
    from mlflow.utils.validation import _validate_length_limit, _validate_param_name

    try:
        _validate_param_name(key)
        _validate_length_limit("key", 250, key)
        mlflow_ok = True
    except MlflowException:
        mlflow_ok = False
    try:
        tracking_lite._checked_key(key, "param")
        ours = True
    except tracking_lite.LiteError:
        ours = False
    assert ours == mlflow_ok


def test_a_failed_child_leaves_neither_a_run_nor_its_files(store, tmp_path, monkeypatch):
    run_dir = _run_dir(tmp_path)
    lite = tracking_lite.open_tracker(store.tracking_uri, "lite")
    parent = lite.start_parent("lite", "p")

    def broken(cur, rows):
        raise sqlite3.OperationalError("disk I/O error")

    monkeypatch.setattr(lite, "_insert", broken)
    with pytest.raises(sqlite3.OperationalError):
        lite.log_children(parent, [_child(run_dir, "sim")])
    monkeypatch.undo()
    folder = Path(lite.local_dir)
    assert sorted(p.name for p in folder.iterdir()) == [parent] or not any(folder.iterdir())
    assert lite.child_states(parent) == {}
    lite.log_children(parent, [_child(run_dir, "sim")])  # the store is still usable
    assert list(lite.child_states(parent)) == ["sim"]
    lite.finish(parent)


def test_the_schema_it_knows_is_the_one_mlflow_writes(store):
    with sqlite3.connect(store.sqlite_path) as con:
        revision = con.execute("SELECT version_num FROM alembic_version").fetchone()[0]
    # when MLflow changes its schema this fails: check the tables of tracking_sql.COLUMNS
    # and add the new revision (until then, such a store goes through MLflow)
    assert revision in tracking_lite.SCHEMA_REVISIONS


def test_stores_it_does_not_know_go_through_mlflow(tmp_path, monkeypatch):
    def reason(uri, experiment="lite"):
        with pytest.raises(tracking_lite.NotLite) as caught:
            tracking_lite.open_tracker(uri, experiment)
        return str(caught.value)

    fresh = tracking.resolve_store(None, tmp_path / "new")
    assert "does not exist" in reason(fresh.tracking_uri)
    assert "not a SQLite store" in reason("http://127.0.0.1:5999")
    store = _store(tmp_path / "project")
    assert "is not in the store" in reason(store.tracking_uri, "other")
    client = tracking.Tracker(store).client
    client.delete_experiment(client.get_experiment_by_name("lite").experiment_id)
    assert "is deleted" in reason(store.tracking_uri)
    tracking.prepare(store, "lite")  # restored
    tracking_lite.open_tracker(store.tracking_uri, "lite").release()
    client.delete_experiment_tag(
        client.get_experiment_by_name("lite").experiment_id, tracking.EXPERIMENT_KIND_TAG
    )
    assert "lacks the tag" in reason(store.tracking_uri)
    tracking.prepare(store, "lite")  # tagged again
    monkeypatch.setenv(tracking_lite.LITE_ENV, "0")
    assert "switched off" in reason(store.tracking_uri)
    monkeypatch.delenv(tracking_lite.LITE_ENV)
    with sqlite3.connect(store.sqlite_path) as con:
        con.execute("UPDATE alembic_version SET version_num = 'abc123'")
    assert "schema revision" in reason(store.tracking_uri)
    with sqlite3.connect(store.sqlite_path) as con:
        con.execute(
            "UPDATE alembic_version SET version_num = ?", sorted(tracking_lite.SCHEMA_REVISIONS)[:1]
        )
        con.execute("ALTER TABLE tags ADD COLUMN extra TEXT")
    assert "table tags has columns" in reason(store.tracking_uri)


def test_a_case_into_an_existing_store_needs_no_tracking_worker(store, tmp_path):
    tracker = tracking_worker.BackgroundTracker(store.tracking_uri, experiment="lite")
    assert tracker.lite_unavailable is None and tracker._process is None
    assert not tracker.preparing
    tracker.start_parent("lite", "p", tags={"case": "c"}, params={"x": 1})
    tracker.log_child("sim", params={"x": 1}, metrics={"m": 2.0})
    parent = tracker.finish("FINISHED", metrics={"total": 1.0})
    client = tracking.Tracker(store).client
    assert client.get_run(parent).info.status == "FINISHED"
    assert [client.get_run(k).data.metrics for k in _children(client, parent)] == [{"m": 2.0}]


@pytest.fixture
def created_by_mlflow(monkeypatch):
    """The store is not created with sqlite3 here (:mod:`validate.tracking_create` acts only
    for the MLflow release its template records): MLflow prepares it in the background."""
    monkeypatch.setattr(tracking_create, "installed_mlflow", lambda: "0.0")


def test_a_new_store_is_prepared_by_a_short_lived_process_then_written_with_sqlite3(
    tmp_path, created_by_mlflow
):
    fresh = tracking.resolve_store(None, tmp_path / "new")
    tracker = tracking_worker.BackgroundTracker(fresh.tracking_uri, experiment="first")
    assert tracker.preparing and tracker._process is None
    assert "does not exist" in tracker.lite_unavailable
    tracker.start_parent("first", "p")  # waits for the preparation
    assert not tracker.preparing and tracker.lite_unavailable is None
    assert tracker._process is None  # no MLflow worker
    tracker.log_child("sim", metrics={"m": 2.0})
    parent = tracker.finish("FINISHED")
    client = tracking.Tracker(fresh).client
    experiment = client.get_experiment_by_name("first")
    assert experiment.tags[tracking.EXPERIMENT_KIND_TAG] == tracking.EXPERIMENT_KIND
    assert client.get_run(parent).info.status == "FINISHED"
    assert len(_children(client, parent)) == 1


def test_a_failed_preparation_falls_back_to_mlflows_worker(
    tmp_path, monkeypatch, created_by_mlflow
):
    monkeypatch.setattr(tracking_lite, "_PREPARE", "raise SystemExit('no room on the disk')")
    store = tracking.resolve_store(None, tmp_path / "new")
    tracker = tracking_worker.BackgroundTracker(store.tracking_uri, experiment="first")
    assert tracker.preparing
    tracker.start_parent("first", "p")
    assert tracker.lite_unavailable == "preparing the store failed: no room on the disk"
    assert tracker._process is not None  # MLflow's worker logs instead, as before
    tracker.log_child("sim", metrics={"m": 2.0})
    parent = tracker.finish("FINISHED")
    client = tracking.Tracker(store).client
    assert client.get_run(parent).info.status == "FINISHED"
    assert len(_children(client, parent)) == 1


def test_a_tracker_ended_before_its_parent_waits_for_the_preparation(tmp_path, created_by_mlflow):
    store = tracking.resolve_store(None, tmp_path / "new")
    tracker = tracking_worker.BackgroundTracker(store.tracking_uri, experiment="first")
    proc = tracker._preparing
    assert tracker.finish() is None  # bad input stopped the case: no parent
    assert proc.poll() == 0 and not tracker.preparing  # ended, not left running


def test_children_that_come_together_share_a_write_and_a_slow_one_is_written_at_once(
    store, monkeypatch
):
    tracker = tracking_worker.BackgroundTracker(store.tracking_uri, experiment="lite")
    tracker.start_parent("lite", "p")
    writes = []
    real = tracker._inline.handle

    def recording(op, kwargs):
        if op == "log_children":
            writes.append([c["run_name"] for c in kwargs["children"]])
        real(op, kwargs)

    monkeypatch.setattr(tracker._inline, "handle", recording)
    now = [1000.0]
    monkeypatch.setattr(tracking_worker.time, "monotonic", lambda: now[0])
    tracker.log_child("a", metrics={"m": 1.0})  # long after the last write: at once
    for name in ("b", "c", "d"):  # close behind it: gathered
        now[0] += 0.1
        tracker.log_child(name, metrics={"m": 1.0})
    assert writes == [["a"]]
    now[0] += 1.0  # the window has passed: written with the child that arrives
    tracker.log_child("e", metrics={"m": 1.0})
    assert writes == [["a"], ["b", "c", "d", "e"]]
    now[0] += 0.1
    tracker.log_child("f", metrics={"m": 1.0})
    parent = tracker.finish("FINISHED")  # the end writes what is queued, before the parent
    assert writes == [["a"], ["b", "c", "d", "e"], ["f"]]
    client = tracking.Tracker(store).client
    names = [client.get_run(k).info.run_name for k in _children(client, parent)]
    assert sorted(names) == ["a", "b", "c", "d", "e", "f"]
    assert client.get_run(parent).info.status == "FINISHED"


KILLED_LITE_WRITER = """
import sys, time
from pathlib import Path
from validate import tracking_lite
lite = tracking_lite.open_tracker(sys.argv[1], "lite", root=Path(sys.argv[2]))
parent = lite.start_parent("lite", "killed")
print("PARENT", parent, flush=True)
real = lite._insert
def insert(cur, rows):
    real(cur, rows)
    print("INSIDE", flush=True)  # the runs, tags and params rows of the batch are in
    time.sleep(600)
lite._insert = insert
run_dir = Path(sys.argv[2]) / "files"
run_dir.mkdir()
(run_dir / "a.txt").write_text("a")
lite.log_children(parent, [
    dict(run_name=f"sim{k}", params={"a": k}, metrics={"x": float(k)},
         artifacts=[run_dir / "a.txt"]) for k in range(3)
])
"""


def test_a_sigkill_inside_a_batch_leaves_no_child(store, tmp_path):
    script = tmp_path / "killed.py"
    parent = killed_inside(script, KILLED_LITE_WRITER, store.tracking_uri, tmp_path)
    lite = tracking_lite.open_tracker(store.tracking_uri, "lite")
    assert lite.child_states(parent) == {}  # none of the three, not even in part
    assert_intact(store.sqlite_path, ("tags", "params", "metrics", "latest_metrics"))
    lite.log_children(parent, [dict(run_name="after", metrics={"x": 1.0})])  # still usable
    assert list(lite.child_states(parent)) == ["after"]
    lite.finish(parent)
