"""Contact modal vectors of the moving wheels, evaluated step by step (Eq. 17).

``phi_w`` and its slope ``phi'_w`` of every wheel, from a compact representation of the mode
shapes along the wheel lines (:mod:`vbisim.bridge.wheel_lines`): linear tables of the girder
bridge's plate field, cubic Hermite tables of an FE beam, or the closed-form sines of the
simple beam. Used inside the coupled kernel (:mod:`vbisim.solve.coupled_kernel`), so a run
never holds ``n_w x n_t x n_modes`` arrays.
"""

from __future__ import annotations

import numpy as np

from vbisim._jit import KERNEL, njit
from vbisim.vehicle.model import Vehicle

LANES = 8
"""The kernel pads the mode axis to a multiple of this (zero modes), so that its loops over
modes run as whole SIMD vectors (8 doubles = one AVX-512 register)."""

RESYNC_STEPS = 256
"""Sine modes: the contact angles advance by a fixed rotation each step and are recomputed
exactly (``cos``, ``sin``) every this many steps (rotation round-off stays below ~1e-13)."""


@njit(inline="always", **KERNEL)
def _contact_rows(
    kind, X, V, S, amp, span, nmodes, line, same, offset, xf, ptr, cth, sth, P, dP, ga, gb, ds
):  # fmt: skip
    """Contact modal vectors ``P`` and slopes ``dP`` (n_w, n_pad) of every wheel with the
    first axle at ``xf`` [m], from the wheel-line tables (:mod:`vbisim.bridge.wheel_lines`).
    ``dP`` receives ``(ga[w] P[w] + gb[w] phi'_w) * ds`` per wheel (``ds`` scales each mode):
    the slopes themselves with ``ga = 0, gb = 1, ds = 1``; the coupled kernel asks directly
    for its contact rows ``h_w = g_w phi_w + v c_w phi'_w`` scaled by ``1 / D``, so it
    neither copies nor stores the slopes.

    ``ptr`` (n_w,) remembers each wheel's element (wheels move forward: amortised O(1)).
    ``kind == 2`` (sine modes) takes ``cos``/``sin`` of each wheel's angle ``pi x_w / L`` from
    ``cth, sth`` and builds ``sin(n theta)``, ``cos(n theta)`` for n = 1..nmodes: n = 1..8 by
    double-angle formulas and sums (three products deep, where a rotation per mode is eight:
    the sine beam's step 3-5 % faster), then in blocks of 8 by a vector rotation by 8 theta.
    The rows must have at least 8 columns (the mode axis padded to ``LANES``, as the kernel's
    and :func:`contact_rows`' are): the first 8 are always written.
    ``same[w]`` is an earlier wheel with the same offset on the same line (rows copied when
    its ``ga, gb`` are the same) or -1.
    """
    nw, nm = P.shape
    nk = X.size
    for w in range(nw):
        twin = same[w]
        if twin >= 0 and ga[twin] == ga[w] and gb[twin] == gb[w]:  # same point, same rows
            for i in range(nm):
                P[w, i] = P[twin, i]
                dP[w, i] = dP[twin, i]
            ptr[w] = ptr[twin]
            continue
        xw = xf + offset[w]
        if xw < 0.0 or xw > span:
            for i in range(nm):
                P[w, i] = 0.0
                dP[w, i] = 0.0
            continue
        if kind == 2:
            kx = np.pi / span
            c1 = cth[w]
            s1 = sth[w]
            # sin and cos of n theta, n = 1..8, by doubling and sums (three products deep,
            # not eight); the row always has at least 8 (padded) entries
            c2 = c1 * c1 - s1 * s1
            s2 = 2.0 * s1 * c1
            c3 = c2 * c1 - s2 * s1
            s3 = s2 * c1 + c2 * s1
            c4 = c2 * c2 - s2 * s2
            s4 = 2.0 * s2 * c2
            c8 = c4 * c4 - s4 * s4
            s8 = 2.0 * s4 * c4
            P[w, 0] = s1
            P[w, 1] = s2
            P[w, 2] = s3
            P[w, 3] = s4
            P[w, 4] = s4 * c1 + c4 * s1
            P[w, 5] = s4 * c2 + c4 * s2
            P[w, 6] = s4 * c3 + c4 * s3
            P[w, 7] = s8
            dP[w, 0] = c1
            dP[w, 1] = c2
            dP[w, 2] = c3
            dP[w, 3] = c4
            dP[w, 4] = c4 * c1 - s4 * s1
            dP[w, 5] = c4 * c2 - s4 * s2
            dP[w, 6] = c4 * c3 - s4 * s3
            dP[w, 7] = c8
            for i in range(nmodes, 8):  # fewer than 8 modes: the padding stays zero
                P[w, i] = 0.0
                dP[w, i] = 0.0
            # rotate by 8 theta in blocks of 8
            for i in range(8, nmodes):
                P[w, i] = P[w, i - 8] * c8 + dP[w, i - 8] * s8
                dP[w, i] = dP[w, i - 8] * c8 - P[w, i - 8] * s8
            aw = ga[w]
            bw = gb[w] * amp * kx
            for i in range(nmodes):
                pwi = amp * P[w, i]
                P[w, i] = pwi
                dP[w, i] = (aw * pwi + bw * (i + 1) * dP[w, i]) * ds[i]
            continue
        p = ptr[w]
        while p > 0 and xw < X[p]:
            p -= 1
        while p < nk - 2 and xw >= X[p + 1]:
            p += 1
        ptr[w] = p
        h = X[p + 1] - X[p]
        s = (xw - X[p]) / h
        ln = line[w]
        aw = ga[w]
        bw = gb[w]
        if kind == 0:  # bilinear plate field along a line: linear, element slope ahead
            for i in range(nm):
                v0 = V[ln, p, i]
                pwi = v0 + s * (V[ln, p + 1, i] - v0)
                P[w, i] = pwi
                dP[w, i] = (aw * pwi + bw * S[ln, p, i]) * ds[i]
        else:  # cubic Hermite
            s2 = s * s
            s3 = s2 * s
            h00 = 2.0 * s3 - 3.0 * s2 + 1.0
            h10 = (s3 - 2.0 * s2 + s) * h
            h01 = 3.0 * s2 - 2.0 * s3
            h11 = (s3 - s2) * h
            d00 = (6.0 * s2 - 6.0 * s) / h
            d10 = 3.0 * s2 - 4.0 * s + 1.0
            d01 = -d00
            d11 = 3.0 * s2 - 2.0 * s
            for i in range(nm):
                v0 = V[ln, p, i]
                t0 = S[ln, p, i]
                v1 = V[ln, p + 1, i]
                t1 = S[ln, p + 1, i]
                pwi = h00 * v0 + h10 * t0 + h01 * v1 + h11 * t1
                P[w, i] = pwi
                dP[w, i] = (aw * pwi + bw * (d00 * v0 + d10 * t0 + d01 * v1 + d11 * t1)) * ds[i]


@njit(**KERNEL)
def _angles(span, offset, xf, cth, sth):  # pragma: no cover
    """``cos``, ``sin`` of every wheel's angle ``pi x_w / L`` (sine modes)."""
    for w in range(offset.size):
        th = np.pi * (xf + offset[w]) / span
        cth[w] = np.cos(th)
        sth[w] = np.sin(th)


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
    evaluated exactly as the kernel does. For tests: called before a kernel's first call, it
    makes that kernel use this separately compiled helper (``vbisim._jit.ENTRY_SUFFIX``)."""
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
