"""simulate_config's run directory: the files once the metrics exist; a run whose metrics
fail, that is interrupted or whose write fails leaves no time series behind (validate.run)."""

from __future__ import annotations

import json
import math

import pyarrow.parquet as pq
import pytest
import yaml
from config_helpers import composed

from validate import interrupts, outputs
from validate import run as run_mod
from validate.config_tools import to_plain

SHORT = ("vehicle=quarter_car", "scenario.approach_m=5", "scenario.run_m=20", "tracking=off")


@pytest.fixture(scope="module")
def cfg():
    return composed(*SHORT, "output.plots=false")


def test_the_run_directory_holds_the_files_of_the_run(tmp_path):
    cfg = composed(*SHORT, "output.plots=false", "output.record_before_m=1")
    out = run_mod.simulate_config(cfg, tmp_path / "out", make_plots=False)
    names = sorted(p.name for p in out.run_dir.iterdir())
    assert names == ["config_resolved.yaml", "summary.json", "timeseries.parquet"]
    assert [p.name for p in out.artifacts] == [
        "timeseries.parquet",
        "summary.json",
        "config_resolved.yaml",
    ]
    summary = json.loads((out.run_dir / "summary.json").read_text())
    assert summary == {k: v if math.isfinite(v) else None for k, v in out.summary.items()}
    assert summary["domfreq_hz.bounce"] is None  # a smooth road: no dominant frequency
    table = pq.read_table(out.run_dir / "timeseries.parquet")
    kept = out.result.cropped(-1.0)
    assert table.column_names == list(kept.channel_views())
    assert table.num_rows == kept.t_s.size < out.result.t_s.size
    text = (out.run_dir / "config_resolved.yaml").read_text()
    assert text == yaml.safe_dump(to_plain(cfg), sort_keys=False)


def test_failed_metrics_leave_no_time_series(tmp_path, cfg, monkeypatch):
    def broken(*args, **kwargs):
        raise RuntimeError("metrics broke")

    monkeypatch.setattr(run_mod, "run_summary", broken)
    with pytest.raises(RuntimeError, match="metrics broke"):
        run_mod.simulate_config(cfg, tmp_path / "run", make_plots=False)
    assert not (tmp_path / "run").exists()


def test_an_interrupt_during_the_simulation_leaves_no_time_series(tmp_path, cfg, monkeypatch):
    """The signal is recorded inside the deferred block and raised at its end, before the
    metrics and the files."""
    simulate = run_mod.simulate

    def interrupted(*args, **kwargs):
        res = simulate(*args, **kwargs)
        interrupts._state["pending"] = 2  # what the handler records for SIGINT meanwhile
        return res

    monkeypatch.setattr(run_mod, "simulate", interrupted)
    with pytest.raises(KeyboardInterrupt):
        run_mod.simulate_config(cfg, tmp_path / "run", make_plots=False)
    assert interrupts.pending() is None
    assert not (tmp_path / "run").exists()


def test_a_failed_write_is_raised_and_leaves_no_half_written_file(tmp_path, cfg, monkeypatch):
    def full_disk(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(outputs, "_arrow_array", full_disk)
    with pytest.raises(OSError, match="No space left"):
        run_mod.simulate_config(cfg, tmp_path / "run", make_plots=False)
    assert sorted(p.name for p in (tmp_path / "run").iterdir()) == []
