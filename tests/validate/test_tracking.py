"""Unit tests of the MLflow tracking package (validate.tracking), in this process: where runs
go (store resolution, experiment naming, the store and experiment made through MLflow, a
deleted experiment refused), configs as params and metrics as finite numbers, the runs a
:class:`Tracker` writes (params, metrics, tags, artifacts, batches within MLflow's limits,
FINISHED / FAILED / KILLED), and a :class:`Session`: one invocation's runs, a case's
interrupted parent continued with only the children it lacks."""

from __future__ import annotations

import json
import math
import os
import re
import shlex
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from omegaconf import OmegaConf
from tracking_helpers import (
    copied_store,
    memory_folder,
    memory_tmp_fixture,
    migrated_db,
    run_dir,
    runs_of,
)

from validate import tracking
from validate.errors import EXIT_BAD_INPUT, ConfigError, TrackingFailed, one_line
from validate.tracking import runs as tracking_runs

memory_tmp = memory_tmp_fixture()

EXPERIMENT = "unit"


def local(uri: str) -> Path:
    """The folder of a local artifact URI (MLflow gives a plain path or a ``file://`` URI)."""
    return Path(uri.removeprefix("file://"))


@pytest.fixture(scope="module")
def store(tmp_path_factory) -> tracking.Store:
    """One embedded store for the module, its tables copied from the session's template."""
    with memory_folder(tmp_path_factory.mktemp("project")) as root:
        yield copied_store(migrated_db(tmp_path_factory), root)


@pytest.fixture(scope="module")
def tracker(store) -> tracking.Tracker:
    return tracking.Tracker(*tracking.open_experiment(store, EXPERIMENT))


@pytest.fixture
def parent(tracker):
    """An open parent run, ended FINISHED after the test if the test left it open."""
    run_id = tracker.start_run("parent", tags={"case": "unit"})
    yield run_id
    if tracker.client.get_run(run_id).info.status == "RUNNING":
        tracker.end(run_id)


def status(tracker, run_id: str) -> str:
    return tracker.client.get_run(run_id).info.status


# ----------------------------------------------------------------------- store resolution


def test_default_store_is_sqlite_under_mlruns(tmp_path):
    store = tracking.resolve_store(None, tmp_path)
    db = (tmp_path / "mlruns" / "mlflow.db").resolve()
    assert store.tracking_uri == f"sqlite:///{db}"
    assert store.tracking_uri.startswith("sqlite:////")  # four slashes: an absolute path
    assert store.sqlite_path == db
    assert store.artifact_root == db.parent / "artifacts"
    assert tracking.resolve_store("", tmp_path) == store
    assert tracking.resolve_store("  ", tmp_path) == store


def test_given_uris_are_used_as_given(tmp_path, monkeypatch):
    absolute = tracking.resolve_store(f"sqlite:///{tmp_path}/other/x.db")
    assert absolute.tracking_uri == f"sqlite:///{tmp_path}/other/x.db"
    assert absolute.artifact_root == tmp_path / "other" / "artifacts"
    with_query = tracking.resolve_store(f"sqlite:///{tmp_path}/q.db?timeout=30")
    assert with_query.tracking_uri.endswith("/q.db?timeout=30")
    assert with_query.sqlite_path == tmp_path / "q.db"
    server = tracking.resolve_store("http://127.0.0.1:5000")
    assert server == tracking.Store("http://127.0.0.1:5000", None)
    assert server.sqlite_path is None
    database = tracking.resolve_store("postgresql://u@db.example:5432/mlflow")
    assert database == tracking.Store("postgresql://u@db.example:5432/mlflow", None)
    # A relative SQLite path is pinned to the working directory so that every job agrees.
    monkeypatch.chdir(tmp_path)
    relative = tracking.resolve_store("sqlite:///rel/y.db")
    assert relative.sqlite_path == tmp_path.resolve() / "rel" / "y.db"
    assert relative.artifact_root == tmp_path.resolve() / "rel" / "artifacts"


@pytest.mark.parametrize(
    "uri", ["./mlruns", "mlruns", "/abs/mlruns", "file:///abs/mlruns", "C:\\x", "~/mlruns"]
)
def test_file_stores_are_refused_with_a_hint(uri):
    with pytest.raises(ValueError, match="sqlite:////abs/path/mlflow.db"):
        tracking.resolve_store(uri)


