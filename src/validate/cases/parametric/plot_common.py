"""Shared pieces of the parametric study's figures (validate.cases.parametric.plots):
labels, channel selection, seed statistics, the Agg canvas, line-and-band panels."""

import re
import textwrap
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from validate.plot_ticks import plain_log_ticks
from vbisim.signals import pearson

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
        #: saved figures by layout, to be drawn again (:meth:`subplots` ``reuse``), and the
        #: figures handed out with ``reuse`` until they are saved: id -> (layout, axes)
        self._spare: dict = {}
        self._reusable: dict = {}

    def subplots(self, nrows, ncols, width, height, reuse: bool = False, **kw):
        """``nrows`` x ``ncols`` panels of ``width`` x ``height`` [inch] each (with gaps).

        ``reuse``: a figure of the same layout saved before is emptied and handed out again
        (its axes, and the tick objects matplotlib made for them, are kept: a family of
        figures of one layout, such as the 12 PSD figures, is then laid out once)."""
        layout = (nrows, ncols, width, height, tuple(sorted(kw.items())))
        if reuse and layout in self._spare:
            fig, axes = self._spare.pop(layout)
            _empty(fig)
            self._reusable[id(fig)] = (layout, axes)
            return fig, axes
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
        if reuse:
            self._reusable[id(fig)] = (layout, axes)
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
        fig.savefig(path, dpi=DPI, pil_kwargs={"compress_level": 1})  # zlib's fastest level
        self.written.append(path)
        reusable = self._reusable.pop(id(fig), None)
        if reusable is not None:
            layout, axes = reusable
            self._spare[layout] = (fig, axes)
        return path


def _empty(fig) -> None:
    """Remove what was drawn into ``fig`` (its data artists, legends, titles, labels, the
    suptitle) and reset its axes' scales, limits and colour cycles, keeping the axes."""
    for ax in fig.axes:
        for artist in [*ax.lines, *ax.collections, *ax.patches, *ax.texts, *ax.images]:
            artist.remove()
        legend = ax.get_legend()
        if legend is not None:
            legend.remove()
        for loc in ("left", "center", "right"):
            ax.set_title("", loc=loc)
        ax.set_xlabel("")
        ax.set_ylabel("")
        ax.set_xscale("linear")
        ax.set_yscale("linear")
        ax.grid(False)
        ax.set_prop_cycle(None)  # the default colour cycle from its start again
        ax.relim()
        ax.set_autoscale_on(True)
        ax.autoscale_view()
    if fig._suptitle is not None:
        fig._suptitle.remove()
        fig._suptitle = None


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
    plain_log_ticks(ax)
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="upper left")
