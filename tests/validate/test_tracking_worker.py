"""The case's tracking worker (validate.tracking_worker): the same runs as in-process logging,
failures reported at finish, and no run left RUNNING when the app dies."""

from __future__ import annotations

import subprocess
import sys
import textwrap
import time

import pytest

from validate import tracking
from validate.tracking_worker import BackgroundTracker, TrackingError


def _runs(uri: str, experiment: str):
    from mlflow import MlflowClient

    client = MlflowClient(uri)
    exp = client.get_experiment_by_name(experiment)
    return [] if exp is None else client.search_runs([exp.experiment_id])


@pytest.fixture(scope="module")
def uri(tmp_path_factory):
    """One store for the module: creating its tables is the slow part, done once."""
    store = tracking.resolve_store(f"sqlite:///{tmp_path_factory.mktemp('store') / 'mlflow.db'}")
    tracking.prepare(store, "warm-up")
    return store.tracking_uri


@pytest.mark.parametrize("background", [True, False])
def test_parent_and_children_land_finished(tmp_path, uri, background):
    art = tmp_path / "run" / "summary.json"
    art.parent.mkdir()
    art.write_text("{}")
    bt = BackgroundTracker(uri, background=background)
    assert (bt._process is not None) == background
    experiment = f"worker-{background}"
    bt.start_parent(experiment, "case", tags={"case": "unit"}, params={"speed_kmh": 60.0})
    for k in range(3):
        bt.log_child(
            f"sim{k}",
            params={"speed_kmh": 60.0 + k, "road": {"seed": k}},
            metrics={"rms_kN.FL": 1.0 + k, "bad": float("nan")},
            artifacts=[art],
            base_dir=art.parent,
        )
    parent_id = bt.finish("FINISHED", metrics={"score.total": 0.5}, tags={"gate": True})
    runs = {r.info.run_id: r for r in _runs(uri, experiment)}
    assert parent_id in runs and runs[parent_id].info.status == "FINISHED"
    assert runs[parent_id].data.metrics["score.total"] == 0.5
    assert runs[parent_id].data.tags["gate"] == "pass"
    children = [r for r in runs.values() if r.data.tags.get("mlflow.parentRunId") == parent_id]
    assert sorted(c.info.run_name for c in children) == ["sim0", "sim1", "sim2"]
    assert all(c.info.status == "FINISHED" for c in children)
    assert sorted(c.data.metrics["rms_kN.FL"] for c in children) == [1.0, 2.0, 3.0]
    assert all("bad" in c.data.tags[tracking.SKIPPED_METRICS_TAG] for c in children)
    assert sorted(c.data.params["road.seed"] for c in children) == ["0", "1", "2"]
    assert bt.finish("FINISHED") == parent_id  # a second finish does nothing


def test_the_worker_leaves_its_runs_in_the_database_file_itself(tmp_path):
    """WAL mode: the worker folds the log into mlflow.db before it exits, so the file alone
    (copied without mlflow.db-wal) holds every run."""
    import shutil
    import sqlite3

    db = tmp_path / "store" / "mlflow.db"
    bt = BackgroundTracker(f"sqlite:///{db}")
    bt.start_parent("wal", "case", params={"speed_kmh": 60.0})
    bt.log_child("sim0", params={f"p{i}": i for i in range(150)}, metrics={"m": 1.0})
    bt.finish("FINISHED")
    assert (
        not (db.parent / "mlflow.db-wal").exists()
        or not (db.parent / "mlflow.db-wal").stat().st_size
    )
    copy = tmp_path / "copy.db"
    shutil.copy(db, copy)
    with sqlite3.connect(copy) as con:
        assert con.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        statuses = sorted(s for (s,) in con.execute("SELECT status FROM runs"))
        params = con.execute("SELECT count(*) FROM params").fetchone()[0]
    assert statuses == ["FINISHED", "FINISHED"]
    assert params == 151


