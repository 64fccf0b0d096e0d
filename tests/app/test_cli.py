"""The command line: one simulation, bad input, exit codes (issue 3 must-show 4)."""

import json

import pandas as pd
import pytest
from app_helpers import run_validate, start_validate, store_runs

BAD_INPUT = [
    (["speed_kmh=-5"], "speed_kmh"),
    (["speed_kmh=0"], "speed_kmh"),
    (["speed_kmh=abc"], "speed_kmh"),
    (["solver.dt_s=0"], "solver.dt_s"),
    (["solver.dt_s=-0.001"], "solver.dt_s"),
    (["solver.dt_s=fast"], "solver.dt_s"),  # a number or auto
    (["vehicle=no_such_truck"], "vehicle/no_such_truck"),
    (["vehicle.mass_kg.body=-1"], "vehicle.mass_kg.body"),
    (["road=file", "road.path=/nonexistent/profile.csv"], "road.path"),
    (["scenario.run_m=0"], "scenario.run_m"),
    (["bridge=umeda_steel_40m", "scenario.lateral_offset_m=4"], "scenario.lateral_offset_m"),
]


def test_single_run_writes_the_design_files(project):
    """docs/architecture.md, File contract: the single-run command and its output directory."""
    run_dir = project / "run"
    proc = run_validate(
        project,
        "vehicle=dump_8dof",
        "bridge=rigid",
        "road=smooth",
        "speed_kmh=60",
        "scenario.run_m=40",
        "tracking=off",
        f"hydra.run.dir={run_dir}",
    )
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((run_dir / "summary.json").read_text())
    for key in (
        "static_kN.FL",
        "rms_kN.FL",
        "domfreq_hz.FL",
        "vehicle_freq_hz.bounce",
        "vehicle_damped_freq_hz.bounce",
        "static_kN.total",
    ):
        assert key in summary, key
    assert summary["static_kN.total"] == pytest.approx(200.6, abs=0.05)
    assert summary["rms_kN.FL"] == 0.0  # smooth road: no dynamic load
    frame = pd.read_parquet(run_dir / "timeseries.parquet")
    for col in ("t_s", "x_m", "P_FL_N", "P_RRR_N", "bounce", "acc_bounce", "rear_windup"):
        assert col in frame.columns, col
    assert (run_dir / ".hydra" / "config.yaml").is_file()
    assert store_runs(project) == []  # tracking=off: nothing sent anywhere


@pytest.mark.parametrize("overrides, key", BAD_INPUT, ids=[" ".join(o) for o, _ in BAD_INPUT])
def test_bad_input_is_refused_in_one_line(project, overrides, key):
    proc = run_validate(project, *overrides, f"hydra.run.dir={project / 'run'}")
    assert proc.returncode == 2, (proc.stdout, proc.stderr)
    lines = [ln for ln in proc.stderr.strip().splitlines() if ln.strip()]
    errors = [ln for ln in lines if ln.startswith("error:")]
    assert len(errors) == 1 and key in errors[0], proc.stderr
    assert "Traceback" not in proc.stderr
    assert all(r.info.status != "RUNNING" for r in store_runs(project))
    assert not (project / "run" / "summary.json").exists()


def test_malformed_profile_file_names_file_and_line(project):
    bad = project / "bad_profile.csv"
    bad.write_text("x_m,left_m,right_m\n0,0,0\n1,0.001\n2,0,0\n")
    proc = run_validate(
        project, "road=file", f"road.path={bad}", "tracking=off", f"hydra.run.dir={project / 'run'}"
    )
    assert proc.returncode == 2
    err = proc.stderr.strip().splitlines()[-1]
    assert err.startswith("error: road.path") and "bad_profile.csv" in err and "line 3" in err


def test_bad_case_input_leaves_no_run(project):
    proc = run_validate(
        project, "+case=tno", "case.speeds_kmh=[64.96,-3]", f"hydra.run.dir={project / 'run'}"
    )
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    assert store_runs(project) == []  # refused before the parent run was opened


def test_traceback_on_request(project):
    import os
    import subprocess
    import sys

    env = {**os.environ, "VBISIM_ROOT": str(project), "HYDRA_FULL_ERROR": "1"}
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "validate",
            "speed_kmh=-5",
            "tracking=off",
            f"hydra.run.dir={project / 'run'}",
        ],
        cwd=project,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode != 0 and "Traceback" in proc.stderr


def test_runs_started_together_get_a_directory_each(project):
    """Two single runs started in the same second write into two run directories (the run
    directory's name holds the time to the microsecond)."""
    args = ["vehicle=quarter_car", "bridge=rigid", "road=smooth", "tracking=off"]
    procs = [
        start_validate(project, *args, f"speed_kmh={v}", "output.plots=false") for v in (40, 50)
    ]
    for proc in procs:
        _, err = proc.communicate(timeout=300)
        assert proc.returncode == 0, err
    run_dirs = sorted((project / "outputs" / "single").iterdir())
    assert len(run_dirs) == 2
    speeds = sorted(json.loads((d / "summary.json").read_text())["speed_kmh"] for d in run_dirs)
    assert speeds == [40.0, 50.0]
