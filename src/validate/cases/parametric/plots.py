"""Figures of the parametric study, one family per figure of the paper's Section 5.

Kawatani & Kim (2001) lost their figures' curves; these are the same plots drawn from our
sweep table (one row per simulation) and the runs' PSD files, so a reader of the paper can
put them side by side with its captions:

- Fig. 14: RMS of the dynamic wheel loads on the rigid surface against the bridge, per truck,
  every pair of a bridge run and its rigid twin and every wheel, with Pearson r; and the
  dominant frequencies of the wheel loads the same way (Section 5.1).
- Figs. 15-18 (7 DOF SCR, 7 DOF UER, 8 DOF SCR, 8 DOF UER): front- and rear-axle RMS against
  speed, left and right wheels, bridge and rigid surface; DIF of the external and internal
  girders against speed; one column per span (Section 5.2).
- Figs. 19-20: dominant frequency of the wheel loads against speed per truck, SCR and UER;
  Fig. 21: dominant frequency of the girders' midspan deflection against speed with each
  span's first two natural frequencies (Section 5.3).
- Figs. 22-23 (SCR, UER): histograms of the dominant frequencies of the wheel loads, of the
  bounce motion and of the girders (Section 5.4).
- Figs. 24-29: PSDs of the dynamic wheel load and of the girder deflection at 30, 50 and
  70 km/h for the 7-DOF truck on SCR and UER; the same for the 8-DOF truck (which the paper
  omits) as extra files (Section 5.4).

Lines are means over the roughness seeds and shaded bands the seed range (min to max), so a
trend is only read where it is wider than the band. matplotlib is imported inside
:func:`study_plots` (the app does not import it at start-up); figures are built on the Agg
canvas without pyplot, so no global figure state is left behind.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd

from validate.cases.parametric.plot_common import (  # noqa: F401 - re-exported for tests
    _GIRDER,
    _SIDE_COLOURS,
    _WHEEL,
    DOMFREQ_FIGURES,
    HIST_BIN_HZ,
    HIST_QUANTILE,
    HISTOGRAM_FIGURES,
    LABEL_COLUMNS,
    PSD_FMAX_HZ,
    ROAD_LABELS,
    SPEED_FIGURES,
    TRUCK_LABELS,
    _axle_sides,
    _bridge,
    _by_speed,
    _Canvas,
    _channels,
    _fig_title,
    _label,
    _line_band,
    _pairs,
    _roads,
    _scatter_pairs,
    _span_colour,
    _spans,
    _title,
    _trucks,
    _unique_value,
    _wheels,
)
from validate.cases.parametric.plot_psd import (  # noqa: F401 - re-exported for tests
    _cached_psds,
    _mean_psd,
    _psd_panel,
    fig24_29,
)


def fig14(cv: _Canvas, table) -> None:
    """Fig. 14: rigid surface vs bridge, RMS per truck and dominant frequency of the wheel
    loads (Section 5.1), every pair and wheel; r is Pearson's on the plotted (linear) values."""
    joined = _pairs(table)
    if joined.empty:
        return
    trucks = _trucks(joined)
    roads = _roads(joined)
    span_names = dict(_spans(table))
    joined = joined.assign(span_label=joined["span"].map(span_names))
    road_colours = dict(
        zip(roads, ("tab:blue", "tab:red", "tab:green", "tab:purple"), strict=False)
    )
    span_markers = dict(zip(span_names.values(), "os^D", strict=False))
    fig, axes = cv.subplots(1, len(trucks) + 1, 4.4, 3.9)  # square log-log panels
    letters = "abcdefgh"
    for ax, truck, letter in zip(axes[0], trucks, letters, strict=False):
        rows = joined[joined["vehicle"] == truck]
        wheels = _wheels(table[table["vehicle"] == truck])
        _scatter_pairs(
            ax,
            rows,
            wheels,
            "rms_kN",
            "road",
            road_colours,
            ROAD_LABELS,
            "span_label",
            span_markers,
        )
        _title(
            ax,
            f"({letter}) {_label(TRUCK_LABELS, truck)}: RMS of dynamic wheel load "
            f"({len(wheels)} wheels)",
        )
        ax.set_xlabel("RMS on rigid surface [kN]")
        ax.set_ylabel("RMS on bridge [kN]")
    ax = axes[0, len(trucks)]
    truck_colours = dict(zip(trucks, ("tab:green", "tab:purple", "tab:brown"), strict=False))
    road_markers = {_label(ROAD_LABELS, r): m for r, m in zip(roads, "os^D", strict=False)}
    joined = joined.assign(road_label=joined["road"].map(lambda r: _label(ROAD_LABELS, r)))
    _scatter_pairs(
        ax,
        joined,
        _wheels(table),
        "domfreq_hz",
        "vehicle",
        truck_colours,
        TRUCK_LABELS,
        "road_label",
        road_markers,
    )
    _title(ax, f"({letters[len(trucks)]}) dominant frequency of the wheel loads")
    ax.set_xlabel("dominant frequency on rigid surface [Hz]")
    ax.set_ylabel("dominant frequency on bridge [Hz]")
    n = len(joined)
    cv.save(
        fig,
        "fig14_rigid_vs_bridge.png",
        _fig_title(
            14,
            f"relationship between vehicle running on rigid surface and bridge (dynamic wheel "
            f"loads); {n} pairs of a bridge run and its rigid twin, every wheel; log axes",
        ),
    )