@pytest.mark.parametrize("uri", ["sqlite://", "sqlite:///:memory:", "sqlite:///x?mode=memory"])
def test_in_memory_sqlite_is_refused(uri):
    with pytest.raises(ValueError, match="in-memory"):
        tracking.resolve_store(uri)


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


@pytest.mark.parametrize(
    "cfg, expected",
    [
        ({"tracking": {"experiment": "x"}, "case": {"name": "tno"}}, "x"),
        ({"tracking": {"experiment": None}, "case": {"name": "tno"}}, "tno"),
        ({"tracking": {"experiment": ""}, "case": {"name": "umeda"}}, "umeda"),
        ({"tracking": {"experiment": None}}, tracking.DEFAULT_EXPERIMENT),
        ({}, tracking.DEFAULT_EXPERIMENT),
    ],
)
def test_experiment_name_precedence(cfg, expected):
    assert tracking.experiment_name(cfg) == expected
    assert tracking.experiment_name(OmegaConf.create(cfg)) == expected
    assert tracking.DEFAULT_EXPERIMENT != "Default"  # MLflow's own experiment is not used


# ------------------------------------------------------------------ the store's creation


def test_a_fresh_store_and_its_experiment_are_made_once(memory_tmp):
    store = tracking.resolve_store(None, memory_tmp)
    store.sqlite_path.parent.mkdir(parents=True)
    stale = store.sqlite_path.with_name("mlflow.db.creating-999999")
    stale.write_bytes(b"half a database")  # left by a creator killed before its rename
    client, first = tracking.open_experiment(store, "tno")
    assert store.sqlite_path.is_file()
    assert not list(store.sqlite_path.parent.glob("mlflow.db.creating-*"))
    assert tracking.open_experiment(store, "tno")[1] == first  # idempotent
    assert [e.name for e in client.search_experiments()].count("tno") == 1
    made = client.get_experiment(first)
    assert local(made.artifact_location) == store.artifact_root / "tno"
    assert made.tags["mlflow.experimentKind"] == "custom_model_development"
    other = tracking.open_experiment(store, "umeda")[1]
    assert other != first
    assert local(client.get_experiment(other).artifact_location) == store.artifact_root / "umeda"


@pytest.mark.parametrize("name", ["../../evil", "a/b c", "..", "tno: run (2)", "/abs"])
def test_each_experiment_keeps_its_artifacts_in_a_folder_of_the_store(store, name):
    client, experiment_id = tracking.open_experiment(store, name)
    folder = local(client.get_experiment(experiment_id).artifact_location)
    resolved = folder.resolve()
    assert resolved.parent == store.artifact_root.resolve(), folder
    assert client.get_experiment_by_name(name).experiment_id == experiment_id


def test_an_experiment_whose_artifacts_are_outside_the_store_is_refused(store):
    """MLflow's own ``Default`` experiment (id 0) of a new SQLite store keeps its artifacts
    under the working directory of the store's creation, outside the store: named as the
    experiment, it is refused in one line rather than scattering artifacts."""
    with pytest.raises(ConfigError) as caught:
        tracking.open_experiment(store, "Default")
    assert caught.value.key == "tracking.experiment"
    assert str(store.artifact_root) in str(caught.value)
    code, line = one_line(caught.value)
    assert code == EXIT_BAD_INPUT and "\n" not in line


