"""The quantities of the paper's Section 5, computed from a parametric sweep's table.

The table has one row per simulation (:attr:`validate.cases.sweep.SweepResults.table`): its
labels ``vehicle`` (``tno_7dof``, ``dump_8dof``), ``road`` (``scr``, ``uer``), ``bridge``
(``pc_18m``, ``umeda_steel_40m`` or ``rigid``), ``surface`` (bridge / rigid), ``span`` (the
bridge of a rigid run's pair), ``run_m``, ``speed_kmh``, ``seed``, and its summary metrics
(``rms_kN.<wheel>``, ``dif.<girder>``, ``domfreq_hz.<channel>``, ``ms_kN2.<wheel>``,
``ms_w_mm2.<girder>``, ``hop_frac.<channel>``, ...).

A catalogue item names its quantity and its conditions (validation/items/*.yaml):
:func:`item_value` selects the rows its conditions describe (:func:`select`) and forms the
value its scoring rule needs, one value per roughness seed (:class:`~validate.scoring.Seeds`)
so that the reference is scored against the seeds' spread.
"""

from __future__ import annotations

import re
import warnings
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import pandas as pd

from validate.cases.parametric import QuantityError, pairs
from validate.reference import Curve
from validate.scoring import Seeds
from vbisim.signals import pearson

#: Labels an item's conditions may select on (besides ``speeds_kmh``).
CONDITION_COLUMNS = ("vehicle", "road", "bridge", "run_m")
#: Left/right wheel pairs of each axle (both trucks).
LR_PAIRS = (("FL", "FR"), ("RL", "RR"), ("RFL", "RFR"), ("RRL", "RRR"))
WHEELS = frozenset(w for pair in LR_PAIRS for w in pair)


# -------------------------------------------------------------------------------- selection


def _as_list(value) -> list:
    return list(value) if isinstance(value, list | tuple) else [value]


def _round_isin(values, wanted) -> np.ndarray:
    return np.isin(np.round(values.astype(float), 6), np.round(_as_list(wanted), 6))


def select(table: pd.DataFrame, conditions: Mapping) -> pd.DataFrame:
    """Rows matching an item's conditions (``speeds_kmh: sweep`` = every speed)."""
    mask = np.ones(len(table), dtype=bool)
    for key in CONDITION_COLUMNS:
        if conditions.get(key) is None:
            continue
        if key not in table:
            raise QuantityError(f"the sweep has no label {key!r} (condition {key})")
        if key == "run_m":
            mask &= _round_isin(table[key], conditions[key])
        else:
            mask &= table[key].isin(_as_list(conditions[key])).to_numpy()
    speeds = conditions.get("speeds_kmh")
    if speeds not in (None, "sweep"):
        mask &= _round_isin(table["speed_kmh"], speeds)
    picked = table[mask]
    if picked.empty:
        raise QuantityError(f"no simulation matches {dict(conditions)}")
    return picked


def _values(rows: pd.DataFrame, cols) -> np.ndarray:
    """Columns ``cols`` of ``rows`` as an (n_rows, n_cols) float array, each row in the
    columns' order (row means summed in that order, to the last bit)."""
    if not cols:
        return np.empty((len(rows), 0))
    return np.column_stack([rows[c].to_numpy(dtype=float) for c in cols])


def _with_data(rows: pd.DataFrame, prefix: str, keep) -> list[str]:
    """The ``prefix.<name>`` columns with ``keep(name)`` and at least one value in ``rows``."""
    cols = [c for c in rows.columns if c.startswith(prefix + ".") and keep(c.split(".", 1)[1])]
    present = ~np.isnan(_values(rows, cols)).all(axis=0)
    return [c for c, ok in zip(cols, present, strict=True) if ok]


@dataclass(frozen=True)
class Channels:
    """Which wheels and girders of the selected rows count (``wheel`` condition honoured)."""

    wheels: tuple[str, ...] | None = None

    def wheel_cols(self, rows: pd.DataFrame, prefix: str) -> list[str]:
        return _with_data(
            rows, prefix, lambda n: n in WHEELS and (self.wheels is None or n in self.wheels)
        )

    def girder_cols(self, rows: pd.DataFrame, prefix: str) -> list[str]:
        return _with_data(rows, prefix, lambda n: n.startswith("G") and n[1:].isdigit())


