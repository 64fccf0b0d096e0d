"""Unit tests of the MLflow tracking layer (validate.tracking): store resolution, one-time
creation, flattening, and the run lifecycle (FINISHED / FAILED / KILLED, never RUNNING)."""

from __future__ import annotations

import json
import math
import sqlite3
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from omegaconf import OmegaConf

from validate import tracking
from validate.callbacks import BASIC_SWEEPER, count_jobs

EXPERIMENT = "unit"


@pytest.fixture(scope="module")
def store(tmp_path_factory) -> tracking.Store:
    """One embedded store for the lifecycle tests (its creation is the expensive part)."""
    root = tmp_path_factory.mktemp("project")
    made = tracking.resolve_store(None, root)
    tracking.prepare(made, EXPERIMENT)
    return made


@pytest.fixture(scope="module")
def tracker(store) -> tracking.Tracker:
    return tracking.Tracker(store, root=store.artifact_root.parent)


@pytest.fixture
def parent(tracker):
    """An open parent run, ended FINISHED after the test if the test left it open."""
    run_id = tracker.start_parent(EXPERIMENT, "parent", tracking.standard_tags(case="unit"))
    yield run_id
    if tracker.status(run_id) == "RUNNING":
        tracker.finish(run_id)


def running_runs(tracker) -> list[str]:
    experiment = tracker.client.get_experiment_by_name(EXPERIMENT)
    runs = tracker.client.search_runs([experiment.experiment_id], "attributes.status = 'RUNNING'")
    return [r.info.run_id for r in runs]


# ----------------------------------------------------------------------- store resolution


def test_default_store_is_sqlite_under_mlruns(tmp_path):
    store = tracking.resolve_store(None, tmp_path)
    db = (tmp_path / "mlruns" / "mlflow.db").resolve()
    assert store.tracking_uri == f"sqlite:///{db}"
    assert store.tracking_uri.startswith("sqlite:////")  # four slashes: an absolute path
    assert store.artifact_root == db.parent / "artifacts"
    assert store.lock_path == db.parent / ".lock"
    assert tracking.resolve_store("", tmp_path) == store


def test_given_uris_are_used_as_given(tmp_path, monkeypatch):
    absolute = tracking.resolve_store(f"sqlite:///{tmp_path}/other/x.db")
    assert absolute.tracking_uri == f"sqlite:///{tmp_path}/other/x.db"
    assert absolute.artifact_root == tmp_path / "other" / "artifacts"
    server = tracking.resolve_store("http://127.0.0.1:5000")
    assert server == tracking.Store("http://127.0.0.1:5000", None)
    assert server.lock_path is None
    # A relative SQLite path is pinned to the working directory so that every job agrees.
    monkeypatch.chdir(tmp_path)
    relative = tracking.resolve_store("sqlite:///rel/y.db")
    assert relative.sqlite_path == tmp_path.resolve() / "rel" / "y.db"


@pytest.mark.parametrize(
    "uri", ["./mlruns", "mlruns", "/abs/mlruns", "file:///abs/mlruns", "C:\\x"]
)
def test_file_stores_are_refused_with_a_hint(uri):
    with pytest.raises(ValueError, match="sqlite:////abs/path/mlflow.db"):
        tracking.resolve_store(uri)


def test_in_memory_sqlite_is_refused():
    with pytest.raises(ValueError, match="in-memory"):
        tracking.resolve_store("sqlite://")


def test_project_root_from_env_pyproject_or_cwd(tmp_path, monkeypatch):
    monkeypatch.delenv(tracking.ROOT_ENV, raising=False)
    mine, other = tmp_path / "mine", tmp_path / "mine" / "sub" / "other"
    (other / "deep").mkdir(parents=True)
    (mine / "pyproject.toml").write_text('[project]\nname = "vbisim"\n')
    (other / "pyproject.toml").write_text('[project]\nname = "something-else"\n')
    monkeypatch.chdir(other / "deep")
    assert tracking.project_root() == mine.resolve()  # skips the foreign pyproject
    monkeypatch.setenv(tracking.ROOT_ENV, str(other))
    assert tracking.project_root() == other.resolve()
    monkeypatch.delenv(tracking.ROOT_ENV)
    lone = tmp_path / "lone"
    lone.mkdir()
    monkeypatch.chdir(lone)
    if not any((p / "pyproject.toml").is_file() for p in lone.resolve().parents):
        assert tracking.project_root() == lone.resolve()