def test_a_deleted_experiment_is_refused_with_its_restore_command_and_not_restored(store):
    from mlflow.entities import ViewType

    client, experiment_id = tracking.open_experiment(store, "deleted once")
    run_id = client.create_run(experiment_id).info.run_id
    client.set_terminated(run_id)
    client.delete_experiment(experiment_id)

    with pytest.raises(ConfigError) as caught:
        tracking.open_experiment(store, "deleted once")
    error = caught.value
    assert (error.key, error.value) == ("tracking.experiment", "deleted once")
    code, line = one_line(error)
    assert code == EXIT_BAD_INPUT and "\n" not in line
    command = re.search(r"restore it with: (.*)\)$", str(error)).group(1)
    assert shlex.split(command) == [
        f"MLFLOW_TRACKING_URI={store.tracking_uri}",
        "mlflow", "experiments", "restore", "--experiment-id", experiment_id,
    ]  # fmt: skip
    # nothing was restored, nor made anew under that name
    assert client.get_experiment(experiment_id).lifecycle_stage == "deleted"
    assert client.get_run(run_id).info.lifecycle_stage == "deleted"
    named = client.search_experiments(ViewType.ALL, filter_string="name = 'deleted once'")
    assert [e.experiment_id for e in named] == [experiment_id]
    # once restored (as the command does) the same experiment is used again
    client.restore_experiment(experiment_id)
    assert tracking.open_experiment(store, "deleted once")[1] == experiment_id