def _axle(cols, axle: str) -> list[str]:
    """The columns of the front (``F*``) or rear (``R*``) wheels among ``cols``."""
    return [c for c in cols if c.split(".", 1)[1].startswith(axle[0].upper())]


def _row_stat(rows: pd.DataFrame, cols, what: str, stat=np.nanmean) -> pd.Series:
    """``stat`` of each row over ``cols``, NaN where a row has no value."""
    if not cols:
        raise QuantityError(f"no {what} channels in the selected runs")
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN rows: NaN
        return pd.Series(stat(_values(rows, cols), axis=1), index=rows.index)


def _pooled(rows: pd.DataFrame, cols, what: str) -> np.ndarray:
    if not cols:
        raise QuantityError(f"no {what} channels in the selected runs")
    values = _values(rows, cols).ravel()
    return values[np.isfinite(values)]


# ------------------------------------------------------------------- per-run quantities


def _channel_stat(prefix: str, channels: str, what: str, stat=np.nanmean, scale: float = 1.0):
    """A per-run quantity: ``stat`` over the run's ``channels`` (``wheels``, ``front``,
    ``rear``, ``girders``) of the ``prefix.<channel>`` metrics, times ``scale``."""

    def per_run(rows, ch):
        if channels == "girders":
            cols = ch.girder_cols(rows, prefix)
        else:
            cols = ch.wheel_cols(rows, prefix)
            cols = cols if channels == "wheels" else _axle(cols, channels)
        return _row_stat(rows, cols, what, stat) * scale

    return per_run


def _left_right_diff(rows, ch):
    """Mean over the run's axles of |RMS_left - RMS_right| / mean(RMS_left, RMS_right) [-]."""
    parts = []
    for left, right in LR_PAIRS:
        a, b = f"rms_kN.{left}", f"rms_kN.{right}"
        if a in rows and b in rows and rows[a].notna().any():
            mean = 0.5 * (rows[a] + rows[b])
            parts.append((rows[a] - rows[b]).abs() / mean)
    if not parts:
        raise QuantityError("no left/right wheel pairs in the selected runs")
    return pd.concat(parts, axis=1).mean(axis=1)


def _external_internal_diff(rows, ch):
    """|mean DIF of the external girders - mean DIF of the internal girders| [-]."""
    if "dif_external.mean" not in rows:
        raise QuantityError("no external/internal girder DIF in the selected runs")
    return (rows["dif_external.mean"] - rows["dif_internal.mean"]).abs()


#: Quantities with one value per run, ``f(rows, channels) -> Series``.
PER_RUN = {
    # mean RMS of the dynamic wheel loads over the run's wheels / front / rear axle (group) [kN]
    "rms_kN.mean_all_wheels": _channel_stat("rms_kN", "wheels", "wheel"),
    "rms_kN.front_axle_mean": _channel_stat("rms_kN", "front", "front wheel"),
    "rms_kN.rear_axle_mean": _channel_stat("rms_kN", "rear", "rear wheel"),
    "dif.mean": _channel_stat("dif", "girders", "girder DIF"),  # over the girders [-]
    "rms_kN.left_right_mean_abs_rel_diff": _left_right_diff,
    "dif.internal_external_mean_abs_diff": _external_internal_diff,
    # mean square of the dynamic wheel load (PSD area) [kN^2], of the midspan deflection [m^2]
    "power.P_dyn_kN2": _channel_stat("ms_kN2", "wheels", "wheel power"),
    "power.w_dyn_m2": _channel_stat("ms_w_mm2", "girders", "girder power", scale=1e-6),
    # share of the PSD power in the 11-16 Hz hop band [-]
    "power_fraction_11_16hz.P": _channel_stat("hop_frac", "wheels", "wheel hop-band"),
    "power_fraction_11_16hz.w": _channel_stat("hop_frac", "girders", "girder hop-band"),
    # median dominant frequency of the run's wheel loads / girder responses [Hz]
    "domfreq_hz.median_all_wheels": _channel_stat(
        "domfreq_hz", "wheels", "wheel frequency", np.nanmedian
    ),
    "domfreq_hz.median_girders": _channel_stat(
        "domfreq_hz", "girders", "girder frequency", np.nanmedian
    ),
}


def per_run(name: str, rows: pd.DataFrame, ch: Channels) -> np.ndarray:
    return PER_RUN[name](rows, ch).to_numpy(float)


# ------------------------------------------------------------ quantities over the runs