def test_experiment_name_precedence():
    assert (
        tracking.experiment_name({"tracking": {"experiment": "x"}, "case": {"name": "tno"}}) == "x"
    )
    assert (
        tracking.experiment_name({"tracking": {"experiment": None}, "case": {"name": "tno"}})
        == "tno"
    )
    assert (
        tracking.experiment_name(OmegaConf.create({"tracking": {"experiment": None}})) == "Default"
    )


# -------------------------------------------------------------------- one-time creation


def test_prepare_is_idempotent(store, tracker):
    first = tracking.prepare(store, EXPERIMENT)
    assert tracking.prepare(store, EXPERIMENT) == first
    names = [e.name for e in tracker.client.search_experiments()]
    assert names.count(EXPERIMENT) == 1
    location = tracker.client.get_experiment(first).artifact_location
    assert Path(location.removeprefix("file://")).is_relative_to(store.artifact_root)
    # MLflow's own Default experiment also points into the store, not the working directory.
    default = tracker.client.get_experiment("0").artifact_location
    assert Path(default.removeprefix("file://")).is_relative_to(store.artifact_root)


def test_prepare_restores_a_deleted_experiment(store, tracker):
    run_id = tracking.prepare(store, "deleted-once")
    tracker.client.delete_experiment(run_id)
    assert tracking.prepare(store, "deleted-once") == run_id
    assert tracker.client.get_experiment(run_id).lifecycle_stage == "active"


RACER = textwrap.dedent(
    """
    import sys, time
    from pathlib import Path
    from validate import tracking
    tracking._mlflow()
    import mlflow.store.tracking.sqlalchemy_store  # imported before the start signal
    store = tracking.resolve_store(None, Path(sys.argv[1]))
    go = Path(sys.argv[2])
    print("READY", flush=True)
    while not go.exists():
        time.sleep(0.001)
    print("EXPERIMENT", tracking.prepare(store, "tno"), flush=True)
    """
)


