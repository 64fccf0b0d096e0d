"""Figures of the parametric study, one family per figure of the paper's Section 5.

Kawatani & Kim (2001) lost their figures' curves; these are the same plots drawn from our
sweep table (one row per simulation) and the runs' PSD files, each family under the paper's
caption: Fig. 14 (rigid surface against bridge, Section 5.1), Figs. 15-18 (RMS and DIF
against speed, Section 5.2), Figs. 19-21 (dominant frequencies against speed, Section 5.3),
Figs. 22-23 (their histograms) and Figs. 24-29 (PSDs, :mod:`.plot_psd`; the 8-DOF truck's,
which the paper omits, as extra files) (Section 5.4). Lines are means over the roughness
seeds and shaded bands the seed range (min to max), so a trend is only read where it is wider
than the band. Figures are built on the Agg canvas without pyplot: no global figure state.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from validate.cases.parametric.plot_common import (
    GIRDER,
    PSD_FMAX_HZ,
    ROAD_LABELS,
    TRUCK_LABELS,
    WHEEL,
    Canvas,
    bridge_runs,
    channels,
    fig_title,
    label,
    line_band,
    pairs,
    roads,
    span_colours,
    spans,
    title,
    trucks,
    unique_value,
    wheels,
)
from validate.plot_ticks import plain_log_ticks
from vbisim.signals import pearson

#: Label columns :func:`study_plots` needs in the table.
LABEL_COLUMNS = ("key", "speed_kmh", "seed", "vehicle", "road", "surface", "span", "run_m")
SPEED_FIGURES = {
    ("tno_7dof", "scr"): 15,
    ("tno_7dof", "uer"): 16,
    ("dump_8dof", "scr"): 17,
    ("dump_8dof", "uer"): 18,
}
DOMFREQ_FIGURES = {"tno_7dof": 19, "dump_8dof": 20}
HISTOGRAM_FIGURES = {"scr": 22, "uer": 23}
#: Width of the histogram bins of Figs. 22-23 [Hz].
HIST_BIN_HZ = 0.2
#: Share of the dominant frequencies inside the histograms' axis (the rest are counted).
HIST_QUANTILE = 0.98
_SIDE_COLOURS = {"left": "tab:blue", "right": "tab:red"}
_ROAD_COLOURS = ("tab:blue", "tab:red", "tab:green", "tab:purple")
_TRUCK_COLOURS = ("tab:green", "tab:purple", "tab:brown")
AXLES = ("front", "rear")


def _file_name(number, stem: str) -> str:
    return f"fig{'XX' if number is None else number}_{stem}.png"


def axle_sides(wheel_ids: Sequence[str]) -> dict[tuple[str, str], list[str]]:
    """``{(axle, side): wheels}``: axle ``front``/``rear`` from the first letter, side from the
    last (the 8-DOF rear tandem's RFL and RRL are both rear-left)."""
    groups: dict[tuple[str, str], list[str]] = {}
    for w in wheel_ids:
        key = ("front" if w[0] == "F" else "rear", "left" if w[-1] == "L" else "right")
        groups.setdefault(key, []).append(w)
    return groups


def _pearson_text(x, y) -> str:
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 2:
        return "r = n/a"
    return f"r = {pearson(x[ok], y[ok]):.3f}, n = {int(ok.sum())}"


def _scatter_pairs(ax, joined, channel_ids, prefix, colour_by, marker_by):
    """Rigid (x) against bridge (y) values of ``prefix.<channel>`` for every pair and channel;
    ``colour_by`` / ``marker_by``: (column, {value: colour or marker}), with the colour
    groups' labels as third entry; each colour group's Pearson r in the legend."""
    colour_key, colours, labels = colour_by
    marker_key, markers = marker_by

    def values(rows, side):  # channel after channel, NaN for a channel the table lacks
        cols = [f"{prefix}.{c}_{side}" for c in channel_ids]
        return rows.reindex(columns=cols).to_numpy(float).ravel(order="F")

    all_x, all_y = [], []
    for group, colour in colours.items():
        gx, gy = [], []
        for mval, marker in markers.items():
            sel = joined[(joined[colour_key] == group) & (joined[marker_key] == mval)]
            x, y = values(sel, "r"), values(sel, "b")
            ax.scatter(x, y, s=12, marker=marker, facecolors="none", edgecolors=colour, lw=0.8)
            gx.append(x)
            gy.append(y)
        gx, gy = np.concatenate(gx), np.concatenate(gy)
        all_x.append(gx)
        all_y.append(gy)
        ax.scatter([], [], s=12, color=colour, label=f"{labels[group]}: {_pearson_text(gx, gy)}")
    x, y = np.concatenate(all_x), np.concatenate(all_y)
    ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    if not ok.any():
        ax.text(0.5, 0.5, "no paired data", ha="center", transform=ax.transAxes)
        return
    lo, hi = np.min(np.r_[x[ok], y[ok]]) / 1.3, np.max(np.r_[x[ok], y[ok]]) * 1.3
    ax.plot([lo, hi], [lo, hi], "k-", lw=0.8, label=f"1:1 (all: {_pearson_text(x, y)})")
    for mval, marker in markers.items():
        ax.scatter([], [], s=12, marker=marker, facecolors="none", edgecolors="grey", label=mval)
    ax.set_xscale("log")
    ax.set_yscale("log")
    plain_log_ticks(ax)
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="upper left")


