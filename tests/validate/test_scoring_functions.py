"""Scalar, seed-spread, range, trend and comparison scores on hand-made cases."""

from __future__ import annotations

import math

import numpy as np
import pytest

from validate.scoring.functions import (
    comparison_score,
    decay,
    range_score,
    range_set_score,
    scalar_score,
    seed_interval,
    seed_spread_score,
    trend_score,
    trend_statistic,
)


def test_decay_shape():
    assert decay(0.0) == 1.0
    assert decay(1.0) == 1.0
    assert decay(2.0) == pytest.approx(0.5)  # half-way between 1 and zero_at = 3
    assert decay(3.0) == 0.0
    assert decay(10.0) == 0.0
    assert decay(1.5, zero_at=2.0) == pytest.approx(0.5)
    with pytest.raises(ValueError):
        decay(1.0, zero_at=1.0)
    with pytest.raises(ValueError):
        decay(math.nan)


def test_scalar_score_known_degradations():
    assert scalar_score(161.8, 161.8, 0.3) == 1.0  # perfect match
    assert scalar_score(162.1, 161.8, 0.3) == 1.0  # at the tolerance
    assert scalar_score(162.4, 161.8, 0.3) == pytest.approx(0.5)  # two tolerances off
    assert scalar_score(161.2, 161.8, 0.3) == pytest.approx(0.5)  # symmetric
    assert scalar_score(162.8, 161.8, 0.3) == 0.0  # more than three tolerances off
    # exactly three tolerances: 0 up to the rounding of 162.7 - 161.8
    assert scalar_score(162.7, 161.8, 0.3) == pytest.approx(0.0, abs=1e-12)
    # the 8-DOF gross weight: Table 2 masses give 200.6 kN against the printed 190.8 kN
    assert scalar_score(200.6, 190.8, 0.002 * 190.8) == 0.0


def test_scalar_score_zero_tolerance_is_exact():
    assert scalar_score(0.0, 0.0, 0.0) == 1.0
    assert scalar_score(1e-12, 0.0, 0.0) == 0.0


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_values_never_score(bad):
    with pytest.raises(ValueError):
        scalar_score(bad, 1.0, 0.1)
    with pytest.raises(ValueError):
        seed_spread_score([1.0, bad], 1.0, 0.1)
    with pytest.raises(ValueError):
        range_score(bad, 0.0, 1.0)
    with pytest.raises(ValueError):
        comparison_score(bad, 1.0)


def test_seed_spread_reduces_to_scalar_for_one_seed():
    for simulated in (0.18, 0.19, 0.2, 0.21, 0.25):
        assert seed_spread_score([simulated], 0.18, 0.009) == pytest.approx(
            scalar_score(simulated, 0.18, 0.009)
        )


def test_seed_spread_uses_the_central_interval():
    seeds = np.linspace(0.10, 0.30, 21)  # 5-95 % interval: [0.11, 0.29]
    lo, hi = seed_interval(seeds, central=0.9)
    assert (lo, hi) == pytest.approx((0.11, 0.29))
    # a reference anywhere in the seeds' interval scores 1, even far from the seed mean
    assert seed_spread_score(seeds, 0.28, 0.001) == 1.0
    # outside: the distance to the interval counts, in tolerances, as for one value
    assert seed_spread_score(seeds, 0.31, 0.01) == pytest.approx(0.5)
    assert seed_spread_score(seeds, 0.09, 0.01) == pytest.approx(0.5)


def test_range_score():
    assert range_score(2.0, 1.5, 2.5) == 1.0
    assert range_score(1.5, 1.5, 2.5) == 1.0
    # default decay: 0 half a range width outside
    assert range_score(3.0, 1.5, 2.5) == 0.0
    assert range_score(2.75, 1.5, 2.5) == pytest.approx(0.5)
    # widening by the printed resolution
    assert range_score(2.6, 1.5, 2.5, widen=0.1) == 1.0
    # an interval overlapping the range scores 1
    assert range_score((2.4, 3.4), 1.5, 2.5) == 1.0
    # open ranges need an explicit decay width
    assert range_score(0.02, 0.01, None, decay_width=0.01) == 1.0
    assert range_score(0.005, 0.01, None, decay_width=0.01) == pytest.approx(0.5)
    with pytest.raises(ValueError):
        range_score(0.5, 0.01, None)


