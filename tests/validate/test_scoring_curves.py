"""Curve scores on closed-form cases: Sprague-Geers, ISO/TS 18571 sub-ratings, DTW, spectra."""

from __future__ import annotations

import math

import numpy as np
import pytest

from validate.scoring.curves import (
    common_grid,
    dtw_align,
    iso18571,
    iso18571_uniform,
    log_spectral_error,
    pointwise,
    sprague_geers,
)


def _chirp(n: int, extra: int = 0) -> np.ndarray:
    """A non-periodic test signal (no two shifts correlate equally)."""
    t = np.linspace(0.0, 1.0 + extra / n, n + extra)
    return np.sin(2 * np.pi * (3 * t + 4 * t**2)) * np.exp(-t)


# ----------------------------------------------------------------------------- Sprague-Geers


@pytest.mark.parametrize("scale", [0.5, 0.9, 1.0, 1.3, 2.0])
def test_sprague_geers_scaled_copy(scale):
    x = np.linspace(0, 2, 2001)
    m = np.sin(2 * np.pi * 2.4 * x) * np.exp(-x)
    errors = sprague_geers(x, m, x, scale * m)
    # closed form M = scale - 1, P = 0; only rounding separates them (1e-12)
    assert errors.magnitude == pytest.approx(scale - 1.0, abs=1e-12)
    assert errors.phase == pytest.approx(0.0, abs=1e-6)  # acos near 1 loses half the digits
    assert errors.comprehensive == pytest.approx(abs(scale - 1.0), abs=1e-6)


@pytest.mark.parametrize("phi", [0.1, math.pi / 4, math.pi / 2, 2.0, math.pi])
def test_sprague_geers_phase_shifted_sine(phi):
    # over whole periods, integral of sin(wt) sin(wt + phi) = cos(phi) * integral of sin^2:
    # M = 0 and P = phi / pi. Trapezoidal rule on 20001 points over 2 periods: error < 1e-8.
    x = np.linspace(0, 2, 20001)
    m = np.sin(2 * np.pi * x)
    c = np.sin(2 * np.pi * x + phi)
    errors = sprague_geers(x, m, x, c)
    assert errors.magnitude == pytest.approx(0.0, abs=1e-8)
    assert errors.phase == pytest.approx(phi / math.pi, abs=1e-7)


def test_sprague_geers_rejects_zero_curves():
    x = np.linspace(0, 1, 11)
    with pytest.raises(ValueError):
        sprague_geers(x, np.zeros(11), x, np.ones(11))


# ----------------------------------------------------------------------------- ISO/TS 18571


def test_iso_perfect_match_rates_one():
    y = _chirp(500)
    rating = iso18571_uniform(y, y.copy())
    assert (rating.corridor, rating.phase, rating.magnitude, rating.slope) == (1, 1, 1, 1)
    assert rating.overall == pytest.approx(1.0, abs=1e-15)


@pytest.mark.parametrize("scale", [0.8, 1.3, 2.5])
def test_iso_scaled_copy_slope_and_phase(scale):
    # derivative of s*y is s*y' exactly, so e_slope = |s - 1| and E_S = (2 - |s - 1|) / 2;
    # the correlation is 1 at zero shift, so E_P = 1
    y = _chirp(800)
    rating = iso18571_uniform(y, scale * y)
    assert rating.phase == 1.0 and rating.shift == 0
    assert rating.slope == pytest.approx(max(0.0, (2.0 - abs(scale - 1.0)) / 2.0), abs=1e-12)
    assert rating.magnitude < 1.0


@pytest.mark.parametrize("shift", [5, 40, 120])
def test_iso_pure_shift_phase(shift):
    # comparison = reference delayed by `shift` samples: after the best shift the truncated
    # parts are identical, so E_M = E_S = 1 and E_P = (0.2 N - k) / (0.2 N)
    n = 1000
    base = _chirp(n, extra=shift)
    reference = base[shift : shift + n]
    comparison = base[:n]
    rating = iso18571_uniform(reference, comparison)
    assert abs(rating.shift) == shift
    assert rating.phase == pytest.approx((0.2 * n - shift) / (0.2 * n), abs=1e-12)
    assert rating.magnitude == 1.0
    assert rating.slope == 1.0
    assert rating.corridor < 1.0  # the corridor is rated before the shift


def test_iso_shift_of_twenty_percent_rates_zero_phase():
    # the largest shift searched is eps_p N = 100 samples; found there, it rates 0
    n = 500
    base = _chirp(n, extra=100)
    rating = iso18571_uniform(base[100 : 100 + n], base[:n])
    assert rating.shift == 100
    assert rating.phase == 0.0


