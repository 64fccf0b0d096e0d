"""Figs. 24-29 of the parametric study: PSDs of the dynamic wheel load and of the girder
deflection at 30, 50 and 70 km/h (validate.cases.parametric.plots). Log axes span the top
PSD_DECADES decades; the seeds' range is shaded; the road's band limit (speed x n_max of the
road preset) is marked, or named in the legend when it lies beyond the axis."""

from collections.abc import Mapping, Sequence
from functools import lru_cache
from pathlib import Path

import numpy as np

from validate.cases.parametric.plot_common import (  # noqa: F401 - shared names
    PSD_DECADES,
    PSD_FIGURES,
    PSD_FMAX_HZ,
    PSD_SPEEDS_KMH,
    ROAD_LABELS,
    TRUCK_LABELS,
    _bridge,
    _Canvas,
    _fig_title,
    _label,
    _roads,
    _span_colour,
    _spans,
    _title,
    _trucks,
    _unique_value,
    plain_log_ticks,
)
from validate.outputs import read_psds
from vbisim.spectral import HOP_BAND_HZ


@lru_cache(maxsize=512)
def _cached_psds(path: str):
    return read_psds(path)


def _mean_psd(keys, psd_files, prefix: str):
    """Mean PSD over channels ``<prefix>*`` and runs, and the range over runs of each run's
    channel mean: (f [Hz], mean, lo, hi, n_channels, n_runs), or None without data.
    Curves on other frequency grids than the first run's are interpolated onto it."""
    per_run, grid, n_ch = [], None, 0
    for key in keys:
        path = psd_files.get(key)
        if path is None or not Path(path).exists():
            continue
        curves = {n: fp for n, fp in _cached_psds(str(path)).items() if n.startswith(prefix)}
        if not curves:
            continue
        if grid is None:
            f0 = next(iter(curves.values()))[0]
            grid = f0[f0 <= PSD_FMAX_HZ]
        run = [
            p[: grid.size]
            if f.size >= grid.size and np.array_equal(f[: grid.size], grid)
            else np.interp(grid, f, p)
            for f, p in curves.values()
        ]
        n_ch = max(n_ch, len(run))
        per_run.append(np.mean(run, axis=0))
    if not per_run:
        return None
    stack = np.array(per_run)
    return grid, stack.mean(axis=0), stack.min(axis=0), stack.max(axis=0), n_ch, len(per_run)


def _psd_panel(ax, curve, colour, ylabel, what: str, marks: Sequence[tuple[str, float, str]]):
    from matplotlib.ticker import NullLocator

    f, mean, lo, hi, n_ch, n_runs = curve
    ax.semilogy(f, mean, color=colour, lw=1.1, label=f"mean over {n_ch} {what}, {n_runs} seeds")
    plain_log_ticks(ax, "y")
    ax.fill_between(
        f, np.maximum(lo, 1e-300), hi, color=colour, alpha=0.18, lw=0, label="range over seeds"
    )
    # the 0 Hz bin (what is left of the mean) does not set the scale
    top = np.nanmax(hi[f > 0]) if np.any(f > 0) else np.nanmax(hi)
    if np.isfinite(top) and top > 0:
        ax.set_ylim(top * 10.0**-PSD_DECADES, top * 2.0)
    ax.axvspan(
        *HOP_BAND_HZ,
        color="grey",
        alpha=0.15,
        label=f"axle hop band {HOP_BAND_HZ[0]:g}-{HOP_BAND_HZ[1]:g} Hz",
    )
    for label, freq, style in marks:
        if not np.isfinite(freq):
            continue
        if freq <= PSD_FMAX_HZ:
            ax.axvline(freq, color="k", ls=style, lw=0.9, label=f"{label} {freq:.2f} Hz")
        else:  # named in the legend rather than stretching the axis
            ax.plot([], [], color="k", ls=style, lw=0.9, label=f"{label} {freq:.1f} Hz (off axis)")
    ax.set_xlim(0.0, PSD_FMAX_HZ)
    # decade grid only: the 50-odd minor ticks of six decades cost more to draw than the curves
    ax.yaxis.set_minor_locator(NullLocator())
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6.5, loc="upper right")


@lru_cache(maxsize=16)
def _road_preset(road: str) -> dict | None:
    """The road preset ``road`` (None when it is not a preset)."""
    from validate.presets import load_preset

    try:
        return dict(load_preset("road", road))
    except (FileNotFoundError, KeyError, ValueError):
        return None


