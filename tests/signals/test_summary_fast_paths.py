"""The faster paths of the summary metrics give the values of the plain ones."""

from __future__ import annotations

import numpy as np
import pytest

from vbisim import signals
from vbisim.result import window_rows


def test_window_rows():
    mask = np.zeros(20, dtype=bool)
    mask[5:12] = True
    assert window_rows(mask) == slice(5, 12)
    data = np.arange(20.0)
    np.testing.assert_array_equal(data[window_rows(mask)], data[mask])
    holes = mask.copy()
    holes[8] = False
    assert window_rows(holes) is holes
    empty = np.zeros(5, dtype=bool)
    assert data[:5][window_rows(empty)].size == 0
    full = np.ones(5, dtype=bool)
    assert window_rows(full) == slice(0, 5)


def test_dif_columns_equals_dif():
    rng = np.random.default_rng(3)
    d = rng.random((500, 4))
    s = rng.random((500, 4)) + 0.1
    got = signals.dif_columns(d, s)
    assert got == [signals.dif(d[:, r], s[:, r]) for r in range(4)]


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_dif_columns_refuses_non_finite(bad):
    d = np.ones((10, 2))
    s = np.ones((10, 2))
    d[3, 1] = bad
    with pytest.raises(ValueError, match="dynamic response"):
        signals.dif_columns(d, s)
    with pytest.raises(ValueError, match="static response"):
        signals.dif_columns(s, d)
    with pytest.raises(ValueError, match="positive maximum"):
        signals.dif_columns(np.ones((3, 1)), -np.ones((3, 1)))


@pytest.mark.parametrize("shape", [(1, 3), (7, 5), (4096, 1), (126003, 5), (5000, 12)])
def test_column_reduce_equals_numpy(shape):
    rng = np.random.default_rng(shape[0])
    a = rng.standard_normal(shape)
    for op in (np.maximum, np.minimum):
        np.testing.assert_array_equal(signals._column_reduce(a, op), op.reduce(a, axis=0))
    a[shape[0] // 2, shape[1] - 1] = np.nan
    assert np.isnan(signals._column_reduce(a, np.maximum)[-1])
    assert np.isnan(signals._column_reduce(a, np.minimum)[-1])
