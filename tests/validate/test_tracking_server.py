"""A tracked case read back through a real ``mlflow server`` and its REST API.

The store is written the way the app writes it (embedded SQLite, artifacts under
``mlruns/artifacts``); a tracking server is then started on 127.0.0.1 over that database and
the runs are read back with plain urllib, as any other tool would. One more child run is
logged through the server (``tracking.uri=http://...``) to check that path too.
"""

from __future__ import annotations

from pathlib import Path

from mlflow_server import get_json, metrics_of, post_json, serve, tags_of
from validate import tracking


def test_runs_read_back_through_the_rest_api(tmp_path):
    store = tracking.resolve_store(None, tmp_path)
    tracker = tracking.Tracker(store, root=tmp_path)
    run_dir = tmp_path / "run"
    (run_dir / "plots").mkdir(parents=True)
    (run_dir / "plots" / "wheel_loads.png").write_bytes(b"\x89PNG\r\n\x1a\n")
    logged = {}
    with tracker.parent_run(
        "tno", "case tno", tracking.standard_tags(case="tno", suite="tno")
    ) as parent:
        for speed, rms in [(64.96, 0.41), (75.68, 0.52), (82.73, 0.63)]:
            logged[speed] = tracker.log_child(
                parent,
                f"speed_kmh={speed}",
                params={"speed_kmh": speed},
                metrics={"rms_kN.FL": rms, "rms_kN.FR": rms / 2},
                artifacts=[run_dir / "plots" / "wheel_loads.png"],
                base_dir=run_dir,
            )
        tracker.finish(parent, metrics={"score.total": 0.9}, tags={"gate": True})

    with serve(store.tracking_uri, store.artifact_root, tmp_path / "server.log") as base:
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
            listed = get_json(base, "/api/2.0/mlflow/artifacts/list", run_id=run_id, path="plots")
            assert [f["path"] for f in listed["files"]] == ["plots/wheel_loads.png"]

        # The same layer writes through the server when tracking.uri names it.
        remote = tracking.Tracker(tracking.resolve_store(base), root=tmp_path)
        via_server = remote.log_child(parent, "via server", metrics={"rms_kN.FL": 0.7})
        run = get_json(base, "/api/2.0/mlflow/runs/get", run_id=via_server)["run"]
        assert run["info"]["status"] == "FINISHED"
        assert metrics_of(run) == {"rms_kN.FL": 0.7}
        assert tags_of(run)["mlflow.parentRunId"] == parent
