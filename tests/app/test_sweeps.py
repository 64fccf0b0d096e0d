"""Multirun sweeps with bad input (issue 10, problem 2): the README's joblib sweep runs, a
key that does not apply is refused before the sweep starts, and one job refused while it
runs in a joblib worker fails alone: the pool survives and the healthy jobs are recorded."""

import pytest
from app_helpers import run_validate, store_runs


def _profile(path, rows):
    path.write_text("x_m,left_m,right_m\n" + "".join(rows))
    return path


@pytest.mark.slow
def test_bad_job_in_a_joblib_worker_does_not_kill_the_pool(project):
    """Slow-marked (two loky workers start; about a minute on a loaded two-core box); the
    fast check of the same mechanism is test_bad_input.py::test_errors_pickle_for_joblib_workers."""
    good = _profile(project / "good.csv", [f"{x},0.001,0.0005\n" for x in range(-100, 101)])
    bad = _profile(project / "bad.csv", ["0,0,0\n", "1,0.001\n", "2,0,0\n"])
    proc = run_validate(
        project,
        "-m",
        "hydra/launcher=joblib",
        "hydra.launcher.n_jobs=2",
        "road=file",
        f"road.path={good},{bad}",
        f"hydra.sweep.dir={project / 'sweep'}",
    )
    assert proc.returncode == 2, proc.stderr[-3000:]
    assert "BrokenProcessPool" not in proc.stderr and "unexpected" not in proc.stderr
    errors = [ln for ln in proc.stderr.splitlines() if ln.startswith("error:")]
    assert len(errors) == 1 and "road.path" in errors[0] and "bad.csv line 3" in errors[0]
    runs = store_runs(project)
    parents = [r for r in runs if "mlflow.parentRunId" not in r.data.tags]
    children = [r for r in runs if "mlflow.parentRunId" in r.data.tags]
    assert [p.info.status for p in parents] == ["FAILED"]
    assert [c.info.status for c in children] == ["FINISHED"]  # the healthy job is kept
    assert children[0].data.params["road.path"] == str(good)


def test_seed_on_the_smooth_road_is_refused_before_the_sweep(project):
    proc = run_validate(
        project,
        "-m",
        "hydra/launcher=joblib",
        "speed_kmh=40,50",
        "road.seed=1,2",
        f"hydra.sweep.dir={project / 'sweep'}",
    )
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "road.seed" in lines[0] and "road=iso8608" in lines[0]
    assert not (project / "sweep").exists() and store_runs(project) == []


@pytest.mark.slow
def test_readme_joblib_sweep(project):
    """README: ``-m hydra/launcher=joblib speed_kmh=40,50,60,70 road=iso8608 road.seed=1,2``."""
    proc = run_validate(
        project,
        "-m",
        "hydra/launcher=joblib",
        "speed_kmh=40,50,60,70",
        "road=iso8608",
        "road.seed=1,2",
        f"hydra.sweep.dir={project / 'sweep'}",
        timeout=900,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    runs = store_runs(project)
    children = [r for r in runs if "mlflow.parentRunId" in r.data.tags]
    assert len(children) == 8 and all(c.info.status == "FINISHED" for c in children)
    pairs = {(float(c.data.params["speed_kmh"]), c.data.params["road.seed"]) for c in children}
    assert len(pairs) == 8