def _corr(rows, ch, axle: str) -> float:
    return pearson(per_run(f"rms_kN.{axle}_axle_mean", rows, ch), per_run("dif.mean", rows, ch))


def paired_values(table, rows, ch, prefix: str) -> tuple[np.ndarray, np.ndarray]:
    """(rigid, bridge) values of ``prefix.<wheel>`` over every bridge run of ``rows`` and its
    rigid twin in ``table``, and every wheel."""
    joined = pairs(table, rows)
    if joined.empty:
        raise QuantityError("no bridge runs with rigid-surface twins in the selection")
    xs, ys = [], []
    for col in ch.wheel_cols(rows, prefix):
        r, b = joined[f"{col}_r"].to_numpy(float), joined[f"{col}_b"].to_numpy(float)
        ok = np.isfinite(r) & np.isfinite(b)
        xs.append(r[ok])
        ys.append(b[ok])
    if not xs:
        raise QuantityError(f"no {prefix} wheel channels in the pairs")
    return np.concatenate(xs), np.concatenate(ys)


def _left_right_trend_decorrelation(rows) -> float:
    """Mean over axles and (vehicle, road, span) groups of 1 - Pearson r between the left and
    the right wheel's RMS-vs-speed curves [-]: 0 when both sides follow the same tendency."""
    values = []
    for _, group in rows.groupby(["vehicle", "road", "bridge"]):
        by_speed = group.groupby("speed_kmh")
        if by_speed.ngroups < 3:
            continue
        for left, right in LR_PAIRS:
            a, b = f"rms_kN.{left}", f"rms_kN.{right}"
            if a not in group or group[a].isna().all():
                continue
            r = pearson(by_speed[a].mean().to_numpy(float), by_speed[b].mean().to_numpy(float))
            if np.isfinite(r):
                values.append(1.0 - r)
    if not values:
        raise QuantityError("no left/right RMS curves over three or more speeds")
    return float(np.mean(values))


def pooled_quantity(name: str, table, rows, ch):
    """A quantity over the selected runs that is not a mean of per-run values, or None."""
    if name in ("corr_rms_dif.front_axle", "corr_rms_dif.rear_axle"):
        return _corr(rows, ch, name.split(".")[1].split("_")[0])
    if name == "corr_rms_dif.mean_of_axles":
        return 0.5 * (_corr(rows, ch, "front") + _corr(rows, ch, "rear"))
    if name in ("domfreq_hz.all_wheels", "domfreq_hz.median_all_wheels"):
        values = _pooled(rows, ch.wheel_cols(rows, "domfreq_hz"), "wheel")
        return values if name == "domfreq_hz.all_wheels" else float(np.median(values))
    if name in ("domfreq_hz.median_girders", "domfreq_hz.std_girders"):
        values = _pooled(rows, ch.girder_cols(rows, "domfreq_hz"), "girder")
        return float(np.median(values) if name.endswith("median_girders") else np.std(values))
    if name == "domfreq_hz.median_abs_rel_diff_wheel_vs_bounce":
        fb = rows["domfreq_hz.bounce"].to_numpy(float)[:, None]
        fw = rows[ch.wheel_cols(rows, "domfreq_hz")].to_numpy(float)
        return float(np.nanmedian(np.abs(fw - fb) / fb))
    if name == "domfreq_hz.median_abs_rel_diff_girder_vs_wheel":
        fg = per_run("domfreq_hz.median_girders", rows, ch)
        fw = per_run("domfreq_hz.median_all_wheels", rows, ch)
        return float(np.nanmedian(np.abs(fg - fw) / fw))
    if name == "domfreq_hz.mean_abs_rel_diff_bridge_vs_rigid":
        fr, fb = paired_values(table, rows, ch, "domfreq_hz")
        return float(np.mean(np.abs(fb - fr) / fr))
    if name == "corr.rms_kN.rigid_vs_bridge":
        return pearson(*paired_values(table, rows, ch, "rms_kN"))
    if name == "rms_kN.left_right_trend_decorrelation":
        return _left_right_trend_decorrelation(rows)
    if name.startswith("domfreq_hz.median."):  # a vehicle motion's response-PSD peak
        col = "domfreq_hz." + name.split(".", 2)[2]
        if col not in rows:
            raise QuantityError(f"no {col} in the selected runs")
        return float(np.nanmedian(rows[col].to_numpy(float)))
    return None


