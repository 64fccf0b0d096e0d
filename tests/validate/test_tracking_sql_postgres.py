"""The SQL writer of child runs on PostgreSQL (validate.tracking_sql, dialect ``postgresql``):
a child it writes into a PostgreSQL store looks to MLflow's client exactly like one logged
through the client API, as on SQLite (test_tracking_sql.py).

The database is the one ``scripts/team_server.sh`` sets up (its MLflow server creates the
tables); the test logs into it directly with a ``postgresql+psycopg2://`` URI. Skipped, with
the reason, where PostgreSQL's binaries are absent (test_postgres_server.py).
"""

from __future__ import annotations

import pytest
from test_postgres_server import server_dir, skip_reason, team_server  # noqa: F401 - fixture
from test_tracking_sql import same_child_both_ways

from mlflow_server import free_port
from validate import tracking, tracking_sql

pytestmark = pytest.mark.skipif(skip_reason() is not None, reason=skip_reason() or "")


@pytest.mark.slow  # run by .ci/run after the default suite
def test_a_child_written_into_postgresql_looks_like_one_logged_through_the_api(
    server_dir,  # noqa: F811 - the fixture
    tmp_path,
    monkeypatch,
):
    pytest.importorskip("psycopg2")
    from mlflow import MlflowClient
    from mlflow.store.tracking.sqlalchemy_store import SqlAlchemyStore

    port, pg_port = free_port(), free_port()
    uri = f"postgresql+psycopg2://mlflow@127.0.0.1:{pg_port}/mlflow"
    started = team_server("start", str(server_dir), "--port", str(port), "--pg-port", str(pg_port))
    assert started.returncode == 0, started.stderr[-3000:]
    try:
        monkeypatch.setenv("PGPASSFILE", str(server_dir / "pgpass"))
        MlflowClient(uri).create_experiment("sqlpg", artifact_location=str(tmp_path / "art"))
        tracker = tracking.Tracker(tracking.resolve_store(uri), root=tmp_path)
        assert tracking.prepare(tracker.store, "sqlpg")
        assert isinstance(tracker._fast_writer(), tracking_sql.SqlChildWriter)
        same_child_both_ways(tracker, tmp_path, monkeypatch, "sqlpg")
        batch = tracker.start_parent("sqlpg", "batch")
        monkeypatch.setattr(tracker, "_writer", None)  # the writer again (the API was forced)
        assert isinstance(tracker._fast_writer(), tracking_sql.SqlChildWriter)
        ids = tracker.log_children(
            batch, [dict(run_name=f"sim{k}", params={"k": k}, metrics={"x": k}) for k in range(4)]
        )
        children = {c.info.run_id: c for c in tracker.children(batch)}
        assert [children[i].info.run_name for i in ids] == ["sim0", "sim1", "sim2", "sim3"]
        assert {c.info.status for c in children.values()} == {"FINISHED"}
        assert [children[i].data.metrics["x"] for i in ids] == [0.0, 1.0, 2.0, 3.0]
    finally:
        engine = SqlAlchemyStore._engine_map.pop(uri, None)  # its connections, before the stop
        if engine is not None:
            engine.dispose()
        stopped = team_server("stop", str(server_dir), timeout=120)
    assert stopped.returncode == 0, stopped.stderr[-3000:]
