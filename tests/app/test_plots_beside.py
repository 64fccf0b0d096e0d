"""A single run with plots imports matplotlib beside its kernel: the thread that imports
``validate.plots`` starts as the kernel is loaded from numba's cache, and only when the run
draws plots (``validate.run.plots_imported_beside``, ``vbisim._jit.on_next_load``)."""

from app_helpers import probe_validate

#: Every thread the app starts, by name.
RECORD_THREADS = """
import threading
started = []
_start = threading.Thread.start
def start(self):
    started.append(self.name)
    return _start(self)
threading.Thread.start = start
"""

RUN = ("vehicle=quarter_car", "scenario.approach_m=5", "scenario.run_m=20", "tracking=off")


def threads_of(tmp_path, *args: str) -> list[str]:
    proc, started = probe_validate(
        tmp_path, args, report="started", setup=RECORD_THREADS, timeout=300
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    return started


def test_a_run_with_plots_imports_them_as_its_kernel_loads(tmp_path):
    threads_of(tmp_path, *RUN, "output.plots=false")  # the kernel in numba's cache
    with_plots = threads_of(tmp_path, *RUN)
    assert "import validate.plots" in with_plots
    assert (tmp_path / "outputs").exists()
    without = threads_of(tmp_path, *RUN, "output.plots=false")
    assert "import validate.plots" not in without
    assert "write_timeseries" in with_plots and "write_timeseries" in without