#: Splits of the runs that the ratio quantities compare (label column, numerator, denominator).
SPLITS = {
    "uer / scr": ("road", "uer", "scr"),
    "7 DOF / 8 DOF": ("vehicle", "tno_7dof", "dump_8dof"),
    "short / medium": ("bridge", "pc_18m", "umeda_steel_40m"),
}


def _ratio(base: str, split: str, table, rows, ch) -> float:
    """``base`` (``rms_kN.mean_all_wheels`` or ``(dif.mean - 1)``, the dynamic increment) over
    the numerator's runs of ``split`` divided by the same over its denominator's."""
    column, num, den = SPLITS[split.strip()]
    base = base.strip()
    increment = base.startswith("(") and base.endswith("- 1)")
    name = base[1:-4].strip() if increment else base
    a, b = (quantity(name, table, rows[rows[column] == v], ch) for v in (num, den))
    return (a - 1.0) / (b - 1.0) if increment else a / b


def ratio_quantity(name: str, table, rows, ch):
    """``ratio: <q> (uer / scr)`` and ``max of ratios: <q> (7 DOF / 8 DOF, short / medium),
    each taken >= 1`` (the Section 5.2 claim that the road matters most), else None."""
    match = re.fullmatch(r"ratio: (.+) \(([^()]+)\)", name)
    if match:
        return _ratio(match.group(1), match.group(2), table, rows, ch)
    match = re.fullmatch(r"max of ratios: (.+) \(([^()]+)\), each taken >= 1", name)
    if match:
        ratios = [_ratio(match.group(1), sp, table, rows, ch) for sp in match.group(2).split(",")]
        return max(max(r, 1.0 / r) for r in ratios)
    return None


#: Reference frequencies named in the distance quantities of Section 5.3's claims: the
#: vehicle's bounce natural frequency (damped, eigen-analysis) and the bridge's first.
NAMED_FREQUENCIES = {
    "vehicle bounce frequency": "vehicle_damped_freq_hz.bounce",
    "bounce frequency": "vehicle_damped_freq_hz.bounce",
    "bridge_freq_hz.1": "bridge_freq_hz.1",
}


def distance_quantity(name: str, table, rows, ch):
    """``|<q> - <reference frequency>| / <reference frequency>`` (relative distance of a
    dominant frequency from a natural frequency), else None."""
    match = re.fullmatch(r"\|(.+) - (.+)\| / (.+)", name)
    if not match:
        return None
    q, ref, den = (g.strip() for g in match.groups())
    cols = [NAMED_FREQUENCIES.get(ref), NAMED_FREQUENCIES.get(den)]
    if None in cols or any(c not in rows for c in cols):
        raise QuantityError(f"no reference frequency for {name!r}")
    f_ref, f_den = (float(np.nanmean(rows[c].to_numpy(float))) for c in cols)
    return abs(quantity(q, table, rows, ch) - f_ref) / f_den


def quantity(name: str, table: pd.DataFrame, rows: pd.DataFrame, ch: Channels):
    """The value of quantity ``name`` over ``rows`` (one seed's runs; ``table``: every run of
    that seed, where the rigid twins of a bridge run are found)."""
    if rows.empty:
        raise QuantityError(f"no runs for {name!r}")
    for form in (ratio_quantity, distance_quantity, pooled_quantity):
        value = form(name, table, rows, ch)
        if value is not None:
            return value
    if name in PER_RUN:
        return float(np.nanmean(per_run(name, rows, ch)))
    if name in rows.columns:  # a per-run summary metric, e.g. static_kN.total: its mean
        return float(np.nanmean(rows[name].to_numpy(float)))
    raise QuantityError(f"unknown parametric quantity {name!r}")


def _split(rows: pd.DataFrame, col: str) -> list[tuple[float, pd.DataFrame]]:
    """``[(value, rows with that value)]`` over the values of ``col`` (NaN left out)."""
    values = rows[col].to_numpy(dtype=float)
    return [(v, rows[values == v]) for v in np.unique(values[~np.isnan(values)])]


def trend_vs_speed(name: str, table, rows, ch) -> tuple[np.ndarray, np.ndarray]:
    """(speeds [km/h], the quantity at each speed)."""
    split = _split(rows, "speed_kmh")
    values = [quantity(name, table, at, ch) for _, at in split]
    return np.array([v for v, _ in split], dtype=float), np.asarray(values, dtype=float)