# --------------------------------------------------------------------------- Figs. 15-18


def _side_label(wheels, side, surface) -> str:
    return f"{side} ({'+'.join(wheels)}), {surface}"


def fig15_18(cv: _Canvas, table) -> None:
    """Figs. 15-18: RMS of the front and rear axles' wheel loads (left, right; bridge and
    rigid surface) and DIF of external and internal girders against speed, per truck and road
    (Section 5.2). A side of the 8-DOF rear tandem is the mean RMS of its two wheels [kN]."""
    spans = _spans(table)
    for truck in _trucks(table):
        for road in _roads(table):
            rows = table[(table["vehicle"] == truck) & (table["road"] == road)]
            if _bridge(rows).empty:
                continue
            groups = _axle_sides(_wheels(rows))
            fig, axes = cv.subplots(3, len(spans), 4.8, 2.9, sharex=True, sharey="row")
            for j, (span, span_label) in enumerate(spans):
                at_span = rows[rows["span"] == span]
                for i, axle in enumerate(("front", "rear")):
                    ax = axes[i, j]
                    for side in ("left", "right"):
                        wheels = groups.get((axle, side), [])
                        if not wheels:
                            continue
                        cols = [f"rms_kN.{w}" for w in wheels]
                        for surf, style, marker, spread in (
                            ("bridge", "-", "o", "band"),
                            ("rigid", "--", "x", "bars"),
                        ):
                            sel = at_span[at_span["surface"] == surf]
                            if sel.empty:
                                continue
                            _line_band(
                                ax,
                                sel["speed_kmh"],
                                sel[cols].mean(axis=1),
                                _side_label(wheels, side, surf),
                                _SIDE_COLOURS[side],
                                style,
                                marker,
                                spread,
                            )
                    _title(ax, f"({'ab'[i]}) {axle} axle, {span_label}")
                    if j == 0:
                        ax.set_ylabel("RMS of dynamic wheel load [kN]")
                ax = axes[2, j]
                sel = _bridge(at_span)
                for col, lab, colour in (
                    ("dif_external.mean", "external girders", "tab:purple"),
                    ("dif_internal.mean", "internal girders", "tab:green"),
                ):
                    if col in sel and sel[col].notna().any():
                        _line_band(ax, sel["speed_kmh"], sel[col], lab, colour)
                _title(ax, f"(c) DIF, {span_label}")
                if j == 0:
                    ax.set_ylabel("DIF of midspan deflection [-]")
                ax.set_xlabel("vehicle speed [km/h]")
            for ax in axes.flat:
                ax.grid(alpha=0.3)
                if ax.get_legend_handles_labels()[0]:
                    ax.legend(fontsize=6.5)
            tl, rl = _label(TRUCK_LABELS, truck), _label(ROAD_LABELS, road)
            n_seeds = rows["seed"].nunique()
            cv.save(
                fig,
                f"fig{SPEED_FIGURES.get((truck, road), 'XX')}_rms_dif_vs_speed_{truck}_{road}.png",
                _fig_title(
                    SPEED_FIGURES.get((truck, road)),
                    f"RMS and DIF variation according to vehicle speed ({tl}, {rl} "
                    f"profile); line = mean over {n_seeds} seeds, band (bridge) and bars "
                    f"(rigid surface) = seed range",
                ),
            )


