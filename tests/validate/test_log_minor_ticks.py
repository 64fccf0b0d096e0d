"""The cheap minor ticks of a log axis in a single run's plots (validate.plots.LogMinorTicks):
at the places and with the look of matplotlib's own."""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from PIL import Image  # noqa: E402

from validate import plots  # noqa: E402


def _pixels(fig) -> np.ndarray:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    return np.asarray(Image.open(buf).convert("RGB")).astype(int)


# -- minor ticks of a log axis ------------------------------------------------------------


def _log_panel(replace: bool, ylim=(3e-9, 2e-2)):
    fig, ax = plt.subplots(figsize=(5.0, 2.4))
    f = np.linspace(0.0, 25.0, 500)
    ax.semilogy(f, 1e-3 / (1.0 + (f - 3.0) ** 2), lw=0.9, label="a")
    ax.set_ylim(*ylim)
    ax.set_xlim(0.0, 25.0)
    ax.grid(alpha=0.3, which="both")
    artist = plots.LogMinorTicks.replace(ax, grid_alpha=0.3) if replace else None
    return fig, ax, artist


@pytest.mark.parametrize("ylim", [(3e-9, 2e-2), (0.5, 40.0), (2e-3, 8e-3), (1e-30, 1e-2)])
def test_log_minor_ticks_are_where_matplotlib_puts_them(ylim):
    fig, ax, _ = _log_panel(False, ylim)
    fig.canvas.draw()
    expected = sorted(t.get_loc() for t in ax.yaxis._update_ticks() if not t._major)
    plt.close(fig)
    fig, ax, artist = _log_panel(True, ylim)
    assert artist is not None
    assert isinstance(ax.yaxis.get_minor_locator(), matplotlib.ticker.NullLocator)
    np.testing.assert_allclose(sorted(artist.locations()), expected, rtol=1e-12)
    plt.close(fig)


def test_log_minor_ticks_look_like_matplotlibs():
    a = _pixels(_log_panel(False)[0])
    b = _pixels(_log_panel(True)[0])
    assert a.shape == b.shape
    diff = np.abs(a - b).max(axis=2)
    # antialiased crossings of grid lines blend in another order: a few levels of 255
    assert diff.max() <= 8 and np.count_nonzero(diff) < 0.01 * diff.size


def test_other_tick_layouts_are_left_to_matplotlib():
    with matplotlib.rc_context({"ytick.right": True}):
        fig, ax, artist = _log_panel(True)
        assert artist is None
        assert not isinstance(ax.yaxis.get_minor_locator(), matplotlib.ticker.NullLocator)
        plt.close(fig)
    fig, ax = plt.subplots()
    assert plots.LogMinorTicks.replace(ax) is None  # a linear axis
    plt.close(fig)