def trend_xy(name: str, x_name: str, table, rows, ch) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) for a trend of ``name`` against ``x_name`` (per run, or per bridge/rigid pair)."""
    if (name, x_name) == ("rms_kN.bridge", "rms_kN.rigid"):
        return paired_values(table, rows, ch, "rms_kN")
    if name.endswith("@speed") and x_name.endswith("@speed"):  # two curves over speed
        _, y = trend_vs_speed(name.removesuffix("@speed"), table, rows, ch)
        _, x = trend_vs_speed(x_name.removesuffix("@speed"), table, rows, ch)
        return x, y
    if name in PER_RUN and x_name in PER_RUN:
        return per_run(x_name, rows, ch), per_run(name, rows, ch)
    raise QuantityError(f"no trend of {name!r} against {x_name!r}")


# ------------------------------------------------------------------------- an item's value


def _by_seed(rows: pd.DataFrame) -> list[pd.DataFrame]:
    if "seed" not in rows or rows["seed"].isna().all():
        return [rows]
    return [at for _, at in _split(rows, "seed")]


def _seed_rows(table: pd.DataFrame, seed) -> pd.DataFrame:
    return table if seed is None else table[table["seed"].to_numpy(dtype=float) == seed]


def _per_seed(values: list):
    return Seeds(values) if len(values) > 1 else values[0]


def item_value(item, table: pd.DataFrame, quantity_name: str | None = None, where=None):
    """The simulated value of catalogue ``item`` from the sweep ``table``.

    ``quantity_name`` overrides the item's quantity (a case's reading of it); ``where`` adds
    conditions.
    """
    conditions = {**(item.conditions or {}), **(where or {})}
    name = quantity_name or item.quantity
    wheels = conditions.get("wheel")
    ch = Channels(tuple(_as_list(wheels)) if wheels else None)
    if item.is_figure_item:
        return figure_value(item, table, conditions, ch)
    if item.operands:
        a_spec, b_spec = item.operands["a"], item.operands["b"]
        a_rows = select(table, {**conditions, **(a_spec.get("conditions") or {})})
        b_rows = select(table, {**conditions, **(b_spec.get("conditions") or {})})
        seeds = sorted(set(a_rows["seed"].dropna()) & set(b_rows["seed"].dropna())) or [None]
        return _per_seed(
            [
                tuple(
                    quantity(spec.get("quantity", name), table, _seed_rows(sel, s), ch)
                    for spec, sel in ((a_spec, a_rows), (b_spec, b_rows))
                )
                for s in seeds
            ]
        )
    # a bridge run's quantity against its rigid twin: the twins are found in the whole table
    paired = name == "rms_kN.bridge" or "bridge_vs_rigid" in name or "rigid_vs_bridge" in name
    rows = select(table, {k: v for k, v in conditions.items() if not (paired and k == "bridge")})
    values = []
    for group in _by_seed(rows):
        full = _seed_rows(table, group["seed"].iloc[0] if "seed" in group else None)
        if item.scoring.rule != "trend":
            values.append(quantity(name, full, group, ch))
        elif item.x_quantity and item.x_quantity != "speed_kmh":
            values.append(trend_xy(name, item.x_quantity, full, group, ch))
        else:
            values.append(trend_vs_speed(name, full, group, ch))
    return _per_seed(values)


def figure_value(item, table, conditions, ch):
    """Figure items (lost curves): ``{channel: Curve}`` vs speed where the figure plots one
    (Figs. 15-21), else None (the scorecard then reports 'no reference data' until the figure
    is digitised)."""
    if item.scoring.rule != "pointwise":
        return None
    rows = select(table, conditions)
    prefix = item.quantity.split(".", 1)[0]
    if prefix == "dif":
        cols = [c for c in ("dif_external.mean", "dif_internal.mean") if c in rows]
    elif prefix in ("rms_kN", "domfreq_hz"):
        cols = ch.wheel_cols(rows, prefix)
        if conditions.get("axle") in ("front", "rear"):
            cols = _axle(cols, conditions["axle"])
        if prefix == "domfreq_hz" and (not cols or "bridge_domfreq" in item.id):
            cols = ch.girder_cols(rows, prefix)
    else:
        return None
    means = rows.groupby("speed_kmh")[cols].mean()
    speeds = means.index.to_numpy(float)
    return {c.split(".", 1)[1]: Curve(speeds, means[c].to_numpy(float)) for c in cols} or None