def fig14(cv: Canvas, table) -> None:
    """Fig. 14: rigid surface vs bridge, RMS per truck and dominant frequency of the wheel
    loads (Section 5.1), every pair and wheel; r is Pearson's on the plotted (linear) values."""
    joined = pairs(table)
    if joined.empty:
        return
    truck_ids, road_ids = trucks(joined), roads(joined)
    span_names = dict(spans(table))
    joined = joined.assign(
        span_label=joined["span"].map(span_names),
        road_label=joined["road"].map(lambda r: label(ROAD_LABELS, r)),
    )
    road_colours = dict(zip(road_ids, _ROAD_COLOURS, strict=False))
    span_markers = dict(zip(span_names.values(), "os^D", strict=False))
    fig, axes = cv.subplots(1, len(truck_ids) + 1, 4.4, 3.9)  # square log-log panels
    letters = "abcdefgh"
    for ax, truck, letter in zip(axes[0], truck_ids, letters, strict=False):
        truck_wheels = wheels(table[table["vehicle"] == truck])
        rows = joined[joined["vehicle"] == truck]
        by_road = ("road", road_colours, ROAD_LABELS)
        _scatter_pairs(ax, rows, truck_wheels, "rms_kN", by_road, ("span_label", span_markers))
        what = f"RMS of dynamic wheel load ({len(truck_wheels)} wheels)"
        title(ax, f"({letter}) {label(TRUCK_LABELS, truck)}: {what}")
        ax.set_xlabel("RMS on rigid surface [kN]")
        ax.set_ylabel("RMS on bridge [kN]")
    ax = axes[0, len(truck_ids)]
    by_truck = ("vehicle", dict(zip(truck_ids, _TRUCK_COLOURS, strict=False)))
    road_markers = {label(ROAD_LABELS, r): m for r, m in zip(road_ids, "os^D", strict=False)}
    by_road = ("road_label", road_markers)
    _scatter_pairs(ax, joined, wheels(table), "domfreq_hz", (*by_truck, TRUCK_LABELS), by_road)
    title(ax, f"({letters[len(truck_ids)]}) dominant frequency of the wheel loads")
    ax.set_xlabel("dominant frequency on rigid surface [Hz]")
    ax.set_ylabel("dominant frequency on bridge [Hz]")
    caption = (
        "relationship between vehicle running on rigid surface and bridge (dynamic wheel "
        f"loads); {len(joined)} pairs of a bridge run and its rigid twin, every wheel; log axes"
    )
    cv.save(fig, "fig14_rigid_vs_bridge.png", fig_title(14, caption))


def _axle_panel(ax, at_span, groups, axle: str) -> None:
    """RMS [kN] against speed of the left and right wheels of ``axle``, bridge and rigid."""
    for side in ("left", "right"):
        side_wheels = groups.get((axle, side), [])
        if not side_wheels:
            continue
        cols = [f"rms_kN.{w}" for w in side_wheels]
        for surf, *look in (("bridge", "-", "o", "band"), ("rigid", "--", "x", "bars")):
            sel = at_span[at_span["surface"] == surf]
            if sel.empty:
                continue
            name = f"{side} ({'+'.join(side_wheels)}), {surf}"
            rms = sel[cols].mean(axis=1)
            line_band(ax, sel["speed_kmh"], rms, name, _SIDE_COLOURS[side], *look)


