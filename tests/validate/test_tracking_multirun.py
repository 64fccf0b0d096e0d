"""Hydra multirun sweeps tracked by validate.callbacks.MlflowSweepCallback.

A tiny Hydra app (written to a scratch folder; it uses the project's ``tracking`` config
group and registers the callback under ``hydra.callbacks``) runs in a subprocess with the
basic and the joblib launcher. Each job writes its run directory first and then logs its run
through a :class:`validate.tracking.Session` as a child of the sweep's parent, as
``validate.app.run_single`` does; the parent's status, aggregates and files are the
callback's.
"""

from __future__ import annotations

import csv
import math
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from tracking_helpers import copied_store, memory_tmp_fixture, migrated_db, runs_of

from validate import tracking

memory_tmp = memory_tmp_fixture()

APP = textwrap.dedent(
    """
    import json
    import time
    from pathlib import Path

    import hydra
    from hydra.core.hydra_config import HydraConfig
    from omegaconf import DictConfig

    from validate import tracking
    from validate.config_tools import to_plain


    def simulate(cfg: dict, out: Path) -> dict:
        speed = float(cfg["speed_kmh"])
        if speed <= 0:
            raise ValueError(f"speed_kmh={speed} must be positive")
        time.sleep(float(cfg["sleep_s"]))
        metrics = {"rms_kN.FL": speed / 10.0, "rms_kN.FR": speed / 20.0, "other": 1.0}
        (out / "summary.json").write_text(json.dumps(metrics))
        (out / "plots").mkdir(exist_ok=True)
        (out / "plots" / "wheel_loads.png").write_bytes(b"\\x89PNG\\r\\n\\x1a\\n")
        return metrics


    @hydra.main(version_base="1.3", config_path="conf", config_name="sweep_app")
    def main(config: DictConfig) -> None:
        cfg = to_plain(config)
        out = Path(HydraConfig.get().runtime.output_dir)
        session = tracking.start_session(cfg)  # as run_single: the store opens beside the job
        try:
            metrics = simulate(cfg, out)
        except BaseException as exc:
            if session is not None:
                session.abort(tracking.status_for(exc))
            raise
        if session is None:
            return
        session.ready()
        tags = {**tracking.case_tags(cfg), tracking.PARENT_TAG: tracking.multirun_parent_id()}
        session.start_parent(f"speed_kmh={cfg['speed_kmh']}", tags, params=cfg)
        session.finish(
            "FINISHED", metrics=metrics, files=[out / "summary.json", out / "plots"], base_dir=out
        )


    if __name__ == "__main__":
        main()
    """
)

CONFIG = textwrap.dedent(
    """
    defaults:
      - tracking: mlflow
      - _self_
    speed_kmh: 60.0
    sleep_s: 0.0
    case:
      name: toy
    hydra:
      searchpath: [pkg://validate.conf]
      callbacks:
        mlflow_sweep:
          _target_: validate.callbacks.MlflowSweepCallback
      sweep:
        dir: {sweep_dir}
        subdir: ${{hydra.job.num}}
      job:
        chdir: false
    """
)


@pytest.fixture
def fresh_toy(memory_tmp):
    """The toy app's folder; its default store ``<folder>/mlruns`` does not exist yet."""
    (memory_tmp / "conf").mkdir()
    (memory_tmp / "app.py").write_text(APP)
    (memory_tmp / "conf" / "sweep_app.yaml").write_text(
        CONFIG.format(sweep_dir=memory_tmp / "multirun")
    )
    return memory_tmp


@pytest.fixture
def toy(fresh_toy, tmp_path_factory):
    """The toy app's folder with a store whose tables exist (the experiment does not)."""
    copied_store(migrated_db(tmp_path_factory), fresh_toy)
    return fresh_toy


