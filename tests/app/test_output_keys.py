"""The output.* keys: per-run plots on/off (and their default in a multirun), and the
precision of timeseries.parquet."""

import numpy as np
import pandas as pd
from app_helpers import run_validate

RUN = ["vehicle=tno_7dof", "road=sine", "speed_kmh=60", "scenario.run_m=20", "tracking=off"]


def test_plots_are_drawn_for_a_single_run_unless_switched_off(project):
    on, off = project / "on", project / "off"
    proc = run_validate(project, *RUN, f"hydra.run.dir={on}")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert sorted(p.name for p in (on / "plots").iterdir()) == [
        "wheel_load_psd.png",
        "wheel_loads.png",
    ]
    proc = run_validate(project, *RUN, "output.plots=false", f"hydra.run.dir={off}")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert (off / "timeseries.parquet").is_file() and not (off / "plots").exists()


def test_multirun_jobs_draw_no_per_run_plots_by_default(project):
    sweep = project / "sweep"
    proc = run_validate(
        project, "-m", *RUN[:2], "speed_kmh=50,60", *RUN[3:], f"hydra.sweep.dir={sweep}"
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    for job in ("0", "1"):
        assert (sweep / job / "summary.json").is_file()
        assert not (sweep / job / "plots").exists()


def test_float32_timeseries_keeps_the_columns_and_the_axes_in_float64(project):
    runs = {}
    for dtype in ("float64", "float32"):
        out = project / dtype
        proc = run_validate(
            project,
            *RUN,
            "output.plots=false",
            f"output.timeseries_dtype={dtype}",
            f"hydra.run.dir={out}",
        )
        assert proc.returncode == 0, proc.stderr[-2000:]
        runs[dtype] = (pd.read_parquet(out / "timeseries.parquet"), out)
    full, narrow = runs["float64"][0], runs["float32"][0]
    assert list(narrow.columns) == list(full.columns)
    for col in ("t_s", "x_m", "P_FL_N", "bounce", "acc_bounce"):
        assert col in narrow.columns
    assert narrow["t_s"].dtype == np.float64 and narrow["x_m"].dtype == np.float64
    assert all(narrow[c].dtype == np.float32 for c in narrow.columns if c not in ("t_s", "x_m"))
    for col in full.columns:
        scale = float(np.abs(full[col]).max()) or 1.0
        np.testing.assert_allclose(narrow[col], full[col], rtol=0, atol=1e-6 * scale)
    size = {k: (v[1] / "timeseries.parquet").stat().st_size for k, v in runs.items()}
    assert size["float32"] < 0.75 * size["float64"]


def test_a_tracked_single_run_lands_finished_with_metrics_then_plots(project):
    """A single run logs through the tracking worker: one FINISHED run holding the params,
    the metrics, the run directory's files and the plots drawn after the metrics."""
    from app_helpers import store_runs

    out = project / "tracked"
    proc = run_validate(project, *RUN[:-1], f"hydra.run.dir={out}")
    assert proc.returncode == 0, proc.stderr[-2000:]
    (run,) = store_runs(project)
    assert run.info.status == "FINISHED"
    assert run.data.params["speed_kmh"] == "60.0"
    assert "rms_kN.FL" in run.data.metrics and "domfreq_hz.FL" in run.data.metrics
    from mlflow import MlflowClient

    client = MlflowClient(f"sqlite:///{project / 'mlruns' / 'mlflow.db'}")
    top = {a.path for a in client.list_artifacts(run.info.run_id)}
    assert {"timeseries.parquet", "summary.json", "config_resolved.yaml", "plots"} <= top
    plots = {a.path for a in client.list_artifacts(run.info.run_id, "plots")}
    assert plots == {"plots/wheel_loads.png", "plots/wheel_load_psd.png"}