# --------------------------------------------------------------------------- Figs. 19-21


def fig19_20(cv: _Canvas, table) -> None:
    """Figs. 19-20: dominant frequency of the wheel loads against speed [Hz], per truck, SCR
    and UER panels, bridge runs of both spans; the truck's bounce eigenfrequency marked
    (``vehicle_freq_hz.bounce``, the eigen-analysis of Table 2) (Section 5.3)."""
    bridge = _bridge(table)
    roads = _roads(bridge)
    for truck in _trucks(bridge):
        rows = bridge[bridge["vehicle"] == truck]
        groups = _axle_sides(_channels(rows, "domfreq_hz", _WHEEL))
        axles = {
            a: [w for (ax_, _), ws in groups.items() if ax_ == a for w in ws]
            for a in ("front", "rear")
        }
        fig, axes = cv.subplots(1, len(roads), 5.0, 3.8, sharey=True)
        f_bounce = _unique_value(rows, "vehicle_freq_hz.bounce")
        for ax, road, letter in zip(axes[0], roads, "abcd", strict=False):
            sel = rows[rows["road"] == road]
            for k, (axle, colour) in enumerate((("front", "tab:blue"), ("rear", "tab:red"))):
                wheels = axles[axle]
                if not wheels or sel.empty:
                    continue
                cols = [f"domfreq_hz.{w}" for w in wheels]
                v = np.repeat(sel["speed_kmh"].to_numpy(float), len(cols))
                f = sel[cols].to_numpy(float).ravel()
                offset = (k - 0.5) * 1.2  # side by side at each speed, so both axles show
                ax.scatter(v + offset, f, s=9, color=colour, alpha=0.45, lw=0)
                _line_band(ax, v, f, f"{axle} axle ({', '.join(wheels)})", colour)
            if np.isfinite(f_bounce):
                ax.axhline(
                    f_bounce,
                    color="k",
                    ls="--",
                    lw=1,
                    label=f"bounce eigenfrequency {f_bounce:.2f} Hz",
                )
            _title(ax, f"({letter}) {_label(ROAD_LABELS, road)} profile")
            ax.set_xlabel("vehicle speed [km/h]")
            ax.set_ylabel("dominant frequency of wheel load [Hz]")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, loc="best")
        cv.save(
            fig,
            f"fig{DOMFREQ_FIGURES.get(truck, 'XX')}_wheel_domfreq_vs_speed_{truck}.png",
            _fig_title(
                DOMFREQ_FIGURES.get(truck),
                f"dominant frequency variation of {_label(TRUCK_LABELS, truck)} "
                f"vehicle system according to vehicle speed (bridge runs, both "
                f"spans; points = every wheel and seed, band = range)",
            ),
        )


