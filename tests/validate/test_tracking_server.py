"""A tracked case read back through a real ``mlflow server`` and its REST API, and a case
logged through the server (``tracking.uri=http://...``).

The store is written the way the app writes it (a :class:`validate.tracking.Session` into the
embedded SQLite store, artifacts under ``mlruns/artifacts``); a tracking server is then
started on 127.0.0.1 over that database and the runs are read back with plain urllib, as any
other tool would. A second case is then logged through the server, which checks every
``log_batch`` against MLflow's limits itself.
"""

from __future__ import annotations

import threading
import time
from pathlib import Path

import pytest
from tracking_helpers import copied_store, memory_tmp_fixture, migrated_db

from mlflow_server import get_json, metrics_of, post_json, serve, tags_of
from validate import tracking
from validate.errors import TrackingFailed

memory_tmp = memory_tmp_fixture()

SPEEDS = [(64.96, 0.41), (75.68, 0.52), (82.73, 0.63)]


def log_case(store: tracking.Store, run_dir: Path) -> tuple[str, dict[float, str]]:
    """A case of three simulations into ``store``: its parent id and the children's ids."""
    session = tracking.Session(store, "tno")
    session.ready()
    session.start_parent("tno (3 simulations)", {"case": "tno"}, params={"seeds": [1]},
                         case_key="KEY")  # fmt: skip
    for speed, rms in SPEEDS:
        session.log_child(
            f"speed_kmh={speed}",
            f"hash{speed}",
            params={"speed_kmh": speed},
            metrics={"rms_kN.FL": rms, "rms_kN.FR": rms / 2},
            tags={"case": "tno"},
            files=[run_dir / "plots" / "wheel_loads.png"],
            base_dir=run_dir,
        )
    parent = session.finish("FINISHED", metrics={"score.total": 0.9}, tags={"gate": "pass"})
    children = session.tracker.children(parent)
    return parent, {float(c.data.params["speed_kmh"]): c.info.run_id for c in children}


def test_runs_read_back_and_written_through_the_rest_api(memory_tmp, tmp_path_factory):
    store = copied_store(migrated_db(tmp_path_factory), memory_tmp)
    run_dir = memory_tmp / "run"
    (run_dir / "plots").mkdir(parents=True)
    (run_dir / "plots" / "wheel_loads.png").write_bytes(b"\x89PNG\r\n\x1a\n")
    parent, logged = log_case(store, run_dir)

    with serve(store.tracking_uri, store.artifact_root, memory_tmp / "server.log") as base:
        experiment = get_json(
            base, "/api/2.0/mlflow/experiments/get-by-name", experiment_name="tno"
        )["experiment"]
        assert Path(experiment["artifact_location"]).is_relative_to(store.artifact_root)

        parent_run = get_json(base, "/api/2.0/mlflow/runs/get", run_id=parent)["run"]
        assert parent_run["info"]["status"] == "FINISHED"
        assert metrics_of(parent_run)["score.total"] == 0.9
        assert tags_of(parent_run)["gate"] == "pass"

        found = post_json(
            base,
            "/api/2.0/mlflow/runs/search",
            {
                "experiment_ids": [experiment["experiment_id"]],
                "filter": f"tags.`mlflow.parentRunId` = '{parent}'",
            },
        )["runs"]
        assert sorted(r["info"]["run_id"] for r in found) == sorted(logged.values())
        for speed, run_id in logged.items():
            run = get_json(base, "/api/2.0/mlflow/runs/get", run_id=run_id)["run"]
            assert run["info"]["status"] == "FINISHED"
            params = {p["key"]: p["value"] for p in run["data"]["params"]}
            assert float(params["speed_kmh"]) == speed
            assert set(metrics_of(run)) == {"rms_kN.FL", "rms_kN.FR"}
            assert tags_of(run)["sim_hash"] == f"hash{speed}"
            listed = get_json(base, "/api/2.0/mlflow/artifacts/list", run_id=run_id, path="plots")
            assert [f["path"] for f in listed["files"]] == ["plots/wheel_loads.png"]

        # A case through the server (tracking.uri=http://...), with a child wider than one
        # request may carry: the server refuses a log_batch beyond MLflow's limits.
        remote = tracking.check_uri(base)
        session = tracking.Session(remote, "tno")
        session.ready()
        session.start_parent("tno via server", {"case": "tno"}, case_key="OTHER KEY")
        params = {"girder": {f"p{i:03d}": i for i in range(150)}}
        metrics = {f"m{i:04d}": float(i) for i in range(1500)}
        tags = {f"t{i:03d}": "x" for i in range(120)}
        session.log_child("wide", "hash-wide", params, metrics, tags)
        via_server = session.finish("FINISHED", metrics={"score.total": 0.8})
        assert via_server != parent and not session.resumed
        run = get_json(base, "/api/2.0/mlflow/runs/get", run_id=via_server)["run"]
        assert run["info"]["status"] == "FINISHED"
        assert metrics_of(run) == {"score.total": 0.8}
        (wide,) = session.tracker.children(via_server)
        assert wide.info.status == "FINISHED"
        assert wide.data.params == tracking.flatten(params) and len(wide.data.params) == 150
        assert wide.data.metrics == metrics
        assert {k: wide.data.tags[k] for k in tags} == tags


@pytest.mark.slow  # a server's start, then the 10 s the session is allowed
def test_a_server_that_stops_answering_ends_the_session_within_seconds(memory_tmp):
    store = tracking.resolve_store(None, memory_tmp)
    with serve(store.tracking_uri, store.artifact_root, memory_tmp / "server.log") as base:
        session = tracking.Session(tracking.check_uri(base), "tno")
        session.ready()
        session.start_parent("tno", {"case": "tno"}, case_key="KEY")
        session.log_child("sim0", "hash0", {"speed_kmh": 1.0}, {"rms_kN.FL": 1.0}, {})
        deadline = time.monotonic() + 60
        while session.logged < 1 and time.monotonic() < deadline:
            time.sleep(0.05)
        assert session.logged == 1, session.error
    # the server is gone; the case goes on logging and then ends
    session.log_child("sim1", "hash1", {"speed_kmh": 2.0}, {"rms_kN.FL": 2.0}, {})
    outcome: list[BaseException | None] = []

    def finish() -> None:
        try:
            session.finish("FINISHED")
            outcome.append(None)
        except BaseException as exc:  # noqa: BLE001 - looked at below
            outcome.append(exc)

    ender = threading.Thread(target=finish, daemon=True)
    ender.start()
    ender.join(10.0)
    assert outcome, "finish() still waiting for the server 10 s after it stopped answering"
    assert isinstance(outcome[0], TrackingFailed) and base in str(outcome[0])
