"""A single run with plots imports matplotlib beside its kernel: the thread that imports
``validate.plots`` starts as the kernel is loaded from numba's cache, and only when the run
draws plots (``validate.run.plots_imported_beside``, ``vbisim._jit.on_next_load``)."""

import json
import os
import subprocess
import sys

PROBE = """
import atexit, json, sys, threading
started = []
_start = threading.Thread.start
def start(self):
    started.append(self.name)
    return _start(self)
threading.Thread.start = start
def _report():
    sys.__stdout__.write("\\nTHREADS " + json.dumps(started) + "\\n")
    sys.__stdout__.flush()
atexit.register(_report)
sys.argv = ["validate", *json.loads(sys.argv[1])]
import runpy
runpy.run_module("validate", run_name="__main__", alter_sys=True)
"""

RUN = ("vehicle=quarter_car", "scenario.approach_m=5", "scenario.run_m=20", "tracking=off")


def threads_of(tmp_path, *args: str) -> list[str]:
    env = {**os.environ, "VBISIM_ROOT": str(tmp_path)}
    proc = subprocess.run(
        [sys.executable, "-c", PROBE, json.dumps(list(args))],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("THREADS ")]
    assert lines, proc.stdout[-500:]
    return json.loads(lines[-1].removeprefix("THREADS "))


def test_a_run_with_plots_imports_them_as_its_kernel_loads(tmp_path):
    threads_of(tmp_path, *RUN, "output.plots=false")  # the kernel in numba's cache
    with_plots = threads_of(tmp_path, *RUN)
    assert "import validate.plots" in with_plots
    assert (tmp_path / "outputs").exists()
    without = threads_of(tmp_path, *RUN, "output.plots=false")
    assert "import validate.plots" not in without
    assert "write_timeseries" in with_plots and "write_timeseries" in without