def fig15_18(cv: Canvas, table) -> None:
    """Figs. 15-18: RMS of the front and rear axles' wheel loads (left, right; bridge and
    rigid surface) and DIF of external and internal girders against speed, per truck and road
    (Section 5.2). A side of the 8-DOF rear tandem is the mean RMS of its two wheels [kN]."""
    span_list = spans(table)
    for truck in trucks(table):
        for road in roads(table):
            rows = table[(table["vehicle"] == truck) & (table["road"] == road)]
            if bridge_runs(rows).empty:
                continue
            groups = axle_sides(wheels(rows))
            fig, axes = cv.subplots(3, len(span_list), 4.8, 2.9, sharex=True, sharey="row")
            for j, (span, span_label) in enumerate(span_list):
                at_span = rows[rows["span"] == span]
                for i, axle in enumerate(("front", "rear")):
                    _axle_panel(axes[i, j], at_span, groups, axle)
                    title(axes[i, j], f"({'ab'[i]}) {axle} axle, {span_label}")
                ax, sel = axes[2, j], bridge_runs(at_span)
                for col, name, colour in (
                    ("dif_external.mean", "external girders", "tab:purple"),
                    ("dif_internal.mean", "internal girders", "tab:green"),
                ):
                    if col in sel and sel[col].notna().any():
                        line_band(ax, sel["speed_kmh"], sel[col], name, colour)
                title(ax, f"(c) DIF, {span_label}")
                ax.set_xlabel("vehicle speed [km/h]")
            axes[0, 0].set_ylabel("RMS of dynamic wheel load [kN]")
            axes[1, 0].set_ylabel("RMS of dynamic wheel load [kN]")
            axes[2, 0].set_ylabel("DIF of midspan deflection [-]")
            for ax in axes.flat:
                ax.grid(alpha=0.3)
                if ax.get_legend_handles_labels()[0]:
                    ax.legend(fontsize=6.5)
            number = SPEED_FIGURES.get((truck, road))
            caption = (
                f"RMS and DIF variation according to vehicle speed ({label(TRUCK_LABELS, truck)},"
                f" {label(ROAD_LABELS, road)} profile); line = mean over"
                f" {rows['seed'].nunique()} seeds, band (bridge) and bars (rigid surface) = seed"
                " range"
            )
            name = _file_name(number, f"rms_dif_vs_speed_{truck}_{road}")
            cv.save(fig, name, fig_title(number, caption))


def _mark(line, f: float, text: str, **style) -> None:
    """``line`` (``ax.axhline`` or ``ax.axvline``) at frequency ``f`` [Hz] labelled
    ``<text> <f> Hz``; none for NaN."""
    if np.isfinite(f):
        line(f, label=f"{text} {f:.2f} Hz", **style)


def fig19_20(cv: Canvas, table) -> None:
    """Figs. 19-20: dominant frequency of the wheel loads against speed [Hz], per truck, SCR
    and UER panels, bridge runs of both spans; the truck's bounce eigenfrequency marked
    (``vehicle_freq_hz.bounce``, the eigen-analysis of Table 2) (Section 5.3)."""
    bridge = bridge_runs(table)
    road_ids = roads(bridge)
    for truck in trucks(bridge):
        rows = bridge[bridge["vehicle"] == truck]
        groups = axle_sides(channels(rows, "domfreq_hz", WHEEL))
        axles = {a: [w for (b, _), ws in groups.items() if b == a for w in ws] for a in AXLES}
        fig, axes = cv.subplots(1, len(road_ids), 5.0, 3.8, sharey=True)
        f_bounce = unique_value(rows, "vehicle_freq_hz.bounce")
        for ax, road, letter in zip(axes[0], road_ids, "abcd", strict=False):
            sel = rows[rows["road"] == road]
            for k, (axle, colour) in enumerate((("front", "tab:blue"), ("rear", "tab:red"))):
                if not axles[axle] or sel.empty:
                    continue
                cols = [f"domfreq_hz.{w}" for w in axles[axle]]
                v = np.repeat(sel["speed_kmh"].to_numpy(float), len(cols))
                f = sel[cols].to_numpy(float).ravel()
                offset = (k - 0.5) * 1.2  # side by side at each speed, so both axles show
                ax.scatter(v + offset, f, s=9, color=colour, alpha=0.45, lw=0)
                line_band(ax, v, f, f"{axle} axle ({', '.join(axles[axle])})", colour)
            _mark(ax.axhline, f_bounce, "bounce eigenfrequency", color="k", ls="--", lw=1)
            title(ax, f"({letter}) {label(ROAD_LABELS, road)} profile")
            ax.set_xlabel("vehicle speed [km/h]")
            ax.set_ylabel("dominant frequency of wheel load [Hz]")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, loc="best")
        number = DOMFREQ_FIGURES.get(truck)
        caption = (
            f"dominant frequency variation of {label(TRUCK_LABELS, truck)} vehicle system"
            " according to vehicle speed (bridge runs, both spans; points = every wheel and"
            " seed, band = range)"
        )
        name = _file_name(number, f"wheel_domfreq_vs_speed_{truck}")
        cv.save(fig, name, fig_title(number, caption))


