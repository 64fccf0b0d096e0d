"""Simulation results, their summary metrics and the run-directory files.

File names, columns and metric keys: docs/architecture.md, File contract.

A :class:`SimulationResult` holds named SI histories. :meth:`SimulationResult.to_frame`
gives the ``timeseries.parquet`` table; :func:`summary_metrics` the scalar metrics of
``summary.json``; :func:`write_run_dir` writes both.

Evaluation windows. The paper evaluates wheel loads over a running distance equal to a span
(Section 4: "length of Short span bridge as running distance"). Here each wheel is evaluated
over the time *its own contact point* travels the window ``0 <= x <= run_m`` of the road (on a
bridge: while that wheel is on the span), so every wheel sees the same stretch of road. Vehicle
motions and bridge responses are evaluated while any wheel is in the window.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from vbisim import signals

if TYPE_CHECKING:  # pandas is imported where a table is made, not with the results
    import pandas as pd


@dataclass(eq=False)
class SimulationResult:
    """Histories of one vehicle crossing (all SI).

    Attributes
    ----------
    t_s : (n_t,) time [s]
    x_m : (n_t,) road position of the first axle [m] (0 at the bridge entrance / window start)
    speed_m_s : vehicle speed [m/s]
    dof_names : vehicle DOFs; q, qd, qdd : (n_t, n_dof) [m, rad], rates, accelerations,
        measured from static equilibrium
    wheel_ids, wheel_sides : per wheel; wheel_offset_m : (n_w,) position behind the first
        axle [m] (<= 0); wheel_y_m : (n_w,) lateral position on the road [m] (left +)
    static_load_N : (n_w,); wheel_load_N : (n_t, n_w) total wheel load P(t) [N] (Eqs. 18-19)
    road_m : (n_t, n_w) road elevation under each wheel [m] (up +)
    contact_m : (n_t, n_w) relative displacement Z0 = w - r of each contact [m] (Eq. 16)
    run_m : length of the evaluation window [m]
    response_ids : bridge response points (girders ``G1..``, or ``mid``); response_w_m,
        response_acc_m_s2, response_strain : (n_t, n_r) midspan deflection [m] (down +),
        acceleration [m/s^2], bottom-fibre strain [-]; static_response_w_m the same
        deflection under the static wheel loads at the same positions (for DIF)
    modal_coordinates : (n_t, n_modes) the bridge's normal coordinates a(t) (Eq. 2), kept
        only on request (``vbisim.solve.simulate(..., modal_history=True)``), else None
    meta : provenance (vehicle, road, bridge names, dt, beta, gamma ...)
    """

    t_s: np.ndarray
    x_m: np.ndarray
    speed_m_s: float
    dof_names: tuple[str, ...]
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    wheel_ids: tuple[str, ...]
    wheel_sides: tuple[str, ...]
    wheel_offset_m: np.ndarray
    wheel_y_m: np.ndarray
    static_load_N: np.ndarray
    wheel_load_N: np.ndarray
    road_m: np.ndarray
    contact_m: np.ndarray
    run_m: float
    response_ids: tuple[str, ...] = ()
    response_w_m: np.ndarray | None = None
    response_acc_m_s2: np.ndarray | None = None
    response_strain: np.ndarray | None = None
    static_response_w_m: np.ndarray | None = None
    modal_coordinates: np.ndarray | None = None
    meta: dict = field(default_factory=dict)

    # -- access ----------------------------------------------------------------------------
    @property
    def dt_s(self) -> float:
        return float(self.t_s[1] - self.t_s[0])

    @property
    def fs_hz(self) -> float:
        return 1.0 / self.dt_s

    def wheel_index(self, wheel: str) -> int:
        return self.wheel_ids.index(wheel)

    def wheel_x_m(self, wheel: str) -> np.ndarray:
        """Road position of one wheel's contact point [m]."""
        return self.x_m + self.wheel_offset_m[self.wheel_index(wheel)]

    def wheel_window(self, wheel: str) -> np.ndarray:
        """Boolean mask of the instants at which ``wheel`` is inside ``[0, run_m]``."""
        xw = self.wheel_x_m(wheel)
        return (xw >= 0.0) & (xw <= self.run_m)

    def vehicle_window(self) -> np.ndarray:
        """Instants at which any wheel is inside ``[0, run_m]``."""
        rear = self.x_m + self.wheel_offset_m.min() if self.wheel_ids else self.x_m
        return (self.x_m >= 0.0) & (rear <= self.run_m)

    def wheel_rows(self, wheel: str) -> slice | np.ndarray:
        """The instants of :meth:`wheel_window` as a slice (they are one contiguous run for a
        crossing at constant speed), or the boolean mask itself if they are not; indexing
        with either selects the same samples."""
        return window_rows(self.wheel_window(wheel))

    def vehicle_rows(self) -> slice | np.ndarray:
        """The instants of :meth:`vehicle_window` as a slice (see :meth:`wheel_rows`)."""
        return window_rows(self.vehicle_window())

    def dynamic_load_N(self, wheel: str) -> np.ndarray:
        """``P(t) - P_static`` of one wheel [N]."""
        w = self.wheel_index(wheel)
        return self.wheel_load_N[:, w] - self.static_load_N[w]

    def cropped(self, x_from_m: float) -> SimulationResult:
        """A copy holding only the instants with the first axle at ``x >= x_from_m`` [m]
        (e.g. to store the window and a little of the approach, not a long run-up)."""
        keep = self.x_m >= x_from_m
        if keep.all():
            return self
        arrays = {}
        for name in (
            "t_s",
            "x_m",
            "q",
            "qd",
            "qdd",
            "wheel_load_N",
            "road_m",
            "contact_m",
            "response_w_m",
            "response_acc_m_s2",
            "response_strain",
            "static_response_w_m",
            "modal_coordinates",
        ):
            value = getattr(self, name)
            arrays[name] = None if value is None else value[keep]
        return replace(self, **arrays)

    # -- export ----------------------------------------------------------------------------
    def channel_views(self) -> dict[str, np.ndarray]:
        """The channels of ``timeseries.parquet`` by column name, in file order, as views of
        the histories (no copies; columns of 2-D histories are strided)."""
        cols: dict[str, np.ndarray] = {"t_s": self.t_s, "x_m": self.x_m}
        for w, wid in enumerate(self.wheel_ids):
            cols[f"P_{wid}_N"] = self.wheel_load_N[:, w]
        for w, wid in enumerate(self.wheel_ids):
            cols[f"r_{wid}_m"] = self.road_m[:, w]
        for i, dof in enumerate(self.dof_names):
            cols[dof] = self.q[:, i]
        for i, dof in enumerate(self.dof_names):
            cols[f"acc_{dof}"] = self.qdd[:, i]
        for name, arr in (
            ("w_{}_m", self.response_w_m),
            ("acc_{}_m_s2", self.response_acc_m_s2),
            ("strain_{}", self.response_strain),
            ("w_static_{}_m", self.static_response_w_m),
        ):
            if arr is None:
                continue
            for r, rid in enumerate(self.response_ids):
                cols[name.format(rid)] = arr[:, r]
        return cols

    def columns(self, dtype: str = "float64", rows: slice = slice(None)) -> dict[str, np.ndarray]:
        """The channels of ``timeseries.parquet`` by column name, in file order
        (docs/architecture.md, File contract), for the instants ``rows``.

        ``dtype`` (``float64`` or ``float32``) is the precision of every channel except the
        axes ``t_s`` and ``x_m``, which stay float64 (float32 keeps about 7 significant
        digits: ample for loads, motions and deflections, not for a time axis of 10^5 steps).
        Columns are contiguous copies of the histories' columns.
        """
        if dtype not in ("float64", "float32"):
            raise ValueError(f"dtype must be float64 or float32, got {dtype!r}")
        return {
            k: np.ascontiguousarray(v[rows], dtype=float if k in ("t_s", "x_m") else dtype)
            for k, v in self.channel_views().items()
        }

    def to_frame(self, dtype: str = "float64") -> pd.DataFrame:
        """The time-series table of ``timeseries.parquet`` as a DataFrame (see
        :meth:`columns` for ``dtype``)."""
        import pandas as pd

        return pd.DataFrame(self.columns(dtype), copy=False)


