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

import re
import textwrap
from collections.abc import Callable, Mapping, Sequence
from functools import lru_cache
from pathlib import Path

import numpy as np
import pandas as pd

from vbisim.signals import pearson
from vbisim.spectral import HOP_BAND_HZ, read_psds

#: Label columns :func:`study_plots` needs in the table.
LABEL_COLUMNS = ("key", "speed_kmh", "seed", "vehicle", "road", "surface", "span", "run_m")
#: Keys of a row that pair a bridge run with its rigid-surface twin (same road realisation).
PAIR_KEYS = ("vehicle", "road", "span", "speed_kmh", "seed")
#: Upper frequency of the PSD plots [Hz] (the paper's Figs. 24-29 show 0-25 Hz).
PSD_FMAX_HZ = 25.0
#: Decades of a PSD shown below its highest plotted value.
PSD_DECADES = 6.0
#: Speeds of the paper's PSD figures [km/h] and the figure numbers per road for the 7 DOF.
PSD_SPEEDS_KMH = (30.0, 50.0, 70.0)
PSD_FIGURES = {
    ("scr", 30.0): 24,
    ("uer", 30.0): 25,
    ("scr", 50.0): 26,
    ("uer", 50.0): 27,
    ("scr", 70.0): 28,
    ("uer", 70.0): 29,
}
SPEED_FIGURES = {
    ("tno_7dof", "scr"): 15,
    ("tno_7dof", "uer"): 16,
    ("dump_8dof", "scr"): 17,
    ("dump_8dof", "uer"): 18,
}
DOMFREQ_FIGURES = {"tno_7dof": 19, "dump_8dof": 20}
HISTOGRAM_FIGURES = {"scr": 22, "uer": 23}
TRUCK_LABELS = {"tno_7dof": "7 DOF", "dump_8dof": "8 DOF"}
ROAD_LABELS = {"scr": "SCR", "uer": "UER"}
DPI = 110
#: Width of the histogram bins of Figs. 22-23 [Hz].
HIST_BIN_HZ = 0.2
#: Share of the dominant frequencies inside the histograms' axis (the rest are counted).
HIST_QUANTILE = 0.98

_WHEEL = re.compile(r"^[FR][FR]?[LR]$")  # FL FR RL RR (7 DOF); RFL RFR RRL RRR (8 DOF)
_GIRDER = re.compile(r"^G(\d+)$")
_SPAN_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:purple")
_SIDE_COLOURS = {"left": "tab:blue", "right": "tab:red"}


# ----------------------------------------------------------------------------- table helpers


def _label(mapping: Mapping, name) -> str:
    return mapping.get(name, str(name))


def _ordered(values, known: Sequence) -> list:
    present = list(dict.fromkeys(values))
    return [v for v in known if v in present] + sorted(v for v in present if v not in known)


def _trucks(table) -> list[str]:
    return _ordered(table["vehicle"], tuple(TRUCK_LABELS))


def _roads(table) -> list[str]:
    return _ordered(table["road"], tuple(ROAD_LABELS))


def _spans(table) -> list[tuple[str, str]]:
    """``[(span, label)]`` from the shortest running distance up ("short span pc_18m (18.8 m)")."""
    lengths = table.groupby("span")["run_m"].median().sort_values()
    names = {1: [""], 2: ["short", "medium"]}.get(len(lengths), [""] * len(lengths))
    return [
        (span, f"{kind + ' span ' if kind else ''}{span} ({length:.1f} m)")
        for (span, length), kind in zip(lengths.items(), names, strict=True)
    ]


def _span_colour(table) -> dict[str, str]:
    return {s: _SPAN_COLOURS[i % len(_SPAN_COLOURS)] for i, (s, _) in enumerate(_spans(table))}


def _channels(rows: pd.DataFrame, prefix: str, pattern: re.Pattern) -> list[str]:
    """Channel names ``<name>`` of the ``prefix.<name>`` columns with data in ``rows``."""
    names = []
    for col in rows.columns:
        if col.startswith(prefix + "."):
            name = col.split(".", 1)[1]
            if pattern.match(name) and rows[col].notna().any():
                names.append(name)
    if pattern is _GIRDER:
        return sorted(names, key=lambda n: int(_GIRDER.match(n).group(1)))
    return names


def _wheels(rows) -> list[str]:
    return _channels(rows, "rms_kN", _WHEEL)


def _girders(rows) -> list[str]:
    return _channels(rows, "dif", _GIRDER)


