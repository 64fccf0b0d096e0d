"""Shared pieces of the parametric study's figures (validate.cases.parametric.plots):
labels, channel selection, seed statistics, the Agg canvas, line-and-band panels."""

import re
import textwrap
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from validate.cases.parametric import pairs as pairs

#: Upper frequency of the PSD plots and histograms [Hz] (the paper's Figs. 24-29: 0-25 Hz).
PSD_FMAX_HZ = 25.0
TRUCK_LABELS = {"tno_7dof": "7 DOF", "dump_8dof": "8 DOF"}
ROAD_LABELS = {"scr": "SCR", "uer": "UER"}
DPI = 110

WHEEL = re.compile(r"^[FR][FR]?[LR]$")  # FL FR RL RR (7 DOF); RFL RFR RRL RRR (8 DOF)
GIRDER = re.compile(r"^G(\d+)$")
_SPAN_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:purple")


def label(mapping: Mapping, name) -> str:
    return mapping.get(name, str(name))


def _ordered(values, known: Sequence) -> list:
    present = list(dict.fromkeys(values))
    return [v for v in known if v in present] + sorted(v for v in present if v not in known)


def trucks(table) -> list[str]:
    return _ordered(table["vehicle"], tuple(TRUCK_LABELS))


def roads(table) -> list[str]:
    return _ordered(table["road"], tuple(ROAD_LABELS))


def spans(table) -> list[tuple[str, str]]:
    """``[(span, label)]`` from the shortest running distance up ("short span pc_18m (18.8 m)")."""
    lengths = table.groupby("span")["run_m"].median().sort_values()
    names = {1: [""], 2: ["short", "medium"]}.get(len(lengths), [""] * len(lengths))
    return [
        (span, f"{kind + ' span ' if kind else ''}{span} ({length:.1f} m)")
        for (span, length), kind in zip(lengths.items(), names, strict=True)
    ]


def span_colours(table) -> dict[str, str]:
    return {s: _SPAN_COLOURS[i % len(_SPAN_COLOURS)] for i, (s, _) in enumerate(spans(table))}


def channels(rows: pd.DataFrame, prefix: str, pattern: re.Pattern) -> list[str]:
    """Channel names ``<name>`` of the ``prefix.<name>`` columns with data in ``rows``
    (girders in numerical order)."""
    cols = [c for c in rows.columns if c.startswith(prefix + ".") and rows[c].notna().any()]
    names = [c.split(".", 1)[1] for c in cols if pattern.match(c.split(".", 1)[1])]
    if pattern is GIRDER:
        return sorted(names, key=lambda n: int(GIRDER.match(n).group(1)))
    return names


def wheels(rows) -> list[str]:
    return channels(rows, "rms_kN", WHEEL)


def bridge_runs(table) -> pd.DataFrame:
    return table[table["surface"] == "bridge"]


def by_speed(speeds, values) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(speed [km/h], mean, min, max) of ``values`` over the runs (seeds) at each speed."""
    df = pd.DataFrame({"v": np.asarray(speeds, float), "y": np.asarray(values, float)}).dropna()
    stats = df.groupby("v")["y"].agg(["mean", "min", "max"])
    return stats.index.to_numpy(), *(stats[s].to_numpy() for s in ("mean", "min", "max"))


def unique_value(rows, col) -> float:
    """The value of a per-truck or per-bridge column (median over rows; NaN if absent)."""
    return float(rows[col].median()) if col in rows else float("nan")


class Canvas:
    """Figure factory and writer on the Agg canvas (no pyplot state), margins fixed in inches:
    constrained layout measures every tick label several times (about 1.5 s of CPU for a
    four-panel log-axis figure)."""

    #: Margins [inch]: left (y label and tick labels), right, top (suptitle), bottom.
    MARGINS_IN = (0.75, 0.15, 0.75, 0.5)

    def __init__(self, plot_dir: Path):
        self.plot_dir = Path(plot_dir)
        self.plot_dir.mkdir(parents=True, exist_ok=True)
        self.written: list[Path] = []

    def subplots(self, nrows, ncols, width, height, **kw):
        """``nrows`` x ``ncols`` panels of ``width`` x ``height`` [inch] each (with gaps)."""
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        left, right, top, bottom = self.MARGINS_IN
        fig_w, fig_h = width * ncols + left + right, height * nrows + top + bottom
        fig = Figure(figsize=(fig_w, fig_h))
        FigureCanvasAgg(fig)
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
        width_in, height_in = fig.get_size_inches()
        wrapped = textwrap.fill(title, width=int(width_in * 14))
        fig.suptitle(wrapped, fontsize=10, y=1 - 0.08 / height_in, va="top")
        path = self.plot_dir / name
        fig.savefig(path, dpi=DPI, pil_kwargs={"compress_level": 1})  # zlib's fastest level
        self.written.append(path)
        return path


def line_band(ax, speeds, values, label, colour, style="-", marker="o", spread="band"):
    """Mean over seeds (line) and seed range of per-run ``values`` against speed: a shaded
    band (``spread="band"``) or error bars (``"bars"``, where bands would pile up)."""
    v, mean, lo, hi = by_speed(speeds, values)
    if v.size == 0:
        return
    if spread == "bars":
        yerr = [mean - lo, hi - mean]
        look = {"fmt": style, "color": colour, "marker": marker, "ms": 4, "label": label}
        ax.errorbar(v, mean, yerr=yerr, lw=1.1, elinewidth=0.8, capsize=2.5, **look)
        return
    ax.plot(v, mean, style, color=colour, marker=marker, ms=3.5, lw=1.3, label=label)
    ax.fill_between(v, lo, hi, color=colour, alpha=0.15, lw=0)


def title(ax, text: str) -> None:
    """Panel title at a fixed height (matplotlib's automatic title placement measures the
    tick labels of every panel again and cost more than the rest of the drawing)."""
    ax.set_title(text, fontsize=9, y=1.0, pad=3)


def fig_title(number: int | None, caption: str) -> str:
    return f"Fig. {number}: {caption}" if number is not None else f"(no paper figure) {caption}"