def test_concurrent_first_creation_does_not_corrupt(tmp_path):
    """Two processes create the same fresh store at the same instant.

    Both import MLflow, report READY and wait for a start file, then call ``prepare`` within
    about a millisecond of each other. Without the file lock MLflow's first-time migrations
    race ("duplicate column name", "table experiments already exists"); with it, both get the
    one experiment and the database passes SQLite's integrity check.
    """
    script, go = tmp_path / "racer.py", tmp_path / "go"
    script.write_text(RACER)
    procs = [
        subprocess.Popen(
            [sys.executable, str(script), str(tmp_path), str(go)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for _ in range(2)
    ]
    try:
        for proc in procs:
            assert proc.stdout.readline().strip() == "READY"
        go.touch()
        outputs = [p.communicate(timeout=120) for p in procs]
    finally:
        for proc in procs:
            if proc.poll() is None:
                proc.kill()
    for proc, (_, err) in zip(procs, outputs, strict=True):
        assert proc.returncode == 0, err[-2000:]
    ids = {line.split()[1] for out, _ in outputs for line in out.splitlines()}
    assert len(ids) == 1, outputs
    with sqlite3.connect(tmp_path / "mlruns" / "mlflow.db") as con:
        assert con.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        assert con.execute("SELECT count(*) FROM alembic_version").fetchone() == (1,)
        names = [n for (n,) in con.execute("SELECT name FROM experiments")]
    assert names.count("tno") == 1


# ---------------------------------------------------------------------------- flattening


def test_flatten_dotted_keys_lists_and_scalars():
    cfg = {
        "speed_kmh": 75.68,
        "vehicle": {"name": "tno_7dof", "mass_kg": {"body": 14790.0, "front_axle": 650}},
        "case": {"speeds_kmh": [64.96, 75.68, 82.73], "items": [{"id": "a"}], "none": []},
        "road": {"seed": None, "coherent": True, "extra": {}},
        "hydra": {"run": {"dir": "x"}},
    }
    flat = tracking.flatten(cfg)
    assert flat == {
        "speed_kmh": "75.68",
        "vehicle.name": "tno_7dof",
        "vehicle.mass_kg.body": "14790.0",
        "vehicle.mass_kg.front_axle": "650",
        "case.speeds_kmh": "64.96, 75.68, 82.73",
        "case.items": '[{"id": "a"}]',
        "case.none": "[]",
        "road.seed": "null",
        "road.coherent": "true",
        "road.extra": "{}",
    }
    assert tracking.flatten(flat) == flat  # flat input passes through


def test_flatten_resolves_omegaconf_interpolations():
    cfg = OmegaConf.create({"speed_kmh": 60.0, "scenario": {"label": "v${speed_kmh}"}})
    assert tracking.flatten(cfg)["scenario.label"] == "v60.0"


def test_flatten_truncates_and_sanitises_to_mlflow_limits():
    from mlflow.utils import validation

    assert tracking.MAX_PARAM_VALUE_LENGTH == validation.MAX_PARAM_VAL_LENGTH
    assert tracking.MAX_TAG_VALUE_LENGTH == validation.MAX_TAG_VAL_LENGTH
    assert tracking.MAX_KEY_LENGTH == validation.MAX_ENTITY_KEY_LENGTH
    assert tracking.PARAMS_TAGS_PER_BATCH == validation.MAX_PARAMS_TAGS_PER_BATCH
    assert tracking.METRICS_PER_BATCH == validation.MAX_METRICS_PER_BATCH
    flat = tracking.flatten({"long": "x" * 10_000, "we!rd key": 1, "a/../b": 2, "k" * 300: 3})
    assert len(flat["long"]) == validation.MAX_PARAM_VAL_LENGTH
    assert flat["long"].endswith("[truncated]")
    assert "we_rd key" in flat and "a/b" in flat and "k" * 250 in flat
    for key in flat:  # MLflow's own validators accept every key
        validation._validate_param_name(key)


def test_flatten_keeps_keys_that_collide_after_sanitising():
    flat = tracking.flatten({"a!b": 1, "a?b": 2})
    assert sorted(flat.values()) == ["1", "2"]


# ----------------------------------------------------------------------- run lifecycle


def test_child_run_finished_with_params_metrics_tags(tracker, parent):
    child = tracker.log_child(
        parent,
        "speed 75.68",
        params={"speed_kmh": 75.68, "road": {"seed": 2}},
        metrics={"rms_kN.FL": 1.25, "dif": {"G1": 1.1}},
        tags=tracking.standard_tags(case="tno", suite="tno", gate=True),
    )
    run = tracker.client.get_run(child)
    assert run.info.status == "FINISHED"
    assert run.info.run_name == "speed 75.68"
    assert run.data.params == {"speed_kmh": "75.68", "road.seed": "2"}
    assert run.data.metrics == {"rms_kN.FL": 1.25, "dif.G1": 1.1}
    tags = run.data.tags
    assert tags["mlflow.parentRunId"] == parent
    assert tags["mlflow.runName"] == "speed 75.68"
    assert (tags["case"], tags["suite"], tags["gate"]) == ("tno", "tno", "pass")
    assert tags["git_commit"] == tracking.source_commit(tracker.root)  # the running code's commit
    assert [c.info.run_id for c in tracker.children(parent)] == [child]


def test_child_with_more_params_than_one_batch_lands_whole(tracker, parent, tmp_path):
    params = {"girder": {f"p{i:03d}": i for i in range(250)}, "speed_kmh": 60.0}
    metrics = {f"m{i:04d}": float(i) for i in range(1200)}  # more than one batch holds, too
    run_dir = tmp_path / "sim"
    (run_dir / "plots").mkdir(parents=True)
    (run_dir / "summary.json").write_text("{}")
    (run_dir / "plots" / "a.png").write_bytes(b"png")
    child = tracker.log_child(
        parent,
        "wide",
        params=params,
        metrics=metrics,
        artifacts=[run_dir / "summary.json", run_dir / "plots"],
        tags={"case": "unit"},
        base_dir=run_dir,
    )
    run = tracker.client.get_run(child)
    assert run.info.status == "FINISHED" and run.info.end_time >= run.info.start_time
    assert run.data.params == tracking.flatten(params) and len(run.data.params) == 251
    assert run.data.metrics == metrics
    assert run.data.tags["case"] == "unit" and run.data.tags["mlflow.parentRunId"] == parent
    listed = {f.path for f in tracker.client.list_artifacts(child)}
    assert listed == {"summary.json", "plots"}
    assert [f.path for f in tracker.client.list_artifacts(child, "plots")] == ["plots/a.png"]
    assert child not in tracker._artifact_repos  # forgotten once the run ended


def test_sqlite_store_runs_in_wal_mode(store, tracker):
    from mlflow.store.tracking.sqlalchemy_store import SqlAlchemyStore

    engine = SqlAlchemyStore._get_or_create_engine(store.tracking_uri)
    with engine.connect() as conn:
        assert conn.exec_driver_sql("PRAGMA journal_mode").scalar() == "wal"
        assert conn.exec_driver_sql("PRAGMA synchronous").scalar() == 1  # NORMAL
        assert conn.exec_driver_sql("PRAGMA busy_timeout").scalar() >= 20000
    with sqlite3.connect(store.sqlite_path) as other:  # recorded in the file, for every process
        assert other.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_git_commit_unknown_outside_a_repository(tmp_path):
    assert tracking.git_commit(tmp_path) == "unknown"


def test_nonfinite_metrics_are_skipped_and_listed(tracker, parent):
    child = tracker.log_child(
        parent,
        "nan",
        metrics={"rms_kN.FL": math.nan, "rms_kN.FR": 2.0, "dif.G1": math.inf, "n": 3},
    )
    run = tracker.client.get_run(child)
    assert run.info.status == "FINISHED"
    assert run.data.metrics == {"rms_kN.FR": 2.0, "n": 3.0}
    assert run.data.tags[tracking.SKIPPED_METRICS_TAG] == "dif.G1=inf, rms_kN.FL=nan"


def test_child_that_raises_is_failed_and_the_error_propagates(tracker, parent, tmp_path):
    with pytest.raises(FileNotFoundError):
        tracker.log_child(parent, "missing", metrics={"a": 1.0}, artifacts=[tmp_path / "nope"])
    with pytest.raises(TypeError, match="not a number"):
        tracker.log_child(parent, "text metric", metrics={"a": "high"})
    statuses = {c.info.run_name: c.info.status for c in tracker.children(parent)}
    assert statuses == {"missing": "FAILED", "text metric": "FAILED"}
    assert running_runs(tracker) == [parent]


def test_child_interrupted_is_killed(tracker, parent, monkeypatch):
    """Through the client API (the SQL writer writes a child whole or not at all:
    test_tracking_sql.py)."""

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(tracker, "_writer", False)
    monkeypatch.setattr(tracker, "log_artifacts", interrupt)
    with pytest.raises(KeyboardInterrupt):
        tracker.log_child(parent, "interrupted", metrics={"a": 1.0})
    monkeypatch.undo()
    assert [c.info.status for c in tracker.children(parent)] == ["KILLED"]


def test_artifacts_land_under_the_store(tracker, parent, tmp_path, store):
    run_dir = tmp_path / "run"
    (run_dir / "plots").mkdir(parents=True)
    (run_dir / "plots" / "wheel_loads.png").write_bytes(b"\x89PNG\r\n\x1a\n")
    (run_dir / "summary.json").write_text(json.dumps({"rms_kN.FL": 1.0}))
    (run_dir / ".hydra").mkdir()
    (run_dir / ".hydra" / "config.yaml").write_text("speed_kmh: 60\n")
    by_base = tracker.log_child(
        parent,
        "relative",
        artifacts=[run_dir / "summary.json", run_dir / "plots" / "wheel_loads.png"],
        base_dir=run_dir,
    )
    by_name = tracker.log_child(
        parent, "by name", artifacts=[run_dir / ".hydra", run_dir / "summary.json"]
    )

    def listing(run_id):
        uri = tracker.client.get_run(run_id).info.artifact_uri
        root = Path(uri.removeprefix("file://"))
        assert root.is_relative_to(store.artifact_root)
        return sorted(p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file())

    assert listing(by_base) == ["plots/wheel_loads.png", "summary.json"]
    assert listing(by_name) == [".hydra/config.yaml", "summary.json"]


def test_parent_run_context_ends_finished_failed_or_killed(tracker):
    with tracker.parent_run(EXPERIMENT, "ok", tracking.standard_tags(case="unit")) as ok:
        assert tracker.status(ok) == "RUNNING"
    with pytest.raises(RuntimeError), tracker.parent_run(EXPERIMENT, "boom") as boom:
        raise RuntimeError("simulation diverged")
    with pytest.raises(KeyboardInterrupt), tracker.parent_run(EXPERIMENT, "ctrl-c") as ctrl_c:
        raise KeyboardInterrupt
    with tracker.parent_run(EXPERIMENT, "scored") as scored:
        tracker.finish(scored, "FINISHED", metrics={"score.total": 0.75}, tags={"gate": False})
    states = [tracker.status(r) for r in (ok, boom, ctrl_c, scored)]
    assert states == ["FINISHED", "FAILED", "KILLED", "FINISHED"]
    run = tracker.client.get_run(scored)
    assert run.data.metrics["score.total"] == 0.75
    assert run.data.tags["gate"] == "fail"
    assert running_runs(tracker) == []


def test_finish_refuses_an_unknown_status_and_a_failing_finish_fails(tracker, parent, tmp_path):
    with pytest.raises(ValueError, match="status"):
        tracker.finish(parent, "DONE")
    assert tracker.status(parent) == "RUNNING"
    with pytest.raises(FileNotFoundError):
        tracker.finish(parent, "FINISHED", artifacts=[tmp_path / "absent.csv"])
    assert tracker.status(parent) == "FAILED"


def test_many_params_and_metrics_go_in_batches(tracker, parent):
    params = {f"p{i:03d}": i for i in range(250)}
    metrics = {f"m{i:04d}": float(i) for i in range(1200)}
    child = tracker.log_child(parent, "big", params=params, metrics=metrics)
    run = tracker.client.get_run(child)
    assert len(run.data.params) == 250 and len(run.data.metrics) == 1200


# ------------------------------------------------------------------------ multirun glue


def test_current_parent_id_reads_the_sweep_file(tmp_path):
    assert tracking.current_parent_id(tmp_path) is None
    (tmp_path / tracking.PARENT_ID_FILE).write_text("abc123\n")
    assert tracking.current_parent_id(tmp_path) == "abc123"
    assert tracking.multirun_parent_id() is None  # not inside a Hydra job


@pytest.mark.parametrize(
    "overrides, params, expected",
    [
        (["speed_kmh=60,70,80,90"], {}, 4),
        (["speed_kmh=60,70", "road.seed=range(3)", "solver.dt_s=0.001"], {}, 6),
        (["speed_kmh=60"], {"road.seed": "1,2,3"}, 3),
        (["speed_kmh=60,70"], {"speed_kmh": "1,2,3"}, 2),  # the command line wins
        (["road=glob(*)"], {}, None),  # needs the config loader: unknown
    ],
)
def test_count_jobs_matches_the_basic_sweeper(overrides, params, expected):
    cfg = OmegaConf.create(
        {
            "hydra": {
                "overrides": {"task": overrides},
                "sweeper": {"_target_": BASIC_SWEEPER, "params": params},
            }
        }
    )
    assert count_jobs(cfg) == expected