def _axle_sides(wheels: Sequence[str]) -> dict[tuple[str, str], list[str]]:
    """``{(axle, side): wheels}``: axle ``front``/``rear`` from the first letter, side from the
    last (the 8-DOF rear tandem's RFL and RRL are both rear-left)."""
    groups: dict[tuple[str, str], list[str]] = {}
    for w in wheels:
        key = ("front" if w[0] == "F" else "rear", "left" if w[-1] == "L" else "right")
        groups.setdefault(key, []).append(w)
    return groups


def _bridge(table) -> pd.DataFrame:
    return table[table["surface"] == "bridge"]


def _rigid(table) -> pd.DataFrame:
    return table[table["surface"] == "rigid"]


def _pairs(table) -> pd.DataFrame:
    """Bridge runs joined with their rigid twins (column suffixes ``_b``, ``_r``)."""
    joined = _bridge(table).merge(_rigid(table), on=list(PAIR_KEYS), suffixes=("_b", "_r"))
    return joined.copy()  # one block: the merge result is fragmented (slow column inserts)


def _by_speed(speeds, values) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(speed [km/h], mean, min, max) of ``values`` over the runs (seeds) at each speed."""
    df = pd.DataFrame({"v": np.asarray(speeds, float), "y": np.asarray(values, float)}).dropna()
    g = df.groupby("v")["y"]
    mean, lo, hi = g.mean(), g.min(), g.max()
    return mean.index.to_numpy(), mean.to_numpy(), lo.to_numpy(), hi.to_numpy()


def _unique_value(rows, col) -> float:
    """The value of a per-truck or per-bridge column (median over rows; NaN if absent)."""
    if col not in rows:
        return float("nan")
    v = rows[col].to_numpy(float)
    v = v[np.isfinite(v)]
    return float(np.median(v)) if v.size else float("nan")


def _col(rows: pd.DataFrame, col: str) -> np.ndarray:
    """Column ``col`` as floats, all NaN when the table has no such column."""
    return rows[col].to_numpy(float) if col in rows else np.full(len(rows), np.nan)


def _pearson_text(x, y) -> str:
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 2:
        return "r = n/a"
    return f"r = {pearson(x[ok], y[ok]):.3f}, n = {int(ok.sum())}"


# -------------------------------------------------------------------------------- drawing


class _Canvas:
    """Figure factory and writer on the Agg canvas (no pyplot state).

    Margins are fixed in inches rather than left to matplotlib's constrained layout, which
    measures every tick label of every (shared) axis several times and took most of the
    drawing time (about 1.5 s of CPU per four-panel log-axis figure).
    """

    #: Margins [inch]: left (y label and tick labels), right, top (suptitle), bottom.
    MARGINS_IN = (0.75, 0.15, 0.75, 0.5)

    def __init__(self, plot_dir: Path):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self._figure, self._canvas_cls = Figure, FigureCanvasAgg
        self.plot_dir = Path(plot_dir)
        self.plot_dir.mkdir(parents=True, exist_ok=True)
        self.written: list[Path] = []

    def subplots(self, nrows, ncols, width, height, **kw):
        """``nrows`` x ``ncols`` panels of ``width`` x ``height`` [inch] each (with gaps)."""
        left, right, top, bottom = self.MARGINS_IN
        fig_w, fig_h = width * ncols + left + right, height * nrows + top + bottom
        fig = self._figure(figsize=(fig_w, fig_h))
        self._canvas_cls(fig)
        axes = fig.subplots(nrows, ncols, squeeze=False, **kw)
        gap_w = 0.3 if kw.get("sharey") in (True, "row", "all") else 0.9  # y tick labels [inch]
        fig.subplots_adjust(
            left=left / fig_w,
            right=1 - right / fig_w,
            top=1 - top / fig_h,
            bottom=bottom / fig_h,
            wspace=gap_w / width,
            hspace=0.9 / height,
        )
        return fig, axes

    def save(self, fig, name: str, title: str) -> Path:
        width_in = fig.get_size_inches()[0]
        fig.suptitle(
            textwrap.fill(title, width=int(width_in * 14)),
            fontsize=10,
            y=1 - 0.08 / fig.get_size_inches()[1],
            va="top",
        )
        path = self.plot_dir / name
        fig.savefig(path, dpi=DPI)
        fig.clear()  # release the artists; the figure belongs to no pyplot manager
        self.written.append(path)
        return path


def _line_band(ax, speeds, values, label, colour, style="-", marker="o", spread="band"):
    """Mean over seeds (line) and seed range of per-run ``values`` against speed: a shaded
    band (``spread="band"``) or error bars (``"bars"``, where bands would pile up)."""
    v, mean, lo, hi = _by_speed(speeds, values)
    if v.size == 0:
        return
    if spread == "bars":
        ax.errorbar(
            v,
            mean,
            yerr=[mean - lo, hi - mean],
            fmt=style,
            color=colour,
            marker=marker,
            ms=4,
            lw=1.1,
            elinewidth=0.8,
            capsize=2.5,
            label=label,
        )
        return
    ax.plot(v, mean, style, color=colour, marker=marker, ms=3.5, lw=1.3, label=label)
    ax.fill_between(v, lo, hi, color=colour, alpha=0.15, lw=0)


def _title(ax, text: str) -> None:
    """Panel title at a fixed height (matplotlib's automatic title placement measures the
    tick labels of every panel again and cost more than the rest of the drawing)."""
    ax.set_title(text, fontsize=9, y=1.0, pad=3)


def _fig_title(number: int | None, caption: str) -> str:
    return f"Fig. {number}: {caption}" if number is not None else f"(no paper figure) {caption}"


# ------------------------------------------------------------------------------- Fig. 14


def _scatter_pairs(ax, joined, channels, prefix, colour_key, colours, labels, marker_key, markers):
    """Rigid (x) against bridge (y) values of ``prefix.<channel>`` for every pair and channel;
    one colour per ``colour_key`` group with its Pearson r, one marker per ``marker_key``."""
    all_x, all_y = [], []
    for group, colour in colours.items():
        gx, gy = [], []
        for mval, marker in markers.items():
            sel = joined[(joined[colour_key] == group) & (joined[marker_key] == mval)]
            x = np.concatenate([_col(sel, f"{prefix}.{c}_r") for c in channels])
            y = np.concatenate([_col(sel, f"{prefix}.{c}_b") for c in channels])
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
        ax.scatter(
            [], [], s=12, marker=marker, facecolors="none", edgecolors="grey", label=str(mval)
        )
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="upper left")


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
        if np.isfinite(freq):
            ax.axvline(freq, color="k", ls=style, lw=0.9, label=f"{label} {freq:.2f} Hz")
    ax.set_xlim(0.0, PSD_FMAX_HZ)
    # decade grid only: the 50-odd minor ticks of six decades cost more to draw than the curves
    ax.yaxis.set_minor_locator(NullLocator())
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6.5, loc="upper right")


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
                fig, axes = cv.subplots(len(cells), 2, 5.2, 2.8, sharex=True)
                for i, (span, span_label, wheel, girder) in enumerate(cells):
                    f1 = _unique_value(sel[sel["span"] == span], "bridge_freq_hz.1")
                    for j, (curve, ylabel, what, marks) in enumerate(
                        (
                            (
                                wheel,
                                "PSD of wheel load [kN$^2$/Hz]",
                                "wheels",
                                [("bounce eigenfreq.", f_bounce, "--"), *hops],
                            ),
                            (
                                girder,
                                "PSD of deflection [mm$^2$/Hz]",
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


# ----------------------------------------------------------------------------- entry point

FAMILIES: tuple[Callable, ...] = (fig14, fig15_18, fig19_20, fig21, fig22_23)


def study_plots(table: pd.DataFrame, psd_files: dict[str, Path], plot_dir: Path) -> list[Path]:
    """Draw every figure family; return the PNG paths written.

    ``table``: one row per simulation with the study's label columns (``key``, ``speed_kmh``,
    ``seed``, ``vehicle``, ``road``, ``surface``, ``span``, ``run_m``) and metric columns
    (``rms_kN.<wheel>`` [kN], ``dif_external.mean`` [-], ``domfreq_hz.<channel>`` [Hz],
    ``bridge_freq_hz.<k>`` [Hz], ...). ``psd_files``: run key -> its ``psd.npz``. A family
    without data (no rigid twins: no Fig. 14; no PSD files: no Figs. 24-29) is left out.
    """
    missing = [c for c in LABEL_COLUMNS if c not in table.columns]
    if missing:
        raise ValueError(f"study_plots: the table lacks the label column(s) {missing}")
    cv = _Canvas(plot_dir)
    for family in FAMILIES:
        family(cv, table)
    fig24_29(cv, table, psd_files)
    _cached_psds.cache_clear()
    return cv.written
