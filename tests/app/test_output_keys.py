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
