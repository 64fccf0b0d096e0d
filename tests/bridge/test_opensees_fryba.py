"""Smoke test of ``benchmarks/bench_opensees_fryba.py``: its Frýba series, and its OpenSees
model of the FE simple beam against vbisim's modal solution of the same beam."""

import sys
from pathlib import Path

import numpy as np
import pytest

from optional_engines import optional_import

optional_import(
    "openseespy.opensees",
    reason="OpenSeesPy is not installed or cannot load (it needs Debian's libblas3 and "
    "liblapack3; .ci/run installs them)",
)
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
import bench_opensees_fryba as bench  # noqa: E402


@pytest.mark.parametrize("alpha, daf", [(0.2, 1.0653), (0.5, 1.7054)])
def test_fryba_series_gives_the_table(alpha, daf):
    speed, duration = bench.crossing(alpha)
    peak = bench.fryba_peak(speed, duration, n_terms=100)
    assert peak / (bench.FORCE * bench.SPAN**3 / (48 * bench.EI)) == pytest.approx(daf, abs=1e-4)


def test_opensees_fe_beam_is_vbisim_fe_beam(tmp_path):
    """Consistent nodal loads: OpenSees' Newmark on the full FE beam and vbisim's with all
    modes but the highest one the library allows agree to that mode's share; the lever rule
    differs by its own discretisation error. All within 1 % of Frýba at 256 steps."""
    speed, duration = bench.crossing(0.2)
    n_el, n_steps = 16, 256
    dt = duration / n_steps
    record = tmp_path / "mid.out"
    consistent = bench.opensees_run(n_el, speed, dt, n_steps, "consistent", "BandSPD", record)
    lever = bench.opensees_run(n_el, speed, dt, n_steps, "lever", "BandSPD", record)
    bridge = bench.build_bridge(bench.beam_params(n_el - 2, n_el), use_cache=False)
    modal = bench.vbisim_run(bridge, speed, dt)
    assert consistent.shape == lever.shape == modal.shape == (n_steps + 1,)
    peak = np.abs(consistent).max()
    assert np.abs(consistent - modal).max() < 1e-4 * peak  # measured 3.0e-5
    assert np.abs(lever - modal).max() > 1e-3 * peak  # measured 3.6e-3
    fryba = bench.fryba_midspan(dt * np.arange(n_steps + 1), speed, n_terms=200)
    for w in (consistent, lever, modal):
        assert np.abs(w - fryba).max() < 1e-2 * np.abs(fryba).max()  # measured 2.4e-3..5.1e-3
