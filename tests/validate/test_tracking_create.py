"""A new store and experiment created with sqlite3 (validate.tracking_create) against the ones
MLflow creates: the same schema and rows, readable and writable by MLflow, one store from
creators that race, and everything else left to MLflow."""

from __future__ import annotations

import sqlite3
import subprocess
import sys
import warnings

import pytest

from validate import tracking, tracking_create, tracking_worker

warnings.filterwarnings("ignore", category=DeprecationWarning)


def _canonical(sql: str | None) -> tuple | None:
    """A schema statement as the sorted set of its lines, without their commas: MLflow's
    migrations write a table's constraints, and create the indexes, in an order that changes
    from one process to the next (Python's string hashing), which SQLite does not care for."""
    if sql is None:
        return None
    return tuple(sorted(line.strip().rstrip(",").strip() for line in sql.splitlines()))


def _statements(text: str) -> list:
    """The canonical statements of a template (comments left out)."""
    body = "\n".join(line for line in text.splitlines() if not line.startswith("-- "))
    return sorted(_canonical(part) for part in body.split(";\n") if part.strip())


def _contents(db, root: str) -> dict:
    """Schema objects, pragmas and every row of a store, with its root path and the times of
    creation replaced (they differ between two stores by construction)."""
    with sqlite3.connect(db) as conn:
        schema = sorted(
            (kind, name, table, _canonical(sql))
            for kind, name, table, sql in conn.execute(
                "SELECT type, name, tbl_name, sql FROM sqlite_master"
            )
        )
        pragmas = {
            p: conn.execute(f"PRAGMA {p}").fetchone()[0]
            for p in ("user_version", "application_id", "page_size", "auto_vacuum", "encoding")
        }
        rows = {}
        for (table,) in conn.execute("SELECT name FROM sqlite_master WHERE type = 'table'"):
            cursor = conn.execute(f'SELECT * FROM "{table}"')
            names = [d[0] for d in cursor.description]
            found = []
            for row in cursor:
                entry = dict(zip(names, row, strict=True))
                for key in ("creation_time", "last_update_time"):
                    if key in entry:
                        entry[key] = "time"
                found.append(
                    {
                        k: v.replace(root, "<root>") if isinstance(v, str) else v
                        for k, v in entry.items()
                    }
                )
            rows[table] = sorted(found, key=repr)
    return {"schema": schema, "pragmas": pragmas, "rows": rows}


def test_the_template_is_what_the_installed_mlflow_creates():
    """Fails when MLflow changes what it creates (a new release): record the template again
    with ``python -m validate.tracking_create --write`` (until then MLflow creates stores,
    since the installed release is not the template's)."""
    recorded = tracking_create.record_template(path=None)
    shipped = tracking_create.TEMPLATE.read_text()
    assert tracking_create.template_facts(recorded) == tracking_create.template_facts(shipped)
    assert _statements(recorded) == _statements(shipped)


def test_a_store_created_here_is_the_store_mlflow_creates(tmp_path):
    by_mlflow = tracking.resolve_store(None, tmp_path / "a b")  # a space in the path
    tracking.prepare(by_mlflow, "tno")
    here = tracking.resolve_store(None, tmp_path / "c d")
    assert tracking_create.create(here.tracking_uri, "tno") is None
    a = _contents(by_mlflow.sqlite_path, str(tmp_path / "a b"))
    b = _contents(here.sqlite_path, str(tmp_path / "c d"))
    assert a == b
    assert len(a["schema"]) > 200 and {r["name"] for r in a["rows"]["experiments"]} == {
        "Default",
        "tno",
    }
    assert sorted(p.name for p in here.artifact_root.iterdir()) == sorted(
        p.name for p in by_mlflow.artifact_root.iterdir()
    )
    # a second experiment in each store: the same rows again
    tracking.prepare(by_mlflow, "umeda")
    assert tracking_create.create(here.tracking_uri, "umeda") is None
    assert _contents(by_mlflow.sqlite_path, str(tmp_path / "a b")) == _contents(
        here.sqlite_path, str(tmp_path / "c d")
    )


