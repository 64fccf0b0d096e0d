"""Start-up: the commands that only read the config never import the heavy stack.

``--help``, ``--cfg job`` and a refused input (a value outside its range, a value of the wrong
type) must answer at the speed of Hydra alone, so they must not import numba, scipy, pandas,
pyarrow, matplotlib or MLflow. Each case runs ``python -m validate`` in a fresh interpreter
and reads the set of imported modules it printed at exit; no timing is asserted here (the
start-up times are measured by ``benchmarks/test_bench_process.py``).
"""

import subprocess

import pytest
from app_helpers import probe_validate

HEAVY = (
    "numba",
    "scipy",
    "pandas",
    "pyarrow",
    "matplotlib",
    "mlflow",
    "sqlalchemy",
    "joblib",
    "vbisim.solve",
    "vbisim.bridge",
    "validate.run",
    "validate.plots",
)


def imported_by(tmp_path, *args: str) -> tuple[subprocess.CompletedProcess, set[str]]:
    proc, modules = probe_validate(tmp_path, args, report="sorted(sys.modules)")
    return proc, set(modules)


def heavy_in(modules: set[str]) -> list[str]:
    return sorted(m for m in modules if any(m == h or m.startswith(h + ".") for h in HEAVY))


@pytest.mark.parametrize(
    ("args", "code", "says"),
    [
        (["--help"], 0, "vehicle"),
        (["--cfg", "job"], 0, "speed_kmh"),
        (["speed_kmh=-1"], 2, "speed_kmh"),
        (["speed_kmh=abc"], 2, "speed_kmh"),
        (["output.timeseries_dtype=float16"], 2, "output.timeseries_dtype"),
    ],
)
def test_config_only_commands_do_not_import_the_heavy_stack(tmp_path, args, code, says):
    proc, modules = imported_by(tmp_path, *args)
    assert proc.returncode == code, proc.stderr
    assert says in (proc.stdout + proc.stderr)
    assert "hydra" in modules  # the probe saw the app's imports
    assert heavy_in(modules) == []


def test_the_probe_sees_heavy_imports_when_a_run_needs_them(tmp_path):
    """Control: a refusal that needs the models (wheels off the deck are found from the
    bridge model) does import numpy/scipy, and the probe reports it."""
    proc, modules = imported_by(
        tmp_path, "bridge=umeda_steel_40m", "scenario.lateral_offset_m=4", "tracking=off"
    )
    assert proc.returncode == 2, proc.stderr
    assert "scenario.lateral_offset_m" in proc.stderr
    assert "numpy" in modules
    assert "mlflow" not in modules and "matplotlib" not in modules