def window_rows(mask: np.ndarray) -> slice | np.ndarray:
    """``slice(first, last + 1)`` of the True entries of the boolean ``mask`` when they are
    contiguous (a window of a monotonic position), else ``mask``: the same rows, selected
    without a gather (a slice gives views)."""
    count = int(np.count_nonzero(mask))
    if count == 0:
        return mask
    first = int(np.argmax(mask))
    if mask[first : first + count].all():
        return slice(first, first + count)
    return mask


def summary_metrics(
    result: SimulationResult, fmin_hz: float = 0.0, fmax_hz: float | None = None
) -> dict[str, float]:
    """Scalar metrics of one run (keys of docs/architecture.md, File contract).

    ``static_kN.<wheel>`` and ``static_kN.total``; per wheel over its window
    ``rms_kN.<wheel>`` (RMS of P - P_static), ``dlc.<wheel>`` (dynamic load coefficient
    RMS / static), ``max_kN.<wheel>``, ``min_kN.<wheel>`` and ``domfreq_hz.<wheel>``;
    per vehicle DOF ``domfreq_hz.<dof>`` of its acceleration; for a bridge ``dif.<id>`` and
    ``domfreq_hz.<id>`` of the dynamic midspan deflection (total minus the static response
    under the same loads at the same positions) over the vehicle window; with three or more
    girders ``dif_external.max`` (the two outer girders) and ``dif_internal.max``.
    """
    out: dict[str, float] = {}
    fs = result.fs_hz
    for w, wid in enumerate(result.wheel_ids):
        out[f"static_kN.{wid}"] = result.static_load_N[w] / 1e3
    out["static_kN.total"] = float(result.static_load_N.sum()) / 1e3

    def domfreq(x):
        if x.size < 8 or np.ptp(x) == 0:
            return float("nan")
        return signals.dominant_frequency(x, fs, fmin_hz=fmin_hz, fmax_hz=fmax_hz)

    # Windows as row slices (the same samples as the boolean masks, without the gathers);
    # each channel a contiguous array, as the masks gave.
    for w, wid in enumerate(result.wheel_ids):
        rows = result.wheel_rows(wid)
        load = result.wheel_load_N[rows, w]
        if load.size == 0:
            raise ValueError(f"wheel {wid} never enters the evaluation window")
        dyn = load - result.static_load_N[w]
        rms = signals.rms(dyn)
        out[f"rms_kN.{wid}"] = rms / 1e3
        out[f"dlc.{wid}"] = rms / result.static_load_N[w]
        out[f"max_kN.{wid}"] = float(load.max()) / 1e3
        out[f"min_kN.{wid}"] = float(load.min()) / 1e3
        out[f"domfreq_hz.{wid}"] = domfreq(dyn)
    # Lift-off flag: the linear contact (no separation) is invalid where a load reaches 0.
    out["liftoff"] = float(np.any(result.wheel_load_N <= 0.0))
    vrows = result.vehicle_rows()
    for i, dof in enumerate(result.dof_names):
        out[f"domfreq_hz.{dof}"] = domfreq(np.ascontiguousarray(result.qdd[vrows, i]))
    if result.response_w_m is not None:
        difs = None  # every girder's DIF from one pass over each array
        if result.static_response_w_m is not None:
            try:
                difs = signals.dif_columns(result.response_w_m, result.static_response_w_m)
            except ValueError:  # reported below, girder by girder, as signals.dif reports it
                difs = None
        for r, rid in enumerate(result.response_ids):
            # The dynamic part: without the quasi-static crossing shape, whose 1/T content
            # would otherwise always be the PSD's peak.
            w_dyn = result.response_w_m[vrows, r]
            if result.static_response_w_m is not None:
                w_dyn = w_dyn - result.static_response_w_m[vrows, r]
            out[f"domfreq_hz.{rid}"] = domfreq(np.ascontiguousarray(w_dyn))
            if result.static_response_w_m is not None:
                out[f"dif.{rid}"] = (
                    difs[r]
                    if difs is not None
                    else signals.dif(result.response_w_m[:, r], result.static_response_w_m[:, r])
                )
        ids = result.response_ids
        if len(ids) >= 3 and f"dif.{ids[0]}" in out:
            # the paper's "-E" / "-I" cases: the two outer girders and the others
            external = [out[f"dif.{g}"] for g in (ids[0], ids[-1])]
            internal = [out[f"dif.{g}"] for g in ids[1:-1]]
            out["dif_external.max"] = max(external)
            out["dif_internal.max"] = max(internal)
            out["dif_external.mean"] = float(np.mean(external))
            out["dif_internal.mean"] = float(np.mean(internal))
    return {k: float(v) for k, v in out.items()}