def test_iso_corridor_bounds():
    y = np.sin(np.linspace(0, 6 * np.pi, 600))
    inside_inner = iso18571_uniform(y, y + 0.04)  # 0.04 < a0 * max|y| = 0.05
    outside_outer = iso18571_uniform(y, y + 0.6)  # 0.6 > b0 * max|y| = 0.5
    assert inside_inner.corridor == 1.0
    assert outside_outer.corridor == 0.0


def test_iso_resampling_converges():
    # The documented deviation: our curves are resampled to n points, not 10 kHz. On a 3-s
    # pair with 2.4 and 12 Hz content the overall rating moves by < 0.01 from n = 2000 (the
    # default) to n = 4000 (measured 0.632 vs 0.631; magnitude converges at first order).
    t = np.linspace(0, 3, 3001)
    ref = np.exp(-t / 1.5) * np.sin(2 * np.pi * 2.4 * t) + 0.2 * np.sin(2 * np.pi * 12 * t)
    tc = np.linspace(0.05, 3.1, 517)
    cmp = 0.9 * np.exp(-(tc - 0.04) / 1.5) * np.sin(2 * np.pi * 2.4 * (tc - 0.04)) + 0.25 * np.sin(
        2 * np.pi * 12 * tc + 0.3
    )
    default = iso18571(t, ref, tc, cmp)
    fine = iso18571(t, ref, tc, cmp, n_samples=4000)
    assert default.n == 2000
    assert abs(default.overall - fine.overall) < 0.01
    assert abs(default.corridor - fine.corridor) < 0.002


def test_iso_peak_normalisation_compares_shape():
    t = np.linspace(0, 2, 400)
    y = np.sin(2 * np.pi * 2.4 * t) * np.exp(-t)
    assert iso18571(t, y, t, 1e-6 * y, normalise="peak").overall == pytest.approx(1.0, abs=1e-12)


def test_iso_rejects_nan_and_short_curves():
    y = _chirp(100)
    with pytest.raises(ValueError):
        iso18571_uniform(y, np.where(np.arange(100) == 50, np.nan, y))
    with pytest.raises(ValueError):
        iso18571_uniform(y[:10], y[:10])


def test_dtw_aligns_repeated_values_at_zero_cost():
    x = np.array([0.0, 1.0, 2.0, 2.0, 3.0, 4.0])
    y = np.array([0.0, 1.0, 1.0, 2.0, 3.0, 4.0])
    ix, iy = dtw_align(x, y, band=2)
    np.testing.assert_array_equal(x[ix], y[iy])  # a zero-cost path exists and is found
    assert (ix[0], iy[0]) == (0, 0) and (ix[-1], iy[-1]) == (5, 5)
    assert np.all(np.diff(ix) >= 0) and np.all(np.diff(iy) >= 0)
    # band 0 allows the diagonal only
    ix0, iy0 = dtw_align(x, y, band=0)
    np.testing.assert_array_equal(ix0, np.arange(6))
    np.testing.assert_array_equal(iy0, np.arange(6))


# ----------------------------------------------------------------------------- spectra, points


def test_log_spectral_error_of_a_factor_two():
    f = np.logspace(-1, 1.5, 60)
    psd = 1e-3 * f**-2
    assert log_spectral_error(f, psd, f, psd) == pytest.approx(0.0, abs=1e-12)
    assert log_spectral_error(f, psd, f, 2 * psd) == pytest.approx(math.log10(2), abs=1e-12)
    assert log_spectral_error(f, psd, f, 2 * psd, normalise="peak") == pytest.approx(0.0, abs=1e-12)


def test_pointwise_interpolates_inside_the_simulated_range():
    sim_x = np.array([10.0, 20.0, 30.0, 40.0])
    sim_y = np.array([1.0, 2.0, 3.0, 4.0])
    result = pointwise([15.0, 35.0, 60.0], [1.4, 3.6, 9.0], sim_x, sim_y)
    np.testing.assert_allclose(result.simulated, [1.5, 3.5])
    assert result.n_outside == 1


def test_common_grid():
    x = np.linspace(0, 1, 11)
    grid, a, b = common_grid(x, x**2, x, 2 * x)
    assert grid is not None and np.array_equal(grid, x)  # same uniform grid: unchanged
    grid, a, b = common_grid(x, x, x + 0.5, x, n_samples=51)
    assert grid[0] == 0.5 and grid[-1] == 1.0 and grid.size == 51
    with pytest.raises(ValueError, match="overlap"):
        common_grid(x, x, x + 2.0, x)
