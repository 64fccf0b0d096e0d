"""The quantities of the paper's Section 5, computed from a parametric sweep's table.

The table has one row per simulation (:attr:`validate.cases.sweep.SweepResults.table`): its
labels ``vehicle`` (``tno_7dof``, ``dump_8dof``), ``road`` (``scr``, ``uer``), ``bridge``
(``pc_18m``, ``umeda_steel_40m`` or ``rigid``), ``surface`` (bridge / rigid), ``span`` (the
bridge of a rigid run's pair), ``run_m``, ``speed_kmh``, ``seed``, and its summary metrics
(``rms_kN.<wheel>``, ``dif.<girder>``, ``domfreq_hz.<channel>``, ``ms_kN2.<wheel>``,
``ms_w_mm2.<girder>``, ``hop_frac.<channel>``, ...).

The selection of rows and the per-run quantities are in :mod:`validate.cases.parametric.rows`.
A catalogue item names its quantity and its conditions (validation/items/*.yaml):
:func:`evaluate` selects the rows its conditions describe and forms the value its scoring
rule needs, one value per roughness seed (:class:`~validate.scoring.Seeds`) so that the
reference is scored against the seeds' spread. The readings behind each quantity (what is
averaged over what, which runs pair with which) are stated next to each definition below and
in the items' notes.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from validate.cases.parametric.rows import (  # noqa: F401 - re-exported for tables, tests
    CONDITION_COLUMNS,
    LR_PAIRS,
    MEMO,
    PAIR_KEYS,
    ROW,
    Channels,
    QuantityError,
    _as_list,
    _front,
    _pooled,
    _rear,
    column,
    row_dif_mean,
    row_domfreq_girders,
    row_domfreq_wheels,
    row_rms_all,
    row_rms_front,
    row_rms_rear,
    select,
    take,
)
from validate.reference import Curve
from validate.scoring import Seeds
from vbisim.signals import pearson

# ------------------------------------------------------------ quantities over the runs


def _corr(rows, ch, axle_fn) -> float:
    x = axle_fn(rows, ch).to_numpy(float)
    y = row_dif_mean(rows, ch).to_numpy(float)
    return pearson(x, y)


def pairs(table: pd.DataFrame, rows: pd.DataFrame) -> pd.DataFrame:
    """Bridge runs of ``rows`` joined with their rigid twins of ``table`` (suffixes _b, _r)."""
    bridge = rows[rows["surface"] == "bridge"]
    rigid = table[table["surface"] == "rigid"]
    joined = bridge.merge(rigid, on=list(PAIR_KEYS), suffixes=("_b", "_r"))
    if joined.empty:
        raise QuantityError("no bridge runs with rigid-surface twins in the selection")
    return joined


def paired_values(table, rows, ch, prefix: str) -> tuple[np.ndarray, np.ndarray]:
    """(rigid, bridge) values of ``prefix.<wheel>`` over every pair and wheel."""
    joined = pairs(table, rows)
    xs, ys = [], []
    for col in ch.wheel_cols(rows, prefix):
        r, b = joined[f"{col}_r"].to_numpy(float), joined[f"{col}_b"].to_numpy(float)
        ok = np.isfinite(r) & np.isfinite(b)
        xs.append(r[ok])
        ys.append(b[ok])
    if not xs:
        raise QuantityError(f"no {prefix} wheel channels in the pairs")
    return np.concatenate(xs), np.concatenate(ys)


def _median_rel_wheel_vs_bounce(rows, ch):
    cols = ch.wheel_cols(rows, "domfreq_hz")
    fb = rows["domfreq_hz.bounce"].to_numpy(float)[:, None]
    fw = rows[cols].to_numpy(float)
    rel = np.abs(fw - fb) / fb
    return float(np.nanmedian(rel))


def _median_rel_girder_vs_wheel(rows, ch):
    fg = row_domfreq_girders(rows, ch).to_numpy(float)
    fw = row_domfreq_wheels(rows, ch).to_numpy(float)
    return float(np.nanmedian(np.abs(fg - fw) / fw))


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
    if name == "corr_rms_dif.front_axle":
        return _corr(rows, ch, row_rms_front)
    if name == "corr_rms_dif.rear_axle":
        return _corr(rows, ch, row_rms_rear)
    if name == "corr_rms_dif.mean_of_axles":
        return 0.5 * (_corr(rows, ch, row_rms_front) + _corr(rows, ch, row_rms_rear))
    if name == "domfreq_hz.median_all_wheels":
        return float(np.median(_pooled(rows, ch.wheel_cols(rows, "domfreq_hz"), "wheel")))
    if name == "domfreq_hz.all_wheels":
        return _pooled(rows, ch.wheel_cols(rows, "domfreq_hz"), "wheel")
    if name == "domfreq_hz.median_girders":
        return float(np.median(_pooled(rows, ch.girder_cols(rows, "domfreq_hz"), "girder")))
    if name == "domfreq_hz.std_girders":
        return float(np.std(_pooled(rows, ch.girder_cols(rows, "domfreq_hz"), "girder")))
    if name == "domfreq_hz.median_abs_rel_diff_wheel_vs_bounce":
        return _median_rel_wheel_vs_bounce(rows, ch)
    if name == "domfreq_hz.median_abs_rel_diff_girder_vs_wheel":
        return _median_rel_girder_vs_wheel(rows, ch)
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


def _base_quantity(text: str, table, rows, ch) -> float:
    """``rms_kN.mean_all_wheels`` or ``(dif.mean - 1)`` (the dynamic increment)."""
    text = text.strip()
    if text.startswith("(") and text.endswith("- 1)"):
        return quantity(text[1:-4].strip(), table, rows, ch) - 1.0
    return quantity(text, table, rows, ch)


def _ratio(base: str, split: str, table, rows, ch) -> float:
    column, num, den = SPLITS[split]
    a = _base_quantity(base, table, rows[rows[column] == num], ch)
    b = _base_quantity(base, table, rows[rows[column] == den], ch)
    return a / b


def ratio_quantity(name: str, table, rows, ch):
    """``ratio: <q> (uer / scr)`` and ``max of ratios: <q> (7 DOF / 8 DOF, short / medium),
    each taken >= 1`` (the Section 5.2 claim that the road matters most), else None."""
    import re

    match = re.fullmatch(r"ratio: (.+) \(([^()]+)\)", name)
    if match:
        return _ratio(match.group(1), match.group(2).strip(), table, rows, ch)
    match = re.fullmatch(r"max of ratios: (.+) \(([^()]+)\), each taken >= 1", name)
    if match:
        ratios = [
            _ratio(match.group(1), sp.strip(), table, rows, ch) for sp in match.group(2).split(",")
        ]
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
    import re

    match = re.fullmatch(r"\|(.+) - (.+)\| / (.+)", name)
    if not match:
        return None
    q, ref, den = (g.strip() for g in match.groups())
    cols = [NAMED_FREQUENCIES.get(ref), NAMED_FREQUENCIES.get(den)]
    if None in cols or any(c not in rows for c in cols):
        raise QuantityError(f"no reference frequency for {name!r}")
    f_ref = float(np.nanmean(rows[cols[0]].to_numpy(float)))
    f_den = float(np.nanmean(rows[cols[1]].to_numpy(float)))
    return abs(quantity(q, table, rows, ch) - f_ref) / f_den


def quantity(name: str, table: pd.DataFrame, rows: pd.DataFrame, ch: Channels):
    """The value of quantity ``name`` over ``rows`` (one seed's runs). Memoized with the two
    frames: many items (and Table 3) form the same quantity over the same selection."""
    key = ("quantity", name, ch)
    value = MEMO.get((table, rows), key, lambda: _quantity(name, table, rows, ch))
    return value.copy() if isinstance(value, np.ndarray) else value


def _quantity(name: str, table: pd.DataFrame, rows: pd.DataFrame, ch: Channels):
    if rows.empty:
        raise QuantityError(f"no runs for {name!r}")
    ratio = ratio_quantity(name, table, rows, ch) if ":" in name else None
    if ratio is not None:
        return ratio
    distance = distance_quantity(name, table, rows, ch) if name.startswith("|") else None
    if distance is not None:
        return distance
    pooled = pooled_quantity(name, table, rows, ch)
    if pooled is not None:
        return pooled
    if name in ROW:
        return float(np.nanmean(ROW[name](rows, ch).to_numpy(float)))
    if name in rows.columns:  # a per-run summary metric, e.g. static_kN.total: its mean
        return float(np.nanmean(rows[name].to_numpy(float)))
    raise QuantityError(f"unknown parametric quantity {name!r}")


def _by_speed(rows: pd.DataFrame) -> list[tuple[float, pd.DataFrame]]:
    def split():
        speed = column(rows, "speed_kmh")
        return [(v, take(rows, speed == v)) for v in np.unique(speed[~np.isnan(speed)])]

    return MEMO.get(rows, "by_speed", split)


def trend_vs_speed(name: str, table, rows, ch) -> tuple[np.ndarray, np.ndarray]:
    """(speeds [km/h], the quantity at each speed)."""
    split = _by_speed(rows)
    values = [quantity(name, table, at, ch) for _, at in split]
    return np.array([v for v, _ in split], dtype=float), np.asarray(values, dtype=float)


def trend_xy(name: str, x_name: str, table, rows, ch) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) for a trend of ``name`` against ``x_name`` (per run, or per bridge/rigid pair)."""
    if (name, x_name) == ("rms_kN.bridge", "rms_kN.rigid"):
        return paired_values(table, rows, ch, "rms_kN")
    if name.endswith("@speed") and x_name.endswith("@speed"):  # two curves over speed
        _, y = trend_vs_speed(name[: -len("@speed")], table, rows, ch)
        _, x = trend_vs_speed(x_name[: -len("@speed")], table, rows, ch)
        return x, y
    if name in ROW and x_name in ROW:
        return ROW[x_name](rows, ch).to_numpy(float), ROW[name](rows, ch).to_numpy(float)
    raise QuantityError(f"no trend of {name!r} against {x_name!r}")


# ------------------------------------------------------------------------- an item's value


def _channels(conditions: Mapping) -> Channels:
    wheels = conditions.get("wheel")
    return Channels(tuple(_as_list(wheels)) if wheels else None)


def _by_seed(rows: pd.DataFrame) -> list[pd.DataFrame]:
    def split():
        if "seed" not in rows or rows["seed"].isna().all():
            return [rows]
        seed = column(rows, "seed")
        return [take(rows, seed == s) for s in np.unique(seed[~np.isnan(seed)])]

    return MEMO.get(rows, "by_seed", split)


def _per_seed(values: list):
    return Seeds(values) if len(values) > 1 else values[0]


def _seed_rows(table: pd.DataFrame, seed) -> pd.DataFrame:
    if seed is None:
        return table
    return MEMO.get(table, ("seed", repr(seed)), lambda: take(table, column(table, "seed") == seed))


def item_value(item, table: pd.DataFrame, quantity_name: str | None = None, where=None):
    """The simulated value of catalogue ``item`` from the sweep ``table``.

    ``quantity_name`` overrides the item's quantity (a case's reading of it); ``where`` adds
    conditions.
    """
    conditions = {**(item.conditions or {}), **(where or {})}
    name = quantity_name or item.quantity
    rule = item.scoring.rule
    ch = _channels(conditions)
    if item.is_figure_item:
        return figure_value(item, table, conditions, ch)
    if item.operands:
        a_spec, b_spec = item.operands["a"], item.operands["b"]
        a_rows = select(table, {**conditions, **(a_spec.get("conditions") or {})})
        b_rows = select(table, {**conditions, **(b_spec.get("conditions") or {})})
        seeds = sorted(set(a_rows["seed"].dropna()) & set(b_rows["seed"].dropna())) or [None]
        values = []
        for s in seeds:
            ta, tb = _seed_rows(a_rows, s), _seed_rows(b_rows, s)
            values.append(
                (
                    quantity(a_spec.get("quantity", name), table, ta, ch),
                    quantity(b_spec.get("quantity", name), table, tb, ch),
                )
            )
        return _per_seed(values)
    pair_quantity = (
        name in ("rms_kN.bridge",) or "bridge_vs_rigid" in name or "rigid_vs_bridge" in name
    )
    rows = select(
        table, {k: v for k, v in conditions.items() if not (pair_quantity and k == "bridge")}
    )
    values = []
    for group in _by_seed(rows):
        full = _seed_rows(table, group["seed"].iloc[0] if "seed" in group else None)
        if rule == "trend":
            if item.x_quantity and item.x_quantity != "speed_kmh":
                values.append(trend_xy(name, item.x_quantity, full, group, ch))
            else:
                values.append(trend_vs_speed(name, full, group, ch))
        else:
            values.append(quantity(name, full, group, ch))
    return _per_seed(values)


def figure_value(item, table, conditions, ch):
    """Figure items (lost curves): ``{channel: Curve}`` vs speed where the figure plots one
    (Figs. 15-21), else None (the scorecard then reports 'no reference data' until the figure
    is digitised)."""
    name = item.quantity
    if item.scoring.rule != "pointwise":
        return None
    rows = select(table, conditions)
    prefix = name.split(".", 1)[0]
    axle = conditions.get("axle")
    curves = {}
    if prefix in ("rms_kN", "domfreq_hz"):
        cols = ch.wheel_cols(rows, prefix)
        if axle == "front":
            cols = _front(cols)
        elif axle == "rear":
            cols = _rear(cols)
        if prefix == "domfreq_hz" and not cols:
            cols = ch.girder_cols(rows, prefix)
        if prefix == "domfreq_hz" and "bridge_domfreq" in item.id:
            cols = ch.girder_cols(rows, prefix)
    elif prefix == "dif":
        cols = [c for c in ("dif_external.mean", "dif_internal.mean") if c in rows]
    else:
        return None
    for col in cols:
        by_speed = rows.groupby("speed_kmh")[col].mean()
        curves[col.split(".", 1)[1]] = Curve(
            by_speed.index.to_numpy(float), by_speed.to_numpy(float)
        )
    return curves or None