def road_band_limit_hz(road: str, speed_kmh: float) -> float:
    """The road preset's highest frequency at ``speed_kmh`` [Hz] (NaN if unknown); see
    :func:`validate.plots.road_band_limit_hz`."""
    from validate.plots import road_band_limit_hz as band_limit

    value = band_limit(_road_preset(road), speed_kmh)
    return float("nan") if value is None else value


def fig24_29(cv: _Canvas, table, psd_files: Mapping[str, Path]) -> None:
    """Figs. 24-29: PSD of the dynamic wheel load [kN^2/Hz] (mean over the truck's wheels) and
    of the girders' midspan deflection [mm^2/Hz] (mean over the girders) at 30, 50, 70 km/h,
    mean over seeds, one row per span; the 7-DOF truck as the paper's figures, the 8-DOF one as
    extra files (Section 5.4: "those PSD curves for 8 DOF are omitted")."""
    bridge = _bridge(table)
    spans = _spans(table)
    colours = _span_colour(table)
    speeds = np.round(bridge["speed_kmh"].to_numpy(float), 6)
    for truck in _trucks(bridge):
        tl = _label(TRUCK_LABELS, truck)
        of_truck = bridge[bridge["vehicle"] == truck]
        f_bounce = _unique_value(of_truck, "vehicle_freq_hz.bounce")
        hops = [
            (f"{axle} hop eigenfreq.", _unique_value(of_truck, f"vehicle_freq_hz.{axle}_hop"), "-.")
            for axle in ("front", "rear")
        ]
        for road in _roads(bridge):
            for speed in PSD_SPEEDS_KMH:
                sel = bridge[
                    (bridge["vehicle"] == truck) & (bridge["road"] == road) & (speeds == speed)
                ]
                cells = []
                for span, span_label in spans:
                    keys = sel.loc[sel["span"] == span, "key"].tolist()
                    cells.append(
                        (
                            span,
                            span_label,
                            _mean_psd(keys, psd_files, "P_"),
                            _mean_psd(keys, psd_files, "w_"),
                        )
                    )
                cells = [c for c in cells if c[2] is not None or c[3] is not None]
                if not cells:
                    continue
                fig, axes = cv.subplots(len(cells), 2, 5.2, 2.8, reuse=True, sharex=True)
                for i, (span, span_label, wheel, girder) in enumerate(cells):
                    f1 = _unique_value(sel[sel["span"] == span], "bridge_freq_hz.1")
                    for j, (curve, ylabel, what, marks) in enumerate(
                        (
                            (
                                wheel,
                                "PSD of wheel load [kN²/Hz]",
                                "wheels",
                                [
                                    ("bounce eigenfreq.", f_bounce, "--"),
                                    *hops,
                                    ("road band limit", road_band_limit_hz(road, speed), ":"),
                                ],
                            ),
                            (
                                girder,
                                "PSD of deflection [mm²/Hz]",
                                "girders",
                                [("bounce eigenfreq.", f_bounce, "--"), ("bridge f1", f1, ":")],
                            ),
                        )
                    ):
                        ax = axes[i, j]
                        what_long = ("dynamic wheel load", "girder midspan deflection")[j]
                        _title(ax, f"({'abcdefgh'[2 * i + j]}) {what_long}, {span_label}")
                        if curve is None:
                            ax.text(0.5, 0.5, "no PSD data", ha="center", transform=ax.transAxes)
                            continue
                        _psd_panel(ax, curve, colours[span], ylabel, what, marks)
                for ax in axes[-1]:
                    ax.set_xlabel("frequency [Hz]")
                number = PSD_FIGURES.get((road, speed)) if truck == "tno_7dof" else None
                rl = _label(ROAD_LABELS, road)
                means = "mean over wheels, over girders and over seeds"
                if number is None and (road, speed) in PSD_FIGURES:
                    title = (
                        f"As Fig. {PSD_FIGURES[road, speed]} for the {tl} vehicle (omitted in the "
                        f"paper): PSD curves, {rl} profile, v = {speed:g} km/h ({means})"
                    )
                else:
                    title = _fig_title(
                        number,
                        f"PSD curves; {tl} vehicle running on {rl} profile at v = {speed:g} "
                        f"km/h ({means})",
                    )
                name = (
                    f"fig{number}_psd_{truck}_{road}_v{speed:g}.png"
                    if number is not None
                    else f"fig24-29x_psd_{truck}_{road}_v{speed:g}.png"
                )
                cv.save(fig, name, title)
