"""simulate_config's run directory: timeseries.parquet written beside the metrics (in a
thread) or before them gives the same files; a run whose metrics fail, or that is
interrupted, leaves no time series behind (validate.run)."""

from __future__ import annotations

import json
import threading

import pyarrow.parquet as pq
import pytest
from config_helpers import composed

from validate import interrupts
from validate import run as run_mod
from vbisim import result as result_mod

SHORT = ("vehicle=quarter_car", "scenario.approach_m=5", "scenario.run_m=20", "tracking=off")


@pytest.fixture(scope="module")
def cfg():
    return composed(*SHORT, "output.plots=false")


@pytest.mark.parametrize("beside", [False, True])
def test_the_run_directory_is_the_same_written_beside_or_not(tmp_path, cfg, beside):
    ref = run_mod.simulate_config(cfg, tmp_path / "ref", make_plots=False)
    out = run_mod.simulate_config(cfg, tmp_path / "out", make_plots=False, write_beside=beside)
    names = sorted(p.name for p in out.run_dir.iterdir())
    assert names == sorted(p.name for p in ref.run_dir.iterdir())
    assert names == ["config_resolved.yaml", "summary.json", "timeseries.parquet"]
    assert pq.read_table(out.run_dir / "timeseries.parquet").equals(
        pq.read_table(ref.run_dir / "timeseries.parquet")
    )
    s_out = json.loads((out.run_dir / "summary.json").read_text())
    s_ref = json.loads((ref.run_dir / "summary.json").read_text())
    assert s_out == s_ref
    assert [p.name for p in out.artifacts] == [p.name for p in ref.artifacts]


@pytest.mark.parametrize("beside", [False, True])
def test_failed_metrics_leave_no_time_series(tmp_path, cfg, monkeypatch, beside):
    def broken(*args, **kwargs):
        raise RuntimeError("metrics broke")

    monkeypatch.setattr(run_mod, "run_summary", broken)
    with pytest.raises(RuntimeError, match="metrics broke"):
        run_mod.simulate_config(cfg, tmp_path / "run", make_plots=False, write_beside=beside)
    assert not [t for t in threading.enumerate() if t.name == "write_timeseries"]  # joined
    left = sorted(p.name for p in (tmp_path / "run").iterdir())
    assert left == []  # neither timeseries.parquet nor its temporary file


@pytest.mark.parametrize("beside", [False, True])
def test_an_interrupt_during_the_simulation_leaves_no_time_series(
    tmp_path, cfg, monkeypatch, beside
):
    """The signal is recorded inside the deferred block and raised at its end, after the time
    series was written under its temporary name: that file is removed."""
    simulate = run_mod.simulate

    def interrupted(*args, **kwargs):
        res = simulate(*args, **kwargs)
        interrupts._state["pending"] = 2  # what the handler records for SIGINT meanwhile
        return res

    monkeypatch.setattr(run_mod, "simulate", interrupted)
    with pytest.raises(KeyboardInterrupt):
        run_mod.simulate_config(cfg, tmp_path / "run", make_plots=False, write_beside=beside)
    assert interrupts.pending() is None
    assert sorted(p.name for p in (tmp_path / "run").iterdir()) == []


def test_a_failed_write_is_raised_in_the_caller(tmp_path, cfg, monkeypatch):
    def full_disk(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(result_mod, "_write_parquet", full_disk)
    with pytest.raises(OSError, match="No space left"):
        run_mod.simulate_config(cfg, tmp_path / "run", make_plots=False, write_beside=True)
    assert sorted(p.name for p in (tmp_path / "run").iterdir()) == []