def _jsonable(value):
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def summary_json(summary: dict) -> str:
    """The text of ``summary.json``: ``json.dumps(summary, indent=2, sort_keys=True)`` with
    non-finite values as ``null``. A flat mapping of scalars (what a run's summary is) is
    written entry by entry with the C encoder (the same text; ``indent`` alone would select
    the pure-Python encoder, some 1 ms for a run's 150 metrics); anything else as above."""
    data = _jsonable(summary)
    if (
        not isinstance(data, dict)
        or not data
        or not all(v is None or type(v) in (str, int, float, bool) for v in data.values())
        or not all(type(k) is str for k in data)
    ):
        return json.dumps(data, indent=2, sort_keys=True)
    encode = json.dumps
    return "{\n" + ",\n".join(f"  {encode(k)}: {encode(data[k])}" for k in sorted(data)) + "\n}"


def write_run_dir(
    result: SimulationResult,
    path,
    summary: dict,
    dtype: str = "float64",
    timeseries: bool = True,
) -> dict[str, Path]:
    """Write ``timeseries.parquet`` (unless ``timeseries`` is False) and ``summary.json`` into
    ``path`` (created if needed).

    ``dtype`` is the precision of the stored channels (:meth:`SimulationResult.to_frame`).
    Non-finite metric values are written as JSON ``null``. Files are written to a temporary
    name and renamed, so a crash never leaves a half-written file behind.
    """
    path = Path(path)
    files = {}
    if timeseries:
        files["timeseries"] = write_timeseries(result, path, dtype).keep()
    files["summary"] = write_summary(path, summary)
    return files