def test_range_score_log_scale():
    # ISO 8608 class B, 32e-6 to 128e-6 m^3, scored in decades with 1 decade of decay
    assert range_score(64e-6, 32e-6, 128e-6, log=True, decay_width=1.0) == 1.0
    assert range_score(3.2e-6, 32e-6, 128e-6, log=True, decay_width=1.0) == pytest.approx(0.0)
    assert range_score(10.0**-5.0, 32e-6, 128e-6, log=True, decay_width=1.0) == pytest.approx(
        1.0 - (np.log10(32e-6) + 5.0)
    )
    assert range_score(1e-9, None, 32e-6, log=True, decay_width=1.0) == 1.0


def test_range_set_score_is_the_mean():
    # 0.8-3 Hz band, widened 0.1 Hz (width 2.4 Hz, decay 1.2 Hz)
    values = [1.0, 2.0, 3.1, 4.3]
    expected = (1.0 + 1.0 + 1.0 + 0.0) / 4
    assert range_set_score(values, 0.8, 3.0, widen=0.1) == pytest.approx(expected)


def test_trend_score_sign_and_strength():
    x = np.arange(1.0, 6.0)
    assert trend_score(x, 2 * x + 1) == 1.0
    assert trend_score(x, -x) == 0.0
    assert trend_score(x, -x, expected="decreasing") == 1.0
    # one swap in each of two pairs: rho = 1 - 6 * 4 / (5 * 24) = 0.8
    y = np.array([2.0, 1.0, 4.0, 3.0, 5.0])
    assert trend_statistic(x, y).value == pytest.approx(0.8)
    assert trend_score(x, y, full_strength=1.0) == pytest.approx(0.8)
    assert trend_score(x, y, full_strength=0.5) == 1.0
    # Pearson of a perfect line is 1; slope t of noisy data is positive
    assert trend_statistic(x, 3 * x, "pearson").value == pytest.approx(1.0)
    rng = np.random.default_rng(1)
    noisy = x + rng.normal(0, 0.1, x.size)
    assert trend_statistic(x, noisy, "slope").value > 10


def test_trend_needs_points_and_variation():
    with pytest.raises(ValueError):
        trend_score([1, 2], [1, 2])
    with pytest.raises(ValueError):
        trend_score([1, 2, 3], [5, 5, 5])
    with pytest.raises(ValueError):
        trend_statistic([1, 2, 3], [1, 2, 3], "kendall")


def test_comparison_score():
    assert comparison_score(1.0, 1.0) == 0.5  # a tie is neither
    assert comparison_score(1.25, 1.0, margin=0.1) == 1.0  # relative difference 0.2
    assert comparison_score(1.25, 1.0, margin=0.4) == pytest.approx(0.75)
    assert comparison_score(1.0, 1.25, margin=0.1) == 0.0
    assert comparison_score(1.0, 1.25, op="<", margin=0.1) == 1.0
    # DIF compared on increments: 0.2 vs 0.1 is a relative difference of 0.5
    assert comparison_score(1.2, 1.1, offset=1.0, margin=0.5) == pytest.approx(1.0, abs=1e-12)
    assert comparison_score(1.2, 1.1, offset=1.0, margin=1.0) == pytest.approx(0.75)
    # absolute scale for correlation coefficients
    assert comparison_score(0.672, 0.503, scale="abs", margin=0.1) == 1.0
    assert comparison_score(0.55, 0.50, scale="abs", margin=0.1) == pytest.approx(0.75)
