"""Figs. 24-29 of the parametric study: PSDs of the dynamic wheel load and of the girder
deflection at 30, 50 and 70 km/h (validate.cases.parametric.plots). Log axes span the top
PSD_DECADES decades; the seeds' range is shaded; the road's band limit (speed x n_max of the
road preset) is marked, or named in the legend when it lies beyond the axis."""

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from validate.cases.parametric.plot_common import (
    PSD_FMAX_HZ,
    ROAD_LABELS,
    TRUCK_LABELS,
    Canvas,
    bridge_runs,
    fig_title,
    label,
    roads,
    span_colours,
    spans,
    title,
    trucks,
    unique_value,
)
from validate.outputs import read_psds
from validate.plot_ticks import plain_log_ticks
from validate.plots import PSD_DECADES
from vbisim.spectral import HOP_BAND_HZ

#: Speeds of the paper's PSD figures [km/h] and the figure number per road (7 DOF).
PSD_SPEEDS_KMH = (30.0, 50.0, 70.0)
PSD_FIGURES = {
    ("scr", 30.0): 24,
    ("uer", 30.0): 25,
    ("scr", 50.0): 26,
    ("uer", 50.0): 27,
    ("scr", 70.0): 28,
    ("uer", 70.0): 29,
}
#: The panels of a row: (what, channel prefix, y label, what the mean is over).
PANELS = (
    ("dynamic wheel load", "P_", "PSD of wheel load [kN²/Hz]", "wheels"),
    ("girder midspan deflection", "w_", "PSD of deflection [mm²/Hz]", "girders"),
)


def mean_psds(keys, psd_files, prefixes=("P_", "w_")) -> dict:
    """Per channel prefix: the mean PSD over its channels and the runs ``keys``, and the
    range over runs of each run's channel mean: (f [Hz], mean, lo, hi, n_channels, n_runs),
    or None without data. Curves on other frequency grids than the first run's are
    interpolated onto it."""
    per_run = {p: [] for p in prefixes}
    grid, n_ch = dict.fromkeys(prefixes), dict.fromkeys(prefixes, 0)
    for key in keys:
        path = psd_files.get(key)
        if path is None or not Path(path).exists():
            continue
        psds = read_psds(path)
        for prefix in prefixes:
            curves = [fp for n, fp in psds.items() if n.startswith(prefix)]
            if not curves:
                continue
            if grid[prefix] is None:
                grid[prefix] = curves[0][0][curves[0][0] <= PSD_FMAX_HZ]
            run = [_on_grid(f, p, grid[prefix]) for f, p in curves]
            n_ch[prefix] = max(n_ch[prefix], len(run))
            per_run[prefix].append(np.mean(run, axis=0))
    out = dict.fromkeys(prefixes)
    for prefix, runs in per_run.items():
        if runs:
            stack = np.array(runs)
            stats = (stack.mean(axis=0), stack.min(axis=0), stack.max(axis=0))
            out[prefix] = (grid[prefix], *stats, n_ch[prefix], len(runs))
    return out


def _on_grid(f: np.ndarray, p: np.ndarray, grid: np.ndarray) -> np.ndarray:
    if f.size >= grid.size and np.array_equal(f[: grid.size], grid):
        return p[: grid.size]
    return np.interp(grid, f, p)


def psd_panel(ax, curve, colour, ylabel, what: str, marks: Sequence[tuple[str, float, str]]):
    """One PSD: the mean and the seeds' range, the hop band, the ``marks`` (label, [Hz], line
    style) as vertical lines."""
    from matplotlib.ticker import NullLocator

    f, mean, lo, hi, n_ch, n_runs = curve
    ax.semilogy(f, mean, color=colour, lw=1.1, label=f"mean over {n_ch} {what}, {n_runs} seeds")
    plain_log_ticks(ax, "y")
    shade = {"color": colour, "alpha": 0.18, "lw": 0, "label": "range over seeds"}
    ax.fill_between(f, np.maximum(lo, 1e-300), hi, **shade)
    # the 0 Hz bin (what is left of the mean) does not set the scale
    top = np.nanmax(hi[f > 0]) if np.any(f > 0) else np.nanmax(hi)
    if np.isfinite(top) and top > 0:
        ax.set_ylim(top * 10.0**-PSD_DECADES, top * 2.0)
    hop = f"axle hop band {HOP_BAND_HZ[0]:g}-{HOP_BAND_HZ[1]:g} Hz"
    ax.axvspan(*HOP_BAND_HZ, color="grey", alpha=0.15, label=hop)
    for name, freq, style in marks:
        if not np.isfinite(freq):
            continue
        if freq <= PSD_FMAX_HZ:
            ax.axvline(freq, color="k", ls=style, lw=0.9, label=f"{name} {freq:.2f} Hz")
        else:  # named in the legend rather than stretching the axis
            ax.plot([], [], color="k", ls=style, lw=0.9, label=f"{name} {freq:.1f} Hz (off axis)")
    ax.set_xlim(0.0, PSD_FMAX_HZ)
    # decade grid only: the 50-odd minor ticks of six decades cost more to draw than the curves
    ax.yaxis.set_minor_locator(NullLocator())
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6.5, loc="upper right")