@dataclass(frozen=True)
class PendingFile:
    """A file written under a temporary name in its directory, not yet under its own:
    :meth:`keep` renames it (atomically: a reader sees the whole file or none), :meth:`drop`
    removes it."""

    tmp: Path
    path: Path

    def keep(self) -> Path:
        self.tmp.replace(self.path)
        return self.path

    def drop(self) -> None:
        self.tmp.unlink(missing_ok=True)


def write_timeseries(result: SimulationResult, path, dtype: str = "float64") -> PendingFile:
    """``timeseries.parquet`` of ``result`` in the directory ``path`` (created if needed),
    written under a temporary name: the caller keeps it (:meth:`PendingFile.keep`) once the
    rest of the run directory can be written, or drops it. pyarrow encodes and writes
    without Python's global lock, so this can run in a thread beside other work."""
    path = Path(path)
    path.mkdir(parents=True, exist_ok=True)
    pending = PendingFile(path / ".timeseries.parquet.tmp", path / "timeseries.parquet")
    try:
        _write_parquet(result, pending.tmp, dtype)
    except BaseException:
        pending.drop()
        raise
    return pending


def write_summary(path, summary: dict) -> Path:
    """``summary.json`` (:func:`summary_json`) in the directory ``path`` (created if needed),
    through a temporary name."""
    path = Path(path)
    path.mkdir(parents=True, exist_ok=True)
    sm = path / "summary.json"
    tmp = path / ".summary.json.tmp"
    tmp.write_text(summary_json(summary))
    tmp.replace(sm)
    return sm


ROW_GROUP = 16_384
"""Rows per row group of ``timeseries.parquet``: the table is converted and written one row
group at a time, so writing adds about ``ROW_GROUP x n_columns x 8`` bytes (some 7 MB for 50
channels), not a copy of the whole table."""


def _write_parquet(result: SimulationResult, path: Path, dtype: str) -> None:
    """``result``'s channels into the Parquet file ``path``, a row group at a time.

    pyarrow directly, its arrays made on the numpy buffers (``Array.from_buffers``: no copy,
    and no pandas: ``pa.array`` and ``pa.table`` import pandas to check for its types, a
    0.4-1 s import and some 40 MB). No dictionary encoding: the channels are floating-point
    histories, whose dictionaries grow to the 1 MB page limit and are then abandoned (twice
    the CPU time and memory of plain encoding).
    """
    import pyarrow as pa
    import pyarrow.parquet as pq

    def table(cols):
        arrays = [
            pa.Array.from_buffers(pa.from_numpy_dtype(v.dtype), v.size, [None, pa.py_buffer(v)])
            for v in cols.values()
        ]
        return pa.Table.from_arrays(arrays, names=list(cols))

    n = result.t_s.size
    first = table(result.columns(dtype, slice(0, min(n, ROW_GROUP))))
    with pq.ParquetWriter(path, first.schema, use_dictionary=False) as writer:
        writer.write_table(first)
        del first
        for start in range(ROW_GROUP, n, ROW_GROUP):
            writer.write_table(table(result.columns(dtype, slice(start, start + ROW_GROUP))))
