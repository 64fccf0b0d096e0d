"""Closed-form checks of vbisim.signals (docs/architecture.md, Metrics).

Every expected value here comes from a formula, not from running the code: RMS of A sin is
A / sqrt(2); Parseval's theorem ties the PSD's integral to the mean square; a sine's PSD peaks
at its own frequency; DIF is a ratio of maxima; Pearson's r is checked against numpy.corrcoef
and its +-1 limits. The PSD tests hold for any FFT length the function chooses: they use
only the grid it returns and the resolution it reports.
"""

from __future__ import annotations

import numpy as np
import pytest

from vbisim import signals

FS = 200.0  # [Hz]
T = 10.0  # [s], record length: natural resolution 0.1 Hz


def sine(amplitude, freq_hz, duration_s=T, fs=FS, phase=0.3):
    t = np.arange(int(round(duration_s * fs))) / fs
    return amplitude * np.sin(2 * np.pi * freq_hz * t + phase)


def integral(spec: signals.PSD) -> float:
    """Integral of a one-sided PSD over frequency [unit^2] (rectangle rule on its grid)."""
    df = spec.freq_hz[1] - spec.freq_hz[0]
    return float(np.sum(spec.psd) * df)


# -- rms, dynamic_rms ---------------------------------------------------------------------


@pytest.mark.parametrize("amplitude", [1.0, 2.5e3, 7e-3])
def test_rms_of_a_sine_is_amplitude_over_sqrt2(amplitude):
    x = sine(amplitude, 2.0)  # 20 whole periods
    assert signals.rms(x) == pytest.approx(amplitude / np.sqrt(2), rel=1e-12)


def test_rms_of_constant_and_of_square_wave():
    assert signals.rms(np.full(17, -3.0)) == pytest.approx(3.0, rel=1e-15)
    assert signals.rms(np.tile([4.0, -4.0], 50)) == pytest.approx(4.0, rel=1e-15)


def test_rms_of_a_sum_of_sines_adds_in_quadrature():
    x = sine(3.0, 2.0) + sine(4.0, 7.0, phase=1.1)
    assert signals.rms(x) == pytest.approx(5.0 / np.sqrt(2), rel=1e-12)


def test_dynamic_rms_removes_the_static_load():
    static = 52_000.0  # [N]
    load = static + sine(1200.0, 3.0)
    assert signals.dynamic_rms(load, static) == pytest.approx(1200.0 / np.sqrt(2), rel=1e-12)
    # the static part is removed, not the mean of the record
    assert signals.dynamic_rms(np.full(10, static + 5.0), static) == pytest.approx(5.0)


@pytest.mark.parametrize(
    "bad, message",
    [([], "empty"), ([1.0, np.nan], "NaN"), (np.ones((3, 3)), "one-dimensional")],
)
def test_rms_refuses_bad_input(bad, message):
    with pytest.raises(ValueError, match=message):
        signals.rms(bad)


# -- psd --------------------------------------------------------------------------------


@pytest.mark.parametrize("freq_hz", [1.3, 3.73, 17.0])
def test_psd_integrates_to_the_mean_square_of_a_sine(freq_hz):
    amplitude = 2.0e3  # [N]
    spec = signals.psd(sine(amplitude, freq_hz), FS)
    # Parseval: the integral of a density in N^2/Hz is the mean square in N^2
    assert integral(spec) == pytest.approx(amplitude**2 / 2, rel=5e-3)


def test_psd_integrates_to_the_variance_of_white_noise_with_segments():
    rng = np.random.default_rng(11)
    sigma = 0.7
    x = rng.normal(0.0, sigma, 60_000)
    spec = signals.psd(x, FS, segment_s=5.0)
    assert spec.resolution_hz == pytest.approx(1 / 5.0)
    assert integral(spec) == pytest.approx(sigma**2, rel=0.02)
    # white: flat at sigma^2 / (fs / 2) away from the ends, in unit^2/Hz
    inner = (spec.freq_hz > 5) & (spec.freq_hz < 95)
    assert np.mean(spec.psd[inner]) == pytest.approx(sigma**2 / (FS / 2), rel=0.02)


def test_psd_removes_the_mean_and_scales_with_the_square():
    x = sine(1.0, 4.0)
    base = signals.psd(x, FS)
    shifted = signals.psd(x + 1.0e4, FS)
    tripled = signals.psd(3.0 * x, FS)
    np.testing.assert_allclose(shifted.psd, base.psd, rtol=1e-6, atol=1e-9 * base.psd.max())
    np.testing.assert_allclose(
        tripled.psd, 9.0 * base.psd, rtol=1e-9, atol=1e-12 * tripled.psd.max()
    )