def fig21(cv: Canvas, table) -> None:
    """Fig. 21: dominant frequency of the girders' midspan deflection against speed [Hz]
    (mean over a run's girders, then over seeds), per span and truck, SCR and UER panels;
    each span's f1 and f2 (``bridge_freq_hz.1``, ``.2``) as horizontal lines (Section 5.3)."""
    bridge = bridge_runs(table)
    if bridge.empty or not channels(bridge, "domfreq_hz", GIRDER):
        return
    truck_ids, colours = trucks(bridge), span_colours(table)
    styles = dict(zip(truck_ids, ("-", "--", ":", "-."), strict=False))
    road_ids = roads(bridge)
    fig, axes = cv.subplots(1, len(road_ids), 5.2, 4.2, sharey=True)
    for ax, road, letter in zip(axes[0], road_ids, "abcd", strict=False):
        for span, span_label in spans(table):
            at_span = bridge[(bridge["span"] == span) & (bridge["road"] == road)]
            cols = [f"domfreq_hz.{g}" for g in channels(at_span, "domfreq_hz", GIRDER)]
            for truck in truck_ids:
                sel = at_span[at_span["vehicle"] == truck]
                if sel.empty or not cols:
                    continue
                name = f"{span_label}, {label(TRUCK_LABELS, truck)}"
                look = (colours[span], styles[truck], "o" if styles[truck] == "-" else "s")
                line_band(ax, sel["speed_kmh"], sel[cols].mean(axis=1), name, *look)
            for k, ls in (("1", (0, (1, 1.5))), ("2", (0, (5, 2, 1, 2)))):
                f = unique_value(bridge[bridge["span"] == span], f"bridge_freq_hz.{k}")
                _mark(ax.axhline, f, f"{span}: f{k} =", color=colours[span], ls=ls, lw=1)
        title(ax, f"({letter}) {label(ROAD_LABELS, road)} profile")
        ax.set_xlabel("vehicle speed [km/h]")
        ax.set_ylabel("dominant frequency of girder deflection [Hz]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6.5, loc="best")
    caption = (
        "dominant frequency variation of bridges according to vehicle speed (mean over "
        "girders; line = mean, band = range over seeds)"
    )
    cv.save(fig, "fig21_girder_domfreq_vs_speed.png", fig_title(21, caption))


#: The histograms' rows: what, and the pattern of its channels (None: the bounce motion).
_HISTOGRAMS = (("wheel loads", WHEEL), ("bounce motion", None), ("girders", GIRDER))


def _histogram_values(rows, truck_ids, span_list) -> dict[tuple[int, str, str], np.ndarray]:
    values = {}
    for truck in truck_ids:
        for span, _ in span_list:
            sel = rows[(rows["vehicle"] == truck) & (rows["span"] == span)]
            for i, (_, pattern) in enumerate(_HISTOGRAMS):
                if pattern is None:
                    cols = ["domfreq_hz.bounce"]
                else:
                    cols = [f"domfreq_hz.{c}" for c in channels(sel, "domfreq_hz", pattern)]
                v = sel.reindex(columns=cols).to_numpy(float).ravel()
                values[i, truck, span] = v[np.isfinite(v)]
    return values


def fig22_23(cv: Canvas, table) -> None:
    """Figs. 22-23 (SCR, UER): histograms of the dominant frequencies [Hz] of the wheel loads
    (every wheel of every bridge run), of the bounce motion and of the girders' midspan
    deflection (every girder), per truck, stacked by span (Section 5.4)."""
    bridge = bridge_runs(table)
    truck_ids, span_list, colours = trucks(bridge), spans(table), span_colours(table)
    for road in roads(bridge):
        rows = bridge[bridge["road"] == road]
        values = _histogram_values(rows, truck_ids, span_list)
        pooled = np.concatenate([*values.values(), np.zeros(0)])
        if pooled.size == 0:
            continue
        # the axis ends past 98 % of the values (a few axle-hop peaks would squeeze the rest
        # into a corner); the values beyond it are counted in each panel, not dropped silently
        top = min(PSD_FMAX_HZ, np.ceil(np.quantile(pooled, HIST_QUANTILE)) + 1.0)
        bins = np.arange(0.0, top + HIST_BIN_HZ / 2, HIST_BIN_HZ)
        fig, axes = cv.subplots(3, len(truck_ids), 5.0, 2.5, sharex=True)
        for j, truck in enumerate(truck_ids):
            f_bounce = unique_value(rows[rows["vehicle"] == truck], "vehicle_freq_hz.bounce")
            for i, (what, _) in enumerate(_HISTOGRAMS):
                ax = axes[i, j]
                data = [values[i, truck, s] for s, _ in span_list]
                labels = [
                    f"{name}, n = {d.size}" for (_, name), d in zip(span_list, data, strict=True)
                ]
                look = {"label": labels, "alpha": 0.75, "color": [colours[s] for s, _ in span_list]}
                # stepfilled: one polygon per span, not a patch per bar
                ax.hist(data, bins=bins, stacked=True, histtype="stepfilled", **look)
                _mark(ax.axvline, f_bounce, "bounce eigenfrequency", color="k", ls="--", lw=1)
                if what == "girders":
                    for s, _ in span_list:
                        f1 = unique_value(rows[rows["span"] == s], "bridge_freq_hz.1")
                        style = {"color": colours[s], "ls": ":", "lw": 1.6, "zorder": 3}
                        _mark(ax.axvline, f1, f"{s}: f1 =", **style)
                title(ax, f"({'abc'[i]}) {label(TRUCK_LABELS, truck)}: {what}")
                beyond = np.concatenate([d[d > bins[-1]] for d in data])
                if beyond.size:
                    text = f"{beyond.size} more from {beyond.min():.1f} to {beyond.max():.1f} Hz"
                    where = {"transform": ax.transAxes, "fontsize": 7}
                    ax.text(0.99, 0.03, text + " (off axis)", ha="right", va="bottom", **where)
                ax.set_xlim(0.0, bins[-1])
                ax.set_ylabel("count")
                ax.grid(alpha=0.3)
                ax.legend(fontsize=6.5)
            axes[-1, j].set_xlabel("dominant frequency [Hz]")
        number = HISTOGRAM_FIGURES.get(road)
        caption = (
            f"dominant frequency relations (vehicle running on {label(ROAD_LABELS, road)}"
            f" profile); bridge runs, {HIST_BIN_HZ:g} Hz bins"
        )
        cv.save(fig, _file_name(number, f"domfreq_histograms_{road}"), fig_title(number, caption))


FAMILIES = (fig14, fig15_18, fig19_20, fig21, fig22_23)
#: The figures in two parts of about equal drawing time, which two processes can draw at once
#: (:class:`validate.cases.parametric.FigurePool`): Figs. 14-23, and Figs. 24-29 (the PSDs).
PARTS = ("speed_and_frequency", "psd")


def study_plots(
    table: pd.DataFrame, psd_files: dict[str, Path], plot_dir: Path, parts: tuple[str, ...] = PARTS
) -> list[Path]:
    """Draw every figure family (of the given ``parts``, :data:`PARTS`); return the PNG paths
    written.

    ``table``: one row per simulation with the study's label columns (:data:`LABEL_COLUMNS`)
    and metric columns (``rms_kN.<wheel>`` [kN], ``dif_external.mean`` [-],
    ``domfreq_hz.<channel>`` [Hz], ``bridge_freq_hz.<k>`` [Hz], ...). ``psd_files``: run key ->
    its ``psd.parquet``. A family without data (no rigid twins: no Fig. 14; no PSD files: no
    Figs. 24-29) is left out.
    """
    from validate.cases.parametric.plot_psd import fig24_29

    unknown = [p for p in parts if p not in PARTS]
    if unknown:
        raise ValueError(f"study_plots: unknown part(s) {unknown}, not in {PARTS}")
    missing = [c for c in LABEL_COLUMNS if c not in table.columns]
    if missing:
        raise ValueError(f"study_plots: the table lacks the label column(s) {missing}")
    cv = Canvas(plot_dir)
    if "speed_and_frequency" in parts:
        for family in FAMILIES:
            family(cv, table)
    if "psd" in parts:
        fig24_29(cv, table, psd_files)
    return cv.written