def test_mlflow_reads_and_writes_a_store_created_here(tmp_path):
    store = tracking.resolve_store(None, tmp_path)
    assert tracking_create.create(store.tracking_uri, "tno") is None
    experiment_id = tracking.prepare(store, "tno")  # MLflow finds it as it would have made it
    client = tracking.Tracker(store).client
    experiment = client.get_experiment_by_name("tno")
    assert experiment.experiment_id == experiment_id == "1"
    assert experiment.tags[tracking.EXPERIMENT_KIND_TAG] == tracking.EXPERIMENT_KIND
    assert experiment.artifact_location == str(store.artifact_root / "tno")
    assert client.get_experiment("0").artifact_location == str(store.artifact_root / "0")
    run = client.create_run(experiment_id, run_name="r")
    client.log_metric(run.info.run_id, "m", 2.5)
    client.set_terminated(run.info.run_id)
    found = client.search_runs([experiment_id])
    assert [(r.info.run_name, r.data.metrics) for r in found] == [("r", {"m": 2.5})]


def test_a_case_tracker_creates_the_store_without_mlflow(tmp_path):
    store = tracking.resolve_store(None, tmp_path / "new")
    tracker = tracking_worker.BackgroundTracker(store.tracking_uri, experiment="first")
    assert tracker.lite_unavailable is None and not tracker.preparing
    assert tracker._process is None  # neither a preparing process nor MLflow's worker
    tracker.start_parent("first", "p")
    tracker.log_child("sim", metrics={"m": 2.0})
    parent = tracker.finish("FINISHED")
    client = tracking.Tracker(store).client
    assert client.get_run(parent).info.status == "FINISHED"
    assert [r.data.metrics for r in client.search_runs(["1"], "tags.mlflow.parentRunId != ''")]


CREATOR = """
import sys
from validate import tracking_create
print(tracking_create.create(sys.argv[1], sys.argv[2]))
"""


def test_creators_that_race_make_one_store(tmp_path):
    store = tracking.resolve_store(None, tmp_path)
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", CREATOR, store.tracking_uri, name],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for name in ("tno", "tno", "umeda", "tno")
    ]
    outs = [p.communicate(timeout=120) for p in procs]
    assert [p.returncode for p in procs] == [0] * 4, [o[1][-2000:] for o in outs]
    assert [o[0].strip() for o in outs] == ["None"] * 4
    with sqlite3.connect(store.sqlite_path) as conn:
        assert conn.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        names = sorted(r[0] for r in conn.execute("SELECT name FROM experiments"))
    assert names == ["Default", "tno", "umeda"]
    assert not list(store.sqlite_path.parent.glob("mlflow.db.creating-*"))


def test_another_mlflow_release_is_left_to_mlflow(tmp_path, monkeypatch):
    monkeypatch.setattr(tracking_create, "installed_mlflow", lambda: "9.0.0")
    store = tracking.resolve_store(None, tmp_path)
    reason = tracking_create.create(store.tracking_uri, "tno")
    assert reason.startswith("MLflow 9.0.0 is installed, the template is MLflow 3.")
    assert not store.sqlite_path.exists()


def test_an_older_schema_and_a_deleted_experiment_are_left_to_mlflow(tmp_path):
    store = tracking.resolve_store(None, tmp_path)
    assert tracking_create.create(store.tracking_uri, "tno") is None
    with sqlite3.connect(store.sqlite_path) as conn:
        conn.execute("UPDATE experiments SET lifecycle_stage = 'deleted' WHERE name = 'tno'")
    assert "deleted" in tracking_create.create(store.tracking_uri, "tno")
    with sqlite3.connect(store.sqlite_path) as conn:
        conn.execute("UPDATE alembic_version SET version_num = 'older'")
    assert "migrated by MLflow" in tracking_create.create(store.tracking_uri, "other")
    with sqlite3.connect(store.sqlite_path) as conn:
        assert [r[0] for r in conn.execute("SELECT name FROM experiments")] == ["Default", "tno"]


def test_a_failed_creation_leaves_no_database(tmp_path, monkeypatch):
    broken = tmp_path / "broken.sql"
    text = tracking_create.TEMPLATE.read_text()
    broken.write_text(text.replace("COMMIT;", "CREATE TABLE oops (;\nCOMMIT;"))
    monkeypatch.setattr(tracking_create, "TEMPLATE", broken)
    store = tracking.resolve_store(None, tmp_path / "new")
    with pytest.raises(sqlite3.Error):
        tracking_create.create(store.tracking_uri, "tno")
    assert not store.sqlite_path.exists()
    assert not list(store.sqlite_path.parent.glob("mlflow.db*"))
    # the case's tracker then leaves it to MLflow, in the background as before
    tracker = tracking_worker.BackgroundTracker(store.tracking_uri, experiment="tno")
    assert tracker.preparing and "not created here" in tracker.lite_unavailable
    assert tracker.finish() is None
