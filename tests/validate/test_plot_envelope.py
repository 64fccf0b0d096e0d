"""Long histories are drawn from their min/max envelope (validate.plots.envelope)."""

import numpy as np

from validate.plots import envelope


def test_envelope_keeps_every_bin_extreme_in_order():
    rng = np.random.default_rng(3)
    y = np.cumsum(rng.standard_normal(123_457))
    x = np.linspace(-20.0, 60.0, y.size)
    xe, ye = envelope(x, y, max_points=1000)
    assert xe.size <= 1000
    assert xe[0] == x[0] and xe[-1] == x[-1]  # the line's ends
    assert np.all(np.diff(xe) >= 0)  # drawn in the samples' order
    assert ye.max() == y.max() and ye.min() == y.min()
    # every drawn point is a sample; every sample lies within the drawn band around it: a
    # drawn point at most one bin away is as high, and one as low
    idx = np.searchsorted(x, xe)
    np.testing.assert_array_equal(y[idx], ye)
    width = -(-y.size // ((1000 - 2) // 2))
    for i in rng.integers(0, y.size, 2000):
        near = np.abs(idx - i) < width
        assert ye[near].max() >= y[i] and ye[near].min() <= y[i]


def test_short_records_are_drawn_whole():
    x, y = np.arange(50.0), np.sin(np.arange(50.0))
    xe, ye = envelope(x, y, max_points=1000)
    assert xe is x or np.array_equal(xe, x)
    np.testing.assert_array_equal(ye, y)