def road_band_limit_hz(road: str, speed_kmh: float) -> float:
    """The road preset ``road``'s highest frequency at ``speed_kmh`` [Hz] (NaN if unknown);
    see :func:`validate.plots.road_band_limit_hz`."""
    from validate.plots import road_band_limit_hz as band_limit
    from validate.presets import load_preset

    try:
        value = band_limit(load_preset("road", road), speed_kmh)
    except (FileNotFoundError, KeyError, ValueError):
        value = None
    return float("nan") if value is None else value


def _title_and_name(truck: str, road: str, speed: float) -> tuple[str, str]:
    tl, rl = label(TRUCK_LABELS, truck), label(ROAD_LABELS, road)
    number = PSD_FIGURES.get((road, speed)) if truck == "tno_7dof" else None
    means = "mean over wheels, over girders and over seeds"
    if number is None and (road, speed) in PSD_FIGURES:
        return (
            f"As Fig. {PSD_FIGURES[road, speed]} for the {tl} vehicle (omitted in the paper):"
            f" PSD curves, {rl} profile, v = {speed:g} km/h ({means})",
            f"fig24-29x_psd_{truck}_{road}_v{speed:g}.png",
        )
    caption = f"PSD curves; {tl} vehicle running on {rl} profile at v = {speed:g} km/h ({means})"
    stem = f"fig{number}" if number is not None else "fig24-29x"
    return fig_title(number, caption), f"{stem}_psd_{truck}_{road}_v{speed:g}.png"


def fig24_29(cv: Canvas, table, psd_files: Mapping[str, Path]) -> None:
    """Figs. 24-29: PSD of the dynamic wheel load [kN^2/Hz] (mean over the truck's wheels) and
    of the girders' midspan deflection [mm^2/Hz] (mean over the girders) at 30, 50, 70 km/h,
    mean over seeds, one row per span; the 7-DOF truck as the paper's figures, the 8-DOF one as
    extra files (Section 5.4: "those PSD curves for 8 DOF are omitted")."""
    bridge = bridge_runs(table)
    colours = span_colours(table)
    speeds = np.round(bridge["speed_kmh"].to_numpy(float), 6)
    for truck in trucks(bridge):
        of_truck = bridge[bridge["vehicle"] == truck]
        bounce = ("bounce eigenfreq.", unique_value(of_truck, "vehicle_freq_hz.bounce"), "--")
        hops = [
            (f"{axle} hop eigenfreq.", unique_value(of_truck, f"vehicle_freq_hz.{axle}_hop"), "-.")
            for axle in ("front", "rear")
        ]
        for road in roads(bridge):
            for speed in PSD_SPEEDS_KMH:
                at = (bridge["vehicle"] == truck) & (bridge["road"] == road) & (speeds == speed)
                sel = bridge[at]
                cells = []
                for span, span_label in spans(table):
                    psds = mean_psds(sel.loc[sel["span"] == span, "key"].tolist(), psd_files)
                    if any(c is not None for c in psds.values()):
                        cells.append((span, span_label, psds))
                if not cells:
                    continue
                band_limit = ("road band limit", road_band_limit_hz(road, speed), ":")
                fig, axes = cv.subplots(len(cells), 2, 5.2, 2.8, sharex=True)
                for i, (span, span_label, psds) in enumerate(cells):
                    f1 = unique_value(sel[sel["span"] == span], "bridge_freq_hz.1")
                    marks = ([bounce, *hops, band_limit], [bounce, ("bridge f1", f1, ":")])
                    for j, (what, prefix, ylabel, over) in enumerate(PANELS):
                        ax = axes[i, j]
                        title(ax, f"({'abcdefgh'[2 * i + j]}) {what}, {span_label}")
                        if psds[prefix] is None:
                            ax.text(0.5, 0.5, "no PSD data", ha="center", transform=ax.transAxes)
                        else:
                            psd_panel(ax, psds[prefix], colours[span], ylabel, over, marks[j])
                for ax in axes[-1]:
                    ax.set_xlabel("frequency [Hz]")
                caption, name = _title_and_name(truck, road, speed)
                cv.save(fig, name, caption)
