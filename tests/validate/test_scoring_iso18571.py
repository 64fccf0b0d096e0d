"""Our ISO/TS 18571 implementation against the reference implementation's own numbers.

Reference values: PyPI package objective-rating-metrics 1.3 (TU Graz, the implementation that
the package README calls "Python implementation of ISO/TS 18571"; with dtwalign 0.1.1, numpy
2.4.6), run on 2026-12-13 in a separate virtual environment (/tmp/orm-venv; not a project
dependency, because it needs equal-length 10 kHz curves and an N x N DTW matrix). The values
are the unrounded ratings (``*_rating(ndigits=-1)``).

- Examples 1 and 2 are the package README's published usage examples (README: "0.713" and
  "0.815"), reproduced below exactly as published.
- The third case is a curve pair defined in this file (damped 15 Hz sine with a 40 Hz ramp,
  compared with a scaled, 6 ms-delayed copy with a 90 Hz ripple and an offset), run through
  the same package, because the README examples leave the DTW magnitude path trivial
  (magnitude 1.0) or symmetric.

Tolerance 1e-9: both implementations run the same algorithm on the same samples (same shift
search, same DTW recursion and tie order, same smoothing); they differ only in floating-point
summation order (ours: banded anti-diagonal DTW), observed at <= 1e-15. A different DTW path or
shift would move a rating by far more than 1e-9.
"""

from __future__ import annotations

import numpy as np
import pytest

from validate.scoring.curves import iso18571, iso18571_uniform

# (corridor, phase, magnitude, slope, overall, shift [samples]) from objective-rating-metrics 1.3
PACKAGE_RESULTS = {
    "readme_example_1": (0.4778626900239473, 1.0, 0.759706005289321, 0.85, 0.7130862770674432, 0),
    "readme_example_2": (0.7157361977660529, 0.6428571428571429, 1.0, 1.0, 0.8148659076778497, 100),
    "damped_sine_delayed": (
        0.43559562805097285, 0.85, 0.93147369883394, 0.7517666044178217, 0.6808863118707416, 60,
    ),
}  # fmt: skip
TOLERANCE = 1e-9


def _readme_example_1():
    time_ = np.arange(0, 0.150, 0.0001)
    ref = np.vstack((time_, np.sin(time_ * 20))).T
    comp = np.vstack((time_, np.sin(time_ * 20) * 1.3 + 0.00)).T
    return ref, comp


def _readme_example_2():
    time_ = np.arange(0, 0.150, 0.0001)
    # Different start and end times
    ref = np.vstack((time_ + 0.02, np.sin(time_ * 20))).T
    comp = np.vstack((time_ + 0.03, np.sin(time_ * 20))).T
    # Find common start and end time
    start_time = np.max((ref[0, 0], comp[0, 0]))
    end_time = np.min((ref[-1, 0], comp[-1, 0]))
    ref_cut = ref[np.logical_and(ref[:, 0] >= start_time, ref[:, 0] <= end_time), :]
    comp_cut = comp[np.logical_and(comp[:, 0] >= start_time, comp[:, 0] <= end_time), :]
    return ref_cut, comp_cut


def _damped_sine_delayed():
    t = np.arange(0, 2000) * 1e-4

    def f(t):
        return (
            np.exp(-t / 0.08) * np.sin(2 * np.pi * 15 * t)
            + 0.3 * np.sin(2 * np.pi * 40 * t) * t / 0.2
        )

    ref = f(t)
    cmp = 0.85 * f(t - 0.006) + 0.05 * np.sin(2 * np.pi * 90 * t) + 0.02
    return np.vstack((t, ref)).T, np.vstack((t, cmp)).T


CASES = {
    "readme_example_1": _readme_example_1,
    "readme_example_2": _readme_example_2,
    "damped_sine_delayed": _damped_sine_delayed,
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_matches_objective_rating_metrics(case):
    ref, comp = CASES[case]()
    corridor, phase, magnitude, slope, overall, shift = PACKAGE_RESULTS[case]
    rating = iso18571_uniform(ref[:, 1], comp[:, 1], dx=1e-4)
    assert rating.corridor == pytest.approx(corridor, abs=TOLERANCE)
    assert rating.phase == pytest.approx(phase, abs=TOLERANCE)
    assert rating.magnitude == pytest.approx(magnitude, abs=TOLERANCE)
    assert rating.slope == pytest.approx(slope, abs=TOLERANCE)
    assert rating.overall == pytest.approx(overall, abs=TOLERANCE)
    assert abs(rating.shift) == shift


def test_readme_rounded_values():
    # the two numbers the package README prints
    assert round(iso18571_uniform(*(c[:, 1] for c in _readme_example_1())).overall, 3) == 0.713
    assert round(iso18571_uniform(*(c[:, 1] for c in _readme_example_2())).overall, 3) == 0.815


def test_same_result_through_the_resampling_front_end():
    # Curves already on one common uniform grid are rated as they are (no resampling).
    ref, comp = _readme_example_2()
    rating = iso18571(ref[:, 0], ref[:, 1], comp[:, 0], comp[:, 1])
    assert rating.overall == pytest.approx(PACKAGE_RESULTS["readme_example_2"][4], abs=TOLERANCE)
    assert rating.n == ref.shape[0]