def test_psd_reports_the_record_resolution_and_a_grid_to_nyquist():
    spec = signals.psd(sine(1.0, 4.0), FS)
    assert spec.resolution_hz == pytest.approx(1.0 / T)
    assert spec.freq_hz[0] == 0.0
    assert spec.freq_hz[-1] == pytest.approx(FS / 2)
    # a grid at least as fine as the true resolution
    assert spec.freq_hz[1] - spec.freq_hz[0] <= spec.resolution_hz + 1e-12


def test_psd_refuses_bad_input():
    with pytest.raises(ValueError, match="fs"):
        signals.psd(np.ones(100), 0.0)
    with pytest.raises(ValueError, match="8 samples"):
        signals.psd(np.ones(5), FS)


# -- dominant_frequency -----------------------------------------------------------------


@pytest.mark.parametrize("freq_hz", [0.85, 1.9, 3.73, 12.4, 19.96])
def test_dominant_frequency_of_a_sine_within_the_resolution(freq_hz):
    x = sine(5.0, freq_hz)
    res = signals.psd(x, FS).resolution_hz
    f = signals.dominant_frequency(x, FS)
    # the nearest natural bin is at most half a bin away; allow one bin
    assert abs(f - freq_hz) <= res


def test_dominant_frequency_picks_the_stronger_sine_and_respects_the_band():
    x = sine(4.0, 2.2) + sine(1.0, 7.5, phase=0.9)
    res = 1.0 / T
    assert abs(signals.dominant_frequency(x, FS) - 2.2) <= res
    assert abs(signals.dominant_frequency(x, FS, fmin_hz=5.0) - 7.5) <= res
    assert abs(signals.dominant_frequency(x, FS, fmax_hz=5.0) - 2.2) <= res
    with pytest.raises(ValueError, match="no PSD bins"):
        signals.dominant_frequency(x, FS, fmin_hz=200.0)


def test_dominant_frequency_of_a_flat_signal_is_nan():
    assert np.isnan(signals.dominant_frequency(np.full(400, 3.0), FS))


# -- dif ----------------------------------------------------------------------------------


def crossing_shape(n=1001):
    """Static midspan deflection of a beam under a force crossing it: sin(pi x / L) [m]."""
    return 1.0e-3 * np.sin(np.pi * np.linspace(0.0, 1.0, n))


@pytest.mark.parametrize("factor", [1.0, 1.02, 1.37])
def test_dif_of_a_scaled_response_is_the_scale(factor):
    static = crossing_shape()
    assert signals.dif(factor * static, static) == pytest.approx(factor, rel=1e-14)


def test_dif_is_a_ratio_of_maxima_not_of_samples():
    static = crossing_shape()
    dynamic = static.copy()
    dynamic[100] = 1.25e-3  # the dynamic peak need not be where the static one is
    assert signals.dif(dynamic, static) == pytest.approx(1.25, rel=1e-14)


def test_dif_refuses_a_static_response_without_positive_maximum():
    with pytest.raises(ValueError, match="DIF undefined"):
        signals.dif(np.ones(5), -np.ones(5))


# -- pearson ------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_pearson_matches_numpy_on_random_data(seed):
    rng = np.random.default_rng(seed)
    x = rng.normal(size=40)
    y = 0.6 * x + rng.normal(size=40)
    assert signals.pearson(x, y) == pytest.approx(np.corrcoef(x, y)[0, 1], rel=1e-12)


def test_pearson_closed_form_limits():
    x = np.array([0.3, 1.2, 2.0, 2.9, 4.4])
    assert signals.pearson(x, 3.0 * x + 7.0) == pytest.approx(1.0, rel=1e-14)
    assert signals.pearson(x, -0.5 * x + 2.0) == pytest.approx(-1.0, rel=1e-14)
    # orthogonal centred series: r = 0
    assert signals.pearson([1, -1, 1, -1], [1, 1, -1, -1]) == pytest.approx(0.0, abs=1e-15)


def test_pearson_of_a_constant_is_nan_and_lengths_must_match():
    assert np.isnan(signals.pearson([1.0, 1.0, 1.0], [1.0, 2.0, 3.0]))
    with pytest.raises(ValueError, match="equal length"):
        signals.pearson([1.0, 2.0], [1.0, 2.0, 3.0])


# -- edges found by mutation testing (docs/mutation.md) ------------------------------------