def fig21(cv: _Canvas, table) -> None:
    """Fig. 21: dominant frequency of the girders' midspan deflection against speed [Hz]
    (mean over a run's girders, then over seeds), per span and truck, SCR and UER panels;
    each span's f1 and f2 (``bridge_freq_hz.1``, ``.2``) as horizontal lines (Section 5.3)."""
    bridge = _bridge(table)
    girders = _channels(bridge, "domfreq_hz", _GIRDER)
    if bridge.empty or not girders:
        return
    roads, trucks, spans = _roads(bridge), _trucks(bridge), _spans(table)
    colours = _span_colour(table)
    styles = dict(zip(trucks, ("-", "--", ":", "-."), strict=False))
    fig, axes = cv.subplots(1, len(roads), 5.2, 4.2, sharey=True)
    for ax, road, letter in zip(axes[0], roads, "abcd", strict=False):
        for span, span_label in spans:
            at_span = bridge[(bridge["span"] == span) & (bridge["road"] == road)]
            cols = [f"domfreq_hz.{g}" for g in _channels(at_span, "domfreq_hz", _GIRDER)]
            for truck in trucks:
                sel = at_span[at_span["vehicle"] == truck]
                if sel.empty or not cols:
                    continue
                _line_band(
                    ax,
                    sel["speed_kmh"],
                    sel[cols].mean(axis=1),
                    f"{span_label}, {_label(TRUCK_LABELS, truck)}",
                    colours[span],
                    styles[truck],
                    "o" if styles[truck] == "-" else "s",
                )
            for k, ls in (("1", (0, (1, 1.5))), ("2", (0, (5, 2, 1, 2)))):
                f = _unique_value(bridge[bridge["span"] == span], f"bridge_freq_hz.{k}")
                if np.isfinite(f):
                    ax.axhline(
                        f, color=colours[span], ls=ls, lw=1, label=f"{span}: f{k} = {f:.2f} Hz"
                    )
        _title(ax, f"({letter}) {_label(ROAD_LABELS, road)} profile")
        ax.set_xlabel("vehicle speed [km/h]")
        ax.set_ylabel("dominant frequency of girder deflection [Hz]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6.5, loc="best")
    cv.save(
        fig,
        "fig21_girder_domfreq_vs_speed.png",
        _fig_title(
            21,
            "dominant frequency variation of bridges according to vehicle speed (mean over "
            "girders; line = mean, band = range over seeds)",
        ),
    )


# --------------------------------------------------------------------------- Figs. 22-23


def fig22_23(cv: _Canvas, table) -> None:
    """Figs. 22-23 (SCR, UER): histograms of the dominant frequencies [Hz] of the wheel loads
    (every wheel of every bridge run), of the bounce motion and of the girders' midspan
    deflection (every girder), per truck, stacked by span (Section 5.4)."""
    bridge = _bridge(table)
    trucks, spans = _trucks(bridge), _spans(table)
    colours = _span_colour(table)
    what = (("wheel loads", _WHEEL), ("bounce motion", None), ("girders", _GIRDER))
    for road in _roads(bridge):
        rows = bridge[bridge["road"] == road]
        values: dict[tuple[int, str, str], np.ndarray] = {}
        for truck in trucks:
            for span, _ in spans:
                sel = rows[(rows["vehicle"] == truck) & (rows["span"] == span)]
                for i, (_, pattern) in enumerate(what):
                    cols = (
                        ["domfreq_hz.bounce"]
                        if pattern is None
                        else [f"domfreq_hz.{c}" for c in _channels(sel, "domfreq_hz", pattern)]
                    )
                    v = sel.reindex(columns=cols).to_numpy(float).ravel()
                    values[i, truck, span] = v[np.isfinite(v)]
        pooled = np.concatenate([v for v in values.values()] + [np.zeros(0)])
        if pooled.size == 0:
            continue
        # the axis ends past 98 % of the values (a few axle-hop peaks would squeeze the rest
        # into a corner); the values beyond it are counted in each panel, not dropped silently
        top = min(PSD_FMAX_HZ, np.ceil(np.quantile(pooled, HIST_QUANTILE)) + 1.0)
        bins = np.arange(0.0, top + HIST_BIN_HZ / 2, HIST_BIN_HZ)
        fig, axes = cv.subplots(3, len(trucks), 5.0, 2.5, sharex=True)
        for j, truck in enumerate(trucks):
            f_bounce = _unique_value(rows[rows["vehicle"] == truck], "vehicle_freq_hz.bounce")
            for i, (name, _) in enumerate(what):
                ax = axes[i, j]
                data = [values[i, truck, s] for s, _ in spans]
                labels = [f"{lab}, n = {d.size}" for (_, lab), d in zip(spans, data, strict=True)]
                ax.hist(
                    data,
                    bins=bins,
                    stacked=True,
                    histtype="stepfilled",  # one polygon per span, not a patch per bar
                    label=labels,
                    alpha=0.75,
                    color=[colours[s] for s, _ in spans],
                )
                if np.isfinite(f_bounce):
                    ax.axvline(
                        f_bounce,
                        color="k",
                        ls="--",
                        lw=1,
                        label=f"bounce eigenfrequency {f_bounce:.2f} Hz",
                    )
                if name == "girders":
                    for s, _ in spans:
                        f1 = _unique_value(rows[rows["span"] == s], "bridge_freq_hz.1")
                        if np.isfinite(f1):
                            ax.axvline(
                                f1,
                                color=colours[s],
                                ls=":",
                                lw=1.6,
                                zorder=3,
                                label=f"{s}: f1 = {f1:.2f} Hz",
                            )
                _title(ax, f"({'abc'[i]}) {_label(TRUCK_LABELS, truck)}: {name}")
                beyond = np.concatenate([d[d > bins[-1]] for d in data])
                if beyond.size:
                    ax.text(
                        0.99,
                        0.03,
                        f"{beyond.size} more from {beyond.min():.1f} to "
                        f"{beyond.max():.1f} Hz (off axis)",
                        ha="right",
                        va="bottom",
                        fontsize=7,
                        transform=ax.transAxes,
                    )
                ax.set_xlim(0.0, bins[-1])
                ax.set_ylabel("count")
                ax.grid(alpha=0.3)
                ax.legend(fontsize=6.5)
            axes[-1, j].set_xlabel("dominant frequency [Hz]")
        rl = _label(ROAD_LABELS, road)
        cv.save(
            fig,
            f"fig{HISTOGRAM_FIGURES.get(road, 'XX')}_domfreq_histograms_{road}.png",
            _fig_title(
                HISTOGRAM_FIGURES.get(road),
                f"dominant frequency relations (vehicle running on {rl} profile); "
                f"bridge runs, {HIST_BIN_HZ:g} Hz bins",
            ),
        )


# --------------------------------------------------------------------------- Figs. 24-29


# ----------------------------------------------------------------------------- entry point

FAMILIES: tuple[Callable, ...] = (fig14, fig15_18, fig19_20, fig21, fig22_23)


#: The figures in two parts of about equal drawing time, which two processes can draw at once
#: (:func:`validate.cases.parametric.start_plots`): Figs. 14-23, and Figs. 24-29 (the PSDs).
PARTS = ("speed_and_frequency", "psd")


def study_plots(
    table: pd.DataFrame,
    psd_files: dict[str, Path],
    plot_dir: Path,
    parts: tuple[str, ...] = PARTS,
) -> list[Path]:
    """Draw every figure family (of the given ``parts``, :data:`PARTS`); return the PNG paths
    written.

    ``table``: one row per simulation with the study's label columns (``key``, ``speed_kmh``,
    ``seed``, ``vehicle``, ``road``, ``surface``, ``span``, ``run_m``) and metric columns
    (``rms_kN.<wheel>`` [kN], ``dif_external.mean`` [-], ``domfreq_hz.<channel>`` [Hz],
    ``bridge_freq_hz.<k>`` [Hz], ...). ``psd_files``: run key -> its ``psd.parquet``. A family
    without data (no rigid twins: no Fig. 14; no PSD files: no Figs. 24-29) is left out.
    """
    unknown = [p for p in parts if p not in PARTS]
    if unknown:
        raise ValueError(f"study_plots: unknown part(s) {unknown}, not in {PARTS}")
    missing = [c for c in LABEL_COLUMNS if c not in table.columns]
    if missing:
        raise ValueError(f"study_plots: the table lacks the label column(s) {missing}")
    cv = _Canvas(plot_dir)
    if "speed_and_frequency" in parts:
        for family in FAMILIES:
            family(cv, table)
    if "psd" in parts:
        fig24_29(cv, table, psd_files)
        _cached_psds.cache_clear()
    return cv.written
