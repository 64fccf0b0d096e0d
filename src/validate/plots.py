"""Plots a person would rather look at than read: wheel loads, PSDs, sweeps.

Every function returns a matplotlib Figure (Agg backend, no screen needed); :func:`save`
writes it as PNG and closes it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from validate.plot_ticks import plain_log_ticks  # noqa: E402
from vbisim import signals  # noqa: E402
from vbisim.result import SimulationResult  # noqa: E402
from vbisim.units import kmh_to_ms  # noqa: E402

MAX_POINTS = 4000
"""Most points drawn per line: a panel is about 600 pixels wide at the saved resolution."""


def envelope(x, y, max_points: int = MAX_POINTS):
    """``(x, y)`` reduced to at most ``max_points`` points that draw the same line: each of
    about ``max_points / 2`` consecutive bins keeps its smallest and largest sample, in order,
    besides the first and last sample, so every peak and trough is kept."""
    x, y = np.asarray(x), np.asarray(y)
    n = y.size
    if n <= max_points:
        return x, y
    bins = (max_points - 2) // 2
    width = -(-n // bins)
    padded = np.concatenate([y, np.full(bins * width - n, y[-1])]).reshape(bins, width)
    start = np.arange(bins) * width
    i_min = start + padded.argmin(axis=1)
    i_max = start + padded.argmax(axis=1)
    idx = np.minimum(np.stack([np.minimum(i_min, i_max), np.maximum(i_min, i_max)], 1), n - 1)
    idx = np.concatenate([[0], idx.ravel(), [n - 1]])  # the line's two ends
    return x[idx], y[idx]


def save(fig, path: Path) -> Path:
    """Write ``fig`` as PNG (zlib's fastest level) and close it; no ``bbox_inches="tight"``,
    a second full render of every figure: :func:`panels` lays the panels out."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, pil_kwargs={"compress_level": 1})
    plt.close(fig)
    return path


#: Margins and gaps of a :func:`panels` grid [inch], for tick and axis labels and titles; linear
#: y tick labels keep at most 6 characters (scientific notation outside 1e-3 ... 1e4).
PANEL_MARGINS_IN = {"left": 0.95, "right": 0.15, "bottom": 0.55, "top": 0.6}
PANEL_GAPS_IN = {"between_rows": 0.45, "between_columns": 1.0}


def panels(names: Sequence[str], draw, xlabel: str, title: str, height: float = 2.4):
    """One panel per channel in a two-column grid; ``draw(ax, index, name)`` fills each. The
    margins are fixed: ``tight_layout`` would render every figure once more to measure it."""
    cols = 2 if len(names) > 1 else 1
    rows = int(np.ceil(len(names) / cols))
    width_in, height_in = 5.5 * cols, height * rows + 0.4
    m, g = PANEL_MARGINS_IN, PANEL_GAPS_IN
    panel_w = (width_in - m["left"] - m["right"] - g["between_columns"] * (cols - 1)) / cols
    panel_h = (height_in - m["top"] - m["bottom"] - g["between_rows"] * (rows - 1)) / rows
    fig, axes = plt.subplots(
        rows,
        cols,
        figsize=(width_in, height_in),
        sharex=True,
        squeeze=False,
        gridspec_kw={
            "left": m["left"] / width_in,
            "right": 1.0 - m["right"] / width_in,
            "bottom": m["bottom"] / height_in,
            "top": 1.0 - m["top"] / height_in,
            "wspace": g["between_columns"] / panel_w,
            "hspace": g["between_rows"] / panel_h,
        },
    )
    for i, name in enumerate(names):
        ax = axes.flat[i]
        draw(ax, i, name)
        if ax.get_title():  # at a fixed height: placing it would lay out the y axis again
            ax.set_title(ax.get_title(), fontsize=ax.title.get_fontsize(), y=1.0)
        if ax.get_yscale() == "linear":
            ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4), useOffset=False)
        ax.grid(alpha=0.3, which="both")
        if ax.get_yscale() == "log":
            plain_log_ticks(ax, "y")
    for ax in axes[-1]:
        ax.set_xlabel(xlabel)
    for ax in list(axes.flat)[len(names) :]:
        ax.set_visible(False)
    axes.flat[0].legend(fontsize=7)
    fig.suptitle(title, fontsize=10, y=1.0 - 0.12 / height_in, va="top")
    return fig