@pytest.mark.slow  # the mlflow command line starts in 3-8 s
def test_the_printed_restore_command_restores_the_experiment(store):
    client, experiment_id = tracking.open_experiment(store, "deleted then restored")
    client.delete_experiment(experiment_id)
    with pytest.raises(ConfigError) as caught:
        tracking.open_experiment(store, "deleted then restored")
    command = re.search(r"restore it with: (.*)\)$", str(caught.value)).group(1)
    # as a user pastes it, with the environment's scripts (mlflow) on the PATH
    path = f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"
    done = subprocess.run(
        command,
        shell=True,
        env={**os.environ, "PATH": path},
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert client.get_experiment(experiment_id).lifecycle_stage == "active"
    assert tracking.open_experiment(store, "deleted then restored")[1] == experiment_id


# ------------------------------------------------------------------- params and metrics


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
    assert tracking.flatten({"solver": {"hydra": 1}}) == {"solver.hydra": "1"}  # only top level


def test_flatten_resolves_omegaconf_interpolations():
    cfg = OmegaConf.create({"speed_kmh": 60.0, "scenario": {"label": "v${speed_kmh}"}})
    assert tracking.flatten(cfg)["scenario.label"] == "v60.0"


def test_flatten_cuts_and_cleans_to_what_mlflow_accepts(tracker, parent):
    from mlflow.utils import validation

    assert tracking_runs.MAX_PARAM_VALUE_LENGTH == validation.MAX_PARAM_VAL_LENGTH
    assert tracking_runs.MAX_TAG_VALUE_LENGTH == validation.MAX_TAG_VAL_LENGTH
    assert tracking_runs.MAX_KEY_LENGTH == validation.MAX_ENTITY_KEY_LENGTH
    assert tracking_runs.PARAMS_TAGS_PER_BATCH == validation.MAX_PARAMS_TAGS_PER_BATCH
    assert tracking_runs.METRICS_PER_BATCH == validation.MAX_METRICS_PER_BATCH
    cfg = {"long": "x" * 10_000, "we!rd key": 1, "a/../b": 2, "k" * 300: 3, "a!b": 4, "a?b": 5}
    flat = tracking.flatten(cfg)
    assert len(flat["long"]) == validation.MAX_PARAM_VAL_LENGTH
    assert flat["long"].endswith("...[truncated]") and flat["long"].startswith("x" * 5000)
    assert flat["we_rd key"] == "1" and flat["a/b"] == "2" and flat["k" * 250] == "3"
    assert sorted(v for k, v in flat.items() if k.startswith("a_b")) == ["4", "5"]  # both kept
    # and MLflow takes every one of them as it is
    run_id = tracker.start_run("odd keys", parent_id=parent, params=cfg)
    assert tracker.client.get_run(run_id).data.params == flat
    tracker.end(run_id)


def test_split_metrics_flattens_and_sets_non_finite_values_apart():
    finite, skipped = tracking.split_metrics(
        {"rms_kN": {"FL": 1.25, "FR": 2}, "dif.G1": math.inf, "bad key!": math.nan, "n": True}
    )
    assert finite == {"rms_kN.FL": 1.25, "rms_kN.FR": 2.0, "n": 1.0}
    assert skipped == {"dif.G1": "inf", "bad key_": "nan"}
    with pytest.raises(TypeError, match="'rms_kN.FL' is not a number: 'high'"):
        tracking.split_metrics({"rms_kN": {"FL": "high"}})


def test_non_finite_metrics_are_skipped_and_listed_on_the_run(tracker, parent):
    run_id = tracker.start_run("nan", parent_id=parent)
    tracker.log(run_id, metrics={"rms_kN.FL": math.nan, "rms_kN.FR": 2.0, "dif.G1": math.inf})
    tracker.log(run_id, metrics={"dif.G2": -math.inf, "n": 3})  # a second call adds to the list
    tracker.end(run_id)
    run = tracker.client.get_run(run_id)
    assert run.info.status == "FINISHED"
    assert run.data.metrics == {"rms_kN.FR": 2.0, "n": 3.0}
    assert run.data.tags["skipped_nonfinite_metrics"] == "dif.G1=inf, dif.G2=-inf, rms_kN.FL=nan"


# -------------------------------------------------------------------------- the Tracker


def test_child_run_has_its_params_metrics_and_tags(tracker, parent):
    child = tracker.start_run(
        "speed 75.68",
        parent_id=parent,
        tags={"case": "tno", "suite": "tno", "gate": True, "dt_s": 0.002, "none": None},
        params={"speed_kmh": 75.68, "road": {"seed": 2}},
    )
    assert status(tracker, child) == "RUNNING"
    tracker.log(child, metrics={"rms_kN.FL": 1.25, "dif": {"G1": 1.1}})
    tracker.end(child)
    run = tracker.client.get_run(child)
    assert run.info.status == "FINISHED" and run.info.end_time >= run.info.start_time
    assert run.info.run_name == "speed 75.68"
    assert run.data.params == {"speed_kmh": "75.68", "road.seed": "2"}
    assert run.data.metrics == {"rms_kN.FL": 1.25, "dif.G1": 1.1}
    tags = run.data.tags
    assert tags["mlflow.parentRunId"] == parent
    assert (tags["case"], tags["suite"], tags["gate"], tags["dt_s"]) == ("tno", "tno", "true",
                                                                        "0.002")  # fmt: skip
    assert "none" not in tags  # a None tag is not written
    assert (tags["host"], tags["pid"]) == (os.uname().nodename, str(os.getpid()))
    import psutil

    assert float(tags["pid_start"]) == pytest.approx(psutil.Process().create_time(), abs=0.01)
    assert re.fullmatch(r"[0-9a-f]{40}|unknown", tags["git_commit"])
    assert [c.info.run_id for c in tracker.children(parent)] == [child]
    assert "mlflow.parentRunId" not in tracker.client.get_run(parent).data.tags


def test_log_sends_batches_within_mlflows_limits_and_everything_lands(tracker, parent, monkeypatch):
    """MLflow refuses a ``log_batch`` of more than 100 params and tags, 1000 metrics or
    1000 entities; a wide run needs several, and every entity must land once."""
    from mlflow.utils import validation

    calls = []
    real = tracker.client.log_batch

    def spy(run_id, metrics=(), params=(), tags=(), **kwargs):
        calls.append((len(metrics), len(params), len(tags)))
        return real(run_id, metrics=metrics, params=params, tags=tags, **kwargs)

    params = {"speed_kmh": 60.0, "girder": {f"p{i:03d}": 0.5 * i for i in range(249)}}
    tags = {f"t{i:03d}": i for i in range(150)}
    metrics = {f"m{i:04d}": float(i) for i in range(2500)}
    run_id = tracker.start_run("wide", parent_id=parent)
    monkeypatch.setattr(tracker.client, "log_batch", spy)
    tracker.log(run_id, metrics=metrics, params=params, tags=tags)
    monkeypatch.undo()
    tracker.end(run_id)
    for n_metrics, n_params, n_tags in calls:
        assert n_params + n_tags <= validation.MAX_PARAMS_TAGS_PER_BATCH
        assert n_metrics <= validation.MAX_METRICS_PER_BATCH
        assert n_metrics + n_params + n_tags <= validation.MAX_ENTITIES_PER_BATCH
    assert len(calls) == 4  # 400 params and tags take four batches; the metrics fit beside
    run = tracker.client.get_run(run_id)
    assert run.data.params == tracking.flatten(params) and len(run.data.params) == 250
    assert run.data.metrics == metrics
    assert {k: run.data.tags[k] for k in tags} == {k: str(v) for k, v in tags.items()}


def test_end_refuses_an_unknown_status(tracker, parent):
    with pytest.raises(ValueError, match="status must be one of"):
        tracker.end(parent, "DONE")
    assert status(tracker, parent) == "RUNNING"
    tracker.end(parent, "KILLED")
    assert status(tracker, parent) == "KILLED"


@pytest.mark.parametrize(
    "exc, expected",
    [
        (KeyboardInterrupt(), "KILLED"),
        (SystemExit(0), "FINISHED"),
        (SystemExit(None), "FINISHED"),
        (SystemExit(130), "FAILED"),
        (RuntimeError("diverged"), "FAILED"),
    ],
)
def test_status_for_an_exception(exc, expected):
    assert tracking.status_for(exc) == expected


def test_files_land_under_the_store_at_their_place(tracker, parent, tmp_path, store):
    folder = run_dir(tmp_path)
    outside = tmp_path / "outside.txt"
    outside.write_text("o")
    kept = tracker.start_run("relative", parent_id=parent)
    tracker.log_files(
        kept,
        [folder / "summary.json", folder / "plots", folder / "extra" / "note.txt", outside],
        base_dir=folder,
    )
    by_name = tracker.start_run("by name", parent_id=parent)
    tracker.log_files(by_name, [folder / "extra", folder / "psd.npz"])

    def listing(run_id):
        root = local(tracker.client.get_run(run_id).info.artifact_uri)
        assert root.is_relative_to(store.artifact_root / EXPERIMENT)
        return {
            p.relative_to(root).as_posix(): p.read_bytes() for p in root.rglob("*") if p.is_file()
        }

    assert listing(kept) == {
        "summary.json": (folder / "summary.json").read_bytes(),
        "plots/a.png": (folder / "plots" / "a.png").read_bytes(),
        "plots/deep/b.csv": (folder / "plots" / "deep" / "b.csv").read_bytes(),
        "extra/note.txt": b"n",
        "outside.txt": b"o",  # not inside the base: at the root
    }
    assert listing(by_name) == {
        "extra/note.txt": b"n",
        "psd.npz": (folder / "psd.npz").read_bytes(),
    }


# ------------------------------------------------------------------------- the Session


def case_session(store, experiment, case_key="KEY", params=None):
    session = tracking.Session(store, experiment)
    session.ready()
    session.start_parent(
        "case (5 simulations)",
        {"case": experiment, "suite": experiment},
        params=params if params is not None else {"speed_kmh": 60.0, "case": {"seeds": [1, 2]}},
        case_key=case_key,
    )
    return session


SIMS = [(f"sim{k}", f"hash{k}", 60.0 + k) for k in range(5)]


def log_sims(session, sims, files=()):
    for name, sim_hash, speed in sims:
        session.log_child(
            name,
            sim_hash,
            params={"speed_kmh": speed},
            metrics={"rms_kN.FL": speed / 100, "dif": {"G1": 1.1}},
            tags={"case": session.experiment},
            files=files,
            base_dir=Path(files[0]).parent if files else None,
        )


def wait_logged(session, n: int, timeout_s: float = 30.0) -> None:
    """Wait until the session's thread has logged ``n`` children (an interrupt comes later)."""
    deadline = time.monotonic() + timeout_s
    while session.logged < n:
        assert session.error is None, session.error
        assert time.monotonic() < deadline, f"{session.logged} of {n} children logged"
        time.sleep(0.01)


@pytest.mark.filterwarnings("ignore:For backward compatibility, 'str' dtypes")  # MLflow's
def test_a_session_logs_a_case_parent_and_its_children(store, tmp_path):
    folder = run_dir(tmp_path)
    session = case_session(store, "session", params={"speed_kmh": 60.0, "road": {"seed": 1}})
    log_sims(session, SIMS[:2], files=[folder / "summary.json"])
    table = pd.DataFrame({"key": ["sim0", "sim1"], "rms_kN.FL": [0.6, 0.61]})
    parent_id = session.finish(
        "FINISHED",
        metrics={"score.total": 0.9, "corr.front": math.nan},
        tags={"gate": "pass"},
        files=[folder / "plots" / "a.png"],
        base_dir=folder,
        table=table,
    )
    assert session.parent_id == parent_id and session.logged == 2 and not session.resumed
    client = session.tracker.client
    parents, children = runs_of(client, "session")
    assert [p.info.run_id for p in parents] == [parent_id]
    parent = parents[0]
    assert parent.info.status == "FINISHED"
    assert parent.data.params == {"speed_kmh": "60.0", "road.seed": "1"}
    assert parent.data.metrics == {"score.total": 0.9}
    assert parent.data.tags["skipped_nonfinite_metrics"] == "corr.front=nan"
    assert (parent.data.tags["case_key"], parent.data.tags["gate"]) == ("KEY", "pass")
    listed = {f.path for f in client.list_artifacts(parent_id)}
    assert listed == {"plots", "simulations.json"}
    logged = json.loads((local(parent.info.artifact_uri) / "simulations.json").read_text())
    assert logged["columns"] == ["key", "rms_kN.FL"] and len(logged["data"]) == 2
    assert sorted(c.data.tags["sim_hash"] for c in children) == ["hash0", "hash1"]
    for child in children:
        assert child.info.status == "FINISHED"
        assert child.data.tags["mlflow.parentRunId"] == parent_id
        speed = float(child.data.params["speed_kmh"])
        assert child.data.params == {"speed_kmh": str(speed)}  # only what it was given
        assert child.data.metrics == {"rms_kN.FL": speed / 100, "dif.G1": 1.1}
        assert [f.path for f in client.list_artifacts(child.info.run_id)] == ["summary.json"]


@pytest.mark.parametrize("exc", [KeyboardInterrupt(), RuntimeError("diverged")])
def test_an_aborted_session_ends_its_parent_killed_or_failed(store, exc):
    experiment = f"abort-{type(exc).__name__}"
    session = case_session(store, experiment)
    log_sims(session, SIMS[:2])
    wait_logged(session, 1)
    session.abort(tracking.status_for(exc), tracking.failure_tags(exc, "case"))
    parents, children = runs_of(session.tracker.client, experiment)
    expected = "KILLED" if isinstance(exc, KeyboardInterrupt) else "FAILED"
    assert [p.info.status for p in parents] == [expected]
    assert parents[0].data.tags.get("error") == (
        None if expected == "KILLED" else "RuntimeError: diverged"
    )
    assert {c.info.status for c in children} <= {"FINISHED"}  # none left RUNNING


def test_a_session_refuses_a_deleted_experiment_when_ready(store):
    client, experiment_id = tracking.open_experiment(store, "session deleted")
    client.delete_experiment(experiment_id)
    session = tracking.Session(store, "session deleted")
    with pytest.raises(ConfigError, match="mlflow experiments restore"):
        session.ready()
    started = time.monotonic()
    session.abort("FAILED")  # what the app does next: no run to end, and no wait
    assert time.monotonic() - started < 2.0
    assert client.get_experiment(experiment_id).lifecycle_stage == "deleted"


def test_a_child_that_cannot_be_logged_is_failed_and_finish_reports_it(store, tmp_path):
    session = case_session(store, "missing file")
    log_sims(session, SIMS[:1], files=[tmp_path / "absent" / "summary.json"])
    log_sims(session, SIMS[1:2])  # not logged after the error
    with pytest.raises(TrackingFailed) as caught:
        session.finish("FINISHED", metrics={"score.total": 1.0})
    assert caught.value.store_uri == store.tracking_uri and store.tracking_uri in str(caught.value)
    parents, children = runs_of(session.tracker.client, "missing file")
    assert [p.info.status for p in parents] == ["FAILED"]
    assert [(c.info.run_name, c.info.status) for c in children] == [("sim0", "FAILED")]


@pytest.mark.parametrize("interrupted", ["KILLED", "FAILED"])
def test_an_interrupted_parent_is_continued_with_only_the_missing_children(
    store, interrupted, capsys
):
    """The first invocation logged three of five simulations and was inside the fourth when
    it stopped (a RUNNING child); the next one with the same case key continues that parent:
    one parent, FINISHED, and each simulation's child exactly once."""
    experiment = f"resume-{interrupted}"
    first = case_session(store, experiment)
    log_sims(first, SIMS[:3])
    wait_logged(first, 3)
    exc = KeyboardInterrupt() if interrupted == "KILLED" else RuntimeError("diverged")
    first.abort(tracking.status_for(exc), tracking.failure_tags(exc, "case"))
    client, parent_id = first.tracker.client, first.parent_id
    half_logged = first.tracker.start_run("sim3", parent_id=parent_id, tags={"sim_hash": "hash3"})
    kept = {c.info.run_id for c in first.tracker.children(parent_id)} - {half_logged}
    assert client.get_run(parent_id).info.status == interrupted and len(kept) == 3
    capsys.readouterr()

    second = case_session(store, experiment)
    log_sims(second, SIMS)
    assert second.finish("FINISHED", metrics={"score.total": 0.9}) == parent_id
    assert second.resumed and second.logged == 2
    assert f"continuing the interrupted MLflow run {parent_id} (3 simulations" in (
        capsys.readouterr().err
    )
    parents, children = runs_of(client, experiment)
    assert [(p.info.run_id, p.info.status) for p in parents] == [(parent_id, "FINISHED")]
    assert parents[0].data.metrics == {"score.total": 0.9}
    assert "error" not in parents[0].data.tags  # the interruption's error is gone
    assert sorted(c.data.tags["sim_hash"] for c in children) == [h for _, h, _ in SIMS]
    assert {c.info.status for c in children} == {"FINISHED"}
    assert {c.data.tags["mlflow.parentRunId"] for c in children} == {parent_id}
    assert kept <= {c.info.run_id for c in children}  # the finished ones were kept, not redone
    assert client.get_run(half_logged).info.lifecycle_stage == "deleted"


def test_a_finished_parent_or_another_case_key_gets_a_parent_of_its_own(store):
    first = case_session(store, "no resume")
    log_sims(first, SIMS[:2])
    done = first.finish("FINISHED")
    again = case_session(store, "no resume")  # the same case once more, after it finished
    log_sims(again, SIMS[:2])
    assert again.finish("FINISHED") != done and not again.resumed and again.logged == 2
    killed = case_session(store, "no resume", case_key="OTHER")
    log_sims(killed, SIMS[:1])
    wait_logged(killed, 1)
    killed.abort("KILLED")
    changed = case_session(store, "no resume", case_key="CHANGED")  # e.g. another config
    log_sims(changed, SIMS[:1])
    assert changed.finish("FINISHED") != killed.parent_id and not changed.resumed
    parents, children = runs_of(first.tracker.client, "no resume")
    assert sorted(p.info.status for p in parents) == ["FINISHED", "FINISHED", "FINISHED", "KILLED"]
    assert len(children) == 2 + 2 + 1 + 1


def test_the_latest_parent_of_a_case_is_the_one_continued(store):
    """A case finished once, then was interrupted on its next invocation: the third continues
    the interrupted parent, not the finished one."""
    finished = case_session(store, "latest")
    log_sims(finished, SIMS[:2])
    finished.finish("FINISHED")
    time.sleep(0.01)  # start times are in milliseconds
    interrupted = case_session(store, "latest")
    log_sims(interrupted, SIMS[:1])
    wait_logged(interrupted, 1)
    interrupted.abort("KILLED")
    third = case_session(store, "latest")
    log_sims(third, SIMS[:2])
    assert third.finish("FINISHED") == interrupted.parent_id
    assert third.resumed and third.logged == 1
    parents, children = runs_of(third.tracker.client, "latest")
    assert {p.info.status for p in parents} == {"FINISHED"} and len(parents) == 2
    assert len(children) == 4


# ----------------------------------------------------------------------- multirun glue


def test_current_parent_id_reads_the_sweep_file(tmp_path):
    assert tracking.current_parent_id(tmp_path) is None
    (tmp_path / tracking.PARENT_ID_FILE).write_text("abc123\n")
    assert tracking.current_parent_id(tmp_path) == "abc123"
    (tmp_path / tracking.PARENT_ID_FILE).write_text("\n")
    assert tracking.current_parent_id(tmp_path) is None
    assert tracking.multirun_parent_id() is None  # not inside a Hydra job
