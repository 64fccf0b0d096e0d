"""The spectra of a crossing's channels and their band metrics (vbisim.spectral), on
hand-made results."""

from __future__ import annotations

import numpy as np
import pytest
from test_summary_windows import bridge_fields, make_result, no_dynamic

from vbisim import signals, spectral


@pytest.fixture(scope="module")
def crossing():
    """Two wheels loaded at 13 Hz (inside the hop band) over a three-girder bridge."""
    rng = np.random.default_rng(5)

    def dynamic(xw, t):
        return 800.0 * np.sin(2 * np.pi * 13.0 * t + xw) + 50.0 * rng.standard_normal(xw.shape)

    return make_result(
        dt_s=0.002,
        speed_m_s=2.0,
        approach_m=2.0,
        exit_m=2.0,
        dynamic=dynamic,
        bridge=bridge_fields((1.08, 1.31, 1.12)),
    )


def test_channel_spectra_are_the_psds_of_the_channels(crossing):
    spectra = spectral.channel_spectra(crossing, 30.0)
    channels = list(spectral.iter_channels(crossing))
    assert [(s.kind, s.id) for s in spectra] == [
        (spectral.WHEEL_LOAD, "F"),
        (spectral.WHEEL_LOAD, "R"),
        (spectral.DEFLECTION, "G1"),
        (spectral.DEFLECTION, "G2"),
        (spectral.DEFLECTION, "G3"),
    ]
    for s, (kind, cid, x) in zip(spectra, channels, strict=True):
        assert (s.kind, s.id) == (kind, cid)
        full = signals.psd(x, crossing.fs_hz)
        keep = full.freq_hz <= 30.0
        assert s.freq_hz.tobytes() == full.freq_hz[keep].tobytes()
        assert s.psd.tobytes() == full.psd[keep].tobytes()
        assert s.mean_square == float(np.mean(x**2))
        hop = spectral.band_fraction(full.freq_hz, full.psd, *spectral.HOP_BAND_HZ)
        assert s.hop_fraction == hop
    for s in spectra[:2]:  # the wheel loads' power is at 13 Hz [kN]
        assert s.hop_fraction > 0.9
        assert s.mean_square == pytest.approx(0.8**2 / 2 + 0.05**2, rel=0.1)


def test_without_a_band_no_psd_is_kept_and_the_metrics_are_the_same(crossing):
    kept = spectral.channel_spectra(crossing, 30.0)
    bare = spectral.channel_spectra(crossing)
    assert all(s.freq_hz is None and s.psd is None for s in bare)
    assert [(s.mean_square, s.hop_fraction) for s in bare] == [
        (s.mean_square, s.hop_fraction) for s in kept
    ]


def test_a_constant_channel_has_no_psd():
    flat = make_result(dt_s=0.01, speed_m_s=1.0, approach_m=1.0, exit_m=1.0, dynamic=no_dynamic)
    spectra = spectral.channel_spectra(flat, 30.0)
    assert [s.id for s in spectra] == ["F", "R"]
    for s in spectra:
        assert s.psd is None and s.freq_hz is None
        assert np.isnan(s.hop_fraction) and s.mean_square == 0.0