def wheel_loads(results: Sequence[SimulationResult], labels: Sequence[str], title: str = ""):
    """Dynamic wheel load of each wheel against the wheel's road position (as Fig. 9)."""

    def draw(ax, w, wid):
        for res, lab in zip(results, labels, strict=True):
            m = res.wheel_window(wid)
            curve = envelope(res.wheel_x_m(wid)[m], res.dynamic_load_N(wid)[m] / 1e3)
            ax.plot(*curve, lw=0.9, label=lab)
        ax.set_title(f"{wid} (static {results[0].static_load_N[w] / 1e3:.1f} kN)", fontsize=9)
        ax.set_ylabel("P - P_static [kN]")

    xlabel = "wheel position in window [m]"
    return panels(results[0].wheel_ids, draw, xlabel, title or "dynamic wheel loads")


#: Decades of a PSD's log axis below the highest plotted value: the band that carries power;
#: the numerical floor beyond the road's band limit would otherwise set the scale.
PSD_DECADES = 6.0


def road_band_limit_hz(road: Mapping | None, speed_kmh: float) -> float | None:
    """The highest frequency the road puts into the vehicle at ``speed_kmh`` [Hz]: speed x
    ``n_max`` [cycle/m] for ISO 8608 synthesis, speed / wavelength for a sine, else None."""
    if not road:
        return None
    speed = kmh_to_ms(float(speed_kmh))
    if road.get("n_max") is not None and road.get("type", "iso8608") == "iso8608":
        return speed * float(road["n_max"])
    if road.get("type") == "sine" and road.get("wavelength_m"):
        return speed / float(road["wavelength_m"])
    return None


def _mark_band_limits(ax, limits, colours, fmax_hz: float) -> None:
    for limit, colour in zip(limits, colours, strict=True):
        if limit is None or not np.isfinite(limit):
            continue
        text = f"road band limit {limit:.1f} Hz"
        if limit <= fmax_hz:
            ax.axvline(limit, color=colour, ls=":", lw=1.0, label=text)
        else:  # in the legend rather than stretch the axis
            ax.plot([], [], color=colour, ls=":", label=text + " (off axis)")


def _group_psd(group: Sequence[SimulationResult], wid: str, fmax_hz: float):
    """(f, mean, lo, hi) of the wheel's dynamic-load PSD over the runs of ``group`` [kN^2/Hz],
    or None when the load does not vary."""
    curves = []
    for res in group:
        dyn = res.dynamic_load_N(wid)[res.wheel_window(wid)]
        if np.ptp(dyn) == 0:
            continue
        spec = signals.psd(dyn / 1e3, res.fs_hz, df_hz=0.05)  # a smooth curve to look at
        sel = spec.freq_hz <= fmax_hz
        curves.append((spec.freq_hz[sel], spec.psd[sel]))
    if not curves:
        return None
    f = curves[0][0]
    stack = np.array([c[1] if c[0].size == f.size else np.interp(f, *c) for c in curves])
    return f, stack.mean(axis=0), stack.min(axis=0), stack.max(axis=0), len(curves)


