"""PSD plots (issue 12): the log axis spans the band that carries power (top PSD_DECADES
decades), the road's band limit is marked, the seeds' spread is shaded."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

from validate import plots  # noqa: E402
from validate.cases.parametric.plot_psd import road_band_limit_hz as preset_band_limit  # noqa: E402
from vbisim.road.profile import RoadProfile  # noqa: E402
from vbisim.solve import Scenario, simulate  # noqa: E402
from vbisim.vehicle import quarter_car  # noqa: E402

SPEED = 20.0  # m/s
N_MAX = 0.5  # cycle/m: band limit 10 Hz at 20 m/s


def _road(seed: int) -> RoadProfile:
    """A random road carrying power only in 0.05-0.5 cycle/m."""
    rng = np.random.default_rng(seed)
    x = np.arange(-60.0, 140.0, 0.02)
    n = np.linspace(0.05, N_MAX, 60)
    tracks = []
    for _ in range(2):
        phase = rng.uniform(0, 2 * np.pi, n.size)
        tracks.append(
            (1e-3 / n[:, None] * np.sin(2 * np.pi * n[:, None] * x + phase[:, None])).sum(0) / 20
        )
    return RoadProfile(x, tracks[0], tracks[1], f"band-limited seed {seed}")


@pytest.fixture(scope="module")
def runs():
    car = quarter_car(
        body_mass_kg=4000.0,
        wheel_mass_kg=400.0,
        suspension_stiffness_N_m=4.0e5,
        suspension_damping_Ns_m=1.2e4,
        tyre_stiffness_N_m=1.6e6,
    )
    sc = Scenario(speed_m_s=SPEED, approach_m=40.0, run_m=80.0, dt_s=2e-3)
    return [simulate(car, _road(seed), sc) for seed in (1, 2, 3)]


def test_band_limit_from_config():
    assert plots.road_band_limit_hz({"type": "iso8608", "n_max": 2.83}, 36.0) == pytest.approx(28.3)
    assert plots.road_band_limit_hz({"type": "sine", "wavelength_m": 5.0}, 72.0) == 4.0
    assert plots.road_band_limit_hz({"type": "file", "path": "x.csv"}, 50.0) is None
    assert plots.road_band_limit_hz(None, 50.0) is None
    # the parametric study reads n_max from the road preset (scr: 2.83 cycle/m)
    assert preset_band_limit("scr", 30.0) == pytest.approx(30 / 3.6 * 2.83)
    assert np.isnan(preset_band_limit("no_such_road", 30.0))


def test_psd_axis_band_and_seed_spread(runs):
    band = SPEED * N_MAX
    fig = plots.wheel_load_psds([runs], ["72 km/h"], "test", band_limits_hz=[band])
    ax = fig.axes[0]
    lo, hi = ax.get_ylim()
    assert np.log10(hi / lo) == pytest.approx(plots.PSD_DECADES + np.log10(2.0))
    (line,) = [ln for ln in ax.get_lines() if ln.get_label().startswith("72 km/h")]
    f, p = line.get_data()
    assert "mean of 3 seeds" in line.get_label()
    # the top of the axis is set by the power, and the spectrum beyond the road's band
    # limit (the numerical floor) reaches below the axis: without the limit it would set it
    assert hi >= p[f > 0].max()
    assert p[f > 2 * band].min() < lo
    # the band limit: a vertical line at speed x n_max
    marks = [ln for ln in ax.get_lines() if ln.get_label().startswith("road band limit")]
    assert len(marks) == 1 and marks[0].get_xdata()[0] == pytest.approx(band)
    # the seeds' range, shaded around the mean
    shades = [c for c in ax.collections if isinstance(c, PolyCollection)]
    assert len(shades) == 1 and shades[0].get_label() == "range over seeds"
    plt.close(fig)


def test_band_limit_beyond_the_axis_is_named_not_drawn(runs):
    fig = plots.wheel_load_psds(runs[:1], ["one"], "test", fmax_hz=8.0, band_limits_hz=[10.0])
    ax = fig.axes[0]
    assert ax.get_xlim()[1] == 8.0
    (mark,) = [ln for ln in ax.get_lines() if ln.get_label().startswith("road band limit")]
    assert mark.get_label().endswith("(off axis)") and len(mark.get_xdata()) == 0
    assert not [c for c in ax.collections if isinstance(c, PolyCollection)]  # one run: no band
    plt.close(fig)


def test_log_tick_labels_are_plain_text_with_the_same_ticks():
    """The study's log axes label their ticks as plain text (no mathtext to parse), with the
    ticks and values matplotlib's own formatter chooses."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from validate.plot_ticks import _plain_power, plain_log_ticks

    assert _plain_power(r"$\mathdefault{10^{-3}}$") == "10⁻³"
    assert _plain_power(r"$\mathdefault{2\times10^{-1}}$") == "2×10⁻¹"
    assert _plain_power(r"$\mathdefault{10^{12}}$") == "10¹²"
    assert _plain_power(r"$\mathdefault{1}$") == "1"
    assert _plain_power("text") == "text"
    fig = Figure()
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    ax.semilogy([1, 2], [1e-6, 1e-1])
    plain_log_ticks(ax, "y")
    fig.canvas.draw()
    labels = [t.get_text() for t in ax.get_yticklabels() if t.get_text()]
    assert "10⁻³" in labels and all("$" not in t for t in labels)