def launch(toy: Path, *overrides: str) -> subprocess.Popen:
    env = {**os.environ, tracking.ROOT_ENV: str(toy), "HYDRA_FULL_ERROR": "1"}
    return subprocess.Popen(
        [sys.executable, str(toy / "app.py"), "-m", *overrides],
        cwd=toy,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def sweep(toy: Path, *overrides: str) -> subprocess.CompletedProcess:
    proc = launch(toy, *overrides)
    try:
        out, err = proc.communicate(timeout=180)
    finally:
        if proc.poll() is None:
            proc.kill()
    return subprocess.CompletedProcess(proc.args, proc.returncode, out, err)


def toy_runs(toy: Path) -> tuple[list, list]:
    """The toy experiment's parent runs and child runs."""
    from mlflow import MlflowClient

    return runs_of(MlflowClient(tracking.resolve_store(None, toy).tracking_uri), "toy")


def check_complete_sweep(toy: Path, done: subprocess.CompletedProcess, speeds: list[float]):
    assert done.returncode == 0, done.stderr[-3000:]
    n = len(speeds)
    progress = [line for line in done.stderr.splitlines() if line.startswith("[")]
    assert sorted(line.split("]")[0] for line in progress) == [f"[{k}/{n}" for k in range(1, n + 1)]
    assert all(" done in " in line for line in progress)

    parents, children = toy_runs(toy)
    assert len(parents) == 1
    parent = parents[0]
    assert parent.info.status == "FINISHED"
    assert {c.data.tags["mlflow.parentRunId"] for c in children} == {parent.info.run_id}
    assert sorted(c.info.status for c in children) == ["FINISHED"] * n
    assert sorted(float(c.data.params["speed_kmh"]) for c in children) == sorted(speeds)
    for child in children:
        speed = float(child.data.params["speed_kmh"])
        assert child.data.metrics["rms_kN.FL"] == pytest.approx(speed / 10.0, rel=1e-12)
        artifacts = Path(child.info.artifact_uri.removeprefix("file://"))
        assert artifacts.is_relative_to(toy / "mlruns" / "artifacts")
        assert (artifacts / "summary.json").is_file()
        assert (artifacts / "plots" / "wheel_loads.png").is_file()

    # The parent aggregates its children (recomputed here from the children read back).
    rms_fl = [c.data.metrics["rms_kN.FL"] for c in children]
    assert parent.data.metrics["mean.rms_kN.FL"] == pytest.approx(math.fsum(rms_fl) / n, rel=1e-12)
    assert parent.data.metrics["max.rms_kN.FL"] == max(rms_fl)
    assert parent.data.metrics["sweep.children_finished"] == n
    assert "mean.other" not in parent.data.metrics  # not a key metric family
    assert parent.data.tags["case"] == "toy" and parent.data.tags["git_commit"]
    with open(toy / "multirun" / "sweep_summary.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert sorted(float(r["speed_kmh"]) for r in rows) == sorted(speeds)
    assert {r["run_id"] for r in rows} == {c.info.run_id for c in children}
    parent_files = Path(parent.info.artifact_uri.removeprefix("file://"))
    assert (parent_files / "sweep_summary.csv").is_file()
    assert (parent_files / "multirun.yaml").is_file()


def no_run_left_running(toy: Path) -> list:
    parents, children = toy_runs(toy)
    return [r.info.run_name for r in parents + children if r.info.status == "RUNNING"]


def test_basic_launcher_sweep_has_one_parent_and_finished_children(toy):
    speeds = [64.96, 75.68, 82.73]
    done = sweep(toy, "speed_kmh=" + ",".join(map(str, speeds)))
    check_complete_sweep(toy, done, speeds)


@pytest.mark.slow  # the joblib launcher end to end: also tests/app/test_cases.py (default)
def test_joblib_sweep_over_four_speeds(fresh_toy):
    """Four jobs in loky worker processes land four FINISHED children under one parent.

    The store does not exist before the sweep: it is created once, in the launching process,
    before the workers start.
    """
    toy = fresh_toy
    speeds = [30.0, 50.0, 70.0, 90.0]
    done = sweep(
        toy,
        "speed_kmh=" + ",".join(map(str, speeds)),
        "hydra/launcher=joblib",
        "hydra.launcher.n_jobs=2",
    )
    check_complete_sweep(toy, done, speeds)


def test_failing_job_fails_the_parent_and_leaves_nothing_running(toy):
    done = sweep(toy, "speed_kmh=60,-1")
    assert done.returncode != 0
    assert "must be positive" in done.stderr
    assert any(
        line.startswith("[") and "FAILED (ValueError" in line for line in done.stderr.splitlines()
    )
    parents, children = toy_runs(toy)
    assert [p.info.status for p in parents] == ["FAILED"]
    assert [c.info.status for c in children] == ["FINISHED"]  # the good job is kept
    assert parents[0].data.metrics["sweep.jobs_failed"] == 1
    # the failure is on the parent: the job's exception and a description saying FAILED
    error = parents[0].data.tags["error"]
    assert error.startswith("ValueError: speed_kmh=-1.0 must be positive"), error
    note = parents[0].data.tags["mlflow.note.content"]
    assert "Sweep FAILED" in note and "1 of 2 jobs completed, 1 failed" in note, note
    assert no_run_left_running(toy) == []


@pytest.mark.slow
def test_unusable_sweep_override_leaves_nothing_running(toy):
    """Hydra refuses the batch after the parent exists; the parent is closed at exit.

    Slow-marked: the same close-at-exit path is covered by the failing-job test.
    """
    done = sweep(toy, "tracking=mlflow,no_such_option")
    assert done.returncode != 0
    assert "no_such_option" in done.stderr
    parents, children = toy_runs(toy)
    assert [p.info.status for p in parents] == ["FAILED"] and children == []


def test_interrupted_sweep_is_killed(toy):
    """SIGINT during a job: the sweep's parent ends KILLED, and the job's session leaves no
    run of its own behind."""
    proc = launch(toy, "speed_kmh=60,70,80", "sleep_s=30")
    try:
        deadline = time.time() + 60
        marker = toy / "multirun" / tracking.PARENT_ID_FILE
        while not marker.exists() and proc.poll() is None and time.time() < deadline:
            time.sleep(0.05)
        assert marker.exists(), proc.communicate()[1][-3000:]
        time.sleep(0.5)  # inside the first job's sleep
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode != 0
    parents, children = toy_runs(toy)
    assert [p.info.status for p in parents] == ["KILLED"], err[-3000:]
    assert children == []  # the interrupted job had opened no run yet
    assert no_run_left_running(toy) == []


def test_tracking_off_sweep_writes_files_only(fresh_toy):
    toy = fresh_toy
    done = sweep(toy, "speed_kmh=60,70", "tracking=off")
    assert done.returncode == 0, done.stderr[-3000:]
    assert not (toy / "mlruns").exists()
    assert sorted(p.parent.name for p in (toy / "multirun").glob("*/summary.json")) == ["0", "1"]
    assert len([line for line in done.stderr.splitlines() if line.startswith("[")]) == 2