def welch_by_hand(x, fs, nperseg, noverlap, nfft):
    """One-sided Welch density written out: Hann segments (periodic window), mean removed,
    zero-padded to nfft, |FFT|^2 / (fs sum w^2), doubled except at 0 and Nyquist, averaged."""
    n = np.arange(nperseg)
    w = 0.5 - 0.5 * np.cos(2 * np.pi * n / nperseg)
    step = nperseg - noverlap
    starts = range(0, x.size - nperseg + 1, step)
    acc = np.zeros(nfft // 2 + 1)
    for s in starts:
        seg = x[s : s + nperseg]
        acc += np.abs(np.fft.rfft((seg - seg.mean()) * w, nfft)) ** 2
    p = acc / len(starts) / (fs * np.sum(w**2))
    p[1 : -1 if nfft % 2 == 0 else None] *= 2
    return p


@pytest.mark.parametrize("overlap", [0.0, 0.5, 0.75])
def test_psd_is_the_documented_welch_average(overlap):
    rng = np.random.default_rng(5)
    x = rng.normal(size=3000) + sine(2.0, 13.0, duration_s=15.0)
    spec = signals.psd(x, FS, segment_s=2.0, overlap=overlap)
    nperseg = 400
    nfft = int(round(FS / (spec.freq_hz[1] - spec.freq_hz[0])))  # whatever grid it chose
    expected = welch_by_hand(x, FS, nperseg, int(overlap * nperseg), nfft)
    np.testing.assert_allclose(spec.psd, expected, rtol=1e-9, atol=1e-12 * expected.max())
    assert spec.resolution_hz == pytest.approx(FS / nperseg)


def test_psd_segments_are_at_least_eight_samples():
    spec = signals.psd(sine(1.0, 4.0), FS, segment_s=0.001)  # 0.2 samples asked for
    assert spec.resolution_hz == pytest.approx(FS / 8)


def test_dominant_frequency_passes_psd_options_on():
    # 3 Hz only in the middle third of the record, 8 Hz only in the outer thirds, equally
    # strong. The default single Hann segment weights the middle of the record (its w^2
    # puts 75 % of the weight there), so 3 Hz wins; 1 s Welch segments weight every instant
    # alike, so the 8 Hz present twice as long wins.
    t = np.arange(int(T * FS)) / FS
    middle = (t >= T / 3) & (t < 2 * T / 3)
    x = np.where(middle, np.sin(2 * np.pi * 3.0 * t), np.sin(2 * np.pi * 8.0 * t))
    assert abs(signals.dominant_frequency(x, FS) - 3.0) <= 1.0 / T
    assert abs(signals.dominant_frequency(x, FS, segment_s=1.0) - 8.0) <= 1.0


def test_psd_takes_any_positive_rate_and_eight_samples():
    spec = signals.psd(np.sin(np.arange(8.0)), 0.5)  # 0.5 Hz sampling, the minimum length
    assert spec.resolution_hz == pytest.approx(0.5 / 8)
    assert spec.freq_hz[-1] == pytest.approx(0.25)


def test_dominant_frequency_band_edges_and_slow_signals():
    x = sine(1.0, 2.2) + sine(4.0, 7.5, phase=0.9)
    # fmax below the stronger peak: the weaker one is the answer
    assert abs(signals.dominant_frequency(x, FS, fmax_hz=5.0) - 2.2) <= 1.0 / T
    # fmax exactly at the PSD grid's peak keeps that peak (the band is closed above): the
    # refined frequency (0.01 Hz grid) stays within the band and finds the 7.5 Hz sine
    spec = signals.psd(x, FS)
    peak = spec.freq_hz[np.argmax(spec.psd)]
    found = signals.dominant_frequency(x, FS, fmax_hz=peak)
    assert found <= peak and abs(found - 7.5) <= 0.01
    # 1.2 periods in the record: the peak is the sine's, never the excluded 0 Hz bin
    slow = sine(1.0, 0.12)
    assert signals.dominant_frequency(slow, FS) > 0.0


def test_rms_of_large_integers_does_not_overflow():
    x = np.full(4, 4_000_000_000, dtype=np.int64)  # x * x = 1.6e19 overflows int64
    assert signals.rms(x) == pytest.approx(4.0e9, rel=1e-15)


def test_dif_refuses_a_static_maximum_of_zero():
    with pytest.raises(ValueError, match="DIF undefined"):
        signals.dif(np.ones(5), np.zeros(5))


def test_pearson_of_two_points_and_of_one_constant_series():
    import warnings

    assert signals.pearson([0.0, 1.0], [3.0, 5.0]) == pytest.approx(1.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # NaN by decision, not by a 0/0 inside numpy
        assert np.isnan(signals.pearson([1.0, 2.0, 3.0], [2.0, 2.0, 2.0]))
        assert np.isnan(signals.pearson([2.0, 2.0, 2.0], [1.0, 2.0, 3.0]))
