"""Contact modal vectors of the moving wheels (Eq. 17): the tables the kernel reads them from.

``phi_w`` and its slope ``phi'_w`` of every wheel come from a compact representation of the
mode shapes along the wheel lines (:mod:`vbisim.bridge.wheel_lines`): linear tables of the
girder bridge's plate field, cubic Hermite tables of an FE beam, or the closed-form sines of
the simple beam. The coupled kernel evaluates them step by step
(``vbisim.solve.coupled_kernel._contact_rows``, compiled in the kernel's file so that numba's
cache sees a change to it), so a run never holds ``n_w x n_t x n_modes`` arrays; this module
prepares the tables and evaluates the rows from Python (:func:`contact_rows`, for tests).
"""

from __future__ import annotations

import numpy as np

from vbisim.solve.coupled_kernel import _angles, _contact_rows
from vbisim.vehicle.model import Vehicle

LANES = 8
"""The kernel pads the mode axis to a multiple of this (zero modes), so that its loops over
modes run as whole SIMD vectors (8 doubles = one AVX-512 register)."""


def _twins(line_of_wheel, offset) -> np.ndarray:
    """For each wheel, an earlier wheel on the same line at the same offset (identical contact
    rows), or -1."""
    out = np.full(len(offset), -1, dtype=np.int64)
    for w in range(len(offset)):
        for e in range(w):
            if line_of_wheel[e] == line_of_wheel[w] and offset[e] == offset[w]:
                out[w] = e
                break
    return out


def _pad(array, n_pad, axis=-1):
    """``array`` with zeros appended along ``axis`` up to ``n_pad`` entries, C-contiguous."""
    array = np.asarray(array, dtype=float)
    shape = list(array.shape)
    shape[axis] = n_pad
    out = np.zeros(shape)
    index = [slice(None)] * array.ndim
    index[axis] = slice(0, array.shape[axis])
    out[tuple(index)] = array
    return out


def wheel_line_tables(bridge, vehicle: Vehicle, lateral_offset_m: float):
    """The bridge's mode shapes along the vehicle's wheel lines and each wheel's line index.

    Returns ``(lines, line_of_wheel)``: a :class:`~vbisim.bridge.wheel_lines.WheelLines`
    (exact for a :class:`~vbisim.bridge.ModalBridge`, sampled to a measured tolerance for
    any other :class:`~vbisim.bridge.protocol.ModalDeck`) and (n_w,) indices into it.
    """
    from vbisim.bridge.wheel_lines import wheel_lines  # not at import: vbisim.bridge pulls scipy

    yw = lateral_offset_m + np.asarray(vehicle.wheel_y_m, dtype=float)
    lines = wheel_lines(bridge, yw)
    index = np.array([lines.line_index(y) for y in yw], dtype=np.int64)
    if lines.kind == "sine":
        index[:] = 0
    return lines, index


def contact_rows(lines, line_of_wheel, offset_m, x_front: float):
    """Contact modal vectors and slopes (n_w, n_m) with the first axle at ``x_front`` [m],
    evaluated exactly as the kernel does (its compiled helper, Eq. 17). For tests: a
    simulation never calls it."""
    nw = len(line_of_wheel)
    offset = np.asarray(offset_m, dtype=float)
    n_pad = -(-lines.n_modes // LANES) * LANES  # the kernel's padded mode axis
    P = np.zeros((nw, n_pad))
    dP = np.zeros_like(P)
    cth, sth = np.empty(nw), np.empty(nw)
    if lines.kind == "sine":
        _angles(lines.span_m, offset, float(x_front), cth, sth)
    _contact_rows(
        lines.code, lines.knots_m, _pad(lines.values, n_pad), _pad(lines.slopes, n_pad),
        lines.amplitude, lines.span_m,
        lines.n_modes, np.asarray(line_of_wheel, dtype=np.int64), _twins(line_of_wheel, offset),
        offset, float(x_front),
        np.zeros(nw, dtype=np.int64), cth, sth, P, dP, np.zeros(nw), np.ones(nw),
        np.ones(P.shape[1]),
    )  # fmt: skip
    return P[:, : lines.n_modes].copy(), dP[:, : lines.n_modes].copy()