def wheel_load_psds(
    results: Sequence[SimulationResult | Sequence[SimulationResult]],
    labels: Sequence[str],
    title: str = "",
    fmax_hz: float = 25.0,
    band_limits_hz: Sequence[float | None] | None = None,
):
    """Welch PSD of each wheel's dynamic load over its window (as Figs. 24-29). Each entry of
    ``results`` is one run or a group (the seeds of one speed), drawn as its mean with the
    range shaded; ``band_limits_hz`` (one per label, or None) are marked as dotted lines."""
    groups = [[r] if isinstance(r, SimulationResult) else list(r) for r in results]
    limits = list(band_limits_hz) if band_limits_hz is not None else [None] * len(groups)
    colours = [f"C{i % 10}" for i in range(len(groups))]

    def draw(ax, w, wid):
        tops = []
        for group, lab, colour in zip(groups, labels, colours, strict=True):
            curve = _group_psd(group, wid, fmax_hz)
            if curve is None:
                continue
            f, mean, lo, hi, n = curve
            seeds = f" (mean of {n} seeds)" if n > 1 else ""
            ax.semilogy(f, mean, lw=0.9, color=colour, label=lab + seeds)
            if n > 1:
                shade = "range over seeds" if colour == colours[0] else None
                ax.fill_between(
                    f, np.maximum(lo, 1e-300), hi, color=colour, alpha=0.18, lw=0, label=shade
                )
            tops.append(np.nanmax(hi[f > 0]) if np.any(f > 0) else np.nanmax(hi))
        tops = [t for t in tops if np.isfinite(t) and t > 0]
        if tops:  # 0 Hz excluded
            ax.set_ylim(max(tops) * 10.0**-PSD_DECADES, max(tops) * 2.0)
        if w == 0:
            _mark_band_limits(ax, limits, colours, fmax_hz)
        ax.set_xlim(0.0, fmax_hz)
        ax.set_title(wid, fontsize=9)
        ax.set_ylabel("PSD [kN^2/Hz]")

    title = title or "PSD of dynamic wheel loads"
    return panels(groups[0][0].wheel_ids, draw, "frequency [Hz]", title)


def metric_vs_speed(table, metric_prefix: str, ylabel: str, title: str):
    """Mean and seed range of ``<metric_prefix>.<wheel>`` against speed (as Figs. 12, 15-20);
    ``table``: one row per simulation, a ``speed_kmh`` column and one column per metric."""
    cols = [c for c in table.columns if c.startswith(metric_prefix + ".")]
    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    stats = table.groupby("speed_kmh")[cols].agg(["mean", "min", "max"])
    speeds = stats.index.to_numpy()
    for c in cols:
        mean, lo, hi = (stats[c, s].to_numpy() for s in ("mean", "min", "max"))
        line = ax.plot(speeds, mean, marker="o", lw=1.2, label=c.split(".", 1)[1])[0]
        ax.fill_between(speeds, lo, hi, color=line.get_color(), alpha=0.15)
    ax.set_xlabel("speed [km/h]")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return fig


def bridge_response(results: Sequence[SimulationResult], labels: Sequence[str], title: str = ""):
    """Midspan deflection of each girder against the first axle's position (as Fig. 11),
    dynamic (solid) and static (dashed, the DIF reference)."""

    def draw(ax, r, rid):
        for res, lab in zip(results, labels, strict=True):
            m = res.x_m >= -5.0  # from just before the bridge entrance
            w_mm = envelope(res.x_m[m], res.response_w_m[m, r] * 1e3)
            line = ax.plot(*w_mm, lw=0.9, label=lab)[0]
            if res.static_response_w_m is not None:
                static = envelope(res.x_m[m], res.static_response_w_m[m, r] * 1e3)
                ax.plot(*static, lw=0.7, ls="--", color=line.get_color())
        ax.set_title(f"{rid} midspan", fontsize=9)
        ax.set_ylabel("deflection [mm]")
        ax.invert_yaxis()  # downward positive: draw it downward

    xlabel = "first axle position [m]"
    return panels(results[0].response_ids, draw, xlabel, title or "bridge response")


def vehicle_accelerations(
    results: Sequence[SimulationResult], labels: Sequence[str], title: str = ""
):
    """Accelerations of the vehicle DOFs while it is in the window (as Fig. 10)."""

    def draw(ax, i, dof):
        for res, lab in zip(results, labels, strict=True):
            m = res.vehicle_window()
            ax.plot(*envelope(res.t_s[m] - res.t_s[m][0], res.qdd[m, i]), lw=0.8, label=lab)
        rotation = dof in ("roll", "pitch") or dof.endswith(("tramp", "windup"))
        ax.set_title(dof, fontsize=9)
        ax.set_ylabel("[rad/s^2]" if rotation else "[m/s^2]")

    names, xlabel = results[0].dof_names, "time in window [s]"
    return panels(names, draw, xlabel, title or "vehicle accelerations", height=2.2)
