"""Selection of a parametric sweep's rows and the per-run quantities of Section 5.

The table has one row per simulation (:attr:`validate.cases.sweep.SweepResults.table`);
:func:`select` picks the rows an item's conditions describe and the ``row_*`` functions form
one value per run (mean RMS over an axle's wheels, mean DIF over the girders, ...), the
building blocks of :mod:`validate.cases.parametric.quantities`.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

CONDITION_COLUMNS = {"vehicle": "vehicle", "road": "road", "bridge": "bridge", "run_m": "run_m"}
#: Left/right wheel pairs of each axle (both trucks).
LR_PAIRS = (("FL", "FR"), ("RL", "RR"), ("RFL", "RFR"), ("RRL", "RRR"))
#: Keys of a row that identify the pair of a bridge run and its rigid twin.
PAIR_KEYS = ("vehicle", "road", "span", "speed_kmh", "seed")


class QuantityError(ValueError):
    """A quantity this module cannot form from the table (or no rows match)."""


# -------------------------------------------------------------------------------- selection


def _as_list(value) -> list:
    return list(value) if isinstance(value, list | tuple) else [value]


class FrameMemo:
    """Selections already made from a DataFrame, by the frame's identity and a key.

    The items of a parametric case select from the same few frames thousands of times (the
    study's rows, one seed's rows, one speed's rows); each selection copies every column. A
    hit needs the very same frame object (its identity, kept alive by the memo, so an id is
    never reused for another frame); the selected frames are never modified by the callers.
    At most ``size`` selections are kept, the least recently used dropped first."""

    def __init__(self, size: int = 256):
        from collections import OrderedDict

        self.size = size
        self._kept: OrderedDict = OrderedDict()

    def get(self, frame, key, make: Callable):
        """``make()``, or what it gave for this very ``frame`` (any object: its identity is
        the key with ``key``; a tuple of frames: the identity of each) before."""
        ids = tuple(map(id, frame)) if isinstance(frame, tuple) else id(frame)
        slot = (ids, key)
        hit = self._kept.get(slot)
        if hit is not None and _same(hit[0], frame):
            self._kept.move_to_end(slot)
            return hit[1]
        value = make()
        self._kept[slot] = (frame, value)
        if len(self._kept) > self.size:
            self._kept.popitem(last=False)
        return value

    def clear(self) -> None:
        self._kept.clear()


def _same(kept, frame) -> bool:
    if isinstance(frame, tuple):
        return len(kept) == len(frame) and all(a is b for a, b in zip(kept, frame, strict=True))
    return kept is frame


#: The selections of :func:`select`, the quantities' splits by seed and by speed, the
#: selected frames' columns as float arrays and the quantities already formed from them.
MEMO = FrameMemo(size=8192)


def column_names(rows: pd.DataFrame) -> list[str]:
    """The column labels of ``rows`` as a Python list, made once per frame (iterating an
    Arrow-backed label index costs a conversion per label)."""
    return MEMO.get(rows, "names", rows.columns.tolist)


def origin(rows: pd.DataFrame) -> tuple[pd.DataFrame, np.ndarray]:
    """``(root, positions)``: the frame ``rows`` was selected from by :func:`take` (through
    any number of selections) and the positions of its rows there; a frame made otherwise
    (or forgotten by the memo) is its own root."""
    return MEMO.get(rows, "origin", lambda: (rows, np.arange(len(rows))))


def take(parent: pd.DataFrame, mask: np.ndarray) -> pd.DataFrame:
    """``parent[mask]``, remembering where its rows come from (:func:`origin`), so that its
    columns are read from the root's arrays instead of a pandas selection each."""
    mask = np.asarray(mask, dtype=bool)
    root, positions = origin(parent)
    child = parent[mask]
    MEMO.get(child, "origin", lambda: (root, positions[mask]))
    return child


def column(rows: pd.DataFrame, col: str) -> np.ndarray:
    """Column ``col`` of ``rows`` as a float array (memoized: never modify it)."""
    root, positions = origin(rows)
    whole = MEMO.get(root, ("column", col), lambda: root[col].to_numpy(dtype=float))
    if root is rows:
        return whole
    return MEMO.get(rows, ("column", col), lambda: whole[positions])


def columns(rows: pd.DataFrame, cols: Sequence[str]) -> np.ndarray:
    """Columns ``cols`` of ``rows`` as an (n_rows, n_cols) float array (memoized)."""
    cols = tuple(cols)

    def stack():
        if not cols:
            return np.empty((len(rows), 0))
        return np.column_stack([column(rows, c) for c in cols])

    return MEMO.get(rows, ("columns", cols), stack)


def select(table: pd.DataFrame, conditions: Mapping) -> pd.DataFrame:
    """Rows matching an item's conditions (``speeds_kmh: sweep`` = every speed)."""
    key = ("select", repr(sorted((str(k), repr(v)) for k, v in conditions.items())))
    return MEMO.get(table, key, lambda: _select(table, conditions))


def _select(table: pd.DataFrame, conditions: Mapping) -> pd.DataFrame:
    mask = np.ones(len(table), dtype=bool)
    for key, column in CONDITION_COLUMNS.items():
        if key not in conditions or conditions[key] is None:
            continue
        if column not in table:
            raise QuantityError(f"the sweep has no label {column!r} (condition {key})")
        wanted = _as_list(conditions[key])
        if key == "run_m":
            mask &= np.isin(np.round(table[column].astype(float), 6), np.round(wanted, 6))
        else:
            mask &= table[column].isin(wanted).to_numpy()
    speeds = conditions.get("speeds_kmh")
    if speeds not in (None, "sweep"):
        mask &= np.isin(
            np.round(table["speed_kmh"].astype(float), 6), np.round(_as_list(speeds), 6)
        )
    picked = take(table, mask)
    if picked.empty:
        raise QuantityError(f"no simulation matches {dict(conditions)}")
    return picked


@dataclass(frozen=True)
class Channels:
    """Which wheels and girders of the selected rows count (``wheel`` condition honoured)."""

    wheels: tuple[str, ...] | None = None

    def wheel_cols(self, rows: pd.DataFrame, prefix: str) -> list[str]:
        key = ("wheel_cols", prefix, self.wheels)
        return list(MEMO.get(rows, key, lambda: self._wheel_cols(rows, prefix)))

    def girder_cols(self, rows: pd.DataFrame, prefix: str) -> list[str]:
        key = ("girder_cols", prefix)
        return list(MEMO.get(rows, key, lambda: self._girder_cols(rows, prefix)))

    def _wheel_cols(self, rows: pd.DataFrame, prefix: str) -> list[str]:
        cols = [c for c in column_names(rows) if c.startswith(prefix + ".")]
        names = [c.split(".", 1)[1] for c in cols]
        keep = [
            c
            for c, n in zip(cols, names, strict=True)
            if _is_wheel(n) and (self.wheels is None or n in self.wheels)
        ]
        return _with_values(rows, keep)

    def _girder_cols(self, rows: pd.DataFrame, prefix: str) -> list[str]:
        cols = [
            c
            for c in column_names(rows)
            if c.startswith(prefix + ".") and _is_girder(c.split(".", 1)[1])
        ]
        return _with_values(rows, cols)


def _with_values(rows: pd.DataFrame, cols: list[str]) -> list[str]:
    """The columns of ``cols`` with at least one value in ``rows`` (one array operation)."""
    if not cols:
        return []
    present = ~np.isnan(columns(rows, cols)).all(axis=0)
    return [c for c, ok in zip(cols, present, strict=True) if ok]


def _is_wheel(name: str) -> bool:
    return name in {w for pair in LR_PAIRS for w in pair}


def _is_girder(name: str) -> bool:
    return name.startswith("G") and name[1:].isdigit()


def _row_stat(rows: pd.DataFrame, cols: Sequence[str], what: str, stat) -> pd.Series:
    """``stat`` (``np.nanmean`` or ``np.nanmedian``) of each row over ``cols``, NaN where a
    row has no value (memoized with the frame)."""
    if not cols:
        raise QuantityError(f"no {what} channels in the selected runs")

    def make():
        values = columns(rows, cols)
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN rows: NaN
            return pd.Series(stat(values, axis=1), index=rows.index)

    return MEMO.get(rows, ("row_stat", stat.__name__, tuple(cols)), make)


def _row_mean(rows: pd.DataFrame, cols: Sequence[str], what: str) -> pd.Series:
    return _row_stat(rows, cols, what, np.nanmean)


def _pooled(rows: pd.DataFrame, cols: Sequence[str], what: str) -> np.ndarray:
    if not cols:
        raise QuantityError(f"no {what} channels in the selected runs")
    values = columns(rows, cols).ravel()
    return values[np.isfinite(values)]


# ------------------------------------------------------------------- per-run quantities


def _front(cols):
    return [c for c in cols if c.split(".", 1)[1].startswith("F")]


def _rear(cols):
    return [c for c in cols if c.split(".", 1)[1].startswith("R")]


def row_rms_all(rows, ch):
    """Mean RMS of the dynamic wheel loads over the run's wheels [kN]."""
    return _row_mean(rows, ch.wheel_cols(rows, "rms_kN"), "wheel")


def row_rms_front(rows, ch):
    """Mean RMS over the front axle's wheels [kN]."""
    return _row_mean(rows, _front(ch.wheel_cols(rows, "rms_kN")), "front wheel")


def row_rms_rear(rows, ch):
    """Mean RMS over the rear axle's (axle group's) wheels [kN]."""
    return _row_mean(rows, _rear(ch.wheel_cols(rows, "rms_kN")), "rear wheel")


def row_dif_mean(rows, ch):
    """Mean DIF over the run's girders [-]."""
    return _row_mean(rows, ch.girder_cols(rows, "dif"), "girder DIF")


def row_lr_diff(rows, ch):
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


def row_ext_int_diff(rows, ch):
    """|mean DIF of the external girders - mean DIF of the internal girders| [-]."""
    if "dif_external.mean" not in rows:
        raise QuantityError("no external/internal girder DIF in the selected runs")
    return (rows["dif_external.mean"] - rows["dif_internal.mean"]).abs()


def row_power_wheels(rows, ch):
    """Mean over the wheels of the dynamic wheel load's mean square (PSD area) [kN^2]."""
    return _row_mean(rows, ch.wheel_cols(rows, "ms_kN2"), "wheel power")


def row_power_girders(rows, ch):
    """Mean over the girders of the dynamic midspan deflection's mean square [m^2]."""
    return _row_mean(rows, ch.girder_cols(rows, "ms_w_mm2"), "girder power") * 1e-6


def row_hop_wheels(rows, ch):
    """Mean share of the wheel-load PSD power in the 11-16 Hz hop band [-]."""
    return _row_mean(rows, ch.wheel_cols(rows, "hop_frac"), "wheel hop-band")


def row_hop_girders(rows, ch):
    """Mean share of the girder PSD power in the 11-16 Hz hop band [-]."""
    return _row_mean(rows, ch.girder_cols(rows, "hop_frac"), "girder hop-band")


def row_domfreq_wheels(rows, ch):
    """Median dominant frequency of the run's wheel loads [Hz]."""
    return _row_stat(rows, ch.wheel_cols(rows, "domfreq_hz"), "wheel frequency", np.nanmedian)


def row_domfreq_girders(rows, ch):
    """Median dominant frequency of the run's girder responses [Hz]."""
    return _row_stat(rows, ch.girder_cols(rows, "domfreq_hz"), "girder frequency", np.nanmedian)


ROW: dict[str, Callable] = {
    "rms_kN.mean_all_wheels": row_rms_all,
    "rms_kN.front_axle_mean": row_rms_front,
    "rms_kN.rear_axle_mean": row_rms_rear,
    "dif.mean": row_dif_mean,
    "rms_kN.left_right_mean_abs_rel_diff": row_lr_diff,
    "dif.internal_external_mean_abs_diff": row_ext_int_diff,
    "power.P_dyn_kN2": row_power_wheels,
    "power.w_dyn_m2": row_power_girders,
    "power_fraction_11_16hz.P": row_hop_wheels,
    "power_fraction_11_16hz.w": row_hop_girders,
    "domfreq_hz.median_all_wheels": row_domfreq_wheels,
    "domfreq_hz.median_girders": row_domfreq_girders,
}