def test_a_failed_child_is_reported_at_finish_and_the_parent_ends_failed(tmp_path, uri):
    bt = BackgroundTracker(uri)
    bt.start_parent("worker-failure", "case")
    bt.log_child("sim0", metrics={"x": 1.0}, artifacts=[tmp_path / "missing.png"])
    bt.log_child("sim1", metrics={"x": 2.0})  # not logged after the failure
    with pytest.raises(TrackingError, match="missing.png"):
        bt.finish("FINISHED")
    runs = _runs(uri, "worker-failure")
    assert runs and {r.info.status for r in runs} == {"FAILED"}
    assert [r.info.run_name for r in runs if r.info.run_name.startswith("sim")] == ["sim0"]


def test_finish_without_a_parent_stops_the_worker_at_once(uri):
    bt = BackgroundTracker(uri)
    t0 = time.perf_counter()
    assert bt.finish("FAILED") is None
    assert time.perf_counter() - t0 < 5.0  # no wait for MLflow's import
    assert not bt._process.is_alive()


def test_the_parent_is_closed_when_the_app_dies(uri):
    app = textwrap.dedent(
        f"""
        import os, time
        from validate.tracking_worker import BackgroundTracker
        bt = BackgroundTracker({uri!r})
        bt.start_parent("worker-dies", "case")
        bt.log_child("sim0", metrics={{"x": 1.0}})
        time.sleep(0.5)
        os._exit(9)  # the app dies without finishing
        """
    )
    proc = subprocess.run([sys.executable, "-c", app], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 9, proc.stderr
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        runs = _runs(uri, "worker-dies")
        parents = [r for r in runs if r.info.run_name == "case"]
        if parents and all(r.info.status != "RUNNING" for r in runs):
            break
        time.sleep(0.5)
    assert parents and parents[0].info.status == "FAILED"


@pytest.mark.parametrize("background", [False, True])
def test_an_interrupted_parent_is_reopened_and_keeps_its_children(tmp_path, uri, background):
    """A parent started with a resume key and ended KILLED is continued by the next start with
    the same key: its FINISHED children are not logged again, an unfinished one is completed,
    and it ends with every child once (issue 8, must-show 2: the same parent run as an
    uninterrupted one). A FINISHED parent is never reopened."""
    experiment = f"resume-{background}"
    first = BackgroundTracker(uri, background=False)
    first.start_parent(experiment, "case", params={"speed_kmh": 60.0}, resume_key="k1")
    first.log_child("sim0", params={"a": 1}, metrics={"x": 0.0})
    session = first._inline
    half = session.tracker._create_child(session.parent_id, "sim1", {})  # killed mid-child
    session.tracker.log_params(half, {"a": 1})
    session.tracker.set_tags(half, {"killed_by": "abandoned"})  # as close_abandoned_runs does
    parent_id = first.finish("KILLED")

    again = BackgroundTracker(uri, background=background)
    again.start_parent(experiment, "case", params={"speed_kmh": 60.0}, resume_key="k1")
    for k in range(3):
        again.log_child(f"sim{k}", params={"a": 1}, metrics={"x": float(k)})
    assert again.finish("FINISHED", metrics={"score.total": 1.0}) == parent_id

    runs = _runs(uri, experiment)
    parents = [r for r in runs if "mlflow.parentRunId" not in r.data.tags]
    assert [p.info.run_id for p in parents] == [parent_id]
    assert parents[0].info.status == "FINISHED"
    assert parents[0].data.tags["case_key"] == "k1"
    children = [r for r in runs if r.data.tags.get("mlflow.parentRunId") == parent_id]
    assert sorted(c.info.run_name for c in children) == ["sim0", "sim1", "sim2"]
    assert {c.info.status for c in children} == {"FINISHED"}
    assert not any("killed_by" in c.data.tags for c in children)
    assert sorted(c.data.metrics["x"] for c in children) == [0.0, 1.0, 2.0]
    client = tracking.Tracker(tracking.resolve_store(uri)).client
    sim0 = next(c for c in children if c.info.run_name == "sim0")
    assert len(client.get_metric_history(sim0.info.run_id, "x")) == 1  # not logged twice

    third = BackgroundTracker(uri, background=False)  # the parent FINISHED: a new one
    third.start_parent(experiment, "case", params={"speed_kmh": 60.0}, resume_key="k1")
    assert third.finish("FINISHED") != parent_id
