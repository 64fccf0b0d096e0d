"""The small linear sum assignment of vbisim.vehicle.assignment gives SciPy's assignment."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment as scipy_lsa

from vbisim.vehicle.assignment import linear_sum_assignment


def _matrices():
    rng = np.random.default_rng(20261215)
    for nr in range(1, 10):
        for nc in range(1, 10):
            for _ in range(6):
                yield rng.standard_normal((nr, nc))
            yield rng.integers(0, 3, (nr, nc)).astype(float)  # many ties
            yield rng.integers(-2, 2, (nr, nc)).astype(float)
            yield np.zeros((nr, nc))
            yield np.ones((nr, nc))
            m = rng.random((nr, nc))
            m[m < 0.5] = 0.0  # exact zeros, as decoupled DOFs give
            yield m
            yield np.full((nr, nc), np.inf) if nr == nc == 1 else rng.random((nr, nc)) * 1e-300


@pytest.mark.parametrize("maximize", [False, True])
def test_same_assignment_as_scipy(maximize):
    for m in _matrices():
        if not np.all(np.isfinite(m)):
            continue
        want = scipy_lsa(m, maximize=maximize)
        got = linear_sum_assignment(m, maximize=maximize)
        np.testing.assert_array_equal(got[0], want[0])
        np.testing.assert_array_equal(got[1], want[1])


def test_empty_and_invalid():
    rows, cols = linear_sum_assignment(np.zeros((0, 3)))
    assert rows.size == cols.size == 0
    with pytest.raises(ValueError):
        linear_sum_assignment(np.array([[np.nan, 1.0]]))
    with pytest.raises(ValueError):
        linear_sum_assignment(np.array([[np.inf, np.inf], [1.0, np.inf]]))
